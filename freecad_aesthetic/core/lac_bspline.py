# SPDX-License-Identifier: LGPL-2.1-or-later
"""An LAC segment (lac.LACSegment) as a non-rational B-spline with verified error (issue 5).

The spans are degree-7 Hermite interpolants of the LAC's exact derivatives r, r', r'', r''' at
the knots, in a common parameter, so the B-spline is C3 there (G2 everywhere, with the exact
curvature and its slope at every knot) and meets the G1 data exactly at its ends; a C3 joint of
degree 7 has multiplicity 4, an exact knot removal from the Bezier form (by blossoms).

Two parameters, as neither suits every alpha: arc length s, in which the clothoid is entire (an
alpha < 1 curve is smooth in s up to its inflection), and the tangent angle theta, in which
the logarithmic spiral is entire (rho = e^(lam theta); in s it has a branch point at s = -1 /
lam, close to a span where the radius grows fast).  Both are built and the one with fewer poles
is kept.

The LAC is smooth on the scale of its turning and of its log-radius change, so knots sit at
equal steps of theta + log(rho / rho_start): a geometric progression in rho where the curvature
changes fast, even in theta where the curve is nearly circular.  After construction the
B-spline is evaluated densely (scipy's BSpline and its derivatives) against the LAC at the same
parameter (Chebyshev points per span), and the span count grows (by the convergence order, at
most 4x; 2x when the curvature is not monotone) until the position, curvature and alpha errors
are within MARGIN of their tolerances and |kappa| is monotone.
"""
import dataclasses
import math

import numpy as np
from scipy.interpolate import BSpline

from .hermite import InfeasibleHermite, angle_between
from .lac import _expm1_ratio, _log1p_ratio

DEGREE = 7
ORDER = 3                 # derivatives matched at each knot: r .. r'''; DEGREE = 2 ORDER + 1
DEFAULT_TOLERANCE = {"position": 1e-6,   # times the chord
                     "curvature": 1e-5,  # relative to the LAC's curvature there
                     "alpha": 0.01}      # absolute, in the pointwise LCG slope
# Hermite spans of degree p: position error ~ h^(p+1), curvature (r'') ~ h^(p-1), alpha
# (r'''') ~ h^(p-3)
CONVERGENCE_ORDER = {"position": DEGREE + 1, "curvature": DEGREE - 1, "alpha": DEGREE - 3}
FIRST_STEP = 2.0          # theta + log rho per span to start with
MAX_SPANS = 128
SAMPLES_PER_SPAN = 24
END_TANGENT_TOLERANCE = 1e-12   # rad: Precision::Angular, OCC's G1 test
MARGIN = 0.8              # refine to this share of the tolerance: samples can miss a peak by ~10%


def bspline_of(segment, tolerance=None):
    """(degree, flat knots, poles (n, 3) in world coordinates, achieved errors) for an LACSegment,
    from P0 to P1, in arc length or tangent angle (whichever needs fewer poles).
    tolerance: a dict overriding DEFAULT_TOLERANCE's entries (and "tangent", the end tangents'
    END_TANGENT_TOLERANCE, for a curve whose ends are no G1 data).  errors: {position (relative to
    the chord), curvature (relative), alpha (absolute; nan for the circular arc, where alpha is
    undefined; not required below a log curvature ratio of tolerance curvature / alpha, where
    rounding swamps it and the curvature tolerance leaves it open), tangent (largest end
    tangent angle, rad)}, measured densely on the world poles.

    The spans are built in the data's normalised frame (P0 at the origin, unit chord), so
    nothing depends on where the data sits; the world poles start and end at P0, P1 exactly,
    with the second and the last but one pole on the data's tangent lines.

    InfeasibleHermite (reason 'precision') where no B-spline meets the tolerance, the end
    tangents to END_TANGENT_TOLERANCE and a monotone |kappa| (a curvature ratio near the bound
    of the region; end poles too close together for their coordinates' digits to hold the
    tangent); monotonicity is not asked of a segment whose whole curvature ratio is within
    the curvature tolerance (a circular arc within the tolerance).  A segment that ends at
    its inflection (alpha < 0 on the region's bound, or a piece of an S-shaped blend) is
    built where its curvature is a polynomial of arc length there (alpha = -1, -1/2, ...,
    `_polynomial_at_inflection`); InfeasibleHermite for any other alpha."""
    if _inflection(segment) and not _polynomial_at_inflection(segment.alpha):
        raise InfeasibleHermite(
            f"this LAC piece of alpha = {segment.alpha:g} ends at its inflection, where its "
            f"curvature falls to zero as (distance)^{-1 / segment.alpha:.4g}, which polynomial "
            "spans do not follow to the tolerance; inflections are built for alpha = -1 (the "
            "clothoid) and alpha = -1/2, -1/3, ..., where that power is whole", "precision")
    tolerance = dict(DEFAULT_TOLERANCE, **(tolerance or {}))
    end_tangent = tolerance.pop("tangent", END_TANGENT_TOLERANCE)
    wanted = {k: MARGIN * v for k, v in tolerance.items()}
    normalised = dataclasses.replace(segment, data=_normalised(segment.data))
    # A construction in each parameter at the fewest spans tried (the second only if the
    # first misses: it cannot need fewer poles); only the one closer to the tolerance is
    # refined, the other too only if that one fails.
    spans = (max(2, math.ceil(2 * normalised.turn / FIRST_STEP)) if _inflection(segment) else
             max(1, math.ceil(_measure(normalised, normalised.turn) / FIRST_STEP)))
    if spans > MAX_SPANS:   # (a curvature ratio of e^5000 asked for 2500 spans and 2 s)
        raise InfeasibleHermite(
            f"the curvature along this LAC segment of alpha = {segment.alpha:g} changes by a "
            f"factor of e^{segment.log_ratio:.4g}: more than the {MAX_SPANS} spans a B-spline "
            "is given would be needed; move the end angles away from the region's bound or "
            "choose another alpha", "precision")
    first = {}
    for parameter in (ArcLength,) if _inflection(segment) else (ArcLength, TangentAngle):
        first[parameter] = _attempt(normalised, segment.data, wanted, parameter, spans)
        if first[parameter][0] == 1.0:
            break
    results = []
    for parameter in sorted(first, key=lambda p: first[p][0]):
        result = _refined(normalised, segment.data, wanted, parameter, spans, first[parameter])
        if result[1] is not None:
            results.append(result)
            if result[0] == 1.0:
                break
    if not results:
        raise InfeasibleHermite(
            f"the curvature along this LAC segment of alpha = {segment.alpha:g} changes by a "
            f"factor of e^{segment.log_ratio:.4g}, beyond what double precision holds; move "
            "the end angles away from the region's bound or choose another alpha", "precision")
    degree, knots, poles, errors, monotone = min(
        results, key=lambda r: (not r[1][4], r[0] > 1.0, len(r[1][2])))[1]
    # A nearly circular arc (log_ratio below curvature / alpha tolerance) has an LCG slope that
    # its curvature tolerance leaves undetermined, and rounding swamps kappa_s: alpha is waived.
    waived = {"alpha"} if segment.log_ratio <= tolerance["curvature"] / tolerance["alpha"] else set()
    misses = [f"{k} error {errors[k]:.2g} > {tolerance[k]:.2g}" for k in tolerance
              if not errors[k] <= tolerance[k] and k not in waived]
    if not errors["tangent"] <= end_tangent:
        misses.append(f"end tangent off by {errors['tangent']:.2g} rad")
    # Within the curvature tolerance of a circular arc the trend is not asked (a curvature
    # ratio of 1 + 1e-13 from nearly symmetric data is below what double precision shows).
    if not monotone and segment.log_ratio > tolerance["curvature"]:
        misses.append("|kappa| not monotone")
    if misses or not np.all(np.isfinite(poles)):
        raise InfeasibleHermite(
            f"the data is numerically too close to the bound of what an LAC B-spline of "
            f"alpha = {segment.alpha:g} resolves in double precision ({'; '.join(misses)}); "
            "move the larger end angle away from the region's bound or choose another alpha", "precision")
    return degree, knots, poles, errors


def _inflection(segment):
    """Whether the segment ends at its inflection (alpha < 0 on the region's bound, or an S
    blend's piece): its curvature falls to zero there as (distance in s)^(1 / |alpha|), so
    it is built in arc length only, on knots graded towards that end, and its curvature
    errors are relative to its largest curvature (module docstring of lac_inflection)."""
    return segment.log_ratio == math.inf


def _polynomial_at_inflection(alpha):
    """Whether an LAC of slope alpha < 0 has a curvature polynomial in arc length next to its
    inflection: (1 - s / s*)^(1 / |alpha|) with a whole exponent."""
    exponent = -1 / alpha
    return alpha < 0 and abs(exponent - round(exponent)) <= 1e-9 * exponent


def _normalised(data):
    """The data in its own normalised frame: P0 = 0, P1 = e1 = x, e2 = y (hermite.py)."""
    def flat(v):
        return np.array([v @ data.e1, v @ data.e2, 0.0])
    x, y, z = np.eye(3)
    return dataclasses.replace(data, p0=np.zeros(3), p1=x.copy(), t0=flat(data.t0),
                               t1=flat(data.t1), normal=z, e1=x, e2=y, chord=1.0)


def _to_world(poles, data):
    """Normalised poles -> world: exact ends, the neighbouring poles on the tangent lines."""
    world = data.to_world(poles[:, :2])
    world[0], world[-1] = data.p0, data.p1
    world[1] = data.p0 + data.chord * np.linalg.norm(poles[1] - poles[0]) * data.t0
    world[-2] = data.p1 - data.chord * np.linalg.norm(poles[-1] - poles[-2]) * data.t1
    return world


def _attempt(segment, world, wanted, parameter, spans):
    """(excess, result) of the construction with this many spans: excess, the factor by which
    spans must grow to meet `wanted` (1 when met, doubled if |kappa| is not monotone; inf if
    the parameter overflows), result (degree, knots, world poles, errors, monotone) or None.
    segment: in its normalised frame; world: the data."""
    degree, knots, poles = _construct(segment, spans, parameter)
    if not (np.all(np.isfinite(knots)) and knots[-1] > knots[0] and np.all(np.isfinite(poles))):
        return math.inf, None    # this parameter overflows (arc length at e^700 curvature)
    poles = _to_world(poles, world)
    errors, monotone = _errors(segment, world, knots, poles, parameter)
    # errors fall as spans^-order: the factor by which spans must grow for each of them
    excess = max([(errors[k] / wanted[k]) ** (1 / CONVERGENCE_ORDER[k]) for k in wanted
                  if not errors[k] <= wanted[k] and not math.isnan(errors[k])],
                 default=1.0) * (1.0 if monotone else 2.0)
    if parameter is ArcLength:   # normalised -> world arc length
        knots = knots * world.chord
    return excess, (degree, knots, poles, errors, monotone)


def _refined(segment, world, wanted, parameter, spans, first):
    """(excess, result): the first `_attempt` within `wanted` with a monotone |kappa|, from
    `first` (that of `spans`) on, or the best found."""
    best, attempt = None, first
    while True:
        excess, result = attempt
        if excess == 1.0 or result is None:
            return attempt
        if best is not None and excess > 0.9 * best[0]:
            return best   # no progress: rounding dominates (alpha of a nearly circular arc)
        best = attempt
        if spans == MAX_SPANS:
            return best
        spans = min(MAX_SPANS, math.ceil(spans * min(4.0, max(1.25, 1.1 * excess))))
        attempt = _attempt(segment, world, wanted, parameter, spans)


# -- the LAC ------------------------------------------------------------------------------------
def _world_scale(segment):
    """World length per standard length (the similarity's factor)."""
    return segment.data.chord * math.exp(-segment._scale) / abs(segment._end)


def _log_radius(segment, theta):
    """log rho of the standard curve (rho = 1 at theta = 0); at theta = turn log_ratio, which
    keeps its digits where theta is too near psi* to say."""
    theta = np.asarray(theta, dtype=float)
    return np.where(theta == segment.turn, segment.log_ratio, segment.curve.log_radius(theta))


def _measure(segment, theta):
    """theta + log(rho / rho_start): log rho rises with theta (lam >= 0)."""
    return np.asarray(theta) + _log_radius(segment, theta)


def _frame(segment, theta):
    """(unit tangent along P0 -> P1, unit normal towards the centre, world rho, direction)."""
    direction = -1.0 if segment.reversed else 1.0
    rho = _world_scale(segment) * np.exp(_log_radius(segment, theta))[:, None]
    return (direction * segment.tangent(theta), segment.tangent(np.asarray(theta) + math.pi / 2),
            rho, direction)


class ArcLength:
    """s from P0 in world lengths: r' = T, r'' = kappa N, r''' = kappa_s N - kappa^2 T, with
    kappa_s = -lam rho^(-1 - alpha) in standard lengths (lac.py)."""

    @staticmethod
    def of_theta(segment, theta):
        standard = segment.curve.arc_length(theta)
        start = 0.0 if not segment.reversed else float(segment.curve.arc_length(segment.turn))
        return np.abs(standard - start) * _world_scale(segment)

    @staticmethod
    def theta_of(segment, s):
        """rho^alpha = 1 + alpha lam s gives log rho, and log rho gives theta, through the ratio
        forms that are safe at alpha = 0, 1 and lam = 0."""
        curve = segment.curve
        s = np.asarray(s) / _world_scale(segment)
        if segment.reversed:
            s = float(curve.arc_length(segment.turn)) - s
        ratio = _log1p_ratio(curve.alpha * curve.lam * s)
        theta = s * ratio * _expm1_ratio((curve.alpha - 1) * curve.lam * s * ratio)
        return np.clip(theta, 0.0, segment.turn)

    @staticmethod
    def derivatives(segment, theta):
        tangent, normal, rho, direction = _frame(segment, theta)
        scale = _world_scale(segment)
        kappa_s = -direction * segment.curve.lam * (rho / scale) ** (-1 - segment.alpha)
        kappa_s = kappa_s / scale ** 2
        return [segment.point(theta), tangent, normal / rho,
                kappa_s * normal - tangent / rho ** 2]


class TangentAngle:
    """t = theta, or turn - theta if reversed (P0 -> P1): with r_theta = rho T, T_theta = N,
    N_theta = -T: r_tt = rho' T + rho N, r_ttt = (rho'' - rho) T + 2 rho' N (signs along t),
    rho' = lam rho^(2 - alpha), rho'' = (2 - alpha) lam^2 rho^(3 - 2 alpha) (standard lengths)."""

    @staticmethod
    def of_theta(segment, theta):
        return segment.turn - np.asarray(theta) if segment.reversed else np.asarray(theta)

    theta_of = of_theta   # its own inverse

    @staticmethod
    def derivatives(segment, theta):
        tangent, normal, rho, direction = _frame(segment, theta)
        alpha, lam, scale = segment.alpha, segment.curve.lam, _world_scale(segment)
        standard = rho / scale
        rho_1 = scale * lam * standard ** (2 - alpha)
        rho_2 = scale * (2 - alpha) * lam ** 2 * standard ** (3 - 2 * alpha)
        # tangent is along t already; d rho / dt = direction rho', dN/dt = -tangent
        return [segment.point(theta), rho * tangent, direction * rho_1 * tangent + rho * normal,
                (rho_2 - rho) * tangent + 2 * direction * rho_1 * normal]


# -- construction ----------------------------------------------------------------------------
def _knot_angles(segment, spans):
    """theta at equal steps of the measure, from P0's end to P1's; for a segment ending at
    its inflection, at arc lengths graded towards it (`_inflection_knots`)."""
    if _inflection(segment):
        theta = _inflection_knots(segment, spans)
        return theta[::-1] if segment.reversed else theta
    grid = np.linspace(0.0, segment.turn, 4097)
    measure = _measure(segment, grid)
    theta = np.interp(np.linspace(0.0, measure[-1], spans + 1), measure, grid)
    theta[0], theta[-1] = 0.0, segment.turn
    return theta[::-1] if segment.reversed else theta


def _inflection_knots(segment, spans):
    """theta from the high-curvature end (0) to the inflection (turn) at equal steps of the
    standard arc length, in which the curvature, (1 - s / s*)^(1 / |alpha|) with a whole
    exponent (bspline_of), is a polynomial."""
    curve = segment.curve
    s = float(curve.arc_length(segment.turn)) * np.arange(spans) / spans
    ratio = _log1p_ratio(curve.alpha * curve.lam * s)
    theta = s * ratio * _expm1_ratio((curve.alpha - 1) * curve.lam * s * ratio)
    return np.append(np.clip(theta, 0.0, segment.turn), segment.turn)


def _hermite_bezier(start, end, h):
    """Bezier poles (DEGREE + 1, dim) of the polynomial on [0, h] with derivatives start[j]
    at 0 and end[j] at h, j = 0 .. ORDER: r^(j)(0) = p! / (p - j)! h^-j (forward difference)^j."""
    p = DEGREE
    poles = [None] * (p + 1)
    for j in range(ORDER + 1):
        factor = h ** j * math.factorial(p - j) / math.factorial(p)
        ahead = factor * start[j] - sum((-1) ** (j - i) * math.comb(j, i) * poles[i]
                                        for i in range(j))
        behind = factor * end[j] - sum((-1) ** i * math.comb(j, i) * poles[p - i]
                                       for i in range(j))
        poles[j], poles[p - j] = ahead, (-1) ** j * behind
    return np.array(poles)


def _blossom(bezier, arguments):
    """The polar form of the Bezier polynomial (poles over [0, 1]) at the given arguments."""
    poles = np.array(bezier)
    for x in arguments:
        poles = (1 - x) * poles[:-1] + x * poles[1:]
    return poles[0]


def _construct(segment, spans, parameter):
    theta = _knot_angles(segment, spans)
    t = parameter.of_theta(segment, theta)
    frames = parameter.derivatives(segment, theta)
    data = segment.data
    frames[0][0], frames[0][-1] = data.p0, data.p1   # the data itself, to the last digit
    frames[1][0] = data.t0 * np.linalg.norm(frames[1][0])
    frames[1][-1] = data.t1 * np.linalg.norm(frames[1][-1])
    beziers = [_hermite_bezier([f[i] for f in frames], [f[i + 1] for f in frames], t[i + 1] - t[i])
               for i in range(spans)]
    # C^ORDER joints: multiplicity DEGREE - ORDER.  Each pole is the blossom at its window of
    # DEGREE knots, of the first span it acts on (every such span gives the same polar form).
    knots = np.concatenate([[t[0]] * (DEGREE + 1), np.repeat(t[1:-1], DEGREE - ORDER),
                            [t[-1]] * (DEGREE + 1)])
    poles = []
    for j in range(len(knots) - DEGREE - 1):
        span = min(np.searchsorted(t, knots[j], side="right") - 1, spans - 1)
        a, b = t[span], t[span + 1]
        with np.errstate(divide="ignore", invalid="ignore"):   # a span collapsed by rounding:
            window = (knots[j + 1:j + DEGREE + 1] - a) / (b - a)   # nan poles, refused later
        poles.append(_blossom(beziers[span], window))
    poles[0], poles[-1] = data.p0, data.p1
    return DEGREE, knots, np.array(poles)


# -- verification ------------------------------------------------------------------------------
def planar_curvature(derivatives):
    """(kappa, kappa_s, kappa_ss) of a planar curve from its parameter derivatives r' .. r''''
    (each (n, 2)); kappa signed (counter-clockwise positive)."""
    d1, d2, d3, d4 = derivatives

    def cross(a, b):
        return a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    c, c1, c2 = cross(d1, d2), cross(d1, d3), cross(d2, d3) + cross(d1, d4)
    g = np.einsum("ij,ij->i", d1, d1)
    g1 = 2 * np.einsum("ij,ij->i", d1, d2)
    g2 = 2 * (np.einsum("ij,ij->i", d2, d2) + np.einsum("ij,ij->i", d1, d3))
    kappa = c * g ** -1.5
    kappa_t = c1 * g ** -1.5 - 1.5 * c * g1 * g ** -2.5
    kappa_tt = (c2 * g ** -1.5 - 3 * c1 * g1 * g ** -2.5 - 1.5 * c * g2 * g ** -2.5
                + 3.75 * c * g1 ** 2 * g ** -3.5)
    speed = np.sqrt(g)
    speed_t = g1 / (2 * speed)
    return kappa, kappa_t / speed, (kappa_tt - kappa_t * speed_t / speed) / g


def _errors(segment, world, knots, poles, parameter):
    """Achieved errors of the world poles as OCC sees them, taken back to the normalised frame
    by differences from P0 (which keep their digits), at SAMPLES_PER_SPAN points inside every
    span against the normalised LAC at the same parameter; the end tangent angles; and
    whether |kappa| is monotone there (dkappa/ds of one sign)."""
    relative = poles - world.p0
    plane = np.column_stack([world.e1, world.e2]) / world.chord
    spline = BSpline(knots, relative @ plane, DEGREE)
    breaks = np.unique(knots)
    # Chebyshev points: dense towards the knots, where the 4th derivative jumps (alpha error)
    offsets = 0.5 - 0.5 * np.cos(np.pi * (np.arange(SAMPLES_PER_SPAN) + 0.5) / SAMPLES_PER_SPAN)
    u = (breaks[:-1, None] + np.diff(breaks)[:, None] * offsets).ravel()
    with np.errstate(all="ignore"):
        kappa, kappa_s, kappa_ss = planar_curvature([spline(u, nu=n) for n in range(1, 5)])
    theta = parameter.theta_of(segment, u)
    position = np.linalg.norm(spline(u) - segment.point(theta)[:, :2], axis=1)
    exact = segment.curvature(theta)
    # Next to an inflection the curvature is relative to the largest (it falls to zero), its
    # trend is read where it is above rounding, and alpha (kappa kappa_ss / kappa_s^2, 0 / 0
    # there) where it is above a tenth of the largest.
    inflection = _inflection(segment)
    relative_to = np.full_like(exact, exact.max()) if inflection else exact
    readable = exact > (1e-6 if inflection else 0.0) * exact.max()
    trend = np.sign(kappa_s * np.sign(kappa[0]))[readable]
    monotone = bool(np.all(trend == trend[0]) and trend[0] != 0) or segment.log_ratio == 0
    errors = {"position": float(position.max()),
              "curvature": float(np.max(np.abs(np.abs(kappa) - exact) / relative_to)),
              "tangent": max(angle_between(relative[1], world.t0),
                             angle_between(poles[-1] - poles[-2], world.t1))}
    if segment.log_ratio == 0:
        errors["alpha"] = math.nan
    else:
        with np.errstate(all="ignore"):
            alpha = kappa * kappa_ss / kappa_s ** 2 - 1
        steep = exact > (0.1 if inflection else 0.0) * exact.max()
        errors["alpha"] = float(np.max(np.abs(alpha - segment.alpha)[steep]))
    return errors, monotone

