# SPDX-License-Identifier: LGPL-2.1-or-later
"""The FairedCurve document object: an edge faired within a tolerance, parametric (issue 15).

    faired = make_faired_curve((sketch, "Edge3"), tolerance=0.02)            # fewer extrema
    faired = make_faired_curve((sketch, "Edge3"), 0.05, extrema=0, keep_ends="G1")

Source: a LinkSub to one edge.  Tolerance: the largest distance from it; AutoExtrema keeps the
significant curvature extrema (fa.fair's extrema=None), otherwise Extrema is the number wanted;
KeepEnds G0 | G1 | G2; UseAlpha pulls each monotone piece toward an LAC of slope Alpha.  The
Shape is the faired edge (fa.fair's curve); the results say what changed: the extrema before
and after, the deviation, the energies, each piece's LCG slope and R^2.  A request the
tolerance does not allow empties the Shape, sets Feasible False, Status to the reason and
SmallestTolerance to a tolerance that would do (0 when none was found), and warns once.

replace_with_faired(obj) puts the faired edge in place of the source edge, as one undo step:
a new Part::Feature holding the source object's edges with that one replaced (a wire where they
form one), the source hidden, not changed.  The faired edge keeps the source's ends as KeepEnds
says, so the joins with the neighbours stay G0 / G1 / G2 as they were up to that.  Headless:
nothing here imports the GUI.
"""
import FreeCAD
import Part

from .. import arguments
from ..core.fairing import FairingError
from ..fc.fairing import fair, request
from ..fc.units import user_length
from .base import FeatureProxy, transaction
from .tcubic_segment import SOURCE_ERRORS, add_segment, linked_edge

DEFAULT_TOLERANCE = 0.01    # mm

SETTINGS = (
    ("App::PropertyLinkSubGlobal", "Source", "Fairing", "The edge to fair (object, EdgeN)", None),
    ("App::PropertyLength", "Tolerance", "Fairing",
     "The largest distance the faired curve may have from the source", DEFAULT_TOLERANCE),
    ("App::PropertyBool", "AutoExtrema", "Fairing",
     "Keep the significant curvature extrema (those the curve cannot lose within the "
     "tolerance); otherwise Extrema is the number wanted", True),
    ("App::PropertyInteger", "Extrema", "Fairing",
     "Interior curvature extrema wanted while AutoExtrema is off (0: monotone curvature; "
     "written with the result's while on)", 0),
    ("App::PropertyEnumeration", "KeepEnds", "Fairing",
     "What the faired curve keeps of the source's ends exactly: G0 points, G1 and tangents, "
     "G2 and curvatures", ("G2", "G1", "G0")),
    ("App::PropertyBool", "UseAlpha", "Fairing",
     "Pull each monotone piece toward a log-aesthetic curve of slope Alpha (otherwise each "
     "piece's LCG is made as straight as it can be, at its own slope)", False),
    ("App::PropertyFloat", "Alpha", "Fairing", "The LCG slope pulled toward while UseAlpha is on",
     0.0),
)
RESULTS = (
    ("App::PropertyBool", "Feasible", "Result", "Whether the request was met"),
    ("App::PropertyString", "Status", "Result", "What fairing changed, or why it could not"),
    ("App::PropertyInteger", "ExtremaBefore", "Result", "Interior curvature extrema of the source"),
    ("App::PropertyInteger", "ExtremaAfter", "Result",
     "Interior curvature extrema of the faired curve"),
    ("App::PropertyLength", "MaxDeviation", "Result",
     "Largest distance of the faired curve from the source"),
    ("App::PropertyLength", "SmallestTolerance", "Result",
     "Where the request failed: a tolerance that would allow it (0: none found)"),
    ("App::PropertyFloat", "EnergyBefore", "Result",
     "L^3 integral (dkappa/ds)^2 ds of the source (scale-free)"),
    ("App::PropertyFloat", "EnergyAfter", "Result", "The same of the faired curve"),
    ("App::PropertyFloatList", "LCGSlopes", "Result",
     "The fitted LCG slope of each monotone piece of the faired curve"),
    ("App::PropertyFloatList", "LCGR2", "Result", "R^2 of each piece's LCG line"),
)


def source_edge(obj):
    """The FairedCurve's source edge in obj's coordinates."""
    linked, subnames = obj.Source
    names = [n for n in subnames if n]
    if len(names) != 1 or not names[0].startswith("Edge"):
        raise ValueError(f"{linked.Label}: link one edge, got sub-elements {names}")
    return linked_edge(obj, linked, names[0])


class FairedCurve(FeatureProxy):
    """Proxy of a Part::FeaturePython faired edge."""
    TYPE, SETTINGS, RESULTS = "FairedCurve", SETTINGS, RESULTS
    progress = None       # progress(text) while fairing (the task panel's), not saved

    def set_editor_modes(self, obj):
        self.read_only_while(obj, (("AutoExtrema", ("Extrema",)),))

    def onChanged(self, obj, prop):
        if prop == "AutoExtrema":
            self.set_editor_modes(obj)

    def execute(self, obj):
        if obj.Source is None:
            return self._fail(obj, "no source: link an edge")
        try:
            edge = source_edge(obj)
        except SOURCE_ERRORS as error:
            return self._fail(obj, f"the source is broken: {error}")
        try:
            result = fair(edge, float(obj.Tolerance), None if obj.AutoExtrema else obj.Extrema,
                          obj.KeepEnds, obj.Alpha if obj.UseAlpha else None, self.progress)
        except FairingError as error:
            return self._fail(obj, str(error), error.smallest_tolerance)
        except ValueError as error:       # a line, a rational curve, a bad setting
            return self._fail(obj, str(error))
        self.result = result
        if obj.AutoExtrema:
            obj.Extrema = result.extrema_after
        obj.ExtremaBefore, obj.ExtremaAfter = result.extrema_before, result.extrema_after
        obj.MaxDeviation, obj.SmallestTolerance = result.max_deviation, 0.0
        obj.EnergyBefore, obj.EnergyAfter = result.energy_before, result.energy_after
        obj.LCGSlopes = [float(p.lcg_slope) for p in result.pieces]
        obj.LCGR2 = [float(p.lcg_r2) for p in result.pieces]
        obj.Feasible = True
        self.problem_solved()
        obj.Status = (f"curvature extrema {result.extrema_before} -> {result.extrema_after}, "
                      f"deviation {user_length(result.max_deviation)} (tolerance "
                      f"{user_length(obj.Tolerance)}), energy {result.energy_before:.4g} -> "
                      f"{result.energy_after:.4g}")
        obj.Shape = result.curve.toShape()

    def has_problem(self, obj):
        return not obj.Feasible

    def _fail(self, obj, problem, smallest=None):
        """Empty Shape and results, Feasible False and the reason in Status."""
        self.result = None
        obj.Shape = Part.Shape()
        obj.Feasible = False
        obj.ExtremaAfter = 0
        obj.MaxDeviation = 0.0
        obj.SmallestTolerance = smallest or 0.0
        obj.LCGSlopes, obj.LCGR2 = [], []
        self.report_problem(obj, "Fairing", problem)


def make_faired_curve(source, tolerance, extrema=None, keep_ends="G2", alpha=None,
                      document=None, name="FairedCurve"):
    """A FairedCurve, recomputed; returns the object (Feasible False and the reason in Status
    where the request is not met).  source: (object, "EdgeN"); tolerance: a length; extrema:
    None (the significant ones kept) or the number wanted; keep_ends: 'G0' | 'G1' | 'G2';
    alpha: None or the LCG slope each piece is pulled toward."""
    where = "make_faired_curve"
    if not (isinstance(source, tuple) and len(source) == 2 and hasattr(source[0], "TypeId")
            and isinstance(source[1], str)):
        raise TypeError(f"{where}: source must be (object, 'EdgeN'), got {source!r}")
    tolerance, extrema, keep_ends, alpha = request(where, tolerance, extrema, keep_ends, alpha)
    name = arguments.name(where, name)
    document = document or source[0].Document
    with transaction(document, name):
        obj = add_segment(document, name, FairedCurve,
                          ("..gui.fairing_commands", "ViewProviderFairedCurve"))
        obj.Source = (source[0], [source[1]])
        obj.Tolerance = tolerance
        obj.AutoExtrema = extrema is None
        obj.Extrema = extrema or 0
        obj.KeepEnds = keep_ends
        obj.UseAlpha = alpha is not None
        obj.Alpha = alpha or 0.0
        obj.recompute(True)
    return obj


def replacing_shape(obj):
    """The source object's edges with the source edge replaced by the faired one (a wire
    where they form one), in obj's coordinates."""
    if getattr(obj.Proxy, "result", None) is None:   # not faired since the file was opened
        obj.recompute()
    result = getattr(obj.Proxy, "result", None)
    if result is None:
        raise ValueError(f"{obj.Label} has no faired curve to put in place ({obj.Status})")
    linked, (subname,) = obj.Source
    index = int(subname[4:]) - 1
    count = len(linked.Shape.Edges)
    edges = [result.curve.toShape() if i == index else linked_edge(obj, linked, f"Edge{i + 1}")
             for i in range(count)]
    if len(edges) == 1:
        return edges[0]
    try:
        return Part.Wire(Part.__sortEdges__(edges))
    except Part.OCCError:        # edges that form no single wire
        return Part.Compound(edges)


def replace_with_faired(obj, name="FairedReplacement"):
    """Put the faired edge in place of the source edge (module docstring): a new
    Part::Feature, the source hidden; one undo step.  Returns the new object."""
    if not hasattr(obj, "Proxy") or getattr(obj.Proxy, "Type", "") != "FairedCurve":
        raise TypeError(f"replace_with_faired needs a FairedCurve object, got {obj!r}")
    shape = replacing_shape(obj)
    document = obj.Document
    with transaction(document, "Replace by faired curve"):
        new = document.addObject("Part::Feature", arguments.name("replace_with_faired", name))
        new.Shape = shape
        new.Placement = obj.Placement
        if FreeCAD.GuiUp:
            obj.Source[0].ViewObject.Visibility = False
            obj.ViewObject.Visibility = False
        document.recompute()
    return new
