# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI command: Fit LAC (with its task panel), and the fit's view provider, which draws the
deviation comb.  Importing this module registers the command."""
import os

import numpy as np
from pivy import coin

import FreeCAD
import FreeCADGui

from .commands import ICONS, QT_TRANSLATE_NOOP, made_through_console, tell, translate
from .requirements import available
from .tcubic_commands import SegmentViewProvider

ICON = os.path.join(ICONS, "AestheticFitLAC.svg")
COMB_NAME = "AestheticDeviationComb"
COMB_COLOUR = (0.91, 0.63, 0.0)     # amber: where the source leaves the fit
COMB_SHARE = 0.15                   # the longest tooth, of the fitted curve's length
COMB_TEETH = 120                    # at most: every k-th point beyond


def picked_source(selection):
    """(make_lac_fit's source as Python text, description) for a getSelectionEx() list: one
    edge, or one object (a one-edge object: its edge; a Points feature or a wire: its
    points).  ValueError saying what to pick otherwise."""
    if len(selection) != 1 or len(selection[0].SubElementNames) > 1:
        raise ValueError(translate("Aesthetic", "pick one edge (or one points object, or a "
                                   "wire of measured points)"))
    item = selection[0]
    obj = item.Object
    reference = f"FreeCAD.getDocument({obj.Document.Name!r}).getObject({obj.Name!r})"
    names = list(item.SubElementNames)
    if names and not names[0].startswith("Edge"):
        raise ValueError(translate("Aesthetic", "{} is not an edge: pick an edge").format(
            f"{obj.Label}.{names[0]}"))
    shape = getattr(obj, "Shape", None)
    if not names and shape is not None and not shape.isNull() and len(shape.Edges) == 1:
        names = ["Edge1"]
    if names:
        return f"({reference}, {names[0]!r})", f"{obj.Label}.{names[0]}"
    return reference, translate("Aesthetic", "the points of {}").format(obj.Label)


class CreateLACFit:
    def GetResources(self):
        return {"Pixmap": ICON, "Accel": "Y, F",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_FitLAC", "Fit LAC"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_FitLAC",
                    "The nearest log-aesthetic curve to the selected edge (or to measured "
                    "points: a Points object, a wire's vertices): its slope alpha, how far "
                    "the source is from it (a deviation comb), and Replace to put it in "
                    "place of the source")}

    def IsActive(self):
        return (FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()
                and bool(FreeCADGui.Selection.getSelection()))

    def Activated(self):
        create_fit()


def create_fit():
    """The LACFit of the selected edge or points (alpha fitted) and its task panel, or None."""
    title = translate("Aesthetic", "Fit LAC")
    if not available(title, "numpy", "scipy"):
        return None
    try:
        code, description = picked_source(FreeCADGui.Selection.getSelectionEx())
    except ValueError as error:
        tell(translate("Aesthetic", "{}: {}").format(title, error), warning=True)
        return None
    obj = made_through_console(title, f"make_lac_fit({code})", "LACFit")
    if obj is None:
        return None
    FreeCADGui.Selection.clearSelection()
    from .fit_panel import FitTaskPanel
    panel = FitTaskPanel(obj, translate("Aesthetic", "Source: {}").format(description))
    FreeCADGui.Control.showDialog(panel)
    return panel


def comb_lines(feet, points, length):
    """(vertices (m, 3), counts) of the deviation comb: a tooth from each foot towards its
    point, scaled so that the longest is COMB_SHARE of `length`, and the polyline through the
    teeth's tips; (empty, []) without deviation."""
    feet, points = np.asarray(feet, dtype=float), np.asarray(points, dtype=float)
    if len(feet) < 2:
        return np.zeros((0, 3)), []
    step = -(-len(feet) // COMB_TEETH)        # (ceil: at most COMB_TEETH, and the last)
    keep = np.unique(np.r_[np.arange(0, len(feet), step), len(feet) - 1])
    feet, offsets = feet[keep], points[keep] - feet[keep]
    longest = float(np.max(np.linalg.norm(offsets, axis=1)))
    if not longest > 0:
        return np.zeros((0, 3)), []
    tips = feet + offsets * (COMB_SHARE * length / longest)
    teeth = np.stack([feet, tips], axis=1).reshape(-1, 3)
    return np.vstack([teeth, tips]), [2] * len(feet) + [len(tips)]


class ViewProviderLACFit(SegmentViewProvider):
    """The fitted LAC as a segment's edge, and the deviation comb beside it (a Coin node of
    its own under the object's root, redrawn with its Feet and DataPoints)."""
    COLOUR, ICON, TITLE = "LACColour", ICON, QT_TRANSLATE_NOOP("Aesthetic", "LAC fit")

    def attach(self, vobj):
        super().attach(vobj)
        self.comb = coin.SoSeparator()
        self.comb.setName(COMB_NAME)
        style = coin.SoDrawStyle()
        style.lineWidth = 1.5
        material = coin.SoMaterial()
        material.diffuseColor = COMB_COLOUR
        self.coordinates = coin.SoCoordinate3()
        self.lines = coin.SoLineSet()
        for node in (style, material, self.coordinates, self.lines):
            self.comb.addChild(node)
        vobj.RootNode.addChild(self.comb)
        self.redraw_comb()

    def updateData(self, obj, prop):
        super().updateData(obj, prop)
        if prop in ("Feet", "DataPoints", "Shape"):
            self.redraw_comb()

    def redraw_comb(self):
        obj = getattr(self, "Object", None)
        if obj is None or not hasattr(self, "lines"):
            return
        feet, points = list(getattr(obj, "Feet", [])), list(getattr(obj, "DataPoints", []))
        length = obj.Shape.Length if not obj.Shape.isNull() else 0.0
        vertices, counts = (comb_lines(feet, points, length) if len(feet) == len(points)
                            else (np.zeros((0, 3)), []))
        self.coordinates.point.setNum(0)
        self.coordinates.point.setValues(0, len(vertices), vertices.tolist())
        self.lines.numVertices.setNum(0)
        self.lines.numVertices.setValues(0, len(counts), counts)

    def panel(self, obj):
        from .fit_panel import FitTaskPanel
        return FitTaskPanel(obj)


COMMANDS = {"Aesthetic_FitLAC": CreateLACFit()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
