"""Exceptions of :mod:`stay_cable`.

Every error of the Rust library arrives as one of these classes, chosen by its kind, with the
Rust error's message (which names the argument and the value). All derive from
:class:`StayCableError`; most also from the built-in class a Python user would expect, so
``except ValueError`` keeps working. An error of one point of a batch carries its ``index``.
"""

from __future__ import annotations

from typing import Optional

__all__ = [
    "StayCableError",
    "InvalidParameterError",
    "DataError",
    "DataFileError",
    "OutOfRangeError",
    "NoEquilibriumError",
    "NumericalError",
]


class StayCableError(Exception):
    """Base class of every error raised by :mod:`stay_cable`."""

    index: Optional[int] = None
    """The index of the failed point of a batch, when the error belongs to one."""


class InvalidParameterError(StayCableError, ValueError):
    """A parameter, argument, array or grid outside its range (the message names it)."""


class DataError(StayCableError, ValueError):
    """A coefficient or phi0 table that cannot be used, or a fit that fails on it."""


class DataFileError(StayCableError, OSError):
    """A data file that cannot be read."""


class OutOfRangeError(StayCableError, ValueError):
    """A query outside the range of the data (an angle beyond the coefficient table)."""


class NoEquilibriumError(StayCableError):
    """The rivulet has no unique equilibrium angle at the wind speed asked for."""


class NumericalError(StayCableError, ArithmeticError):
    """A computation that failed numerically (non-finite values, no convergence)."""
