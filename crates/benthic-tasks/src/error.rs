//! The one error type of the tasks: bad input (the user's, exit code 2 in the CLI) or a failure.

/// What a task can fail with.
#[derive(Debug, thiserror::Error)]
pub enum TaskError {
    /// A setting or an input is invalid; the message names the value and what is allowed.
    #[error("{0}")]
    Input(String),
    /// The model refused a parameter.
    #[error(transparent)]
    Model(#[from] benthic_model::ModelError),
    /// The analysis refused a setting.
    #[error(transparent)]
    Analysis(#[from] benthic_analysis::AnalysisError),
    /// The learning crate failed.
    #[cfg(feature = "learning")]
    #[error(transparent)]
    Learning(#[from] benthic_rl::RlError),
    /// A learning study failed.
    #[cfg(feature = "learning")]
    #[error(transparent)]
    Study(#[from] benthic_rl::study::SweepError),
    /// The robot rig refused its configuration.
    #[cfg(feature = "robot")]
    #[error(transparent)]
    Robot(#[from] benthic_robot::RobotError),
    /// A tracking file or a kinematics setting is bad.
    #[cfg(feature = "kinematics")]
    #[error(transparent)]
    Kinematics(#[from] benthic_kinematics::KinematicsError),
    /// A computation failed for a reason that is not the input's.
    #[error("{0}")]
    Failed(String),
    /// A stop was requested ([`benthic_interrupt`]: a signal, Python's Ctrl-C) while the task
    /// named here ran; nothing of it is kept.
    #[error("stopped on request during the {0}; nothing of it is kept, run it again")]
    Interrupted(&'static str),
}

impl TaskError {
    /// Whether the task stopped on request (a signal): a training run after writing its
    /// checkpoint, another task at one of its stop points.
    pub fn is_interrupted(&self) -> bool {
        match self {
            TaskError::Interrupted(_) => true,
            #[cfg(feature = "learning")]
            TaskError::Learning(benthic_rl::RlError::Interrupted { .. }) => true,
            #[cfg(feature = "learning")]
            TaskError::Study(benthic_rl::study::SweepError::Rl(
                benthic_rl::RlError::Interrupted { .. },
            )) => true,
            _ => false,
        }
    }

    /// Whether the error is the user's input (as opposed to a failure of the machine or the code).
    pub fn is_input(&self) -> bool {
        match self {
            TaskError::Failed(_) => false,
            #[cfg(feature = "learning")]
            TaskError::Learning(_) => true,
            #[cfg(feature = "learning")]
            TaskError::Study(e) => !matches!(e, benthic_rl::study::SweepError::Io(_)),
            _ => true,
        }
    }
}

/// A stop point: [`TaskError::Interrupted`] (naming `task`) if a stop was requested
/// ([`benthic_interrupt`]). Called after the grids of `benthic_analysis`, which leave the cells
/// they did not compute blank once a stop is requested, so that no such grid is returned.
pub fn stop_point(task: &'static str) -> Result<(), TaskError> {
    if benthic_interrupt::stop_requested() {
        Err(TaskError::Interrupted(task))
    } else {
        Ok(())
    }
}

/// A [`TaskError::Input`] from a message.
pub fn input(msg: impl Into<String>) -> TaskError {
    TaskError::Input(msg.into())
}

/// Checks that `value` is finite and in `[lo, hi]`; the error names the setting and the range.
pub fn check_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<f64, TaskError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(input(format!(
            "invalid {name} = {}: expected a finite number in [{}, {}]",
            crate::show(value),
            crate::show(lo),
            crate::show(hi)
        )))
    }
}

/// Checks a range `[LO, HI]` of a setting: both finite in `[min, max]`, `HI` at least `width` above
/// `LO`; the error names `name LO` or `name HI`.
pub fn check_interval(
    name: &str,
    r: [f64; 2],
    min: f64,
    max: f64,
    width: f64,
) -> Result<[f64; 2], TaskError> {
    check_range(&format!("{name} LO"), r[0], min, max)?;
    check_range(&format!("{name} HI"), r[1], r[0] + width, max)?;
    Ok(r)
}

/// The most map evaluations one run of a map-iterating task may take (basins: cells x steps; the
/// orbit diagram: columns x (transient + samples)). At 3 to 45 ns an evaluation (the drag-free map;
/// the orbit diagram's Lyapunov exponent included; BENCHMARKS.md) this is one to fifteen minutes,
/// about ten times that with drag; each count may be in range while their product would run for
/// days.
pub const MAX_EVALUATIONS: f64 = 2e10;

/// Checks the work of a run, `factors` (named in `what`, e.g. `"grid x max_steps"`) multiplied, is
/// at most [`MAX_EVALUATIONS`] map evaluations.
pub fn check_evaluations(what: &str, factors: &[usize]) -> Result<f64, TaskError> {
    let evaluations: f64 = factors.iter().map(|&f| f as f64).product();
    if evaluations <= MAX_EVALUATIONS {
        Ok(evaluations)
    } else {
        let shown: Vec<String> = factors.iter().map(|f| f.to_string()).collect();
        Err(input(format!(
            "invalid {what} = {} = {evaluations:.1e} map evaluations: at most {MAX_EVALUATIONS:.0e}",
            shown.join(" x ")
        )))
    }
}

/// Checks that a count is in `[lo, hi]`.
pub fn check_count(name: &str, value: usize, lo: usize, hi: usize) -> Result<usize, TaskError> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(input(format!(
            "invalid {name} = {value}: expected an integer in [{lo}, {hi}]"
        )))
    }
}
