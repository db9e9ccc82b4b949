//! `benthic reproduce`: every paper item of the registry ([`crate::paper::ITEMS`]) made into one
//! folder, with `index.md` and `index.html` showing each beside the paper's caption.

use crate::bifurcation::special_points_json;
use crate::paper::{data_files, Entry};
use crate::{Result, Written};
use benthic_analysis::continuation::BranchEnd;
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::diagram::Diagram;
use benthic_analysis::fixed_points::{fixed_points, SearchOptions};
use benthic_figures::bifurcation::DiagramFigure;
use benthic_io::{write_csv, write_json, write_text};
use benthic_model::map::{zero_cost_gaits, StepMap};
use benthic_tasks::bifurcation::BifurcationSettings;
use benthic_tasks::simulate::SimulateSettings;
use benthic_tasks::TaskError;
use serde_json::json;
use std::path::{Path, PathBuf};

fn rel(out: &Path, files: &Written) -> (Vec<PathBuf>, Vec<PathBuf>) {
    let images = files
        .0
        .iter()
        .filter(|f| matches!(f.extension().and_then(|e| e.to_str()), Some("png" | "gif")))
        .map(|f| f.strip_prefix(out).unwrap_or(f).to_path_buf())
        .collect();
    (images, data_files(out, files))
}

fn special(d: &Diagram, kind: SpecialKind, period: usize) -> Vec<(f64, f64)> {
    d.special_of(kind)
        .iter()
        .filter(|s| s.point.period == period)
        .map(|s| (s.point.param, s.point.v))
        .collect()
}

fn fig3(out: &Path, alpha0: f64, gamma_max: f64, folder: &str) -> Result<(Diagram, Written)> {
    let d = benthic_tasks::bifurcation::run(&BifurcationSettings::fig3(alpha0, gamma_max))?;
    let fig = DiagramFigure::new(&d, 3.0);
    let w = crate::bifurcation::write_outputs(&d, &out.join(folder), &fig)?;
    Ok((d, w))
}

/// The first special point of a kind and period, or an error naming it and the diagram.
fn first_special(
    d: &Diagram,
    kind: SpecialKind,
    period: usize,
    alpha0: &str,
) -> Result<(f64, f64)> {
    special(d, kind, period).first().copied().ok_or_else(|| {
        TaskError::Failed(format!(
            "the diagram at alpha0 = {alpha0} has no {} of period {period}",
            kind.label()
        ))
        .into()
    })
}

/// The table of the paper's numbers beside ours (Fig. 3 and the robot's diagram).
fn numbers_table(d225: &Diagram, d215: &Diagram) -> Result<String> {
    use SpecialKind::{Fold, PeriodDoubling, ZeroCostFold};
    let at225 = |kind, period| first_special(d225, kind, period, "2.25");
    let at215 = |kind, period| first_special(d215, kind, period, "2.15");
    let paper = crate::paper::paper;
    let mut t = String::from("| quantity | paper | benthic |\n|---|---|---|\n");
    let (g, v) = at225(Fold, 1)?;
    t += &format!(
        "| lower fold (end of bistability), alpha0 = 2.25 | gamma ~ {} | gamma = {g:.12}, v* = {v:.10} |\n",
        paper("fold_gamma")
    );
    let (g, v) = at225(PeriodDoubling, 1)?;
    t += &format!(
        "| period doubling, alpha0 = 2.25 | gamma ~ {} | gamma = {g:.12}, v* = {v:.10} |\n",
        paper("period_doubling_gamma")
    );
    let (g, v) = at225(ZeroCostFold, 1)?;
    t += &format!(
        "| zero-cost gait (upper fold), alpha0 = 2.25 | gamma = 0, v* = 2 alpha0 - pi | gamma = {g:.1e}, v* = {v:.10} (exact {:.10}) |\n",
        2.0 * 2.25 - std::f64::consts::PI
    );
    let (g, v) = at225(PeriodDoubling, 2)?;
    t += &format!("| second period doubling (period 2 -> 4), alpha0 = 2.25 | not reported | gamma = {g:.12}, v = {v:.10} |\n");
    let (g, v) = at215(Fold, 1)?;
    t += &format!(
        "| lower fold, robot alpha0 = 2.15 | just below {} | gamma = {g:.12}, v* = {v:.10} |\n",
        paper("robot_fold_gamma")
    );
    let (g, v) = at215(PeriodDoubling, 1)?;
    t += &format!(
        "| period doubling, robot alpha0 = 2.15 | not reported | gamma = {g:.12}, v* = {v:.10} |\n"
    );
    Ok(t)
}

fn zero_cost_table() -> Result<String> {
    let mut t = String::from("| n | v* = 2 alpha0 - n pi | found by the fixed-point search | multiplier |\n|---|---|---|---|\n");
    let map = StepMap::ideal(2.25, 0.0)?;
    let fps = fixed_points(
        &map,
        SearchOptions {
            v_max: 12.0,
            ..Default::default()
        },
    );
    for (n, v) in zero_cost_gaits(2.25, 12.0) {
        let found = fps
            .iter()
            .find(|f| f.multiplicity == 2 && (f.v - v).abs() < 1e-6);
        match found {
            Some(f) => {
                t += &format!(
                    "| {n} | {v:.12} | {:.12} (double root) | {:.9} |\n",
                    f.v, f.multiplier
                )
            }
            None => t += &format!("| {n} | {v:.12} | not found | |\n"),
        }
    }
    Ok(t)
}

/// Writes `index.md` and `index.html`.
pub fn write_index(out: &Path, entries: &[Entry]) -> Result<Vec<PathBuf>> {
    let mut md = String::from("# benthic: reproduced figures and tables\n\nEach entry shows what `benthic reproduce` made, beside the paper's caption or claim.\n\n");
    let mut html = String::from("<!doctype html><html><head><meta charset=\"utf-8\"><title>benthic reproduce</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:0 1em}img{max-width:100%;border:1px solid #ccc}blockquote{color:#444;border-left:3px solid #aaa;padding-left:1em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:3px 8px}.sheet{display:grid;grid-template-columns:repeat(auto-fill,minmax(200px,1fr));gap:12px}.sheet a{text-decoration:none;color:#222;font-size:13px}.sheet img{width:100%;height:150px;object-fit:contain;background:#fff}</style></head><body><h1>benthic: reproduced figures and tables</h1>\n");
    // The contact sheet: every image at a glance, each a link to its entry.
    html += "<h2>Contact sheet</h2><div class=\"sheet\">\n";
    for (k, e) in entries.iter().enumerate() {
        for i in &e.images {
            html += &format!(
                "<a href=\"#e{k}\"><img src=\"{0}\" alt=\"{1}\" loading=\"lazy\"><br>{1}<br><code>{0}</code></a>\n",
                i.display(),
                html_escape(&e.title)
            );
        }
    }
    html += "</div>\n";
    for (k, e) in entries.iter().enumerate() {
        md += &format!("## {}\n\n> {}\n\n", e.title, e.paper);
        html += &format!(
            "<h2 id=\"e{k}\">{}</h2><blockquote>{}</blockquote>\n",
            html_escape(&e.title),
            html_escape(&e.paper)
        );
        for i in &e.images {
            md += &format!("![{}]({})\n\n", e.title, i.display());
            html += &format!("<p><img src=\"{}\" alt=\"{}\"></p>\n", i.display(), e.title);
        }
        if !e.body.is_empty() {
            md += &format!("{}\n\n", e.body);
            html += &format!("{}\n", markdown_table_to_html(&e.body));
        }
        if !e.data.is_empty() {
            let list: Vec<String> = e
                .data
                .iter()
                .map(|d| format!("[`{0}`]({0})", d.display()))
                .collect();
            md += &format!("Data: {}\n\n", list.join(", "));
            let list: Vec<String> = e
                .data
                .iter()
                .map(|d| format!("<a href=\"{0}\"><code>{0}</code></a>", d.display()))
                .collect();
            html += &format!("<p>Data: {}</p>\n", list.join(", "));
        }
    }
    md += "## Not reproduced\n\n";
    html += "<h2>Not reproduced</h2><ul>\n";
    for (item, why) in crate::paper::NOT_MADE {
        md += &format!("- **{item}**: {why}\n");
        html += &format!(
            "<li><b>{}</b>: {}</li>\n",
            html_escape(item),
            html_escape(why)
        );
    }
    md += "\n";
    html += "</ul>\n</body></html>\n";
    let (a, b) = (out.join("index.md"), out.join("index.html"));
    write_text(&a, &md)?;
    write_text(&b, &html)?;
    Ok(vec![a, b])
}

/// Escapes text for HTML.
fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Renders Markdown tables as HTML tables and other lines as paragraphs.
fn markdown_table_to_html(md: &str) -> String {
    let mut out = String::new();
    let mut in_table = false;
    for line in md.lines() {
        let l = line.trim();
        if l.starts_with('|') {
            if l.contains("---") {
                continue;
            }
            if !in_table {
                out += "<table>";
                in_table = true;
            }
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            out += "<tr>";
            for c in cells {
                out += &format!("<td>{c}</td>");
            }
            out += "</tr>";
        } else {
            if in_table {
                out += "</table>\n";
                in_table = false;
            }
            if !l.is_empty() {
                out += &format!("<p>{l}</p>\n");
            }
        }
    }
    if in_table {
        out += "</table>\n";
    }
    out
}

fn sim_settings(gamma: f64, v0: f64, steps: usize) -> SimulateSettings {
    SimulateSettings {
        alpha0: 2.25,
        gamma,
        v0,
        steps,
        ..SimulateSettings::default()
    }
}

/// The fast gait at `(alpha0, gamma)`: the fastest stable fixed point of the walking family.
fn fast_gait(alpha0: f64, gamma: f64) -> Result<f64> {
    fixed_points(&StepMap::ideal(alpha0, gamma)?, SearchOptions::default())
        .iter()
        .filter(|f| f.family == 1 && f.stability.is_stable())
        .map(|f| f.v)
        .max_by(f64::total_cmp)
        .ok_or_else(|| {
            TaskError::Failed(format!(
                "no stable walking gait at alpha0 = {alpha0}, gamma = {gamma}"
            ))
            .into()
        })
}

/// The simulator's entries: the fast gait (path, leg angles, energy, animation), Fig. 2B
/// snapshots, and the two coexisting gaits at one bistable torque.
pub fn simulation_entries(out: &Path, _quick: bool) -> Result<Vec<Entry>> {
    use crate::simulate::write_outputs;
    use benthic_figures::simulate::{ImpactFigure, SnapshotFigure, TrajectoryFigure};
    use benthic_tasks::simulate::run as simulate;
    let gamma = 0.1;
    let v_fast = fast_gait(2.25, gamma)?;
    let dir = out.join("simulate-fast-gait");
    let fast = simulate(&sim_settings(gamma, v_fast, 20))?;
    let w = write_outputs(&fast, &dir, true)?;
    let (images, data) = rel(out, &w);
    let m = &fast.metrics;
    let body = format!(
        "| metric (nondimensional) | value |\n|---|---|\n| mean speed v_m | {:.4} |\n| phase difference phi | {:.1} deg |\n| peak leg angle alpha_p | {:.4} rad |\n| step length | {:.4} L |\n| lateral undulation | {:.4} L |\n| cost of transport | {:.4} |\n",
        m.mean_speed.mean, m.phase_deg.mean, m.peak_angle.mean, m.step_length.mean, m.lateral_amplitude, m.cost_of_transport.unwrap_or(f64::NAN)
    );
    let snap = SnapshotFigure {
        sim: &fast,
        frames: vec![200, 220, 240],
        title: "fast gait".into(),
    };
    let snaps = benthic_figures::save(
        &benthic_figures::Sized(&snap, (1200, 560)),
        &out.join("fig2b/snapshots"),
    )?;
    let impact = benthic_figures::save(&ImpactFigure::of(&fast, 10)?, &out.join("fig2a/impact"))?;
    // Two coexisting gaits at gamma = 0.1: from rest, and from a flying start.
    let rest = simulate(&sim_settings(gamma, 0.0, 30))?;
    let flying = simulate(&sim_settings(gamma, 2.4, 30))?;
    let mut fig = TrajectoryFigure::of(
        &rest,
        "Two coexisting gaits at γ = 0.1, α₀ = 2.25, 30 steps each",
    );
    let f2 = TrajectoryFigure::of(&flying, "");
    let end = |s: &benthic_tasks::simulate::Simulation| {
        let l = s.length_unit;
        (
            s.walker
                .stances
                .last()
                .map_or(0.0, |st| st.w_start / s.speed_unit),
            s.samples.last().map_or(0.0, |q| q.y / l),
        )
    };
    let (v, y) = end(&rest);
    fig.paths[0].0 = format!(
        "from rest: the slow gait, v* → {}, {} L in 30 steps",
        benthic_figures::style::num(v, 3),
        benthic_figures::style::num(y, 1)
    );
    let (v, y) = end(&flying);
    fig.paths.push((
        format!(
            "flying start v₀ = 2.4: the fast gait, v* → {}, {} L in 30 steps",
            benthic_figures::style::num(v, 3),
            benthic_figures::style::num(y, 1)
        ),
        f2.paths[0].1.clone(),
    ));
    fig.feet.push(f2.feet[0].clone());
    let bist = benthic_figures::save(&fig, &out.join("fig-bistable/coexisting_gaits"))?;
    let rel1 = |v: Vec<PathBuf>| -> Vec<PathBuf> {
        v.into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
            .map(|p| p.strip_prefix(out).unwrap_or(&p).to_path_buf())
            .collect()
    };
    Ok(vec![
        Entry {
            title: "Fig. 1C / 1D (model): the fast gait at gamma = 0.1, alpha0 = 2.25".into(),
            paper: crate::paper::caption("fig1cd-model").into(),
            images,
            body,
            data,
        },
        Entry {
            title: "Fig. 2A: the impact at a leg transition".into(),
            paper: crate::paper::caption("fig2a").into(),
            images: rel1(impact),
            body: "The fast gait's tenth transition (gamma = 0.1, alpha0 = 2.25): the pre-impact velocity v- of the body is projected onto the line perpendicular to the new stance leg (dashed grey), giving v+; the velocity along the new leg is lost in the impact. Velocities in units of omega L, drawn from the body's centre; positions in L.".into(),
            data: vec![],
        },
        Entry {
            title: "Fig. 2B: the model at three subsequent times".into(),
            paper: crate::paper::caption("fig2b").into(),
            images: rel1(snaps),
            body: "Stance leg solid (left blue, right orange), swing leg dashed, contact point filled, earlier footfalls as open circles, grey: path so far. The first panel names the model's quantities as the paper's sketch does: point mass m with inertia I, leg length L, contact point c, placement angle ±α₀ and torque T.".into(),
            data: vec![],
        },
        Entry {
            title: "Bistability: two coexisting gaits at gamma = 0.1".into(),
            paper: crate::paper::caption("bistability").into(),
            images: rel1(bist),
            body: "The same torque and placement angle, two starts: from rest the walker settles on the slow gait, from a flying start on the fast one. Each panel has its own range, at equal scales in x and y.".into(),
            data: vec![],
        },
    ])
}

#[derive(serde::Serialize)]
struct ZeroCost {
    n: i64,
    v: f64,
}

/// Fig. 3 at alpha0 = 2.25 and at the robot's 2.15, the paper's numbers beside ours, and the
/// zero-cost gaits.
pub fn fig3_entries(out: &Path, _quick: bool) -> Result<Vec<Entry>> {
    let (d225, w225) = fig3(out, 2.25, 1.2, "fig3")?;
    let (d215, w215) = fig3(out, 2.15, 1.2, "fig3-robot-alpha0-2.15")?;
    let table = numbers_table(&d225, &d215)?;
    write_text(&out.join("fig3/numbers.md"), &table)?;
    write_json(
        &out.join("fig3/special_points.json"),
        &json!({"alpha0_2.25": special_points_json(&d225), "alpha0_2.15": special_points_json(&d215)}),
    )?;
    let zc = zero_cost_table()?;
    let rows: Vec<(i64, f64)> = zero_cost_gaits(2.25, 12.0);
    write_csv(
        &out.join("fig3/zero_cost_gaits.csv"),
        rows.iter().map(|&(n, v)| ZeroCost { n, v }),
    )?;
    let (i1, d1) = rel(out, &w225);
    let (i2, d2) = rel(out, &w215);
    Ok(vec![
        Entry {
            title: "Fig. 3: bifurcation diagram, alpha0 = 2.25".into(),
            paper: crate::paper::caption("fig3").into(),
            images: i1,
            body: table,
            data: [
                d1,
                vec!["fig3/numbers.md".into(), "fig3/special_points.json".into()],
            ]
            .concat(),
        },
        Entry {
            title: "Zero-cost gaits at gamma = 0 (alpha0 = 2.25)".into(),
            paper: crate::paper::caption("zero-cost").into(),
            images: vec![],
            body: zc,
            data: vec!["fig3/zero_cost_gaits.csv".into()],
        },
        Entry {
            title: "Bifurcation diagram at the robot's alpha0 = 2.15".into(),
            paper: crate::paper::caption("fig3-robot").into(),
            images: i2,
            // fig3() searches the default speed range.
            body: robot_alpha0_note(&d215, BifurcationSettings::default().v_max)?,
            data: d2,
        },
    ])
}

/// The note under the diagram at the robot's alpha0: where its folds moved, and the fragments of
/// unstable period-1 families that enter the searched speeds from above.
fn robot_alpha0_note(d: &Diagram, v_max: f64) -> Result<String> {
    let (g_fold, _) = first_special(d, SpecialKind::Fold, 1, "2.15")?;
    let (_, v_zero) = first_special(d, SpecialKind::ZeroCostFold, 1, "2.15")?;
    let mut note = format!(
        "The same branches as at alpha0 = 2.25, shifted: the lower fold moves to gamma = {g_fold:.3} (paper: just below {}) and the zero-cost gait to v* = 2 alpha0 - pi = {v_zero:.3}.",
        crate::paper::paper("robot_fold_gamma")
    );
    // A period-1 branch without special points that leaves through the top of the speed range
    // and is unstable everywhere: a second family, apart from the branches below.
    for b in &d.branches {
        let unstable = b.points.iter().all(|p| !p.stability.is_stable());
        let from_above = b.ends.0 == BranchEnd::SpeedBound || b.ends.1 == BranchEnd::SpeedBound;
        if b.period != 1 || !b.special_points.is_empty() || !unstable || !from_above {
            continue;
        }
        let range = |f: &dyn Fn(&benthic_analysis::continuation::BranchPoint) -> f64| {
            b.points
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                })
        };
        let (g0, g1) = range(&|p| p.param);
        let (v0, v1) = range(&|p| p.orbit[0]);
        note += &format!(
            " The dashed fragment at gamma in [{g0:.2}, {g1:.2}], v in [{v0:.2}, {v1:.2}] is a second period-1 family of unstable fixed points that enters the searched speeds (v <= {}) from above; it does not meet the branches below and continues beyond the plotted range.",
            benthic_model::show(v_max)
        );
    }
    Ok(note)
}

/// What `benthic reproduce` makes.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReproduceSettings {
    /// Output folder.
    pub out: PathBuf,
    /// Shorter runs where a job is long (learning: 200 episodes; the study: 20 a run).
    pub quick: bool,
    /// Only these registry items (ids of [`crate::paper::ITEMS`]); none: all of them.
    pub only: Option<Vec<String>>,
}

impl Default for ReproduceSettings {
    fn default() -> Self {
        ReproduceSettings {
            out: PathBuf::from("out"),
            quick: false,
            only: None,
        }
    }
}

impl ReproduceSettings {
    /// Checks the item ids and returns the items to make, in the paper's order.
    pub fn items(&self) -> Result<Vec<&'static crate::paper::PaperItem>> {
        let all = crate::paper::ITEMS;
        let Some(only) = &self.only else {
            return Ok(all.iter().collect());
        };
        for id in only {
            if !all.iter().any(|i| i.id == id) {
                return Err(benthic_tasks::input(format!(
                    "invalid item {id:?}: expected one of {}",
                    all.iter().map(|i| i.id).collect::<Vec<_>>().join(", ")
                ))
                .into());
            }
        }
        Ok(all
            .iter()
            .filter(|i| only.iter().any(|o| o == i.id))
            .collect())
    }

    /// Every item, for `reproduce --list`, which makes nothing: settings other than the defaults
    /// (a folder, `quick`, `only`) would be ignored, so they are refused by name.
    pub fn listed(&self) -> Result<Vec<&'static crate::paper::PaperItem>> {
        let d = ReproduceSettings::default();
        for (name, given) in [
            ("out", self.out != d.out),
            ("quick", self.quick != d.quick),
            ("only", self.only.is_some()),
        ] {
            if given {
                return Err(benthic_tasks::input(format!(
                    "the list makes nothing, so it takes no {name}: leave {name} out, or make the items without the list"
                ))
                .into());
            }
        }
        self.items()
    }
}

/// The index entries made, and the index files.
pub struct ReproduceResult {
    /// Every entry, in order.
    pub entries: Vec<Entry>,
    /// `index.md` and `index.html`.
    pub index: Vec<PathBuf>,
}

/// Makes every item asked for into `out` and writes the index, reporting one unit per item.
///
/// A stop request (`benthic_rl::interrupt`: SIGINT or SIGTERM in the CLI, Ctrl-C in Python) is
/// honoured between items, and inside the learning items after their current episode: the run
/// returns [`ReportError::Interrupted`] (or the learning run's own interruption) with the finished
/// items' files in place.
pub fn run(
    s: &ReproduceSettings,
    progress: &dyn benthic_tasks::Progress,
) -> Result<ReproduceResult> {
    let items = s.items()?;
    std::fs::create_dir_all(&s.out).map_err(|e| benthic_io::IoError::Write {
        path: s.out.clone(),
        reason: e,
    })?;
    let n = items.len() as u64;
    let mut entries = Vec::new();
    for (k, item) in items.iter().enumerate() {
        progress.update(k as u64, n, item.title);
        // After the report, so that a stop its receiver asks for (a Python callback that
        // raises) is honoured before the item is made.
        if benthic_rl::interrupt::stop_requested() {
            return Err(crate::ReportError::Interrupted {
                done: k,
                total: items.len(),
                out: s.out.display().to_string(),
            });
        }
        entries.extend((item.make)(&s.out, s.quick)?);
    }
    progress.update(n, n, "done");
    let index = write_index(&s.out, &entries)?;
    Ok(ReproduceResult { entries, index })
}
