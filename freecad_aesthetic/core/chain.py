# SPDX-License-Identifier: LGPL-2.1-or-later
"""The analysis of a chain of edges as one curve, in one arc-length parameter s.

A chain (`core.joins.chains`) is edges in order, each possibly reversed along it.  Its
analysis is made of the edges' own exact analyses (`report.CurvatureReport`), placed end to
end: s runs from the start of the first edge; a reversed edge is run backwards (its arc length
mirrored, its |kappa| trends flipped, its signed curvature negated).  Curvature is signed
against the chain's plane normal when the whole chain lies in one plane, else unsigned.

Features: the edges' extrema, inflections and knot jumps, and at the joins what the join
makes of the two sides: a join that is G1 or worse is a curvature jump (it ends a piece); a G2
or G3 join lets a monotone piece run on when |kappa| keeps its trend across it, and is an
extremum of the chain (or an inflection, where the signed curvature changes sign through
zero) when the trend turns there.  A piece that runs across joins gets its LCG fit and LAC
deviation over its whole length; a piece of one edge keeps that edge's.  On a closed chain a
piece may run across the chain's start: its s0 is then negative (s0 + length on the chain).
"""
import math
from dataclasses import dataclass

import numpy as np

from . import lcg
from .joins import chain_joins, chain_normal, chains, edges_size, tolerances_with
from .report import EXTREMUM_MARGIN, PIECE_SAMPLES, TRENDS, _unit_formats, piece_text

SMOOTH = ("G2", "G3")          # joins a monotone piece runs across


@dataclass(frozen=True)
class ChainFeature:
    """An extremum, inflection or curvature jump of a chain: where (s along the chain, the
    edge and its own parameter u: at a join, the edge after it and its end there), and the
    curvature (signed along the chain; at a jump the value before, `curvature_after` after).
    at_join: the feature is a join (the Join in `join`)."""
    kind: str              # 'max' | 'min' | 'inflection' | 'jump'
    s: float
    edge: str
    u: float
    curvature: float
    point: tuple
    curvature_after: float = math.nan
    join: object = None

    @property
    def at_join(self):
        return self.join is not None

    @property
    def curvature_before(self):      # a jump's, as a report's Discontinuity names it
        return self.curvature


@dataclass(frozen=True)
class ChainPiece:
    """A stretch of monotone |kappa| along the chain (trend along s), over one or more edges."""
    s0: float
    s1: float
    trend: str             # 'increasing' | 'decreasing' | 'constant'
    curvature0: float
    curvature1: float
    alpha_min: float
    alpha_max: float
    lcg_slope: float
    lcg_intercept: float
    lcg_r2: float
    lac_deviation: float
    edges: tuple           # names of the edges it runs over, in chain order
    joins: int             # G2/G3 joins it runs across
    lcg_s0: float          # the arc-length window of the LCG fit and the alpha range (as a
    lcg_s1: float          # report's Piece: EXTREMUM_MARGIN left out at extrema, inflections)


@dataclass(frozen=True)
class _Part:
    """One edge's piece placed on the chain (before pieces are merged across joins)."""
    edge: int              # index into the chain's edges
    piece: int             # index into that edge's report.pieces
    s0: float
    s1: float
    trend: str
    curvature0: float
    curvature1: float


class ChainReport:
    """The curvature analysis of one chain.  reports: a CurvatureReport per edge (all the
    edges given to `core.joins.chains`); ends: their EdgeEnds; names: theirs; chain: a
    `core.joins.Chain` of them; size: the scale of the joins' floors (`joins.edges_size`).
    Values at arc lengths (`locate`, `curvature`, ...) place s by `CurvatureField.at_arc_length`
    (to about 1e-5 of an edge's length at worst); the features are exact."""

    def __init__(self, reports, ends, names, chain, tolerances, size):
        order = [k for k, _ in chain.edges]
        self.closed = chain.closed
        self.names = [names[k] for k in order]
        self.reports = [reports[k] for k in order]
        self.reversed = [r for _, r in chain.edges]
        normal = chain_normal(ends, chain, size)
        self.planar = normal is not None
        self.normal = None if normal is None else tuple(float(x) for x in normal)
        self._signs = [_sign(ends[k], r, normal) for k, r in chain.edges]
        lengths = [r.length for r in self.reports]
        self.offsets = np.concatenate([[0.0], np.cumsum(lengths)])
        self.length = float(self.offsets[-1])
        self.joins = chain_joins(ends, names, chain, tolerances, size)
        self._parts = [self._placed_parts(k) for k in range(len(order))]
        self.extrema, self.inflections, self.jumps = [], [], []
        for k in range(len(order)):
            self._add_edge_features(k)
        self.pieces = self._merge()
        for features in (self.extrema, self.inflections, self.jumps):
            features.sort(key=lambda f: f.s)
        self.is_monotone = not self.extrema and not self.jumps

    # -- placing the edges ------------------------------------------------------------------
    def _s(self, k, s):
        """Chain arc length of edge k's own arc length s (an array or a number)."""
        s = np.asarray(s, dtype=float)
        return self.offsets[k] + (self.reports[k].length - s if self.reversed[k] else s)

    def _kappa(self, k, kappa):
        kappa = np.asarray(kappa, dtype=float)
        return np.abs(kappa) if self._signs[k] is None else self._signs[k] * kappa

    def _placed_parts(self, k):
        """Edge k's pieces on the chain, from its exact features (`piece_bounds`: the LCG
        fits of a piece that runs on across a join would be made for nothing)."""
        back = self.reversed[k]
        parts = []
        for j, (s0, s1, trend, kappa0, kappa1) in enumerate(zip(*self.reports[k].piece_bounds)):
            s0, s1 = sorted(self._s(k, [s0, s1]).tolist())
            kappa0, kappa1 = self._kappa(k, [kappa0, kappa1]).tolist()
            trend = TRENDS[-trend if back else trend]
            parts.append(_Part(k, j, s0, s1, trend,
                               *((kappa1, kappa0) if back else (kappa0, kappa1))))
        return parts[::-1] if back else parts

    def _add_edge_features(self, k):
        report, name = self.reports[k], self.names[k]
        for e in report.extrema:
            self.extrema.append(ChainFeature(e.kind, float(self._s(k, e.s)), name, e.u,
                                             float(self._kappa(k, e.curvature)), e.point))
        if report.inflections:
            u = np.array(report.inflections)
            for x, s, point in zip(u.tolist(), self._s(k, report.arc_length(u)).tolist(),
                                   map(tuple, report.points(u).tolist())):
                self.inflections.append(ChainFeature("inflection", s, name, x, 0.0, point))
        for d in report.discontinuities:
            before, after = self._kappa(k, [d.curvature_before, d.curvature_after]).tolist()
            if self.reversed[k]:
                before, after = after, before
            self.jumps.append(ChainFeature("jump", float(self._s(k, d.s)), name, d.u, before,
                                           d.point, after))

    # -- pieces across joins ------------------------------------------------------------------
    def _merge(self):
        """The chain's pieces: the edges' parts in chain order, run on across the smooth joins
        where the trend goes on; the features the joins are get added on the way."""
        sequence = [p for parts in self._parts for p in parts]
        starts = np.cumsum([0] + [len(parts) for parts in self._parts]).tolist()
        new_piece = [True] * len(sequence)          # a piece starts at sequence[i]
        for k in range(len(self._parts) - 1):
            i = starts[k + 1]
            new_piece[i] = not self._join_feature(self.joins[k], sequence[i - 1], sequence[i],
                                                  k + 1)
        wraps = False
        if self.closed and len(self._parts) > 1:     # (one closed edge: its own seam's)
            wraps = self._join_feature(self.joins[-1], sequence[-1], sequence[0], 0)
        groups = []
        for part, new in zip(sequence, new_piece):
            if new:
                groups.append([part])
            else:
                groups[-1].append(part)
        if wraps and len(groups) > 1:
            groups[0] = groups.pop() + groups[0]
        self._groups = groups
        return [self._piece(group) for group in groups]

    def _join_feature(self, join, before, after, b):
        """Whether a piece runs on across `join` (from part `before` to `after`, which starts
        edge b); adds the feature the join is, if any."""
        s = float(self.offsets[b])
        edge, u = self.names[b], self._edge_end_u(b)
        if join.continuity not in SMOOTH:
            self.jumps.append(ChainFeature("jump", s, edge, u, join.curvature[0], join.point,
                                           join.curvature[1], join))
            return False
        trends = (before.trend, after.trend)
        if trends[0] == trends[1]:
            return True
        if trends == ("increasing", "decreasing"):
            self.extrema.append(ChainFeature("max", s, edge, u, join.curvature[1], join.point,
                                             join=join))
        elif trends == ("decreasing", "increasing"):
            if self.planar and before.curvature0 * after.curvature1 < 0:
                self.inflections.append(ChainFeature("inflection", s, edge, u, 0.0, join.point,
                                                     join=join))
            else:
                self.extrema.append(ChainFeature("min", s, edge, u, join.curvature[1],
                                                 join.point, join=join))
        return False     # a constant piece meeting a varying one: the trend changes there

    def _edge_end_u(self, k):
        lo, hi = self.reports[k].domain
        return hi if self.reversed[k] else lo

    def _piece(self, parts):
        """A ChainPiece of consecutive parts: one edge's piece as it is; several fitted
        together over the whole stretch, as if it were one curve's piece."""
        edges = tuple(dict.fromkeys(self.names[p.edge] for p in parts))
        first, last = parts[0], parts[-1]
        s0 = first.s0 - (self.length if first.s0 > last.s0 else 0.0)
        if len(parts) == 1:
            o = self.reports[first.edge].pieces[first.piece]
            values = (o.alpha_min, o.alpha_max, o.lcg_slope, o.lcg_intercept, o.lcg_r2,
                      o.lac_deviation)
            window = sorted(self._s(first.edge, [o.lcg_s0, o.lcg_s1]).tolist())
        else:
            window = self._window(s0, last.s1)
            values = ((math.nan,) * 6 if first.trend == "constant"
                      else self._fit(parts, *window))
        return ChainPiece(s0, last.s1, first.trend, first.curvature0, last.curvature1,
                          *values, edges, len(parts) - 1, *window)

    def _window(self, s0, s1):
        """The LCG window of a piece [s0, s1]: EXTREMUM_MARGIN of it left out at an end that
        is an extremum or an inflection of the chain."""
        turns = np.array([f.s for f in self.extrema + self.inflections])
        half = self.length / 2

        def is_turn(s):        # (s0 < 0 on a closed chain: compared modulo its length)
            return bool(np.any(np.abs((turns - s + half) % self.length - half)
                               <= 1e-9 * self.length))
        margin = EXTREMUM_MARGIN * (s1 - s0)
        return [s0 + margin * is_turn(s0), s1 - margin * is_turn(s1)]

    def _fit(self, parts, lo, hi):
        """(alpha min, max, LCG slope, intercept, R^2, LAC deviation) of a piece over several
        edges in its window [lo, hi], as `report` makes them for one curve's piece: samples
        uniform in arc length (each edge's share of them evaluated on its own field), the
        deviation's norms added over the edges."""
        ranges = []        # (field, span-space positions of the samples) per edge
        for part, shift in _unwrapped(parts, self.length):
            a, b = max(part.s0 + shift, lo), min(part.s1 + shift, hi)
            if b <= a:
                continue
            count = max(8, round(PIECE_SAMPLES * len(parts) * (b - a) / (hi - lo)))
            k = part.edge
            local = np.linspace(a, b, count) - shift - self.offsets[k]
            if self.reversed[k]:
                local = self.reports[k].length - local[::-1]
            field = self.reports[k].field
            ranges.append((field, field.at_arc_length(local)))
        alpha, x, y = (np.concatenate(c) for c in zip(*(lcg.alpha_and_lcg_points(f, v)
                                                         for f, v in ranges)))
        slope, intercept, r2, _ = (float(c[0]) for c in lcg.fit_lines(x, y, [0]))
        residual = scale = 0.0
        if math.isfinite(slope):
            for field, v in ranges:
                a, b = lcg.lac_deviation_norms(field, slope, v[:1], v[-1:])
                residual, scale = residual + a[0] ** 2, scale + b[0] ** 2
        finite = alpha[np.isfinite(alpha)]
        return (float(finite.min()) if finite.size else math.nan,
                float(finite.max()) if finite.size else math.nan,
                slope, intercept, r2, math.sqrt(residual / scale) if scale > 0 else math.nan)

    # -- what the plots read (a CurvatureReport's names) ----------------------------------
    @property
    def name(self):
        return self.names[0] + (f" .. {self.names[-1]}" if len(self.names) > 1 else "")

    @property
    def spans(self):
        return sum(r.spans for r in self.reports)

    @property
    def trends(self):
        """The trend of |kappa| along s on each piece (+1, -1, 0)."""
        return [{"increasing": 1, "decreasing": -1}.get(p.trend, 0) for p in self.pieces]

    @property
    def discontinuities(self):
        return self.jumps

    def join_positions(self):
        """[(s, Join)] of the joins along the chain (a closed chain's last one at s = 0)."""
        return [(float(self.offsets[k + 1]) % self.length if self.length else 0.0, j)
                for k, j in enumerate(self.joins)]

    def digest(self, length_unit=None):
        """One line: name, edges, joins by class, features, length."""
        length, _ = _unit_formats(length_unit)
        classes = [j.continuity for j in self.joins]
        counted = ", ".join(f"{classes.count(c)} {c}" for c in dict.fromkeys(sorted(classes)))
        verdict = "monotone" if self.is_monotone else "NOT monotone"
        shape = "closed" if self.closed else "open"
        return (f"chain {self.name} ({len(self.names)} edges, {shape}; joins "
                f"{counted or 'none'}): {verdict}, {len(self.extrema)} "
                f"extremum(a), {len(self.inflections)} inflection(s), {len(self.jumps)} "
                f"jump(s), length {length(self.length)}")

    # -- values along the chain -------------------------------------------------------------
    def along_chain(self, k, s, kappa):
        """(chain arc length, chain-signed curvature) of edge k's own arc length s and
        curvature kappa (names[k]'s, as its report gives them)."""
        return float(self._s(k, s)), float(self._kappa(k, kappa))

    def locate(self, s):
        """(edge index into `names`, that edge's parameter u) of chain arc lengths s."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, self.length)
        edge = np.clip(np.searchsorted(self.offsets, s, side="right") - 1, 0,
                       len(self.reports) - 1)
        u = np.empty_like(s)
        for k in np.unique(edge).tolist():
            at = edge == k
            local = s[at] - self.offsets[k]
            report = self.reports[k]
            if self.reversed[k]:
                local = report.length - local
            u[at] = report.at_arc_length(local)
        return edge, u

    def curvature(self, s):
        """Curvature at chain arc lengths s: signed along the chain when it is planar."""
        edge, u = self.locate(s)
        kappa = np.empty_like(u)
        for k in np.unique(edge).tolist():
            at = edge == k
            kappa[at] = self._kappa(k, self.reports[k].curvature(u[at]))
        return kappa

    def alpha(self, s):
        """Pointwise LCG slope at s (the same either way along a curve)."""
        edge, u = self.locate(s)
        alpha = np.empty_like(u)
        for k in np.unique(edge).tolist():
            at = edge == k
            alpha[at] = self.reports[k].alpha(u[at])
        return alpha

    def points(self, s):
        edge, u = self.locate(s)
        points = np.empty((len(u), 3))
        for k in np.unique(edge).tolist():
            at = edge == k
            points[at] = self.reports[k].points(u[at])
        return points

    def sample(self, per_span=32):
        """Dense samples for plots, the edges' own (`CurvatureReport.sample`) placed on the
        chain: dict of arrays s, curvature, alpha, lcg_x, lcg_y, piece (into `pieces`), edge
        (into `names`), u (the edge's parameter)."""
        parts = {(p.edge, p.piece): index for index, group in enumerate(self._groups)
                 for p in group}
        columns = {name: [] for name in ("s", "curvature", "alpha", "lcg_x", "lcg_y", "piece",
                                          "edge", "u")}
        for k, report in enumerate(self.reports):
            sample = report.sample(per_span)
            order = slice(None, None, -1) if self.reversed[k] else slice(None)
            placed = {"s": self._s(k, sample["s"]), "curvature": self._kappa(
                k, sample["curvature"]), "alpha": sample["alpha"], "lcg_x": sample["lcg_x"],
                "lcg_y": sample["lcg_y"], "u": sample["u"],
                "piece": np.array([parts[(k, j)] for j in sample["piece"].tolist()]),
                "edge": np.full(len(sample["s"]), k)}
            for name, values in placed.items():
                columns[name].append(np.asarray(values)[order])
        return {name: np.concatenate(values) for name, values in columns.items()}

    # -- text -------------------------------------------------------------------------------
    def summary(self, length_unit=None):
        length, curvature = _unit_formats(length_unit)
        lines = [f"Chain analysis: {self.names[0]}"
                 + (f" .. {self.names[-1]}" if len(self.names) > 1 else "")
                 + f" ({len(self.names)} edge(s), {'closed' if self.closed else 'open'}), "
                 f"length {length(self.length)}",
                 "  planar: curvature signed along the chain" if self.planar else
                 "  not planar: curvature unsigned"]
        for j in self.joins:
            lines.append(f"  join {j.edges[0]} -> {j.edges[1]}: {j.continuity}, angle "
                         f"{math.degrees(j.shown_gap_and_angle()[1]):.3g} deg, curvature jump "
                         f"{100 * j.curvature_jump:.3g} %")
        verdict = "monotone" if self.is_monotone else "NOT monotone"
        lines.append(f"  curvature over the chain is {verdict}: {len(self.extrema)} "
                     f"extremum(a), {len(self.inflections)} inflection(s), {len(self.jumps)} "
                     "jump(s)")
        for f in sorted(self.extrema + self.inflections + self.jumps, key=lambda f: f.s):
            where = (f"{f.join.continuity} join {' -> '.join(f.join.edges)}" if f.at_join
                     else f"{f.edge}, u = {f.u:.10g}")
            if f.at_join and f.join.continuity == "G0":
                where += f", tangent turns {math.degrees(f.join.angle):.3g} deg"
            value = (f"kappa {curvature(f.curvature)} -> {curvature(f.curvature_after)}"
                     if f.kind == "jump" else "" if f.kind == "inflection"
                     else f"kappa = {curvature(f.curvature)}")
            lines.append(f"    {f.kind} at s = {length(f.s)} ({where}) {value}".rstrip())
        lines.append("  pieces (|kappa| trend along s, pointwise alpha range, fitted LCG "
                     "slope, R^2, LAC deviation; edges):")
        for p in self.pieces:
            edges = p.edges[0] + (f" .. {p.edges[-1]} (across {p.joins} join(s))"
                                  if p.joins else "")
            lines.append(f"    s [{length(p.s0, '.6g')}, {length(p.s1, '.6g')}]  "
                         f"{piece_text(p, curvature)}; {edges}")
        return "\n".join(lines)

    def __repr__(self):
        return (f"<ChainReport {len(self.names)} edges, {len(self.joins)} joins, "
                f"{len(self.extrema)} extrema, {len(self.pieces)} pieces>")


def _sign(ends, reversed_, normal):
    """The factor that turns an edge's curvature into the chain's: None for unsigned."""
    if normal is None:
        return None
    sign = 1.0 if ends.normal is None or np.dot(ends.normal, normal) > 0 else -1.0
    return -sign if reversed_ else sign


def _unwrapped(parts, length):
    """[(part, shift)]: the parts of a piece with the shift (-length or 0) that makes their s
    increase along it (the parts before a closed chain's start come first, near its end)."""
    shifts, shift = [], 0.0
    for index, part in enumerate(parts):
        if index and part.s0 < parts[index - 1].s0:    # the piece crosses the chain's start
            shift = length
        shifts.append(shift)
    return [(part, shift - shifts[-1]) for part, shift in zip(parts, shifts)]


def chain_reports(reports, ends, names, tolerances=None, lone_edges_alone=False):
    """A ChainReport for each chain of the edges (`core.joins.chains`; junctions and gaps
    end chains), in the order `all_joins` lists their joins; with `lone_edges_alone`, a chain
    of one edge is given as that edge's own report (no ChainReport made for it)."""
    tolerances = tolerances_with(tolerances)
    found, _, _ = chains([e.points for e in ends], tolerances["position"])
    size = edges_size(ends)
    return [reports[chain.edges[0][0]] if lone_edges_alone and len(chain.edges) == 1
            else ChainReport(reports, ends, names, chain, tolerances, size) for chain in found]
