//! Mean drag of the plain cylinder when the birth offset is scaled with the time step
//! (offset / time_step_factor held at 0.5 R): does the pair (Delta T, offset) converge?
//!
//! ```text
//! cargo run --release -p vortex2d --example scaling
//! ```
#![allow(clippy::print_stdout)]

use vortex2d::driver::fixed_body;
use vortex2d::{RivuletMap, VortexParams};

fn main() -> Result<(), vortex2d::VortexError> {
    let map = RivuletMap::new(0.09, 0.0, 0.0)?;
    for factor in [0.4, 0.2, 0.1] {
        let params = VortexParams {
            time_step_factor: factor,
            birth_offset: 0.5 * factor,
            ..VortexParams::plain_cylinder()
        };
        let run = fixed_body(map, params, 1.293, 10.5, 0.5, 1.0, 5)?;
        println!(
            "time_step_factor {factor}, birth_offset {:.2} R: C_d {:.3} +- {:.3}, rms C_l {:.3}, St {}",
            0.5 * factor,
            run.drag.mean,
            run.drag.window_spread,
            run.lift.rms,
            run.strouhal.map_or("-".into(), |s| format!("{s:.3}"))
        );
    }
    Ok(())
}
