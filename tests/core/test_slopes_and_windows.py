# SPDX-License-Identifier: LGPL-2.1-or-later
"""The curvature slope dkappa/ds and the end tangents that the joins read, against closed
forms; a trimmed curve's window of knots and poles against the whole curve."""
import numpy as np
import pytest

from freecad_aesthetic.core import CurvatureReport, NurbsCurve
from helpers import (fd_curvature, nurbs_point, tcubic_bezier, tcubic_curvature,
                     tcubic_speed_squared)


@pytest.mark.parametrize("a, c", [(1.0, 0.0), (0.7, 0.4), (2.0, -1.3)])
def test_the_slope_of_the_t_cubic_is_its_closed_form_derivative(a, c):
    """dkappa/ds = (dkappa/dt) / |r'(t)|, dkappa/dt by central differences of the closed
    form kappa(t) (paper 000) and the speed from its closed form too."""
    t0, t1 = -1.5, 2.0
    poles = np.column_stack([tcubic_bezier(t0, t1, a, c), np.zeros(4)])
    report = CurvatureReport(NurbsCurve(3, [0] * 4 + [1] * 4, poles))
    t = np.linspace(t0, t1, 9)
    h = 1e-5
    slope = ((tcubic_curvature(t + h, a, c) - tcubic_curvature(t - h, a, c)) / (2 * h)
             / np.sqrt(tcubic_speed_squared(t, a, c)))
    np.testing.assert_allclose(report.curvature_slope((t - t0) / (t1 - t0)), slope,
                               rtol=1e-7, atol=1e-9 * np.abs(slope).max())


def test_a_3d_slope_is_that_of_the_unsigned_curvature():
    rng = np.random.default_rng(4)
    poles = rng.normal(size=(7, 3))
    knots = [0] * 4 + [0.3, 0.5, 0.8] + [1] * 4
    report = CurvatureReport(NurbsCurve(3, knots, poles))
    assert not report.planar
    u, h = np.array([0.1, 0.4, 0.65, 0.9]), 1e-6

    def kappa(x):
        return np.array([fd_curvature(lambda v: nurbs_point(knots, 3, poles, u=v), xi, 1e-4)
                         for xi in x])

    ds = report.arc_length(u + h) - report.arc_length(u - h)
    np.testing.assert_allclose(report.curvature_slope(u), (report.curvature(u + h)
                                                           - report.curvature(u - h)) / ds,
                               rtol=1e-6)
    np.testing.assert_allclose(np.abs(report.curvature(u)), kappa(u), rtol=1e-5)


def test_a_straight_span_has_no_slope():
    report = CurvatureReport(NurbsCurve(1, [0, 0, 1, 1], [[0, 0], [3, 4]]))
    assert report.curvature_slope([0.0, 0.5, 1.0]).tolist() == [0.0, 0.0, 0.0]


def test_end_tangents_are_one_sided_limits_where_the_end_poles_coincide():
    """A cubic with P0 = P1 starts with r' = 0: its tangent there is along P2 - P0."""
    poles = np.array([[0.0, 0, 0], [0, 0, 0], [1, 2, 0], [4, 2, 0]])
    start, end = CurvatureReport(NurbsCurve(3, [0] * 4 + [1] * 4, poles)).end_tangents()
    np.testing.assert_allclose(start, np.array([1, 2, 0]) / np.sqrt(5), atol=1e-15)
    np.testing.assert_allclose(end, [1, 0, 0], atol=1e-15)
    shifted = CurvatureReport(NurbsCurve(3, [0] * 4 + [1] * 4, poles[:, :2])).end_tangents()
    np.testing.assert_allclose(shifted[0], start, atol=1e-15)      # a 2-D curve: z = 0


def test_a_window_keeps_the_trimmed_curve_and_only_its_own_poles():
    rng = np.random.default_rng(9)
    degree, count = 3, 40
    knots = np.concatenate([[0] * degree, np.linspace(0, 1, count - degree + 1),
                            [1] * degree])
    poles, weights = rng.normal(size=(count, 3)), rng.uniform(0.5, 2, count)
    for lo, hi in [(0.31, 0.47), (knots[10], knots[14]), (0.0, 0.05), (0.97, 1.0)]:
        trimmed = NurbsCurve(degree, knots, poles, weights, domain=(lo, hi))
        window = trimmed.windowed()
        assert len(window.poles) < count and window.domain == trimmed.domain
        u = np.linspace(lo, hi, 31)
        np.testing.assert_allclose(window.point(u), trimmed.point(u), rtol=0, atol=1e-13)
        np.testing.assert_array_equal(window.breaks(), trimmed.breaks())
        whole, part = CurvatureReport(trimmed), CurvatureReport(window)
        assert part.length == pytest.approx(whole.length, rel=1e-12)
        assert [e.kind for e in part.extrema] == [e.kind for e in whole.extrema]
        np.testing.assert_allclose([e.u for e in part.extrema], [e.u for e in whole.extrema],
                                   rtol=0, atol=1e-10)
    assert NurbsCurve(degree, knots, poles).windowed().poles is poles     # nothing to cut


def test_the_end_of_the_domain_is_a_point_of_the_curve_not_a_rounding_past_it():
    """lo + (hi - lo) rounds past hi for these ends (an OCC line converted to NURBS in a
    real STEP file): the curve is undefined there, and its end point came out NaN."""
    lo, hi = -1.7478700666634113, 1.7478700666634088
    assert lo + (hi - lo) > hi
    report = CurvatureReport(NurbsCurve(1, [lo, lo, hi, hi], [[0.0, 0, 0], [2, 1, 0]]))
    np.testing.assert_allclose(report.points(np.array([lo, hi])), [[0, 0, 0], [2, 1, 0]],
                               rtol=0, atol=1e-14)
