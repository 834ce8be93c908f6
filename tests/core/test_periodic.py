"""Periodic curves in OCC's layout, unrolled by NurbsCurve.from_knots_and_multiplicities."""
import math

import numpy as np
import pytest
from scipy.interpolate import BSpline

from freecad_aesthetic.core import CurvatureReport, NurbsCurve


def periodic_curve(seed, degree, seam_mult, rational):
    rng = np.random.default_rng(seed)
    spans = int(rng.integers(2, 5))
    knots = np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 2.0, spans))]) - 1.0
    interior = rng.integers(1, degree + 1, spans - 1)
    mults = [seam_mult, *interior, seam_mult]
    count = sum(mults[:-1])
    poles = rng.uniform(-4, 4, (count, 2))
    weights = rng.uniform(0.3, 3.0, count) if rational else None
    return NurbsCurve.from_knots_and_multiplicities(degree, knots, mults, poles, weights,
                                                    periodic=True), knots


CASES = [(seed, degree, seam, rational) for seed in range(3) for degree in (1, 2, 3, 5)
         for seam in sorted({1, degree}) for rational in (False, True)]


def span_spline(curve, span):
    """scipy BSpline of the homogeneous curve reduced to the one knot span [knots[span],
    knots[span+1]]: evaluates that span's polynomial up to and including both its ends."""
    p = curve.degree
    return BSpline(curve.knots[span - p:span + p + 2], curve.homogeneous()[span - p:span + 1], p)


@pytest.mark.parametrize("seed, degree, seam_mult, rational", CASES)
def test_continuous_across_the_seam(seed, degree, seam_mult, rational):
    """A seam knot of multiplicity m leaves the homogeneous curve C^(degree - m) there."""
    curve, knots = periodic_curve(seed, degree, seam_mult, rational)
    assert curve.domain == (knots[0], knots[-1])
    lo, hi = curve.domain
    first = int(np.searchsorted(curve.knots, lo, side="right")) - 1
    last = int(np.searchsorted(curve.knots, hi, side="left")) - 1
    start, end = span_spline(curve, first), span_spline(curve, last)
    size = np.abs(curve.homogeneous()).max()
    for order in range(degree - seam_mult + 1):
        np.testing.assert_allclose(start(lo, nu=order), end(hi, nu=order), rtol=0,
                                   atol=1e-12 * size * (10 / (hi - lo)) ** order)


@pytest.mark.parametrize("degree, seam_mult", [(1, 1), (2, 1), (2, 2), (3, 1), (3, 3), (5, 5)])
def test_point_at_both_ends_of_a_periodic_curve(degree, seam_mult):
    curve, _ = periodic_curve(0, degree, seam_mult, rational=True)
    lo, hi = curve.domain
    np.testing.assert_allclose(curve.point(hi), curve.point(lo),
                               atol=1e-12 * np.abs(curve.poles).max())


@pytest.mark.parametrize("seed", range(3))
def test_periodic_curve_has_no_feature_at_a_smooth_seam(seed):
    curve, _ = periodic_curve(seed, 3, 1, rational=True)
    report = CurvatureReport(curve)
    lo, hi = report.domain
    assert report.curvature(lo) == pytest.approx(report.curvature(hi), rel=1e-9)
    assert all(lo < d.u < hi for d in report.discontinuities)


def test_uniform_periodic_cubic_interpolates_the_one_four_one_blends():
    """OCC's layout (checked against Part.BSplineCurve of FreeCAD 0.20): at knot j the
    uniform periodic cubic is (P[j] + 4 P[j+1] + P[j+2]) / 6, indices cyclic."""
    poles = np.array([(0, 0), (2, 0), (3, 2), (1, 3), (-1, 1)], dtype=float)
    n = len(poles)
    curve = NurbsCurve.from_knots_and_multiplicities(3, range(n + 1), [1] * (n + 1), poles,
                                                     periodic=True)
    for j in range(n + 1):
        blend = (poles[j % n] + 4 * poles[(j + 1) % n] + poles[(j + 2) % n]) / 6
        np.testing.assert_allclose(curve.point(j), blend, atol=1e-14)


def test_periodic_rational_circle():
    """OCC's periodic circle: 8 poles, double knots (mults 2, 2, 2, 2, 2)."""
    r = 1.7
    square = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)]
    weights = [1, math.sqrt(0.5)] * 4
    curve = NurbsCurve.from_knots_and_multiplicities(2, [0, 1, 2, 3, 4], [2] * 5,
                                                     r * np.array(square, float), weights,
                                                     periodic=True)
    u = np.linspace(0, 4, 81)
    np.testing.assert_allclose(np.linalg.norm(curve.point(u), axis=1), r, rtol=1e-14)
    np.testing.assert_allclose(curve.point(np.arange(5.0)), r * np.array(square)[[0, 2, 4, 6, 0]],
                               atol=1e-14)
    report = CurvatureReport(curve)
    np.testing.assert_allclose(report.curvature(u), 1 / r, rtol=1e-12)
    assert report.extrema == [] and report.discontinuities == []
    assert report.length == pytest.approx(2 * math.pi * r, rel=1e-12)
