# SPDX-License-Identifier: LGPL-2.1-or-later
"""The ContinuityCheck document object: fa.joins' results as properties, following its
sources, saved and reopened, and broken sources as a state (Status), not an error."""
import math

import FreeCAD
import numpy as np
import Part
import pytest

import freecad_aesthetic as fa
from helpers import run_fresh

V = FreeCAD.Vector


def profile(document):
    """A line into a tangent arc of radius 10 (G1), then a corner into a line (G0)."""
    line = document.addObject("Part::Feature", "Line")
    line.Shape = Part.makeLine(V(-10, 0, 0), V(0, 0, 0))
    bend = document.addObject("Part::Feature", "Bend")
    bend.Shape = Part.ArcOfCircle(Part.Circle(V(0, 10, 0), V(0, 0, 1), 10), -math.pi / 2,
                                  0).toShape()
    rise = document.addObject("Part::Feature", "Rise")
    rise.Shape = Part.makeLine(V(10, 10, 0), V(0, 20, 0))
    document.recompute()
    return line, bend, rise


@pytest.fixture
def document():
    doc = FreeCAD.newDocument("Continuity")
    yield doc
    FreeCAD.closeDocument(doc.Name)


def test_the_object_holds_what_fa_joins_finds(document):
    sources = profile(document)
    check = fa.make_continuity_check(list(sources))
    expected = fa.joins(list(sources))
    assert check.isValid() and check.Status == "" and check.JoinCount == 2
    assert check.JoinClasses == [j.continuity for j in expected] == ["G1", "G0"]
    assert check.JoinEdges == ["Line.Edge1 -> Bend.Edge1", "Bend.Edge1 -> Rise.Edge1"]
    assert check.JoinAngles[1] == pytest.approx(45.0, rel=1e-12)
    assert check.JoinCurvatureJumps[0] == pytest.approx(100.0, rel=1e-12)
    np.testing.assert_allclose([tuple(p) for p in check.JoinPoints], [(0, 0, 0), (10, 10, 0)],
                               atol=1e-12)
    assert len(check.Shape.Vertexes) == 2


def test_the_object_follows_its_sources_and_its_tolerances(document):
    line, bend, rise = profile(document)
    check = fa.make_continuity_check([line, bend, rise])
    rise.Placement = FreeCAD.Placement(V(0.01, 0, 0), FreeCAD.Rotation())
    document.recompute()
    assert check.JoinClasses == ["G1", "none"] and check.JoinGaps[1] == pytest.approx(0.01)
    check.PositionTolerance = 0.02
    document.recompute()
    assert check.JoinClasses == ["G1", "G0"]
    check.AngleTolerance = 180.0
    check.CurvatureTolerance = 200.0
    document.recompute()
    assert check.JoinClasses == ["G3", "G3"]


def test_a_deleted_source_is_a_status_not_an_error(document):
    line, bend, _ = profile(document)
    check = fa.make_continuity_check([line, bend])
    document.removeObject(line.Name)
    document.removeObject(bend.Name)
    document.recompute()
    assert check.isValid() and "no source edges" in check.Status
    assert check.JoinCount == 0 and check.JoinClasses == [] and check.Shape.isNull()
    alone = fa.make_continuity_check(profile(document)[0])        # one edge: no join
    assert alone.JoinCount == 0 and alone.Status == ""
    alone.PositionTolerance = 0.0
    document.recompute()
    assert "tolerances must be positive" in alone.Status


def test_bad_arguments_leave_nothing_behind(document):
    line, _, _ = profile(document)
    before = len(document.Objects)
    with pytest.raises(ValueError, match="unknown tolerance"):
        fa.make_continuity_check(line, tolerances={"gap": 1})
    with pytest.raises(TypeError, match="make_continuity_check needs"):
        fa.make_continuity_check("Line")
    assert len(document.Objects) == before


def test_saved_and_reopened_without_the_gui(tmp_path):
    found = run_fresh("""
        import json, math
        import FreeCAD, Part
        import freecad_aesthetic as fa
        V = FreeCAD.Vector
        doc = FreeCAD.newDocument("Saved")
        a = doc.addObject("Part::Feature", "A")
        a.Shape = Part.makeLine(V(0, 0, 0), V(1, 0, 0))
        b = doc.addObject("Part::Feature", "B")
        b.Shape = Part.makeLine(V(1, 0, 0), V(2, 1, 0))
        doc.recompute()
        fa.make_continuity_check([a, b], tolerances={"angle": 0.1})
        path = RESULT + ".FCStd"
        doc.saveAs(path)
        FreeCAD.closeDocument(doc.Name)
        doc = FreeCAD.openDocument(path)
        check = doc.getObject("ContinuityCheck")
        before = list(check.JoinClasses)
        doc.getObject("B").Placement = FreeCAD.Placement(V(0, 0, 0),
                                                         FreeCAD.Rotation(V(0, 0, 1), 0))
        check.AngleTolerance = 90
        doc.recompute()
        json.dump({"before": before, "after": list(check.JoinClasses),
                   "angle": check.AngleTolerance.Value, "proxy": type(check.Proxy).__name__},
                  open(RESULT, "w"))
    """, tmp_path)
    assert found["before"] == ["G0"] and found["after"] == ["G3"], found["output"][-2000:]
    assert found["proxy"] == "ContinuityCheck" and found["angle"] == 90
