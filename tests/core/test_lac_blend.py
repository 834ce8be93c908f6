# SPDX-License-Identifier: LGPL-2.1-or-later
"""core.lac_blend, the two-piece G2 LAC blend with alpha given (issue 13's kernel): blends
made from known pieces are recovered, and what is found is checked by finite differences of
its points, not by the solver's own equation: tangents and radii at the ends and on both
sides of the junction, and each piece's LCG a line of slope alpha."""
import math

import numpy as np
import pytest

from freecad_aesthetic.core import lac_blend as lb

def known_blend(rng):
    """(alpha, data, the generating pieces): random alpha in [-2, 3], turning, split and
    radii; the data is the ends of the two pieces made from them."""
    while True:
        alpha = rng.uniform(-2, 3)
        turn, f = rng.uniform(0.3, 2.5), rng.uniform(0.2, 0.8)
        r0, rm, r1 = np.exp(rng.uniform(-1.5, 1.5, 3))
        phi0 = rng.uniform(-math.pi, math.pi)
        z0 = complex(*rng.normal(size=2))
        first, second = lb.pieces_of(alpha, z0, phi0, r0, 0j, phi0 + turn, r1, f, math.log(rm))
        z1 = complex(second.point(second.turn))
        if np.isfinite(z1):
            return alpha, (z0, phi0, r0, z1, phi0 + turn, r1), (first, second, f)


def finite_difference_frame(piece, theta, h=1e-5):
    """(tangent angle, radius of curvature) of a piece's points at theta by central
    differences: angle of dz, |dz|^3 / (dz x d2z)."""
    z = piece.point(np.array([theta - h, theta, theta + h]))
    d1, d2 = (z[2] - z[0]) / (2 * h), (z[2] - 2 * z[1] + z[0]) / h ** 2
    return math.atan2(d1.imag, d1.real), abs(d1) ** 3 / (d1.real * d2.imag - d1.imag * d2.real)


@pytest.mark.parametrize("seed", range(40))
def test_a_known_blend_is_recovered(seed):
    rng = np.random.default_rng(seed)
    alpha, data, (first, second, f) = known_blend(rng)
    z0, phi0, r0, z1, phi1, r1 = data
    (found,) = lb.two_piece_blends(alpha, *data)
    chord = abs(z1 - z0)
    assert abs(found.junction - first.point(first.turn)) <= 1e-9 * chord
    assert found.f == pytest.approx(f, abs=1e-9)
    for mine, theirs in zip(found.pieces, (first, second)):
        assert mine.lam == pytest.approx(theirs.lam, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("seed", range(10))
def test_the_blend_meets_the_data_g2_by_finite_differences(seed):
    """The points' own tangent angle (by differences, extrapolated to the ends) meets the data
    and is continuous at the junction; their radius of curvature (by differences, inside the
    pieces, where no end's singularity spoils them) is the pieces' closed form, which meets
    the data's radii at the ends and is continuous at the junction."""
    rng = np.random.default_rng(1000 + seed)
    alpha, data, _ = known_blend(rng)
    z0, phi0, r0, z1, phi1, r1 = data
    (blend,) = lb.two_piece_blends(alpha, *data)
    first, second = blend.pieces
    chord = abs(z1 - z0)
    assert abs(complex(first.point(0.0)) - z0) <= 1e-12 * chord
    assert abs(complex(second.point(second.turn)) - z1) <= 10 * lb.ROOT_RTOL * chord

    def angle_at(piece, theta, inward, h=1e-4):
        near = finite_difference_frame(piece, theta + inward * h * piece.turn, 1e-6)[0]
        far = finite_difference_frame(piece, theta + 2 * inward * h * piece.turn, 1e-6)[0]
        return 2 * near - far
    for got, wanted in ((angle_at(first, 0.0, 1), phi0),
                        (angle_at(second, second.turn, -1), phi1),
                        (angle_at(first, first.turn, -1), angle_at(second, 0.0, 1))):
        assert math.remainder(got - wanted, 2 * math.pi) == pytest.approx(0, abs=1e-7)

    def radius(piece, theta):
        return piece.radius * float(piece.curve.radius(theta))
    for piece in blend.pieces:
        for theta in np.linspace(0.2, 0.8, 4) * piece.turn:
            assert finite_difference_frame(piece, theta, 1e-4)[1] == pytest.approx(
                radius(piece, theta), rel=1e-5)        # the differences' own error
    assert radius(first, 0.0) == pytest.approx(r0, rel=1e-12)
    assert radius(second, second.turn) == pytest.approx(r1, rel=1e-12)
    assert radius(first, first.turn) == pytest.approx(radius(second, 0.0), rel=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_each_piece_has_a_straight_lcg_of_slope_alpha(seed):
    """From the points alone: s by summing |dz|, rho = ds/dtheta by differences, and the LCG
    log(rho |ds/drho|) against log rho fitted by a line: slope alpha."""
    rng = np.random.default_rng(2000 + seed)
    alpha, data, _ = known_blend(rng)
    (blend,) = lb.two_piece_blends(alpha, *data)
    for piece in blend.pieces:
        theta = np.linspace(0.05, 0.95, 4001) * piece.turn
        z = piece.point(theta)
        s = np.concatenate([[0], np.cumsum(np.abs(np.diff(z)))])
        rho = np.gradient(s, theta)
        if np.ptp(np.log(rho)) < 0.05:
            continue                      # (nearly) a circle: its LCG is a point
        inner = slice(20, -20)            # one-sided differences at the ends
        x = np.log(rho)[inner]
        y = np.log(rho * np.abs(np.gradient(s, rho)))[inner]
        assert np.polyfit(x, y, 1)[0] == pytest.approx(alpha, abs=1e-3)


def test_bad_data_raises_value_errors():
    with pytest.raises(ValueError, match="turning"):
        lb.two_piece_blends(0.5, 0j, 0.0, 1.0, 1 + 0j, 0.0, 1.0)
    with pytest.raises(ValueError, match="radii"):
        lb.two_piece_blends(0.5, 0j, 0.0, -1.0, 1 + 0j, 1.0, 1.0)


def test_data_no_blend_meets_gives_none():
    """The end behind the start for a turning of 0.5 rad: no blend, an empty list (the API
    turns it into an InfeasibleHermite)."""
    assert lb.two_piece_blends(0.5, 0j, 0.0, 1.0, -1 + 0j, 0.5, 1.0) == []


def g3_data(rng):
    """(alpha, data) of one LAC (a blend G3 at its junction), split anywhere."""
    while True:
        alpha = rng.uniform(-2, 3)
        turn = rng.uniform(0.4, 2.4)
        r0, r1 = np.exp(rng.uniform(-1.2, 1.2, 2))
        whole = lb.piece_between(alpha, 0j, 0.0, r0, turn, r1)
        z1 = complex(whole.point(turn))
        if np.isfinite(z1):
            return alpha, (0j, 0.0, r0, z1, turn, r1)


@pytest.mark.parametrize("seed", range(8))
def test_with_alpha_free_g3_data_gives_back_its_alpha(seed):
    alpha, data = g3_data(np.random.default_rng(3000 + seed))
    blend, jump = lb.g3_blend(*data)
    assert blend.alpha == pytest.approx(alpha, abs=1e-9) and jump == 0.0
    assert abs(lb.slope_jump(blend, abs(data[3] - data[0]))) < 1e-9


def test_with_alpha_free_g2_data_gives_the_smallest_jump():
    """Data of a two-piece blend that is not G3: the chosen alpha's jump is no larger than
    that of the generating alpha, or of its neighbours on the grid."""
    alpha, data, _ = known_blend(np.random.default_rng(7))
    chord = abs(data[3] - data[0])
    blend, jump = lb.g3_blend(*data)
    assert abs(jump) == pytest.approx(abs(lb.slope_jump(blend, chord)), rel=1e-12)
    (generating,) = lb.two_piece_blends(alpha, *data)
    assert abs(jump) <= abs(lb.slope_jump(generating, chord)) + 1e-12
    for nearby in (blend.alpha - 0.05, blend.alpha + 0.05):
        found = lb.two_piece_blends(nearby, *data)
        assert not found or abs(jump) <= abs(lb.slope_jump(found[0], chord)) + 1e-12


# -- S-shaped data: pieces meeting at an inflection -------------------------------------------
@pytest.mark.parametrize("alpha", (-2.0, -1.0, -0.7, -0.5))
def test_inflection_offset_against_mpmath(alpha):
    """P* of the piece from radius 1 turning t to its inflection: the integral of
    rho e^(i psi) d psi, rho = (1 - psi / t)^gamma, gamma = 1 / (alpha - 1); with v = (1 - psi
    / t)^(1 + gamma) it is t m integral_0^1 e^(i t (1 - v^m)) dv, m = 1 / (1 + gamma), free of
    the singularity: mpmath at 30 digits."""
    import mpmath
    for turn in (0.3, 1.7, 3.0):
        with mpmath.workdps(30):
            m = 1 / (1 + mpmath.mpf(1) / (alpha - 1))
            exact = mpmath.quad(lambda v: turn * m * mpmath.expj(turn * (1 - v ** m)), [0, 1])
        assert complex(lb.inflection_offset(alpha, turn)) == pytest.approx(complex(exact),
                                                                           rel=1e-13)


def known_s_pair(rng, alpha):
    """(G2Data, generating (tA, tB, rA, rB, junction)) of an S blend of slope alpha made from
    two pieces ending at one inflection (random turnings, radii, direction), in the xy plane."""
    t_a, t_b = rng.uniform(0.3, 2.0, 2)
    r_a, r_b = np.exp(rng.uniform(-0.8, 0.8, 2))
    phi0 = rng.uniform(-1, 1)
    first = lb.inflection_piece(alpha, 0j, phi0, r_a, t_a)
    junction = first.end()
    phi1 = phi0 + t_a - t_b
    p1 = junction - lb.inflection_piece(alpha, 0j, phi1 + math.pi, r_b, t_b, True).end()
    data = lb.g2_data((0, 0), (math.cos(phi0), math.sin(phi0)), 1 / r_a, (p1.real, p1.imag),
                      (math.cos(phi1), math.sin(phi1)), -1 / r_b)
    return data, (t_a, t_b, r_a, r_b, junction)


@pytest.mark.parametrize("seed", range(10))
def test_a_clothoid_pair_is_recovered(seed):
    """G2 data of two clothoid pieces meeting at an inflection: alpha -1 (exactly: the
    clothoid's curvature is a polynomial there), the turnings and the junction to 1e-9."""
    data, (t_a, t_b, _, _, junction) = known_s_pair(np.random.default_rng(500 + seed), -1.0)
    blend, _ = lb.solve(data)
    assert blend.alpha == -1.0 and not blend.monotone
    assert blend.pieces[0].turn == pytest.approx(t_a, abs=1e-9)
    assert blend.pieces[1].turn == pytest.approx(t_b, abs=1e-9)
    world = data.to_world(np.array([blend.junction]))[0]
    assert abs(complex(world[0], world[1]) - junction) <= 1e-9 * data.hermite.chord


@pytest.mark.parametrize("alpha", (-2.5, -0.7))
def test_an_s_pair_of_any_negative_alpha_is_recovered(alpha):
    data, (t_a, *_) = known_s_pair(np.random.default_rng(7), alpha)
    blend, _ = lb.solve(data)
    assert blend.alpha == pytest.approx(alpha, abs=1e-9)
    assert blend.pieces[0].turn == pytest.approx(t_a, abs=1e-9)


def test_s_shaped_g2_data_fixes_alpha():
    data, _ = known_s_pair(np.random.default_rng(8), -1.0)
    with pytest.raises(lb.InfeasibleHermite, match="only alpha = -1 fits") as info:
        lb.solve(data, 0.5)
    assert info.value.reason == "s-shaped"


@pytest.mark.parametrize("alpha", (-1.0, -0.5, -2.0))
def test_the_g1_pair_is_point_symmetric_at_its_inflection(alpha):
    """G1 S data (the tangents of a known pair): the pieces' placed lam r^(alpha - 1) agree
    (one curve through the inflection), and by finite differences of the points the
    tangent is continuous there and the ends are met."""
    data, _ = known_s_pair(np.random.default_rng(9), -1.0)
    g1 = lb.g1_s_data(data.hermite.p0, data.hermite.t0, data.hermite.p1, data.hermite.t1)
    blend = lb.g1_s_blend(g1, alpha)
    first, second = blend.pieces
    assert first.lam * first.radius ** (alpha - 1) == pytest.approx(
        second.lam * second.radius ** (alpha - 1), rel=1e-12)
    assert abs(first.end() - second.end()) <= 1e-13
    assert abs(second.point(0.0) - 1) <= 1e-15 and first.point(0.0) == 0

    def angle(piece, theta, h=1e-7):
        d = piece.point(np.array([theta + h])) - piece.point(np.array([theta - h]))
        return math.atan2(d[0].imag, d[0].real)
    assert math.remainder(angle(first, first.turn * (1 - 1e-4)) - angle(
        second, second.turn * (1 - 1e-4)) - math.pi, 2 * math.pi) == pytest.approx(0, abs=1e-3)
    if alpha == -1:      # one clothoid: dkappa/ds does not jump
        assert abs(lb.s_slope_jump(blend)) <= 1e-12


# -- an end on a straight line ----------------------------------------------------------------
@pytest.mark.parametrize("alpha", (-1.0, -0.7, -2.0))
@pytest.mark.parametrize("seed", range(3))
def test_a_blend_ending_on_a_line_is_recovered(alpha, seed):
    """Two pieces, the second ending at its inflection (zero curvature: a straight neighbour
    there): the split and the junction radius recovered to 1e-9, from either end."""
    rng = np.random.default_rng(800 + seed)
    turn, f = rng.uniform(0.4, 2.5), rng.uniform(0.2, 0.8)
    r0, rm = np.exp(rng.uniform(-1, 1, 2))
    first, second = lb.pieces_of(alpha, 0j, 0.3, r0, 0j, 0.3 + turn, math.inf, f, math.log(rm))
    z1 = second.end()
    ends = ((0, 0), (math.cos(0.3), math.sin(0.3)), (z1.real, z1.imag),
            (math.cos(0.3 + turn), math.sin(0.3 + turn)))
    data = lb.g2_data(ends[0], ends[1], 1 / r0, ends[2], ends[3], 0.0)
    blend, _ = lb.solve(data, alpha)
    assert data.straight_end and not data.reversed
    assert blend.f == pytest.approx(f, abs=1e-9)
    assert blend.pieces[0].end_radius() * data.hermite.chord == pytest.approx(rm, rel=1e-9)
    backwards = lb.g2_data(ends[2], -np.array(ends[3]), 0.0, ends[0], -np.array(ends[1]),
                           -1 / r0)
    blend, _ = lb.solve(backwards, alpha)
    assert backwards.reversed and blend.f == pytest.approx(f, abs=1e-9)


def test_a_straight_end_needs_a_negative_alpha():
    data = lb.g2_data((0, 0), (1, 0), 1.0, (1, 1), (0, 1), 0.0)
    with pytest.raises(lb.InfeasibleHermite, match="alpha < 0") as info:
        lb.solve(data, 0.5)
    assert info.value.reason == "zero-curvature"
    with pytest.raises(lb.InfeasibleHermite, match="both end curvatures are zero"):
        lb.g2_data((0, 0), (1, 0), 0.0, (1, 1), (0, 1), 0.0)
