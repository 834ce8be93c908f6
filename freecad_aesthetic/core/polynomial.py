"""Batched polynomial algebra on the per-span coefficient arrays of a piecewise polynomial.

Arrays follow `scipy.interpolate.PPoly`: axis 0 holds the coefficients, highest power first;
axis 1 runs over the spans; further axes are vector components.  Every span is parameterised
by a local variable tau in [0, 1], which keeps the coefficients of all spans comparable.
"""
import numpy as np


def degree(p):
    return p.shape[0] - 1


def multiply(a, b):
    """Product of two batched polynomials (span by span, component by component)."""
    shape = (a.shape[0] + b.shape[0] - 1,) + np.broadcast_shapes(a.shape[1:], b.shape[1:])
    out = np.zeros(shape, dtype=np.result_type(a, b))
    for i in range(a.shape[0]):
        out[i:i + b.shape[0]] += a[i] * b
    return out


def add(*terms):
    """Sum of batched polynomials of possibly different degrees."""
    size = max(t.shape[0] for t in terms)
    shape = (size,) + np.broadcast_shapes(*(t.shape[1:] for t in terms))
    out = np.zeros(shape, dtype=np.result_type(*terms))
    for t in terms:
        out[size - t.shape[0]:] += t
    return out


def derivative(p):
    n = degree(p)
    if n == 0:
        return np.zeros_like(p)
    powers = np.arange(n, 0, -1, dtype=float).reshape((n,) + (1,) * (p.ndim - 1))
    return p[:-1] * powers


def cross2(a, b):
    """Scalar cross product a_x b_y - a_y b_x of planar batched polynomial vectors."""
    return add(multiply(a[..., 0], b[..., 1]), -multiply(a[..., 1], b[..., 0]))


def cross3(a, b):
    return np.stack([add(multiply(a[..., i], b[..., j]), -multiply(a[..., j], b[..., i]))
                     for i, j in ((1, 2), (2, 0), (0, 1))], axis=-1)


def dot(a, b):
    return add(*(multiply(a[..., i], b[..., i]) for i in range(a.shape[-1])))


def bound(p):
    """Per-span bound of |p(tau)| on [0, 1]: the sum of the absolute coefficients."""
    b = np.abs(p).sum(axis=0)
    return b if b.ndim == 1 else b.sum(axis=tuple(range(1, b.ndim)))


def negligible(p, scale, rtol):
    """Spans on which p vanishes up to rounding, relative to `scale` (a per-span bound)."""
    return bound(p) <= rtol * scale
