//! Fig. 24's "common overlap" of the vortex-driven and the quasi-steady runs, as numbers.
//!
//! The paper closes (Figs 24-25) on "the two approaches have a common overlap" without a measure.
//! Here it is measured on the window W = [T_e / 2, T_e], T_e the end of the shorter of the two
//! runs (both on the vortex run's time grid, from the same start; the first half is the start-up
//! transient). For each of Y - Y0 and phi - phi0, with R_v and R_q the ranges [min, max] the
//! vortex-driven and the quasi-steady run cover over W:
//!
//! ```text
//!   overlap = |R_v ∩ R_q| / |R_v ∪ R_q|      (1: the same range; 0: disjoint ranges)
//!   containment = |R_v ∩ R_q| / min(|R_v|, |R_q|)   (1: one range inside the other)
//!   rms ratio = rms_q / rms_v                 (rms about the mean over W)
//! ```
//!
//! The overlap is the verdict's reading (the ranges are alike); the containment is the other
//! reading the paper's words allow (one model's motion lies within the other's), reported beside
//! it with its own verdict at the same threshold.
//!
//! beside the mean rivulet angle of each run over W and the dominant frequencies of Y and phi
//! (the spectral peak over W). Claim 24 agrees when both overlaps reach [`OVERLAP_AGREES`]: the
//! ranges of the two runs share at least half their union in the transverse motion and in the
//! rivulet's motion. The threshold was set before any run was measured against it.

use serde::{Deserialize, Serialize};

use vortex2d::statistics::rms_estimate;

use crate::experiments::coupled::ModelComparison;

/// The overlap of both components at and above which claim 24 agrees.
pub const OVERLAP_AGREES: f64 = 0.5;

/// The fewest samples of each run in the window for a measure.
pub const MIN_WINDOW_SAMPLES: usize = 16;

/// One component (Y - Y0 or phi - phi0) of the two runs over the window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComponentOverlap {
    /// [min, max] of the vortex-driven run (m or rad).
    pub vortex_range: (f64, f64),
    /// [min, max] of the quasi-steady run.
    pub quasi_range: (f64, f64),
    /// |R_v ∩ R_q| / |R_v ∪ R_q|, in [0, 1].
    pub overlap: f64,
    /// |R_v ∩ R_q| / min(|R_v|, |R_q|), in [0, 1].
    pub containment: f64,
    /// rms about the mean of the quasi-steady run over that of the vortex-driven run.
    pub rms_ratio: f64,
    /// Dominant frequency of the vortex-driven run, Hz.
    pub vortex_frequency: Option<f64>,
    /// Dominant frequency of the quasi-steady run, Hz.
    pub quasi_frequency: Option<f64>,
}

/// The measured overlap of the two runs (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModelOverlap {
    /// The window [T_e / 2, T_e], s.
    pub window: (f64, f64),
    /// Y - Y0, m.
    pub transverse: ComponentOverlap,
    /// phi - phi0, rad.
    pub rivulet: ComponentOverlap,
    /// The mean rivulet angle phi of the vortex-driven run over the window, rad.
    pub mean_phi_vortex: f64,
    /// That of the quasi-steady run, rad.
    pub mean_phi_quasi: f64,
}

/// The numbers of a [`ModelOverlap`] a verdict rests on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OverlapNumbers {
    /// The window, s.
    pub window: (f64, f64),
    /// The overlaps of Y - Y0 and phi - phi0.
    pub overlaps: (f64, f64),
    /// The containments of Y - Y0 and phi - phi0 (the other reading, module docs).
    #[serde(default)]
    pub containments: (f64, f64),
    /// The rms ratios (quasi-steady over vortex-driven) of Y - Y0 and phi - phi0.
    pub rms_ratios: (f64, f64),
    /// The mean rivulet angles of the vortex-driven and the quasi-steady run, rad.
    pub mean_phi: (f64, f64),
}

impl OverlapNumbers {
    /// Whether both overlaps reach [`OVERLAP_AGREES`].
    pub fn agrees(&self) -> bool {
        self.overlaps.0 >= OVERLAP_AGREES && self.overlaps.1 >= OVERLAP_AGREES
    }

    /// Whether both containments reach [`OVERLAP_AGREES`] (the other reading).
    pub fn agrees_as_containment(&self) -> bool {
        self.containments.0 >= OVERLAP_AGREES && self.containments.1 >= OVERLAP_AGREES
    }
}

impl ModelOverlap {
    /// The numbers a verdict rests on.
    pub fn numbers(&self) -> OverlapNumbers {
        OverlapNumbers {
            window: self.window,
            overlaps: (self.transverse.overlap, self.rivulet.overlap),
            containments: (self.transverse.containment, self.rivulet.containment),
            rms_ratios: (self.transverse.rms_ratio, self.rivulet.rms_ratio),
            mean_phi: (self.mean_phi_vortex, self.mean_phi_quasi),
        }
    }

    /// Whether both overlaps reach [`OVERLAP_AGREES`].
    pub fn agrees(&self) -> bool {
        self.numbers().agrees()
    }
}

/// |a ∩ b| / |a ∪ b| of two intervals (1 for two equal points).
pub fn interval_overlap(a: (f64, f64), b: (f64, f64)) -> f64 {
    let union = a.1.max(b.1) - a.0.min(b.0);
    if union <= 0.0 {
        return 1.0;
    }
    (a.1.min(b.1) - a.0.max(b.0)).max(0.0) / union
}

/// |a ∩ b| / min(|a|, |b|) of two intervals: the share of the narrower inside the wider (1 for a
/// point inside the other interval, 0 for one outside).
pub fn interval_containment(a: (f64, f64), b: (f64, f64)) -> f64 {
    let narrower = (a.1 - a.0).min(b.1 - b.0);
    let common = a.1.min(b.1) - a.0.max(b.0);
    if narrower <= 0.0 {
        return if common >= 0.0 { 1.0 } else { 0.0 };
    }
    common.max(0.0) / narrower
}

fn range(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

fn component(vortex: &[f64], quasi: &[f64], step: f64) -> ComponentOverlap {
    let (vortex_range, quasi_range) = (range(vortex), range(quasi));
    ComponentOverlap {
        vortex_range,
        quasi_range,
        overlap: interval_overlap(vortex_range, quasi_range),
        containment: interval_containment(vortex_range, quasi_range),
        rms_ratio: rms_estimate(quasi).mean / rms_estimate(vortex).mean,
        vortex_frequency: vortex2d::statistics::spectral_peak(vortex, step),
        quasi_frequency: vortex2d::statistics::spectral_peak(quasi, step),
    }
}

/// The overlap of the comparison's vortex-driven and quasi-steady runs; `None` when the quasi-
/// steady run could not start or the window holds fewer than [`MIN_WINDOW_SAMPLES`] samples.
pub fn model_overlap(comparison: &ModelComparison) -> Option<ModelOverlap> {
    let quasi = comparison.quasi.as_ref().ok()?;
    let vortex = &comparison.vortex;
    let common = vortex.samples.len().min(quasi.samples.len());
    let first = common / 2;
    if common - first < MIN_WINDOW_SAMPLES {
        return None;
    }
    let setup = &comparison.setup;
    let series = |samples: &[cable_coupled::Sample], k: usize| -> Vec<f64> {
        samples[first..common]
            .iter()
            .map(|s| setup.deviation(&s.state)[k])
            .collect()
    };
    let mean_phi = |samples: &[cable_coupled::Sample]| {
        samples[first..common]
            .iter()
            .map(|s| s.state.phi)
            .sum::<f64>()
            / (common - first) as f64
    };
    let step = comparison.time_step;
    Some(ModelOverlap {
        window: (vortex.samples[first].time, vortex.samples[common - 1].time),
        transverse: component(
            &series(&vortex.samples, 1),
            &series(&quasi.samples, 1),
            step,
        ),
        rivulet: component(
            &series(&vortex.samples, 2),
            &series(&quasi.samples, 2),
            step,
        ),
        mean_phi_vortex: mean_phi(&vortex.samples),
        mean_phi_quasi: mean_phi(&quasi.samples),
    })
}
