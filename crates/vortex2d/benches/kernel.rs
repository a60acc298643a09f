//! Benchmarks of the vortex velocity sums on the shared reference cloud
//! (`kernel::clouds::annulus_with_images`: N vortices and their N images, the N vortices as
//! targets), and of one full step of a developed wake. Throughput is in interactions
//! (source-target pairs, images counted) per second.
//!
//! * `direct_backends/<backend>`: N = 4000 on one thread, for each instruction set this CPU has
//!   (the scalar loop is the reference of the speed-ups);
//! * `direct_threads/4000`: the same with rayon over targets (scaling to all cores);
//! * `direct/<N>`, N = 1e2 to 1e6, one thread; above 1e4 only the first 2048 targets are summed
//!   (2048 x 2N interactions), which measures the rate at that source count without taking
//!   hours at N = 1e6;
//! * `fmm/<N>`, N = 1e2 to 1e6, the whole sum, one thread, default tolerance 1e-6, Rankine core
//!   0.05 R (the direct groups use the default Krasny blob; both cost the same per pair);
//! * `fmm_threads/100000`: the same on all cores.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use num_complex::Complex64;
use vortex2d::kernel::clouds::{self, Cloud};
use vortex2d::kernel::direct::{self, Backend, CoreModel, Kernel};
use vortex2d::kernel::fmm::{self, FmmParams};
use vortex2d::{RivuletMap, VortexParams, VortexSimulation};

/// The vortex counts of the `direct` and `fmm` groups.
pub const SIZES: [usize; 12] = [
    100, 300, 1000, 2000, 3000, 4000, 5000, 7000, 10_000, 100_000, 300_000, 1_000_000,
];

/// Targets summed by the `direct` group above 1e4 vortices.
pub const DIRECT_TARGET_CAP: usize = 2048;

/// The default core radius squared, (0.05 R)^2 with R = 0.09 m.
const CORE2: f64 = 0.0025 * 0.0081;

fn cloud(n: usize) -> Cloud {
    clouds::annulus_with_images(n, 0.09, 7)
}

fn one_thread(cloud: &Cloud, targets: usize, backend: Backend, out: &mut [[f64; 2]]) {
    let tx: Vec<f64> = cloud.targets[..targets].iter().map(|t| t.re).collect();
    let ty: Vec<f64> = cloud.targets[..targets].iter().map(|t| t.im).collect();
    out.fill([0.0; 2]);
    direct::accumulate_serial(
        cloud.sources.all(),
        &tx,
        &ty,
        Kernel::krasny(CORE2),
        backend,
        &mut out[..targets],
    );
}

fn direct_backends(c: &mut Criterion) {
    let n = 4000;
    let cloud = cloud(n);
    let mut out = vec![[0.0; 2]; n];
    let mut group = c.benchmark_group("direct_backends");
    group.throughput(Throughput::Elements((2 * n * n) as u64));
    group
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    for backend in [Backend::Scalar, Backend::Avx2, Backend::Avx512] {
        if backend.is_available() {
            group.bench_function(backend.name(), |b| {
                b.iter(|| one_thread(black_box(&cloud), n, backend, &mut out));
            });
        }
    }
    group.finish();
    let mut group = c.benchmark_group("direct_threads");
    group.throughput(Throughput::Elements((2 * n * n) as u64));
    group
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    let mut parallel = Vec::new();
    group.bench_function(BenchmarkId::from_parameter(n), |b| {
        b.iter(|| {
            direct::cauchy_sum(
                &cloud.sources,
                black_box(&cloud.targets),
                Kernel::krasny(CORE2),
                Backend::Auto,
                &mut parallel,
            );
            black_box(parallel[0])
        });
    });
    group.finish();
}

fn sizes(c: &mut Criterion) {
    let mut direct_group = c.benchmark_group("direct");
    quick(&mut direct_group);
    for n in SIZES {
        let cloud = cloud(n);
        let targets = if n > 10_000 { DIRECT_TARGET_CAP } else { n };
        let mut out = vec![[0.0; 2]; targets];
        direct_group.throughput(Throughput::Elements((targets * 2 * n) as u64));
        direct_group.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| one_thread(black_box(&cloud), targets, Backend::Auto, &mut out));
        });
    }
    direct_group.finish();
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut fmm_group = c.benchmark_group("fmm");
    quick(&mut fmm_group);
    for n in SIZES {
        let cloud = cloud(n);
        let mut out = Vec::new();
        fmm_group.throughput(Throughput::Elements((2 * n * n) as u64));
        fmm_group.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| single.install(|| fmm_sum(&cloud, &mut out)));
        });
    }
    fmm_group.finish();
    let mut threads_group = c.benchmark_group("fmm_threads");
    quick(&mut threads_group);
    let n = 100_000;
    let cloud = cloud(n);
    let mut out = Vec::new();
    threads_group.throughput(Throughput::Elements((2 * n * n) as u64));
    threads_group.bench_function(BenchmarkId::from_parameter(n), |b| {
        b.iter(|| fmm_sum(&cloud, &mut out));
    });
    threads_group.finish();
}

/// Ten samples, short warm-up and measurement: the large sizes take seconds an iteration.
fn quick(group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
}

/// The FMM on the cloud with the Rankine core of the default radius (the kernel
/// `Summation::Auto` hands to the FMM).
fn fmm_sum(cloud: &Cloud, out: &mut Vec<Complex64>) -> Complex64 {
    fmm::cauchy_sum(
        &cloud.sources,
        black_box(&cloud.targets),
        Kernel::new(CoreModel::Rankine, CORE2.sqrt()),
        &FmmParams::default(),
        out,
    );
    black_box(out[0])
}

/// One step of a developed wake (1 s of flow) at the paper's Delta T = 0.2 R/U (about 170
/// vortices, the figure tracked since issue 6) and at the default, converged 0.05 R/U.
fn step(c: &mut Criterion) {
    let map = RivuletMap::new(0.09, 0.2, 50f64.to_radians()).unwrap();
    let mut group = c.benchmark_group("vortex_step");
    for (name, params) in [
        ("developed_wake", VortexParams::paper_step()),
        ("developed_wake_dt0.05", VortexParams::default()),
    ] {
        let mut sim = VortexSimulation::new(params, map, vortex2d::Flow::new(1.293, 10.5)).unwrap();
        while sim.time() < 1.0 {
            sim.step(Complex64::new(10.5, 0.0)).unwrap();
        }
        group.bench_function(name, |b| {
            b.iter_batched(
                || sim.clone(),
                |mut s| s.step(Complex64::new(10.5, 0.0)).unwrap(),
                criterion::BatchSize::SmallInput,
            );
        });
    }
    group.finish();
}

criterion_group!(benches, direct_backends, sizes, step);
criterion_main!(benches);
