# SPDX-License-Identifier: LGPL-2.1-or-later
"""A two-piece G2 LAC blend (lac_blend.Blend) as one non-rational B-spline with verified error.

Each piece is cut into arcs of at most MAX_ARC_TURN of turning; an arc of an LAC of slope
alpha is the G1 Hermite LAC segment of alpha between its own ends (that segment is unique,
lac.py), so each arc is built and verified by lac_bspline.bspline_of (degree 7, C3 inside,
exact ends and end tangents, the LAC's curvature at its ends).  The arcs' B-splines are then
joined end to end into one: the next arc's parameter is scaled so that the first derivative
is continuous (the tangents agree to rounding), so the joint can be a knot of multiplicity
DEGREE - 1 (C1), whose poles are the two arcs' poles without the shared end pole.  At the
junction of the pieces the curvature agrees on both sides (each arc has the exact LAC
curvature at its ends), dkappa/ds jumps: G2.  Inside a piece the joints are G3.

Verified afterwards, on the arcs' own poles: end points exact, end tangents within
END_TANGENT_TOLERANCE, and each arc's end curvatures within END_CURVATURE_RTOL of the pieces'
closed form (at P0, P1 and on both sides of the junction).
"""
import math
from dataclasses import dataclass

import numpy as np

from . import lac, lac_bspline
from .hermite import InfeasibleHermite

DEGREE = lac_bspline.DEGREE
MAX_ARC_TURN = 3.0            # rad per arc: below pi, where the arc's G1 triangle ends
END_CURVATURE_RTOL = 1e-9


@dataclass
class Arc:
    """One arc of a piece, in world coordinates: ends, unit tangents there, turning, the
    radii (world lengths) at its ends, and which piece (0, 1) it belongs to."""
    start: np.ndarray
    start_tangent: np.ndarray
    end: np.ndarray
    end_tangent: np.ndarray
    turn: float
    radii: tuple
    piece: int


def arcs_of(data, blend):
    """The Arcs the pieces are cut into, from P0 to P1 (a piece placed from the far end read
    backwards): P0, P1, T0, T1 the data's own vectors, and the junction one vector shared by
    the arcs on both sides (an S blend's inflection, where both pieces end, the first's)."""
    arcs = []
    for number, piece in enumerate(blend.pieces):
        count = max(1, math.ceil(piece.turn / MAX_ARC_TURN))
        theta = np.linspace(0.0, piece.turn, count + 1)
        points = list(data.to_world(piece.point(theta)))
        with np.errstate(over="ignore"):
            radii = data.hermite.chord * piece.radius * np.exp(np.where(
                theta == piece.turn, piece.log_ratio, piece.curve.log_radius(theta)))
        tangents = [data.direction(piece.angle + t) for t in theta]
        if piece.from_end:
            points, radii, tangents = points[::-1], radii[::-1], [-t for t in tangents[::-1]]
        if arcs:    # the junction: the vectors the first piece ended with
            points[0], tangents[0] = arcs[-1].end, arcs[-1].end_tangent
        arcs += [Arc(points[i], tangents[i], points[i + 1], tangents[i + 1],
                     piece.turn / count, (radii[i], radii[i + 1]), number) for i in range(count)]
    arcs[0].start, arcs[0].start_tangent = data.hermite.p0, data.hermite.t0
    arcs[-1].end, arcs[-1].end_tangent = data.hermite.p1, data.hermite.t1
    return arcs


def bspline_of(data, blend, tolerance=None):
    """(degree, flat knots, world poles (n, 3), errors, junction parameter) of the blend
    (module docstring).  errors: position (of the chord), curvature (relative), alpha
    (absolute), tangent (rad) as lac_bspline.bspline_of's, the largest over the arcs, and
    end_curvature: the largest relative difference between an arc's end curvature and the
    pieces' closed form.  InfeasibleHermite (reason 'precision') when an arc cannot be built
    within the tolerance or its end curvature misses END_CURVATURE_RTOL."""
    arcs = arcs_of(data, blend)
    knots, poles, errors, joints = arcs_bspline(blend.alpha, arcs, data.hermite.chord, tolerance)
    first_piece_arcs = sum(arc.piece == 0 for arc in arcs)
    return DEGREE, knots, poles, errors, joints[first_piece_arcs - 1]


def arcs_bspline(alpha, arcs, chord, tolerance=None, end_curvature_rtol=END_CURVATURE_RTOL):
    """(flat knots, world poles, errors, parameters of the joints) of one B-spline through
    Arcs of LACs of slope alpha that meet end to end with equal tangents (bspline_of's
    errors; position relative to `chord`; the arcs' end curvatures within
    end_curvature_rtol)."""
    splines, errors, worst_end = [], {}, 0.0
    for arc in arcs:
        with np.errstate(divide="ignore"):
            log_ratio = float(np.log(arc.radii[1] / arc.radii[0]))
        segment = lac.segment_of_arc(alpha, arc.start, arc.start_tangent, arc.end,
                                     arc.end_tangent, arc.turn, log_ratio)
        degree, knots, poles, arc_errors = lac_bspline.bspline_of(segment, tolerance)
        poles = _snapped_end_curvatures(knots, poles, arc.radii)
        worst_end = max(worst_end, _end_curvature_miss(knots, poles, arc.radii))
        arc_errors["position"] *= segment.data.chord / chord
        for key, value in arc_errors.items():   # the largest (nan: a circular arc's alpha)
            known = [v for v in (errors.get(key, math.nan), value) if not math.isnan(v)]
            errors[key] = max(known) if known else math.nan
        splines.append((knots, poles))
    if not worst_end <= end_curvature_rtol:
        raise InfeasibleHermite(
            f"the B-spline misses the LAC's end curvatures by {worst_end:.2g} (relative, > "
            f"{end_curvature_rtol:g}): the curve is too extreme for double precision; "
            "choose another alpha", "precision")
    errors["end_curvature"] = worst_end
    knots, poles, joints = _joined(splines)
    return knots, poles, errors, joints


def _end_curvatures(knots, poles):
    """|kappa| of the clamped spline at its two ends, from the stored poles' differences next
    to each end (r' = Q0, r'' = (p - 1) (Q1 - Q0) / (u[p+1] - u[2]), Q the derivative's
    poles): evaluating through coordinates far larger than those differences would round
    away digits of a steep end's curvature."""
    p = DEGREE
    kappa = []
    for u, q in ((np.asarray(knots), poles), (-np.asarray(knots)[::-1], poles[::-1])):
        q0 = p * (q[1] - q[0]) / (u[p + 1] - u[1])
        q1 = p * (q[2] - q[1]) / (u[p + 2] - u[2])
        kappa.append((p - 1) / (u[p + 1] - u[2]) * np.linalg.norm(np.cross(q0, q1))
                     / np.linalg.norm(q0) ** 3)
    return kappa


def _snapped_end_curvatures(knots, poles, radii):
    """The poles with the third (and third last) pole's offset across the end tangent scaled
    so that the end curvature is 1 / radius to rounding: the curvature at a clamped end is
    proportional to that offset, and the spans next to a steep end leave ~1e-9 of it to the
    rounding of their short knot steps.  A change far below the position tolerance, that
    keeps the ends and end tangents."""
    poles = np.array(poles)
    for end, (kappa, radius) in zip((0, -1), zip(_end_curvatures(knots, poles), radii)):
        step = 1 if end == 0 else -1
        first, second, third = poles[end], poles[end + step], poles[end + 2 * step]
        tangent = (second - first) / np.linalg.norm(second - first)
        offset = third - second
        across = offset - (offset @ tangent) * tangent
        factor = 0.0 if radius == math.inf else 1 / (kappa * radius)   # an inflection: on the line
        poles[end + 2 * step] = third + across * (factor - 1)
    return poles


def _end_curvature_miss(knots, poles, radii):
    """Largest relative difference of the spline's curvature at its two ends from 1 / radius
    (at an inflection, radius inf: the curvature there times the other end's radius)."""
    kappa = _end_curvatures(knots, poles)
    return max(abs(k * r - 1) if r < math.inf else k * min(radii) for k, r in zip(kappa, radii))


def _joined(splines):
    """One B-spline from clamped ones that meet end to end with collinear end derivatives:
    each next one's parameter scaled for a continuous first derivative and shifted to start
    where the last ended; the joints knots of multiplicity DEGREE - 1.  (knots, poles,
    parameters of the joints)."""
    knots, poles = splines[0]
    knots, poles, joints = np.array(knots, dtype=float), np.array(poles), []
    for next_knots, next_poles in splines[1:]:
        before = np.linalg.norm(poles[-1] - poles[-2]) / (knots[-1] - knots[-DEGREE - 2])
        after = np.linalg.norm(next_poles[1] - next_poles[0]) / (
            next_knots[DEGREE + 1] - next_knots[0])
        shifted = knots[-1] + (np.asarray(next_knots) - next_knots[0]) * (after / before)
        joints.append(knots[-1])
        knots = np.concatenate([knots[:-DEGREE - 1], [knots[-1]] * (DEGREE - 1),
                                shifted[DEGREE + 1:]])
        poles = np.concatenate([poles[:-1], next_poles[1:]])
    return knots, poles, joints
