# SPDX-License-Identifier: LGPL-2.1-or-later
"""The CurvatureComb's view provider: the comb drawn in Coin3D from the object's Shape and data.

Display mode "Comb", a separator named COMB_NODE under the object's transform (its Placement):

    COMB_NODE            SoSeparator
      SoLightModel       BASE_COLOR: the scheme's exact colours, no shading
      "teeth"            SoCoordinate3, SoMaterial (one colour per tooth, PER_PART), one
                         SoLineSet line per tooth in the Shape's edge order: Part's view
                         provider names a picked line i the Shape's Edge(i+1), that tooth
      "envelope"         unpickable: a dark outline and, over it, the Shape's envelope edges as
                         polylines, each vertex in the colour of the nearest tooth tip
      "markers"          unpickable; when Markers is on, SoAnnotation groups "max", "min",
                         "inflection" (overlay's shapes and colours)

During a recompute the comb writes its data first and its Shape last: the drawing is rebuilt
once, on the Shape, from the arrays the comb computed (its proxy's `drawing`) while they are
those of the Shape; from the Shape's edges otherwise (a restored file, undo).  A live edit in
the task panel leaves the Shape alone and calls `redraw` (arrays only).  Otherwise (a property
set by hand) each part is rebuilt from what it depends on, and a colour list that does not
fit the teeth (yet) falls back to the plain colour.
"""
import os

import numpy as np
from pivy import coin
from scipy.spatial import cKDTree

from ..objects.comb import tooth_colours
from . import overlay, preferences
from .commands import ICONS, QT_TRANSLATE_NOOP
from .panel_viewprovider import OwnDisplayMode, PanelViewProvider

COMB_NODE = "AestheticComb"
DISPLAY_MODE = "Comb"
OUTLINE_COLOUR = (0.2, 0.2, 0.2)
TOOTH_WIDTH = 2.0
ENVELOPE_WIDTH = 3.0
OUTLINE_WIDTH = 2.0                   # added to the envelope's width
ENVELOPE_DEFLECTION = 1e-3            # of the comb's size: polyline error of the envelope
MARKER_KINDS = ("max", "min", "inflection")
GEOMETRY = ("Shape", "ToothCount")
COLOURS = ("Shape", "ToothCount", "ToothAlphas", "ToothTrends", "Colouring")
MARKERS = ("Shape", "MarkerPoints", "MarkerKinds", "Markers")
DATA = set(GEOMETRY + COLOURS + MARKERS)


class ViewProviderCurvatureComb(OwnDisplayMode, PanelViewProvider):
    ICON = os.path.join(ICONS, "AestheticComb.svg")
    TITLE = QT_TRANSLATE_NOOP("Aesthetic", "Curvature comb")
    DISPLAY_MODE = DISPLAY_MODE

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object
        self.root = self.unlit_root(COMB_NODE)
        self.teeth = _group("teeth")
        self.tooth_points = coin.SoCoordinate3()
        self.tooth_colours = coin.SoMaterial()
        binding = coin.SoMaterialBinding()
        binding.value = coin.SoMaterialBinding.PER_PART
        self.tooth_lines = coin.SoLineSet()
        for node in (self.tooth_points, _line_style(TOOTH_WIDTH), self.tooth_colours, binding,
                     self.tooth_lines):
            self.teeth.addChild(node)
        self.envelope = _group("envelope", pickable=False)
        self.envelope_points = coin.SoCoordinate3()
        outline_colour = coin.SoBaseColor()
        outline_colour.rgb = OUTLINE_COLOUR
        self.envelope_outline = coin.SoLineSet()
        self.envelope_colours = coin.SoMaterial()
        per_vertex = coin.SoMaterialBinding()
        per_vertex.value = coin.SoMaterialBinding.PER_VERTEX
        self.envelope_lines = coin.SoLineSet()
        for node in (self.envelope_points, _line_style(ENVELOPE_WIDTH + OUTLINE_WIDTH),
                     outline_colour, self.envelope_outline, _line_style(ENVELOPE_WIDTH),
                     self.envelope_colours, per_vertex, self.envelope_lines):
            self.envelope.addChild(node)
        self.markers = _group("markers", pickable=False)
        for node in (self.teeth, self.envelope, self.markers):
            self.root.addChild(node)
        self.tips = np.zeros((0, 3))
        self.nearest_tip = np.zeros(0, dtype=int)    # per envelope vertex
        vobj.addDisplayMode(self.root, DISPLAY_MODE)
        self._refresh(DATA)

    def updateData(self, obj, prop):
        super().updateData(obj, prop)
        if prop not in DATA or not hasattr(self, "root"):
            return
        if "Recompute" not in obj.State:
            self._refresh((prop,))
        elif prop == "Shape":
            self._refresh(DATA)

    def redraw(self):
        """Everything again, from the comb's arrays: after a live edit (no Shape change)."""
        self._refresh(DATA)

    def _refresh(self, props):
        if not DATA <= set(self.Object.PropertiesList):
            return        # a file being restored: the properties come later, one by one
        if any(p in GEOMETRY for p in props):
            self._draw_geometry()
        if any(p in COLOURS for p in props):
            self._paint()
        if any(p in MARKERS for p in props):
            self._draw_markers()

    # -- drawing ---------------------------------------------------------------------------
    def _to_local(self, points):
        """Points of the Shape (placed) without the object's Placement, which the transform
        node above applies."""
        matrix = np.array(self.Object.Placement.inverse().toMatrix().A).reshape(4, 4)
        return np.asarray(points).reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3]

    def _drawing(self):
        """The comb's arrays (`objects.comb.Drawing`) if they are what it shows: those of
        its Shape, or of a live edit; None otherwise (a restored file, an undo)."""
        proxy = getattr(self.Object, "Proxy", None)
        drawing = getattr(proxy, "drawing", None)
        if drawing is None or len(drawing.bases) != self.Object.ToothCount:
            return None
        if "Recompute" in self.Object.State:     # the Shape being set now is made of it
            return drawing
        if drawing.shape is None:
            return drawing if getattr(proxy, "shape_stale", False) else None
        return drawing if drawing.shape.isSame(self.Object.Shape) else None

    def _draw_geometry(self):
        drawing = self._drawing()
        if drawing is not None:
            count = len(drawing.bases)
            ends = np.column_stack([drawing.bases, drawing.tips]).reshape(-1, 3)
            polylines, nearest = drawing.envelopes, drawing.nearest_tooth
        else:
            shape = self.Object.Shape
            edges = shape.Edges if not shape.isNull() else []
            count = min(self.Object.ToothCount, len(edges))
            ends = self._to_local([[tuple(e.Vertexes[0].Point), tuple(e.Vertexes[-1].Point)]
                                   for e in edges[:count]])
            deflection = ENVELOPE_DEFLECTION * _diagonal(ends[0::2])
            polylines = [self._to_local([tuple(p) for p in e.discretize(Deflection=deflection)])
                         for e in edges[count:]]
            polylines = [p for p in polylines if len(p) >= 2]
            nearest = None
        self.tips = ends[1::2]
        _set_lines(self.tooth_points, self.tooth_lines, [ends], [2] * count)
        counts = [len(p) for p in polylines]
        _set_lines(self.envelope_points, self.envelope_lines, polylines, counts)
        _set_counts(self.envelope_outline, counts)
        if nearest is None:
            vertices = np.concatenate(polylines) if polylines else np.zeros((0, 3))
            nearest = (cKDTree(self.tips).query(vertices)[1] if len(self.tips) and len(vertices)
                       else np.zeros(len(vertices), dtype=int))
        self.nearest_tip = nearest

    def _paint(self):
        count = len(self.tips)
        try:
            colours = tooth_colours(self.Object)
        except ValueError:       # alphas and trends of different lengths, mid-update
            colours = None
        if colours is None or len(colours) != count:
            colours = np.tile(preferences.colour("CombColour"), (count, 1))
        _set_colours(self.tooth_colours, colours)
        _set_colours(self.envelope_colours, colours[self.nearest_tip] if count else
                     np.tile(preferences.colour("CombColour"), (len(self.nearest_tip), 1)))

    def _draw_markers(self):
        obj = self.Object
        points, kinds = list(obj.MarkerPoints), list(obj.MarkerKinds)
        drawn = (obj.Markers, [tuple(p) for p in points], kinds)
        if drawn == getattr(self, "_markers_drawn", None):
            return           # a scale step: thousands of markers need not be built again
        self._markers_drawn = drawn
        self.markers.removeAllChildren()
        if not (obj.Markers and points and len(points) == len(kinds)):
            return
        for kind in MARKER_KINDS:
            # MarkerPoints are in the comb's own frame, like the untransformed Shape.
            where = [tuple(p) for p, k in zip(points, kinds) if k == kind]
            self.markers.addChild(overlay.feature_markers(kind, where))

    def panel(self, obj):
        from .comb_panel import CombTaskPanel
        return CombTaskPanel(obj)


def _diagonal(points):
    """The diagonal of the points' box (1 for no points: a comb on straight edges)."""
    return max(float(np.linalg.norm(np.ptp(points, axis=0))), 1e-9) if len(points) else 1.0


def _group(name, pickable=True):
    group = coin.SoSeparator()
    group.setName(name)
    if not pickable:
        pick = coin.SoPickStyle()
        pick.style = coin.SoPickStyle.UNPICKABLE
        group.addChild(pick)
    return group


def _line_style(width):
    style = coin.SoDrawStyle()
    style.lineWidth = width
    return style


# Coin's fields take numpy arrays of their own type whole: no Python list per vertex.
def _set_lines(coordinates, lines, polylines, counts):
    points = np.concatenate(polylines) if polylines and len(counts) else np.zeros((0, 3))
    coordinates.point.setValues(0, len(points), np.asarray(points, dtype=np.float32))
    coordinates.point.setNum(len(points))
    _set_counts(lines, counts)


def _set_counts(lines, counts):
    lines.numVertices.setValues(0, len(counts), np.asarray(counts, dtype=np.int32))
    lines.numVertices.setNum(len(counts))


def _set_colours(material, colours):
    colours = np.asarray(colours, dtype=np.float32).reshape(-1, 3)
    if not len(colours):
        colours = np.array([preferences.colour("CombColour")], dtype=np.float32)
    material.diffuseColor.setValues(0, len(colours), colours)
    material.diffuseColor.setNum(len(colours))
