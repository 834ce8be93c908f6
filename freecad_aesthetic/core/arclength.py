# SPDX-License-Identifier: LGPL-2.1-or-later
"""Arc length s(v) = integral of the speed over span space, adaptive Gauss-Kronrod.

The speed |r'| of a NURBS span is not a polynomial (the square root of one, divided by W^2 on
a rational span) and its complex singularities (the zeros of |r'|^2, the zeros of W) can sit
close to the span, where any fixed rule fails.  So every span starts as one interval and each
interval gets the 21-point Kronrod rule with its embedded 10-point Gauss rule; |K - G| is an
estimate of the Gauss rule's error, the Kronrod result being far more accurate (degree 31
against 19).  An interval is resolved when

    |K - G| <= ARC_RTOL (|K| + width * length share per unit of span space),

where the share term is a floor for intervals on which the speed nearly vanishes (a cusp), or
when |K - G| is within a few times the rounding noise of the speeds, measured by evaluating
them again a few units in the last place away (a high-degree span, whose power-basis
evaluation loses digits; halving cannot help there).  The others are halved, all of them at once as arrays, until resolved; after ARC_MAX_LEVELS halvings
an interval (a few around a real zero of the speed, a kink that converges only like width^2)
is taken as it is: by then its width, and so its error, is negligible.

s(v) inside an interval is the Kronrod rule on [interval start, v]: continuous at the cuts and,
for a resolved interval, increasing wherever the speed exceeds the rule's error.  The inverse
v(s) is a cubic Hermite table per interval, with arc lengths from the integral of the
interpolant of the speeds at the Kronrod nodes, which the Kronrod rule integrates exactly.
"""
import numpy as np

ARC_RTOL = 1e-12              # |K - G| relative to the interval's arc (or the floor) that is
                              # resolved; the Kronrod result is much better than that
ARC_MAX_LEVELS = 60           # halvings before an interval (a cusp's) is taken as it is
NOISE_ULPS = 4                # the nodes' shift that shows the speed's rounding noise
NOISE_FACTOR = 4              # |K - G| below this many times the noise (per unit width) is
                              # rounding: halving would not reduce it
TABLE_POINTS = 16             # segments per interval in at_arc_length's table
_GAUSS_POINTS = 10            # the embedded Gauss rule; Kronrod has 2 * 10 + 1 points

_legendre = np.polynomial.legendre


def gauss_rule(points):
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = _legendre.leggauss(points)
    return (x + 1) / 2, w / 2


def _kronrod_rule(n):
    """(nodes, Kronrod weights, Gauss weights (0 at the added nodes)) on [0, 1].

    The n + 1 added nodes are the roots of the Stieltjes polynomial E, of degree n + 1 and
    orthogonal to every polynomial of degree <= n under the weight P_n; the weights make the
    rule exact on P_0 .. P_2n (it is then exact to degree 3n + 1)."""
    x, w = _legendre.leggauss(2 * n + 2)       # exact for the triple products below
    vander = _legendre.legvander(x, n + 1)
    triple = (vander[:, :n + 1] * (w * vander[:, n])[:, None]).T @ vander   # [j, k]
    coefficients = np.append(np.linalg.lstsq(triple[:, :n + 1], -triple[:, n + 1],
                                             rcond=None)[0], 1.0)
    gauss_x, gauss_w = _legendre.leggauss(n)
    nodes = np.sort(np.concatenate([gauss_x, _legendre.legroots(coefficients).real]))
    moments = np.zeros(2 * n + 1)
    moments[0] = 2.0
    kronrod_w = np.linalg.solve(_legendre.legvander(nodes, 2 * n).T, moments)
    embedded = np.zeros(2 * n + 1)
    embedded[1::2] = gauss_w
    return (nodes + 1) / 2, kronrod_w / 2, embedded / 2


kronrod_x, kronrod_w, _embedded_gauss_w = _kronrod_rule(_GAUSS_POINTS)


def _integrated_interpolation_weights(t):
    """W with W @ (values at the Kronrod nodes) = integral over [0, t] of their interpolating
    polynomial, for each t in [0, 1] (in Legendre series, which integrate in closed form)."""
    points = len(kronrod_x)
    to_series = np.linalg.inv(_legendre.legvander(2 * kronrod_x - 1, points - 1))
    integral = _legendre.legint(to_series, lbnd=-1, axis=0)     # one column per node
    return _legendre.legval(2 * t - 1, integral).T / 2           # dx = 2 dt


_table_t = np.arange(TABLE_POINTS) / TABLE_POINTS
_table_weights = _integrated_interpolation_weights(_table_t)


def node_speeds(speed_at, lo, width, nodes=kronrod_x):
    """Speeds at the nodes (in [0, 1]) of the intervals [lo, lo + width], each in a span."""
    i = np.floor(lo).astype(int)
    tau = (lo - i)[:, None] + width[:, None] * nodes
    return speed_at(i[:, None], tau)


def _noise(speed_at, lo, width, speed):
    """The rounding noise of the speeds at an interval's nodes: their largest change when the
    nodes move by NOISE_ULPS units in the last place, which leaves the exact speed alone (to
    far below the tolerance, even in a narrow peak) but not the rounding of its evaluation."""
    i = np.floor(lo).astype(int)
    tau = (lo - i)[:, None] + width[:, None] * kronrod_x
    moved = speed_at(i[:, None], tau + NOISE_ULPS * np.spacing(tau))
    return np.max(np.abs(moved - speed), axis=1)


def arc_table(speed_at, spans, whole_spans=None):
    """(cuts, arc length at each cut, speeds at the Kronrod nodes of each interval): span
    space [0, spans] cut into resolved intervals.  speed_at(i, tau): the speed in spans i at
    local tau (broadcast); whole_spans: its values at the Kronrod nodes of every span, if the
    caller has a faster way to them."""
    return arc_tables(speed_at, [0], [spans], whole_spans)[0]


def arc_tables(speed_at, starts, counts, whole_spans=None):
    """`arc_table` of several curves at once, curve k on the spans starting at starts[k]
    (ascending) of counts[k] spans, all intervals halved together: [(cuts, arc length at each
    cut from the curve's own start, node speeds)] with cuts in the shared span space.
    whole_spans: the speeds at the Kronrod nodes of those spans, in that order."""
    starts, counts = np.asarray(starts, dtype=int), np.asarray(counts, dtype=int)
    lo = np.concatenate([np.arange(a, a + c) for a, c in zip(starts, counts)]).astype(float)
    width = np.ones(len(lo))
    share = np.zeros(starts[-1] + counts[-1])    # by span: its curve's arc length / its spans
    done_lo, done_arc, done_speed = [], [], []
    for level in range(ARC_MAX_LEVELS + 1):
        speed = (whole_spans if level == 0 and whole_spans is not None
                 else node_speeds(speed_at, lo, width))
        arc = speed @ kronrod_w * width
        gap = np.abs(arc - speed @ _embedded_gauss_w * width)
        if level == 0:
            first = np.cumsum(counts) - counts
            share[lo.astype(int)] = np.repeat(np.add.reduceat(arc, first) / counts, counts)
        resolved = gap <= ARC_RTOL * (np.abs(arc) + share[lo.astype(int)] * width)
        if not resolved.all():
            resolved[~resolved] = gap[~resolved] <= NOISE_FACTOR * width[~resolved] * _noise(
                speed_at, lo[~resolved], width[~resolved], speed[~resolved])
        if level == ARC_MAX_LEVELS:
            resolved[:] = True
        done_lo.append(lo[resolved])
        done_arc.append(arc[resolved])
        done_speed.append(speed[resolved])
        split = ~resolved
        half = width[split] / 2
        lo = np.concatenate([lo[split], lo[split] + half])
        width = np.concatenate([half, half])
        if not lo.size:
            break
    lo, arc = np.concatenate(done_lo), np.concatenate(done_arc)
    order = np.argsort(lo)
    lo, arc, speed = lo[order], arc[order], np.concatenate(done_speed)[order]
    ends = starts + counts
    return [(np.append(lo[a:b], float(end)), np.concatenate([[0.0], np.cumsum(arc[a:b])]),
             speed[a:b])
            for a, b, end in zip(np.searchsorted(lo, starts), np.searchsorted(lo, ends), ends)]


def arc_length(speed_at, cuts, cut_arc, v):
    """Arc length from span-space 0 to v (vectorised): the Kronrod rule from v's cut."""
    v = np.asarray(v, dtype=float)
    j = np.clip(np.searchsorted(cuts, v, side="right") - 1, 0, len(cuts) - 2)
    start = cuts[j]
    width = v - start
    i = np.floor(start).astype(int)
    tau = (start - i)[..., None] + width[..., None] * kronrod_x
    return cut_arc[j] + width * (speed_at(i[..., None], tau) @ kronrod_w)


def inverse_table(speed_at, cuts, cut_arc, node_speed):
    """Per table segment: s at its start, s step, v at its start, v step, and dv/dt at
    both ends (t the segment's local parameter), all from the segment's own span."""
    widths = np.diff(cuts)
    t = np.append(_table_t, 1.0)
    arc = cut_arc[:-1, None] + widths[:, None] * (node_speed @ _table_weights.T)
    arc = np.column_stack([arc, cut_arc[1:]])
    i = np.floor(cuts[:-1]).astype(int)
    tau = (cuts[:-1] - i)[:, None] + widths[:, None] * t
    v = i[:, None] + tau
    speed = speed_at(i[:, None], tau)
    s_step, v_step = np.diff(arc, axis=1), np.diff(v, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope0, slope1 = s_step / speed[:, :-1], s_step / speed[:, 1:]
    return tuple(a.ravel() for a in (arc[:, :-1], s_step, v[:, :-1], v_step, slope0, slope1))


def at_arc_length(table, s):
    """Span-space positions at arc lengths s from an `inverse_table`: cubic Hermite
    interpolation of v(s) with dv/ds = 1 / speed: for placing samples, not for exact
    positions (s(v) off by up to about 1e-5 of the length where the speed varies by orders of
    magnitude in a span, far less on ordinary spans)."""
    s_start, s_step, v_start, v_step, slope0, slope1 = table
    s = np.asarray(s, dtype=float)
    k = np.clip(np.searchsorted(s_start, s, side="right") - 1, 0, len(s_start) - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip(np.where(s_step[k] > 0, (s - s_start[k]) / s_step[k], 0.0), 0.0, 1.0)
        t2, t3 = t * t, t * t * t
        cubic = ((t3 - 2 * t2 + t) * slope0[k] + (t3 - t2) * slope1[k]
                 + (3 * t2 - 2 * t3) * v_step[k])
    return v_start[k] + np.where(np.isfinite(cubic), cubic, t * v_step[k])
