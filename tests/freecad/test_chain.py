# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.analyze_chain: a chain of edges analysed as one curve, against the analysis of the
uncut curve (features, pieces, LCG fits), closed forms (arcs, an ellipse's vertices, y = x^3's
inflection) and OCC's own curvature and lengths."""
import math

import FreeCAD
import numpy as np
import Part
import pytest

import freecad_aesthetic as fa
from random_curves import random_bspline

V = FreeCAD.Vector
Z = V(0, 0, 1)


def arc(centre, radius, a, b):
    return Part.ArcOfCircle(Part.Circle(centre, Z, radius), a, b).toShape()


def wavy():
    curve = Part.BSplineCurve()
    curve.interpolate([V(x, y, 0) for x, y in ((0, 0), (15, 8), (32, 4), (45, -6), (62, -1),
                                               (80, 10), (95, 6))])
    return curve


def cut(curve, parameters, order, flipped):
    """The curve cut at `parameters`, listed in `order`, the pieces in `flipped` reversed."""
    ends = [curve.FirstParameter, *parameters, curve.LastParameter]
    pieces = [Part.Edge(curve, a, b) for a, b in zip(ends[:-1], ends[1:])]
    return [pieces[k].reversed() if k in flipped else pieces[k] for k in order]


def along(chain, whole):
    """(s on the uncut curve of chain arc length s, whether the chain runs the same way)."""
    start = chain.points(np.array([0.0]))[0]
    forward = np.allclose(start, whole.points(np.array([whole.domain[0]]))[0], atol=1e-9)
    return ((lambda s: np.asarray(s)) if forward else
            (lambda s: whole.length - np.asarray(s))), forward


@pytest.mark.parametrize("order, flipped", [((0, 1, 2, 3), ()), ((2, 0, 3, 1), (1, 2)),
                                            ((3, 2, 1, 0), (0, 1, 2, 3))])
def test_a_spline_cut_into_pieces_is_the_uncut_spline(order, flipped):
    """Cut inside monotone pieces (away from every feature), shuffled and reversed: the chain
    has the uncut curve's length, extrema, inflections and pieces, each piece across the G3
    joins with the uncut piece's trend, alpha range and LCG slope."""
    curve = wavy()
    whole = fa.analyze(curve.toShape())
    features = sorted([e.u for e in whole.extrema] + list(whole.inflections))
    cuts = [(a + b) / 2 for a, b in zip(features[1:4], features[2:5])]
    chain = fa.analyze_chain(cut(curve, cuts, order, set(flipped)))
    assert not chain.closed and len(chain.names) == 4 and len(chain.joins) == 3
    assert {j.continuity for j in chain.joins} == {"G3"}
    assert chain.length == pytest.approx(whole.length, rel=1e-12)
    to_whole, forward = along(chain, whole)
    assert sorted(to_whole([e.s for e in chain.extrema]).tolist()) == pytest.approx(
        sorted(e.s for e in whole.extrema), abs=1e-9 * whole.length)
    assert sorted(abs(e.curvature) for e in chain.extrema) == pytest.approx(
        sorted(abs(e.curvature) for e in whole.extrema), rel=1e-9)
    assert sorted(to_whole([f.s for f in chain.inflections]).tolist()) == pytest.approx(
        sorted(whole.arc_length(np.array(whole.inflections)).tolist()), abs=1e-9 * whole.length)
    assert not chain.jumps and not chain.is_monotone
    pieces = sorted(chain.pieces, key=lambda p: float(to_whole((p.s0 + p.s1) / 2)))
    ordered = sorted(whole.pieces, key=lambda p: p.s0)
    assert len(pieces) == len(ordered)
    for mine, theirs in zip(pieces, ordered):
        assert {mine.trend, theirs.trend} <= {"increasing", "decreasing"}
        assert (mine.trend == theirs.trend) == forward     # trends are along s
        assert mine.alpha_min == pytest.approx(theirs.alpha_min, rel=0.02, abs=0.02)
        assert mine.alpha_max == pytest.approx(theirs.alpha_max, rel=0.02, abs=0.02)
        assert mine.lcg_slope == pytest.approx(theirs.lcg_slope, rel=0.02, abs=0.02)
        assert mine.lac_deviation == pytest.approx(theirs.lac_deviation, rel=0.05, abs=0.01)
    assert sum(p.joins for p in chain.pieces) == 3


def test_curvature_along_the_chain_is_occs_at_the_located_point():
    curve = wavy()
    edges = cut(curve, [20.0, 55.0], (1, 0, 2), {0})
    chain = fa.analyze_chain(edges)
    s = np.linspace(0, chain.length, 41)
    edge, u = chain.locate(s)
    by_name = dict(zip(["Edge1", "Edge2", "Edge3"], edges))
    kappa = chain.curvature(s)
    for k, x, value, at in zip(edge.tolist(), u.tolist(), kappa.tolist(), s.tolist()):
        occ = by_name[chain.names[k]]
        assert abs(value) == pytest.approx(occ.curvatureAt(x), rel=1e-9)
        local = occ.Curve.length(occ.FirstParameter, x)           # OCC's arc length
        wanted = chain.offsets[k] + (occ.Length - local if chain.reversed[k] else local)
        assert wanted == pytest.approx(at, abs=1e-4 * chain.length)
    points = chain.points(s)
    assert np.allclose(points[[0, -1]], [tuple(chain_end) for chain_end in (
        by_name[chain.names[0]].valueAt(float(u[0])),
        by_name[chain.names[-1]].valueAt(float(u[-1])))], atol=1e-9)
    # Signed along the chain: one sign convention for all edges, the one of the uncut curve.
    whole = fa.analyze(curve.toShape())
    to_whole, _ = along(chain, whole)
    uncut = whole.curvature(whole.at_arc_length(to_whole(s)))
    flip = np.sign(kappa[5] * uncut[5])
    assert kappa == pytest.approx(flip * uncut, rel=1e-6, abs=1e-9)


def test_a_g1_join_is_a_jump_that_ends_a_piece_with_the_exact_curvatures():
    first = arc(V(0, 0, 0), 10, 0, math.pi / 2)              # ends at (0, 10) going -x
    second = arc(V(0, 5, 0), 5, math.pi / 2, math.pi)        # on, with radius 5
    chain = fa.analyze_chain([second, first])       # it runs the way both edges do
    assert chain.names == ["Edge2", "Edge1"] and chain.reversed == [False, False]
    assert [j.continuity for j in chain.joins] == ["G1"]
    (jump,) = chain.jumps
    assert jump.at_join and jump.join is chain.joins[0]
    assert (jump.curvature, jump.curvature_after) == pytest.approx((0.1, 0.2), rel=1e-12)
    assert jump.s == pytest.approx(5 * math.pi, rel=1e-12)
    assert [(p.trend, p.curvature0) for p in chain.pieces] == [
        ("constant", pytest.approx(0.1, rel=1e-12)), ("constant", pytest.approx(0.2, rel=1e-12))]
    assert not chain.is_monotone and not chain.extrema


def test_a_line_into_a_cubic_is_g2_and_two_pieces_without_a_feature():
    """y = c x^3 from x = 0 starts with zero curvature: G2 after a line, |kappa| constant then
    increasing (its maximum is at x^4 = 1 / (45 c^2), past x = 1 for c = 0.1): no extremum
    and no jump at the join, so the chain is monotone."""
    cubic = Part.BezierCurve()
    cubic.setPoles([V(0, 0, 0), V(1 / 3, 0, 0), V(2 / 3, 0, 0), V(1, 0.1, 0)])
    chain = fa.analyze_chain([cubic.toShape(), Part.makeLine(V(-1, 0, 0), V(0, 0, 0))])
    assert [j.continuity for j in chain.joins] == ["G2"] and chain.names[0] == "Edge2"
    assert [p.trend for p in chain.pieces] == ["constant", "increasing"]
    assert chain.is_monotone and not chain.extrema and not chain.inflections


def test_an_inflection_at_a_join_is_the_chain_s_not_the_edges():
    """y = x^3 cut at its inflection x = 0: each half alone has none; the chain has it at
    the join, where the signed curvature passes through zero, and y = x^3's two maxima of
    |kappa| at x = +-(1/45)^(1/4)."""
    bezier = Part.BezierCurve()         # x = 2t - 1, y = x^3
    bezier.setPoles([V(-1, -1, 0), V(-1 / 3, 1, 0), V(1 / 3, -1, 0), V(1, 1, 0)])
    halves = [Part.Edge(bezier, 0.5, 1.0), Part.Edge(bezier, 0.0, 0.5)]
    assert not any(fa.analyze(h).inflections for h in halves)
    chain = fa.analyze_chain(halves)
    (inflection,) = chain.inflections
    assert inflection.at_join and inflection.point == pytest.approx((0, 0, 0), abs=1e-12)
    # kappa = 6x / (1 + 9x^4)^1.5 is extreme where 1 + 9x^4 = 54 x^4, x^4 = 1/45
    x = (1 / 45) ** 0.25
    assert sorted(abs(e.point[0]) for e in chain.extrema) == pytest.approx([x, x], rel=1e-9)
    assert {e.kind for e in chain.extrema} == {"max"}
    assert [p.trend for p in chain.pieces] == ["increasing", "decreasing", "increasing",
                                               "decreasing"]


def test_a_circle_in_four_arcs_is_one_closed_constant_piece():
    arcs = [arc(V(1, 2, 0), 3, k * math.pi / 2, (k + 1) * math.pi / 2) for k in (2, 0, 3, 1)]
    chain = fa.analyze_chain(arcs)
    assert chain.closed and len(chain.joins) == 4 and chain.is_monotone
    (piece,) = chain.pieces
    assert piece.trend == "constant" and piece.curvature0 == pytest.approx(1 / 3, rel=1e-12)
    assert (piece.s0, piece.s1) == pytest.approx((0, 6 * math.pi), abs=1e-12)
    assert piece.joins == 3 and len(piece.edges) == 4


def test_an_ellipse_in_four_arcs_has_its_vertices_and_a_piece_across_its_start():
    ellipse = Part.Ellipse(V(0, 0, 0), 6, 2)
    quarters = [Part.Edge(ellipse, 0.3 + k * math.pi / 2, 0.3 + (k + 1) * math.pi / 2)
                for k in range(4)]
    chain = fa.analyze_chain(quarters)
    whole = fa.analyze(ellipse.toShape())
    assert chain.closed and chain.length == pytest.approx(whole.length, rel=1e-12)
    assert sorted((e.kind, round(abs(e.curvature), 9)) for e in chain.extrema) == [
        ("max", 1.5), ("max", 1.5), ("min", round(2 / 36, 9)), ("min", round(2 / 36, 9))]
    assert len(chain.pieces) == 4 and sum(p.s0 < 0 for p in chain.pieces) == 1
    assert sum(p.s1 - p.s0 for p in chain.pieces) == pytest.approx(chain.length, rel=1e-12)
    for piece in chain.pieces:       # the uncut ellipse's pieces are all alike
        assert piece.lcg_slope == pytest.approx(whole.pieces[0].lcg_slope, abs=0.02)
        assert (piece.alpha_min, piece.alpha_max) == pytest.approx(
            (whole.pieces[0].alpha_min, whole.pieces[0].alpha_max), rel=0.01)


def test_a_lac_split_in_three_keeps_its_alpha_across_the_joins():
    """A log-aesthetic segment of slope alpha cut in three: one piece whose LCG slope is
    alpha (the segment's own accuracy) and whose LAC deviation is as small as the uncut's."""
    alpha = 0.5
    segment = fa.lac_hermite(V(0, 0, 0), V(1, 0.6, 0), V(10, 0, 0), V(1, -0.4, 0), alpha)
    curve = segment.curve
    whole = fa.analyze(curve.toShape())
    lo, hi = curve.FirstParameter, curve.LastParameter
    chain = fa.analyze_chain(cut(curve, [lo + 0.3 * (hi - lo), lo + 0.7 * (hi - lo)],
                                 (2, 0, 1), {1}))
    (piece,) = chain.pieces
    assert piece.joins == 2 and piece.lcg_slope == pytest.approx(alpha, abs=1e-3)
    assert piece.lac_deviation < max(2 * whole.pieces[0].lac_deviation, 1e-3)


def test_summary_names_joins_features_and_pieces():
    first = arc(V(0, 0, 0), 10, 0, math.pi / 2)
    second = arc(V(0, 5, 0), 5, math.pi / 2, math.pi)
    text = fa.analyze_chain([first, second]).summary(("in", 25.4))
    assert "2 edge(s), open" in text and "join Edge1 -> Edge2: G1" in text
    assert "jump at s = " in text and " in " in text and "constant curvature" in text


def test_several_chains_are_refused_by_analyze_chain_and_listed_by_analyze_chains():
    apart = [Part.makeLine(V(0, 0, 0), V(1, 0, 0)), Part.makeLine(V(5, 0, 0), V(6, 1, 0))]
    with pytest.raises(ValueError, match="form 2 chains"):
        fa.analyze_chain(apart)
    assert [len(c.names) for c in fa.analyze_chains(apart)] == [1, 1]
    with pytest.raises(TypeError):
        fa.analyze_chain(42)


@pytest.mark.parametrize("seed", range(6))
def test_random_splines_cut_anywhere_are_their_uncut_selves(seed):
    """A seeded random B-spline (degree 2..5, rational or not, planar or 3-D, any scale) cut
    at random parameters and at a knot, shuffled and some reversed: the chain has the uncut
    curve's length, and its extrema, inflections and jumps where the uncut curve has them
    (a cut at a knot where the curvature jumps is a G1 join, and the jump is the join)."""
    rng = np.random.default_rng(100 + seed)
    degree = 2 + seed % 4           # degree 2 too: C1 at the cut knot, a curvature jump
    curve, knots, poles = random_bspline(rng, degree, planar=seed % 2, rational=seed % 3 == 0)
    cuts = sorted({*rng.uniform(0.05, 0.95, 3).round(6), float(knots[1])})
    order = rng.permutation(len(cuts) + 1)
    scale = float(np.abs(poles).max())
    whole = fa.analyze(curve.toShape())
    chain = fa.analyze_chain(cut(curve, cuts, order, set(order[::2].tolist())),
                             tolerances={"position": 1e-7 * scale})
    assert len(chain.names) == len(cuts) + 1 and not chain.closed
    assert chain.length == pytest.approx(whole.length, rel=1e-9)
    to_whole, _ = along(chain, whole)

    def places(features):
        return sorted(to_whole([f.s for f in features]).tolist())
    tolerance = 1e-7 * whole.length
    assert places(chain.extrema) == pytest.approx(sorted(e.s for e in whole.extrema),
                                                  abs=tolerance)
    assert places(chain.inflections) == pytest.approx(
        sorted(whole.arc_length(np.array(whole.inflections)).tolist()), abs=tolerance)
    assert places(chain.jumps) == pytest.approx(sorted(d.s for d in whole.discontinuities),
                                                abs=tolerance)
    assert sum(p.s1 - p.s0 for p in chain.pieces) == pytest.approx(chain.length, rel=1e-9)
    assert len(chain.pieces) == len(whole.pieces)
