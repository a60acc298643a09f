//! All roots of a continuous scalar function in an interval: a uniform scan for sign changes,
//! each bracket refined by Brent's method (the `roots` crate).
//!
//! Used for the frictionless rivulet equilibrium (a root in phi0 of
//! m_r g cos phi0 + rho_a D U^2 C_m(phi0)) and, in `cable-linear`, for the stability boundaries
//! Lambda(U) = 0. A scan cannot see a pair of roots closer than one scan step; callers choose the
//! number of samples with that in mind.

/// Tuning of [`find_roots`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootScanParams {
    /// Number of uniform sub-intervals scanned for sign changes.
    pub samples: usize,
    /// Absolute tolerance on the root (and on |f| at the root) handed to Brent's method.
    pub tolerance: f64,
    /// Iteration limit of Brent's method.
    pub max_iterations: usize,
}

impl Default for RootScanParams {
    fn default() -> Self {
        Self {
            samples: 400,
            tolerance: 1e-12,
            max_iterations: 200,
        }
    }
}

/// Every root of `f` on `[lo, hi]` found by the scan, in increasing order.
///
/// A sample where `f` is exactly zero counts as a root. Errors of `f` are passed through; a
/// bracket Brent cannot refine (which needs a discontinuity) reports the bracket's midpoint.
///
/// # Errors
/// The first error returned by `f`.
pub fn find_roots<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    params: RootScanParams,
) -> Result<Vec<f64>, E> {
    scan(&mut f, lo, hi, params, None)
}

/// The points [`find_roots`] samples on `[lo, hi]`: `params.samples + 1` of them, `lo` first.
pub fn scan_points(lo: f64, hi: f64, params: RootScanParams) -> impl Iterator<Item = f64> {
    let n = params.samples.max(1);
    (0..=n).map(move |i| x_at(lo, hi, n, i))
}

/// [`find_roots`] with the scan's values given: `samples[i]` is f at the i-th point of
/// [`scan_points`] (for a function whose samples are cheap to get another way); `f` is called
/// only to refine the brackets. With the wrong number of samples, `f` does the scan too.
///
/// # Errors
/// The first error returned by `f`.
pub fn find_roots_from_samples<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    params: RootScanParams,
    samples: &[f64],
) -> Result<Vec<f64>, E> {
    let given = (samples.len() == params.samples.max(1) + 1).then_some(samples);
    scan(&mut f, lo, hi, params, given)
}

fn x_at(lo: f64, hi: f64, n: usize, i: usize) -> f64 {
    lo + (hi - lo) * i as f64 / n as f64
}

fn scan<E>(
    f: &mut impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    params: RootScanParams,
    samples: Option<&[f64]>,
) -> Result<Vec<f64>, E> {
    let n = params.samples.max(1);
    let value = |f: &mut dyn FnMut(f64) -> Result<f64, E>, i: usize, x: f64| match samples {
        Some(s) => Ok(s[i]),
        None => f(x),
    };
    let mut roots = Vec::new();
    let mut x_prev = lo;
    let mut f_prev = value(f, 0, lo)?;
    if f_prev == 0.0 {
        roots.push(lo);
    }
    for i in 1..=n {
        let x = x_at(lo, hi, n, i);
        let fx = value(f, i, x)?;
        if fx == 0.0 {
            roots.push(x);
        } else if f_prev != 0.0 && (f_prev < 0.0) != (fx < 0.0) {
            roots.push(refine(f, x_prev, x, params)?);
        }
        x_prev = x;
        f_prev = fx;
    }
    Ok(roots)
}

/// Brent's method on a bracket with a sign change.
fn refine<E>(
    f: &mut impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    params: RootScanParams,
) -> Result<f64, E> {
    let mut first_error = None;
    let mut g = |x: f64| match f(x) {
        Ok(v) => v,
        Err(e) => {
            first_error.get_or_insert(e);
            f64::NAN
        }
    };
    let mut convergency = roots::SimpleConvergency {
        eps: params.tolerance,
        max_iter: params.max_iterations,
    };
    let root = roots::find_root_brent(a, b, &mut g, &mut convergency);
    if let Some(e) = first_error {
        return Err(e);
    }
    Ok(root.unwrap_or(0.5 * (a + b)))
}
