//! The conformal map of eq. (41) from the circle |z| = R to the cable section with a rivulet.
//!
//!   f(z) = z + a h_r R^2 e^{2i(pi - phi)} / (z - b R e^{i(pi - phi)}),   a = 0.25, b = 0.75.
//!
//! phi is the rivulet angle, clockwise from the upwind direction (wind along +x): the rivulet sits
//! in the direction e^{i(pi - phi)}, where f(R e^{i(pi-phi)}) = R (1 + a h_r/(1 - b)) e^{i(pi-phi)},
//! a bump of height h_r R for a = 1 - b. f has a pole at p = b R e^{i(pi-phi)} and f' vanishes at
//! p +- sqrt(a h_r) R e^{i(pi-phi)}; both lie inside the circle (Fig. 17) exactly when
//! b + sqrt(a h_r) < 1, which [`RivuletMap::new`] checks. h_r = 0 is the plain cylinder, f = z.
//!
//! Writing c = a h_r R^2 e^{2i(pi-phi)}: f = z + c/(z - p), f' = 1 - c/(z - p)^2,
//! f'' = 2c/(z - p)^3; f(z) = w is the quadratic (z - p)(z - w) + c = 0 ([`RivuletMap::inverse`]).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Result, VortexError, positive};

/// The rivulet's angle in the paper's convention: phi, clockwise from the upwind direction
/// (phi = 0 at the front stagnation point of a wind along +x, 90 degrees at the top).
///
/// The complex plane of the vortex method measures angles counter-clockwise from +x; the
/// conversions between the two live here and nowhere else.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RivuletAngle(pub f64);

impl RivuletAngle {
    /// The polar angle of the rivulet's direction in the complex plane, pi - phi (radians).
    pub fn polar(self) -> f64 {
        std::f64::consts::PI - self.0
    }

    /// The rivulet angle relative to a wind `wind` (its complex velocity, any direction):
    /// clockwise from that wind's upwind direction, wrapped to (-pi, pi].
    pub fn relative_to(self, wind: Complex64) -> f64 {
        let upwind = wind.arg() + std::f64::consts::PI;
        crate::separation::wrap(upwind - self.polar())
    }
}

/// The map f of eq. (41).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RivuletMap {
    radius: f64,
    relative_height: f64,
    rivulet_angle: f64,
    a: f64,
    b: f64,
    c: Complex64,
    pole: Complex64,
}

impl RivuletMap {
    /// The paper's map: a = 0.25, b = 0.75.
    ///
    /// # Errors
    /// [`VortexError::InvalidParameter`] for R <= 0, h_r < 0 or non-finite values;
    /// [`VortexError::InvalidMap`] when the pole or a zero of f' is not inside the circle.
    pub fn new(radius: f64, relative_height: f64, rivulet_angle: f64) -> Result<Self> {
        Self::with_shape(radius, relative_height, rivulet_angle, 0.25, 0.75)
    }

    /// A map with chosen shape parameters a, b.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_shape(
        radius: f64,
        relative_height: f64,
        rivulet_angle: f64,
        a: f64,
        b: f64,
    ) -> Result<Self> {
        positive("R (radius)", radius)?;
        if !(relative_height.is_finite() && relative_height >= 0.0) {
            return Err(VortexError::InvalidParameter {
                name: "h_r (relative_height)",
                value: relative_height,
                requirement: "finite and >= 0",
            });
        }
        if !rivulet_angle.is_finite() {
            return Err(VortexError::InvalidParameter {
                name: "phi (rivulet_angle)",
                value: rivulet_angle,
                requirement: "finite",
            });
        }
        positive("a", a)?;
        if !(b.is_finite() && b >= 0.0) {
            return Err(VortexError::InvalidParameter {
                name: "b",
                value: b,
                requirement: "finite and >= 0",
            });
        }
        let invalid = |what, radius_ratio| VortexError::InvalidMap {
            relative_height,
            a,
            b,
            what,
            radius_ratio,
        };
        if relative_height > 0.0 {
            if b >= 1.0 {
                return Err(invalid("the pole of f", b));
            }
            let zero = b + (a * relative_height).sqrt();
            if zero >= 1.0 {
                return Err(invalid("a zero of f'", zero));
            }
        }
        let direction = Complex64::from_polar(1.0, RivuletAngle(rivulet_angle).polar());
        Ok(Self {
            radius,
            relative_height,
            rivulet_angle,
            a,
            b,
            c: direction * direction * (a * relative_height * radius * radius),
            pole: direction * (b * radius),
        })
    }

    /// The same map with another rivulet angle.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn rotated(&self, rivulet_angle: f64) -> Result<Self> {
        Self::with_shape(
            self.radius,
            self.relative_height,
            rivulet_angle,
            self.a,
            self.b,
        )
    }

    /// R, m.
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// h_r.
    pub fn relative_height(&self) -> f64 {
        self.relative_height
    }
    /// phi, radians.
    pub fn rivulet_angle(&self) -> f64 {
        self.rivulet_angle
    }
    /// c = a h_r R^2 e^{2i(pi - phi)}.
    pub fn strength(&self) -> Complex64 {
        self.c
    }
    /// The pole p = b R e^{i(pi - phi)}.
    pub fn pole(&self) -> Complex64 {
        self.pole
    }

    /// f(z).
    pub fn f(&self, z: Complex64) -> Complex64 {
        if self.relative_height == 0.0 {
            z
        } else {
            z + self.c / (z - self.pole)
        }
    }

    /// f'(z).
    pub fn df(&self, z: Complex64) -> Complex64 {
        if self.relative_height == 0.0 {
            Complex64::new(1.0, 0.0)
        } else {
            let d = z - self.pole;
            Complex64::new(1.0, 0.0) - self.c / (d * d)
        }
    }

    /// f''(z) = 2 c / (z - p)^3.
    pub fn d2f(&self, z: Complex64) -> Complex64 {
        if self.relative_height == 0.0 {
            Complex64::new(0.0, 0.0)
        } else {
            let d = z - self.pole;
            2.0 * self.c / (d * d * d)
        }
    }

    /// The circle-plane point z with f(z) = `w` outside the circle (|z| >= R): the root of
    /// (z - p)(z - w) + c = 0 of larger modulus (the other lies inside, near the pole, for any
    /// w outside the body). For h_r = 0, w itself.
    pub fn inverse(&self, w: Complex64) -> Complex64 {
        if self.relative_height == 0.0 {
            return w;
        }
        // z^2 - (p + w) z + (p w + c) = 0
        let sum = self.pole + w;
        let root = (sum * sum - 4.0 * (self.pole * w + self.c)).sqrt();
        let (a, b) = (0.5 * (sum + root), 0.5 * (sum - root));
        if a.norm() >= b.norm() { a } else { b }
    }

    /// The zeros of f' (none for h_r = 0).
    pub fn critical_points(&self) -> Vec<Complex64> {
        if self.relative_height == 0.0 {
            return Vec::new();
        }
        let s = self.c.sqrt();
        vec![self.pole + s, self.pole - s]
    }

    /// The body contour f(C) at `n` points, counter-clockwise from angle 0 (for plotting).
    pub fn contour(&self, n: usize) -> Vec<Complex64> {
        (0..n)
            .map(|k| {
                let theta = std::f64::consts::TAU * k as f64 / n as f64;
                self.f(Complex64::from_polar(self.radius, theta))
            })
            .collect()
    }
}
