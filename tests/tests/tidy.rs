//! Keeps the tree tidy: every crate opts into the workspace lints, every Rust file starts with a
//! `//!` description of what it models, no file grows past a readable size, `unsafe` is allowed
//! in one file only (the SIMD kernels), and the README shows the quick-start commands that CI runs.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

const MAX_LINES: usize = 600;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_owned()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy();
        if path.is_dir() && name != "target" && !name.starts_with('.') {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every Rust file of the crates, xtask, the tests and the Python binding.
fn workspace_rust_files(root: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for dir in ["crates", "xtask", "tests", "bindings"] {
        rust_files(&root.join(dir), &mut files);
    }
    files
}

fn manifests() -> Vec<PathBuf> {
    let root = root();
    let mut out = vec![root.join("xtask/Cargo.toml"), root.join("tests/Cargo.toml")];
    for entry in std::fs::read_dir(root.join("crates")).unwrap() {
        out.push(entry.unwrap().path().join("Cargo.toml"));
    }
    out
}

#[test]
fn every_crate_uses_the_workspace_lints() {
    for manifest in manifests() {
        let text = std::fs::read_to_string(&manifest).unwrap();
        assert!(
            text.contains("[lints]\nworkspace = true"),
            "{} lacks [lints] workspace = true",
            manifest.display()
        );
    }
}

/// The Python binding is its own workspace (it cannot inherit the lints): it must deny at least
/// what the workspace denies.
#[test]
fn the_python_binding_denies_what_the_workspace_denies() {
    let root = root();
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let binding = std::fs::read_to_string(root.join("bindings/python/Cargo.toml")).unwrap();
    let denied: Vec<&str> = workspace
        .lines()
        .filter(|l| l.ends_with("= \"deny\""))
        .map(|l| l.split('=').next().unwrap().trim())
        .collect();
    assert!(denied.contains(&"unwrap_used"), "{denied:?}");
    for lint in denied {
        assert!(
            binding.lines().any(
                |l| l.starts_with(lint) && (l.contains("\"deny\"") || l.contains("\"forbid\""))
            ),
            "bindings/python/Cargo.toml does not deny {lint}"
        );
    }
}

/// The dev profile of a manifest: its `[profile.dev]`, `[profile.dev.package."*"]` and
/// `[profile.dev.package.vortex2d]` sections (overrides for the root's own command crates, such
/// as xtask's, are the root's alone).
fn dev_profile(manifest: &str) -> String {
    let mut keep = false;
    manifest
        .lines()
        .filter(|l| {
            if l.starts_with('[') {
                keep = *l == "[profile.dev]"
                    || *l == "[profile.dev.package.\"*\"]"
                    || *l == "[profile.dev.package.vortex2d]";
            }
            keep && !l.starts_with('#') && !l.trim().is_empty()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// CI builds the wheel in the root's target directory with the dev profile, on the artifacts of
/// the test build: the binding's own workspace must repeat the root's dev profile exactly, or
/// every shared dependency is compiled twice (the features must agree too:
/// `.ci/check-feature-alignment`, run by CI).
#[test]
fn the_python_binding_builds_with_the_test_profile() {
    let root = root();
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let binding = std::fs::read_to_string(root.join("bindings/python/Cargo.toml")).unwrap();
    let ours = dev_profile(&workspace);
    assert!(ours.contains("opt-level"), "{ours}");
    assert_eq!(ours, dev_profile(&binding));
    let ci = std::fs::read_to_string(root.join(".ci/run")).unwrap();
    assert!(ci.contains("maturin\" build --profile dev"));
    assert!(ci.contains(".ci/check-feature-alignment"));
}

#[test]
fn every_rust_file_has_module_docs_and_a_readable_size() {
    let root = root();
    let files = workspace_rust_files(&root);
    assert!(files.len() > 20);
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let shown = file.strip_prefix(&root).unwrap().display().to_string();
        assert!(
            text.starts_with("//!"),
            "{shown} does not start with a //! module doc"
        );
        let lines = text.lines().count();
        assert!(
            lines <= MAX_LINES,
            "{shown} has {lines} lines; split it (limit {MAX_LINES})"
        );
    }
}

#[test]
fn readme_quick_start_matches_ci() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let ci = std::fs::read_to_string(root().join(".ci/run")).unwrap();
    assert!(readme.contains("cargo xtask reproduce"));
    assert!(readme.contains("cargo test --workspace") && ci.contains("cargo test --workspace"));
}

/// The one file allowed to use `unsafe` (runtime-detected SIMD; every block has a SAFETY comment,
/// enforced by clippy's `undocumented_unsafe_blocks`).
const UNSAFE_ALLOWED: &str = "crates/vortex2d/src/kernel/simd.rs";

#[test]
fn unsafe_code_is_confined_to_the_simd_kernels() {
    let root = root();
    let files = workspace_rust_files(&root);
    let mut allowed_seen = false;
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let shown = file.strip_prefix(&root).unwrap().display().to_string();
        let allows = text.contains(concat!("allow(", "unsafe_code)"));
        if shown == UNSAFE_ALLOWED {
            allowed_seen = allows;
        } else {
            assert!(
                !allows,
                "{shown} allows unsafe code; only {UNSAFE_ALLOWED} may"
            );
        }
    }
    assert!(
        allowed_seen,
        "{UNSAFE_ALLOWED} no longer needs unsafe: forbid it in Cargo.toml again"
    );
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(
        manifest.contains("unsafe_code = \"deny\""),
        "the workspace must deny unsafe code"
    );
}

/// Calls that compute physics; xtask reaches the model only through the `stay-cable` library's
/// experiments, which own these.
const MODEL_CALLS: &[&str] = &[
    "StabilityProblem::new",
    "RivuletMap::new",
    "VortexSimulation::new",
    "fixed_body(",
    "sweep_speed_",
    "linear_history(",
    "stability_boundaries(",
    "quasi_steady_loads",
    "FrictionlessEquilibrium",
    "RivuletBalance",
    "SectionModel::new",
];

/// Floating-point mathematics beyond formatting.
const MATH_CALLS: &[&str] = &[
    ".sqrt(",
    ".powi(",
    ".powf(",
    ".sin(",
    ".cos(",
    ".tan(",
    ".exp(",
    ".ln(",
    ".atan2(",
    ".hypot(",
    ".sin_cos(",
    "f64::consts",
    "FRAC_PI",
];

/// Command-crate files that may do arithmetic of their own: the benchmark summary (throughput
/// from measured times), which touches no physical quantity. (The plots' axis ranges and colour
/// scales are in `crates/stay-cable-plot`, which depends on no crate of the model.)
const ARITHMETIC_ALLOWED: &[&str] = &["xtask/src/bench/"];

/// The crates that parse, write and draw but compute nothing (docs/architecture.md).
const COMMAND_CRATES: &[&str] = &["xtask", "crates/stay-cable-report", "crates/stay-cable-cli"];

/// The workspace's own crates, by the name their dependents use.
const WORKSPACE_CRATES: &[&str] = &[
    "aero-data",
    "cable-linear",
    "vortex2d",
    "film",
    "cable-coupled",
    "stay-cable",
    "stay-cable-plot",
    "stay-cable-report",
    "stay-cable-cli",
];

/// Architecture invariant: the plotting layer knows nothing of the model or the report; it draws
/// what a spec names from CSV files (docs/architecture.md).
#[test]
fn the_plot_crate_depends_on_no_crate_of_ours() {
    let manifest =
        std::fs::read_to_string(root().join("crates/stay-cable-plot/Cargo.toml")).unwrap();
    for krate in WORKSPACE_CRATES {
        assert!(
            !manifest.contains(&format!("\n{krate}.workspace")),
            "crates/stay-cable-plot depends on {krate}"
        );
    }
}

#[test]
fn xtask_holds_no_numerics() {
    let root = root();
    let mut files = Vec::new();
    for krate in COMMAND_CRATES {
        rust_files(&root.join(krate).join("src"), &mut files);
    }
    assert!(files.len() > 30);
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let shown = file.strip_prefix(&root).unwrap().display().to_string();
        for call in MODEL_CALLS {
            assert!(
                !text.contains(call),
                "{shown} calls {call}: move the computation into a stay-cable experiment"
            );
        }
        if ARITHMETIC_ALLOWED.iter().any(|a| shown.starts_with(a)) {
            continue;
        }
        for call in MATH_CALLS {
            assert!(
                !text.contains(call),
                "{shown} uses {call}: numerics belong in the library crates"
            );
        }
    }
    for krate in COMMAND_CRATES {
        let manifest = std::fs::read_to_string(root.join(krate).join("Cargo.toml")).unwrap();
        for model in [
            "aero-data",
            "cable-linear",
            "vortex2d",
            "cable-coupled",
            "film",
        ] {
            assert!(
                !manifest.contains(&format!("\n{model}.workspace")),
                "{krate} depends on {model} directly; it uses the model through stay-cable"
            );
        }
    }
}

fn markdown_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            markdown_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "md") {
            out.push(path);
        }
    }
}

/// The root-relative paths a text cites: words starting with a top-level folder of the
/// repository, up to the first character that cannot be in a path (a trailing '.' or '/' is
/// punctuation or a folder mark).
fn cited_paths(text: &str) -> Vec<String> {
    const PREFIXES: &[&str] = &[
        "docs/",
        "crates/",
        "xtask/",
        "examples/",
        ".ci/",
        "bindings/",
    ];
    let path_char = |c: char| c.is_ascii_alphanumeric() || "_./-".contains(c);
    let mut out = Vec::new();
    for prefix in PREFIXES {
        for (at, _) in text.match_indices(prefix) {
            let before = text[..at].chars().next_back();
            if before.is_some_and(|c| path_char(c) || c == ':') {
                continue;
            }
            let path: String = text[at..].chars().take_while(|&c| path_char(c)).collect();
            let path = path.trim_end_matches(['.', '/']);
            if path.contains('*') || path.ends_with('-') {
                continue;
            }
            out.push(path.to_owned());
        }
    }
    out
}

#[test]
fn every_path_cited_in_docs_and_rustdoc_exists() {
    let root = root();
    let mut texts = vec![root.join("README.md")];
    markdown_files(&root.join("docs"), &mut texts);
    texts.push(root.join("bindings/python/README.md"));
    for dir in ["crates", "xtask", "tests", "bindings"] {
        rust_files(&root.join(dir), &mut texts);
    }
    for entry in std::fs::read_dir(root.join("crates")).unwrap() {
        let readme = entry.unwrap().path().join("README.md");
        if readme.exists() {
            texts.push(readme);
        }
    }
    let mut checked = 0;
    for file in texts {
        let text = std::fs::read_to_string(&file).unwrap();
        let shown = file.strip_prefix(&root).unwrap().display().to_string();
        for outside in [concat!("MODEL", "_NOTES"), concat!("../", "shared")] {
            assert!(
                !text.contains(outside),
                "{shown} cites {outside}, which is outside the repository"
            );
        }
        for path in cited_paths(&text) {
            assert!(
                root.join(&path).exists(),
                "{shown} cites {path}, which does not exist"
            );
            checked += 1;
        }
        // relative markdown links
        if shown.ends_with(".md") {
            for (at, _) in text.match_indices("](") {
                let target: String = text[at + 2..].chars().take_while(|&c| c != ')').collect();
                let target = target.split('#').next().unwrap_or_default();
                if target.is_empty() || target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let base = file.parent().unwrap();
                assert!(
                    base.join(target).exists(),
                    "{shown} links to {target}, which does not exist"
                );
                checked += 1;
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} citations found: is the scanner broken?"
    );
}

#[test]
fn the_citation_scanner_finds_paths_and_skips_urls() {
    // built with concat! so that this file does not cite the made-up paths itself
    let text = concat!(
        "see docs/model.md, and `crates/",
        "aero-data/x.csv`. Not https://x.org/docs/a.md nor ",
        "mydocs/a.md; a folder crates/vortex2d/."
    );
    assert_eq!(
        cited_paths(text),
        vec![
            "docs/model.md",
            concat!("crates/", "aero-data/x.csv"),
            "crates/vortex2d"
        ]
    );
}
