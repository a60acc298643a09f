"""Sweeps as tables: a grid description from arrays, long-format rows as a pandas DataFrame,
and the gridded ``xarray.Dataset`` with units and provenance in its attributes."""

from __future__ import annotations

from typing import Any, Dict, Optional

import numpy as np

from ._arrays import axis
from ._stay_cable import Scenario, SweepGrid
from .errors import InvalidParameterError

UNITS = {
    "structural_damping_scale": "1",
    "wind_speed_mps": "m/s",
    "characteristic_radius_m": "m",
    "phi0_deg": "degree",
    "stability_index": "1 (Lambda, per unit of dimensionless time omega T)",
    "growth_rate_per_s": "1/s",
    "mode_character": "1 (delta: 0 cable-like, 1 rivulet-like)",
}

DESCRIPTIONS = {
    "structural_damping_scale": "factor s on the structural damping c_x, c_y",
    "wind_speed_mps": "mean wind speed U",
    "characteristic_radius_m": "characteristic radius R_c of eq. (16)",
    "phi0_deg": "equilibrium rivulet angle phi0, clockwise from the wind",
    "stability_index": "stability index Lambda = max Re(lambda) of G (eq. 39)",
    "growth_rate_per_s": "Lambda omega: growth rate of the leading mode in physical time",
    "mode_character": "torsional content delta of the leading mode (eq. 40)",
    "outcome": "stable, unstable, or no_equilibrium (no phi0 at this U: no analysis)",
}


def _toml_list(values: np.ndarray) -> str:
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def grid_spec(
    U_mps: Any,
    R_c_m: Any = 0.0,
    *,
    phi0_deg: Optional[Any] = None,
    structural_damping_scale: Any = 1.0,
    cable: str = "scenario",
) -> str:
    """The TOML description of a grid over these axes (phi0 from the scenario's rule when
    ``phi0_deg`` is None; the scenario's cable unless ``cable`` is "light" or "heavy")."""
    if cable not in ("scenario", "light", "heavy"):
        raise InvalidParameterError(f'cable = {cable!r}: must be "scenario", "light" or "heavy"')
    lines = [
        f'cable = "{cable}"',
        f"structural_damping_scale = {_toml_list(axis('structural_damping_scale', structural_damping_scale))}",
        f"wind_speed_mps = {_toml_list(axis('U_mps', U_mps))}",
        f"characteristic_radius_m = {_toml_list(axis('R_c_m', R_c_m))}",
    ]
    if phi0_deg is not None:
        lines.append(f"phi0_deg = {_toml_list(axis('phi0_deg', phi0_deg))}")
    return "\n".join(lines) + "\n"


def rows_frame(columns: Dict[str, Any]):
    """Long-format rows (the dict of :meth:`SweepGrid.evaluate`, or several concatenated) as a
    pandas DataFrame indexed by grid index, ``outcome`` categorical."""
    import pandas as pd

    frame = pd.DataFrame({k: v for k, v in columns.items()})
    frame["outcome"] = pd.Categorical(
        frame["outcome"], categories=["stable", "unstable", "no_equilibrium"]
    )
    return frame.set_index("index")


def concatenate(parts: list) -> Dict[str, Any]:
    """Join the column dicts of consecutive index ranges."""
    if not parts:
        raise InvalidParameterError("no rows to join: need at least one evaluated range")
    out: Dict[str, Any] = {}
    for key in parts[0]:
        if key == "outcome":
            out[key] = [w for p in parts for w in p[key]]
        else:
            out[key] = np.concatenate([p[key] for p in parts])
    return out


def to_dataset(grid: SweepGrid, columns: Dict[str, Any]):
    """The rows of a whole grid as an ``xarray.Dataset`` on its axes (phi0 an axis, or a
    variable over U when it follows the rule), units and provenance in the attributes."""
    import xarray as xr

    n_s, n_u, n_r, n_a = grid.shape
    index = np.asarray(columns["index"])
    if index.size != len(grid) or not np.array_equal(index, np.arange(len(grid))):
        raise InvalidParameterError(
            f"rows cover {index.size} of {len(grid)} points: a dataset needs the whole grid in order"
        )
    follows_rule = "phi0_deg = " not in grid.spec or 'phi0_deg = "equilibrium"' in grid.spec
    shape = (n_s, n_u, n_r, n_a)
    dims = ("structural_damping_scale", "wind_speed_mps", "characteristic_radius_m", "phi0_deg")

    def grid_of(name):
        return np.asarray(columns[name]).reshape(shape)

    coords = {
        "structural_damping_scale": grid_of("structural_damping_scale")[:, 0, 0, 0],
        "wind_speed_mps": grid_of("wind_speed_mps")[0, :, 0, 0],
        "characteristic_radius_m": grid_of("characteristic_radius_m")[0, 0, :, 0],
    }
    data = {}
    names = ["stability_index", "growth_rate_per_s", "mode_character"]
    if follows_rule:
        dims = dims[:3]
        data["phi0_deg"] = (("wind_speed_mps",), grid_of("phi0_deg")[0, :, 0, 0])
        for name in names:
            data[name] = (dims, grid_of(name)[..., 0])
        outcome = np.asarray(columns["outcome"], dtype=object).reshape(shape)[..., 0]
    else:
        coords["phi0_deg"] = grid_of("phi0_deg")[0, 0, 0, :]
        for name in names:
            data[name] = (dims, grid_of(name))
        outcome = np.asarray(columns["outcome"], dtype=object).reshape(shape)
    data["outcome"] = (dims, outcome.astype(str))
    dataset = xr.Dataset(data, coords=coords, attrs=dict(grid.provenance()))
    for name in list(dataset.variables):
        if name in UNITS:
            dataset[name].attrs["units"] = UNITS[name]
        if name in DESCRIPTIONS:
            dataset[name].attrs["long_name"] = DESCRIPTIONS[name]
    return dataset


def stability_map(
    scenario: Scenario,
    U_mps: Any,
    R_c_m: Any = 0.0,
    *,
    phi0_deg: Optional[Any] = None,
    structural_damping_scale: Any = 1.0,
    threads: Optional[int] = None,
):
    """Lambda, delta and the outcome over the grid of these axes, as an ``xarray.Dataset``
    (a pandas DataFrame of long rows when xarray is not installed)."""
    grid = SweepGrid(
        scenario,
        grid_spec(U_mps, R_c_m, phi0_deg=phi0_deg, structural_damping_scale=structural_damping_scale),
    )
    columns = grid.evaluate(0, len(grid), threads)
    try:
        import xarray  # noqa: F401
    except ImportError:
        return rows_frame(columns)
    return to_dataset(grid, columns)
