//! Grids of the experiments: evenly spaced values and the paper's ranges.

/// The paper's wind-speed range (Section 3), m/s.
pub const PAPER_SPEED_RANGE: (f64, f64) = (9.0, 16.0);

/// The wind-speed window of the maps, m/s: the paper's range widened on both sides so that both
/// edges of every stability band show (the rivulet equilibrium of the default set exists from
/// about 8.4 m/s). Claims are still judged on [`PAPER_SPEED_RANGE`].
pub const MAP_SPEED_RANGE: (f64, f64) = (6.0, 18.0);

/// `n` evenly spaced values from `lo` to `hi`, both included (`lo` alone when `n` is 1).
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

/// Values from `first` in steps of `step`, `count` of them (`first + step k`).
pub fn stepped(first: f64, step: f64, count: usize) -> Vec<f64> {
    (0..count).map(|k| first + step * k as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linspace_includes_both_ends_and_is_even() {
        let v = linspace(9.0, 16.0, 8);
        assert_eq!(v.len(), 8);
        assert!((v[0] - 9.0).abs() < 1e-15 && (v[7] - 16.0).abs() < 1e-15);
        assert!(v.windows(2).all(|w| (w[1] - w[0] - 1.0).abs() < 1e-12));
        assert_eq!(linspace(1.0, 2.0, 1), vec![1.0]);
        assert!(linspace(1.0, 2.0, 0).is_empty());
    }

    #[test]
    fn stepped_counts_from_the_first_value() {
        assert_eq!(stepped(20.0, 10.0, 3), vec![20.0, 30.0, 40.0]);
    }
}
