//! The result must not depend on the CPU: a short shedding run on every kernel backend this CPU
//! has (scalar, AVX2, AVX-512) gives averages that agree within their intervals.
//!
//! The backends differ only by rounding, but the wake is chaotic, so after a few hundred steps the
//! runs are different realisations of the same flow: their means must agree statistically, not
//! bitwise. Each pair is compared at the 99.9 % level, |m_a - m_b| <= 3.29 sqrt(se_a^2 + se_b^2)
//! (batch-means standard errors), a Bonferroni level for the up to 3 pairs x 3 quantities
//! compared (family-wise 1 % at most), chosen before the runs.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::agree;
use vortex2d::kernel::{Backend, Summation};
use vortex2d::{RivuletMap, VortexParams, driver};

#[test]
fn every_backend_gives_the_same_averages_within_their_intervals() {
    let backends: Vec<Backend> = [Backend::Scalar, Backend::Avx2, Backend::Avx512]
        .into_iter()
        .filter(|b| b.is_available())
        .collect();
    let map = RivuletMap::new(0.09, 0.0, 0.0).unwrap();
    let runs: Vec<_> = backends
        .iter()
        .map(|&backend| {
            let params = VortexParams::plain_cylinder()
                .with_time_step(0.2)
                .with_summation(Summation::Direct(backend));
            driver::fixed_body(
                map,
                params,
                vortex2d::Flow::new(1.293, 10.5),
                vortex2d::Averaging {
                    transient: 0.3,
                    average: 2.7,
                },
            )
            .unwrap()
        })
        .collect();
    for (i, a) in runs.iter().enumerate() {
        for (j, b) in runs.iter().enumerate().skip(i + 1) {
            let pair = format!("{} vs {}", backends[i].name(), backends[j].name());
            agree(&format!("{pair}: C_d"), &a.drag, &b.drag);
            agree(&format!("{pair}: C_l"), &a.lift, &b.lift);
            agree(&format!("{pair}: rms C_l"), &a.lift_rms, &b.lift_rms);
        }
    }
    // the averages are of developed shedding, not of a still flow
    for r in &runs {
        assert!(
            r.drag.mean > 0.5 && r.lift_rms.mean > 0.1,
            "{r:?}",
            r = r.drag
        );
    }
}
