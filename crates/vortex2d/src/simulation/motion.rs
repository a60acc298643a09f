//! How the vortices move (eq. 45, or Routh's formula on the physical body,
//! [`crate::MapTreatment`]), where a nascent vortex is born, and what turning the rivulet does to
//! the vortices.

use num_complex::Complex64;

use super::VortexSimulation;
use crate::error::Result;
use crate::kernel::{Kernel, VortexSet};

impl VortexSimulation {
    /// Move the rivulet (the coupled model): the map turns. With
    /// [`crate::MapTreatment::physical_convection`] every vortex stays where it is in the physical plane (its circle-plane point becomes
    /// f_new^-1(f_old(z)); one the moved rivulet now covers is inside the circle and is removed
    /// as absorbed at the end of the next step); in the circle plane (the paper) the circle-plane
    /// points stay, so the physical ones move with the rivulet.
    ///
    /// # Errors
    /// As [`RivuletMap::new`].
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

    /// The birth point of a nascent vortex separating at `separation_point` (circle plane):
    /// `birth_offset` R off the wall along its normal, on the physical body with
    /// [`crate::MapTreatment::Exact`] (z_b = f^-1(f(z_s) + h R n), n the physical outward normal
    /// z_s f'(z_s) / |z_s f'(z_s)|), in the circle plane otherwise (z_b = (1 + h) z_s).
    pub(super) fn birth_point(&self, separation_point: Complex64) -> Complex64 {
        let height = self.params.birth_offset * self.map.radius();
        match self.params.map_treatment {
            treatment if treatment.physical_layer() && self.map.relative_height() > 0.0 => {
                let normal = separation_point * self.map.df(separation_point);
                let physical = self.map.f(separation_point) + normal * (height / normal.norm());
                self.map.inverse(physical)
            }
            _ => separation_point * (1.0 + height / self.map.radius()),
        }
    }
}
