//! The `stay-cable linear` contract: JSON keys, exit codes, error messages.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::stay_cable_command;

use std::path::PathBuf;

fn case_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stay-cable-linear-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

const CASE: &str = "preset = \"light\"\nU = 10.5\nR_c = 0.005\nphi0_deg = 50.0\n[coefficients]\n\
                    C_l = 0.3\nC_d = 1.0\nC_m = -0.05\ndC_l = -1.0\ndC_d = 0.5\ndC_m = 0.3\n";

#[test]
fn json_output_has_the_contract_keys() {
    let path = case_file("good.toml", CASE);
    let out = stay_cable_command(&["linear", "--case", path.to_str().unwrap(), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((json["omega"].as_f64().unwrap() - 4.8417).abs() < 1e-4);
    let eigenvalues = json["eigenvalues"].as_array().unwrap();
    assert_eq!(eigenvalues.len(), 6);
    assert_eq!(json["delta"].as_array().unwrap().len(), 6);
    let lambda = json["stability_index"].as_f64().unwrap();
    assert!((eigenvalues[0][0].as_f64().unwrap() - lambda).abs() < 1e-15);
    assert_eq!(json["stable"].as_bool().unwrap(), lambda < 0.0);
    assert_eq!(json["routh_hurwitz_stable"], json["stable"]);
    for key in ["mode_character", "x0", "y0"] {
        assert!(json[key].is_f64(), "{key}");
    }
    // y0 = (2 mu3 mu6 C_l - mu2) / (2 gamma^2): gravity sag dominates
    assert!(json["y0"].as_f64().unwrap() < 0.0);
}

#[test]
fn omega_override_and_table_coefficients_are_honoured() {
    let table = case_file(
        "table.csv",
        "# source: test table\nalpha_deg,C_l,C_d,C_m\n40,0.4,0.95,-0.08\n45,0.35,0.97,-0.065\n\
         50,0.3,1.0,-0.05\n55,0.21,1.04,-0.02\n60,0.1,1.1,0.01\n",
    );
    let text = format!(
        "U = 10.5\nR_c = 0.0\nphi0_deg = 50.0\nomega = 4.833\ncoefficients_file = \"{}\"\n",
        table.file_name().unwrap().to_str().unwrap()
    );
    let path = case_file("table-case.toml", &text);
    let out = stay_cable_command(&["linear", "--case", path.to_str().unwrap(), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((json["omega"].as_f64().unwrap() - 4.833).abs() < 1e-15);
    assert!((json["coefficients"]["moment"]["value"].as_f64().unwrap() + 0.05).abs() < 1e-12);
}

#[test]
fn bad_cases_exit_with_code_2_and_say_why() {
    let cases = [
        ("unknown.toml", format!("{CASE}\n"), "unknown field"),
        (
            "missing.toml",
            CASE.replace("U = 10.5\n", ""),
            "missing field `U`",
        ),
        (
            "range.toml",
            CASE.replace("R_c = 0.005", "R_c = 0.5"),
            "R_c",
        ),
        (
            "preset.toml",
            CASE.replace("\"light\"", "\"medium\""),
            "preset `medium`",
        ),
        (
            "table.toml",
            CASE.replace(
                "[coefficients]",
                "coefficients_file = \"none.csv\"\n[coefficients]",
            ),
            "exactly one",
        ),
        (
            "mass.toml",
            CASE.replace("preset = \"light\"", "preset = \"light\"\nm = -3.0"),
            "m (mass)",
        ),
    ];
    for (name, text, expected) in cases {
        let text = if name == "unknown.toml" {
            text.replace("preset", "colour = 1\npreset")
        } else {
            text
        };
        let path = case_file(name, &text);
        let out = stay_cable_command(&["linear", "--case", path.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert!(stderr.contains(expected), "{name}: {stderr}");
    }
    let out = stay_cable_command(&["linear", "--case", "/definitely/not/here.toml"]);
    assert_eq!(out.status.code(), Some(2));
}
