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
