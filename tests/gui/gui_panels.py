# SPDX-License-Identifier: LGPL-2.1-or-later
"""Every task panel fits FreeCAD's task view at its default width, in a 1366 x 768 window
(issue 11, item 6: the Combo View of FreeCAD 0.20 is about 264 px wide, and panels wider
than it had Cancel, spin boxes and plots cut off).  Run inside FreeCAD, not by pytest:

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_panels.py

Writes a JSON result ($FA_GUI_RESULT, default test-output/gui-panels.json) and a screenshot
of each panel to test-output/, and ends FreeCAD with os._exit(0 if every check passed else 1).
"""
import os
import sys

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (OUTPUT, check, close_start_page, pick_facing_ends, scene, screenshot,
                         settle, start, task_button, window)

WINDOW = (1366, 768)
IMPERIAL_DECIMAL = 3     # FreeCAD.Units.listSchemas() index: inches, in 0.20 and 1.0


def task_view(form):
    """The scroll area of the task view that shows `form`."""
    widget = form.parentWidget()
    while widget is not None and not isinstance(widget, QtGui.QScrollArea):
        widget = widget.parentWidget()
    return widget


def cut_off(form):
    """[(widget, its x range, the visible width)] of the form's visible widgets that reach
    past either side of the task view's visible area (a horizontal scroll is no use to
    anyone reaching for a spin box)."""
    area = task_view(form)
    viewport = area.viewport()
    width = viewport.width()
    clipped = []
    for widget in [form] + form.findChildren(QtGui.QWidget):
        if not widget.isVisible() or widget.window() is not form.window():
            continue
        left = widget.mapTo(viewport, QtCore.QPoint(0, 0)).x()
        if left < 0 or left + widget.width() > width + 1:
            name = widget.objectName() or type(widget).__name__
            text = widget.text() if hasattr(widget, "text") and callable(widget.text) else ""
            clipped.append((f"{name} {str(text)[:30]!r}", (left, left + widget.width()), width))
    return clipped


def check_panel(name, form):
    settle(0.5)
    area = task_view(form)
    check(f"{name}: in a task view", area is not None)
    if area is None:
        return
    clipped = cut_off(form)
    check(f"{name}: no widget cut off at the task view's width ({area.viewport().width()} px)",
          not clipped, clipped[:6])
    buttons = [task_button(kind) for kind in (QtGui.QDialogButtonBox.Ok,
                                              QtGui.QDialogButtonBox.Cancel)]
    visible = all(b is not None and b.isVisible() and b.visibleRegion().boundingRect().width()
                  >= b.width() - 1 for b in buttons)
    check(f"{name}: OK and Cancel visible whole", visible,
          [(b.text(), b.visibleRegion().boundingRect().width(), b.width()) if b else None
           for b in buttons])
    screenshot([os.path.join(OUTPUT, f"screenshot-panel-{name}.png")])


def run():
    window().showNormal()
    window().resize(*WINDOW)
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    close_start_page()
    settle()
    document, wavy, into, out = scene("Panels")
    FreeCADGui.SendMsgToActiveView("ViewFit")

    # The analysis at this window size, for docs/ (`make screenshots`).
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
    FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature")
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.SendMsgToActiveView("ViewFit")
    settle(0.5)
    screenshot([os.path.join(OUTPUT, "screenshot-analyze-1366.png")])
    FreeCADGui.runCommand("Aesthetic_ClearAnalysis")
    window().findChild(QtGui.QDockWidget, "AestheticAnalysisPanel").close()

    from freecad_aesthetic.gui.comb_commands import create_comb
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
    panel = create_comb()
    check_panel("comb", panel.form)
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()

    check_units(document, wavy)

    from freecad_aesthetic.gui.continuity_commands import create_continuity_check
    FreeCADGui.Selection.clearSelection()
    for obj in (wavy, into, out):
        FreeCADGui.Selection.addSelection(document.Name, obj.Name)
    panel = create_continuity_check()
    check_panel("continuity", panel.form)
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()

    from freecad_aesthetic.gui.fit_commands import create_fit
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
    panel = create_fit()
    check_panel("fit", panel.form)
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()

    from freecad_aesthetic.gui.fairing_commands import create_faired_curve
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
    panel = create_faired_curve()
    check_panel("fairing", panel.form)
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()

    for name, command in (("tcubic", "Aesthetic_TCubicSegment"), ("lac", "Aesthetic_LACSegment"),
                          ("blend", "Aesthetic_Blend")):
        pick_facing_ends(document, into, out)
        FreeCADGui.runCommand(command)
        settle()
        dialog = FreeCADGui.Control.activeDialog()
        forms = [w for w in window().findChildren(QtGui.QWidget)
                 if w.objectName() in ("AestheticTCubicPanel", "AestheticLACPanel",
                                       "AestheticBlendPanel")
                 and w.isVisible()]
        check(f"{name}: panel open", dialog and len(forms) == 1, [f.objectName() for f in forms])
        if forms:
            check_panel(name, forms[0])
        task_button(QtGui.QDialogButtonBox.Ok).click()
        settle()


def check_units(document, wavy):
    """Under the Imperial (decimal) unit schema (issue 11, item 10): the analysis' summary and
    plots in inches, the comb panel's spacing too; the model stays in millimetres."""
    import freecad_aesthetic as fa
    from freecad_aesthetic.gui.comb_commands import create_comb
    schema = FreeCAD.Units.getSchema()
    FreeCAD.Units.setSchema(IMPERIAL_DECIMAL)
    # FreeCAD 1.0 gives each document a unit system of its own, which it takes up again
    # whenever the document is made active.
    own = "UnitSystem" in document.PropertiesList
    if own:
        document_schema = document.UnitSystem
        document.UnitSystem = FreeCAD.Units.listSchemas()[IMPERIAL_DECIMAL]
    try:
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
        FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature")
        settle()
        report = fa.analyze(wavy.Shape.Edge1)
        panel = window().findChild(QtGui.QDockWidget, "AestheticAnalysisPanel")
        text = panel.summary.toPlainText() if panel else ""
        first = report.extrema[0]
        check("Imperial: the summary in inches", f"length {report.length / 25.4:.6g} in" in text
              and f"kappa = {first.curvature * 25.4:.6g} 1/in" in text, text[:300])
        axes = panel.figure.axes if panel else []
        check("Imperial: the plots in inches", axes and "[in]" in axes[0].get_xlabel()
              and "[1/in]" in axes[0].get_ylabel(), [a.get_xlabel() for a in axes])
        FreeCADGui.runCommand("Aesthetic_ClearAnalysis")
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
        comb_panel = create_comb()
        settle()
        spacing = comb_panel.spacing
        comb = comb_panel.obj
        check("Imperial: the comb's spacing shown in inches", spacing.suffix() == " in" and abs(
            spacing.value() - comb.ToothSpacing.Value / 25.4) < 1e-4,
            (spacing.suffix(), spacing.value(), comb.ToothSpacing.Value))
        comb_panel.density.setCurrentText("Per length")
        spacing.setValue(0.5)
        settle()
        check("Imperial: half an inch typed is 12.7 mm", abs(comb.ToothSpacing.Value - 12.7)
              < 1e-9, comb.ToothSpacing.Value)
        task_button(QtGui.QDialogButtonBox.Cancel).click()
        panel.close()             # the segment panels' screenshots get the window's height
        settle()
    finally:
        if own:
            document.UnitSystem = document_schema
        FreeCAD.Units.setSchema(schema)


start(run, "gui-panels.json")
