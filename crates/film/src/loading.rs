//! The air's load on the film's surface: the pressure gradient dp_a/dtheta and the wall shear
//! tau_a, as functions of the angle theta (the rivulet angle of the linear model: from the
//! windward stagnation point, clockwise seen with the wind blowing to the right, so theta in
//! (0, pi) is the upper side).
//!
//! tau_a > 0 pushes water towards increasing theta: with the wind from the left it is positive on
//! the upper side and negative on the lower side up to separation.

/// The air's load at the film surface.
pub trait AirLoading {
    /// dp_a/dtheta at `theta` (rad), Pa/rad.
    fn pressure_gradient(&self, theta: f64) -> f64;
    /// Wall shear tau_a at `theta`, Pa, positive towards increasing theta.
    fn wall_shear(&self, theta: f64) -> f64;
}

/// No wind: the film under gravity and surface tension alone.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StillAir;

impl AirLoading for StillAir {
    fn pressure_gradient(&self, _theta: f64) -> f64 {
        0.0
    }
    fn wall_shear(&self, _theta: f64) -> f64 {
        0.0
    }
}

/// The potential flow round the circle, p_a = p_inf + 1/2 rho_a U^2 (1 - 4 sin^2 theta), so
/// dp_a/dtheta = -2 rho_a U^2 sin(2 theta); no shear (`wall_shear` is a separate
/// `UniformShear` in the tests). Symmetric fore and aft: it has no separation and no wake, so it
/// tests the solver, not the physics of a rivulet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PotentialFlow {
    /// Air density, kg/m^3.
    pub air_density: f64,
    /// Wind speed, m/s.
    pub wind_speed: f64,
}

impl AirLoading for PotentialFlow {
    fn pressure_gradient(&self, theta: f64) -> f64 {
        -2.0 * self.air_density * self.wind_speed.powi(2) * (2.0 * theta).sin()
    }
    fn wall_shear(&self, _theta: f64) -> f64 {
        0.0
    }
}

/// A shear antisymmetric about the wind axis, tau_a = tau_0 sin(theta): towards the rear on both
/// sides, largest at the top and bottom (a smooth stand-in for a boundary layer, for tests).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineShear {
    /// Amplitude tau_0, Pa.
    pub amplitude: f64,
}

impl AirLoading for SineShear {
    fn pressure_gradient(&self, _theta: f64) -> f64 {
        0.0
    }
    fn wall_shear(&self, theta: f64) -> f64 {
        self.amplitude * theta.sin()
    }
}

/// Two loadings together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combined<A, B>(pub A, pub B);

impl<A: AirLoading, B: AirLoading> AirLoading for Combined<A, B> {
    fn pressure_gradient(&self, theta: f64) -> f64 {
        self.0.pressure_gradient(theta) + self.1.pressure_gradient(theta)
    }
    fn wall_shear(&self, theta: f64) -> f64 {
        self.0.wall_shear(theta) + self.1.wall_shear(theta)
    }
}

/// A loading reflected about the vertical through the axis (x -> -x, theta -> pi - theta): the
/// same flow with the wind from the other side. Gravity is unchanged by this reflection, so the
/// film under the mirrored loading is the mirror image of the film under the original one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mirrored<A>(pub A);

impl<A: AirLoading> AirLoading for Mirrored<A> {
    fn pressure_gradient(&self, theta: f64) -> f64 {
        // p'(theta) = p(pi - theta): the gradient changes sign
        -self.0.pressure_gradient(std::f64::consts::PI - theta)
    }
    fn wall_shear(&self, theta: f64) -> f64 {
        -self.0.wall_shear(std::f64::consts::PI - theta)
    }
}

/// A loading turned round the section by `angle` (rad, in the direction of increasing theta):
/// the same flow arriving from a wind turned by `angle` clockwise, so that what stood at theta now
/// stands at theta + angle. On a moving section the relative wind is turned clockwise by beta
/// (eq. 18: positive when the section moves up, so the stagnation point moves up the windward
/// face): the load of the relative wind is `Rotated { loading, angle: beta }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotated<A> {
    /// The loading in its own wind.
    pub loading: A,
    /// The turn, rad.
    pub angle: f64,
}

impl<A: AirLoading> AirLoading for Rotated<A> {
    fn pressure_gradient(&self, theta: f64) -> f64 {
        self.loading.pressure_gradient(theta - self.angle)
    }
    fn wall_shear(&self, theta: f64) -> f64 {
        self.loading.wall_shear(theta - self.angle)
    }
}

/// A measured or computed pressure distribution as a loading: C_p at angles round the section
/// (the rivulet-angle convention, radians), fitted by a least-squares Fourier series of
/// `harmonics` terms, p_a = q C_p with the dynamic pressure q = 1/2 rho_a U^2, and an optional
/// wall shear given the same way (as c_f = tau_a / q, positive towards increasing theta).
///
/// The Fourier fit makes the pressure periodic and smooth, so its gradient, which drives the film,
/// is the fitted series' derivative rather than a difference of noisy samples; `harmonics`
/// limits how fine a feature of the data it follows (12 resolves features of about 15 degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct FourierLoading {
    dynamic_pressure: f64,
    pressure: FourierSeries,
    shear: Option<FourierSeries>,
}

/// a0 + sum_k (a_k cos k theta + b_k sin k theta).
#[derive(Debug, Clone, PartialEq)]
struct FourierSeries {
    mean: f64,
    cosines: Vec<f64>,
    sines: Vec<f64>,
}

impl FourierSeries {
    fn fit(angles: &[f64], values: &[f64], harmonics: usize) -> Option<Self> {
        let columns = 2 * harmonics + 1;
        if angles.len() != values.len() || angles.len() < columns {
            return None;
        }
        let a = nalgebra::DMatrix::from_fn(angles.len(), columns, |i, j| {
            let k = j.div_ceil(2) as f64;
            match j {
                0 => 1.0,
                _ if j % 2 == 1 => (k * angles[i]).cos(),
                _ => (k * angles[i]).sin(),
            }
        });
        let b = nalgebra::DVector::from_column_slice(values);
        let x = a.svd(true, true).solve(&b, 1e-12).ok()?;
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Self {
            mean: x[0],
            cosines: (0..harmonics).map(|k| x[2 * k + 1]).collect(),
            sines: (0..harmonics).map(|k| x[2 * k + 2]).collect(),
        })
    }

    fn value(&self, theta: f64) -> f64 {
        self.mean
            + self
                .cosines
                .iter()
                .zip(&self.sines)
                .enumerate()
                .map(|(k, (a, b))| {
                    let kt = (k + 1) as f64 * theta;
                    a * kt.cos() + b * kt.sin()
                })
                .sum::<f64>()
    }

    fn derivative(&self, theta: f64) -> f64 {
        self.cosines
            .iter()
            .zip(&self.sines)
            .enumerate()
            .map(|(k, (a, b))| {
                let n = (k + 1) as f64;
                n * (b * (n * theta).cos() - a * (n * theta).sin())
            })
            .sum()
    }
}

impl FourierLoading {
    /// Fit C_p (and c_f, if given) at `angles` (rad) for the dynamic pressure
    /// `dynamic_pressure` (Pa).
    ///
    /// # Errors
    /// [`crate::FilmError::ProfileLength`] when the tables' lengths differ or hold fewer than
    /// 2 harmonics + 1 points; [`crate::FilmError::InvalidProfileValue`] for a value or angle that
    /// is not finite; [`crate::FilmError::InvalidParameter`] for a dynamic pressure that is not
    /// finite and >= 0.
    pub fn fit(
        angles: &[f64],
        pressure_coefficient: &[f64],
        skin_friction: Option<&[f64]>,
        dynamic_pressure: f64,
        harmonics: usize,
    ) -> crate::Result<Self> {
        use crate::FilmError;
        if !(dynamic_pressure.is_finite() && dynamic_pressure >= 0.0) {
            return Err(FilmError::InvalidParameter {
                name: "dynamic pressure (Pa)",
                value: dynamic_pressure,
                expected: "finite and >= 0",
            });
        }
        let tables = [("angles (rad)", angles), ("C_p", pressure_coefficient)]
            .into_iter()
            .chain(skin_friction.map(|c| ("c_f", c)));
        for (what, values) in tables {
            if values.len() != angles.len() || values.len() < 2 * harmonics + 1 {
                return Err(FilmError::ProfileLength {
                    what,
                    expected: "one value per angle, and at least 2 harmonics + 1 of them",
                    found: values.len(),
                });
            }
            crate::error::require_finite(what, values)?;
        }
        let fit = |values: &[f64], what| {
            FourierSeries::fit(angles, values, harmonics).ok_or(FilmError::ProfileLength {
                what,
                expected: "angles that determine the Fourier series (spread round the circle)",
                found: values.len(),
            })
        };
        Ok(Self {
            dynamic_pressure,
            pressure: fit(pressure_coefficient, "C_p")?,
            shear: skin_friction.map(|c| fit(c, "c_f")).transpose()?,
        })
    }

    /// The fitted C_p at `theta`.
    pub fn pressure_coefficient(&self, theta: f64) -> f64 {
        self.pressure.value(theta)
    }
}

impl AirLoading for FourierLoading {
    fn pressure_gradient(&self, theta: f64) -> f64 {
        self.dynamic_pressure * self.pressure.derivative(theta)
    }
    fn wall_shear(&self, theta: f64) -> f64 {
        self.shear
            .as_ref()
            .map_or(0.0, |s| self.dynamic_pressure * s.value(theta))
    }
}
