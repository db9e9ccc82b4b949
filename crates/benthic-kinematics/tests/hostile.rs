//! Hostile input (issue 14): for any bytes, and for valid files with a few bytes changed, every
//! reader (each format and detection) and `prepare` return `Ok` with finite numbers or an error
//! of one line, never panic, and finish quickly. Plus the bad cases the fuzzers and the issue name.

use benthic_kinematics::synth::{self, Rig};
use benthic_kinematics::track::{self, Format, PrepareOptions, ReadOptions};
use proptest::prelude::*;
use std::time::{Duration, Instant};

/// A generous bound: the files here are small, every call takes microseconds.
const BOUND: Duration = Duration::from_secs(10);

fn given() -> PrepareOptions {
    PrepareOptions {
        px_per_cm: Some(40.0),
        fps: Some(27.5),
        min_frames: 2,
        ..PrepareOptions::default()
    }
}

/// Every entry point on `text`; panics (fails the property) on a message of several lines, a
/// non-finite result or a slow call.
fn all_entry_points(text: &str) {
    let formats = Format::ALL.into_iter().map(Some).chain([None]);
    for f in formats {
        let start = Instant::now();
        match track::read_str("h.csv", text, f, &ReadOptions::default()) {
            Err(e) => assert_one_line(&e.to_string()),
            Ok(raw) => {
                for o in [PrepareOptions::default(), given()] {
                    match track::prepare(&raw, &o) {
                        Err(e) => assert_one_line(&e.to_string()),
                        Ok(t) => {
                            assert!(t.fps.is_finite() && t.time.iter().all(|x| x.is_finite()));
                            assert!(t
                                .points
                                .iter()
                                .flatten()
                                .all(|p| p.iter().all(|x| x.is_finite())));
                        }
                    }
                }
            }
        }
        assert!(start.elapsed() < BOUND, "{f:?} took {:?}", start.elapsed());
    }
}

fn assert_one_line(m: &str) {
    assert!(!m.is_empty() && !m.contains('\n'), "not one line: {m:?}");
}

/// Short valid files of every format (the first 40 frames of a synthetic track).
fn seeds() -> Vec<String> {
    let rig = Rig::default();
    let sim = synth::simulate(&synth::default_individuals()[0], &rig, true);
    let cut = |s: String| s.lines().take(45).collect::<Vec<_>>().join("\n") + "\n";
    vec![
        cut(synth::write_plain(&sim, &rig)),
        cut(synth::write_kinovea(&sim, &rig)),
        cut(synth::write_dlc(&sim, &rig)),
    ]
}

/// Applies byte edits (position, byte, kind: replace, insert, delete) to `text`.
fn mutate(text: &str, edits: &[(usize, u8, u8)]) -> String {
    let mut b = text.as_bytes().to_vec();
    for &(at, byte, kind) in edits {
        if b.is_empty() {
            b.push(byte);
            continue;
        }
        let i = at % b.len();
        match kind % 3 {
            0 => b[i] = byte,
            1 => b.insert(i, byte),
            _ => {
                b.remove(i);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// Bytes that matter to the readers, so random text reaches past the first check.
fn interesting() -> impl Strategy<Value = u8> {
    prop_oneof![
        any::<u8>(),
        prop::sample::select(b",;\t\n#.-0123456789eExyXY=()/_ ".to_vec()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_bytes_give_ok_or_one_line(data in prop::collection::vec(interesting(), 0..600)) {
        all_entry_points(&String::from_utf8_lossy(&data));
    }

    #[test]
    fn mutated_files_give_ok_or_one_line(
        seed in 0..3usize,
        edits in prop::collection::vec((any::<usize>(), interesting(), any::<u8>()), 1..12),
    ) {
        let seeds = seeds();
        all_entry_points(&mutate(&seeds[seed], &edits));
    }

    #[test]
    fn prefixes_of_files_give_ok_or_one_line(seed in 0..3usize, cut in any::<usize>()) {
        let s = &seeds()[seed];
        let mut n = cut % (s.len() + 1);
        while !s.is_char_boundary(n) {
            n -= 1;
        }
        all_entry_points(&s[..n]);
    }
}

fn read(text: &str, f: Option<Format>) -> Result<track::RawTrack, String> {
    track::read_str("h.csv", text, f, &ReadOptions::default()).map_err(|e| e.to_string())
}

const HEADER: &str = "frame,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y";

#[test]
fn a_row_with_more_or_fewer_fields_than_the_header_is_refused() {
    let more = format!("# units = cm\n{HEADER}\n0,0.0,1,2,1,4,0,1,2,1\n1,0.1,1,2,1,4,0,1,2,1,7\n");
    let e = read(&more, None).unwrap_err();
    assert_eq!(
        e,
        "h.csv: row 4, column 11: 11 fields where the header has 10"
    );
    let fewer = format!("# units = cm\n{HEADER}\n0,0.0,1,2,1,4,0,1,2\n");
    let e = read(&fewer, None).unwrap_err();
    assert_eq!(
        e,
        "h.csv: row 3, column right_foot_y: 9 fields where the header has 10"
    );
    let dlc = "scorer,S,S,S\nbodyparts,a,a,a\ncoords,x,y,likelihood\n0,1,2,0.9,5\n";
    let e = read(dlc, None).unwrap_err();
    assert_eq!(e, "h.csv: row 4, column 5: 5 fields where the header has 4");
    let kinovea = "Time (ms);a/X (cm);a/Y (cm)\n0;1;2\n40;1\n";
    let e = read(kinovea, None).unwrap_err();
    assert_eq!(
        e,
        "h.csv: row 3, column a/Y (cm): 2 fields where the header has 3"
    );
}

#[test]
fn a_body_part_named_twice_is_refused() {
    let plain = "# units = cm\nframe,time_s,a_x,a_y,a_x,a_y\n0,0,1,2,3,4\n";
    let e = read(plain, None).unwrap_err();
    assert!(e.contains("body part \"a\" is named twice"), "{e}");
    let dlc = "scorer,S,S,S,S\nbodyparts,a,a,a,a\ncoords,x,y,likelihood,x\n0,1,2,0.9,5\n";
    let e = read(dlc, None).unwrap_err();
    assert!(e.contains("body part \"a\" is named twice"), "{e}");
    // In the parts asked for.
    let raw = read(&seeds()[0], None).unwrap();
    let mut o = PrepareOptions::default();
    o.parts.mouth = "pelvis".into();
    let e = track::prepare(&raw, &o).unwrap_err().to_string();
    assert!(
        e.contains("\"pelvis\" is named twice in the parts list"),
        "{e}"
    );
}

#[test]
fn dlc_likelihoods_above_1_are_read_and_negative_ones_refused() {
    // SLEAP's scores, written in DeepLabCut's layout by movement, exceed 1.
    let dlc =
        |p: &str| format!("scorer,S,S,S\nbodyparts,a,a,a\ncoords,x,y,likelihood\n0,1,2,{p}\n");
    let raw = read(&dlc("1.5"), None).unwrap();
    assert_eq!(raw.parts[0].points, vec![Some([1.0, 2.0])]);
    let e = read(&dlc("-0.1"), None).unwrap_err();
    assert_eq!(
        e,
        "h.csv: row 4, column a likelihood: likelihood -0.1 is negative"
    );
}

#[test]
fn a_huge_jump_in_time_is_refused_before_the_grid_is_allocated() {
    let mut text = format!("# units = cm\n{HEADER}\n");
    for k in 0..30 {
        let t = if k == 29 { 1e15 } else { k as f64 * 0.01 };
        text.push_str(&format!("{k},{t},1,2,1,4,0,1,2,1\n"));
    }
    let raw = read(&text, None).unwrap();
    let mut o = PrepareOptions {
        max_gap: usize::MAX,
        ..PrepareOptions::default()
    };
    let e = track::prepare(&raw, &o).unwrap_err().to_string();
    assert!(e.contains("frames on the regular time grid"), "{e}");
    o.max_gap = 5;
    let e = track::prepare(&raw, &o).unwrap_err().to_string();
    assert!(e.contains("consecutive missing frames"), "{e}");
}

#[test]
fn bad_options_and_tiny_frame_rates_are_refused() {
    let raw = read(&seeds()[2], None).unwrap();
    for fps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let o = PrepareOptions {
            fps: Some(fps),
            px_per_cm: Some(40.0),
            ..PrepareOptions::default()
        };
        let e = track::prepare(&raw, &o).unwrap_err().to_string();
        assert!(e.starts_with("invalid fps"), "{e}");
    }
    // Frame numbers over a tiny frame rate: finite times or an error, never infinite ones.
    for fps in [1e-300, f64::MIN_POSITIVE] {
        let o = PrepareOptions {
            fps: Some(fps),
            px_per_cm: Some(40.0),
            ..PrepareOptions::default()
        };
        match track::prepare(&raw, &o) {
            Ok(t) => assert!(t.fps.is_finite() && t.time.iter().all(|x| x.is_finite())),
            Err(e) => assert_one_line(&e.to_string()),
        }
    }
    // One frame is not a track, whatever min_frames says.
    let one = format!("# units = cm\n{HEADER}\n0,0.0,1,2,1,4,0,1,2,1\n");
    let raw = read(&one, None).unwrap();
    let o = PrepareOptions {
        min_frames: 0,
        ..PrepareOptions::default()
    };
    let e = track::prepare(&raw, &o).unwrap_err().to_string();
    assert_eq!(e, "h.csv: frames: 1 found, at least 2 needed");
    // Frame numbers are whole and from 0: a fraction or a negative frame is refused by row.
    let frames =
        "frame,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y";
    for (bad, row) in [("2", 5), ("2.5", 5), ("-1", 3)] {
        let rows: Vec<String> = ["0", "1", "2", "3"]
            .iter()
            .enumerate()
            .map(|(k, f)| {
                let f = if k + 3 == row { bad } else { f };
                format!("{f},1,2,1,4,0,1,2,1")
            })
            .collect();
        let text = format!("# units = cm\n{frames}\n{}\n", rows.join("\n"));
        let o = PrepareOptions {
            fps: Some(30.0),
            min_frames: 2,
            ..PrepareOptions::default()
        };
        // The reader refuses a bad frame of its frame column, `prepare` one of any other source.
        let prepared =
            read(&text, None).and_then(|raw| track::prepare(&raw, &o).map_err(|e| e.to_string()));
        if bad == "2" {
            assert!(prepared.is_ok(), "whole frames are a track");
            continue;
        }
        let e = prepared.unwrap_err();
        assert!(
            e.contains(&format!("row {row}"))
                && e.ends_with(&format!("frame {bad} is not a whole frame number from 0")),
            "{e}"
        );
    }
}

/// Inputs the fuzzers found (kept in tests/data/fuzz, also among the fuzz seeds): each must now
/// give `Ok` or one line, with and without the options the fuzz targets add.
#[test]
fn inputs_the_fuzzers_found() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        all_entry_points(&text);
        let opts = ReadOptions {
            units: Some(track::LengthUnit::Cm),
            individual: Some("track_0".into()),
            ..ReadOptions::default()
        };
        for f in Format::ALL.into_iter().map(Some).chain([None]) {
            if let Err(e) = track::read_str("h.csv", &text, f, &opts) {
                assert_one_line(&e.to_string());
            }
        }
        n += 1;
    }
    assert!(n >= 2, "the fuzz inputs are missing from {}", dir.display());
}

/// A quoted header cell with a line break (which no tracker writes) is named on one line.
#[test]
fn a_quoted_line_break_in_a_header_stays_on_one_line() {
    let text = "\"Time\";\"pelvis/0/X\";\"pel\nvis/0/Y\"\n\"0\";\"1,0\";\"2,0\"\n";
    let e = read(text, Some(Format::Kinovea)).unwrap_err();
    assert_one_line(&e);
    assert!(e.contains("pel\\nvis"), "{e}");
}

/// Coordinates near `f64::MAX` (finite, so they passed the finiteness check) overflowed the
/// LOESS's FFT and panicked in `benthic kinematics` and Python's `benthic.kinematics`: `prepare`
/// refuses any coordinate beyond `MAX_COORDINATE_CM` after calibration, naming the row and the
/// part's columns.
#[test]
fn absurd_coordinates_are_refused_naming_row_and_part() {
    let plain = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../data/synthetic/skate1_plain.csv"),
    )
    .unwrap();
    // Two frames of the pelvis at 1.7e308 px, and the same track in cm at 1e308.
    let huge = |text: &str, value: &str| -> String {
        text.lines()
            .map(|l| {
                let mut cells: Vec<&str> = l.split(',').collect();
                if matches!(cells.first(), Some(&"100") | Some(&"101")) {
                    cells[2] = value;
                }
                cells.join(",") + "\n"
            })
            .collect()
    };
    let cm = plain
        .replace("# units = px", "# units = cm")
        .replace("# px_per_cm = 40\n", "# calibrated\n");
    for (text, value) in [
        (huge(&plain, "1.7e308"), "1.7e308"),
        (huge(&cm, "1e308"), "1e308"),
    ] {
        let raw = read(&text, Some(Format::Plain)).unwrap();
        let e = match track::prepare(&raw, &PrepareOptions::default()) {
            Ok(_) => panic!("a pelvis at {value} was prepared"),
            Err(e) => e.to_string(),
        };
        assert_one_line(&e);
        assert!(
            e.starts_with("h.csv: row 110, column pelvis_x / pelvis_y: "),
            "{e}"
        );
        assert!(e.contains(value) && e.contains("at most 1e9 cm"), "{e}");
    }
    // Arrays (Python's benthic.kinematics.reduce): frame k is row k + 1.
    let names: Vec<String> = ["pelvis", "mouth", "left_foot", "right_foot"]
        .map(String::from)
        .to_vec();
    let mut points = Vec::new();
    for k in 0..100 {
        let x = if k == 50 || k == 51 {
            1.7e308
        } else {
            k as f64
        };
        let k = k as f64;
        points.extend([x, 0.0, k + 1.0, 0.0, k, 1.0, k, -1.0]);
    }
    let time: Vec<f64> = (0..100).map(|k| k as f64 * 0.04).collect();
    let units = track::LengthUnit::Cm.units();
    let raw =
        track::RawTrack::from_arrays("track", Some(&time), &names, &points, None, units, false)
            .unwrap();
    let e = track::prepare(&raw, &PrepareOptions::default()).map(|_| ());
    assert_eq!(
        e.unwrap_err().to_string(),
        "track: row 51, column pelvis x / pelvis y: the point (1.7e308, 0) is (1.7e308, 0) cm: expected coordinates of at most 1e9 cm (10,000 km) in magnitude"
    );
    // At the bound the track is prepared.
    let raw = read(&huge(&cm, "1e9"), Some(Format::Plain)).unwrap();
    assert!(track::prepare(&raw, &PrepareOptions::default()).is_ok());
    assert_eq!(track::MAX_COORDINATE_CM, 1e9);
}
