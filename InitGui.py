# SPDX-License-Identifier: LGPL-2.1-or-later
"""FreeCAD GUI entry point: the Aesthetic Curves workbench, nothing more.

FreeCAD runs this file in a namespace of its own: names defined here are not visible inside the
methods below, so each method imports what it needs.
"""
import FreeCADGui


class AestheticWorkbench(FreeCADGui.Workbench):
    MenuText = "Aesthetic Curves"
    ToolTip = ("Curvature analysis for styling curves: extrema, inflections, monotone pieces, "
               "the logarithmic curvature graph and its slope alpha")

    def __init__(self):
        import importlib.util
        import os
        # find_spec locates the package without importing it (numpy, scipy) at start-up.
        package = os.path.dirname(importlib.util.find_spec("freecad_aesthetic").origin)
        self.__class__.Icon = os.path.join(os.path.dirname(package), "resources", "icons",
                                           "AestheticWorkbench.svg")

    def Initialize(self):
        from freecad_aesthetic.gui import (blend_commands, comb_commands, commands,
                                           continuity_commands, fairing_commands,
                                           fit_commands, lac_commands, tcubic_commands)
        names = [*commands.COMMANDS, *comb_commands.COMMANDS,
                 *continuity_commands.COMMANDS, *tcubic_commands.COMMANDS,
                 *lac_commands.COMMANDS, *blend_commands.COMMANDS,
                 *fit_commands.COMMANDS, *fairing_commands.COMMANDS]
        from FreeCAD import Qt       # FreeCAD translates these names in context "Workbench"
        self.appendToolbar(Qt.QT_TRANSLATE_NOOP("Workbench", "Aesthetic analysis"), names)
        self.appendMenu(Qt.QT_TRANSLATE_NOOP("Workbench", "&Aesthetic"), names)

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(AestheticWorkbench)


def _add_preferences_and_translations():
    """Edit > Preferences > Aesthetic Curves (the page's widgets read and write their
    parameters themselves: freecad_aesthetic/gui/preferences.py says which), and the
    translations/ folder, where FreeCAD looks for AestheticCurves_<language>.qm."""
    import importlib.util
    import os
    import FreeCADGui
    package = os.path.dirname(importlib.util.find_spec("freecad_aesthetic").origin)
    root = os.path.dirname(package)
    FreeCADGui.addPreferencePage(os.path.join(root, "resources", "ui", "preferences.ui"),
                                 "Aesthetic Curves")
    FreeCADGui.addLanguagePath(os.path.join(root, "translations"))
    FreeCADGui.updateLocale()


_add_preferences_and_translations()
