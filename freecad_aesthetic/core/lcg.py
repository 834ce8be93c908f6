"""The logarithmic curvature graph (LCG), its slope alpha, and the log-aesthetic residuals.

With g = d log|kappa| / dtau and h = d log(ds/dtau) / dtau in any regular parameter tau:

    LCG point:      (log rho, log(rho |ds/drho|)) = (-log|kappa|, log((ds/dtau) / |g|))
    slope (000):    alpha = kappa kappa_ss / kappa_s^2 - 1 = (g' - g h) / g^2
    E-L (001 (26)): kappa_ss - (alpha + 1) kappa_s^2 / kappa = kappa g^2 (alpha_pointwise - alpha)
                    / (ds/dtau)^2
    J_LAC (001 (18)): integral of sqrt((ds/dtau)^2 + alpha^2 rho^(2 alpha) g^2) dtau

All functions take a `CurvatureField` and span-space positions v.
"""
import numpy as np

from .curvature import _gauss_w, _gauss_x


def pointwise_alpha(field, v):
    """LCG slope at v; nan where undefined (curvature extrema, constant or zero curvature)."""
    g, g1, h = field.log_derivatives(v)
    span = np.clip(np.floor(np.asarray(v)).astype(int), 0, field.spans - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha = (g1 - g * h) / g ** 2
    return np.where(field.constant[span] | ~np.isfinite(alpha), np.nan, alpha)


def lcg_points(field, v):
    """(log rho, log(rho |ds/drho|)) at v."""
    g, _, _ = field.log_derivatives(v)
    with np.errstate(divide="ignore", invalid="ignore"):
        return -np.log(np.abs(field.curvature(v))), np.log(field.speed(v) / np.abs(g))


def fit_line(x, y):
    """Least-squares line y = slope x + intercept: (slope, intercept, R^2, max |residual|)."""
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(x) < 3 or np.ptp(x) <= 1e-12 * max(1.0, np.abs(x).max()):
        return np.nan, np.nan, np.nan, np.nan
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    total = np.sum((y - y.mean()) ** 2)
    r2 = 1.0 - np.sum(residual ** 2) / total if total > 0 else 1.0
    return float(slope), float(intercept), float(r2), float(np.abs(residual).max())


def el_terms(field, v, alpha):
    """(kappa_ss, (alpha + 1) kappa_s^2 / kappa) at v: their difference is eq. (26)'s residual."""
    g, g1, h = field.log_derivatives(v)
    kappa, speed = field.curvature(v), field.speed(v)
    with np.errstate(invalid="ignore", over="ignore"):
        kappa_ss = kappa * (g ** 2 + g1 - g * h) / speed ** 2
        return kappa_ss, (alpha + 1) * kappa * g ** 2 / speed ** 2


def _gauss_nodes(v0, v1):
    """Gauss-Legendre nodes and weights (in span space) covering [v0, v1] span by span."""
    cuts = np.unique(np.concatenate([[v0, v1], np.arange(np.ceil(v0), np.floor(v1) + 1)]))
    cuts = cuts[(cuts >= v0) & (cuts <= v1)]
    lo, width = cuts[:-1, None], np.diff(cuts)[:, None]
    return (lo + width * _gauss_x).ravel(), (width * _gauss_w).ravel()


def lac_energy(field, alpha, v0=None, v1=None):
    """J_LAC of paper 001, eq. (18), over [v0, v1] (default: the whole curve)."""
    nodes, weights = _gauss_nodes(0.0 if v0 is None else v0, field.spans if v1 is None else v1)
    g, _, _ = field.log_derivatives(nodes)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        rho = 1.0 / np.abs(field.curvature(nodes))
        integrand = np.sqrt(field.speed(nodes) ** 2 + alpha ** 2 * rho ** (2 * alpha) * g ** 2)
    return float(integrand @ weights)


def lac_deviation(field, alpha, v0=None, v1=None):
    """How far from a log-aesthetic curve of slope alpha: relative L2 norm of eq. (26)'s
    residual over arc length, ||kappa_ss - (alpha+1) kappa_s^2/kappa|| / (||kappa_ss|| +
    ||(alpha+1) kappa_s^2/kappa||), in [0, 1]; 0 on an LAC.  Points where the terms are
    undefined (zero curvature) are left out; nan when nothing is left."""
    nodes, weights = _gauss_nodes(0.0 if v0 is None else v0, field.spans if v1 is None else v1)
    a, b = el_terms(field, nodes, alpha)
    ds = weights * field.speed(nodes)
    ok = np.isfinite(a) & np.isfinite(b)
    if not ok.any():
        return np.nan

    def norm(x):
        return np.sqrt(np.sum(x[ok] ** 2 * ds[ok]))

    scale = norm(a) + norm(b)
    return float(norm(a - b) / scale) if scale > 0 else 0.0
