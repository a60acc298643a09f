//! The shedding model on a fixed body (the nascent vortex's birth offset, [`vortex2d::ShedFlux`],
//! [`vortex2d::ShearLayer`]): one run per configuration, printing the two routes to each load (the library's contour integrals and the surface pressure,
//! with the impulse formula's drag beside them,
//! for the drag and the torque) and every quantity the validation compares with measurements:
//!
//! ```text
//! cargo run --release -p vortex2d --example shedding_study -- SECONDS DT RIVULET_DEG CONFIG...
//! ```
//!
//! CONFIG is `offset:H` (the paper's nascent vortex, H R off the wall, flux from the wall slip),
//! `edge:H` (the same fed by the boundary layer's edge speed) or `survival:S` (the default birth
//! offset with the surviving fraction S of the flux, [`vortex2d::ShearLayer::Survival`]), followed by
//! any of `decay:T` (the detached vortices decay with the e-folding time T R/U,
//! [`vortex2d::ShearLayer::Decay`]), `cancel:T` (their two signs cancel in equal amounts with
//! the e-folding time T R/U, [`vortex2d::ShearLayer::Cancellation`]), `core:D` (core radius, R), `rankine` (a Rankine core), `circle` (the flow evolved in the
//! circle plane as the paper does, [`vortex2d::MapTreatment::CirclePlane`]), `dt:F` (this run's Delta T, R/U)
//! and `points:N` (surface points), comma-separated (`offset:0.05,core:0.05,dt:0.0125,points:1440`
//! refines the birth offset with everything it is resolved by). SECONDS includes 1 s of
//! start-up; RIVULET_DEG 0 is the plain cylinder (Thwaites on both sides), otherwise h_r = 0.2 at
//! that angle. U = 10.5 m/s, R = 0.09 m (U D / nu = 1.3e5); 72 pressure angles (the environment
//! variable PRESSURE_POINTS sets another number: a rivulet body needs about 1440).
#![allow(clippy::print_stdout, clippy::print_stderr)]

use rayon::prelude::*;
use vortex2d::kernel::CoreModel;
use vortex2d::pressure::fixed_body_with_pressure;
use vortex2d::{
    Averaging, Flow, MapTreatment, MeanEstimate, RivuletMap, ShearLayer, ShedFlux, VortexParams,
};

/// One configuration: comma-separated settings applied in order to the base parameters.
fn parse(config: &str, base: VortexParams) -> Option<VortexParams> {
    config.split(',').try_fold(base, |params, setting| {
        match setting {
            "rankine" => return Some(params.with_core_model(CoreModel::Rankine)),
            "circle" => return Some(params.with_map_treatment(MapTreatment::CirclePlane)),
            "routh" => {
                return Some(params.with_map_treatment(MapTreatment::PhysicalConvection));
            }
            _ => {}
        }
        let (kind, value) = setting.split_once(':')?;
        let value: f64 = value.parse().ok()?;
        Some(match kind {
            "offset" => params.with_birth_offset(value),
            "edge" => params
                .with_birth_offset(value)
                .with_shed_flux(ShedFlux::BoundaryLayerEdge),
            "core" => params.with_core_radius(value),
            "dt" => params.with_time_step(value),
            "points" => params.with_surface_points(value as usize),
            "survival" if value >= 1.0 => params.with_shear_layer(ShearLayer::Lossless),
            "survival" => params.with_shear_layer(ShearLayer::Survival { survival: value }),
            "decay" => params.with_shear_layer(ShearLayer::Decay {
                e_folding_time: value,
            }),
            "cancel" => params.with_shear_layer(ShearLayer::Cancellation {
                e_folding_time: value,
            }),
            _ => return None,
        })
    })
}

/// The mean impulse drag (less the cut force) over the averaging interval.
fn impulse_drag(run: &vortex2d::driver::FixedBodyRun) -> f64 {
    let kept: Vec<f64> = run
        .records
        .iter()
        .filter(|r| r.time > run.average_from)
        .map(|r| r.c_d_impulse)
        .collect();
    kept.iter().sum::<f64>() / kept.len().max(1) as f64
}

fn main() -> Result<(), vortex2d::VortexError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number =
        |k: usize, default: f64| args.get(k).and_then(|s| s.parse().ok()).unwrap_or(default);
    let seconds = number(0, 4.0);
    let factor = number(1, 0.05);
    let rivulet = number(2, 0.0);
    let configs: Vec<String> = if args.len() > 3 {
        args[3..].to_vec()
    } else {
        vec!["offset:0.1".into(), "edge:0.1".into()]
    };
    let (map, base) = if rivulet == 0.0 {
        (
            RivuletMap::new(0.09, 0.0, 0.0)?,
            VortexParams::plain_cylinder(),
        )
    } else {
        (
            RivuletMap::new(0.09, 0.2, rivulet.to_radians())?,
            VortexParams::default(),
        )
    };
    let base = base.with_time_step(factor);
    let points: usize = std::env::var("PRESSURE_POINTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(72);
    let started = std::time::Instant::now();
    let runs: Vec<_> = configs
        .par_iter()
        .filter_map(|c| {
            let parsed = parse(c, base);
            if parsed.is_none() {
                eprintln!("unknown configuration {c} (skipped)");
            }
            parsed.map(|p| (c.clone(), p))
        })
        .map(|(config, params)| {
            let at = std::time::Instant::now();
            fixed_body_with_pressure(
                map,
                params,
                Flow::new(1.293, 10.5),
                Averaging {
                    transient: 1.0,
                    average: seconds - 1.0,
                },
                points,
            )
            .map(|run| (config, run, at.elapsed().as_secs_f64()))
        })
        .collect::<Result<_, _>>()?;
    let e = |m: &MeanEstimate| format!("{:.3} +- {:.3}", m.mean, m.ci95);
    let e4 = |m: &MeanEstimate| format!("{:.4} +- {:.4}", m.mean, m.ci95);
    println!(
        "{} runs of {seconds} s at dT = {factor} R/U, rivulet {rivulet} deg, in {:.0} s wall",
        runs.len(),
        started.elapsed().as_secs_f64()
    );
    for (config, (run, pressure), wall) in &runs {
        let base = pressure.base();
        let (min_angle, min) = pressure.upper_suction_peak();
        let d = &run.diagnostics;
        let st = run
            .strouhal
            .map(|s| format!("{:.3} / {:.3} +- {:.3}", s.peak, s.centroid, s.ci95))
            .unwrap_or_default();
        println!("== {config} ({wall:.0} s)");
        println!(
            "  C_d library {} | pressure {} | difference {} | impulse less cut force {:.3} | force on the cores {}",
            e(&run.drag),
            e(&pressure.pressure_drag),
            e(&pressure.drag_difference),
            impulse_drag(run),
            e(&pressure.vortex_drag)
        );
        println!(
            "  C_m library {} | pressure {} | difference {} | C_l {}",
            e4(&run.moment),
            e4(&pressure.pressure_torque),
            e4(&pressure.torque_difference),
            e(&run.lift)
        );
        println!(
            "  C_pb {} | min C_p {} at {:.0} deg | rms C_l {} | St peak / centroid {st}",
            e(&base),
            e(&min),
            min_angle.to_degrees(),
            e(&run.lift_rms)
        );
        println!(
            "  zeta {:.1} / {:.1} deg | |u_s|/U {:.3} | shed / cancelled per side {:.3} / {:.3} U^2 | cuts {:.1}/s | vortices at end {}",
            d.zeta[0].mean.to_degrees(),
            d.zeta[1].mean.to_degrees(),
            0.5 * (d.slip[0].mean + d.slip[1].mean),
            0.5 * (d.shed_rate[0] + d.shed_rate[1]),
            0.5 * (d.cancelled_rate[0] + d.cancelled_rate[1]),
            d.cut_frequency,
            run.final_vortex_count
        );
        let every = pressure.angles.len() / 36;
        let row = |values: &[MeanEstimate]| {
            values
                .iter()
                .step_by(every)
                .take(19)
                .map(|m| format!("{:.2}", m.mean))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!(
            "  C_p every 10 deg (upper side): {}",
            row(&pressure.pressure)
        );
        println!(
            "  wall shear c_f sqrt(Re_D), the same angles: {}",
            row(&pressure.wall_shear)
        );
    }
    Ok(())
}
