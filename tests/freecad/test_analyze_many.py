# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.analyze_many: the curvature fields of many edges computed together (one set of array
operations over all their spans) give each edge what fa.analyze gives it alone, and what OCC
measures; an edge that cannot be analysed gives its exception in its place and stops none of
the others."""
import FreeCAD
import numpy as np
import Part
import pytest

import freecad_aesthetic as fa
from freecad_aesthetic.core import NurbsCurve
from freecad_aesthetic.core.curvature import CurvatureField, fields
from freecad_aesthetic.core.nurbs import DegenerateCurve
from exact_nurbs import from_part_curve
from helpers import corpus_edges

V = FreeCAD.Vector
ROOT_ATOL = 1e-9    # of the range: what floating point gets of a root of E of degree ~200
                    # (a rational degree-25 span: ~1e-10 from the exact root, alone or in a
                    # batch, whose other rounding moves it within that)


def random_edge(rng):
    """A seeded random edge of any kind OCC takes: degree 1..25, rational or not, periodic
    or not, planar (in a random plane) or 3-D, trimmed or whole, at a scale 1e-9 .. 1e9."""
    degree = int(rng.choice([1, 2, 3, 3, 3, 5, 7, 9, 25]))
    periodic = bool(rng.random() < 0.2) and degree < 9
    count = degree + 1 + int(rng.integers(0, 12))
    if periodic:
        count = max(count, degree + 2)
    poles = rng.uniform(-1, 1, (count, 3))
    if rng.random() < 0.6:
        poles[:, 2] = 0.0
        axis = rng.normal(size=3)
        poles = poles @ np.linalg.qr(np.column_stack([axis, rng.normal(size=(3, 2))]))[0].T
    poles = poles * 10.0 ** rng.uniform(-9, 9) + rng.uniform(-1, 1, 3) * 10.0 ** rng.uniform(0, 3)
    weights = list(rng.uniform(0.3, 3, count)) if rng.random() < 0.4 else [1.0] * count
    curve = Part.BSplineCurve()
    if periodic:
        inner = count + 1
        knots = list(np.sort(rng.uniform(0, 1, inner - 2)))
        knots = [0.0] + knots + [1.0]
        curve.buildFromPolesMultsKnots([V(*p) for p in poles], [1] * inner, knots, True,
                                       degree, weights)
    else:
        inner = count - degree + 1
        knots = [0.0] + list(np.sort(rng.uniform(0, 1, inner - 2))) + [1.0]
        mults = [degree + 1] + [1] * (inner - 2) + [degree + 1]
        curve.buildFromPolesMultsKnots([V(*p) for p in poles], mults, knots, False, degree,
                                       weights)
    lo, hi = curve.FirstParameter, curve.LastParameter
    if rng.random() < 0.3:
        a, b = np.sort(rng.uniform(lo, hi, 2))
        if b - a > 1e-3 * (hi - lo):
            return Part.Edge(curve, float(a), float(b))
    return curve.toShape()


def bad_edges():
    """Edges every analysis refuses, each for its own reason."""
    point = Part.BSplineCurve()
    point.buildFromPolesMultsKnots([V(1, 2, 3)] * 4, [4, 4], [0, 1], False, 3)
    heavy = Part.BSplineCurve()
    heavy.buildFromPolesMultsKnots([V(0, 0, 0), V(1, 2, 0), V(2, -1, 0), V(3, 0, 0)], [4, 4],
                                   [0, 1], False, 3, [1, 1e300, 1e-300, 1])
    return [point.toShape(), heavy.toShape(), "not an edge"]


def occ_length(edge):
    """The edge's length by a 48-point Gauss rule on every knot span, on OCC's own first
    derivative (OCC's edge.Length has an absolute tolerance: wrong for a 1e-9 mm edge)."""
    lo, hi = edge.ParameterRange
    knots = [k for k in edge.Curve.getKnots() if lo < k < hi]
    cuts = np.array([lo] + knots + [hi])
    x, w = np.polynomial.legendre.leggauss(48)
    total = 0.0
    for a, b in zip(cuts[:-1], cuts[1:]):
        u = (a + b) / 2 + (b - a) / 2 * x
        total += (b - a) / 2 * sum(wk * edge.Curve.getD1(float(uk))[1].Length
                                   for uk, wk in zip(u, w))
    return total


def same_report(many, alone):
    width = np.ptp(alone.domain)
    assert many.length == pytest.approx(alone.length, rel=1e-13)
    assert many.is_monotone == alone.is_monotone and many.is_straight == alone.is_straight
    for name in ("extrema", "discontinuities"):
        a, b = getattr(many, name), getattr(alone, name)
        assert [x.__class__ for x in a] == [x.__class__ for x in b]
        for x, y in zip(a, b):
            assert x.u == pytest.approx(y.u, rel=1e-12, abs=ROOT_ATOL * width)
            assert x.s == pytest.approx(y.s, rel=1e-12, abs=ROOT_ATOL * many.length)
    np.testing.assert_allclose(many.inflections, alone.inflections, rtol=1e-12,
                               atol=ROOT_ATOL * width)
    assert many.trends == alone.trends


def test_many_random_edges_get_what_each_gets_alone_and_what_occ_measures():
    rng = np.random.default_rng(20261223)
    edges = [random_edge(rng) for _ in range(120)]
    mixed = edges[:40] + bad_edges() + edges[40:]
    results = fa.analyze_many(mixed, [f"e{k}" for k in range(len(mixed))])
    assert len(results) == len(mixed)
    checked = 0
    for k, (edge, result) in enumerate(zip(mixed, results)):
        try:
            alone = fa.analyze(edge, f"e{k}")
        except (ValueError, TypeError) as error:
            assert type(result) is type(error) and str(result) == str(error)
            continue
        assert not isinstance(result, Exception), f"edge {k}: {result}"
        assert result.name == f"e{k}"
        same_report(result, alone)
        # Independent of both: the curvature in exact arithmetic on the stored poles (OCC's
        # loses up to 6 % on these degree-25 and 1e-6 mm curves), and OCC's length, roughly
        # (a fixed rule on spans with near-cusps): a scale or a span mixed up between edges
        # is far off.
        assert result.length == pytest.approx(occ_length(edge), rel=1e-3)
        lo, hi = edge.ParameterRange
        u = np.linspace(lo, hi, 5)[1:-1]
        exact = from_part_curve(edge.Curve)
        np.testing.assert_allclose(np.abs(result.curvature(u)),
                                   [float(abs(exact.curvature(float(x)))) for x in u],
                                   rtol=1e-8, atol=1e-9 / edge.BoundBox.DiagonalLength)
        checked += 1
    assert checked > 100
    assert [type(results[40 + j]) for j in range(3)] == [DegenerateCurve, ValueError, TypeError]


def test_corpus_edges_in_one_call_agree_with_each_alone():
    """Real edges of mixed kinds (degrees, rational, conics) from a STEP file, in one call."""
    edges = corpus_edges("bug28366_fuselage.stp", (Part.BSplineCurve, Part.Circle,
                                                   Part.Line, Part.Ellipse))[:150]
    for edge, result in zip(edges, fa.analyze_many(edges)):
        try:
            alone = fa.analyze(edge)
        except ValueError as error:
            assert str(result) == str(error)
        else:
            same_report(result, alone)


def test_batched_fields_match_single_fields_and_keep_per_curve_errors():
    """The core entry: curves of different kinds and sizes side by side, failing ones
    between them, in 2-D and 3-D."""
    rng = np.random.default_rng(7)
    curves = []
    for k in range(30):
        degree = int(rng.integers(2, 6))
        count = degree + 1 + int(rng.integers(0, 6))
        knots = np.concatenate([[0] * degree, np.linspace(0, 1, count - degree + 1),
                                [1] * degree])
        dim = 2 if k % 3 == 0 else 3
        poles = rng.normal(size=(count, dim)) * 10.0 ** rng.uniform(-6, 6)
        if dim == 3 and k % 2:
            poles[:, 2] = 3.0
        curves.append(NurbsCurve(degree, knots, poles,
                                 rng.uniform(0.5, 2, count) if k % 4 == 1 else None))
    curves.insert(5, NurbsCurve(3, [0] * 4 + [1] * 4, np.ones((4, 3))))   # one point
    for batched, curve in zip(fields(curves), curves):
        try:
            alone = CurvatureField(curve)
        except ValueError as error:
            assert type(batched) is type(error) and str(batched) == str(error)
            continue
        assert batched.planar == alone.planar and batched.spans == alone.spans
        assert batched.length == pytest.approx(alone.length, rel=1e-13)
        a, b = batched.features(), alone.features()
        np.testing.assert_allclose(a[0], b[0], rtol=0, atol=1e-12)
        assert a[1:] == b[1:]
        np.testing.assert_array_equal(batched.broken_knots(), alone.broken_knots())
        v = np.linspace(0, batched.spans, 11)
        np.testing.assert_allclose(batched.curvature(v), alone.curvature(v), rtol=1e-13)


@pytest.mark.parametrize("bad", [42, "edges", None])
def test_analyze_many_rejects_what_is_not_a_list_of_edges(bad):
    with pytest.raises(TypeError, match="analyze_many: edges must be"):
        fa.analyze_many(bad)


def test_analyze_many_wants_one_name_per_edge():
    edge = Part.makeCircle(2)
    with pytest.raises(ValueError, match="one name"):
        fa.analyze_many([edge, edge], ["a"])
    with pytest.raises(TypeError, match="name must be"):
        fa.analyze_many([edge], [3])
    assert fa.analyze_many([]) == []
