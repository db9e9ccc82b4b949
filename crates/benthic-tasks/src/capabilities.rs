//! The table of capabilities: every CLI subcommand and its Python counterpart in the `benthic`
//! package. The CLI's tests check that every clap subcommand is listed here, and the Python
//! package's tests (`crates/benthic-py/tests/test_parity.py`) that every Python name exists, so a
//! subcommand cannot be added to one front end and forgotten in the other.

/// One capability: its subcommand, its Python name and what it does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capability {
    /// The CLI subcommand (`benthic <cli>`).
    pub cli: &'static str,
    /// The Python function of the `benthic` package (`benthic.<python>(...)`).
    pub python: &'static str,
    /// What it does, in a few words.
    pub what: &'static str,
}

/// Every capability, in the order of `benthic --help`. `sweep` is an alias of `study`.
pub const CAPABILITIES: &[Capability] = &[
    Capability {
        cli: "fixed-points",
        python: "fixed_points",
        what: "every fixed point of the step map at one torque, its stability and family",
    },
    Capability {
        cli: "iterate",
        python: "iterate",
        what: "the step map iterated from an initial speed, with the energy of each step",
    },
    Capability {
        cli: "bifurcation",
        python: "bifurcation",
        what: "one-parameter bifurcation diagram (Fig. 3), special points refined",
    },
    Capability {
        cli: "reproduce",
        python: "reproduce",
        what: "every figure and table of the paper, with an index",
    },
    Capability {
        cli: "drag",
        python: "drag",
        what: "bifurcation diagrams under fluid drag (Fig. S2) and the critical drag",
    },
    Capability {
        cli: "two-param",
        python: "two_param",
        what: "fold and period-doubling curves in two parameters, with a regime map",
    },
    Capability {
        cli: "basins",
        python: "basins",
        what: "basins of the slow and fast gaits and the threshold speed between them",
    },
    Capability {
        cli: "orbit-diagram",
        python: "orbit_diagram",
        what: "the attractor over the torque, Lyapunov exponents, the period-doubling cascade",
    },
    Capability {
        cli: "simulate",
        python: "simulate",
        what: "the planar walker in motion: trajectories, leg angles, energy, GIF",
    },
    Capability {
        cli: "kinematics",
        python: "kinematics",
        what: "animal tracking data to Fig. 1C-D and Table 1",
    },
    Capability {
        cli: "robot",
        python: "robot",
        what: "the simulated robot rig of Fig. 6",
    },
    Capability {
        cli: "train",
        python: "train",
        what: "learning the gait with DDPG (Fig. 5, S3, S4)",
    },
    Capability {
        cli: "rollout",
        python: "rollout",
        what: "a policy or a list of commands rolled out in the learning environment",
    },
    Capability {
        cli: "study",
        python: "study",
        what: "the paper's learning studies, parallel, resumable, sharded (alias sweep)",
    },
    Capability {
        cli: "explore",
        python: "explore",
        what: "the interactive explorer served to the browser (Fig. 3, cobweb, walker, basins)",
    },
];

/// The capability of a subcommand (`sweep` finds `study`).
pub fn of_cli(name: &str) -> Option<&'static Capability> {
    let name = if name == "sweep" { "study" } else { name };
    CAPABILITIES.iter().find(|c| c.cli == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_python_names_follow_the_cli() {
        for (i, c) in CAPABILITIES.iter().enumerate() {
            assert!(CAPABILITIES[..i]
                .iter()
                .all(|d| d.cli != c.cli && d.python != c.python));
            assert_eq!(c.python, c.cli.replace('-', "_"), "{c:?}");
            assert!(!c.what.is_empty());
        }
        assert_eq!(of_cli("sweep").unwrap().python, "study");
    }
}
