# SPDX-License-Identifier: LGPL-2.1-or-later
"""The CurvatureComb document object: a parametric curvature comb on linked edges.

    comb = make_comb(sketch)                        # all edges of an object
    comb = make_comb((body_feature, ["Edge3"]))     # picked edges
    comb = make_comb([(a, ["Edge1"]), b], mode="radius", side="concave", per_span=40)

The comb's Shape is real geometry: the teeth as line segments (the first ToothCount edges, in
curve order), then the envelope through the tips as B-splines.  It recomputes when a source
changes.  Per tooth it keeps the data a view provider colours by (ToothCurvatures, ToothAlphas,
ToothTrends; `tooth_colours(comb)` turns them into RGB), and the curvature extrema and
inflections as MarkerPoints / MarkerKinds (properties, not geometry, so an exported comb holds
only teeth and envelope).  A broken source (deleted object, missing or non-edge sub-element) or
a Scale that makes a tooth over MAX_TOOTH_RATIO times the edges' size (OCC's tolerances fail
there) empties the Shape and the data and sets Status to the reason, printed once as a warning:
an ordinary state of the user's data, not an error (`FeatureProxy.report_problem`).

Headless: nothing here imports the GUI.
"""
import numbers
from contextlib import contextmanager

import numpy as np

import FreeCAD
import Part

from ..core.comb import (MAX_PER_SPAN, CombCurve, auto_scale, envelope_polyline,
                         principal_diagonal, size_points, tooth_colours as _tooth_colours)
from ..core.curvature import fields as curvature_fields
from ..fc.adapter import (container_placement, curve_and_range, links_document, placed_edges,
                          property_links, source_links, to_nurbs)
from .. import arguments
from .base import FeatureProxy, progress, recompute_alone, transaction

MODES = ("Curvature", "Radius", "Logarithmic")
SIDES = ("Convex", "Concave")
DENSITY_MODES = ("Per span", "Per length")
COLOURINGS = ("Alpha", "Trend", "None")
MIN_TOOTH = 1e-6          # mm, and MIN_TOOTH_RTOL of the comb's size: shorter teeth are left
MIN_TOOTH_RTOL = 1e-6     # out (invisible, and OCC makes no edge of coincident points)
MAX_TOOTH_RATIO = 1e6     # longest tooth / the comb's size: beyond, OCC's tolerances break
SOURCE_ERRORS = (ValueError, TypeError, IndexError, Part.OCCError)


# (type, name, group, tool tip, default): the settings, then the results the comb writes.
SETTINGS = (
    ("App::PropertyLinkSubListGlobal", "Sources", "Comb",
     "The edges the comb stands on: whole objects (all their edges) or picked edges, also "
     "inside a Body or Part", None),
    ("App::PropertyEnumeration", "Mode", "Comb",
     "Tooth length: Scale times the curvature, the radius of curvature, or "
     "log(1 + curvature x the edges' size)", MODES),
    ("App::PropertyBool", "AutoScale", "Comb",
     "Scale the teeth so that the tallest is a fifth of the edges' size; one scale for all "
     "edges of the comb, so they compare", True),
    ("App::PropertyFloat", "Scale", "Comb",
     "Tooth length per unit of the mode's quantity (written by the comb while AutoScale is "
     "on)", 1.0),
    ("App::PropertyEnumeration", "Side", "Comb",
     "Convex: teeth away from the centre of curvature; Concave: towards it", SIDES),
    ("App::PropertyEnumeration", "DensityMode", "Density",
     "Teeth per knot span, or one tooth every ToothSpacing of arc length; the ends of every "
     "span always carry a tooth", DENSITY_MODES),
    ("App::PropertyIntegerConstraint", "TeethPerSpan", "Density",
     "Teeth per knot span (DensityMode 'Per span')", (20, 1, MAX_PER_SPAN, 1)),
    ("App::PropertyLength", "ToothSpacing", "Density",
     "Arc length between teeth (DensityMode 'Per length')", 1.0),
    ("App::PropertyBool", "Refine", "Density",
     "Add teeth where the curvature changes fast", True),
    ("App::PropertyBool", "Envelope", "Display",
     "Add the curve through the tooth tips (B-splines, broken at curvature jumps)", True),
    ("App::PropertyBool", "Markers", "Display",
     "Find the curvature extrema and inflections (MarkerPoints, MarkerKinds)", True),
    ("App::PropertyEnumeration", "Colouring", "Display",
     "Tooth colours: by the LCG slope alpha and the curvature trend (paper 000's scheme), by "
     "the trend only, or none", COLOURINGS),
)
RESULTS = (
    ("App::PropertyInteger", "ToothCount", "Comb data",
     "Number of teeth: the first ToothCount edges of the Shape, in curve order; the envelope "
     "edges follow"),
    ("App::PropertyFloatList", "ToothCurvatures", "Comb data",
     "Curvature at each tooth's base (signed on a planar edge, against its plane normal)"),
    ("App::PropertyFloatList", "ToothAlphas", "Comb data",
     "Pointwise LCG slope alpha at each tooth (nan where undefined); empty unless Colouring "
     "is Alpha"),
    ("App::PropertyIntegerList", "ToothTrends", "Comb data",
     "+1 / -1 where |curvature| increases / decreases along the edge, 0 where it is constant; "
     "empty when Colouring is None"),
    ("App::PropertyVectorList", "MarkerPoints", "Comb data",
     "The curvature extrema and inflections on the edges (empty unless Markers is on)"),
    ("App::PropertyStringList", "MarkerKinds", "Comb data",
     "'max' or 'min' (of |curvature|) or 'inflection', for each of MarkerPoints"),
    ("App::PropertyString", "Status", "Comb data",
     "Why the last recompute made no comb (a deleted source, a Scale too large); empty when "
     "it made one"),
)


class CurvatureComb(FeatureProxy):
    """Proxy of a Part::FeaturePython curvature comb."""
    TYPE, SETTINGS, RESULTS = "CurvatureComb", SETTINGS, RESULTS

    def __init__(self, obj):
        self._fields = {}
        super().__init__(obj)

    def set_editor_modes(self, obj):
        self.read_only_while(obj, (("AutoScale", ("Scale",)),))

    # -- FreeCAD's calls -------------------------------------------------------------------
    def onChanged(self, obj, prop):
        if prop == "AutoScale" and "Scale" in obj.PropertiesList:
            self.set_editor_modes(obj)

    def execute(self, obj):
        """Recomputes the comb.  During a live edit (`live_edit`: the task panel's changes)
        the teeth and the envelope go to `drawing` only, for the view provider, and the Shape
        is left as it was (marked stale) until a recompute outside the edit builds it: tens
        of thousands of OCC edges per slider step would freeze the GUI."""
        live = getattr(self, "live", False)
        try:
            entries = getattr(self, "_entries", None) if live else None
            if not entries:        # (a live edit changes the settings, not the sources)
                curves = [to_nurbs(*curve_and_range(edge))[0] for edge in source_edges(obj)]
                if not curves:
                    raise ValueError("no source edges: the linked objects were deleted, or "
                                     "none were given")
            with progress(f"Curvature comb {obj.Label}...",
                          0 if live else 2 * len(curves) + 1) as step:
                if not entries:
                    entries = self._entries = self._cached_fields(curves, step)
                size = principal_diagonal(np.concatenate([entry[3] for entry in entries]))
                shape, results, auto, self.drawing = build(obj, entries, size, not live,
                                                           getattr(self, "auto_scale", None),
                                                           step)
        except SOURCE_ERRORS as error:
            return self._fail(obj, str(error))
        obj.Status = ""
        self.problem_solved()
        self.auto_scale = (obj.Mode, auto)
        for name, value in results.items():
            setattr(obj, name, value)
        self.shape_stale = live
        if not live:
            obj.Shape = shape
            self.drawing.shape = obj.Shape

    def _cached_fields(self, curves, step):
        """[field, markers or None, {settings: CombCurve}, `size_points`] of each curve,
        reused while the curve is unchanged: a change of the settings alone rebuilds no
        curvature field and finds no feature again, and a change of the scale or side
        samples nothing again."""
        previous, self._fields = getattr(self, "_fields", {}), {}
        keys = [(curve.degree, curve.knots.tobytes(), curve.poles.tobytes(),
                 curve.weights.tobytes(), curve.origin.tobytes(), curve.closed)
                for curve in curves]
        new = {key: curve for key, curve in zip(keys, curves) if key not in previous}
        for (key, curve), field in zip(new.items(), curvature_fields(list(new.values()))):
            if isinstance(field, Exception):
                raise field
            previous[key] = [field, None, {}, size_points(curve)]
        for key in keys:
            self._fields[key] = previous[key]
            step()
        return [self._fields[key] for key in keys]

    def has_problem(self, obj):
        return bool(getattr(obj, "Status", ""))    # (a file from before Status: none yet)

    def _fail(self, obj, problem):
        """Empties the Shape and the results; the reason in Status, warned once
        (`report_problem`); the next recompute tries again."""
        obj.Shape = Part.Shape()
        obj.ToothCount = 0
        for name in ("ToothCurvatures", "ToothAlphas", "ToothTrends", "MarkerPoints",
                     "MarkerKinds"):
            setattr(obj, name, [])
        self.drawing, self.shape_stale, self._entries = None, False, None
        self.report_problem(obj, "Curvature comb", problem)

    def dumps(self):        # the last automatic scale: a Mode changed after a reopen
        auto = getattr(self, "auto_scale", None)
        return dict(super().dumps(), AutoScaleOf=list(auto) if auto else None)

    def loads(self, state):
        super().loads(state)
        self._fields, self._entries = {}, None
        auto = (state or {}).get("AutoScaleOf")
        self.auto_scale = tuple(auto) if auto else None

    __getstate__ = dumps
    __setstate__ = loads


class Drawing:
    """What a comb's view provider draws, as arrays in the comb's coordinates: bases and tips
    of the teeth (n, 3), the envelope as polylines and, per polyline point, the tooth nearest
    to it (whose colour it takes); `shape` is the Shape built with them (None while a live
    edit leaves the Shape stale)."""

    def __init__(self, bases, tips, envelopes, nearest_tooth):
        self.bases, self.tips, self.envelopes = bases, tips, envelopes
        self.nearest_tooth = np.asarray(nearest_tooth, dtype=int)
        self.shape = None


@contextmanager
def live_edit(comb):
    """Recomputes of `comb` inside the block are live: `drawing` only, no Shape (see
    CurvatureComb.execute).  The Shape is built on the next recompute after it."""
    comb.Proxy.live = True
    try:
        yield
    finally:
        comb.Proxy.live = False
        if getattr(comb.Proxy, "shape_stale", False):
            comb.touch()


def source_edges(comb):
    """The edges of the comb's Sources, in the comb's coordinates."""
    return [edge for _, edge in placed_edges(property_links(comb),
                                              container_placement(comb).inverse())]


def build(obj, entries, size, with_shape=True, last_auto=None, step=lambda: None):
    """(Shape, results by property name, automatic scale, Drawing) of a comb with obj's
    settings on the curves of `entries` (`_cached_fields`; the markers and samples are stored
    there once found).  with_shape False: no Shape (None), the Drawing only.

    The scale: the automatic one with AutoScale, else obj.Scale; but after a change of Mode
    (last_auto: (mode, automatic scale) of the previous build) a hand-set Scale keeps its
    ratio to the automatic one, since the modes' scales are in different units (a curvature
    scale read as a radius scale gives kilometre-long teeth).  results holds Scale when it
    differs from obj.Scale.  step(): called after each curve and before the Shape."""
    spacing = obj.ToothSpacing.Value if obj.DensityMode == "Per length" else None
    sampling = (obj.Mode.lower(), obj.TeethPerSpan, spacing, obj.Refine)
    key = (*sampling, size)      # the heights depend on the size (modes radius, logarithmic)
    combs = []
    for field, _, sampled, _ in entries:
        if key not in sampled:
            sampled.clear()            # one sampling kept per curve: the current one
            sampled[key] = CombCurve(field, size, *sampling)
        combs.append(sampled[key])
    auto = auto_scale(combs, size)
    scale = auto if obj.AutoScale else obj.Scale
    if not obj.AutoScale and last_auto and last_auto[0] != obj.Mode and last_auto[1] > 0 < auto:
        scale = obj.Scale * auto / last_auto[1]
    flip = obj.Side == "Concave"
    min_length = max(MIN_TOOTH, MIN_TOOTH_RTOL * size)
    all_bases, all_tips, splines, curvature, alpha, trend = [], [], [], [], [], []
    polylines, nearest, markers, kinds = [], [], [], []
    first_tooth = 0                        # of this curve, among all the comb's teeth
    for comb, entry in zip(combs, entries):
        drawn, bases, tips = comb.teeth(scale, flip, min_length)
        tallest = np.linalg.norm(tips - bases, axis=1).max(initial=0.0)
        if tallest > MAX_TOOTH_RATIO * size:
            raise ValueError(f"Scale {scale:g} makes a tooth {tallest:.3g} mm long, more than "
                             f"{MAX_TOOTH_RATIO:g} times the edges' size ({size:.3g} mm): "
                             "lower Scale, or turn AutoScale on")
        all_bases.append(bases)
        all_tips.append(tips)
        if obj.Envelope:
            for samples, s, spline in comb.envelope_splines(scale, flip, min_length):
                splines.append(spline)
                points, nearest_sample = envelope_polyline(spline, s)
                polylines.append(points)
                nearest.append(first_tooth + _nearest_drawn(drawn, samples[nearest_sample]))
        first_tooth += len(drawn)
        curvature.append(comb.curvature[drawn])
        if obj.Colouring == "Alpha":
            alpha.append(comb.alpha()[drawn])
        if obj.Colouring != "None":
            trend.append(comb.trend()[drawn])
        if obj.Markers:
            if entry[1] is None:
                entry[1] = comb.markers()
            points, names = entry[1]
            markers += [FreeCAD.Vector(*p) for p in points.tolist()]
            kinds += names
        step()
    bases, tips = np.concatenate(all_bases), np.concatenate(all_tips)
    drawing = Drawing(bases, tips, polylines, _joined(nearest))
    shape = None
    if with_shape:
        step()
        teeth = [Part.makeLine(b, t) for b, t in zip(map(tuple, bases.tolist()),
                                                       map(tuple, tips.tolist()))]
        shape = Part.Compound(teeth + [_bspline_edge(*spline) for spline in splines])
    results = {"ToothCount": len(bases), "ToothCurvatures": _joined(curvature),
               "ToothAlphas": _joined(alpha), "ToothTrends": [int(t) for t in _joined(trend)],
               "MarkerPoints": markers, "MarkerKinds": kinds}
    if scale != obj.Scale:
        results["Scale"] = float(scale)
    return shape, results, auto, drawing


def _nearest_drawn(drawn, samples):
    """For sample indices, the index into `drawn` (the samples with a tooth, sorted) of the
    drawn tooth nearest to each."""
    at = np.clip(np.searchsorted(drawn, samples), 0, len(drawn) - 1)
    before = np.maximum(at - 1, 0)
    closer = np.abs(drawn[before] - samples) < np.abs(drawn[at] - samples)
    return np.where(closer, before, at)


def _joined(parts):
    return np.concatenate(parts).tolist() if parts else []


def _bspline_edge(degree, knots, mults, poles):
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([FreeCAD.Vector(*p) for p in poles.tolist()],
                                   mults.tolist(), knots.tolist(), False, degree)
    return curve.toShape()


def tooth_colours(comb):
    """RGB rows (in [0, 1]) for the comb's teeth by its Colouring; None for 'None'."""
    return _tooth_colours(np.array(comb.ToothAlphas), np.array(comb.ToothTrends),
                          comb.Colouring.lower())


def make_comb(source, scale=None, mode="curvature", side="convex", per_span=20, spacing=None,
              refine=True, envelope=True, markers=True, colouring="alpha",
              name="CurvatureComb"):
    """A CurvatureComb on `source` in its document, recomputed; returns the object.

    source: a document object (all its edges), (object, ["Edge1", ...]), or a list of such.
    scale: tooth length per unit of the mode's quantity, a positive number; None scales
    automatically.  A scale that makes a tooth longer than MAX_TOOTH_RATIO (1e6) times the
    edges' size gives an empty comb whose Status says so.
    mode: 'curvature', 'radius' or 'logarithmic'.  side: 'convex' or 'concave'.
    per_span: teeth per knot span, unless spacing (arc length between teeth) is given.
    colouring: 'alpha', 'trend' or 'none'.  A broken source gives an empty comb with the
    reason in its Status (and once in the Report view), not an exception.
    """
    where = "make_comb"
    links = source_links(source)
    settings = {"Mode": ("mode", mode, MODES), "Side": ("side", side, SIDES),
                "Colouring": ("colouring", colouring, COLOURINGS)}
    chosen = {}
    for prop, (argument, value, options) in settings.items():
        match = [o for o in options if isinstance(value, str) and o.lower() == value.lower()]
        if not match:
            raise ValueError(f"{where}: {argument} must be one of "
                             f"{[o.lower() for o in options]}, got {value!r}")
        chosen[prop] = match[0]
    scale = arguments.real(where, "scale", scale, optional=True, positive=True)
    if not (isinstance(per_span, numbers.Integral) and not isinstance(per_span, bool)
            and 1 <= per_span <= MAX_PER_SPAN):
        whole = isinstance(per_span, numbers.Integral) and not isinstance(per_span, bool)
        raise (ValueError if whole else TypeError)(
            f"{where}: per_span must be a whole number from 1 to {MAX_PER_SPAN}, got "
            f"{per_span!r}")
    spacing = arguments.real(where, "spacing", spacing, optional=True, positive=True)
    refine, envelope, markers = (arguments.flag(where, n, v) for n, v in (
        ("refine", refine), ("envelope", envelope), ("markers", markers)))
    name = arguments.name(where, name)
    document = links_document(links)
    with transaction(document, name):
        obj = document.addObject("Part::FeaturePython", name)
        CurvatureComb(obj)
        if FreeCAD.GuiUp:      # the GUI layer draws it; imported only with a GUI
            from ..gui.comb_viewprovider import ViewProviderCurvatureComb
            ViewProviderCurvatureComb(obj.ViewObject)
        obj.Sources = links
        for prop, value in chosen.items():
            setattr(obj, prop, value)
        obj.AutoScale = scale is None
        if scale is not None:
            obj.Scale = scale
        obj.TeethPerSpan = int(per_span)
        if spacing is not None:
            obj.DensityMode = "Per length"
            obj.ToothSpacing = spacing
        obj.Refine, obj.Envelope, obj.Markers = refine, envelope, markers
        # The sources (and what they depend on) first, then the comb by itself: inside a
        # recursive recompute FreeCAD would hide the comb's progress bar (`progress`).
        sources = {}
        for linked, _ in obj.Sources:        # (they may lie in other documents)
            sources.setdefault(linked.Document.Name, []).append(linked)
        for name, linked in sources.items():
            FreeCAD.getDocument(name).recompute(linked)
        recompute_alone(obj)
    return obj
