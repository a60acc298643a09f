//! The film's speed targets (issue: a steady film at one wind speed in under 1 s on one core,
//! a (U, rain intensity) map of 50 x 20 films in under a minute on 2 cores): one steady film of
//! the reference problem (`film::reference`: the vortex method's mean load at 12 m/s, the rain's
//! 0.36 mm film) on 256 cells, from uniform to steady. `cargo xtask bench` prints it with the map's
//! estimate.
#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use film::{FilmSolver, NumericsParams, reference};

fn steady(c: &mut Criterion) {
    let water = reference::inclined_section();
    let h0 = reference::rain_film_thickness().unwrap();
    let loading = reference::vortex_mean_load(12.0).unwrap();
    let numerics = NumericsParams {
        cells: 256,
        ..NumericsParams::default()
    };
    let solver = FilmSolver::new(water, numerics, &loading).unwrap();
    let mut group = c.benchmark_group("film");
    group.sample_size(20);
    group.bench_function("steady_256", |b| {
        b.iter(|| {
            let (state, steady) = solver
                .run_to_steady(solver.uniform(black_box(h0)).unwrap(), 1e-4, 1200.0)
                .unwrap();
            assert!(steady);
            state
        });
    });
    group.finish();
}

criterion_group!(benches, steady);
criterion_main!(benches);
