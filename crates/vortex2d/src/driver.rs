//! The driver: runs a [`VortexSimulation`] at a fixed relative wind, records the loads as
//! coefficients, and reduces them to time averages, spreads and a Strouhal number.
//!
//! Coefficients use the conventions of `aero-data` (MODEL_NOTES.md section 2): drag along the
//! relative wind, lift along k x wind, torque counter-clockwise,
//! C_d = F_drag / (1/2 rho U^2 D), C_l = F_lift / (1/2 rho U^2 D), C_m = M / (1/2 rho U^2 D^2).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::simulation::{StepOutput, VortexSimulation};

/// One recorded step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadRecord {
    /// Time, s.
    pub time: f64,
    /// Drag coefficient.
    pub c_d: f64,
    /// Lift coefficient.
    pub c_l: f64,
    /// Moment coefficient (impulse force, contour torque -M_1 + M_2).
    pub c_m: f64,
    /// M_1, N m/m.
    pub m1: f64,
    /// M_2, N m/m.
    pub m2: f64,
    /// Drag coefficient from the contour integrals (diagnostic).
    pub c_d_contour: f64,
    /// Vortices alive.
    pub vortex_count: usize,
    /// zeta_+ and zeta_- from the upwind direction, radians.
    pub zeta: [f64; 2],
}

/// Convert a step's loads into coefficients for a wind `incident` and diameter `diameter`.
pub fn record(step: &StepOutput, incident: Complex64, density: f64, diameter: f64) -> LoadRecord {
    let along = Complex64::from_polar(1.0, -incident.arg());
    let q = 0.5 * density * incident.norm_sqr();
    let f = step.loads.force * along;
    let fc = step.loads.contour_force * along;
    LoadRecord {
        time: step.time,
        c_d: f.re / (q * diameter),
        c_l: f.im / (q * diameter),
        c_m: step.loads.torque / (q * diameter * diameter),
        m1: step.loads.m1,
        m2: step.loads.m2,
        c_d_contour: fc.re / (q * diameter),
        vortex_count: step.vortex_count,
        zeta: [step.separation.zeta_plus, step.separation.zeta_minus],
    }
}

/// Run `steps` steps at the fixed relative wind `incident`, calling `observe` after each.
///
/// # Errors
/// The first error of a step.
pub fn run_fixed(
    simulation: &mut VortexSimulation,
    incident: Complex64,
    density: f64,
    steps: usize,
    mut observe: impl FnMut(&StepOutput),
) -> Result<Vec<LoadRecord>> {
    let diameter = 2.0 * simulation.map().radius();
    let mut records = Vec::with_capacity(steps);
    for _ in 0..steps {
        let out = simulation.step(incident)?;
        observe(&out);
        records.push(record(&out, incident, density, diameter));
    }
    Ok(records)
}

/// Mean and spread of a recorded quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Average {
    /// Mean over the averaging interval.
    pub mean: f64,
    /// Root-mean-square deviation from the mean.
    pub rms: f64,
    /// Standard deviation of the means of consecutive sub-windows (the error bar).
    pub window_spread: f64,
}

/// Average `value` over records with time >= `from`, with the spread over `windows` sub-windows.
pub fn average(
    records: &[LoadRecord],
    from: f64,
    windows: usize,
    value: impl Fn(&LoadRecord) -> f64,
) -> Average {
    let xs: Vec<f64> = records
        .iter()
        .filter(|r| r.time >= from)
        .map(value)
        .collect();
    let n = xs.len().max(1) as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let rms = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    let windows = windows.max(1).min(xs.len().max(1));
    let size = xs.len() / windows;
    let means: Vec<f64> = (0..windows)
        .filter(|_| size > 0)
        .map(|w| xs[w * size..(w + 1) * size].iter().sum::<f64>() / size as f64)
        .collect();
    let m = means.iter().sum::<f64>() / means.len().max(1) as f64;
    let window_spread = if means.len() > 1 {
        (means.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (means.len() - 1) as f64).sqrt()
    } else {
        0.0
    };
    Average {
        mean,
        rms,
        window_spread,
    }
}

/// The Strouhal number f D / U of the strongest non-zero frequency of `signal` sampled every `dt`
/// seconds (mean removed, Hann window, rustfft), with the peak refined by a parabola through the
/// three largest bins. None for fewer than 16 samples.
pub fn strouhal(signal: &[f64], dt: f64, diameter: f64, speed: f64) -> Option<f64> {
    let n = signal.len();
    if n < 16 {
        return None;
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = signal
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let hann = 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / (n - 1) as f64).cos();
            Complex64::new((x - mean) * hann, 0.0)
        })
        .collect();
    rustfft::FftPlanner::new()
        .plan_fft_forward(n)
        .process(&mut buffer);
    let power: Vec<f64> = buffer[..n / 2].iter().map(|c| c.norm_sqr()).collect();
    let (k, _) = power
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let shift = if k + 1 < power.len() {
        let (a, b, c) = (power[k - 1], power[k], power[k + 1]);
        let denominator = a - 2.0 * b + c;
        if denominator.abs() > 0.0 {
            0.5 * (a - c) / denominator
        } else {
            0.0
        }
    } else {
        0.0
    };
    let frequency = (k as f64 + shift) / (n as f64 * dt);
    Some(frequency * diameter / speed)
}

/// What [`fixed_body`] measures: the records and their averages after the transient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FixedBodyRun {
    /// Every step.
    pub records: Vec<LoadRecord>,
    /// Averaging starts here, s.
    pub average_from: f64,
    /// C_d over the averaging interval.
    pub drag: Average,
    /// C_l over the averaging interval.
    pub lift: Average,
    /// C_m over the averaging interval.
    pub moment: Average,
    /// Strouhal number of the lift over the averaging interval.
    pub strouhal: Option<f64>,
    /// Vortices alive at the end.
    pub final_vortex_count: usize,
}

/// Run a fixed body in a steady wind of `speed` m/s along +x for `transient + average` seconds
/// and average over the last `average` seconds, with the spread over `windows` sub-windows.
///
/// # Errors
/// The errors of [`VortexSimulation::new`] and of the steps.
pub fn fixed_body(
    map: crate::RivuletMap,
    params: crate::VortexParams,
    density: f64,
    speed: f64,
    transient: f64,
    average_over: f64,
    windows: usize,
) -> Result<FixedBodyRun> {
    let mut simulation = VortexSimulation::new(params, map, density, speed)?;
    let steps = ((transient + average_over) / simulation.time_step()).ceil() as usize;
    let records = run_fixed(
        &mut simulation,
        Complex64::new(speed, 0.0),
        density,
        steps,
        |_| {},
    )?;
    let from = transient;
    let lift_signal: Vec<f64> = records
        .iter()
        .filter(|r| r.time >= from)
        .map(|r| r.c_l)
        .collect();
    Ok(FixedBodyRun {
        drag: average(&records, from, windows, |r| r.c_d),
        lift: average(&records, from, windows, |r| r.c_l),
        moment: average(&records, from, windows, |r| r.c_m),
        strouhal: strouhal(
            &lift_signal,
            simulation.time_step(),
            2.0 * map.radius(),
            speed,
        ),
        final_vortex_count: simulation.vortices().len(),
        average_from: from,
        records,
    })
}
