//! What every fuzz target checks of an entry point (issue 14): it returns `Ok` with finite numbers
//! or an error whose message is one line; a panic, a hang (libFuzzer's `-timeout`) or a runaway
//! allocation (`-rss_limit_mb`) is a crash.

use benthic_kinematics::reduce::{analyze, AnalysisOptions};
use benthic_kinematics::track::{self, Format, LengthUnit, PrepareOptions, ReadOptions};
use std::fmt::Display;

/// Panics (a crash for libFuzzer) if an error message is not one line.
pub fn one_line(e: &impl Display) {
    let m = e.to_string();
    assert!(!m.contains('\n'), "a message of several lines: {m:?}");
    assert!(!m.is_empty(), "an empty message");
}

/// Checks a result: a finite `Ok` (as `finite` says) or a one-line error.
pub fn check<T, E: Display>(r: &Result<T, E>, finite: impl Fn(&T) -> bool) {
    match r {
        Ok(v) => assert!(finite(v), "a result with a non-finite number"),
        Err(e) => one_line(e),
    }
}

/// The text of a file as the readers get it (`std::fs::read_to_string` refuses other bytes;
/// a lossy conversion keeps the fuzzer's mutations useful).
pub fn text(data: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// Reads a tracking file in `format` (`None`: detected), then prepares it with the defaults and
/// with a calibration and frame rate given (so pixel and frame-number files go all the way), and
/// reduces what is prepared.
pub fn track(data: &[u8], format: Option<Format>) {
    let text = text(data);
    let raw = track::read_str("fuzz.csv", &text, format, &ReadOptions::default());
    check(&raw, |_| true);
    // Kinovea's exports need the coordinate unit, multi-animal files an animal: given here.
    let given = ReadOptions {
        units: Some(LengthUnit::Cm),
        individual: Some("track_0".into()),
        ..ReadOptions::default()
    };
    let raw = raw.or_else(|_| track::read_str("fuzz.csv", &text, format, &given));
    check(&raw, |_| true);
    let Ok(raw) = raw else { return };
    let given = PrepareOptions {
        px_per_cm: Some(40.0),
        fps: Some(27.5),
        min_frames: 2,
        ..PrepareOptions::default()
    };
    for o in [PrepareOptions::default(), given] {
        let prepared = track::prepare(&raw, &o);
        check(&prepared, |t| {
            t.fps.is_finite()
                && t.time.iter().all(|x| x.is_finite())
                && t.points
                    .iter()
                    .flatten()
                    .all(|p| p[0].is_finite() && p[1].is_finite())
        });
        // And the reduction (the LOESS smoothing, stances, Table 1): a whole row or an error.
        if let Ok(t) = prepared {
            check(&analyze(&t, &AnalysisOptions::default()), |a| {
                let row = [
                    a.table.v_m,
                    a.table.phi,
                    a.table.alpha_p,
                    a.table.slip_per_step,
                ];
                row.iter()
                    .all(|s| s.n > 0 && s.mean.is_finite() && s.sd.is_finite())
                    && a.v_star.is_finite()
                    && a.step_period.is_finite()
                    && a.series.speed.iter().all(|v| v.is_finite())
            });
        }
    }
}
