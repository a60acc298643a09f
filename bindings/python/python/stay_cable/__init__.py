"""Rain-wind vibration of bridge stay cables, from Rust.

The model of Burton, Cao, Tucker and Wang (a cable section on springs with a rivulet of rain
water on its surface, in a steady wind) as implemented by the ``stay-cable`` Rust library:

* :class:`CableParams`, :class:`CoefficientTable`, :class:`Phi0Table`, :class:`Scenario`;
* :func:`analyse`: batch linear analysis (eigenvalues, Lambda, delta) over NumPy arrays;
* :func:`equilibrium`: the equilibrium rivulet angle phi0(U);
* :func:`stability_map` and :class:`SweepGrid`: sweeps as an ``xarray.Dataset``;
* :meth:`Scenario.fixed_rivulet_run`, :meth:`Scenario.coupled_run`: vortex and coupled runs;
* :meth:`Scenario.film_rule`, :meth:`Scenario.film_on_moving_cable`: the rain's film, steady and
  on the moving section;
* :func:`assess_strips`: the cables of an inventory as whole cables from strips along the span;
* :mod:`stay_cable.distributed`: the same on a Dask cluster.

Units are SI; angles in degrees where a name ends in ``_deg``. Every computation releases the
GIL; ``threads=`` sets the size of its thread pool (None: one per core).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from . import errors
from ._arrays import as_float_array, broadcast
from ._stay_cable import (
    CableParams,
    CoefficientTable,
    Phi0Table,
    Scenario,
    SweepGrid,
    __version__,
    assess_strips,
    tabulate,
)
from ._sweep import grid_spec, rows_frame, stability_map, to_dataset
from .errors import (
    DataError,
    DataFileError,
    InvalidParameterError,
    NoEquilibriumError,
    NumericalError,
    OutOfRangeError,
    StayCableError,
)

__all__ = [
    "assess_strips",
    "CableParams",
    "CoefficientTable",
    "Phi0Table",
    "Scenario",
    "SweepGrid",
    "LinearAnalysis",
    "analyse",
    "equilibrium",
    "coefficient_table_from_dataframe",
    "grid_spec",
    "rows_frame",
    "stability_map",
    "to_dataset",
    "tabulate",
    "errors",
    "StayCableError",
    "InvalidParameterError",
    "DataError",
    "DataFileError",
    "OutOfRangeError",
    "NoEquilibriumError",
    "NumericalError",
    "__version__",
]


@dataclass(frozen=True)
class LinearAnalysis:
    """The linear analysis of many operating points, arrays in the broadcast shape of the
    inputs (``eigenvalues`` with a last axis of 6, sorted by decreasing real part)."""

    phi0_deg: np.ndarray
    eigenvalues: np.ndarray
    stability_index: np.ndarray
    growth_rate_per_s: np.ndarray
    mode_character: np.ndarray

    @property
    def is_stable(self) -> np.ndarray:
        """Lambda < 0."""
        return self.stability_index < 0.0


def analyse(
    scenario: Scenario,
    U_mps: Any,
    R_c_m: Any = 0.0,
    phi0_deg: Optional[Any] = None,
    *,
    threads: Optional[int] = None,
) -> LinearAnalysis:
    """Analyse the linear model at every (U, R_c, phi0) of the broadcast arrays.

    Without ``phi0_deg``, phi0 is the scenario's equilibrium at each U (a speed without one
    raises :class:`NoEquilibriumError` naming the point; use :func:`stability_map` to keep such
    points as ``no_equilibrium``).
    """
    named = {"U_mps": as_float_array("U_mps", U_mps), "R_c_m": as_float_array("R_c_m", R_c_m)}
    if phi0_deg is not None:
        named["phi0_deg"] = as_float_array("phi0_deg", phi0_deg)
    shape, flat = broadcast(**named)
    phi0 = flat[2] if phi0_deg is not None else None
    out = scenario._analyse(flat[0], flat[1], phi0, threads)
    return LinearAnalysis(
        phi0_deg=out["phi0_deg"].reshape(shape),
        eigenvalues=out["eigenvalues"].reshape(shape + (6,)),
        stability_index=out["stability_index"].reshape(shape),
        growth_rate_per_s=out["growth_rate_per_s"].reshape(shape),
        mode_character=out["mode_character"].reshape(shape),
    )


def equilibrium(scenario: Scenario, U_mps: Any, *, threads: Optional[int] = None):
    """phi0(U) of the scenario's rule: ``(phi0_deg, has_equilibrium)`` in the shape of
    ``U_mps``; ``phi0_deg`` is NaN exactly where ``has_equilibrium`` is False."""
    speeds = as_float_array("U_mps", U_mps)
    out = scenario._equilibrium(speeds.reshape(-1), threads)
    return out["phi0_deg"].reshape(speeds.shape), out["has_equilibrium"].reshape(speeds.shape)


def coefficient_table_from_dataframe(
    frame: Any,
    *,
    source: str,
    method: str = "",
    angle_convention: str = "",
) -> CoefficientTable:
    """A :class:`CoefficientTable` from a pandas DataFrame with columns ``alpha_deg``, ``C_l``,
    ``C_d``, ``C_m`` (and optionally ``C_l_ci95``, ``C_d_ci95``, ``C_m_ci95``)."""
    missing = [c for c in ("alpha_deg", "C_l", "C_d", "C_m") if c not in frame.columns]
    if missing:
        raise InvalidParameterError(
            f"frame lacks the column(s) {', '.join(missing)}: need alpha_deg, C_l, C_d, C_m"
        )
    column = lambda name: as_float_array(name, frame[name].to_numpy())  # noqa: E731
    intervals = {
        name: column(name) for name in ("C_l_ci95", "C_d_ci95", "C_m_ci95") if name in frame.columns
    }
    return CoefficientTable.from_arrays(
        column("alpha_deg"),
        column("C_l"),
        column("C_d"),
        column("C_m"),
        source=source,
        method=method,
        angle_convention=angle_convention,
        **intervals,
    )
