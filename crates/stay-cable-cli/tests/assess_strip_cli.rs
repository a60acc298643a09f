//! `stay-cable assess --model strip`: the strip model's tables and report section beside the
//! section model, and its refusals (exit code 2, before anything is written).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{first_cables, stay_cable_command};

use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("assess_strip", name)
}

#[test]
fn the_strip_model_writes_its_tables_beside_the_section_model() {
    let dir = scratch("tables");
    let cables = first_cables(&dir, 2);
    let out_dir = dir.join("out");
    let out = stay_cable_command(&[
        "assess",
        "--cables",
        cables.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--speed-step",
        "0.5",
        "--max-speed",
        "20",
        "--members",
        "0",
        "--model",
        "strip",
        "--strips",
        "16",
        "--wind-profile",
        "power:0.16",
        "--deck-height",
        "15",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let modes = std::fs::read_to_string(out_dir.join("strip_modes.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(modes.as_bytes());
    let headers: Vec<String> = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_owned)
        .collect();
    assert_eq!(
        headers,
        [
            "cable",
            "mode",
            "wind_speed_m_per_s",
            "strip_Lambda",
            "section_Lambda",
            "strip_wet_fraction"
        ]
    );
    // two cables of three modes, 40 speeds each
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 2 * 3 * 40);
    for row in &rows {
        let lambda: f64 = row[3].parse().unwrap();
        assert!(lambda.is_finite() && lambda.abs() < 1.0, "{row:?}");
        let wet: f64 = row[5].parse().unwrap();
        assert!(
            (0.0..=1.0).contains(&wet) && !row[5].starts_with('-'),
            "{row:?}"
        );
    }
    let speeds = std::fs::read_to_string(out_dir.join("strip_speeds.csv")).unwrap();
    assert!(speeds.starts_with(
        "cable,wind_speed_m_per_s,growth_rate_per_s,leading_mode,leading_plane,leading_frequency_Hz,leading_rivulet_share,wet_fraction,required_damping_status,required_damping_ratio\n"
    ));
    assert!(
        speeds
            .lines()
            .skip(1)
            .all(|l| l.contains(",in_plane,") || l.contains(",out_of_plane,"))
    );
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains("## The strip model: the whole cable"));
    assert!(report.contains("16 strips along each span, a power-law wind U (z / 10 m)^0.16 over a lower anchorage at 15 m"));
    assert!(report.contains("| Stavanger C1 | 3 |"));
    assert!(report.contains("| cable | required zeta, strips | at U (m/s) | own zeta |"));
    // a rain forms the strips' rivulets from its film along the span
    let rain_dir = dir.join("rain");
    let out = stay_cable_command(&[
        "assess",
        "--cables",
        cables.to_str().unwrap(),
        "--out",
        rain_dir.to_str().unwrap(),
        "--speed-step",
        "1",
        "--max-speed",
        "16",
        "--members",
        "0",
        "--model",
        "strip",
        "--strips",
        "8",
        "--rain-intensity",
        "10",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let speeds = std::fs::read_to_string(rain_dir.join("strip_speeds.csv")).unwrap();
    assert_eq!(speeds.lines().count(), 1 + 2 * 16);
}

#[test]
fn the_strip_model_refuses_what_it_cannot_take_before_writing() {
    let dir = scratch("refusals");
    let cables = first_cables(&dir, 1);
    let cases: [(&[&str], &str); 2] = [
        (
            &["--wind-profile", "power:x"],
            "wind profile `power:x`: expected `uniform`, `power:A` or `log:Z0`",
        ),
        (
            &["--wind-profile", "cubic"],
            "wind profile `cubic`: expected",
        ),
    ];
    for (index, (flags, message)) in cases.iter().enumerate() {
        let out_dir = dir.join(format!("out{index}"));
        let mut args = vec![
            "assess",
            "--cables",
            cables.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
            "--members",
            "0",
            "--model",
            "strip",
        ];
        args.extend_from_slice(flags);
        let out = stay_cable_command(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {stderr}");
        assert!(stderr.contains(message), "{flags:?}: {stderr}");
        assert!(!out_dir.join("report.md").exists());
    }
    // a profile exponent out of range is the library's refusal, by name
    let out_dir = dir.join("exponent");
    let out = stay_cable_command(&[
        "assess",
        "--cables",
        cables.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--members",
        "0",
        "--model",
        "strip",
        "--wind-profile",
        "power:-1",
        "--max-speed",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("wind profile exponent = -1: must be in [0, 1]")
    );
    assert!(!out_dir.join("report.md").exists());
}
