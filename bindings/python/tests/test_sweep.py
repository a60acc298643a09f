"""Sweeps: the same grid whole, in shards and from the Rust command line gives identical numbers."""

import numpy as np
import pytest

import stay_cable as sc

SPEC = """
cable = "light"
wind_speed_mps = { start = 5.0, stop = 16.0, count = 45 }
characteristic_radius_m = { start = 0.0, stop = 0.08, count = 9 }
"""


def same(a, b):
    for key in a:
        if key == "outcome":
            assert list(a[key]) == list(b[key])
        else:
            assert np.array_equal(np.asarray(a[key]), np.asarray(b[key]), equal_nan=True), key


def test_shards_cover_the_grid_and_agree_with_the_whole(light):
    grid = sc.SweepGrid(light, SPEC)
    whole = grid.evaluate(0, len(grid))
    ranges = [grid.shard(k, 4) for k in range(4)]
    assert ranges[0][0] == 0 and ranges[-1][1] == len(grid)
    assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:]))
    same(sc._sweep.concatenate([grid.evaluate(*r, threads=1) for r in ranges]), whole)
    assert set(whole["outcome"]) == {"stable", "unstable", "no_equilibrium"}
    none = np.asarray(whole["outcome"]) == "no_equilibrium"
    assert np.isnan(whole["stability_index"][none]).all()
    assert np.isfinite(whole["stability_index"][~none]).all()


def test_the_dataset_carries_units_and_provenance(light):
    pytest.importorskip("xarray")
    ds = sc.stability_map(light, np.linspace(9.0, 16.0, 15), [0.0, 0.01, 0.02])
    assert ds["stability_index"].dims == (
        "structural_damping_scale", "wind_speed_mps", "characteristic_radius_m",
    )
    assert ds["wind_speed_mps"].attrs["units"] == "m/s"
    assert "phi0_rule" in ds.attrs and "coefficients_fingerprint" in ds.attrs
    direct = sc.analyse(light, ds["wind_speed_mps"].values[:, None], ds["characteristic_radius_m"].values[None, :])
    assert np.array_equal(ds["stability_index"].values[0], direct.stability_index)


def test_the_rust_command_line_sweep_is_the_same_grid(tmp_path, stay_cable_cli, light):
    pq = pytest.importorskip("pyarrow.parquet")
    spec = tmp_path / "grid.toml"
    spec.write_text(SPEC)
    out = tmp_path / "out"
    stay_cable_cli("sweep", "--grid", str(spec), "--out", str(out))
    table = pq.read_table(out / "sweep.parquet").to_pydict()
    grid = sc.SweepGrid(light, SPEC)
    mine = grid.evaluate(0, len(grid))
    for key in mine:
        theirs = [np.nan if v is None else v for v in table[key]] if key != "outcome" else table[key]
        if key == "outcome":
            assert list(theirs) == list(mine[key])
        else:
            assert np.array_equal(np.asarray(theirs, dtype=float), np.asarray(mine[key], dtype=float), equal_nan=True), key
    metadata = pq.read_metadata(out / "sweep.parquet").metadata
    assert metadata[b"coefficients_fingerprint"].decode() == grid.provenance()["coefficients_fingerprint"]
