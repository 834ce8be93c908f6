# SPDX-License-Identifier: LGPL-2.1-or-later
"""G2 blends of two log-aesthetic pieces of one slope alpha (issue 13's kernel, in the plane).

The data: end points z0, z1 (complex numbers), tangent angles phi0, phi1 and radii of
curvature r0, r1 > 0 of a curve that turns counter-clockwise (a clockwise one is its mirror
image), turning phi1 - phi0 = T in (0, 2 pi) along the blend.

Count.  A piece is a standard LAC (`lac.LogAestheticCurve`, rho(0) = 1) over [0, turn] placed
by a similarity: shape (lam, turn) and similarity (scale, rotation, translation), 6 numbers; two
pieces, 12.  Conditions: position, tangent and curvature at z0, at z1 and at the junction
(G2 there), 4 each: 12.  So with alpha given the system is square.

Reduction.  Start piece A at z0 (its similarity is then fixed: scale r0, rotation phi0) and
end piece B at z1.  Name the junction by its tangent angle phi_m = phi0 + f T (0 < f < 1) and
its radius r_m: piece A turns f T from radius r0 to r_m, piece B turns (1 - f) T from r_m to
r1, and an LAC of given alpha, turning and end radii is one curve: its lam follows from
rho(turn) = ratio, (alpha - 1) lam turn + 1 = ratio^(alpha - 1) (alpha = 1: lam turn = log
ratio).  Tangent and curvature match at both ends and at the junction by construction; what
is left is the position, one complex equation in the two real unknowns (f, log r_m):

    z0 + r0 e^(i phi0) P_A(f T) + r_m e^(i phi_m) P_B((1 - f) T) = z1,

P the standard curves' integrals.  It is solved by Newton's method (scipy's hybrid method)
from a grid of starts, in (logit f, log r_m) so that every iterate is a blend; each root is
polished to rounding and kept if its residual is below ROOT_RTOL of the chord.  Each piece is
an LAC, so its curvature is monotone: the blend has at most one curvature extremum, at the
junction, where the two pieces' trends differ.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import root
from scipy.special import expit

from .lac import LogAestheticCurve, _expm1_ratio

ROOT_RTOL = 1e-12                 # residual of a root, of the chord
STARTS_F = (0.15, 0.3, 0.5, 0.7, 0.85)
STARTS_LOG_RADIUS = (-2.0, -0.5, 0.0, 0.5, 2.0)   # offsets from the ends' mean log radius
SAME_ROOT = 1e-7                  # roots closer than this (in f and log r_m) are one


@dataclass(frozen=True)
class BlendPiece:
    """One LAC piece of a blend: the standard curve over [0, turn], placed at `start` with
    tangent angle `angle` and radius `radius` there (z(theta) = start + radius e^(i angle)
    P(theta))."""
    curve: LogAestheticCurve
    turn: float
    start: complex
    angle: float
    radius: float

    @property
    def lam(self):
        return self.curve.lam

    def point(self, theta):
        theta = np.asarray(theta, dtype=float)
        return self.start + self.radius * np.exp(1j * self.angle) * self.curve.integral(theta)

    def end_radius(self):
        return self.radius * float(self.curve.radius(self.turn))


@dataclass(frozen=True)
class Blend:
    """A two-piece G2 blend: its pieces, the junction's position f along the turning and its
    point, and the residual of the ends' position equation (of the chord)."""
    alpha: float
    pieces: tuple
    f: float
    junction: complex
    residual: float


def piece_between(alpha, start, angle, radius, turn, end_radius):
    """The LAC piece of slope alpha from (start, angle, radius) turning `turn` > 0 to radius
    `end_radius`."""
    log_ratio = math.log(end_radius / radius)
    lam = log_ratio * float(_expm1_ratio((alpha - 1) * log_ratio)) / turn
    return BlendPiece(LogAestheticCurve(alpha, lam), turn, complex(start), angle, radius)


def pieces_of(alpha, z0, phi0, r0, z1, phi1, r1, f, log_radius):
    """(piece A, piece B) meeting at phi0 + f T with radius e^log_radius; piece B placed so
    that it starts where A ends (its end is then where the position equation puts it)."""
    turn = phi1 - phi0
    radius = math.exp(log_radius)
    first = piece_between(alpha, z0, phi0, r0, f * turn, radius)
    junction = complex(first.point(f * turn))
    second = piece_between(alpha, junction, phi0 + f * turn, radius, (1 - f) * turn, r1)
    return first, second


def two_piece_blends(alpha, z0, phi0, r0, z1, phi1, r1, every=False):
    """The two-piece G2 blends of slope alpha found from the grid of starts (module
    docstring), tried from the middle out: the first found, or with `every` all of them,
    sorted by f; a list of Blend (empty when none is found)."""
    chord = abs(z1 - z0)
    turn = phi1 - phi0
    if not (chord > 0 and 0 < turn < 2 * math.pi and r0 > 0 and r1 > 0):
        raise ValueError("two_piece_blends: needs distinct ends, a turning in (0, 2 pi) and "
                         "positive radii")

    def unpack(x):
        return float(expit(x[0])), float(x[1])

    def residual(x):
        f, log_radius = unpack(x)
        if not (0 < f < 1 and abs(log_radius) < 700):
            return [1e3, 1e3]
        try:                 # an iterate outside every LAC's reach is far from a root
            with np.errstate(all="ignore"):
                _, second = pieces_of(alpha, z0, phi0, r0, z1, phi1, r1, f, log_radius)
                miss = (complex(second.point(second.turn)) - z1) / chord
        except (ValueError, OverflowError, ZeroDivisionError):
            return [1e3, 1e3]
        if not np.isfinite(miss):
            return [1e3, 1e3]
        return [miss.real, miss.imag]

    middle = 0.5 * (math.log(r0) + math.log(r1))
    found = []
    starts = sorted(((f, offset) for f in STARTS_F for offset in STARTS_LOG_RADIUS),
                    key=lambda start: abs(start[0] - 0.5) + abs(start[1]) / 4)
    for f, offset in starts:
        if found and not every:
            break
        start = [math.log(f / (1 - f)), middle + offset]
        result = root(residual, start, method="hybr", options={"xtol": 1e-15})
        miss = float(np.hypot(*residual(result.x)))
        if not miss <= ROOT_RTOL:
            continue
        f_root, log_radius = unpack(result.x)
        if any(abs(f_root - b.f) < SAME_ROOT and abs(log_radius - math.log(
                b.pieces[0].end_radius())) < SAME_ROOT for b in found):
            continue
        pieces = pieces_of(alpha, z0, phi0, r0, z1, phi1, r1, f_root, log_radius)
        found.append(Blend(float(alpha), pieces, f_root, pieces[1].start, miss))
    return sorted(found, key=lambda b: b.f)
