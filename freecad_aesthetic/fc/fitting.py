# SPDX-License-Identifier: LGPL-2.1-or-later
"""The nearest LAC to an edge or to measured points (issue 14): fa.fit_lac, fa.fit_lac_pieces.

An edge (or a Part curve, or a parameter range of one) is read as EDGE_SAMPLES points at equal
steps of arc length (OCC's discretize), so the fit is the L2 fit in arc length; points are
taken as they come, in order.  The core (core/lac_fit.py) fits in the points' plane; the
result's curve is built and verified as lac_hermite's segments are."""
import math

import FreeCAD
import numpy as np
import Part

from .. import arguments
from ..core import lac_fit
from ..core.hermite import InfeasibleHermite
from .adapter import curve_and_range
from .segments import part_bspline

EDGE_SAMPLES = 401
# The fitted curve's B-spline: lac_bspline's defaults but a relative curvature error of 1e-4
# (a fit that runs towards an inflection ends at 1e-5 of its start curvature, where 1e-5 of
# that is beyond the rounding of the spans there; the position stays within 1e-6 x chord),
# and end tangents within 1e-9 rad of the LAC's (its ends are no G1 data: a short, flat arc
# far from the origin keeps fewer digits of its end poles' offsets).
CURVE_TOLERANCE = {"curvature": 1e-4, "tangent": 1e-9}


def _vector(v):
    return FreeCAD.Vector(*map(float, v))


class LACFit:
    """What fa.fit_lac returns.

    alpha: the fitted LCG slope (or the one given: alpha_fixed; nan for a circular arc, which
    every alpha gives); alpha_error: its standard error from the residuals' scatter (0 when
    fixed; large where the data hardly determines alpha, as on a nearly circular arc); lam:
    lac.py's lam of the arc read from its higher-curvature end; start_curvature,
    end_curvature: signed about `normal` (the points' plane); length, turning (rad, signed
    about normal); start, start_tangent, end, end_tangent: the fitted arc's ends (the feet of
    the first and the last point) and unit tangents there; curve: a non-rational
    Part.BSplineCurve of the fitted LAC from start to end (degree 7, within CURVE_TOLERANCE of
    it: errors); distances: each point's distance to the fitted LAC (3-D: the part off the
    plane included), feet (n, 3): each point's closest point on it, max_deviation,
    rms_deviation; points_used; points (n, 3); fit: the core result (core.lac_fit.Fit)."""

    def __init__(self, result, points):
        """result: a core Fit whose B-spline builds (see `fit_lac`)."""
        self.fit = result
        shape = result.shape
        self.alpha, self.alpha_error, self.alpha_fixed = (
            result.alpha, result.alpha_error, result.alpha_fixed)
        self.lam = result.lam
        self.start_curvature, self.end_curvature = (float(k) for k in shape.curvature(
            np.array([0.0, 1.0])))
        self.length, self.turning = shape.length, shape.turn
        self.normal = _vector(result.normal)
        ends = result.to_world(shape.point(np.array([0.0, 1.0])))
        tangents = result.world_direction(shape.tangent_angle(np.array([0.0, 1.0])))
        self.start, self.end = _vector(ends[0]), _vector(ends[1])
        self.start_tangent, self.end_tangent = _vector(tangents[0]), _vector(tangents[1])
        self.distances = result.distances
        self.feet = result.to_world(shape.point(result.feet))
        self.max_deviation, self.rms_deviation = result.max_deviation, result.rms_deviation
        self.points, self.points_used = points, len(points)
        degree, knots, poles, self.errors = lac_fit.bspline_of(result, CURVE_TOLERANCE)
        self.curve = part_bspline(degree, knots, poles)

    def summary(self):
        """A few lines for a report or the console."""
        alpha = (f"alpha = {self.alpha:.4f} (given)" if self.alpha_fixed else
                 "alpha undetermined (a circular arc)" if self.fit.circular else
                 f"alpha = {self.alpha:.4f} +- {self.alpha_error:.2g}")
        return "\n".join([
            f"Nearest log-aesthetic curve to {self.points_used} points: {alpha}, "
            f"lambda = {self.lam:.4g}",
            f"  deviation: max {self.max_deviation:.4g}, rms {self.rms_deviation:.4g}",
            f"  curvature {self.start_curvature:.4g} -> {self.end_curvature:.4g} over "
            f"length {self.length:.4g}, turning {math.degrees(self.turning):.4g} deg",
        ])

    def __repr__(self):
        return (f"<LACFit alpha={self.alpha:.6g} max deviation {self.max_deviation:.3g}, "
                f"rms {self.rms_deviation:.3g}, {self.points_used} points>")


def source_points(where, source, u_range=None):
    """(points (n, 3), from an edge) of fit_lac's source: an edge, a one-edge shape or a Part
    curve sampled at EDGE_SAMPLES equal arc-length steps over u_range (None: all of it), or
    points: a sequence of FreeCAD vectors or an (n, 2) / (n, 3) array."""
    if isinstance(source, Part.Shape) or hasattr(source, "toShape"):
        curve, first, last = curve_and_range(source)
        if u_range is not None:
            if (not isinstance(u_range, (tuple, list)) or len(u_range) != 2):
                raise TypeError(f"{where}: u_range must be None or (u0, u1), got {u_range!r}")
            u0, u1 = (arguments.real(where, "u_range", u) for u in u_range)
            if not first <= u0 < u1 <= last:
                raise ValueError(f"{where}: u_range {u_range} must lie within the edge's "
                                 f"parameter range [{first:.6g}, {last:.6g}], u0 < u1")
            first, last = u0, u1
        edge = Part.Edge(curve, first, last)
        return np.array([tuple(p) for p in edge.discretize(Number=EDGE_SAMPLES)]), True
    if u_range is not None:
        raise ValueError(f"{where}: u_range applies to an edge or a curve, not to points")
    if isinstance(source, (list, tuple)) and source and all(
            all(hasattr(p, a) for a in "xyz") for p in source):
        return np.array([(p.x, p.y, p.z) for p in source], dtype=float), False
    try:
        points = np.asarray(source, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{where}: source must be a Part.Edge, a Part curve, or points (a "
                        f"list of vectors or an (N, 2) / (N, 3) array), got "
                        f"{type(source).__name__}") from None
    if points.ndim != 2 or points.shape[1] not in (2, 3):
        raise ValueError(f"{where}: points must be an (N, 2) or (N, 3) array, got shape "
                         f"{points.shape}")
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(len(points))])
    return points, False


def fit_lac(source, u_range=None, alpha=None, weights=None):
    """fa.fit_lac (freecad_aesthetic.fit_lac's docstring)."""
    where = "fit_lac"
    points, from_edge = source_points(where, source, u_range)
    alpha = arguments.real(where, "alpha", alpha, optional=True)
    if weights is not None:
        if from_edge:
            raise ValueError(f"{where}: weights apply to points; an edge is sampled evenly "
                             "in arc length")
        weights = arguments.array(where, "weights", weights,
                                  "None or one positive number per point")
    result = lac_fit.fit(points, alpha=alpha, weights=weights, where=where)
    try:
        return LACFit(result, points)
    except InfeasibleHermite as error:
        first = error
    # An arc that runs nearly to its inflection (or to zero radius) of an alpha whose
    # curvature is no polynomial there: fitted again, kept further from it.
    if abs(result.alpha * result.shape.log_ratio) > lac_fit.ARC_SINGULAR_STEP:
        result = lac_fit.fit(points, alpha=alpha, weights=weights, where=where,
                             singular_bound=lac_fit.ARC_SINGULAR_STEP)
        try:
            return LACFit(result, points)
        except InfeasibleHermite:
            pass
    raise InfeasibleHermite(
        f"{where}: the fitted LAC (alpha = {result.alpha:.4g}, curvature ratio "
        f"e^{abs(result.shape.log_ratio):.3g}) cannot be built as a B-spline: {first}",
        first.reason) from None


class FitPiece:
    """One monotone piece of fa.fit_lac_pieces: u_range (the edge's parameters), trend, the
    LCG's fitted slope and R^2 (from the curvature: fa.analyze's piece) and the fit's (from
    the position: an LACFit, or None with `error` saying why not)."""

    def __init__(self, piece, fit, error):
        self.u_range = (piece.u0, piece.u1)
        self.trend, self.lcg_slope, self.lcg_r2 = piece.trend, piece.lcg_slope, piece.lcg_r2
        self.fit, self.error = fit, error

    @property
    def alpha(self):
        return self.fit.alpha if self.fit is not None else math.nan

    def __repr__(self):
        found = (f"fit alpha {self.fit.alpha:.4g} (max deviation {self.fit.max_deviation:.3g})"
                 if self.fit is not None else f"no fit: {self.error}")
        return (f"<FitPiece u {self.u_range[0]:.6g}..{self.u_range[1]:.6g} {self.trend}, LCG "
                f"slope {self.lcg_slope:.4g}, {found}>")


def fit_lac_pieces(edge, alpha=None):
    """fa.fit_lac_pieces (freecad_aesthetic.fit_lac_pieces' docstring)."""
    from .adapter import analyze_shape
    report = analyze_shape(edge)
    pieces = []
    for piece in report.pieces:
        try:
            pieces.append(FitPiece(piece, fit_lac(edge, (piece.u0, piece.u1), alpha), None))
        except ValueError as error:   # FitError, InfeasibleHermite: this piece only
            pieces.append(FitPiece(piece, None, str(error)))
    return pieces
