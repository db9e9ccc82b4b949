//! The tracker files of `tests/data` (see its README for each exporter's source): read cell for
//! cell, and every refusal one line naming the file, row and column.

use benthic_kinematics::track::{LengthUnit, TimeUnit, Units};
use benthic_kinematics::*;

fn path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn read(name: &str, o: &ReadOptions) -> Result<track::RawTrack, String> {
    read_file(&path(name), None, o).map_err(|e| e.to_string())
}

fn cm() -> ReadOptions {
    ReadOptions {
        units: Some(LengthUnit::Cm),
        ..Default::default()
    }
}

fn one_line(e: &str, file: &str, row: usize, column: &str) {
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains(file), "{e}");
    assert!(e.contains(&format!("row {row}")), "{e}");
    assert!(e.contains(&format!("column {column}")), "{e}");
}

#[test]
fn kinovea_csv_export_in_a_comma_locale() {
    let r = read("kinovea_export_comma.csv", &cm()).unwrap();
    assert_eq!(r.format, Format::Kinovea);
    // Seconds, from the 0.04 s interval.
    assert_eq!(r.time, vec![0.0, 0.04, 0.08, 0.12]);
    assert_eq!(r.parts[0].name, "pelvis");
    assert_eq!(r.parts[1].name, "mouth");
    assert_eq!(
        r.parts[0].points,
        vec![
            Some([10.25, 4.5]),
            Some([10.5, 4.625]),
            Some([10.75, 4.75]),
            None
        ]
    );
    assert_eq!(r.parts[1].points[0], None);
    assert_eq!(r.parts[1].points[3], Some([12.625, 4.625]));
    assert_eq!(r.units, Units::Length(1.0));
    assert_eq!(r.rows, vec![2, 3, 4, 5]);
    // The coordinate unit is not written: refused without --units, naming where.
    let e = read("kinovea_export_comma.csv", &Default::default()).unwrap_err();
    one_line(&e, "kinovea_export_comma.csv", 1, "pelvis/0/X");
    assert!(e.contains("--units"), "{e}");
    // --time-unit ms is taken as given.
    let o = ReadOptions {
        time_unit: Some(TimeUnit::Ms),
        ..cm()
    };
    assert_eq!(
        read("kinovea_export_comma.csv", &o).unwrap().time[1],
        0.04e-3
    );
}

#[test]
fn kinovea_csv_export_in_a_point_locale() {
    let o = ReadOptions {
        units: Some(LengthUnit::Mm),
        ..Default::default()
    };
    let r = read("kinovea_export_point.csv", &o).unwrap();
    assert_eq!(r.time, vec![0.0, 0.04, 0.08]);
    assert_eq!(r.parts[1].name, "Line, 2/a");
    assert_eq!(r.parts[1].points, vec![Some([3.0, 4.0]), None, None]);
    assert_eq!(r.parts[0].points[2], Some([1.75, 2.5]));
    assert_eq!(r.units, Units::Length(0.1));
}

#[test]
fn kinovea_text_export() {
    let r = read("kinovea_trajectories.txt", &cm()).unwrap();
    assert_eq!(r.format, Format::KinoveaTxt);
    assert_eq!(r.time, vec![0.0, 0.04, 0.08, 0.12]);
    assert_eq!(r.parts[0].points[3], None);
    assert_eq!(r.parts[1].points[0], None);
    assert_eq!(r.parts[1].points[1], Some([12.125, 4.375]));
    assert_eq!(r.rows, vec![5, 6, 7, 12]);
    let e = read("kinovea_trajectories_duplicate.txt", &cm()).unwrap_err();
    one_line(&e, "kinovea_trajectories_duplicate.txt", 8, "pelvis");
    assert!(e.contains("appears twice (also at row 4)"), "{e}");
}

#[test]
fn kinovea_kinematics_dialog_export_is_refused() {
    let e = read("kinovea_dialog_angle.csv", &cm()).unwrap_err();
    one_line(&e, "kinovea_dialog_angle.csv", 1, "Ángulo 4");
    assert!(e.contains("kinematics-dialog export"), "{e}");
    assert!(e.contains("export the trajectories instead"), "{e}");
}

#[test]
fn multi_animal_deeplabcut() {
    for file in ["madlc.csv", "madlc_resaved.csv"] {
        let e = read(file, &Default::default()).unwrap_err();
        one_line(&e, file, 2, "individuals");
        assert!(e.contains("skate_a, skate_b, single"), "{e}");
        let o = ReadOptions {
            individual: Some("skate_b".into()),
            ..Default::default()
        };
        let r = read(file, &o).unwrap();
        assert_eq!(r.format, Format::Dlc);
        assert_eq!(r.header_row, 4);
        let names: Vec<&str> = r.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["pelvis", "corner"]);
        // Empty cells (as written) and likelihood 0 (as re-saved) are missing.
        assert_eq!(
            r.parts[0].points,
            vec![Some([110.0, 120.0]), None, Some([112.0, 122.0])]
        );
        let o = ReadOptions {
            individual: Some("skate_a".into()),
            pcutoff: 0.0,
            ..Default::default()
        };
        let r = read(file, &o).unwrap();
        assert_eq!(r.parts[0].points[2], Some([12.0, 22.0]));
        let o = ReadOptions {
            individual: Some("skate_c".into()),
            ..Default::default()
        };
        let e = read(file, &o).unwrap_err();
        assert!(e.contains("no individual \"skate_c\""), "{e}");
    }
}

#[test]
fn sleap_analysis_csv() {
    let e = read("sleap_analysis.csv", &Default::default()).unwrap_err();
    one_line(&e, "sleap_analysis.csv", 1, "track");
    assert!(
        e.contains("--track") && e.contains("track_0, track_1"),
        "{e}"
    );
    let o = ReadOptions {
        individual: Some("track_0".into()),
        ..Default::default()
    };
    let r = read("sleap_analysis.csv", &o).unwrap();
    assert_eq!(r.format, Format::Sleap);
    assert!(r.time_is_frames);
    assert_eq!(r.time, vec![0.0, 1.0, 2.0]);
    assert_eq!(r.rows, vec![2, 4, 5]);
    let names: Vec<&str> = r.parts.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["mouth", "pelvis"]);
    assert_eq!(
        r.parts[0].points,
        vec![Some([30.5, 40.5]), None, Some([32.5, 42.5])]
    );
    assert_eq!(r.meta.y_down, Some(true));
}

#[test]
fn deeplabcuts_own_multi_animal_output() {
    let file = "deeplabcut_multi_mouse_el_filtered.csv";
    let e = read(file, &Default::default()).unwrap_err();
    one_line(&e, file, 2, "individuals");
    assert!(
        e.contains("individual1, individual2, individual3, single"),
        "{e}"
    );
    let o = ReadOptions {
        individual: Some("individual1".into()),
        pcutoff: 0.5,
        ..Default::default()
    };
    let r = read(file, &o).unwrap();
    let names: Vec<&str> = r.parts.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        ["bodypart1", "bodypart2", "bodypart3", "corner1", "corner2"]
    );
    assert_eq!(r.time.len(), 13);
    assert_eq!(r.parts[0].points[10], Some([200.249, 462.708]));
    // Likelihood 0.342 < 0.5.
    assert_eq!(r.parts[0].points[12], None);
    assert_eq!(r.parts[0].points[0], None);
    assert_eq!(r.parts[3].points[0], Some([135.268, 139.63]));
    assert_eq!(r.rows[0], 5);
}

/// Table 1's numbers of a file (pixels at 40 px/cm, 27.5 frames/s where the file does not say).
fn table1(file: &std::path::Path, o: &ReadOptions) -> TableRow {
    let raw = read_file(file, None, o).unwrap_or_else(|e| panic!("{e}"));
    let prep = PrepareOptions {
        px_per_cm: Some(40.0),
        fps: Some(27.5),
        ..Default::default()
    };
    let tr = prepare(&raw, &prep).unwrap_or_else(|e| panic!("{e}"));
    analyze(&tr, &Default::default())
        .unwrap_or_else(|e| panic!("{e}"))
        .table
}

/// Files written by sleap-io itself (`make_sleap_io.py`: `sleap_io.io.csv.write_labels`, the
/// SLEAP analysis CSV and the DeepLabCut labelled-data CSV, image paths as the index) from the
/// synthetic skate 1 reduce to the plain file's Table 1 numbers: the same points, y flipped.
#[test]
fn files_written_by_sleap_io_reduce_to_the_plain_numbers() {
    let plain_file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/synthetic/skate1_plain.csv");
    let plain = table1(&plain_file, &Default::default());
    let sleap = table1(
        &path("sleap_io_skate1.csv"),
        &ReadOptions {
            individual: Some("skate1".into()),
            ..Default::default()
        },
    );
    let dlc = table1(&path("sleap_io_skate1_dlc.csv"), &Default::default());
    for (what, t) in [("SLEAP", &sleap), ("DeepLabCut labelled data", &dlc)] {
        // The same points (2 decimals of a pixel); the plain file's times are its rounded
        // `time_s` column, the others' are frame / fps: agreement to about 1e-8.
        for (a, b, name) in [
            (t.v_m.mean, plain.v_m.mean, "v_m"),
            (t.v_m.sd, plain.v_m.sd, "v_m sd"),
            (t.phi.mean, plain.phi.mean, "phi"),
            (t.alpha_p.mean, plain.alpha_p.mean, "alpha_p"),
            (t.alpha_p.sd, plain.alpha_p.sd, "alpha_p sd"),
            (t.slip_per_step.mean, plain.slip_per_step.mean, "slip"),
        ] {
            assert!(
                (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                "{what} {name}: {a} vs {b}"
            );
        }
    }
    let raw = read("sleap_io_skate1_dlc.csv", &Default::default()).unwrap();
    assert_eq!(raw.format, Format::Dlc);
    assert_eq!(&raw.time[..3], &[0.0, 1.0, 2.0]);
}

/// A Kinovea CSV export of 30 frames at 25 fps with its bare `"Time"` in one of Kinovea's
/// time codes, written as Kinovea writes it (`round(ms)` divided down, seven significant digits).
fn kinovea_in(unit: TimeUnit) -> String {
    let mut text = String::from("\"Time\",\"pelvis/0/X\",\"pelvis/0/Y\"\r\n");
    for k in 0..30 {
        let ms = 40.0 * k as f64;
        let t = match unit {
            TimeUnit::S => ms / 1000.0,
            TimeUnit::Ms => ms,
            TimeUnit::Us => ms * 1000.0,
            TimeUnit::HundredthMin => ms / 600.0,
            TimeUnit::TenThousandthH => ms / 360.0,
            TimeUnit::Frames => k as f64,
        };
        let t = format!("{:.6e}", t).parse::<f64>().unwrap();
        text.push_str(&format!("\"{t}\",\"{}\",\"2\"\r\n", k as f64 * 0.5));
    }
    text
}

#[test]
fn kinovea_time_codes_are_read_when_named_and_refused_when_ambiguous() {
    for unit in TimeUnit::ALL {
        let text = kinovea_in(unit);
        let read = |time_unit| {
            let o = ReadOptions { time_unit, ..cm() };
            track::read_str("k.csv", &text, None, &o).map_err(|e| e.to_string())
        };
        // Named: every time is 40 ms a frame (frame numbers stay frames, for --fps).
        let r = read(Some(unit)).unwrap();
        assert_eq!(r.time_is_frames, unit == TimeUnit::Frames, "{unit:?}");
        let per = if r.time_is_frames { 1.0 } else { 0.04 };
        for (k, t) in r.time.iter().enumerate() {
            // Seven significant digits.
            let want = per * k as f64;
            assert!((t - want).abs() <= 1e-6 * want, "{unit:?}: {t} at {k}");
        }
        // Not named: seconds and milliseconds are detected, the others refused, asking for it.
        match (unit, read(None)) {
            (TimeUnit::S | TimeUnit::Ms, Ok(r)) => assert!((r.time[1] - 0.04).abs() < 1e-12),
            (TimeUnit::S | TimeUnit::Ms, Err(e)) => panic!("{unit:?}: {e}"),
            (_, Ok(r)) => panic!("{unit:?} read as {:?}", &r.time[..3]),
            (_, Err(e)) => {
                one_line(&e, "k.csv", 1, "Time");
                assert!(
                    e.contains("give time_unit (--time-unit), one of s, ms, us, hundredth-min"),
                    "{e}"
                );
            }
        }
    }
}
