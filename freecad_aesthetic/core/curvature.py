# SPDX-License-Identifier: LGPL-2.1-or-later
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
N, D and E are built in the Bernstein basis (`bernstein`), which keeps their digits, together
with a coefficient-wise bound of their rounding, which tells an arc (E = 0) or a line (N = 0)
from a curve whose curvature merely varies little.  Values at points (curvature, its log
derivatives, speed) come from the derivatives of r itself, not from the expanded products,
which cancel where the curve slows down or straightens.
Where floating point cannot resolve kappa on a span (its rounding bound above
EXACT_ROUNDING_LIMIT: a sliver span of a high degree, a near-cusp, a nearly straight span whose
curvature lies in the poles' last digits), that span's Taylor coefficients are computed in
exact rational arithmetic from the stored poles (`nurbs.exact_span_taylor`) and rounded once;
only what still cannot be resolved then raises ValueError (`_resolution_error`).
Points are addressed in "span space" v = i + tau; `to_span_space` maps edge parameters to it.
Arc length is adaptive Gauss-Kronrod on the speed (`arclength`); `at_arc_length` inverts it in
bulk for placing samples.
"""
import functools
import math

import numpy as np

from . import arclength
from . import bernstein as bz
from .nurbs import (DegenerateCurve, NurbsCurve, exact_span_taylor, plane_basis, plane_normal,
                    span_polynomials)

EPS = np.finfo(float).eps
PARAMETER_SLACK = 1e-8        # of the range: a parameter this far past an end is that end
                              # (files store edge ranges to 9 digits: wigley.fcstd)
ROUNDING_RTOL = 1e-12         # a polynomial within this of its rounding bound, coefficient by
                              # coefficient, is zero: E for an arc
STRAIGHT_RTOL = 64 * EPS      # N this close to its bound (magnitudes and
                              # first-order rounding of every factor) is zero: a straight span
STRAIGHT_KAPPA = 1e-9         # |kappa| x the curve's size below this all over a span (a radius
                              # of 1e9 sizes) is straight, as a drawing would call it
CONSTANT_RTOL = 1e-9          # |kappa| this even over a span whose E vanishes: an arc
CHECKPOINTS = 9
KNOT_SNAP_TOL = 1e-9          # roots this close to a span end (in tau) belong to the knot
MULTIPLE_ROOT_SNAP = 1e-5     # ... and this close, where the polynomial vanishes at the knot
POLISH_MAX_STEP = 1e-6        # a Newton step on d log|kappa| longer than this (in tau) is not
                              # a refinement but a jump: the root stays where it was
NOISE_PAIR_RTOL = 1e-9        # a max and a min next to each other whose curvatures agree this
                              # well are one double root split by rounding: neither is real
JUMP_RTOL = 1e-8              # curvature jump at a knot, relative to the local |kappa|
TANGENT_JUMP_TOL = 1e-8       # tangent direction jump at a knot, in radians
JUMP_ROUNDING_MARGIN = 1e2    # a jump at a knot must exceed this many times the rounding
                              # bound of both one-sided kappas (`_curvature_rounding`)
RESOLUTION_NODES = arclength.gauss_rule(8)[0]   # where _resolution_error asks, with the ends
WEIGHT_RATIO_LIMIT = 1e30     # weights further apart leave homogeneous products overflowing
EXACT_ROUNDING_LIMIT = 1e-9   # spans whose kappa may round by more (relative to the span's
                              # largest) are redone in exact arithmetic ...
EXACT_SPANS_LIMIT = 64        # ... if there are no more than this many
KAPPA_ROUNDING_LIMIT = 1e-4   # a curvature whose rounding bound (first order, all terms
                              # added: 10..100 times the error seen) exceeds this is no answer
BATCH_SPANS = 256             # spans computed together at most (`fields`): positions in a
                              # batch carry this many units of rounding in tau, no more
STALL_RTOL = 1e-8             # |r''| below this (relative) where r' vanishes: the tangent is r'''


class CurvatureField:
    """Curvature of one NURBS curve, exact per span.

    normal: the plane normal to sign curvature against (3-vector) for a planar curve; by
    default it is found from the poles (`plane_normal`); a 2-D curve uses +z.  A curve whose
    poles span 3-D space gets unsigned curvature.
    """

    def __init__(self, curve, normal=None):
        local = self._frame(curve, normal)
        error = _compute([self], [local])[0]
        if error is not None:
            raise error

    def _frame(self, curve, normal):
        """Checks the curve and sets what is its own (domain, size, plane); returns it in its
        local frame, centred (before projecting: a small curve far from the origin keeps its
        digits) and scaled to unit size, which keeps the rational terms free of cancellation.
        Everything computed from there on (`_compute`) is in that frame's units."""
        if not isinstance(curve, NurbsCurve):
            raise TypeError("CurvatureField needs a NurbsCurve")
        self.curve = curve
        self.breaks = curve.breaks()
        self.span_lengths = np.diff(self.breaks)
        self.spans = len(self.span_lengths)
        poles = curve.poles
        self.size = float(np.linalg.norm(np.ptp(poles, axis=0)))
        if self.size == 0:
            raise DegenerateCurve("degenerate curve: all its poles coincide")
        matrix = np.eye(poles.shape[1])    # local = (pole - shift) @ matrix / size
        if poles.shape[1] == 2:
            self.normal = np.array([0.0, 0.0, 1.0])
        else:
            self.normal = plane_normal(poles) if normal is None else _unit(normal)
            if normal is not None and np.ptp(poles @ self.normal) > 1e-9 * self.size:
                raise ValueError("the curve does not lie in a plane with the given normal: "
                                 "pass normal=None to find its plane, or analyse it as 3-D")
            if self.normal is not None:
                matrix = np.column_stack(plane_basis(self.normal))
        self.planar = self.normal is not None
        self.beta = 1.0 if self.planar else 0.5
        self.rational = curve.rational
        if curve.weights.max() > WEIGHT_RATIO_LIMIT * curve.weights.min():
            raise ValueError(f"the weights run from {curve.weights.min():.3g} to "
                             f"{curve.weights.max():.3g}: past a ratio of "
                             f"{WEIGHT_RATIO_LIMIT:g} floating point cannot evaluate the curve; "
                             "rebuild it with moderate weights")
        shift = poles.mean(axis=0)
        self._transform = (matrix, shift, self.size)
        return NurbsCurve(curve.degree, curve.knots, (poles - shift) @ matrix / self.size,
                          curve.weights, domain=curve.domain)

    def _feature_polynomials(self):
        """N (inflections, straight spans) and E (extrema, arcs) in the Bernstein basis, each
        with a coefficient-wise bound of its rounding error (up to a factor of a few eps).

        Every factor comes from the span's own Taylor coefficients (`_span_local`), and
        derivatives are taken in the power basis (k a_k: one rounding) rather than by
        differencing Bernstein coefficients, which cancel on a span short against the curve
        and leave a bound far above the value (a curved span would read as straight).  For
        the same reason N' and D' have formulas of their own:
        N' = W (X' x X''') + W''' (X x X') - W' (X x X'''),  D' = 2 A.A',  A' = X'' W - X W''."""
        start, end = (_power_derivatives(self._taylor[::-1, side], self._taylor_bound[::-1, side],
                                         3) for side in (0, 1))
        derivatives = [(bz.from_taylor_at_ends(a, e), bz.from_taylor_at_ends(b, f, True))
                       for (a, b), (e, f) in zip(start, end)]
        x = [(c[..., :-1], b[..., :-1]) for c, b in derivatives]
        cross = _cross2 if self.planar else _cross3
        if self.rational:
            w = [(c[..., -1], b[..., -1]) for c, b in derivatives]
            w_n = w if self.planar else [_as_vector(p) for p in w]   # w times a cross product
            x_x1 = cross(x[0], x[1])
            n = _add(_mul(w_n[0], cross(x[1], x[2])), _mul(w_n[2], x_x1),
                     _neg(_mul(w_n[1], cross(x[0], x[2]))))
            n1 = _add(_mul(w_n[0], cross(x[1], x[3])), _mul(w_n[3], x_x1),
                      _neg(_mul(w_n[1], cross(x[0], x[3]))))
            w_a = [_as_vector(p) for p in w]
            a = _add(_mul(x[1], w_a[0]), _neg(_mul(x[0], w_a[1])))
            a1 = _add(_mul(x[2], w_a[0]), _neg(_mul(x[0], w_a[2])))
        else:
            n, n1, a, a1 = cross(x[1], x[2]), cross(x[1], x[3]), x[1], x[2]
        if self.planar:
            f, f1 = n, n1
        else:
            f, f1 = _dot(n, n), _scale(2, _dot(n, n1))
        d, d1 = _dot(a, a), _scale(2, _dot(a, a1))
        e = _add(_scale(2 * self.beta, _mul(f1, d)), _scale(-3, _mul(f, d1)))
        if self.rational:
            e = _add(_mul(w[0], e), _scale(6, _mul(_mul(w[1], f), d)))
        self.straight = _vanishes(n, STRAIGHT_RTOL) | (_kappa_bound(n[0], d[0], w[0][0] if self.rational
                                                     else None) <= STRAIGHT_KAPPA)
        self.constant = self.straight | self._flat_at_checkpoints(_vanishes(e))
        self._n, self._n_bound = n if self.planar else (None, None)
        self._e, self._e_bound = e

    def _flat_at_checkpoints(self, candidates):
        """The candidate spans whose |kappa| agrees to CONSTANT_RTOL at CHECKPOINTS points:
        E can vanish against its rounding bound where the curve is nearly straight and yet
        turns sharply (a hairpin), which the values, computed from r's derivatives, show."""
        flat = candidates.copy()
        spans = np.nonzero(candidates)[0]
        grid = (spans, _CHECKPOINT_NODES)
        kappa = np.abs(self._local_at(*_grid_points(*grid), order=2, grid=grid)[0])
        kappa = kappa.reshape(CHECKPOINTS, len(spans))
        flat[spans] = np.ptp(kappa, axis=0) <= CONSTANT_RTOL * kappa.max(axis=0, initial=0)
        return flat

    def at_arc_length(self, s):
        """Span-space positions at arc lengths s (vectorised, for placing samples in bulk),
        `arclength.at_arc_length`, whose docstring gives its accuracy."""
        if self._inverse_arc is None:
            self._inverse_arc = arclength.inverse_table(self._speed_at, self.quadrature_cuts,
                                                        self._cut_arc, self._node_speed)
        return arclength.at_arc_length(self._inverse_arc, s)

    # -- parameter spaces ------------------------------------------------------------------
    @property
    def domain(self):
        return float(self.breaks[0]), float(self.breaks[-1])

    def to_span_space(self, u):
        u = np.asarray(u, dtype=float)
        lo, hi = self.domain
        slack = PARAMETER_SLACK * (hi - lo)
        if np.any((u < lo - slack) | (u > hi + slack)):
            raise ValueError(f"parameter outside the curve's range [{lo:g}, {hi:g}]")
        u = np.clip(u, lo, hi)
        i = np.clip(np.searchsorted(self.breaks, u, side="right") - 1, 0, self.spans - 1)
        return i + (u - self.breaks[i]) / self.span_lengths[i]

    def to_parameter(self, v):
        """Curve parameters of span-space positions, inside their span's knots (a span's end
        is its knot exactly, not a rounding past it, where the curve is undefined)."""
        v = np.asarray(v, dtype=float)
        i = np.clip(np.floor(v).astype(int), 0, self.spans - 1)
        return np.clip(self.breaks[i] + (v - i) * self.span_lengths[i], self.breaks[i],
                       self.breaks[i + 1])

    # -- pointwise quantities (in span space) ----------------------------------------------
    def _locate_spans(self, v):
        v = np.asarray(v, dtype=float)
        with np.errstate(invalid="ignore"):
            i = np.clip(np.floor(v), 0, self.spans - 1)
        i = np.where(np.isfinite(i), i, 0).astype(int)
        return i, v - i

    def _derivatives(self, i, tau, order, grid=None):
        """[r, r', ..., r^(order)] (d/dtau, normalised units) in spans i at local tau.
        grid: (spans, nodes) when i, tau are `_grid_points(spans, nodes)`: the same values
        from one matrix product per derivative (`_evaluate`) instead of point by point."""
        h = _evaluate(self._taylor, i, tau, order, grid)
        if not self.rational:
            return [p[..., :-1] for p in h]
        w = [p[..., -1:] for p in h]
        r = []
        for k in range(order + 1):      # Leibniz: X^(k) = sum_j C(k, j) W^(j) r^(k - j)
            rest = sum(math.comb(k, j) * w[j] * r[k - j] for j in range(1, k + 1))
            r.append((h[k][..., :-1] - rest) / w[0])
        return r

    def _local_at(self, i, tau, order=4, grid=None):
        """(kappa, g, g', h, ds/dtau): g = d log|kappa| / dtau and h = d log(ds/dtau) / dtau,
        from r' .. r'''' (order 2 gives kappa and speed only, with g, g', h None)."""
        r = self._derivatives(i, tau, order, grid)   # grid: as for _derivatives
        q = _dot_values(r[1], r[1])
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if self.planar:
                c = _cross_values(r[1], r[2])
                magnitude = c
            else:
                c = np.cross(r[1], r[2])
                magnitude = np.sqrt(_dot_values(c, c))
            kappa = np.where(self.straight[i], 0.0, magnitude / (q * np.sqrt(q) * self.size))
            speed = np.sqrt(q) * self.size
            if order < 4:
                return kappa, None, None, None, speed
            q1 = 2 * _dot_values(r[1], r[2])
            q2 = 2 * (_dot_values(r[2], r[2]) + _dot_values(r[1], r[3]))
            if self.planar:
                c1 = _cross_values(r[1], r[3])
                c2 = _cross_values(r[2], r[3]) + _cross_values(r[1], r[4])
                log_c1 = c1 / c
                log_c2 = c2 / c - log_c1 ** 2
            else:
                c1 = np.cross(r[1], r[3])
                c2 = np.cross(r[2], r[3]) + np.cross(r[1], r[4])
                cc = _dot_values(c, c)
                log_c1 = _dot_values(c, c1) / cc
                log_c2 = (_dot_values(c1, c1) + _dot_values(c, c2)) / cc - 2 * log_c1 ** 2
            g = log_c1 - 1.5 * q1 / q
            g1 = log_c2 - 1.5 * (q2 / q - (q1 / q) ** 2)
            h = q1 / (2 * q)
        return kappa, g, g1, h, speed

    def _speed_at(self, i, tau, grid=None):
        """Speed in spans i (broadcast against tau) at local positions tau; grid: as for
        `_derivatives`."""
        i, tau = np.broadcast_arrays(i, tau)
        r1 = self._derivatives(i, tau, 1, grid)[1]
        return np.sqrt(_dot_values(r1, r1)) * self.size

    def curvature(self, v):
        return self._local_at(*self._locate_spans(v), order=2)[0]

    def log_derivatives(self, v):
        """(g, g', h): g = d log|kappa| / dtau, its derivative, and h = d log(ds/dtau) / dtau."""
        return self._local_at(*self._locate_spans(v))[1:4]

    def local(self, v):
        """(kappa, g, g', h, ds/dtau) at v from one evaluation of the derivatives."""
        return self._local_at(*self._locate_spans(v))

    def curvature_slope(self, v):
        """d kappa / ds at v along increasing v (signed like `curvature` on a planar curve,
        d |kappa| / ds on a 3-D one; 0 on a straight span and where |kappa| has no
        derivative: a 3-D curve's zero of kappa), from the first three derivatives of r:
        with c = r' x r'' and q = r'.r', dkappa/ds = (c' q - 1.5 c q') / q^3."""
        i, tau = self._locate_spans(v)
        r = self._derivatives(i, tau, 3)
        q, q1 = _dot_values(r[1], r[1]), 2 * _dot_values(r[1], r[2])
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if self.planar:
                c, c1 = _cross_values(r[1], r[2]), _cross_values(r[1], r[3])
            else:
                cross = np.cross(r[1], r[2])
                c = np.sqrt(_dot_values(cross, cross))
                c1 = _dot_values(cross, np.cross(r[1], r[3])) / c
            slope = (c1 * q - 1.5 * c * q1) / (q ** 3 * self.size ** 2)
        return np.where(self.straight[i] | ~np.isfinite(slope), 0.0, slope)

    def end_tangent(self, end):
        """Unit tangent at the start (end 0) or the end (end 1) along increasing v, a
        3-vector in the curve's coordinates: the one-sided limit (`_end_tangent`), also where
        r' vanishes there."""
        local = self._end_tangent(np.array([0 if end == 0 else self.spans - 1]), float(end))[0]
        direction = self._transform[0] @ local
        direction = np.append(direction, 0.0) if len(direction) == 2 else direction
        return direction / np.linalg.norm(direction)

    def speed(self, v):
        """ds/dtau, the arc length per unit of span-space parameter."""
        return self._speed_at(*self._locate_spans(v))

    def arc_length(self, v):
        """Arc length from the start of the curve to span-space position v (vectorised)."""
        return arclength.arc_length(self._speed_at, self.quadrature_cuts, self._cut_arc, v)

    # -- exact features ----------------------------------------------------------------------
    def _roots(self, poly, bound, keep, step):
        """Roots of a Bernstein polynomial inside the spans where `keep`, in span space,
        refined by Newton steps `step(v)` that stay in their span and stay small.  A root
        next to a knot where the polynomial vanishes is a multiple root there, found only to
        about eps^(1/multiplicity): it belongs to the knot."""
        span, tau = bz.roots(poly, np.nonzero(keep)[0])
        v = span + tau
        for _ in range(2):
            with np.errstate(divide="ignore", invalid="ignore"):
                moved = v - step(v)
            refine = (np.abs(moved - v) < POLISH_MAX_STEP) & (np.floor(moved) == span)
            v = np.where(refine, moved, v)
        tau = v - span
        end = np.where(tau > 0.5, -1, 0)
        vanishing = np.abs(poly[end, span]) <= ROUNDING_RTOL * bound[end, span]
        snap = np.where(vanishing, MULTIPLE_ROOT_SNAP, KNOT_SNAP_TOL)
        return np.sort(v[np.minimum(tau, 1 - tau) > snap])

    def _extremum_step(self, v):
        g, g1, _ = self.log_derivatives(v)
        return g / g1

    def _inflection_step(self, v):
        i, tau = self._locate_spans(v)
        r = self._derivatives(i, tau, 3)
        return _cross_values(r[1], r[2]) / _cross_values(r[1], r[3])

    def knot_jumps(self, knots=None):
        """(kappa before, kappa after, tangent turn in radians) at interior knots: all of them,
        or those of the given indices (0 for the knot between spans 0 and 1)."""
        knots = np.arange(self.spans - 1) if knots is None else np.asarray(knots, dtype=int)
        return self._jumps(knots, knots + 1)

    def seam(self, boundaries, trends):
        """What a closed curve does at its seam, checked like an interior knot: (kind, kappa
        before, kappa after, tangent turn), kind 'max', 'min', 'inflection', 'discontinuity'
        or None; None throughout for an open curve.  boundaries, trends: from `features`."""
        if not self.curve.closed:
            return None, None, None, None
        before, after, turn = (float(x[0]) for x in self._jumps([self.spans - 1], [0]))
        if self._broken_between([self.spans - 1], [0])[0]:
            return "discontinuity", before, after, turn
        i, tau = self._locate_spans([(boundaries[-2] + boundaries[-1]) / 2,
                                     (boundaries[0] + boundaries[1]) / 2])
        side = np.where(self.straight[i], 0, np.sign(self._local_at(i, tau, order=2)[0]))
        kind = None
        if self.planar and side[0] * side[1] < 0:
            kind = "inflection"
        elif (trends[-1], trends[0]) == (1, -1):
            kind = "max"
        elif (trends[-1], trends[0]) == (-1, 1):
            kind = "min"
        return kind, before, after, turn

    def broken_knots(self):
        """Whether kappa or the tangent jumps at each interior knot (computed once, for all
        the curves computed with this one: `fields`)."""
        if self._broken is None:
            self._batch._find_broken_knots()
        return self._broken

    def _find_broken_knots(self):
        """broken_knots of every member of this batch field.  A knot of multiplicity degree - 2
        or less leaves r twice differentiable, so nothing can jump there unless r' vanishes;
        the others are asked `_broken_between`.  Where one member ends and the next begins
        there is no knot: nothing is asked."""
        ask = np.zeros(self.spans - 1, dtype=bool)   # at the end of each span but the last
        for member, start in zip(self._members, self._starts):
            inner = member.breaks[1:-1]
            knots = member.curve.knots
            multiplicity = (np.searchsorted(knots, inner, "right")
                            - np.searchsorted(knots, inner, "left"))
            ask[start:start + len(inner)] = multiplicity > member.curve.degree - 2
        left = np.arange(self.spans - 1)
        inside = np.ones(self.spans - 1, dtype=bool)
        inside[self._starts[1:] - 1] = False
        ask = inside & (ask | self._speed_is_noise(left + 1, 0.0))
        broken = np.zeros(self.spans - 1, dtype=bool)
        if ask.any():
            broken[ask] = self._broken_between(left[ask], left[ask] + 1)
        for member, start, count in zip(self._members, self._starts, self._counts):
            member._broken = broken[start:start + count - 1]

    def _broken_between(self, left, right):
        """Whether kappa or the tangent jumps from the end of spans left to the start of
        spans right: a turn over TANGENT_JUMP_TOL, or a kappa jump over JUMP_RTOL of the local
        |kappa| plus the rounding of both one-sided values (`_curvature_rounding`), which on
        a nearly straight short span is far above eps |kappa|."""
        left, right = np.asarray(left), np.asarray(right)
        before, after, turn = self._jumps(left, right)
        noise = JUMP_ROUNDING_MARGIN * (self._curvature_rounding(left, 1.0)
                                        + self._curvature_rounding(right, 0.0))
        local = np.maximum(np.abs(before), np.abs(after))
        return (turn > TANGENT_JUMP_TOL) | (np.abs(before - after) > JUMP_RTOL * local + noise)

    def _jumps(self, left, right):
        """(kappa at the end of spans left, at the start of spans right, tangent turn)."""
        left, right = np.asarray(left), np.asarray(right)
        before = self._local_at(*_grid_points(left, _END), order=2, grid=(left, _END))[0]
        after = self._local_at(*_grid_points(right, _START), order=2, grid=(right, _START))[0]
        ta, tb = self._end_tangent(left, 1.0), self._end_tangent(right, 0.0)
        sine = (np.abs(_cross_values(ta, tb)) if self.planar
                else np.linalg.norm(np.cross(ta, tb), axis=-1))
        turn = np.arctan2(sine, np.sum(ta * tb, axis=-1))   # arccos loses 1e-8 rad near 0
        return before, after, turn

    def _derivative_bounds(self, spans, tau, r=None, grid=None):
        """(|r|, |r'|, |r''|) (r about the span's start point) and first-order rounding
        bounds of r' and r'' in units of eps, from the coefficients' bounds (`_span_local`),
        in spans at local positions tau (arrays, or one tau for all); r: `_derivatives` there,
        if already at hand; grid: as for `_derivatives`."""
        spans = np.asarray(spans)
        tau = np.broadcast_to(np.asarray(tau, dtype=float), spans.shape)
        r = self._derivatives(spans, tau, 2, grid) if r is None else r
        size = [np.linalg.norm(d, axis=-1) for d in r]
        bound = _evaluate(self._taylor_bound, spans, tau, 2, grid, magnitudes=True)
        w = np.abs(_evaluate(self._taylor, spans, tau, 0, grid)[0][:, -1])
        x_bound = [np.sum(b[:, :-1], axis=-1) for b in bound]
        w_bound = [b[:, -1] for b in bound]
        r1_bound = (x_bound[1] + w_bound[1] * size[0]) / w
        r2_bound = (x_bound[2] + 2 * w_bound[1] * size[1] + w_bound[2] * size[0]) / w
        return size, r1_bound, r2_bound

    def _speed_is_noise(self, spans, end):
        """Whether r' at the start (end 0) or the end (end 1) of spans is lost in its rounding
        (a cusp, a span shrunk to a point): only there is the tangent a limit rather than r'
        itself, however small r' is."""
        grid = (np.asarray(spans), _START if end == 0 else _END)
        size, r1_bound, _ = self._derivative_bounds(*_grid_points(*grid), grid=grid)
        return size[1] <= JUMP_ROUNDING_MARGIN * EPS * r1_bound

    def _curvature_rounding(self, spans, tau, with_values=False, grid=None):
        """A bound of the rounding error of kappa (`_local_at`'s value) in spans at local
        positions tau: the errors of r' and r'' (`_derivative_bounds`) propagated through
        |r' x r''| / |r'|^3, to first order in eps (a bound of each rounding, not of their
        pile-up over a long computation); nan where r' is rounding noise, as kappa has no
        value there.  with_values: (|kappa|, speed, bound), from the same derivatives; grid:
        as for `_derivatives`."""
        spans = np.asarray(spans)
        tau = np.broadcast_to(np.asarray(tau, dtype=float), spans.shape)
        r = self._derivatives(spans, tau, 2, grid)
        size, r1_bound, r2_bound = self._derivative_bounds(spans, tau, r, grid)
        cross = _cross_values(r[1], r[2]) if self.planar else np.cross(r[1], r[2])
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            magnitude = np.abs(cross) if self.planar else np.linalg.norm(cross, axis=-1)
            kappa = np.where(self.straight[spans], 0.0, magnitude / size[1] ** 3)
            error = (r2_bound / size[1] ** 2 + 3 * kappa * r1_bound / size[1])
        error = np.where(np.isfinite(error), EPS * error / self.size, np.inf)
        error = np.where(size[1] <= JUMP_ROUNDING_MARGIN * EPS * r1_bound, np.nan, error)
        return (kappa / self.size, size[1] * self.size, error) if with_values else error

    def _relative_rounding(self, rounding):
        """kappa's rounding bound relative to max(|kappa|, 1 / size) at the nodes of
        `_rounding_at_nodes`; 0 where a span is straight (kappa = 0 exactly) or at a cusp (r'
        lost in rounding: its kappa is a limit, not a value), which are not asked."""
        index, _, kappa, error = rounding
        with np.errstate(invalid="ignore", over="ignore"):
            return np.where(np.isnan(error) | self.straight[index], 0.0,
                            error / np.maximum(kappa, 1 / self.size))

    def _resolution_error(self, v, relative):
        """The ValueError for a curvature at span-space v that floating point cannot give to
        KAPPA_ROUNDING_LIMIT of max(|kappa|, 1 / size) (weights spanning many orders of
        magnitude, a speed near zero), at the ends and the inner Gauss nodes of every span: a
        number with no digits is no answer, and neither is a span read from overflowing
        products."""
        weights = self.curve.weights
        return ValueError(
            f"the curvature near u = {self.to_parameter(v):.10g} cannot be computed in floating "
            f"point to {KAPPA_ROUNDING_LIMIT:g} (its rounding reaches {relative:.2g} of it): "
            + (f"the weights run from {weights.min():.3g} to {weights.max():.3g}; "
               if self.rational else "")
            + "rebuild the curve with moderate weights and no near-cusp")

    def _rounding_at_nodes(self):
        """(span, tau, |kappa|, its rounding bound) at the ends and inner Gauss nodes of every
        span; the bound is inf where kappa or the speed is not finite, nan at a cusp."""
        grid = (np.arange(self.spans), np.concatenate([[0.0], RESOLUTION_NODES, [1.0]]))
        index, tau = _grid_points(*grid)
        kappa, speed, error = self._curvature_rounding(index, tau, with_values=True, grid=grid)
        finite = np.isfinite(kappa) & np.isfinite(speed)
        return index, tau, kappa, np.where(finite | np.isnan(error), error, np.inf)

    def _unresolved_spans(self, rounding):
        """The spans to redo in exact arithmetic: kappa's rounding bound over
        EXACT_ROUNDING_LIMIT of the span's largest |kappa| (at the nodes; at least
        STRAIGHT_KAPPA / size), or (a span called straight, N within its rounding bound) over
        STRAIGHT_KAPPA / size itself: the bound is too wide to tell a line from a curved
        sliver (a span 1e-8 of a rational curve long)."""
        index, _, kappa, error = rounding
        floor = STRAIGHT_KAPPA / self.size
        span_kappa = np.fmax(np.fmax.reduce(_by_span(kappa, self.spans), axis=0), floor)
        with np.errstate(invalid="ignore", over="ignore"):
            unsure = np.where(self.straight[index], error > floor,
                              error > EXACT_ROUNDING_LIMIT * span_kappa[index])
        return np.unique(index[unsure])

    def _end_tangent(self, spans, tau):
        """Tangent direction at a span end, as the one-sided limit: where r' vanishes there
        (lost in its rounding: coincident poles) it is the first derivative that does not
        vanish (r'' to STALL_RTOL of the first three), with the sign of
        r'(tau) ~ r^(k) (tau - end)^(k - 1) on that side."""
        grid = (np.asarray(spans), _END if tau == 1.0 else _START)
        r = self._derivatives(*_grid_points(*grid), 3, grid)[1:]
        size = sum(np.linalg.norm(d, axis=-1) for d in r)
        sign = -1 if tau == 1.0 else 1
        stalled = self._speed_is_noise(spans, tau)
        direction = np.where(stalled[:, None], sign * r[1], r[0])
        stalled &= np.linalg.norm(r[1], axis=-1) <= STALL_RTOL * size
        return np.where(stalled[:, None], r[2], direction)

    def features(self):
        """Exact breakpoints of |kappa|'s behaviour, in span space (found once, for all the
        curves computed with this one: `fields`).

        Returns (boundaries, kinds, trends): boundaries from 0 to the span count; kinds[j]
        names interior boundary j+1 ('max', 'min', 'inflection', 'discontinuity' or
        'transition' between a constant and a varying stretch); trends[j] is +1, -1 or 0 for
        |kappa| on the piece between boundaries j and j+1.
        """
        if self._features is None:
            self._batch._find_features()
        boundaries, kinds, trends = self._features
        return boundaries.copy(), list(kinds), list(trends)

    def _find_features(self):
        """features of every member of this batch field, all spans at once; a member's start
        is a boundary of the batch's, where nothing carries over from the member before."""
        candidates = [np.arange(1, self.spans, dtype=float),
                      self._roots(self._e, self._e_bound, ~self.constant, self._extremum_step)]
        if self.planar:
            candidates.append(self._roots(self._n, self._n_bound, ~self.straight,
                                          self._inflection_step))
        cuts = np.unique(np.concatenate([[0.0, float(self.spans)], *candidates]))
        first_cut = np.searchsorted(cuts, self._starts)      # where each member starts
        i, tau = self._locate_spans((cuts[:-1] + cuts[1:]) / 2)
        kappa, g = self._local_at(i, tau)[:2]
        side = np.where(self.straight[i], 0, np.sign(kappa))
        trend = np.where(self.constant[i] | ~np.isfinite(g), 0, np.sign(g)).astype(int)
        trend = self._without_noise_trends(cuts, i, trend, first_cut[self._owner[i]])
        if self._members[0]._broken is None:    # (all members get theirs at once)
            self._find_broken_knots()
        broken = np.concatenate([np.append(m._broken, False) for m in self._members])
        inner = np.arange(1, len(cuts) - 1)
        v = cuts[inner]
        knot = np.where(v == np.floor(v), v.astype(int) - 1, -1)   # -1: not at a knot
        jump = broken[knot]
        inflection = ~jump & self.planar & (side[inner - 1] * side[inner] < 0)
        before, after = trend[inner - 1], trend[inner]
        kept = jump | inflection | (before != after)
        kept[first_cut[1:] - 1] = True
        turn_kind = np.where((before == 1) & (after == -1), "max",
                             np.where((before == -1) & (after == 1), "min", "transition"))
        kinds = np.where(jump, "discontinuity", np.where(inflection, "inflection",
                                                         turn_kind))[kept].tolist()
        boundaries = np.concatenate([[0.0], v[kept], [float(self.spans)]])
        trends = [int(trend[0])] + after[kept].tolist()
        kappa = np.abs(self.curvature(boundaries))
        ends = np.searchsorted(boundaries, np.append(self._starts, self.spans))
        for member, start, a, b in zip(self._members, self._starts, ends[:-1], ends[1:]):
            member._features = _without_noise_pairs(boundaries[a:b + 1] - start,
                                                    kinds[a:b - 1], trends[a:b],
                                                    kappa[a + 1:b].tolist())

    def _without_noise_trends(self, cuts, spans, trends, first):
        """Trends of the stretches between cuts, with those over which |kappa| changes by no
        more than CONSTANT_RTOL (roots of an E that is rounding noise: an arc of high degree,
        a sliver) taking the trend of the stretch before them, or 0 at the start of a curve
        (first: the index of the first stretch of each one's curve) and after a constant
        one: they carry no extremum of their own."""
        ends = np.abs([self._local_at(spans, cuts[:-1] - spans, order=2)[0],
                       self._local_at(spans, cuts[1:] - spans, order=2)[0]])
        with np.errstate(invalid="ignore"):
            noise = np.abs(ends[1] - ends[0]) <= CONSTANT_RTOL * ends.max(axis=0)
        own = ~noise | (trends == 0)
        last = np.maximum.accumulate(np.where(own, np.arange(len(trends)), -1))
        return np.where(own, trends, np.where(last >= first, trends[np.maximum(last, 0)], 0))


def _without_noise_pairs(boundaries, kinds, trends, kappa):
    """(boundaries, kinds, trends) without each max-min pair side by side whose curvatures
    (|kappa| at the interior boundaries) agree to NOISE_PAIR_RTOL: a double root of E (a
    stationary, not extremal, point of kappa) that rounding split."""
    boundaries = list(boundaries)
    j = 0
    while j < len(kinds) - 1:
        pair = {kinds[j], kinds[j + 1]} == {"max", "min"}
        if pair and abs(kappa[j] - kappa[j + 1]) <= NOISE_PAIR_RTOL * max(kappa[j],
                                                                          kappa[j + 1]):
            del boundaries[j + 1:j + 3], kinds[j:j + 2], kappa[j:j + 2], trends[j + 1:j + 3]
            j = max(j - 1, 0)
        else:
            j += 1
    return np.array(boundaries), kinds, trends


def fields(curves, normals=None):
    """The CurvatureField of each curve (with its normal: as CurvatureField(curve, normal)),
    computed together: curves of one kind (degree, planar or not, rational or not) go through
    every array operation at once, span by span, so two hundred curves of ten spans cost
    little more than one of two thousand.  Returns, for each curve, its field or the
    ValueError (DegenerateCurve among them) that CurvatureField raises for it."""
    normals = [None] * len(curves) if normals is None else normals
    results, groups = [None] * len(curves), {}
    for k, (curve, normal) in enumerate(zip(curves, normals)):
        field = CurvatureField.__new__(CurvatureField)
        try:
            local = field._frame(curve, normal)
        except ValueError as error:
            results[k] = error
            continue
        groups.setdefault((curve.degree, field.planar, field.rational), []).append(
            (k, field, local))
    for members in groups.values():
        for chunk in _chunks(members, lambda member: member[1].spans):
            indices, group, local = zip(*chunk)
            for k, field, error in zip(indices, group, _compute(group, local)):
                results[k] = field if error is None else error
    return results


def _chunks(items, spans):
    """items in consecutive runs of at most BATCH_SPANS spans (spans(item)) each, or of one
    item that has more: a position in a batch is v = span index + tau, whose rounding grows
    with the index, so a batch keeps it to what a curve of BATCH_SPANS spans has alone."""
    chunk, total = [], 0
    for item in items:
        if chunk and total + spans(item) > BATCH_SPANS:
            yield chunk
            chunk, total = [], 0
        chunk.append(item)
        total += spans(item)
    if chunk:
        yield chunk


def _compute(group, local):
    """Fills in the fields of `group` (of one kind, their `_frame` set; local: their curves in
    their own frames) as one field of unit size holding all their spans, whose arrays each
    field then views.  Every decision is relative to the size (the local frame's), so each
    field gets what it would get alone.  Spans that floating point cannot resolve are redone
    in exact arithmetic from the stored poles (`nurbs.exact_span_taylor`), if a curve has no
    more than EXACT_SPANS_LIMIT of them.  Returns, per field, None or the ValueError saying
    why its curvature cannot be computed."""
    batch = CurvatureField.__new__(CurvatureField)
    batch.planar, batch.beta, batch.rational = group[0].planar, group[0].beta, group[0].rational
    batch.size = 1.0
    counts = np.array([field.spans for field in group])
    starts = np.cumsum(counts) - counts
    batch.spans = int(counts.sum())
    batch._owner = np.repeat(np.arange(len(group)), counts)    # the member of each span
    polynomials = [span_polynomials(curve)[1:] for curve in local]
    batch._taylor, batch._taylor_bound = _span_local(
        *(np.concatenate([p[j] for p in polynomials], axis=2) for j in (0, 1)))
    batch._feature_polynomials()
    rounding = batch._rounding_at_nodes()
    unresolved = batch._unresolved_spans(rounding)
    owner = batch._owner
    redo = [(k, unresolved[owner[unresolved] == k]) for k in np.unique(owner[unresolved])]
    redo = [(k, spans) for k, spans in redo if spans.size <= EXACT_SPANS_LIMIT]
    for k, spans in redo:     # their digits, from exact arithmetic
        field = group[k]
        batch._taylor[:, :, spans], batch._taylor_bound[:, :, spans] = exact_span_taylor(
            field.curve, field.breaks, spans - starts[k], field._transform)
    if redo:
        batch._feature_polynomials()
        rounding = batch._rounding_at_nodes()
    relative = batch._relative_rounding(rounding)
    node_owner = owner[rounding[0]]
    worst = np.maximum.reduceat(_by_span(relative, batch.spans).max(axis=0), starts)
    errors = [None] * len(group)
    for k in np.nonzero(worst > KAPPA_ROUNDING_LIMIT)[0]:
        node = int(np.argmax(np.where(node_owner == k, relative, -1.0)))
        errors[k] = group[k]._resolution_error(rounding[0][node] - starts[k] + rounding[1][node],
                                               relative[node])
    good = [k for k, error in enumerate(errors) if error is None]
    members = [group[k] for k in good]
    if not members:
        return errors
    if len(members) < len(group):      # the others' numbers cannot be trusted: spans out
        keep = np.isin(owner, good)
        for name in ("_taylor", "_taylor_bound"):
            setattr(batch, name, getattr(batch, name)[:, :, keep])
        for name in ("_e", "_e_bound") + (("_n", "_n_bound") if batch.planar else ()):
            setattr(batch, name, getattr(batch, name)[:, keep])
        batch.straight, batch.constant = batch.straight[keep], batch.constant[keep]
        counts = counts[good]
        batch.spans = int(counts.sum())
    batch._members, batch._counts = members, counts
    batch._starts = starts = np.cumsum(counts) - counts
    batch._owner = np.repeat(np.arange(len(members)), counts)
    grid = (np.arange(batch.spans), arclength.kronrod_x)
    whole_spans = batch._speed_at(*_grid_points(*grid), grid=grid).reshape(-1, batch.spans).T
    tables = arclength.arc_tables(batch._speed_at, starts, counts, whole_spans)
    for field, start, count, (cuts, cut_arc, node_speed) in zip(members, starts, counts,
                                                                  tables):
        part = slice(start, start + count)
        field._taylor = batch._taylor[:, :, part]
        field._taylor_bound = batch._taylor_bound[:, :, part]
        field._e, field._e_bound = batch._e[:, part], batch._e_bound[:, part]
        field._n, field._n_bound = ((batch._n[:, part], batch._n_bound[:, part])
                                    if batch.planar else (None, None))
        field.straight, field.constant = batch.straight[part], batch.constant[part]
        field.quadrature_cuts = cuts - start
        field._cut_arc, field._node_speed = cut_arc * field.size, node_speed * field.size
        field.length = float(field._cut_arc[-1])
        field._inverse_arc = None   # the table at_arc_length builds on first use
        field._batch = batch        # which finds the features and broken knots of all
        field._features = field._broken = None
    return errors


def _unit(vector):
    vector = np.asarray(vector, dtype=float)
    norm = np.linalg.norm(vector)
    if vector.shape != (3,) or not np.isfinite(norm) or norm == 0:
        raise ValueError("normal must be a finite, non-zero 3-vector")
    return vector / norm


_START, _END = np.array([0.0]), np.array([1.0])
_CHECKPOINT_NODES = np.linspace(0, 1, CHECKPOINTS)


def _grid_points(spans, nodes):
    """(span, tau) of every span at every node, node by node (reshape to (nodes, spans))."""
    return np.tile(spans, len(nodes)), np.repeat(nodes, len(spans))


def _by_span(values, spans):
    """Values at `_grid_points` of all spans as (nodes, spans)."""
    return np.reshape(values, (-1, spans))


def _evaluate(coefficients, i, tau, order, grid=None, magnitudes=False):
    """[p, p', ..., p^(order)] of the span polynomials (`span_polynomials`' layout: each half
    of a span from its own end) in spans i at local tau, by Horner's scheme; or, with grid =
    (spans, nodes) of which i, tau are the points, by one matrix product per derivative
    (`_node_matrices`).  magnitudes: coefficients are bounds, and so are the results (|tau|)."""
    if grid is None:
        side = (tau > 0.5).astype(int)
        t = tau - side
        return _horner(coefficients[:, side, i], (np.abs(t) if magnitudes else t)[..., None],
                       order)
    spans, nodes = grid
    matrices, sides = _node_matrices(tuple(nodes.tolist()), coefficients.shape[0], order,
                                     magnitudes)
    values = np.empty((order + 1, len(nodes), len(spans), coefficients.shape[-1]))
    for side, at in sides:       # each node from its own half's coefficients only
        values[:, at] = np.tensordot(matrices[:, at], coefficients[:, side, spans],
                                     axes=(2, 0))
    return list(values.reshape(order + 1, len(i), coefficients.shape[-1]))


@functools.lru_cache(maxsize=64)
def _node_matrices(nodes, terms, order, magnitudes):
    """(M, sides): M[m] @ (a span's coefficients on each node's side, PPoly order) is the
    m-th derivative at the nodes; sides: [(side, the nodes' indices on it)], side 1 for the
    nodes past the middle, taken from the span's end."""
    nodes = np.array(nodes)
    side = (nodes > 0.5).astype(int)
    t = nodes - side
    t = np.abs(t) if magnitudes else t
    power = np.arange(terms)[::-1]
    matrices = np.zeros((order + 1, len(nodes), terms))
    for m in range(order + 1):
        falling = np.array([math.perm(int(p), m) for p in power], dtype=float)
        matrices[m] = np.where(power >= m, falling * t[:, None] ** np.maximum(power - m, 0),
                               0.0)
    return matrices, [(k, np.flatnonzero(side == k)) for k in (0, 1) if (side == k).any()]


def _horner(c, tau, derivatives):
    """[p, p', ...] (derivatives in tau) of power coefficients c (PPoly order) at tau."""
    values = [np.broadcast_to(c[0], np.broadcast_shapes(c[0].shape, tau.shape))]
    computed = min(derivatives, len(c) - 1)     # the others vanish
    values += [np.zeros(values[0].shape)] * derivatives
    for k in range(1, len(c)):
        for m in range(computed, 0, -1):
            values[m] = values[m] * tau + m * values[m - 1]
        values[0] = values[0] * tau + c[k]
    return values


def _dot_values(a, b):
    return np.einsum("...i,...i->...", a, b)


def _cross_values(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _span_local(taylor, rounding):
    """Each span's Taylor coefficients (`span_polynomials`' layout) moved to the span's own
    frame: the homogeneous coordinates scaled so that max |W_k| = 1 (r = X / W does not
    change) and the origin at the span's start point r0 (curvature does not change), so every
    coefficient is of the size of the span's own geometry, not of the whole curve's.  Returns
    the coefficients and a bound of their magnitude and rounding, to which the translation
    X - r0 W adds |r0| times W's."""
    scale = np.abs(taylor[:, 0, :, -1]).max(axis=0)[:, None]
    h, bound = taylor / scale, (np.abs(taylor) + rounding) / scale
    w, w_bound = h[..., -1:], bound[..., -1:]
    r0 = h[-1, 0, :, :-1] / w[-1, 0]
    x = h[..., :-1] - r0 * w
    x_bound = bound[..., :-1] + np.abs(r0) * w_bound
    return np.concatenate([x, w], axis=-1), np.concatenate([x_bound, w_bound], axis=-1)


def _power_derivatives(c, bound, order):
    """[(p, bound), (p', bound'), ...] up to `order` for ascending power coefficients on axis
    0; the derivative of a constant is a zero constant."""
    out = [(c, bound)]
    for _ in range(order):
        c, bound = out[-1]
        k = np.arange(1, len(c), dtype=float).reshape((-1,) + (1,) * (c.ndim - 1))
        out.append((k * c[1:], k * bound[1:]) if len(c) > 1 else (0 * c, 0 * bound))
    return out


def _kappa_bound(n, d, w=None):
    """Per span, a bound of |kappa| = |W^3 N| / D^(3/2) from the Bernstein coefficients
    (convex hull: each polynomial lies between its smallest and largest coefficient); inf
    where D's coefficients do not stay positive."""
    numerator = np.abs(n).reshape(n.shape[0], n.shape[1], -1).sum(axis=-1).max(axis=0)
    if w is not None:
        numerator = numerator * np.abs(w).max(axis=0) ** 3
    low = d.min(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(low > 0, numerator / np.abs(low) ** 1.5, np.inf)


def _as_vector(p):
    """A scalar bounded polynomial with a trailing axis, to multiply vector-valued ones."""
    return p[0][..., None], p[1][..., None]


# Bernstein polynomials carried with a bound of their rounding: (coefficients, bound).
def _mul(a, b):
    return bz.multiply(a[0], b[0]), bz.multiply(a[1], b[1])


def _add(*terms):
    return bz.add(*(t[0] for t in terms)), bz.add(*(t[1] for t in terms))


def _neg(a):
    return -a[0], a[1]


def _scale(k, a):
    return k * a[0], abs(k) * a[1]


def _component(a, k):
    return a[0][..., k], a[1][..., k]


def _cross2(a, b):
    return _add(_mul(_component(a, 0), _component(b, 1)),
                _neg(_mul(_component(a, 1), _component(b, 0))))


def _cross3(a, b):
    parts = [_add(_mul(_component(a, i), _component(b, j)),
                  _neg(_mul(_component(a, j), _component(b, i))))
             for i, j in ((1, 2), (2, 0), (0, 1))]
    return np.stack([p[0] for p in parts], axis=-1), np.stack([p[1] for p in parts], axis=-1)


def _dot(a, b):
    return _add(*(_mul(_component(a, k), _component(b, k)) for k in range(a[0].shape[-1])))


def _vanishes(a, rtol=ROUNDING_RTOL):
    """Spans on which the bounded polynomial is zero up to its rounding, coefficient-wise."""
    small = np.abs(a[0]) <= rtol * a[1]
    return small.reshape(small.shape[0], small.shape[1], -1).all(axis=(0, 2))
