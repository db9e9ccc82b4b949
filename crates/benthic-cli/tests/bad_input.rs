//! The bad-input table: one row per class of hostile input that once broke the README's promise
//! (exit code 2 and one clear line; never a panic, a hang, a runaway allocation or a NaN result
//! with exit 0). Each row is a command, the exit code it must give, and a fragment of its message.

use assert_cmd::Command;
use std::path::Path;
use std::time::{Duration, Instant};

fn benthic() -> Command {
    Command::cargo_bin("benthic").unwrap()
}

/// A file in `dir` with `text`, as a path argument.
fn file(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn every_class_of_bad_input_exits_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = |name: &str| d.join(name).display().to_string();
    let train_cfg = |name: &str, text: &str| file(d, name, text);
    // 100 frames (enough for the LOESS's FFT), the pelvis at 1.7e308 cm in two of them.
    let mut huge_track = String::from("# benthic plain track v1\n# units = cm\ntime_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y\n");
    for k in 0..100 {
        let x = if k == 50 || k == 51 {
            "1.7e308".to_string()
        } else {
            k.to_string()
        };
        huge_track.push_str(&format!(
            "{},{x},0,{},0,{k},1,{k},-1\n",
            k as f64 * 0.04,
            k + 1
        ));
    }
    // The same walk, its frames 1e10 s apart.
    let slow_track: String = huge_track
        .lines()
        .enumerate()
        .map(|(i, l)| match l.split_once(',') {
            Some((_, rest)) if i >= 3 => {
                format!("{}e10,{}\n", i - 3, rest.replace("1.7e308", "50"))
            }
            _ => format!("{l}\n"),
        })
        .collect();
    let rows: Vec<(&str, Vec<String>, &str)> = vec![
        // A negative first value of a two-value option was read as a flag ("1 was provided").
        (
            "negative low end of a range",
            vec!["two-param".into(), "--gamma-range".into(), "-1".into(), "1".into(), "--out".into(), out("tp")],
            "invalid gamma_range LO = -1: expected a finite number in [0, 100]",
        ),
        (
            "a shard that starts with a dash",
            vec!["study".into(), "--study".into(), "all".into(), "--shard".into(), "-1/2".into(), "--out".into(), out("sh")],
            "invalid shard \"-1/2\": expected I/N",
        ),
        // An integer option said only "invalid digit found in string".
        (
            "an integer in exponent form",
            vec!["iterate".into(), "--gamma".into(), "0.1".into(), "--steps".into(), "1e5".into()],
            "invalid value '1e5' for '--steps <STEPS>': expected a whole number 0 or more, in plain digits",
        ),
        (
            "an integer too large",
            vec!["iterate".into(), "--gamma".into(), "0.1".into(), "--steps".into(), "99999999999999999999999".into()],
            "expected a smaller whole number",
        ),
        // `--synth` ignored every other option and file.
        (
            "options beside --synth",
            vec!["kinematics".into(), "--synth".into(), out("syn"), "--span".into(), "-5".into()],
            "the argument '--synth <DIR>' cannot be used with one or more of the other specified arguments",
        ),
        // `--list` makes nothing: an output folder or `--quick` beside it was ignored.
        (
            "options beside reproduce --list",
            vec!["reproduce".into(), "--list".into(), "--quick".into()],
            "the argument '--list' cannot be used with",
        ),
        // A folder that could not be written in was found only at its first file (exit 1).
        (
            "an output folder that cannot be written in",
            vec!["bifurcation".into(), "--out".into(), "/proc/self".into()],
            "cannot write in the output folder /proc/self",
        ),
        // Figure code once hung on absurd ranges: the values are refused before any drawing.
        (
            "huge torque",
            vec![
                "simulate".into(),
                "--gamma".into(),
                "1e308".into(),
                "--steps".into(),
                "3".into(),
                "--out".into(),
                out("s1"),
            ],
            "invalid gamma = 1e308",
        ),
        (
            "absurd target speed",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t1.toml", "[env]\ntarget_speed = 1e308\n"),
                "--out".into(),
                out("t1"),
            ],
            "invalid target_speed = 1e308",
        ),
        (
            // TOML's reading filled the section from the list, field by field: target_speed = 20.
            "a list for a section of the config",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t0.toml", "env = [20]\n"),
                "--out".into(),
                out("t0"),
            ],
            "env: invalid type: a list where a dict of settings is expected (keys: ",
        ),
        // serde's fixed-size arrays took the first elements and dropped the rest.
        (
            "a longer list for a fixed-size setting",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t0b.toml", "[agent]\nobs_scale = [1, 0, 1, 1, 1e308]\n"),
                "--out".into(),
                out("t0b"),
            ],
            "agent.obs_scale: invalid length 5, expected 4 elements",
        ),
        // Memory: every size follows from the memory it implies.
        (
            "huge networks",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t2.toml", "[agent]\nhidden = [100000, 100000]\n"),
                "--out".into(),
                out("t2"),
            ],
            "GB",
        ),
        (
            "huge replay buffer",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t3.toml", "[agent]\nbuffer_size = 100000000\n"),
                "--out".into(),
                out("t3"),
            ],
            "invalid buffer_size",
        ),
        (
            "too many samples",
            vec![
                "simulate".into(),
                "--steps".into(),
                "100000".into(),
                "--samples-per-step".into(),
                "10000".into(),
                "--out".into(),
                out("s2"),
            ],
            "samples",
        ),
        (
            "too many steps",
            vec![
                "iterate".into(),
                "--gamma".into(),
                "0.1".into(),
                "--steps".into(),
                "10000000".into(),
            ],
            "invalid steps = 10000000",
        ),
        (
            "too many orbit points",
            vec![
                "orbit-diagram".into(),
                "--samples".into(),
                "1000000".into(),
                "--out".into(),
                out("o1"),
            ],
            "points",
        ),
        // Work: each count in range, their product days of map evaluations.
        (
            "orbit diagram of days",
            vec![
                "orbit-diagram".into(),
                "--columns".into(),
                "19000".into(),
                "--transient".into(),
                "10000000".into(),
                "--out".into(),
                out("o2"),
            ],
            "invalid columns x (transient + samples) = 19000 x 10001000",
        ),
        (
            "basins of days",
            vec![
                "basins".into(),
                "--grid".into(),
                "4000".into(),
                "4000".into(),
                "--max-steps".into(),
                "10000000".into(),
                "--out".into(),
                out("b0"),
            ],
            "invalid grid x max_steps = 4000 x 4000 x 10000000",
        ),
        (
            "too many robot trials",
            vec![
                "robot".into(),
                "--trials".into(),
                "10000".into(),
                "--out".into(),
                out("r1"),
            ],
            "invalid gammas x starts x trials = 11 x 2 x 10000 = 220000 trials",
        ),
        // Unbounded parameters once gave NaN results with exit 0.
        (
            "huge drag in the map",
            vec![
                "iterate".into(),
                "--gamma".into(),
                "0.1".into(),
                "--kappa".into(),
                "1e308".into(),
            ],
            "invalid kappa = 1e308",
        ),
        (
            "huge drag in the basins",
            vec![
                "basins".into(),
                "--kappa".into(),
                "1e308".into(),
                "--out".into(),
                out("b1"),
            ],
            "invalid kappa = 1e308",
        ),
        (
            "an explorer page folder without the page",
            vec!["explore".into(), "--dir".into(), out("no-page"), "--no-build".into()],
            "no index.html there (expected the explorer's web/ directory)",
        ),
        (
            // The range is said as the value is: "[1e-14, 1]", not fourteen zeros.
            "a tolerance below the range",
            vec![
                "basins".into(),
                "--tol".into(),
                "1e-20".into(),
                "--out".into(),
                out("b2"),
            ],
            "invalid tol = 1e-20: expected a finite number in [1e-14, 1]",
        ),
        (
            "huge torque in the fixed points",
            vec!["fixed-points".into(), "--gamma".into(), "1e308".into()],
            "invalid gamma = 1e308",
        ),
        // Errors name the value the user gave.
        (
            "negative drag",
            vec![
                "drag".into(),
                "--kappa".into(),
                "-1".into(),
                "--out".into(),
                out("d1"),
            ],
            "invalid kappa = -1",
        ),
        (
            "absurd learning rate",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t4.toml", "[agent]\nactor_lr = 1e30\n"),
                "--out".into(),
                out("t4"),
            ],
            "invalid actor_lr = 1e30",
        ),
        // Settings are never ignored silently.
        (
            "range with param gamma",
            vec![
                "bifurcation".into(),
                "--range".into(),
                "1".into(),
                "2".into(),
                "--out".into(),
                out("f1"),
            ],
            "the range is for param = alpha0",
        ),
        (
            "resume with a config",
            vec![
                "train".into(),
                "--resume".into(),
                "--config".into(),
                train_cfg("t5.toml", ""),
                "--out".into(),
                out("t5"),
            ],
            "keeps the checkpoint's settings",
        ),
        // The robot rig.
        (
            "fit window longer than a stance",
            vec![
                "robot".into(),
                "--config".into(),
                file(d, "rig.toml", "[camera]\nfit_frames = 1000000\n"),
                "--out".into(),
                out("r2"),
            ],
            "invalid camera.fit_frames = 1e6",
        ),
        (
            "a gamma listed twice",
            vec![
                "robot".into(),
                "--gammas".into(),
                "0.1,0.1,0.1".into(),
                "--out".into(),
                out("r3"),
            ],
            "listed twice",
        ),
        // A study directory without (or with a corrupt) sweep.json.
        (
            "no study to resume",
            vec!["study".into(), "--out".into(), out("empty-study")],
            "no sweep.json",
        ),
        (
            "too many threads",
            vec![
                "study".into(),
                "--study".into(),
                "hyperparameters".into(),
                "--threads".into(),
                "4096".into(),
                "--out".into(),
                out("st1"),
            ],
            "invalid --threads 4096",
        ),
        // Merged with itself and counted twice ("merged 2 directories").
        (
            "a study folder given twice to merge",
            vec![
                "study".into(),
                "merge".into(),
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../../data/study-algorithms-600")
                    .display()
                    .to_string(),
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../../data/study-algorithms-600/")
                    .display()
                    .to_string(),
                "--out".into(),
                out("merged-twice"),
            ],
            "twice: give each study directory once",
        ),
        // The same diagram drawn twice over itself (the robot refuses a gamma listed twice).
        (
            "a drag coefficient listed twice",
            vec![
                "drag".into(),
                "--cd".into(),
                "1,0.5,1".into(),
                "--out".into(),
                out("drag-twice"),
            ],
            "invalid cd = 1: expected each value once (it is listed twice)",
        ),
        // Each bound alone admitted 3e11 episodes, planned and written into a 135 MB sweep.json.
        (
            "a study too large in all",
            vec![
                "study".into(),
                "--study".into(),
                "all".into(),
                "--runs-per-weighting".into(),
                "10000".into(),
                "--episodes".into(),
                "10000000".into(),
                "--out".into(),
                out("st2"),
            ],
            "invalid study size: 30027 runs of 10000000 episodes",
        ),
        // Exit 1 (a failure), not 2: the output folder was not checked before the study.
        (
            "a study's output folder that is a file",
            vec![
                "study".into(),
                "--study".into(),
                "hyperparameters".into(),
                "--out".into(),
                file(d, "not-a-folder", "x"),
            ],
            "cannot make the output folder",
        ),
        // serde_json's reading filled the section from the list: target_speed = -3.
        (
            "a list for a section of a policy file",
            vec![
                "rollout".into(),
                "--policy".into(),
                file(
                    d,
                    "listed.json",
                    &format!(
                        r#"{{"env": [-3.0], "obs_scale": [1, 0, 1, 1], "actor": {{"shape": {{"sizes": [4, 4], "output": "tanh"}}, "params": {:?}}}}}"#,
                        [0.0f32; 20]
                    ),
                ),
            ],
            "env: invalid type: a list where a dict of settings is expected",
        ),
        // Columns the rows did not use were dropped without a word.
        (
            "an unknown column in an actions file",
            vec![
                "rollout".into(),
                "--actions".into(),
                file(
                    d,
                    "actions-extra.csv",
                    "torque,omega,alpha0,leg,omgea\n0.1,1,2.2,1,5\n",
                ),
            ],
            "unknown column \"omgea\": expected the columns torque, omega, alpha0, leg",
        ),
        // Messages: the argument parser's errors on one line, -inf reaching the settings, short numbers.
        (
            "unknown option",
            vec![
                "fixed-points".into(),
                "--gamma".into(),
                "0.1".into(),
                "--frobnicate".into(),
            ],
            "unexpected argument '--frobnicate'",
        ),
        (
            "missing option",
            vec!["fixed-points".into()],
            "--gamma <GAMMA>",
        ),
        (
            "negative infinity",
            vec!["fixed-points".into(), "--gamma".into(), "-inf".into()],
            "invalid gamma = -inf",
        ),
        (
            "a negative number with a signed exponent, in a list",
            vec!["drag".into(), "--cd".into(), "-1e-3,0.5".into()],
            "invalid cd = -0.001",
        ),
        (
            "an output folder that cannot be made",
            vec![
                "bifurcation".into(),
                "--out".into(),
                "/proc/benthic-cannot".into(),
            ],
            "/proc/benthic-cannot",
        ),
        // Tracker files as real trackers write them (issue 16): refusals name file, row, column.
        (
            "a Kinovea kinematics-dialog export",
            vec![
                "kinematics".into(),
                file(d, "angle.csv", "\"Tiempo (ms)\";\"Ángulo 4\"\r\n\"0\";\"12,5\"\r\n"),
                "--out".into(),
                out("k1"),
            ],
            "row 1, column Ángulo 4: a Kinovea kinematics-dialog export",
        ),
        (
            "a Kinovea export without its coordinate unit",
            vec![
                "kinematics".into(),
                file(d, "traj.csv", "\"Time\",\"pelvis/0/X\",\"pelvis/0/Y\"\n\"0\",\"1\",\"2\"\n"),
                "--out".into(),
                out("k2"),
            ],
            "row 1, column pelvis/0/X: the file does not say its coordinate unit",
        ),
        (
            "duplicate names in Kinovea's text export",
            vec![
                "kinematics".into(),
                file(d, "traj.txt", "#Kinovea Trajectory data export\n#T X Y\n\n# a\n0 1 2\n\n# a\n0 1 2\n"),
                "--units".into(),
                "cm".into(),
                "--out".into(),
                out("k3"),
            ],
            "row 7, column a: trajectory \"a\" appears twice",
        ),
        (
            "a multi-animal DeepLabCut file without --individual",
            vec![
                "kinematics".into(),
                file(d, "ma.csv", "scorer,S,S,S,S,S,S\nindividuals,m1,m1,m1,m2,m2,m2\nbodyparts,a,a,a,a,a,a\ncoords,x,y,likelihood,x,y,likelihood\n0,1,2,0.9,3,4,0.9\n"),
                "--out".into(),
                out("k4"),
            ],
            "row 2, column individuals: a multi-animal file: give individual (--individual) with one of: m1, m2",
        ),
        (
            "a SLEAP track that is not in the file",
            vec![
                "kinematics".into(),
                file(d, "sleap.csv", "track,frame_idx,instance.score,a.x,a.y,a.score\ntrack_0,0,0.9,1,2,0.9\n"),
                "--track".into(),
                "track_9".into(),
                "--out".into(),
                out("k5"),
            ],
            "row 1, column track: no track \"track_9\" in this file: give individual (--track) with one of: track_0",
        ),
        // Physical units of the walker: each value named as given, and the torque they imply.
        (
            "a torque too large for the body",
            vec![
                "simulate".into(),
                "--mass".into(),
                "0.01".into(),
                "--leg-length".into(),
                "0.01".into(),
                "--frequency".into(),
                "1".into(),
                "--torque".into(),
                "1e300".into(),
                "--out".into(),
                out("s3"),
            ],
            "invalid torque = 1e300",
        ),
        (
            "a NaN leg length",
            vec![
                "simulate".into(),
                "--mass".into(),
                "0.01".into(),
                "--leg-length=nan".into(),
                "--frequency".into(),
                "1".into(),
                "--out".into(),
                out("s4"),
            ],
            "invalid leg_length = NaN",
        ),
        (
            "a vanishing frequency",
            vec![
                "simulate".into(),
                "--mass".into(),
                "0.01".into(),
                "--leg-length".into(),
                "0.01".into(),
                "--frequency".into(),
                "1e-300".into(),
                "--out".into(),
                out("s5"),
            ],
            "invalid frequency = 1e-300",
        ),
        // The learning environment: a tiny frequency gave NaN rewards or a panic in the figures.
        (
            "a vanishing commanded frequency",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg(
                    "t6.toml",
                    "[env]\nomega = { lo = 1e-8, hi = 1e-7, scaling = \"log\" }\n",
                ),
                "--out".into(),
                out("t6"),
            ],
            "invalid omega range lo = 1e-8",
        ),
        // Ten thousand hidden layers took minutes before being refused (and ignored SIGTERM).
        (
            "too many hidden layers",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg(
                    "t7.toml",
                    &format!("[agent]\nhidden = [{}]\n", vec!["1"; 10_000].join(",")),
                ),
                "--out".into(),
                out("t7"),
            ],
            "(10000 layers): expected 1 to 998 widths",
        ),
        // Calibrations: absurd values gave NaN tables or 300-digit figure errors with exit 1.
        (
            "an absurd stepping frequency",
            vec![
                "kinematics".into(),
                file(d, "plain1.csv", "# benthic plain track v1\ntime,a_x,a_y\n0,1,2\n"),
                "--frequency-hz".into(),
                "1e300".into(),
                "--out".into(),
                out("k6"),
            ],
            "invalid frequency_hz = 1e300: expected a finite number in [0.001, 10000] (Hz)",
        ),
        (
            "an absurd leg length in a file",
            vec![
                "kinematics".into(),
                file(
                    d,
                    "plain2.csv",
                    "# benthic plain track v1\n# leg_length_cm = 1e300\ntime,a_x,a_y\n0,1,2\n",
                ),
                "--out".into(),
                out("k7"),
            ],
            "row 2, column leg_length_cm: \"1e300\": expected a finite number in [0.001, 100000] (cm)",
        ),
        // The rig's camera: a huge frame rate panicked (overflow), a huge noise failed in a figure.
        (
            "an absurd camera frame rate",
            vec![
                "robot".into(),
                "--config".into(),
                file(d, "rig2.toml", "[camera]\nfps = 1e300\n"),
                "--out".into(),
                out("r4"),
            ],
            "invalid camera.fps = 1e300",
        ),
        (
            "an absurd camera noise",
            vec![
                "robot".into(),
                "--config".into(),
                file(d, "rig3.toml", "[camera]\nnoise = 1e300\n"),
                "--out".into(),
                out("r5"),
            ],
            "invalid camera.noise = 1e300",
        ),
        // Absurd rig values ran with exit 0 and meaningless numbers.
        (
            "an absurd rig mass",
            vec![
                "robot".into(),
                "--config".into(),
                file(d, "rig4.toml", "[body]\nmass = 1e300\n"),
                "--out".into(),
                out("r6"),
            ],
            "invalid body.mass = 1e300: expected a number in [1e-9, 1e9] (SI units)",
        ),
        // The drag body: a vanishing density gave Cd = inf with exit 0, or a 300-digit rho.
        (
            "a vanishing fluid density",
            vec![
                "drag".into(),
                "--kappa".into(),
                "0.1".into(),
                "--rho".into(),
                "1e-300".into(),
                "--area".into(),
                "1e-300".into(),
                "--out".into(),
                out("d2"),
            ],
            "invalid rho = 1e-300: expected a finite number in [0.001, 100000] (kg/m^3)",
        ),
        (
            "a vanishing fluid density for the critical drag",
            vec![
                "drag".into(),
                "--critical".into(),
                "--rho".into(),
                "1e-300".into(),
                "--area".into(),
                "1e-300".into(),
                "--out".into(),
                out("d3"),
            ],
            "invalid rho = 1e-300",
        ),
        (
            "a body whose kappa/Cd is absurd",
            vec![
                "drag".into(),
                "--rho".into(),
                "0.01".into(),
                "--area".into(),
                "1e-10".into(),
                "--out".into(),
                out("d4"),
            ],
            "its kappa/Cd = rho A L / (2 m) = ",
        ),
        (
            "a kappa that needs an absurd Cd",
            vec![
                "drag".into(),
                "--kappa".into(),
                "0.1".into(),
                "--rho".into(),
                "1e-3".into(),
                "--area".into(),
                "1e-5".into(),
                "--leg-length".into(),
                "0.01".into(),
                "--mass".into(),
                "2.5e-5".into(),
                "--out".into(),
                out("d5"),
            ],
            "invalid kappa = 0.1 for this body: it gives Cd = ",
        ),
        // Agent settings that passed validation and failed mid-run with a NaN action.
        (
            "an absurd weight decay",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t8.toml", "[agent]\nweight_decay = 1e300\n"),
                "--out".into(),
                out("t8"),
            ],
            "invalid weight_decay = 1e300: expected a number in [0, 1]",
        ),
        (
            "an absurd exploration noise",
            vec![
                "train".into(),
                "--config".into(),
                train_cfg("t9.toml", "[agent]\nnoise_sigma = 1.7e308\n"),
                "--out".into(),
                out("t9"),
            ],
            "invalid noise_sigma = 1.7e308: expected a number in [0, 10]",
        ),
        // Settings of the other continuation parameter were ignored silently.
        (
            "gamma-max with param alpha0",
            vec![
                "bifurcation".into(),
                "--param".into(),
                "alpha0".into(),
                "--gamma-max".into(),
                "2".into(),
                "--out".into(),
                out("f2"),
            ],
            "invalid gamma_max = 2 with param = alpha0",
        ),
        (
            "gamma with param gamma",
            vec![
                "bifurcation".into(),
                "--gamma".into(),
                "0.5".into(),
                "--out".into(),
                out("f3"),
            ],
            "invalid gamma = 0.5 with param = gamma",
        ),
        // A device as an input file: the read grew until memory ran out; it is refused unread
        // (a pipe is read, to 1 GiB).
        (
            "a device as a settings file",
            vec![
                "train".into(),
                "--config".into(),
                "/dev/zero".into(),
                "--out".into(),
                out("z1"),
            ],
            "cannot read config /dev/zero: a device, not a file",
        ),
        (
            "a device as a tracker file",
            vec![
                "kinematics".into(),
                "/dev/zero".into(),
                "--out".into(),
                out("z2"),
            ],
            "/dev/zero: cannot read: a device, not a file",
        ),
        // A coordinate near the largest float overflowed the LOESS's FFT: a panic (exit 101).
        (
            "a coordinate near the largest float",
            vec![
                "kinematics".into(),
                file(d, "plain3.csv", &huge_track),
                "--out".into(),
                out("k8"),
            ],
            "row 54, column pelvis_x / pelvis_y: the point (1.7e308, 0) is (1.7e308, 0) cm: expected coordinates of at most 1e9 cm",
        ),
        // Ignored for every format but DeepLabCut's, whose reader refused it.
        (
            "--individual beside a file of one animal",
            vec![
                "kinematics".into(),
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../../data/synthetic/skate1_plain.csv")
                    .display()
                    .to_string(),
                "--individual".into(),
                "skate2".into(),
                "--out".into(),
                out("k10"),
            ],
            "--individual \"skate2\" given, but a plain file holds one animal",
        ),
        // A misspelt note fell back to the default leg length without a word.
        (
            "a misspelt note in a plain track",
            vec![
                "kinematics".into(),
                file(
                    d,
                    "misspelt.csv",
                    &std::fs::read_to_string(
                        Path::new(env!("CARGO_MANIFEST_DIR"))
                            .join("../../data/synthetic/skate1_plain.csv"),
                    )
                    .unwrap()
                    .replacen("# fps = 27.5", "# fps = 27.5\n# leg_lenght_cm = 3", 1),
                ),
                "--out".into(),
                out("k11"),
            ],
            "column leg_lenght_cm: unknown note: expected leg_length_cm",
        ),
        // One frame every 1e10 s passed every check and failed drawing its figure (exit 1).
        (
            "a time column of one frame every 1e10 s",
            vec![
                "kinematics".into(),
                file(d, "plain4.csv", &slow_track),
                "--out".into(),
                out("k9"),
            ],
            "the time column time_s gives 1.000e-10 frames per second",
        ),
        // Counts multiplied before their range check overflowed: a panic.
        (
            "robot trials that overflow a product",
            vec![
                "robot".into(),
                "--trials".into(),
                "9223372036854775808".into(),
                "--out".into(),
                out("r7"),
            ],
            "invalid protocol.trials = 9.223372036854776e18: expected an integer in [1, 10000]",
        ),
        // Each count in range, their product days of work and hundreds of GB.
        (
            "a robot protocol of days",
            vec![
                "robot".into(),
                "--config".into(),
                file(
                    d,
                    "rig5.toml",
                    "[protocol]\ngammas = [0.1]\ntrials = 200\nsteps = 10000\n",
                ),
                "--out".into(),
                out("r8"),
            ],
            "invalid gammas x starts x trials x steps = 1 x 2 x 200 x 10000 = 4.0e6 leg transitions: at most 1e6",
        ),
        // The JSON of 10^6 steps took 3.1 GB.
        (
            "an iteration whose JSON is gigabytes",
            vec![
                "iterate".into(),
                "--gamma".into(),
                "0.1".into(),
                "--steps".into(),
                "1000000".into(),
                "--json".into(),
            ],
            "invalid steps = 1000000: expected an integer in [1, 100000]",
        ),
    ];
    std::fs::create_dir_all(d.join("empty-study")).unwrap();
    let mut failures = Vec::new();
    for (class, args, fragment) in &rows {
        let started = Instant::now();
        let r = benthic()
            .args(args)
            .timeout(Duration::from_secs(60))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        let lines = err.trim().lines().count();
        if r.status.code() != Some(2) || lines != 1 || !err.contains(fragment) {
            failures.push(format!(
                "{class}: {args:?} gave exit {:?} and {lines} line(s): {err}",
                r.status.code()
            ));
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "{class} took {:?}",
            started.elapsed()
        );
    }
    assert!(
        failures.is_empty(),
        "{} of {} rows failed:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}

/// A closed pipe (`benthic iterate ... | head -1`) ends the command with exit code 2 and one line,
/// without a panic: the output is incomplete.
#[test]
fn a_closed_pipe_exits_2_with_one_line() {
    use std::io::Read;
    use std::process::{Command as Std, Stdio};
    let bin = assert_cmd::cargo::cargo_bin("benthic");
    let mut child = Std::new(bin)
        .args(["iterate", "--gamma", "0.1", "--steps", "100000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(2), "{status:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("broken pipe"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A full stdout (`>/dev/full`) fails with one line that names stdout, not a bare system error.
#[test]
fn a_full_stdout_fails_with_one_line_naming_it() {
    // The help too: it was printed with its write error ignored, exit 0.
    for args in [
        &["iterate", "--gamma", "0.1", "--steps", "10"][..],
        &["--help"][..],
        &["study", "--help"][..],
    ] {
        let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
            return; // not a Linux-like system
        };
        let r = std::process::Command::new(assert_cmd::cargo::cargo_bin("benthic"))
            .args(args)
            .stdout(full)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error: writing to stdout: "),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// `benthic <args> <redirection>` run by `sh`: a closed stdout (`>&-`) cannot be made with
/// `std::process::Command`, which always gives the child an fd 1.
#[cfg(unix)]
fn through_sh(args: &[&str], redirection: &str) -> std::process::Output {
    std::process::Command::new("sh")
        .arg("-c")
        .arg(format!("\"$0\" \"$@\" {redirection}"))
        .arg(env!("CARGO_BIN_EXE_benthic"))
        .args(args)
        .output()
        .unwrap()
}

/// A stdout the shell closed (`benthic ... >&-`) ends a command that prints with exit code 2 and
/// one line naming stdout, not exit 0: Rust's runtime reopens the closed fd 1 on /dev/null, where
/// every write succeeded. The help, which clap prints, too; a command that fails before printing
/// keeps its own message.
#[cfg(unix)]
#[test]
fn a_stdout_closed_from_the_start_exits_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    for args in [
        &["simulate", "--steps", "5", "--json", "--out", &out][..],
        &["iterate", "--gamma", "0.1", "--steps", "5"][..],
        &["--help"][..],
    ] {
        let r = through_sh(args, ">&-");
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error: stdout is closed"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    let r = through_sh(&["iterate", "--no-such-option"], ">&-");
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("--no-such-option"), "{err}");
}

/// The same commands with stdout sent to /dev/null on purpose (`>/dev/null`, opened write-only,
/// unlike the runtime's read-write replacement for a closed stdout) still succeed.
#[cfg(unix)]
#[test]
fn a_stdout_redirected_to_dev_null_is_still_a_success() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    for args in [
        &["simulate", "--steps", "5", "--json", "--out", &out][..],
        &["--help"][..],
    ] {
        let r = through_sh(args, ">/dev/null");
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(0), "{args:?}: {err}");
        assert!(!err.contains("error"), "{args:?}: {err}");
    }
}

/// An output folder that is a file: the reason is said once, not twice.
#[test]
fn an_output_folder_that_is_a_file_says_why_once() {
    let dir = tempfile::tempdir().unwrap();
    let f = file(dir.path(), "not-a-folder", "");
    let r = benthic()
        .args(["bifurcation", "--out", &f])
        .timeout(Duration::from_secs(60))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert_eq!(err.matches("File exists").count(), 1, "{err}");
}

/// A learned step at an absurd torque (gamma = T / omega^2 up to 1e9) once overflowed the
/// pixel coordinates of the learning figures (a panic); off-axis steps are now not drawn.
#[test]
fn absurd_learned_torques_draw_without_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = file(
        dir.path(),
        "t.toml",
        "[env]\ntorque = { lo = 0.0, hi = 1000.0, scaling = \"linear\" }\nomega = { lo = 0.001, hi = 0.0011, scaling = \"linear\" }\n",
    );
    let out = dir.path().join("out").display().to_string();
    let r = benthic()
        .args(["train", "--config", &cfg, "--episodes", "2", "--out", &out])
        .timeout(Duration::from_secs(120))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A failed stderr (`2>/dev/full`) is ignored: the messages are lost, the command is not (it
/// once panicked with exit 101, "failed printing to stderr").
#[test]
fn a_full_stderr_is_ignored_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str| dir.path().join(name).display().to_string();
    let runs: Vec<(Vec<String>, i32)> = vec![
        (vec!["bifurcation".into(), "--out".into(), out("b")], 0),
        (
            vec!["drag".into(), "--critical".into(), "--out".into(), out("d")],
            0,
        ),
        // An error: its line is lost, the exit code is not.
        (
            vec!["fixed-points".into(), "--gamma".into(), "-1".into()],
            2,
        ),
    ];
    for (args, code) in runs {
        let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
            return; // not a Linux-like system
        };
        let r = std::process::Command::new(assert_cmd::cargo::cargo_bin("benthic"))
            .args(&args)
            .stdout(std::process::Stdio::null())
            .stderr(full)
            .status()
            .unwrap();
        assert_eq!(r.code(), Some(code), "{args:?}");
    }
}

/// An output file that cannot be written in a folder that exists (here a folder in its place;
/// a full disk alike) is a failure, exit code 1 and one line naming the file, for the data files
/// and the figures alike; an output folder that cannot be made is the user's input (exit 2, in
/// the table above).
#[test]
fn an_output_file_that_cannot_be_written_exits_1() {
    for (args, blocked) in [
        (vec!["bifurcation"], "branches.csv"),
        (vec!["bifurcation"], "bifurcation.png"),
        (vec!["drag", "--critical"], "critical.json"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join(blocked).join("x")).unwrap();
        let r = benthic()
            .args(&args)
            .arg("--out")
            .arg(dir.path())
            .timeout(Duration::from_secs(60))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?} {blocked}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(
            err.contains(&format!(
                "cannot write {}",
                dir.path().join(blocked).display()
            )),
            "{err}"
        );
    }
}

/// The cost of transport at zero speed is 0/0: the text tables show `-`, as the JSON shows
/// `null`, never `inf` or `NaN`.
#[test]
fn an_undefined_cost_of_transport_is_a_dash_as_in_json() {
    for args in [
        vec!["iterate", "--gamma", "0", "--v0", "0", "--steps", "2"],
        vec!["fixed-points", "--gamma", "0", "--alpha0", "2.25"],
    ] {
        let r = benthic().args(&args).output().unwrap();
        let text = String::from_utf8_lossy(&r.stdout);
        assert!(r.status.success(), "{args:?}: {text}");
        assert!(
            !text.contains("inf") && !text.contains("NaN"),
            "{args:?}: {text}"
        );
        let zero_speed = text
            .lines()
            .find(|l| {
                l.trim_start().starts_with("1 ") || l.trim_start().starts_with("0.000000000000")
            })
            .unwrap_or_else(|| panic!("{args:?}: no zero-speed row in {text}"));
        assert!(
            zero_speed.trim_end().ends_with(" -"),
            "{args:?}: {zero_speed}"
        );
        let r = benthic().args(&args).arg("--json").output().unwrap();
        let json = String::from_utf8_lossy(&r.stdout);
        assert!(
            r.status.success() && json.contains("null"),
            "{args:?}: {json}"
        );
    }
}
