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
/// parent that cannot hold folders such as `/proc`) is their input (exit code 2). A file that
/// cannot be written in it afterwards (a full disk) is a failure (exit code 1).
pub fn output_folder(out: &std::path::Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).map_err(|e| {
        input_error(format!(
            "cannot make the output folder {}: {e}: expected a folder that can be created",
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

/// Model options shared by the map-based subcommands.
#[derive(clap::Args, Debug, Clone)]
pub struct MapOptions {
    /// Foot placement angle alpha0 (rad), in (0, pi).
    #[arg(long, default_value_t = 2.25)]
    pub alpha0: f64,
    /// Nondimensional drag kappa = rho Cd A L / (2 m) (0: no drag).
    #[arg(long, default_value_t = 0.0)]
    pub kappa: f64,
    /// Swept angle under drag: consistent (integral of the speed) or velocity-only (the paper's).
    #[arg(long, default_value_t = SweepModel::Consistent)]
    pub sweep: SweepModel,
    /// Impact rule: magnitude (paper eq. 2, |cos d|) or signed (the planar engine's cos d).
    #[arg(long, default_value_t = ImpactRule::Magnitude)]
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
