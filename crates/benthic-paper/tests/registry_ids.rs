//! Every `paper("id")` and `count("id")` call in the workspace's sources names a number of the
//! registry: an unknown id would quote NaN (release) or panic (debug) at run time.

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The string-literal ids of the calls `name("id")` in `text` (the name not part of a longer
/// identifier, the literal the only argument).
fn ids_called<'a>(text: &'a str, name: &str) -> Vec<&'a str> {
    let pat = format!("{name}(");
    let mut ids = Vec::new();
    for (at, _) in text.match_indices(&pat) {
        let before = text[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = text[at + pat.len()..].trim_start();
        let Some(rest) = rest.strip_prefix('"') else {
            continue;
        };
        let Some(end) = rest.find('"') else {
            continue;
        };
        if rest[end + 1..].trim_start().starts_with(')') {
            ids.push(&rest[..end]);
        }
    }
    ids
}

#[test]
fn every_paper_id_called_is_in_the_registry() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    for c in std::fs::read_dir(&crates).expect("crates/").flatten() {
        rust_files(&c.path().join("src"), &mut files);
    }
    assert!(files.len() > 20, "found only {} source files", files.len());
    let mut checked = 0;
    let mut unknown = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).expect("source file");
        // Comments (docs quoting the call's form) are not calls.
        let text: String = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n");
        for name in ["paper", "count"] {
            for id in ids_called(&text, name) {
                checked += 1;
                if benthic_paper::number(id).is_none() {
                    unknown.push(format!("{}: {name}({id:?})", f.display()));
                }
            }
        }
    }
    assert!(checked > 20, "found only {checked} call sites");
    assert!(
        unknown.is_empty(),
        "unknown paper ids:\n{}",
        unknown.join("\n")
    );
}

#[test]
fn the_scan_finds_calls_and_skips_others() {
    let text = r#"paper("a") x.count("b", 3) check_count("c") count(
        "d"
    ) caption("e")"#;
    assert_eq!(ids_called(text, "paper"), ["a"]);
    assert_eq!(ids_called(text, "count"), ["d"]);
}
