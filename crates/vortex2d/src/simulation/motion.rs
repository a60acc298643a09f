//! How the vortices move (eq. 45, or Routh's formula on the physical body,
//! [`crate::MapTreatment`]), where a nascent vortex is born, what turning the rivulet does to
//! the vortices, and the surface grid the load integrals need near a vortex.
//!
//! **The load integrals near the wall.** The trapezoidal rule on N points of the circle is
//! exact to (R / |z_k|)^N ~ e^(-N d) for a vortex d R off the wall (its pole outside the circle
//! and its image's inside straddle the contour). The surface grid of N = 720 points is good to
//! e^-36 down to d = 0.05 R; a vortex swept closer made the torque's contour integrals spike (at
//! 60 degrees, 14 of 16 steps more than 8 robust deviations off the median had a vortex within
//! 0.005 R of the wall and no other event; `crates/vortex2d/examples/spike_events.rs`). So each
//! evaluation takes the surface grid times the smallest whole factor that gives N d >= 36 for
//! the nearest vortex, at most [`MAX_REFINEMENT`] (d >= 3.9e-4 R at N = 720). A vortex that ends a step inside the
//! body is left out of that step's end integrals and counted at the wall point it crossed
//! (`births::add_wall_limit`), as a newborn is counted from its separation point.

use num_complex::Complex64;

use super::VortexSimulation;
use crate::error::Result;
use crate::kernel::{Kernel, VortexSet};
use crate::loads::{ContourIntegrals, contour_integrals};
use crate::surface::{Quadrature, SurfaceFlow};

/// N d of the nearest vortex that the load integrals' grid keeps (module docs): e^-36.
const WALL_RESOLUTION: f64 = 36.0;
/// The most the surface grid is refined for one evaluation.
const MAX_REFINEMENT: usize = 128;

impl VortexSimulation {
    /// Move the rivulet (the coupled model): the map turns. With
    /// [`crate::MapTreatment::physical_convection`] every vortex stays where it is in the physical plane (its circle-plane point becomes
    /// f_new^-1(f_old(z)); one the moved rivulet now covers is inside the circle and is removed
    /// as absorbed at the end of the next step); in the circle plane (the paper) the circle-plane
    /// points stay, so the physical ones move with the rivulet.
    ///
    /// # Errors
    /// As [`crate::RivuletMap::new`].
    pub fn set_rivulet_angle(&mut self, rivulet_angle: f64) -> Result<()> {
        if rivulet_angle.to_bits() != self.map.rivulet_angle().to_bits() {
            let moved = self.map.rotated(rivulet_angle)?;
            if self.params.map_treatment.physical_convection() {
                for v in &mut self.vortices {
                    v.position = moved.inverse(self.map.f(v.position));
                }
            }
            self.map = moved;
            self.end_integrals = None;
        }
        Ok(())
    }

    /// The velocity dz/dT of every vortex at `positions` (eq. 45, without the self term).
    pub(super) fn vortex_velocities(
        &mut self,
        positions: &[Complex64],
        incident: Complex64,
        out: &mut Vec<Complex64>,
    ) {
        let mut scratch = std::mem::take(&mut self.velocity_scratch);
        self.velocities_with(positions, incident, &mut scratch, out);
        self.velocity_scratch = scratch;
    }

    /// The velocity dz/dT of every vortex alive now, at its position (eq. 45), m/s: what moves
    /// them in the next step, for a relative wind `incident`.
    pub fn vortex_velocities_now(&self, incident: Complex64) -> Vec<Complex64> {
        let positions: Vec<Complex64> = self.vortices.iter().map(|v| v.position).collect();
        let (mut scratch, mut out) = (Vec::new(), Vec::new());
        self.velocities_with(&positions, incident, &mut scratch, &mut out);
        out
    }

    fn velocities_with(
        &self,
        positions: &[Complex64],
        incident: Complex64,
        scratch: &mut Vec<Complex64>,
        out: &mut Vec<Complex64>,
    ) {
        let r2 = self.map.radius() * self.map.radius();
        let circulations = self.vortices.iter().map(|v| v.circulation).collect();
        let mut set = VortexSet::new(positions.to_vec(), circulations, self.map.radius());
        set.central = self.central;
        let kernel = Kernel::new(
            self.params.core_model,
            self.params.core_radius * self.map.radius(),
        );
        set.at_points_with(positions, kernel, self.params.summation, scratch);
        out.clear();
        // W~'(z_k): the circle plane's complex velocity less the vortex's own pole
        let circle_plane = positions
            .iter()
            .zip(scratch.iter())
            .map(|(z, induced)| incident.conj() - incident * r2 / (z * z) + induced);
        let exact =
            self.params.map_treatment.physical_convection() && self.map.relative_height() > 0.0;
        if exact {
            // Routh: the pole taken out in the physical plane, then dz/dT = conj(u - i v) / f'
            let routh = Complex64::new(0.0, 1.0 / (4.0 * std::f64::consts::PI));
            out.extend(
                circle_plane
                    .zip(positions)
                    .zip(&self.vortices)
                    .map(|((w, &z), vortex)| {
                        let df = self.map.df(z);
                        let physical =
                            w / df + routh * vortex.circulation * self.map.d2f(z) / (df * df);
                        physical.conj() / df
                    }),
            );
        } else {
            out.extend(circle_plane.map(|w| w.conj()));
        }
    }

    /// The birth point of a nascent vortex separating at `separation_point` = R e^{i theta}
    /// (circle plane):
    /// `birth_offset` R off the wall along its normal, on the physical body with
    /// [`crate::MapTreatment::Exact`] (z_b = f^-1(f(z_s) + h R n), n the physical outward normal
    /// z_s f'(z_s) / |z_s f'(z_s)|), in the circle plane otherwise (z_b = (1 + h) z_s).
    pub(super) fn birth_point(&self, separation_point: Complex64, theta: f64) -> Complex64 {
        let height = self.params.birth_offset * self.map.radius();
        match self.params.map_treatment {
            treatment if treatment.physical_layer() && self.map.relative_height() > 0.0 => {
                let normal = separation_point * self.map.df(separation_point);
                let physical = self.map.f(separation_point) + normal * (height / normal.norm());
                self.map.inverse(physical)
            }
            // from the angle, as the paper's birth point always was (the same point; a product
            // rounds differently, and the shedding is chaotic)
            _ => Complex64::from_polar(self.map.radius() * (1.0 + self.params.birth_offset), theta),
        }
    }

    /// The contour integrals of `flow` on the surface grid, refined for a vortex close to the
    /// wall (module docs).
    pub(super) fn integrals_of(&self, flow: &SurfaceFlow<'_>) -> ContourIntegrals {
        let radius = self.map.radius();
        let nearest = flow
            .vortices
            .positions()
            .iter()
            .map(|z| (z.norm() / radius - 1.0).abs())
            .fold(f64::INFINITY, f64::min);
        let base = self.quadrature.points.len();
        let factor = (WALL_RESOLUTION / (nearest * base as f64)).ceil();
        if factor.is_nan() || factor <= 1.0 {
            return contour_integrals(&self.map, flow, &self.quadrature);
        }
        let factor = (factor as usize).min(MAX_REFINEMENT);
        contour_integrals(&self.map, flow, &Quadrature::new(radius, base * factor))
    }
}
