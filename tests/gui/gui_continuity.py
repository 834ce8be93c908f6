# SPDX-License-Identifier: LGPL-2.1-or-later
"""The Check continuity command, its task panel and view provider in FreeCAD's real GUI.  Run
inside FreeCAD, not by pytest (test_gui_continuity.py does, with test_gui.py's runner):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_continuity.py

A profile of five edges whose joins are known by construction (a line into a tangent arc: G1;
the arc split in two: G3; a 45 degree corner: G0; a 0.01 mm gap: none) is checked from the
tree: the marks sit at OCC's vertices in their class colours, the table lists the joins, a row
selects its join in the 3D view and a click on a mark picks its row, a tolerance changed in
the panel reclassifies live, OK and one undo, the check follows its source, survives save and
reopen, and an edit cancelled puts the tolerances back.  Writes a JSON result ($FA_GUI_RESULT,
default test-output/gui-continuity.json) and test-output/screenshot-continuity.png, then ends
FreeCAD with os._exit(0 if every check passed else 1).
"""
import math
import os
import sys
import tempfile

import numpy as np

import FreeCAD
import FreeCADGui
import Part
from pivy import coin
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (OUTPUT, check, children, close_start_page, frame_from_top, named,
                         report_text, screenshot, settle, start, status_text, task_button,
                         window)

SCREENSHOT = os.path.join(OUTPUT, "screenshot-continuity.png")
COMMAND = "Aesthetic_CheckContinuity"
V = FreeCAD.Vector
EXPECTED = ["G1", "G3", "G0", "none"]
COIN_ATOL = 1e-5          # Coin keeps float32 coordinates


def profile_edges(corner=V(0, 20, 0)):
    """Line, quarter arc (radius 5), the next quarter of the same circle, a line to `corner`
    (45 degrees off the arc's tangent by default), and a line starting 0.01 mm from its end."""
    arc = Part.Circle(V(10, 5, 0), V(0, 0, 1), 5)
    return [Part.makeLine(V(0, 0, 0), V(10, 0, 0)),
            Part.Edge(arc, -math.pi / 2, 0),
            Part.Edge(arc, 0, math.pi / 2),
            Part.makeLine(V(10, 10, 0), corner),
            Part.makeLine(corner + V(0, 0.01, 0), corner + V(-5, 10, 0))]


def checks_in(document):
    return [o for o in document.Objects
            if getattr(getattr(o, "Proxy", None), "Type", None) == "ContinuityCheck"]


def marks_node(obj):
    """(coordinates, material, marker set) of a check's marks in its view provider's node."""
    from freecad_aesthetic.gui.continuity_viewprovider import JOINS_NODE
    search = coin.SoSearchAction()
    search.setName(JOINS_NODE)
    search.apply(obj.ViewObject.RootNode)
    root = search.getPath().getTail() if search.getPath() else None
    if root is None:
        return None, None, None
    coordinates = [c for c in children(root) if isinstance(c, coin.SoCoordinate3)][0]
    marks = named(root, "marks")[0]
    material = [c for c in children(marks) if isinstance(c, coin.SoMaterial)][0]
    marker_set = [c for c in children(marks) if isinstance(c, coin.SoMarkerSet)][0]
    return coordinates, material, marker_set


def drawn_marks(obj):
    """[(point, colour)] of the drawn marks."""
    coordinates, material, marker_set = marks_node(obj)
    if coordinates is None:
        return []
    count = marker_set.numPoints.getValue()
    points = [tuple(v.getValue()) for v in coordinates.point.getValues()][:count]
    colours = [tuple(c.getValue()) for c in material.diffuseColor.getValues()][:count]
    return list(zip(points, colours))


def rings(obj):
    """Indices of the joins with a selection ring."""
    from freecad_aesthetic.gui.continuity_viewprovider import JOINS_NODE
    search = coin.SoSearchAction()
    search.setName(JOINS_NODE)
    search.apply(obj.ViewObject.RootNode)
    selected = named(search.getPath().getTail(), "selected")[0]
    marker_set = [c for c in children(selected) if isinstance(c, coin.SoMarkerSet)][0]
    count = marker_set.numPoints.getValue()
    return [k for k, index in enumerate(marker_set.markerIndex.getValues()[:count])
            if index != coin.SoMarkerSet.NONE]


def labels(obj):
    from freecad_aesthetic.gui.continuity_viewprovider import JOINS_NODE
    search = coin.SoSearchAction()
    search.setName(JOINS_NODE)
    search.apply(obj.ViewObject.RootNode)
    group = named(search.getPath().getTail(), "labels")[0]
    texts = []
    for child in children(group):
        for node in (children(child) if isinstance(child, coin.SoSeparator) else []):
            if isinstance(node, coin.SoText2):
                texts.append(str(node.string.getValues()[0]).strip())
    return texts


def table_of(form):
    table = form.findChild(QtGui.QTableWidget, "AestheticJoins")
    rows = [[table.item(r, c).text() for c in range(table.columnCount())]
            for r in range(table.rowCount())]
    return table, rows


def picked_rows(table):
    return sorted({i.row() for i in table.selectionModel().selectedRows()})


def run():
    from freecad_aesthetic.core.colours import CONTINUITY_COLOURS
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("command registered, on the toolbar and in the menu",
          COMMAND in FreeCADGui.listCommands()
          and any(COMMAND in items for items in wb.getToolbarItems().values()),
          wb.getToolbarItems())
    close_start_page()
    document = FreeCAD.newDocument("AestheticContinuity")
    profile = document.addObject("Part::Feature", "Profile")
    profile.Shape = Part.Compound(profile_edges())
    document.recompute()
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView, profile.Shape.BoundBox, margin=1.3)

    FreeCADGui.Selection.clearSelection()
    before = report_text()
    FreeCADGui.runCommand(COMMAND)
    settle()
    check("nothing selected: a message, no check", not checks_in(document)
          and "nothing selected" in status_text()
          and "nothing selected" in report_text()[len(before):], status_text())

    undo_before = document.UndoCount
    FreeCADGui.Selection.addSelection(document.Name, profile.Name)
    settle(0.1)
    FreeCADGui.runCommand(COMMAND)
    settle(0.8)
    found = checks_in(document)
    check("one check made on the selected object", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticContinuityPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    check("joins classed as built: G1, G3, G0, gap", list(obj.JoinClasses) == EXPECTED,
          list(obj.JoinClasses))
    check("status bar: the count of each class", "4 joins" in status_text()
          and "1 G0" in status_text() and "1 gap" in status_text(), status_text())
    vertices = [tuple(profile.Shape.Edges[k].Vertexes[-1].Point) for k in range(4)]
    marks = drawn_marks(obj)
    check("a mark at each join, at OCC's vertex of the edge before it", len(marks) == 4
          and all(np.allclose(p, v, atol=COIN_ATOL) for (p, _), v in zip(marks, vertices)),
          (marks, vertices))
    check("marks in their class colours", [c for _, c in marks] == [
        tuple(np.float32(CONTINUITY_COLOURS[k]).tolist()) for k in EXPECTED], marks)
    check("marks shown in the check's display mode", obj.ViewObject.DisplayMode == "Joins"
          and obj.ViewObject.Proxy.getIcon().endswith("AestheticContinuity.svg"))
    check("class labels beside the marks", labels(obj) == ["G1", "G3", "G0", "gap"],
          labels(obj))

    combo = window().findChild(QtGui.QDockWidget, "Combo View")
    if combo is not None:      # room for the table, as a user would drag it
        window().resizeDocks([combo], [520], QtCore.Qt.Horizontal)
    table, rows = table_of(form)
    check("table: one row per join with edges, class and figures", len(rows) == 4
          and [r[1] for r in rows] == EXPECTED
          and rows[0][0] == "Profile.Edge1 -> Profile.Edge2"
          and abs(float(rows[2][3]) - 45) < 1e-6 and abs(float(rows[3][2]) - 0.01) < 1e-6
          and abs(float(rows[0][4]) - 100) < 1e-6, rows)

    # Row -> 3D view selection (ringed); 3D pick -> row.
    table.selectRow(2)
    settle(0.2)
    selected = [(s.ObjectName, list(s.SubElementNames))
                for s in FreeCADGui.Selection.getSelectionEx(document.Name)]
    check("a row selects its join in the 3D view", selected == [(obj.Name, ["Vertex3"])],
          selected)
    check("the selected join is ringed", rings(obj) == [2], rings(obj))
    view = FreeCADGui.ActiveDocument.ActiveView
    settle(0.3)
    # The mark and the profile's own vertex are one point: FreeCAD may pick either first,
    # so the check's join must be among what a click there picks, under its vertex name.
    picked = view.getObjectsInfo(view.getPointOnScreen(V(*vertices[1]))) or []
    check("a click on a mark picks its join", any(
        p.get("Object") == obj.Name and p.get("Component") == "Vertex2" for p in picked),
        picked)
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, obj.Name, "Vertex2")
    settle(0.2)
    check("a join picked in the 3D view picks its row and its ring",
          picked_rows(table) == [1] and rings(obj) == [1], (picked_rows(table), rings(obj)))

    # A tolerance changed in the panel: the 45 degree corner is G1 under 50 degrees.
    angle_box = [b for b in form.findChildren(QtGui.QDoubleSpinBox) if b.suffix() == " °"][0]
    angle_box.setValue(50)
    settle(0.3)
    check("angle tolerance 50 degrees: the corner is G1, live",
          list(obj.JoinClasses) == ["G1", "G3", "G1", "none"]
          and table_of(form)[1][2][1] == "G1"
          and drawn_marks(obj)[2][1] == tuple(np.float32(CONTINUITY_COLOURS["G1"]).tolist()),
          list(obj.JoinClasses))
    angle_box.setValue(0.016)
    settle(0.3)
    check("and back", list(obj.JoinClasses) == EXPECTED, list(obj.JoinClasses))
    check("panel screenshot saved", screenshot([SCREENSHOT])
          and os.path.getsize(SCREENSHOT) > 50000)

    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle(0.3)
    check("OK closes the panel and keeps the check", not FreeCADGui.Control.activeDialog()
          and len(checks_in(document)) == 1)
    check("the command and its panel are one undo step", document.UndoCount == undo_before + 1,
          (undo_before, document.UndoCount))
    document.undo()
    settle(0.2)
    check("undo removes the check", not checks_in(document))
    document.redo()
    settle(0.2)
    obj = checks_in(document)[0] if checks_in(document) else None
    check("redo brings it back, drawn", obj is not None and len(drawn_marks(obj)) == 4)

    # The check follows its source: the corner made tangent (the line along the arc's end
    # tangent, -x) is G1.
    profile.Shape = Part.Compound(profile_edges(corner=V(0, 10, 0)))
    document.recompute()
    settle(0.2)
    check("the source changed: the check follows, marks too",
          list(obj.JoinClasses)[:3] == ["G1", "G3", "G1"]
          and drawn_marks(obj)[2][1] == tuple(np.float32(CONTINUITY_COLOURS["G1"]).tolist()),
          list(obj.JoinClasses))

    # Save and reopen: the view provider comes back with its marks.
    path = os.path.join(tempfile.mkdtemp(), "continuity.FCStd")
    document.saveAs(path)
    name = document.Name
    FreeCAD.closeDocument(name)
    settle(0.2)
    document = FreeCAD.openDocument(path)
    settle(0.5)
    obj = checks_in(document)[0] if checks_in(document) else None
    from freecad_aesthetic.gui.continuity_viewprovider import ViewProviderContinuityCheck
    check("reopened: the check, its view provider and marks",
          obj is not None and isinstance(obj.ViewObject.Proxy, ViewProviderContinuityCheck)
          and len(drawn_marks(obj)) == len(obj.JoinClasses) == 4 and obj.ViewObject.Labels,
          obj and list(obj.JoinClasses))

    # Double-click edits; Cancel puts the tolerance back, in no undo step.
    undo_before = document.UndoCount
    FreeCADGui.ActiveDocument.setEdit(obj.Name, 0)
    settle(0.5)
    form = window().findChild(QtGui.QWidget, "AestheticContinuityPanel")
    check("edit opens the panel", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible())
    labels_box = [b for b in form.findChildren(QtGui.QCheckBox)][0]
    labels_box.setChecked(False)
    settle(0.1)
    check("labels off: none drawn", labels(obj) == [] and not obj.ViewObject.Labels)
    labels_box.setChecked(True)
    angle_box = [b for b in form.findChildren(QtGui.QDoubleSpinBox) if b.suffix() == " °"][0]
    angle_box.setValue(10)
    settle(0.2)
    check("edit: the angle tolerance applies", abs(obj.AngleTolerance.Value - 10) < 1e-9)
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.3)
    check("Cancel puts the tolerance back and closes", not FreeCADGui.Control.activeDialog()
          and abs(obj.AngleTolerance.Value - 0.016) < 1e-12
          and document.UndoCount == undo_before, (obj.AngleTolerance, document.UndoCount))
    news = report_text()
    check("no traceback in the Report view", "Traceback" not in news, news[-800:])


start(run, "gui-continuity.json")
