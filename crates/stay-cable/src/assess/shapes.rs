//! The cable's mode shapes along the span, for the strip model ([`super::strip`]).
//!
//! A taut string of length L has psi_n(s) = sin(n pi s / L) in both planes. With sag (Irvine's
//! lambda^2 given, [`super::Cable::irvine_parameter`]) the symmetric in-plane modes (n odd) solve
//! H v'' + m omega^2 v = (m g cos(theta) / H) h with the additional tension h uniform along the
//! span, so
//!
//!   psi_n(s) = [1 - tan(w / 2) sin(w s / L) - cos(w s / L)] / [1 - 1 / cos(w / 2)],
//!
//! w the root of Irvine's equation tan(w / 2) = w / 2 - (4 / lambda^2) (w / 2)^3 (Irvine, *Cable
//! Structures*, 1981, ch. 4), scaled to 1 at mid-span; the antisymmetric in-plane modes and all
//! out-of-plane modes stay sines. Measured frequencies come with no shapes: the strings' are used.
//! s is the arc length from the upper anchorage, the chord length standing for the cable's.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::cable::{Cable, irvine_symmetric_root};

/// One mode's shape along the span.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ModeShape {
    /// sin(n pi s / L).
    Sine {
        /// The mode number n.
        number: u32,
        /// L, m.
        length: f64,
    },
    /// Irvine's symmetric in-plane mode of root w, scaled to 1 at mid-span.
    IrvineSymmetric {
        /// The root w = omega L / sqrt(H / m).
        root: f64,
        /// L, m.
        length: f64,
    },
}

impl ModeShape {
    /// psi(s) at arc length `s` (m) from the upper anchorage.
    pub fn at(&self, s: f64) -> f64 {
        match *self {
            Self::Sine { number, length } => (f64::from(number) * PI * s / length).sin(),
            Self::IrvineSymmetric { root, length } => {
                let x = root * s / length;
                let half = 0.5 * root;
                (1.0 - half.tan() * x.sin() - x.cos()) / (1.0 - 1.0 / half.cos())
            }
        }
    }
}

impl Cable {
    /// The (out-of-plane, in-plane) shapes of mode `n` with gravity `gravity` (m/s^2).
    pub fn mode_shapes(&self, n: u32, gravity: f64) -> (ModeShape, ModeShape) {
        let sine = ModeShape::Sine {
            number: n,
            length: self.length,
        };
        let in_plane = match self.irvine_parameter(gravity) {
            Some(lambda2) if n % 2 == 1 => ModeShape::IrvineSymmetric {
                root: irvine_symmetric_root(lambda2, n),
                length: self.length,
            },
            _ => sine,
        };
        (sine, in_plane)
    }
}
