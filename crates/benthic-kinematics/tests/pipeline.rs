//! Recovery of known gait values from synthetic tracks, every reader, every bad-input case, and the
//! committed dataset.

use benthic_kinematics::synth::{self, Rig};
use benthic_kinematics::*;

fn analyze_text(
    text: &str,
    prep: &PrepareOptions,
    an: &AnalysisOptions,
) -> Result<(Track, Analysis), KinematicsError> {
    let raw = read_str("test.csv", text, None, &ReadOptions::default())?;
    let tr = prepare(&raw, prep)?;
    let a = analyze(&tr, an)?;
    Ok((tr, a))
}

fn dlc_prep() -> PrepareOptions {
    PrepareOptions {
        px_per_cm: Some(40.0),
        fps: Some(27.5),
        ..Default::default()
    }
}

#[test]
fn noise_free_recovery_is_tight() {
    let rig = Rig::default();
    for ind in synth::default_individuals() {
        let sim = synth::simulate(&ind, &rig, false);
        // A short LOESS span keeps the undulation, so the speed is the simulator's.
        let an = AnalysisOptions {
            span: 5.0,
            ..Default::default()
        };
        let (_, a) =
            analyze_text(&synth::write_plain(&sim, &rig), &Default::default(), &an).unwrap();
        let t = &a.table;
        assert_eq!(a.used_steps, 10, "{}", ind.name);
        assert!(
            (t.phi.mean - 180.0).abs() < 1e-6 && t.phi.sd < 1e-6,
            "{}: phi {:?}",
            ind.name,
            t.phi
        );
        // Angles from points rounded to 0.01 px (46 px per leg length).
        assert!(
            (t.alpha_p.mean - ind.alpha0).abs() < 5e-4,
            "{}: alpha_p {:?}",
            ind.name,
            t.alpha_p
        );
        assert!(
            (t.slip_per_step.mean - ind.slip_per_step).abs() < 5e-4,
            "{}: slip {:?}",
            ind.name,
            t.slip_per_step
        );
        assert!(
            (t.v_m.mean - sim.truth.v_m).abs() < 0.005 * sim.truth.v_m,
            "{}: v_m {} vs {}",
            ind.name,
            t.v_m.mean,
            sim.truth.v_m
        );
        // The steady window starts after the acceleration.
        let first = a.steps[a.steady_start].touchdown;
        assert!(
            first >= sim.truth.steady_from_step as f64 - 4.0,
            "{}: steady from {first}",
            ind.name
        );
    }
}

#[test]
fn noisy_recovery_within_stated_tolerances() {
    // 0.3 px noise on 46 px per leg length, 4 dropped runs: phi within 2 deg, alpha_p within
    // 0.01 rad, slip within 0.01 L, v_m within 1 % (short span) of the truth.
    let rig = Rig::default();
    for ind in synth::default_individuals() {
        let sim = synth::simulate(&ind, &rig, true);
        let an = AnalysisOptions {
            span: 5.0,
            ..Default::default()
        };
        let (tr, a) = analyze_text(&synth::write_dlc(&sim, &rig), &dlc_prep(), &an).unwrap();
        let t = &a.table;
        assert!(!tr.gaps.is_empty());
        assert!(
            (t.phi.mean - 180.0).abs() < 2.0,
            "{}: {:?}",
            ind.name,
            t.phi
        );
        assert!(
            (t.alpha_p.mean - ind.alpha0).abs() < 0.01,
            "{}: {:?}",
            ind.name,
            t.alpha_p
        );
        assert!(
            (t.slip_per_step.mean - ind.slip_per_step).abs() < 0.01,
            "{}: {:?}",
            ind.name,
            t.slip_per_step
        );
        assert!(
            (t.v_m.mean - sim.truth.v_m).abs() < 0.01 * sim.truth.v_m,
            "{}: {} vs {}",
            ind.name,
            t.v_m.mean,
            sim.truth.v_m
        );
    }
}

#[test]
fn the_three_readers_agree_on_the_same_track() {
    let rig = Rig::default();
    let ind = &synth::default_individuals()[1];
    let sim = synth::simulate(ind, &rig, true);
    let res: Vec<Analysis> = [
        synth::write_plain(&sim, &rig),
        synth::write_kinovea(&sim, &rig),
        synth::write_dlc(&sim, &rig),
    ]
    .iter()
    .map(|t| analyze_text(t, &dlc_prep(), &Default::default()).unwrap().1)
    .collect();
    for a in &res[1..] {
        assert!((a.table.v_m.mean - res[0].table.v_m.mean).abs() < 2e-3);
        assert!((a.table.alpha_p.mean - res[0].table.alpha_p.mean).abs() < 1e-3);
        assert!((a.table.slip_per_step.mean - res[0].table.slip_per_step.mean).abs() < 1e-3);
    }
}

const PLAIN: &str = "# benthic plain track v1\n# units = cm\nframe,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y\n0,0.0,1,2,1,4,0,1,2,1\n1,0.1,1.1,2.2,1.1,4.2,0,1,2.2,1.1\n";

#[test]
fn plain_reader_reads_its_format() {
    let r = read_str("p.csv", PLAIN, None, &ReadOptions::default()).unwrap();
    assert_eq!(r.format, Format::Plain);
    assert_eq!(r.parts.len(), 4);
    assert_eq!(r.parts[0].name, "pelvis");
    assert_eq!(r.parts[3].points[1], Some([2.2, 1.1]));
    assert_eq!(r.time, vec![0.0, 0.1]);
    assert_eq!(r.rows, vec![4, 5]);
    assert_eq!(r.units, track::Units::Length(1.0));
}

#[test]
fn kinovea_reader_reads_its_format() {
    let text = "Trajectories\nTime (ms);pelvis/X (mm);pelvis/Y (mm);tip/X (mm);tip/Y (mm)\n0;1,5;2,0;3;4\n40;1,6;;3;4\n";
    let r = read_str("k.csv", text, None, &ReadOptions::default()).unwrap();
    assert_eq!(r.format, Format::Kinovea);
    assert_eq!(r.time, vec![0.0, 0.04]);
    assert_eq!(r.parts[0].points, vec![Some([1.5, 2.0]), None]);
    assert_eq!(r.parts[1].name, "tip");
    assert_eq!(r.units, track::Units::Length(0.1));
    assert_eq!(r.rows, vec![3, 4]);
    // Comma-separated with seconds and pixels.
    let text = "Time (s),a X (px),a Y (px)\n0.0,10,20\n0.5,11,21\n";
    let r = read_str(
        "k2.csv",
        text,
        Some(Format::Kinovea),
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(r.time, vec![0.0, 0.5]);
    assert_eq!(r.units, track::Units::Px);
}

#[test]
fn dlc_reader_reads_its_format() {
    let text = "scorer,S,S,S,S,S,S\nbodyparts,nose,nose,nose,tail,tail,tail\ncoords,x,y,likelihood,x,y,likelihood\n0,1.0,2.0,0.99,3.0,4.0,0.2\n1,1.5,2.5,0.95,3.5,4.5,0.9\n";
    let r = read_str("d.csv", text, None, &ReadOptions::default()).unwrap();
    assert_eq!(r.format, Format::Dlc);
    assert!(r.time_is_frames);
    assert_eq!(r.parts[0].points, vec![Some([1.0, 2.0]), Some([1.5, 2.5])]);
    // Likelihood 0.2 < 0.6: missing.
    assert_eq!(r.parts[1].points, vec![None, Some([3.5, 4.5])]);
    assert_eq!(r.meta.y_down, Some(true));
}

fn err(text: &str, prep: &PrepareOptions) -> String {
    match analyze_text(text, prep, &Default::default()) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

fn synthetic_plain() -> String {
    let rig = Rig::default();
    synth::write_plain(
        &synth::simulate(&synth::default_individuals()[0], &rig, false),
        &rig,
    )
}

/// Replaces the cell of `column` on the data row `k` (0-based) of a plain file.
fn set_cell(text: &str, k: usize, column: &str, value: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let h = lines.iter().position(|l| l.starts_with("frame,")).unwrap();
    let j = lines[h].split(',').position(|c| c == column).unwrap();
    let mut out: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
    let mut cells: Vec<String> = out[h + 1 + k].split(',').map(String::from).collect();
    cells[j] = value.into();
    out[h + 1 + k] = cells.join(",");
    out.join("\n") + "\n"
}

#[test]
fn bad_input_missing_column() {
    let t = synthetic_plain().replace("mouth_y", "mouth_q");
    let e = err(&t, &Default::default());
    assert!(
        e.contains("test.csv") && e.contains("row 9") && e.contains("missing column mouth y"),
        "{e}"
    );
    let t = synthetic_plain().replace("frame,time_s", "f,t");
    let e = err(&t, &Default::default());
    assert!(e.contains("missing column"), "{e}");
}

#[test]
fn bad_input_unknown_body_part() {
    let prep = PrepareOptions {
        parts: BodyParts {
            pelvis: "hip".into(),
            ..Default::default()
        },
        ..Default::default()
    };
    let e = err(&synthetic_plain(), &prep);
    assert!(
        e.contains("unknown body part \"hip\"")
            && e.contains("pelvis, mouth, left_foot, right_foot"),
        "{e}"
    );
}

#[test]
fn bad_input_not_a_number_names_row_and_column() {
    let t = set_cell(&synthetic_plain(), 5, "left_foot_x", "abc");
    let e = err(&t, &Default::default());
    // Header on line 9, data row 5 on line 15.
    assert!(
        e.contains("test.csv: row 15, column left_foot_x") && e.contains("\"abc\" is not a number"),
        "{e}"
    );
    let t = set_cell(&synthetic_plain(), 5, "left_foot_x", "inf");
    assert!(err(&t, &Default::default()).contains("not a finite number"));
}

#[test]
fn bad_input_time_backwards() {
    let t = set_cell(&synthetic_plain(), 30, "time_s", "0.5");
    let e = err(&t, &Default::default());
    assert!(
        e.contains("row 40, column time_s: time 0.5 does not increase"),
        "{e}"
    );
}

/// The refusal of the synthetic plain file with `column` of data row 5 (line 15) set to `value`
/// (and, if given, data row 6 to `next`).
fn refusal(text: &str, column: &str, value: &str, next: Option<&str>) -> String {
    let mut t = set_cell(text, 5, column, value);
    if let Some(v) = next {
        t = set_cell(&t, 6, column, v);
    }
    err(&t, &Default::default())
}

/// The synthetic plain file without its `time_s` column: frame numbers and the file's `# fps`.
fn frames_only() -> String {
    synthetic_plain()
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                return format!("{l}\n");
            }
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(1);
            cells.join(",") + "\n"
        })
        .collect()
}

/// A frame column beside `time_s` was not read: "abc", 1.5, NaN or -5 passed. It is held to
/// what a frame-numbered file is (docs/kinematics.md: frame numbers that do not increase, or are
/// missing, not whole or negative, are errors naming the file, row and column).
#[test]
fn bad_input_frame_column_beside_time() {
    let plain = synthetic_plain();
    assert!(plain.lines().any(|l| l.starts_with("frame,time_s,")));
    let missing = "missing frame number: expected a whole frame number from 0";
    for (value, next, message) in [
        ("abc", None, "\"abc\" is not a number".to_string()),
        (
            "1.5",
            None,
            "frame 1.5 is not a whole frame number from 0".into(),
        ),
        (
            "-5",
            None,
            "frame -5 is not a whole frame number from 0".into(),
        ),
        (
            "-0.5",
            None,
            "frame -0.5 is not a whole frame number from 0".into(),
        ),
        ("NaN", None, missing.into()),
        ("", None, missing.into()),
        ("inf", None, "inf is not a finite number".into()),
        (
            "-1e308",
            None,
            "frame -1e308 is not a whole frame number from 0".into(),
        ),
        ("4", None, "frame 4 does not increase (previous 4)".into()),
        ("3", None, "frame 3 does not increase (previous 4)".into()),
    ] {
        assert_eq!(
            refusal(&plain, "frame", value, next),
            format!("test.csv: row 15, column frame: {message}"),
            "frame {value:?}"
        );
    }
    // A huge frame is whole; the next row's is then before it, and the message is short.
    assert_eq!(
        refusal(&plain, "frame", "1e308", None),
        "test.csv: row 16, column frame: frame 6 does not increase (previous 1e308)"
    );
    // Whole, increasing frames beside the times are read (a skipped frame number too).
    let skipped: String = plain
        .lines()
        .map(|l| match l.split_once(',') {
            Some((f, rest)) if f.parse::<u32>().is_ok() => format!("{}0,{rest}\n", f),
            _ => format!("{l}\n"),
        })
        .collect();
    assert!(skipped.contains("\n50,0.181818,"));
    assert!(analyze_text(&skipped, &Default::default(), &Default::default()).is_ok());
}

/// The same refusals when the frame column is the time base; a fraction after a larger frame is
/// refused as a fraction (it was "time 1.5 does not increase (previous 4)").
#[test]
fn bad_input_frame_numbers_without_time() {
    let frames = frames_only();
    assert!(analyze_text(&frames, &Default::default(), &Default::default()).is_ok());
    let missing = "missing frame number: expected a whole frame number from 0";
    for (value, message) in [
        ("abc", "\"abc\" is not a number"),
        ("1.5", "frame 1.5 is not a whole frame number from 0"),
        ("-5", "frame -5 is not a whole frame number from 0"),
        ("NaN", missing),
        ("", missing),
        ("4", "frame 4 does not increase (previous 4)"),
    ] {
        assert_eq!(
            refusal(&frames, "frame", value, None),
            format!("test.csv: row 15, column frame: {message}"),
            "frame {value:?}"
        );
    }
    assert_eq!(
        refusal(&frames, "frame", "1e308", None),
        "test.csv: row 16, column frame: frame 6 does not increase (previous 1e308)"
    );
}

/// Huge and tiny numbers in messages are written short (`1e308`, not 309 digits; `3e-6`, not
/// `0.000003`).
#[test]
fn bad_input_huge_and_tiny_numbers_are_written_short() {
    let plain = synthetic_plain();
    assert_eq!(
        refusal(&plain, "time_s", "1e308", None),
        "test.csv: row 16, column time_s: time 0.218182 does not increase (previous 1e308)"
    );
    assert_eq!(
        refusal(&plain, "time_s", "-1e300", None),
        "test.csv: row 15, column time_s: time -1e300 does not increase (previous 0.145455)"
    );
    // Two microseconds a frame (5 10^5 fps; at most 10^6 are allowed), one of 1.5 frames.
    let mut text = String::from(
        "# units = cm\nframe,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y\n",
    );
    for (k, t) in [0.0, 1.0, 2.0, 3.0, 4.5, 5.5].iter().enumerate() {
        text.push_str(&format!("{k},{},1,2,1,4,0,1,2,1\n", t * 2e-6));
    }
    let raw = read_str("test.csv", &text, None, &ReadOptions::default()).unwrap();
    let o = PrepareOptions {
        min_frames: 2,
        ..Default::default()
    };
    assert_eq!(
        prepare(&raw, &o).unwrap_err().to_string(),
        "test.csv: row 7, column time_s: irregular frame interval 3e-6 s (the usual one is 2e-6 s)"
    );
    // Moderate intervals keep six significant digits.
    let t = set_cell(&plain, 5, "time_s", "0.2");
    assert_eq!(
        err(&t, &Default::default()),
        "test.csv: row 15, column time_s: irregular frame interval 0.054545 s (the usual one is 0.036364 s)"
    );
}

#[test]
fn bad_input_too_few_points() {
    let t: String = synthetic_plain()
        .lines()
        .take(20)
        .map(|l| format!("{l}\n"))
        .collect();
    let e = err(&t, &Default::default());
    assert!(e.contains("frames: 11 found, at least 20 needed"), "{e}");
}

#[test]
fn short_gaps_are_interpolated_and_reported_long_ones_are_errors() {
    let mut t = synthetic_plain();
    for k in 100..103 {
        t = set_cell(&t, k, "pelvis_x", "NaN");
    }
    let (tr, a) = analyze_text(&t, &Default::default(), &Default::default()).unwrap();
    assert_eq!(tr.gaps.len(), 1);
    assert_eq!(
        (
            tr.gaps[0].part.as_str(),
            tr.gaps[0].frames,
            tr.gaps[0].after_row,
            tr.gaps[0].before_row
        ),
        ("pelvis", 3, 109, 113)
    );
    assert!((a.table.phi.mean - 180.0).abs() < 1.0);
    for k in 103..110 {
        t = set_cell(&t, k, "pelvis_x", "");
    }
    let e = err(&t, &Default::default());
    assert!(
        e.contains(
            "rows 110-119, column pelvis_x / pelvis_y: 10 consecutive missing frames (at most 5"
        ),
        "{e}"
    );
}

#[test]
fn missing_frames_in_time_are_gaps_too() {
    // Delete two data rows (lines 61-62; what was line 63 becomes 61): time jumps by three frames.
    let t = synthetic_plain();
    let lines: Vec<&str> = t.lines().collect();
    let kept: String = lines
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != 60 && *i != 61)
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    let (tr, _) = analyze_text(&kept, &Default::default(), &Default::default()).unwrap();
    assert_eq!(tr.gaps.len(), 4, "{:?}", tr.gaps);
    assert!(
        tr.gaps
            .iter()
            .all(|g| g.frames == 2 && g.after_row == 60 && g.before_row == 61),
        "{:?}",
        tr.gaps
    );
    assert_eq!(tr.time.len(), lines.len() - 9);
}

#[test]
fn bad_input_calibration_missing() {
    let rig = Rig::default();
    let t = synth::write_dlc(
        &synth::simulate(&synth::default_individuals()[0], &rig, false),
        &rig,
    );
    let e = err(
        &t,
        &PrepareOptions {
            px_per_cm: Some(40.0),
            ..Default::default()
        },
    );
    assert!(e.contains("give fps (--fps)"), "{e}");
    let e = err(
        &t,
        &PrepareOptions {
            fps: Some(27.5),
            ..Default::default()
        },
    );
    assert!(e.contains("give px_per_cm (--px-per-cm)"), "{e}");
}

#[test]
fn leg_angles_follow_the_model_convention() {
    // Pelvis at the origin heading +y: a left tip at (-1, 0) is at +pi/2 on the left, a right tip
    // behind-right at (0.5, -0.5) at +pi/4, a tip crossing the midline is negative.
    let mut text = String::from("# units = cm\nframe,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y\n");
    for k in 0..30 {
        let y = 0.1 * k as f64;
        text += &format!(
            "{k},{},0,{y},0,{},-1,{y},0.5,{}\n",
            0.1 * k as f64,
            y + 2.0,
            y - 0.5
        );
    }
    let raw = read_str("a.csv", &text, Some(Format::Plain), &ReadOptions::default()).unwrap();
    let tr = prepare(&raw, &Default::default()).unwrap();
    let heading = 0.0;
    let l = benthic_model::engine::leg_angle_in_body(
        benthic_model::engine::Leg::Left,
        benthic_model::vec2::Vec2::new(
            tr.points[2][0][0] - tr.points[0][0][0],
            tr.points[2][0][1] - tr.points[0][0][1],
        ),
        heading,
    );
    assert!((l - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // The ventral view mirrors: the same numbers describe a left tip on the right.
    let trv = prepare(
        &raw,
        &PrepareOptions {
            view: View::Ventral,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(trv.points[2][0], [-1.0, -0.0]);
}

#[test]
fn committed_dataset_equals_the_generator() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic");
    let mut total = 0;
    for (name, text) in synth::dataset() {
        let on_disk = std::fs::read_to_string(dir.join(&name)).unwrap_or_else(|e| {
            panic!("{name}: {e} (regenerate with `benthic kinematics --synth data/synthetic`)")
        });
        assert!(on_disk == text, "{name} differs from the generator: regenerate with `benthic kinematics --synth data/synthetic`");
        total += text.len();
    }
    assert!(total < 1_000_000, "dataset is {total} bytes");
}

/// A plain file of a walk drawn by hand: the pelvis at 2 px a frame along +y, each leg tip still
/// through its stances (`[start, end)` frames, per leg) and moving straight from one footfall to
/// the next between them (at least twice the pelvis speed), `lateral` px to each side of the
/// pelvis. Calibrated as the synthetic files.
fn hand_drawn_walk(frames: usize, stances: [&[(usize, usize)]; 2], lateral: f64) -> String {
    let pelvis_y = |f: f64| 2.0 * f;
    let tip = |f: usize, list: &[(usize, usize)]| -> f64 {
        let footfall = |&(a, b): &(usize, usize)| pelvis_y((a + b) as f64 / 2.0);
        if let Some(s) = list.iter().find(|s| s.0 <= f && f < s.1) {
            return footfall(s);
        }
        let next = list
            .iter()
            .position(|s| s.0 > f)
            .expect("a stance after every frame");
        if next == 0 {
            // Swinging in at twice the pelvis speed before the first stance.
            return footfall(&list[0]) - 4.0 * (list[0].0 - f) as f64;
        }
        let (before, after) = (&list[next - 1], &list[next]);
        let u = (f - before.1) as f64 / (after.0 - before.1) as f64;
        footfall(before) + u * (footfall(after) - footfall(before))
    };
    let mut text = String::from(
        "# benthic plain track v1\n# units = px\n# px_per_cm = 40\n# fps = 27.5\n# y_axis = up\n\
         # leg_length_cm = 1.15\n# frequency_hz = 1.1\n\
         frame,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y\n",
    );
    for f in 0..frames {
        let y = pelvis_y(f as f64);
        let (l, r) = (tip(f, stances[0]), tip(f, stances[1]));
        text += &format!(
            "{f},{:.6},0,{y:.3},0,{:.3},{:.3},{l:.3},{lateral:.3},{r:.3}\n",
            f as f64 / 27.5,
            y + 40.0,
            -lateral
        );
    }
    text
}

#[test]
fn two_legs_touching_down_in_the_same_frame_leave_no_step_without_a_speed() {
    // Alternating stances of 25 frames, except that the right leg's fourth stance begins with
    // the left leg's (frame 160), after a short third one and a quick swing: two steps share a
    // touchdown. The first of them used to average the speed over an empty interval (NaN), and
    // the NaN reached the steady speed v* of an analysis that returned Ok.
    let left: Vec<(usize, usize)> = (0..26).map(|k| (10 + 50 * k, 35 + 50 * k)).collect();
    let mut right: Vec<(usize, usize)> = (0..26).map(|k| (35 + 50 * k, 60 + 50 * k)).collect();
    right[2] = (135, 147);
    right[3] = (160, 210);
    let text = hand_drawn_walk(1250, [&left, &right], 30.0);
    let (_, a) = analyze_text(&text, &PrepareOptions::default(), &Default::default()).unwrap();
    let shared = a
        .steps
        .windows(2)
        .filter(|w| w[0].touchdown == w[1].touchdown);
    assert_eq!(shared.count(), 1, "the shared touchdown was found");
    for s in &a.steps {
        assert!(s.mean_speed.is_finite() && s.min_speed.is_finite(), "{s:?}");
    }
    assert!(a.v_star.is_finite(), "v* = {}", a.v_star);
    // The pelvis moves at 2 px a frame: 2 * 27.5 / 40 / 1.15 leg lengths a second, over 1.1
    // stances a second.
    let v = 2.0 * 27.5 / 40.0 / 1.15 / 1.1;
    assert!(
        (a.table.v_m.mean - v).abs() < 1e-3 * v,
        "{} vs {v}",
        a.table.v_m.mean
    );
}

#[test]
fn a_walk_whose_leg_angles_have_no_peaks_is_refused_not_given_nan_angles() {
    // Feet ten times farther out than the steps are long: each leg angle sweeps about 0.17 rad a
    // stance, under the 0.3 rad a peak must rise and fall, so Table 1's peak angle and phase
    // difference have nothing to average (they were NaN in an Ok analysis).
    let left: Vec<(usize, usize)> = (0..26).map(|k| (10 + 50 * k, 35 + 50 * k)).collect();
    let right: Vec<(usize, usize)> = (0..26).map(|k| (35 + 50 * k, 60 + 50 * k)).collect();
    let text = hand_drawn_walk(1250, [&left, &right], 300.0);
    let e = err(&text, &PrepareOptions::default());
    assert!(
        e.contains("leg-angle peaks in the steady steps") && e.contains("0 found, at least 1"),
        "{e}"
    );
    // With the feet near the body the same walk has its peaks, and every number of the row.
    let (_, a) = analyze_text(
        &hand_drawn_walk(1250, [&left, &right], 30.0),
        &PrepareOptions::default(),
        &Default::default(),
    )
    .unwrap();
    let t = a.table;
    for s in [t.v_m, t.phi, t.alpha_p, t.slip_per_step] {
        assert!(s.n > 0 && s.mean.is_finite() && s.sd.is_finite(), "{s:?}");
    }
    // Alternating stances of equal length: the legs half a cycle apart.
    assert!((t.phi.mean - 180.0).abs() < 5.0, "phi = {}", t.phi.mean);
}
