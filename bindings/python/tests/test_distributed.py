"""Dask: a 2-worker LocalCluster gives the numbers of a serial run."""

import numpy as np
import pytest

import stay_cable as sc

distributed = pytest.importorskip("distributed")
from stay_cable import distributed as scd  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


SPEC = """
cable = "light"
structural_damping_scale = [1.0, 2.0]
wind_speed_mps = { start = 5.0, stop = 16.0, count = 221 }
characteristic_radius_m = { start = 0.0, stop = 0.08, count = 81 }
"""


def test_a_sweep_on_dask_equals_the_serial_sweep(client, light, tmp_path):
    grid = sc.SweepGrid(light, SPEC)
    assert len(grid) == 2 * 221 * 81
    on_dask = scd.sweep_rows(client, grid, chunk_size=10_000)
    serial = grid.evaluate(0, len(grid))
    for key in serial:
        if key == "outcome":
            assert list(on_dask[key]) == list(serial[key])
        else:
            assert np.array_equal(on_dask[key], serial[key], equal_nan=True), key
    ds = sc.to_dataset(grid, on_dask)
    scd.write(ds, str(tmp_path / "sweep.parquet"))
    pq = pytest.importorskip("pyarrow.parquet")
    assert pq.read_metadata(tmp_path / "sweep.parquet").num_rows == len(grid)


def test_small_chunks_are_refused(client, light):
    with pytest.raises(sc.InvalidParameterError, match="chunk_size"):
        scd.sweep_rows(client, sc.SweepGrid(light, SPEC), chunk_size=100)


def test_the_default_table_on_dask_equals_the_serial_runs(client, light):
    angles = [40.0, 50.0, 60.0]
    options = dict(transient_s=0.1, average_s=0.3, time_step_factor=0.2)
    table, ds = scd.default_table(client, light, angles, **options)
    for i, phi in enumerate(angles):
        fine = light.fixed_rivulet_run(phi, transient_s=0.1, average_s=0.3, time_step_factor=0.2, history=False)
        coarse = light.fixed_rivulet_run(phi, transient_s=0.1, average_s=0.3, time_step_factor=0.4, history=False)
        expected = sc.tabulate(fine["C_m"], coarse["C_m"])
        assert table.C_m[i] == expected["mean"]
        assert table.intervals["C_m_ci95"][i] == expected["ci95"]
        assert ds["C_m_ci95"].values[i] == expected["ci95"]
