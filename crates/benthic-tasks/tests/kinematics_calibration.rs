//! A calibration option beside the file's own is used, and said in a warning.

use benthic_tasks::kinematics::{run, KinematicsSettings};

#[test]
fn a_px_per_cm_beside_the_files_is_used_and_said() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/synthetic/skate1_plain.csv");
    let with = |px_per_cm| {
        run(&KinematicsSettings {
            files: vec![file.clone()],
            px_per_cm,
            ..KinematicsSettings::default()
        })
        .unwrap()
    };
    let said = |r: &benthic_tasks::kinematics::KinematicsResult| {
        r.warnings
            .iter()
            .filter(|w| w.contains("overrides the file's px_per_cm"))
            .cloned()
            .collect::<Vec<_>>()
    };
    // The file says 40 pixels a centimetre.
    let own = with(None);
    assert!(said(&own).is_empty(), "{:?}", own.warnings);
    assert!(said(&with(Some(40.0))).is_empty());
    let other = with(Some(30.0));
    let w = said(&other);
    assert_eq!(w.len(), 1, "{:?}", other.warnings);
    assert!(
        w[0].ends_with("skate1_plain.csv: --px-per-cm 30 overrides the file's px_per_cm = 40"),
        "{}",
        w[0]
    );
    // And it is used: lengths scale by 40 / 30.
    let (a, b) = (&own.individuals[0].track, &other.individuals[0].track);
    let (pa, pb) = (a.points[0][10], b.points[0][10]);
    assert!((pb[0] / pa[0] - 40.0 / 30.0).abs() < 1e-12, "{pa:?} {pb:?}");
}

#[test]
fn a_frame_rate_that_is_not_used_or_overrides_the_files_is_said() {
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/synthetic");
    let run_with = |file: std::path::PathBuf, fps| {
        run(&KinematicsSettings {
            files: vec![file],
            fps,
            px_per_cm: Some(40.0),
            ..KinematicsSettings::default()
        })
        .unwrap()
    };
    let said = |r: &benthic_tasks::kinematics::KinematicsResult| {
        r.warnings
            .iter()
            .filter(|w| w.contains("--fps"))
            .cloned()
            .collect::<Vec<_>>()
    };
    // The plain file gives times in seconds (27.5 frames/s): a frame rate beside them is unused.
    let plain = run_with(data.join("skate1_plain.csv"), Some(30.0));
    let w = said(&plain);
    assert_eq!(w.len(), 1, "{:?}", plain.warnings);
    assert!(
        w[0].ends_with(
            "skate1_plain.csv: --fps 30 is not used: the file's time column gives times (its frame rate is 27.5)"
        ),
        "{}",
        w[0]
    );
    assert!((plain.individuals[0].track.fps - 27.5).abs() < 1e-5);
    // DeepLabCut's frame index needs the rate: given, it is used and nothing is said.
    let dlc = run_with(data.join("skate1_dlc.csv"), Some(27.5));
    assert!(said(&dlc).is_empty(), "{:?}", dlc.warnings);
    assert!(dlc.individuals[0].track.time_in_frames);
    // Frame numbers with the file's own `# fps = 27.5`: another rate overrides it, and is said.
    let text = std::fs::read_to_string(data.join("skate1_plain.csv")).unwrap();
    let frames_only: String = text
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                l.to_string()
            } else {
                let mut cells: Vec<&str> = l.split(',').collect();
                cells.remove(1);
                cells.join(",")
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("frames.csv");
    std::fs::write(&file, frames_only).unwrap();
    assert!(said(&run_with(file.clone(), None)).is_empty());
    assert!(said(&run_with(file.clone(), Some(27.5))).is_empty());
    let other = run_with(file, Some(55.0));
    let w = said(&other);
    assert_eq!(w.len(), 1, "{:?}", other.warnings);
    assert!(
        w[0].ends_with("frames.csv: --fps 55 overrides the file's fps = 27.5"),
        "{}",
        w[0]
    );
    assert!((other.individuals[0].track.fps - 55.0).abs() < 1e-9);
}
