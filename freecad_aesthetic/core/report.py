# SPDX-License-Identifier: LGPL-2.1-or-later
"""The analysis of one curve: exact features, monotone pieces with their LCG, and a summary."""
import functools
from dataclasses import dataclass

import numpy as np

from . import lcg
from .curvature import CurvatureField
from .nurbs import NurbsCurve

PIECE_SAMPLES = 48        # LCG samples per piece (and at least this many per span in it / 4)
EXTREMUM_MARGIN = 0.1     # fraction of a piece's arc length left out of its alpha range and LCG
                          # fit next to a curvature extremum, where alpha runs off to infinity
                          # like 1 / (s - s_extremum)^2, and next to an inflection, where
                          # log rho runs off to infinity and every curve's LCG tends to slope -1


@dataclass(frozen=True)
class Extremum:
    """A curvature extremum: a maximum or minimum of |kappa| inside the curve."""
    u: float
    kind: str          # 'max' | 'min'
    curvature: float   # kappa there (signed for planar curves)
    s: float           # arc length from the start
    point: tuple       # (x, y, z)
    at_knot: bool      # True where the extremum is a kink of kappa at a knot, not a root


@dataclass(frozen=True)
class Discontinuity:
    """A knot where curvature (or the tangent) jumps: not an extremum."""
    u: float
    curvature_before: float
    curvature_after: float
    tangent_turn: float   # radians; 0 for a pure curvature jump
    s: float
    point: tuple


@dataclass(frozen=True)
class Piece:
    """A stretch of monotone |kappa| between consecutive features."""
    u0: float
    u1: float
    s0: float
    s1: float
    trend: str           # 'increasing' | 'decreasing' | 'constant' (of |kappa| along u)
    curvature0: float
    curvature1: float
    alpha_min: float     # pointwise LCG slope range (nan on constant pieces)
    alpha_max: float
    lcg_slope: float     # fitted LCG line: the alpha of the closest log-aesthetic curve
    lcg_intercept: float
    lcg_r2: float
    lcg_max_residual: float
    lac_deviation: float  # RMS of (pointwise alpha - lcg_slope), weighted by (kappa_s^2 /
                          # kappa)^2 ds: eq. (26)'s residual norm over that of kappa_s^2/kappa
    lcg_s0: float         # the arc-length window of the LCG fit and the alpha range: the
    lcg_s1: float         # piece less EXTREMUM_MARGIN at ends that are extrema or inflections


TRENDS = {1: "increasing", -1: "decreasing", 0: "constant"}


class CurvatureReport:
    """Curvature analysis of a NURBS curve.

    Parameters u are the caller's: by default the NURBS parameters; `to_curve` / `from_curve`
    map the caller's parameters to the NURBS curve's and back when they differ (a circle
    converted to NURBS, for instance).  field: a ready field of the same interface in place
    of CurvatureField(curve, normal) (an `offset.OffsetField`; curve is then unused).
    """

    def __init__(self, curve, normal=None, name="", to_curve=None, from_curve=None,
                 field=None):
        self.field = field = field or CurvatureField(curve, normal)
        self.name = name
        self._to_curve = to_curve or (lambda u: u)
        self._from_curve = from_curve or (lambda u: u)
        self.planar = field.planar
        self.normal = None if field.normal is None else tuple(field.normal)
        self.length = field.length
        self.is_straight = bool(field.straight.all())
        boundaries, kinds, trends = field.features()
        self._boundaries = boundaries
        self.extrema, self.inflections, self.discontinuities = [], [], []
        inner = boundaries[1:-1]
        jump_knots = [int(v) - 1 for v, kind in zip(inner, kinds) if kind == "discontinuity"]
        jumps = iter(zip(*(x.tolist() for x in field.knot_jumps(jump_knots))) if jump_knots
                     else ())
        kappa = field.curvature(inner).tolist()
        for j, (v, kind, (u, s, point)) in enumerate(zip(inner, kinds, self._locate(inner))):
            if kind in ("max", "min"):
                self.extrema.append(Extremum(u, kind, kappa[j], s, point, bool(v == np.floor(v))))
            elif kind == "inflection":
                self.inflections.append(u)
            elif kind == "discontinuity":
                self.discontinuities.append(Discontinuity(u, *next(jumps), s, point))
        seam_kind = self._add_seam(field.seam(boundaries, trends))
        self._trends = np.array(trends)
        at_seam = seam_kind in ("max", "min", "inflection")
        self._trimmed = np.array([at_seam] + [k != "discontinuity" for k in kinds] + [at_seam])
        self.is_monotone = not self.extrema and not self.discontinuities

    @property
    def trends(self):
        """The trend of |kappa| on each piece (+1 increasing, -1 decreasing, 0 constant, along
        u), from the exact features: what `pieces` gives without their LCG fits."""
        return self._trends.tolist()

    @functools.cached_property
    def pieces(self):
        """The monotone pieces with their LCG statistics, computed on first use: the exact
        features above do not need them, and a comb or a marker overlay never asks."""
        return self._pieces(self._boundaries, self._trends, self._trimmed)

    # -- helpers -----------------------------------------------------------------------------
    def _add_seam(self, seam):
        """Puts a feature at the seam of a closed curve first in its list, at the domain's
        start; returns its kind (None: nothing happens there)."""
        kind, before, after, turn = seam
        if kind is None:
            return None
        u, s, point = self._locate(np.array([0.0]))[0]
        if kind in ("max", "min"):
            self.extrema.insert(0, Extremum(u, kind, after, s, point, True))
        elif kind == "inflection":
            self.inflections.insert(0, u)
        else:
            self.discontinuities.insert(0, Discontinuity(u, before, after, turn, s, point))
        return kind

    def _locate(self, v):
        """[(u, s, point)] for span-space positions v (an array)."""
        t = self.field.to_parameter(v)
        u = np.asarray(self._from_curve(t), dtype=float).tolist()
        points = self._points(t)
        return list(zip(u, self.field.arc_length(v).tolist(), map(tuple, points.tolist())))

    def _points(self, t):
        """(n, 3) points at the curve's own parameters t."""
        points = self.field.curve.point(t)
        return points if points.shape[1] == 3 else np.column_stack([points, np.zeros(len(t))])

    def _v(self, u):
        return self.field.to_span_space(self._to_curve(np.asarray(u, dtype=float)))

    @functools.cached_property
    def piece_bounds(self):
        """The monotone pieces without their LCG fits: (s0, s1, trend, curvature0,
        curvature1), each a list (s along the curve, trend +1 / -1 / 0 along u, curvature
        just inside each end), from the exact features; what `pieces` also gives."""
        field, boundaries = self.field, self._boundaries
        s = field.arc_length(boundaries)
        kappa0 = field.curvature(boundaries[:-1] + 1e-12)
        kappa1 = field.curvature(boundaries[1:] - 1e-12)
        return (s[:-1].tolist(), s[1:].tolist(), self.trends, kappa0.tolist(), kappa1.tolist())

    def _pieces(self, boundaries, trends, trimmed):
        """All pieces in one vectorised pass.  trimmed[j]: boundary j is an extremum or an
        inflection, so the samples keep EXTREMUM_MARGIN of the arc length away from it."""
        field = self.field
        v0, v1 = boundaries[:-1], boundaries[1:]
        s0, s1, _, kappa0, kappa1 = (np.array(x) for x in self.piece_bounds)
        count = np.maximum(PIECE_SAMPLES,
                           (PIECE_SAMPLES / 4 * (np.ceil(v1) - np.floor(v0))).astype(int))
        starts = np.cumsum(count) - count
        piece = np.repeat(np.arange(len(count)), count)
        margin = EXTREMUM_MARGIN * (s1 - s0)
        first, last = s0 + margin * trimmed[:-1], s1 - margin * trimmed[1:]
        fraction = (np.arange(count.sum()) - starts[piece]) / (count[piece] - 1)
        v = field.at_arc_length(first[piece] + (last - first)[piece] * fraction)
        v = np.clip(v, v0[piece], v1[piece])   # uniform in arc length, inside the piece
        # A piece shorter than the arc-length table resolves (next to a near-cusp) gets its
        # samples piled up at its ends: it is sampled uniformly in the parameter instead.
        within = piece[1:] == piece[:-1]
        piled = np.zeros(len(count), dtype=bool)
        np.logical_or.at(piled, piece[1:][within], np.diff(v)[within] <= 0)
        if piled.any():
            resample = piled[piece]
            lo = v0 + EXTREMUM_MARGIN * (v1 - v0) * trimmed[:-1]
            hi = v1 - EXTREMUM_MARGIN * (v1 - v0) * trimmed[1:]
            v[resample] = (lo[piece] + (hi - lo)[piece] * fraction)[resample]
            first[piled], last[piled] = field.arc_length(lo[piled]), field.arc_length(hi[piled])
        varying = trends != 0
        alpha, x, y = lcg.alpha_and_lcg_points(field, v)
        alpha = np.where(varying[piece], alpha, np.nan)
        alpha_min, alpha_max = np.fmin.reduceat(alpha, starts), np.fmax.reduceat(alpha, starts)
        fits = [np.where(varying, c, np.nan) for c in lcg.fit_lines(x, y, starts)]
        deviation = np.full(len(count), np.nan)
        fitted = np.isfinite(fits[0])
        if fitted.any():
            deviation[fitted] = lcg.lac_deviations(field, fits[0][fitted], v[starts][fitted],
                                                   v[starts + count - 1][fitted])
        ends = np.asarray(self._from_curve(field.to_parameter(boundaries)), dtype=float)
        columns = [c.tolist() for c in (ends[:-1], ends[1:], s0, s1, kappa0, kappa1, alpha_min,
                                        alpha_max, *fits, deviation, first, last)]
        return [Piece(*row[:4], TRENDS[trend], *row[4:])
                for trend, *row in zip(trends.tolist(), *columns)]

    # -- the macro API ---------------------------------------------------------------------
    @property
    def spans(self):
        return self.field.spans

    @property
    def domain(self):
        lo, hi = self._from_curve(np.array(self.field.domain))
        return float(lo), float(hi)

    def curvature(self, u):
        """Curvature at u: signed against `normal` for planar curves, else unsigned."""
        return self.field.curvature(self._v(u))

    def alpha(self, u):
        """Pointwise LCG slope at u; nan where undefined (extrema, arcs, lines)."""
        return lcg.pointwise_alpha(self.field, self._v(u))

    def curvature_slope(self, u):
        """d kappa / ds at u, along increasing u: signed like `curvature` on a planar curve,
        d |kappa| / ds otherwise (1 / length^2)."""
        return self.field.curvature_slope(self._v(u))

    def end_tangents(self):
        """(unit tangent at the start, at the end) along increasing u, 3-vectors: one-sided
        limits, so defined also where r' vanishes at an end (coincident end poles)."""
        return self.field.end_tangent(0), self.field.end_tangent(1)

    def arc_length(self, u):
        """Arc length from the start of the curve to u."""
        return self.field.arc_length(self._v(u))

    def at_arc_length(self, s):
        """Parameters u at arc lengths s from the start (`CurvatureField.at_arc_length`)."""
        return self._u(self.field.at_arc_length(np.asarray(s, dtype=float)))

    def points(self, u):
        """(n, 3) points of the curve at parameters u (an array)."""
        return self._points(self.field.to_parameter(self._v(u)))

    def lcg(self, u):
        """LCG points (log rho, log(rho |ds/drho|)) at u."""
        return lcg.lcg_points(self.field, self._v(u))

    def lac_residual(self, u, alpha):
        """Eq. (26)'s residual kappa_ss - (alpha+1) kappa_s^2 / kappa at u (0 on an LAC)."""
        a, b = lcg.el_terms(self.field, self._v(u), alpha)
        return a - b

    def lac_deviation(self, alpha):
        """Eq. (26)'s residual norm over the whole curve, divided by that of kappa_s^2 / kappa:
        the weighted RMS of (pointwise alpha - alpha), so 0 on an LAC of slope alpha and |d|
        against alpha + d; unit-free, not bounded; nan on a circle or a line."""
        return lcg.lac_deviation(self.field, alpha)

    def lac_energy(self, alpha):
        """J_LAC of paper 001, eq. (16)/(18), over the whole curve, in model units (a length;
        how it scales with the model: `lcg.lac_energy`)."""
        return lcg.lac_energy(self.field, alpha)

    def sample(self, per_span=32):
        """Dense samples for plots: dict of arrays u, s, curvature, alpha, lcg_x, lcg_y, piece
        (read-only: computed once per per_span, for the plots, the overlay and the summary).
        Each piece is sampled on its own, so no sample straddles a feature."""
        samples = self.__dict__.setdefault("_samples", {})
        if per_span not in samples:
            samples[per_span] = self._sample(per_span)
        return dict(samples[per_span])

    def alpha_sample(self, per_span=32):
        """(u, alpha, piece) at the points of `sample(per_span)`, without the arc lengths and
        LCG points `sample` adds: what painting the curve by alpha needs (the overlay)."""
        if per_span in self.__dict__.get("_samples", {}):
            sample = self.sample(per_span)
            return sample["u"], sample["alpha"], sample["piece"]
        v, piece = self._sample_positions(per_span)
        _, g, g1, h, _ = self.field.local(v)
        return self._u(v), lcg.alpha_from_log_derivatives(self.field, v, g, g1, h), piece

    def _sample_positions(self, per_span):
        """(span-space positions, piece index of each): each piece sampled on its own."""
        v0, v1 = self._boundaries[:-1], self._boundaries[1:]
        count = np.maximum(min(8, per_span + 1), (per_span * (v1 - v0)).astype(int) + 2)
        piece = np.repeat(np.arange(len(count)), count)
        fraction = (np.arange(count.sum()) - (np.cumsum(count) - count)[piece]) / (count - 1)[piece]
        v = np.where(fraction < 1, v0[piece] + (v1 - v0)[piece] * fraction, v1[piece])
        return v, piece

    def _u(self, v):
        return np.asarray(self._from_curve(self.field.to_parameter(v)), dtype=float)

    def _sample(self, per_span):
        v, piece = self._sample_positions(per_span)
        kappa, g, g1, h, speed = self.field.local(v)
        x, y = lcg.lcg_from_local(kappa, g, speed)
        sample = {"u": self._u(v), "s": self.field.arc_length(v), "curvature": kappa,
                  "alpha": lcg.alpha_from_log_derivatives(self.field, v, g, g1, h),
                  "lcg_x": x, "lcg_y": y, "piece": piece}
        for values in sample.values():
            values.setflags(write=False)
        return sample

    def curvature_range(self):
        """(lowest, highest) curvature over the curve, exactly: kappa is monotone between
        the features, so its extremes are among its values at the ends, the extrema, the
        inflections (0) and both sides of each jump (found once)."""
        if "_curvature_range" not in self.__dict__:
            lo, hi = self.field.domain
            ends = self.field.curvature(self.field.to_span_space(np.array([lo, hi])))
            values = [*ends.tolist(), *(e.curvature for e in self.extrema),
                      *(0.0 for _ in self.inflections),
                      *(k for d in self.discontinuities
                        for k in (d.curvature_before, d.curvature_after))]
            self._curvature_range = (float(min(values)), float(max(values)))
        return self._curvature_range

    def digest(self, length_unit=None):
        """One line: the name, the feature counts and the curvature range (for many edges at
        once, where `summary` would be pages).  length_unit: as for `summary`."""
        length, curvature = _unit_formats(length_unit)
        lo, hi = self.curvature_range()
        verdict = "monotone" if self.is_monotone else "NOT monotone"
        return (f"{self.name or 'curve'}: {verdict}, {len(self.extrema)} extremum(a), "
                f"{len(self.inflections)} inflection(s), {len(self.discontinuities)} "
                f"jump(s), curvature {curvature(lo, '.4g', False)} .. {curvature(hi, '.4g')}, "
                f"length {length(self.length)}")

    def summary(self, length_unit=None):
        """The analysis as text, made once per unit (the Report view and the panel both show
        it).  length_unit: (name, model units per unit), such as ("in", 25.4) for a model in
        millimetres: lengths and curvatures converted and named; None: model units, unnamed."""
        texts = self.__dict__.setdefault("_summaries", {})
        if length_unit not in texts:
            texts[length_unit] = self._summary_text(length_unit)
        return texts[length_unit]

    def _summary_text(self, length_unit):
        length, curvature = _unit_formats(length_unit)
        lines = [f"Curvature analysis{': ' + self.name if self.name else ''}"]
        curve = self.field.curve
        lo, hi = self.domain
        lines.append(f"  degree {curve.degree}{' rational' if curve.rational else ''}, "
                     f"{self.field.spans} span(s), parameter [{lo:.6g}, {hi:.6g}], "
                     f"length {length(self.length)}")
        if self.planar:
            lines.append("  planar, normal ({:.4g}, {:.4g}, {:.4g}); curvature signed".format(
                *self.normal))
        else:
            lines.append("  not planar: curvature unsigned (|r' x r''| / |r'|^3)")
        if self.is_straight:
            lines.append("  straight: the curvature is zero everywhere"
                         + (f", with {len(self.discontinuities)} corner(s)"
                            if self.discontinuities else ""))
        else:
            low, high = self.curvature_range()
            lines.append(f"  curvature from {curvature(low, '.6g', False)} to "
                         f"{curvature(high)}")
            verdict = "monotone" if self.is_monotone else "NOT monotone"
            lines.append(f"  curvature is {verdict}: {len(self.extrema)} extremum(a), "
                         f"{len(self.inflections)} inflection(s), "
                         f"{len(self.discontinuities)} discontinuity(ies)")
        for e in self.extrema:
            lines.append(f"    {e.kind} of |kappa| at u = {e.u:.10g} (s = {length(e.s)}): "
                         f"kappa = {curvature(e.curvature)}"
                         f"{'  [kink at a knot]' if e.at_knot else ''}")
        for u in self.inflections:
            lines.append(f"    inflection at u = {u:.10g}")
        for d in self.discontinuities:
            what = f", tangent turns {np.degrees(d.tangent_turn):.3g} deg" if d.tangent_turn else ""
            lines.append(f"    jump at u = {d.u:.10g}: kappa {curvature(d.curvature_before)} -> "
                         f"{curvature(d.curvature_after)}{what}")
        if self.is_straight:
            return "\n".join(lines)
        lines.append("  pieces (|kappa| trend, pointwise alpha range, fitted LCG slope, R^2, "
                     "LAC deviation = RMS alpha error of the fit):")
        lines += [f"    u [{p.u0:.6g}, {p.u1:.6g}]  {piece_text(p, curvature)}"
                  for p in self.pieces]
        return "\n".join(lines)

    def __repr__(self):
        return (f"<CurvatureReport {self.name or 'curve'}: {len(self.extrema)} extrema, "
                f"{len(self.inflections)} inflections, {len(self.pieces)} pieces>")


def piece_text(piece, curvature):
    """A piece's line of a summary after its range: trend, alpha range, LCG fit (or its
    constant curvature, formatted by `curvature`)."""
    if piece.trend == "constant":
        return f"constant curvature {curvature(piece.curvature0)}"
    return (f"{piece.trend:10s}  alpha [{piece.alpha_min:.4g}, {piece.alpha_max:.4g}]  LCG "
            f"slope {piece.lcg_slope:.4g}  R^2 {piece.lcg_r2:.5f}  deviation "
            f"{piece.lac_deviation:.3g}")


def analyze_nurbs(degree, knots, poles, weights=None, normal=None, name=""):
    """Analyse a NURBS curve given as arrays (flat knots); see `CurvatureReport`."""
    return CurvatureReport(NurbsCurve(degree, knots, poles, weights), normal, name)


def _unit_formats(length_unit):
    """(length(x), curvature(k, spec, named)) formatting model values in length_unit ((name,
    model units per unit) or None: as they are, unnamed)."""
    name, size = length_unit or ("", 1.0)

    def length(x, spec=".6g"):
        return f"{x / size:{spec}}" + (f" {name}" if name else "")

    def curvature(k, spec=".6g", named=True):
        return f"{k * size:{spec}}" + (f" 1/{name}" if name and named else "")
    return length, curvature
