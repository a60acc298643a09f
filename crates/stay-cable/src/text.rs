//! Numbers in words for reports and verdicts: three significant digits in plain decimals where
//! they read well, powers of ten where they do not, so a verdict reads like a paper and not like
//! a debugger.

/// `v` to three significant digits, in plain decimals from 0.001 to 99 999 (0.00494, 4.33, 343,
/// 34300) and as a power of ten outside (3.43e8).
pub fn significant(v: f64) -> String {
    let scientific = format!("{v:.2e}");
    let exponent = scientific
        .split_once('e')
        .and_then(|(_, e)| e.parse::<i32>().ok());
    match exponent {
        Some(e) if (-3..=4).contains(&e) => {
            let decimals = usize::try_from(2 - e).unwrap_or(0);
            format!("{v:.decimals$}")
        }
        _ => scientific,
    }
}

/// [`significant`] with a `+` before a positive value (a growth rate, Lambda).
pub fn signed(v: f64) -> String {
    let sign = if v > 0.0 { "+" } else { "" };
    format!("{sign}{}", significant(v))
}

#[cfg(test)]
mod tests {
    #[test]
    fn numbers_read_with_three_significant_digits() {
        let cases = [
            (0.004_94, "0.00494"),
            (-4.7081e-3, "-0.00471"),
            (4.331, "4.33"),
            (9.996, "10.0"),
            (343.04, "343"),
            (34_300.0, "34300"),
            (3.43e5, "3.43e5"),
            (2.0642e7, "2.06e7"),
            (9.7e-6, "9.70e-6"),
            (0.0, "0.00"),
        ];
        for (v, text) in cases {
            assert_eq!(super::significant(v), text, "{v}");
        }
        assert_eq!(super::signed(0.0417), "+0.0417");
        assert_eq!(super::signed(-0.0417), "-0.0417");
        assert_eq!(super::signed(0.0), "0.00");
    }
}
