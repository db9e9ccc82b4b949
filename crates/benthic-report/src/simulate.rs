//! The files of a simulation: `timeseries.csv`, `steps.csv`, `metrics.json`, the path, leg-angle
//! and energy figures, and `walk.gif`.

use crate::{Result, Written};
use benthic_figures::save;
use benthic_figures::simulate::{walk_gif, EnergyFigure, LegAngleFigure, TrajectoryFigure};
use benthic_io::{write_atomic, write_csv, write_json};
use benthic_model::engine::Leg;
use benthic_tasks::simulate::{step_rows, Simulation};
use serde::Serialize;
use serde_json::json;
use std::path::Path;

#[derive(Serialize)]
struct SampleRow {
    time: f64,
    x: f64,
    y: f64,
    vx: f64,
    vy: f64,
    speed: f64,
    heading: f64,
    stance_leg: Leg,
    alpha_left: f64,
    alpha_right: f64,
    foot_x: f64,
    foot_y: f64,
    kinetic_energy: f64,
    rotational_energy: f64,
    torque_work: f64,
}

/// Writes every output of a simulation into `out`.
pub fn write_outputs(sim: &Simulation, out: &Path, gif: bool) -> Result<Written> {
    let mut w = Written::default();
    let rows: Vec<SampleRow> = sim
        .samples
        .iter()
        .map(|s| SampleRow {
            time: s.time,
            x: s.x,
            y: s.y,
            vx: s.vx,
            vy: s.vy,
            speed: s.vx.hypot(s.vy),
            heading: s.heading,
            stance_leg: s.stance_leg,
            alpha_left: s.alpha_left,
            alpha_right: s.alpha_right,
            foot_x: s.foot_x,
            foot_y: s.foot_y,
            kinetic_energy: s.kinetic_energy,
            rotational_energy: s.rotational_energy,
            torque_work: s.torque_work,
        })
        .collect();
    let f = out.join("timeseries.csv");
    write_csv(&f, rows)?;
    w.push(f);
    let f = out.join("steps.csv");
    write_csv(&f, step_rows(sim))?;
    w.push(f);
    let f = out.join("metrics.json");
    write_json(&f, &summary_json(sim))?;
    w.push(f);
    w.extend(save(
        &TrajectoryFigure::of(sim, "centre of mass and footfalls"),
        &out.join("trajectory"),
    )?);
    w.extend(save(&LegAngleFigure::of(sim), &out.join("leg_angles"))?);
    w.extend(save(&EnergyFigure::of(sim), &out.join("energy"))?);
    if gif {
        let f = out.join("walk.gif");
        write_atomic(&f, &walk_gif(sim)?)?;
        w.push(f);
    }
    Ok(w)
}

pub fn summary_json(sim: &Simulation) -> serde_json::Value {
    json!({
        "units": if sim.physical.is_some() { "SI (m, s, kg, J)" } else { "nondimensional (L, 1/omega, m)" },
        "physical": sim.physical,
        "gamma": sim.gamma,
        "metrics_nondimensional": sim.metrics,
        "steps": step_rows(sim),
    })
}
