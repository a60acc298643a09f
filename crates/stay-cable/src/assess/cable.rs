//! A stay cable, its modes, and the section model of each mode.
//!
//! **Frequencies.** A taut string of length L, tension T and mass m per unit length (no bending
//! stiffness) has f_n = n / (2 L) sqrt(T / m) in both planes. Sag stiffens the symmetric in-plane
//! modes (n odd); with the axial stiffness EA given, Irvine's parameter
//!
//!   lambda^2 = (m g cos(theta) L / T)^2 L / (T L / EA) = (m g cos(theta) L)^2 EA / T^3
//!
//! (theta the inclination, the chord length standing for the cable length) sets them through
//! Irvine's equation tan(w / 2) = w / 2 - (4 / lambda^2) (w / 2)^3, w = 2 pi f L / sqrt(T / m)
//! (Irvine, *Cable Structures*, 1981, ch. 4); the antisymmetric modes and all out-of-plane modes
//! stay taut-string ones. Measured frequencies, when given, replace all of this.
//!
//! **Section of a mode (Section 2 of the paper).** The section model is a rigid section on springs.
//! A mode n of the cable becomes a section with the cable's D and m, the rivulet's m_r, and
//!
//!   k_x = (m + m_r) (2 pi f_x)^2,   gamma = f_y / f_x,
//!   c_x = 2 (m + m_r) zeta_x (2 pi f_x),   c_y = 2 (m + m_r) zeta_y (2 pi f_y),
//!
//! with x the out-of-plane direction (horizontal, across the cable's vertical plane) and y the
//! in-plane one, so the section's natural frequencies and damping ratios are those of the mode
//! (the model's omega = sqrt(k_x / (m + m_r))). Projected on a string mode psi(s), every term of
//! the linearised equations (inertia, stiffness, damping, the quasi-steady loads, the rivulet's
//! own equation with phi(s) = psi(s) phi_q) carries the same factor integral psi^2 ds when wind and
//! rivulet act uniformly along the whole cable, so the modal equations are the section's per unit
//! length: the strip approximation stated in docs/assess.md.
//!
//! **Wind (the independence principle).** For a cable rising at theta from the horizontal and a
//! horizontal wind U at yaw beta from the cable's vertical plane, the 2-D section sees the normal
//! component U_N = U sqrt(1 - cos^2(theta) cos^2(beta)) (Phi, with cos Phi = cos theta cos beta,
//! is the cable-wind angle). In the section plane that component makes the angle
//! epsilon = atan2(sin(theta) cos(beta), sin(beta)) with the section's horizontal; the paper's
//! section assumes epsilon = 0 (exact for beta = 90 degrees). The normal component g cos(theta)
//! of gravity acts on the rivulet. Both are approximations, reported with every result.

use std::f64::consts::{PI, TAU};

use cable_linear::CableParams;
use serde::{Deserialize, Serialize};

use crate::error::{CableField as Field, StayCableError};

/// Standard gravity, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Where the cable's frequencies come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Frequencies {
    /// From the tension T (N): taut string in both planes, with Irvine's sag correction of the
    /// symmetric in-plane modes when the axial stiffness EA (N) is given.
    Tension {
        /// T, N.
        tension: f64,
        /// EA, N (none: no sag correction).
        axial_stiffness: Option<f64>,
    },
    /// A measured fundamental f_1 (Hz): f_n = n f_1 in both planes.
    Fundamental {
        /// f_1, Hz.
        frequency: f64,
    },
    /// Measured frequencies of the assessed modes, one per mode and plane (Hz), in the order of
    /// [`Cable::modes`].
    Measured {
        /// Out-of-plane frequencies, Hz.
        out_of_plane: Vec<f64>,
        /// In-plane frequencies, Hz.
        in_plane: Vec<f64>,
    },
}

/// Damping ratios (fraction of critical): structural in the two planes, and the rivulet's.
///
/// The rivulet's friction c_phi of eq. (26) enters the section through its dimensionless form
/// zeta_phi = c_phi / (2 m_r R omega_x), omega_x the mode's out-of-plane circular frequency, so
/// that every cable and mode gets the same relative rivulet damping unless told otherwise. The
/// default is the paper's light case, c_phi = 0.01 N s/m on m_r = 0.254 kg/m, R = 0.09 m,
/// omega = 4.8417 rad/s ([`paper_rivulet_damping_ratio`], 0.0452); nothing measured supports it
/// for another cable, and the assessment reports the value used.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Damping {
    /// Out-of-plane ratio zeta_x.
    pub out_of_plane: f64,
    /// In-plane ratio zeta_y.
    pub in_plane: f64,
    /// The rivulet's ratio zeta_phi = c_phi / (2 m_r R omega_x).
    pub rivulet: f64,
}

/// zeta_phi = c_phi / (2 m_r R omega) of the paper's lightly damped section
/// ([`CableParams::light`]), the default rivulet damping of a real cable.
pub fn paper_rivulet_damping_ratio() -> f64 {
    let paper = CableParams::light();
    paper.damping_rivulet / (2.0 * paper.rivulet_mass * paper.radius() * paper.omega())
}

impl Damping {
    /// The same structural ratio in both planes, the paper's rivulet ratio.
    pub fn both(ratio: f64) -> Self {
        Self {
            out_of_plane: ratio,
            in_plane: ratio,
            rivulet: paper_rivulet_damping_ratio(),
        }
    }

    /// The ratio of a logarithmic decrement delta: zeta = delta / sqrt(4 pi^2 + delta^2).
    pub fn ratio_of_log_decrement(decrement: f64) -> f64 {
        decrement / (4.0 * PI * PI + decrement * decrement).sqrt()
    }
}

/// One stay cable, SI units (angles in radians).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cable {
    /// A name for the tables.
    pub name: String,
    /// Outer diameter D, m.
    pub diameter: f64,
    /// Mass per unit length m, kg/m.
    pub mass: f64,
    /// Chord length L, m.
    pub length: f64,
    /// Inclination theta above the horizontal, radians (0 to pi/2).
    pub inclination: f64,
    /// Yaw beta of the wind from the cable's vertical plane, radians (0 to pi/2: beta = pi/2 is a
    /// wind across the cable plane).
    pub wind_yaw: f64,
    /// Frequencies.
    pub frequencies: Frequencies,
    /// Inherent structural damping.
    pub damping: Damping,
    /// Where the rivulet comes from: an assumed mass, or the rain.
    pub rivulet: RivuletInput,
    /// The mode numbers to assess (1 = fundamental).
    pub modes: Vec<u32>,
}

/// The rivulet of a cable: assumed, or formed by the rain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum RivuletInput {
    /// An assumed rivulet mass m_r, kg/m, at the equilibrium angle of the scenario's phi0 rule
    /// (the paper's approach).
    Mass(f64),
    /// Rain of this intensity: the water film of crate `film` forms the rivulet at the section
    /// `station` along the cable, and phi0 and m_r at each normal wind speed are those of the
    /// film's upper rivulet (docs/film.md; the film rule of [`crate::assess`]).
    Rain {
        /// Rain intensity, mm/h.
        intensity_mm_per_hour: f64,
        /// Arc length from the upper anchorage to the section, m (0 to L).
        station: f64,
    },
}

impl RivuletInput {
    /// Rain of `intensity_mm_per_hour` at mid-length of a cable of length `length` (m).
    pub fn rain_at_mid_length(intensity_mm_per_hour: f64, length: f64) -> Self {
        Self::Rain {
            intensity_mm_per_hour,
            station: 0.5 * length,
        }
    }

    /// The assumed mass, kg/m; `None` for rain.
    pub fn assumed_mass(&self) -> Option<f64> {
        match *self {
            Self::Mass(m) => Some(m),
            Self::Rain { .. } => None,
        }
    }
}

/// The wind a section sees, and the angles behind it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NormalWind {
    /// U_N / U.
    pub speed_ratio: f64,
    /// The cable-wind angle Phi, radians (cos Phi = cos theta cos beta).
    pub cable_wind_angle: f64,
    /// epsilon: the angle of the normal wind from the section's horizontal, radians.
    pub elevation_in_section: f64,
}

/// One mode of the cable as the section model sees it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeSection {
    /// The mode number n.
    pub mode: u32,
    /// Out-of-plane frequency f_x, Hz.
    pub frequency_out_of_plane: f64,
    /// In-plane frequency f_y, Hz.
    pub frequency_in_plane: f64,
    /// The section parameters (air density and gravity as given to [`Cable::mode_sections`]).
    pub section: CableParams,
}

impl Cable {
    /// Check every field; the error names the field and the value.
    ///
    /// # Errors
    /// [`StayCableError::InvalidCable`] for the first bad field.
    pub fn validate(&self) -> Result<(), StayCableError> {
        let bad = |field: Field, value: f64, requirement: &'static str| {
            Err(StayCableError::InvalidCable {
                cable: self.name.clone(),
                field,
                value,
                requirement,
            })
        };
        let positive = [
            (Field::Diameter, self.diameter),
            (Field::Mass, self.mass),
            (Field::Length, self.length),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return bad(field, value, "finite and > 0");
            }
        }
        let quarter = 0.5 * PI;
        if !(self.inclination.is_finite() && (0.0..=quarter).contains(&self.inclination)) {
            // angles are refused in the degrees their fields are named in
            return bad(
                Field::Inclination,
                self.inclination.to_degrees(),
                "0 to 90 degrees",
            );
        }
        if !(self.wind_yaw.is_finite() && (0.0..=quarter).contains(&self.wind_yaw)) {
            return bad(
                Field::WindYaw,
                self.wind_yaw.to_degrees(),
                "0 to 90 degrees",
            );
        }
        for (field, value) in [
            (Field::DampingOutOfPlane, self.damping.out_of_plane),
            (Field::DampingInPlane, self.damping.in_plane),
            (Field::DampingRivulet, self.damping.rivulet),
        ] {
            if !(value.is_finite() && (0.0..1.0).contains(&value)) {
                return bad(field, value, "a ratio of critical in [0, 1)");
            }
        }
        match self.rivulet {
            RivuletInput::Mass(m) if !(m.is_finite() && m > 0.0) => {
                return bad(Field::RivuletMass, m, "finite and > 0");
            }
            RivuletInput::Mass(_) => {}
            RivuletInput::Rain {
                intensity_mm_per_hour,
                station,
            } => {
                if !(intensity_mm_per_hour.is_finite() && intensity_mm_per_hour > 0.0) {
                    return bad(
                        Field::RainIntensity,
                        intensity_mm_per_hour,
                        "finite and > 0",
                    );
                }
                if !(station.is_finite() && (0.0..=self.length).contains(&station)) {
                    return bad(Field::RainStation, station, "from 0 to the cable's length");
                }
                if !(self.inclination > 0.0 && self.inclination < quarter) {
                    return bad(
                        Field::Inclination,
                        self.inclination.to_degrees(),
                        "between 0 and 90 degrees, exclusive, for the rain's drainage film",
                    );
                }
            }
        }
        if self.modes.is_empty() {
            return bad(Field::Modes, 0.0, "at least one mode");
        }
        if let Some(&zero) = self.modes.iter().find(|&&n| n == 0) {
            return bad(Field::Modes, f64::from(zero), "mode numbers from 1");
        }
        match &self.frequencies {
            Frequencies::Tension {
                tension,
                axial_stiffness,
            } => {
                if !(tension.is_finite() && *tension > 0.0) {
                    return bad(Field::Tension, *tension, "finite and > 0");
                }
                if let Some(ea) = axial_stiffness
                    && !(ea.is_finite() && *ea > 0.0)
                {
                    return bad(Field::AxialStiffness, *ea, "finite and > 0");
                }
            }
            Frequencies::Fundamental { frequency } => {
                if !(frequency.is_finite() && *frequency > 0.0) {
                    return bad(Field::Frequency, *frequency, "finite and > 0");
                }
            }
            Frequencies::Measured {
                out_of_plane,
                in_plane,
            } => {
                for list in [out_of_plane, in_plane] {
                    if list.len() != self.modes.len() {
                        return bad(
                            Field::Frequency,
                            list.len() as f64,
                            "one measured frequency per assessed mode and plane",
                        );
                    }
                    if let Some(&f) = list.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
                        return bad(Field::Frequency, f, "finite and > 0");
                    }
                }
            }
        }
        Ok(())
    }

    /// The tension T, N: given, or implied by a measured fundamental (T = 4 m L^2 f_1^2), or by
    /// the lowest measured out-of-plane frequency (T = 4 m L^2 (f_n / n)^2).
    pub fn tension(&self) -> f64 {
        let taut = |f1: f64| 4.0 * self.mass * self.length * self.length * f1 * f1;
        match &self.frequencies {
            Frequencies::Tension { tension, .. } => *tension,
            Frequencies::Fundamental { frequency } => taut(*frequency),
            Frequencies::Measured { out_of_plane, .. } => {
                let n = f64::from(self.modes.first().copied().unwrap_or(1));
                taut(out_of_plane.first().copied().unwrap_or(f64::NAN) / n)
            }
        }
    }

    /// Irvine's lambda^2 with gravity `gravity`; `None` without an axial stiffness.
    pub fn irvine_parameter(&self, gravity: f64) -> Option<f64> {
        match &self.frequencies {
            Frequencies::Tension {
                tension,
                axial_stiffness: Some(ea),
            } => {
                let weight_span = self.mass * gravity * self.inclination.cos() * self.length;
                Some(weight_span * weight_span * ea / tension.powi(3))
            }
            _ => None,
        }
    }

    /// The wind component a section sees, as a fraction of U, and its angles.
    pub fn normal_wind(&self) -> NormalWind {
        let (theta, beta) = (self.inclination, self.wind_yaw);
        let axial = theta.cos() * beta.cos();
        NormalWind {
            speed_ratio: (1.0 - axial * axial).max(0.0).sqrt(),
            cable_wind_angle: axial.clamp(-1.0, 1.0).acos(),
            elevation_in_section: (theta.sin() * beta.cos()).atan2(beta.sin()),
        }
    }

    /// The frequencies (out-of-plane, in-plane) of mode `n`, Hz, and where the measured ones
    /// stand in the list (`index`).
    pub(crate) fn mode_frequencies(&self, index: usize, n: u32, gravity: f64) -> (f64, f64) {
        let nf = f64::from(n);
        match &self.frequencies {
            Frequencies::Measured {
                out_of_plane,
                in_plane,
            } => (out_of_plane[index], in_plane[index]),
            Frequencies::Fundamental { frequency } => (nf * frequency, nf * frequency),
            Frequencies::Tension { tension, .. } => {
                let wave_speed = (tension / self.mass).sqrt();
                let taut = nf * wave_speed / (2.0 * self.length);
                let in_plane = match self.irvine_parameter(gravity) {
                    Some(lambda2) if n % 2 == 1 => {
                        let w = irvine_symmetric_root(lambda2, n);
                        w * wave_speed / (TAU * self.length)
                    }
                    _ => taut,
                };
                (taut, in_plane)
            }
        }
    }

    /// The section of the assessed mode `mode` as [`Cable::mode_sections`] builds it; `None` if
    /// the cable does not assess that mode.
    ///
    /// # Errors
    /// As [`Cable::mode_sections`].
    pub fn mode_section(
        &self,
        mode: u32,
        air_density: f64,
        gravity: f64,
    ) -> Result<Option<ModeSection>, StayCableError> {
        Ok(self
            .mode_sections(air_density, gravity)?
            .into_iter()
            .find(|s| s.mode == mode))
    }

    /// The section of every assessed mode, for air density `air_density` (kg/m^3) and gravity
    /// `gravity` (m/s^2; the section gets its normal component g cos theta), with the cable's
    /// own damping.
    ///
    /// # Errors
    /// A field [`Cable::validate`] refuses, or a section the linear model refuses.
    pub fn mode_sections(
        &self,
        air_density: f64,
        gravity: f64,
    ) -> Result<Vec<ModeSection>, StayCableError> {
        self.validate()?;
        self.modes
            .iter()
            .enumerate()
            .map(|(index, &mode)| {
                let (fx, fy) = self.mode_frequencies(index, mode, gravity);
                let section = self.section(
                    fx,
                    fy,
                    self.damping,
                    air_density,
                    gravity,
                    self.nominal_rivulet_mass()?,
                )?;
                Ok(ModeSection {
                    mode,
                    frequency_out_of_plane: fx,
                    frequency_in_plane: fy,
                    section,
                })
            })
            .collect()
    }

    /// The rivulet mass of the mode sections, kg/m: the assumed one, or for rain the water the
    /// rain supplies to the section (all of the film's water, rho_w pi D h: the most any
    /// rivulet can hold; each speed's analysis replaces it by the film's upper rivulet).
    ///
    /// # Errors
    /// [`StayCableError::Film`] for a rain the supply refuses.
    pub fn nominal_rivulet_mass(&self) -> Result<f64, StayCableError> {
        match self.rivulet {
            RivuletInput::Mass(mass) => Ok(mass),
            RivuletInput::Rain { .. } => Ok(self
                .rain_supply()?
                .map_or(f64::NAN, |(_, supply)| supply.water_per_length)),
        }
    }

    /// The water film of the cable's section, water at 20 degrees C (`film::FilmParams`): its
    /// radius D/2 and the in-plane gravity g cos(theta) (standard gravity).
    pub fn film_section(&self) -> film::FilmParams {
        film::FilmParams::on_cable(0.5 * self.diameter, self.inclination)
    }

    /// For a rivulet formed by rain: the rain on the cable and the drainage film it supplies at
    /// the station (`film::supply`); `None` for an assumed mass.
    ///
    /// # Errors
    /// [`StayCableError::Film`] for an intensity, station or inclination the supply refuses.
    pub fn rain_supply(
        &self,
    ) -> Result<Option<(film::RainSupply, film::FilmSupply)>, StayCableError> {
        let RivuletInput::Rain {
            intensity_mm_per_hour,
            station,
        } = self.rivulet
        else {
            return Ok(None);
        };
        let rain = film::RainSupply::new(intensity_mm_per_hour, self.inclination, station)?;
        let supply = rain.film(&self.film_section())?;
        Ok(Some((rain, supply)))
    }

    /// The section model of frequencies (f_x, f_y) Hz with damping `damping` and a rivulet of
    /// `rivulet_mass` kg/m.
    ///
    /// # Errors
    /// [`StayCableError::CableSection`] if the section model refuses the result.
    pub fn section(
        &self,
        frequency_out_of_plane: f64,
        frequency_in_plane: f64,
        damping: Damping,
        air_density: f64,
        gravity: f64,
        rivulet_mass: f64,
    ) -> Result<CableParams, StayCableError> {
        let total = self.mass + rivulet_mass;
        let (wx, wy) = (TAU * frequency_out_of_plane, TAU * frequency_in_plane);
        // Every field is set from this cable (CableParams is non-exhaustive, so it is built from
        // a preset whose every value is then replaced; the equivalent-cable test checks each).
        let section = CableParams::light()
            .with_diameter(self.diameter)
            .with_mass(self.mass)
            .with_rivulet_mass(rivulet_mass)
            .with_air_density(air_density)
            .with_gravity(gravity * self.inclination.cos())
            .with_stiffness_x(total * wx * wx)
            .with_frequency_ratio(frequency_in_plane / frequency_out_of_plane)
            .with_damping_x(2.0 * total * damping.out_of_plane * wx)
            .with_damping_y(2.0 * total * damping.in_plane * wy)
            .with_damping_rivulet(2.0 * damping.rivulet * rivulet_mass * 0.5 * self.diameter * wx)
            .with_omega_override(None);
        section
            .validate()
            .map_err(|source| StayCableError::CableSection {
                cable: self.name.clone(),
                source,
            })?;
        Ok(section)
    }
}

/// The root w of Irvine's equation tan(w/2) = w/2 - (4 / lambda^2) (w/2)^3 for the symmetric
/// in-plane mode `n` (odd): on the branch of tan between x = n pi / 2 and n pi / 2 + pi
/// (x = w / 2), where h(x) = sin x - cos x (x - 4 x^3 / lambda^2) changes sign once.
pub(crate) fn irvine_symmetric_root(lambda2: f64, n: u32) -> f64 {
    let c = 4.0 / lambda2;
    let h = |x: f64| x.sin() - x.cos() * (x - c * x * x * x);
    let (mut lo, mut hi) = (0.5 * PI * f64::from(n), 0.5 * PI * f64::from(n) + PI);
    let mut h_lo = h(lo);
    // bisection to the last bit: h is smooth and the bracket holds one sign change
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let h_mid = h(mid);
        if (h_mid > 0.0) == (h_lo > 0.0) {
            lo = mid;
            h_lo = h_mid;
        } else {
            hi = mid;
        }
    }
    lo + hi
}
