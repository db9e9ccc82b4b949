//! Speed of the reduction: LOESS on one record, and the whole pipeline on one synthetic file.

use benthic_kinematics::synth::{self, Rig};
use benthic_kinematics::*;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let rig = Rig::default();
    let sim = synth::simulate(&synth::default_individuals()[0], &rig, true);
    let text = synth::write_plain(&sim, &rig);
    let raw = read_str("bench.csv", &text, None, &ReadOptions::default()).unwrap();
    let tr = prepare(&raw, &PrepareOptions::default()).unwrap();
    let x: Vec<f64> = tr.time.clone();
    let y: Vec<f64> = tr.points[0].iter().map(|p| p[0]).collect();
    c.bench_function("loess span 10% (651 points)", |b| {
        b.iter(|| loess::smooth(black_box(&x), black_box(&y), 0.1))
    });
    // A long record (198k frames, as a 33-minute video at 100 Hz): the kernel path of `smooth`
    // beside the point-by-point definition on a tenth of it (O(n k), so 1/100 of its full cost).
    let long_x: Vec<f64> = (0..198_000).map(|i| 0.01 * i as f64).collect();
    let long_y: Vec<f64> = long_x
        .iter()
        .map(|t| (0.7 * t).sin() + 0.1 * (5.3 * t).cos())
        .collect();
    let mut group = c.benchmark_group("loess long record");
    group.sample_size(10);
    group.bench_function("smooth, span 10% (198k points)", |b| {
        b.iter(|| loess::smooth(black_box(&long_x), black_box(&long_y), 0.1))
    });
    group.bench_function("smooth_pointwise, span 10% (19.8k points)", |b| {
        b.iter(|| {
            loess::smooth_pointwise(
                black_box(&long_x[..19_800]),
                black_box(&long_y[..19_800]),
                0.1,
            )
        })
    });
    group.finish();
    c.bench_function("read + prepare + analyze one file (651 frames)", |b| {
        b.iter(|| {
            let raw =
                read_str("bench.csv", black_box(&text), None, &ReadOptions::default()).unwrap();
            let tr = prepare(&raw, &PrepareOptions::default()).unwrap();
            analyze(&tr, &AnalysisOptions::default()).unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
