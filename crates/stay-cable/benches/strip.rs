//! The strip model (issue targets, docs/assess.md): one wind speed of a cable of 50 strips and 5
//! modes in a power-law wind (target < 10 ms), a 60-s quasi-steady run of the same in time (target
//! < 10 s), and a tenth of the benchmark inventory, 20 cables x 3 modes x 60 speeds with 40 strips
//! (the 200-cable inventory takes ten times as long; target < 1 min on 2 cores). `cargo xtask
//! bench` runs them and prints the times.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use stay_cable::Scenario;
use stay_cable::assess::{
    AssessParams, StripParams, StripRunParams, WindProfile, assess_cable_strips, inventory,
    speed_grid, strip_run,
};

fn strip(c: &mut Criterion) {
    let scenario = Scenario::paper_light().unwrap();
    let mut group = c.benchmark_group("strip");
    group.sample_size(10);
    let mut cable = inventory::illustrative(200).swap_remove(120);
    cable.modes = vec![1, 2, 3, 4, 5];
    let one_speed = AssessParams::default().with_wind_speeds(vec![10.0]);
    let fifty = StripParams::default().with_strips(50).with_profile(
        WindProfile::PowerLaw { exponent: 0.16 },
        10.0,
        20.0,
    );
    group.bench_function("one_speed_50x5", |b| {
        b.iter(|| assess_cable_strips(black_box(&scenario), &cable, &one_speed, &fifty).unwrap());
    });
    let run = StripRunParams::default();
    group.bench_function("run_60s_50x5", |b| {
        b.iter(|| strip_run(black_box(&scenario), &cable, &one_speed, &fifty, 10.0, &run).unwrap());
    });
    let tenth: Vec<_> = inventory::illustrative(200)
        .into_iter()
        .step_by(10)
        .collect();
    let params = AssessParams::default().with_wind_speeds(speed_grid(0.5, 30.0));
    let forty = StripParams::default();
    group.bench_function("inventory_20x3x60", |b| {
        b.iter(|| {
            tenth
                .par_iter()
                .map(|cable| {
                    assess_cable_strips(black_box(&scenario), cable, &params, &forty).unwrap()
                })
                .count()
        });
    });
    group.finish();
}

criterion_group!(benches, strip);
criterion_main!(benches);
