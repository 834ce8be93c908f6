# SPDX-License-Identifier: LGPL-2.1-or-later
"""NURBS curves as arrays, and their exact per-span polynomial form.

A curve is (degree, flat knot vector, poles, weights).  `span_polynomials` turns it into the
homogeneous polynomials (w*x, w*y[, w*z], w) of every non-empty knot span, each in a local
variable tau in [0, 1]: the form in which curvature, its derivative and their roots are exact.
"""
import math
from fractions import Fraction

import numpy as np
from scipy.interpolate import BSpline


class DegenerateCurve(ValueError):
    """The curve is a point: its poles coincide, or its range has no length."""


class NurbsCurve:
    """A (possibly rational) B-spline curve in 2-D or 3-D.

    knots is the flat knot vector, len(poles) + degree + 1 long; the curve is defined on
    [knots[degree], knots[-degree - 1]].  Clamped, unclamped and repeated knots all work.
    closed: the curve is one whole period of a periodic curve, so the ends of its domain are
    one point, the seam, which the analysis checks like an interior knot.
    origin: added to every point; the poles are relative to it (a small curve far from the
    origin keeps its digits in its poles, and curvature does not depend on where it is).
    domain: (lo, hi) inside that range, for a trimmed curve: its spans run from lo to hi,
    broken at the knots between, each evaluated from the whole curve's polynomial, so a trim
    far shorter than the curve keeps its digits (its own poles, from knot insertion or OCC's
    segment(), would hold its curvature in differences of nearly equal numbers).
    """

    def __init__(self, degree, knots, poles, weights=None, closed=False, origin=None,
                 domain=None):
        poles = np.asarray(poles, dtype=float)
        knots = np.asarray(knots, dtype=float)
        if int(degree) != degree or degree < 1:
            raise ValueError(f"degree must be a whole number >= 1, got {degree!r}")
        self.degree = int(degree)
        if poles.ndim != 2 or poles.shape[1] not in (2, 3):
            raise ValueError(f"poles must be an (n, 2) or (n, 3) array, got shape {poles.shape}")
        if len(poles) < self.degree + 1:
            raise ValueError(f"a degree {self.degree} curve needs at least {self.degree + 1} poles, "
                             f"got {len(poles)}")
        if knots.shape != (len(poles) + self.degree + 1,):
            raise ValueError(f"expected {len(poles) + self.degree + 1} flat knots for {len(poles)} "
                             f"poles of degree {self.degree}, got {knots.size}")
        if not np.all(np.isfinite(poles)):
            raise ValueError("poles contain NaN or infinite coordinates")
        if not np.all(np.isfinite(knots)) or np.any(np.diff(knots) < 0):
            raise ValueError("knots must be finite and non-decreasing")
        if weights is None:
            weights = np.ones(len(poles))
        weights = np.asarray(weights, dtype=float)
        if weights.shape != (len(poles),):
            raise ValueError(f"expected {len(poles)} weights, got {weights.size}")
        if not np.all(np.isfinite(weights)) or np.any(weights <= 0):
            raise ValueError("weights must be finite and positive")
        if knots[-self.degree - 1] <= knots[self.degree]:
            raise ValueError("the knot vector leaves no parameter range: "
                             f"knots[{self.degree}] == knots[{-self.degree - 1}]")
        self.rational = bool(np.ptp(weights) > 1e-14 * weights.max())
        if not self.rational:
            weights = np.ones(len(poles))   # equal weights cancel: the same curve, polynomial
        self.knots, self.poles, self.weights = knots, poles, weights
        self.closed = bool(closed)
        full = (float(knots[self.degree]), float(knots[-self.degree - 1]))
        self._domain = full if domain is None else (float(domain[0]), float(domain[1]))
        if not full[0] <= self._domain[0] < self._domain[1] <= full[1]:
            raise ValueError(f"domain {domain!r} is not a range inside the knots' "
                             f"[{full[0]!r}, {full[1]!r}]")
        self.origin = np.zeros(poles.shape[1]) if origin is None else np.asarray(origin, float)
        if self.origin.shape != (poles.shape[1],) or not np.all(np.isfinite(self.origin)):
            raise ValueError(f"origin must be a finite {poles.shape[1]}-vector, got {origin!r}")

    @classmethod
    def from_knots_and_multiplicities(cls, degree, knots, multiplicities, poles, weights=None,
                                      periodic=False, periods=1, domain=None):
        """Build from distinct knots and their multiplicities (OCC / FreeCAD's layout).

        A periodic curve (n poles, first and last multiplicity equal, n = sum of all
        multiplicities but the last) is unrolled into the equivalent open form by repeating
        `degree` poles and extending the knot sequence by `periods` periods; it is `closed`
        when it is one whole period.  domain: as the constructor's.
        """
        knots = np.asarray(knots, dtype=float)
        mults = np.asarray(multiplicities, dtype=int)
        if knots.shape != mults.shape:
            raise ValueError("knots and multiplicities must have the same length")
        if not periodic:
            return cls(degree, np.repeat(knots, mults), poles, weights, domain=domain)
        poles = np.asarray(poles, dtype=float)
        weights = np.ones(len(poles)) if weights is None else np.asarray(weights, dtype=float)
        period = knots[-1] - knots[0]
        one_period = np.repeat(knots[:-1], mults[:-1])
        if len(one_period) != len(poles):
            raise ValueError(f"a periodic curve with these multiplicities needs {len(one_period)} "
                             f"poles, got {len(poles)}")
        p = int(degree)
        n = len(one_period)
        index = np.arange(-p, periods * n + p + 1) + mults[0] - 1
        flat = one_period[index % n] + period * np.floor_divide(index, n)
        wrap = np.arange(periods * n + p) % n
        width = periods * period if domain is None else domain[1] - domain[0]
        return cls(p, flat, poles[wrap], weights[wrap], domain=domain,
                   closed=math.isclose(width, period, rel_tol=1e-12))

    def windowed(self):
        """The same curve on its domain with only the knots and poles that act there: a trim
        of a long curve (an edge of a face's boundary) then costs what its own spans cost."""
        p, (lo, hi) = self.degree, self._domain
        first = max(p, int(np.searchsorted(self.knots, lo, side="right")) - 1)
        last = min(len(self.poles) - 1, int(np.searchsorted(self.knots, hi, side="left")) - 1)
        if first == p and last == len(self.poles) - 1:
            return self
        return NurbsCurve(p, self.knots[first - p:last + p + 2], self.poles[first - p:last + 1],
                          self.weights[first - p:last + 1], self.closed, self.origin,
                          self._domain)

    @property
    def domain(self):
        return self._domain

    def homogeneous(self):
        """Poles in homogeneous coordinates (w*P, w)."""
        return np.column_stack([self.poles * self.weights[:, None], self.weights])

    def breaks(self):
        """The distinct knots bounding the non-empty spans of the domain (its ends included)."""
        lo, hi = self._domain
        inside = self.knots[(self.knots > lo) & (self.knots < hi)]
        return np.unique(np.concatenate([[lo], inside, [hi]]))

    def point(self, u):
        """Points at parameters u; NaN outside the domain."""
        lo, hi = self.domain
        u = np.asarray(u, dtype=float)
        # At the end of the domain scipy picks the knot interval to the right, which is empty
        # when the last knot of the domain is repeated: evaluate a hair to its left instead.
        inside = np.where(u == hi, np.nextafter(hi, lo), u)
        h = BSpline(self.knots, self.homogeneous(), self.degree, extrapolate=False)(inside)
        return self.origin + h[..., :-1] / h[..., -1:]


def plane_normal(points, rtol=1e-9):
    """Unit normal of the plane through `points`, or None when they span 3-D space.

    Collinear points have no unique plane: any normal of their line is returned.  The normal
    is oriented by a fixed rule (positive z, else positive y, else positive x) so that the
    sign of curvature does not depend on how the curve was built.
    """
    centred = points - points.mean(axis=0)
    # The SVD of QR's small triangle: the same singular values and directions, without the
    # n x n left factor of a full SVD of n points.
    _, sigma, vt = np.linalg.svd(np.linalg.qr(centred, mode="r"), full_matrices=True)
    if sigma[0] == 0:
        raise DegenerateCurve("degenerate curve: all its poles coincide")
    if len(sigma) > 2 and sigma[2] > rtol * sigma[0]:
        return None
    return oriented(vt[2])


def oriented(normal):
    """A unit normal turned by plane_normal's fixed rule: positive z, else y, else x."""
    for axis in (2, 1, 0):
        if abs(normal[axis]) > 1e-12:
            return normal * math.copysign(1.0, normal[axis])
    return normal


def plane_basis(normal):
    """Orthonormal (e1, e2) with e1 x e2 = normal."""
    helper = np.eye(3)[np.argmin(np.abs(normal))]
    e1 = np.cross(helper, normal)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(normal, e1)


def span_polynomials(curve):
    """Exact polynomial pieces of a NURBS curve, as Taylor expansions at both span ends.

    Returns (breaks, coefficients, rounding).  coefficients has shape
    (degree + 1, 2, spans, dim + 1) in `PPoly` order (highest power first): [:, 0, i] maps
    tau in [0, 1] to the homogeneous point at u = breaks[i] + tau * (breaks[i + 1] -
    breaks[i]) as a polynomial in tau, [:, 1, i] the same polynomial in tau - 1 (the
    one-sided derivatives at the span's end).  Evaluating each half of a span from its own
    end keeps the power form's rounding to about (3/2)^degree eps, not 3^degree eps.
    rounding, of the same shape, is the size of each coefficient's rounding error in units of
    eps: what a relative change of eps in every homogeneous pole can do to it, from the
    derivatives of the spline whose coefficients are the poles' sizes with alternating signs
    (the largest a coefficient vector of those sizes makes).  A coefficient can be far smaller
    than its rounding (the second derivative of a straight span) but never reliably so.
    """
    breaks = curve.breaks()
    lengths = np.diff(breaks)
    homogeneous = curve.homogeneous()
    k = curve.degree
    sign = np.where(np.arange(len(homogeneous)) % 2, -1.0, 1.0)
    sizes = np.abs(homogeneous[:, :-1]).max(axis=1)
    # Equal weights leave W's derivatives exactly 0: no rounding to bound there.
    weight_sizes = homogeneous[:, -1] if curve.rational else np.zeros(len(sizes))
    values = np.column_stack([homogeneous, sign * sizes, sign * weight_sizes])
    forward = BSpline(curve.knots, values, k)
    # Left limits at the span ends: right limits of the reversed spline, R(v) = S(-v).
    backward = BSpline(-curve.knots[::-1], values[::-1], k)
    coefficients = np.empty((k + 1, 2, len(lengths), values.shape[1]))
    for m in range(k + 1):
        scale = (lengths ** m / math.factorial(m))[:, None]
        coefficients[k - m, 0] = forward(breaks[:-1], nu=m) * scale
        coefficients[k - m, 1] = backward(-breaks[1:], nu=m) * scale * (-1) ** m
    dim = homogeneous.shape[1] - 1
    rounding = np.abs(coefficients[..., np.r_[[-2] * dim, -1]])
    return breaks, coefficients[..., :-2], rounding



def exact_span_taylor(curve, breaks, spans, transform):
    """`span_polynomials`' Taylor coefficients of the given spans, computed exactly (rational
    arithmetic on the stored knots, poles and weights) and already in `curvature._span_local`'s
    frame (homogeneous coordinates scaled so that max |W_k| = 1, origin at the span's start
    point); each is rounded once.  For spans where floating point cannot resolve the curvature
    (a sliver span of a high degree: its shape lies in the poles' last digits).

    transform: (matrix, shift, size): the local points are (pole - shift) @ matrix / size, as
    the curvature field maps them (applied exactly to the float values).  Returns (taylor,
    magnitude), each of shape (degree + 1, 2, len(spans), dim + 1)."""
    matrix, shift, size = (np.vectorize(Fraction, otypes=[object])(np.asarray(v, dtype=float))
                           for v in transform)
    size = size.item()
    poles = np.vectorize(Fraction, otypes=[object])(curve.poles)
    local = (poles - shift) @ matrix / size
    weights = [Fraction(w) for w in curve.weights]
    homogeneous = [[x * w for x in row] + [w] for row, w in zip(local, weights)]
    knots = [Fraction(t) for t in curve.knots]
    p = curve.degree
    out = np.empty((p + 1, 2, len(spans), len(homogeneous[0])))
    for column, span in enumerate(spans):
        a, b = Fraction(breaks[span]), Fraction(breaks[span + 1])
        j = int(np.searchsorted(curve.knots, float(a), side="right")) - 1
        bezier = _bezier_poles(knots, homogeneous, p, j, a, b)
        ends = [_taylor_of_bezier(bezier), [[(-1) ** m * c for c in row] for m, row in
                                            enumerate(_taylor_of_bezier(bezier[::-1]))]]
        scale = max(abs(row[-1]) for row in ends[0])
        start = [c / ends[0][0][-1] for c in ends[0][0][:-1]]    # r0 = X(a) / W(a)
        for side, rows in enumerate(ends):
            for m, row in enumerate(rows):
                w = row[-1]
                out[p - m, side, column] = [float((x - r * w) / scale)
                                            for x, r in zip(row[:-1], start)] + [float(w / scale)]
    return out, np.abs(out)


def _bezier_poles(knots, poles, p, j, a, b):
    """Bezier poles of the B-spline's piece on knot interval j, restricted to [a, b], exactly:
    pole i is the blossom at (b^i, a^(p - i)), de Boor's recursion with argument b for the
    first i levels (shared by all poles) and a for the rest."""
    def level(d, m, x):
        d = list(d)
        for r in range(p, m - 1, -1):
            lo, hi = knots[j - p + r], knots[j + 1 + r - m]
            t = (x - lo) / (hi - lo)
            d[r] = [(1 - t) * u + t * v for u, v in zip(d[r - 1], d[r])]
        return d
    prefix = [[list(poles[r]) for r in range(j - p, j + 1)]]
    for m in range(1, p + 1):
        prefix.append(level(prefix[-1], m, b))
    bezier = []
    for i, d in enumerate(prefix):
        for m in range(i + 1, p + 1):
            d = level(d, m, a)
        bezier.append(d[p])
    return bezier


def _taylor_of_bezier(bezier):
    """Taylor coefficients at tau = 0 of the Bezier curve with these poles: C(p, m) times the
    m-th forward difference of the poles."""
    p, rows, diff = len(bezier) - 1, [], [list(b) for b in bezier]
    for m in range(p + 1):
        rows.append([math.comb(p, m) * c for c in diff[0]])
        diff = [[v - u for u, v in zip(diff[i], diff[i + 1])] for i in range(len(diff) - 1)]
    return rows
