//! End-to-end tests of the core subcommands: output shape, numbers, files, and bad input.

use assert_cmd::Command;
use serde_json::Value;

fn benthic() -> Command {
    Command::cargo_bin("benthic").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = benthic().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn fixed_points_json_lists_the_bistable_gaits() {
    let v = json(&[
        "fixed-points",
        "--alpha0",
        "2.25",
        "--gamma",
        "0.1",
        "--v-max",
        "3",
        "--json",
    ]);
    let fps = v["fixed_points"].as_array().unwrap();
    assert_eq!(fps.len(), 3);
    let stab: Vec<&str> = fps
        .iter()
        .map(|f| f["stability"].as_str().unwrap())
        .collect();
    assert_eq!(stab, ["stable", "unstable", "stable"]);
    assert!((fps[2]["v"].as_f64().unwrap() - 1.648269625020).abs() < 1e-9);
}

#[test]
fn zero_cost_gaits_are_double_roots() {
    let v = json(&[
        "fixed-points",
        "--alpha0",
        "2.25",
        "--gamma",
        "0",
        "--v-max",
        "8",
        "--json",
    ]);
    let doubles: Vec<f64> = v["fixed_points"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["multiplicity"] == 2)
        .map(|f| f["v"].as_f64().unwrap())
        .collect();
    let pi = std::f64::consts::PI;
    assert_eq!(doubles.len(), 3);
    for (d, n) in doubles.iter().zip([1.0, 0.0, -1.0]) {
        assert!((d - (4.5 - n * pi)).abs() < 1e-7);
    }
}

#[test]
fn iterate_prints_every_step() {
    let v = json(&[
        "iterate", "--alpha0", "2.25", "--gamma", "0.1", "--v0", "2.4", "--steps", "200", "--json",
    ]);
    let speeds = v["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 201);
    assert!((speeds[200].as_f64().unwrap() - 1.648269625020).abs() < 1e-9);
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps[0]["v_start"].as_f64(), Some(2.4));
}

#[test]
fn bifurcation_json_and_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig3");
    let v = json(&[
        "bifurcation",
        "--alpha0",
        "2.25",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let sp = v["special_points"].as_array().unwrap();
    let fold = sp.iter().find(|p| p["kind"] == "fold").unwrap();
    assert!((fold["gamma"].as_f64().unwrap() - 0.216029181063).abs() < 1e-10);
    assert!(fold["v"].as_f64().is_some() && fold["multiplier"].as_f64().is_some());
    let pd = sp.iter().find(|p| p["kind"] == "period_doubling").unwrap();
    assert!((pd["gamma"].as_f64().unwrap() - 0.694863771282).abs() < 1e-10);
    assert!((pd["multiplier"].as_f64().unwrap() + 1.0).abs() < 1e-9);
    assert!(sp.iter().any(|p| p["kind"] == "zero_cost_fold"));
    for f in [
        "branches.csv",
        "special_points.csv",
        "diagram.json",
        "bifurcation.svg",
        "bifurcation.png",
    ] {
        let p = out.join(f);
        assert!(p.metadata().unwrap().len() > 100, "{f}");
    }
    let csv = std::fs::read_to_string(out.join("branches.csv")).unwrap();
    assert!(csv.starts_with("branch,period,point,param,orbit_index,v,multiplier,stability"));
    // No temporary files are left behind.
    for e in std::fs::read_dir(&out).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        assert!(!name.starts_with(".tmp"), "{name}");
    }
}

#[test]
fn robot_alpha0_fold_is_just_below_0_13() {
    let dir = tempfile::tempdir().unwrap();
    let v = json(&[
        "bifurcation",
        "--alpha0",
        "2.15",
        "--out",
        dir.path().to_str().unwrap(),
        "--json",
    ]);
    let fold = v["special_points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["kind"] == "fold")
        .unwrap()["gamma"]
        .as_f64()
        .unwrap();
    assert!(fold < 0.13 && fold > 0.12, "{fold}");
}

fn bad(args: &[&str], needle: &str) {
    let out = benthic().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_input_exits_2_with_one_line() {
    bad(&["fixed-points", "--gamma", "-1"], "invalid gamma = -1");
    bad(&["fixed-points", "--gamma", "nan"], "invalid gamma = NaN");
    bad(
        &["fixed-points", "--gamma", "0.1", "--alpha0", "3.5"],
        "invalid alpha0 = 3.5",
    );
    bad(
        &["fixed-points", "--gamma", "0.1", "--alpha0", "0"],
        "(0, pi)",
    );
    bad(
        &["iterate", "--gamma", "0.1", "--v0", "-2"],
        "invalid v0 = -2",
    );
    bad(
        &["iterate", "--gamma", "0.1", "--kappa", "inf"],
        "invalid kappa = inf",
    );
    bad(
        &["bifurcation", "--gamma-max", "0", "--out", "/tmp/never"],
        "invalid gamma_max = 0",
    );
    bad(
        &["bifurcation", "--max-period", "3", "--out", "/tmp/never"],
        "invalid max_period = 3",
    );
    // The diagrams' drags and ranges do not apply to --critical: refused, not ignored.
    for extra in [["--cd", "0.5"], ["--kappa", "0.1"], ["--gamma-max", "1"]] {
        bad(
            &["drag", "--critical", extra[0], extra[1]],
            "the argument '--critical' cannot be used with",
        );
    }
    bad(&["fixed-points", "--gamma", "abc"], "invalid value 'abc'");
    bad(
        &["fixed-points", "--gamma", "0.1", "--frobnicate"],
        "unexpected argument",
    );
    let out = benthic()
        .args(["fixed-points", "--gamma", "-1"])
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stderr).lines().count(), 1);
}

#[test]
fn every_subcommand_has_help_with_an_example() {
    for sub in ["fixed-points", "iterate", "bifurcation", "reproduce"] {
        let out = benthic().args([sub, "--help"]).output().unwrap();
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("Example") && text.contains(&format!("benthic {sub}")),
            "{sub}"
        );
    }
}
