# SPDX-License-Identifier: LGPL-2.1-or-later
"""The nearest log-aesthetic curve to points in order (issue 14): least squares of the
point-to-curve distances, the discrete form of the L2 fit of Graiff Zurita, Kajiwara and
Miura (2023).

Model.  An LAC arc of slope alpha in its arc-length fraction t = s / L in [0, 1].  The defining
property, rho^alpha linear in s, reads rho(t)^alpha = rho(0)^alpha (1 + alpha c t); written
through the log radius it is smooth in every parameter (alpha = 0: the logarithmic spiral,
alpha = 1: the circle involute family, c = 0: the circle):

    g(t)     = log(rho(t) / rho(0)) = c t lr(alpha c t),   c = ell er(alpha ell), g(1) = ell,
    h(t)     = int_0^t e^(-g) = t lr(alpha c t) er((alpha - 1) g(t))           (closed form),
    theta(t) = turn h(t) / h(1),
    z(t)     = z0 + L e^(i phi0) int_0^t e^(i theta),

lr(x) = log1p(x) / x, er(x) = expm1(x) / x (1 at 0).  Seven unknowns: alpha, ell (the log of
the end radius over the start radius), turn (signed: counter-clockwise positive), z0, phi0,
log L.  z is composite 16-point Gauss-Legendre on panels at equal steps of |theta| + |g| (a
geometric mesh where the radius changes fast), exact to rounding.

Fit.  Each point's foot t_i is its closest point on the model (Newton on the model's exact
derivatives); the first and the last point are pinned to t = 0 and t = 1, which loses nothing
(a sub-arc of an LAC is an LAC: the fitted arc runs from the first point's foot to the last's).
Residuals: the signed normal distances of the other points, whose derivative in the unknowns is
exactly n . dz/dp at the foot (the foot is stationary), and the two end points' offsets.
scipy's least_squares solves it, first with alpha fixed at each of ALPHA_STARTS from a circle
through the data's turning (the best is the start), then with alpha free.  Everything is done
in the data's normalised frame (first point at 0, farthest point at distance 1), so moving,
rotating and scaling the data changes nothing but the pose and the lengths.
"""
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

MIN_POINTS = 5
SUBSAMPLE = 64              # points the search for a start uses
PROFILE_EVALUATIONS = 10    # per alpha of the profile: enough to rank the basins
ALPHA_STARTS = (-1.0, 0.0, 1.0, 2.0)
LOG_RATIO_STARTS = (-3.0, 0.0, 3.0)
ALPHA_BOUND = 10.0          # |alpha| the fit searches
LOG_RATIO_BOUND = 12.0      # |ell|: a curvature ratio of 1.6e5 (a piece that runs to an inflection,
                            # straight at its end to 6e-6 of its start curvature; beyond it the
                            # B-spline's curvature tolerance fails in double precision)
SINGULAR_BOUND = 30.0       # |alpha ell|: rho^alpha spans at most e^30 along the arc, the
                            # low end near the inflection (alpha < 0) or zero radius (alpha > 0)
                            # (1 + alpha c = e^(alpha ell) rounds to 0 beyond 37)
ARC_SINGULAR_STEP = 5.0     # |alpha ell| of one arc of the B-spline (lac_bspline meets its
                            # tolerances up to about this near an inflection or zero radius)
CIRCULAR_LOG_RATIO = 1e-9   # |log(rho_end / rho_start)| below which the fit is a circular arc
PANEL_MEASURE = 0.5         # |theta| + |log rho| per panel
MAX_PANELS = 400
PLANE_TOLERANCE = 1e-2      # largest distance of 3-D points from their plane, of their extent
STRAIGHT_TOLERANCE = 1e-9   # points within this of a line (of their extent) are straight
REVERSAL = 0.75 * math.pi   # a turn of the polyline this sharp means the points are out of order
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(16)


class FitError(ValueError):
    """Points no LAC can be fitted to (too few, straight, out of order, not planar)."""


def _lr(x):
    """log1p(x) / x, 1 at x = 0 (arrays)."""
    out = np.ones_like(x)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.divide(np.log1p(x), x, out=out, where=x != 0)


def _er(x):
    """expm1(x) / x, 1 at x = 0 (arrays)."""
    out = np.ones_like(x)
    with np.errstate(over="ignore", invalid="ignore"):
        return np.divide(np.expm1(x), x, out=out, where=x != 0)


def _lr_scalar(x):
    return math.log1p(x) / x if x != 0 else 1.0


def _er_scalar(x):
    return math.expm1(x) / x if x != 0 else 1.0


def angle_and_log_radius(alpha, ell, turn, t):
    """(theta(t), g(t)) of the model (module docstring), t an array."""
    c = ell * _er_scalar(alpha * ell)
    a = (alpha * c) * t
    lr = _lr(a)
    g = c * t * lr
    whole = _lr_scalar(alpha * c) * _er_scalar((alpha - 1) * ell)
    return (turn / whole) * t * lr * _er((alpha - 1) * g), g


@dataclass(frozen=True)
class Shape:
    """The model's shape and pose in a plane (complex coordinates): module docstring."""
    alpha: float
    log_ratio: float
    turn: float
    start: complex
    angle: float
    length: float
    edges: np.ndarray = field(repr=False, compare=False, default=None)

    def __post_init__(self):
        if self.edges is None:
            object.__setattr__(self, "edges", _panel_edges(self.alpha, self.log_ratio, self.turn))

    def curvature(self, t):
        """Signed curvature at t (counter-clockwise positive)."""
        return self._curvature(angle_and_log_radius(self.alpha, self.log_ratio, self.turn,
                                                    np.asarray(t, dtype=float))[1])

    def _curvature(self, g):
        c = self.log_ratio * _er_scalar(self.alpha * self.log_ratio)
        whole = _lr_scalar(self.alpha * c) * _er_scalar((self.alpha - 1) * self.log_ratio)
        return self.turn * np.exp(-g) / (whole * self.length)

    def tangent_angle(self, t):
        return self.angle + angle_and_log_radius(self.alpha, self.log_ratio, self.turn, t)[0]

    def point(self, t):
        """Points (complex) at t in [0, 1]."""
        return self._integrals(np.asarray(t, dtype=float), derivatives=False)[0]

    def _integrals(self, t, derivatives, step=1e-6):
        """z(t) and, with derivatives, dz/d(alpha, ell, turn) at t (theta's derivatives by
        central differences, integrated on the same nodes)."""
        edges = self.edges
        panel = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, len(edges) - 2)
        half = 0.5 * (edges[1:] - edges[:-1])
        full = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half[:, None] * _GAUSS_X
        part_half = 0.5 * (t - edges[panel])
        part = (edges[panel] + part_half)[:, None] + part_half[:, None] * _GAUSS_X
        nodes = np.concatenate([full.ravel(), part.ravel()])
        theta = angle_and_log_radius(self.alpha, self.log_ratio, self.turn, nodes)[0]
        values = [np.exp(1j * theta)]
        if derivatives:
            for d_alpha, d_ell in ((step, 0.0), (0.0, step)):
                plus = angle_and_log_radius(self.alpha + d_alpha, self.log_ratio + d_ell,
                                            self.turn, nodes)[0]
                minus = angle_and_log_radius(self.alpha - d_alpha, self.log_ratio - d_ell,
                                             self.turn, nodes)[0]
                values.append(1j * (plus - minus) / (2 * step) * values[0])
            values.append(1j * theta / self.turn * values[0])
        scale = self.length * np.exp(1j * self.angle)
        out = []
        for f in values:
            whole = (f[:full.size].reshape(full.shape) @ _GAUSS_W) * half
            before = np.concatenate([[0], np.cumsum(whole)])[panel]
            inside = (f[full.size:].reshape(part.shape) @ _GAUSS_W) * part_half
            out.append(scale * (before + inside))
        out[0] = out[0] + self.start
        return out

    def derivatives(self, t):
        """z'(t), z''(t) (closed form)."""
        theta, g = angle_and_log_radius(self.alpha, self.log_ratio, self.turn, t)
        first = self.length * np.exp(1j * (self.angle + theta))
        return first, first * 1j * self._curvature(g) * self.length


_ENDS = np.geomspace(1e-15, 0.5, 40)
_MEASURE_SAMPLES = np.unique(np.concatenate([np.linspace(0, 1, 129), _ENDS, 1 - _ENDS]))


def _panel_edges(alpha, ell, turn):
    """Panel edges in t at equal steps of |theta| + |g| (inverted on samples graded to both
    ends)."""
    theta, g = angle_and_log_radius(alpha, ell, turn, _MEASURE_SAMPLES)
    measure = np.maximum.accumulate(np.abs(theta) + np.abs(g))
    panels = int(min(MAX_PANELS, max(2, math.ceil(measure[-1] / PANEL_MEASURE))))
    edges = np.interp(np.linspace(0, measure[-1], panels + 1), measure, _MEASURE_SAMPLES)
    edges[0], edges[-1] = 0.0, 1.0
    return np.unique(edges)


# -- the fit ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Fit:
    """A fitted LAC in the data's plane: the Shape in plane coordinates (the plane: origin,
    e1, e2, normal in 3-D; 2-D data: the xy plane), the points' feet t and their distances to
    the curve (3-D distances: the out-of-plane part included)."""
    shape: Shape
    origin: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    normal: np.ndarray
    feet: np.ndarray
    distances: np.ndarray
    alpha_fixed: bool
    alpha_error: float      # standard error of alpha from the residuals (0 when fixed)

    @property
    def circular(self):
        """A circular arc (its curvature ratio 1 within CIRCULAR_LOG_RATIO): every alpha
        gives it, so a fitted alpha is undetermined."""
        return self.shape.log_ratio == 0.0

    @property
    def alpha(self):
        """The LCG slope (nan for a circular arc fitted with alpha free)."""
        return math.nan if self.circular and not self.alpha_fixed else self.shape.alpha

    @property
    def max_deviation(self):
        return float(np.max(self.distances))

    @property
    def rms_deviation(self):
        return float(np.sqrt(np.mean(self.distances ** 2)))

    def to_world(self, z):
        z = np.asarray(z)
        return self.origin + np.real(z)[..., None] * self.e1 + np.imag(z)[..., None] * self.e2

    def world_direction(self, angle):
        return np.cos(angle)[..., None] * self.e1 + np.sin(angle)[..., None] * self.e2

    @property
    def lam(self):
        """lac.py's lam of the fitted arc read from its higher-curvature end (>= 0): there
        rho^alpha = rho_hi^alpha (1 + alpha lam s / rho_hi), in lengths of rho_hi."""
        s = self.shape
        ell = abs(s.log_ratio)
        end = 0.0 if s.log_ratio >= 0 else 1.0
        radius = 1 / abs(float(s.curvature(end)))
        return ell * _er_scalar(s.alpha * ell) * radius / s.length


def plane_of(points):
    """(origin, e1, e2, normal, plane coordinates (n, 2), out-of-plane distances) of (n, 2) or
    (n, 3) points; FitError for 3-D points farther than PLANE_TOLERANCE from their plane."""
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] not in (2, 3):
        raise FitError(f"points must be an (N, 2) or (N, 3) array, got shape {points.shape}")
    if len(points) < MIN_POINTS:
        raise FitError(f"an LAC fit needs at least {MIN_POINTS} points, got {len(points)}")
    if not np.all(np.isfinite(points)):
        raise FitError("the points contain NaN or infinite coordinates")
    if points.shape[1] == 2 or np.all(points[:, 2] == points[0, 2]):
        origin = np.array([0.0, 0.0, points[0, 2] if points.shape[1] == 3 else 0.0])
        e1, e2, normal = np.eye(3)
        return origin, e1, e2, normal, points[:, :2].copy(), np.zeros(len(points))
    centre = points.mean(axis=0)
    axes = np.linalg.svd(points - centre)[2]
    normal = axes[2] if axes[2, np.argmax(np.abs(axes[2]))] > 0 else -axes[2]
    if normal[2] != 0:
        normal = normal if normal[2] > 0 else -normal
    e1 = axes[0]
    e2 = np.cross(normal, e1)
    height = (points - centre) @ normal
    extent = np.max(np.linalg.norm(points - points[0], axis=1))
    if np.max(np.abs(height)) > PLANE_TOLERANCE * extent:
        raise FitError(
            f"the points are not planar: they lie up to {np.max(np.abs(height)):.3g} from their "
            f"best plane ({np.max(np.abs(height)) / extent:.2g} of their extent, more than "
            f"{PLANE_TOLERANCE:g}); an LAC is a plane curve: fit a planar subset")
    flat = (points - centre) @ np.array([e1, e2]).T
    return centre, e1, e2, normal, flat, height


def _checked_order(z, where):
    """FitError for points out of order (the polyline doubles back) or straight."""
    steps = np.diff(z)
    steps = steps[steps != 0]
    extent = np.max(np.abs(z - z[0]))
    if extent == 0 or len(steps) < MIN_POINTS - 1:
        raise FitError(f"{where}: the points coincide (fewer than {MIN_POINTS} distinct points)")
    turns = np.angle(steps[1:] / steps[:-1])
    if np.any(np.abs(turns) > REVERSAL):
        i = int(np.argmax(np.abs(turns))) + 1
        raise FitError(
            f"{where}: the points are not in order along a curve (the polyline turns back by "
            f"{math.degrees(abs(turns[i - 1])):.0f} deg at point {i}); sort them along the curve")
    centred = z - z.mean()
    direction = np.exp(1j * np.angle(np.sum(centred ** 2)) / 2)
    off_line = np.max(np.abs((centred / direction).imag))
    if off_line <= STRAIGHT_TOLERANCE * extent:
        raise FitError(f"{where}: the points lie on a straight line (within {off_line:.2g}): "
                       "a line has no curvature for an LAC to fit")


def feet_of(shape, z, feet, steps=8, converged=1e-10):
    """(feet, points there): each interior point's closest point on the model by Newton from
    `feet` (the ends stay at 0 and 1), stopped once no foot moves by `converged` (then the
    points there are the Taylor step from the last evaluation, exact to its cube)."""
    for _ in range(steps):
        c = shape.point(feet)
        first, second = shape.derivatives(feet)
        offset = c - z
        slope = np.abs(first) ** 2 + np.real(np.conj(offset) * second)
        slope = np.where(slope > 0, slope, np.abs(first) ** 2)
        step = -np.real(np.conj(offset) * first) / slope
        step[0] = step[-1] = 0.0
        moved = np.clip(feet + step, 0.0, 1.0)
        step = moved - feet
        feet = moved
        if np.max(np.abs(step)) <= converged:
            return feet, c + first * step + 0.5 * second * step ** 2
    return feet, shape.point(feet)


def nearest_feet(shape, z, samples=257):
    """Feet from the nearest of `samples` model points (a start where the model is still far
    from the points), the ends at 0 and 1."""
    t = np.linspace(0.0, 1.0, samples)
    feet = t[np.argmin(np.abs(z[:, None] - shape.point(t)[None, :]), axis=1)]
    feet[0], feet[-1] = 0.0, 1.0
    return feet


class _Problem:
    """least_squares' fun and jac over x = [alpha?, ell, turn, x0, y0, phi0, log L]."""

    def __init__(self, z, weights, alpha=None, singular_bound=SINGULAR_BOUND):
        self.z, self.root_w, self.alpha = z, np.sqrt(weights), alpha
        self.singular_bound = singular_bound
        self.feet, self.best_cost = None, math.inf
        self._cache = {}

    def shape(self, x):
        alpha, rest = (x[0], x[1:]) if self.alpha is None else (self.alpha, x)
        ell, turn, x0, y0, phi0, log_length = rest
        # the bounds the search keeps to (beyond them the model would overflow)
        alpha = min(max(float(alpha), -ALPHA_BOUND), ALPHA_BOUND)
        ell = min(max(float(ell), -LOG_RATIO_BOUND), LOG_RATIO_BOUND)
        if abs(alpha * ell) > self.singular_bound:   # how near the inflection / zero radius
            ell = math.copysign(self.singular_bound / abs(alpha), ell)
        return Shape(alpha, ell, float(turn), complex(x0, y0), float(phi0),
                     float(math.exp(log_length)))

    def fun(self, x):
        """The weighted residuals at the feet (the two ends' offsets, the others' signed
        normal distances): a function of x alone, the feet converged from those of the best
        x so far."""
        shape = self.shape(x)
        feet, c = feet_of(shape, self.z, self.feet)
        normal = 1j * np.exp(1j * shape.tangent_angle(feet))
        distance = np.real(np.conj(normal) * (c - self.z))
        ends = (c - self.z)[[0, -1]] * self.root_w[[0, -1]]
        residuals = np.concatenate([ends.real, ends.imag, (distance * self.root_w)[1:-1]])
        cost = float(residuals @ residuals)
        if cost < self.best_cost:
            self.feet, self.best_cost = feet, cost
        self._cache = {"x": x.copy(), "shape": shape, "feet": feet, "c": c, "normal": normal}
        return residuals

    def jac(self, x):
        if not np.array_equal(self._cache.get("x"), x):
            self.fun(x)
        shape, feet, c, normal = (self._cache[k] for k in ("shape", "feet", "c", "normal"))
        _, d_alpha, d_ell, d_turn = shape._integrals(feet, derivatives=True)
        columns = [d_ell, d_turn, np.ones_like(c), 1j * np.ones_like(c), 1j * (c - shape.start),
                   c - shape.start]
        if self.alpha is None:
            columns.insert(0, d_alpha)
        columns = np.array(columns).T
        ends = columns[[0, -1]] * self.root_w[[0, -1], None]
        inside = np.real(np.conj(normal)[:, None] * columns)[1:-1] * self.root_w[1:-1, None]
        return np.vstack([ends.real, ends.imag, inside])


def _start(z, log_ratio=0.0):
    """x for a circle-like start: the polyline's turning, end tangent angle and length."""
    steps = np.diff(z)
    steps = steps[steps != 0]
    angles = np.unwrap(np.angle(steps))
    turn = float(angles[-1] - angles[0]) * len(steps) / max(1, len(steps) - 1)
    if turn == 0:
        turn = 1e-3
    phi0 = float(angles[0]) - 0.5 * (angles[1] - angles[0])
    length = float(np.sum(np.abs(steps)))
    return np.array([log_ratio, turn, z[0].real, z[0].imag, phi0, math.log(length)])


def _solve(problem, x0, max_nfev, tolerance=1e-13, feet=None):
    """least_squares from x0 (feet: a start for them; None: the nearest model points)."""
    problem.feet = nearest_feet(problem.shape(x0), problem.z) if feet is None else feet
    problem.best_cost = math.inf
    result = least_squares(problem.fun, x0, jac=problem.jac, method="lm", x_scale="jac",
                           xtol=tolerance, ftol=tolerance, gtol=tolerance, max_nfev=max_nfev)
    return result, problem.feet.copy()


def fit(points, alpha=None, weights=None, where="fit_lac", singular_bound=SINGULAR_BOUND):
    """The nearest LAC to (n, 2) or (n, 3) points in order (module docstring): a Fit.  alpha:
    None (fitted) or the slope to fit with; weights: None or n positive weights of the
    squared distances; singular_bound: how near (|alpha ell|) the arc may come to an
    inflection or zero radius.  FitError (a ValueError) for points no LAC can be fitted to."""
    origin, e1, e2, normal, flat, height = plane_of(points)
    n = len(flat)
    weights = np.ones(n) if weights is None else np.asarray(weights, dtype=float)
    if weights.shape != (n,) or not np.all(np.isfinite(weights)) or not np.all(weights > 0):
        raise FitError(f"{where}: weights must be {n} positive finite numbers (one per point)")
    z_world = flat[:, 0] + 1j * flat[:, 1]
    # the polyline's order on a subsample: dense noisy points may zigzag within the noise
    few = np.unique(np.linspace(0, n - 1, min(n, SUBSAMPLE)).round().astype(int))
    _checked_order(z_world[few], where)
    # the normalised frame: first point at 0, the farthest at 1
    scale = z_world[np.argmax(np.abs(z_world - z_world[0]))] - z_world[0]
    z = (z_world - z_world[0]) / scale

    def problem(a, subset=slice(None)):
        return _Problem(z[subset], weights[subset], a, singular_bound)
    if alpha is not None:
        # starts with the radius growing, constant and falling: with alpha fixed the fit
        # has several minima for data that is no LAC of that alpha
        trials = [_solve(problem(float(alpha), few), _start(z[few], ell), 20, 1e-6)[0]
                  for ell in LOG_RATIO_STARTS]
        x = min(trials, key=lambda r: r.cost).x
        full = problem(float(alpha))
        best, feet = _solve(full, x, 200)
    else:
        # the start: the profile over ALPHA_STARTS and a free fit on a subsample (cheap),
        # then the fit to all the points from there
        trials = [(a, _solve(problem(a, few), _start(z[few]), PROFILE_EVALUATIONS, 1e-6)[0])
                  for a in ALPHA_STARTS]
        a, result = min(trials, key=lambda r: r[1].cost)
        rough, _ = _solve(problem(None, few), np.concatenate([[a], result.x]), 100)
        full = problem(None)
        best, feet = _solve(full, rough.x, 100)
    shape = full.shape(best.x)
    circular = abs(shape.log_ratio) < CIRCULAR_LOG_RATIO
    if circular:
        shape = Shape(shape.alpha if alpha is not None else 0.0, 0.0, shape.turn, shape.start,
                      shape.angle, shape.length)
    feet, c = feet_of(shape, z, feet, converged=0.0)
    distances = np.abs(c - z) * abs(scale)
    _checked_feet(feet, distances / abs(scale), shape.length, where)
    world = Shape(shape.alpha, shape.log_ratio, shape.turn,
                  z_world[0] + scale * shape.start, shape.angle + float(np.angle(scale)),
                  shape.length * abs(scale), shape.edges)
    return Fit(world, origin, e1, e2, normal, feet, np.hypot(distances, height),
               alpha is not None, 0.0 if alpha is not None else
               math.inf if circular else _alpha_error(best))


def _checked_feet(feet, distances, length, where):
    """FitError where the feet run backwards by more than the points' scatter: points out of
    order along the fitted curve."""
    back = np.diff(feet) * length
    allowed = 3 * float(np.max(distances)) + 1e-12 * length
    if np.any(back < -allowed):
        i = int(np.argmin(back)) + 1
        raise FitError(f"{where}: the points are not in order along the fitted curve (point {i} "
                       f"lies {-back[i - 1]:.3g} behind point {i - 1}, more than their scatter "
                       "allows); sort them along the curve")


def _alpha_error(result):
    """The standard error of the fitted alpha (x[0]) from the Jacobian at the solution: the
    scatter of alpha that the points' residual scatter allows (inf where alpha is not
    determined, as on a circular arc)."""
    jac = result.jac
    dof = max(1, jac.shape[0] - jac.shape[1])
    variance = 2 * result.cost / dof
    try:
        covariance = np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        return math.inf
    value = variance * covariance[0, 0]
    return math.sqrt(value) if value >= 0 else math.inf


# -- the fitted LAC as a B-spline ------------------------------------------------------------
def bspline_of(result, tolerance=None):
    """(degree, flat knots, world poles (n, 3), errors) of the fitted arc (a Fit), from its
    first point's foot to its last's: cut into arcs of at most MAX_ARC_TURN, each the G1
    LAC segment of the fitted alpha between its own ends, built and verified by
    lac_bspline and joined C1 (blend_bspline.arcs_bspline; errors as its, position
    relative to the chord).  InfeasibleHermite ('precision') where no B-spline meets the
    tolerance."""
    from . import blend_bspline, lac_bspline
    shape = result.shape
    t = _arc_cuts(shape, blend_bspline.MAX_ARC_TURN)
    theta = angle_and_log_radius(shape.alpha, shape.log_ratio, shape.turn, t)[0]
    points = result.to_world(shape.point(t))
    tangents = result.world_direction(shape.angle + theta)
    radii = 1 / np.abs(shape.curvature(t))
    arcs = [blend_bspline.Arc(points[i], tangents[i], points[i + 1], tangents[i + 1],
                              abs(theta[i + 1] - theta[i]), (radii[i], radii[i + 1]), 0)
            for i in range(len(t) - 1)]
    chord = float(np.linalg.norm(points[-1] - points[0]))
    # (inside one LAC the arcs' end curvatures need the curvature tolerance, not the
    # blend's G2 to rounding)
    curvature = dict(lac_bspline.DEFAULT_TOLERANCE, **(tolerance or {}))["curvature"]
    knots, poles, errors, _ = blend_bspline.arcs_bspline(shape.alpha, arcs, chord, tolerance,
                                                         curvature)
    return blend_bspline.DEGREE, knots, poles, errors


def _arc_cuts(shape, max_turn):
    """t of the arcs' ends: at most max_turn of turning each, and at most ARC_SINGULAR_STEP
    of |alpha log rho| each, counted from the end where rho^alpha is small (near the
    inflection or zero radius): there rho^alpha = rho0^alpha (1 + alpha c t) steps
    geometrically (t closed form)."""
    count = max(1, math.ceil(abs(shape.turn) / max_turn))
    cuts = [_at_turnings(shape, np.linspace(0.0, shape.turn, count + 1))]
    product = shape.alpha * shape.log_ratio
    if abs(product) > ARC_SINGULAR_STEP:
        c = shape.log_ratio * _er_scalar(product)
        steps = np.arange(1, math.ceil(abs(product) / ARC_SINGULAR_STEP))
        levels = (product + ARC_SINGULAR_STEP * steps if product > 0
                  else -ARC_SINGULAR_STEP * steps)   # alpha g at the cuts
        cuts.append(np.expm1(levels) / (shape.alpha * c))
    t = np.unique(np.clip(np.concatenate(cuts), 0.0, 1.0))
    t = t[np.r_[True, np.diff(t) > 1e-9]]   # (a turning cut on a level one)
    t[-1] = 1.0
    return t


def _at_turnings(shape, turnings):

    """The t where the tangent has turned by `turnings` from the start (theta is monotone):
    interpolated on the panel edges, then Newton on theta' = kappa L."""
    edges = shape.edges
    theta = angle_and_log_radius(shape.alpha, shape.log_ratio, shape.turn, edges)[0]
    order = np.argsort(theta)
    t = np.interp(turnings, theta[order], edges[order])
    for _ in range(4):
        theta_t = angle_and_log_radius(shape.alpha, shape.log_ratio, shape.turn, t)[0]
        t = np.clip(t - (theta_t - turnings) / (shape.curvature(t) * shape.length), 0.0, 1.0)
    t[0], t[-1] = 0.0, 1.0
    return t
