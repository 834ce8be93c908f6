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
CHAIN_SCREENSHOT = os.path.join(OUTPUT, "screenshot-chain.png")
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


def check_chain_analysis(document, profile):
    """Analyze on the profile: its first four edges are one chain, plotted as one curve with
    its joins as vertical lines labelled by class; the fifth (past the gap) alone."""
    from freecad_aesthetic.core.chain import ChainReport
    from freecad_aesthetic.core.colours import CONTINUITY_COLOURS
    from freecad_aesthetic.gui import commands
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, profile.Name)
    before = report_text()
    FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature")
    settle(1.0)
    panel = window().findChild(QtGui.QDockWidget, "AestheticAnalysisPanel")
    shown = panel.reports if panel else []
    chains = [r for r in shown if isinstance(r, ChainReport)]
    check("Analyze: the profile's chain is one curve in the panel, the edge past the gap "
          "another", len(shown) == 2 and len(chains) == 1
          and chains[0].names == [f"Profile.Edge{k}" for k in range(1, 5)]
          and len(commands.last_reports) == 5, [getattr(r, "name", r) for r in shown])
    chain = chains[0] if chains else None
    lengths = [e.Length for e in profile.Shape.Edges[:4]]
    check("the chain's arc length runs over its four edges (OCC's lengths)", chain is not None
          and abs(chain.length - sum(lengths)) < 1e-9 * sum(lengths)
          and np.allclose(chain.offsets, np.cumsum([0] + lengths), atol=1e-9),
          chain and (chain.length, sum(lengths)))
    axes = panel.figure.axes[0] if panel and panel.figure.axes else None
    vertical = [line for line in (axes.lines if axes else [])
                if len(set(line.get_xdata())) == 1 and tuple(line.get_color())[:3] in {
                    CONTINUITY_COLOURS[c] for c in ("G0", "G1", "G3")}]
    labels = sorted(t.get_text().strip() for t in (axes.texts if axes else []))
    wanted = sorted(float(chain.offsets[k]) for k in (1, 2, 3)) if chain else []
    check("κ(s): the joins as vertical lines at their s, labelled by class",
          sorted(float(line.get_xdata()[0]) for line in vertical) == pytest_approx(wanted)
          and labels == ["G0", "G1", "G3"], (labels, [line.get_xdata()[0] for line in vertical]))
    news = report_text()[len(before):]
    check("Report view: the chain's summary with its joins",
          "Chain analysis: Profile.Edge1 .. Profile.Edge4" in news
          and "join Profile.Edge3 -> Profile.Edge4: G0" in news, news[-600:])
    check("status bar: one chain plotted as one curve", "1 chain(s)" in status_text(),
          status_text())
    check_read_out(document, profile, panel, chain)
    FreeCADGui.runCommand("Aesthetic_ClearAnalysis")
    panel.close()
    check("Clear analysis removes the read-out's mark", readout_mark() is None)


def readout_mark(label=False):
    """The read-out's mark in the active view's scene graph: its point (and its label's
    lines), or None."""
    from freecad_aesthetic.gui.readout import READOUT_NAME
    scene = FreeCADGui.ActiveDocument.ActiveView.getSceneGraph()
    for node in children(scene):
        if node.getName() == READOUT_NAME:
            points = [c for c in children(node) if isinstance(c, coin.SoCoordinate3)]
            point = tuple(points[0].point.getValues()[0].getValue())
            texts = [c for c in children(node) if isinstance(c, coin.SoText2)]
            lines = [str(x).strip() for x in texts[0].string.getValues()] if texts else []
            return (point, lines) if label else point
    return None


def check_read_out(document, profile, panel, chain):
    """A click on the arc (a selection with its picked point, as FreeCAD's picking gives
    it) reads kappa, rho, alpha and s there; a click in the kappa(s) plot reads the chain
    at that s and marks the point on the curve."""
    from matplotlib.backend_bases import MouseEvent
    angle = -math.pi / 4                         # on Edge2, the arc of radius 5 about (10, 5)
    point = V(10 + 5 * math.cos(angle), 5 + 5 * math.sin(angle), 0)
    FreeCADGui.Selection.clearSelection()
    settle(0.3)         # FreeCAD echoes Console messages (the checks') in the status bar
    FreeCADGui.Selection.addSelection(document.Name, profile.Name, "Edge2", point.x, point.y,
                                      point.z)
    settle(0.3)
    text = status_text()
    chain_s = 10 + 5 * (angle + math.pi / 2)
    check("read-out on the arc: kappa, rho, alpha, s along the chain and the edge",
          "κ = 0.2 1/mm" in text and "ρ = 5 mm" in text and "α = undefined" in text
          and f"s = {chain_s:.6g} mm along Profile.Edge1 .. Profile.Edge4" in text, text)
    mark, lines = readout_mark(label=True) or (None, [])
    check("read-out: the spot marked in the 3D view, labelled", mark is not None
          and np.allclose(mark, tuple(point), atol=COIN_ATOL)
          and lines == ["kappa 0.2 1/mm", "rho 5 mm", "alpha -", f"s {chain_s:.4g} mm"],
          (mark, lines))
    marks = [a for a in panel._marks if hasattr(a, "get_xdata") and len(a.get_xdata()) == 1
             and a.get_marker() == "X"]
    check("read-out: the spot marked in the kappa and alpha plots",
          marks and abs(marks[0].get_xdata()[0] - chain_s) < 1e-9
          and abs(marks[0].get_ydata()[0] - 0.2) < 1e-12, [a.get_xydata() for a in marks])

    settle(0.3)
    axes = panel.axes[0]
    s = 30.0                                     # on Edge4, the line from (10, 10)
    x, y = axes.transData.transform((s, 0.0))
    panel.canvas.callbacks.process("button_press_event", MouseEvent(
        "button_press_event", panel.canvas, x, y, button=1))
    settle(0.3)
    line = profile.Shape.Edges[3]
    along = line.valueAt(line.FirstParameter + (s - chain.offsets[3]))
    mark = readout_mark()
    check("a click in the kappa(s) plot marks its point on the curve (OCC's point at s)",
          mark is not None and np.allclose(mark, tuple(along), atol=1e-4), (mark, along))
    check("and reads it in the status bar", f"s = {s:.6g} mm along" in status_text()
          and "κ = 0 1/mm" in status_text() and "ρ = ∞" in status_text(), status_text())
    check("chain analysis screenshot saved", screenshot([CHAIN_SCREENSHOT])
          and os.path.getsize(CHAIN_SCREENSHOT) > 50000)


def check_comb_read_out(document, profile):
    """With a comb on the arc and no analysis, a click on the arc reads it too."""
    import freecad_aesthetic as fa
    comb = fa.make_comb((profile, ["Edge2"]))
    FreeCADGui.Selection.clearSelection()
    settle(0.3)
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, profile.Name, "Edge2", 15.0, 5.0, 0.0)
    settle(0.3)
    text = status_text()
    check("read-out on a combed edge: kappa and rho of the arc, s along it",
          "κ = 0.2 1/mm" in text and "ρ = 5 mm" in text
          and f"Profile.Edge2, s = {5 * math.pi / 2:.6g} mm" in text, text)
    check("the read-out's mark stays while the edge is selected", readout_mark() is not None)
    document.removeObject(comb.Name)
    FreeCADGui.Selection.clearSelection()
    check("and goes when the selection is cleared", readout_mark() is None)


def pytest_approx(values, tolerance=1e-6):
    """A list equal to `values` within tolerance (this script runs without pytest)."""
    class Close(list):
        def __eq__(self, other):
            return len(other) == len(self) and all(abs(a - b) <= tolerance
                                                   for a, b in zip(self, other))
    return Close(values)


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

    check_chain_analysis(document, profile)
    FreeCADGui.Selection.clearSelection()
    before = report_text()
    FreeCADGui.runCommand(COMMAND)
    shown = status_text()        # at once: a busy machine's late repaint may clear it
    settle()
    check("nothing selected: a message, no check", not checks_in(document)
          and "nothing selected" in shown
          and "nothing selected" in report_text()[len(before):], shown)

    undo_before = document.UndoCount
    FreeCADGui.Selection.addSelection(document.Name, profile.Name)
    settle(0.1)
    FreeCADGui.runCommand(COMMAND)
    told = status_text()     # before Qt's status tips of the panel's widgets can clear it
    settle(0.8)
    found = checks_in(document)
    check("one check made on the selected object", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticContinuityPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    check("joins classed as built: G1, G3, G0, gap", list(obj.JoinClasses) == EXPECTED,
          list(obj.JoinClasses))
    check("status bar: the count of each class", "4 joins" in told and "1 G0" in told
          and "1 gap" in told, told)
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
    profile = document.getObject("Profile")
    check_comb_read_out(document, profile)
    news = report_text()
    check("no traceback in the Report view", "Traceback" not in news, news[-800:])


start(run, "gui-continuity.json")
