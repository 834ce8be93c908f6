# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI command: Curvature comb.  Importing this module registers it."""
import os

import FreeCAD
import FreeCADGui

from . import preferences
from .commands import (ICONS, QT_TRANSLATE_NOOP, make_from_selection, skipped_text, tell,
                       translate)
from .requirements import available


def create_comb():
    """A comb on the selected edges, in one transaction, and its task panel; returns the
    panel (None, with a message, when the selection has no edges)."""
    title = translate("Aesthetic", "Curvature comb")
    if not available(title, "numpy", "scipy"):
        return None
    per_span, colouring = preferences.teeth_per_span(), preferences.colouring().lower()
    comb, problems = make_from_selection(
        title, lambda source: f"make_comb({source}, per_span={per_span}, "
                              f"colouring={colouring!r})")
    if comb is None:
        return None
    from .comb_panel import CombTaskPanel
    panel = CombTaskPanel(comb, opened_transaction=True)
    FreeCADGui.Control.showDialog(panel)
    tell(translate("Aesthetic", "Curvature comb: {}, {}").format(
        comb.Label, comb.Status or translate("Aesthetic", "{} teeth").format(comb.ToothCount))
         + skipped_text(problems), warning=bool(problems or comb.Status))
    return panel


class CreateCurvatureComb:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticComb.svg"),
                "Accel": "Y, C",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_CurvatureComb", "Curvature comb"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_CurvatureComb",
                    "A parametric curvature comb (teeth, envelope, markers at the "
                    "curvature extrema and inflections) on the selected edges, or on "
                    "all edges of the selected objects")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()

    def Activated(self):
        create_comb()


COMMANDS = {"Aesthetic_CurvatureComb": CreateCurvatureComb()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
