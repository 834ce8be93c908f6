"""GUI command: LAC segment (with its task panel), and the segment's view provider.
Importing this module registers the command."""
import os

import FreeCAD
import FreeCADGui

from .commands import ICONS, tell
from .panel_viewprovider import PanelViewProvider
from .tcubic_commands import segment_between_picked_ends

SEGMENT_COLOUR = (0.15, 0.65, 0.3)    # apart from the black edges and the blue T-cubic
SEGMENT_WIDTH = 3.0
ICON = os.path.join(ICONS, "AestheticLAC.svg")
START_ALPHA = -1.0     # the clothoid: the curve designers know; the panel's slider takes over


class CreateLACSegment:
    def GetResources(self):
        return {"Pixmap": ICON, "MenuText": "LAC segment",
                "ToolTip": "A G1 log-aesthetic curve (a straight logarithmic curvature graph of "
                           "slope alpha: clothoid, Nielsen's spiral, logarithmic spiral, ...) "
                           "between two selected edge ends: pick two vertices, or two edges "
                           "(their nearest ends)"}

    def IsActive(self):
        return (FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()
                and bool(FreeCADGui.Selection.getSelection()))

    def Activated(self):
        create_segment()


def create_segment():
    """The LAC segment between the selected ends, starting at START_ALPHA, and its task
    panel, or None."""
    from .lac_panel import LACTaskPanel
    return segment_between_picked_ends(
        "LAC segment", "LACSegment", LACTaskPanel,
        lambda start, end: f"freecad_aesthetic.make_lac_segment({start}, {end}, "
                           f"alpha={START_ALPHA!r})")


class ViewProviderLACSegment(PanelViewProvider):
    """Shows the segment's edge, its icon in the tree, and the task panel on double click
    (every change made there one undo step)."""

    def __init__(self, vobj):
        vobj.Proxy = self
        vobj.LineColor = SEGMENT_COLOUR
        vobj.LineWidth = SEGMENT_WIDTH

    def attach(self, vobj):
        self.Object = vobj.Object

    def getIcon(self):
        return ICON

    def getDefaultDisplayMode(self):
        return "Flat Lines"

    def open_panel(self, vobj):
        from .lac_panel import LACTaskPanel
        if FreeCADGui.Control.activeDialog():
            tell("LAC segment: close the open task panel first.", warning=True)
            return False
        panel = LACTaskPanel(vobj.Object)    # before the transaction: it may not open
        vobj.Object.Document.openTransaction("Edit LAC segment")
        FreeCADGui.Control.showDialog(panel)
        return True


COMMANDS = {"Aesthetic_LACSegment": CreateLACSegment()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
