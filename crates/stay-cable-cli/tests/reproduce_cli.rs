//! `stay-cable reproduce` (what `cargo xtask reproduce` runs): runs without data, runs on a user's table, is deterministic, and
//! rejects bad input with exit code 2.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::stay_cable_command;
use std::process::Command;

use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    common::scratch("reproduce", name)
}

/// The analytic test set of aero-data tabulated on a 2-degree grid: closed-form, not data.
fn test_table(dir: &Path) -> PathBuf {
    use stay_cable::aero_data::{
        AeroCoefficients, AnalyticCoefficients, AngleUnit, CoefficientTable,
    };
    let exact = AnalyticCoefficients::test_set();
    let alpha: Vec<f64> = (0..=90).map(|i| (2.0 * i as f64).to_radians()).collect();
    let s: Vec<_> = alpha.iter().map(|&a| exact.sample(a).unwrap()).collect();
    let table = CoefficientTable::new(
        exact.provenance,
        alpha,
        s.iter().map(|c| c.lift.value).collect(),
        s.iter().map(|c| c.drag.value).collect(),
        s.iter().map(|c| c.moment.value).collect(),
    )
    .unwrap();
    let path = dir.join("test-set.csv");
    std::fs::write(&path, table.to_csv_string(AngleUnit::Deg)).unwrap();
    path
}

#[test]
fn by_default_it_uses_the_embedded_vortex_set_and_says_so() {
    let out = scratch("none");
    let published = out.join("published");
    let run = stay_cable_command(&[
        "reproduce",
        "--quick",
        "--out",
        out.to_str().unwrap(),
        "--publish",
        published.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("the project's default set"),
        "origin of the coefficients stated"
    );
    assert!(report.contains("docs/paper-notes.md"));
    assert!(out.join("fig5_map.csv").exists());
    for plot in [
        "fig5.png",
        "fig5.svg",
        "fig21.png",
        "fig24.png",
        "report.html",
    ] {
        assert!(
            out.join(plot).metadata().is_ok_and(|m| m.len() > 1000),
            "{plot}"
        );
    }
    // the coupled figures are computed (the vortex-driven run finishes even in the quick run)
    assert!(
        report.contains(
            "| Fig. 24 | Coupled nonlinear displacement histories, U = 10.5 m/s | computed |"
        ),
        "Fig. 24 computed"
    );
    // every link and image of the published reports resolves in the published folder, and every
    // plot has its caption
    let html = std::fs::read_to_string(published.join("report.html")).unwrap();
    let mut targets = 0;
    for attribute in ["href=\"", "src=\""] {
        for (i, _) in html.match_indices(attribute) {
            let start = i + attribute.len();
            let target = &html[start..start + html[start..].find('"').unwrap()];
            if target.starts_with('#') {
                continue;
            }
            targets += 1;
            assert!(published.join(target).exists(), "{target} not published");
        }
    }
    assert!(targets > 50, "{targets} links and images");
    assert!(
        !html.contains("<figcaption></figcaption>"),
        "a plot without a caption"
    );
    let md = std::fs::read_to_string(published.join("report.md")).unwrap();
    for (i, _) in md.match_indices("](") {
        let target = &md[i + 2..i + 2 + md[i + 2..].find(')').unwrap()];
        assert!(published.join(target).exists(), "{target} not published");
    }
    // the large files stay behind, named without a link
    assert!(
        !published.join("fig24_histories.csv").exists()
            || html.contains("href=\"fig24_histories.csv\"")
    );
}

#[test]
fn with_a_table_it_computes_the_linear_figures_deterministically() {
    let out = scratch("table");
    let table = test_table(&out);
    // the linear figures only (the vortex and film figures do not use the table's fit)
    let args = |dir: &str| {
        let mut args = vec![
            "reproduce".to_owned(),
            "--quick".into(),
            "--aero".into(),
            table.display().to_string(),
            "--out".into(),
            dir.to_owned(),
        ];
        for figure in ["3", "4", "5", "7", "13", "14", "map"] {
            args.extend(["--fig".to_owned(), figure.to_owned()]);
        }
        args
    };
    let first = out.join("first");
    let second = out.join("second");
    for dir in [&first, &second] {
        let a = args(dir.to_str().unwrap());
        let run = stay_cable_command(&a.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    for name in [
        "fig3_fit.csv",
        "fig4_phi0.csv",
        "fig5_map.csv",
        "fig7a_map.csv",
        "fig13_history.csv",
        "fig14_map.csv",
        "map_rc0mm.csv",
    ] {
        let a = std::fs::read_to_string(first.join(name)).unwrap();
        let b = std::fs::read_to_string(second.join(name)).unwrap();
        assert_eq!(a, b, "{name} differs between runs");
        let mut lines = a.lines();
        let columns = lines.next().unwrap().split(',').count();
        let mut rows = 0;
        for line in lines {
            let values: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
            assert_eq!(values.len(), columns, "{name}");
            rows += 1;
        }
        assert!(rows > 3, "{name} has {rows} rows");
        let sidecar = first.join(format!("{}.json", name.split('_').next().unwrap()));
        if sidecar.exists() {
            let json: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&sidecar).unwrap()).unwrap();
            assert!(json["code_revision"].is_string());
        }
    }
    let report = std::fs::read_to_string(first.join("report.md")).unwrap();
    assert!(
        report.contains("NOT data") || report.contains("not measured data"),
        "provenance shown"
    );
    // no temporary files are left behind
    assert!(
        std::fs::read_dir(&first).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .ends_with(".tmp"))
    );
}

#[test]
fn bad_input_exits_with_code_2() {
    let out = scratch("bad");
    let o = out.to_str().unwrap();
    assert_eq!(
        stay_cable_command(&["reproduce", "--fig", "99", "--out", o])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        stay_cable_command(&["reproduce", "--aero", "/no/such/table.csv", "--out", o])
            .status
            .code(),
        Some(2)
    );
    std::fs::write(
        out.join("bad.csv"),
        "# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n",
    )
    .unwrap();
    let run = stay_cable_command(&[
        "reproduce",
        "--aero",
        out.join("bad.csv").to_str().unwrap(),
        "--out",
        o,
    ]);
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr).contains("bad.csv"));
    assert_eq!(
        stay_cable_command(&["reproduce", "--no-such-flag"])
            .status
            .code(),
        Some(2)
    );
    let list = stay_cable_command(&["reproduce", "--list"]);
    assert!(String::from_utf8_lossy(&list.stdout).contains("map"));
}

#[test]
fn aero_from_vortex_writes_a_loadable_table_with_provenance() {
    let out = scratch("afv");
    let csv = out.join("set.csv");
    let run = stay_cable_command(&[
        "aero-from-vortex",
        "--from",
        "40",
        "--to",
        "60",
        "--step",
        "10",
        "--transient",
        "0.02",
        "--average",
        "0.04",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let table = stay_cable::aero_data::CoefficientTable::from_path(&csv).unwrap();
    assert_eq!(table.alpha().len(), 3);
    assert!(table.provenance.source.contains("vortex2d"));
    assert!(table.provenance.extra["command"].contains("--step 10"));
    assert!(table.provenance.extra.contains_key("code_revision"));
    assert!(table.drag().iter().all(|c| c.is_finite() && *c > 0.0));
    assert!(out.join("set.json").exists());
}

#[test]
fn an_interrupted_run_keeps_finished_figures() {
    let out = scratch("resume");
    let o = out.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "reproduce",
            "--quick",
            "--fig",
            "3",
            "--fig",
            "5",
            "--out",
            o,
        ];
        args.extend_from_slice(extra);
        let output = Command::new(env!("CARGO_BIN_EXE_stay-cable"))
            .args(&args)
            .env("XTASK_REVISION", "test-revision")
            .output()
            .unwrap();
        assert!(output.status.success());
        String::from_utf8_lossy(&output.stderr).into_owned()
    };
    assert!(!run(&[]).contains("kept"));
    // a figure whose files are gone is redone; the other is kept
    std::fs::remove_file(out.join("fig5_map.csv")).unwrap();
    let second = run(&[]);
    assert!(second.contains("3: Aerodynamic coefficients C_l, C_d, C_m versus alpha (finished by an earlier run, kept)"), "{second}");
    assert!(
        !second.contains("Lambda(U, R_c) < 0, light damping (finished"),
        "{second}"
    );
    assert!(out.join("fig5_map.csv").exists());
    assert!(!run(&["--fresh"]).contains("kept"));
}

#[test]
fn the_output_folder_is_checked_and_locked_before_any_computation() {
    let dir = scratch("lock");
    // a file where the folder should be: bad input, nothing computed
    let file = dir.join("not-a-folder");
    std::fs::write(&file, "x").unwrap();
    let run = stay_cable_command(&[
        "reproduce",
        "--quick",
        "--fig",
        "19",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr).contains("is not a folder"));
    // a folder held by a live process (this test's own) is refused, and left as it was
    let out = dir.join("held");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join(".lock"), std::process::id().to_string()).unwrap();
    let run = stay_cable_command(&[
        "reproduce",
        "--quick",
        "--fig",
        "19",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("in use by process"), "{stderr}");
    assert!(!out.join("fig19_heuristic.csv").exists());
    assert!(out.join(".lock").exists());
    // a stale lock (no such process) is recovered with a message, and released at the end
    std::fs::write(out.join(".lock"), "4194303").unwrap();
    let run = stay_cable_command(&[
        "reproduce",
        "--quick",
        "--fig",
        "19",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(String::from_utf8_lossy(&run.stderr).contains("stale lock"));
    assert!(out.join("fig19_heuristic.csv").exists());
    assert!(!out.join(".lock").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_flags_of_aero_from_vortex_exit_with_code_2_before_any_run() {
    let dir = scratch("flags");
    let out = dir.join("set.csv");
    for (flag, value) in [
        ("--step", "0"),
        ("--average", "-1"),
        ("--to", "-10"),
        ("--phi-star", "400"),
        ("--birth-offset", "0"),
        ("--birth-offset", "0.7"),
    ] {
        // `--flag=value`: clap reads a lone `-1` as an option
        let given = format!("{flag}={value}");
        let run = stay_cable_command(&["aero-from-vortex", &given, "--out", out.to_str().unwrap()]);
        assert_eq!(run.status.code(), Some(2), "{flag} {value}");
        assert!(String::from_utf8_lossy(&run.stderr).contains(flag.trim_start_matches('-')));
        assert!(!out.exists());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_write_that_fails_midway_exits_with_code_3() {
    // the output folder is fine, but a file the run must write is blocked by a folder of its
    // name: the write fails midway, which is not the user's input
    let out = scratch("code1");
    std::fs::create_dir_all(out.join("fig19_heuristic.csv").join("x")).unwrap();
    let run = stay_cable_command(&[
        "reproduce",
        "--quick",
        "--fig",
        "19",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        run.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(String::from_utf8_lossy(&run.stderr).contains("fig19_heuristic.csv"));
    std::fs::remove_dir_all(&out).unwrap();
}
