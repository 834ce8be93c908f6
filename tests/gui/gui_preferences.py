# SPDX-License-Identifier: LGPL-2.1-or-later
"""The preferences page (issue 11, item 12) in FreeCAD's real GUI: it is in Edit >
Preferences, its widgets store the entries freecad_aesthetic.gui.preferences reads, with the
same defaults, and the commands make what the entries say.  Run inside FreeCAD, not by pytest:

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_preferences.py

Writes a JSON result ($FA_GUI_RESULT, default test-output/gui-preferences.json) and ends
FreeCAD with os._exit(0 if every check passed else 1).
"""
import os
import sys

import FreeCAD
import FreeCADGui
from pivy import coin
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (REPO, check, children, close_start_page, named, pick_facing_ends,
                         scene, settle, start, task_button)

UI = os.path.join(REPO, "resources", "ui", "preferences.ui")


def entry(widget, name):
    value = widget.property(name)
    return bytes(value).decode() if isinstance(value, (bytes, QtCore.QByteArray)) else value


def page_entries(page):
    """{prefEntry: widget} of the page's preference widgets."""
    return {entry(w, "prefEntry"): w for w in page.findChildren(QtGui.QWidget)
            if entry(w, "prefEntry")}


def widget_value(widget):
    if isinstance(widget, QtGui.QComboBox):
        return widget.currentIndex()
    if isinstance(widget, QtGui.QCheckBox):
        return widget.isChecked()
    if isinstance(widget, (QtGui.QSpinBox, QtGui.QDoubleSpinBox)):
        return widget.value()
    colour = widget.property("color")        # Gui::PrefColorButton (a QPushButton here)
    return (colour.red(), colour.green(), colour.blue())


def preferences_dialog_groups():
    """The group names of Edit > Preferences' list, read from the (modal) dialog by a timer
    that then closes it."""
    found = []

    def inspect():
        dialog = QtGui.QApplication.activeModalWidget()
        if dialog is None:
            QtCore.QTimer.singleShot(200, inspect)
            return
        try:
            for view in dialog.findChildren(QtGui.QListWidget):
                found.extend(view.item(i).text() for i in range(view.count()))
            for view in dialog.findChildren(QtGui.QTreeWidget):   # newer FreeCAD: a tree
                found.extend(view.topLevelItem(i).text(0)
                             for i in range(view.topLevelItemCount()))
            for view in dialog.findChildren(QtGui.QTreeView):     # or a model's view
                model = view.model()
                if model is not None and not isinstance(view, QtGui.QTreeWidget):
                    found.extend(model.index(i, 0).data() for i in range(model.rowCount()))
        finally:
            dialog.reject()      # never left open: a modal dialog would block FreeCAD
    QtCore.QTimer.singleShot(500, inspect)
    FreeCADGui.runCommand("Std_DlgPreferences")
    settle()
    return found


def run():
    from freecad_aesthetic.gui import preferences
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    close_start_page()
    settle()
    groups = preferences_dialog_groups()
    check("Edit > Preferences has the Aesthetic Curves page", "Aesthetic Curves" in groups,
          groups)

    page = FreeCADGui.PySideUic.loadUi(UI)
    entries = page_entries(page)
    check("the page stores exactly the entries the commands read",
          set(entries) == set(preferences.DEFAULTS), sorted(entries))
    check("under the workbench's parameter group",
          all(preferences.PARAMETERS.endswith(entry(w, "prefPath")) for w in entries.values()),
          {n: entry(w, "prefPath") for n, w in entries.items()})
    expected = {name: (tuple(int(round(255 * c)) for c in value) if isinstance(value, tuple)
                       else value) for name, value in preferences.DEFAULTS.items()}
    shown = {name: widget_value(w) for name, w in entries.items()}
    check("the page shows the same defaults", shown == expected, (shown, expected))

    # What the page would store, and the commands follow it.
    group = FreeCAD.ParamGet(preferences.PARAMETERS)
    group.SetInt("TeethPerSpan", 7)
    group.SetInt("Colouring", 1)                       # Trend
    group.SetInt("MarkerSize", 0)                      # 5 px
    group.SetUnsigned("LACColour", 0xFF000000)         # red
    group.SetUnsigned("TCubicColour", 0x00FF0000)      # green
    group.SetFloat("LACAlpha", 0.5)
    group.SetBool("TCubicAuto", False)
    document, wavy, into, out = scene("Preferences")

    from freecad_aesthetic.gui.comb_commands import create_comb
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(document.Name, wavy.Name, "Edge1")
    create_comb()
    settle()
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()
    combs = [o for o in document.Objects
             if getattr(getattr(o, "Proxy", None), "Type", "") == "CurvatureComb"]
    comb = combs[0] if combs else None
    check("comb: teeth per span and colouring from the preferences", comb is not None
          and comb.TeethPerSpan == 7 and comb.Colouring == "Trend",
          (comb.TeethPerSpan, comb.Colouring) if comb else None)
    marks = [c for c in children(named(_comb_markers(comb), "max")[0])
             if isinstance(c, coin.SoMarkerSet)] if comb else []
    check("marks of the preferences' size", marks and marks[0].markerIndex[0]
          == coin.SoMarkerSet.CIRCLE_FILLED_5_5, marks[0].markerIndex[0] if marks else None)

    made = {}
    for name, command in (("tcubic", "Aesthetic_TCubicSegment"), ("lac", "Aesthetic_LACSegment")):
        pick_facing_ends(document, into, out)
        FreeCADGui.runCommand(command)
        settle()
        made[name] = document.ActiveObject
        task_button(QtGui.QDialogButtonBox.Ok).click()
        settle()
    lac, tcubic = made["lac"], made["tcubic"]
    check("LAC segment: alpha and colour from the preferences", lac.Alpha == 0.5
          and tuple(lac.ViewObject.LineColor)[:3] == (1.0, 0.0, 0.0),
          (lac.Alpha, lac.ViewObject.LineColor))
    check("T-cubic segment: manual mode and colour from the preferences", not tcubic.Auto
          and tuple(tcubic.ViewObject.LineColor)[:3] == (0.0, 1.0, 0.0),
          (tcubic.Auto, tcubic.ViewObject.LineColor))

    group.SetFloat("JoinPositionTolerance", 0.02)
    group.SetFloat("JoinAngleTolerance", 2.5)
    group.SetFloat("JoinCurvatureTolerance", 1.0)
    group.SetFloat("JoinSlopeTolerance", -1.0)         # not positive: the default
    FreeCADGui.Selection.clearSelection()
    for obj in (into, out, wavy):
        FreeCADGui.Selection.addSelection(document.Name, obj.Name)
    FreeCADGui.runCommand("Aesthetic_CheckContinuity")
    settle()
    made = document.ActiveObject
    task_button(QtGui.QDialogButtonBox.Ok).click()
    settle()
    got = (made.PositionTolerance.Value, made.AngleTolerance.Value, made.CurvatureTolerance,
           made.SlopeTolerance)
    check("continuity check: tolerances from the preferences (a bad one: the default)",
          getattr(getattr(made, "Proxy", None), "Type", "") == "ContinuityCheck"
          and all(abs(a - b) < 1e-12 for a, b in zip(got, (0.02, 2.5, 1.0, 5.0))), got)
    group.Clear()
    check("no modal dialog left", QtGui.QApplication.activeModalWidget() is None)


def _comb_markers(comb):
    from freecad_aesthetic.gui.comb_viewprovider import COMB_NODE
    search = coin.SoSearchAction()
    search.setName(COMB_NODE)
    search.apply(comb.ViewObject.RootNode)
    node = search.getPath().getTail()
    return named(node, "markers")[0]


start(run, "gui-preferences.json")
