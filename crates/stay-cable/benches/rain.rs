//! The rivulet and the wind both ways (issue targets, docs/film.md): the self-consistent rivulet
//! at one speed from the load atlas (target < 2 s), and a tenth of each run in time: 1 s of the
//! film and the flow on a fixed cylinder after a 0.5-s start-up (the 10-s run's target < 5 min)
//! and 6 s of the film on the moving light cable (the 60-s run's target < 10 min). `cargo xtask
//! bench` runs them and prints the times.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use stay_cable::Scenario;
use stay_cable::experiments::film_in_time::{TwoWayStudy, two_way_fixed_cylinder};
use stay_cable::experiments::film_load::mean_load;
use stay_cable::experiments::film_on_cable::{MovingCableStudy, film_on_moving_cable};
use stay_cable::experiments::rivulet_fixed_point::{FixedPointStudy, self_consistent_rivulets};
use stay_cable::film::RainSupply;

fn rain(c: &mut Criterion) {
    let scenario = Scenario::paper_light().unwrap();
    // 10 mm/h, 100 m down a cable at 30 degrees: the film figures' rain
    let supply = RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap();
    let mut group = c.benchmark_group("rain");
    group.sample_size(10);
    let fixed_point = FixedPointStudy::new(vec![12.0], supply);
    group.bench_function("self_consistent_one_speed", |b| {
        b.iter(|| self_consistent_rivulets(black_box(&scenario), &fixed_point).unwrap());
    });
    let mut two_way = TwoWayStudy::new(10.5, supply);
    two_way.startup = 0.5;
    two_way.duration = 1.0;
    group.bench_function("fixed_cylinder_1s", |b| {
        b.iter(|| two_way_fixed_cylinder(black_box(&scenario), &two_way).unwrap());
    });
    let load = mean_load("vortex").unwrap();
    let mut moving = MovingCableStudy::new(10.0, supply);
    moving.duration = 6.0;
    group.bench_function("moving_cable_6s", |b| {
        b.iter(|| film_on_moving_cable(black_box(&scenario), &load, &moving).unwrap());
    });
    group.finish();
}

criterion_group!(benches, rain);
criterion_main!(benches);
