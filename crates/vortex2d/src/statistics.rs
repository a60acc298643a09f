//! Honest error bars for time averages of a correlated record, and a Strouhal number that holds
//! for a broad-band lift.
//!
//! **Mean with its interval.** For a stationary record x_1..x_n with integrated autocorrelation
//! time
//!
//!   tau_int = 1 + 2 sum_{k >= 1} rho_k      (in samples; the variance of the mean is
//!                                            tau_int sigma^2 / n for n >> tau_int),
//!
//! estimated with Sokal's automatic window (the smallest M with M >= 5 tau_int(M)), the standard
//! error of the mean comes from **batch means**: the record is cut into b batches of equal
//! length, at least 10 tau_int samples each (so the batch means are nearly independent) and at
//! least [`MIN_BATCHES`] of them; the standard error is the standard deviation of the batch means
//! over sqrt(b), and the 95 % interval is mean +- t_{0.975, b-1} SE (Student's t). Batch means is
//! used, not tau_int sigma^2 / n, because it needs no model of the correlation; tau_int is
//! reported with it and sets the batch length. [`MeanEstimate::effective_samples`] = n / tau_int.
//!
//! **Strouhal number.** The lift of the vortex model is broad-band (peaks of similar power between
//! St 0.22 and 0.31), so the largest bin of one periodogram jumps between them with the record
//! length. We define St as the power-weighted mean frequency (the spectral centroid) of the
//! Welch-averaged lift spectrum in the band St in [[`STROUHAL_BAND`]], times D/U: a continuous
//! functional of the spectrum, which converges as the spectrum does. The segments resolve
//! [`STROUHAL_RESOLUTION`] in St (each lasts D / (0.02 U), about 12 shedding periods); the Welch
//! average uses 50 %-overlapping Hann-windowed segments, and the 95 % interval comes from the
//! centroids of the non-overlapping ones (t with segments - 1 degrees of freedom; none below
//! [`MIN_SEGMENTS`]).
//! The peak of the Welch spectrum (parabolic refinement) is reported beside it, since experiments
//! quote the peak.
//!
//! **Amplitude spectrum.** For a record x_0..x_{n-1} sampled every dt, [`amplitude_spectrum`]
//! gives, at f_k = k / (n dt) for 0 <= k < n/2 (no Nyquist bin),
//!
//!   A_k = 2 |sum_j w_j (x_j - xbar) e^{-2 pi i j k / n}| / sum_j w_j,   w_j = 1/2 - 1/2 cos(2 pi j / n),
//!
//! (A_0 without the factor 2: one-sided, and after the mean is removed only leakage), so a sine
//! of amplitude a whose frequency falls on a bin reads A_k = a there (the Hann window's coherent
//! gain, sum w / n = 1/2, divided out); off a bin the peak is lower by at most the window's
//! scalloping loss (1.42 dB, a factor 0.85).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The fewest batches a batch-means interval is built from.
pub const MIN_BATCHES: usize = 10;
/// Batches are at least this many integrated autocorrelation times long.
pub const BATCH_TAU_MULTIPLE: f64 = 10.0;
/// Sokal's window constant c: the sum of rho_k is cut at the first M >= c tau_int(M).
pub const SOKAL_WINDOW: f64 = 5.0;
/// The St band of the spectral centroid.
pub const STROUHAL_BAND: [f64; 2] = [0.1, 0.5];
/// The frequency resolution of the Welch segments, in St: a segment lasts D / (U x this).
pub const STROUHAL_RESOLUTION: f64 = 0.02;
/// The fewest non-overlapping segments an St interval is built from.
pub const MIN_SEGMENTS: usize = 3;

/// A time average with its uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanEstimate {
    /// The mean of the record.
    pub mean: f64,
    /// Its standard error from batch means.
    pub std_error: f64,
    /// Half-width of the 95 % interval, t_{0.975, batches - 1} x `std_error`.
    pub ci95: f64,
    /// The integrated autocorrelation time, samples.
    pub autocorrelation_samples: f64,
    /// Samples in the record.
    pub samples: usize,
    /// Batches used.
    pub batches: usize,
}

impl MeanEstimate {
    /// n / tau_int: the number of effectively independent samples.
    pub fn effective_samples(&self) -> f64 {
        self.samples as f64 / self.autocorrelation_samples.max(1.0)
    }
}

/// The integrated autocorrelation time of `xs` in samples (>= 1 for a positively correlated
/// record; 1 for white noise), by FFT and Sokal's automatic window. NaN for fewer than 4 samples
/// or a constant record.
pub fn autocorrelation_time(xs: &[f64]) -> f64 {
    let n = xs.len();
    if n < 4 {
        return f64::NAN;
    }
    let rho = autocorrelation(xs);
    if !rho[0].is_finite() || rho[0] <= 0.0 {
        return f64::NAN;
    }
    let mut tau = 1.0;
    for (m, r) in rho.iter().enumerate().skip(1) {
        tau += 2.0 * r / rho[0];
        if m as f64 >= SOKAL_WINDOW * tau {
            break;
        }
    }
    tau.max(1.0)
}

/// The autocovariance of `xs` at lags 0..n (biased estimator, mean removed), by FFT.
fn autocorrelation(xs: &[f64]) -> Vec<f64> {
    let n = xs.len();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let size = (2 * n).next_power_of_two();
    let mut buffer: Vec<Complex64> = xs
        .iter()
        .map(|x| Complex64::new(x - mean, 0.0))
        .chain(std::iter::repeat(Complex64::new(0.0, 0.0)))
        .take(size)
        .collect();
    let mut planner = rustfft::FftPlanner::new();
    planner.plan_fft_forward(size).process(&mut buffer);
    for c in &mut buffer {
        *c = Complex64::new(c.norm_sqr(), 0.0);
    }
    planner.plan_fft_inverse(size).process(&mut buffer);
    buffer[..n]
        .iter()
        .map(|c| c.re / (size as f64 * n as f64))
        .collect()
}

/// The mean of `xs` with its batch-means interval (module docs). With fewer than
/// 2 x [`MIN_BATCHES`] samples there is no interval: `std_error` and `ci95` are NaN and
/// `batches` is 0.
pub fn mean_estimate(xs: &[f64]) -> MeanEstimate {
    let n = xs.len();
    let mean = xs.iter().sum::<f64>() / n.max(1) as f64;
    if n < 2 * MIN_BATCHES {
        return MeanEstimate {
            mean: if n == 0 { f64::NAN } else { mean },
            std_error: f64::NAN,
            ci95: f64::NAN,
            autocorrelation_samples: f64::NAN,
            samples: n,
            batches: 0,
        };
    }
    let tau = autocorrelation_time(xs);
    let tau = if tau.is_finite() { tau } else { 1.0 };
    let length = ((BATCH_TAU_MULTIPLE * tau).ceil() as usize).clamp(1, n / MIN_BATCHES);
    let batches = n / length;
    // the last n - batches x length samples are in the mean but in no batch
    let means: Vec<f64> = (0..batches)
        .map(|b| xs[b * length..(b + 1) * length].iter().sum::<f64>() / length as f64)
        .collect();
    let m = means.iter().sum::<f64>() / batches as f64;
    let variance = means.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (batches - 1) as f64;
    let std_error = (variance / batches as f64).sqrt();
    MeanEstimate {
        mean,
        std_error,
        ci95: student_t_975(batches - 1) * std_error,
        autocorrelation_samples: tau,
        samples: n,
        batches,
    }
}

/// The rms of `xs` about its mean, with the interval of the mean square carried to the rms to
/// first order (ci(rms) = ci(ms) / (2 rms)); the `mean` field holds the rms.
pub fn rms_estimate(xs: &[f64]) -> MeanEstimate {
    let mean = xs.iter().sum::<f64>() / xs.len().max(1) as f64;
    let squares: Vec<f64> = xs.iter().map(|x| (x - mean).powi(2)).collect();
    let ms = mean_estimate(&squares);
    let rms = ms.mean.sqrt();
    MeanEstimate {
        mean: rms,
        std_error: ms.std_error / (2.0 * rms),
        ci95: ms.ci95 / (2.0 * rms),
        ..ms
    }
}

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom (the Cornish-Fisher expansion
/// of Abramowitz & Stegun 26.7.5 about the normal quantile; below 1e-3 relative for dof >= 3;
/// exact table values for dof 1 and 2).
pub fn student_t_975(dof: usize) -> f64 {
    match dof {
        0 => f64::INFINITY,
        1 => 12.706_204_736,
        2 => 4.302_652_730,
        _ => {
            let z: f64 = 1.959_963_984_540_054;
            let v = dof as f64;
            let z3 = z.powi(3);
            let z5 = z.powi(5);
            let z7 = z.powi(7);
            let z9 = z.powi(9);
            z + (z3 + z) / (4.0 * v)
                + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v)
                + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * v.powi(3))
                + (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z)
                    / (92160.0 * v.powi(4))
        }
    }
}

/// The Strouhal number of a broad-band signal (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StrouhalEstimate {
    /// The spectral centroid of the Welch spectrum in [`STROUHAL_BAND`], f D / U.
    pub centroid: f64,
    /// Half-width of its 95 % interval (from the non-overlapping segments).
    pub ci95: f64,
    /// The peak of the Welch spectrum, f D / U.
    pub peak: f64,
    /// The frequency resolution of the segments, in St.
    pub resolution: f64,
}

/// The Strouhal number of `signal` sampled every `dt` s, for diameter `diameter` (m) and speed
/// `speed` (m/s). None if the record is shorter than one segment (D / (0.02 U)) or a segment has
/// fewer than 16 samples; the interval is NaN with fewer than [`MIN_SEGMENTS`] segments.
pub fn strouhal(signal: &[f64], dt: f64, diameter: f64, speed: f64) -> Option<StrouhalEstimate> {
    let length = (diameter / (speed * dt * STROUHAL_RESOLUTION)).ceil() as usize;
    if length < 16 || signal.len() < length {
        return None;
    }
    let to_st = diameter / (speed * dt * length as f64); // St per bin
    let band = |k: usize| {
        let st = k as f64 * to_st;
        (STROUHAL_BAND[0]..=STROUHAL_BAND[1]).contains(&st)
    };
    let centroid_of = |power: &[f64]| {
        let (mut num, mut den) = (0.0, 0.0);
        for (k, p) in power.iter().enumerate().filter(|(k, _)| band(*k)) {
            num += k as f64 * to_st * p;
            den += p;
        }
        num / den
    };
    let mut welch = vec![0.0; length / 2];
    let mut segment_centroids = Vec::new();
    let mut planner = rustfft::FftPlanner::new();
    let fft = planner.plan_fft_forward(length);
    let half = length / 2;
    let starts = (0..)
        .map(|s| s * half)
        .take_while(|s| s + length <= signal.len());
    for (index, start) in starts.enumerate() {
        let power = hann_power(&signal[start..start + length], fft.as_ref());
        for (w, p) in welch.iter_mut().zip(&power) {
            *w += p;
        }
        if index % 2 == 0 {
            segment_centroids.push(centroid_of(&power));
        }
    }
    let centroid = centroid_of(&welch);
    let (k, _) = welch
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let shift = parabolic_shift(&welch, k);
    let finite: Vec<f64> = segment_centroids
        .into_iter()
        .filter(|c| c.is_finite())
        .collect();
    let m = finite.len();
    let ci95 = if m >= MIN_SEGMENTS {
        let mean = finite.iter().sum::<f64>() / m as f64;
        let var = finite.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / (m - 1) as f64;
        student_t_975(m - 1) * (var / m as f64).sqrt()
    } else {
        f64::NAN
    };
    Some(StrouhalEstimate {
        centroid,
        ci95,
        peak: (k as f64 + shift) * to_st,
        resolution: to_st,
    })
}

/// The periodogram (bins 0..n/2) of one Hann-windowed, mean-removed segment.
fn hann_power(segment: &[f64], fft: &dyn rustfft::Fft<f64>) -> Vec<f64> {
    let n = segment.len();
    let mean = segment.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = segment
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let hann = 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / n as f64).cos();
            Complex64::new((x - mean) * hann, 0.0)
        })
        .collect();
    fft.process(&mut buffer);
    buffer[..n / 2].iter().map(|c| c.norm_sqr()).collect()
}

/// The one-sided amplitude spectrum of a record (module docs): frequencies in Hz and amplitudes in
/// the record's own unit.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeSpectrum {
    /// f_k = k / (n dt), Hz, 0 <= k < n/2.
    pub frequency_hz: Vec<f64>,
    /// A_k, in the unit of the record.
    pub amplitude: Vec<f64>,
}

/// The Hann-windowed amplitude spectrum of `signal` sampled every `dt` s (module docs), up to and
/// including `max_frequency_hz` (infinite: every bin). None for fewer than 16 samples, a step that
/// is not positive and finite, a band limit that is NaN or negative, or a record with a value
/// that is not finite.
pub fn amplitude_spectrum(
    signal: &[f64],
    dt: f64,
    max_frequency_hz: f64,
) -> Option<AmplitudeSpectrum> {
    let n = signal.len();
    let valid_band = max_frequency_hz >= 0.0;
    if n < 16
        || !(dt.is_finite() && dt > 0.0)
        || !valid_band
        || signal.iter().any(|x| !x.is_finite())
    {
        return None;
    }
    let fft = rustfft::FftPlanner::new().plan_fft_forward(n);
    let power = hann_power(signal, fft.as_ref());
    // sum of the periodic Hann window = n / 2
    let scale = 2.0 / (0.5 * n as f64);
    let (frequency_hz, amplitude) = power
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let one_sided = if k == 0 { 0.5 * scale } else { scale };
            (k as f64 / (n as f64 * dt), one_sided * p.sqrt())
        })
        .take_while(|(f, _)| *f <= max_frequency_hz)
        .unzip();
    Some(AmplitudeSpectrum {
        frequency_hz,
        amplitude,
    })
}

/// The frequency (Hz) of the strongest non-zero bin of one Hann-windowed periodogram of `signal`
/// sampled every `dt` s, refined by a parabola through the three largest bins: the dominant
/// frequency of a narrow-band signal (a cable's oscillation). None for fewer than 16 samples.
pub fn spectral_peak(signal: &[f64], dt: f64) -> Option<f64> {
    let n = signal.len();
    if n < 16 {
        return None;
    }
    let fft = rustfft::FftPlanner::new().plan_fft_forward(n);
    let power = hann_power(signal, fft.as_ref());
    let (k, _) = power
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    Some((k as f64 + parabolic_shift(&power, k)) / (n as f64 * dt))
}

/// The offset of the vertex of the parabola through bins k - 1, k, k + 1 (0 at the ends).
fn parabolic_shift(power: &[f64], k: usize) -> f64 {
    if k == 0 || k + 1 >= power.len() {
        return 0.0;
    }
    let (a, b, c) = (power[k - 1], power[k], power[k + 1]);
    let d = a - 2.0 * b + c;
    if d.abs() > 0.0 {
        0.5 * (a - c) / d
    } else {
        0.0
    }
}
