"""Sweeps and vortex ensembles on a Dask cluster (``pip install stay-cable[distributed]``).

The same code runs on a ``LocalCluster`` and on Slurm through ``dask_jobqueue.SLURMCluster``;
only the ``Client`` differs (see ``docs/scaling.md``). Every task calls the Rust library with the
GIL released on ``threads_per_task`` threads (one by default, so that workers with one thread
per core do not oversubscribe), and a point's numbers do not depend on which task computed it:
a sweep gathered here equals the same grid evaluated whole or in shards by
``stay-cable sweep``.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ._stay_cable import CoefficientTable, Scenario, SweepGrid, tabulate
from ._sweep import concatenate, to_dataset
from .errors import InvalidParameterError

__all__ = ["MIN_CHUNK", "sweep_rows", "linear_sweep", "vortex_runs", "default_table", "write"]

MIN_CHUNK = 10_000
"""Fewest points per sweep task: about 0.1 s of work per core, well above Dask's per-task
overhead of about 1 ms."""


def _chunks(n: int, chunk_size: int) -> List[Tuple[int, int]]:
    if chunk_size < MIN_CHUNK:
        raise InvalidParameterError(
            f"chunk_size = {chunk_size}: must be >= {MIN_CHUNK} (smaller tasks cost more in "
            "scheduling than they compute)"
        )
    return [(start, min(start + chunk_size, n)) for start in range(0, n, chunk_size)]


def _evaluate(grid: SweepGrid, start: int, stop: int, threads: int) -> Dict[str, Any]:
    return grid.evaluate(start, stop, threads)


def sweep_rows(
    client: Any, grid: SweepGrid, *, chunk_size: int = MIN_CHUNK, threads_per_task: int = 1
) -> Dict[str, Any]:
    """Evaluate every point of ``grid`` on the cluster in chunks of ``chunk_size`` points, and
    gather the long-format columns in grid order."""
    shared = client.scatter(grid, broadcast=True)
    futures = [
        client.submit(_evaluate, shared, start, stop, threads_per_task, pure=False)
        for start, stop in _chunks(len(grid), chunk_size)
    ]
    return concatenate(client.gather(futures))


def linear_sweep(
    client: Any, grid: SweepGrid, *, chunk_size: int = MIN_CHUNK, threads_per_task: int = 1
):
    """:func:`sweep_rows` as an ``xarray.Dataset`` on the grid's axes."""
    return to_dataset(
        grid, sweep_rows(client, grid, chunk_size=chunk_size, threads_per_task=threads_per_task)
    )


def _run(scenario: Scenario, phi_deg: Optional[float], options: Dict[str, Any]) -> Dict[str, Any]:
    return scenario.fixed_rivulet_run(phi_deg, **options)


def vortex_runs(
    client: Any,
    scenario: Scenario,
    angles_deg: Sequence[Optional[float]],
    *,
    threads_per_task: int = 1,
    **options: Any,
) -> List[Dict[str, Any]]:
    """One task per fixed-rivulet run (``None``: the plain cylinder), in the order given;
    ``options`` are those of :meth:`Scenario.fixed_rivulet_run`."""
    options = dict(options, threads=threads_per_task)
    shared = client.scatter(scenario, broadcast=True)
    futures = [client.submit(_run, shared, phi, options, pure=False) for phi in angles_deg]
    return client.gather(futures)


def default_table(
    client: Any,
    scenario: Scenario,
    angles_deg: Sequence[float],
    *,
    U_mps: float = 10.5,
    transient_s: float = 1.0,
    average_s: float = 2.0,
    time_step_factor: Optional[float] = None,
    threads_per_task: int = 1,
) -> Tuple[CoefficientTable, Any]:
    """The default coefficient set's generation on the cluster: at every angle a run at the
    scenario's time step and one at twice it (two tasks per angle), combined by
    :func:`stay_cable.tabulate` (fine mean; half-width sqrt(ci95^2 + GCI^2)). Returns the table
    (with its 95 % intervals) and an ``xarray.Dataset`` of the runs' averages."""
    import xarray as xr

    angles = [float(a) for a in angles_deg]
    if not angles:
        raise InvalidParameterError("angles_deg is empty: must have at least one angle")
    base = scenario.time_step_factor if time_step_factor is None else float(time_step_factor)
    options = dict(U_mps=U_mps, transient_s=transient_s, average_s=average_s, history=False)
    jobs = [(phi, factor) for phi in angles for factor in (base, 2.0 * base)]
    shared = client.scatter(scenario, broadcast=True)
    futures = [
        client.submit(
            _run, shared, phi, dict(options, time_step_factor=factor, threads=threads_per_task),
            pure=False,
        )
        for phi, factor in jobs
    ]
    runs = client.gather(futures)
    fine, coarse = runs[0::2], runs[1::2]
    columns: Dict[str, List[float]] = {}
    for name in ("C_l", "C_d", "C_m"):
        values = [tabulate(f[name], c[name]) for f, c in zip(fine, coarse)]
        columns[name] = [v["mean"] for v in values]
        columns[f"{name}_ci95"] = [v["ci95"] for v in values]
    table = CoefficientTable.from_arrays(
        np.asarray(angles),
        *(np.asarray(columns[n]) for n in ("C_l", "C_d", "C_m")),
        **{f"{n}_ci95": np.asarray(columns[f"{n}_ci95"]) for n in ("C_l", "C_d", "C_m")},
        source="stay_cable.distributed.default_table: fixed-rivulet vortex runs on Dask",
        method=(
            f"time-averaged over {average_s} s after {transient_s} s at U = {U_mps} m/s; "
            "95 % half-width sqrt(ci95^2 + GCI^2), GCI from the run at twice the time step"
        ),
        angle_convention="alpha clockwise from the wind to the rivulet",
    )
    dataset = xr.Dataset(
        {name: (("alpha_deg",), np.asarray(v)) for name, v in columns.items()},
        coords={"alpha_deg": np.asarray(angles)},
        attrs={"source": table.provenance["source"], "method": table.provenance["method"]},
    )
    dataset["alpha_deg"].attrs["units"] = "degree"
    return table, dataset


def write(data: Any, path: str) -> None:
    """Write a Dataset or a long-format DataFrame to ``path``: ``.parquet`` (long format, the
    Dataset's attributes in the file's key-value metadata; needs pyarrow) or ``.nc`` (NetCDF;
    needs scipy or netCDF4). Written to a temporary name first, then renamed."""
    import os

    tmp = f"{path}.part"
    if path.endswith(".parquet"):
        import pyarrow as pa
        import pyarrow.parquet as pq

        frame = data.to_dataframe().reset_index() if hasattr(data, "to_dataframe") else data
        attrs = getattr(data, "attrs", {}) or {}
        table = pa.Table.from_pandas(frame, preserve_index=False)
        metadata = dict(table.schema.metadata or {})
        metadata.update({str(k).encode(): str(v).encode() for k, v in attrs.items()})
        pq.write_table(table.replace_schema_metadata(metadata), tmp)
    elif path.endswith(".nc"):
        data.to_netcdf(tmp)
    else:
        raise InvalidParameterError(f"path = {path!r}: must end in .parquet or .nc")
    os.replace(tmp, path)
