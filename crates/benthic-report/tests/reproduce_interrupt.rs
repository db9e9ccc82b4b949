//! A stop request (SIGINT or SIGTERM in the CLI, Ctrl-C in Python: `benthic_rl::interrupt`) ends
//! `reproduce` between items, keeping the finished ones and writing no index. Its own test binary:
//! the flag is process-wide and would stop other tests' training runs.

use benthic_report::reproduce::{run, ReproduceSettings};
use benthic_report::ReportError;
use std::sync::Mutex;

/// Asks for a stop when item `at` is reported, as a Python callback that raises does.
struct StopAt {
    at: u64,
    reports: Mutex<Vec<(u64, u64)>>,
}

impl benthic_tasks::Progress for StopAt {
    fn update(&self, done: u64, total: u64, _: &str) {
        self.reports.lock().unwrap().push((done, total));
        if done == self.at {
            benthic_rl::interrupt::request_stop();
        }
    }
}

#[test]
fn a_stop_request_ends_reproduce_between_items() {
    let dir = tempfile::tempdir().unwrap();
    let s = ReproduceSettings {
        out: dir.path().to_path_buf(),
        only: Some(vec!["orbit-diagram".into(), "basins".into()]),
        ..ReproduceSettings::default()
    };
    let progress = StopAt {
        at: 1,
        reports: Mutex::new(Vec::new()),
    };
    let e = match run(&s, &progress) {
        Err(e) => e,
        Ok(_) => panic!("reproduce ran to the end after a stop request"),
    };
    benthic_rl::interrupt::clear();
    assert!(
        matches!(
            e,
            ReportError::Interrupted {
                done: 1,
                total: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.is_interrupted() && e.is_input());
    assert!(
        e.to_string()
            .starts_with("stopped on request after 1 of 2 items"),
        "{e}"
    );
    assert_eq!(*progress.reports.lock().unwrap(), vec![(0, 2), (1, 2)]);
    let made: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    // Items run in the registry's order: the basins first, then the orbit diagram.
    assert_eq!(made, vec!["basins".to_string()]);
}
