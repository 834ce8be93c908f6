# SPDX-License-Identifier: LGPL-2.1-or-later
"""The ContinuityCheck's view provider: a mark at each join, coloured by its class.

Display mode "Joins", a separator named JOINS_NODE under the object's transform:

    JOINS_NODE          SoSeparator
      "outline"         unpickable SoAnnotation (over the edges): a dark disc under each mark
      "marks"           SoAnnotation: one SoMarkerSet, a disc per join in JoinPoints' order,
                        coloured by its class (CONTINUITY_COLOURS); a picked mark i is the
                        Shape's Vertex(i+1), that join
      "selected"        unpickable SoAnnotation: a ring in FreeCAD's selection colour around
                        each selected join (the marks are not Part's vertices, which FreeCAD
                        would highlight itself)
      "labels"          unpickable SoAnnotation: each join's class as text beside it, while
                        the view property Labels is on

The Shape's vertices are the join points (global coordinates, like the object's identity
Placement), so the marks need nothing but JoinPoints and JoinClasses.
"""
import functools
import os
import weakref

import numpy as np
from pivy import coin

import FreeCAD
import FreeCADGui

from ..core.colours import CONTINUITY_COLOURS
from .commands import ICONS, QT_TRANSLATE_NOOP
from .panel_viewprovider import OwnDisplayMode, PanelViewProvider
from . import preferences

JOINS_NODE = "AestheticJoins"
DISPLAY_MODE = "Joins"
DATA = ("JoinPoints", "JoinClasses")
LABEL_SIZE = 14.0                 # points
VIEW_PARAMETERS = "User parameter:BaseApp/Preferences/View"
SELECTION_COLOUR = 0x1CAD1CFF     # FreeCAD's default selection colour there, packed RGBA
CLASS_LABELS = {"none": "gap", "junction": "junction"}       # the rest: their class
# Marks larger than Coin's largest built-in ones (9 px): a join is what the check is about.
# Diameters in pixels, from the preferences' mark size (5, 7, 9).
MARK_GROWTH, OUTLINE_GROWTH, RING_GROWTH, RING_WIDTH = 6, 4, 14, 3
OUTLINE_COLOUR = (0.1, 0.1, 0.1)


class ViewProviderContinuityCheck(OwnDisplayMode, PanelViewProvider):
    ICON = os.path.join(ICONS, "AestheticContinuity.svg")
    TITLE = QT_TRANSLATE_NOOP("Aesthetic", "Continuity check")
    DISPLAY_MODE = DISPLAY_MODE

    def __init__(self, vobj):
        vobj.Proxy = self
        self._add_properties(vobj)

    def _add_properties(self, vobj):
        if "Labels" not in vobj.PropertiesList:
            vobj.addProperty("App::PropertyBool", "Labels", "Joins",
                             "Each join's class as text beside it")
            vobj.Labels = True

    def attach(self, vobj):
        self.Object = vobj.Object
        self.root = self.unlit_root(JOINS_NODE)
        self.points = coin.SoCoordinate3()
        self.root.addChild(self.points)
        self.colours = coin.SoMaterial()
        binding = coin.SoMaterialBinding()
        binding.value = coin.SoMaterialBinding.PER_VERTEX
        self.outline, self.marks, self.selected = (coin.SoMarkerSet() for _ in range(3))
        self.labels = _annotation("labels", pickable=False)
        dark, ring = coin.SoBaseColor(), coin.SoBaseColor()
        dark.rgb = OUTLINE_COLOUR
        ring.rgb = preferences.rgb(FreeCAD.ParamGet(VIEW_PARAMETERS).GetUnsigned(
            "SelectionColor", SELECTION_COLOUR))
        for group, nodes in ((_annotation("outline", pickable=False), (dark, self.outline)),
                             (_annotation("marks"), (self.colours, binding, self.marks)),
                             (_annotation("selected", pickable=False), (ring, self.selected)),
                             (self.labels, ())):
            for node in nodes:
                group.addChild(node)
            self.root.addChild(group)
        vobj.addDisplayMode(self.root, DISPLAY_MODE)
        SELECTION_RINGS.views.add(self)
        self.redraw()

    def getElement(self, detail):
        """'VertexN' of a picked mark (FreeCAD names the selection with it)."""
        if detail.getTypeId() == coin.SoPointDetail.getClassTypeId():
            return f"Vertex{coin.cast(detail, 'SoPointDetail').getCoordinateIndex() + 1}"
        return ""

    def updateData(self, obj, prop):
        super().updateData(obj, prop)
        if prop in DATA and hasattr(self, "root"):
            self.redraw()

    def onChanged(self, vobj, prop):
        if prop == "Labels" and hasattr(self, "root"):
            self._draw_labels()

    def onDocumentRestored(self, vobj):     # a file saved before the Labels property
        self._add_properties(vobj)

    # -- drawing -----------------------------------------------------------------------------
    def redraw(self):
        obj = self.Object
        if not set(DATA) <= set(obj.PropertiesList):
            return          # a file being restored: the properties come later, one by one
        points, classes = self._joins()
        self.points.point.setValues(0, len(points), np.asarray(points, np.float32).reshape(-1, 3))
        self.points.point.setNum(len(points))
        colours = [CONTINUITY_COLOURS.get(c, CONTINUITY_COLOURS["none"]) for c in classes]
        self.colours.diffuseColor.setValues(0, len(colours),
                                            np.asarray(colours, np.float32).reshape(-1, 3))
        self.colours.diffuseColor.setNum(max(len(colours), 1))
        disc = preferences.marker_size() + MARK_GROWTH
        self.marks.markerIndex = bitmap_marker(disc)
        self.outline.markerIndex = bitmap_marker(disc + OUTLINE_GROWTH)
        self.marks.numPoints = self.outline.numPoints = len(points)
        self._draw_labels()
        self.show_selected()

    def _joins(self):
        points = [tuple(p) for p in self.Object.JoinPoints]
        classes = list(self.Object.JoinClasses)
        if len(classes) != len(points):      # mid-update: one list set, the other not yet
            return [], []
        return points, classes

    def _draw_labels(self):
        self.labels.removeAllChildren()
        vobj = self.Object.ViewObject
        if vobj is None or not getattr(vobj, "Labels", True):
            return
        font = coin.SoFont()
        font.size = LABEL_SIZE
        self.labels.addChild(font)
        dark = coin.SoBaseColor()
        dark.rgb = (0.1, 0.1, 0.1)
        self.labels.addChild(dark)
        for point, kind in zip(*self._joins()):
            label = coin.SoSeparator()
            move = coin.SoTranslation()
            move.translation = point
            text = coin.SoText2()
            text.string = "  " + CLASS_LABELS.get(kind, kind)    # beside the mark, not on it
            label.addChild(move)
            label.addChild(text)
            self.labels.addChild(label)

    def selected_joins(self):
        """Indices of this check's joins in FreeCAD's selection."""
        obj = self.Object
        picked = [name for item in FreeCADGui.Selection.getSelectionEx(obj.Document.Name)
                  if item.Object == obj for name in item.SubElementNames]
        count = len(self._joins()[0])
        return sorted({int(n[6:]) - 1 for n in picked if n.startswith("Vertex")
                       and n[6:].isdigit() and 0 < int(n[6:]) <= count})

    def show_selected(self):
        """Rings around the selected joins (SELECTION_RINGS calls it on every change)."""
        if not hasattr(self, "selected"):
            return
        count = len(self._joins()[0])
        chosen = set(self.selected_joins())
        ring = bitmap_marker(preferences.marker_size() + RING_GROWTH, RING_WIDTH)
        # A marker set draws consecutive coordinates: all of them, no mark where a join is
        # not selected.
        self.selected.markerIndex.setValues(
            0, count, [ring if k in chosen else coin.SoMarkerSet.NONE for k in range(count)])
        self.selected.markerIndex.setNum(count)
        self.selected.numPoints = count if chosen else 0

    def panel(self, obj):
        from .continuity_panel import ContinuityTaskPanel
        return ContinuityTaskPanel(obj)


class SelectionRings:
    """The selection observer (added once, when this module is first imported) that keeps the
    rings of every attached continuity check on its selected joins."""

    def __init__(self):
        self.views = weakref.WeakSet()

    def _refresh(self, *args):
        for view in list(self.views):
            try:
                view.show_selected()
            except ReferenceError:          # its object was deleted
                self.views.discard(view)

    addSelection = removeSelection = setSelection = clearSelection = _refresh


def _annotation(name, pickable=True):
    group = coin.SoAnnotation()      # drawn after the scene: the marks stay over the edges
    group.setName(name)
    if not pickable:
        pick = coin.SoPickStyle()
        pick.style = coin.SoPickStyle.UNPICKABLE
        group.addChild(pick)
    return group


@functools.lru_cache(maxsize=None)
def bitmap_marker(diameter, width=None):
    """The index of a marker of Coin's SoMarkerSet: a disc `diameter` pixels across, or a ring
    `width` pixels wide; defined on first use (Coin keeps them for the session)."""
    y, x = np.mgrid[0:diameter, 0:diameter]
    radius = (diameter - 1) / 2
    distance = np.hypot(x - radius, y - radius)
    inside = distance <= radius + 0.3
    if width is not None:
        inside &= distance > radius + 0.3 - width
    index = coin.SoMarkerSet.getNumDefinedMarkers()
    # pivy takes the bitmap as Coin's own markers are written: "x" set, " " clear, row by row.
    coin.SoMarkerSet.addMarker(index, coin.SbVec2s(diameter, diameter),
                               "".join("x" if bit else " " for bit in inside.ravel()),
                               False, True)
    return index


SELECTION_RINGS = SelectionRings()
FreeCADGui.Selection.addObserver(SELECTION_RINGS)
