//! The driver: runs a [`VortexSimulation`] at a fixed relative wind, records the loads as
//! coefficients, and reduces them to time averages with their 95 % intervals, a Strouhal number
//! and the diagnostics of the shedding model ([`crate::statistics`], [`crate::output`]).
//!
//! Coefficients use the conventions of `aero-data` (docs/model.md): drag along the relative wind,
//! lift along k x wind, torque counter-clockwise, C_d = F_drag / (1/2 rho U^2 D),
//! C_l = F_lift / (1/2 rho U^2 D), C_m = M / (1/2 rho U^2 D^2). Per-side arrays are
//! [upper, lower] throughout.

use num_complex::Complex64;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::output::{CirculationBudget, StepOutput};
use crate::params::{Flow, VortexParams};
use crate::simulation::VortexSimulation;
use crate::statistics::{MeanEstimate, StrouhalEstimate, mean_estimate, rms_estimate, strouhal};

/// One recorded step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadRecord {
    /// Time, s.
    pub time: f64,
    /// Drag coefficient.
    pub c_d: f64,
    /// Lift coefficient.
    pub c_l: f64,
    /// Moment coefficient (the contour torque -M_1 + M_2).
    pub c_m: f64,
    /// M_1, N m/m.
    pub m1: f64,
    /// M_2, N m/m.
    pub m2: f64,
    /// Drag coefficient of the impulse formula less the cut force (diagnostic; `c_d` plus the
    /// drag on the desingularised cores).
    pub c_d_impulse: f64,
    /// The birth share of the impulse drag coefficient (in `c_d_impulse`).
    pub c_d_birth: f64,
    /// Vortices alive.
    pub vortex_count: usize,
    /// zeta_- (upper) and zeta_+ (lower) from the upwind direction, radians.
    pub zeta: [f64; 2],
    /// |u_theta| / U at the upper and lower separation points.
    pub slip: [f64; 2],
}

/// Convert a step's loads into coefficients for a wind `incident` and diameter `diameter`.
pub fn record(step: &StepOutput, incident: Complex64, density: f64, diameter: f64) -> LoadRecord {
    let along = Complex64::from_polar(1.0, -incident.arg());
    let q = 0.5 * density * incident.norm_sqr();
    let f = step.loads.force * along;
    let fi = step.loads.impulse_force * along;
    let fb = step.loads.birth_force * along;
    let speed = incident.norm();
    LoadRecord {
        time: step.time,
        c_d: f.re / (q * diameter),
        c_l: f.im / (q * diameter),
        c_m: step.loads.torque / (q * diameter * diameter),
        m1: step.loads.m1,
        m2: step.loads.m2,
        c_d_impulse: fi.re / (q * diameter),
        c_d_birth: fb.re / (q * diameter),
        vortex_count: step.vortex_count,
        zeta: [step.separation.zeta_minus, step.separation.zeta_plus],
        slip: step.slip.map(|u| u.abs() / speed),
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
    run_fixed_with(simulation, incident, density, steps, |out, _| observe(out))
}

/// [`run_fixed`], with `observe` also seeing the simulation after each step (to sample the flow
/// without changing it).
///
/// # Errors
/// The first error of a step.
pub fn run_fixed_with(
    simulation: &mut VortexSimulation,
    incident: Complex64,
    density: f64,
    steps: usize,
    mut observe: impl FnMut(&StepOutput, &VortexSimulation),
) -> Result<Vec<LoadRecord>> {
    let diameter = 2.0 * simulation.map().radius();
    let mut records = Vec::with_capacity(steps);
    for _ in 0..steps {
        let out = simulation.step(incident)?;
        observe(&out, simulation);
        records.push(record(&out, incident, density, diameter));
    }
    Ok(records)
}

/// The mean of `value` over the records with time >= `from`, with its 95 % interval.
pub fn average(
    records: &[LoadRecord],
    from: f64,
    value: impl Fn(&LoadRecord) -> f64,
) -> MeanEstimate {
    mean_estimate(&after(records, from, value))
}

fn after(records: &[LoadRecord], from: f64, value: impl Fn(&LoadRecord) -> f64) -> Vec<f64> {
    records
        .iter()
        .filter(|r| r.time >= from)
        .map(value)
        .collect()
}

/// The shedding model's diagnostics over the averaging interval. Rates are per unit time,
/// circulations on U^2 (so a rate is in units of U^2: a flux), [upper, lower] per side.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunDiagnostics {
    /// Mean separation angles zeta_-, zeta_+ from the upwind direction, radians.
    pub zeta: [MeanEstimate; 2],
    /// Mean |u_s| / U at the separation points.
    pub slip: [MeanEstimate; 2],
    /// |circulation| shed per unit time / U^2, per side.
    pub shed_rate: [f64; 2],
    /// |circulation| cancelled by the shear-layer model per unit time / U^2, per side.
    pub cancelled_rate: [f64; 2],
    /// |circulation| absorbed by the body per unit time / U^2.
    pub absorbed_rate: f64,
    /// |circulation| leaving through the far field per unit time / U^2.
    pub far_field_rate: f64,
    /// |circulation| lost at cuts per unit time / U^2.
    pub lost_at_cuts_rate: f64,
    /// |circulation| merged at cuts per unit time / U^2.
    pub merged_rate: f64,
    /// Sheet cuts per second.
    pub cut_frequency: f64,
    /// The drag coefficient the impulse jumps at cuts would make if they were in the force
    /// window: Re(i rho sum jump / T along the wind) / (q D) (they are not).
    pub cut_jump_c_d: f64,
    /// The birth share of the mean drag coefficient.
    pub birth_c_d: MeanEstimate,
    /// Steps whose separation search fell back to the full flow.
    pub separation_fallbacks: usize,
    /// The circulation budget at the end of the run, m^2/s.
    pub budget: CirculationBudget,
}

/// What [`fixed_body`] measures: the records and their averages after the transient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FixedBodyRun {
    /// Every step.
    pub records: Vec<LoadRecord>,
    /// Averaging starts here, s.
    pub average_from: f64,
    /// The time step, s.
    pub time_step: f64,
    /// C_d over the averaging interval.
    pub drag: MeanEstimate,
    /// C_l over the averaging interval.
    pub lift: MeanEstimate,
    /// C_m over the averaging interval.
    pub moment: MeanEstimate,
    /// rms of C_l about its mean over the averaging interval (its `mean` is the rms).
    pub lift_rms: MeanEstimate,
    /// Strouhal number of the lift over the averaging interval.
    pub strouhal: Option<StrouhalEstimate>,
    /// The shedding diagnostics.
    pub diagnostics: RunDiagnostics,
    /// Vortices alive at the end.
    pub final_vortex_count: usize,
}

/// Sums of the per-step budget over the averaging interval.
#[derive(Default)]
struct Tally {
    shed: [f64; 2],
    cancelled: [f64; 2],
    absorbed: f64,
    far_field: f64,
    lost: f64,
    merged: f64,
    cuts: usize,
    jump: Complex64,
    fallbacks: usize,
}

/// How long a fixed-body run is: a start-up transient left out of the averages, then the
/// averaging interval, both in seconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Averaging {
    /// Start-up left out of the averages, s (>= 0).
    pub transient: f64,
    /// Averaging interval after it, s (> 0).
    pub average: f64,
}

impl Averaging {
    /// Check both durations.
    ///
    /// # Errors
    /// [`crate::VortexError::InvalidParameter`] naming the duration.
    pub fn validate(&self) -> Result<()> {
        if !(self.transient.is_finite() && self.transient >= 0.0) {
            return Err(crate::VortexError::InvalidParameter {
                name: "transient",
                value: self.transient,
                requirement: "finite and >= 0",
            });
        }
        crate::error::positive("average", self.average).map(|_| ())
    }
}

/// Run a fixed body in a steady wind along +x (`flow`) for `transient + average` seconds and
/// average over the last `average` seconds.
///
/// # Errors
/// Invalid durations; the errors of [`VortexSimulation::new`] and of the steps.
pub fn fixed_body(
    map: crate::RivuletMap,
    params: VortexParams,
    flow: Flow,
    averaging: Averaging,
) -> Result<FixedBodyRun> {
    fixed_body_sampled(map, params, flow, averaging, |_, _| {})
}

/// [`fixed_body`], with `sample` seeing the simulation after every step of the averaging
/// interval (the time, the simulation): the surface pressure of [`crate::pressure`] is sampled
/// this way.
///
/// # Errors
/// As [`fixed_body`].
pub fn fixed_body_sampled(
    map: crate::RivuletMap,
    params: VortexParams,
    flow: Flow,
    averaging: Averaging,
    mut sample: impl FnMut(f64, &VortexSimulation),
) -> Result<FixedBodyRun> {
    averaging.validate()?;
    let Flow { density, speed } = flow;
    let Averaging {
        transient,
        average: average_over,
    } = averaging;
    let mut simulation = VortexSimulation::new(params, map, flow)?;
    let dt = simulation.time_step();
    let steps = ((transient + average_over) / dt).ceil() as usize;
    let mut tally = Tally::default();
    let records = run_fixed_with(
        &mut simulation,
        Complex64::new(speed, 0.0),
        density,
        steps,
        |o, now| {
            if o.time >= transient {
                sample(o.time, now);
                let b = &o.budget;
                tally.shed[0] += b.shed[0].abs();
                tally.shed[1] += b.shed[1].abs();
                tally.cancelled[0] += b.cancelled[0].abs();
                tally.cancelled[1] += b.cancelled[1].abs();
                tally.absorbed += b.absorbed_absolute;
                tally.far_field += b.far_field_absolute;
                tally.lost += b.lost_at_cuts.abs();
                tally.merged += b.merged_absolute;
                tally.cuts += o.cuts;
                tally.jump += o.cut_impulse_jump;
                tally.fallbacks += usize::from(o.separation_fallback);
            }
        },
    )?;
    let from = transient;
    let diameter = 2.0 * map.radius();
    let span = records.iter().filter(|r| r.time >= from).count() as f64 * dt;
    let rate = |x: f64| x / (span * speed * speed);
    let q = 0.5 * density * speed * speed;
    let lift_signal = after(&records, from, |r| r.c_l);
    let diagnostics = RunDiagnostics {
        zeta: [0, 1].map(|s| average(&records, from, |r| r.zeta[s])),
        slip: [0, 1].map(|s| average(&records, from, |r| r.slip[s])),
        shed_rate: tally.shed.map(rate),
        cancelled_rate: tally.cancelled.map(rate),
        absorbed_rate: rate(tally.absorbed),
        far_field_rate: rate(tally.far_field),
        lost_at_cuts_rate: rate(tally.lost),
        merged_rate: rate(tally.merged),
        cut_frequency: tally.cuts as f64 / span,
        cut_jump_c_d: (Complex64::i() * density * tally.jump / span).re / (q * diameter),
        birth_c_d: average(&records, from, |r| r.c_d_birth),
        separation_fallbacks: tally.fallbacks,
        budget: simulation.circulation_budget(),
    };
    Ok(FixedBodyRun {
        drag: average(&records, from, |r| r.c_d),
        lift: mean_estimate(&lift_signal),
        moment: average(&records, from, |r| r.c_m),
        lift_rms: rms_estimate(&lift_signal),
        strouhal: strouhal(&lift_signal, dt, diameter, speed),
        diagnostics,
        final_vortex_count: simulation.vortices().len(),
        average_from: from,
        time_step: dt,
        records,
    })
}

/// `members` copies of `params` that differ only in the start-up perturbation: the start-up
/// angle spread evenly over 2-8 degrees (independent start-ups of the same flow).
pub fn startup_ensemble(params: VortexParams, members: usize) -> Vec<VortexParams> {
    (0..members)
        .map(|k| {
            let fraction = if members > 1 {
                k as f64 / (members - 1) as f64
            } else {
                0.5
            };
            VortexParams {
                startup_angle: (2.0 + 6.0 * fraction).to_radians(),
                ..params
            }
        })
        .collect()
}

/// [`fixed_body`] for each of `members` (in parallel on the rayon pool).
///
/// # Errors
/// The first error of any member.
pub fn fixed_body_all(
    map: crate::RivuletMap,
    members: &[VortexParams],
    flow: Flow,
    averaging: Averaging,
) -> Result<Vec<FixedBodyRun>> {
    members
        .par_iter()
        .map(|p| fixed_body(map, *p, flow, averaging))
        .collect()
}
