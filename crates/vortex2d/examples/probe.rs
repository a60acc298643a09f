//! probe
#![allow(clippy::unwrap_used, clippy::print_stdout)]
use num_complex::Complex64;
use vortex2d::{RivuletMap, VortexParams, VortexSimulation, driver};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let hr: f64 = args.get(1).map_or(0.0, |s| s.parse().unwrap());
    let phi: f64 = args
        .get(2)
        .map_or(0.0, |s| s.parse::<f64>().unwrap().to_radians());
    let steps: usize = args.get(3).map_or(2000, |s| s.parse().unwrap());
    let offset: f64 = args.get(4).map_or(0.1, |s| s.parse().unwrap());
    let u = 10.5;
    let map = RivuletMap::new(0.09, hr, phi).unwrap();
    let mut params = if hr == 0.0 {
        VortexParams::plain_cylinder()
    } else {
        VortexParams::default()
    };
    params.birth_offset = offset;
    let mut sim = VortexSimulation::new(params, map, 1.293, u).unwrap();
    let t0 = std::time::Instant::now();
    let mut cuts = 0;
    let mut kel: f64 = 0.0;
    let rec = driver::run_fixed(&mut sim, Complex64::new(u, 0.0), 1.293, steps, |o| {
        cuts += o.cuts;
        kel = kel.max(o.kelvin_residual.abs());
    })
    .unwrap();
    let from = rec[rec.len() / 3].time;
    let cd = driver::average(&rec, from, 5, |r| r.c_d);
    let cl = driver::average(&rec, from, 5, |r| r.c_l);
    let cm = driver::average(&rec, from, 5, |r| r.c_m);
    let cdc = driver::average(&rec, from, 5, |r| r.c_d_contour);
    let lift: Vec<f64> = rec
        .iter()
        .filter(|r| r.time >= from)
        .map(|r| r.c_l)
        .collect();
    let st = driver::strouhal(&lift, sim.time_step(), 0.18, u);
    let m1 = driver::average(&rec, from, 5, |r| r.m1.abs());
    let m2 = driver::average(&rec, from, 5, |r| r.m2.abs());
    println!(
        "hr {hr} phi {:.0} steps {steps} dt {:.5}: wall {:.2}s vortices {} cuts {cuts} kelvin {kel:.2e}",
        phi.to_degrees(),
        sim.time_step(),
        t0.elapsed().as_secs_f64(),
        sim.vortices().len()
    );
    println!(
        " Cd {:.3} (+-{:.3}) contourCd {:.3} Cl {:.3} rms {:.3} Cm {:.4} St {:?} |M1| {:.4} |M2| {:.4}",
        cd.mean, cd.window_spread, cdc.mean, cl.mean, cl.rms, cm.mean, st, m1.mean, m2.mean
    );
    let z: Vec<f64> = rec
        .iter()
        .rev()
        .take(5)
        .map(|r| r.zeta[0].to_degrees())
        .collect();
    let zm: Vec<f64> = rec
        .iter()
        .rev()
        .take(5)
        .map(|r| r.zeta[1].to_degrees())
        .collect();
    println!(" zeta+ {z:.1?} zeta- {zm:.1?}");
}
