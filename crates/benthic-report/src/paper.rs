//! The paper's items and numbers, in one place.
//!
//! Every number the paper states that the project reproduces is here as data, with the sentence it
//! comes from; figures, reports and `benthic reproduce` quote these constants and never a copy.

use serde::Serialize;

pub use benthic_paper::*;

/// One entry of the index: a figure or table with the paper's caption.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Entry {
    /// Heading.
    pub title: String,
    /// The paper's caption (or the claim being reproduced).
    pub paper: String,
    /// Images, relative to the output folder.
    pub images: Vec<std::path::PathBuf>,
    /// Markdown body: tables, numbers, notes.
    pub body: String,
    /// Data files, relative to the output folder.
    pub data: Vec<std::path::PathBuf>,
}

/// The data files (CSV, JSON, TOML, Markdown) among `files`, relative to `out`.
pub fn data_files(out: &std::path::Path, files: &crate::Written) -> Vec<std::path::PathBuf> {
    files.with_extensions(out, &["csv", "json", "toml", "md"])
}

/// The PNG and GIF images among `files`, and the data files, relative to `out`.
pub fn images_and_data(
    out: &std::path::Path,
    files: &crate::Written,
) -> (Vec<std::path::PathBuf>, Vec<std::path::PathBuf>) {
    (
        files.with_extensions(out, &["png", "gif"]),
        data_files(out, files),
    )
}

/// How an item is made: into the output folder, quick or at full scale.
pub type Make = fn(&std::path::Path, bool) -> crate::Result<Vec<Entry>>;

/// One item of the paper that `benthic reproduce` makes.
pub struct PaperItem {
    /// Stable id (`reproduce --only fig3,table1`).
    pub id: &'static str,
    /// What it is.
    pub title: &'static str,
    /// The ids of the paper's numbers it is compared with ([`NUMBERS`]).
    pub numbers: &'static [&'static str],
    /// How to make it.
    pub make: Make,
    /// The entries it makes: (entry id, the paper's caption or the sentence reproduced).
    pub captions: &'static [(&'static str, &'static str)],
}

/// Every paper item, in the order of the index.
pub const ITEMS: &[PaperItem] = &[
    PaperItem {
        id: "table1",
        title: "Fig. 1C-D, Table 1: kinematics pipeline",
        numbers: &["skate_speed_low", "skate_speed_high"],
        make: crate::kinematics::entries,
        captions: &[
            (
                "fig1cd-table1",
                "C, Trajectory of the pelvic girdle (black line) as a function of dimensionless position with footsteps (circles). D, Left and right leg angles alpha as a function of dimensionless time and mean foot placement angle alpha0. The inset shows the dimensionless speed of the pelvic girdle as a function of dimensionless time with v* (dashed line) the approximate lower speed bound during steady state locomotion. Table 1: Mean (bold) and standard deviation (parentheses) of kinematic data from 3 individual skates. Data averaged over 10 steps in experiment excluding initial acceleration.",
            ),
        ],
    },
    PaperItem {
        id: "fig2",
        title: "Fig. 1C-D (model), Fig. 2A-B: the walker in motion, the impact, and the two coexisting gaits",
        numbers: &[],
        make: crate::reproduce::simulation_entries,
        captions: &[
            (
                "fig1cd-model",
                "The model predicts undulatory behavior of the system body with a regular foot placement pattern which is also observed in the animal. (Fig. 1C: trajectory with footsteps; Fig. 1D: left and right leg angles against dimensionless time with the mean placement angle alpha0, and the speed.) The GIF is Fig. 2B in motion.",
            ),
            (
                "fig2a",
                "The leg transition is modelled with an inelastic impact where the post-impact speed v+ is obtained by a projection of the pre-impact speed v- to the line perpendicular to the attaching leg direction.",
            ),
            (
                "fig2b",
                "Model sketch at three subsequent dimensionless times. Point mass m with moment of inertia I is constrained in its motion by a connected massless leg with length L to rotate around current active contact point c.",
            ),
            (
                "bistability",
                "For gamma <= 0.2 we found two solution branches that coexist... the upper branch for gamma < 0.2 is not reachable from rest with the bipedal control strategy, and the system will always converge to the lower, slower and less efficient branch. To switch to the upper branch, one has to literally leap onto it.",
            ),
        ],
    },
    PaperItem {
        id: "fig3",
        title: "Fig. 3: bifurcation diagrams, the zero-cost gaits, the robot's alpha0",
        numbers: &["fold_gamma", "period_doubling_gamma", "robot_fold_gamma"],
        make: crate::reproduce::fig3_entries,
        captions: &[
            (
                "fig3",
                "Bifurcation diagram with nondimensional torque gamma = T/omega^2 L^2 m for a fixed foot placement angle alpha0 = 2.25. Black lines are stable fixed-point velocities v*/omega L and blue lines unstable ones. The bifurcation around gamma ~ 0.75 is a period-doubling bifurcation and the solution jumps between the lower and upper black branch.",
            ),
            (
                "zero-cost",
                "For the second solution, recall that delta = 2 alpha0 - v* - gamma/2 - pi which implies v* = 2 alpha0 - n pi, n in Z. For n = 1 the solution corresponds to the energy-optimal gait... there are an infinite number of energy-optimal gaits.",
            ),
            (
                "fig3-robot",
                "The coexistence of fixed points at gamma < 0.13 was tested by initializing the robot from rest and with a flying start (Fig. 6C uses the model's diagram for alpha0 = 2.15).",
            ),
        ],
    },
    PaperItem {
        id: "fig5",
        title: "Fig. 5, S3, S4 and the Fig. 3 circles: learning the gait",
        numbers: &[
            "episode_one_legged",
            "episode_two_legged",
            "episode_alternating",
        ],
        make: crate::learning::entries,
        captions: &[
            (
                "fig5",
                "Training progress of one instance of the reinforcement learning agent for the little skate model with center of mass trajectories and footsteps at different episodes during learning.",
            ),
            (
                "figS4",
                "Control parameters of best episode learned from the DDPG agent as a function of step number. This solution corresponds to RL path shown in Fig.3.",
            ),
            (
                "fig3-circles",
                "Black circles show consecutive steps of the optimized reinforcement learning policy.",
            ),
        ],
    },
    PaperItem {
        id: "study",
        title: "Methods: the hyperparameter and reward-weight studies",
        numbers: &[
            "hyperparameter_converged",
            "hyperparameter_runs",
            "weights_best_converged",
            "weights_runs",
            "alternating_fraction",
        ],
        make: crate::study::entries,
        captions: &[
            (
                "study-hyperparameters",
                "To test the effects of learning parameters on the converged solution we ran combinations of values for noise variance {0.1,0.2,0.3}, discount factor {0.8,0.9,0.99} and learning rates {5e-2,5e-3,5e-4}. We ran the RL routine for 5000 episodes ... and found convergence to the optimal bipedal gait in 17 of 27 cases ... (all routines with learning rates of 5e-2 did not converge).",
            ),
            (
                "study-reward-weights",
                "We further asked, whether changing the relative weight of the two terms in the reward function (eq:reward) had an effect on the optimal solution of the gait. We ran 20 learning routines of 5000 episodes each and weighted the terms 1:3, 1:1, and 3:1. The solution yielding the highest reward was again of the type shown in Fig. 5 (left-right alternating strategy) and was found in 16 of 20 cases.",
            ),
        ],
    },
    PaperItem {
        id: "algorithms",
        title: "Beyond the paper: DDPG, TD3 and SAC on the paired seeds (stored studies)",
        numbers: &[],
        make: crate::study::algorithms_entries,
        captions: &[
            (
                "algorithms",
                "Not in the paper, which trained DDPG only: which of DDPG, TD3 (Fujimoto et al. 2018) and SAC (Haarnoja et al. 2018) learns the zero-cost alternating gait most reliably, each trained from the same seeds with the other settings at the defaults.",
            ),
        ],
    },
    PaperItem {
        id: "fig6",
        title: "Fig. 6B, 6C: the robot rig",
        numbers: &[
            "robot_fold_gamma",
            "robot_flying_start_mean",
            "robot_flying_start_sd",
        ],
        make: crate::robot::entries,
        captions: &[
            (
                "fig6c",
                "Experimental fixed-point velocities as a function of nondimensional torque gamma. The shaded region is the range of observed little skate speeds. Insets show a selection of experimental trajectories of the center of mass (black line) as a function of dimensionless position with footsteps (circles). ... The observed locomotion speeds are low when started from rest for gamma < 0.13, but converge to the upper branch of the bifurcation diagram for gamma > 0.13.",
            ),
            (
                "fig6b",
                "Bottom-up view of sequence of robot walking gait for two cases initialized from rest. The black line indicates the center of mass trajectory of the robot. Circles indicate closed leg contact points for corresponding picture. Scale bar 5cm. (gamma = 0.123 and gamma = 0.148)",
            ),
            (
                "fig6c-back-emf",
                "The parameter gamma was tuned by changing the leg torque exerted by the DC motors, which was controlled by adjusting the supplied voltage set by the motor controller.",
            ),
        ],
    },
    PaperItem {
        id: "figS2",
        title: "Fig. S2: drag, and the critical drag",
        numbers: &["critical_cd"],
        make: crate::dynamics::drag,
        captions: &[
            (
                "figS2",
                "Bifurcation diagram with fluid drag for various drag coefficients. Bifurcation diagram as a function of nondimensional torque gamma = T/omega^2 L^2 m. Black lines are stable fixed-point velocities v*/omega L and blue lines unstable ones. Equations for the fixed points are obtained by using (7) in (2). As Cd -> 0 the bifurcation diagram approaches the result shown in Fig. 3. (Main text: around Cd ~ 1.08 the bistable region disappears completely.)",
            ),
        ],
    },
    PaperItem {
        id: "two-param",
        title: "Beyond the paper: two-parameter diagrams",
        numbers: &[],
        make: crate::dynamics::two_param,
        captions: &[
            (
                "two-param",
                "Not in the paper: the fold (saddle-node) and period-doubling bifurcations of Fig. 3 continued in two parameters; the heat map counts stable fixed points and the period of the attractor reached from rest.",
            ),
        ],
    },
    PaperItem {
        id: "basins",
        title: "Beyond the paper: basins of the two gaits",
        numbers: &[],
        make: crate::dynamics::basins,
        captions: &[
            (
                "basins",
                "The coexistence of fixed points at gamma < 0.13 was tested by initializing the robot from rest and with a flying start, i.e. an initial nonzero velocity. As expected we observed two steady solutions: a slow and a fast gait.",
            ),
        ],
    },
    PaperItem {
        id: "orbit-diagram",
        title: "Beyond the paper: the orbit diagram",
        numbers: &[],
        make: crate::dynamics::orbit_diagram,
        captions: &[
            (
                "orbit-diagram",
                "Lastly, at around gamma ~ 0.75 a period doubling bifurcation occurs, and the system jumps between two solution branches for gamma > 0.75. (What lies beyond is not in the paper.)",
            ),
        ],
    },
];

/// The paper's items `benthic reproduce` does not make, each with why: (item, why). The index
/// lists them, so that a reader can tell a missing figure from a forgotten one.
pub const NOT_MADE: &[(&str, &str)] = &[
    (
        "Fig. 1A-B",
        "photographs of a little skate (a ventral view, and a walking sequence from the videos of Jung et al. 2018): images, not data. Fig. 1C-D are made from tracker files above.",
    ),
    (
        "Fig. S1",
        "the leg angles and speed of skates A and B, from the same videos, which are not distributed. The pipeline draws the same figure (fig1d) for each synthetic skate above, and for a user's own tracker files (`benthic kinematics`).",
    ),
    (
        "Fig. 6A and the supplement's set-up sketch",
        "a photograph of the robot and a drawing of the rig (glass plate, camera below, supporting beam on a sliding rod). The simulated rig of Fig. 6B-C models that set-up (docs/robot.md).",
    ),
];

/// The caption of an entry id (empty for an unknown id, which a test rules out).
pub fn caption(id: &str) -> &'static str {
    all_captions()
        .find(|(i, _)| *i == id)
        .map_or("", |(_, c)| c)
}

/// Every entry's (id, caption), item by item in the order of the index.
pub fn all_captions() -> impl Iterator<Item = &'static (&'static str, &'static str)> {
    ITEMS.iter().flat_map(|i| i.captions.iter())
}

/// The items as `reproduce --list --json` prints them: id, title, the paper's numbers and the
/// entries it makes with their captions.
pub fn items_json(items: &[&PaperItem]) -> Vec<serde_json::Value> {
    items
        .iter()
        .map(|i| {
            let numbers: Vec<serde_json::Value> = i
                .numbers
                .iter()
                .filter_map(|id| NUMBERS.iter().find(|n| n.id == *id))
                .map(|n| serde_json::json!({"id": n.id, "value": n.value, "what": n.what}))
                .collect();
            let captions: Vec<serde_json::Value> = i
                .captions
                .iter()
                .map(|(id, text)| serde_json::json!({"entry": id, "paper": text}))
                .collect();
            serde_json::json!({
                "id": i.id,
                "title": i.title,
                "paper_numbers": numbers,
                "entries": captions,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_id_is_unique_and_every_reference_resolves() {
        let mut ids: Vec<&str> = ITEMS.iter().map(|i| i.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), ITEMS.len());
        for i in ITEMS {
            for n in i.numbers {
                assert!(number(n).is_some(), "{}: unknown paper number {n}", i.id);
            }
        }
        let mut caps: Vec<&str> = all_captions().map(|c| c.0).collect();
        let declared = caps.len();
        caps.sort_unstable();
        caps.dedup();
        assert_eq!(caps.len(), declared, "an entry id is declared twice");
        // Every caption an entry asks for is declared, and every declared one is asked for.
        let mut called = Vec::new();
        for file in [
            include_str!("dynamics.rs"),
            include_str!("kinematics.rs"),
            include_str!("learning.rs"),
            include_str!("reproduce.rs"),
            include_str!("robot.rs"),
            include_str!("study.rs"),
        ] {
            for part in file.split("paper::caption(\"").skip(1) {
                let id = &part[..part.find('"').unwrap()];
                assert!(!caption(id).is_empty(), "no caption {id}");
                called.push(id);
            }
        }
        for (id, _) in all_captions() {
            assert!(
                called.contains(id),
                "caption {id} is declared but no entry uses it"
            );
        }
    }

    #[test]
    fn table1_is_printed_as_in_the_paper() {
        let t = table1_markdown();
        assert!(
            t.contains("| 1 | **1.3** (0.2) | **162°** (34°) | **2.19** (0.7) | **0.088** (0.1) |")
        );
        assert!(t.contains(
            "| 3 | **1.24** (0.3) | **186°** (10°) | **2.33** (0.02) | **0.006** (0.06) |"
        ));
    }
}
