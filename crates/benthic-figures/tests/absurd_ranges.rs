//! A figure of absurd or non-finite data is refused with an error naming the axis range; it never
//! reaches plotters' tick search, which does not end on ranges near `f64::MAX` (issue: `simulate
//! --gamma 1e308` hung while drawing).

use benthic_figures::cobweb::CobwebFigure;
use benthic_figures::{to_png, to_svg};

fn cobweb(v_max: f64, curve: Vec<(f64, f64)>) -> CobwebFigure {
    CobwebFigure {
        curve,
        paths: Vec::new(),
        fixed: Vec::new(),
        v_max,
        title: "test".into(),
    }
}

#[test]
fn huge_and_non_finite_ranges_are_refused_in_one_line() {
    for v_max in [1e300, f64::INFINITY, f64::NAN] {
        let fig = cobweb(v_max, vec![(0.0, 0.0), (1.0, 1.0)]);
        let e = to_svg(&fig).unwrap_err().to_string();
        assert!(e.contains("axis range"), "{e}");
        assert!(!e.contains('\n'));
        assert!(to_png(&fig).is_err());
    }
}

#[test]
fn ordinary_and_empty_ranges_still_draw() {
    let fig = cobweb(2.0, vec![(0.0, 0.0), (1.0, 0.5), (2.0, 1.5)]);
    assert!(to_svg(&fig).unwrap().contains("<svg"));
    // All data equal (an empty range) is widened, not refused.
    let fig = cobweb(0.0, vec![(0.0, 0.0)]);
    assert!(to_svg(&fig).is_ok());
}
