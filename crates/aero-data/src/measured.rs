//! Measured values of the flow round a smooth circular cylinder at sub-critical Reynolds numbers,
//! embedded with their provenance, and the bands the vortex method is validated against.
//!
//! Three files of `data/measured/` (their README says where each number was read and how):
//!
//! * [`references`]: single values (mean drag, Strouhal number, base pressure, rms lift,
//!   separation angle), each with its Reynolds number, source and how it was read ([`HowRead`]:
//!   every one is a secondary quote or a third-party digitisation, none was read in the primary
//!   paper);
//! * [`cp_distributions`]: measured mean C_p(theta) from the front stagnation point, per set;
//! * [`validation_targets`]: the band each validated quantity should fall in, with its basis.
//!
//! Angles are in radians here (degrees in the files).
//!
//! ```
//! let sets = aero_data::measured::cp_distributions()?;
//! let norberg: Vec<_> = sets.iter().filter(|p| p.set == "norberg1994_mesnardo").collect();
//! assert_eq!(norberg.len(), 18);
//! let targets = aero_data::measured::validation_targets()?;
//! assert!(targets.iter().any(|t| t.quantity == aero_data::measured::Quantity::MeanDragCoefficient));
//! # Ok::<(), aero_data::AeroError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{AeroError, Result};

const REFERENCES_CSV: &str = include_str!("../data/measured/subcritical_references.csv");
const CP_CSV: &str = include_str!("../data/measured/cp_distributions.csv");
const TARGETS_CSV: &str = include_str!("../data/measured/validation_targets.csv");

/// A validated quantity of the plain cylinder's flow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Mean drag coefficient on 1/2 rho U^2 D.
    MeanDragCoefficient,
    /// Strouhal number f D / U of the lift.
    StrouhalNumber,
    /// Mean pressure coefficient at the base (180 degrees from the front).
    BasePressureCoefficient,
    /// rms of the lift coefficient.
    RmsLiftCoefficient,
    /// Laminar separation angle from the front stagnation point (the files: degrees).
    #[serde(rename = "separation_angle_deg")]
    SeparationAngle,
    /// The lowest mean C_p on the body.
    SuctionPeakCoefficient,
    /// The angle of the lowest mean C_p from the front (the files: degrees).
    #[serde(rename = "suction_peak_angle_deg")]
    SuctionPeakAngle,
    /// The largest |C_p - C_pb| from the separation angle to the base.
    BasePlateauDeviation,
}

impl Quantity {
    /// Whether the files give it in degrees (it is in radians here).
    pub fn is_angle(self) -> bool {
        matches!(self, Self::SeparationAngle | Self::SuctionPeakAngle)
    }

    /// Its name as in the files (snake case, `_deg` for angles).
    pub fn name(self) -> &'static str {
        match self {
            Self::MeanDragCoefficient => "mean_drag_coefficient",
            Self::StrouhalNumber => "strouhal_number",
            Self::BasePressureCoefficient => "base_pressure_coefficient",
            Self::RmsLiftCoefficient => "rms_lift_coefficient",
            Self::SeparationAngle => "separation_angle_deg",
            Self::SuctionPeakCoefficient => "suction_peak_coefficient",
            Self::SuctionPeakAngle => "suction_peak_angle_deg",
            Self::BasePlateauDeviation => "base_plateau_deviation",
        }
    }

    fn to_internal(self, value: f64) -> f64 {
        if self.is_angle() {
            value.to_radians()
        } else {
            value
        }
    }
}

/// How a number reached the repository (no number was read in the primary paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HowRead {
    /// A third party that read the paper states the number.
    QuotedByThirdParty,
    /// A named third party read it off a published figure.
    DigitisedByThirdParty,
    /// A third party transcribed it from a table of the original.
    TranscribedByThirdParty,
    /// A fit copied by a third party, evaluated here at the stated Reynolds number.
    CorrelationEvaluated,
}

impl HowRead {
    /// How the value was read, in words (as the data files tag it).
    pub fn words(self) -> &'static str {
        match self {
            Self::QuotedByThirdParty => "quoted by a third party",
            Self::DigitisedByThirdParty => "digitised by a third party",
            Self::TranscribedByThirdParty => "transcribed by a third party",
            Self::CorrelationEvaluated => "a third party's fit, evaluated here",
        }
    }
}

/// One measured value.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Reference {
    /// What it is.
    pub quantity: Quantity,
    /// The value (radians for angles).
    pub value: f64,
    /// The range the source gives, or of its points near Re = 1.3e5, when it gives one.
    pub band_low: Option<f64>,
    /// See `band_low`.
    pub band_high: Option<f64>,
    /// The Reynolds number or range, as the source states it.
    pub reynolds_number: String,
    /// The source paper, as cited by whoever read it.
    pub source: String,
    /// Where this project read the number.
    pub read_where: String,
    /// How.
    pub how_read: HowRead,
    /// What to know about it.
    pub note: String,
}

/// One point of a measured mean pressure distribution.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CpPoint {
    /// The set's name (one digitisation of one source).
    pub set: String,
    /// The angle from the front stagnation point, rad (the file: `theta_deg`).
    #[serde(rename = "theta_deg")]
    pub angle: f64,
    /// Mean C_p on 1/2 rho U^2.
    #[serde(rename = "C_p")]
    pub pressure_coefficient: f64,
    /// U D / nu of the measurement.
    pub reynolds_number: f64,
    /// The source.
    pub source: String,
    /// Where this project read it.
    pub read_where: String,
    /// How.
    pub how_read: HowRead,
}

/// The band a validated quantity should fall in.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ValidationTarget {
    /// The quantity.
    pub quantity: Quantity,
    /// Lower end (radians for angles).
    pub low: f64,
    /// Upper end.
    pub high: f64,
    /// What the band rests on.
    pub basis: String,
}

fn read<T: for<'de> Deserialize<'de>>(text: &str, name: &str) -> Result<Vec<T>> {
    csv::Reader::from_reader(text.as_bytes())
        .deserialize()
        .collect::<std::result::Result<Vec<T>, _>>()
        .map_err(|source| AeroError::Csv {
            data_source: format!("aero-data/data/measured/{name}"),
            source,
        })
}

/// The measured single values (`subcritical_references.csv`).
///
/// # Errors
/// [`AeroError::Csv`] if the embedded file does not parse (a test reads it).
pub fn references() -> Result<Vec<Reference>> {
    let mut rows: Vec<Reference> = read(REFERENCES_CSV, "subcritical_references.csv")?;
    for r in &mut rows {
        let q = r.quantity;
        r.value = q.to_internal(r.value);
        r.band_low = r.band_low.map(|v| q.to_internal(v));
        r.band_high = r.band_high.map(|v| q.to_internal(v));
    }
    Ok(rows)
}

/// The measured mean C_p distributions (`cp_distributions.csv`), in file order.
///
/// # Errors
/// As [`references`].
pub fn cp_distributions() -> Result<Vec<CpPoint>> {
    let mut points: Vec<CpPoint> = read(CP_CSV, "cp_distributions.csv")?;
    for p in &mut points {
        p.angle = p.angle.to_radians();
    }
    Ok(points)
}

/// The validation bands (`validation_targets.csv`).
///
/// # Errors
/// As [`references`].
pub fn validation_targets() -> Result<Vec<ValidationTarget>> {
    let mut targets: Vec<ValidationTarget> = read(TARGETS_CSV, "validation_targets.csv")?;
    for t in &mut targets {
        t.low = t.quantity.to_internal(t.low);
        t.high = t.quantity.to_internal(t.high);
    }
    Ok(targets)
}
