//! One cable of an inventory as a whole cable in time: the nonlinear strip model at one wind speed
//! from its static equilibrium, with the growth rate of its modal amplitudes against the linear
//! strip model's and the energy balance of the run (docs/assess.md, "The whole cable").
//!
//! ```sh
//! cargo run --release -p stay-cable --example strip_run -- examples/cables.csv "Fred Hartman 20S" 10.1 60 [STRIPS]
//! ```

#![allow(clippy::print_stdout)] // an example prints its results

use std::time::Instant;

use stay_cable::Scenario;
use stay_cable::assess::{AssessParams, StripParams, StripRunParams, inventory, strip_run};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "examples/cables.csv".to_owned());
    let name = args.next().unwrap_or_else(|| "Fred Hartman 20S".to_owned());
    let speed: f64 = args.next().map_or(Ok(10.1), |s| s.parse())?;
    let duration: f64 = args.next().map_or(Ok(60.0), |s| s.parse())?;
    let strips: usize = args.next().map_or(Ok(40), |s| s.parse())?;
    let entries = inventory::read_csv(&std::fs::read_to_string(&path)?)?;
    let cable = &entries
        .iter()
        .find(|e| e.cable.name == name)
        .ok_or_else(|| format!("no cable named {name} in {path}"))?
        .cable;
    let scenario = Scenario::paper_light()?;
    let clock = Instant::now();
    let run = strip_run(
        &scenario,
        cable,
        &AssessParams::default(),
        &StripParams::default().with_strips(strips),
        speed,
        &StripRunParams::default().with_duration(duration),
    )?;
    let seconds = clock.elapsed().as_secs_f64();
    // the envelope's growth over the first fifth (before a growing run saturates) and the last
    let early = run.envelope_growth(0.05 * duration, 0.25 * duration);
    let late = run.envelope_growth(0.6 * duration, duration);
    println!(
        "{name} at U = {speed} m/s, {strips} strips ({:.0} % wet), {} s at {:.2e} s steps in {seconds:.2} s",
        100.0 * run.wet_fraction,
        duration,
        run.step,
    );
    println!(
        "envelope growth {early:.4e} 1/s over {:.0}-{:.0} s, {late:.4e} 1/s over the last 40 % (linear strip model: {:.4e} 1/s); energy residual {:.2e}",
        0.05 * duration,
        0.25 * duration,
        run.linear_growth_rate,
        run.energy_residual,
    );
    Ok(())
}
