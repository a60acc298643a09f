//! Benchmarks of the linear model: one full eigen-analysis (build G, eigen-decompose, delta), one
//! sign-only stability decision (build G, Routh criterion) and a 200 x 200 (U, R_c) sweep.
//! `cargo xtask bench` runs them and prints analyses per second.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use aero_data::{AnalyticCoefficients, ConstantPhi0};
use cable_linear::{CableParams, OperatingPoint, StabilityProblem, sweep_speed_radius};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn analysis(c: &mut Criterion) {
    let coefficients = AnalyticCoefficients::test_set();
    let problem = StabilityProblem::new(CableParams::light(), &coefficients);
    let point = OperatingPoint {
        wind_speed: 10.5,
        characteristic_radius: 0.005,
        phi0: 0.87,
    };
    let mut group = c.benchmark_group("linear");
    group.throughput(Throughput::Elements(1));
    group.bench_function("analysis", |b| {
        b.iter(|| problem.analyse(black_box(point)).unwrap().stability_index());
    });
    group.bench_function("sign_only", |b| {
        b.iter(|| problem.is_stable(black_box(point)).unwrap());
    });
    let speeds: Vec<f64> = (0..200).map(|i| 9.0 + 7.0 * i as f64 / 199.0).collect();
    let radii: Vec<f64> = (0..200).map(|i| 0.012 * i as f64 / 199.0).collect();
    group.throughput(Throughput::Elements(40_000));
    group.sample_size(10);
    group.bench_function("sweep_200x200", |b| {
        b.iter(|| sweep_speed_radius(&problem, &ConstantPhi0(0.87), &speeds, &radii).unwrap());
    });
    group.finish();
}

criterion_group!(benches, analysis);
criterion_main!(benches);
