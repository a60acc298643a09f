//! The rain's film on the moving section of the paper's light cable
//! (`stay_cable::experiments::film_on_cable`): the film under the relative wind's load and the
//! section's acceleration, the section under the quasi-steady loads at the film's rivulet. Prints
//! the start (the steady film's rivulet and the linear model's Lambda with it), the growth rate
//! of the motion across and along the wind, and the rivulet's motion at the cable's frequency,
//! beside a run with the rivulet held at its start.
//!
//! `cargo run --release -p stay-cable --example film_on_cable -- [U_mps] [rain_mm_per_h]
//! [duration_s] [coupling_interval_ms] [film_cells] [load] [cable] [mode]` (defaults 10, 10, 60,
//! 5, 512, `vortex`, the paper's light cable; the load as `stay-cable assess --mean-load` names
//! it; a cable by its name in `examples/cables.csv`, then the section of its `mode` (default 1)
//! as `stay-cable assess` builds it, U the wind's component normal to the cable, the rain's
//! drainage film at mid-length)
#![allow(clippy::unwrap_used, clippy::panic, clippy::print_stdout)] // an example stops at a bad argument

use stay_cable::Scenario;
use stay_cable::assess::AssessParams;
use stay_cable::assess::inventory::read_csv;
use stay_cable::experiments::film_load::mean_load;
use stay_cable::experiments::film_on_cable::{
    MovingCableRun, MovingCableStudy, RivuletMotion, film_on_moving_cable,
};
use stay_cable::film::RainSupply;

fn main() {
    let raw: Vec<String> = std::env::args().skip(1).collect();
    let at = |k: usize, default: f64| raw.get(k).and_then(|a| a.parse().ok()).unwrap_or(default);
    let (speed, rain, duration, interval_ms) = (at(0, 10.0), at(1, 10.0), at(2, 60.0), at(3, 5.0));
    let load_name = raw.get(5).map_or("vortex", String::as_str);
    let load = mean_load(load_name).unwrap();
    let (scenario, supply) = match raw.get(6) {
        // the film's drainage is that of 100 m of a cable inclined at 30 degrees, as in the film
        // examples
        None => (
            Scenario::paper_light().unwrap(),
            RainSupply::new(rain, 30f64.to_radians(), 100.0).unwrap(),
        ),
        Some(name) => field_cable(name, raw.get(7).map_or(1, |m| m.parse().unwrap()), rain),
    };
    let mut study = MovingCableStudy::new(speed, supply);
    study.duration = duration;
    study.coupling_interval = interval_ms / 1000.0;
    study.film.numerics.cells = at(4, study.film.numerics.cells as f64) as usize;
    println!(
        "U = {speed} m/s, {rain} mm/h, load `{load_name}`, {duration} s every {interval_ms} ms, {} film cells, start {:?} m off equilibrium",
        study.film.numerics.cells, study.initial_offset
    );
    for motion in [RivuletMotion::Film, RivuletMotion::Held] {
        study.rivulet = motion;
        let clock = std::time::Instant::now();
        let run = film_on_moving_cable(&scenario, &load, &study).unwrap();
        report(&run, motion, clock.elapsed().as_secs_f64());
    }
}

/// The section of `mode` of the inventory's cable `name` and the rain at its mid-length.
fn field_cable(name: &str, mode: u32, rain: f64) -> (Scenario, RainSupply) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/cables.csv");
    let entries = read_csv(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cable = entries
        .into_iter()
        .map(|e| e.cable)
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no cable `{name}` in {path}"));
    // the section as `stay-cable assess` builds it (its default air and gravity)
    let params = AssessParams::default();
    let section = cable
        .mode_section(mode, params.air_density, params.gravity)
        .unwrap()
        .unwrap_or_else(|| panic!("{name} has no assessed mode {mode}"));
    println!(
        "{name}, mode {mode}: section of {:.1} kg/m, D = {} m, frequencies {:.3} Hz out of plane and {:.3} Hz in plane, inclination {:.1} deg",
        section.section.mass,
        section.section.diameter,
        section.frequency_out_of_plane,
        section.frequency_in_plane,
        cable.inclination.to_degrees()
    );
    let scenario = Scenario::paper_light()
        .unwrap()
        .with_cable(section.section)
        .unwrap();
    let supply = RainSupply::new(rain, cable.inclination, 0.5 * cable.length).unwrap();
    (scenario, supply)
}

fn report(run: &MovingCableRun, motion: RivuletMotion, wall: f64) {
    let Some(start) = run.start_rivulet else {
        println!("  no upper rivulet in the steady film: nothing run");
        return;
    };
    println!(
        "{motion:?}: {wall:.1} s wall, ended {:?}, no upper rivulet at {:.1} % of the intervals' ends; start rivulet {:.2} deg, {:.4} kg/m; linear Lambda with it {:.5}; water drift {:.1e}",
        run.end,
        100.0 * run.share_without_rivulet(),
        start.angle.to_degrees(),
        start.mass_per_length,
        run.linear_stability_index.unwrap_or(f64::NAN),
        run.water_drift()
    );
    let end = run.records.last().map_or(0.0, |r| r.time);
    let [f_along, f_across] = run.natural_frequencies;
    let window = run.standard_window();
    let first = run.rms_displacement(0.0, window);
    let last = run.rms_displacement(end - window, end + 1e-9);
    println!(
        "  rms (X, Y) first {window:.0} s: ({:.3}, {:.3}) mm, last: ({:.3}, {:.3}) mm; growth rate (X, Y) {:?} 1/s; natural frequencies along/across {f_along:.3}/{f_across:.3} Hz",
        1e3 * first[0],
        1e3 * first[1],
        1e3 * last[0],
        1e3 * last[1],
        run.growth_rate(window)
    );
    for (from, to) in [(0.0, window), (end - window, end + 1e-9)] {
        if let Some(r) = run.rivulet_response(from, to, f_across) {
            println!(
                "  rivulet over {from:.0}-{to:.0} s: mean {:.2} deg, rms {:.3} deg; at {f_across:.3} Hz amplitude {:.3} deg against Y {:.3} mm, phase {:.0} deg ahead of Y",
                r.mean_angle.to_degrees(),
                r.rms_about_mean.to_degrees(),
                r.amplitude.to_degrees(),
                1e3 * r.displacement_amplitude,
                r.phase_ahead_of_y.to_degrees()
            );
        }
    }
}
