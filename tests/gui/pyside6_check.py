# SPDX-License-Identifier: LGPL-2.1-or-later
"""Every GUI module and panel under PySide6 (issue 11, item 2): what FreeCAD 1.1 and newer
builds run the workbench with.  Run by test_pyside6.py with a Python that has PySide6 (a venv
from PyPI) and FreeCAD's App libraries, never with FreeCAD's own GUI: FreeCADGui would load Qt 5
beside Qt 6.  So `PySide` is FreeCAD's shim rebuilt on PySide6 (QtGui with QtWidgets in it, as
FreeCAD's does), and `FreeCADGui` a stand-in with what the panels call; the document objects,
the geometry and matplotlib's Qt canvas are the real ones.

Prints one line per check and "PYSIDE6 CHECKS PASSED" at the end; exits 1 on a failure."""
import os
import sys
import traceback
import types

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def check(name, ok, detail=""):
    print(f"PySide6 check {'ok  ' if ok else 'FAIL'} {name}: {detail}", flush=True)
    if not ok:
        failures.append(name)


def install_shims():
    import PySide6
    from PySide6 import QtCore, QtGui, QtWidgets
    shim = types.ModuleType("PySide")
    gui = types.ModuleType("PySide.QtGui")

    def from_gui_or_widgets(name):     # PySide6 makes its classes on first use: no vars()
        for module in (QtGui, QtWidgets):
            if hasattr(module, name):
                return getattr(module, name)
        raise AttributeError(f"PySide.QtGui (PySide6) has no {name}")
    gui.__getattr__ = from_gui_or_widgets
    shim.QtCore, shim.QtGui, shim.__version__ = QtCore, gui, PySide6.__version__
    sys.modules.update({"PySide": shim, "PySide.QtCore": QtCore, "PySide.QtGui": gui})

    class Control:                    # the task dialog: shown and closed, nothing else
        dialog = None

        @classmethod
        def showDialog(cls, panel):
            cls.dialog = panel

        @classmethod
        def activeDialog(cls):
            return cls.dialog is not None

        @classmethod
        def closeDialog(cls):
            cls.dialog = None

    class GuiDocument:                # no view providers, never in edit mode
        getObject = staticmethod(lambda name: None)
        getInEdit = staticmethod(lambda: None)

    class Selection:                  # nothing selected; observers kept, never called
        addObserver = removeObserver = staticmethod(lambda observer: None)
        clearSelection = staticmethod(lambda *args: None)
        addSelection = staticmethod(lambda *args: None)
        getSelectionEx = staticmethod(lambda *args: [])

    window = QtWidgets.QMainWindow()
    stand_in = types.ModuleType("FreeCADGui")
    stand_in.Selection = Selection
    stand_in.Control = Control
    stand_in.getMainWindow = lambda: window
    stand_in.updateGui = lambda: QtWidgets.QApplication.processEvents()
    stand_in.addCommand = lambda name, command: None
    stand_in.runCommand = lambda name, *args: None
    stand_in.doCommand = lambda text: exec(text, {})
    stand_in.addModule = lambda name: None
    stand_in.ActiveDocument = None
    stand_in.getDocument = lambda name: GuiDocument()
    sys.modules["FreeCADGui"] = stand_in
    return window


def settle():
    from PySide6 import QtWidgets
    import time
    end = time.time() + 0.3
    while time.time() < end:
        QtWidgets.QApplication.processEvents()
        time.sleep(0.01)


def run():
    from PySide6 import QtWidgets
    application = QtWidgets.QApplication([])
    # An exception in a slot does not propagate out of Qt: PySide6 hands it to excepthook.
    sys.excepthook = lambda kind, value, trace: check(
        "no exception in a slot", False, "".join(traceback.format_exception(kind, value,
                                                                            trace))[-1500:])
    window = install_shims()
    import FreeCAD
    import Part
    sys.path.insert(0, REPO)          # after FreeCAD: it puts the user Mod folder first
    import freecad_aesthetic as fa
    from PySide import QtGui
    check("the shim is PySide6", "PySide6" in QtGui.QWidget.__module__, QtGui.QWidget.__module__)

    import importlib
    modules = sorted(name[:-3] for name in os.listdir(os.path.join(REPO, "freecad_aesthetic",
                                                                    "gui"))
                     if name.endswith(".py") and name != "__init__.py")
    imported = []
    for name in modules:
        try:
            importlib.import_module(f"freecad_aesthetic.gui.{name}")
            imported.append(name)
        except Exception:
            check(f"import gui.{name}", False, traceback.format_exc(limit=3))
    check("every gui module imports", imported == modules, sorted(set(modules) - set(imported)))

    from freecad_aesthetic.gui import (blend_panel, comb_panel, continuity_panel, fairing_panel,
                                       fit_panel, lac_panel, panel, tcubic_panel)
    document = FreeCAD.newDocument("PySide6")
    curve = Part.BSplineCurve()
    curve.interpolate([FreeCAD.Vector(x, y, 0) for x, y in
                       ((0, 0), (15, 8), (32, 4), (45, -6), (62, -1), (80, 10))])
    source = document.addObject("Part::Feature", "Wavy")
    source.Shape = curve.toShape()
    document.recompute()
    V = FreeCAD.Vector
    objects = {"comb": fa.make_comb(source),
               "tcubic": fa.make_tcubic_segment(V(0, 0, 0), V(10, 0, 0),
                                                start_tangent=V(1, 1, 0),
                                                end_tangent=V(1, -0.3, 0)),
               "lac": fa.make_lac_segment(V(0, 0, 0), V(10, 0, 0), start_tangent=V(1, 0.6, 0),
                                          end_tangent=V(1, -0.3, 0), alpha=-1)}
    objects["continuity"] = fa.make_continuity_check([source, objects["lac"]])
    objects["blend"] = fa.make_blend(V(0, 0, 0), V(10, 10, 0), start_tangent=V(1, 0, 0),
                                     end_tangent=V(0, 1, 0), start_curvature=0.125,
                                     end_curvature=0.2, alpha=0.5)
    objects["fit"] = fa.make_lac_fit((source, "Edge1"))
    objects["fairing"] = fa.make_faired_curve((source, "Edge1"), 0.05)
    panels = {"comb": lambda: comb_panel.CombTaskPanel(objects["comb"]),
              "tcubic": lambda: tcubic_panel.TCubicTaskPanel(objects["tcubic"], "ends"),
              "lac": lambda: lac_panel.LACTaskPanel(objects["lac"], "ends"),
              "continuity": lambda: continuity_panel.ContinuityTaskPanel(
                  objects["continuity"]),
              "blend": lambda: blend_panel.BlendTaskPanel(objects["blend"], "ends"),
              "fit": lambda: fit_panel.FitTaskPanel(objects["fit"], "source"),
              "fairing": lambda: fairing_panel.FairingTaskPanel(objects["fairing"], "source")}
    standard = QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel
    for name, make in panels.items():
        try:
            task = make()
            task.form.show()
            settle()
            buttons = task.getStandardButtons()
            check(f"{name} panel: OK | Cancel buttons", buttons == standard, buttons)
            for slider in task.form.findChildren(QtGui.QSlider):   # every slider moved
                slider.setValue((slider.minimum() + 3 * slider.maximum()) // 4)
            for box in task.form.findChildren(QtGui.QCheckBox):
                box.toggle()
            for combo in task.form.findChildren(QtGui.QComboBox):
                combo.setCurrentIndex(combo.count() - 1)
            for box in task.form.findChildren(QtGui.QDoubleSpinBox):
                box.setValue(box.value() * 2)
            for table in task.form.findChildren(QtGui.QTableWidget):
                table.selectAll()
            settle()
            task.reject()
            settle()
            check(f"{name} panel: built, driven and cancelled", True)
        except Exception:
            check(f"{name} panel: built, driven and cancelled", False,
                  traceback.format_exc(limit=4))
    try:
        shown = panel.show_analysis([fa.analyze(source.Shape.Edge1)])
        settle()
        check("analysis panel with its plots", len(shown.figure.axes) >= 3
              and "Curvature analysis" in shown.summary.toPlainText(), len(shown.figure.axes))
        shown.show_reports([fa.analyze(source.Shape.Edge1, f"Wavy.Edge{k}") for k in range(12)])
        shown.edge_list.item(3).setSelected(True)
        settle()
        check("analysis panel: many edges listed and picked", shown.edge_list.count() == 12)
    except Exception:
        check("analysis panel with its plots", False, traceback.format_exc(limit=4))
    window.close()
    application.processEvents()


if __name__ == "__main__":
    try:
        run()
    except Exception:
        check("the check ran", False, traceback.format_exc())
    if not failures:
        print("PYSIDE6 CHECKS PASSED", flush=True)
    sys.stdout.flush()
    os._exit(1 if failures else 0)
