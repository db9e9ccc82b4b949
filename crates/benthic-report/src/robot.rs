//! The files of the robot experiment: `stances.csv` (every transition of every trial),
//! `summary.csv` (per gamma and start), `robot.json`, `config.toml` and Figs. 6B and 6C.

use crate::paper::{data_files, Entry};
use crate::{save_figure, Result, Written};
use benthic_figures::robot::{Fig6b, Fig6c};
use benthic_io::{write_csv, write_json, write_text};
use benthic_robot::config::RigConfig;
use benthic_robot::protocol::{Experiment, Summary};
use benthic_tasks::robot::RobotResult;
use serde::Serialize;
use serde_json::json;
use std::path::Path;

/// A row of `stances.csv`.
#[derive(Serialize)]
struct StanceRow {
    gamma: f64,
    start: &'static str,
    trial: usize,
    stance: usize,
    leg: &'static str,
    touchdown_time_s: f64,
    alpha_touchdown: f64,
    post_impact_speed: f64,
    gamma_applied: f64,
    motor_torque_nm: f64,
    swept_angle: f64,
    stop_hit: bool,
    pad_slipped: bool,
    slip_per_leg_length: f64,
}

/// A row of `summary.csv`.
#[derive(Serialize)]
struct SummaryRow {
    gamma: f64,
    start: &'static str,
    n: usize,
    mean: f64,
    sd: f64,
    model_mean: f64,
    applied_gamma: f64,
    slip_per_step: f64,
    mean_transition: f64,
    voltage: f64,
}

/// Writes CSV, JSON, config and both figures into `out`.
pub fn write_outputs(r: &RobotResult, out: &Path) -> Result<Written> {
    let e = &r.experiment;
    let mut w = Written::default();
    let c = &e.rig.config;
    let f = out.join("trials.csv");
    write_csv(&f, &e.rows)?;
    w.push(f);
    let mut rows = Vec::new();
    let mut counter = std::collections::HashMap::new();
    for (g, t) in &e.trials {
        let key = (g.to_bits(), t.start.kind());
        let n = counter.entry(key).or_insert(0usize);
        for s in &t.stances {
            rows.push(StanceRow {
                gamma: *g,
                start: t.start.kind(),
                trial: *n,
                stance: s.index,
                leg: match s.leg {
                    benthic_model::engine::Leg::Left => "left",
                    benthic_model::engine::Leg::Right => "right",
                },
                touchdown_time_s: s.touchdown_time,
                alpha_touchdown: s.alpha_touchdown,
                post_impact_speed: s.post_impact_speed,
                gamma_applied: s.gamma,
                motor_torque_nm: s.motor_torque,
                swept_angle: s.swept_angle,
                stop_hit: s.stop_hit,
                pad_slipped: s.pad_slipped,
                slip_per_leg_length: s.slip / c.body.leg_length,
            });
        }
        *n += 1;
    }
    let f = out.join("stances.csv");
    write_csv(&f, rows)?;
    w.push(f);
    let f = out.join("summary.csv");
    write_csv(
        &f,
        e.summaries.iter().map(|s| SummaryRow {
            gamma: s.gamma,
            start: s.start,
            n: s.n,
            mean: s.mean,
            sd: s.sd,
            model_mean: s.model_mean,
            applied_gamma: s.applied_gamma,
            slip_per_step: s.slip_per_step,
            mean_transition: s.mean_transition,
            voltage: e.rig.voltage_for_gamma(s.gamma),
        }),
    )?;
    w.push(f);
    let f = out.join("summary.json");
    write_json(&f, &summary_json(e))?;
    w.push(f);
    let f = out.join("config.toml");
    write_text(&f, &c.to_toml())?;
    w.push(f);
    save_figure(&mut w, &Fig6c::new(r)?, &out.join("fig6c"), (1100, 760))?;
    save_figure(&mut w, &Fig6b::new(r), &out.join("fig6b"), (1100, 700))?;
    Ok(w)
}

pub fn summary_json(e: &Experiment) -> serde_json::Value {
    let c = &e.rig.config;
    json!({
        "alpha0": c.body.alpha_touchdown,
        "back_emf": c.motor.back_emf,
        "steps": c.protocol.steps,
        "trials": c.protocol.trials,
        "seed": c.protocol.seed,
        "units": {"speed": "v / (f L), f = switching frequency (Hz), L = leg length", "gamma": "T / (m f^2 L^2)", "voltage": "V"},
        "results": e.summaries.iter().map(|s| json!({
            "gamma": s.gamma,
            "start": s.start,
            "n": s.n,
            "mean": s.mean,
            "sd": s.sd,
            "model_mean": s.model_mean,
            "applied_gamma": s.applied_gamma,
            "slip_per_step": s.slip_per_step,
            "mean_transition": s.mean_transition,
            "voltage": e.rig.voltage_for_gamma(s.gamma),
        })).collect::<Vec<_>>(),
    })
}

pub fn table(e: &Experiment) -> String {
    let mut t = String::from("| gamma | V | from rest: mean ± sd | model (same starts) | flying: mean ± sd | model (same starts) | slip/step (L) |\n|---|---|---|---|---|---|---|\n");
    for &g in &e.rig.config.protocol.gammas {
        let get = |k: &str| e.summaries.iter().find(|s| s.gamma == g && s.start == k);
        let cell = |s: Option<&Summary>| match s {
            Some(s) => (
                format!("{:.3} ± {:.3}", s.mean, s.sd),
                format!("{:.3}", s.model_mean),
            ),
            None => ("".into(), "".into()),
        };
        let (r, rm) = cell(get("rest"));
        let (f, fm) = cell(get("flying"));
        let slip = get("flying")
            .or(get("rest"))
            .map(|s| s.slip_per_step)
            .unwrap_or(f64::NAN);
        t += &format!(
            "| {g} | {:.3} | {r} | {rm} | {f} | {fm} | {slip:.4} |\n",
            e.rig.voltage_for_gamma(g)
        );
    }
    t
}

/// Where the rig jumps to the fast gait from rest, beside the paper's (`robot_fold_gamma`).
fn jump_note(r: &RobotResult) -> String {
    let paper_jump = crate::paper::paper("robot_fold_gamma");
    match benthic_figures::robot::jump_from_rest(&r.points) {
        Some(g) => {
            let applied: Vec<f64> = r
                .points
                .iter()
                .filter(|p| p.from_rest && p.gamma == g)
                .map(|p| p.applied_gamma)
                .collect();
            let mean = applied.iter().sum::<f64>() / applied.len().max(1) as f64;
            format!("The paper sees the jump from rest to the fast gait above gamma = {paper_jump}; on this rig it appears at the target gamma = {g} (applied {mean:.3}): the applied gamma falls short of the target (bearing, pads, motor).")
        }
        None => format!("The paper sees the jump from rest to the fast gait above gamma = {paper_jump}; on this rig no target gamma tried brings most trials from rest to the fast gait."),
    }
}

/// Entries for `benthic reproduce`: Fig. 6C and 6B on the default rig, and Fig. 6C with the
/// motors driven by voltage through their back-EMF line.
pub fn entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let folder = out.join("fig6-robot");
    let mut entries = Vec::new();
    for emf in [false, true] {
        let mut c = RigConfig::default();
        c.motor.back_emf = emf;
        if quick {
            c.protocol.trials = 3;
            // A few torques either side of the paper's, and the paper's Fig. 6B pair.
            let [slow, fast] = benthic_tasks::robot::fig6b_gammas();
            c.protocol.gammas = vec![0.05, 0.1, slow, fast, 0.2];
        }
        let r = benthic_tasks::robot::run(&c)?;
        let e = &r.experiment;
        let dir = if emf {
            folder.join("back-emf")
        } else {
            folder.clone()
        };
        let w = write_outputs(&r, &dir)?;
        let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
        let img = |name: &str| rel(&dir.join(name));
        let data = data_files(out, &w);
        if !emf {
            let [slow, fast] = benthic_tasks::robot::fig6b_gammas();
            entries.push(Entry {
                title: "Fig. 6C: robot speeds against gamma (simulated rig)".into(),
                paper: crate::paper::caption("fig6c").into(),
                images: vec![img("fig6c.png")],
                body: format!("Rig defaults (torque-source motors, bearing, tilt, stops, pads, servo delay, camera noise); speeds after the 20th transition or the last in view. Each marker is the mean speed of one target gamma's trials from one kind of start, with an error bar of one standard deviation (as the paper's are), drawn at the gamma the rig applied (the mean over the measured stances), with a grey line back to the target gamma that set the voltage; the single trials are the pale marks behind (flying starts at small gamma end on either gait, so their mean sits between the branches); open markers have a trial that had not settled by the measured transition (the last {} post-impact speeds spread by more than {} % plus {}). {}\n\n{}", benthic_tasks::robot::SETTLE_STEPS, benthic_tasks::robot::SETTLE_RELATIVE * 100.0, benthic_tasks::robot::SETTLE_ABSOLUTE, jump_note(&r), table(e)),
                data: data.clone(),
            });
            entries.push(Entry {
                title: "Fig. 6B: bottom view of two trials from rest (simulated rig)".into(),
                paper: crate::paper::caption("fig6b").into(),
                images: vec![img("fig6b.png")],
                body: format!("The paper's pair is gamma = {slow} (slow) and {fast} (fast). Here: {} from rest; the second is the first trial from rest at a target gamma >= {fast} that reaches the fast gait. Stance legs thick with the contact filled, swing legs thin; left blue, right orange; grey plates: the 10 x 6 cm body.", r.snapshots.iter().map(|(g, t)| format!("gamma = {g}, v = {:.3}", t.measured_speed.unwrap_or(f64::NAN))).collect::<Vec<_>>().join(" and ")),
                data: vec![],
            });
        } else {
            entries.push(Entry {
                title: "Fig. 6C with voltage-driven motors (back-EMF on)".into(),
                paper: crate::paper::caption("fig6c-back-emf").into(),
                images: vec![img("fig6c.png"), img("fig6b.png")],
                body: format!("The same rig with the assumed 50:1 MP gearmotor driven by voltage (torque falls along its line with the leg speed): the leg becomes a speed source and the bistability is gone. Below it, the two trials from rest drawn as Fig. 6B is.\n\n{}", table(e)),
                data,
            });
        }
    }
    Ok(entries)
}
