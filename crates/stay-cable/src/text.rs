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

/// `v` as a refusal names it: at most 7 significant digits, trailing zeros dropped, in plain
/// decimals from 1e-4 to below 1e7 (30, 0.1, -1, 12.60417) and as a power of ten outside
/// (-2.777778e-7, 1e-320); NaN and infinities as Rust writes them.
pub fn as_given(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let scientific = format!("{v:.6e}");
    let Some((mantissa, exponent)) = scientific.split_once('e') else {
        return scientific;
    };
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let trim = |digits: &str| -> String {
        if digits.contains('.') {
            digits
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_owned()
        } else {
            digits.to_owned()
        }
    };
    // zero writes as 0e0: plain
    if (-4..7).contains(&exponent) {
        let decimals = usize::try_from(6 - exponent).unwrap_or(0);
        trim(&format!("{v:.decimals$}"))
    } else {
        format!("{}e{exponent}", trim(mantissa))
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
    fn a_refused_value_reads_as_given_with_at_most_seven_significant_digits() {
        for (v, text) in [
            (30.0, "30"),
            (0.1, "0.1"),
            (-1.0, "-1"),
            (0.0, "0"),
            (90.0, "90"),
            (12.604_166_666, "12.60417"),
            (-1.0 / 3.6e6, "-2.777778e-7"),
            (1e-300, "1e-300"),
            (2.5e9, "2.5e9"),
            (0.000_123_456_789, "0.0001234568"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(super::as_given(v), text, "{v:e}");
        }
    }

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
