"""FreeCAD Part geometry -> core NURBS arrays, with the edge's own parameters kept.

B-spline and Bezier curves go over exactly, in their own parameters.  Anything else (circles,
ellipses, offset curves, ...) is converted by OCC's edge-to-NURBS conversion (exact, rational,
for conics); when that conversion changes
the parameterisation (a circle's angle is not a rational B-spline parameter), reported
parameters are mapped back to the edge's by projecting points, so the report still speaks the
edge's parameters.
"""
import numpy as np
import Part

from ..core import CurvatureReport, NurbsCurve

PARAMETER_CHECKS = 7   # points at which a conversion is checked to keep the parameters


def curve_and_range(shape):
    """(Part curve, first, last) of an edge, a one-edge shape, or a bare Part curve."""
    if isinstance(shape, Part.Shape):
        edges = shape.Edges
        if len(edges) != 1:
            raise ValueError(f"analyze() takes one edge; this {shape.ShapeType} has "
                             f"{len(edges)}: analyse its Edges one by one")
        edge = edges[0]
        if edge.isNull() or edge.Length <= 0:
            raise ValueError("degenerate edge: it has zero length")
        first, last = edge.ParameterRange
        return edge.Curve, first, last
    if all(hasattr(shape, a) for a in ("FirstParameter", "LastParameter", "value", "toShape")):
        return shape, shape.FirstParameter, shape.LastParameter
    raise TypeError(f"analyze() needs a Part.Edge or a Part curve, got {type(shape).__name__}")


def to_nurbs(curve, first, last):
    """(NurbsCurve, to_curve, from_curve) for a Part curve on [first, last]."""
    if not (np.isfinite(first) and np.isfinite(last)) or last <= first:
        raise ValueError(f"the curve has no finite parameter range ({first}, {last}): "
                         "trim it to an edge first")
    if isinstance(curve, Part.BSplineCurve):
        bspline = curve
        if (first, last) != (curve.FirstParameter, curve.LastParameter):
            bspline = curve.copy()
            bspline.segment(first, last)
    elif isinstance(curve, Part.BezierCurve) and (first, last) == (0.0, 1.0):
        bspline = curve
    else:
        # The edge conversion is exact for conics (rational); Curve.toBSpline approximates.
        bspline = Part.Edge(curve, first, last).toNurbs().Edges[0].Curve
    nurbs = _arrays(bspline)
    lo, hi = nurbs.domain
    samples = np.linspace(first, last, PARAMETER_CHECKS)
    if np.allclose((lo, hi), (first, last), rtol=0, atol=1e-12 * max(1.0, abs(last - first))):
        scale = max(1e-300, float(np.ptp(nurbs.poles, axis=0).max()))
        gap = max((curve.value(u) - bspline.value(u)).Length for u in samples)
        if gap <= 1e-9 * scale:
            return nurbs, None, None
    return nurbs, _mapper(curve, bspline), _mapper(bspline, curve)


def _arrays(curve):
    poles = np.array([tuple(p) for p in curve.getPoles()], dtype=float)
    weights = np.array(curve.getWeights(), dtype=float)
    degree = curve.Degree
    if isinstance(curve, Part.BezierCurve):
        knots = np.repeat([0.0, 1.0], degree + 1)
        return NurbsCurve(degree, knots, poles, weights)
    return NurbsCurve.from_knots_and_multiplicities(
        degree, curve.getKnots(), curve.getMultiplicities(), poles, weights,
        periodic=curve.isPeriodic())


def _mapper(source, target):
    """Parameter map source -> target through the points of `source` (vectorised)."""
    def mapped(u):
        u = np.asarray(u, dtype=float)
        flat = [target.parameter(source.value(float(x))) if np.isfinite(x) else np.nan
                for x in u.ravel()]
        return np.array(flat, dtype=float).reshape(u.shape)
    return mapped


def analyze_shape(shape, name=None):
    curve, first, last = curve_and_range(shape)
    nurbs, to_curve, from_curve = to_nurbs(curve, first, last)
    return CurvatureReport(nurbs, name=name or type(curve).__name__, to_curve=to_curve,
                           from_curve=from_curve)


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
        result.append((f"{obj.Label}.{sub}", shape.getElement(sub)))
    return result
