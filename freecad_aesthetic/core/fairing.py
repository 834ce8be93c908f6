# SPDX-License-Identifier: LGPL-2.1-or-later
"""Fairing (issue 15): a B-spline's curvature made well-behaved within a distance tolerance.

The faired curve keeps the source's degree and knots (mid-span knots are inserted first where
too few poles are free) and moves only the poles the end conditions leave free: keep_ends G0,
G1, G2 fix the first and last 1, 2, 3 poles, so the ends' position, tangent and curvature are
the source's bit for bit.  A planar curve's poles move in its plane.

What is asked is a budget of curvature extrema.  The source's extrema, with its end curvatures,
form a sequence of values; removing an adjacent pair of extrema (or one next to an end) takes
out a wiggle of the curvature whose amplitude is the difference of their values.  Removing the
smallest amplitude first gives a chain of ever smaller sets of kept extrema (persistence).  A
set is imposed as constraints on the curvature's slope at SAMPLES_PER_SPAN Gauss points per
span: between two kept extrema (or an end) kappa (signed against the plane normal of a planar
curve, |kappa| otherwise) runs one way, sign * dkappa/ds >= SLOPE_MARGIN times its mean slope
there; in a window of WINDOW of the stretches around each kept extremum (where it may move)
dkappa/ds runs monotonically from one sign to the other, so the window holds one extremum.

The fairest curve of a set: the straightest LCG pieces (each monotone piece's log|kappa_s|
against log|kappa| off its least-squares line, slope 1 + alpha: fitted per piece, or alpha
given) with every sample within MARGIN of the tolerance of the source (along the source's
normals at its closest point) and the slope constraints met; with no slope constraints (no set
qualifies) the least integral (dkappa/ds)^2 ds instead.  Both are Gauss-Newton problems with
inequality constraints, solved by sequential quadratic programming whose steps are
least-distance problems (Lawson and Hanson) by scipy's NNLS, on the free poles in the
source's normalised frame (first pole at 0, the poles' extent 1, pole moves in tolerances along
directions fixed to the curve: moving, rotating and scaling the data change nothing).  Where
that misses, the nearest curve that meets the slope constraints (least squares of the
distances) is tried, and from it the fairest again; the nearest curve's distance, if it passes
every check, is the tolerance the error reports as one that allows the set.  extrema=k takes
the set of k in the chain; extrema=None the smallest set in the chain that has a curve within
the tolerance: an extremum is significant when the curve cannot lose it without moving by more
than the tolerance.

Every result is checked before it is returned: its distance from the source at CHECK_FACTOR
times denser samples (with feet in order along the source, so the distance holds both ways)
within the tolerance, and its exact analysis (core.analyze_nurbs) with the extrema asked for.
Derivatives of the curvature and its slope with respect to the poles are by complex step (exact
to rounding), each pole on the samples of its own p + 1 spans.  The energies reported are
scale-free: L^3 integral (dkappa/ds)^2 ds, L the length.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import BSpline, insert
from scipy.optimize import nnls
from scipy.sparse import csr_matrix

from .nurbs import plane_basis
from .report import analyze_nurbs

FIXED_POLES = {"G0": 1, "G1": 2, "G2": 3}
KEEP_ENDS = tuple(FIXED_POLES)
SAMPLES_PER_SPAN = 8
MIN_FREE_POLES = 6          # fewer free poles: mid-span knots are inserted first
MAX_FREE_POLES = 400        # the normal equations are dense: their cost grows as its cube
SLOPE_MARGIN = 0.02        # of a monotone stretch's mean |dkappa/ds|
FEWEST_FIRST = 3            # extrema=None: the smallest sets tried in turn before bisection
WINDOW = 0.1                # share of the stretches each side of a kept extremum
MARGIN = 0.99               # of the tolerance at the samples (the dense check takes the rest)
CHECK_FACTOR = 4            # the final deviation check: this many times denser samples
ACTIVE_BAND = 0.5           # constraints further than this (their scale) from the bound: out
VIOLATION_TOLERANCE = 1e-6   # of a constraint's scale (tolerances, mean slopes): negligible
NEAREST_UNIT = 1e-3         # of the extent: the unit of distance of the nearest curve
SOLVER_ITERATIONS = 60
STALL_ITERATIONS = 10
STEP_TOLERANCE = 1e-6       # of the tolerance: a step this small ends the solve
SETTLED = 1e-6              # so does a feasible step that lowers |r|^2 by less than this share
FOOT_ITERATIONS = 8         # Newton steps of a closest point (from the same parameter)
COMPLEX_STEP = 1e-30
ENERGY_SAMPLES = 32         # Gauss points per span of the reported energy


class FairingError(ValueError):
    """No faired curve meets the request; smallest_tolerance: the smallest tolerance found
    that would allow it (model units), or None when there is none."""

    def __init__(self, message, smallest_tolerance=None):
        super().__init__(message)
        self.smallest_tolerance = smallest_tolerance


@dataclass(frozen=True)
class Fairing:
    """A faired non-rational B-spline (degree, flat knots, poles (n, 3)) and what it changed."""
    degree: int
    knots: np.ndarray
    poles: np.ndarray
    max_deviation: float        # the largest distance from the source (dense samples)
    extrema_before: int
    extrema_after: int
    kept: tuple                 # parameters of the source's extrema kept
    energy_before: float        # L^3 integral (dkappa/ds)^2 ds
    energy_after: float
    report_before: object
    report_after: object


def fair(degree, knots, poles, tolerance, extrema=None, keep_ends="G2", normal=None,
         alpha=None, progress=None):
    """The faired B-spline of a non-rational curve (module docstring): a Fairing.

    tolerance: the largest distance from the source (model units, > 0); extrema: None or the
    number of interior curvature extrema wanted (at most the source's); keep_ends: 'G0' |
    'G1' | 'G2'; normal: the plane normal of a planar curve (its poles stay in the plane;
    None: a 3-D curve, |kappa|); alpha: pull each monotone piece toward an LAC of this slope;
    progress(text): called before each solve.  FairingError where no curve meets the request
    (with the smallest tolerance that would, when one was found)."""
    _check_arguments(degree, tolerance, extrema, keep_ends, alpha)
    fixed = FIXED_POLES[keep_ends]
    poles = np.asarray(poles, dtype=float)
    if poles.ndim != 2 or poles.shape[1] not in (2, 3) or not np.isfinite(poles).all():
        raise ValueError("fair: poles must be a finite (n, 2) or (n, 3) array")
    if poles.shape[1] == 2:
        poles = np.column_stack([poles, np.zeros(len(poles))])
    knots = np.asarray(knots, dtype=float)
    if len(knots) != len(poles) + degree + 1 or np.ptp(knots[:degree + 1]) or \
            np.ptp(knots[-degree - 1:]) or np.any(np.diff(knots) < 0):
        raise ValueError(f"fair: needs clamped knots (degree + 1 equal at each end, "
                         f"non-decreasing, {len(poles) + degree + 1} of them for "
                         f"{len(poles)} poles)")
    knots, poles = _insert_knots(degree, knots, poles, 2 * fixed + MIN_FREE_POLES)
    if len(poles) - 2 * fixed > MAX_FREE_POLES:
        raise FairingError(f"fair: {len(poles) - 2 * fixed} free poles, more than the "
                           f"{MAX_FREE_POLES} fairing handles: split the edge and fair its parts")
    before = analyze_nurbs(degree, knots, poles, normal=normal)
    if before.is_straight:
        raise ValueError("fair: the curve is straight: there is no curvature to fair")
    normal = None if before.normal is None or not before.planar else np.array(before.normal)
    chain = _chain(before)
    if extrema is not None and extrema > len(before.extrema):
        raise ValueError(f"fair: the curve has {len(before.extrema)} interior curvature extrema, "
                         f"fairing cannot make {extrema}: ask for at most that")
    problem = _Problem(degree, knots, poles, fixed, normal, before, tolerance, alpha)
    say = progress or (lambda text: None)
    if extrema is None:
        return _fewest(problem, chain, say)
    index = next((i for i, kept in enumerate(chain) if len(kept) == extrema), None)
    if index is None:
        raise FairingError(
            f"fair: {extrema} extrema cannot be reached from the curve's {len(before.extrema)} "
            "by removing its wiggles smallest first: ask for one more or one fewer")
    solution, enough = _with_set(problem, chain[index], say)
    if solution is not None:
        return solution
    raise FairingError(
        f"fair: no curve within {tolerance:.6g} of the source found with {extrema} interior "
        "curvature extrema" + (f"; one {enough:.6g} away was: a tolerance of that allows it"
                               if enough else ": keep fewer end conditions or ask for more"),
        enough)


def _with_set(problem, kept, say, at_most=False):
    """(Fairing or None, tolerance or None) for a set of kept extrema: the fairest curve from
    the source; failing that, the fairest from the nearest curve, then the nearest itself, if
    that is within the tolerance.  The tolerance returned is what the nearest curve needs
    (it passes every check at that tolerance), None where it fails its analysis."""
    start = _Solution(np.zeros(problem.unknowns), 0.0)
    say(f"fairing: the fairest curve with {len(kept)} curvature extrema")
    fairing = _checked(problem, problem.fairest(kept, start), kept, at_most)
    if fairing is not None:
        return fairing, None
    say(f"fairing: the nearest curve with {len(kept)} curvature extrema")
    nearest = problem.nearest(kept)
    if nearest.deviation <= MARGIN * problem.tolerance:
        fairing = _checked(problem, problem.fairest(kept, nearest), kept, at_most) or \
            _checked(problem, nearest, kept, at_most)
        if fairing is not None:
            return fairing, None
    return None, problem.needs(nearest, len(kept), at_most)


def _checked(problem, solution, kept, at_most):
    """problem.result of a solution that moved the curve, or None where it fails the checks
    (or moved nothing: a solve that found no better point)."""
    if not solution.x.any():
        return None
    try:
        return problem.result(solution, kept, len(kept), at_most)
    except FairingError:
        return None


def _check_arguments(degree, tolerance, extrema, keep_ends, alpha):
    if keep_ends not in FIXED_POLES:
        raise ValueError(f"fair: keep_ends must be one of {KEEP_ENDS}, got {keep_ends!r}")
    if degree < 3:
        raise ValueError(f"fair: needs degree >= 3 (curvature slope continuous within a span), "
                         f"got {degree}: raise the degree first")
    if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"fair: tolerance must be a positive length, got {tolerance!r}")
    if extrema is not None and (not isinstance(extrema, (int, np.integer)) or extrema < 0):
        raise ValueError(f"fair: extrema must be None or a whole number >= 0, got {extrema!r}")
    if alpha is not None and not (isinstance(alpha, (int, float)) and math.isfinite(alpha)):
        raise ValueError(f"fair: alpha must be a finite number or None, got {alpha!r}")


def _insert_knots(degree, knots, poles, wanted):
    """Knots at the middle of the longest spans until at least `wanted` poles (the curve is
    unchanged)."""
    while len(poles) < wanted:
        breaks = np.unique(knots)
        longest = int(np.argmax(np.diff(breaks)))
        middle = 0.5 * (breaks[longest] + breaks[longest + 1])
        coordinates = [insert(middle, (knots, poles[:, j], degree)) for j in range(3)]
        knots = coordinates[0][0]
        poles = np.column_stack([c[1][:len(knots) - degree - 1] for c in coordinates])
    return knots, poles


def _chain(report):
    """Sets of kept extrema (tuples of their indices in report.extrema), from all of them down
    to none, each the last less the wiggle of smallest curvature amplitude (module docstring)."""
    lo, hi = report.domain
    ends = report.curvature(np.array([lo, hi]))
    values = [float(ends[0])] + [e.curvature for e in report.extrema] + [float(ends[1])]
    if report.normal is None or not report.planar:
        values = [abs(v) for v in values]
    kept = list(range(len(report.extrema)))
    chain = [tuple(kept)]
    while kept:
        sequence = [values[0]] + [values[i + 1] for i in kept] + [values[-1]]
        options = [(abs(sequence[j + 1] - sequence[j + 2]), j, 2) for j in range(len(kept) - 1)]
        # one extremum next to an end may go alone when the end still runs toward its neighbour
        if len(kept) == 1 or math.copysign(1, sequence[2] - sequence[0]) == \
                math.copysign(1, sequence[2] - sequence[1]):
            options.append((abs(sequence[1] - sequence[0]), 0, 1))
        if len(kept) > 1 and math.copysign(1, sequence[-3] - sequence[-1]) == \
                math.copysign(1, sequence[-3] - sequence[-2]):
            options.append((abs(sequence[-2] - sequence[-1]), len(kept) - 1, 1))
        _, j, count = min(options)
        del kept[j:j + count]
        chain.append(tuple(kept))
    return chain


def _fewest(problem, chain, say):
    """extrema=None: the fairest curve of the smallest set of kept extrema that has one within
    the tolerance: the FEWEST_FIRST smallest sets tried in turn, then bisection along the
    rest of the chain (fewer extrema mostly need more deviation: where they do not, a set with
    a few more extrema than possible is kept);
    where none has one, the fairest curve within the tolerance with no slope constraint if it
    adds no extremum; else the source itself (all its extrema are significant)."""
    found = {}

    def attempt(index):
        found[index] = _with_set(problem, chain[index], say, at_most=True)[0]
        return found[index] is not None
    good, bad = 0, len(chain) - 1
    for _ in range(FEWEST_FIRST):
        if attempt(bad):
            return found[bad]
        if bad == good:
            break
        bad -= 1
    bad += 1
    while bad - good > 1:
        middle = (good + bad) // 2
        if attempt(middle):
            good = middle
        else:
            bad = middle
    if good not in found:
        attempt(good)
    if found[good] is not None:
        return found[good]
    say("fairing: the fairest curve within the tolerance")
    start = _Solution(np.zeros(problem.unknowns), 0.0)
    for solution in (problem.fairest(None, start), start):
        try:
            return problem.result(solution, None, len(chain[0]), at_most=True)
        except FairingError:
            pass
    raise AssertionError("the source itself failed its own checks")


@dataclass(frozen=True)
class _Solution:
    x: np.ndarray          # displacements of the free poles, normalised frame
    deviation: float       # at the samples, model units


def _sqp(objective, constraints, start):
    """x minimising |r(x)|^2 subject to c(x) >= 0 (objective(x) -> (r, dr/dx), constraints(x)
    -> (c, dc/dx)): sequential quadratic programming on the Gauss-Newton model with
    Levenberg-Marquardt damping, each step's quadratic program solved as a least-distance
    problem by non-negative least squares (Lawson and Hanson); a step is taken when it lowers
    the constraint violation, or keeps it negligible and lowers |r|^2.  Stops when a step
    moves no unknown by STEP_TOLERANCE or, feasible, lowers |r|^2 by less than SETTLED of it,
    or when the violation has not halved over STALL_ITERATIONS steps (no feasible point near)."""
    x = np.array(start, dtype=float)
    r, jac = objective(x)
    c, c_jac = constraints(x)
    damping = 1e-3
    violations = []
    for _ in range(SOLVER_ITERATIONS):
        normal, gradient = jac.T @ jac, jac.T @ r
        violations.append(_violation(c))
        if len(violations) > STALL_ITERATIONS and violations[-1] > VIOLATION_TOLERANCE and \
                violations[-1] > 0.5 * violations[-1 - STALL_ITERATIONS]:
            break
        step = None
        while damping < 1e12:
            try:
                step = _qp_step(normal, gradient, c, c_jac, damping)
            except np.linalg.LinAlgError:      # a singular model: damp more
                damping *= 4.0
                step = None
                continue
            trial = x + step
            r_trial, jac_trial = objective(trial)
            c_trial, c_jac_trial = constraints(trial)
            violation, violation_trial = _violation(c), _violation(c_trial)
            if np.all(np.isfinite(r_trial)) and (
                    violation_trial < 0.9 * violation - VIOLATION_TOLERANCE or
                    (violation_trial <= max(violation, VIOLATION_TOLERANCE)
                     and r_trial @ r_trial < r @ r)):
                break
            damping *= 4.0
            step = None
        if step is None:
            return x
        settled = violation_trial <= VIOLATION_TOLERANCE and \
            r @ r - r_trial @ r_trial <= SETTLED * (r @ r)
        x, r, jac, c, c_jac = trial, r_trial, jac_trial, c_trial, c_jac_trial
        damping = max(damping / 3.0, 1e-9)
        if np.max(np.abs(step)) <= STEP_TOLERANCE or settled:
            break
    return x


def _violation(c):
    return float(max(0.0, -np.min(c))) if len(c) else 0.0


def _qp_step(normal, gradient, c, c_jac, damping):
    """The step d minimising |r + J d|^2 + damping |diag d|^2 subject to c + C d >= 0 (normal
    = J^T J, gradient = J^T r, diag that of J's column norms), as the least-distance problem
    of Lawson and Hanson (ch. 23) by NNLS; where the linearised constraints cannot all be
    met, the damped step that least violates them.  Only the constraints within ACTIVE_BAND
    of their bound enter (the others are far from it; a step that breaks one is refused by
    `_sqp` and retried shorter)."""
    n = len(gradient)
    near = c < ACTIVE_BAND
    c, c_jac = c[near], c_jac[near]
    squares = np.maximum(np.diag(normal), 1e-9 * max(np.max(np.diag(normal)), 1e-300))
    # |r + J d|^2 + damping |diag d|^2 = |upper d - target|^2 + const, upper^T upper = H
    upper = np.linalg.cholesky(normal + damping * np.diag(squares)).T
    target = np.linalg.solve(upper.T, -gradient)       # min |y - target|^2, y = upper d
    if not len(c):
        return np.linalg.solve(upper, target)
    e = np.linalg.solve(upper.T, c_jac.T).T            # C upper^-1
    f = -c - e @ target
    g = np.vstack([e.T, f[None, :]])
    h = np.zeros(n + 1)
    h[-1] = 1.0
    u, _ = nnls(g, h, maxiter=50 * len(c))
    residual = g @ u - h
    if abs(residual[-1]) > 1e-12:
        return np.linalg.solve(upper, target - residual[:-1] / residual[-1])
    violated = c < 0          # infeasible model: a damped least-squares step toward c >= 0
    rows = c_jac[violated]
    return np.linalg.solve(rows.T @ rows + damping * np.diag(squares), -rows.T @ c[violated])


def _local(r1, r2, r3, normal):
    """(kappa, dkappa/ds, speed) from the derivatives r', r'', r''' (complex-step safe)."""
    c = np.cross(r1, r2)
    dc = np.cross(r1, r3)
    if normal is None:
        num = np.sqrt(np.sum(c * c, axis=-1))
        dnum = np.sum(c * dc, axis=-1) / num
    else:
        num, dnum = c @ normal, dc @ normal
    v2 = np.sum(r1 * r1, axis=-1)
    v = np.sqrt(v2)
    kappa_u = dnum / (v2 * v) - 3 * num * np.sum(r1 * r2, axis=-1) / (v2 * v2 * v)
    return num / (v2 * v), kappa_u / v, v


def _closest(spline, points, start):
    """Parameters of the points' closest points on a BSpline, by Newton from start (the curves
    stay within a tolerance of each other: the same parameter is close)."""
    lo, hi = spline.t[spline.k], spline.t[-spline.k - 1]
    u = np.array(start, dtype=float)
    for _ in range(FOOT_ITERATIONS):
        offset = spline(u) - points
        first, second = spline(u, nu=1), spline(u, nu=2)
        step = np.sum(offset * first, axis=1) / (np.sum(first * first, axis=1)
                                                   + np.sum(offset * second, axis=1))
        u = np.clip(u - step, lo, hi)
        if np.max(np.abs(step)) <= 1e-15 * (hi - lo):
            break
    return u


def _frame(source, normal):
    """Directions the poles move along, fixed to the curve (so that rotating the data rotates
    the result): the chord, then toward the pole farthest from it (in the plane of a planar
    curve), then their normal for a space curve."""
    chord = source[-1] - source[0]
    if normal is not None:
        chord = chord - (chord @ normal) * normal
    if np.linalg.norm(chord) < 1e-9:     # a closed curve: toward its farthest pole
        chord = source[np.argmax(np.linalg.norm(source - source[0], axis=1))] - source[0]
        if normal is not None:
            chord = chord - (chord @ normal) * normal
    e1 = chord / np.linalg.norm(chord)
    if normal is not None:
        return np.array([e1, np.cross(normal, e1)])
    across = source - source[0] - np.outer((source - source[0]) @ e1, e1)
    far = across[np.argmax(np.linalg.norm(across, axis=1))]
    e2 = far / np.linalg.norm(far) if np.linalg.norm(far) > 1e-9 else plane_basis(e1)[0]
    return np.array([e1, e2, np.cross(e1, e2)])


def _off_line(x, y, weight, alpha):
    """y less its weighted least-squares line in x, column by column (complex-step safe):
    slope 1 + alpha when alpha is given, else fitted."""
    mean_x, mean_y = weight @ x, weight @ y
    cx, cy = x - mean_x, y - mean_y
    slope = (weight @ (cx * cy)) / (weight @ (cx * cx)) if alpha is None else 1.0 + alpha
    return cy - slope * cx


def _samples(knots, per_span):
    breaks = np.unique(knots)
    x, w = np.polynomial.legendre.leggauss(per_span)
    half = 0.5 * np.diff(breaks)
    u = ((0.5 * (breaks[:-1] + breaks[1:]))[:, None] + half[:, None] * x).ravel()
    return u, (half[:, None] * w).ravel()


def _basis(degree, knots, u, derivative=0):
    """(len(u), n) basis values (or their derivatives) at u, span by span (also across knots
    where the curve is not that many times differentiable)."""
    n = len(knots) - degree - 1
    spline = BSpline(knots, np.eye(n), degree, extrapolate=False)
    return np.nan_to_num(spline(u, nu=derivative))


class _Problem:
    """The two SLSQP problems of one request, in the normalised frame."""

    def __init__(self, degree, knots, poles, fixed, normal, report, tolerance, alpha):
        self.degree, self.knots, self.world, self.report = degree, knots, poles, report
        self.normal, self.alpha = normal, alpha
        self.origin = poles[0].copy()
        self.size = float(np.max(np.linalg.norm(poles - self.origin, axis=1)))
        self.source = (poles - self.origin) / self.size
        self.tolerance = tolerance
        self.unit = tolerance / self.size     # the unknowns x: pole moves in tolerances
        self.free = np.arange(fixed, len(poles) - fixed)
        self.directions = _frame(self.source, normal)       # (d, 3): the poles move along
        self.u, self.w = _samples(knots, SAMPLES_PER_SPAN)
        self.spline = BSpline(knots, self.source, degree)
        # the deviation's samples: these and the knots, where an offset peaks between them
        self.near_u = np.sort(np.r_[self.u, np.unique(knots)])
        self.near_basis = _basis(degree, knots, self.near_u)[:, self.free]
        self.near_points = self.spline(self.near_u)
        self.first = lambda u: self.spline(u, nu=1)
        self.second = lambda u: self.spline(u, nu=2)
        self.check_u = np.linspace(knots[0], knots[-1],
                                   CHECK_FACTOR * SAMPLES_PER_SPAN * len(np.unique(knots)) + 1)
        self.s = report.arc_length(self.u) / self.size
        self.bases = [_basis(degree, knots, self.u, k)[:, self.free] for k in range(4)]
        self.derivatives = [b_all @ self.source for b_all in
                            (_basis(degree, knots, self.u, k) for k in range(4))]
        kappa, slope, speed = _local(*self.derivatives[1:], normal)
        self.energy_scale = float(np.sum(self.w * speed * slope ** 2)) + 1e-300
        # each free pole moves the samples of its own p + 1 spans: their indices, padded
        support = [np.flatnonzero(np.any(np.stack([b[:, i] for b in self.bases]), axis=0))
                   for i in range(len(self.free))]
        width = max(len(s) for s in support)
        self.support = np.array([np.pad(s, (0, width - len(s)), mode="edge") for s in support])
        self.padding = np.array([np.arange(width) >= len(s) for s in support])
        self._cache = {}

    @property
    def unknowns(self):
        return len(self.free) * len(self.directions)

    # -- the constraints of a set of kept extrema -------------------------------------------
    def slope_rows(self, kept):
        """The slope constraints of a set of kept extrema as rows G (sparse) and bounds b,
        G @ dkappa/ds >= b at the samples, with a scale per row: on each monotone stretch
        sign * dkappa/ds >= margin; in the window around a kept extremum dkappa/ds runs
        monotonically from one sign to the other (consecutive samples), so the window holds
        exactly one extremum."""
        if kept is None:
            return csr_matrix((0, len(self.u))), np.zeros(0), np.zeros(0)
        report = self.report
        lo, hi = report.domain
        extrema = [report.extrema[i] for i in kept]
        ends = report.curvature(np.array([lo, hi]))
        values = [float(ends[0])] + [e.curvature for e in extrema] + [float(ends[1])]
        if self.normal is None:
            values = [abs(v) for v in values]
        places = [0.0] + [e.s / self.size for e in extrema] + \
            [report.arc_length(np.array([hi]))[0] / self.size]
        rows, columns, entries, bounds, scales = [], [], [], [], []

        def add(row_columns, row_entries, bound, scale):
            rows.extend([len(bounds)] * len(row_columns))
            columns.extend(row_columns)
            entries.extend(row_entries)
            bounds.append(bound)
            scales.append(scale)
        signs, mean_slopes, windows = [], [], []
        for j in range(len(values) - 1):
            a, b = places[j], places[j + 1]
            mean_slope = abs(values[j + 1] - values[j]) * self.size / max(b - a, 1e-300)
            signs.append(math.copysign(1.0, values[j + 1] - values[j]))
            mean_slopes.append(mean_slope)
            inside = np.flatnonzero((self.s >= a + (WINDOW * (b - a) if j > 0 else 0.0)) &
                                    (self.s <= b - (WINDOW * (b - a) if j < len(values) - 2
                                                    else 0.0)))
            windows.append(inside)
            if mean_slope > 0:
                for i in inside:
                    add([i], [signs[j]], SLOPE_MARGIN * mean_slope, mean_slope)
        for j in range(len(extrema)):
            first = windows[j][-1] if len(windows[j]) else 0
            last = windows[j + 1][0] if len(windows[j + 1]) else len(self.u) - 1
            scale = max(mean_slopes[j], mean_slopes[j + 1], 1e-300)
            for i in range(first, last):
                add([i, i + 1], [signs[j], -signs[j]], 0.0, scale)
        matrix = csr_matrix((entries, (rows, columns)), shape=(len(bounds), len(self.u)))
        return matrix, np.array(bounds), np.array(scales)

    # -- evaluation ---------------------------------------------------------------------------
    def _moved(self, x):
        """Derivatives r^(k) at the samples with the free poles moved by x."""
        shift = self.unit * x.reshape(len(self.free), -1) @ self.directions
        return [d + b @ shift for d, b in zip(self.derivatives, self.bases)]

    def slopes_and_jacobian(self, x):
        """kappa, dkappa/ds and the speed at the samples, and the derivatives of the three in x
        (dense (m, nx) each, by complex step on each free pole's support)."""
        key = x.tobytes()
        if key in self._cache:
            return self._cache[key]
        r = self._moved(x)
        values = _local(*r[1:], self.normal)
        dims = len(self.directions)
        jacobians = [np.zeros((len(self.u), len(self.free) * dims)) for _ in range(3)]
        rows = self.support                                    # (free, width)
        poles = np.arange(len(self.free))[:, None]
        for k, direction in enumerate(self.directions):
            step = [r[m][rows] + 1j * COMPLEX_STEP * self.unit * self.bases[m][rows, poles][
                ..., None] * direction for m in (1, 2, 3)]
            columns = np.broadcast_to(poles * dims + k, rows.shape)
            for jac, moved in zip(jacobians, _local(*step, self.normal)):
                jac[rows, columns] = np.where(self.padding, 0.0, moved.imag / COMPLEX_STEP)
        self._cache = {key: (*values, *jacobians)}      # the solver asks twice for each x
        return self._cache[key]

    def offsets(self, x):
        """r(u_j) - s(f_j) at the samples (normalised, (m, 3)): each sample of the moved curve
        from its foot f_j on the source (the foot is stationary: d offsets / dx is dr / dx)."""
        points = self.near_points + self.near_basis @ (
            self.unit * x.reshape(len(self.free), -1) @ self.directions)
        return points - self.spline(self.feet(points, self.near_u))

    def feet(self, points, start):
        """Parameters of the points' closest points on the source (`_closest`)."""
        return _closest(self.spline, points, start)

    def offsets_jacobian(self):
        """d offsets / dx: (m, 3, nx)."""
        return self.unit * np.einsum("mi,kd->mdik", self.near_basis, self.directions).reshape(
            len(self.near_u), 3, -1)

    # -- the two problems ---------------------------------------------------------------------
    def nearest(self, kept):
        """Problem 1: the least squares of the distances from the source (in NEAREST_UNIT of
        the extent, not in tolerances: the same curve whatever the tolerance, so the tolerance
        it reports does allow it) that meets the slope constraints."""
        rows = self.slope_rows(kept)
        dx = self.offsets_jacobian().reshape(-1, self.unknowns) / NEAREST_UNIT

        def objective(x):
            return (self.offsets(x) / NEAREST_UNIT).ravel(), dx
        x = _sqp(objective, lambda x: self._slope_constraints(x, rows),
                 np.zeros(self.unknowns))
        return _Solution(x, self.sample_deviation(x) if self._obeys(x, rows) else math.inf)

    def fairest(self, kept, start):
        """Problem 2: the least energy with every sample within MARGIN of the tolerance of the
        source and the slope constraints met, from start; kept None: no slope constraint."""
        rows = self.slope_rows(kept)
        energy = self._slope_energy if kept is None else self._lcg_energy(kept)

        def constraints(x):
            near, near_jac = self._deviation_constraints(x)
            slope, slope_jac = self._slope_constraints(x, rows)
            return np.r_[near, slope], np.vstack([near_jac, slope_jac])
        x = _sqp(energy, constraints, start.x)
        deviation = self.sample_deviation(x)
        if not (self._obeys(x, rows) and deviation <= self.tolerance):
            return start
        return _Solution(x, deviation)

    def _deviation_constraints(self, x):
        """MARGIN -+ each sample's offset from its foot along the source's normals there, in
        tolerances (>= 0 within the tolerance; a space curve's two normal components each
        within MARGIN / sqrt 2), and their derivatives (the foot is stationary)."""
        points = self.near_points + self.near_basis @ (
            self.unit * x.reshape(len(self.free), -1) @ self.directions)
        feet = self.feet(points, self.near_u)
        offsets = (points - self.spline(feet)) / self.unit
        tangent = self.first(feet)
        tangent /= np.linalg.norm(tangent, axis=1)[:, None]
        if self.normal is None:
            second = self.second(feet)
            normal = second - np.sum(second * tangent, axis=1)[:, None] * tangent
            length = np.linalg.norm(normal, axis=1)
            fallback = np.cross(tangent, self.directions[2])      # a straight stretch
            normal = np.where(length[:, None] > 1e-12, normal / np.maximum(length, 1e-300)[
                :, None], fallback / np.linalg.norm(fallback, axis=1)[:, None])
            normals, bound = [normal, np.cross(tangent, normal)], MARGIN / math.sqrt(2)
        else:
            normals, bound = [np.cross(self.normal, tangent)], MARGIN
        dx = self.offsets_jacobian() / self.unit                      # (m, 3, nx)
        values, jacobians = [], []
        for normal in normals:
            along = np.sum(offsets * normal, axis=1)
            jac = np.einsum("md,mdi->mi", normal, dx)
            values += [bound - along, bound + along]
            jacobians += [-jac, jac]
        return np.concatenate(values), np.vstack(jacobians)

    def _slope_constraints(self, x, rows):
        """The slope constraints in their scale (>= 0 when met) and their derivatives."""
        matrix, bounds, scales = rows
        if not len(bounds):
            return np.zeros(0), np.zeros((0, self.unknowns))
        _, slope, _, _, jac_slope, _ = self.slopes_and_jacobian(x)
        return (matrix @ slope - bounds) / scales, (matrix @ jac_slope) / scales[:, None]

    def _obeys(self, x, rows):
        """The slope constraints hold, to half their margin (a sample's rounding aside)."""
        matrix, bounds, scales = rows
        values = matrix @ self.slopes_and_jacobian(x)[1]
        return bool(np.all(values >= 0.5 * bounds - 1e-9 * scales))

    def _slope_energy(self, x):
        """Residuals whose squares sum to integral (dkappa/ds)^2 ds over its value at the
        source, and their derivatives."""
        _, slope, speed, _, jac_slope, jac_speed = self.slopes_and_jacobian(x)
        root = np.sqrt(self.w * speed / self.energy_scale)
        residual = root * slope
        jac = root[:, None] * jac_slope + (0.5 * residual / speed)[:, None] * jac_speed
        return residual, jac

    def _lcg_energy(self, kept):
        """Residuals of each monotone piece's LCG from a straight line: y = log|kappa_s| less
        its weighted least-squares line in x = log|kappa| (slope 1 + alpha: alpha given, or
        fitted per piece), weighted by ds.  Pieces: the stretches between kept extrema split at
        the source's inflections, less WINDOW of them next to an extremum or an inflection
        (where the LCG runs off).  Derivatives by complex step through the line fit."""
        pieces = self._lcg_pieces(kept)

        def energy(x):
            kappa, slope, speed, jac_kappa, jac_slope, _ = self.slopes_and_jacobian(x)
            residuals, jacobians = [], []
            for rows in pieces:
                rows = rows[(np.abs(kappa[rows]) > 0) & (np.abs(slope[rows]) > 0)]
                if len(rows) < 3:
                    continue
                weight = self.w[rows] * speed[rows]
                weight = weight / weight.sum()
                # each column: the samples with one unknown moved by a complex step
                k = kappa[rows, None] + 1j * COMPLEX_STEP * jac_kappa[rows]
                d = slope[rows, None] + 1j * COMPLEX_STEP * jac_slope[rows]
                line_x = np.log(k * np.sign(kappa[rows, None]))
                line_y = np.log(d * np.sign(slope[rows, None]))
                residual = np.sqrt(weight)[:, None] * _off_line(line_x, line_y, weight,
                                                                 self.alpha)
                residuals.append(residual[:, 0].real)
                jacobians.append(residual.imag / COMPLEX_STEP)
            if not residuals:
                return np.zeros(0), np.zeros((0, self.unknowns))
            return np.concatenate(residuals), np.vstack(jacobians)
        return energy

    def _lcg_pieces(self, kept):
        report = self.report
        lo, hi = report.domain
        kept = range(len(report.extrema)) if kept is None else kept
        cuts = sorted([lo, hi, *(report.extrema[i].u for i in kept), *report.inflections])
        pieces = []
        for a, b in zip(cuts[:-1], cuts[1:]):
            margin = WINDOW * (b - a)
            inner_a = a + (margin if a > lo else 0.0)
            inner_b = b - (margin if b < hi else 0.0)
            pieces.append(np.flatnonzero((self.u >= inner_a) & (self.u <= inner_b)))
        return pieces

    # -- the result ---------------------------------------------------------------------------
    def sample_deviation(self, x):
        return float(np.max(np.linalg.norm(self.offsets(x), axis=1))) * self.size

    def distance(self, poles, u):
        """The distance between the curve with these (world) poles and the source (model
        units), both ways: the larger of the largest distance of its points at u from the
        source and of the source's points at u from it (each to its closest point, by Newton
        from the same parameter, which can only overstate it); inf where the feet run
        backwards."""
        faired = BSpline(self.knots, (poles - self.origin) / self.size, self.degree)
        worst = 0.0
        for there, here in ((self.spline, faired), (faired, self.spline)):
            points = here(u)
            feet = _closest(there, points, u)
            if np.any(np.diff(feet) < 0):
                return math.inf
            worst = max(worst, float(np.max(np.linalg.norm(points - there(feet), axis=1))))
        return worst * self.size

    def poles_of(self, x):
        shift = self.unit * x.reshape(len(self.free), -1) @ self.directions
        poles = self.world.copy()
        poles[self.free] = (self.source[self.free] + shift) * self.size + self.origin
        return poles

    def needs(self, solution, wanted, at_most):
        """The smallest tolerance at which `solution` passes `result`'s checks, or None where
        its extrema do not."""
        if not math.isfinite(solution.deviation):
            return None
        poles = self.poles_of(solution.x)
        normal = None if self.normal is None else self.report.normal
        count = len(analyze_nurbs(self.degree, self.knots, poles, normal=normal).extrema)
        if count > wanted or (count < wanted and not at_most):
            return None
        dense = self.distance(poles, self.check_u)
        return max(solution.deviation / MARGIN, dense) * (1 + 1e-9)

    def result(self, solution, kept, wanted, at_most=False):
        """The checked Fairing of a solution: dense deviation within the tolerance and exactly
        `wanted` extrema (at most that with at_most, where a failed check gives back the source
        itself, which keeps its extrema)."""
        poles = self.poles_of(solution.x)
        deviation = self.distance(poles, self.check_u)
        normal = None if self.normal is None else self.report.normal
        after = analyze_nurbs(self.degree, self.knots, poles, normal=normal)
        count = len(after.extrema)
        failure = None
        if deviation > self.tolerance:
            failure = FairingError(
                f"fair: the faired curve is {deviation:.6g} from the source between the "
                f"samples, over the tolerance {self.tolerance:.6g}: allow a little more",
                deviation)
        elif count > wanted or (count < wanted and not at_most):
            failure = FairingError(
                f"fair: the faired curve has {count} interior curvature extrema, not the "
                f"{wanted} asked for: a slightly larger tolerance or another count may succeed")
        if failure is not None:
            raise failure
        kept = range(len(self.report.extrema)) if kept is None else kept
        return Fairing(self.degree, self.knots, poles, deviation,
                       len(self.report.extrema), count,
                       tuple(self.report.extrema[i].u for i in kept),
                       energy(self.degree, self.knots, self.world, normal),
                       energy(self.degree, self.knots, poles, normal), self.report, after)


def energy(degree, knots, poles, normal=None):
    """The scale-free L^3 integral (dkappa/ds)^2 ds of a non-rational B-spline (Gauss samples,
    ENERGY_SAMPLES per span)."""
    u, w = _samples(knots, ENERGY_SAMPLES)
    r = [_basis(degree, knots, u, k) @ poles for k in (1, 2, 3)]
    _, slope, speed = _local(*r, None if normal is None else np.asarray(normal, dtype=float))
    return float(np.sum(w * speed * slope ** 2) * np.sum(w * speed) ** 3)
