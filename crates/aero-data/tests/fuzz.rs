//! Fuzzing the loaders without nightly: random bytes, random mutations of valid files and extreme
//! numbers fed to every loader, asserting only that each returns `Ok` or a typed error and never
//! panics; whatever loads is then fitted (every method, and mirrored when it can be), which must
//! not panic either. `FUZZ_CASES=100000 cargo test -p aero-data --test fuzz` runs longer.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::defaults::{VORTEX_DEFAULT_CSV, VORTEX_DEFAULT_FIT};
use aero_data::fit::{FitMethod, Kinks, Smoothing};
use aero_data::{AngleUnit, CoefficientTable, Phi0Table};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

const PHI0_CSV: &str = "# source: test\nU_mps,phi0_deg\n8,50\n10,55\n12,58\n14,60\n";

/// Numbers that stress parsers and validators.
const EXTREMES: &[&str] = &[
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-320",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "",
    " ",
    "1,2",
    "0x10",
    "9999999999999999999999",
    "-1",
    "360",
    "-360",
    "1e-9",
];

/// Everything a loaded coefficient table offers must work or fail cleanly.
fn exercise(table: &CoefficientTable) {
    let methods = [
        FitMethod::default(),
        FitMethod::CubicSpline { smoothing: 1e-3 },
        FitMethod::Fourier { order: 2 },
        FitMethod::Polynomial { order: 3 },
        FitMethod::PenalizedSpline {
            smoothing: Smoothing::Gcv,
            kinks: Kinks::None,
        },
    ];
    for m in methods {
        let _ = table.fit(m);
    }
    if let Ok(m) = table.mirrored() {
        let _ = m.fit(VORTEX_DEFAULT_FIT);
    }
    // a table that loaded writes and reads back
    let csv = table.to_csv_string(AngleUnit::Deg);
    let again = CoefficientTable::from_csv_str(&csv, "round trip");
    assert!(again.is_ok(), "{again:?}");
}

#[derive(Debug, Clone)]
enum Mutation {
    DeleteRange(usize, usize),
    Insert(usize, String),
    ReplaceNumber(usize, usize),
    DuplicateLine(usize),
    DropLine(usize),
    SwapLines(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0usize..40).prop_map(|(a, n)| Mutation::DeleteRange(a, n)),
        (any::<usize>(), "[ -~\n\t,#:]{0,12}").prop_map(|(a, s)| Mutation::Insert(a, s)),
        (any::<usize>(), 0..EXTREMES.len()).prop_map(|(a, e)| Mutation::ReplaceNumber(a, e)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        any::<usize>().prop_map(Mutation::DropLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut s = text.to_owned();
    for m in mutations {
        let boundary = |s: &str, at: usize| {
            let mut at = at % (s.len() + 1);
            while !s.is_char_boundary(at) {
                at -= 1;
            }
            at
        };
        match m {
            Mutation::DeleteRange(a, n) => {
                let a = boundary(&s, *a);
                let b = boundary(&s, (a + n).min(s.len()));
                s.replace_range(a..b.max(a), "");
            }
            Mutation::Insert(a, text) => {
                let a = boundary(&s, *a);
                s.insert_str(a, text);
            }
            Mutation::ReplaceNumber(a, e) => {
                // the number cell containing byte a (digits, signs, dots, exponents)
                let a = boundary(&s, *a);
                let bytes = s.as_bytes();
                let number = |c: u8| c.is_ascii_digit() || b".-+eE".contains(&c);
                let mut lo = a;
                while lo > 0 && number(bytes[lo - 1]) {
                    lo -= 1;
                }
                let mut hi = a;
                while hi < bytes.len() && number(bytes[hi]) {
                    hi += 1;
                }
                s.replace_range(lo..hi, EXTREMES[*e]);
            }
            Mutation::DuplicateLine(k) | Mutation::DropLine(k) => {
                let mut lines: Vec<String> = s.lines().map(str::to_owned).collect();
                if !lines.is_empty() {
                    let k = k % lines.len();
                    if matches!(m, Mutation::DuplicateLine(_)) {
                        lines.insert(k, lines[k].clone());
                    } else {
                        lines.remove(k);
                    }
                }
                s = lines.join("\n");
            }
            Mutation::SwapLines(a, b) => {
                let mut lines: Vec<String> = s.lines().map(str::to_owned).collect();
                if !lines.is_empty() {
                    let n = lines.len();
                    lines.swap(a % n, b % n);
                }
                s = lines.join("\n");
            }
        }
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn arbitrary_bytes_never_panic_a_loader(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(t) = CoefficientTable::from_csv_str(&text, "fuzz") {
            exercise(&t);
        }
        if let Ok(t) = CoefficientTable::from_json_str(&text, "fuzz") {
            exercise(&t);
        }
        let _ = Phi0Table::from_csv_str(&text, "fuzz").map(|t| t.fit(FitMethod::default()));
        let _ = Phi0Table::from_json_str(&text, "fuzz").map(|t| t.fit(FitMethod::default()));
    }

    #[test]
    fn mutated_coefficient_files_never_panic(mutations in proptest::collection::vec(mutation(), 1..6)) {
        let csv = apply(VORTEX_DEFAULT_CSV, &mutations);
        if let Ok(t) = CoefficientTable::from_csv_str(&csv, "fuzz") {
            exercise(&t);
        }
        let json = CoefficientTable::from_csv_str(VORTEX_DEFAULT_CSV, "x")
            .unwrap()
            .to_json_string(AngleUnit::Deg);
        let json = apply(&json, &mutations);
        if let Ok(t) = CoefficientTable::from_json_str(&json, "fuzz") {
            exercise(&t);
        }
    }

    #[test]
    fn mutated_phi0_files_never_panic(mutations in proptest::collection::vec(mutation(), 1..6)) {
        let csv = apply(PHI0_CSV, &mutations);
        if let Ok(t) = Phi0Table::from_csv_str(&csv, "fuzz") {
            let _ = t.fit(FitMethod::default());
        }
    }
}
