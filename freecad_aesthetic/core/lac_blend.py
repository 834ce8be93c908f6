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

With alpha free the blends form a one-parameter family (12 conditions, 13 unknowns).  The
choice (`g3_blend`): the alpha where dkappa/ds does not jump at the junction (the blend is G3
inside), else the alpha of the smallest jump (along ALPHA_GRID, then refined).  A blend that
is G3 at its junction is one LAC (same alpha, and the two pieces' lam agree once scaled to a
common radius), so there every split point of that LAC is a root: the two-piece solve
degenerates next to that alpha (its jump is good to about 1e-5 only).  `one_lac` finds that
alpha exactly instead, from the single LAC's end position (its end radius and turning fix
its lam for each alpha), and is tried first.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar, root
from scipy.special import expit

from .lac import LogAestheticCurve, _expm1_ratio

ROOT_RTOL = 1e-12                 # residual of a root, of the chord
STARTS_F = (0.15, 0.3, 0.5, 0.7, 0.85)
STARTS_LOG_RADIUS = (-2.0, -0.5, 0.0, 0.5, 2.0)   # offsets from the ends' mean log radius
SAME_ROOT = 1e-7                  # roots closer than this (in f and log r_m) are one
MAX_EVALUATIONS = 120             # per start: a root converges in far fewer
ALPHA_GRID = tuple(np.linspace(-3.0, 5.0, 33).tolist())   # where g3_blend looks for alpha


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
        result = root(residual, start, method="hybr", options={"xtol": 1e-15,
                                                               "maxfev": MAX_EVALUATIONS})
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


def slope_jump(blend, chord):
    """The jump of dkappa/ds at the junction, (B's - A's) x chord^2 (unit-free): zero where
    the blend is G3 inside.  A placed piece of radius r rho(theta) has dkappa/ds =
    -lam rho^(-1 - alpha) / r^2."""
    first, second = blend.pieces
    ratio = first.end_radius() / first.radius
    before = -first.lam * ratio ** (-1 - blend.alpha) / first.radius ** 2
    after = -second.lam / second.radius ** 2
    return (after - before) * chord ** 2


def g3_blend(z0, phi0, r0, z1, phi1, r1, alphas=ALPHA_GRID):
    """The blend of the alpha that makes it G3 inside, or the smallest jump of dkappa/ds at
    the junction (module docstring): (Blend, jump), None when no alpha of the grid gives a
    blend.  First the single LAC (`one_lac`, G3 wherever it is split), then the two-piece
    blends along the grid."""
    for bracket in zip(alphas, alphas[1:]):
        one = one_lac(z0, phi0, r0, z1, phi1, r1, bracket)
        if one is not None:
            return one, 0.0
    chord = abs(z1 - z0)

    def solved(alpha):
        found = two_piece_blends(alpha, z0, phi0, r0, z1, phi1, r1)
        return found[0] if found else None

    def jump(alpha):
        blend = solved(alpha)
        return math.nan if blend is None else slope_jump(blend, chord)
    values = [jump(a) for a in alphas]
    finite = [(abs(j), a) for a, j in zip(alphas, values) if math.isfinite(j)]
    if not finite:
        return None
    _, best = min(finite)
    step = alphas[1] - alphas[0]
    result = minimize_scalar(lambda x: abs(_finite(jump(x))), bounds=(best - step, best + step),
                             method="bounded", options={"xatol": 1e-10})
    return solved(result.x), jump(result.x)


def one_lac(z0, phi0, r0, z1, phi1, r1, bracket):
    """The blend that is one LAC (G3 inside: any split of it is a two-piece blend, so the
    two-piece roots degenerate there and its alpha is found this way instead): the alpha in
    `bracket` whose single LAC from (z0, phi0, r0) turning phi1 - phi0 to radius r1 ends at
    z1, as a Blend split at half its turning; None if there is none."""
    turn, chord = phi1 - phi0, z1 - z0

    def end(alpha):
        with np.errstate(all="ignore"):
            piece = piece_between(alpha, z0, phi0, r0, turn, r1)
            return complex(piece.point(turn))

    def side(alpha):         # where the end lies across the chord
        miss = end(alpha)
        return (((miss - z0) / chord).imag if np.isfinite(miss) else math.nan)
    a, b = bracket
    if not side(a) * side(b) < 0:
        return None
    alpha = brentq(side, a, b, xtol=1e-14, rtol=4 * np.finfo(float).eps)
    miss = abs(end(alpha) - z1) / abs(chord)
    if not miss <= ROOT_RTOL:
        return None
    whole = piece_between(alpha, z0, phi0, r0, turn, r1)
    middle = math.log(whole.radius * float(whole.curve.radius(turn / 2)))
    pieces = pieces_of(alpha, z0, phi0, r0, z1, phi1, r1, 0.5, middle)
    return Blend(float(alpha), pieces, 0.5, pieces[1].start, miss)


def _finite(x):
    return x if math.isfinite(x) else 1e30
