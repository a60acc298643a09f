//! What is behind the spikes of a fixed body's force and torque histories: every step whose C_m
//! or C_d jumps off its neighbours by more than K robust deviations of the coefficient itself
//! (1.4826 x its median absolute deviation): its second difference x_k - (x_(k-1) + x_(k+1)) / 2,
//! so that a peak of the flow, which lasts many steps, is not one, and a jump of the size of the
//! signal's own spread (K = 1) is a spike a figure shows. Each is listed with the events of that
//! step (vortices removed inside the body or far away,
//! sheet cuts) and how close the nearest vortex came to the physical wall (in R, from the
//! circle-plane radius scaled by |f'|, to first order), and a tally says which event explains how
//! many spikes:
//!
//! ```text
//! cargo run --release -p vortex2d --example spike_events -- SECONDS RIVULET_DEG [K, default 1]
//! ```
//!
//! The default set's flow: h_r = 0.2 (0 for RIVULET_DEG 0, the plain cylinder), phi* = 35 degrees,
//! U = 10.5 m/s, R = 0.09 m, 0.05 R/U; the first second is start-up and is not judged.
#![allow(clippy::print_stdout)]

use num_complex::Complex64;
use vortex2d::{Flow, RivuletMap, VortexParams, VortexSimulation};

/// One step: its coefficients and events.
struct StepRecord {
    time: f64,
    c_d: f64,
    c_m: f64,
    removed_inside: usize,
    removed_far: usize,
    cuts: usize,
    nearest_wall: f64,
}

fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn main() -> Result<(), vortex2d::VortexError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number =
        |k: usize, default: f64| args.get(k).and_then(|s| s.parse().ok()).unwrap_or(default);
    let seconds = number(0, 5.0);
    let phi = number(1, 60.0);
    let threshold = number(2, 1.0);
    let (radius, speed, density) = (0.09, 10.5, 1.293);
    let (map, params) = if phi == 0.0 {
        (
            RivuletMap::new(radius, 0.0, 0.0)?,
            VortexParams::plain_cylinder(),
        )
    } else {
        (
            RivuletMap::new(radius, 0.2, phi.to_radians())?,
            VortexParams::default(),
        )
    };
    let mut sim = VortexSimulation::new(params, map, Flow::new(density, speed))?;
    let wind = Complex64::new(speed, 0.0);
    let q = 0.5 * density * speed * speed;
    let diameter = 2.0 * radius;
    let steps = (seconds / sim.time_step()).round() as usize;
    let mut records = Vec::with_capacity(steps);
    for _ in 0..steps {
        let nearest_before = nearest_wall(&sim);
        let out = sim.step(wind)?;
        let force = out.loads.force.conj() * wind / wind.norm();
        records.push(StepRecord {
            time: out.time,
            c_d: force.re / (q * diameter),
            c_m: out.loads.torque / (q * diameter * diameter),
            removed_inside: out.removed_inside,
            removed_far: out.removed_far,
            cuts: out.cuts,
            nearest_wall: nearest_before.min(nearest_wall(&sim)),
        });
    }
    let judged: Vec<usize> = (1..records.len() - 1)
        .filter(|&k| records[k].time > 1.0)
        .collect();
    let jump = |k: usize, get: fn(&StepRecord) -> f64| {
        get(&records[k]) - 0.5 * (get(&records[k - 1]) + get(&records[k + 1]))
    };
    let scale = |get: fn(&StepRecord) -> f64| {
        let mut values: Vec<f64> = judged.iter().map(|&k| get(&records[k])).collect();
        let centre = median(&mut values);
        let mut deviations: Vec<f64> = values.iter().map(|v| (v - centre).abs()).collect();
        1.4826 * median(&mut deviations)
    };
    let (cm_scale, cd_scale) = (scale(|r| r.c_m), scale(|r| r.c_d));
    println!(
        "{} steps judged; robust sd: C_m {cm_scale:.2e}, C_d {cd_scale:.2e}; a spike is a one-step jump of {threshold} of them",
        judged.len()
    );
    let (mut spikes, mut removal, mut cut, mut grazing, mut none) = (0, 0, 0, 0, 0);
    for &k in &judged {
        let r = &records[k];
        // a coefficient that does not vary (C_m of the plain cylinder, zero to rounding) has no
        // spikes to find
        let relative = |value: f64, scale: f64| if scale > 1e-9 { value / scale } else { 0.0 };
        let cm = relative(jump(k, |r| r.c_m), cm_scale);
        let cd = relative(jump(k, |r| r.c_d), cd_scale);
        if cm.abs() < threshold && cd.abs() < threshold {
            continue;
        }
        spikes += 1;
        let grazes = r.nearest_wall < 0.05;
        match (r.removed_inside + r.removed_far > 0, r.cuts > 0, grazes) {
            (true, _, _) => removal += 1,
            (false, true, _) => cut += 1,
            (false, false, true) => grazing += 1,
            _ => none += 1,
        }
        println!(
            "t {:.4} s (t U/D {:.1}): C_m {:+.3} ({cm:+.0} sd), C_d {:+.3} ({cd:+.0} sd) | removed inside {} far {} | cuts {} | nearest vortex {:.4} R off the wall",
            r.time,
            r.time * speed / diameter,
            r.c_m,
            r.c_d,
            r.removed_inside,
            r.removed_far,
            r.cuts,
            r.nearest_wall
        );
    }
    println!(
        "{spikes} spikes: {removal} with a removal, {cut} with a cut (no removal), {grazing} with a vortex within 0.05 R of the wall (no event), {none} with none of these"
    );
    Ok(())
}

/// The nearest vortex's distance from the physical wall, in R (|z| / R - 1 scaled by |f'| at the
/// wall point below it: the first-order distance in the physical plane).
fn nearest_wall(sim: &VortexSimulation) -> f64 {
    let radius = sim.map().radius();
    sim.vortices()
        .iter()
        .map(|v| {
            let wall = v.position * (radius / v.position.norm());
            (v.position.norm() / radius - 1.0) * sim.map().df(wall).norm()
        })
        .fold(f64::INFINITY, f64::min)
}
