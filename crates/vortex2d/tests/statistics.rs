//! The error bars: batch means against the exact answer of AR(1) series, the Student quantile,
//! the Strouhal estimate and the amplitude spectrum on signals of known frequency content.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use vortex2d::statistics::{
    amplitude_spectrum, autocorrelation_time, mean_estimate, rms_estimate, strouhal, student_t_975,
};

/// A small deterministic generator (SplitMix64) and Box-Muller normals, so the test needs no
/// random-number crate and gives the same series everywhere.
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn next(&mut self) -> f64 {
        let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// x_k = a x_{k-1} + e_k, e ~ N(0, 1), started in the stationary distribution.
fn ar1(a: f64, n: usize, seed: u64) -> Vec<f64> {
    let mut normal = Normal(seed);
    let mut x = normal.next() / (1.0 - a * a).sqrt();
    (0..n)
        .map(|_| {
            x = a * x + normal.next();
            x
        })
        .collect()
}

#[test]
fn the_autocorrelation_time_of_ar1_is_its_exact_value() {
    // tau_int = (1 + a) / (1 - a)
    for a in [0.0, 0.5, 0.9] {
        let exact = (1.0 + a) / (1.0 - a);
        let tau = autocorrelation_time(&ar1(a, 200_000, 7));
        assert!(
            (tau - exact).abs() < 0.06 * exact,
            "a = {a}: tau_int {tau} against {exact}"
        );
    }
}

#[test]
fn batch_means_give_the_exact_standard_error_of_ar1_and_cover_the_mean() {
    // Var(mean) -> tau_int / ((1 - a^2) n) for an AR(1) of unit innovations.
    let (a, n, trials) = (0.9, 20_000, 400);
    let exact = ((1.0 + a) / (1.0 - a) / ((1.0 - a * a) * n as f64)).sqrt();
    let (mut covered, mut se_sum) = (0, 0.0);
    for seed in 0..trials {
        let e = mean_estimate(&ar1(a, n, 1000 + seed));
        se_sum += e.std_error;
        covered += usize::from(e.mean.abs() <= e.ci95);
        assert!(e.batches >= 10);
    }
    let se = se_sum / trials as f64;
    assert!(
        (se - exact).abs() < 0.1 * exact,
        "mean standard error {se} against the exact {exact}"
    );
    // 95 % nominal; 400 trials give a binomial sd of 1.1 %
    let coverage = covered as f64 / trials as f64;
    assert!(
        (0.91..=0.99).contains(&coverage),
        "coverage {coverage} of the 95 % interval"
    );
}

#[test]
fn the_rms_estimate_of_a_normal_series_is_its_standard_deviation() {
    let xs: Vec<f64> = ar1(0.0, 50_000, 3).iter().map(|x| 2.0 * x).collect();
    let e = rms_estimate(&xs);
    assert!((e.mean - 2.0).abs() < 3.0 * e.std_error + 1e-12, "{e:?}");
    assert!(e.ci95 > 0.0 && e.ci95 < 0.05);
}

#[test]
fn too_short_a_record_has_no_interval() {
    let e = mean_estimate(&[1.0, 2.0, 3.0]);
    assert!((e.mean - 2.0).abs() < 1e-15);
    assert!(e.ci95.is_nan() && e.batches == 0);
}

#[test]
fn student_quantiles_match_the_tables() {
    for (dof, t) in [
        (1, 12.706205),
        (2, 4.302653),
        (4, 2.776445),
        (9, 2.262157),
        (19, 2.093024),
        (29, 2.045230),
        (99, 1.984217),
    ] {
        let got = student_t_975(dof);
        assert!((got - t).abs() < 1.5e-3 * t, "dof {dof}: {got} against {t}");
    }
}

#[test]
fn strouhal_finds_a_sine_and_the_centroid_of_two() {
    // D = U = 1 so St = f; 0.25 and a weaker 0.35 give the centroid (0.25 + 0.35 w) / (1 + w)
    let dt = 0.05;
    let n = 40_000;
    let one: Vec<f64> = (0..n)
        .map(|k| (std::f64::consts::TAU * 0.25 * k as f64 * dt).sin())
        .collect();
    let st = strouhal(&one, dt, 1.0, 1.0).unwrap();
    assert!((st.peak - 0.25).abs() < 0.1 * st.resolution, "{st:?}");
    assert!((st.centroid - 0.25).abs() < st.resolution, "{st:?}");
    let w: f64 = 0.5; // power ratio of the second line
    let two: Vec<f64> = (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            (std::f64::consts::TAU * 0.25 * t).sin()
                + w.sqrt() * (std::f64::consts::TAU * 0.35 * t).sin()
        })
        .collect();
    let st = strouhal(&two, dt, 1.0, 1.0).unwrap();
    let expected = (0.25 + 0.35 * w) / (1.0 + w);
    assert!(
        (st.centroid - expected).abs() < 0.01,
        "{} against {expected}",
        st.centroid
    );
    assert!((st.peak - 0.25).abs() < 0.1 * st.resolution);
}

/// a sin(2 pi f t) + b sin(2 pi g t) + offset, sampled n times every dt.
fn two_sines(n: usize, dt: f64, (a, f): (f64, f64), (b, g): (f64, f64), offset: f64) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            offset
                + a * (std::f64::consts::TAU * f * t).sin()
                + b * (std::f64::consts::TAU * g * t).sin()
        })
        .collect()
}

#[test]
fn the_amplitude_spectrum_reads_the_amplitude_of_sines_on_its_bins() {
    let (n, dt) = (1024, 0.01);
    let bin = 1.0 / (n as f64 * dt);
    let x = two_sines(n, dt, (0.3, 50.0 * bin), (0.05, 120.0 * bin), 2.0);
    let s = amplitude_spectrum(&x, dt, f64::INFINITY).unwrap();
    assert_eq!(s.frequency_hz.len(), n / 2);
    assert!((s.frequency_hz[50] - 50.0 * bin).abs() < 1e-12);
    assert!((s.amplitude[50] - 0.3).abs() < 1e-12, "{}", s.amplitude[50]);
    assert!(
        (s.amplitude[120] - 0.05).abs() < 1e-12,
        "{}",
        s.amplitude[120]
    );
    // the Hann window puts half the amplitude in each neighbouring bin, nothing further out
    for k in [49, 51] {
        assert!(
            (s.amplitude[k] - 0.15).abs() < 1e-12,
            "bin {k}: {}",
            s.amplitude[k]
        );
    }
    for k in (0..n / 2).filter(|k| ![49, 50, 51, 119, 120, 121].contains(k)) {
        assert!(s.amplitude[k] < 1e-12, "bin {k}: {}", s.amplitude[k]);
    }
    // the mean is removed; the band ends at the requested frequency
    let cut = amplitude_spectrum(&x, dt, 60.5 * bin).unwrap();
    assert_eq!(cut.frequency_hz.len(), 61);
    assert_eq!(cut.amplitude[..], s.amplitude[..61]);
}

#[test]
fn off_a_bin_the_peak_loses_at_most_the_scalloping_loss() {
    let (n, dt) = (2048, 0.005);
    let bin = 1.0 / (n as f64 * dt);
    for offset in [0.1, 0.25, 0.5] {
        let x = two_sines(n, dt, (1.0, (200.0 + offset) * bin), (0.0, 0.0), 0.0);
        let s = amplitude_spectrum(&x, dt, f64::INFINITY).unwrap();
        let (at, peak) = s
            .amplitude
            .iter()
            .copied()
            .enumerate()
            .fold(
                (0, 0.0),
                |best, (k, a)| if a > best.1 { (k, a) } else { best },
            );
        // the peak is the bin nearest the sine's frequency
        let nearest: &[usize] = if offset < 0.4 { &[200] } else { &[200, 201] };
        assert!(nearest.contains(&at), "offset {offset}: bin {at}");
        // Hann: |W(1/2)| / W(0) = 8 / (3 pi) = 0.8488 at half a bin
        assert!(
            (0.848..=1.0 + 1e-9).contains(&peak),
            "offset {offset}: {peak}"
        );
    }
}

#[test]
fn no_spectrum_of_a_short_or_broken_record() {
    let x = vec![0.0; 15];
    assert!(amplitude_spectrum(&x, 0.1, 1.0).is_none());
    let mut y = vec![0.0; 64];
    assert!(amplitude_spectrum(&y, 0.0, 1.0).is_none());
    assert!(amplitude_spectrum(&y, f64::NAN, 1.0).is_none());
    assert!(amplitude_spectrum(&y, 0.1, f64::NAN).is_none());
    assert!(amplitude_spectrum(&y, 0.1, -1.0).is_none());
    y[3] = f64::NAN;
    assert!(amplitude_spectrum(&y, 0.1, 1.0).is_none());
}

proptest::proptest! {
    /// The spectrum is linear in the record's scale and blind to its mean.
    #[test]
    fn the_spectrum_scales_with_the_record_and_ignores_its_mean(
        c in -1e3f64..1e3, offset in -1e3f64..1e3, seed in 0u64..1000,
    ) {
        let mut normal = Normal(seed);
        let x: Vec<f64> = (0..128).map(|_| normal.next()).collect();
        let y: Vec<f64> = x.iter().map(|v| c * v + offset).collect();
        let (sx, sy) = (
            amplitude_spectrum(&x, 0.01, f64::INFINITY).unwrap(),
            amplitude_spectrum(&y, 0.01, f64::INFINITY).unwrap(),
        );
        for (a, b) in sx.amplitude.iter().zip(&sy.amplitude) {
            proptest::prop_assert!((c.abs() * a - b).abs() <= 1e-9 * (1.0 + c.abs() + offset.abs()));
        }
    }
}
