//! End-to-end checks of `benthic drag`, `two-param`, `basins` and `orbit-diagram`.

use assert_cmd::Command;

fn benthic() -> Command {
    Command::cargo_bin("benthic").unwrap()
}

#[test]
fn drag_critical_json_prints_kappa_and_cd() {
    let dir = tempfile::tempdir().unwrap();
    let out = benthic()
        .args(["drag", "--critical", "--json", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let k = j["kappa_critical"].as_f64().unwrap();
    assert!((k - 0.213743950002).abs() < 1e-11);
    let per_cd = j["body"]["kappa_per_cd"].as_f64().unwrap();
    assert!((j["cd_critical"].as_f64().unwrap() - k / per_cd).abs() < 1e-12);
    let vo = j["by_sweep"]["velocity-only"]["kappa_critical"]
        .as_f64()
        .unwrap();
    assert!((vo - 0.266730040853).abs() < 1e-11);
}

#[test]
fn drag_diagrams_write_fig_s2() {
    let dir = tempfile::tempdir().unwrap();
    let out = benthic()
        .args([
            "drag",
            "--cd",
            "0,0.5",
            "--gamma-max",
            "1.0",
            "--json",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success();
    // `drag.json` is the `--json` summary without the file list.
    let mut printed: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    printed.as_object_mut().unwrap().remove("files");
    let file = std::fs::read_to_string(dir.path().join("drag.json")).unwrap();
    assert_eq!(
        serde_json::from_str::<serde_json::Value>(&file).unwrap(),
        printed
    );
    assert!(printed["body"]["mass"].as_f64().unwrap() > 0.0);
    for f in [
        "fig_s2.png",
        "fig_s2.svg",
        "branches.csv",
        "drag_cases.csv",
        "drag.json",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let cases = std::fs::read_to_string(dir.path().join("drag_cases.csv")).unwrap();
    assert!(cases.starts_with("cd,kappa,upper_fold_gamma,lower_fold_gamma"));
}

#[test]
fn small_runs_of_the_other_subcommands() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    benthic()
        .args([
            "two-param",
            "--plane",
            "gamma-kappa",
            "--grid",
            "20",
            "15",
            "--json",
            "--out",
        ])
        .arg(d.join("tp"))
        .assert()
        .success();
    benthic()
        .args(["basins", "--grid", "20", "20", "--json", "--out"])
        .arg(d.join("b"))
        .assert()
        .success();
    let out = benthic()
        .args(["orbit-diagram", "--columns", "50", "--json", "--out"])
        .arg(d.join("o"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((j["cascade"][0]["gamma"].as_f64().unwrap() - 0.694863771282).abs() < 1e-11);
    assert!((j["cascade"][1]["gamma"].as_f64().unwrap() - 1.002478364431).abs() < 1e-11);
}

#[test]
fn bad_input_exits_with_code_2() {
    benthic().args(["drag", "--cd", "-1"]).assert().code(2);
    benthic()
        .args(["drag", "--critical", "--mass", "0"])
        .assert()
        .code(2);
    benthic()
        .args(["two-param", "--grid", "1", "10"])
        .assert()
        .code(2);
    benthic().args(["basins", "--alpha0", "4"]).assert().code(2);
    benthic()
        .args(["orbit-diagram", "--gamma-range", "1", "0.5"])
        .assert()
        .code(2);
}
