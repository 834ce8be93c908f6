# SPDX-License-Identifier: LGPL-2.1-or-later
"""The G2 blend command in FreeCAD's real GUI.  Run inside FreeCAD, not by pytest
(test_gui_blend.py does):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_blend.py

Picks the ends of two arcs, runs the command, checks the blend against OCC (G2 to both arcs),
the panel (continuity, automatic alpha, admissible alphas, the curvature profile with the
neighbours continuous at both ends, the LCG), goes infeasible and back, presses OK, undoes it
in one step, edits by double click and cancels.  Writes a JSON result and
test-output/screenshot-blend.png, then ends FreeCAD with os._exit(0 if all passed else 1).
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
from gui_harness import (OUTPUT, check, close_start_page, frame_from_top, has_problem_badge,
                         screenshot, settle, start, task_button, window)

SCREENSHOT = os.path.join(OUTPUT, "screenshot-blend.png")
COMMAND = "Aesthetic_Blend"
V = FreeCAD.Vector


def blends(document):
    return [o for o in document.Objects
            if getattr(getattr(o, "Proxy", None), "Type", None) == "LACBlend"]


def g2_error(obj, before, after):
    """Largest of: gap, tangent angle, relative curvature-vector difference at both joins,
    by OCC's evaluation of the blend and of the arcs."""
    if not (obj.isValid() and obj.Shape.Edges):
        return math.inf
    edge = obj.Shape.Edge1

    def kappa(e, u):
        d1, d2 = e.derivative1At(u), e.derivative2At(u)
        return d1.cross(d2).cross(d1) * (1 / d1.Length ** 4)
    worst = 0.0
    for n, u_n, u_b in ((before, before.LastParameter, edge.FirstParameter),
                        (after, after.FirstParameter, edge.LastParameter)):
        worst = max(worst, (n.valueAt(u_n) - edge.valueAt(u_b)).Length,
                    n.tangentAt(u_n).getAngle(edge.tangentAt(u_b)),
                    (kappa(n, u_n) - kappa(edge, u_b)).Length / kappa(n, u_n).Length)
    return worst


def run():
    from freecad_aesthetic.gui import tcubic_panel
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("command registered and on the toolbar", COMMAND in FreeCADGui.listCommands()
          and any(COMMAND in items for items in wb.getToolbarItems().values()))
    close_start_page()

    document = FreeCAD.newDocument("AestheticBlend")
    into = document.addObject("Part::Feature", "Into")
    into.Shape = Part.Edge(Part.Circle(V(0, 8, 0), V(0, 0, 1), 8), -math.pi / 2 - 0.6,
                           -math.pi / 2)
    out = document.addObject("Part::Feature", "Out")
    out.Shape = Part.Edge(Part.Circle(V(5, 10, 0), V(0, 0, 1), 5), 0.0, 0.6)
    document.recompute()
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView,
                   into.Shape.BoundBox.united(out.Shape.BoundBox), margin=1.3)

    undo_before = document.UndoCount
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, into.Name, "Vertex2")
    FreeCADGui.Selection.addSelection(document.Name, out.Name, "Vertex1")
    settle(0.1)
    check("command active with two vertices", FreeCADGui.Command.get(COMMAND).isActive())
    FreeCADGui.runCommand(COMMAND)
    settle(1.5)
    found = blends(document)
    check("one blend object made", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticBlendPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    error = g2_error(obj, into.Shape.Edge1, out.Shape.Edge1)
    check("the blend is G2 to both arcs (OCC)", obj.Feasible and obj.Continuity == "G2"
          and error < 1e-6, (obj.Status, error))
    check("blend shown with its icon", obj.ViewObject.DisplayMode == "Flat Lines"
          and obj.ViewObject.Proxy.getIcon().endswith("AestheticBlend.svg"))
    combo = window().findChild(QtGui.QDockWidget, "Combo View")
    if combo is not None:
        window().resizeDocks([combo], [520], QtCore.Qt.Horizontal)
    boxes = form.findChildren(QtGui.QDoubleSpinBox)
    combos = form.findChildren(QtGui.QComboBox)
    auto = [b for b in form.findChildren(QtGui.QCheckBox) if "Automatic" in b.text()]
    canvas = form.findChildren(tcubic_panel.FigureCanvasQTAgg)
    check("panel: alpha box, continuity, automatic alpha, two plots", len(boxes) == 1
          and len(combos) == 1 and len(auto) == 1 and len(canvas) == 1
          and len(canvas[0].figure.axes) == 2)
    box, continuity, auto = boxes[0], combos[0], auto[0]
    profile_axes = canvas[0].figure.axes[0]
    labels = form.findChildren(QtGui.QLabel)
    check("admissible alphas shown", any("Admissible α for this data" in w.text()
                                         for w in labels))

    # The profile: the blend's |kappa| meets each neighbour's at its end (no step).
    lines = [l for l in profile_axes.lines if l.get_label() in ("blend", "start edge",
                                                                "end edge")]
    check("profile: the blend and both neighbours", len(lines) == 3,
          [l.get_label() for l in profile_axes.lines])
    if len(lines) == 3:
        blend_line, start_line, end_line = lines
        s, k = blend_line.get_xdata(), blend_line.get_ydata()
        s0, k0 = start_line.get_xdata(), start_line.get_ydata()
        s1, k1 = end_line.get_xdata(), end_line.get_ydata()
        at_start = k0[np.argmax(s0)] / k[np.argmin(s)] - 1
        at_end = k1[np.argmin(s1)] / k[np.argmax(s)] - 1
        check("profile continuous at both joins", abs(at_start) < 1e-6 and abs(at_end) < 1e-6
              and abs(s0.max()) < 1e-9 and abs(s1.min() - s.max()) < 1e-6 * s.max(),
              (at_start, at_end))

    check("automatic alpha: written, the spin box follows and is disabled",
          obj.AutoAlpha and obj.Feasible and abs(box.value() - obj.Alpha) < 1e-3
          and not box.isEnabled() and "automatic" in obj.Status, obj.Status)
    check("automatic: still G2", g2_error(obj, into.Shape.Edge1, out.Shape.Edge1) < 1e-6)
    check("panel screenshot saved", screenshot([SCREENSHOT])
          and os.path.getsize(SCREENSHOT) > 50000)
    auto.setChecked(False)
    settle(0.3)
    box.setValue(0.5)
    settle(1.5)
    check("alpha 0.5 by the spin box", not obj.AutoAlpha and obj.Alpha == 0.5 and obj.Feasible)

    # Infeasible: the end arc's radius above the quarter circle's (mixed radii)
    out.Shape = Part.Edge(Part.Circle(V(-5, 10, 0), V(0, 0, 1), 15), 0.0, 0.3)
    document.recompute()
    settle(0.3)
    box.setValue(0.6)
    settle(1.5)
    lamp = [w for w in form.findChildren(QtGui.QLabel) if "border-radius" in w.styleSheet()][0]
    check("no G2 blend: red lamp, the message says a G1 blend works, badge", not obj.Feasible
          and tcubic_panel.LAMP[False] in lamp.styleSheet() and "G1 blend" in obj.Status
          and has_problem_badge(obj), obj.Status)
    continuity.setCurrentIndex(1)      # G1
    settle(1.5)
    check("G1: feasible, the LAC segment", obj.Continuity == "G1" and obj.Feasible
          and tcubic_panel.LAMP[True] in lamp.styleSheet() and not auto.isEnabled(), obj.Status)

    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle(0.5)
    check("OK closes the panel and keeps the object", not FreeCADGui.Control.activeDialog()
          and len(blends(document)) == 1 and obj.isValid())
    check("one undo step added (the creation)", document.UndoCount == undo_before + 1,
          f"{undo_before} -> {document.UndoCount}: {document.UndoNames}")

    obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
    settle(0.5)
    form = window().findChild(QtGui.QWidget, "AestheticBlendPanel")
    check("double click opens the panel", FreeCADGui.Control.activeDialog()
          and form is not None and form.isVisible())
    form.findChildren(QtGui.QComboBox)[0].setCurrentIndex(0)
    settle(1.5)
    changed = obj.Continuity == "G2"
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.5)
    check("edit, Cancel: the continuity comes back", changed and obj.Continuity == "G1"
          and not FreeCADGui.Control.activeDialog(), obj.Continuity)
    document.undo()      # the shape change of Out was not a transaction: undo the blend
    document.recompute()
    settle(0.2)
    check("undo removes the blend in one step", not blends(document))
    check("no modal dialog at the end", QtGui.QApplication.activeModalWidget() is None)


start(run, "gui-blend.json")
