# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.fair and the FairedCurve object (issue 15), judged by OCC: distances by distToShape
both ways, the ends by OCC's own evaluation of the faired curve, extrema by fa.analyze of the
OCC curve; real edges of the corpus; saved and reopened in a fresh FreeCAD; replace as one
undo step with the joins by fa.joins."""
import math
import os
import random

import FreeCAD
import numpy as np
import Part
import pytest

import freecad_aesthetic as fa
from freecad_aesthetic.core.hermite import angle_between
from freecad_aesthetic.fc.segments import part_bspline
from freecad_aesthetic.objects.faired_curve import replace_with_faired
from helpers import CORPUS, run_fresh, tcubic_bezier

V = FreeCAD.Vector
TOLERANCE = 0.02


def bezier_curve(points):
    curve = Part.BezierCurve()
    curve.setPoles([V(*p) for p in points])
    return curve


def wiggly_curve(spans=10, move=0.1, offset=(0.0, 0.0, 0.0)):
    """A 100 mm T-cubic piece (monotone curvature) as a `spans`-span cubic, three interior
    poles moved by `move` across the control polygon (OCC inserts the knots)."""
    bezier = np.array(tcubic_bezier(0.2, 1.6), dtype=float)
    bezier = bezier / np.linalg.norm(bezier[-1] - bezier[0]) * 100.0
    curve = bezier_curve([(x, y, 0) for x, y in bezier]).toBSpline(0.0, 1.0)
    for u in np.linspace(0, 1, spans + 1)[1:-1]:
        curve.insertKnot(float(u))
    poles = curve.getPoles()
    for i, sign in ((3, 1), (5, 1), (7, -1)):
        along = poles[i + 1] - poles[i - 1]
        normal = V(-along.y, along.x, 0).normalize()
        curve.setPole(i + 1, poles[i] + normal * (sign * move))      # (OCC counts from 1)
    curve.translate(V(*offset))
    return curve


def occ_distance(a, b, samples=200):
    """The larger of the two one-way distances between edges a and b, by distToShape of
    points at equal parameter steps (OCC's discretize fails on some real edges)."""
    def one_way(x, y):
        return max(y.distToShape(Part.Vertex(x.valueAt(u)))[0]
                   for u in np.linspace(*x.ParameterRange, samples))
    return max(one_way(a, b), one_way(b, a))


def end_errors(source, faired):
    """Per end: (position error, tangent angle, relative curvature error), by OCC."""
    errors = []
    for u, v in ((source.FirstParameter, faired.FirstParameter),
                 (source.LastParameter, faired.LastParameter)):
        position = (source.value(u) - faired.value(v)).Length
        tangent = angle_between(tuple(source.tangent(u)[0]), tuple(faired.tangent(v)[0]))
        curvature = abs(source.curvature(u) - faired.curvature(v)) / source.curvature(u)
        errors.append((position, tangent, curvature))
    return errors


@pytest.mark.parametrize("keep_ends", ["G0", "G1", "G2"])
def test_perturbation_recovered(keep_ends):
    source = wiggly_curve()
    assert len(fa.analyze(source).extrema) >= 2
    result = fa.fair(source.toShape(), TOLERANCE, extrema=0, keep_ends=keep_ends)
    assert len(fa.analyze(result.curve).extrema) == 0 == result.extrema_after
    assert occ_distance(source.toShape(), result.curve.toShape()) <= TOLERANCE
    assert result.max_deviation <= TOLERANCE
    assert not result.curve.isRational() and result.curve.Degree == 3
    for position, tangent, curvature in end_errors(source, result.curve):
        assert position <= 1e-12 * source.length()
        if keep_ends != "G0":
            assert tangent <= 1e-12
        if keep_ends == "G2":
            assert curvature <= 1e-9
    assert result.energy_after < result.energy_before
    assert "-> 0" in result.summary()


def test_far_from_the_origin_and_in_a_tilted_plane():
    """Coordinates of 1e4 and a plane that is no coordinate plane: OCC still reads the ends as
    kept (1e-12 rad, 1e-9 relative curvature), the faired curve stays in the plane."""
    source = wiggly_curve(offset=(1e4, -2e4, 5e3))
    source.rotate(FreeCAD.Placement(V(1e4, -2e4, 5e3), FreeCAD.Rotation(V(1, 2, 3), 35)))
    result = fa.fair(source.toShape(), TOLERANCE, extrema=0)
    assert result.extrema_after == 0
    for position, tangent, curvature in end_errors(source, result.curve):
        assert position <= 1e-12 * 1e4 and tangent <= 1e-12 and curvature <= 1e-9
    normal = FreeCAD.Rotation(V(1, 2, 3), 35).multVec(V(0, 0, 1))
    base = source.value(0.0)
    assert max(abs((p - base).dot(normal)) for p in result.curve.getPoles()) < 1e-9


def test_kinds_of_source():
    """A Bezier curve, a degree-2 B-spline (raised to 3), a trimmed edge (the trimmed piece is
    faired, in the edge's parameters)."""
    bezier = bezier_curve([(0, 0, 0), (30, 40, 0), (60, 45, 0), (90, 20, 0), (100, -10, 0)])
    result = fa.fair(bezier.toShape(), 0.01)
    assert result.curve.Degree == 4 and result.extrema_after <= result.extrema_before
    assert occ_distance(bezier.toShape(), result.curve.toShape()) <= 0.01
    quadratic = Part.BSplineCurve()
    quadratic.buildFromPolesMultsKnots([V(0, 0, 0), V(20, 30, 0), V(50, 40, 0), V(80, 30, 0),
                                        V(100, 0, 0)], [3, 1, 1, 3], [0, 0.3, 0.6, 1], False, 2)
    result = fa.fair(quadratic.toShape(), 0.05)
    assert result.curve.Degree == 3
    assert occ_distance(quadratic.toShape(), result.curve.toShape()) <= 0.05
    source = wiggly_curve()
    trimmed = Part.Edge(source, 0.2, 0.9)
    result = fa.fair(trimmed, TOLERANCE)
    assert result.curve.FirstParameter == pytest.approx(0.2)
    assert result.curve.LastParameter == pytest.approx(0.9)
    assert (result.curve.value(0.2) - source.value(0.2)).Length < 1e-12
    assert occ_distance(trimmed, result.curve.toShape()) <= TOLERANCE


def test_a_closed_periodic_curve_stays_closed():
    curve = Part.BSplineCurve()
    points = [V(40 * math.cos(t) * (1 + 0.05 * math.cos(5 * t)), 25 * math.sin(t), 0)
              for t in np.linspace(0, 2 * math.pi, 24, endpoint=False)]
    curve.interpolate(Points=points, PeriodicFlag=True)
    result = fa.fair(curve.toShape(), 0.5)
    faired = result.curve
    assert (faired.value(faired.FirstParameter) - faired.value(faired.LastParameter)).Length \
        < 1e-12
    assert result.extrema_after <= result.extrema_before
    assert occ_distance(curve.toShape(), faired.toShape()) <= 0.5


@pytest.mark.parametrize("source, kwargs, error, match", [
    (Part.LineSegment(V(0, 0, 0), V(1, 0, 0)).toShape(), {}, ValueError, "line"),
    (Part.Circle(V(0, 0, 0), V(0, 0, 1), 5).toShape(), {}, ValueError, "rational"),
    ("polyline", {}, ValueError, "polyline"),
    ("wiggly", {"tolerance": -1}, ValueError, "tolerance"),
    ("wiggly", {"tolerance": "0.1"}, TypeError, "tolerance"),
    ("wiggly", {"extrema": True}, TypeError, "extrema"),
    ("wiggly", {"extrema": 99}, ValueError, "at most"),
    ("wiggly", {"keep_ends": "C2"}, ValueError, "keep_ends"),
    ("wiggly", {"alpha": math.nan}, ValueError, "alpha"),
    (Part.Shape(), {}, ValueError, "empty"),
])
def test_bad_requests(source, kwargs, error, match):
    if source == "polyline":
        source = Part.BSplineCurve()
        source.buildFromPolesMultsKnots([V(0, 0, 0), V(10, 5, 0), V(20, 0, 0)], [2, 1, 2],
                                        [0, 0.5, 1], False, 1)
        source = source.toShape()
    source = wiggly_curve().toShape() if source == "wiggly" else source
    with pytest.raises(error, match=match):
        fa.fair(source, **{"tolerance": TOLERANCE, **kwargs})


def test_too_small_a_tolerance_is_a_fairing_error():
    source = wiggly_curve(move=0.5)
    with pytest.raises(fa.FairingError) as caught:
        fa.fair(source.toShape(), TOLERANCE, extrema=0)
    enough = caught.value.smallest_tolerance
    assert enough is not None and enough > TOLERANCE
    result = fa.fair(source.toShape(), enough * 1.01, extrema=0)
    assert result.extrema_after == 0


def corpus_bspline_edges(count, seed=7):
    """Non-rational B-spline and Bezier edges of the corpus's STEP and BREP files."""
    edges = []
    for name in sorted(os.listdir(CORPUS)):
        if not name.lower().endswith((".brep", ".stp", ".step", ".igs", ".iges")):
            continue
        shape = Part.Shape()
        shape.read(os.path.join(CORPUS, name))
        for edge in shape.Edges:
            try:
                curve = edge.Curve
            except TypeError:
                continue
            if isinstance(curve, (Part.BSplineCurve, Part.BezierCurve)) and \
                    not curve.isRational() and edge.Length > 1e-3 and curve.NbPoles <= 200:
                edges.append((name, edge))
    random.Random(seed).shuffle(edges)
    return edges[:count]


def test_real_edges_never_over_the_tolerance_nor_more_extrema():
    """Real edges faired at 1e-3 of their length: never further than that (OCC), never more
    extrema than before, no exception but the documented ones."""
    outcomes = {"faired": 0, "refused": 0, "removed": 0}
    for name, edge in corpus_bspline_edges(40):
        tolerance = 1e-3 * edge.Length
        try:
            result = fa.fair(edge, tolerance)
        except ValueError:        # FairingError, rational, straight: documented
            outcomes["refused"] += 1
            continue
        outcomes["faired"] += 1
        outcomes["removed"] += result.extrema_before - result.extrema_after
        assert result.extrema_after <= result.extrema_before, name
        assert occ_distance(edge, result.curve.toShape(), 50) <= tolerance * (1 + 1e-9), name
    print(outcomes)
    assert outcomes["faired"] >= 30


def test_font_glyph_outlines():
    """The outlines of letters (TrueType: quadratic B-splines, raised to cubic): never further
    than 1e-3 of an edge's length (OCC), never more extrema, some removed."""
    from matplotlib import font_manager
    path = font_manager.findfont("DejaVu Sans")
    letters = Part.makeWireString("aesgS&", os.path.dirname(path) + os.sep,
                                  os.path.basename(path), 50.0)
    edges = [e for letter in letters for wire in letter for e in wire.Edges
             if isinstance(e.Curve, Part.BSplineCurve)]
    removed = 0
    for edge in edges:
        tolerance = 1e-3 * edge.Length
        result = fa.fair(edge, tolerance)
        assert result.extrema_after <= result.extrema_before
        assert occ_distance(edge, result.curve.toShape(), 40) <= tolerance * (1 + 1e-9)
        removed += result.extrema_before - result.extrema_after
    assert len(edges) > 100 and removed > 10, (len(edges), removed)


# -- the document object -------------------------------------------------------------------
def source_object(doc, move=0.1, name="Source"):
    obj = doc.getObject(name) or doc.addObject("Part::Feature", name)
    obj.Shape = wiggly_curve(move=move).toShape()
    doc.recompute()
    return obj


def test_object_follows_its_source(doc):
    source = source_object(doc)
    faired = fa.make_faired_curve((source, "Edge1"), TOLERANCE)
    assert faired.Feasible, faired.Status
    assert faired.ExtremaBefore >= 2 and faired.ExtremaAfter == 0 == faired.Extrema
    assert faired.MaxDeviation.Value <= TOLERANCE
    assert occ_distance(source.Shape.Edge1, faired.Shape.Edge1) <= TOLERANCE
    before = faired.Shape.Edge1.Curve.getPoles()
    source_object(doc, move=0.05)
    doc.recompute()
    assert faired.Feasible and faired.Shape.Edge1.Curve.getPoles() != before
    source_object(doc)
    faired.AutoExtrema, faired.Extrema, faired.Tolerance = False, 0, 1e-4
    doc.recompute()
    assert not faired.Feasible and faired.Shape.isNull()
    assert faired.SmallestTolerance.Value > 1e-4 and "tolerance" in faired.Status


def test_saved_and_reopened_in_a_fresh_freecad(doc, tmp_path):
    source = source_object(doc)
    faired = fa.make_faired_curve((source, "Edge1"), TOLERANCE, keep_ends="G1")
    path = str(tmp_path / "faired.FCStd")
    doc.saveAs(path)
    result = run_fresh(f"""
        import json
        import FreeCAD
        doc = FreeCAD.openDocument({path!r})
        faired = doc.getObject({faired.Name!r})
        kept = [faired.KeepEnds, faired.ExtremaAfter, faired.MaxDeviation.Value]
        faired.touch()
        doc.recompute()
        with open(RESULT, "w") as out:
            json.dump({{"type": faired.Proxy.Type, "kept": kept, "feasible": faired.Feasible,
                        "again": faired.MaxDeviation.Value}}, out)
        """, tmp_path)
    assert result["type"] == "FairedCurve" and result["feasible"]
    assert result["kept"] == ["G1", 0, pytest.approx(faired.MaxDeviation.Value, abs=1e-12)]
    assert result["again"] == pytest.approx(faired.MaxDeviation.Value, rel=1e-9)


def test_replace_keeps_the_joins_and_is_one_undo_step(doc):
    """The middle edge of a G2 wire faired and put in place: the joins stay G2 (fa.joins, OCC's
    evaluation), one new object, one undo step."""
    doc.UndoMode = 1
    middle = wiggly_curve()
    before = Part.BSplineCurve()
    after = Part.BSplineCurve()
    start, end = middle.value(0.0), middle.value(1.0)
    t0, t1 = middle.tangent(0.0)[0], middle.tangent(1.0)[0]
    before.interpolate(Points=[start - t0 * 30, start], Tangents=[t0, t0])
    after.interpolate(Points=[end, end + t1 * 30], Tangents=[t1, t1])
    wire = doc.addObject("Part::Feature", "Wire")
    wire.Shape = Part.Wire([before.toShape(), middle.toShape(), after.toShape()])
    doc.recompute()
    index = next(i for i, e in enumerate(wire.Shape.Edges, 1)
                 if (e.valueAt(e.FirstParameter) - start).Length < 1e-9)
    faired = fa.make_faired_curve((wire, f"Edge{index}"), TOLERANCE, keep_ends="G1")
    assert faired.Feasible, faired.Status
    count = len(doc.Objects)
    joins_before = [j.continuity for j in fa.joins(wire)]
    replaced = replace_with_faired(faired)
    assert len(replaced.Shape.Edges) == 3 and replaced.Shape.isValid()
    assert [j.continuity for j in fa.joins(replaced)] == joins_before
    assert len(doc.Objects) == count + 1
    doc.undo()
    assert len(doc.Objects) == count
