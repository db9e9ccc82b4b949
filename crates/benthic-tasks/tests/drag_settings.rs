//! The critical drag takes only the settings that locate the cusp: a drag or a range given for the
//! diagrams is refused by name, as `benthic drag --critical --cd ...` is, not silently ignored.

use benthic_tasks::drag::{critical, run, DragSettings};

#[test]
fn the_critical_drag_refuses_the_diagrams_settings_by_name() {
    let base = DragSettings::default();
    let cases = [
        (
            "cd",
            DragSettings {
                cd: vec![0.3],
                ..base.clone()
            },
        ),
        (
            "kappa",
            DragSettings {
                kappa: Some(vec![0.1]),
                ..base.clone()
            },
        ),
        (
            "gamma_max",
            DragSettings {
                gamma_max: 1.0,
                ..base.clone()
            },
        ),
        (
            "v_max",
            DragSettings {
                v_max: 4.0,
                ..base.clone()
            },
        ),
    ];
    for (name, s) in cases {
        let e = critical(&s).unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("{name} is not a setting of the critical drag")),
            "{e}"
        );
    }
    // The defaults and the cusp's own settings pass, with the paper's cusp (kappa_c about 0.21).
    let c = critical(&DragSettings {
        alpha0: 2.25,
        ..base
    })
    .unwrap();
    assert!(
        (c.chosen.1.kappa - 0.2137).abs() < 1e-3,
        "{}",
        c.chosen.1.kappa
    );
}

#[test]
fn the_diagrams_still_take_every_setting() {
    let s = DragSettings {
        cd: vec![0.3],
        gamma_max: 0.5,
        v_max: 2.5,
        ..DragSettings::default()
    };
    let r = run(&s).unwrap();
    assert_eq!(r.cases.len(), 1);
    assert_eq!(
        r.critical.chosen.1.kappa,
        critical(&DragSettings::default()).unwrap().chosen.1.kappa
    );
}
