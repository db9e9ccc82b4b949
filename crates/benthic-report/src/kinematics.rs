//! The files of the kinematics pipeline: `table1.csv`, `table1.md` (the paper's layout),
//! `summary.json`, and per individual `series.csv`, `steps.csv`, Fig. 1C and Fig. 1D.

use crate::paper::Entry;
use crate::{save_figure, Result, Written};
use benthic_figures::kinematics::{AngleFigure, PathFigure};
use benthic_io::{write_csv, write_json, write_text};
use benthic_kinematics::reduce::Analysis;
use benthic_kinematics::synth;
use benthic_model::engine::Leg;
use benthic_tasks::kinematics::{Individual, KinematicsSettings};
use serde::Serialize;
use serde_json::json;
use std::path::Path;
use std::path::PathBuf;

#[derive(Serialize)]
struct TableCsv<'a> {
    individual: &'a str,
    file: &'a str,
    v_m_mean: f64,
    v_m_sd: f64,
    phi_deg_mean: f64,
    phi_deg_sd: f64,
    alpha_p_rad_mean: f64,
    alpha_p_rad_sd: f64,
    slip_per_step_mean: f64,
    slip_per_step_sd: f64,
    steps_used: usize,
    v_star: f64,
}

#[derive(Serialize)]
struct SeriesCsv {
    tau: f64,
    x: f64,
    y: f64,
    speed: f64,
    alpha_left_rad: f64,
    alpha_right_rad: f64,
}

#[derive(Serialize)]
struct StepCsv {
    leg: &'static str,
    touchdown_tau: f64,
    liftoff_tau: f64,
    footfall_x: f64,
    footfall_y: f64,
    slip: f64,
    mean_speed: f64,
    min_speed: f64,
    in_statistics: bool,
}

/// The JSON summary of one individual.
pub fn individual_json(i: &Individual) -> serde_json::Value {
    let t = &i.analysis.table;
    json!({
        "individual": i.name,
        "file": i.track.file,
        "format": i.track.format.name(),
        "v_m": t.v_m.mean, "v_m_sd": t.v_m.sd,
        "phi_deg": t.phi.mean, "phi_deg_sd": t.phi.sd,
        "alpha_p": t.alpha_p.mean, "alpha_p_sd": t.alpha_p.sd,
        "slip_per_step": t.slip_per_step.mean, "slip_per_step_sd": t.slip_per_step.sd,
        "steps_used": i.analysis.used_steps,
        "steady_from_tau": i.analysis.window.0,
        "v_star": i.analysis.v_star,
        "step_period": i.analysis.step_period,
        "leg_length_cm": i.analysis.leg_length_cm,
        "frequency_hz": i.analysis.frequency_hz,
        "loess_span_points": i.analysis.span_points,
        "gaps_interpolated": i.track.gaps,
        "frames_trimmed": [i.track.trimmed.0, i.track.trimmed.1],
    })
}

/// Table 1 in the paper's layout (Markdown): bold mean, sd in parentheses.
pub fn table_markdown(inds: &[Individual]) -> String {
    let mut s =
        String::from("| Skate | v_m | phi | alpha_p | slip/step |\n|---|---|---|---|---|\n");
    for i in inds {
        let t = &i.analysis.table;
        s += &format!(
            "| {} | **{:.2}** ({:.2}) | **{:.0}°** ({:.0}°) | **{:.2}** ({:.2}) | **{:.3}** ({:.3}) |\n",
            i.name, t.v_m.mean, t.v_m.sd, t.phi.mean, t.phi.sd, t.alpha_p.mean, t.alpha_p.sd, t.slip_per_step.mean, t.slip_per_step.sd
        );
    }
    s
}

/// Writes the tables, per-individual data and figures under `dir`.
pub fn write_outputs(inds: &[Individual], dir: &Path) -> Result<Written> {
    let mut w = Written::default();
    let rows: Vec<TableCsv> = inds
        .iter()
        .map(|i| {
            let t = &i.analysis.table;
            TableCsv {
                individual: &i.name,
                file: &i.track.file,
                v_m_mean: t.v_m.mean,
                v_m_sd: t.v_m.sd,
                phi_deg_mean: t.phi.mean,
                phi_deg_sd: t.phi.sd,
                alpha_p_rad_mean: t.alpha_p.mean,
                alpha_p_rad_sd: t.alpha_p.sd,
                slip_per_step_mean: t.slip_per_step.mean,
                slip_per_step_sd: t.slip_per_step.sd,
                steps_used: i.analysis.used_steps,
                v_star: i.analysis.v_star,
            }
        })
        .collect();
    let p = dir.join("table1.csv");
    write_csv(&p, rows)?;
    w.push(p);
    let p = dir.join("table1.md");
    write_text(&p, &table_markdown(inds))?;
    w.push(p);
    let p = dir.join("summary.json");
    write_json(&p, &inds.iter().map(individual_json).collect::<Vec<_>>())?;
    w.push(p);
    for i in inds {
        let d = dir.join(&i.name);
        let a = &i.analysis;
        let s = &a.series;
        let p = d.join("series.csv");
        write_csv(
            &p,
            (0..s.time.len()).map(|k| SeriesCsv {
                tau: s.time[k],
                x: s.x[k],
                y: s.y[k],
                speed: s.speed[k],
                alpha_left_rad: s.alpha_left[k],
                alpha_right_rad: s.alpha_right[k],
            }),
        )?;
        w.push(p);
        let p = d.join("steps.csv");
        write_csv(
            &p,
            a.steps.iter().enumerate().map(|(k, st)| StepCsv {
                leg: if st.leg == Leg::Left { "left" } else { "right" },
                touchdown_tau: st.touchdown,
                liftoff_tau: st.liftoff,
                footfall_x: st.footfall[0],
                footfall_y: st.footfall[1],
                slip: st.slip,
                mean_speed: st.mean_speed,
                min_speed: st.min_speed,
                in_statistics: k >= a.steady_start && k < a.steady_start + a.used_steps,
            }),
        )?;
        w.push(p);
        save_figure(
            &mut w,
            &PathFigure::new(&i.name, a),
            &d.join("fig1c"),
            (1000, 380),
        )?;
        save_figure(
            &mut w,
            &AngleFigure::new(&i.name, a),
            &d.join("fig1d"),
            benthic_figures::style::SIZE,
        )?;
    }
    Ok(w)
}

/// The committed synthetic dataset (or, if it is not there, a fresh copy written under `out`).
fn synthetic_dir(out: &Path) -> Result<(PathBuf, bool)> {
    let committed = crate::repository_data("synthetic");
    if committed.join("truth.json").exists() {
        return Ok((committed, true));
    }
    let d = out.join("kinematics/synthetic-data");
    for (name, text) in synth::dataset() {
        write_text(&d.join(name), &text)?;
    }
    Ok((d, false))
}

/// `benthic reproduce`: the pipeline on the synthetic dataset, recovered values beside the true
/// One row of the recovery table: label, true value, how to read the recovered value.
type RecoveryRow<'a> = (&'a str, f64, Box<dyn Fn(&Analysis) -> String>);

/// ones and the paper's Table 1.
pub fn entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let _ = quick; // the whole run takes well under a second
    let (data, committed) = synthetic_dir(out)?;
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("truth.json"))?)?;
    let rig = synth::Rig::default();
    let dir = out.join("kinematics");
    let mut written = Written::default();
    let mut by_format = Vec::new();
    for fmt in ["plain", "kinovea", "dlc"] {
        let files: Vec<PathBuf> = (1..=3)
            .map(|k| data.join(format!("skate{k}_{fmt}.csv")))
            .collect();
        let mut a = KinematicsSettings::for_files(files);
        if fmt == "dlc" {
            a.px_per_cm = Some(rig.px_per_cm);
            a.fps = Some(rig.fps);
        }
        let inds = benthic_tasks::kinematics::run(&a)?.individuals;
        if fmt == "plain" {
            written.extend(write_outputs(&inds, &dir)?.0);
        }
        by_format.push((fmt, inds));
    }
    let truths = truth["individuals"].as_array().cloned().unwrap_or_default();
    let mut body = String::from(
        "Recovered from the synthetic dataset (plain CSV) by the default pipeline (LOESS span 10 %, 10 steady steps), beside the true values of the simulation:\n\n| individual | quantity | true | recovered (plain) | kinovea | dlc |\n|---|---|---|---|---|---|\n",
    );
    for (k, t) in truths.iter().enumerate() {
        let name = format!("skate{}", k + 1);
        let get = |fmt: usize| &by_format[fmt].1[k].analysis;
        let f = |v: f64| format!("{v:.4}");
        let rows: [RecoveryRow; 5] = [
            (
                "v_m (mean speed, ω L)",
                t["v_m"].as_f64().unwrap_or(f64::NAN),
                Box::new(|a: &Analysis| format!("{:.4} ({:.3})", a.table.v_m.mean, a.table.v_m.sd)),
            ),
            (
                "v* (lowest speed)",
                t["v_min"].as_f64().unwrap_or(f64::NAN),
                Box::new(|a: &Analysis| format!("{:.4}", a.v_star)),
            ),
            (
                "phi (deg)",
                t["phi_deg"].as_f64().unwrap_or(f64::NAN),
                Box::new(|a: &Analysis| format!("{:.2} ({:.2})", a.table.phi.mean, a.table.phi.sd)),
            ),
            (
                "alpha_p (rad)",
                t["alpha_p"].as_f64().unwrap_or(f64::NAN),
                Box::new(|a: &Analysis| {
                    format!("{:.4} ({:.4})", a.table.alpha_p.mean, a.table.alpha_p.sd)
                }),
            ),
            (
                "slip/step (L)",
                t["slip_per_step"].as_f64().unwrap_or(f64::NAN),
                Box::new(|a: &Analysis| {
                    format!(
                        "{:.4} ({:.4})",
                        a.table.slip_per_step.mean, a.table.slip_per_step.sd
                    )
                }),
            ),
        ];
        for (q, tv, g) in rows.iter() {
            body += &format!(
                "| {name} | {q} | {} | {} | {} | {} |\n",
                f(*tv),
                g(get(0)),
                g(get(1)),
                g(get(2))
            );
        }
    }
    body += "\nThe true v_m is the mean of the unsmoothed centre-of-mass speed; the pipeline's is the speed of the LOESS-smoothed pelvis path, which with a span of 10 % of the points (about two stances here) smooths away much of the lateral undulation, so it reads lower; `--span 5` (points) recovers the true value to a fraction of a percent (tested). v* (the mean of the per-step speed minima) reads low with either span: the minima sit at the impacts, where the velocity turns abruptly and a finite difference across the corner is shorter than the speed on either side; it is the paper's 'approximate lower speed bound', not the post-impact speed of the model. Slip is biased up by about the tracking noise (0.3 px = 0.0065 L), visible for skate3 whose true slip is smallest.\n\n";
    body += &format!(
        "Recovered Table 1 (synthetic individuals), in the paper's layout:\n\n{}\n",
        table_markdown(&by_format[0].1)
    );
    body += &format!(
        "The paper's Table 1 (three little skates), for reference:\n\n{}\n",
        crate::paper::table1_markdown()
    );
    body += &format!(
        "Dataset: {} ({}), generated by `benthic kinematics --synth DIR` from alpha0, gamma and slip in `truth.json`, with {} px tracking noise, {} px/cm, {} fps.",
        if committed { "data/synthetic/" } else { "kinematics/synthetic-data/" },
        if committed { "the committed copy" } else { "regenerated" },
        synth::default_individuals()[0].noise_px,
        rig.px_per_cm,
        rig.fps
    );
    let p = dir.join("recovery.md");
    write_text(&p, &body)?;
    written.push(p);
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let images: Vec<PathBuf> = written
        .0
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .map(|p| rel(p))
        .collect();
    // The tables first, then each skate's time series and steps (the data of Fig. 1C-D).
    let (tables, series): (Vec<PathBuf>, Vec<PathBuf>) = crate::paper::data_files(out, &written)
        .into_iter()
        .partition(|p| p.parent() == Some(Path::new("kinematics")));
    let data = [tables, series].concat();
    Ok(vec![Entry {
        title: "Fig. 1C-D and Table 1: kinematics pipeline on synthetic skates".into(),
        paper: crate::paper::caption("fig1cd-table1").into(),
        images,
        body,
        data,
    }])
}
