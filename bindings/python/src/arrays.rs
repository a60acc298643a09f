//! Input arrays and thread pools: finite, non-empty, contiguous float64 in; a rayon pool of the
//! requested size for the computation (cached per size, so Dask tasks that each ask for one
//! thread do not build a pool per call).

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use numpy::PyReadonlyArray1;
use pyo3::prelude::*;

use crate::errors::{invalid, raise};

/// The values of a 1-D float64 array argument, checked finite and, unless `allow_empty`,
/// non-empty.
pub(crate) fn finite_values(
    name: &str,
    array: &PyReadonlyArray1<'_, f64>,
    allow_empty: bool,
) -> PyResult<Vec<f64>> {
    let values = array.as_array().to_vec();
    if values.is_empty() && !allow_empty {
        return Err(invalid(name, "an empty array", "at least one value"));
    }
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(raise(
            "InvalidParameterError",
            format!("{name}[{i}] = {v}: must be finite"),
            Some(i),
        ));
    }
    Ok(values)
}

/// Any array-like argument (a list, a pandas Series, an array of ints) as checked float64
/// values, through the package's own check (`stay_cable._arrays.axis`), so every path names
/// the argument the same way.
pub(crate) fn array_like(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let array = value
        .py()
        .import("stay_cable._arrays")?
        .getattr("axis")?
        .call1((name, value))?;
    let array: PyReadonlyArray1<'_, f64> = array.extract()?;
    finite_values(name, &array, false)
}

type Pools = Mutex<HashMap<usize, Arc<rayon::ThreadPool>>>;

fn pools() -> &'static Pools {
    static POOLS: std::sync::OnceLock<Pools> = std::sync::OnceLock::new();
    POOLS.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Run `work` with the GIL released, on `threads` rayon threads (the global pool, one thread
/// per core, when `None`).
pub(crate) fn compute<T: Send>(
    py: Python<'_>,
    threads: Option<usize>,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    let Some(threads) = threads else {
        return Ok(py.detach(work));
    };
    if threads == 0 {
        return Err(invalid("threads", 0, "at least 1 (or None for every core)"));
    }
    let pool = {
        let mut pools = pools()
            .lock()
            .map_err(|_| invalid("threads", threads, "a pool not poisoned by a panic"))?;
        match pools.get(&threads) {
            Some(pool) => Arc::clone(pool),
            None => {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .map(Arc::new)
                    .map_err(|e| {
                        invalid("threads", threads, &format!("a pool rayon can build ({e})"))
                    })?;
                pools.insert(threads, Arc::clone(&pool));
                pool
            }
        }
    };
    Ok(py.detach(|| pool.install(work)))
}
