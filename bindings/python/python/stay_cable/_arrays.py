"""Argument checks shared by the wrappers: numeric dtypes only, broadcastable shapes, finite."""

from __future__ import annotations

from typing import Any, Tuple

import numpy as np

from .errors import InvalidParameterError


def as_float_array(name: str, value: Any) -> np.ndarray:
    """``value`` as a float64 array, refusing non-numeric dtypes, empty and non-finite input."""
    array = np.asarray(value)
    if array.dtype.kind not in "fiu":
        raise InvalidParameterError(
            f"{name} has dtype {array.dtype}: must be real numbers (float or int)"
        )
    array = array.astype(np.float64, copy=False)
    if array.size == 0:
        raise InvalidParameterError(f"{name} is empty: must have at least one value")
    bad = ~np.isfinite(array)
    if bad.any():
        where = tuple(int(i) for i in np.argwhere(bad)[0])
        raise InvalidParameterError(f"{name}[{where}] = {array[where]}: must be finite")
    return array


def broadcast(**arrays: np.ndarray) -> Tuple[Tuple[int, ...], list]:
    """Broadcast named arrays together; the shape and the flat contiguous arrays."""
    try:
        shaped = np.broadcast_arrays(*arrays.values())
    except ValueError:
        shapes = ", ".join(f"{k} {v.shape}" for k, v in arrays.items())
        raise InvalidParameterError(f"shapes do not broadcast: {shapes}") from None
    shape = shaped[0].shape
    return shape, [np.ascontiguousarray(a).reshape(-1) for a in shaped]


def axis(name: str, value: Any) -> np.ndarray:
    """A 1-D axis of a grid."""
    array = np.atleast_1d(as_float_array(name, value))
    if array.ndim != 1:
        raise InvalidParameterError(f"{name} has shape {array.shape}: must be one-dimensional")
    return array
