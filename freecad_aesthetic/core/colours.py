# SPDX-License-Identifier: LGPL-2.1-or-later
"""Paper 000's colour scheme: hue from the LCG slope alpha, tone from the curvature trend.

Alpha runs from blue (alpha -> -inf, next to a curvature maximum) through green (alpha ~ 0.5)
to red (alpha -> +inf, next to a minimum), compressed by an arctangent so every alpha has a
colour.  Light tones where |kappa| increases, saturated tones where it decreases; grey where
alpha is undefined (arcs, lines).
"""
import numpy as np

LIGHT = (0.35, 1.0)        # (saturation, value) where |kappa| increases
SATURATED = (1.0, 0.85)    # where |kappa| decreases
UNDEFINED = (0.6, 0.6, 0.6)


def alpha_hue(alpha):
    """Hue in [0, 2/3] (red .. blue) for alpha; nan stays nan."""
    t = 0.5 + np.arctan(np.asarray(alpha, dtype=float) - 0.5) / np.pi
    return (1.0 - t) * 2.0 / 3.0


def _hsv_to_rgb(h, s, v):
    i = np.floor(h * 6.0).astype(int) % 6
    f = h * 6.0 - np.floor(h * 6.0)
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    table = np.stack([np.stack(c, axis=-1) for c in
                      ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))])
    return np.take_along_axis(table, i[None, :, None], axis=0)[0]


def aesthetic_colours(alpha, trend):
    """RGB rows in [0, 1] for samples with LCG slope `alpha` and |kappa| `trend` (+1 / -1 / 0)."""
    alpha = np.atleast_1d(np.asarray(alpha, dtype=float))
    trend = np.broadcast_to(np.asarray(trend), alpha.shape)
    hue = alpha_hue(alpha)
    saturation = np.where(trend > 0, LIGHT[0], SATURATED[0])
    value = np.where(trend > 0, LIGHT[1], SATURATED[1])
    rgb = _hsv_to_rgb(np.nan_to_num(hue), saturation * np.ones_like(hue), value * np.ones_like(hue))
    undefined = ~np.isfinite(hue) | (trend == 0)
    rgb[undefined] = UNDEFINED
    return rgb


# Join classes (core.joins.CONTINUITIES and 'junction'), worst to best: the traffic-light order
# of Rhino's and Alias's continuity checks, blue for the best (curvature-rate continuous).
CONTINUITY_COLOURS = {"none": (0.85, 0.1, 0.1), "G0": (1.0, 0.5, 0.0),
                      "G1": (0.95, 0.8, 0.0), "G2": (0.1, 0.7, 0.2), "G3": (0.15, 0.45, 1.0),
                      "junction": (0.7, 0.2, 0.8)}
