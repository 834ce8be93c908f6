# SPDX-License-Identifier: LGPL-2.1-or-later
"""The LACFit document object: the nearest log-aesthetic curve to an edge or to measured
points, parametric (issue 14).

    fit = make_lac_fit((sketch, "Edge3"))                 # a whole edge
    fit = make_lac_fit((sketch, "Edge3"), u_range=(0.2, 0.7), alpha=-1)
    fit = make_lac_fit(points_object)                     # a Points feature, a Draft wire

Source: a LinkSub to one edge (read as fa.fit_lac reads an edge, over URange if set), or to an
object whose points are the data: a Points feature's points, or the vertices of a wire (a
Draft Wire of measured points) in order along it.  AutoAlpha fits alpha; otherwise Alpha is
used.  The Shape is the fitted LAC (fa.fit_lac's curve); the results say how close: the fitted
alpha and its standard error, lambda, the largest and the RMS point-to-curve distance, and
each point's distance (Distances, for the deviation comb).  A broken source or data no LAC
fits empties the Shape, sets Feasible False and Status to the reason and warns once.

replace_with_fit(fit) puts an LAC in place of the source piece, as one undo step: the G1
Hermite LAC between the source piece's own ends and end tangents (so the neighbours' joins
stay as they were) whose alpha, near the fitted one, brings it nearest to the source,
spliced into the rest of the source edge; where no such segment exists the fitted curve
itself, and the result says that G1 was not kept.  The new
edge is a new Part::Feature; the source is hidden, not changed.  Headless: nothing here imports
the GUI.
"""
import math

import FreeCAD
import numpy as np
import Part

from .. import arguments
from ..fc.adapter import container_placement
from ..fc.fitting import fit_lac
from ..fc.units import user_length
from ..fc.segments import lac_hermite
from .lac_segment import admissible_alpha
from .base import FeatureProxy, transaction
from .tcubic_segment import SOURCE_ERRORS, add_segment, linked_edge

ALPHA_SEARCH = 2.0      # how far from the fitted alpha a G1 replacement looks
DENSE_SAMPLES = 2000    # points of a candidate replacement its distances are read from

SETTINGS = (
    ("App::PropertyLinkSubGlobal", "Source", "Fit",
     "The edge to fit (object, EdgeN), or an object whose points are the data (a Points "
     "feature, a wire's vertices in order)", None),
    ("App::PropertyFloatList", "URange", "Fit",
     "(u0, u1): the part of the source edge to fit, in its own parameters (empty: all of it)",
     None),
    ("App::PropertyBool", "AutoAlpha", "Fit", "Fit alpha (otherwise Alpha is used)", True),
    ("App::PropertyFloat", "Alpha", "Fit",
     "The LCG slope to fit with while AutoAlpha is off (written with the fitted one while on)",
     0.0),
)
RESULTS = (
    ("App::PropertyBool", "Feasible", "Result", "Whether an LAC was fitted"),
    ("App::PropertyString", "Status", "Result", "What was fitted, or why nothing could be"),
    ("App::PropertyFloat", "AlphaStdError", "Result",
     "Standard error of the fitted alpha from the points' scatter (0 when alpha is given)"),
    ("App::PropertyFloat", "Lambda", "Result",
     "lambda of the fitted LAC, read from its higher-curvature end"),
    ("App::PropertyLength", "MaxDeviation", "Result",
     "Largest distance of a point from the fitted LAC"),
    ("App::PropertyLength", "RmsDeviation", "Result", "RMS distance of the points from it"),
    ("App::PropertyInteger", "PointsUsed", "Result", "Number of points fitted"),
    ("App::PropertyFloatList", "Distances", "Result", "Each point's distance from the fit"),
    ("App::PropertyVectorList", "DataPoints", "Result", "The points fitted"),
    ("App::PropertyVectorList", "Feet", "Result",
     "Each point's closest point on the fitted LAC (the deviation comb's roots)"),
)


def source_data(obj):
    """(points or edge, u_range or None) of a LACFit's Source, in obj's coordinates."""
    linked, subnames = obj.Source
    names = [n for n in subnames if n]
    if names:
        if len(names) != 1 or not names[0].startswith("Edge"):
            raise ValueError(f"{linked.Label}: link one edge, got sub-elements {names}")
        u_range = tuple(obj.URange) if len(obj.URange) == 2 else None
        return linked_edge(obj, linked, names[0]), u_range
    to_obj = container_placement(obj).inverse().multiply(container_placement(linked))
    if hasattr(linked, "Points") and hasattr(linked.Points, "Points"):   # a Points feature
        # (its Points come with its own Placement applied)
        return [to_obj.multVec(p) for p in linked.Points.Points], None
    shape = getattr(linked, "Shape", None)
    if shape is None or shape.isNull() or not shape.Edges:
        raise ValueError(f"{linked.Label} has neither points nor edges to fit")
    vertices = Part.Wire(Part.__sortEdges__(shape.Edges)).OrderedVertexes
    return [to_obj.multVec(v.Point) for v in vertices], None


class LACFit(FeatureProxy):
    """Proxy of a Part::FeaturePython nearest-LAC fit."""
    TYPE, SETTINGS, RESULTS = "LACFit", SETTINGS, RESULTS

    def set_editor_modes(self, obj):
        self.read_only_while(obj, (("AutoAlpha", ("Alpha",)),))

    def onChanged(self, obj, prop):
        if prop == "AutoAlpha":
            self.set_editor_modes(obj)

    def execute(self, obj):
        if obj.Source is None:
            return self._fail(obj, "no source: link an edge or a points object")
        try:
            source, u_range = source_data(obj)
        except SOURCE_ERRORS as error:
            return self._fail(obj, f"the source is broken: {error}")
        try:
            result = fit_lac(source, u_range, None if obj.AutoAlpha else obj.Alpha)
        except ValueError as error:   # FitError, InfeasibleHermite
            return self._fail(obj, str(error))
        self.result = result
        if obj.AutoAlpha and not result.fit.circular:
            obj.Alpha = result.alpha
        obj.AlphaStdError = min(result.alpha_error, 1e300)   # (inf: a circular arc)
        obj.Lambda = result.lam
        obj.MaxDeviation, obj.RmsDeviation = result.max_deviation, result.rms_deviation
        obj.PointsUsed = result.points_used
        obj.Distances = [float(d) for d in result.distances]
        obj.DataPoints = [FreeCAD.Vector(*p) for p in result.points]
        obj.Feet = [FreeCAD.Vector(*p) for p in result.feet]
        obj.Feasible = True
        self.problem_solved()
        alpha = (f"alpha = {result.alpha:.4g} (given)" if not obj.AutoAlpha else
                 "a circular arc (alpha undetermined)" if result.fit.circular else
                 f"alpha = {result.alpha:.4f} +- {result.alpha_error:.2g}")
        obj.Status = (f"{alpha}, deviation max {user_length(result.max_deviation)}, rms "
                      f"{user_length(result.rms_deviation)} over {result.points_used} points")
        obj.Shape = result.curve.toShape()

    def has_problem(self, obj):
        return not obj.Feasible

    def _fail(self, obj, problem):
        """Empty Shape and results, Feasible False and the reason in Status."""
        self.result = None
        obj.Shape = Part.Shape()
        obj.Feasible = False
        obj.AlphaStdError = obj.Lambda = math.nan
        obj.MaxDeviation = obj.RmsDeviation = 0.0
        obj.PointsUsed = 0
        obj.Distances, obj.DataPoints, obj.Feet = [], [], []
        self.report_problem(obj, "LAC fit", problem)



def make_lac_fit(source, u_range=None, alpha=None, document=None, name="LACFit"):
    """A LACFit, recomputed; returns the object (Feasible False and the reason in Status where
    no LAC fits).  source: (object, "EdgeN") for an edge, or an object whose points are the
    data (a Points feature, a wire's vertices).  u_range: None or (u0, u1) of the edge's
    parameters.  alpha: None (fitted) or the slope to fit with."""
    where = "make_lac_fit"
    if isinstance(source, tuple) and len(source) == 2 and hasattr(source[0], "TypeId") \
            and isinstance(source[1], str):
        link = (source[0], [source[1]])
    elif hasattr(source, "TypeId"):
        link = (source, [])
    else:
        raise TypeError(f"{where}: source must be (object, 'EdgeN') or a document object, "
                        f"got {source!r}")
    if u_range is not None:
        if not isinstance(u_range, (tuple, list)) or len(u_range) != 2:
            raise TypeError(f"{where}: u_range must be None or (u0, u1), got {u_range!r}")
        u_range = [arguments.real(where, "u_range", u) for u in u_range]
    alpha = arguments.real(where, "alpha", alpha, optional=True)
    name = arguments.name(where, name)
    document = document or link[0].Document
    with transaction(document, name):
        obj = add_segment(document, name, LACFit, ("..gui.fit_commands", "ViewProviderLACFit"))
        obj.Source = link
        obj.URange = u_range or []
        obj.AutoAlpha = alpha is None
        obj.Alpha = 0.0 if alpha is None else alpha
        obj.recompute(True)
    return obj


class Replacement:
    """What replace_with_fit made: the new object, whether G1 with the source's neighbours was
    kept (the ends and end tangents of the source piece met), the largest distance of the
    source's points from the replacing LAC, and a message for the panel."""

    def __init__(self, obj, g1_kept, deviation, message):
        self.object, self.g1_kept, self.deviation, self.message = obj, g1_kept, deviation, message


def replacing_edges(fit_obj):
    """([edges], g1_kept, deviation, message): the source edge with the fitted piece replaced
    (module docstring), in the fit object's coordinates."""
    if getattr(fit_obj.Proxy, "result", None) is None:   # not fitted since the file was opened
        fit_obj.recompute()
    result = getattr(fit_obj.Proxy, "result", None)
    if result is None:
        raise ValueError(f"{fit_obj.Label} has no fit to put in place ({fit_obj.Status})")
    source, u_range = source_data(fit_obj)
    if not isinstance(source, Part.Shape):      # points: nothing to splice into
        return [result.curve.toShape()], False, result.max_deviation, (
            "the fitted LAC added (the source is points, it has no neighbours to keep)")
    edge = source if isinstance(source, Part.Edge) else Part.Edge(source)
    first, last = u_range or edge.ParameterRange
    ends = (edge.valueAt(first), edge.tangentAt(first), edge.valueAt(last), edge.tangentAt(last))
    try:
        alpha, segment = g1_lac(ends, result.points,
                                0.0 if result.fit.circular else result.alpha)
        lac_edge, g1_kept = segment.curve.toShape(), True
        message = (f"the LAC of alpha = {alpha:.4g} nearest to the source between the piece's "
                   "ends and end tangents: G1 kept")
    except ValueError as error:     # InfeasibleHermite, bad data
        lac_edge, g1_kept = result.curve.toShape(), False
        message = (f"G1 not kept: no LAC meets the piece's end tangents ({error}); the fitted "
                   f"curve itself, its ends off by up to "
                   f"{max(result.distances[0], result.distances[-1]):.3g}")
    deviation = max(lac_edge.distToShape(Part.Vertex(FreeCAD.Vector(*p)))[0]
                    for p in result.points[::max(1, len(result.points) // 100)])
    if g1_kept:
        message += f", deviation from the source {deviation:.3g} (the free fit's "\
                   f"{result.max_deviation:.3g})"
    edges = []
    if first > edge.FirstParameter:
        edges.append(edge.Curve.toShape(edge.FirstParameter, first))
    edges.append(lac_edge)
    if last < edge.LastParameter:
        edges.append(edge.Curve.toShape(last, edge.LastParameter))
    return edges, g1_kept, deviation, message


def g1_lac(ends, points, alpha):
    """(alpha, fa.lac_hermite segment) of the G1 LAC between ends = (p0, t0, p1, t1) nearest
    to the points (RMS of their distances to a dense sample of it), alpha searched within
    ALPHA_SEARCH of the fit's and inside the interval where a segment exists.  ValueError
    (InfeasibleHermite) where none does."""
    from scipy.optimize import minimize_scalar
    from scipy.spatial import cKDTree
    span = admissible_alpha(*(tuple(v) for v in ends))
    if span is None:
        return alpha, lac_hermite(*ends, alpha)      # raises, saying why
    lo, hi = max(span[0], alpha - ALPHA_SEARCH), min(span[1], alpha + ALPHA_SEARCH)
    if not lo < hi:
        lo = hi = min(max(alpha, span[0]), span[1])

    def rms(a):
        try:
            curve = lac_hermite(*ends, a).curve
        except ValueError:
            return math.inf
        dense = np.array([tuple(p) for p in curve.discretize(Number=DENSE_SAMPLES)])
        return float(np.sqrt(np.mean(cKDTree(dense).query(points)[0] ** 2)))
    if hi > lo:
        alpha = float(minimize_scalar(rms, bounds=(lo, hi), method="bounded",
                                      options={"xatol": 1e-4}).x)
    else:
        alpha = lo
    return alpha, lac_hermite(*ends, alpha)


def replace_with_fit(fit_obj, name="LACReplacement"):
    """Put the fit's LAC in place of its source piece (module docstring): a new Part::Feature
    (a wire where the rest of the source edge is kept), the source hidden; one undo step.
    Returns a Replacement."""
    if not hasattr(fit_obj, "Proxy") or getattr(fit_obj.Proxy, "Type", "") != "LACFit":
        raise TypeError(f"replace_with_fit needs a LACFit object, got {fit_obj!r}")
    edges, g1_kept, deviation, message = replacing_edges(fit_obj)
    document = fit_obj.Document
    with transaction(document, "Replace by LAC"):
        obj = document.addObject("Part::Feature", arguments.name("replace_with_fit", name))
        obj.Shape = edges[0] if len(edges) == 1 else Part.Wire(edges)
        obj.Placement = fit_obj.Placement
        linked = fit_obj.Source[0]
        if FreeCAD.GuiUp:
            linked.ViewObject.Visibility = False
            fit_obj.ViewObject.Visibility = False
        document.recompute()
    return Replacement(obj, g1_kept, deviation, message)
