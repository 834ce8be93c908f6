# SPDX-License-Identifier: LGPL-2.1-or-later
"""The Fit LAC command in FreeCAD's real GUI.  Run inside FreeCAD, not by pytest
(test_gui_fit.py does):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_fit.py

Picks a noisy spline of a known LAC (alpha = 0.5) between two tangent lines, runs the command,
checks the fit (alpha, deviation), the panel (automatic alpha, the deviation in the user's
units, the LCG of source and fit, the distance plot), the deviation comb in the 3D view, a
fixed alpha and back, then Replace: G1 to both lines by fa.joins (OCC's evaluation), the source
hidden, one undo step for the replacement and one for the fit; double click edits, Cancel.
Writes a JSON result and test-output/screenshot-fit.png, then ends FreeCAD with os._exit.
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

SCREENSHOT = os.path.join(OUTPUT, "screenshot-fit.png")
COMMAND = "Aesthetic_FitLAC"
V = FreeCAD.Vector


def typed(document, kind):
    return [o for o in document.Objects
            if getattr(getattr(o, "Proxy", None), "Type", None) == kind]


def noisy_lac_spline():
    """A spline through 60 points of the LAC of alpha = 0.5 (radius 20 to 20 e^1.5 over 1.6
    rad) with 0.02 mm of seeded noise across it."""
    from freecad_aesthetic.core import lac
    curve, _ = lac.standard_segment(0.5, 1.6, 1.5)
    theta = np.linspace(0.0, 1.6, 60)
    z = 20 * curve.integral(theta)
    normal = 1j * np.exp(1j * theta)
    z = z + normal * np.random.default_rng(4).normal(0.0, 0.02, len(z)) * (
        (theta > 0) & (theta < 1.6))
    spline = Part.BSplineCurve()
    spline.interpolate([V(p.real, p.imag, 0) for p in z])
    return spline


def run():
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("command registered and on the toolbar", COMMAND in FreeCADGui.listCommands()
          and any(COMMAND in items for items in wb.getToolbarItems().values()))
    close_start_page()
    import freecad_aesthetic as fa
    from freecad_aesthetic.gui import fit_commands, tcubic_panel

    document = FreeCAD.newDocument("AestheticFit")
    spline = noisy_lac_spline()
    source = document.addObject("Part::Feature", "Source")
    source.Shape = spline.toShape()
    ends = []
    for name, u, sign in (("Before", spline.FirstParameter, -1),
                          ("After", spline.LastParameter, 1)):
        p, t = spline.value(u), spline.tangent(u)[0]
        line = document.addObject("Part::Feature", name)
        line.Shape = Part.LineSegment(p, p + t * (8 * sign)).toShape()
        ends.append(line)
    document.recompute()
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView, source.Shape.BoundBox, margin=1.5)

    undo_before = document.UndoCount
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, source.Name, "Edge1")
    settle(0.1)
    check("command active with an edge", FreeCADGui.Command.get(COMMAND).isActive())
    FreeCADGui.runCommand(COMMAND)
    settle(1.5)
    found = typed(document, "LACFit")
    check("one fit object made", len(found) == 1, [o.Name for o in found])
    obj = found[0]
    form = window().findChild(QtGui.QWidget, "AestheticFitPanel")
    check("task panel open, not modal", FreeCADGui.Control.activeDialog() and form is not None
          and form.isVisible() and QtGui.QApplication.activeModalWidget() is None)
    check("alpha fitted near the LAC's 0.5, the deviation about the noise", obj.Feasible
          and abs(obj.Alpha - 0.5) < 0.1 and 0.005 < obj.RmsDeviation.Value < 0.05,
          (obj.Status, obj.Alpha))
    check("fit shown with its icon", obj.ViewObject.Proxy.getIcon().endswith("AestheticFitLAC.svg"))
    comb = obj.ViewObject.RootNode.getByName(fit_commands.COMB_NAME)
    counts = list(obj.ViewObject.Proxy.lines.numVertices.getValues())
    check("deviation comb drawn in the 3D view: teeth and their envelope", comb is not None
          and fit_commands.COMB_TEETH / 2 < len(counts) - 1 <= fit_commands.COMB_TEETH + 1
          and set(counts[:-1]) == {2} and counts[-1] == len(counts) - 1, counts[-3:])
    combo = window().findChild(QtGui.QDockWidget, "Combo View")
    if combo is not None:
        window().resizeDocks([combo], [520], QtCore.Qt.Horizontal)
    boxes = form.findChildren(QtGui.QDoubleSpinBox)
    auto = [b for b in form.findChildren(QtGui.QCheckBox) if "Automatic" in b.text()]
    canvas = form.findChildren(tcubic_panel.FigureCanvasQTAgg)
    check("panel: alpha box, automatic alpha, two plots", len(boxes) == 1 and len(auto) == 1
          and len(canvas) == 1 and len(canvas[0].figure.axes) == 2)
    box, auto = boxes[0], auto[0]
    labels = [w.text() for w in form.findChildren(QtGui.QLabel)]
    check("deviation in the user's units", any("Deviation: max" in t and ("µm" in t or "mm" in t)
                                               for t in labels), labels)
    lcg_axes, deviation_axes = canvas[0].figure.axes
    check("LCG of the source and of the fit", {"source", "fit"} <= {
        line.get_label() for line in lcg_axes.lines})
    check("distance plot: one value per point", len(deviation_axes.lines) == 1
          and len(deviation_axes.lines[0].get_ydata()) == obj.PointsUsed)
    check("automatic alpha: the spin box follows and is disabled", obj.AutoAlpha
          and abs(box.value() - obj.Alpha) < 1e-3 and not box.isEnabled())
    check("panel screenshot saved", screenshot([SCREENSHOT])
          and os.path.getsize(SCREENSHOT) > 50000)

    fitted = obj.RmsDeviation.Value
    auto.setChecked(False)
    settle(0.3)
    box.setValue(-1.0)
    settle(1.5)
    check("alpha fixed at -1: a worse fit", not obj.AutoAlpha and obj.Alpha == -1.0
          and obj.Feasible and obj.RmsDeviation.Value > fitted, obj.Status)
    auto.setChecked(True)
    settle(1.5)
    check("automatic again", obj.AutoAlpha and abs(obj.RmsDeviation.Value - fitted) < 1e-9)

    replace = [b for b in form.findChildren(QtGui.QPushButton) if b.text() == "Replace"]
    check("Replace button enabled", len(replace) == 1 and replace[0].isEnabled())
    replace[0].click()
    settle(1.0)
    made = [o for o in document.Objects if o.Name.startswith("LACReplacement")]
    check("Replace closes the panel and makes the replacement",
          not FreeCADGui.Control.activeDialog() and len(made) == 1 and made[0].Shape.isValid())
    if made:
        joins = fa.joins([ends[0], made[0], ends[1]])
        check("the replacement is G1 (or better) to both lines (OCC)",
              [j.continuity in ("G1", "G2", "G3") for j in joins] == [True, True],
              [(j.continuity, j.angle) for j in joins])
    check("the source hidden", not source.ViewObject.Visibility)
    check("two undo steps: the fit, the replacement", document.UndoCount == undo_before + 2,
          f"{undo_before} -> {document.UndoCount}: {document.UndoNames}")
    document.undo()
    settle(0.2)
    check("undo removes the replacement", not [o for o in document.Objects
                                               if o.Name.startswith("LACReplacement")]
          and len(typed(document, "LACFit")) == 1)

    obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
    settle(0.5)
    form = window().findChild(QtGui.QWidget, "AestheticFitPanel")
    check("double click opens the panel", FreeCADGui.Control.activeDialog()
          and form is not None and form.isVisible())
    [b for b in form.findChildren(QtGui.QCheckBox) if "Automatic" in b.text()][0].setChecked(False)
    settle(1.5)
    task_button(QtGui.QDialogButtonBox.Cancel).click()
    settle(0.5)
    check("edit, Cancel: automatic alpha comes back", obj.AutoAlpha
          and not FreeCADGui.Control.activeDialog())
    document.undo()
    settle(0.2)
    check("undo removes the fit in one step", not typed(document, "LACFit"))
    check("no modal dialog at the end", QtGui.QApplication.activeModalWidget() is None)


start(run, "gui-fit.json")
