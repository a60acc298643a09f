//! Soak: the vortex engine over 1e5 steps (about 43 s of flow at the converged Delta T round the
//! rivulet at 40 degrees), checking at every 1000th step that the loads are finite, the
//! circulation budget closes, the vortex count stays bounded and the resident memory does not
//! grow. Ignored in the normal suite (minutes); run with
//! `cargo test --release -p vortex2d --test soak -- --ignored --nocapture` (`SOAK_STEPS` to
//! change the length). docs/vortex2d.md records the last result.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::print_stderr
)]

use num_complex::Complex64;
use vortex2d::{Flow, RivuletMap, UpperSeparation, VortexParams, VortexSimulation};

/// Resident set size in kB (Linux), if readable.
fn resident_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
#[ignore = "a soak run of minutes: cargo test --release -p vortex2d --test soak -- --ignored"]
fn the_vortex_engine_stays_finite_closed_and_bounded_over_1e5_steps() {
    let steps: usize = std::env::var("SOAK_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100_000);
    let params = VortexParams::default().with_upper_separation(UpperSeparation::RivuletHeuristic {
        phi_star: 35f64.to_radians(),
    });
    let map = RivuletMap::new(0.09, 0.2, 40f64.to_radians()).unwrap();
    let mut sim = VortexSimulation::new(params, map, Flow::new(1.293, 10.5)).unwrap();
    let wind = Complex64::new(10.5, 0.0);
    let started = std::time::Instant::now();
    let (mut max_vortices, mut rss_early, mut rss_max) = (0usize, None, 0u64);
    for k in 1..=steps {
        let out = sim.step(wind).unwrap();
        assert!(
            out.loads.force.re.is_finite()
                && out.loads.force.im.is_finite()
                && out.loads.torque.is_finite(),
            "step {k}: non-finite loads"
        );
        if k % 1000 == 0 {
            let n = sim.vortices().len();
            max_vortices = max_vortices.max(n);
            assert!(n < 20_000, "step {k}: {n} vortices");
            let budget = sim.circulation_budget();
            let scale = budget.shed.abs().max(1.0);
            assert!(
                budget.residual().abs() < 1e-9 * scale,
                "step {k}: budget {budget:?}"
            );
            if let Some(rss) = resident_kb() {
                if k == steps / 10 {
                    rss_early = Some(rss);
                }
                rss_max = rss_max.max(rss);
            }
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    if let Some(early) = rss_early {
        assert!(
            rss_max < 2 * early + 50_000,
            "memory grew from {early} kB to {rss_max} kB"
        );
    }
    let budget = sim.circulation_budget();
    eprintln!(
        "soak: {steps} steps ({:.1} s of flow) in {seconds:.1} s ({:.2} ms/step); vortices at most \
         {max_vortices}, {} at the end; budget residual {:.2e} m^2/s of {:.3e} shed; resident \
         memory {} kB at a tenth, at most {rss_max} kB",
        steps as f64 * sim.time_step(),
        1e3 * seconds / steps as f64,
        sim.vortices().len(),
        budget.residual(),
        budget.shed,
        rss_early.map_or("-".to_owned(), |r| r.to_string()),
    );
}
