# SPDX-License-Identifier: LGPL-2.1-or-later
"""Read-out at a picked point: κ, ρ, α and s where an analysed or combed edge is clicked.

A click on an edge of the last analysis (`remember`), or on a source edge of a curvature comb,
reads its curvature there (signed along its chain when the analysis plotted it in one), the
radius, the pointwise alpha and the arc length (along the edge, and along the chain), into
the status bar; the spot gets a mark in the 3D view (a node named READOUT_NAME, over the
scene) and, when its curve is plotted, in the analysis panel's plots.  A click in the panel's
curvature plot does the same for the plotted curve nearest to it (`read_at_arc_length`).
Nothing here changes the document.
"""
import math
from dataclasses import dataclass

import numpy as np
from pivy import coin

import FreeCAD
import FreeCADGui
import Part

READOUT_NAME = "AestheticReadout"
MARK_COLOUR = (0.9, 0.1, 0.1)
LABEL_SIZE = 14.0       # points
STATUS_MS = 60000


@dataclass(frozen=True)
class Reading:
    """What the read-out shows of one point."""
    report: object        # the edge's CurvatureReport
    name: str             # the edge's label
    u: float              # its parameter
    s: float              # arc length along the edge
    curvature: float      # signed along the chain when in one, else the edge's own
    alpha: float
    point: tuple          # global coordinates
    length: float         # of the curve read (the chain's, if any): the unit to show it in
    chain: object = None  # the ChainReport the edge was plotted in, if any
    chain_s: float = math.nan

    @property
    def radius(self):
        return 1 / abs(self.curvature) if self.curvature else math.inf

    def text(self, unit=("mm", 1.0)):
        name, size = unit
        where = (f"s = {self.chain_s / size:.6g} {name} along {self.chain.name} "
                 f"({self.name}, s = {self.s / size:.6g} {name})" if self.chain is not None
                 else f"{self.name}, s = {self.s / size:.6g} {name}")
        radius = f"{self.radius / size:.6g} {name}" if math.isfinite(self.radius) else "∞"
        alpha = f"{self.alpha:.4g}" if math.isfinite(self.alpha) else "undefined"
        return (f"{where}: κ = {self.curvature * size:.6g} 1/{name}, ρ = {radius}, "
                f"α = {alpha}")

    def lines(self, unit=("mm", 1.0)):
        """The label beside the mark: kappa, rho, alpha and s (along the chain, if any), one
        a line, in ASCII (Coin's SoText2 draws Latin-1 only)."""
        name, size = unit
        s = self.chain_s if self.chain is not None else self.s
        radius = f"{self.radius / size:.4g} {name}" if math.isfinite(self.radius) else "inf"
        return [f"kappa {self.curvature * size:.4g} 1/{name}", f"rho {radius}",
                f"alpha {self.alpha:.3g}" if math.isfinite(self.alpha) else "alpha -",
                f"s {s / size:.4g} {name}"]


class Analysed:
    """The edges of the last analysis: their reports, placements and selection names, and
    the chains they were plotted in."""

    def __init__(self):
        self.by_name = {}         # (document, object, "EdgeN", edge's hashCode) ->
                                  # (report, placement): a changed shape is not the analysed
        self.placements = {}      # id(report) -> placement
        self.chains = {}          # id(report) -> (ChainReport, index of the edge in it)

    def remember(self, reports, placements, names, shown):
        self.__init__()
        for report, placement, name in zip(reports, placements, names):
            self.by_name[name] = (report, placement)
            self.placements[id(report)] = placement
        for item in shown:
            for k, report in enumerate(getattr(item, "reports", ())):
                self.chains[id(report)] = (item, k)

    def forget(self):
        self.__init__()


ANALYSED = Analysed()


def remember(reports, placements, names, shown):
    """The last analysis: its edges' reports, placements, names ((document, object, "EdgeN",
    the edge's hashCode()) each) and what the panel shows (reports and ChainReports)."""
    ANALYSED.remember(reports, placements, names, shown)


def forget():
    ANALYSED.forget()
    remove_marks()


def reading(report, u, placement):
    """The Reading of an edge's report at its parameter u."""
    u_array = np.array([u], dtype=float)
    kappa = float(report.curvature(u_array)[0])
    s = float(report.arc_length(u_array)[0])
    point = report.points(u_array)[0]
    matrix = np.array(placement.toMatrix().A).reshape(4, 4)
    point = tuple((matrix[:3, :3] @ point + matrix[:3, 3]).tolist())
    chain, chain_s = None, math.nan
    if id(report) in ANALYSED.chains:
        chain, k = ANALYSED.chains[id(report)]
        chain_s, kappa = chain.along_chain(k, s, kappa)
    return Reading(report, report.name, float(u), s, kappa, float(report.alpha(u_array)[0]), point,
                   (chain or report).length, chain, chain_s)


def read_at_arc_length(item, s):
    """The Reading at arc length s of a plotted item (a report or a ChainReport)."""
    if hasattr(item, "locate"):
        edge, u = item.locate(np.array([s]))
        report = item.reports[int(edge[0])]
        u = float(u[0])
    else:
        report, u = item, float(item.at_arc_length(np.array([s]))[0])
    placement = ANALYSED.placements.get(id(report), FreeCAD.Placement())
    return reading(report, u, placement)


def show(found):
    """A Reading in the status bar, marked in the 3D view and the plots."""
    from ..fc.units import user_length_unit
    unit = user_length_unit(found.length)
    FreeCADGui.getMainWindow().statusBar().showMessage(found.text(unit), STATUS_MS)
    _mark_in_view(found.point, found.lines(unit))
    try:
        from .panel import find_panel
    except ImportError:      # no matplotlib: no plots panel to mark
        return
    panel = find_panel()
    if panel is not None:
        panel.mark(found)


def _mark_in_view(point, lines):
    view = FreeCADGui.ActiveDocument.ActiveView if FreeCADGui.ActiveDocument else None
    if view is None or not hasattr(view, "getSceneGraph"):
        return
    remove_marks()
    from . import preferences
    root = coin.SoAnnotation()
    root.setName(READOUT_NAME)
    pick = coin.SoPickStyle()
    pick.style = coin.SoPickStyle.UNPICKABLE
    colour = coin.SoBaseColor()
    colour.rgb = MARK_COLOUR
    coordinates = coin.SoCoordinate3()
    coordinates.point.setValues(0, 1, [point])
    marks = coin.SoMarkerSet()
    size = preferences.marker_size()
    marks.markerIndex = getattr(coin.SoMarkerSet, f"CROSS_{size}_{size}")
    marks.numPoints = 1
    move = coin.SoTranslation()
    move.translation = point
    font = coin.SoFont()
    font.size = LABEL_SIZE
    label = coin.SoText2()
    label.string.setValues(0, len(lines), ["  " + line for line in lines])
    for node in (pick, colour, coordinates, marks, move, font, label):
        root.addChild(node)
    view.getSceneGraph().addChild(root)


def shown():
    """Whether a read-out's mark is in a 3D view."""
    from .overlay import views
    return any(scene_child.getName() == READOUT_NAME for view in views()
               for scene_child in _children(view.getSceneGraph()))


def _children(node):
    return [node.getChild(i) for i in range(node.getNumChildren())]


def remove_marks():
    from .overlay import views
    for view in views():
        scene = view.getSceneGraph()
        for index in reversed(range(scene.getNumChildren())):
            if scene.getChild(index).getName() == READOUT_NAME:
                scene.removeChild(index)


class PickReadOut:
    """The selection observer (added once, when this module is first imported): a click on
    an analysed edge, or on a comb's source edge, reads it where it was clicked; a click in
    the empty view (the selection cleared) removes the mark."""

    def clearSelection(self, document):
        remove_marks()

    def addSelection(self, document, name, sub, point):
        if not sub.startswith("Edge") or point is None:
            return
        try:
            edge = FreeCAD.getDocument(document).getObject(name).Shape.getElement(sub)
            found = ANALYSED.by_name.get((document, name, sub, edge.hashCode())) or _combed(
                document, name, sub)
            if found is None:
                return
            report, placement = found
            local = placement.inverse().multVec(FreeCAD.Vector(*point))
            info = edge.distToShape(Part.Vertex(local))[2][0]
            u = float(info[2]) if info[0] == "Edge" else float(edge.Curve.parameter(local))
            show(reading(report, u, placement))
        except (ValueError, TypeError, ReferenceError, Part.OCCError) as error:
            FreeCAD.Console.PrintWarning(f"Read-out: {error}\n")     # never a traceback


_combed_reports = {}


def _combed(document, name, sub):
    """(report, placement) of a source edge of a visible curvature comb of the document,
    analysed on first use (and again when its shape changes), else None."""
    doc = FreeCAD.getDocument(document)
    obj = doc.getObject(name)
    for comb in doc.Objects:
        if getattr(getattr(comb, "Proxy", None), "Type", None) != "CurvatureComb":
            continue
        if not (comb.ViewObject and comb.ViewObject.Visibility):
            continue
        for linked, subs in comb.Sources:
            if linked == obj and (not subs or sub in subs):
                edge = obj.Shape.getElement(sub)
                key = (document, name, sub, edge.hashCode())
                if key not in _combed_reports:
                    import freecad_aesthetic as fa     # (only with a comb: needs scipy)
                    from ..fc.adapter import container_placement
                    _combed_reports.clear()          # one at a time: no growing cache
                    _combed_reports[key] = (fa.analyze(edge, f"{obj.Label}.{sub}"),
                                            container_placement(obj))
                return _combed_reports[key]
    return None


PICK_READ_OUT = PickReadOut()
FreeCADGui.Selection.addObserver(PICK_READ_OUT)
