# SPDX-License-Identifier: LGPL-2.1-or-later
"""FreeCAD Part geometry -> core NURBS arrays, with the edge's own parameters kept.

B-spline and Bezier curves go over exactly, in their own parameters.  Conics (circles,
ellipses, hyperbolas, parabolas, and their ArcOf... forms) are built exactly by `core.conics`
with closed-form maps between the edge's parameter and the NURBS one.  Anything else (offset
curves, ...) is converted by OCC's edge-to-NURBS conversion; when that conversion changes the
parameterisation, reported parameters are mapped back to the edge's by projecting points, so
the report still speaks the edge's parameters.

An edge's Curve already carries the edge's (and so a document object's) Placement.
"""
import math

import FreeCAD
import numpy as np
import Part

from ..core import CurvatureField, CurvatureReport, NurbsCurve, conics
from ..core.curvature import PARAMETER_SLACK, fields as curvature_fields
from ..core.nurbs import DegenerateCurve, oriented
from ..core.offset import OffsetField

# Uneven fractions of the range at which a conversion is checked to keep the parameters: a
# conversion that differs only inside its spans agrees at evenly spaced points (a full circle's
# three 120-degree spans meet the angle at every sixth of the range).
PARAMETER_CHECKS = (0.0, 0.1, 0.27, 0.41, 0.63, 0.79, 0.93, 1.0)
INFINITE_PARAMETER = 1e100   # OCC's Precision::Infinite() is 2e100: an unbounded line or curve
CONICS = (Part.Circle, Part.Ellipse, Part.Hyperbola, Part.Parabola)
CONIC_NAMES = [c.__name__ for c in CONICS]
ZERO_LENGTH_EDGE = "degenerate edge: it has zero length"


def curve_and_range(shape):
    """(Part curve, first, last) of an edge, a one-edge shape, or a bare Part curve."""
    if isinstance(shape, Part.Shape):
        if shape.isNull():
            raise ValueError("analyze() got an empty (null) shape: pass an edge")
        edges = shape.Edges
        if len(edges) != 1:
            what = "no edge" if not edges else f"{len(edges)} edges: analyse them one by one"
            raise ValueError(f"analyze() takes one edge; this {shape.ShapeType} has {what}")
        edge = edges[0]
        if edge.Degenerated:   # a sphere's pole: no curve
            raise DegenerateCurve(ZERO_LENGTH_EDGE)
        first, last = edge.ParameterRange
        return edge.Curve, first, last
    if all(hasattr(shape, a) for a in ("FirstParameter", "LastParameter", "value", "toShape")):
        return shape, shape.FirstParameter, shape.LastParameter
    hint = ": pass its .Shape or one of its Edges" if hasattr(shape, "Shape") else ""
    raise TypeError(f"analyze() needs a Part.Edge or a Part curve, got "
                    f"{type(shape).__name__}{hint}")


def to_nurbs(curve, first, last):
    """(NurbsCurve, to_curve, from_curve) for a Part curve on [first, last]."""
    bounded = np.all(np.abs([first, last]) < INFINITE_PARAMETER)   # False for NaN too
    if not bounded or last <= first:
        raise ValueError(f"the curve has no finite parameter range ({first}, {last}): "
                         "trim it to an edge first")
    if isinstance(curve, (Part.BSplineCurve, Part.BezierCurve)):
        return _arrays(curve, first, last)
    if isinstance(curve, Part.ArcOfConic):        # the conic an ArcOf... trims
        curve = next(getattr(curve, name) for name in CONIC_NAMES if hasattr(curve, name))
    if isinstance(curve, CONICS):
        return _conic(curve, first, last)
    # The edge conversion is exact for conics (rational); Curve.toBSpline approximates.
    converted = Part.Edge(curve, first, last).toNurbs().Edges[0]
    target_range = converted.ParameterRange
    target = converted.Curve
    nurbs = _arrays(target, *target_range)[0]
    span = last - first
    if np.allclose(target_range, (first, last), rtol=0, atol=1e-12 * max(1.0, span)):
        scale = max(1e-300, float(np.ptp(nurbs.poles, axis=0).max()))
        samples = first + span * np.array(PARAMETER_CHECKS)
        gap = max((curve.value(u) - target.value(u)).Length for u in samples)
        if gap <= 1e-9 * scale:
            return nurbs, None, None
    return (nurbs, _mapper(curve, target, (first, last), target_range),
            _mapper(target, curve, target_range, (first, last)))


def _conic(curve, first, last):
    """(NurbsCurve, to_curve, from_curve) of a conic: exact, with closed-form parameter maps."""
    frame = [np.array(tuple(v), dtype=float) for v in (curve.Center, curve.XAxis, curve.YAxis)]
    if isinstance(curve, Part.Parabola):
        return conics.parabola_arc(*frame, curve.Focal, first, last), None, None
    if isinstance(curve, Part.Hyperbola):
        return conics.hyperbola_arc(*frame, curve.MajorRadius, curve.MinorRadius, first, last)
    if isinstance(curve, Part.Circle):
        return conics.ellipse_arc(*frame, curve.Radius, curve.Radius, first, last)
    return conics.ellipse_arc(*frame, curve.MajorRadius, curve.MinorRadius, first, last)


def _arrays(curve, first, last):
    """(NurbsCurve, to_curve, from_curve) of a B-spline or Bezier curve on [first, last]: the
    whole curve's poles with that domain (`NurbsCurve`), so a trim keeps the curve's own
    span polynomials, however short it is or close to a knot its ends fall (OCC's segment()
    would make a sliver span there, or refuse).  A periodic curve is unrolled over the
    periods the range reaches, the range moved by whole periods into the unrolled domain
    (the maps add them back).  Ends past the curve's range by rounding are its ends."""
    poles = np.array([tuple(p) for p in curve.getPoles()], dtype=float)
    weights = np.array(curve.getWeights(), dtype=float)
    degree = curve.Degree
    lo, hi = curve.FirstParameter, curve.LastParameter
    if isinstance(curve, Part.BezierCurve):
        knots, mults, periodic = [lo, hi], [degree + 1] * 2, False
    else:
        knots, mults, periodic = curve.getKnots(), curve.getMultiplicities(), curve.isPeriodic()
    shift, periods = 0.0, 1
    if periodic:
        period = hi - lo
        shift = period * math.floor((first - lo) / period)
        periods = max(1, math.ceil((last - shift - lo) / period - PARAMETER_SLACK))
        hi = lo + periods * period
    slack = PARAMETER_SLACK * (hi - lo)
    start, end = first - shift, last - shift
    if start < lo - slack or end > hi + slack:
        raise ValueError(f"the edge's range [{first!r}, {last!r}] runs outside its curve's "
                         f"[{curve.FirstParameter!r}, {curve.LastParameter!r}]")
    domain = (min(max(start, lo), hi), max(min(end, hi), lo))
    nurbs = NurbsCurve.from_knots_and_multiplicities(degree, knots, mults, poles, weights,
                                                     periodic, periods, domain).windowed()
    if shift == 0.0:
        return nurbs, None, None
    return nurbs, lambda u: np.asarray(u, dtype=float) - shift, \
        lambda u: np.asarray(u, dtype=float) + shift


def _mapper(source, target, source_range, target_range):
    """Parameter map source -> target through the points of `source` (arrays in and out).

    Projection on a periodic curve answers in one period and wraps at the seam; the answer is
    moved by whole periods next to the linear guess, which keeps it in target_range."""
    (s0, s1), (t0, t1) = source_range, target_range
    period = target.period() if target.isPeriodic() else None

    def mapped(u):
        u = np.asarray(u, dtype=float)
        out = np.full(u.shape, np.nan)
        for index, x in np.ndenumerate(u):
            if not np.isfinite(x):
                continue
            raw = target.parameter(source.value(float(x)))
            if period:
                guess = t0 + (x - s0) * (t1 - t0) / (s1 - s0)
                raw += period * round((guess - raw) / period)
            out[index] = raw
        return out
    return mapped


def analyze_shape(shape, name=None):
    result = analyze_shapes([shape], [name])[0]
    if isinstance(result, Exception):
        raise result
    return result


def analyze_shapes(shapes, names=None):
    """The CurvatureReport of each shape (an edge or a Part curve; names: None or one name
    each), the curvature fields of all of them computed together (`curvature.fields`): a
    report, or in its place the exception its analysis raised (ValueError for what the core
    cannot take: a degenerate edge, weights floating point cannot resolve, ...; TypeError
    for what is not a curve), so that one bad edge among many stops none of the others."""
    results, pending = [None] * len(shapes), []
    for k, (shape, name) in enumerate(zip(shapes, names or [None] * len(shapes))):
        try:
            curve, first, last = curve_and_range(shape)
            name = name or type(curve).__name__
            offset = _planar_offset(curve, first, last)
            if offset:
                results[k] = CurvatureReport(None, name=name, to_curve=offset[1],
                                             from_curve=offset[2], field=offset[0])
            else:
                pending.append((k, name, *to_nurbs(curve, first, last)))
        except Exception as error:      # (OCC's own errors among them)
            results[k] = error
    fields = curvature_fields([nurbs for _, _, nurbs, _, _ in pending])
    for (k, name, nurbs, to_curve, from_curve), field in zip(pending, fields):
        if isinstance(field, DegenerateCurve) and isinstance(shapes[k], Part.Shape):
            field = DegenerateCurve(ZERO_LENGTH_EDGE)  # found here, not by edge.Length: that
        if isinstance(field, Exception):              # integrates
            results[k] = field
            continue
        try:
            results[k] = CurvatureReport(nurbs, name=name, to_curve=to_curve,
                                         from_curve=from_curve, field=field)
        except Exception as error:
            results[k] = error
    return results


def _planar_offset(curve, first, last):
    """(OffsetField, to_curve, from_curve) of an offset of a planar curve in its own plane, or
    None for anything else (a 3-D offset goes through OCC's conversion)."""
    if not isinstance(curve, Part.OffsetCurve):
        return None
    basis, to_curve, from_curve = to_nurbs(curve.BasisCurve, first, last)
    direction = np.array(tuple(curve.OffsetDirection), dtype=float)
    normal = oriented(direction / np.linalg.norm(direction))
    try:     # in the plane normal to the direction (a straight basis has no plane of its own)
        field = CurvatureField(basis, normal)
    except ValueError:
        return None
    side = np.sign(direction @ normal)
    return OffsetField(field, curve.OffsetValue * side), to_curve, from_curve


def edges_of(obj, subnames=None):
    """[(label, edge)] of a document object's edges, or of the named sub-elements.

    A sub-element that is not an edge raises ValueError naming it."""
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull():
        raise ValueError(f"{obj.Label} has no shape to analyse")
    if not subnames:
        return [(f"{obj.Label}.Edge{i + 1}", e) for i, e in enumerate(shape.Edges)]
    result = []
    for sub in subnames:
        if not sub.startswith("Edge"):
            raise ValueError(f"{obj.Label}.{sub} is not an edge: select edges or whole objects")
        index = sub[len("Edge"):]
        if not index.isdigit() or not 1 <= int(index) <= len(shape.Edges):
            raise ValueError(f"{obj.Label}.{sub} does not exist ({obj.Label} has "
                             f"{len(shape.Edges)} edges): did its shape change?")
        result.append((f"{obj.Label}.{sub}", shape.getElement(sub)))
    return result


def source_links(source, where="make_comb"):
    """LinkSubList value of a macro API source (make_comb's, the Analyze command's): an
    object, (object, names) with names a string or a sequence of them, or a list of such."""
    if isinstance(source, FreeCAD.DocumentObject):
        return [source]
    if isinstance(source, tuple) and len(source) == 2 and isinstance(
            source[0], FreeCAD.DocumentObject) and _names(source[1]) is not None:
        return [(source[0], _names(source[1]))]
    if isinstance(source, (list, tuple)) and source:
        return [link for item in source for link in source_links(item, where)]
    raise TypeError(f"{where} needs a document object, (object, ['Edge1', ...]) or a list of "
                    f"them, got {source!r}; for a bare Part edge, Part.show(edge) first")


def placed_edges(links, frame=None):
    """[(name, edge)] of `source_links`' links, each edge placed by its object's containers
    (a Part, a Body) and then by `frame` (a Placement; None: global coordinates).
    Degenerated edges (a sphere's poles) have no curve and are left out."""
    named = []
    for link in links:
        obj, names = link if isinstance(link, tuple) else (link, [])
        placement = container_placement(obj)
        if frame is not None:
            placement = frame.multiply(placement)
        for name, edge in edges_of(obj, names or None):
            if edge.Degenerated:
                continue
            if not placement.isIdentity():
                edge = edge.copy()
                edge.Placement = placement.multiply(edge.Placement)
            named.append((name, edge))
    return named


def property_links(obj):
    """An object's Sources (a LinkSubList) as `source_links`' links: (object, names), or the
    object alone for all its edges ('' names all edges)."""
    links = []
    for linked, subnames in obj.Sources:
        names = [name for name in subnames if name]
        links.append((linked, names) if names else linked)
    return links


def links_document(links):
    """The document of the first of `source_links`' links (where a make_* adds its object)."""
    first = links[0]
    return (first if isinstance(first, FreeCAD.DocumentObject) else first[0]).Document


def _names(names):
    """Sub-element names as a list: from one string or a sequence of them; None otherwise."""
    if isinstance(names, str):
        return [names]
    if isinstance(names, (list, tuple)) and all(isinstance(n, str) for n in names):
        return list(names)
    return None


def container_placement(obj):
    """Placement from the frame obj's Placement is in (its container's: a Body, an App::Part)
    to global coordinates; identity at the document's top level and for objects without one."""
    if not hasattr(obj, "getGlobalPlacement") or not hasattr(obj, "Placement"):
        return FreeCAD.Placement()
    return obj.getGlobalPlacement().multiply(obj.Placement.inverse())
