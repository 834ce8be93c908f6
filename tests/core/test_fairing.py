# SPDX-License-Identifier: LGPL-2.1-or-later
"""Fairing (issue 15) in the core, checked independently of the module: distances by a bounded
scalar search on the source (scipy, not the module's Newton feet), curvature extrema by the
sign changes of finite-difference curvature at dense points (helpers), ends by the stored
poles, the LCG by the exact analysis of the result."""
import math

import numpy as np
import pytest
from scipy.interpolate import BSpline, insert
from scipy.optimize import minimize_scalar

from freecad_aesthetic.core import lac
from freecad_aesthetic.core.fairing import FairingError, fair
from freecad_aesthetic.core.lac_bspline import bspline_of
from helpers import nurbs_fd_curvature, tcubic_bezier
from freecad_aesthetic.core import NurbsCurve

CHORD = 100.0
MOVE = 1e-3 * CHORD          # the perturbation
TOLERANCE = 0.02
NORMAL = (0.0, 0.0, 1.0)


def refined(degree, knots, poles, spans):
    """The same curve with knots inserted at equal steps until it has `spans` spans (scipy)."""
    knots, poles = np.asarray(knots, dtype=float), np.asarray(poles, dtype=float)
    for u in np.linspace(knots[0], knots[-1], spans + 1)[1:-1]:
        columns = [insert(u, (knots, poles[:, j], degree)) for j in range(poles.shape[1])]
        knots = columns[0][0]
        poles = np.column_stack([c[1][:len(knots) - degree - 1] for c in columns])
    return knots, poles


def tcubic_spline(t0=0.2, t1=1.6, spans=10):
    """A 100 mm piece of the T-cubic (monotone curvature on t > 0) as a 10-span cubic."""
    bezier = np.array(tcubic_bezier(t0, t1), dtype=float)
    bezier = bezier / np.linalg.norm(bezier[-1] - bezier[0]) * CHORD
    knots, poles = refined(3, [0.0] * 4 + [1.0] * 4, bezier, spans)
    return knots, np.column_stack([poles, np.zeros(len(poles))])


def perturbed(poles, indices=(3, 5, 7), signs=(1, 1, -1), move=MOVE):
    """Poles moved along the control polygon's normals."""
    moved = poles.copy()
    for i, sign in zip(indices, signs):
        along = poles[i + 1] - poles[i - 1]
        normal = np.array([-along[1], along[0], 0.0]) / np.linalg.norm(along[:2])
        moved[i] += sign * move * normal
    return moved


def fd_extrema(knots, poles, degree=3, per_span=200):
    """The number of sign changes of d|kappa|/du at dense points (finite differences)."""
    curve = NurbsCurve(degree, knots, poles)
    u = np.linspace(knots[0], knots[-1], per_span * (len(np.unique(knots)) - 1) + 1)[1:-1]
    kappa = np.abs([nurbs_fd_curvature(curve, x) for x in u])
    slope = np.diff(kappa)
    significant = np.abs(slope) > 1e-9 * np.max(np.abs(slope))
    signs = np.sign(slope[significant])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


def distance(source_knots, source_poles, knots, poles, samples=600):
    """Largest distance of the curve's points from the source: each point's nearest point on
    the source by a bounded scalar search around the best of dense source points."""
    source = BSpline(source_knots, source_poles, 3)
    curve = BSpline(knots, poles, 3)
    grid = np.linspace(source_knots[0], source_knots[-1], 4001)
    dense = source(grid)
    step = grid[1] - grid[0]
    worst = 0.0
    for point in curve(np.linspace(knots[0], knots[-1], samples)):
        u0 = grid[np.argmin(np.linalg.norm(dense - point, axis=1))]
        lo, hi = max(grid[0], u0 - step), min(grid[-1], u0 + step)
        found = minimize_scalar(lambda u: np.linalg.norm(source(u) - point), bounds=(lo, hi),
                                method="bounded", options={"xatol": 1e-13})
        worst = max(worst, float(found.fun))
    return worst


@pytest.fixture(scope="module")
def wiggly():
    knots, poles = tcubic_spline()
    return knots, perturbed(poles)


def test_the_perturbed_source_has_extra_extrema(wiggly):
    knots, poles = tcubic_spline()
    assert fd_extrema(knots, poles) == 0
    assert fd_extrema(*wiggly) >= 2


@pytest.mark.parametrize("keep_ends", ["G0", "G1", "G2"])
def test_perturbation_recovered(wiggly, keep_ends):
    knots, poles = wiggly
    result = fair(3, knots, poles, TOLERANCE, extrema=0, keep_ends=keep_ends, normal=NORMAL)
    assert result.extrema_before >= 2 and result.extrema_after == 0
    assert fd_extrema(result.knots, result.poles) == 0
    measured = distance(knots, poles, result.knots, result.poles)
    assert measured <= TOLERANCE
    assert result.max_deviation == pytest.approx(measured, rel=1e-3)
    fixed = {"G0": 1, "G1": 2, "G2": 3}[keep_ends]
    assert np.array_equal(result.knots, knots)
    # the ends' position, tangent and curvature depend only on these poles and the knots
    assert np.array_equal(result.poles[:fixed], poles[:fixed])
    assert np.array_equal(result.poles[-fixed:], poles[-fixed:])
    assert result.energy_after < result.energy_before


def test_automatic_extrema_removes_the_wiggles(wiggly):
    result = fair(3, *wiggly, TOLERANCE, normal=NORMAL)
    assert result.extrema_after == 0
    assert distance(*wiggly, result.knots, result.poles) <= TOLERANCE


def test_automatic_extrema_keeps_a_significant_one():
    """Across t = 0 the T-cubic has a curvature maximum of its own: the wiggles go, it stays."""
    knots, poles = tcubic_spline(-1.0, 1.4, spans=12)
    assert fd_extrema(knots, poles) == 1
    moved = perturbed(poles, indices=(4, 5, 11), signs=(1, 1, -1))
    assert fd_extrema(knots, moved) >= 3
    result = fair(3, knots, moved, TOLERANCE, normal=NORMAL)
    assert result.extrema_after == 1 == fd_extrema(result.knots, result.poles)
    assert result.report_after.extrema[0].u == pytest.approx(1.0 / 2.4, abs=0.01)   # t = 0
    assert distance(knots, moved, result.knots, result.poles) <= TOLERANCE


def test_too_small_a_tolerance_says_one_that_works():
    knots, poles = tcubic_spline(spans=12)
    moved = perturbed(poles, indices=(3, 4, 5), signs=(1, -1, 1))
    with pytest.raises(FairingError, match="tolerance") as caught:
        fair(3, knots, moved, TOLERANCE, extrema=0, normal=NORMAL)
    enough = caught.value.smallest_tolerance
    assert enough > TOLERANCE
    result = fair(3, knots, moved, 1.05 * enough, extrema=0, normal=NORMAL)
    assert fd_extrema(result.knots, result.poles) == 0
    assert distance(knots, moved, result.knots, result.poles) <= 1.05 * enough


@pytest.mark.parametrize("scale", [1e-3, 1e3])
def test_scale_and_motion_invariance(wiggly, scale):
    knots, poles = wiggly
    base = fair(3, knots, poles, TOLERANCE, extrema=0, normal=NORMAL)
    angle = 0.7
    rotation = np.array([[math.cos(angle), -math.sin(angle), 0],
                         [math.sin(angle), math.cos(angle), 0], [0, 0, 1]])
    shift = np.array([123.0, -45.0, 6.0]) * scale
    moved = fair(3, knots, scale * poles @ rotation.T + shift, scale * TOLERANCE, extrema=0,
                 normal=NORMAL)
    back = ((moved.poles - shift) / scale) @ rotation
    assert np.max(np.abs(back - base.poles)) <= 1e-9 * CHORD
    assert moved.max_deviation == pytest.approx(scale * base.max_deviation, rel=1e-9)
    assert moved.energy_after == pytest.approx(base.energy_after, rel=1e-9)


def test_lcg_straight_after_fairing_a_noisy_lac():
    data = (np.zeros(3), np.array([math.cos(0.3), math.sin(0.3), 0.0]),
            np.array([CHORD, 0.0, 0.0]), np.array([math.cos(0.9), -math.sin(0.9), 0.0]))
    degree, knots, poles, _ = bspline_of(lac.hermite(*data, 1.0))
    rng = np.random.default_rng(5)
    noisy = poles.copy()
    noisy[5:-5, :2] += rng.normal(scale=1e-4 * CHORD, size=(len(poles) - 10, 2))
    assert fd_extrema(knots, noisy, degree) >= 2
    result = fair(degree, knots, noisy, 0.05, extrema=0, normal=NORMAL)
    assert result.extrema_after == 0
    (piece,) = result.report_after.pieces
    assert piece.lcg_r2 >= 0.999
    toward = fair(degree, knots, noisy, 0.05, extrema=0, normal=NORMAL, alpha=1.0)
    (piece,) = toward.report_after.pieces
    assert piece.lcg_r2 >= 0.999 and abs(piece.lcg_slope - 1.0) < 0.2


def test_a_space_curve():
    knots, poles = tcubic_spline()
    poles = perturbed(poles)
    poles[:, 2] = 0.02 * poles[:, 0] ** 2 / CHORD       # out of every plane
    result = fair(3, knots, poles, TOLERANCE, extrema=0)
    assert not result.report_after.planar and result.extrema_after == 0
    assert distance(knots, poles, result.knots, result.poles) <= TOLERANCE


@pytest.mark.parametrize("change, message", [
    ({"degree": 2}, "degree >= 3"),
    ({"tolerance": 0.0}, "positive length"),
    ({"tolerance": math.nan}, "positive length"),
    ({"extrema": -1}, "whole number"),
    ({"extrema": 1.5}, "whole number"),
    ({"extrema": 40}, "at most"),
    ({"keep_ends": "G3"}, "keep_ends"),
    ({"alpha": math.inf}, "alpha"),
])
def test_bad_requests(wiggly, change, message):
    knots, poles = wiggly
    arguments = {"degree": 3, "knots": knots, "poles": poles, "tolerance": TOLERANCE,
                 **change}
    with pytest.raises(ValueError, match=message):
        fair(**arguments)


def test_bad_curves(wiggly):
    knots, poles = wiggly
    bad = poles.copy()
    bad[5, 0] = math.nan
    with pytest.raises(ValueError, match="finite"):
        fair(3, knots, bad, TOLERANCE)
    line = np.column_stack([np.linspace(0, CHORD, len(poles)), np.zeros((len(poles), 2))])
    with pytest.raises(ValueError, match="straight"):
        fair(3, knots, line, TOLERANCE)
