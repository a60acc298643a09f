//! The types every velocity sum shares (eqs. 42-43, 45): the point sources as a structure of
//! arrays ([`Sources`], [`SourceSlices`]) and the kernel of the sum ([`Kernel`]: a [`CoreModel`]
//! and its core radius).
//!
//! Both the portable loops (`direct.rs`) and the SIMD loops (`simd.rs`) take them from here, so
//! neither imports the other's types; `direct.rs` alone calls into `simd.rs`.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The smoothing of the vortex kernel near a vortex.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum CoreModel {
    /// Denominator |d|^2 + delta^2 (Krasny's blob): smooth, differs from the point vortex by
    /// delta^2 / (|d|^2 + delta^2) at every distance.
    #[default]
    Krasny,
    /// Denominator max(|d|^2, delta^2) (a Rankine core): the point vortex beyond delta.
    Rankine,
}

/// The kernel of the sum: a core model and its core radius squared delta^2 (m^2; 0: singular).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kernel {
    /// The smoothing.
    pub model: CoreModel,
    /// delta^2, m^2.
    pub core2: f64,
}

impl Kernel {
    /// The singular kernel 1 / d.
    pub const SINGULAR: Self = Self {
        model: CoreModel::Krasny,
        core2: 0.0,
    };

    /// `model` with core radius `core_radius` (m).
    pub fn new(model: CoreModel, core_radius: f64) -> Self {
        Self {
            model,
            core2: core_radius * core_radius,
        }
    }

    /// The Krasny blob with delta^2 = `core2` (m^2).
    pub fn krasny(core2: f64) -> Self {
        Self {
            model: CoreModel::Krasny,
            core2,
        }
    }

    /// The denominator for |d|^2 = `r2`.
    #[inline]
    pub fn denominator(&self, r2: f64) -> f64 {
        match self.model {
            CoreModel::Krasny => r2 + self.core2,
            CoreModel::Rankine => r2.max(self.core2),
        }
    }

    /// The distance beyond which the kernel is exactly the point vortex 1/d: 0 for the singular
    /// kernel, delta for the Rankine core, none for a Krasny blob with delta > 0.
    pub fn exact_beyond(&self) -> Option<f64> {
        match self.model {
            _ if self.core2 == 0.0 => Some(0.0),
            CoreModel::Rankine => Some(self.core2.sqrt()),
            CoreModel::Krasny => None,
        }
    }
}

/// Point sources with real strengths g_j, as a structure of arrays (positions in m).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sources {
    pub(super) x: Vec<f64>,
    pub(super) y: Vec<f64>,
    pub(super) g: Vec<f64>,
}

/// Borrowed source arrays of one length (a whole [`Sources`] or a range of it).
#[derive(Debug, Clone, Copy)]
pub struct SourceSlices<'a> {
    /// x_j, m.
    pub x: &'a [f64],
    /// y_j, m.
    pub y: &'a [f64],
    /// g_j.
    pub g: &'a [f64],
}

impl Sources {
    /// An empty set with room for `capacity` sources.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            x: Vec::with_capacity(capacity),
            y: Vec::with_capacity(capacity),
            g: Vec::with_capacity(capacity),
        }
    }

    /// Sources at `positions` with `strengths` (the shorter length is used).
    pub fn new(positions: &[Complex64], strengths: &[f64]) -> Self {
        let mut out = Self::with_capacity(positions.len());
        for (z, &g) in positions.iter().zip(strengths) {
            out.push(*z, g);
        }
        out
    }

    /// Add one source.
    pub fn push(&mut self, position: Complex64, strength: f64) {
        self.x.push(position.re);
        self.y.push(position.im);
        self.g.push(strength);
    }

    /// Remove every source, keeping the memory.
    pub fn clear(&mut self) {
        self.x.clear();
        self.y.clear();
        self.g.clear();
    }

    /// Number of sources.
    pub fn len(&self) -> usize {
        self.g.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.g.is_empty()
    }

    /// Position of source `j`.
    pub fn position(&self, j: usize) -> Complex64 {
        Complex64::new(self.x[j], self.y[j])
    }

    /// Strength of source `j`.
    pub fn strength(&self, j: usize) -> f64 {
        self.g[j]
    }

    /// The sources `range` as slices.
    pub fn slices(&self, range: std::ops::Range<usize>) -> SourceSlices<'_> {
        SourceSlices {
            x: &self.x[range.clone()],
            y: &self.y[range.clone()],
            g: &self.g[range],
        }
    }

    /// All sources as slices.
    pub fn all(&self) -> SourceSlices<'_> {
        self.slices(0..self.len())
    }
}
