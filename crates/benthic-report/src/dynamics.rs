//! The `benthic reproduce` entries of Fig. S2 and beyond: drag and the critical drag, the
//! two-parameter diagrams, the basins and the orbit diagram.

use crate::drag::case_row;
use crate::paper::Entry;
use crate::Result;
use benthic_io::{write_text, Written};
use benthic_model::stance::SweepModel;
use benthic_tasks::basins::BasinsSettings;
use benthic_tasks::drag::{self as task_drag, DragSettings};
use benthic_tasks::orbit_diagram::OrbitDiagramSettings;
use benthic_tasks::two_param::{Plane, TwoParamSettings};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn rel(out: &Path, files: &Written) -> (Vec<PathBuf>, Vec<PathBuf>) {
    let mut images = Vec::new();
    let mut data = Vec::new();
    for f in &files.0 {
        let r = f.strip_prefix(out).unwrap_or(f).to_path_buf();
        match r.extension().and_then(|e| e.to_str()) {
            Some("png") => images.push(r),
            Some("svg") => {}
            _ => data.push(r),
        }
    }
    (images, data)
}

/// Fig. S2 and the critical drag of both swept-angle models.
pub fn drag(out: &Path, _quick: bool) -> Result<Vec<Entry>> {
    let mut entries = Vec::new();
    // Fig. S2 and the critical drag.
    let a = DragSettings::default();
    let crit = task_drag::critical(&a)?;
    let body = crit.body;
    // A body constant in the prose, without the round-off of a unit change (0.0115 m -> 1.15 cm).
    let si = |x: f64| format!("{}", (x * 1e9).round() / 1e9);
    let mut lead = String::from("The result is the critical drag kappa_c = rho Cd A L / (2m), a property of the model alone: beyond it the bistable region is gone.");
    for (s, c) in &crit.by_sweep {
        lead += &format!(" {s} sweep: kappa_c = {:.6};", c.kappa);
    }
    lead += &format!(" A drag coefficient follows only for an assumed body: for the default body below, Cd_c = kappa_c / {:.4} (paper: Cd ~ {}). Sweep models: 'consistent' (default) integrates the swept angle from the tangential speed over the stance, so the geometry and the speed agree; 'velocity-only' is the paper's variant, where drag changes only the speed gain and the angle stays s = w0 + gamma/2. The panels of drag/ use the consistent sweep, those of drag-velocity-only/ the paper's; each panel's title names its model.\n\n", body.kappa_per_cd(), crate::paper::PAPER_CRITICAL_CD);
    let mut table = String::from("| sweep model | critical kappa (cusp) | gamma at cusp | v* at cusp | Cd for the default skate body | paper |\n|---|---|---|---|---|---|\n");
    for (s, c) in &crit.by_sweep {
        table += &format!(
            "| {} | {:.12} | {:.10} | {:.10} | {:.4} | Cd ~ {} |\n",
            s,
            c.kappa,
            c.gamma,
            c.v,
            body.cd_for_kappa(c.kappa),
            crate::paper::PAPER_CRITICAL_CD
        );
    }
    let mut w = Written::default();
    for (sweep, folder) in [
        (SweepModel::Consistent, "drag"),
        (SweepModel::VelocityOnly, "drag-velocity-only"),
    ] {
        let aa = DragSettings { sweep, ..a.clone() };
        let mut r = task_drag::run(&aa)?;
        // drag.json keeps the critical drag of the default (consistent) sweep first.
        r.critical = crit.clone();
        let cases = &r.cases;
        w.extend(crate::drag::write_outputs(&r, &out.join(folder))?.0);
        table += &format!("\n{} sweep, diagrams per Cd (default body, kappa = {:.6} Cd):\n\n| Cd | kappa | upper fold gamma | lower fold gamma | PD gamma |\n|---|---|---|---|---|\n", sweep, body.kappa_per_cd());
        let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.6}"));
        for c in cases {
            let r = case_row(c);
            table += &format!(
                "| {} | {:.6} | {} | {} | {} |\n",
                r.cd,
                r.kappa,
                f(r.upper_fold_gamma),
                f(r.lower_fold_gamma),
                f(r.period_doubling_gamma)
            );
        }
    }
    let f = out.join("drag/critical.md");
    write_text(&f, &table)?;
    w.push(f);
    let (images, data) = rel(out, &w);
    entries.push(Entry {
        title: "Fig. S2: bifurcation diagrams with fluid drag, and the critical drag".into(),
        paper: crate::paper::caption("figS2").into(),
        images,
        body: format!("{lead}{table}\nDefault body (our estimate; the paper does not state it): seawater rho = {} kg/m^3, juvenile little skate with L = {} cm, frontal area A = {} cm^2, mass m = {} g, so kappa = {:.4} Cd. The critical kappa is the model-level result; Cd_c scales with m / (A L).", si(body.fluid_density), si(body.leg_length * 1e2), si(body.frontal_area * 1e4), si(body.mass * 1e3), body.kappa_per_cd()),
        data,
    });
    Ok(entries)
}

/// The two-parameter diagrams in (gamma, alpha0) and (gamma, kappa).
pub fn two_param(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let mut entries = Vec::new();
    // Two-parameter diagrams.
    let grid = if quick { [200, 150] } else { [600, 450] };
    for (plane, folder, range) in [
        (Plane::GammaAlpha0, "two-param-alpha0", [1.8, 2.7]),
        (Plane::GammaKappa, "two-param-kappa", [0.0, 0.4]),
    ] {
        let ta = TwoParamSettings {
            plane,
            range: Some(range),
            grid,
            ..TwoParamSettings::default()
        };
        let t = benthic_tasks::two_param::run(&ta)?;
        let w = crate::two_param::write_outputs(&t, &out.join(folder))?;
        let (images, data) = rel(out, &w);
        let mut body = String::from("| curve | period | events (cusp / kink) |\n|---|---|---|\n");
        for c in &t.curves {
            let ev: Vec<String> = c
                .events
                .iter()
                .map(|e| {
                    format!(
                        "{:?} at gamma = {:.10}, {} = {:.10}",
                        e.kind,
                        e.a,
                        t.second.name(),
                        e.b
                    )
                })
                .collect();
            body += &format!(
                "| {} | {} | {} |\n",
                c.kind.label(),
                c.period,
                if ev.is_empty() {
                    "-".into()
                } else {
                    ev.join("; ")
                }
            );
        }
        entries.push(Entry {
            title: format!("Two-parameter diagram in (gamma, {})", t.second.name()),
            paper: crate::paper::caption("two-param").into(),
            images,
            body,
            data,
        });
    }
    Ok(entries)
}

/// The basins of the two gaits at alpha0 = 2.25.
pub fn basins(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let mut entries = Vec::new();
    // Basins.
    let ba = BasinsSettings {
        grid: if quick { [200, 200] } else { [600, 600] },
        ..BasinsSettings::default()
    };
    let r = benthic_tasks::basins::run(&ba)?;
    let w = crate::basins::write_outputs(&r, &out.join("basins"))?;
    let (images, data) = rel(out, &w);
    let mut body = String::new();
    if let Some(t) = &r.threshold {
        body += &format!("| alpha0 = 2.25, gamma = 0.1 | value |\n|---|---|\n| slow gait v* | {:.10} |\n| threshold (unstable fixed point) | {:.12} |\n| threshold found by iterating starts | {} |\n| fast gait v* | {:.10} |\n", t.slow, t.unstable, r.threshold_by_iteration.map_or("-".into(), |x| format!("{x:.12}")), t.fast);
    }
    for (v0, end, n) in &r.convergence {
        body += &format!(
            "| steps to converge from v0 = {v0:.4} (to v = {end:.6}, tol 1e-6) | {} |\n",
            n.map_or("-".into(), |n| n.to_string())
        );
    }
    entries.push(Entry {
        title: "Basins of the slow and fast gaits".into(),
        paper: crate::paper::caption("basins").into(),
        images,
        body,
        data,
    });
    Ok(entries)
}

/// The orbit diagram past the period doubling.
pub fn orbit_diagram(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let mut entries = Vec::new();
    // Orbit diagram.
    let oa = OrbitDiagramSettings {
        columns: if quick { 800 } else { 1600 },
        ..OrbitDiagramSettings::default()
    };
    let r = benthic_tasks::orbit_diagram::run(&oa)?;
    let w = crate::orbit_diagram::write_outputs(&r, &out.join("orbit-diagram"))?;
    let (images, data) = rel(out, &w);
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(
        out.join("orbit-diagram/orbit_diagram.json"),
    )?)?;
    let mut body =
        String::from("| doubling | gamma (continuation) | Feigenbaum ratio |\n|---|---|---|\n");
    if let Some(rows) = summary["cascade"].as_array() {
        for c in rows {
            body += &format!(
                "| {} -> {} | {:.12} | {} |\n",
                c["from_period"],
                c["to_period"],
                c["gamma"].as_f64().unwrap_or(f64::NAN),
                c["feigenbaum_ratio"]
                    .as_f64()
                    .map_or("-".into(), |x| format!("{x:.4}"))
            );
        }
    }
    body += &format!(
        "\nChaos (Lyapunov exponent > 1e-3) first at gamma = {}; periodic windows: {}.",
        r.summary
            .chaos_onset
            .map_or("-".into(), |g| format!("{g:.4}")),
        r.summary
            .windows
            .iter()
            .map(|w| format!(
                "period {} at gamma in [{:.3}, {:.3}]",
                w.period.map_or("?".into(), |p| p.to_string()),
                w.gamma_start,
                w.gamma_end
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    entries.push(Entry {
        title: "Orbit diagram and Lyapunov exponent past the period doubling".into(),
        paper: crate::paper::caption("orbit-diagram").into(),
        images,
        body,
        data,
    });
    Ok(entries)
}
