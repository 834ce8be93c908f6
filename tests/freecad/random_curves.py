# SPDX-License-Identifier: LGPL-2.1-or-later
"""Seeded random B-splines of every kind OCC accepts (shared by the join and chain tests)."""
import FreeCAD
import numpy as np
import Part

V = FreeCAD.Vector


def random_bspline(rng, degree, planar, rational):
    """(curve, knots, poles): a clamped B-spline on [0, 1] of `degree` with 2..8 more poles
    than degree + 1 (normal, at a scale of 1e-3..1e3), simple inner knots, weights in
    [0.5, 2] when rational; z = 0 when planar."""
    count = degree + 1 + int(rng.integers(2, 8))
    poles = rng.normal(size=(count, 3)) * 10.0 ** rng.uniform(-3, 3)
    if planar:
        poles[:, 2] = 0.0
    weights = list(rng.uniform(0.5, 2, count)) if rational else [1.0] * count
    inner = count - degree + 1
    knots = [0.0, *np.sort(rng.uniform(0.1, 0.9, inner - 2)), 1.0]
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(*p) for p in poles], [degree + 1, *[1] * (inner - 2),
                                                           degree + 1], knots, False, degree,
                                   weights)
    return curve, knots, poles
