//! The `benthic` command: thin glue between the command line, files, figures and the library crates.

mod cmd;
mod explore;
mod output;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Models of benthic bipedalism (Giardina and Mahadevan): the step map and its bifurcations, drag,
/// the learning agent, the robot and the animal tracks.
///
/// `benthic reproduce` makes every figure and table of the paper into one folder with an index;
/// `benthic <command> --help` gives each command's settings, with examples.
#[derive(Parser)]
#[command(name = "benthic", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    FixedPoints(cmd::fixed_points::Args),
    Iterate(cmd::iterate::Args),
    Bifurcation(cmd::bifurcation::Args),
    Reproduce(cmd::reproduce::Args),
    Drag(cmd::drag::Args),
    TwoParam(cmd::two_param::Args),
    Basins(cmd::basins::Args),
    OrbitDiagram(cmd::orbit_diagram::Args),
    Simulate(cmd::simulate::Args),
    Kinematics(cmd::kinematics::Args),
    Robot(cmd::robot::Args),
    Train(cmd::train::Args),
    Rollout(cmd::rollout::Args),
    #[command(visible_alias = "sweep")]
    Study(cmd::study::Args),
    Explore(explore::Args),
}

/// The arguments, with a negative number glued to its option: clap takes `-inf` or `-1e-3` after
/// `--gamma` for short flags (its number test knows no signed exponent or non-finite values), while
/// `--gamma=-1e-3` reaches the settings, which judge it by name. A comma list of numbers (`--cd
/// -1e-3,2`) is glued the same way. Options of two values (`--gamma-range LO HI`) are not glued
/// (`--gamma-range=-1 1` would give one value): they allow negative numbers themselves.
fn arguments() -> Vec<std::ffi::OsString> {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let command = <Cli as clap::CommandFactory>::command();
    let sub = args
        .get(1)
        .and_then(|s| s.to_str())
        .and_then(|s| command.find_subcommand(s));
    let single_valued = |option: &str| {
        let long = option.trim_start_matches("--");
        sub.and_then(|c| c.get_arguments().find(|a| a.get_long() == Some(long)))
            .and_then(|a| a.get_num_args())
            .is_none_or(|n| n.max_values() <= 1)
    };
    let mut out: Vec<std::ffi::OsString> = Vec::new();
    for a in args {
        let glue = a.to_str().is_some_and(|s| {
            s.starts_with('-') && s.split(',').all(|n| n.trim().parse::<f64>().is_ok())
        });
        match out.last_mut() {
            Some(prev)
                if glue
                    && prev.to_str().is_some_and(|p| {
                        p.starts_with("--") && !p.contains('=') && single_valued(p)
                    }) =>
            {
                prev.push("=");
                prev.push(&a);
            }
            _ => out.push(a),
        }
    }
    out
}

/// The error of an integer option given something else (`--steps 1e5`, `--seed -1`), saying what
/// is allowed: clap's own line ends with Rust's "invalid digit found in string".
fn whole_number_error(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    use std::num::IntErrorKind;
    if e.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let source = std::error::Error::source(e)?.downcast_ref::<std::num::ParseIntError>()?;
    let context = |k| match e.get(k) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        _ => None,
    };
    let (option, value) = (
        context(ContextKind::InvalidArg)?,
        context(ContextKind::InvalidValue)?,
    );
    let allowed = match source.kind() {
        IntErrorKind::PosOverflow | IntErrorKind::NegOverflow => "a smaller whole number",
        _ => "a whole number 0 or more, in plain digits (no decimal point or exponent)",
    };
    Some(format!(
        "error: invalid value '{value}' for '{option}': expected {allowed} (see --help)"
    ))
}

fn main() -> ExitCode {
    // Before anything is written: a stdout the shell closed (`>&-`) is not passed off as success.
    #[cfg(unix)]
    output::note_stdout_closed_at_start();
    let cli = match Cli::try_parse_from(arguments()) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    // A help that could not be written (`--help >/dev/full`) is not a success.
                    return match output::stdout_open().and_then(|()| e.print()) {
                        Ok(()) => ExitCode::SUCCESS,
                        Err(w) => match output::closed_stdout_line(&w) {
                            Some(line) => {
                                say(line);
                                ExitCode::from(2)
                            }
                            None => {
                                say(&format!("error: writing to stdout: {w}"));
                                ExitCode::FAILURE
                            }
                        },
                    };
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    return ExitCode::from(2);
                }
                _ => {}
            }
            if let Some(line) = whole_number_error(&e) {
                say(&line);
                return ExitCode::from(2);
            }
            // One line: clap's message (with the names it lists), without its usage and tips.
            let text = e.render().to_string();
            let line: Vec<&str> = text
                .lines()
                .map(str::trim)
                .skip_while(|l| l.is_empty())
                .take_while(|l| !l.is_empty() && !l.starts_with("Usage:"))
                .collect();
            say(&format!("{} (see --help)", line.join(" ")));
            return ExitCode::from(2);
        }
    };
    // A preempted or cancelled SLURM job gets SIGTERM before SIGKILL: the long runs then write
    // their checkpoint after the current episode and stop (benthic_rl::interrupt).
    if matches!(
        cli.command,
        Command::Train(_) | Command::Study(_) | Command::Reproduce(_)
    ) {
        // A second signal (Ctrl-C twice, `kill` again) ends the process at once, as it would have
        // without the handler: a step that never finishes cannot keep it alive. The conditional
        // shutdown is registered first, so it sees the flag as it was before this signal.
        for signal in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
            let _ = signal_hook::flag::register_conditional_shutdown(
                signal,
                143,
                benthic_rl::interrupt::flag(),
            );
            let _ = signal_hook::flag::register(signal, benthic_rl::interrupt::flag());
        }
    }
    let result = match cli.command {
        Command::FixedPoints(a) => cmd::fixed_points::run(&a),
        Command::Iterate(a) => cmd::iterate::run(&a),
        Command::Bifurcation(a) => cmd::bifurcation::run(&a),
        Command::Reproduce(a) => cmd::reproduce::run(&a),
        Command::Drag(a) => cmd::drag::run(&a),
        Command::TwoParam(a) => cmd::two_param::run(&a),
        Command::Basins(a) => cmd::basins::run(&a),
        Command::OrbitDiagram(a) => cmd::orbit_diagram::run(&a),
        Command::Simulate(a) => cmd::simulate::run(&a),
        Command::Kinematics(a) => cmd::kinematics::run(&a),
        Command::Robot(a) => cmd::robot::run(&a),
        Command::Train(a) => cmd::train::run(&a),
        Command::Rollout(a) => cmd::rollout::run(&a),
        Command::Study(a) => cmd::study::run(&a),
        Command::Explore(a) => explore::run(&a),
    };
    let Err(e) = result else {
        return ExitCode::SUCCESS;
    };
    // The reader went away (`benthic ... | head -1`), or stdout was closed from the start (`>&-`):
    // the output is incomplete, so it is said, as any other failed input is, and not passed off as
    // success.
    if let Some(line) = output::closed_stdout(&e) {
        say(line);
        return ExitCode::from(2);
    }
    if cmd::is_interrupted(&e) {
        say(&format!(
            "stopped: {}",
            benthic_io::message_line(&format!("{e:#}"))
        ));
        // 128 + SIGTERM, as a shell reports a process ended by it.
        return ExitCode::from(143);
    }
    say(&format!(
        "error: {}",
        benthic_io::message_line(&format!("{e:#}"))
    ));
    if cmd::is_input_error(&e) {
        ExitCode::from(2)
    } else {
        ExitCode::FAILURE
    }
}

/// One line on stderr; a closed stderr is ignored (`eprintln!` would panic on it): see [`errln!`].
fn say(line: &str) {
    crate::errln!("{line}");
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// Every subcommand has a Python counterpart in the capabilities table (the Python tests
    /// check that every listed Python name exists), and the table lists nothing the CLI lacks.
    #[test]
    fn every_subcommand_is_a_listed_capability() {
        let table = benthic_tasks::capabilities::CAPABILITIES;
        let cli = super::Cli::command();
        let subs: Vec<String> = cli
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        for s in &subs {
            assert!(
                table.iter().any(|c| c.cli == s),
                "`benthic {s}` has no row in benthic_tasks::capabilities::CAPABILITIES"
            );
        }
        for c in table {
            assert!(subs.iter().any(|s| s == c.cli), "no subcommand {}", c.cli);
        }
    }
}
