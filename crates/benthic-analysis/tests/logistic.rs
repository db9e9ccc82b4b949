//! The continuation is generic: the logistic map, continued with the same code as the step map,
//! from its stable fixed point at `r = 2.5` through the period-doubling cascade.

use benthic_analysis::continuation::{
    fixed_point_branch, follow_period_doublings, ContinuationSettings, SpecialKind,
};
use benthic_analysis::examples::Logistic;
use benthic_analysis::orbit::ContinuableMap;

/// The first period doublings `r_1..r_4` (`r_3`, `r_4`: the known values of the cascade).
const KNOWN: [f64; 4] = [3.0, 3.449489742783178, 3.544090359551922, 3.564407266095432];

#[test]
fn period_doublings_of_the_logistic_map() {
    let settings = ContinuationSettings {
        p_min: 2.5,
        p_max: 3.566,
        v_min: 0.0,
        v_max: 1.0,
        ..Default::default()
    };
    let r0 = 2.5;
    let mut branches = vec![fixed_point_branch(&Logistic, 1.0 - 1.0 / r0, r0, &settings)];
    follow_period_doublings(&Logistic, &mut branches, 8, &settings);
    let periods: Vec<usize> = branches.iter().map(|b| b.period).collect();
    assert_eq!(periods, vec![1, 2, 4, 8]);

    // The period doubling of the period-k branch, for k = 1, 2, 4, 8.
    for (b, known) in branches.iter().zip(KNOWN) {
        let pds: Vec<_> = b
            .special_points
            .iter()
            .filter(|s| s.kind == SpecialKind::PeriodDoubling)
            .collect();
        assert_eq!(pds.len(), 1, "period {}: {pds:?}", b.period);
        let pd = pds[0];
        println!(
            "period {} -> {}: r = {:.15} (error {:.1e})",
            b.period,
            2 * b.period,
            pd.param,
            pd.param - known
        );
        // The bisection refines to ~1e-13; 1e-9 leaves room for other platforms.
        assert!((pd.param - known).abs() < 1e-9, "{pd:?}");
        assert!((pd.multiplier + 1.0).abs() < 1e-9);
        // The orbit is a period-k orbit of the map at the refined r.
        let k = pd.orbit.len();
        for j in 0..k {
            let next = Logistic.value(pd.orbit[j], pd.param);
            assert!((next - pd.orbit[(j + 1) % k]).abs() < 1e-11);
        }
    }

    // The fixed point is x* = 1 - 1/r, stable below r = 3 and unstable above.
    for p in &branches[0].points {
        assert!((p.orbit[0] - (1.0 - 1.0 / p.param)).abs() < 1e-12);
        assert_eq!(
            p.stability.is_stable(),
            p.param < 3.0 - 1e-9 && p.param > 1.0
        );
    }
    let pd1 = &branches[0].special_points[0];
    assert!((pd1.v - 2.0 / 3.0).abs() < 1e-8);
    // Each doubled branch starts at the period doubling it is born at.
    for w in branches.windows(2) {
        let pd = w[0]
            .special_points
            .iter()
            .find(|s| s.kind == SpecialKind::PeriodDoubling)
            .unwrap();
        assert_eq!(w[1].points[0].param, pd.param);
        assert!(w[1].points.iter().all(|p| p.param >= pd.param - 1e-12));
    }
}
