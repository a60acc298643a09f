//! Sheets and coalescence (Fig. 16): the dynamic cut criterion and the merge of the detached
//! locus at a cut.
//!
//! A side's attached sheet is cut when a vortex of the opposite side's current sheet, born after
//! this sheet began, has crossed the wake axis behind the body (in axes along the relative wind:
//! x > 0 and y of the other side's sign), so the opposite shear layer has been drawn across the
//! wake and cut off the supply (Gerrard's mechanism). A sheet younger than `min_sheet_duration`
//! is not cut; one fed for longer than `max_sheet_duration` is. At a cut the current detached
//! locus (there is at most one) is replaced by a single coalesced vortex at its centroid of
//! circulation (conserving circulation and its first moment, not the image term of the impulse:
//! the jump it makes in sum Gamma (z - R^2/conj z) is recorded), and the cut sheet becomes the
//! detached locus.
//!
//! With [`crate::ShearLayer::Decay`] the detached vortices (the locus and the coalesced
//! vortices) lose circulation at a constant rate, Gamma -> Gamma exp(-Delta T / T_d) each step;
//! what a vortex loses leaves it through the radial branch cut to the wall point beneath it in
//! the circle plane, R z / |z|. With [`crate::ShearLayer::Cancellation`] their positive and
//! negative circulation cancel in equal amounts, through cuts in the fluid to one point far
//! downstream. Either is recorded as a birth of the change at the vortex, fed from the cut's
//! other end ([`VortexSimulation::last_decays`]), for the loads and the surface pressure.

use num_complex::Complex64;

use super::{Birth, Side, Vortex, VortexKind, VortexSimulation};
use crate::ShearLayer;
use crate::output::CutEvents;

impl VortexSimulation {
    /// The detached vortices' decay or cancellation over one step ([`crate::ShearLayer`]),
    /// recorded in `decays` (each cut to the wall point beneath its vortex, or for cancellation
    /// to `sink`, a point far downstream in the fluid); returns the circulation lost (signed:
    /// the net loss of the detached vortices, zero for cancellation).
    pub(super) fn decay_detached(&mut self, sink: Complex64) -> f64 {
        self.decays.clear();
        let layer = self.params.shear_layer;
        let Some(factor) = layer.decay_factor(self.params.time_step_factor) else {
            return 0.0;
        };
        let detached = |v: &Vortex| matches!(v.kind, VortexKind::Detached | VortexKind::Coalesced);
        // the fraction of each vortex's circulation it loses, by sign
        let keep = if let ShearLayer::Cancellation { .. } = layer {
            let (mut positive, mut negative) = (0.0, 0.0);
            for v in self.vortices.iter().filter(|v| detached(v)) {
                if v.circulation > 0.0 {
                    positive += v.circulation;
                } else {
                    negative -= v.circulation;
                }
            }
            let cancelled = (1.0 - factor) * f64::min(positive, negative);
            let share = |total: f64| {
                if total > 0.0 {
                    1.0 - cancelled / total
                } else {
                    1.0
                }
            };
            [share(positive), share(negative)]
        } else {
            [factor; 2]
        };
        let radius = self.map.radius();
        let mut lost = 0.0;
        for v in self.vortices.iter_mut().filter(|v| detached(v)) {
            let kept = if v.circulation > 0.0 {
                keep[0]
            } else {
                keep[1]
            };
            let change = v.circulation * (kept - 1.0);
            if change == 0.0 {
                continue;
            }
            v.circulation += change;
            lost -= change;
            let cut_to = match layer {
                ShearLayer::Cancellation { .. } => sink,
                _ => v.position * (radius / v.position.norm().max(f64::MIN_POSITIVE)),
            };
            self.decays.push(Birth {
                point: v.position,
                separation_point: cut_to,
                circulation: change,
            });
        }
        lost
    }

    /// Apply the cut criterion to both sides.
    pub(super) fn cut_sheets(&mut self, wind: Complex64) -> CutEvents {
        let rotate = Complex64::from_polar(1.0, -wind.arg());
        let mut events = CutEvents::default();
        for (side, opposite, sign) in [
            (Side::Upper, Side::Lower, 1.0),
            (Side::Lower, Side::Upper, -1.0),
        ] {
            let (s, o) = (side.index(), opposite.index());
            let in_sheet = |v: &Vortex, side: Side, generation: u32| {
                v.kind == VortexKind::Sheet { side, generation }
            };
            let length = self
                .vortices
                .iter()
                .filter(|v| in_sheet(v, side, self.generation[s]))
                .count() as u64;
            let age = self.step.saturating_sub(self.sheet_start[s]);
            let crossed = self.vortices.iter().any(|v| {
                let w = v.position * rotate;
                in_sheet(v, opposite, self.generation[o])
                    && v.born > self.sheet_start[s]
                    && w.re > 0.0
                    && sign * w.im > 0.0
            });
            if length > 0
                && age >= self.counts.min_sheet_steps
                && (crossed || length >= self.counts.max_sheet_vortices)
            {
                self.cut(side, &mut events);
            }
        }
        events
    }

    /// Cut the attached sheet of `side`: coalesce the detached locus, detach the sheet.
    fn cut(&mut self, side: Side, events: &mut CutEvents) {
        let s = side.index();
        events.cuts += 1;
        let radius = self.map.radius();
        let r2 = radius * radius;
        let (mut circulation, mut moment, mut absolute) = (0.0, Complex64::new(0.0, 0.0), 0.0);
        let mut impulse_before = Complex64::new(0.0, 0.0);
        let mut count = 0;
        for v in self
            .vortices
            .iter()
            .filter(|v| v.kind == VortexKind::Detached)
        {
            circulation += v.circulation;
            moment += v.position * v.circulation;
            absolute += v.circulation.abs();
            impulse_before += (v.position - r2 / v.position.conj()) * v.circulation;
            count += 1;
        }
        if count > 0 {
            self.vortices.retain(|v| v.kind != VortexKind::Detached);
            events.merged_absolute += absolute;
            let centroid = (circulation.abs() > 1e-9 * absolute).then(|| moment / circulation);
            match centroid {
                Some(position) if position.norm() >= radius => {
                    self.vortices.push(Vortex {
                        position,
                        circulation,
                        kind: VortexKind::Coalesced,
                        born: self.step,
                    });
                    events.impulse_jump +=
                        (position - r2 / position.conj()) * circulation - impulse_before;
                }
                _ => {
                    // no net circulation, or its centroid inside the body: nothing to keep
                    events.lost += circulation;
                    events.impulse_jump -= impulse_before;
                }
            }
        }
        let generation = self.generation[s];
        for v in &mut self.vortices {
            if v.kind == (VortexKind::Sheet { side, generation }) {
                v.kind = VortexKind::Detached;
            }
        }
        self.generation[s] += 1;
        self.sheet_start[s] = self.step;
    }
}
