//! One module per subcommand: each has its clap `Args` and a `run`.

pub mod basins;
pub mod bifurcation;
pub mod drag;
pub mod fixed_points;
pub mod iterate;
pub mod kinematics;
pub mod orbit_diagram;
pub mod reproduce;
pub mod robot;
pub mod rollout;
pub mod simulate;
pub mod study;
pub mod train;
pub mod two_param;

use benthic_model::map::ImpactRule;
use benthic_model::stance::SweepModel;
use benthic_tasks::map::MapSettings;

/// Bad input from the user: reported on one line with exit code 2.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::error::Error for InputError {}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// An [`InputError`] as an `anyhow::Error`.
pub fn input_error(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(InputError(msg.into()))
}

/// Whether a long run stopped on a signal after writing its checkpoint.
pub fn is_interrupted(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<benthic_tasks::TaskError>()
            .is_some_and(|t| t.is_interrupted())
            || c.downcast_ref::<benthic_report::ReportError>()
                .is_some_and(|t| t.is_interrupted())
    })
}

/// Makes the output folder `out` the user named; one that cannot be made (a file in its place, a
/// parent that cannot hold folders such as `/proc`) or written in (no permission) is their input
/// (exit code 2), refused before any file is written. A file that cannot be written in it
/// afterwards (a full disk) is a failure (exit code 1).
pub fn output_folder(out: &std::path::Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).map_err(|e| {
        input_error(format!(
            "cannot make the output folder {}: {e}: expected a folder that can be created",
            out.display()
        ))
    })?;
    benthic_io::check_writable(out).map_err(|e| {
        let reason = match &e {
            // The kind alone: the reason names the probe's temporary file.
            benthic_io::IoError::Write { reason, .. } => std::io::Error::from(reason.kind()).to_string(),
            e => e.to_string(),
        };
        input_error(format!(
            "cannot write in the output folder {}: {reason}: expected a folder this user can write in",
            out.display()
        ))
    })
}

/// Whether an error is the user's input (exit code 2) rather than a failure (exit code 1). A
/// failed write of an output file ([`benthic_io::IoError`]) is a failure: the output folder
/// itself is checked first, by [`output_folder`].
pub fn is_input_error(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<benthic_tasks::TaskError>()
            .is_some_and(|t| t.is_input())
            || c.downcast_ref::<benthic_report::ReportError>()
                .is_some_and(|t| t.is_input() && !matches!(t, benthic_report::ReportError::Io(_)))
            || c.downcast_ref::<benthic_rl::study::SweepError>()
                .is_some_and(|e| !matches!(e, benthic_rl::study::SweepError::Io(_)))
            || c.is::<InputError>()
            || c.is::<benthic_model::ModelError>()
            || c.is::<benthic_analysis::AnalysisError>()
            || c.is::<benthic_kinematics::KinematicsError>()
            || c.is::<benthic_robot::RobotError>()
    })
}

/// A list default as the user writes it, comma separated (for the `default_value` of an option
/// with `value_delimiter = ','`: clap's `default_values_t` would show it space separated). Built
/// once from the library's default and kept for the life of the process, as clap needs.
pub fn comma_list<T: std::fmt::Display>(
    cell: &'static std::sync::OnceLock<String>,
    items: impl FnOnce() -> Vec<T>,
) -> &'static str {
    cell.get_or_init(|| {
        items()
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(",")
    })
}

/// Model options shared by the map-based subcommands; their defaults are the library's
/// ([`MapSettings::default`]).
#[derive(clap::Args, Debug, Clone)]
pub struct MapOptions {
    /// Foot placement angle alpha0 (rad), in (0, pi).
    #[arg(long, default_value_t = MapSettings::default().alpha0)]
    pub alpha0: f64,
    /// Nondimensional drag kappa = rho Cd A L / (2 m) (0: no drag).
    #[arg(long, default_value_t = MapSettings::default().kappa)]
    pub kappa: f64,
    /// Swept angle under drag: consistent (integral of the speed) or velocity-only (the paper's).
    #[arg(long, default_value_t = MapSettings::default().sweep)]
    pub sweep: SweepModel,
    /// Impact rule: magnitude (paper eq. 2, |cos d|) or signed (the planar engine's cos d).
    #[arg(long, default_value_t = MapSettings::default().impact)]
    pub impact: ImpactRule,
}

impl MapOptions {
    /// The map settings these options stand for.
    pub fn settings(&self) -> MapSettings {
        MapSettings {
            alpha0: self.alpha0,
            kappa: self.kappa,
            sweep: self.sweep,
            impact: self.impact,
        }
    }
}

/// The CLI's defaults are the library's: every subcommand parsed with only its required arguments
/// converts to the settings type's `Default` (with those arguments at their library values). A
/// literal default in a clap attribute that drifts from the library fails here.
#[cfg(test)]
mod tests {
    use crate::{Cli, Command};
    use benthic_tasks::basins::BasinsSettings;
    use benthic_tasks::bifurcation::{BifurcationSettings, DEFAULT_GAMMA, DEFAULT_GAMMA_MAX};
    use benthic_tasks::drag::DragSettings;
    use benthic_tasks::fixed_points::FixedPointSettings;
    use benthic_tasks::iterate::IterateSettings;
    use benthic_tasks::kinematics::KinematicsSettings;
    use benthic_tasks::orbit_diagram::OrbitDiagramSettings;
    use benthic_tasks::robot::RobotSettings;
    use benthic_tasks::rollout::RolloutSettings;
    use benthic_tasks::simulate::SimulateSettings;
    use benthic_tasks::study::{StudySettings, StudyStart};
    use benthic_tasks::train::TrainSettings;
    use benthic_tasks::two_param::{Plane, TwoParamSettings};
    use clap::{CommandFactory, Parser};

    /// The subcommand of `benthic ARGS...`, parsed as the binary parses it.
    fn parse(args: &[&str]) -> Command {
        match Cli::try_parse_from(std::iter::once("benthic").chain(args.iter().copied())) {
            Ok(cli) => cli.command,
            Err(e) => panic!("benthic {}: {e}", args.join(" ")),
        }
    }

    /// The `--help` of a subcommand.
    fn help(name: &str) -> String {
        let mut cli = Cli::command();
        let sub = cli
            .find_subcommand_mut(name)
            .unwrap_or_else(|| panic!("no subcommand {name}"));
        sub.render_help().to_string()
    }

    #[test]
    fn map_subcommands_default_to_the_library() {
        let Command::Basins(a) = parse(&["basins"]) else {
            panic!("not basins")
        };
        assert_eq!(
            BasinsSettings::try_from(&a).unwrap(),
            BasinsSettings::default()
        );
        let Command::Bifurcation(a) = parse(&["bifurcation"]) else {
            panic!("not bifurcation")
        };
        assert_eq!(
            BifurcationSettings::try_from(&a).unwrap(),
            BifurcationSettings::default()
        );
        let Command::OrbitDiagram(a) = parse(&["orbit-diagram"]) else {
            panic!("not orbit-diagram")
        };
        assert_eq!(
            OrbitDiagramSettings::try_from(&a).unwrap(),
            OrbitDiagramSettings::default()
        );
        // `--gamma` is required: given at the library's default.
        let gamma = FixedPointSettings::default().gamma.to_string();
        let Command::FixedPoints(a) = parse(&["fixed-points", "--gamma", &gamma]) else {
            panic!("not fixed-points")
        };
        assert_eq!(
            FixedPointSettings::try_from(&a).unwrap(),
            FixedPointSettings::default()
        );
        let gamma = IterateSettings::default().gamma.to_string();
        let Command::Iterate(a) = parse(&["iterate", "--gamma", &gamma]) else {
            panic!("not iterate")
        };
        assert_eq!(
            IterateSettings::try_from(&a).unwrap(),
            IterateSettings::default()
        );
    }

    #[test]
    fn drag_two_param_simulate_default_to_the_library() {
        let Command::Drag(a) = parse(&["drag"]) else {
            panic!("not drag")
        };
        assert_eq!(DragSettings::try_from(&a).unwrap(), DragSettings::default());
        let Command::TwoParam(a) = parse(&["two-param"]) else {
            panic!("not two-param")
        };
        assert_eq!(
            TwoParamSettings::try_from(&a).unwrap(),
            TwoParamSettings::default()
        );
        let Command::Simulate(a) = parse(&["simulate"]) else {
            panic!("not simulate")
        };
        assert_eq!(
            SimulateSettings::try_from(&a).unwrap(),
            SimulateSettings::default()
        );
    }

    #[test]
    fn kinematics_defaults_to_the_library() {
        let Command::Kinematics(a) = parse(&["kinematics"]) else {
            panic!("not kinematics")
        };
        assert_eq!(
            KinematicsSettings::try_from(&a).unwrap(),
            KinematicsSettings::default()
        );
        let file = "skate1.csv";
        let Command::Kinematics(a) = parse(&["kinematics", file]) else {
            panic!("not kinematics")
        };
        assert_eq!(
            KinematicsSettings::try_from(&a).unwrap(),
            KinematicsSettings::for_files(vec![file.into()])
        );
    }

    #[test]
    fn reproduce_defaults_to_the_library() {
        let Command::Reproduce(a) = parse(&["reproduce"]) else {
            panic!("not reproduce")
        };
        assert_eq!(
            benthic_report::reproduce::ReproduceSettings::from(&a),
            benthic_report::reproduce::ReproduceSettings::default()
        );
    }

    #[test]
    fn learning_and_robot_default_to_the_library() {
        // `--study` is needed for a new study (without it, the one in --out is resumed).
        let study = StudySettings::default().study.name();
        let Command::Study(a) = parse(&["study", "--study", study]) else {
            panic!("not study")
        };
        match StudyStart::try_from(&a).unwrap() {
            StudyStart::New(s) => assert_eq!(*s, StudySettings::default()),
            StudyStart::Resume => panic!("--study {study} resumes"),
        }
        let Command::Train(a) = parse(&["train"]) else {
            panic!("not train")
        };
        assert_eq!(super::train::config(&a).unwrap(), TrainSettings::default());
        let Command::Robot(a) = parse(&["robot", "--out", "out/robot"]) else {
            panic!("not robot")
        };
        assert_eq!(
            super::robot::config_of(&a).unwrap(),
            RobotSettings::default()
        );
        let dir = tempfile::tempdir().unwrap();
        let actions = dir.path().join("actions.csv");
        std::fs::write(&actions, "torque,omega,alpha0,leg\n0.1,1,2.25,1\n").unwrap();
        let Command::Rollout(a) = parse(&["rollout", "--actions", actions.to_str().unwrap()])
        else {
            panic!("not rollout")
        };
        match RolloutSettings::try_from(&a).unwrap() {
            RolloutSettings::Actions { env, .. } => {
                assert_eq!(env, benthic_rl::env::EnvConfig::default())
            }
            other => panic!("not actions: {other:?}"),
        }
    }

    /// Defaults that only the help text states (an option left out means the library's value).
    #[test]
    fn help_texts_state_the_library_defaults() {
        let b = help("bifurcation");
        let [lo, hi] = BifurcationSettings::default().alpha0_range();
        for s in [
            format!("default {DEFAULT_GAMMA_MAX})"),
            format!("default {DEFAULT_GAMMA})"),
            format!("default {lo} {hi})"),
        ] {
            assert!(b.contains(&s), "bifurcation --help lacks {s:?}:\n{b}");
        }
        let t = help("two-param");
        let range = |plane| {
            let [lo, hi] = TwoParamSettings {
                plane,
                ..TwoParamSettings::default()
            }
            .second_range();
            format!("{lo} {hi}")
        };
        let s = format!(
            "default {} for alpha0, {} for kappa",
            range(Plane::GammaAlpha0),
            range(Plane::GammaKappa)
        );
        assert!(t.contains(&s), "two-param --help lacks {s:?}:\n{t}");
        let k = help("kinematics");
        use benthic_kinematics::reduce::{DEFAULT_FREQUENCY_HZ, DEFAULT_LEG_LENGTH_CM};
        for s in [
            format!("[default: the file's, else {DEFAULT_LEG_LENGTH_CM}]"),
            format!("[default: the file's, else {DEFAULT_FREQUENCY_HZ}]"),
        ] {
            assert!(k.contains(&s), "kinematics --help lacks {s:?}:\n{k}");
        }
        let st = help("study");
        let s = format!(
            "default: the config's, {} as in",
            TrainSettings::default().episodes
        );
        assert!(st.contains(&s), "study --help lacks {s:?}:\n{st}");
        // Small defaults in the short form the settings are written in, not clap's 0.000001.
        let b = help("basins");
        assert!(b.contains("[default: 1e-6]"), "basins --help:\n{b}");
        assert!(!b.contains("0.00000"), "basins --help:\n{b}");
    }
}
