//! Benchmarks of the vortex model: the velocity kernel (N vortices plus images onto the N
//! vortices, N = 1e2 to 1e4) and one full step of a developed plain-cylinder wake.
//! Throughput is in interactions (source-target pairs, images counted) per second.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use num_complex::Complex64;
use vortex2d::kernel::VortexSet;
use vortex2d::{RivuletMap, VortexParams, VortexSimulation};

fn cloud(n: usize) -> VortexSet {
    // a deterministic spiral of vortices outside the unit circle
    let positions = (0..n)
        .map(|k| Complex64::from_polar(1.2 + 0.01 * k as f64, 2.4 * k as f64))
        .collect();
    let circulations = (0..n)
        .map(|k| if k % 2 == 0 { 0.1 } else { -0.1 })
        .collect();
    VortexSet::new(positions, circulations, 1.0)
}

fn kernel(c: &mut Criterion) {
    let mut group = c.benchmark_group("vortex_kernel");
    for n in [100usize, 1000, 4000, 10_000] {
        let set = cloud(n);
        let mut out = Vec::new();
        group.throughput(Throughput::Elements((2 * n * n) as u64));
        if n >= 4000 {
            group.sample_size(10);
        }
        group.bench_with_input(BenchmarkId::from_parameter(n), &set, |b, set| {
            b.iter(|| {
                set.self_induced(black_box(0.0025), &mut out);
                black_box(out[0])
            });
        });
    }
    group.finish();
}

fn step(c: &mut Criterion) {
    let map = RivuletMap::new(0.09, 0.2, 50f64.to_radians()).unwrap();
    let mut sim = VortexSimulation::new(VortexParams::default(), map, 1.293, 10.5).unwrap();
    for _ in 0..600 {
        sim.step(Complex64::new(10.5, 0.0)).unwrap();
    }
    let mut group = c.benchmark_group("vortex_step");
    group.bench_function("developed_wake", |b| {
        b.iter_batched(
            || sim.clone(),
            |mut s| s.step(Complex64::new(10.5, 0.0)).unwrap(),
            criterion::BatchSize::SmallInput,
        );
    });
    group.finish();
}

criterion_group!(benches, kernel, step);
criterion_main!(benches);
