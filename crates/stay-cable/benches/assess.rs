//! The cable assessment at inventory scale: 200 cables x 3 modes x 60 wind speeds with the
//! required-damping search at every point and the damper design, the performance target of
//! docs/assess.md. `cargo xtask bench` runs it and prints the time.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use stay_cable::Scenario;
use stay_cable::assess::{AssessParams, assess_cable, inventory, speed_grid};

fn assess(c: &mut Criterion) {
    let scenario = Scenario::paper_light().unwrap();
    let cables = inventory::illustrative(200);
    let params = AssessParams::default().with_wind_speeds(speed_grid(0.5, 30.0));
    assert_eq!(params.wind_speeds.len(), 60);
    let mut group = c.benchmark_group("assess");
    group.sample_size(10);
    group.bench_function("inventory_200x3x60", |b| {
        b.iter(|| {
            cables
                .par_iter()
                .map(|cable| assess_cable(black_box(&scenario), cable, &params).unwrap())
                .count()
        });
    });
    group.finish();
}

criterion_group!(benches, assess);
criterion_main!(benches);
