"""Type stubs of the compiled core (``stay_cable._stay_cable``). SI units; ``_deg`` in degrees."""

from os import PathLike
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

class CableParams:
    """Cable section and rivulet parameters (defaults: the paper's lightly damped cable)."""

    def __init__(
        self,
        diameter: Optional[float] = None,
        mass: Optional[float] = None,
        rivulet_mass: Optional[float] = None,
        air_density: Optional[float] = None,
        stiffness_x: Optional[float] = None,
        frequency_ratio: Optional[float] = None,
        damping_x: Optional[float] = None,
        damping_y: Optional[float] = None,
        damping_rivulet: Optional[float] = None,
        gravity: Optional[float] = None,
        omega_override: Optional[float] = None,
    ) -> None: ...
    @staticmethod
    def light() -> CableParams: ...
    @staticmethod
    def heavy() -> CableParams: ...
    @property
    def diameter(self) -> float: ...
    @property
    def mass(self) -> float: ...
    @property
    def rivulet_mass(self) -> float: ...
    @property
    def air_density(self) -> float: ...
    @property
    def stiffness_x(self) -> float: ...
    @property
    def frequency_ratio(self) -> float: ...
    @property
    def damping_x(self) -> float: ...
    @property
    def damping_y(self) -> float: ...
    @property
    def damping_rivulet(self) -> float: ...
    @property
    def gravity(self) -> float: ...
    @property
    def omega_override(self) -> Optional[float]: ...
    @property
    def omega(self) -> float: ...
    @property
    def radius(self) -> float: ...
    def to_dict(self) -> Dict[str, Optional[float]]: ...
    def replace(self, **changes: Optional[float]) -> CableParams: ...

class CoefficientTable:
    """C_l, C_d, C_m against the rivulet angle, with provenance and optional 95 % intervals."""

    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> CoefficientTable: ...
    @staticmethod
    def from_csv_text(text: str, name: str = "<text>") -> CoefficientTable: ...
    @staticmethod
    def from_arrays(
        alpha_deg: ArrayLike,
        C_l: ArrayLike,
        C_d: ArrayLike,
        C_m: ArrayLike,
        *,
        C_l_ci95: Optional[ArrayLike] = None,
        C_d_ci95: Optional[ArrayLike] = None,
        C_m_ci95: Optional[ArrayLike] = None,
        source: str,
        method: str = "",
        angle_convention: str = "",
    ) -> CoefficientTable: ...
    @staticmethod
    def project_default() -> CoefficientTable: ...
    @property
    def alpha_deg(self) -> FloatArray: ...
    @property
    def C_l(self) -> FloatArray: ...
    @property
    def C_d(self) -> FloatArray: ...
    @property
    def C_m(self) -> FloatArray: ...
    @property
    def intervals(self) -> Optional[Dict[str, FloatArray]]: ...
    @property
    def provenance(self) -> Dict[str, str]: ...
    def to_csv(self) -> str: ...
    def __len__(self) -> int: ...

class Phi0Table:
    """A measured equilibrium angle phi0 against the wind speed U."""

    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> Phi0Table: ...
    @staticmethod
    def from_arrays(U_mps: ArrayLike, phi0_deg: ArrayLike, *, source: str, method: str = "") -> Phi0Table: ...
    @property
    def U_mps(self) -> FloatArray: ...
    @property
    def phi0_deg(self) -> FloatArray: ...
    @property
    def provenance(self) -> Dict[str, str]: ...
    def __len__(self) -> int: ...

class Scenario:
    """A cable, a coefficient set with its fit, a phi0(U) rule and a vortex configuration.

    ``fit``: "auto", "interpolating_spline", "smoothing_spline:LAMBDA", "polynomial:N",
    "fourier:N". Without ``coefficients``, the project's default set; without ``phi0``, the
    frictionless equilibrium of the set.
    """

    def __init__(
        self,
        cable: Optional[CableParams] = None,
        coefficients: Optional[CoefficientTable] = None,
        phi0: Optional[Phi0Table] = None,
        *,
        fit: str = "auto",
        phi_star_deg: float = 35.0,
    ) -> None: ...
    @property
    def cable(self) -> CableParams: ...
    @property
    def phi0_rule(self) -> str: ...
    @property
    def coefficients_source(self) -> str: ...
    @property
    def time_step_factor(self) -> float: ...
    def coefficients(self, alpha_deg: npt.NDArray[np.float64]) -> Dict[str, FloatArray]: ...
    def fixed_rivulet_run(
        self,
        phi_deg: Optional[float],
        *,
        U_mps: float = 10.5,
        time_step_factor: Optional[float] = None,
        transient_s: float = 0.5,
        average_s: float = 1.0,
        history: bool = True,
        threads: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def film_rule(
        self,
        U_mps: npt.NDArray[np.float64],
        rain_mm_per_h: float,
        *,
        inclination_deg: float = 30.0,
        station_m: float = 100.0,
        mean_load: str = "vortex",
        threads: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def film_on_moving_cable(
        self,
        U_mps: float,
        rain_mm_per_h: float,
        *,
        duration_s: float = 60.0,
        coupling_interval_s: float = 0.005,
        rivulet: str = "film",
        inclination_deg: float = 30.0,
        station_m: float = 100.0,
        mean_load: str = "vortex",
        film_cells: int = 512,
        initial: Tuple[float, float] = (0.0, 0.01),
        threads: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def coupled_run(
        self,
        U_mps: float,
        duration_s: float,
        *,
        forces: str = "quasi_steady",
        initial: Tuple[float, float, float] = (0.0, 0.01, 0.0),
        step_s: float = 0.001,
        threads: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def _analyse(
        self,
        U_mps: FloatArray,
        R_c_m: FloatArray,
        phi0_deg: Optional[FloatArray] = None,
        threads: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def _equilibrium(self, U_mps: FloatArray, threads: Optional[int] = None) -> Dict[str, Any]: ...

class SweepGrid:
    """A linear sweep grid on a scenario, described by TOML."""

    def __init__(self, scenario: Scenario, spec_toml: str) -> None: ...
    def __len__(self) -> int: ...
    @property
    def shape(self) -> Tuple[int, int, int, int]: ...
    @property
    def spec(self) -> str: ...
    def shard(self, index: int, count: int) -> Tuple[int, int]: ...
    def evaluate(self, start: int, stop: int, threads: Optional[int] = None) -> Dict[str, Union[FloatArray, List[str]]]: ...
    def provenance(self) -> Dict[str, str]: ...

def tabulate(fine: Dict[str, float], coarse: Dict[str, float]) -> Dict[str, float]: ...
def assess_strips(
    scenario: Scenario,
    path: str,
    U_mps: npt.NDArray[np.float64],
    *,
    strips: int = 40,
    wind_profile: str = "uniform",
    reference_height_m: float = 10.0,
    deck_height_m: float = 10.0,
    threads: Optional[int] = None,
) -> List[Dict[str, Any]]: ...
