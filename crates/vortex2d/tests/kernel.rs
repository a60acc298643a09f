//! The summation paths against the straightforward reference: every SIMD backend to 1e-12, the
//! vortex-set sums against the one-point loop, the expansions against exact values, and the FMM
//! error against its tolerance on uniform and strongly clustered clouds.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_complex::Complex64;
use proptest::prelude::*;
use vortex2d::kernel::clouds::{self, Cloud, max_relative_error as relative_error};
use vortex2d::kernel::direct::{self, Backend, CoreModel, Kernel, Sources};
use vortex2d::kernel::fmm::{self, FmmParams};
use vortex2d::kernel::{Summation, VortexSet};

fn reference(cloud: &Cloud, kernel: Kernel) -> Vec<Complex64> {
    cloud
        .targets
        .iter()
        .map(|&t| direct::reference_sum(&cloud.sources, t, kernel))
        .collect()
}

/// The singular kernel, a Krasny blob and a Rankine core of radius `core` (m).
fn kernels(core: f64) -> [Kernel; 3] {
    [
        Kernel::SINGULAR,
        Kernel::new(CoreModel::Krasny, core),
        Kernel::new(CoreModel::Rankine, core),
    ]
}

const BACKENDS: [Backend; 4] = [
    Backend::Auto,
    Backend::Scalar,
    Backend::Avx2,
    Backend::Avx512,
];

#[test]
fn every_backend_matches_the_reference_to_1e_12() {
    // 1000 targets (parallel path) and odd sizes (SIMD tails), singular and blob kernels, the
    // targets on the sources (self terms dropped)
    for n in [1, 7, 13, 100, 1000] {
        let cloud = clouds::annulus_with_images(n, 0.09, n as u64);
        for kernel in kernels(0.0045) {
            let expected = reference(&cloud, kernel);
            for backend in BACKENDS {
                let mut out = Vec::new();
                direct::cauchy_sum(&cloud.sources, &cloud.targets, kernel, backend, &mut out);
                let error = relative_error(&out, &expected);
                assert!(error < 1e-12, "{backend:?} n = {n} {kernel:?}: {error:e}");
            }
        }
    }
}

#[test]
fn the_detected_backend_runs_here() {
    let best = Backend::detect();
    assert!(best.is_available());
    assert_ne!(best, Backend::Auto);
    assert_eq!(Backend::Auto.name(), best.name());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn backends_agree_on_random_clouds(n in 1usize..80, seed in 0u64..1000, core in 0.0f64..0.1) {
        let cloud = clouds::uniform_square(n, seed);
        for kernel in kernels(core) {
            let expected = reference(&cloud, kernel);
            for backend in BACKENDS {
                let mut out = Vec::new();
                direct::cauchy_sum(&cloud.sources, &cloud.targets, kernel, backend, &mut out);
                prop_assert!(relative_error(&out, &expected) < 1e-12);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    #[test]
    fn fmm_meets_its_tolerance_on_random_clouds(
        n in 1usize..3000,
        seed in 0u64..1000,
        leaf_size in 1usize..100,
        theta in 0.3f64..0.7,
        exponent in 4i32..11,
        rankine in proptest::bool::ANY,
        clustered in proptest::bool::ANY,
    ) {
        let cloud = if clustered { clouds::annulus_with_images(n, 0.09, seed) } else { clouds::uniform_square(n, seed) };
        let kernel = if rankine { Kernel::new(CoreModel::Rankine, 0.0045) } else { Kernel::SINGULAR };
        let tolerance = 10f64.powi(-exponent);
        let mut exact = Vec::new();
        direct::cauchy_sum(&cloud.sources, &cloud.targets, kernel, Backend::Auto, &mut exact);
        let mut fast = Vec::new();
        fmm::cauchy_sum(&cloud.sources, &cloud.targets, kernel, &FmmParams::default().with_tolerance(tolerance).with_theta(theta).with_leaf_size(leaf_size), &mut fast);
        let error = relative_error(&fast, &exact);
        prop_assert!(error <= tolerance, "error {error:e} > tolerance {tolerance:e}");
    }
}

#[test]
fn vortex_set_sums_match_the_one_point_loop() {
    let cloud = clouds::annulus_with_images(300, 1.0, 3);
    let circulations: Vec<f64> = (0..300).map(|j| cloud.sources.strength(j)).collect();
    let mut set = VortexSet::new(cloud.targets, circulations, 1.0);
    set.central = 0.3;
    for kernel in kernels(0.05) {
        let expected: Vec<Complex64> = (0..set.len())
            .map(|j| set.conj_velocity_reference(set.positions()[j], Some(j), kernel))
            .collect();
        for summation in [
            Summation::Auto,
            Summation::Direct(Backend::Scalar),
            Summation::Direct(Backend::Auto),
        ] {
            let mut out = Vec::new();
            set.at_points_with(set.positions(), kernel, summation, &mut out);
            assert!(relative_error(&out, &expected) < 1e-12, "{summation:?}");
        }
        // all targets together (500 x 300 sources: the parallel path) give the one-point values
        // to the bit
        let targets: Vec<Complex64> = (0..500)
            .map(|k| Complex64::from_polar(1.0, 0.013 * f64::from(k)))
            .collect();
        let mut together = Vec::new();
        set.conj_velocities(&targets, kernel, &mut together);
        for (t, v) in targets.iter().zip(&together) {
            let one = set.conj_velocity(*t, None, kernel);
            assert_eq!(
                (v.re.to_bits(), v.im.to_bits()),
                (one.re.to_bits(), one.im.to_bits())
            );
        }
        // the one-point fast path (no skip) and the surface derivative
        for t in [
            Complex64::new(1.0, 0.5),
            Complex64::from_polar(1.0, 2.0),
            set.positions()[7] * 1.001,
        ] {
            let (fast, slow) = (
                set.conj_velocity(t, None, kernel),
                set.conj_velocity_reference(t, None, kernel),
            );
            assert!(
                (fast - slow).norm() < 1e-12 * slow.norm(),
                "{fast} vs {slow}"
            );
        }
        for t in [
            Complex64::new(1.0, 0.5),
            Complex64::from_polar(1.0, 2.0),
            Complex64::from_polar(1.0, -0.3),
        ] {
            let (fast, slow) = (
                set.conj_velocity_derivative(t),
                set.conj_velocity_derivative_reference(t),
            );
            assert!(
                (fast - slow).norm() < 1e-12 * slow.norm(),
                "{fast} vs {slow}"
            );
            for backend in BACKENDS {
                let d = direct::derivative_sum(set.sources(), t, backend);
                let r = direct::reference_derivative(set.sources(), t);
                assert!((d - r).norm() < 1e-12 * r.norm(), "{backend:?}");
            }
        }
        let mut out = Vec::new();
        set.at_points_with(
            set.positions(),
            kernel,
            Summation::Fmm(FmmParams::default().with_leaf_size(8)),
            &mut out,
        );
        let error = relative_error(&out, &expected);
        // blob far field replaced by the singular kernel: within delta^2 / d^2 of the blob sum
        // exact far field (singular, Rankine): the tolerance; a Krasny blob's far field is
        // replaced by point vortices, within delta^2 / d^2 of the blob sum
        let bound = if kernel.exact_beyond().is_some() {
            1e-6
        } else {
            1e-2
        };
        assert!(error < bound, "fmm {kernel:?}: {error:e}");
    }
}

#[test]
fn fmm_error_meets_the_tolerance_and_falls_with_it() {
    let clouds = [
        clouds::uniform_square(20_000, 1),
        clouds::annulus_with_images(10_000, 0.09, 2),
    ];
    for cloud in &clouds {
        let expected: Vec<Complex64> = {
            let mut out = Vec::new();
            direct::cauchy_sum(
                &cloud.sources,
                &cloud.targets,
                Kernel::SINGULAR,
                Backend::Auto,
                &mut out,
            );
            out
        };
        let mut previous = f64::INFINITY;
        for tolerance in [1e-3, 1e-6, 1e-9, 1e-12] {
            let params = FmmParams::default().with_tolerance(tolerance);
            let mut out = Vec::new();
            fmm::cauchy_sum(
                &cloud.sources,
                &cloud.targets,
                Kernel::SINGULAR,
                &params,
                &mut out,
            );
            let error = relative_error(&out, &expected);
            assert!(
                error <= tolerance.max(1e-13),
                "tolerance {tolerance:e}: error {error:e}"
            );
            assert!(
                error < previous || error < 1e-13,
                "error did not fall: {error:e} after {previous:e}"
            );
            previous = error;
        }
    }
}

#[test]
fn fmm_reproduces_the_rankine_core_to_the_tolerance() {
    // dense enough that many leaves are closer than the core: those pairs must stay direct
    let cloud = clouds::annulus_with_images(20_000, 0.09, 5);
    for core in [0.0045, 0.02] {
        let kernel = Kernel::new(CoreModel::Rankine, core);
        let mut expected = Vec::new();
        direct::cauchy_sum(
            &cloud.sources,
            &cloud.targets,
            kernel,
            Backend::Auto,
            &mut expected,
        );
        let mut out = Vec::new();
        fmm::cauchy_sum(
            &cloud.sources,
            &cloud.targets,
            kernel,
            &FmmParams::default(),
            &mut out,
        );
        let error = relative_error(&out, &expected);
        assert!(error < 1e-6, "core {core}: {error:e}");
    }
}

#[test]
fn auto_summation_never_changes_the_kernel() {
    // above the crossover: a Krasny blob stays on the direct sum (bit-for-bit), a Rankine core
    // goes to the FMM within its tolerance
    let n = vortex2d::kernel::FMM_CROSSOVER + 10;
    let cloud = clouds::annulus_with_images(n, 1.0, 11);
    let circulations: Vec<f64> = (0..n).map(|j| cloud.sources.strength(j)).collect();
    let set = VortexSet::new(cloud.targets, circulations, 1.0);
    for kernel in kernels(0.05) {
        let (mut auto, mut direct_out) = (Vec::new(), Vec::new());
        set.at_points_with(set.positions(), kernel, Summation::Auto, &mut auto);
        set.at_points_with(
            set.positions(),
            kernel,
            Summation::Direct(Backend::Auto),
            &mut direct_out,
        );
        let error = relative_error(&auto, &direct_out);
        if kernel.exact_beyond().is_some() {
            assert!(error > 0.0 && error < 1e-6, "{kernel:?}: {error:e}");
        } else {
            assert!(error == 0.0, "{kernel:?}: {error:e}");
        }
    }
}

#[test]
fn fmm_handles_degenerate_clouds() {
    // coincident points (depth limit), a single point, a line, and no targets
    let mut sources = Sources::default();
    for k in 0..200 {
        sources.push(
            Complex64::new(1.0, 2.0),
            if k % 2 == 0 { 1.0 } else { -0.5 },
        );
    }
    sources.push(Complex64::new(3.0, 2.0), 1.0);
    let targets = vec![
        Complex64::new(1.0, 2.0),
        Complex64::new(5.0, 5.0),
        Complex64::new(1.0, 2.5),
    ];
    let expected: Vec<Complex64> = targets
        .iter()
        .map(|&t| direct::reference_sum(&sources, t, Kernel::SINGULAR))
        .collect();
    let mut out = Vec::new();
    fmm::cauchy_sum(
        &sources,
        &targets,
        Kernel::SINGULAR,
        &FmmParams::default().with_leaf_size(4),
        &mut out,
    );
    assert!(relative_error(&out, &expected) < 1e-9);
    let line: Vec<Complex64> = (0..5000)
        .map(|k| Complex64::new(k as f64 * 1e-3, 0.0))
        .collect();
    let line_sources = Sources::new(&line, &vec![1.0; 5000]);
    let expected: Vec<Complex64> = line
        .iter()
        .map(|&t| direct::reference_sum(&line_sources, t, Kernel::SINGULAR))
        .collect();
    fmm::cauchy_sum(
        &line_sources,
        &line,
        Kernel::SINGULAR,
        &FmmParams::default(),
        &mut out,
    );
    assert!(relative_error(&out, &expected) < 1e-6);
    fmm::cauchy_sum(
        &line_sources,
        &[],
        Kernel::SINGULAR,
        &FmmParams::default(),
        &mut out,
    );
    assert!(out.is_empty());
}

#[test]
fn fmm_parameters_are_validated() {
    assert!(FmmParams::default().validate().is_ok());
    assert!(FmmParams::default().with_tolerance(0.0).validate().is_err());
    assert!(FmmParams::default().with_theta(1.0).validate().is_err());
    assert!(FmmParams::default().with_leaf_size(0).validate().is_err());
    assert_eq!(FmmParams::default().order(), 20);
}

#[test]
fn the_fmm_is_the_same_on_one_thread_and_on_many() {
    let cloud = clouds::annulus_with_images(30_000, 0.09, 8);
    let params = FmmParams::default();
    let mut many = Vec::new();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    pool.install(|| {
        fmm::cauchy_sum(
            &cloud.sources,
            &cloud.targets,
            Kernel::SINGULAR,
            &params,
            &mut many,
        );
    });
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut one = Vec::new();
    single.install(|| {
        fmm::cauchy_sum(
            &cloud.sources,
            &cloud.targets,
            Kernel::SINGULAR,
            &params,
            &mut one,
        );
    });
    // the split moves some M2L translations one level down, so the two differ at the level of
    // the truncation error; both must meet the tolerance
    let mut exact = Vec::new();
    direct::cauchy_sum(
        &cloud.sources,
        &cloud.targets,
        Kernel::SINGULAR,
        Backend::Auto,
        &mut exact,
    );
    for (name, values) in [("3 threads", &many), ("1 thread", &one)] {
        let error = relative_error(values, &exact);
        assert!(error <= params.tolerance, "{name}: {error:e}");
    }
    assert!(
        relative_error(&many, &one) > 0.0,
        "the split should change the translation levels"
    );
}
