# SPDX-License-Identifier: LGPL-2.1-or-later
"""The analysis drawn into the 3D view as Coin3D nodes, not document objects: nothing to undo,
nothing saved with the file.

One overlay per 3D view, a separator named OVERLAY_NAME at the end of the view's scene graph:

    OVERLAY_NAME           SoSeparator
      SoPickStyle          UNPICKABLE: clicks go through to the edges underneath
      "curve"              per analysed edge: SoCoordinate3, then "outline" (dark, wide) and
                           "paint" (per-vertex colours) SoLineSets, one polyline per piece
      "max", "min",        SoAnnotation (drawn on top): SoMaterial, SoCoordinate3 and one
      "inflection",        SoMarkerSet of screen-sized circles / squares (`feature_markers`)
      "discontinuity"
"""
import numpy as np
from pivy import coin

import FreeCAD
import FreeCADGui

OVERLAY_NAME = "AestheticAnalysis"
LINE_WIDTH = 6.0
OUTLINE_WIDTH = 3.0
OUTLINE_COLOUR = (0.15, 0.15, 0.15)
MARKER_SHAPES = {"o": "CIRCLE_FILLED", "s": "SQUARE_FILLED"}     # plots.FEATURE_MARKERS' own
FEATURE_KINDS = ("max", "min", "inflection", "discontinuity")
POINT_BUDGET = 40000   # painted points over all edges: many edges get fewer each, down to
MIN_SAMPLES_PER_SPAN = 16


def build_overlay(analyses, step=None):
    """The overlay node for [(report, points)], `points(u)` giving the (n, 3) global points at
    the report's parameters u.  `step()`, if given, is called after each edge (progress)."""
    from .. import plots       # (with the core: not needed to find or clear an overlay)
    root = coin.SoSeparator()
    root.setName(OVERLAY_NAME)
    pick = coin.SoPickStyle()
    pick.style = coin.SoPickStyle.UNPICKABLE
    root.addChild(pick)
    features = {kind: [] for kind in FEATURE_KINDS}
    spans = sum(report.field.spans for report, _ in analyses)
    per_span = int(np.clip(POINT_BUDGET / max(spans, 1), MIN_SAMPLES_PER_SPAN,
                           plots.SAMPLES_PER_SPAN))
    for report, points in analyses:
        u, alpha, piece = report.alpha_sample(per_span)
        at_features = _feature_parameters(report)
        xyz = points(np.concatenate([u, *map(np.asarray, at_features.values())]))  # one call
        root.addChild(_painted_curve(xyz[:len(u)], piece, plots.painted_colours(report, alpha,
                                                                                piece)))
        start = len(u)
        for kind, us in at_features.items():
            if us:
                features[kind].append(xyz[start:start + len(us)])
                start += len(us)
        if step:
            step()
    for kind, positions in features.items():
        root.addChild(feature_markers(kind, np.concatenate(positions) if positions else []))
    return root


def _feature_parameters(report):
    return {"max": [e.u for e in report.extrema if e.kind == "max"],
            "min": [e.u for e in report.extrema if e.kind == "min"],
            "inflection": list(report.inflections),
            "discontinuity": [d.u for d in report.discontinuities]}


def _painted_curve(xyz, piece, colours):
    """Coloured polylines, one per piece (colours jump at features instead of blending across
    them), over a dark outline that keeps light tones visible on any background."""
    group = coin.SoSeparator()
    group.setName("curve")
    coordinates = coin.SoCoordinate3()
    coordinates.point.setValues(0, len(xyz), np.asarray(xyz, dtype=np.float32))
    light = coin.SoLightModel()
    light.model = coin.SoLightModel.BASE_COLOR      # exact scheme colours, no shading
    group.addChild(coordinates)
    group.addChild(light)
    runs = _run_lengths(piece)
    dark = coin.SoBaseColor()
    dark.rgb = OUTLINE_COLOUR
    group.addChild(_polylines("outline", LINE_WIDTH + OUTLINE_WIDTH, runs, [dark]))
    paint = coin.SoMaterial()
    paint.diffuseColor.setValues(0, len(colours), np.asarray(colours, dtype=np.float32))
    per_vertex = coin.SoMaterialBinding()
    per_vertex.value = coin.SoMaterialBinding.PER_VERTEX
    group.addChild(_polylines("paint", LINE_WIDTH, runs, [paint, per_vertex]))
    return group


def _polylines(name, width, runs, colour_nodes):
    part = coin.SoSeparator()
    part.setName(name)
    style = coin.SoDrawStyle()
    style.lineWidth = width
    lines = coin.SoLineSet()
    lines.numVertices.setValues(0, *runs)
    for node in (style, *colour_nodes, lines):
        part.addChild(node)
    return part


def _run_lengths(piece):
    starts = np.flatnonzero(np.diff(piece)) + 1
    counts = np.diff(np.concatenate([[0], starts, [len(piece)]])).tolist()
    return len(counts), counts


def feature_markers(kind, positions):
    """The features of one kind as screen-sized marks (Coin's markers, of the preferences'
    size: 9 pixels by default, FreeCAD's own vertex marks): they neither vanish when zoomed
    out nor cover the view when zoomed in, whatever the size of the curves; one node set for
    any number of them."""
    from .. import plots
    from . import preferences
    group = coin.SoAnnotation()      # drawn after the scene, over the curve and the shapes
    group.setName(kind)
    material = coin.SoMaterial()
    material.diffuseColor = plots.FEATURE_COLOURS[kind]
    group.addChild(material)
    coordinates = coin.SoCoordinate3()
    positions = np.asarray(positions, dtype=np.float32).reshape(-1, 3)
    coordinates.point.setValues(0, len(positions), positions)
    group.addChild(coordinates)
    marks = coin.SoMarkerSet()
    size = preferences.marker_size()
    marks.markerIndex = getattr(coin.SoMarkerSet,
                                f"{MARKER_SHAPES[plots.FEATURE_MARKERS[kind]]}_{size}_{size}")
    marks.numPoints = len(positions)
    group.addChild(marks)
    return group


# -- which views show an overlay ------------------------------------------------------------
def views():
    for name in FreeCAD.listDocuments():
        document = FreeCADGui.getDocument(name)
        if document is not None:
            yield from document.mdiViewsOfType("Gui::View3DInventor")


def find(view):
    """The overlay node in a 3D view's scene graph, or None."""
    scene = view.getSceneGraph()
    for index in range(scene.getNumChildren()):
        child = scene.getChild(index)
        if child.getName() == OVERLAY_NAME:
            return child
    return None


def show(view, node):
    """Put `node` in the view, replacing an earlier overlay there."""
    remove(view)
    view.getSceneGraph().addChild(node)


def remove(view):
    node = find(view)
    if node is not None:
        view.getSceneGraph().removeChild(node)
    return node is not None


def clear():
    """Remove the overlays from every open 3D view; the number removed."""
    return sum(remove(view) for view in views())


def shown():
    return any(find(view) is not None for view in views())
