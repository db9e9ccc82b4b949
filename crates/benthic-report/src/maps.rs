//! The `--json` forms of the map commands, which write no files: fixed points and iterations.

use benthic_tasks::fixed_points::FixedPointResult;
use benthic_tasks::iterate::IterateResult;
use serde_json::{json, Value};

/// `benthic fixed-points --json`.
pub fn fixed_points_json(r: &FixedPointResult) -> Value {
    json!({
        "alpha0": r.map.alpha0,
        "gamma": r.map.gamma,
        "kappa": r.map.kappa,
        "v_range": r.v_range,
        "fixed_points": r.fixed_points,
    })
}

/// `benthic iterate --json`: the speeds `v_0 .. v_n` and every step's record.
pub fn iterate_json(r: &IterateResult) -> Value {
    json!({
        "alpha0": r.map.alpha0,
        "gamma": r.map.gamma,
        "kappa": r.map.kappa,
        "v0": r.v0,
        "speeds": r.speeds(),
        "steps": r.steps,
    })
}
