//! The numbers the paper states, as data, in one place: every crate that compares with the paper
//! (the learning study's report, the robot figure's skate band, the reproduce index) reads them
//! from here.

#![forbid(unsafe_code)]

use serde::Serialize;

/// A number the paper states, with its context.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperNumber {
    /// A short stable name.
    pub id: &'static str,
    /// The value as the paper gives it (a rounded number, a count, a bound).
    pub value: f64,
    /// What it is and where the paper says it.
    pub what: &'static str,
}

/// "Around Cd ~ 1.08 the bistable region disappears completely" (main text, drag).
pub const PAPER_CRITICAL_CD: f64 = 1.08;

/// Every number of the paper the project compares with.
pub const NUMBERS: &[PaperNumber] = &[
    PaperNumber {
        id: "lr_5e-2_converged",
        value: 0.0,
        what: "Methods: all routines with learning rates of 5e-2 did not converge",
    },
    PaperNumber {
        id: "lr_5e-2_runs",
        value: 9.0,
        what: "Methods: 9 of the 27 hyperparameter runs at learning rate 5e-2",
    },
    PaperNumber {
        id: "episodes_per_run",
        value: 5000.0,
        what: "Methods: the RL routine ran for 5000 episodes",
    },
    PaperNumber {
        id: "total_runs",
        value: 50.0,
        what: "Results: about 50 runs in all",
    },
    PaperNumber {
        id: "fold_gamma",
        value: 0.2,
        what: "Fig. 3: two branches coexist for gamma <= 0.2 (alpha0 = 2.25)",
    },
    PaperNumber {
        id: "period_doubling_gamma",
        value: 0.75,
        what: "Fig. 3: a period-doubling bifurcation around gamma ~ 0.75",
    },
    PaperNumber {
        id: "robot_fold_gamma",
        value: 0.13,
        what: "Fig. 6C: from rest the robot stays slow below gamma ~ 0.13 (alpha0 = 2.15)",
    },
    PaperNumber {
        id: "robot_fig6b_slow_gamma",
        value: 0.123,
        what: "Fig. 6B: two trials from rest, the slow one at gamma = 0.123",
    },
    PaperNumber {
        id: "robot_fig6b_fast_gamma",
        value: 0.148,
        what: "Fig. 6B: two trials from rest, the fast one at gamma = 0.148",
    },
    PaperNumber {
        id: "critical_cd",
        value: PAPER_CRITICAL_CD,
        what: "Fig. S2: around Cd ~ 1.08 the bistable region disappears",
    },
    PaperNumber {
        id: "skate_speed_low",
        value: 1.1,
        what: "Discussion: steady skate speeds v* in [1.1, 1.26]",
    },
    PaperNumber {
        id: "skate_speed_high",
        value: 1.26,
        what: "Discussion: steady skate speeds v* in [1.1, 1.26]",
    },
    PaperNumber {
        id: "hyperparameter_converged",
        value: 17.0,
        what: "Methods: convergence to the bipedal gait in 17 of 27 hyperparameter runs",
    },
    PaperNumber {
        id: "hyperparameter_runs",
        value: 27.0,
        what: "Methods: noise x discount x learning rate, 3 x 3 x 3 runs",
    },
    PaperNumber {
        id: "weights_best_converged",
        value: 16.0,
        what: "Methods: the best reward weighting found the gait in 16 of 20 runs",
    },
    PaperNumber {
        id: "weights_runs",
        value: 20.0,
        what: "Methods: 20 runs of 5000 episodes over the weightings 1:3, 1:1, 3:1",
    },
    PaperNumber {
        id: "alternating_fraction",
        value: 0.7,
        what: "Results: about 70 % of about 50 runs alternating",
    },
    PaperNumber {
        id: "episode_one_legged",
        value: 4.0,
        what: "Fig. 5: a one-legged gait by episode ~4",
    },
    PaperNumber {
        id: "episode_two_legged",
        value: 200.0,
        what: "Fig. 5: a two-legged gait by episode ~200",
    },
    PaperNumber {
        id: "episode_alternating",
        value: 600.0,
        what: "Fig. 5: a periodic alternating gait by episode ~600",
    },
    PaperNumber {
        id: "robot_flying_start_mean",
        value: 2.4,
        what: "Methods: flying starts at v = 2.4 on average",
    },
    PaperNumber {
        id: "robot_flying_start_sd",
        value: 0.4,
        what: "Methods: flying starts with standard deviation 0.4",
    },
];

/// The paper's number with this id.
pub fn number(id: &str) -> Option<f64> {
    NUMBERS.iter().find(|n| n.id == id).map(|n| n.value)
}

/// The paper's number with this id, for ids known at compile time.
///
/// An unknown id is a defect of the caller: debug builds panic with the id, release builds return
/// NaN. The test `tests/registry_ids.rs` checks every `paper("...")` and `count("...")` call site
/// of the workspace against [`NUMBERS`], so none ships.
pub fn paper(id: &str) -> f64 {
    match number(id) {
        Some(v) => v,
        None => {
            if cfg!(debug_assertions) {
                panic!("unknown paper number {id:?}: not in benthic_paper::NUMBERS");
            }
            f64::NAN
        }
    }
}

/// A count the paper states, for ids known at compile time.
pub fn count(id: &str) -> usize {
    paper(id) as usize
}

/// The paper's Table 1: per skate, `(mean, sd)` of v_m, phi (deg), alpha_p (rad) and slip per step
/// (in leg lengths), averaged over 10 steps excluding the initial acceleration.
pub const TABLE1: [[(f64, f64); 4]; 3] = [
    [(1.3, 0.2), (162.0, 34.0), (2.19, 0.7), (0.088, 0.1)],
    [(1.38, 0.16), (170.0, 10.0), (2.21, 0.1), (0.12, 0.14)],
    [(1.24, 0.3), (186.0, 10.0), (2.33, 0.02), (0.006, 0.06)],
];

/// The paper's Table 1 in its own layout (bold mean, sd in parentheses), as printed.
pub fn table1_markdown() -> String {
    let mut s =
        String::from("| Skate | v_m | phi | alpha_p | slip/step |\n|---|---|---|---|---|\n");
    for (k, [v, phi, a, slip]) in TABLE1.iter().enumerate() {
        s += &format!(
            "| {} | **{}** ({}) | **{}°** ({}°) | **{}** ({}) | **{}** ({}) |\n",
            k + 1,
            v.0,
            v.1,
            phi.0,
            phi.1,
            a.0,
            a.1,
            slip.0,
            slip.1
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_counts_are_integers() {
        let mut ids: Vec<&str> = NUMBERS.iter().map(|n| n.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), NUMBERS.len());
        for id in [
            "hyperparameter_converged",
            "hyperparameter_runs",
            "weights_best_converged",
            "weights_runs",
            "lr_5e-2_runs",
            "total_runs",
            "episodes_per_run",
        ] {
            assert_eq!(paper(id).fract(), 0.0, "{id}");
        }
        assert_eq!(count("hyperparameter_converged"), 17);
        assert!(number("no such number").is_none());
    }

    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "unknown paper number \"no such number\"")]
    fn an_unknown_id_panics_in_debug_builds() {
        // Through a variable: the call-site scan of tests/registry_ids.rs reads literals only.
        let id = "no such number";
        paper(id);
    }
}
