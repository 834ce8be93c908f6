"""Exact curvature of a NURBS curve: values, derivatives, extrema, inflections, monotone pieces.

Per span (local variable tau in [0, 1]) the curve is r = X / W with polynomial X and W.  With
A = X'W - XW' (so r' = A / W^2) and N = W (X' x X'') + W'' (X x X') - W' (X x X''):

    planar:  kappa = W^3 N / |A|^3           (signed against the plane normal)
    3-D:     kappa = W^3 |N| / |A|^3

Writing F = N, beta = 1 (planar) or F = |N|^2, beta = 1/2 (3-D) and D = |A|^2,
log|kappa| = 3 log W + beta log|F| - 1.5 log D, and the sign of d|kappa|/dtau is that of F E with

    E = 6 W' F D + 2 beta W F' D - 3 W F D'.

E is a polynomial (degree 4n - 7 for a planar polynomial span of degree n), so curvature extrema
are its real roots and inflections are the roots of N with a sign change: exact, not sampled.
Points are addressed in "span space" v = i + tau; `to_span_space` maps edge parameters to it.
"""
import numpy as np
from scipy.interpolate import PPoly

from . import polynomial as poly
from .nurbs import NurbsCurve, plane_basis, plane_normal, span_polynomials

ZERO_CURVATURE_RTOL = 1e-10   # F this small against its own terms: a straight span
CONSTANT_CURVATURE_RTOL = 1e-10   # E this small against its own terms: an arc (or line) span
ROOT_CLUSTER_TOL = 1e-8       # roots closer than this in tau are one (multiple) root
KNOT_SNAP_TOL = 1e-9          # roots this close to a span end belong to the knot
JUMP_RTOL = 1e-8              # curvature jump at a knot, relative to the local |kappa|
TANGENT_JUMP_TOL = 1e-8       # tangent direction jump at a knot, in radians
GAUSS_POINTS = 24

_gauss_x, _gauss_w = np.polynomial.legendre.leggauss(GAUSS_POINTS)
_gauss_x = (_gauss_x + 1) / 2
_gauss_w = _gauss_w / 2


class CurvatureField:
    """Curvature of one NURBS curve, exact per span.

    normal: the plane normal to sign curvature against (3-vector) for a planar curve; by
    default it is found from the poles (`plane_normal`); a 2-D curve uses +z.  A curve whose
    poles span 3-D space gets unsigned curvature.
    """

    def __init__(self, curve, normal=None):
        if not isinstance(curve, NurbsCurve):
            raise TypeError("CurvatureField needs a NurbsCurve")
        self.curve = curve
        self.breaks = curve.breaks()
        self.span_lengths = np.diff(self.breaks)
        self.spans = len(self.span_lengths)
        poles = curve.poles
        extent = np.ptp(poles, axis=0)
        self.size = float(np.linalg.norm(extent))
        if self.size == 0:
            raise ValueError("degenerate curve: all its poles coincide")
        if poles.shape[1] == 2:
            self.normal = np.array([0.0, 0.0, 1.0])
            local = poles
        else:
            self.normal = plane_normal(poles) if normal is None else _unit(normal)
            if self.normal is None:
                local = poles
            else:
                e1, e2 = plane_basis(self.normal)
                local = np.column_stack([poles @ e1, poles @ e2])
        self.planar = self.normal is not None
        # Centre and scale to unit size: keeps the rational terms free of cancellation.
        local = (local - local.mean(axis=0)) / self.size
        _, h = span_polynomials(NurbsCurve(curve.degree, curve.knots, local, curve.weights))
        self._build(h)

    def _build(self, h):
        x, w = h[..., :-1], h[..., -1]
        x1, x2 = poly.derivative(x), poly.derivative(poly.derivative(x))
        w1, w2 = poly.derivative(w), poly.derivative(poly.derivative(w))
        cross = poly.cross2 if self.planar else poly.cross3
        wv, w1v, w2v = (a if self.planar else a[..., None] for a in (w, w1, w2))
        n = poly.add(poly.multiply(wv, cross(x1, x2)), poly.multiply(w2v, cross(x, x1)),
                     -poly.multiply(w1v, cross(x, x2)))
        b = poly.bound
        n_scale = (b(w) * b(x1) * b(x2) + b(w2) * b(x) * b(x1) + b(w1) * b(x) * b(x2))
        if self.planar:
            f, self.beta, f_scale = n, 1.0, n_scale
        else:
            f, self.beta, f_scale = poly.dot(n, n), 0.5, n_scale ** 2
        a = poly.add(poly.multiply(x1, w[..., None]), -poly.multiply(x, w1[..., None]))
        d = poly.dot(a, a)
        f1, d1 = poly.derivative(f), poly.derivative(d)
        e = poly.add(6 * poly.multiply(poly.multiply(w1, f), d),
                     2 * self.beta * poly.multiply(poly.multiply(w, f1), d),
                     -3 * poly.multiply(poly.multiply(w, f), d1))
        e_scale = (6 * b(w1) * b(f) * b(d) + 2 * self.beta * b(w) * b(f1) * b(d)
                   + 3 * b(w) * b(f) * b(d1))
        self.straight = poly.negligible(f, f_scale, ZERO_CURVATURE_RTOL ** (1 / self.beta))
        self.constant = self.straight | poly.negligible(e, e_scale, CONSTANT_CURVATURE_RTOL)
        x_axis = np.arange(self.spans + 1, dtype=float)
        self._f, self._d, self._w, self._e = (PPoly(c, x_axis, extrapolate=False)
                                              for c in (f, d, w, e))
        self._tangent = PPoly(a, x_axis, extrapolate=False)
        self._span_arc = self._speed(np.arange(self.spans)[:, None] + _gauss_x) @ _gauss_w
        self.span_start_arc = np.concatenate([[0.0], np.cumsum(self._span_arc)])
        self.length = float(self.span_start_arc[-1])

    # -- parameter spaces ------------------------------------------------------------------
    @property
    def domain(self):
        return float(self.breaks[0]), float(self.breaks[-1])

    def to_span_space(self, u):
        u = np.asarray(u, dtype=float)
        lo, hi = self.domain
        slack = 1e-12 * (hi - lo)
        if np.any((u < lo - slack) | (u > hi + slack)):
            raise ValueError(f"parameter outside the curve's range [{lo:g}, {hi:g}]")
        u = np.clip(u, lo, hi)
        i = np.clip(np.searchsorted(self.breaks, u, side="right") - 1, 0, self.spans - 1)
        return i + (u - self.breaks[i]) / self.span_lengths[i]

    def to_parameter(self, v):
        v = np.asarray(v, dtype=float)
        i = np.clip(np.floor(v).astype(int), 0, self.spans - 1)
        return self.breaks[i] + (v - i) * self.span_lengths[i]

    # -- pointwise quantities (in span space) ----------------------------------------------
    def _terms(self, v):
        f, d, w = self._f, self._d, self._w
        return ([f(v), f(v, 1), f(v, 2)], [d(v), d(v, 1), d(v, 2)], [w(v), w(v, 1), w(v, 2)])

    def _speed(self, v):
        """|dr/dtau| in the curve's units."""
        return np.sqrt(self._d(v)) / self._w(v) ** 2 * self.size

    def curvature(self, v):
        (f, _, _), (d, _, _), (w, _, _) = self._terms(v)
        magnitude = np.abs(f) ** self.beta
        return np.sign(f) * magnitude * w ** 3 / d ** 1.5 / self.size

    def log_derivatives(self, v):
        """(g, g', h): g = d log|kappa| / dtau, its derivative, and h = d log(ds/dtau) / dtau."""
        (f, f1, f2), (d, d1, d2), (w, w1, w2) = self._terms(v)
        with np.errstate(divide="ignore", invalid="ignore"):
            g = 3 * w1 / w + self.beta * f1 / f - 1.5 * d1 / d
            g1 = (3 * (w2 / w - (w1 / w) ** 2) + self.beta * (f2 / f - (f1 / f) ** 2)
                  - 1.5 * (d2 / d - (d1 / d) ** 2))
            h = d1 / (2 * d) - 2 * w1 / w
        return g, g1, h

    def speed(self, v):
        """ds/dtau, the arc length per unit of span-space parameter."""
        return self._speed(v)

    def arc_length(self, v):
        """Arc length from the start of the curve to span-space position v (vectorised)."""
        v = np.asarray(v, dtype=float)
        i = np.clip(np.floor(v).astype(int), 0, self.spans - 1)
        tau = v - i
        nodes = i[..., None] + tau[..., None] * _gauss_x
        return self.span_start_arc[i] + tau * (self._speed(nodes) @ _gauss_w)

    def tangent(self, v):
        """Unit tangent in the local (plane or space) frame."""
        a = self._tangent(v)
        return a / np.linalg.norm(a, axis=-1, keepdims=True)

    # -- exact features ----------------------------------------------------------------------
    def _roots(self, pp, keep):
        """Real roots of a span-space PPoly on the spans where `keep`, inside the open spans."""
        roots = pp.roots(discontinuity=False, extrapolate=False)
        roots = roots[np.isfinite(roots)]
        span = np.clip(np.floor(roots).astype(int), 0, self.spans - 1)
        roots = roots[keep[span]]
        roots = _polish(pp, roots)
        tau = roots - np.floor(roots)
        roots = roots[(tau > KNOT_SNAP_TOL) & (tau < 1 - KNOT_SNAP_TOL)]
        return _drop_even_clusters(np.sort(roots))

    def _end_values(self, pp, at_end):
        c = pp.c
        return c.sum(axis=0) if at_end else c[-1]

    def _kappa_at_span_ends(self, at_end):
        f, d, w = (self._end_values(p, at_end) for p in (self._f, self._d, self._w))
        return np.sign(f) * np.abs(f) ** self.beta * w ** 3 / d ** 1.5 / self.size

    def knot_jumps(self):
        """For each interior knot: (kappa before, kappa after, tangent turn in radians)."""
        before = self._kappa_at_span_ends(True)[:-1]
        after = self._kappa_at_span_ends(False)[1:]
        ta = self._end_values(self._tangent, True)[:-1]
        tb = self._end_values(self._tangent, False)[1:]
        cross = np.cross(ta, tb)
        sine = np.abs(cross) if cross.ndim == 1 else np.linalg.norm(cross, axis=-1)
        turn = np.arctan2(sine, np.sum(ta * tb, axis=-1))   # arccos loses 1e-8 rad near 0
        return before, after, turn

    def features(self):
        """Exact breakpoints of |kappa|'s behaviour, in span space.

        Returns (boundaries, kinds, trends): boundaries from 0 to the span count; kinds[j]
        names interior boundary j+1 ('max', 'min', 'inflection', 'discontinuity' or
        'transition' between a constant and a varying stretch); trends[j] is +1, -1 or 0 for
        |kappa| on the piece between boundaries j and j+1.
        """
        candidates = [np.arange(1, self.spans, dtype=float),
                      self._roots(self._e, ~self.constant)]
        if self.planar:
            candidates.append(self._roots(self._f, ~self.straight))
        cuts = np.unique(np.concatenate([[0.0, float(self.spans)], *candidates]))
        mids = (cuts[:-1] + cuts[1:]) / 2
        span = np.minimum(np.floor(mids).astype(int), self.spans - 1)
        side = np.sign(self._f(mids))
        trend = np.where(self.constant[span], 0, np.sign(self._e(mids)) * side).astype(int)
        side = np.where(self.straight[span], 0, side)
        before, after, turn = self.knot_jumps()
        local = np.maximum(np.abs(before), np.abs(after))
        broken = (turn > TANGENT_JUMP_TOL) | (np.abs(before - after) > JUMP_RTOL * local + 1e-12
                                              / self.size)
        boundaries, kinds, trends = [0.0], [], [int(trend[0])]
        for j in range(1, len(cuts) - 1):
            v = cuts[j]
            at_knot = v == np.floor(v)
            if at_knot and broken[int(v) - 1]:
                kind = "discontinuity"
            elif self.planar and side[j - 1] * side[j] < 0:
                kind = "inflection"
            elif trend[j] != trends[-1]:
                kind = {(1, -1): "max", (-1, 1): "min"}.get((trends[-1], int(trend[j])),
                                                            "transition")
            else:
                continue
            boundaries.append(v)
            kinds.append(kind)
            trends.append(int(trend[j]))
        boundaries.append(float(self.spans))
        return np.array(boundaries), kinds, trends


def _unit(vector):
    vector = np.asarray(vector, dtype=float)
    norm = np.linalg.norm(vector)
    if vector.shape != (3,) or not np.isfinite(norm) or norm == 0:
        raise ValueError("normal must be a finite, non-zero 3-vector")
    return vector / norm


def _polish(pp, roots, steps=2):
    """Newton steps on the polynomial itself: eigenvalue roots gain the last digits."""
    for _ in range(steps):
        slope = pp(roots, 1)
        step = np.divide(pp(roots), slope, out=np.zeros_like(roots), where=slope != 0)
        moved = roots - step
        same_span = np.floor(moved) == np.floor(roots)
        roots = np.where(same_span & np.isfinite(moved), moved, roots)
    return roots


def _drop_even_clusters(roots):
    """Merge roots closer than ROOT_CLUSTER_TOL; an even cluster (no sign change) vanishes."""
    if len(roots) == 0:
        return roots
    groups = np.split(roots, np.nonzero(np.diff(roots) > ROOT_CLUSTER_TOL)[0] + 1)
    return np.array([g.mean() for g in groups if len(g) % 2 == 1])
