# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.fit_lac / fa.fit_lac_pieces and the LACFit object (issue 14), judged by OCC: its
approximation of LAC points, its distances from the points to the fitted curve, its
evaluation of the replacing edges' joins; saved and reopened in a fresh FreeCAD."""
import math

import FreeCAD
import numpy as np
import Part
import Points
import pytest

import freecad_aesthetic as fa
from freecad_aesthetic.core import lac
from freecad_aesthetic.core.hermite import angle_between
from freecad_aesthetic.objects.lac_fit import replace_with_fit
from helpers import run_fresh

V = FreeCAD.Vector


def lac_vectors(alpha, log_ratio=2.0, turn=2.0, n=401, scale=10.0):
    curve, _ = lac.standard_segment(alpha, turn, log_ratio)
    z = curve.integral(np.linspace(0.0, turn, n)) * scale
    return [V(p.real, p.imag, 0.0) for p in z]


def occ_distances(curve, points):
    edge = curve.toShape()
    return np.array([edge.distToShape(Part.Vertex(V(*p)))[0] for p in points])


@pytest.mark.parametrize("alpha", (-1.0, 0.0, 1.0, 2.0))
def test_occ_approximation_of_lac_points(alpha):
    """OCC's approximate of 401 points of an LAC of chord ~100 (at its default tolerance,
    1e-3): alpha to 1e-3."""
    spline = Part.BSplineCurve()
    spline.approximate(Points=lac_vectors(alpha, scale=50.0))
    fit = fa.fit_lac(spline.toShape())
    assert fit.alpha == pytest.approx(alpha, abs=1e-3)
    assert fit.points_used == 401


def test_deviation_is_what_occ_measures():
    """The points' distances to fit.curve by OCC's distToShape agree with the reported ones
    (for a curve that is no LAC: an ellipse arc between vertices)."""
    ellipse = Part.Ellipse(V(0, 0, 0), 20.0, 10.0)
    fit = fa.fit_lac(Part.Edge(ellipse, 0.0, math.pi / 2))
    picked = fit.points[::25]
    measured = occ_distances(fit.curve, picked)
    assert np.max(np.abs(measured - fit.distances[::25])) < 1e-6 * 20
    assert fit.max_deviation == pytest.approx(np.max(fit.distances))
    ends = fit.curve.value(fit.curve.FirstParameter), fit.curve.value(fit.curve.LastParameter)
    assert (ends[0] - fit.start).Length < 1e-9 and (ends[1] - fit.end).Length < 1e-9
    assert angle_between(tuple(fit.curve.tangent(fit.curve.FirstParameter)[0]),
                         tuple(fit.start_tangent)) < 1e-9


def test_measured_points_in_a_tilted_plane():
    rotation = FreeCAD.Rotation(V(1, 2, 3), 40)
    points = [rotation.multVec(p) + V(5, 6, 7) for p in lac_vectors(0.5, n=200)]
    rng = np.random.default_rng(11)
    noisy = np.array([tuple(p) for p in points]) + rng.normal(0, 1e-3, (200, 3))
    fit = fa.fit_lac(noisy)
    assert fit.alpha == pytest.approx(0.5, abs=0.05)
    assert abs(abs(fit.normal.dot(rotation.multVec(V(0, 0, 1)))) - 1) < 1e-4
    assert 0.5e-3 < fit.rms_deviation < 2 * math.sqrt(3) * 1e-3
    assert "Nearest log-aesthetic curve to 200 points" in fit.summary()


def test_u_range_and_part_curve():
    spline = Part.BSplineCurve()
    spline.approximate(Points=lac_vectors(-1.0), Tolerance=1e-6)
    whole = fa.fit_lac(spline)
    part = fa.fit_lac(spline, u_range=(0.25, 0.75))
    assert part.alpha == pytest.approx(whole.alpha, abs=1e-2)
    assert part.length < 0.7 * whole.length
    assert (part.start - spline.value(0.25)).Length < 1e-4


def test_pieces_beside_the_lcg_slope():
    """An S of two LACs (a clothoid through its inflection): a fit per monotone piece, each
    alpha near -1, reported beside the curvature-based LCG slope."""
    s, c = __import__("scipy.special", fromlist=["fresnel"]).fresnel(np.linspace(-1.5, 1.5, 301))
    spline = Part.BSplineCurve()
    spline.approximate(Points=[V(10 * x, 10 * y, 0) for x, y in zip(c, s)], Tolerance=1e-7)
    pieces = fa.fit_lac_pieces(spline.toShape())
    fitted = [p for p in pieces if p.fit is not None]
    assert len(fitted) >= 2, pieces
    for piece in fitted:
        assert piece.alpha == pytest.approx(-1.0, abs=0.02), piece
        assert math.isfinite(piece.lcg_slope)


@pytest.mark.parametrize("source, kwargs, match", [
    (Part.LineSegment(V(0, 0, 0), V(10, 0, 0)).toShape(), {}, "straight line"),
    ([V(0, 0, 0), V(1, 0, 0), V(2, 1, 0)], {}, "at least 5"),
    (Part.Edge(Part.Circle()), {"weights": [1.0] * 401}, "weights apply to points"),
    (Part.Edge(Part.Circle()), {"u_range": (-1.0, 1.0)}, "within the edge"),
    ([[0, 0], [1, 1]], {"u_range": (0, 1)}, "u_range applies"),
])
def test_bad_sources(source, kwargs, match):
    with pytest.raises(ValueError, match=match):
        fa.fit_lac(source, **kwargs)


def test_not_a_source():
    with pytest.raises(TypeError, match="source must be"):
        fa.fit_lac(object())


# -- the document object -------------------------------------------------------------------
def spline_object(doc, alpha=-1.0, name="Source"):
    spline = Part.BSplineCurve()
    spline.approximate(Points=lac_vectors(alpha), Tolerance=1e-6)
    obj = doc.getObject(name) or doc.addObject("Part::Feature", name)
    obj.Shape = spline.toShape()
    doc.recompute()
    return obj


def test_object_follows_its_source(doc):
    source = spline_object(doc, -1.0)
    fit = fa.make_lac_fit((source, "Edge1"))
    assert fit.Feasible and fit.Alpha == pytest.approx(-1.0, abs=1e-3), fit.Status
    assert fit.PointsUsed == 401 and len(fit.Distances) == 401
    assert fit.MaxDeviation.Value == pytest.approx(max(fit.Distances))
    spline_object(doc, 1.0)
    doc.recompute()
    assert fit.Alpha == pytest.approx(1.0, abs=1e-3)
    fit.AutoAlpha, fit.Alpha = False, 0.0
    doc.recompute()
    assert fit.Alpha == 0.0 and fit.MaxDeviation.Value > 1e-3


def test_points_feature_source(doc):
    cloud = doc.addObject("Points::Feature", "Cloud")
    cloud.Points = Points.Points(lac_vectors(2.0, n=100))
    cloud.Placement.Base = V(3, 4, 0)
    doc.recompute()
    fit = fa.make_lac_fit(cloud)
    assert fit.Feasible and fit.Alpha == pytest.approx(2.0, abs=1e-4), fit.Status
    assert (fit.Shape.Edge1.valueAt(fit.Shape.Edge1.FirstParameter) - V(3, 4, 0)).Length < 1e-6


def test_bad_source_fails_softly(doc):
    line = doc.addObject("Part::Line", "Line")
    doc.recompute()
    fit = fa.make_lac_fit((line, "Edge1"))
    assert not fit.Feasible and "straight line" in fit.Status and fit.Shape.isNull()


def test_saved_and_reopened_in_a_fresh_freecad(doc, tmp_path):
    source = spline_object(doc, 0.5)
    fit = fa.make_lac_fit((source, "Edge1"))
    path = str(tmp_path / "fit.FCStd")
    doc.saveAs(path)
    result = run_fresh(f"""
        import json
        import FreeCAD
        doc = FreeCAD.openDocument({path!r})
        fit = doc.getObject({fit.Name!r})
        alpha = fit.Alpha
        fit.touch()
        doc.recompute()
        with open(RESULT, "w") as out:
            json.dump({{"type": fit.Proxy.Type, "alpha": alpha, "again": fit.Alpha,
                        "feasible": fit.Feasible}}, out)
        """, tmp_path)
    assert result["type"] == "LACFit" and result["feasible"]
    assert result["alpha"] == pytest.approx(fit.Alpha, abs=1e-12)
    assert result["again"] == pytest.approx(fit.Alpha, abs=1e-9)


def test_replace_keeps_g1_and_is_one_undo_step(doc):
    """A piece of the source replaced: a wire of the source before it, the LAC, the source
    after it; the joins G1 or better by fa.joins (OCC's evaluation); one undo step."""
    doc.UndoMode = 1
    source = spline_object(doc, -1.0)
    fit = fa.make_lac_fit((source, "Edge1"), u_range=(0.2, 0.7))
    count = len(doc.Objects)
    replaced = replace_with_fit(fit)
    assert replaced.g1_kept, replaced.message
    wire = replaced.object.Shape
    assert len(wire.Edges) == 3 and wire.isValid()
    assert [j.continuity in ("G1", "G2", "G3") for j in fa.joins(replaced.object)] == [True] * 2
    assert replaced.deviation < 1e-3
    assert len(doc.Objects) == count + 1
    doc.undo()
    assert len(doc.Objects) == count


def test_wire_of_measured_points(doc):
    """A polyline through measured points (as a Draft Wire is): its vertices in order along
    the wire are the data, whichever way its edges were stored."""
    points = lac_vectors(-1.0, n=80)
    wire = doc.addObject("Part::Feature", "Measured")
    edges = [Part.LineSegment(a, b).toShape() for a, b in zip(points[:-1], points[1:])]
    wire.Shape = Part.Wire(edges[::-1])          # stored backwards: sorted along the wire
    doc.recompute()
    fit = fa.make_lac_fit(wire)
    assert fit.Feasible and fit.PointsUsed == 80, fit.Status
    assert fit.Alpha == pytest.approx(-1.0, abs=1e-6)
