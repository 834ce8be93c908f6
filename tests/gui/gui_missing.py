# SPDX-License-Identifier: LGPL-2.1-or-later
"""The workbench in FreeCAD's real GUI without one of its Python packages ($FA_BLOCK_MODULES:
matplotlib or scipy), run inside FreeCAD by test_gui_missing.py.  The package is made
unimportable here, before the workbench is first activated (which imports its commands), and
dropped from sys.modules (FreeCAD's own start-up may have imported it; FreeCAD's GUI clears
PYTHONPATH, so no sitecustomize can do this earlier).

It must load and register every command with no dialog; a command that needs the missing
package says so in one Report-view line naming it and how to install it, and the others work:
without matplotlib, Analyze still paints the edge and a comb is made; without scipy nothing
is analysed and nothing half made.  Writes a JSON result ($FA_GUI_RESULT) and ends FreeCAD.
"""
import os
import sys

import FreeCAD
import FreeCADGui
from PySide import QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (check, close_start_page, report_text, select, settle, start, window,
                         wavy_bspline)

BLOCKED = os.environ.get("FA_BLOCK_MODULES", "")


class _Blocker:
    @staticmethod
    def find_spec(name, path=None, target=None):
        if name.split(".")[0] == BLOCKED:
            raise ModuleNotFoundError(f"No module named {name!r} (blocked by the test)",
                                      name=name)
        return None


sys.meta_path.insert(0, _Blocker())
for _name in [m for m in sys.modules if m.split(".")[0] in (BLOCKED, "freecad_aesthetic")]:
    del sys.modules[_name]
COMMANDS = ("Aesthetic_AnalyzeCurvature", "Aesthetic_ClearAnalysis", "Aesthetic_CurvatureComb",
            "Aesthetic_TCubicSegment", "Aesthetic_TCubicMaps", "Aesthetic_LACSegment",
            "Aesthetic_Blend", "Aesthetic_FitLAC", "Aesthetic_FairCurve")


def said(before, package):
    """The Report view's new text names the package and how to install it, once per line."""
    text = report_text()[len(before):]
    return f"needs the Python package {package}" in text and "pip install" in text


def run():
    try:
        __import__(BLOCKED)
        blocked = False
    except ImportError:
        blocked = True
    check(f"{BLOCKED} is blocked", blocked and BLOCKED in ("matplotlib", "scipy"), BLOCKED)
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    check("workbench active", FreeCADGui.activeWorkbench().name() == "AestheticWorkbench",
          FreeCADGui.activeWorkbench().name())
    missing = set(COMMANDS) - set(FreeCADGui.listCommands())
    check("every command registered", not missing, sorted(missing))
    check("no dialog", QtGui.QApplication.activeModalWidget() is None)
    close_start_page()

    document = FreeCAD.newDocument("Missing")
    wavy = document.addObject("Part::Feature", "Wavy")
    wavy.Shape = wavy_bspline().toShape()
    document.recompute()
    from freecad_aesthetic.gui import overlay
    select(document, wavy, "Edge1")
    before = report_text()
    FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature")
    settle(0.5)
    panel = window().findChild(QtGui.QDockWidget, "AestheticAnalysisPanel")
    if BLOCKED == "matplotlib":
        check("analyze: the edge is painted, no plot panel, one line about matplotlib",
              overlay.shown() and (panel is None or not panel.isVisible())
              and said(before, "matplotlib"), report_text()[len(before):][-600:])
    else:
        check("analyze: nothing drawn, one line about scipy",
              not overlay.shown() and said(before, "scipy"), report_text()[len(before):][-600:])
    FreeCADGui.runCommand("Aesthetic_ClearAnalysis")

    select(document, wavy, "Edge1")
    before = report_text()
    FreeCADGui.runCommand("Aesthetic_CurvatureComb")
    settle(0.5)
    combs = [o for o in document.Objects if o.Name.startswith("CurvatureComb")]
    if BLOCKED == "matplotlib":
        check("comb: made and valid without matplotlib", len(combs) == 1
              and combs[0].isValid() and combs[0].ToothCount > 20,
              [(o.Name, o.isValid()) for o in combs])
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
    else:
        check("comb: none made, one line about scipy", not combs and said(before, "scipy"),
              report_text()[len(before):][-600:])

    select(document, wavy, "Edge1")
    before = report_text()
    FreeCADGui.runCommand("Aesthetic_FitLAC")
    settle(0.5)
    fits = [o for o in document.Objects if o.Name.startswith("LACFit")]
    if BLOCKED == "matplotlib":
        check("fit: made and valid without matplotlib, its panel open", len(fits) == 1
              and fits[0].isValid() and fits[0].Feasible and FreeCADGui.Control.activeDialog(),
              [(o.Name, o.Status) for o in fits])
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
    else:
        check("fit: none made, one line about scipy", not fits and said(before, "scipy"),
              report_text()[len(before):][-600:])

    select(document, wavy, "Edge1")
    before = report_text()
    FreeCADGui.runCommand("Aesthetic_FairCurve")
    settle(0.5)
    faired = [o for o in document.Objects if o.Name.startswith("FairedCurve")]
    if BLOCKED == "matplotlib":
        check("fairing: made and valid without matplotlib, its panel open", len(faired) == 1
              and faired[0].isValid() and FreeCADGui.Control.activeDialog(),
              [(o.Name, o.Status) for o in faired])
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
    else:
        check("fairing: none made, one line about scipy", not faired
              and said(before, "scipy"), report_text()[len(before):][-600:])

    before = report_text()
    FreeCADGui.runCommand("Aesthetic_TCubicMaps")
    settle(0.3)
    maps = window().findChild(QtGui.QDockWidget, "AestheticTCubicMaps")
    check(f"T-cubic maps: not shown, one line about {BLOCKED}",
          (maps is None or not maps.isVisible()) and said(before, BLOCKED),
          report_text()[len(before):][-600:])
    check("still no dialog", QtGui.QApplication.activeModalWidget() is None)
    check("no traceback", "Traceback" not in report_text(), report_text()[-1500:])


start(run, f"gui-missing-{BLOCKED or 'none'}.json")
