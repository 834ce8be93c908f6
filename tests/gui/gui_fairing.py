# SPDX-License-Identifier: LGPL-2.1-or-later
"""The Fair curve command in FreeCAD's real GUI.  Run inside FreeCAD, not by pytest
(test_gui_fairing.py does):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_fairing.py

Picks the middle edge of a wire (a T-cubic piece with three poles moved, between two tangent
splines), runs the command, checks the fairing (extrema removed within the tolerance, by OCC's
distance), the panel (tolerance, automatic extrema, keep ends, the counts, the curvature plot of
source and faired curve), both curvature combs in the 3D view, a count asked for and a
tolerance too small (the panel says what would do), then Replace: the joins as they were by
fa.joins (OCC's evaluation), the source hidden, one undo step for the replacement and one for
the fairing; double click edits, Cancel.  Writes a JSON result and
test-output/screenshot-fairing.png, then ends FreeCAD with os._exit.
"""
import os
import sys

import FreeCAD
import FreeCADGui
import numpy as np
import Part
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (OUTPUT, check, close_start_page, frame_from_top, screenshot, settle,
                         start, task_button, window)

SCREENSHOT = os.path.join(OUTPUT, "screenshot-fairing.png")
COMMAND = "Aesthetic_FairCurve"
V = FreeCAD.Vector


def typed(document, kind):
    return [o for o in document.Objects
            if getattr(getattr(o, "Proxy", None), "Type", None) == kind]


def wiggly_curve():
    """A 100 mm T-cubic piece as a 10-span cubic, three poles moved 0.1 mm across it."""
    t0, t1 = 0.2, 1.6
    h = t1 - t0
    x = np.array([3 * t0 ** 2 - 9, 6 * t0 * h, 3 * h ** 2, 0.0])
    y = np.array([-t0 ** 3 + 3 * t0, 3 * h - 3 * t0 ** 2 * h, -3 * t0 * h ** 2, -h ** 3])
    to_bezier = np.array([[1, 0, 0, 0], [1, 1 / 3, 0, 0], [1, 2 / 3, 1 / 3, 0], [1, 1, 1, 1]])
    poles = np.column_stack([to_bezier @ x, to_bezier @ y])
    poles = poles / np.linalg.norm(poles[-1] - poles[0]) * 100.0
    bezier = Part.BezierCurve()
    bezier.setPoles([V(px, py, 0) for px, py in poles])
    curve = bezier.toBSpline(0.0, 1.0)
    for u in np.linspace(0, 1, 11)[1:-1]:
        curve.insertKnot(float(u))
    old = curve.getPoles()
    for i, sign in ((3, 1), (5, 1), (7, -1)):
        along = old[i + 1] - old[i - 1]
        curve.setPole(i + 1, old[i] + V(-along.y, along.x, 0).normalize() * (0.1 * sign))
    return curve


def run():
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("command registered and on the toolbar", COMMAND in FreeCADGui.listCommands()
          and any(COMMAND in items for items in wb.getToolbarItems().values()))
    close_start_page()
    import freecad_aesthetic as fa
    from freecad_aesthetic.gui import fairing_commands, tcubic_panel

    document = FreeCAD.newDocument("AestheticFairing")
    middle = wiggly_curve()
    start_point, end_point = middle.value(0.0), middle.value(1.0)
    t0, t1 = middle.tangent(0.0)[0], middle.tangent(1.0)[0]
    before, after = Part.BSplineCurve(), Part.BSplineCurve()
    before.interpolate(Points=[start_point - t0 * 30, start_point], Tangents=[t0, t0])
    after.interpolate(Points=[end_point, end_point + t1 * 30], Tangents=[t1, t1])
    wire = document.addObject("Part::Feature", "Wire")
    wire.Shape = Part.Wire([before.toShape(), middle.toShape(), after.toShape()])
    document.recompute()
    name = next(f"Edge{i}" for i, e in enumerate(wire.Shape.Edges, 1)
                if (e.valueAt(e.FirstParameter) - start_point).Length < 1e-9)
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView, wire.Shape.BoundBox, margin=1.2)
    joins_before = [j.continuity for j in fa.joins(wire)]

    undo_before = document.UndoCount
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wire.Name, name)
    settle(0.1)
    check("command active with an edge", FreeCADGui.Command.get(COMMAND).isActive())
    FreeCADGui.runCommand(COMMAND)
    settle(1.5)
    found = typed(document, "FairedCurve")
    check("one faired curve made", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticFairingPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    source_edge = wire.Shape.getElement(name)
    check("the extrema removed within the tolerance (0.1 mm: 1e-3 of the length)",
          obj.Feasible and obj.Tolerance.Value == 0.1 and obj.ExtremaBefore >= 2
          and obj.ExtremaAfter == 0, obj.Status)
    distance = max(source_edge.distToShape(Part.Vertex(p))[0]
                   for p in obj.Shape.Edge1.discretize(200))
    check("OCC's distance within the tolerance", distance <= obj.Tolerance.Value, distance)
    check("faired curve shown with its icon",
          obj.ViewObject.Proxy.getIcon().endswith("AestheticFairCurve.svg"))
    combs = obj.ViewObject.RootNode.getByName(fairing_commands.COMBS_NAME)
    counts = {key: list(lines.numVertices.getValues())
              for key, (_, lines) in obj.ViewObject.Proxy.parts.items()}
    check("both curvature combs drawn: teeth and their envelope", combs is not None and all(
        len(c) > 50 and set(c[:-1]) == {2} and c[-1] == len(c) - 1 for c in counts.values()),
        {k: len(c) for k, c in counts.items()})
    combo = window().findChild(QtGui.QDockWidget, "Combo View")
    if combo is not None:
        window().resizeDocks([combo], [520], QtCore.Qt.Horizontal)
    spins = form.findChildren(QtGui.QSpinBox)
    doubles = form.findChildren(QtGui.QDoubleSpinBox)
    auto = [b for b in form.findChildren(QtGui.QCheckBox) if "Automatic" in b.text()]
    combos = form.findChildren(QtGui.QComboBox)
    canvas = form.findChildren(tcubic_panel.FigureCanvasQTAgg)
    check("panel: tolerance, alpha, extrema, automatic, keep ends, a plot",
          len(doubles) == 2 and len(spins) == 1 and len(auto) == 1 and len(combos) == 1
          and len(canvas) == 1)
    tolerance_box = [b for b in doubles if b.suffix() == " mm"][0]
    extrema_box, auto, keep_ends = spins[0], auto[0], combos[0]
    labels = [w.text() for w in form.findChildren(QtGui.QLabel)]
    check("extrema counts and the deviation in the user's units", any(
        "Curvature extrema" in t and "→ 0" in t and "mm" in t for t in labels), labels)
    axes = canvas[0].figure.axes[0]
    check("curvature of the source and of the faired curve", {"source", "faired"} <= {
        line.get_label() for line in axes.lines})
    check("automatic extrema: the count follows and is disabled", obj.AutoExtrema
          and extrema_box.value() == 0 and not extrema_box.isEnabled())
    check("panel screenshot saved", screenshot([SCREENSHOT])
          and os.path.getsize(SCREENSHOT) > 50000)

    tolerance_box.setValue(0.001)
    auto.setChecked(False)
    extrema_box.setValue(0)
    settle(2.0)
    labels = [w.text() for w in form.findChildren(QtGui.QLabel)]
    check("too small a tolerance: not faired, the panel says what would do",
          not obj.Feasible and obj.SmallestTolerance.Value > 0.001
          and any("would allow it" in t for t in labels), obj.Status)
    tolerance_box.setValue(0.1)
    keep_ends.setCurrentIndex(keep_ends.findText("G1"))
    auto.setChecked(True)
    settle(2.0)
    check("G1 ends, automatic again: faired", obj.Feasible and obj.KeepEnds == "G1"
          and obj.ExtremaAfter == 0, obj.Status)

    replace = [b for b in form.findChildren(QtGui.QPushButton) if b.text() == "Replace"]
    check("Replace button enabled", len(replace) == 1 and replace[0].isEnabled())
    replace[0].click()
    settle(1.0)
    made = [o for o in document.Objects if o.Name.startswith("FairedReplacement")]
    check("Replace closes the panel and makes the replacement",
          not FreeCADGui.Control.activeDialog() and len(made) == 1 and made[0].Shape.isValid()
          and len(made[0].Shape.Edges) == 3)
    if made:
        joins = [j.continuity for j in fa.joins(made[0])]
        check("the joins as they were (OCC)", joins == joins_before, (joins, joins_before))
    check("the source hidden", not wire.ViewObject.Visibility)
    check("two undo steps: the fairing, the replacement", document.UndoCount == undo_before + 2,
          f"{undo_before} -> {document.UndoCount}: {document.UndoNames}")
    document.undo()
    settle(0.2)
    check("undo removes the replacement", not [o for o in document.Objects
                                               if o.Name.startswith("FairedReplacement")]
          and len(typed(document, "FairedCurve")) == 1)

    obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
    settle(0.5)
    form = window().findChild(QtGui.QWidget, "AestheticFairingPanel")
    check("double click opens the panel", FreeCADGui.Control.activeDialog()
          and form is not None and form.isVisible())
    form.findChildren(QtGui.QComboBox)[0].setCurrentIndex(2)        # G0
    settle(1.5)
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.5)
    check("edit, Cancel: the ends setting comes back", obj.KeepEnds == "G1"
          and not FreeCADGui.Control.activeDialog())
    document.undo()
    settle(0.2)
    check("undo removes the fairing in one step", not typed(document, "FairedCurve"))
    check("no modal dialog at the end", QtGui.QApplication.activeModalWidget() is None)


start(run, "gui-fairing.json")
