# SPDX-License-Identifier: LGPL-2.1-or-later
"""The logarithmic curvature graph (LCG), its slope alpha, and the log-aesthetic residuals.

With g = d log|kappa| / dtau and h = d log(ds/dtau) / dtau in any regular parameter tau:

    LCG point:      (log rho, log(rho |ds/drho|)) = (-log|kappa|, log((ds/dtau) / |g|))
    slope (000):    alpha = kappa kappa_ss / kappa_s^2 - 1 = (g' - g h) / g^2
    E-L (001 (26)): kappa_ss - (alpha + 1) kappa_s^2 / kappa = kappa g^2 (alpha_pointwise - alpha)
                    / (ds/dtau)^2, so its norm over that of kappa_s^2 / kappa = kappa g^2 /
                    (ds/dtau)^2 is a weighted RMS of alpha_pointwise - alpha (`lac_deviation`)
    J_LAC (001 (18)): integral of sqrt((ds/dtau)^2 + alpha^2 rho^(2 alpha) g^2) dtau

All functions take a `CurvatureField` and span-space positions v.  The plural forms
(`fit_lines`, `lac_deviations`) do many pieces of a curve in one vectorised pass.
"""
import numpy as np

from .arclength import gauss_rule

ENERGY_RULE = gauss_rule(16)      # per quadrature interval, on which the speed is resolved
DEVIATION_RULE = gauss_rule(8)    # a relative residual norm needs no more per span


def alpha_from_log_derivatives(field, v, g, g1, h):
    """Pointwise alpha at v from the field's log derivatives there (`log_derivatives`)."""
    span = np.clip(np.floor(np.asarray(v)).astype(int), 0, field.spans - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha = (g1 - g * h) / g ** 2
    return np.where(field.constant[span] | ~np.isfinite(alpha), np.nan, alpha)


def lcg_from_local(kappa, g, speed):
    """LCG points from the field's local values (`CurvatureField.local`)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return -np.log(np.abs(kappa)), np.log(speed / np.abs(g))


def pointwise_alpha(field, v):
    """LCG slope at v; nan where undefined (curvature extrema, constant or zero curvature)."""
    return alpha_from_log_derivatives(field, v, *field.log_derivatives(v))


def lcg_points(field, v):
    """(log rho, log(rho |ds/drho|)) at v."""
    kappa, g, _, _, speed = field.local(v)
    return lcg_from_local(kappa, g, speed)


def alpha_and_lcg_points(field, v):
    """(pointwise alpha, log rho, log(rho |ds/drho|)) at v from one evaluation."""
    kappa, g, g1, h, speed = field.local(v)
    return (alpha_from_log_derivatives(field, v, g, g1, h), *lcg_from_local(kappa, g, speed))


def fit_lines(x, y, starts):
    """Least-squares lines y = slope x + intercept, one on each segment
    x[starts[k]:starts[k + 1]] (the last one runs to the end;
    none empty): arrays (slope, intercept, R^2, max |residual|), nan where a segment has
    fewer than 3 finite points or no spread in x."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    starts = np.asarray(starts, dtype=int)
    ok = np.isfinite(x) & np.isfinite(y)
    segment = np.repeat(np.arange(len(starts)), np.diff(np.append(starts, len(x))))

    def total(values):
        return np.add.reduceat(np.where(ok, values, 0.0), starts)

    count = total(np.ones_like(x))
    with np.errstate(divide="ignore", invalid="ignore"):
        mx, my = total(x) / count, total(y) / count
        dx, dy = x - mx[segment], y - my[segment]
        sxx, sxy, syy = total(dx * dx), total(dx * dy), total(dy * dy)
        slope = sxy / sxx
        intercept = my - slope * mx
        residual = np.abs(y - (slope[segment] * x + intercept[segment]))
        r2 = np.where(syy > 0, 1.0 - total(residual ** 2) / syy, 1.0)
    worst = np.fmax.reduceat(np.where(ok, residual, np.nan), starts)
    spread = (np.fmax.reduceat(np.where(ok, x, np.nan), starts)
              - np.fmin.reduceat(np.where(ok, x, np.nan), starts))
    reach = np.fmax.reduceat(np.where(ok, np.abs(x), np.nan), starts)
    defined = (count >= 3) & (spread > 1e-12 * np.fmax(1.0, reach))
    return tuple(np.where(defined, c, np.nan) for c in (slope, intercept, r2, worst))


def _el(kappa, g, g1, h, speed, alpha):
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        kappa_ss = kappa * (g ** 2 + g1 - g * h) / speed ** 2
        return kappa_ss, (alpha + 1) * kappa * g ** 2 / speed ** 2


def el_terms(field, v, alpha):
    """(kappa_ss, (alpha + 1) kappa_s^2 / kappa) at v: their difference is eq. (26)'s residual."""
    return _el(*field.local(v), alpha)


def _gauss_nodes(field, v0, v1, rule=ENERGY_RULE):
    """Gauss-Legendre nodes and weights (in span space) covering each [v0[k], v1[k]] on the
    field's quadrature intervals (spans, or parts of strongly rational spans), and the index
    k of each node's range."""
    v0, v1 = np.atleast_1d(np.asarray(v0, dtype=float)), np.atleast_1d(np.asarray(v1, dtype=float))
    cuts = field.quadrature_cuts
    first = np.clip(np.searchsorted(cuts, v0, side="right") - 1, 0, len(cuts) - 2)
    last = np.clip(np.searchsorted(cuts, v1, side="left"), first + 1, len(cuts) - 1)
    pieces = last - first
    k = np.repeat(np.arange(len(v0)), pieces)
    j = np.arange(pieces.sum()) - np.repeat(np.cumsum(pieces) - pieces, pieces) + first[k]
    lo, hi = np.maximum(cuts[j], v0[k]), np.minimum(cuts[j + 1], v1[k])
    keep = hi > lo
    lo, width, k = lo[keep], (hi - lo)[keep, None], k[keep]
    x, w = rule
    nodes, weights = lo[:, None] + width * x, width * w
    return nodes.ravel(), weights.ravel(), np.repeat(k, len(x))


def lac_energy(field, alpha, v0=None, v1=None):
    """J_LAC of paper 001, eq. (18), over [v0, v1] (default: the whole curve), in the model's
    units.  It is a length, not scale-free: scaled by L, a curve's J_LAC is
    L * integral sqrt(1 + L^(2 alpha - 2) sigma_s^2) ds (sigma = rho^alpha, s and rho before
    scaling), so only at alpha = 1 (or 0: the arc length) is it just L times the old value.
    Compare energies of curves in the same units and at the same alpha."""
    nodes, weights, _ = _gauss_nodes(field, 0.0 if v0 is None else v0,
                                     field.spans if v1 is None else v1)
    kappa, g, _, _, speed = field.local(nodes)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        rho = 1.0 / np.abs(kappa)
        integrand = np.sqrt(speed ** 2 + alpha ** 2 * rho ** (2 * alpha) * g ** 2)
    return float(integrand @ weights)


def lac_deviation(field, alpha, v0=None, v1=None):
    """How far from a log-aesthetic curve of slope alpha, as an RMS error in alpha: eq. (26)'s
    residual kappa_ss - (alpha+1) kappa_s^2/kappa = (kappa_s^2/kappa) (alpha_pointwise -
    alpha), in the L2 norm over arc length, divided by the norm of kappa_s^2/kappa.  That is
    the RMS of alpha_pointwise - alpha weighted by (kappa_s^2/kappa)^2 ds: 0 on an LAC of slope
    alpha, |d| against alpha + d, unit-free, and not bounded.  Points where the terms are
    undefined (zero curvature) are left out; nan when nothing is left or the curvature is
    constant (a circle or a line: alpha is undefined)."""
    return float(lac_deviations(field, alpha, 0.0 if v0 is None else v0,
                                field.spans if v1 is None else v1)[0])


def lac_deviations(field, alpha, v0, v1):
    """lac_deviation for each range [v0[k], v1[k]] (arrays) with slope alpha[k] (or one
    alpha for all)."""
    residual, scale = lac_deviation_norms(field, alpha, v0, v1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(scale > 0, residual / scale, np.nan)


def lac_deviation_norms(field, alpha, v0, v1):
    """(norm of eq. (26)'s residual, norm of kappa_s^2 / kappa) over each range, whose ratio
    is `lac_deviations`: ranges on several curves combine as sqrt(sum residual^2 / sum
    scale^2)."""
    ranges = np.size(v0)
    nodes, weights, k = _gauss_nodes(field, v0, v1, DEVIATION_RULE)
    local = field.local(nodes)
    a, b = _el(*local, np.broadcast_to(alpha, (ranges,))[k])
    weight = _el(*local, 0.0)[1]                          # kappa_s^2 / kappa
    ok = np.isfinite(a) & np.isfinite(b) & np.isfinite(weight)
    ds = np.where(ok, weights * local[-1], 0.0)

    def norm(x):
        return np.sqrt(np.bincount(k, np.where(ok, x, 0.0) ** 2 * ds, minlength=ranges))

    return norm(a - b), norm(weight)
