//! The synthetic skates written in every layout real trackers write (Kinovea's CSV and text
//! exports in both locales and both time units, CRLF and LF; multi-animal DeepLabCut as written
//! and as re-saved by pandas; SLEAP's analysis CSV) reduce to the same Table 1 numbers as the
//! plain CSV.

use benthic_kinematics::synth::{self, Decimal, KinoveaStyle, Rig};
use benthic_kinematics::track::{LengthUnit, TimeUnit};
use benthic_kinematics::*;

fn table(text: &str, format: Format, read: &ReadOptions, prep: &PrepareOptions) -> TableRow {
    let raw = read_str("layout.csv", text, None, read).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(raw.format, format);
    let tr = prepare(&raw, prep).unwrap_or_else(|e| panic!("{e}"));
    analyze(&tr, &Default::default())
        .unwrap_or_else(|e| panic!("{e}"))
        .table
}

/// Table 1's numbers agree to the digits it shows (and tighter).
fn same(a: &TableRow, b: &TableRow, what: &str) {
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol;
    assert!(
        close(a.v_m.mean, b.v_m.mean, 1e-3) && close(a.v_m.sd, b.v_m.sd, 1e-3),
        "{what}: v_m {:?} vs {:?}",
        a.v_m,
        b.v_m
    );
    assert!(
        close(a.phi.mean, b.phi.mean, 0.05),
        "{what}: phi {:?} vs {:?}",
        a.phi,
        b.phi
    );
    assert!(
        close(a.alpha_p.mean, b.alpha_p.mean, 5e-4) && close(a.alpha_p.sd, b.alpha_p.sd, 5e-4),
        "{what}: alpha_p {:?} vs {:?}",
        a.alpha_p,
        b.alpha_p
    );
    assert!(
        close(a.slip_per_step.mean, b.slip_per_step.mean, 2e-4),
        "{what}: slip {:?} vs {:?}",
        a.slip_per_step,
        b.slip_per_step
    );
}

fn pixels() -> PrepareOptions {
    PrepareOptions {
        px_per_cm: Some(40.0),
        fps: Some(27.5),
        ..Default::default()
    }
}

#[test]
fn every_layout_reduces_to_the_plain_numbers() {
    let rig = Rig::default();
    let inds = synth::default_individuals();
    let sims: Vec<_> = inds
        .iter()
        .map(|i| synth::simulate(i, &rig, true))
        .collect();
    let cm = ReadOptions {
        units: Some(LengthUnit::Cm),
        ..Default::default()
    };
    for (k, sim) in sims.iter().enumerate() {
        let plain = table(
            &synth::write_plain(sim, &rig),
            Format::Plain,
            &Default::default(),
            &Default::default(),
        );
        for decimal in [Decimal::Point, Decimal::Comma] {
            for milliseconds in [false, true] {
                for crlf in [false, true] {
                    let style = KinoveaStyle {
                        decimal,
                        milliseconds,
                        crlf,
                    };
                    let what = format!("skate{} {style:?}", k + 1);
                    let csv = synth::write_kinovea_export(sim, &rig, style);
                    same(
                        &table(&csv, Format::Kinovea, &cm, &Default::default()),
                        &plain,
                        &format!("Kinovea CSV {what}"),
                    );
                    let txt = synth::write_kinovea_txt(sim, &rig, style);
                    same(
                        &table(&txt, Format::KinoveaTxt, &cm, &Default::default()),
                        &plain,
                        &format!("Kinovea text {what}"),
                    );
                }
            }
        }
        // Several animals in one file: each one picked by name gives its own numbers.
        let other = &sims[(k + 1) % sims.len()];
        let animals = [("skate_a", sim), ("skate_b", other)];
        for resaved in [false, true] {
            let text = synth::write_dlc_multi(&animals, &rig, resaved);
            let read = ReadOptions {
                individual: Some("skate_a".into()),
                ..Default::default()
            };
            same(
                &table(&text, Format::Dlc, &read, &pixels()),
                &plain,
                &format!("maDLC skate{} resaved={resaved}", k + 1),
            );
        }
        let text = synth::write_sleap(&animals, &rig);
        let read = ReadOptions {
            individual: Some("skate_a".into()),
            ..Default::default()
        };
        same(
            &table(&text, Format::Sleap, &read, &pixels()),
            &plain,
            &format!("SLEAP skate{}", k + 1),
        );
        // The same track from arrays (the Python route).
        let raw = read_str(
            "p.csv",
            &synth::write_plain(sim, &rig),
            None,
            &Default::default(),
        )
        .unwrap();
        let names: Vec<String> = raw.parts.iter().map(|p| p.name.clone()).collect();
        let n = raw.time.len();
        let mut flat = Vec::with_capacity(n * names.len() * 2);
        for f in 0..n {
            for p in &raw.parts {
                let q = p.points[f].unwrap_or([f64::NAN, f64::NAN]);
                flat.extend(q);
            }
        }
        let arrays = track::RawTrack::from_arrays(
            "arrays",
            Some(&raw.time),
            &names,
            &flat,
            None,
            track::Units::Px,
            false,
        )
        .unwrap();
        let tr = prepare(&arrays, &pixels()).unwrap();
        same(
            &analyze(&tr, &Default::default()).unwrap().table,
            &plain,
            "arrays",
        );
    }
}

#[test]
fn kinovea_time_unit_is_detected_and_may_be_given() {
    let rig = Rig::default();
    let sim = synth::simulate(&synth::default_individuals()[0], &rig, false);
    for milliseconds in [false, true] {
        let style = KinoveaStyle {
            decimal: Decimal::Comma,
            milliseconds,
            crlf: true,
        };
        let text = synth::write_kinovea_export(&sim, &rig, style);
        let mut read = ReadOptions {
            units: Some(LengthUnit::Cm),
            ..Default::default()
        };
        let raw = read_str("k.csv", &text, None, &read).unwrap();
        let tr = prepare(&raw, &Default::default()).unwrap();
        assert!((tr.fps - 27.5).abs() < 1e-3, "{}", tr.fps);
        // Giving the wrong unit is taken as given: a frame rate 1000 times off.
        read.time_unit = Some(if milliseconds {
            TimeUnit::S
        } else {
            TimeUnit::Ms
        });
        let raw = read_str("k.csv", &text, None, &read).unwrap();
        let tr = prepare(&raw, &Default::default()).unwrap();
        let ratio = if milliseconds { 1e-3 } else { 1e3 };
        assert!((tr.fps / 27.5 / ratio - 1.0).abs() < 1e-3, "{}", tr.fps);
    }
}
