# SPDX-License-Identifier: LGPL-2.1-or-later
"""The nearest-LAC fit (core/lac_fit.py, issue 14) against facts it cannot share a bug with:
points of known LACs from lac.py's tangent-angle form (a different parametrisation and
quadrature), the clothoid from scipy's Fresnel integrals, seeded noise of known size, a
brute-force search over alpha for curves that are no LAC, and similarity invariance."""
import math

import numpy as np
import pytest
from scipy.interpolate import BSpline
from scipy.special import fresnel

from freecad_aesthetic.core import lac, lac_fit, tcubic
from freecad_aesthetic.core.lac_fit import FitError

ALPHAS = (-2.0, -1.0, 0.0, 0.5, 1.0, 2.0, 4.0)
SHAPES = ((1.5, 1.0), (3.0, 2.0), (0.7, 0.4), (2.0, 4.0))     # (log radius ratio, turning)


def lac_points(alpha, log_ratio, turn, n=400):
    """Points of the standard LAC piece (radius 1 to e^log_ratio over `turn`) by lac.py's
    theta-form integral, and its lam."""
    curve, _ = lac.standard_segment(alpha, turn, log_ratio)
    z = curve.integral(np.linspace(0.0, turn, n))
    return np.column_stack([z.real, z.imag]), curve.lam


def chord(points):
    return float(np.linalg.norm(points[-1] - points[0]))


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("log_ratio, turn", SHAPES)
def test_known_lac_points_are_recovered(alpha, log_ratio, turn):
    points, lam = lac_points(alpha, log_ratio, turn)
    fit = lac_fit.fit(points)
    assert fit.alpha == pytest.approx(alpha, abs=1e-4)
    assert fit.max_deviation < 1e-6 * chord(points)
    assert fit.lam == pytest.approx(lam, rel=1e-4)
    assert fit.shape.turn == pytest.approx(turn, rel=1e-6)
    assert abs(fit.shape.log_ratio) == pytest.approx(log_ratio, rel=1e-5)


@pytest.mark.parametrize("start, end", [(0.2, 1.8), (0.8, 2.5), (1.0, 1.6)])
def test_clothoid_from_fresnel_integrals(start, end):
    """The clothoid x = C(t), y = S(t) (curvature pi t): alpha = -1."""
    s, c = fresnel(np.linspace(start, end, 500))
    fit = lac_fit.fit(np.column_stack([c, s]))
    assert fit.alpha == pytest.approx(-1.0, abs=1e-4)
    assert fit.max_deviation < 1e-6 * math.hypot(c[-1] - c[0], s[-1] - s[0])
    assert fit.shape.curvature(0.0) == pytest.approx(math.pi * start, rel=1e-6)
    assert fit.shape.curvature(1.0) == pytest.approx(math.pi * end, rel=1e-6)


@pytest.mark.parametrize("alpha", (-2.0, -1.0, 0.0, 0.5, 1.0, 2.0))
@pytest.mark.parametrize("log_ratio, turn", ((1.5, 1.0), (3.0, 2.0)))
def test_noisy_points(alpha, log_ratio, turn):
    """Gaussian noise of 1e-4 x chord: alpha within 0.05, the RMS deviation the noise (the
    normal distance of 2-D noise has the per-coordinate sigma), the standard error honest."""
    points, _ = lac_points(alpha, log_ratio, turn, n=1000)
    sigma = 1e-4 * chord(points)
    rng = np.random.default_rng(int(100 * alpha + 10 * log_ratio) % 997)
    fit = lac_fit.fit(points + rng.normal(0.0, sigma, points.shape))
    assert fit.alpha == pytest.approx(alpha, abs=0.05)
    assert sigma / 2 < fit.rms_deviation < 2 * sigma
    assert abs(fit.alpha - alpha) < 5 * fit.alpha_error


@pytest.mark.parametrize("scale", (1e-3, 1.0, 1e3))
def test_similarity_invariance(scale):
    points, _ = lac_points(0.5, 2.0, 1.5, n=300)
    rng = np.random.default_rng(7)
    noisy = points + rng.normal(0.0, 1e-3, points.shape)
    reference = lac_fit.fit(noisy)
    rotation = np.exp(0.7j)
    z = (noisy[:, 0] + 1j * noisy[:, 1]) * rotation * scale + (123.4 - 56.7j) * scale
    moved = lac_fit.fit(np.column_stack([z.real, z.imag]))
    assert moved.alpha == pytest.approx(reference.alpha, abs=1e-6)
    assert moved.max_deviation == pytest.approx(scale * reference.max_deviation, rel=1e-6)
    assert moved.rms_deviation == pytest.approx(scale * reference.rms_deviation, rel=1e-6)


def bspline_distances(points, knots, poles, degree):
    """Each point's distance to a B-spline: nearest of dense samples, then Newton on the
    spline's own derivatives (scipy's BSpline)."""
    curve = BSpline(knots, poles, degree)
    first, second = curve.derivative(1), curve.derivative(2)
    u = np.linspace(knots[0], knots[-1], 20001)
    dense = curve(u)
    points = np.column_stack([points, np.zeros(len(points))]) if points.shape[1] == 2 else points
    at = u[np.argmin(np.linalg.norm(points[:, None, :] - dense[None], axis=2), axis=1)]
    for _ in range(6):
        offset = curve(at) - points
        d1, d2 = first(at), second(at)
        slope = np.sum(d1 * d1, axis=1) + np.sum(offset * d2, axis=1)
        step = -np.sum(offset * d1, axis=1) / slope
        at = np.clip(at + step, knots[0], knots[-1])
    return np.linalg.norm(curve(at) - points, axis=1)


def brute_force(points, alphas):
    return {a: lac_fit.fit(points, alpha=a).rms_deviation for a in alphas}


def ellipse_arc():
    """A quarter of an ellipse, vertex to vertex (monotone curvature, no LAC)."""
    t = np.linspace(0.0, math.pi / 2, 400)
    return np.column_stack([2.0 * np.cos(t), np.sin(t)])


def tcubic_arc():
    """The T-cubic of a = 1 between G1 data (paper 000: monotone curvature, not an LAC)."""
    poles = np.array(tcubic.hermite((0, 0, 0), (1, 0, 0), (1, 0.6, 0), (0.2, 1, 0), a=1.0,
                                    c=0.0).segment.poles)[:, :2]
    t = np.linspace(0.0, 1.0, 400)[:, None]
    return ((1 - t) ** 3 * poles[0] + 3 * (1 - t) ** 2 * t * poles[1]
            + 3 * (1 - t) * t ** 2 * poles[2] + t ** 3 * poles[3])


@pytest.mark.parametrize("points", [ellipse_arc(), tcubic_arc()], ids=["ellipse", "tcubic"])
def test_not_an_lac_best_alpha_and_honest_deviation(points):
    """The free fit is at least as close as any alpha of a grid, near the grid's best, and its
    deviation is what the points' distances to its own B-spline (dense) say."""
    fit = lac_fit.fit(points)
    step = 0.25
    grid = brute_force(points, np.arange(round(fit.alpha / step) * step - 1.0,
                                         round(fit.alpha / step) * step + 1.01, step))
    best = min(grid, key=grid.get)
    assert fit.rms_deviation <= grid[best] * (1 + 1e-6)
    assert abs(fit.alpha - best) <= step
    assert fit.max_deviation > 1e-5 * chord(points)       # no LAC: a real deviation
    degree, knots, poles, _ = lac_fit.bspline_of(fit)
    distances = bspline_distances(points, knots, poles, degree)
    assert np.max(np.abs(distances - fit.distances)) < 1e-6 * chord(points)


def test_alpha_given_is_kept():
    points, _ = lac_points(1.0, 2.0, 1.5)
    fit = lac_fit.fit(points, alpha=0.0)
    assert fit.alpha == 0.0 and fit.alpha_fixed and fit.alpha_error == 0.0
    assert fit.max_deviation > 1e-4 * chord(points)       # the wrong alpha shows
    assert lac_fit.fit(points, alpha=1.0).max_deviation < 1e-6 * chord(points)


def test_tilted_plane_and_weights():
    points, _ = lac_points(-1.0, 2.0, 1.5)
    axes = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0]
    space = np.column_stack([points, np.zeros(len(points))]) @ axes.T + [5.0, -2.0, 9.0]
    fit = lac_fit.fit(space, weights=np.linspace(1.0, 3.0, len(points)))
    assert fit.alpha == pytest.approx(-1.0, abs=1e-4)
    assert abs(abs(fit.normal @ axes[:, 2]) - 1) < 1e-9
    assert fit.max_deviation < 1e-6 * chord(points)


def test_bspline_runs_from_foot_to_foot_on_the_lac():
    points, _ = lac_points(2.0, 2.5, 5.0)       # more than pi: three arcs
    fit = lac_fit.fit(points)
    degree, knots, poles, errors = lac_fit.bspline_of(fit)
    assert np.allclose(poles[0, :2], points[0], atol=1e-9)
    assert np.allclose(poles[-1, :2], points[-1], atol=1e-9)
    assert np.max(bspline_distances(points, knots, poles, degree)) < 1e-6 * chord(points)
    assert errors["position"] <= 1e-6 and errors["tangent"] <= 1e-12


@pytest.mark.parametrize("points, match", [
    (np.zeros((4, 2)), "at least 5"),
    (np.column_stack([np.linspace(0, 1, 20), 2 * np.linspace(0, 1, 20)]), "straight line"),
    (np.array([[0, 0], [1, 0.1], [2, 0.3], [1.5, 0.2], [3, 0.8], [4, 1.5], [5, 2.5]]),
     "not in order"),
    (np.column_stack([np.cos(np.linspace(0, 3, 30)), np.sin(np.linspace(0, 3, 30)),
                      0.2 * np.sin(np.linspace(0, 6, 30))]), "not planar"),
    (np.array([[0, 0], [1, np.nan], [2, 1], [3, 2], [4, 4]]), "NaN"),
    (np.ones((10, 4)), r"\(N, 2\) or \(N, 3\)"),
])
def test_bad_points_raise_a_clear_value_error(points, match):
    with pytest.raises(FitError, match=match):
        lac_fit.fit(points)
    assert issubclass(FitError, ValueError)


def test_shuffled_points_are_out_of_order():
    points, _ = lac_points(0.0, 2.0, 1.5, n=60)
    order = np.random.default_rng(5).permutation(len(points))
    with pytest.raises(FitError, match="not in order"):
        lac_fit.fit(points[order])


def test_bad_weights():
    points, _ = lac_points(0.0, 2.0, 1.5, n=60)
    with pytest.raises(FitError, match="weights"):
        lac_fit.fit(points, weights=np.ones(59))
    with pytest.raises(FitError, match="weights"):
        lac_fit.fit(points, weights=-np.ones(60))


def test_circular_arc_has_no_alpha():
    t = np.linspace(0.2, 1.9, 200)
    points = np.column_stack([3 * np.cos(t), 3 * np.sin(t)])
    fit = lac_fit.fit(points)
    assert fit.circular and math.isnan(fit.alpha) and fit.alpha_error == math.inf
    assert fit.max_deviation < 1e-12 and fit.shape.curvature(0.5) == pytest.approx(1 / 3)
    degree, knots, poles, _ = lac_fit.bspline_of(fit)
    assert np.max(bspline_distances(points, knots, poles, degree)) < 1e-6 * chord(points)
    assert lac_fit.fit(points, alpha=1.5).alpha == 1.5
