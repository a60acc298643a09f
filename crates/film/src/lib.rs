//! A thin water film round a stay-cable section, in the lubrication approximation, h << R.
//!
//! The paper this project implements (Burton, Cao, Tucker and Wang) takes the rivulet's mass and
//! its equilibrium angle as inputs. This crate computes where the water of a film gathers under
//! gravity, surface tension and the air's pressure and shear, so that they can come from physics.
//!
//! # The equation
//!
//! theta is the angle round the section from the windward stagnation point, clockwise seen with
//! the wind blowing to the right (the rivulet angle phi of the linear model), so theta in (0, pi)
//! is the upper side; h(theta, t) the film thickness, m. Mass and flux per unit length of cable:
//!
//! ```text
//!   dh/dt + (1/R) dq/dtheta = 0,
//!   q = h^3 / (3 mu) [ -rho_w g cos(theta) - (1/R) dp_a/dtheta + (sigma / R^3) d/dtheta (h + h_thetatheta) ]
//!       + h^2 / (2 mu) tau_a.
//! ```
//!
//! Every term with its sign: the point at theta is (-R cos theta, R sin theta) and increasing
//! theta moves along t = (sin theta, cos theta), so gravity (0, -g) pushes the water along t with
//! -rho_w g cos(theta): down the windward face (theta < pi/2), down the leeward face beyond the
//! top. A pressure rising with theta pushes water back. The film's free surface at r = R + h has
//! the curvature 1/R - (h + h_thetatheta) / R^2 to first order, so the liquid pressure
//! p_a + sigma (1/R - (h + h_thetatheta)/R^2) drives the capillary flux, fourth order in theta
//! (the term smooths bumps: mode n of a uniform film h0 decays at the rate
//! sigma h0^3 n^2 (n^2 - 1) / (3 mu R^4), mode 1 being a rigid shift). The air's shear tau_a > 0
//! drags the surface towards increasing theta; a film with a shear-stress surface and a no-slip
//! wall carries h^2 tau_a / (2 mu) (the half-parabola of Couette-Poiseuille flow), the pressure and
//! body forces h^3 / (3 mu) times their gradient. g is the gravity in the section's plane,
//! g cos(inclination) ([`FilmParams::inclined`]).
//!
//! In two dimensions no water enters or leaves: the film's water is an input (a uniform h0 at the
//! start), and the model says where it goes. [`supply`] derives it from the rain: the axial
//! (Nusselt) film that carries the rain caught upstream down the inclined cable.
//!
//! # Modules
//!
//! * [`params`]: the water and the section ([`FilmParams`]), the numerics ([`NumericsParams`]);
//! * [`loading`]: the air's load ([`AirLoading`]: still air, potential flow, test shears,
//!   mirror images, and [`FourierLoading`], a C_p(theta) table fitted by a Fourier series);
//! * [`mean_load`]: a mean load in coefficient form, C_p and c_f sqrt(Re_D) ([`MeanLoad`]), and
//!   its loading at any speed and diameter;
//! * [`mod@rivulets`]: the rivulets of a profile ([`Rivulet`]: angle, peak, width, water);
//! * [`solver`]: the implicit step and its drivers ([`FilmSolver`], [`FilmState`]);
//! * [`supply`]: the water a section holds from a rain intensity ([`RainSupply`], [`FilmSupply`]);
//! * [`against_speed`]: the steady film at each wind speed and its upper rivulet as phi0(U) and
//!   m_r(U) for the linear model ([`UpperRivulets`]);
//! * [`mod@reference`]: a reference problem for tests and benchmarks (the vortex method's mean load
//!   on the plain section and the rain film that goes with it);
//! * `discrete` (private): the finite-volume fluxes and their Jacobian; `banded` (private): the
//!   cyclic pentadiagonal solver.
//!
//! # Example
//!
//! ```
//! use film::{FilmParams, FilmSolver, NumericsParams, StillAir};
//!
//! // a 0.1 mm film draining under gravity for 2 s on the paper's cable
//! let numerics = NumericsParams { cells: 64, ..NumericsParams::default() };
//! let solver = FilmSolver::new(FilmParams::default(), numerics, &StillAir)?;
//! let start = solver.uniform(1e-4)?;
//! let water = solver.water_per_length(&start);
//! let end = solver.run_for(start, 2.0, |_, _| {})?;
//! // water is conserved, and it has run off the top (cell 16 of 64 is at 92.8 degrees)
//! assert!((solver.water_per_length(&end) - water).abs() < 1e-12 * water);
//! assert!(end.thickness[16] < 1e-4);
//! # Ok::<(), film::FilmError>(())
//! ```

pub mod against_speed;
mod banded;
mod discrete;
pub mod error;
pub mod loading;
pub mod mean_load;
pub mod params;
pub mod reference;
pub mod rivulets;
pub mod solver;
pub mod supply;

pub use against_speed::{
    FilmAtSpeed, RainMap, RivuletAt, SteadyParams, UpperRivuletPoint, UpperRivulets, film_rivulets,
    films_against_speed, is_upper, rain_map, steady_film, upper_of,
};
pub use error::{FilmError, Result};
pub use loading::{
    AirLoading, Combined, FourierLoading, Mirrored, PotentialFlow, Rotated, SineShear, StillAir,
};
pub use mean_load::{AIR_KINEMATIC_VISCOSITY, Air, MeanLoad};
pub use params::{FilmParams, NumericsParams, STANDARD_GRAVITY};
pub use rivulets::{Rivulet, rivulets};
pub use solver::{FilmSolver, FilmState, StepReport};
pub use supply::{FilmSupply, RainSupply};
