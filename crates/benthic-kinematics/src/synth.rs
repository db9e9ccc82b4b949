//! A synthetic walking-skate dataset made by the simulator ([`benthic_model::engine::Walker`]) from
//! known parameters, with tracking noise, foot slip, a pixel calibration and dropped points, written
//! in every supported format: the test bed of the pipeline (`data/synthetic/` in the repository).
//!
//! The model's centre of mass is the pelvis (the legs attach there); the mouth lies `body_length`
//! leg lengths ahead along the heading; the stance foot is the engine's contact point, drifting
//! backward at a constant rate by `slip_per_step` over the stance; the swing tip sits at the
//! engine's swing angle. Everything is deterministic for a given seed.

use benthic_model::engine::{alternating_commands, state_entering_gait, Body, Leg, Walker};
use benthic_model::map::StepMap;
use benthic_model::vec2::Vec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// Parameters of one synthetic individual and of its filming.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    /// Name (file stem).
    pub name: String,
    /// Placement angle `alpha0` (rad).
    pub alpha0: f64,
    /// Nondimensional torque `gamma`.
    pub gamma: f64,
    /// Moment of inertia `I / (m L^2)`.
    pub inertia_ratio: f64,
    /// Post-impact speed entering the first step (`omega L`): below the gait's speed, so the record
    /// starts with an acceleration, but above the unstable branch (the skate's punting start).
    pub start_speed: f64,
    /// Number of stances simulated.
    pub steps: usize,
    /// Slip of the stance foot per step (leg lengths).
    pub slip_per_step: f64,
    /// Mouth distance ahead of the pelvis (leg lengths).
    pub body_length: f64,
    /// Tracking noise, standard deviation per coordinate (px).
    pub noise_px: f64,
    /// Points dropped (a run of 1-3 frames each), to be interpolated.
    pub dropouts: usize,
    /// Direction of travel in the image (rad from the image's +y axis, counter-clockwise).
    pub travel_angle: f64,
    /// Where the pelvis starts in the image (px, y up).
    pub origin_px: [f64; 2],
    /// Random seed.
    pub seed: u64,
}

/// The filming shared by all individuals (one rig): calibration and frame rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    /// Pixels per centimetre.
    pub px_per_cm: f64,
    /// Frames per second (a whole number of frames per stance).
    pub fps: f64,
    /// Leg length (cm).
    pub leg_length_cm: f64,
    /// Leg-switching frequency (Hz).
    pub frequency_hz: f64,
    /// Image height (px), for DeepLabCut's downward y.
    pub image_height_px: f64,
}

impl Default for Rig {
    fn default() -> Self {
        Rig {
            px_per_cm: 40.0,
            fps: 27.5,
            leg_length_cm: 1.15,
            frequency_hz: 1.1,
            image_height_px: 720.0,
        }
    }
}

/// The three individuals of `data/synthetic/`.
pub fn default_individuals() -> Vec<Individual> {
    let base = Individual {
        name: String::new(),
        alpha0: 2.25,
        gamma: 0.10,
        inertia_ratio: 1.0,
        start_speed: 1.0,
        steps: 26,
        slip_per_step: 0.02,
        body_length: 2.0,
        noise_px: 0.3,
        dropouts: 4,
        travel_angle: -1.5,
        origin_px: [40.0, 360.0],
        seed: 1,
    };
    vec![
        Individual {
            name: "skate1".into(),
            ..base.clone()
        },
        Individual {
            name: "skate2".into(),
            alpha0: 2.20,
            gamma: 0.15,
            start_speed: 0.7,
            slip_per_step: 0.05,
            travel_angle: -1.3,
            origin_px: [40.0, 250.0],
            seed: 2,
            ..base.clone()
        },
        Individual {
            name: "skate3".into(),
            alpha0: 2.30,
            gamma: 0.10,
            start_speed: 1.05,
            slip_per_step: 0.005,
            travel_angle: -1.65,
            origin_px: [40.0, 420.0],
            seed: 3,
            ..base
        },
    ]
}

/// The known values of an individual, to compare with what the pipeline recovers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Truth {
    /// The parameters.
    pub individual: Individual,
    /// Fixed-point post-impact speed `v*` of the step map at `(alpha0, gamma)`.
    pub fixed_point_speed: f64,
    /// Mean centre-of-mass speed over the last 10 simulated steps (noise-free, unsmoothed).
    pub v_m: f64,
    /// Lowest centre-of-mass speed over the same steps.
    pub v_min: f64,
    /// Phase difference of strictly alternating legs (deg).
    pub phi_deg: f64,
    /// Peak leg angle: the placement angle (rad).
    pub alpha_p: f64,
    /// Slip per step (leg lengths).
    pub slip_per_step: f64,
    /// First step whose post-impact speed is within 2 % of the fixed point.
    pub steady_from_step: usize,
}

/// A simulated track in image pixels (y up), before formatting.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthTrack {
    /// Time (s).
    pub time: Vec<f64>,
    /// Pelvis, mouth, left foot, right foot (px, y up); `None`: dropped.
    pub points: [Vec<Option<[f64; 2]>>; 4],
    /// The known values.
    pub truth: Truth,
}

/// Simulates one individual (`noisy = false`: no noise and no dropouts, for exact tests).
pub fn simulate(ind: &Individual, rig: &Rig, noisy: bool) -> SynthTrack {
    let body = Body::unit(ind.inertia_ratio).expect("valid inertia");
    let cmds = alternating_commands(Leg::Right, ind.gamma, 1.0, ind.alpha0, ind.steps);
    let start = state_entering_gait(&body, &cmds[0], ind.start_speed, true);
    let mut w = Walker::new(body, start);
    w.run(&cmds).expect("valid commands");
    let per = (rig.fps / rig.frequency_hz).round() as usize;
    let samples = w.sample(per);
    let mut pts: [Vec<Option<[f64; 2]>>; 4] = Default::default();
    let (s, c) = ind.travel_angle.sin_cos();
    let scale = rig.leg_length_cm * rig.px_per_cm;
    let to_px = |p: Vec2| -> [f64; 2] {
        // Rotate the model's frame (travel along +y) by the travel angle, then scale and shift.
        let q = p.rotated(ind.travel_angle);
        let _ = (s, c);
        [
            ind.origin_px[0] + q.x * scale,
            ind.origin_px[1] + q.y * scale,
        ]
    };
    let mut rng = ChaCha8Rng::seed_from_u64(ind.seed);
    let normal = Normal::new(0.0, ind.noise_px.max(1e-300)).expect("finite sd");
    let mut time = Vec::with_capacity(samples.len());
    for (k, m) in samples.iter().enumerate() {
        let i = (k / per).min(w.stances.len() - 1);
        let st = &w.stances[i];
        let frac = (k - i * per) as f64 / per as f64;
        let pelvis = Vec2::new(m.x, m.y);
        let fwd = Vec2::new(-m.heading.sin(), m.heading.cos());
        let mouth = pelvis + fwd * ind.body_length;
        let back = Vec2::new(0.0, -1.0).rotated(st.start.heading);
        let stance_tip = st.foot + back * (ind.slip_per_step * frac);
        let swing = |leg: Leg, alpha: f64| {
            let r = Vec2::new(leg.sign() * alpha.sin(), -alpha.cos());
            pelvis + r.rotated(m.heading)
        };
        let (lt, rt) = match m.stance_leg {
            Leg::Left => (stance_tip, swing(Leg::Right, m.alpha_right)),
            Leg::Right => (swing(Leg::Left, m.alpha_left), stance_tip),
        };
        for (j, p) in [pelvis, mouth, lt, rt].into_iter().enumerate() {
            let mut q = to_px(p);
            if noisy && ind.noise_px > 0.0 {
                q[0] += normal.sample(&mut rng);
                q[1] += normal.sample(&mut rng);
            }
            pts[j].push(Some(q));
        }
        time.push(m.time / rig.frequency_hz);
    }
    if noisy {
        let n = time.len();
        for _ in 0..ind.dropouts {
            let part = rng.random_range(0..4usize);
            let len = rng.random_range(1..=3usize);
            let at = rng.random_range(per..n - per - len);
            for p in &mut pts[part][at..at + len] {
                *p = None;
            }
        }
    }
    // Truth.
    let map = StepMap::ideal(ind.alpha0, ind.gamma).expect("valid map");
    let v_fix = *map
        .iterate(ind.start_speed, 5000)
        .last()
        .unwrap_or(&f64::NAN);
    let from = samples.len().saturating_sub(10 * per + 1);
    let speeds: Vec<f64> = samples[from..samples.len() - 1]
        .iter()
        .map(|m| m.vx.hypot(m.vy))
        .collect();
    let steady_from_step = w
        .stances
        .iter()
        .position(|st| (st.w_start - v_fix).abs() <= 0.02 * v_fix)
        .unwrap_or(ind.steps);
    let truth = Truth {
        individual: ind.clone(),
        fixed_point_speed: v_fix,
        v_m: speeds.iter().sum::<f64>() / speeds.len() as f64,
        v_min: speeds.iter().copied().fold(f64::INFINITY, f64::min),
        phi_deg: 180.0,
        alpha_p: ind.alpha0,
        slip_per_step: ind.slip_per_step,
        steady_from_step,
    };
    SynthTrack {
        time,
        points: pts,
        truth,
    }
}

const PARTS: [&str; 4] = ["pelvis", "mouth", "left_foot", "right_foot"];

/// The plain CSV (pixels, y up, calibration in the header).
pub fn write_plain(t: &SynthTrack, rig: &Rig) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# benthic plain track v1");
    let _ = writeln!(
        s,
        "# synthetic individual {} (see truth.json)",
        t.truth.individual.name
    );
    let _ = writeln!(s, "# units = px");
    let _ = writeln!(s, "# px_per_cm = {}", rig.px_per_cm);
    let _ = writeln!(s, "# fps = {}", rig.fps);
    let _ = writeln!(s, "# y_axis = up");
    let _ = writeln!(s, "# leg_length_cm = {}", rig.leg_length_cm);
    let _ = writeln!(s, "# frequency_hz = {}", rig.frequency_hz);
    let mut h = String::from("frame,time_s");
    for p in PARTS {
        let _ = write!(h, ",{p}_x,{p}_y");
    }
    let _ = writeln!(s, "{h}");
    for (k, tm) in t.time.iter().enumerate() {
        let _ = write!(s, "{k},{tm:.6}");
        for p in &t.points {
            match p[k] {
                Some([x, y]) => {
                    let _ = write!(s, ",{x:.2},{y:.2}");
                }
                None => s.push_str(",,"),
            }
        }
        s.push('\n');
    }
    s
}

/// Kinovea's trajectory export: `;`-separated, decimal comma, time in ms, calibrated cm, y up.
pub fn write_kinovea(t: &SynthTrack, rig: &Rig) -> String {
    let mut s = String::from("Time (ms)");
    for p in PARTS {
        let _ = write!(s, ";{p}/X (cm);{p}/Y (cm)");
    }
    s.push('\n');
    let dc = |v: f64, d: usize| format!("{v:.d$}").replace('.', ",");
    for (k, tm) in t.time.iter().enumerate() {
        s.push_str(&dc(tm * 1000.0, 0));
        for p in &t.points {
            match p[k] {
                Some([x, y]) => {
                    let _ = write!(
                        s,
                        ";{};{}",
                        dc(x / rig.px_per_cm, 4),
                        dc(y / rig.px_per_cm, 4)
                    );
                }
                None => s.push_str(";;"),
            }
        }
        s.push('\n');
    }
    s
}

/// DeepLabCut's CSV: image pixels (y down), likelihood 0.05 where a point was dropped.
pub fn write_dlc(t: &SynthTrack, rig: &Rig) -> String {
    let scorer = "DLC_resnet50_synthetic_skatesshuffle1_100000";
    let mut s = String::from("scorer");
    for _ in 0..12 {
        let _ = write!(s, ",{scorer}");
    }
    s.push_str("\nbodyparts");
    for p in PARTS {
        let _ = write!(s, ",{p},{p},{p}");
    }
    s.push_str("\ncoords");
    for _ in PARTS {
        s.push_str(",x,y,likelihood");
    }
    s.push('\n');
    for k in 0..t.time.len() {
        let _ = write!(s, "{k}");
        for p in &t.points {
            // A dropped point: DeepLabCut still writes its (wrong) best guess, with low likelihood.
            let (q, l) = match p[k] {
                Some(q) => (q, 0.99),
                None => ([0.0, 0.0], 0.05),
            };
            let _ = write!(s, ",{:.2},{:.2},{l:.2}", q[0], rig.image_height_px - q[1]);
        }
        s.push('\n');
    }
    s
}

/// The decimal separator of a locale, as Kinovea's exports follow it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decimal {
    /// `1.5` (the CSV separator is `,`).
    Point,
    /// `1,5` (the CSV separator is `;`).
    Comma,
}

/// How a Kinovea export is written: the locale, the time unit preference and the line ends
/// (Kinovea runs on Windows: CRLF).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KinoveaStyle {
    /// Decimal separator.
    pub decimal: Decimal,
    /// Time in milliseconds (else seconds, Kinovea's default).
    pub milliseconds: bool,
    /// CRLF line ends.
    pub crlf: bool,
}

/// A C# `float.ToString(nfi)` of .NET Framework (Kinovea's): the "G" format, 7 significant
/// digits, no trailing zeros.
fn csharp_float(v: f64, decimal: Decimal) -> String {
    let v = v as f32 as f64;
    let s = if v == 0.0 {
        "0".to_string()
    } else {
        let decimals = (6 - v.abs().log10().floor() as i64).max(0) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    match decimal {
        Decimal::Point => s,
        Decimal::Comma => s.replace('.', ","),
    }
}

fn line_end(crlf: bool) -> &'static str {
    if crlf {
        "\r\n"
    } else {
        "\n"
    }
}

/// Kinovea's CSV trajectory export, as `ExporterCSVTrajectory.cs` and `CSVHelper.cs` (Kinovea's
/// source, Kinovea.ScreenManager/Exporters/Spreadsheet) write it: a quoted `"Time"` header, then
/// `"<object>/0/X"`, `"<object>/0/Y"` per trajectory; every value quoted; NaN (a frame where the
/// object was not tracked) an empty unquoted cell; `;` between cells with a decimal comma, else
/// `,`; the rows are the union of the objects' times. Coordinates in centimetres (calibrated), y
/// up; no unit in the header (the reader needs `--units cm`).
pub fn write_kinovea_export(t: &SynthTrack, rig: &Rig, style: KinoveaStyle) -> String {
    let sep = match style.decimal {
        Decimal::Point => ",",
        Decimal::Comma => ";",
    };
    let eol = line_end(style.crlf);
    let mut cells = vec!["\"Time\"".to_string()];
    for p in PARTS {
        cells.push(format!("\"{p}/0/X\""));
        cells.push(format!("\"{p}/0/Y\""));
    }
    let mut s = cells.join(sep) + eol;
    let q = |v: f64| format!("\"{}\"", csharp_float(v, style.decimal));
    for (k, tm) in t.time.iter().enumerate() {
        // A time at which no object has a point is not a row of the union.
        if t.points.iter().all(|p| p[k].is_none()) {
            continue;
        }
        let time = if style.milliseconds {
            (tm * 1000.0).round()
        } else {
            *tm
        };
        let mut row = vec![q(time)];
        for p in &t.points {
            match p[k] {
                Some([x, y]) => {
                    row.push(q(x / rig.px_per_cm));
                    row.push(q(y / rig.px_per_cm));
                }
                None => row.extend([String::new(), String::new()]),
            }
        }
        s.push_str(&row.join(sep));
        s.push_str(eol);
    }
    s
}

/// Kinovea's text (gnuplot) trajectory export, as `ExporterTXTTrajectory.cs` writes it: two
/// `#` header lines and a blank one, then per trajectory `# <name>` and its own `t x y` rows
/// (space-separated, unquoted; only the frames where it was tracked) and a blank line. With
/// `Decimal::Comma` the time keeps a point and x, y get a comma, as Kinovea 0.8/0.9 wrote in
/// such locales; some rows end in a space, as in lab archives.
pub fn write_kinovea_txt(t: &SynthTrack, rig: &Rig, style: KinoveaStyle) -> String {
    let eol = line_end(style.crlf);
    let mut s = format!("#Kinovea Trajectory data export{eol}#T X Y{eol}{eol}");
    for (name, p) in PARTS.iter().zip(&t.points) {
        let _ = write!(s, "# {name}{eol}");
        for (k, tm) in t.time.iter().enumerate() {
            if let Some([x, y]) = p[k] {
                let time = if style.milliseconds {
                    (tm * 1000.0).round()
                } else {
                    *tm
                };
                let trailing = if k % 7 == 3 { " " } else { "" };
                let _ = write!(
                    s,
                    "{} {} {}{trailing}{eol}",
                    csharp_float(time, Decimal::Point),
                    csharp_float(x / rig.px_per_cm, style.decimal),
                    csharp_float(y / rig.px_per_cm, style.decimal)
                );
            }
        }
        s.push_str(eol);
    }
    s
}

/// A multi-animal DeepLabCut CSV (maDLC), as DeepLabCut writes its pandas frame with `to_csv`:
/// four header rows `scorer`, `individuals`, `bodyparts`, `coords`, the animals in order, then
/// the unique body part `tank_corner` under the individual `single`; frames are the index;
/// image pixels, y down; an animal's missing point is empty (NaN). `resaved`: as the file reads
/// after pandas re-saved it with one header row (the scorer repeated with `.1`, `.2`, ...
/// suffixes) and missing points as `0.0,0.0,0.0`.
pub fn write_dlc_multi(animals: &[(&str, &SynthTrack)], rig: &Rig, resaved: bool) -> String {
    let scorer = "DLC_dlcrnetms5_synthetic_skatesshuffle1_200000";
    let columns = 3 * (4 * animals.len() + 1);
    let mut s = String::from("scorer");
    for j in 0..columns {
        if resaved && j > 0 {
            let _ = write!(s, ",{scorer}.{j}");
        } else {
            let _ = write!(s, ",{scorer}");
        }
    }
    s.push_str("\nindividuals");
    for (name, _) in animals {
        for _ in 0..12 {
            let _ = write!(s, ",{name}");
        }
    }
    s.push_str(",single,single,single\nbodyparts");
    for _ in animals {
        for p in PARTS {
            let _ = write!(s, ",{p},{p},{p}");
        }
    }
    s.push_str(",tank_corner,tank_corner,tank_corner\ncoords");
    for _ in 0..columns / 3 {
        s.push_str(",x,y,likelihood");
    }
    s.push('\n');
    let frames = animals.iter().map(|a| a.1.time.len()).max().unwrap_or(0);
    for k in 0..frames {
        let _ = write!(s, "{k}");
        for (_, t) in animals {
            for p in &t.points {
                match p.get(k).copied().flatten() {
                    Some(q) => {
                        let _ = write!(s, ",{:.2},{:.2},0.99", q[0], rig.image_height_px - q[1]);
                    }
                    None if resaved => s.push_str(",0.0,0.0,0.0"),
                    None => s.push_str(",,,"),
                }
            }
        }
        s.push_str(",12.00,700.00,0.99\n");
    }
    s
}

/// SLEAP's analysis CSV, as sleap-io's `save_csv(labels, path, format="sleap")` writes it
/// (sleap_io/io/csv.py, `_write_sleap`): `track, frame_idx, instance.score`, then the nodes'
/// `.score`, `.x`, `.y` columns sorted by name; one row per instance (the tracks of a frame
/// together); image pixels, y down; a missing point is empty.
pub fn write_sleap(animals: &[(&str, &SynthTrack)], rig: &Rig) -> String {
    let mut cols: Vec<(usize, char)> = Vec::new();
    let mut names: Vec<(String, usize, char)> = Vec::new();
    for (p, name) in PARTS.iter().enumerate() {
        for (c, suffix) in [('s', "score"), ('x', "x"), ('y', "y")] {
            names.push((format!("{name}.{suffix}"), p, c));
        }
    }
    names.sort_by(|a, b| a.0.cmp(&b.0));
    let mut s = String::from("track,frame_idx,instance.score");
    for (n, p, c) in &names {
        let _ = write!(s, ",{n}");
        cols.push((*p, *c));
    }
    s.push('\n');
    let frames = animals.iter().map(|a| a.1.time.len()).max().unwrap_or(0);
    for k in 0..frames {
        for (track, t) in animals {
            if k >= t.time.len() || t.points.iter().all(|p| p[k].is_none()) {
                continue;
            }
            let _ = write!(s, "{track},{k},0.93");
            for (p, c) in &cols {
                match (t.points[*p][k], c) {
                    (Some(_), 's') => s.push_str(",0.97"),
                    (Some([x, _]), 'x') => {
                        let _ = write!(s, ",{x:.2}");
                    }
                    (Some([_, y]), _) => {
                        let _ = write!(s, ",{:.2}", rig.image_height_px - y);
                    }
                    (None, _) => s.push(','),
                }
            }
            s.push('\n');
        }
    }
    s
}

/// Every file of `data/synthetic/`: `(file name, contents)`.
pub fn dataset() -> Vec<(String, String)> {
    let rig = Rig::default();
    let mut files = Vec::new();
    let mut truths = Vec::new();
    for ind in default_individuals() {
        let t = simulate(&ind, &rig, true);
        files.push((format!("{}_plain.csv", ind.name), write_plain(&t, &rig)));
        files.push((format!("{}_kinovea.csv", ind.name), write_kinovea(&t, &rig)));
        files.push((format!("{}_dlc.csv", ind.name), write_dlc(&t, &rig)));
        truths.push(t.truth);
    }
    let truth = serde_json::json!({
        "description": "Synthetic walking skates made by benthic_model::engine::Walker (see benthic_kinematics::synth). Speeds in omega L, angles in rad, phi in deg, slip in leg lengths.",
        "rig": rig,
        "individuals": truths,
    });
    let mut j = serde_json::to_string_pretty(&truth).unwrap_or_default();
    j.push('\n');
    files.push(("truth.json".into(), j));
    files
}
