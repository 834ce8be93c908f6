# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI command: Check continuity.  Importing this module registers it."""
import os

import FreeCAD
import FreeCADGui

from . import preferences
from .commands import (ICONS, QT_TRANSLATE_NOOP, make_from_selection, skipped_text, tell,
                       translate)
from .requirements import available


def create_continuity_check():
    """A ContinuityCheck on the selected edges (the preferences' tolerances), in one
    transaction, and its task panel; returns the panel (None, with a message, when the
    selection has no edges)."""
    title = translate("Aesthetic", "Check continuity")
    if not available(title, "numpy", "scipy"):
        return None
    tolerances = preferences.join_tolerances()
    check, problems = make_from_selection(
        title, lambda source: f"make_continuity_check({source}, tolerances={tolerances!r})")
    if check is None:
        return None
    from .continuity_panel import ContinuityTaskPanel, summary_text
    panel = ContinuityTaskPanel(check, opened_transaction=True)
    FreeCADGui.Control.showDialog(panel)
    tell(translate("Aesthetic", "Check continuity: {}, {}").format(
        check.Label, check.Status or summary_text(list(check.JoinClasses)))
         + skipped_text(problems), warning=bool(problems or check.Status))
    return panel


class CheckContinuity:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticContinuity.svg"),
                "Accel": "Y, J",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_CheckContinuity", "Check continuity"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_CheckContinuity",
                    "The continuity (gap, G0, G1, G2, G3) at every join of the selected "
                    "edges or objects, as a check that follows them: a coloured mark at each "
                    "join and a table of gaps, angles and curvature jumps")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()

    def Activated(self):
        create_continuity_check()


COMMANDS = {"Aesthetic_CheckContinuity": CheckContinuity()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
