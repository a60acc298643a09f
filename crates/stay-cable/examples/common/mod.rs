//! What the examples share: reading their numeric arguments.

/// The numbers given after the example's name.
///
/// # Errors
/// An argument that is not a number.
pub fn numbers() -> Result<Vec<f64>, std::num::ParseFloatError> {
    std::env::args().skip(1).map(|a| a.parse::<f64>()).collect()
}

/// The numbers from position `from` on, or `default` if there are none.
pub fn rest_or(numbers: &[f64], from: usize, default: &[f64]) -> Vec<f64> {
    match numbers.get(from..) {
        Some(rest) if !rest.is_empty() => rest.to_vec(),
        _ => default.to_vec(),
    }
}
