# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI command: Fair curve (with its task panel), and the faired curve's view provider, which
draws the curvature combs of the faired curve and, in grey, of its source.  Importing this
module registers the command."""
import os

import numpy as np
from pivy import coin

import FreeCAD
import FreeCADGui

from .commands import ICONS, QT_TRANSLATE_NOOP, made_through_console, tell, translate
from .requirements import available
from .fit_commands import picked_source
from .tcubic_commands import SegmentViewProvider

ICON = os.path.join(ICONS, "AestheticFairCurve.svg")
COMBS_NAME = "AestheticFairingCombs"
SOURCE_COMB_COLOUR = (0.6, 0.6, 0.6)
FAIRED_COMB_COLOUR = (0.23, 0.44, 0.78)
COMB_TEETH_PER_SPAN = 12


def picked_edge(selection):
    """(make_faired_curve's source as Python text, description, the edge) for a
    getSelectionEx() list: one edge (or a one-edge object).  ValueError saying what to pick
    otherwise."""
    code, description = picked_source(selection)
    if not code.startswith("("):          # an object of points, or of several edges
        raise ValueError(translate("Aesthetic", "pick one edge"))
    item = selection[0]
    return code, description, item.Object.Shape.getElement(description.split(".")[-1])


class CreateFairedCurve:
    def GetResources(self):
        return {"Pixmap": ICON, "Accel": "Y, R",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_FairCurve", "Fair curve"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_FairCurve",
                    "Fair the selected edge within a tolerance: fewer curvature extrema (only "
                    "the significant ones, or as many as asked), straighter LCG pieces, the "
                    "ends kept G0, G1 or G2; Replace puts it in place of the source")}

    def IsActive(self):
        return (FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()
                and bool(FreeCADGui.Selection.getSelection()))

    def Activated(self):
        create_faired_curve()


def create_faired_curve():
    """The FairedCurve of the selected edge (tolerance 1e-3 of its length, the significant
    extrema kept) and its task panel, or None."""
    title = translate("Aesthetic", "Fair curve")
    if not available(title, "numpy", "scipy"):
        return None
    selection = FreeCADGui.Selection.getSelectionEx()
    try:
        code, description, edge = picked_edge(selection)
    except ValueError as error:
        tell(translate("Aesthetic", "{}: {}").format(title, error), warning=True)
        return None
    tolerance = float(f"{max(1e-3 * edge.Length, 1e-4):.1g}")   # round, >= the box's least
    faired = made_through_console(title, f"make_faired_curve({code}, {tolerance!r})",
                                  "FairedCurve")
    if faired is None:
        return None
    FreeCADGui.Selection.clearSelection()
    from .fairing_panel import FairingTaskPanel
    panel = FairingTaskPanel(faired, translate("Aesthetic", "Source: {}").format(description))
    FreeCADGui.Control.showDialog(panel)
    return panel


def comb_lines(result, teeth_per_span=COMB_TEETH_PER_SPAN):
    """{"source": (vertices, counts), "faired": ...}: the teeth of both curvature combs at one
    scale (the tallest tooth of either a fifth of the curves' size) and the polyline through
    each comb's tips; None without a result."""
    if result is None:
        return None
    from ..core.comb import CombCurve, auto_scale, comb_size    # (scipy: not at start-up)
    reports = {"source": result.report_before, "faired": result.report_after}
    size = comb_size([r.field.curve for r in reports.values()])
    combs = {key: CombCurve(r.field, size, per_span=teeth_per_span) for key, r in
             reports.items()}
    scale = auto_scale(list(combs.values()), size)
    lines = {}
    for key, comb in combs.items():
        stands = np.isfinite(comb.heights)
        roots = comb.points[stands]
        tips = roots + comb.normals[stands] * (comb.heights[stands] * scale)[:, None]
        teeth = np.stack([roots, tips], axis=1).reshape(-1, 3)
        lines[key] = (np.vstack([teeth, tips]), [2] * len(roots) + [len(tips)])
    return lines


class ViewProviderFairedCurve(SegmentViewProvider):
    """The faired curve as a segment's edge, and the curvature combs of it and of its source
    (grey) beside it: Coin nodes of their own under the object's root, redrawn with its
    Shape."""
    COLOUR, ICON, TITLE = "LACColour", ICON, QT_TRANSLATE_NOOP("Aesthetic", "faired curve")

    def attach(self, vobj):
        super().attach(vobj)
        self.combs = coin.SoSeparator()
        self.combs.setName(COMBS_NAME)
        self.parts = {}
        for key, colour in (("source", SOURCE_COMB_COLOUR), ("faired", FAIRED_COMB_COLOUR)):
            group = coin.SoSeparator()
            style = coin.SoDrawStyle()
            style.lineWidth = 1.0
            material = coin.SoMaterial()
            material.diffuseColor = colour
            coordinates = coin.SoCoordinate3()
            lines = coin.SoLineSet()
            for node in (style, material, coordinates, lines):
                group.addChild(node)
            self.combs.addChild(group)
            self.parts[key] = (coordinates, lines)
        vobj.RootNode.addChild(self.combs)
        self.redraw_combs()

    def updateData(self, obj, prop):
        super().updateData(obj, prop)
        if prop == "Shape":
            self.redraw_combs()

    def redraw_combs(self):
        obj = getattr(self, "Object", None)
        if obj is None or not hasattr(self, "parts"):
            return
        lines = comb_lines(getattr(obj.Proxy, "result", None)) if obj.Feasible else None
        for key, (coordinates, line_set) in self.parts.items():
            vertices, counts = lines[key] if lines else (np.zeros((0, 3)), [])
            coordinates.point.setNum(0)
            coordinates.point.setValues(0, len(vertices), vertices.tolist())
            line_set.numVertices.setNum(0)
            line_set.numVertices.setValues(0, len(counts), counts)

    def panel(self, obj):
        from .fairing_panel import FairingTaskPanel
        return FairingTaskPanel(obj)


COMMANDS = {"Aesthetic_FairCurve": CreateFairedCurve()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
