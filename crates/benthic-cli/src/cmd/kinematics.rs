//! `benthic kinematics`: tracked pelvis, mouth and leg tips (Kinovea, DeepLabCut or plain CSV) to
//! Table 1 and Fig. 1C-D of the paper, and the synthetic test dataset.

use super::input_error;
use crate::files::{print_json, write_csv, write_json, write_text, ReportWritten, Written};
use crate::plot::{self, perr, Figure, ACCENT, MUTED, STABLE, UNSTABLE};
use anyhow::Result;
use benthic_kinematics::reduce::Analysis;
use benthic_kinematics::synth;
use benthic_kinematics::track::{BodyParts, Format, PrepareOptions, ReadOptions, Track, View};
use benthic_kinematics::{process_file, AnalysisOptions};
use benthic_model::engine::Leg;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Reduces tracked points of walking animals to Table 1 (mean and sd per individual) and Fig. 1C-D.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic kinematics data/synthetic/skate1_plain.csv data/synthetic/skate2_plain.csv data/synthetic/skate3_plain.csv --out out/kinematics\n  benthic kinematics data/synthetic/skate1_dlc.csv --px-per-cm 40 --fps 27.5 --json\n  benthic kinematics my_skate.csv --format kinovea --parts hip,snout,lfin,rfin --view ventral\n  benthic kinematics --synth data/synthetic   (regenerate the synthetic dataset)"
)]
pub struct Args {
    /// Tracked files, one individual each.
    pub files: Vec<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/kinematics")]
    pub out: PathBuf,
    /// Print the per-individual results as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// File format (auto: detect from the header).
    #[arg(long, value_enum, default_value_t = FormatArg::Auto)]
    pub format: FormatArg,
    /// Pixels per centimetre (files in pixels that do not carry it: DeepLabCut, Kinovea uncalibrated).
    #[arg(long)]
    pub px_per_cm: Option<f64>,
    /// Frames per second (files that number frames instead of giving times: DeepLabCut).
    #[arg(long)]
    pub fps: Option<f64>,
    /// Leg length L (cm) for nondimensional lengths [default: the file's, else 1.15].
    #[arg(long)]
    pub leg_length_cm: Option<f64>,
    /// Leg-switching frequency omega (Hz) for nondimensional time [default: the file's, else 1.1].
    #[arg(long)]
    pub frequency_hz: Option<f64>,
    /// Body-part names: pelvis, mouth, left leg tip, right leg tip.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "pelvis,mouth,left_foot,right_foot"
    )]
    pub parts: Vec<String>,
    /// LOESS span for the pelvis: a fraction of the points (< 1) or a number of points.
    #[arg(long, default_value_t = 0.1)]
    pub span: f64,
    /// Steady steps in the statistics.
    #[arg(long, default_value_t = 10)]
    pub steps: usize,
    /// Longest run of missing frames that is interpolated.
    #[arg(long, default_value_t = 5)]
    pub max_gap: usize,
    /// DeepLabCut likelihood below which a point is missing.
    #[arg(long, default_value_t = 0.6)]
    pub pcutoff: f64,
    /// Direction of the y axis in the file (auto: DeepLabCut down, others up or as the file says).
    #[arg(long, value_enum, default_value_t = YAxisArg::Auto)]
    pub y_axis: YAxisArg,
    /// Camera view (a ventral view is mirrored).
    #[arg(long, value_enum, default_value_t = ViewArg::Dorsal)]
    pub view: ViewArg,
    /// A leg tip is on the ground while its speed is below this fraction of the median pelvis speed.
    #[arg(long, default_value_t = 0.3)]
    pub stance_threshold: f64,
    /// Per-step speeds within this fraction of the final speed count as steady.
    #[arg(long, default_value_t = 0.02)]
    pub steady_tolerance: f64,
    /// Write the synthetic dataset (all formats and truth.json) to DIR and exit.
    #[arg(long, value_name = "DIR")]
    pub synth: Option<PathBuf>,
}

/// `--format` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum FormatArg {
    /// Detect from the header.
    Auto,
    /// Kinovea's CSV trajectory export.
    Kinovea,
    /// DeepLabCut's CSV.
    Dlc,
    /// The plain CSV (see the crate docs).
    Plain,
}

/// `--y-axis` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum YAxisArg {
    /// The format's convention.
    Auto,
    /// y grows upward.
    Up,
    /// y grows downward (image rows).
    Down,
}

/// `--view` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum ViewArg {
    /// From above.
    Dorsal,
    /// From below.
    Ventral,
}

impl Args {
    /// Default arguments for the given files (used by `reproduce`).
    pub fn for_files(files: Vec<PathBuf>, out: PathBuf) -> Self {
        Args {
            files,
            out,
            json: false,
            format: FormatArg::Auto,
            px_per_cm: None,
            fps: None,
            leg_length_cm: None,
            frequency_hz: None,
            parts: vec![
                "pelvis".into(),
                "mouth".into(),
                "left_foot".into(),
                "right_foot".into(),
            ],
            span: 0.1,
            steps: 10,
            max_gap: 5,
            pcutoff: 0.6,
            y_axis: YAxisArg::Auto,
            view: ViewArg::Dorsal,
            stance_threshold: 0.3,
            steady_tolerance: 0.02,
            synth: None,
        }
    }

    fn options(&self) -> Result<(Option<Format>, ReadOptions, PrepareOptions, AnalysisOptions)> {
        if self.parts.len() != 4 || self.parts.iter().any(|p| p.trim().is_empty()) {
            return Err(input_error(format!(
                "invalid parts = {:?}: expected four comma-separated names (pelvis, mouth, left leg tip, right leg tip)",
                self.parts.join(",")
            )));
        }
        for (name, v) in [("px-per-cm", self.px_per_cm), ("fps", self.fps)] {
            if let Some(v) = v {
                if !(v.is_finite() && v > 0.0) {
                    return Err(input_error(format!(
                        "invalid {name} = {v}: expected a finite number > 0"
                    )));
                }
            }
        }
        if !(0.0..=1.0).contains(&self.pcutoff) {
            return Err(input_error(format!(
                "invalid pcutoff = {}: expected a likelihood in [0, 1]",
                self.pcutoff
            )));
        }
        let format = match self.format {
            FormatArg::Auto => None,
            FormatArg::Kinovea => Some(Format::Kinovea),
            FormatArg::Dlc => Some(Format::Dlc),
            FormatArg::Plain => Some(Format::Plain),
        };
        let prep = PrepareOptions {
            parts: BodyParts {
                pelvis: self.parts[0].trim().into(),
                mouth: self.parts[1].trim().into(),
                left_foot: self.parts[2].trim().into(),
                right_foot: self.parts[3].trim().into(),
            },
            px_per_cm: self.px_per_cm,
            fps: self.fps,
            y_down: match self.y_axis {
                YAxisArg::Auto => None,
                YAxisArg::Up => Some(false),
                YAxisArg::Down => Some(true),
            },
            view: match self.view {
                ViewArg::Dorsal => View::Dorsal,
                ViewArg::Ventral => View::Ventral,
            },
            max_gap: self.max_gap,
            ..PrepareOptions::default()
        };
        let an = AnalysisOptions {
            leg_length_cm: self.leg_length_cm,
            frequency_hz: self.frequency_hz,
            span: self.span,
            steps: self.steps,
            stance_threshold: self.stance_threshold,
            steady_tolerance: self.steady_tolerance,
            ..AnalysisOptions::default()
        };
        an.validate()?;
        Ok((
            format,
            ReadOptions {
                pcutoff: self.pcutoff,
            },
            prep,
            an,
        ))
    }
}

/// One individual's result.
pub struct Individual {
    /// Name (the file stem).
    pub name: String,
    /// The prepared track.
    pub track: Track,
    /// The reduction.
    pub analysis: Analysis,
}

/// Reads and reduces every file.
pub fn compute(a: &Args) -> Result<Vec<Individual>> {
    let (format, read, prep, an) = a.options()?;
    if a.files.is_empty() {
        return Err(input_error(
            "no input files: give one or more tracked CSV files (or --synth DIR)",
        ));
    }
    let mut out = Vec::new();
    let mut names = std::collections::HashSet::new();
    for f in &a.files {
        let (track, analysis) = process_file(f, format, &read, &prep, &an)?;
        let mut name = f
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "track".into());
        while !names.insert(name.clone()) {
            name.push('_');
        }
        for g in &track.gaps {
            eprintln!(
                "{}: interpolated {} missing frame(s) of {} between rows {} and {}",
                track.file, g.frames, g.part, g.after_row, g.before_row
            );
        }
        if track.trimmed != (0, 0) {
            eprintln!(
                "{}: trimmed {} frame(s) at the start and {} at the end (a point missing)",
                track.file, track.trimmed.0, track.trimmed.1
            );
        }
        if analysis.used_steps < a.steps {
            eprintln!(
                "{}: only {} steady step(s) found, statistics over those (asked for {})",
                track.file, analysis.used_steps, a.steps
            );
        }
        out.push(Individual {
            name,
            track,
            analysis,
        });
    }
    Ok(out)
}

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
        w.extend(plot::save(
            &PathFigure::new(&i.name, a),
            &d.join("fig1c"),
            (1000, 380),
        )?);
        w.extend(plot::save(
            &AngleFigure::new(&i.name, a),
            &d.join("fig1d"),
            plot::SIZE,
        )?);
    }
    Ok(w)
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    if let Some(dir) = &a.synth {
        let mut w = Written::default();
        for (name, text) in synth::dataset() {
            let p = dir.join(name);
            write_text(&p, &text)?;
            w.push(p);
        }
        w.report();
        return Ok(());
    }
    let inds = compute(a)?;
    let w = write_outputs(&inds, &a.out)?;
    if a.json {
        print_json(&inds.iter().map(individual_json).collect::<Vec<_>>())?;
    } else {
        print!("{}", table_markdown(&inds));
    }
    w.report();
    Ok(())
}

/// Fig. 1C: the smoothed pelvis path with the footfalls, nondimensional, travel to the right.
struct PathFigure {
    title: String,
    path: Vec<(f64, f64)>,
    left: Vec<(f64, f64)>,
    right: Vec<(f64, f64)>,
}

impl PathFigure {
    fn new(name: &str, a: &Analysis) -> Self {
        let s = &a.series;
        let n = s.x.len();
        let (x0, y0) = (s.x[0], s.y[0]);
        let ang = (s.y[n - 1] - y0).atan2(s.x[n - 1] - x0);
        let (sn, cs) = ang.sin_cos();
        // Rotate so the net travel runs along +x.
        let rot = |x: f64, y: f64| {
            let (dx, dy) = (x - x0, y - y0);
            (cs * dx + sn * dy, -sn * dx + cs * dy)
        };
        let path = (0..n).map(|k| rot(s.x[k], s.y[k])).collect();
        let pick = |leg: Leg| {
            a.steps
                .iter()
                .filter(|st| st.leg == leg)
                .map(|st| rot(st.footfall[0], st.footfall[1]))
                .collect()
        };
        PathFigure {
            title: format!("Fig. 1C ({name}): pelvis path and footfalls"),
            path,
            left: pick(Leg::Left),
            right: pick(Leg::Right),
        }
    }
}

impl Figure for PathFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
    where
        DB::ErrorType: 'static,
    {
        let all = self.path.iter().chain(&self.left).chain(&self.right);
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in all {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let xr = plot::padded(x0, x1, 0.03);
        // Equal scales: the plotting area is about 900 x 250 px.
        let half = 0.5 * (xr.end - xr.start) * 250.0 / 900.0;
        let ym = 0.5 * (y0 + y1);
        let yr = (ym - half.max(0.6 * (y1 - y0)))..(ym + half.max(0.6 * (y1 - y0)));
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(50)
            .y_label_area_size(60)
            .build_cartesian_2d(xr, yr)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("distance along the path / L")
            .y_desc("lateral / L")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(15))
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.path.iter().copied(),
                plot::line(STABLE, 2),
            ))
            .map_err(perr)?
            .label("pelvis")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2)));
        chart
            .draw_series(
                self.left
                    .iter()
                    .map(|&p| Circle::new(p, 6, ACCENT.stroke_width(2))),
            )
            .map_err(perr)?
            .label("left footfalls")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, ACCENT.stroke_width(2)));
        chart
            .draw_series(
                self.right
                    .iter()
                    .map(|&p| Circle::new(p, 6, UNSTABLE.stroke_width(2))),
            )
            .map_err(perr)?
            .label("right footfalls")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, UNSTABLE.stroke_width(2)));
        plot::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 14)?;
        Ok(())
    }
}

/// Fig. 1D: leg angles against nondimensional time with the mean placement angle, and an inset of
/// the pelvis speed with the steady-speed line `v*`.
struct AngleFigure {
    title: String,
    left: Vec<(f64, f64)>,
    right: Vec<(f64, f64)>,
    speed: Vec<(f64, f64)>,
    alpha0: f64,
    v_star: f64,
    window: (f64, f64),
}

impl AngleFigure {
    fn new(name: &str, a: &Analysis) -> Self {
        let s = &a.series;
        let z = |v: &[f64]| {
            s.time
                .iter()
                .copied()
                .zip(v.iter().copied())
                .collect::<Vec<_>>()
        };
        AngleFigure {
            title: format!("Fig. 1D ({name}): leg angles"),
            left: z(&s.alpha_left),
            right: z(&s.alpha_right),
            speed: z(&s.speed),
            alpha0: a.table.alpha_p.mean,
            v_star: a.v_star,
            window: a.window,
        }
    }
}

fn range_of(v: &[(f64, f64)]) -> (f64, f64, f64, f64) {
    v.iter().fold(
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ),
        |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
    )
}

impl Figure for AngleFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (t0, t1, a0, a1) = {
            let (t0, t1, a0, a1) = range_of(&self.left);
            let (_, _, b0, b1) = range_of(&self.right);
            (t0, t1, a0.min(b0), a1.max(b1))
        };
        // Head room above the curves for the inset.
        let top = a1 + 0.9 * (a1 - a0);
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(50)
            .y_label_area_size(65)
            .build_cartesian_2d(t0..t1, (a0 - 0.05 * (a1 - a0))..top)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("nondimensional time ω t")
            .y_desc("leg angle α (rad)")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(15))
            .draw()
            .map_err(perr)?;
        let (w0, w1) = self.window;
        for wx in [w0, w1] {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(wx, a0), (wx, a1)],
                    4,
                    4,
                    MUTED.stroke_width(1),
                ))
                .map_err(perr)?;
        }
        chart
            .draw_series(LineSeries::new(
                self.left.iter().copied(),
                plot::line(ACCENT, 2),
            ))
            .map_err(perr)?
            .label("left")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], ACCENT.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                self.right.iter().copied(),
                plot::line(UNSTABLE, 2),
            ))
            .map_err(perr)?
            .label("right")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], UNSTABLE.stroke_width(2)));
        chart
            .draw_series(DashedLineSeries::new(
                vec![(t0, self.alpha0), (t1, self.alpha0)],
                8,
                5,
                STABLE.stroke_width(2),
            ))
            .map_err(perr)?
            .label(format!("mean placement angle α0 = {:.2}", self.alpha0))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2)));
        plot::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 14)?;
        // Inset: speed with v*.
        let (w, h) = root.dim_in_pixel();
        let inset = root.clone().shrink(
            ((w as f64 * 0.48) as u32, (h as f64 * 0.09) as u32),
            ((w as f64 * 0.48) as u32, (h as f64 * 0.36) as u32),
        );
        inset.fill(&WHITE).map_err(perr)?;
        let (_, _, s0, s1) = range_of(&self.speed);
        let mut ic = ChartBuilder::on(&inset)
            .margin(6)
            .x_label_area_size(32)
            .y_label_area_size(45)
            .build_cartesian_2d(t0..t1, (s0.min(self.v_star) * 0.95)..(s1 * 1.05))
            .map_err(perr)?;
        ic.configure_mesh()
            .disable_mesh()
            .x_desc("ω t")
            .y_desc("v / (ω L)")
            .axis_desc_style(plot::label_font(13))
            .label_style(plot::label_font(12))
            .draw()
            .map_err(perr)?;
        ic.draw_series(LineSeries::new(
            self.speed.iter().copied(),
            plot::line(STABLE, 1),
        ))
        .map_err(perr)?;
        ic.draw_series(DashedLineSeries::new(
            vec![(t0, self.v_star), (t1, self.v_star)],
            6,
            4,
            ACCENT.stroke_width(2),
        ))
        .map_err(perr)?;
        ic.draw_series(std::iter::once(
            EmptyElement::at((t0 + 0.7 * (t1 - t0), self.v_star))
                + Text::new(
                    format!("v* = {:.2}", self.v_star),
                    (0, 6),
                    plot::label_font(13).color(&ACCENT),
                ),
        ))
        .map_err(perr)?;
        inset
            .draw(&Rectangle::new(
                [
                    (0, 0),
                    (
                        inset.dim_in_pixel().0 as i32 - 1,
                        inset.dim_in_pixel().1 as i32 - 1,
                    ),
                ],
                BLACK.stroke_width(1),
            ))
            .map_err(perr)?;
        Ok(())
    }
}

/// The committed synthetic dataset (or, if it is not there, a fresh copy written under `out`).
fn synthetic_dir(out: &Path) -> Result<(PathBuf, bool)> {
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic");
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
#[allow(dead_code)] // called by `benthic reproduce` once the lead wires it in
pub fn reproduce_entries(out: &Path, quick: bool) -> Result<Vec<super::reproduce::Entry>> {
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
        let mut a = Args::for_files(files, dir.join(fmt));
        if fmt == "dlc" {
            a.px_per_cm = Some(rig.px_per_cm);
            a.fps = Some(rig.fps);
        }
        let inds = compute(&a)?;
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
    body += "The paper's Table 1 (three little skates), for reference:\n\n| Skate | v_m | phi | alpha_p | slip/step |\n|---|---|---|---|---|\n| 1 | **1.3** (0.2) | **162°** (34°) | **2.19** (0.7) | **0.088** (0.1) |\n| 2 | **1.38** (0.16) | **170°** (10°) | **2.21** (0.1) | **0.12** (0.14) |\n| 3 | **1.24** (0.3) | **186°** (10°) | **2.33** (0.02) | **0.006** (0.06) |\n\n";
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
    let data_files: Vec<PathBuf> = written
        .0
        .iter()
        .filter(|p| {
            p.extension()
                .is_some_and(|e| e == "csv" || e == "md" || e == "json")
                && p.parent() == Some(dir.as_path())
        })
        .map(|p| rel(p))
        .collect();
    Ok(vec![super::reproduce::Entry {
        title: "Fig. 1C-D and Table 1: kinematics pipeline on synthetic skates".into(),
        paper: "C, Trajectory of the pelvic girdle (black line) as a function of dimensionless position with footsteps (circles). D, Left and right leg angles alpha as a function of dimensionless time and mean foot placement angle alpha0. The inset shows the dimensionless speed of the pelvic girdle as a function of dimensionless time with v* (dashed line) the approximate lower speed bound during steady state locomotion. Table 1: Mean (bold) and standard deviation (parentheses) of kinematic data from 3 individual skates. Data averaged over 10 steps in experiment excluding initial acceleration.".into(),
        images,
        body,
        data: data_files,
    }])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduce_entries_recover_the_synthetic_values() {
        let out = tempfile::tempdir().unwrap();
        let e = reproduce_entries(out.path(), true).unwrap();
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].images.len(), 6);
        for i in &e[0].images {
            assert!(out.path().join(i).exists(), "{}", i.display());
        }
        assert!(
            e[0].body
                .contains("| skate1 | phi (deg) | 180.0000 | 180.00"),
            "{}",
            e[0].body
        );
    }
}
