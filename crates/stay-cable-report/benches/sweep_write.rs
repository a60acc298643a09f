//! Writing a sweep table of 1e6 points, the target of `stay-cable sweep`: Parquet in under 1 s
//! and at least 3 x smaller than the CSV of the same rows. The rows are a real grid (the light
//! cable, 4 damping scales x 1000 speeds x 250 radii, phi0 at the equilibrium), evaluated once
//! outside the timed loop; each iteration writes them to a file under `CARGO_TARGET_TMPDIR`
//! (`sweep-bench/`), where `cargo xtask bench` reads the two sizes.
#![allow(clippy::unwrap_used, missing_docs)]

use std::fs::File;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

use criterion::{BatchSize, Criterion, SamplingMode, criterion_group, criterion_main};
use stay_cable::Scenario;
use stay_cable::sweep::{SweepGrid, SweepRows, SweepSpec};
use stay_cable_report::sweep::table;

const GRID: &str = r#"
cable = "light"
structural_damping_scale = [0.5, 1.0, 2.0, 4.0]
wind_speed_mps = { start = 5.0, stop = 16.0, count = 1000 }
characteristic_radius_m = { start = 0.0, stop = 0.08, count = 250 }
"#;

fn rows() -> SweepRows {
    let spec = SweepSpec::from_toml_str(GRID).unwrap();
    let grid = SweepGrid::new(&Scenario::paper_light().unwrap(), &spec).unwrap();
    assert_eq!(grid.len(), 1_000_000);
    grid.evaluate(0..grid.len()).unwrap()
}

fn folder() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sweep-bench");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_parquet(rows: SweepRows, path: &PathBuf, metadata: &[(String, String)]) {
    let mut writer = table::ParquetWriter::new(File::create(path).unwrap(), metadata).unwrap();
    writer.push(rows).unwrap();
    writer.finish().unwrap().sync_all().unwrap();
}

fn write_csv(rows: &SweepRows, path: &PathBuf) {
    let mut writer = table::CsvWriter::new(File::create(path).unwrap()).unwrap();
    writer.push(rows).unwrap();
    writer.finish().unwrap().sync_all().unwrap();
}

fn sweep_write(c: &mut Criterion) {
    let rows = rows();
    let metadata = vec![("grid".to_owned(), GRID.to_owned())];
    let dir = folder();
    let (parquet, csv) = (dir.join("sweep-1e6.parquet"), dir.join("sweep-1e6.csv"));
    let mut group = c.benchmark_group("sweep_write");
    group
        .sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .measurement_time(Duration::from_secs(10));
    group.bench_function("parquet_1e6", |b| {
        b.iter_batched(
            || rows.clone(),
            |r| write_parquet(black_box(r), &parquet, &metadata),
            BatchSize::PerIteration,
        );
    });
    group.bench_function("csv_1e6", |b| b.iter(|| write_csv(black_box(&rows), &csv)));
    group.finish();
    let size = |p: &PathBuf| std::fs::metadata(p).unwrap().len();
    #[allow(clippy::print_stdout)]
    {
        println!(
            "sweep table, 1e6 rows: Parquet {} bytes, CSV {} bytes, CSV / Parquet = {:.2}",
            size(&parquet),
            size(&csv),
            size(&csv) as f64 / size(&parquet) as f64
        );
    }
}

criterion_group!(benches, sweep_write);
criterion_main!(benches);
