"""nurbs.extended: the end spans' polynomials continued, against scipy's extrapolation of the
same B-spline (which continues the end spans' polynomials), in homogeneous coordinates."""
import numpy as np
import pytest
from scipy.interpolate import BSpline

from freecad_aesthetic.core.nurbs import NurbsCurve, extended


@pytest.mark.parametrize("degree, interior", [(2, [0.5, 1.0]), (3, [0.5, 1, 1, 1.7]),
                                              (5, [0.3, 1.1])])
def test_extended_continues_the_end_spans(degree, interior):
    rng = np.random.default_rng(degree)
    knots = np.concatenate([[0.0] * (degree + 1), interior, [2.0] * (degree + 1)])
    count = len(knots) - degree - 1
    curve = NurbsCurve(degree, knots, rng.uniform(-1, 1, (count, 2)),
                       rng.uniform(0.5, 2, count), origin=[5.0, -3.0])
    longer = extended(curve, -0.01, 2.02)
    assert longer.domain == (-0.01, 2.02)
    inside = np.linspace(0, 2, 101)
    np.testing.assert_allclose(longer.point(inside), curve.point(inside), rtol=0, atol=1e-14)
    outside = np.array([-0.01, -0.004, 2.007, 2.02])
    h = BSpline(knots, curve.homogeneous(), degree, extrapolate=True)(outside)
    np.testing.assert_allclose(longer.point(outside), curve.origin + h[:, :-1] / h[:, -1:],
                               rtol=0, atol=1e-13)


def test_extended_only_widens_a_clamped_domain():
    curve = NurbsCurve(2, [0, 0, 0, 1, 2, 2, 2], [(0, 0), (1, 1), (2, 0), (3, 1)])
    with pytest.raises(ValueError, match="widens"):
        extended(curve, 0.5, 2.0)
    unclamped = NurbsCurve(2, [0, 1, 2, 3, 4, 5, 6], [(0, 0), (1, 1), (2, 0), (3, 1)])
    with pytest.raises(ValueError, match="clamped"):
        extended(unclamped, 1.0, 5.0)
