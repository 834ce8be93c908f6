# SPDX-License-Identifier: LGPL-2.1-or-later
"""Checks of the public API's arguments, made once at the API edge (freecad_aesthetic's
functions, fc/segments.py, the make_* functions): a bad argument raises TypeError (wrong kind)
or ValueError (right kind, bad value) whose message names the function, the argument, what it
got and what it accepts, before numpy, scipy or OCC see it.

No FreeCAD import: a FreeCAD Vector is recognised by its x, y, z attributes."""
import math
import numbers
from collections.abc import Iterable, Mapping, Sequence

import numpy as np

MAX_COORDINATE = 1e100     # mm: far beyond any model, far below where squares overflow
VECTOR = "a 3-vector of finite numbers (a FreeCAD Vector or a sequence of 2 or 3 numbers)"


def _is_real(value):
    """A real number that is not a bool (True would silently count as 1)."""
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def vector(where, name, value):
    """value as a tuple of 3 floats (2 coordinates get z = 0)."""
    if all(hasattr(value, axis) for axis in "xyz") and not isinstance(value, np.ndarray):
        coordinates = (value.x, value.y, value.z)
    elif isinstance(value, (Sequence, np.ndarray)) and not isinstance(value, (str, bytes)):
        coordinates = tuple(np.ravel(value)) if isinstance(value, np.ndarray) else tuple(value)
    else:
        raise TypeError(f"{where}: {name} must be {VECTOR}, got {value!r}")
    if len(coordinates) not in (2, 3) or not all(map(_is_real, coordinates)):
        raise TypeError(f"{where}: {name} must be {VECTOR}, got {value!r}")
    if not all(math.isfinite(x) for x in coordinates):
        raise ValueError(f"{where}: {name} must be {VECTOR}, got {value!r}: a NaN or "
                         "infinite coordinate")
    return tuple(float(x) for x in coordinates) + (0.0,) * (3 - len(coordinates))


def real(where, name, value, optional=False, positive=False):
    """value as a float: a finite real number (not a bool), > 0 if positive; None passes
    through if optional."""
    if value is None and optional:
        return None
    kind = "a positive finite number" if positive else "a finite real number"
    accepts = kind + (" or None" if optional else "")
    if not _is_real(value):
        raise TypeError(f"{where}: {name} must be {accepts}, got {value!r}")
    if not math.isfinite(value) or (positive and not value > 0):
        raise ValueError(f"{where}: {name} must be {accepts}, got {value!r}")
    return float(value)


def flag(where, name, value):
    """A bool (numpy's too): 1 or "no" would pass a truth test and mean something else."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"{where}: {name} must be True or False, got {value!r}")


def tolerance(where, value, known):
    """None, or a dict whose keys are among `known` and whose values are positive finite
    numbers, as a dict of floats."""
    if value is None:
        return None
    if not isinstance(value, Mapping):
        raise TypeError(f"{where}: tolerance must be None or a dict with keys among "
                        f"{sorted(known)}, got {value!r}")
    unknown = sorted(map(str, set(value) - set(known)))
    if unknown:
        raise ValueError(f"{where}: unknown tolerance key(s) {unknown}; the keys are "
                         f"{sorted(known)}")
    return {key: real(where, f"tolerance[{key!r}]", v, positive=True)
            for key, v in value.items()}


def name(where, value, optional=False):
    """A str (None passes through if optional)."""
    if (value is None and optional) or isinstance(value, str):
        return value
    raise TypeError(f"{where}: name must be a string{' or None' if optional else ''}, "
                    f"got {value!r}")


def hermite_ends(where, p0, t0, p1, t1):
    """The G1 data p0, t0, p1, t1 as four 3-tuples of floats.  Points must lie within
    MAX_COORDINATE of the origin (the solvers square lengths: beyond ~1e154 they overflow);
    a tangent, whose length is ignored, is divided by its largest coordinate, so that one of
    any length (1e-200 or 1e300) keeps its direction through the solvers' norms."""
    ends = []
    for name, value in (("p0", p0), ("t0", t0), ("p1", p1), ("t1", t1)):
        v = vector(where, name, value)
        largest = max(map(abs, v))
        if name.startswith("p") and largest > MAX_COORDINATE:
            raise ValueError(f"{where}: {name} must have coordinates within "
                             f"±{MAX_COORDINATE:g}, got {value!r}")
        if name.startswith("t") and largest > 0:
            v = tuple(x / largest for x in v)
        ends.append(v)
    return ends


def array(where, name, value, accepts):
    """value (a sequence or array of real numbers, not bools) as a float array; its shape and
    finiteness are the receiver's to check (`accepts` says what it takes)."""
    try:
        raw = None if isinstance(value, (str, bytes)) else np.asarray(value)
    except ValueError:      # ragged nesting
        raw = None
    if raw is None or raw.dtype.kind not in "iuf" or raw.ndim == 0:
        raise TypeError(f"{where}: {name} must be {accepts}, got {value!r}")
    return raw.astype(float)


def whole(where, name, value, low):
    """A whole number >= low (not a bool)."""
    if not isinstance(value, numbers.Integral) or isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{where}: {name} must be a whole number >= {low}, got {value!r}")
    if value < low:
        raise ValueError(f"{where}: {name} must be a whole number >= {low}, got {value!r}")
    return int(value)


def items(where, name, value, accepts):
    """value (a list, tuple or other iterable, not a string) as a list."""
    if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
        raise TypeError(f"{where}: {name} must be {accepts}, got {value!r}")
    return list(value)
