//! `benthic reproduce --quick` makes the same files with the same numbers as before the library
//! layer was introduced: every data file (CSV, JSON, Markdown, TOML) is compared, after dropping
//! wall-clock timings, against a digest recorded from the binary before the change
//! (`tests/data/reproduce-quick.json`). Figures are compared by name only: their look may change.
//!
//! One intended difference was accepted when the reference was recorded: `drag/drag.json` and
//! `drag-velocity-only/drag.json` in `reproduce` now hold the same `critical` object as `benthic
//! drag` writes (before, `reproduce` wrote only its `by_sweep` part; the cases and the critical
//! numbers are unchanged, which was checked when it was recorded).
//!
//! Later re-recordings, each for an intended change: the kinematics files after the LOESS moved to
//! its equivalent kernel (every number within 7.4e-13 relative of the point-by-point fits, checked
//! on the output), the figure names of Fig. 2A and the learned steps over Fig. 3, `index.md`'s
//! notes, the `[agent]` lines of TD3 and SAC in the learning settings (DDPG's numbers equal), and
//! `drag.json` holding the `body` as `benthic drag --json` does (its other keys unchanged), and
//! `learning_curve.csv` leaving `critic_loss` empty, not `NaN`, before the first update, and
//! `index.md` linking each skate's series and steps, showing the back-EMF rig's Fig. 6B, saying
//! more of the Fig. 3 circles and listing the items not reproduced, and `index.md` describing
//! Fig. 6C's markers as the means and standard deviations of each gamma's trials.
//!
//! To record a new reference after an intended change of the numbers:
//! `BENTHIC_BLESS=1 cargo test -p benthic-cli --test reproduce_golden`; to record it from an
//! existing output folder: `BENTHIC_GOLDEN_FROM=DIR` with the same command.

use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Keys and columns that hold wall-clock time, which no two runs share.
fn is_timing(name: &str) -> bool {
    name == "seconds" || name.starts_with("seconds_")
}

fn strip_json(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.retain(|k, _| !is_timing(k));
            m.values_mut().for_each(strip_json);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_json),
        _ => {}
    }
}

/// Replaces every `<anything>/data/synthetic/` by `data/synthetic/`.
fn synthetic_paths(text: &str) -> String {
    const MARK: &str = "/data/synthetic/";
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(MARK) {
        let start = rest[..i]
            .rfind(|c: char| c == '"' || c == ',' || c.is_whitespace())
            .map_or(0, |j| j + 1);
        out.push_str(&rest[..start]);
        out.push_str("data/synthetic/");
        rest = &rest[i + MARK.len()..];
    }
    out.push_str(rest);
    out
}

/// The content of a data file as compared: timings dropped, output folder replaced.
fn normalized(path: &Path, root: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let text = text.replace(&root.display().to_string(), "OUT");
    // The committed dataset is named by an absolute path that depends on the checkout.
    let text = synthetic_paths(&text);
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => {
            let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
            strip_json(&mut v);
            v.to_string()
        }
        Some("csv") => {
            let mut lines = text.lines();
            let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
            let keep: Vec<bool> = header.iter().map(|h| !is_timing(h)).collect();
            let mut out = String::new();
            for line in std::iter::once(header.join(",").as_str()).chain(lines) {
                let cells: Vec<&str> = line.split(',').collect();
                if cells.len() == keep.len() {
                    let kept: Vec<&str> = cells
                        .iter()
                        .zip(&keep)
                        .filter(|(_, k)| **k)
                        .map(|(c, _)| *c)
                        .collect();
                    out += &kept.join(",");
                } else {
                    out += line;
                }
                out.push('\n');
            }
            out
        }
        _ => text
            .lines()
            .filter(|l| !l.contains("\"seconds"))
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

fn files(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Relative path -> digest of the normalized data, or "figure" for pictures.
fn manifest(root: &Path) -> BTreeMap<String, String> {
    files(root)
        .into_iter()
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .map(|p| {
            let rel = p.strip_prefix(root).unwrap().display().to_string();
            let kind = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            let digest = if matches!(kind, "csv" | "json" | "md" | "toml") {
                format!("{:x}", Sha256::digest(normalized(&p, root).as_bytes()))
            } else {
                "figure".to_string()
            };
            (rel, digest)
        })
        .collect()
}

#[test]
fn reproduce_quick_keeps_its_files_and_numbers() {
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/reproduce-quick.json");
    let got = match std::env::var_os("BENTHIC_GOLDEN_FROM") {
        Some(dir) => manifest(Path::new(&dir)),
        None => {
            let dir = tempfile::tempdir().unwrap();
            let out = dir.path().join("out");
            let r = assert_cmd::Command::cargo_bin("benthic")
                .unwrap()
                .args(["reproduce", "--quick", "--json", "--out"])
                .arg(&out)
                .assert()
                .success();
            // `--json`: the entries made, each image and data file one the run wrote.
            let j: serde_json::Value = serde_json::from_slice(&r.get_output().stdout).unwrap();
            let entries = j["entries"].as_array().unwrap();
            assert!(entries.len() > 20, "{} entries", entries.len());
            for e in entries {
                for f in e["images"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .chain(e["data"].as_array().unwrap())
                {
                    assert!(out.join(f.as_str().unwrap()).is_file(), "{f} in {e}");
                }
            }
            assert_eq!(j["index"].as_array().unwrap().len(), 2);
            manifest(&out)
        }
    };
    if std::env::var_os("BENTHIC_BLESS").is_some()
        || std::env::var_os("BENTHIC_GOLDEN_FROM").is_some()
    {
        std::fs::write(
            &reference,
            serde_json::to_string_pretty(&got).unwrap() + "\n",
        )
        .unwrap();
        return;
    }
    let want: BTreeMap<String, String> =
        serde_json::from_str(&std::fs::read_to_string(&reference).unwrap()).unwrap();
    let missing: Vec<_> = want.keys().filter(|k| !got.contains_key(*k)).collect();
    let extra: Vec<_> = got.keys().filter(|k| !want.contains_key(*k)).collect();
    let changed: Vec<_> = want
        .iter()
        .filter(|(k, v)| got.get(*k).is_some_and(|g| g != *v))
        .map(|(k, _)| k)
        .collect();
    assert!(
        missing.is_empty() && extra.is_empty() && changed.is_empty(),
        "reproduce --quick differs from the reference:\n missing {missing:?}\n extra {extra:?}\n changed {changed:?}"
    );
}
