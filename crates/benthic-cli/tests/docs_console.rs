//! The console blocks of the guides (`docs/*.md`, README.md) against the CLI: every `$ benthic ...`
//! line in a ```` ```console ```` block is run (its `--out` folder moved to a temporary one), and its
//! stdout must be the lines the guide shows: the same words, and every number to the digits shown
//! (counts exactly, others one unit of the last digit apart at most, so a last-bit difference of another machine's libm
//! does not fail it; a refinement tolerance, the number after `tol`, need only be below 1e-12).
//! Guides once quoted numbers that the tool no longer printed; this keeps them in step.

use std::path::{Path, PathBuf};

/// Subcommands whose blocks are not run here: a server, and runs of minutes to hours (their
/// numbers are held by the golden and stored-study tests).
const NOT_RUN: &[&str] = &["explore", "train", "study", "sweep", "reproduce"];

/// One command of a console block and the stdout lines the guide shows after it.
struct Shown {
    file: PathBuf,
    line: usize,
    args: Vec<String>,
    stdout: Vec<String>,
}

fn guides() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = vec![root.join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

fn console_commands(file: &Path) -> Vec<Shown> {
    let text = std::fs::read_to_string(file).unwrap();
    let mut out: Vec<Shown> = Vec::new();
    let mut in_console = false;
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            in_console = !in_console && line.trim() == "```console";
            continue;
        }
        if !in_console {
            continue;
        }
        if let Some(cmd) = line.strip_prefix("$ ") {
            let mut words = cmd.split_whitespace().map(String::from);
            if words.next().as_deref() == Some("benthic") {
                out.push(Shown {
                    file: file.to_path_buf(),
                    line: i + 1,
                    args: words.collect(),
                    stdout: Vec::new(),
                });
            }
        } else if let Some(last) = out.last_mut() {
            last.stdout.push(line.trim_end().to_string());
        }
    }
    out
}

/// A number's value and one unit of its last printed digit (`0.2991` -> 1e-4, `3.1e-16` -> 1e-17).
fn number(token: &str) -> Option<(f64, f64)> {
    let value: f64 = token.parse().ok()?;
    let (mantissa, exponent) = match token.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().ok()?),
        None => (token, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    Some((value, 10f64.powi(exponent - decimals)))
}

fn same_output(printed: &[String], shown: &[String]) -> bool {
    printed.len() == shown.len() && printed.iter().zip(shown).all(|(p, s)| same_line(p, s))
}

fn same_line(printed: &str, shown: &str) -> bool {
    let (p, s): (Vec<&str>, Vec<&str>) = (
        printed.split_whitespace().collect(),
        shown.split_whitespace().collect(),
    );
    p.len() == s.len() && (0..p.len()).all(|i| same_token(p[i], s[i], i > 0 && s[i - 1] == "tol"))
}

/// Words and counts (no decimal point) exactly; other numbers to one unit of the shown last digit;
/// a tolerance (`after_tol`) need only be below 1e-12 in both.
fn same_token(printed: &str, shown: &str, after_tol: bool) -> bool {
    let trim = |t: &str| t.trim_matches(|c| "(),:;".contains(c)).to_string();
    let (a, b) = (trim(printed), trim(shown));
    if a == b {
        return true;
    }
    match (number(&a), number(&b)) {
        (Some((x, _)), Some((y, _))) if after_tol => x.abs() < 1e-12 && y.abs() < 1e-12,
        (Some((x, _)), Some((y, unit))) => {
            b.contains(['.', 'e', 'E']) && (x - y).abs() <= 1.5 * unit
        }
        _ => false,
    }
}

#[test]
fn numbers_agree_to_the_digits_shown() {
    let line = |s: &str| vec![s.to_string()];
    let ok = |p: &str, s: &str| same_output(&line(p), &line(s));
    assert!(ok("v = 0.2990758268", "v = 0.2990758269"));
    assert!(!ok("v = 0.2990758266", "v = 0.2990758269"));
    assert!(!ok("v = 0.2945413055", "v = 0.2945413052"));
    assert!(ok("gamma = -0.000000000000", "gamma = 0.000000000000"));
    assert!(ok("(param tol 3.1e-16)", "(param tol 1.7e-16)"));
    assert!(!ok("(param tol 3.1e-6)", "(param tol 1.7e-16)"));
    assert!(!ok("multiplier = -1.000000", "multiplier = 1.000000"));
    assert!(!ok("7 fixed point(s)", "6 fixed point(s)"));
    assert!(!ok("stable", "unstable"));
}

#[test]
fn the_guides_console_blocks_are_what_the_cli_prints() {
    let tmp = tempfile::tempdir().unwrap();
    let mut checked = 0;
    let mut failures: Vec<String> = Vec::new();
    for shown in guides().iter().flat_map(|f| console_commands(f)) {
        let sub = shown.args.first().map(String::as_str).unwrap_or("");
        if NOT_RUN.contains(&sub) {
            continue;
        }
        let mut args = shown.args.clone();
        if let Some(k) = args.iter().position(|a| a == "--out") {
            args[k + 1] = tmp
                .path()
                .join(format!("out{checked}"))
                .display()
                .to_string();
        }
        let r = std::process::Command::new(assert_cmd::cargo::cargo_bin("benthic"))
            .args(&args)
            .output()
            .unwrap();
        let stdout: Vec<String> = String::from_utf8_lossy(&r.stdout)
            .lines()
            .map(|l| l.trim_end().to_string())
            .collect();
        let place = format!("{}:{}", shown.file.display(), shown.line);
        if !r.status.success() {
            failures.push(format!(
                "{place}: `benthic {}` failed: {}",
                shown.args.join(" "),
                String::from_utf8_lossy(&r.stderr).trim()
            ));
        } else if !same_output(&stdout, &shown.stdout) {
            failures.push(format!(
                "{place}: `benthic {}` printed\n{}\nbut the guide shows\n{}",
                shown.args.join(" "),
                stdout.join("\n"),
                shown.stdout.join("\n")
            ));
        }
        checked += 1;
    }
    // The guides hold at least the fixed points, Fig. 3 and the simulation: a parser that found
    // nothing would pass silently.
    assert!(checked >= 3, "only {checked} console commands found");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}
