//! The Rust rate of the batch linear analysis behind `stay_cable.analyse` in Python (the issue's
//! "within 2x of the Rust rate"): 20,000 points of the paper's light cable on one thread, phi0
//! given, as `bindings/python/benchmarks/bench_python.py` times it through Python.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stay_cable::Scenario;
use stay_cable::grid::linspace;
use stay_cable::sweep::analyse_batch;

fn batch(c: &mut Criterion) {
    let Ok(scenario) = Scenario::paper_light() else {
        return;
    };
    let n = 20_000;
    let speeds = linspace(9.0, 16.0, n);
    let Ok(phi0) = speeds
        .iter()
        .map(|&u| scenario.phi0_rule().phi0(u))
        .collect::<Result<Vec<f64>, _>>()
    else {
        return;
    };
    let radii = vec![0.005; n];
    let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(1).build() else {
        return;
    };
    let mut group = c.benchmark_group("batch");
    group.throughput(Throughput::Elements(n as u64));
    group.sample_size(20);
    group.bench_function("analyse_batch_20000_one_thread", |b| {
        b.iter(|| pool.install(|| analyse_batch(&scenario, &speeds, &radii, Some(&phi0))));
    });
    group.finish();
}

criterion_group!(benches, batch);
criterion_main!(benches);
