# SPDX-License-Identifier: LGPL-2.1-or-later
"""Fairing an edge (issue 15): fa.fair.

The edge's curve is read as a non-rational B-spline in its own parameters, exactly: a B-spline
as it is (trimmed to the edge by OCC's segment, a periodic one opened at its seam), a Bezier
curve converted, degree 2 raised to 3 (the curvature's slope must be continuous within
a span).  The faired curve keeps that parameterisation, degree and knots.  Rational curves
(conics, weighted B-splines) are refused: a non-rational curve could not keep their ends'
curvature exactly; so are lines and polylines (degree 1: corners, no curvature).  The
fairing itself is core/fairing.py."""
import numpy as np
import Part

from .. import arguments
from ..core import fairing
from .adapter import curve_and_range
from .segments import part_bspline

ENERGY = "L^3 integral (dkappa/ds)^2 ds"
RATIONAL_WEIGHTS = 1e-12     # weights equal to this (relative) are a non-rational curve


class FairedPiece:
    """A monotone piece of the faired curve: u_range (parameters), trend, and its LCG's
    fitted slope (alpha) and R^2."""

    def __init__(self, piece):
        self.u_range = (piece.u0, piece.u1)
        self.trend, self.lcg_slope, self.lcg_r2 = piece.trend, piece.lcg_slope, piece.lcg_r2

    def __repr__(self):
        return (f"<FairedPiece u {self.u_range[0]:.6g}..{self.u_range[1]:.6g} {self.trend}, "
                f"LCG slope {self.lcg_slope:.4g}, R^2 {self.lcg_r2:.6f}>")


class Fairing:
    """What fa.fair returns.

    curve: the faired non-rational Part.BSplineCurve (the source's parameters, degree >= 3 and
    knots); source: the source as the B-spline that was faired; max_deviation: its largest
    distance from the source (dense samples, each to its closest point; <= tolerance);
    extrema_before, extrema_after: interior curvature extrema (exact analysis); kept: the
    parameters of the source's extrema kept; pieces: FairedPiece per monotone piece of the
    result (LCG slope and R^2); energy_before, energy_after: the scale-free ENERGY; report_before,
    report_after: their CurvatureReports; tolerance, keep_ends, alpha: the request."""

    def __init__(self, result, source, tolerance, keep_ends, alpha):
        self.result = result
        self.source = source
        self.curve = part_bspline(result.degree, result.knots, result.poles)
        self.max_deviation = result.max_deviation
        self.extrema_before, self.extrema_after = result.extrema_before, result.extrema_after
        self.kept = result.kept
        self.report_before, self.report_after = result.report_before, result.report_after
        self.pieces = [FairedPiece(p) for p in result.report_after.pieces]
        self.energy_before, self.energy_after = result.energy_before, result.energy_after
        self.energy = ENERGY
        self.tolerance, self.keep_ends, self.alpha = tolerance, keep_ends, alpha

    def summary(self):
        """A few lines for a report or the console."""
        lines = [f"Faired within {self.tolerance:.4g} (max deviation {self.max_deviation:.4g}), "
                 f"ends kept {self.keep_ends}" +
                 ("" if self.alpha is None else f", pulled toward alpha = {self.alpha:.4g}"),
                 f"  curvature extrema: {self.extrema_before} -> {self.extrema_after}",
                 f"  energy {self.energy}: {self.energy_before:.4g} -> {self.energy_after:.4g}"]
        lines += [f"  {p.trend:10s} LCG slope {p.lcg_slope:.4g}, R^2 {p.lcg_r2:.6f}"
                  for p in self.pieces]
        return "\n".join(lines)

    def __repr__(self):
        return (f"<Fairing extrema {self.extrema_before} -> {self.extrema_after}, max deviation "
                f"{self.max_deviation:.3g} (tolerance {self.tolerance:.3g})>")


def source_bspline(where, edge):
    """The edge's curve over the edge's range as a non-rational, non-periodic
    Part.BSplineCurve of degree >= 3 (module docstring); ValueError where it has none."""
    curve, first, last = curve_and_range(edge)
    if isinstance(curve, (Part.Line, Part.LineSegment)):
        raise ValueError(f"{where}: a line has no curvature to fair")
    if isinstance(curve, Part.BezierCurve):
        curve = curve.toBSpline(first, last)
    elif isinstance(curve, Part.BSplineCurve):
        curve = curve.copy()
    else:
        kind = type(curve).__name__
        converted = Part.Edge(curve, first, last).toNurbs().Edges[0]
        curve, (first, last) = converted.Curve, converted.ParameterRange
        if not isinstance(curve, Part.BSplineCurve):
            raise ValueError(f"{where}: a {kind} has no B-spline form to fair")
    weights = np.array(curve.getWeights(), dtype=float)
    if np.ptp(weights) > RATIONAL_WEIGHTS * np.max(np.abs(weights)):
        raise ValueError(f"{where}: the curve is rational (a conic or a weighted B-spline): "
                         "fairing makes non-rational curves, which could not keep its ends "
                         "exactly; approximate it by a non-rational B-spline first")
    if curve.isPeriodic():
        curve.setNotPeriodic()
    ends = curve.getMultiplicities()
    unclamped = min(ends[0], ends[-1]) <= curve.Degree     # (an opened periodic curve too)
    if unclamped or first > curve.FirstParameter or last < curve.LastParameter:
        curve.segment(first, last)       # clamped at the edge's ends
    if curve.Degree == 1:
        raise ValueError(f"{where}: a polyline (degree 1) has no curvature to fair, only "
                         "corners")
    if curve.Degree < 3:
        curve.increaseDegree(3)
    return curve


def request(where, tolerance, extrema, keep_ends, alpha):
    """A fairing request's arguments checked (freecad_aesthetic.arguments' rules) for the API
    function `where`: (tolerance, extrema, keep_ends, alpha)."""
    tolerance = arguments.real(where, "tolerance", tolerance, positive=True)
    if extrema is not None:
        extrema = arguments.whole(where, "extrema", extrema, 0)
    if keep_ends not in fairing.KEEP_ENDS:
        raise ValueError(f"{where}: keep_ends must be one of {fairing.KEEP_ENDS}, got "
                         f"{keep_ends!r}")
    return tolerance, extrema, keep_ends, arguments.real(where, "alpha", alpha, optional=True)


def fair(edge, tolerance, extrema=None, keep_ends="G2", alpha=None, progress=None):
    """fa.fair (freecad_aesthetic.fair's docstring)."""
    where = "fair"
    tolerance, extrema, keep_ends, alpha = request(where, tolerance, extrema, keep_ends, alpha)
    curve = source_bspline(where, edge)
    knots = np.repeat(curve.getKnots(), curve.getMultiplicities())
    poles = np.array([tuple(p) for p in curve.getPoles()], dtype=float)
    result = fairing.fair(curve.Degree, knots, poles, tolerance, extrema, keep_ends,
                          alpha=alpha, progress=progress)
    return Fairing(result, curve, tolerance, keep_ends, alpha)

