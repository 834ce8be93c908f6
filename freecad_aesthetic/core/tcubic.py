"""The Tschirnhausen cubic (T-cubic) of paper 000 and its affine images.

    x = 3 t^2 - 9,  y = -t^3 + 3 t,   mapped by [[a, 0], [c, 1]]:  X = a x,  Y = c x + y.

Every segment [t0, t1] is an exact polynomial cubic, hence a Bezier curve with 4 poles.
"""
import numpy as np


def power_coefficients(t0, t1):
    """Coefficients (ascending powers of s in [0, 1], t = t0 + (t1 - t0) s) of x and y."""
    h = t1 - t0
    x = [3 * t0 ** 2 - 9, 6 * t0 * h, 3 * h ** 2, 0.0]
    y = [-t0 ** 3 + 3 * t0, 3 * h - 3 * t0 ** 2 * h, -3 * t0 * h ** 2, -h ** 3]
    return np.array(x), np.array(y)


# Bezier poles of a cubic from its ascending power coefficients on [0, 1].
_POWER_TO_BEZIER = np.array([[1, 0, 0, 0], [1, 1 / 3, 0, 0], [1, 2 / 3, 1 / 3, 0], [1, 1, 1, 1]])


def bezier_poles(t0, t1, a=1.0, c=0.0):
    """The 4 Bezier poles (planar, shape (4, 2)) of the affine T-cubic on [t0, t1]."""
    if not t1 > t0:
        raise ValueError(f"need t0 < t1, got [{t0}, {t1}]")
    x, y = power_coefficients(t0, t1)
    bx, by = _POWER_TO_BEZIER @ x, _POWER_TO_BEZIER @ y
    return np.column_stack([a * bx, c * bx + by])
