# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.joins: chains by shared ends and the continuity at every join, against closed forms
(circular arcs, y = c x^3, exact kink angles) and OCC's own curvature."""
import math

import FreeCAD
import numpy as np
import Part
import pytest

import freecad_aesthetic as fa
from freecad_aesthetic.core.joins import CONTINUITIES
from random_curves import random_bspline

V = FreeCAD.Vector
Z = V(0, 0, 1)


def arc(centre, radius, a, b):
    return Part.ArcOfCircle(Part.Circle(centre, Z, radius), a, b).toShape()


def only(joins):
    assert len(joins) == 1, [str(j) for j in joins]
    return joins[0]


def test_tangent_arcs_of_one_radius_are_g3_without_a_curvature_jump():
    first = arc(V(0, 0, 0), 10, 0, math.pi / 2)
    second = arc(V(0, 0, 0), 10, math.pi / 2, 2.0)
    j = only(fa.joins([first, second]))
    assert j.continuity == "G3" and j.curvature_jump < 1e-12
    assert j.curvature == pytest.approx((0.1, 0.1), rel=1e-12)
    assert j.edges == ("Edge1", "Edge2") and j.gap < 1e-12 and j.angle < 1e-12


def test_tangent_arcs_of_two_radii_are_g1_with_the_exact_jump():
    first = arc(V(0, 0, 0), 10, 0, math.pi / 2)              # ends at (0, 10) going -x
    second = arc(V(0, 5, 0), 5, math.pi / 2, math.pi)        # starts there, same way
    j = only(fa.joins([first, second]))
    assert j.continuity == "G1"
    assert j.curvature_jump == pytest.approx(0.5, rel=1e-12)  # |1/5 - 1/10| / (1/5)
    assert j.curvature == pytest.approx((0.1, 0.2), rel=1e-12)


def test_an_s_bend_is_g1_with_curvatures_of_opposite_signs_whatever_the_edge_directions():
    first = arc(V(0, 0, 0), 10, 0, math.pi / 2)              # counter-clockwise, to (0, 10)
    second = arc(V(0, 20, 0), 10, math.pi, 1.5 * math.pi)    # ends at (0, 10): reversed
    j = only(fa.joins([second, first]))
    assert j.continuity == "G1" and j.angle < 1e-12
    assert j.curvature[0] == pytest.approx(-j.curvature[1], rel=1e-12)
    assert abs(j.curvature[0]) == pytest.approx(0.1, rel=1e-12)
    assert j.curvature_jump == pytest.approx(2.0, rel=1e-12)


@pytest.mark.parametrize("c", [0.3, -2.0])
def test_a_line_into_y_equals_c_x_cubed_is_g2_with_the_exact_curvature_slope(c):
    """kappa = y'' / (1 + y'^2)^1.5: at x = 0 kappa = 0 and dkappa/ds = y''' = 6 c."""
    cubic = Part.BezierCurve()
    cubic.setPoles([V(0, 0, 0), V(1 / 3, 0, 0), V(2 / 3, 0, 0), V(1, c, 0)])
    j = only(fa.joins([Part.makeLine(V(-1, 0, 0), V(0, 0, 0)), cubic.toShape()]))
    assert j.continuity == "G2" and j.curvature_jump == 0.0
    assert j.dkappa_ds[0] == 0.0 and j.dkappa_ds[1] == pytest.approx(6 * c, rel=1e-12)


@pytest.mark.parametrize("angle, continuity", [(1e-3, "G0"), (1e-4, "G3")])
def test_a_kink_reports_its_exact_angle(angle, continuity):
    """0.016 deg = 2.8e-4 rad: a kink of 1e-3 rad is a corner, one of 1e-4 rad within the
    tolerance (two lines: no curvature to jump)."""
    j = only(fa.joins([Part.makeLine(V(-1, 0, 0), V(0, 0, 0)),
                       Part.makeLine(V(0, 0, 0), V(math.cos(angle), math.sin(angle), 0))]))
    assert j.continuity == continuity
    assert j.angle == pytest.approx(angle, rel=1e-12)


def test_a_gap_over_the_tolerance_is_reported_with_its_width_and_chains_nothing():
    j = only(fa.joins([Part.makeLine(V(-1, 0, 0), V(0, 0, 0)),
                       Part.makeLine(V(0.01, 0, 0), V(1, 0, 0))]))
    assert j.continuity == "none" and j.gap == pytest.approx(0.01, rel=1e-12)
    assert fa.joins([Part.makeLine(V(-1, 0, 0), V(0, 0, 0)),
                     Part.makeLine(V(0.01, 0, 0), V(1, 0, 0))],
                    tolerances={"position": 0.02})[0].continuity == "G3"


def test_a_circle_in_four_arcs_is_one_closed_chain_of_four_g3_joins():
    arcs = [arc(V(1, 2, 0), 3, k * math.pi / 2, (k + 1) * math.pi / 2) for k in (2, 0, 3, 1)]
    found = fa.joins(arcs)
    assert len(found) == 4 and {j.continuity for j in found} == {"G3"}
    assert sorted(e for j in found for e in j.edges) == sorted(["Edge1", "Edge2", "Edge3",
                                                               "Edge4"] * 2)


def rounded_rectangle(width=40.0, height=20.0, radius=4.0):
    """The 8 edges of a rounded rectangle, counter-clockwise, in a wire's order."""
    w, h, r = width / 2, height / 2, radius
    return [Part.makeLine(V(-w + r, -h, 0), V(w - r, -h, 0)),
            arc(V(w - r, -h + r, 0), r, -math.pi / 2, 0),
            Part.makeLine(V(w, -h + r, 0), V(w, h - r, 0)),
            arc(V(w - r, h - r, 0), r, 0, math.pi / 2),
            Part.makeLine(V(w - r, h, 0), V(-w + r, h, 0)),
            arc(V(-w + r, h - r, 0), r, math.pi / 2, math.pi),
            Part.makeLine(V(-w, h - r, 0), V(-w, -h + r, 0)),
            arc(V(-w + r, -h + r, 0), r, math.pi, 1.5 * math.pi)]


def test_a_rounded_rectangle_sketch_is_closed_with_g1_joins():
    document = FreeCAD.newDocument("Joins")
    try:
        sketch = document.addObject("Sketcher::SketchObject", "Profile")
        for edge in rounded_rectangle():
            sketch.addGeometry(edge.Curve.trim(*edge.ParameterRange)
                               if isinstance(edge.Curve, Part.Circle) else
                               Part.LineSegment(edge.Vertexes[0].Point, edge.Vertexes[1].Point))
        document.recompute()
        found = fa.joins(sketch)
        assert len(found) == 8 and {j.continuity for j in found} == {"G1"}
        assert all(j.curvature_jump == pytest.approx(1.0, rel=1e-12) for j in found)
        assert all(name.startswith("Profile.Edge") for j in found for name in j.edges)
        wire = Part.Wire(Part.__sortEdges__(rounded_rectangle()))
        assert [j.continuity for j in fa.joins(wire)] == ["G1"] * 8
    finally:
        FreeCAD.closeDocument(document.Name)


def test_three_edges_at_one_point_are_a_junction_not_a_guessed_chain():
    lines = [Part.makeLine(V(0, 0, 0), V(math.cos(a), math.sin(a), 0)) for a in (0, 2, 4)]
    found = fa.joins(lines)
    assert len(found) == 1 and found[0].continuity == "none"
    assert sorted(found[0].edges) == ["Edge1", "Edge2", "Edge3"]


def test_a_3d_spline_split_inside_a_span_is_g3_with_occs_curvature_on_both_sides():
    rng = np.random.default_rng(11)
    curve = Part.BSplineCurve()
    curve.interpolate([V(*p) for p in np.cumsum(rng.uniform(-1, 1, (8, 3)), axis=0)])
    knots = curve.getKnots()
    middle = (knots[2] + knots[3]) / 2
    pieces = [Part.Edge(curve, knots[0], middle), Part.Edge(curve, middle, knots[-1])]
    j = only(fa.joins(pieces))
    assert j.continuity == "G3"
    assert j.curvature == pytest.approx((curve.curvature(middle),) * 2, rel=1e-9)
    assert j.curvature[0] > 0        # 3-D: unsigned


def test_segments_made_between_two_edges_join_them_g1():
    document = FreeCAD.newDocument("JoinsSegments")
    try:
        into = document.addObject("Part::Feature", "Into")
        into.Shape = Part.makeLine(V(-10, 0, 0), V(0, 0, 0))
        out = document.addObject("Part::Feature", "Out")
        out.Shape = Part.makeLine(V(10, 3, 0), V(14, 9, 0))
        document.recompute()
        for segment in (fa.make_tcubic_segment((into, "Edge1", "Last"), (out, "Edge1", "First")),
                        fa.make_lac_segment((into, "Edge1", "Last"), (out, "Edge1", "First"),
                                            alpha=0.5)):
            found = fa.joins([into, segment, out])
            assert [j.continuity for j in found] == ["G1", "G1"], [str(j) for j in found]
            assert all(j.angle < 1e-12 and j.gap < 1e-9 for j in found)
    finally:
        FreeCAD.closeDocument(document.Name)


def test_edges_come_chained_in_order_whatever_order_and_direction_they_are_given_in():
    edges = rounded_rectangle()
    rng = np.random.default_rng(5)
    shuffled = [edges[k] for k in rng.permutation(8)]
    shuffled = [e.reversed() if k % 2 else e for k, e in enumerate(shuffled)]
    found = fa.joins(shuffled)
    assert len(found) == 8 and [j.continuity for j in found] == ["G1"] * 8
    assert all(a.edges[1] == b.edges[0] for a, b in zip(found, found[1:] + found[:1]))


@pytest.mark.parametrize("source, error", [
    (42, TypeError), ("Edge1", TypeError), ([], TypeError),
])
def test_bad_sources_raise_typed_errors(source, error):
    with pytest.raises(error, match="joins"):
        fa.joins(source)


def test_bad_tolerances_raise_value_errors_naming_the_keys():
    line = Part.makeLine(V(0, 0, 0), V(1, 0, 0))
    with pytest.raises(ValueError, match="unknown tolerance"):
        fa.joins([line], tolerances={"distance": 1})
    with pytest.raises(ValueError, match="position"):
        fa.joins([line], tolerances={"position": -1})
    assert fa.joins([line]) == []


@pytest.mark.parametrize("seed", range(6))
def test_random_splines_cut_anywhere_join_as_their_continuity_says(seed):
    """A seeded random B-spline (degree 2..5, rational or not, planar or 3-D, any scale) cut
    at random parameters into pieces, shuffled and some reversed: one open chain whose joins
    inside a span are G3 and at a knot of multiplicity 1 at least G(degree - 1) capped at G2,
    with the curvature OCC gives at the cut on both sides.  The position tolerance is an
    absolute length (0.001 mm by default): at these scales it is set to 1e-7 of the size."""
    rng = np.random.default_rng(seed)
    degree = int(rng.integers(2, 6))
    curve, knots, poles = random_bspline(rng, degree, planar=seed % 2, rational=seed % 3 == 0)
    cuts = sorted({*rng.uniform(0.05, 0.95, 3).round(6), float(knots[1])})
    ends = [0.0, *cuts, 1.0]
    pieces = [Part.Edge(curve, a, b) for a, b in zip(ends[:-1], ends[1:])]
    order = rng.permutation(len(pieces))
    given = [pieces[k].reversed() if k % 2 else pieces[k] for k in order]
    scale = float(np.abs(poles).max())
    found = fa.joins(given, tolerances={"position": 1e-7 * scale})
    gaps = [j for j in found if j.continuity == "none"]    # the curve's own ends, if close
    assert all(j.gap > 1e-7 * scale for j in gaps) and len(gaps) <= 1
    found = [j for j in found if j not in gaps]
    assert len(found) == len(cuts), [str(j) for j in found]
    at_knot = {float(knots[1])}
    for j in found:
        u = min(cuts, key=lambda c: np.linalg.norm(np.array(tuple(curve.value(c))) - j.point))
        assert j.gap <= 1e-9 * scale and j.angle < 1e-9
        wanted = "G3" if u not in at_knot else ("G1" if degree == 2 else "G2")
        assert CONTINUITIES.index(j.continuity) >= CONTINUITIES.index(wanted), str(j)
        if degree == 2 and u in at_knot:
            continue        # C1 there: the curvature jumps, OCC gives one side
        kappa = curve.curvature(u)
        np.testing.assert_allclose(np.abs(j.curvature), [kappa, kappa], rtol=1e-7,
                                   atol=1e-9 / scale)
