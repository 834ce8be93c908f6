# SPDX-License-Identifier: LGPL-2.1-or-later
"""The LAC segment command in FreeCAD's real GUI.  Run inside FreeCAD, not by pytest
(test_gui_lac.py does, as test_gui.py runs gui_analyze.py):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_lac.py

Picks two edge ends, runs the command, moves the alpha slider, checks that the shape follows
(OCC's G1 data; fa.analyze of it gives an LCG slope of the new alpha), goes infeasible and
back, presses OK, undoes it in one step, edits and cancels, and cancels a second one.
Writes a JSON result ($FA_GUI_RESULT, default test-output/gui-lac.json) and
test-output/screenshot-lac.png, then ends FreeCAD with os._exit(0 if all passed else 1).
"""
import math
import os
import sys

import FreeCAD
import FreeCADGui
import numpy as np
import Part
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (OUTPUT, check, close_start_page, frame_from_top, g1_error,
                         has_problem_badge, report_text, screenshot, settle, start,
                         task_button, window)

SCREENSHOT = os.path.join(OUTPUT, "screenshot-lac.png")
SEGMENT = "Aesthetic_LACSegment"
G1_RTOL = 1e-9
V = FreeCAD.Vector


def occ_lcg_slope(edge):
    """The LCG slope from OCC alone: rho = 1 / curvatureAt, s = length; the slope of
    log(rho ds/drho) over log rho, ds/drho by central differences of the samples."""
    u = np.linspace(edge.FirstParameter, edge.LastParameter, 401)
    rho = np.array([1 / edge.curvatureAt(x) for x in u])
    s = np.array([edge.Curve.length(edge.FirstParameter, x) for x in u])
    ds_drho = np.gradient(s, rho)[5:-5]
    return np.polyfit(np.log(rho[5:-5]), np.log(np.abs(rho[5:-5] * ds_drho)), 1)[0]


def segments(document):
    return [o for o in document.Objects
            if getattr(getattr(o, "Proxy", None), "Type", None) == "LACSegment"]


def run():
    import freecad_aesthetic as fa
    from freecad_aesthetic.gui import lac_panel, tcubic_panel
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("command registered and on the toolbar", SEGMENT in FreeCADGui.listCommands()
          and any(SEGMENT in items for items in wb.getToolbarItems().values()),
          wb.getToolbarItems())
    close_start_page()

    document = FreeCAD.newDocument("AestheticLAC")
    into = document.addObject("Part::Feature", "Into")
    into.Shape = Part.makeLine(V(-5, -3, 0), V(0, 0, 0))
    out = document.addObject("Part::Feature", "Out")
    out.Shape = Part.makeLine(V(10, 0, 0), V(20, -3, 0))
    document.recompute()
    p0, t0, p1, t1 = V(0, 0, 0), V(5, 3, 0), V(10, 0, 0), V(10, -3, 0)
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView,
                   into.Shape.BoundBox.united(out.Shape.BoundBox), margin=1.3)

    undo_before = document.UndoCount
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, into.Name, "Vertex2")
    FreeCADGui.Selection.addSelection(document.Name, out.Name, "Vertex1")
    settle(0.1)
    check("command active with two vertices", FreeCADGui.Command.get(SEGMENT).isActive())
    FreeCADGui.runCommand(SEGMENT)
    settle(1.0)
    found = segments(document)
    check("one segment object made", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticLACPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    check("clothoid segment meets the edges' G1 data", obj.isValid() and obj.Alpha == -1
          and g1_error(obj, p0, t0, p1, t1) < G1_RTOL, g1_error(obj, p0, t0, p1, t1))
    check("segment shown with the icon", obj.ViewObject.DisplayMode == "Flat Lines"
          and obj.ViewObject.Proxy.getIcon().endswith("AestheticLAC.svg"))
    combo = window().findChild(QtGui.QDockWidget, "Combo View")
    if combo is not None:      # room for the panel, as a user would drag it
        window().resizeDocks([combo], [500], QtCore.Qt.Horizontal)
    sliders = form.findChildren(QtGui.QSlider)
    boxes = form.findChildren(QtGui.QDoubleSpinBox)
    lamp = [w for w in form.findChildren(QtGui.QLabel) if "border-radius" in w.styleSheet()]
    canvas = form.findChildren(tcubic_panel.FigureCanvasQTAgg)
    check("panel: a slider, a spin box (-3..3), a lamp, a plot", len(sliders) == 1
          and len(boxes) == 1 and (boxes[0].minimum(), boxes[0].maximum()) == (-3, 3)
          and len(lamp) == 1 and len(canvas) == 1)
    slider, box, lamp, axes = sliders[0], boxes[0], lamp[0], canvas[0].figure.axes[0]
    lo, hi = obj.AlphaRange
    check("admissible range shown", any(f"{lo:.4g} … {hi:.4g}" in w.text()
                                        for w in form.findChildren(QtGui.QLabel)), (lo, hi))

    # The slider: the object recomputes, the shape follows and its LCG has the new slope.
    poles_before = obj.Shape.Edge1.Curve.getPoles()
    slider.setValue(lac_panel._alpha_to_slider(1.5))
    settle(0.8)
    edge = obj.Shape.Edge1 if obj.isValid() else None
    check("alpha slider: Alpha follows the spin box", abs(obj.Alpha - 1.5) < 1e-9
          and box.value() == obj.Alpha, (obj.Alpha, box.value()))
    check("alpha slider: the shape follows and meets the data", edge is not None
          and edge.Curve.getPoles() != poles_before
          and g1_error(obj, p0, t0, p1, t1) < G1_RTOL, g1_error(obj, p0, t0, p1, t1))
    slope = fa.analyze(edge).pieces[0].lcg_slope if edge else math.nan
    occ_slope = occ_lcg_slope(edge) if edge else math.nan
    check("LCG slope of the shape is the new alpha (fa.analyze, OCC)",
          abs(slope - 1.5) < 0.01 and abs(occ_slope - 1.5) < 0.01, (slope, occ_slope))
    points, line = axes.lines[0], axes.lines[1]
    xy = np.array(line.get_xydata())
    drawn = (xy[1, 1] - xy[0, 1]) / (xy[1, 0] - xy[0, 0])
    fitted = np.polyfit(points.get_xdata(), points.get_ydata(), 1)[0]
    check("plot: LCG points along a line of slope alpha", abs(drawn - 1.5) < 1e-9
          and abs(fitted - 1.5) < 0.01 and "1.5" in axes.get_title(), (drawn, fitted))
    check("lamp green when feasible", tcubic_panel.LAMP[True] in lamp.styleSheet())
    check("panel screenshot saved", screenshot([SCREENSHOT])
          and os.path.getsize(SCREENSHOT) > 50000)

    check("feasible: no badge on the tree icon", not has_problem_badge(obj))
    before = report_text()
    slider.setValue(lac_panel._alpha_to_slider(lo - 0.3))
    settle(0.8)
    check("outside the range: red lamp, message, empty shape", tcubic_panel.LAMP[False]
          in lamp.styleSheet() and not obj.Feasible and obj.Shape.isNull()
          and "works for this data" in obj.Status, obj.Status)
    news = report_text()[len(before):]
    check("outside the range: a warning, no traceback, no failed recompute",
          "Traceback" not in news and "Recompute failed" not in news
          and news.count(f"LAC segment {obj.Label}:") == 1, news[-600:])
    check("outside the range: the tree icon has the warning badge", has_problem_badge(obj))
    box.setValue(0.5)
    settle(0.8)
    check("spin box: back to feasible", obj.Feasible and obj.Alpha == 0.5
          and slider.value() == lac_panel._alpha_to_slider(0.5)
          and g1_error(obj, p0, t0, p1, t1) < G1_RTOL)
    check("back to feasible: the badge is gone", not has_problem_badge(obj))

    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle(0.5)
    check("OK closes the panel and keeps the object", not FreeCADGui.Control.activeDialog()
          and len(segments(document)) == 1 and obj.isValid())
    check("one undo step added", document.UndoCount == undo_before + 1,
          f"{undo_before} -> {document.UndoCount}: {document.UndoNames}")
    document.undo()
    document.recompute()
    settle(0.2)
    check("undo removes the segment in one step", not segments(document))
    document.redo()
    document.recompute()
    settle(0.2)
    obj = segments(document)[0] if segments(document) else None
    check("redo brings it back", obj is not None and obj.Alpha == 0.5)

    obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
    settle(0.5)
    form = window().findChild(QtGui.QWidget, "AestheticLACPanel")
    check("double click opens the panel", FreeCADGui.Control.activeDialog()
          and form is not None and form.isVisible())
    form.findChildren(QtGui.QSlider)[0].setValue(lac_panel._alpha_to_slider(2.0))
    settle(0.8)
    changed = obj.Alpha == 2.0
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.5)
    check("edit, Cancel: alpha comes back", changed and obj.Alpha == 0.5
          and not FreeCADGui.Control.activeDialog(), obj.Alpha)

    undo_before = document.UndoCount
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, into.Name, "Edge1")
    FreeCADGui.Selection.addSelection(document.Name, out.Name, "Edge1")
    settle(0.1)
    FreeCADGui.runCommand(SEGMENT)
    settle(1.0)
    second = [o for o in segments(document) if o is not obj]
    check("two edges: the nearest ends", len(second) == 1
          and (second[0].Start - p0).Length < 1e-12 and (second[0].End - p1).Length < 1e-12)
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.5)
    check("cancel removes the object, no undo step", len(segments(document)) == 1
          and document.UndoCount == undo_before and not FreeCADGui.Control.activeDialog(),
          f"{undo_before} -> {document.UndoCount}")
    check("no modal dialog at the end", QtGui.QApplication.activeModalWidget() is None)


start(run, "gui-lac.json")
