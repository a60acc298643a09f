//! The `stay-cable assess` contract: the example inventory runs and writes its tables, plots and
//! report; a bad inventory is refused with exit code 2 and a message naming row, column, value.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{first_cables, stay_cable_command};

use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("assess", name)
}

fn example() -> PathBuf {
    common::example_inventory()
}

#[test]
fn the_example_inventory_is_assessed() {
    let out_dir = scratch("example");
    let out = stay_cable_command(&[
        "assess",
        "--cables",
        example().to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--speed-step",
        "0.5",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary = std::fs::read_to_string(out_dir.join("assessment.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(summary.as_bytes());
    let headers = reader.headers().unwrap().clone();
    for column in [
        "cable",
        "mode",
        "at_risk",
        "required_damping_ratio",
        "own_scruton",
    ] {
        assert!(headers.iter().any(|h| h == column), "{column}");
    }
    let at_risk = headers.iter().position(|h| h == "at_risk").unwrap();
    let rows: Vec<_> = reader.records().map(Result::unwrap).collect();
    // 2 Stavanger + 12 Fred Hartman stays x 3 modes, the negative control x 5 modes
    assert_eq!(rows.len(), 14 * 3 + 5);
    assert!(
        rows.iter()
            .all(|r| r[at_risk] == *"yes" || r[at_risk] == *"no")
    );
    assert!(out_dir.join("speeds.csv").exists());
    assert!(out_dir.join("required_damping_Stavanger_C1.svg").exists());
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains("Fred Hartman 24S") && report.contains("Sc = m zeta / (rho D^2)"));
}

#[test]
fn a_rain_intensity_forms_every_rivulet_from_the_film() {
    let dir = scratch("rain");
    let cables = first_cables(&dir, 1);
    // one cable, a coarse speed grid, no ensemble, this rain; `more` adds flags
    let run_with = |rain: &str, more: &[&str]| {
        let mut args = vec![
            "assess",
            "--cables",
            cables.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
            "--speed-step",
            "1",
            "--max-speed",
            "16",
            "--members",
            "0",
            "--rain-intensity",
            rain,
        ];
        args.extend_from_slice(more);
        stay_cable_command(&args)
    };
    let run = |rain: &str| run_with(rain, &[]);
    let out = run("10");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary = std::fs::read_to_string(dir.join("assessment.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(summary.as_bytes());
    let headers = reader.headers().unwrap().clone();
    let column = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<_> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 3);
    for row in &rows {
        assert_eq!(&row[column("rivulet_source")], "rain film");
        assert_eq!(&row[column("rain_intensity_mm_per_h")], "1.000000e1");
        assert_eq!(&row[column("assumed_rivulet_mass_kg_per_m")], "");
        // the station defaults to mid-length (Stavanger C1: 98.3 m)
        assert_eq!(&row[column("rain_station_m")], "4.915000e1");
    }
    let speeds = std::fs::read_to_string(dir.join("speeds.csv")).unwrap();
    assert!(
        speeds
            .lines()
            .next()
            .unwrap()
            .contains("rivulet_mass_kg_per_m")
    );
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("Rivulet formed by rain"), "{report}");

    // phi0 at the film's onset, from the report's table, for the default load
    let onset_angle = |report: &str| -> f64 {
        let row = report
            .lines()
            .find(|l| l.starts_with("| Stavanger C1 | 10 |"))
            .unwrap_or_else(|| panic!("{report}"));
        row.trim_end_matches('|')
            .rsplit('|')
            .next()
            .unwrap()
            .trim()
            .parse()
            .unwrap()
    };
    let under_vortex = onset_angle(&report);
    assert!(report.contains(
        "Mean load (`--mean-load`, `--film-coupling`): The mean surface load of the vortex method"
    ));

    // coupled both ways, the film under the load of its own body holds the one-way rivulet
    // where it stands (within a film cell, 1.41 degrees): the report says how the load was used
    let both = run_with("10", &["--film-coupling", "both-ways"]);
    assert!(
        both.status.success(),
        "{}",
        String::from_utf8_lossy(&both.stderr)
    );
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("then coupled both ways"), "{report}");
    let both_ways = onset_angle(&report);
    assert!(
        (both_ways - under_vortex).abs() < 1.5,
        "{both_ways} {under_vortex}"
    );

    // a measured C_p (with the vortex method's shear) moves the rivulet forward, to where
    // rivulets are seen: the report names the load
    let measured = run_with("10", &["--mean-load", "measured:norberg1994_mesnardo"]);
    assert!(
        measured.status.success(),
        "{}",
        String::from_utf8_lossy(&measured.stderr)
    );
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        report.contains("measured mean C_p, set norberg1994_mesnardo"),
        "{report}"
    );
    let under_norberg = onset_angle(&report);
    assert!(
        under_vortex > 80.0 && under_norberg < 70.0,
        "{under_vortex} {under_norberg}"
    );
    for bad in ["measured:nobody", "/no/such/load.csv"] {
        let refused = run_with("10", &["--mean-load", bad]);
        let message = String::from_utf8_lossy(&refused.stderr);
        assert_eq!(refused.status.code(), Some(2), "{message}");
        assert!(
            message.contains(bad.trim_start_matches("measured:")),
            "{message}"
        );
    }

    let refused = run("-1");
    assert_eq!(refused.status.code(), Some(2));
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(
        // named as the user gave it: the flag, in mm/h
        message.contains("--rain-intensity")
            && message.contains("= -1")
            && message.contains("mm/h"),
        "{message}"
    );
}

#[test]
fn a_bad_inventory_is_refused_with_exit_code_2_naming_row_column_and_value() {
    let dir = scratch("bad");
    let text = std::fs::read_to_string(example()).unwrap();
    let bad = dir.join("bad.csv");
    // the third cable (Fred Hartman 13S) gets a negative length
    std::fs::write(&bad, text.replace(",32.5,59.523,", ",32.5,-59.523,")).unwrap();
    let out = stay_cable_command(&[
        "assess",
        "--cables",
        bad.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(
        message.contains("row 3") && message.contains("length_m") && message.contains("-59.523"),
        "{message}"
    );
    let missing = dir.join("no-such-file.csv");
    let out = stay_cable_command(&["assess", "--cables", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_refusal_names_the_value_in_the_unit_and_column_the_user_gave() {
    let dir = scratch("units");
    let text = std::fs::read_to_string(example()).unwrap();
    let mut lines: Vec<String> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(str::to_owned)
        .collect();
    lines.truncate(2);
    let header: Vec<&str> = lines[0].split(',').collect();
    let column = header.iter().position(|h| *h == "inclination_deg").unwrap();
    let mut cells: Vec<String> = lines[1].split(',').map(str::to_owned).collect();
    cells[column] = "95".to_owned();
    lines[1] = cells.join(",");
    let bad = dir.join("steep.csv");
    std::fs::write(&bad, lines.join("\n")).unwrap();
    let cables = bad.to_str().unwrap().to_owned();
    let out_dir = dir.join("out").display().to_string();
    for (args, words) in [
        // degrees as the inventory gives them, not radians converted back
        (
            vec![
                "assess",
                "--cables",
                cables.as_str(),
                "--out",
                out_dir.as_str(),
            ],
            ["inclination_deg", "95 is out of range", "degrees"],
        ),
        // mm/h as the flag gives it
        (
            vec![
                "assess",
                "--cables",
                example().to_str().unwrap(),
                "--rain-intensity=-1",
                "--out",
                out_dir.as_str(),
            ],
            ["--rain-intensity", "= -1", "mm/h"],
        ),
    ] {
        let out = stay_cable_command(&args);
        let message = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{message}");
        for w in words {
            assert!(message.contains(w), "{w}: {message}");
        }
        for foreign in ["rad", "1.658", "e-7", "m/s"] {
            assert!(!message.contains(foreign), "{foreign}: {message}");
        }
    }
}

#[test]
fn a_file_that_is_not_an_inventory_is_refused_with_exit_code_2() {
    let dir = scratch("not-inventories");
    let header = std::fs::read_to_string(example())
        .unwrap()
        .lines()
        .find(|l| !l.starts_with('#'))
        .unwrap()
        .to_owned();
    let binary: Vec<u8> = (0..=255u8).cycle().take(3000).collect();
    let cases: [(&str, Vec<u8>, &str); 5] = [
        ("empty.csv", Vec::new(), "no cable"),
        ("header.csv", format!("{header}\n").into_bytes(), "no cable"),
        (
            "other.csv",
            b"U_mps,phi0_deg\n8,50\n".to_vec(),
            "lacks the columns",
        ),
        ("binary.csv", binary, "cannot read"),
        (
            "empty.toml",
            b"title = \"x\"\ncable = []\n".to_vec(),
            "no cable",
        ),
    ];
    for (name, bytes, words) in cases {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let out = stay_cable_command(&[
            "assess",
            "--cables",
            path.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ]);
        let message = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {message}");
        assert!(message.contains(words), "{name}: {message}");
        assert!(
            !dir.join("out/report.md").exists(),
            "{name}: a report was written"
        );
    }
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config {
        cases: common::fuzz_cases(12),
        ..proptest::test_runner::Config::default()
    })]

    /// Random bytes as an inventory (CSV or TOML by the name): refused with exit code 2 and a
    /// message, no report written; never a panic, an abort or an empty success. (Mutated real
    /// inventories are fuzzed through the library, `crates/stay-cable/tests/assess.rs`.)
    #[test]
    fn garbage_inventories_never_crash_the_command(
        bytes in proptest::collection::vec(proptest::num::u8::ANY, 0..600),
        toml in proptest::bool::ANY,
    ) {
        let dir = scratch("garbage");
        let path = dir.join(if toml { "cables.toml" } else { "cables.csv" });
        std::fs::write(&path, &bytes).unwrap();
        let out_dir = dir.join("out");
        let out = stay_cable_command(&[
            "assess",
            "--cables",
            path.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
        ]);
        let done = common::refused_or_done(&out).map_err(proptest::test_runner::TestCaseError::fail)?;
        proptest::prop_assert!(!done, "random bytes assessed: {}", String::from_utf8_lossy(&out.stdout));
        proptest::prop_assert!(!out_dir.join("report.md").exists());
    }
}
