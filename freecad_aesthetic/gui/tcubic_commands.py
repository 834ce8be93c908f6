# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI commands: T-cubic segment (with its task panel) and T-cubic maps, and the segment's
view provider.  Importing this module registers the commands."""
import os

import FreeCAD
import FreeCADGui

from . import preferences
from .commands import ICONS, QT_TRANSLATE_NOOP, tell, translate
from .panel_viewprovider import PanelViewProvider
from .requirements import available

ENDS_TOLERANCE = 1e-7    # a picked vertex is an edge's end if this close (relative to the edge)


def edge_ends(edge):
    """The points at the edge's First and Last parameter."""
    return {"First": edge.valueAt(edge.FirstParameter), "Last": edge.valueAt(edge.LastParameter)}


def _vertex_end(obj, subname):
    """(obj, "EdgeN", which) for a vertex of obj's shape that ends one of its edges."""
    point = obj.Shape.getElement(subname).Point
    for index, edge in enumerate(obj.Shape.Edges, 1):
        if edge.Degenerated:
            continue
        size = max(edge.BoundBox.DiagonalLength, 1e-12)
        for which, end in edge_ends(edge).items():
            if (end - point).Length <= ENDS_TOLERANCE * size:
                return obj, f"Edge{index}", which
    raise ValueError(f"{obj.Label}.{subname} ends no edge of {obj.Label}")


def picked_ends(selection):
    """The two ends a selection gives: [(object, "EdgeN", "First" | "Last")] * 2, in
    selection order (the first starts the segment).

    A picked vertex is that end of an edge having it (the first such edge); a picked edge
    takes the end nearest the other pick (for two edges: the closest pair of ends that are
    apart).  Raises ValueError saying what to pick."""
    picks = [(item.Object, name) for item in selection for name in item.SubElementNames]
    if len(picks) != 2 or not all(n.startswith(("Vertex", "Edge")) for _, n in picks):
        raise ValueError("select two vertices at the ends of edges, or two edges, in the 3D "
                         f"view (got {len(picks)} sub-element(s): "
                         f"{', '.join(o.Label + '.' + n for o, n in picks) or 'none'})")
    choices = []
    for obj, name in picks:
        if name.startswith("Vertex"):
            choices.append([_vertex_end(obj, name)])
        else:
            choices.append([(obj, name, which) for which in ("First", "Last")])

    from ..fc.adapter import container_placement

    def point(end):     # global: the two picks may sit in different containers
        obj, name, which = end
        return container_placement(obj).multVec(edge_ends(obj.Shape.getElement(name))[which])
    pairs = [(first, second) for first in choices[0] for second in choices[1]]
    apart = [pair for pair in pairs if (point(pair[0]) - point(pair[1])).Length > 0]
    if not apart:
        raise ValueError("the two picks are at the same point: a segment needs a gap")
    return list(min(apart, key=lambda pair: (point(pair[0]) - point(pair[1])).Length))


def _code(end):
    obj, name, which = end
    return (f"(App.getDocument({obj.Document.Name!r}).getObject({obj.Name!r}), {name!r}, "
            f"{which!r})")


def _describe(end):
    obj, name, which = end
    return f"{obj.Label}.{name} ({which.lower()} end)"


class CreateTCubicSegment:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticTCubic.svg"),
                "Accel": "Y, T",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_TCubicSegment", "T-cubic segment"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_TCubicSegment",
                    "A G1 blend with monotone curvature (an affine Tschirnhausen cubic, "
                    "an exact cubic B-spline) between two selected edge ends: pick two "
                    "vertices, or two edges (their nearest ends)")}

    def IsActive(self):
        return (FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()
                and bool(FreeCADGui.Selection.getSelection()))

    def Activated(self):
        create_segment()


def create_segment():
    """The T-cubic segment between the selected ends (Auto first: the straightest segment;
    moving a slider in the panel takes over) and its task panel, or None."""
    title = translate("Aesthetic", "T-cubic segment")
    if not available(title, "numpy", "scipy"):
        return None
    from .tcubic_panel import TCubicTaskPanel
    return segment_between_picked_ends(
        title, "TCubicSegment", TCubicTaskPanel,
        lambda start, end: f"freecad_aesthetic.make_tcubic_segment({start}, {end}, "
                           f"auto={preferences.tcubic_auto()!r})")


def segment_between_picked_ends(title, proxy_type, panel_class, make_call):
    """The segment that the console line make_call(start code, end code) makes between the
    selected ends, in one transaction, and its task panel; returns the panel (None, with a
    message, if the selection does not fit or nothing was made)."""
    try:
        start, end = picked_ends(FreeCADGui.Selection.getSelectionEx())
    except ValueError as error:
        tell(translate("Aesthetic", "{}: {}").format(title, error), warning=True)
        return None
    document = start[0].Document
    document.openTransaction(title)
    # Through the console, as Draft does, so that a recorded macro repeats it.
    FreeCADGui.addModule("freecad_aesthetic")
    FreeCADGui.doCommand(make_call(_code(start), _code(end)))
    obj = document.ActiveObject
    if getattr(getattr(obj, "Proxy", None), "Type", None) != proxy_type:
        document.abortTransaction()
        tell(translate("Aesthetic", "{}: the segment could not be made (see the Report view)")
             .format(title), True)
        return None
    FreeCADGui.Selection.clearSelection()
    panel = panel_class(obj, translate("Aesthetic", "From {} to {}").format(_describe(start),
                                                                             _describe(end)))
    FreeCADGui.Control.showDialog(panel)
    return panel


class ShowTCubicMaps:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticTCubicMaps.svg"),
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_TCubicMaps", "T-cubic maps"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_TCubicMaps",
                    "Paper 000's maps of the affine T-cubic: the LCG slope alpha and the "
                    "curvature trend over (a, t) and (c, t); a selected T-cubic segment "
                    "is marked")}

    def IsActive(self):
        return True

    def Activated(self):
        show_maps_for_selection()


def show_maps_for_selection():
    """The maps for the selected TCubicSegment's (a, c) with it marked, else a = 1, c = 0."""
    if not available(translate("Aesthetic", "T-cubic maps"), "numpy", "scipy", "matplotlib"):
        return None
    from .tcubic_panel import show_maps
    for obj in FreeCADGui.Selection.getSelection():
        proxy = getattr(obj, "Proxy", None)
        if getattr(proxy, "Type", None) == "TCubicSegment":
            segment = tuple(obj.TRange) if obj.Feasible and len(obj.TRange) == 2 else None
            return show_maps(obj.Stretch, obj.Shear, segment)
    return show_maps()


class SegmentViewProvider(PanelViewProvider):
    """A G1 segment's edge (wide, in a colour of its own), its icon in the tree, and its task
    panel on double click (every change made there one undo step).  Subclasses set COLOUR
    (the preferences' entry of their colour), ICON and TITLE, and define panel(obj)."""
    WIDTH = 3.0

    def __init__(self, vobj):
        vobj.Proxy = self
        vobj.LineColor = preferences.colour(self.COLOUR)
        vobj.LineWidth = self.WIDTH

    def attach(self, vobj):
        self.Object = vobj.Object

    def getDefaultDisplayMode(self):
        return "Flat Lines"

    def open_panel(self, vobj):
        if not self.can_open_panel():
            return False
        panel = self.panel(vobj.Object)    # before the transaction: it may not open
        vobj.Object.Document.openTransaction(
            translate("Aesthetic", "Edit {}").format(translate("Aesthetic", self.TITLE)))
        FreeCADGui.Control.showDialog(panel)
        return True


class ViewProviderTCubicSegment(SegmentViewProvider):
    COLOUR, TITLE = "TCubicColour", QT_TRANSLATE_NOOP("Aesthetic", "T-cubic segment")
    ICON = os.path.join(ICONS, "AestheticTCubic.svg")

    def panel(self, obj):
        from .tcubic_panel import TCubicTaskPanel
        return TCubicTaskPanel(obj)


COMMANDS = {"Aesthetic_TCubicSegment": CreateTCubicSegment(),
            "Aesthetic_TCubicMaps": ShowTCubicMaps()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
