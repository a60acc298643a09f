//! A viscous damper near an anchorage: the damping it adds to each mode of a taut cable, and the
//! damper that meets a damping requirement.
//!
//! **Exact (the string with a dashpot).** A taut string (tension T, mass m per unit length,
//! length L) with a dashpot of coefficient c (N s/m) at x_d from one end, u = phi(x) e^{i omega t}:
//! phi = A sin(k x) before the damper and B sin(k (L - x)) after it, k = omega sqrt(m / T);
//! continuity and the force jump T [phi'] = i omega c phi at x_d give the frequency equation
//!
//!   cot(k x_d) + cot(k (L - x_d)) + i eta = 0,   eta = c / sqrt(T m),
//!
//! solved by Newton's method continued in eta from k = n pi / L; the damping ratio is Im(omega) / |omega|.
//!
//! **Universal curve (used for design).** For x_d / L small, Krenk's asymptotic solution (S. Krenk,
//! "Vibrations of a taut cable with an external damper", J. Appl. Mech. 67 (2000) 772-776; the
//! same curve as Pacheco, Fujino and Sulekh, J. Struct. Eng. 119 (1993) 1961-1979, in another
//! parameter) is
//!
//!   zeta_n / (x_d / L) = kappa / (1 + kappa^2),   kappa = pi n (x_d / L) eta,
//!
//! so the largest damping a damper at x_d can add to mode n is (x_d / L) / 2, at the optimal
//! coefficient c_opt,n = sqrt(T m) / (pi n x_d / L). Bending stiffness, sag and the damper's own
//! stiffness and mass are left out.

use std::f64::consts::PI;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A taut string and the position of its damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DampedString {
    /// Tension T, N.
    pub tension: f64,
    /// Mass per unit length m, kg/m.
    pub mass: f64,
    /// Length L, m.
    pub length: f64,
    /// The damper's distance from the anchorage over the length, x_d / L (0 to 1/2).
    pub relative_position: f64,
}

impl DampedString {
    /// sqrt(T m), N s/m: the coefficient scale.
    pub fn impedance(&self) -> f64 {
        (self.tension * self.mass).sqrt()
    }

    /// Krenk's asymptotic damping ratio of mode `n` with coefficient `coefficient` (N s/m).
    pub fn asymptotic_damping(&self, n: u32, coefficient: f64) -> f64 {
        let kappa = PI * f64::from(n) * self.relative_position * coefficient / self.impedance();
        self.relative_position * kappa / (1.0 + kappa * kappa)
    }

    /// The coefficient that maximises the asymptotic damping of mode `n`, N s/m.
    pub fn optimal_coefficient(&self, n: u32) -> f64 {
        self.impedance() / (PI * f64::from(n) * self.relative_position)
    }

    /// The exact damping ratio of mode `n` with coefficient `coefficient` (N s/m), from the
    /// frequency equation by Newton's method, continued from the undamped root k = n pi / L in
    /// 64 steps of eta; `None` if Newton does not converge at some step.
    pub fn exact_damping(&self, n: u32, coefficient: f64) -> Option<f64> {
        let (l, a) = (self.length, self.relative_position * self.length);
        let target = coefficient / self.impedance();
        let cot = |x: Complex64| x.cos() / x.sin();
        let slope = |k: Complex64| {
            let (s1, s2) = ((k * a).sin(), (k * (l - a)).sin());
            -a / (s1 * s1) - (l - a) / (s2 * s2)
        };
        let continuation = 64;
        let mut k = Complex64::new(PI * f64::from(n) / l, 0.0);
        for step in 1..=continuation {
            let eta = target * f64::from(step) / f64::from(continuation);
            let residual = |k: Complex64| cot(k * a) + cot(k * (l - a)) + Complex64::new(0.0, eta);
            let mut converged = false;
            for _ in 0..50 {
                let update = residual(k) / slope(k);
                k -= update;
                if !(k.re.is_finite() && k.im.is_finite()) {
                    return None;
                }
                if update.norm() <= 1e-13 * k.norm() {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return None;
            }
        }
        // omega = k sqrt(T / m): e^{i omega t} decays when Im(omega) > 0
        Some(k.im / k.norm())
    }
}

/// A damper that meets a requirement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DamperDesign {
    /// The smallest x_d / L found whose best coefficient meets every requirement.
    pub relative_position: f64,
    /// That best coefficient, N s/m.
    pub coefficient: f64,
    /// The smallest margin zeta_own + zeta_damper - zeta_required over the modes at that design.
    pub margin: f64,
}

/// The largest relative damper position searched (a damper at mid-span is no longer "near an
/// anchorage", and the asymptotic curve no longer holds well beyond about 0.1).
pub const LARGEST_RELATIVE_POSITION: f64 = 0.5;

/// The smallest x_d / L (to `tolerance`) at which one damper, at its best coefficient, lifts every
/// mode of `requirements` (mode n, own damping ratio, required damping ratio) to its required
/// damping by the asymptotic curve; `None` if even x_d / L = 0.5 does not. The best coefficient at
/// each position maximises the smallest margin over the modes (golden-section search in log c
/// after a scan, since the margin of one mode is unimodal in log c).
pub fn smallest_damper(
    tension: f64,
    mass: f64,
    length: f64,
    requirements: &[(u32, f64, f64)],
    tolerance: f64,
) -> Option<DamperDesign> {
    let at = |relative_position: f64| {
        let string = DampedString {
            tension,
            mass,
            length,
            relative_position,
        };
        let margin = |log_c: f64| {
            requirements
                .iter()
                .map(|&(n, own, required)| {
                    own + string.asymptotic_damping(n, log_c.exp()) - required
                })
                .fold(f64::INFINITY, f64::min)
        };
        // the optima of the single modes span [c_opt(n_max), c_opt(n_min)]; scan a decade around
        let optima = requirements
            .iter()
            .map(|&(n, _, _)| string.optimal_coefficient(n).ln());
        let (lo, hi) = optima.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
            (lo.min(c), hi.max(c))
        });
        let (lo, hi) = (lo - 1.0, hi + 1.0);
        let scan = 64;
        let best_k = (0..=scan)
            .map(|k| lo + (hi - lo) * f64::from(k) / f64::from(scan))
            .map(|c| (c, margin(c)))
            .fold(
                (lo, f64::NEG_INFINITY),
                |best, x| {
                    if x.1 > best.1 { x } else { best }
                },
            );
        let width = (hi - lo) / f64::from(scan);
        let log_c = golden_section_max(&margin, best_k.0 - width, best_k.0 + width, 1e-10);
        DamperDesign {
            relative_position,
            coefficient: log_c.exp(),
            margin: margin(log_c),
        }
    };
    if requirements.is_empty() {
        return None;
    }
    let widest = at(LARGEST_RELATIVE_POSITION);
    if widest.margin < 0.0 {
        return None;
    }
    let (mut lo, mut hi) = (0.0, LARGEST_RELATIVE_POSITION);
    let mut best = widest;
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        let design = at(mid);
        if design.margin >= 0.0 {
            hi = mid;
            best = design;
        } else {
            lo = mid;
        }
    }
    Some(best)
}

/// The maximiser of a unimodal `f` on [a, b] to `tolerance`.
fn golden_section_max(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, tolerance: f64) -> f64 {
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    while (b - a).abs() > tolerance {
        if fc > fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - ratio * (b - a);
            fc = f(c);
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + ratio * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}
