# SPDX-License-Identifier: LGPL-2.1-or-later
"""Exact curvature of a planar offset curve, from its basis curve's CurvatureField.

The offset of a planar curve r (unit tangent T, plane normal n, signed curvature kappa against
n) by e towards the right, r_o = r - e (n x T), has in the same parameter

    kappa_o = kappa / f,   ds_o = f ds,   f = 1 + e kappa   (f > 0: no cusp),

so with g = d log|kappa| / dtau, g' and h = d log(ds/dtau) / dtau of the basis:

    g_o = g / f,   g_o' = g' / f - e kappa g^2 / f^2,   h_o = h + e kappa g / f,
    s_o = s + e * integral of kappa ds.

|kappa_o| rises where |kappa| does (g_o has g's sign), so the extrema, inflections, constant
and straight spans and knot jumps are the basis curve's own.  OCC's OffsetCurve of distance d
and reference direction V moves along T x V, which is - sign(V . n) (n x T): e = d sign(V . n).
Where f reaches 0 (the radius of curvature equals |e| on the convex side) the offset has a
cusp: ValueError.
"""
import numpy as np

from .arclength import kronrod_w, kronrod_x
from .nurbs import plane_basis

CUSP_RTOL = 1e-9          # f this small: the offset has (nearly) a cusp
INVERSE_SAMPLES = 64      # per span, in the table at_arc_length starts its Newton steps from


class OffsetField:
    """The interface of a CurvatureField for the offset by e (see the module docstring) of
    the planar curve of `basis`, a CurvatureField."""

    def __init__(self, basis, e):
        if not basis.planar:
            raise ValueError("an exact offset needs a planar basis curve")
        self.basis, self.e = basis, float(e)
        self.curve = _OffsetPoints(basis, self.e)
        for name in ("breaks", "span_lengths", "spans", "normal", "planar", "beta", "rational",
                     "straight", "constant", "quadrature_cuts", "domain", "size"):
            setattr(self, name, getattr(basis, name))
        boundaries, _, _ = basis.features()
        before, _, _ = basis.knot_jumps()
        kappa = np.concatenate([basis.curvature(np.append(boundaries, basis.spans)), before])
        f = 1 + self.e * kappa
        if not np.all(f > CUSP_RTOL):
            radius = 1 / np.abs(kappa[np.argmin(f)])
            raise ValueError(f"the offset by {abs(self.e):g} has a cusp: the basis curve's "
                             f"radius of curvature reaches {radius:g} on the side it moves "
                             "towards; offset by less than that, or to the other side")
        widths = np.diff(self.quadrature_cuts)
        turn = np.array([self._turning(a, w) for a, w in zip(self.quadrature_cuts[:-1], widths)])
        self._cut_turn = np.concatenate([[0.0], np.cumsum(turn)])
        self.length = float(self.arc_length(float(self.spans)))
        self._table = None

    def _turning(self, start, width):
        """Integral of kappa ds over [start, start + width] (span space), by Gauss-Legendre."""
        kappa, _, _, _, speed = self.basis.local(start + width * kronrod_x)
        return width * float((kappa * speed) @ kronrod_w)

    def _f(self, kappa):
        return 1 + self.e * kappa

    # -- pointwise quantities ------------------------------------------------------------------
    def curvature(self, v):
        kappa = self.basis.curvature(v)
        return kappa / self._f(kappa)

    def local(self, v):
        kappa, g, g1, h, speed = self.basis.local(v)
        f = self._f(kappa)
        with np.errstate(divide="ignore", invalid="ignore"):
            g_o = g / f
            return (kappa / f, g_o, g1 / f - self.e * kappa * g * g_o / f,
                    h + self.e * kappa * g_o, f * speed)

    def log_derivatives(self, v):
        return self.local(v)[1:4]

    def curvature_slope(self, v):
        """kappa_o = kappa / f and ds_o = f ds give dkappa_o / ds_o = (dkappa / ds) / f^3."""
        return self.basis.curvature_slope(v) / self._f(self.basis.curvature(v)) ** 3

    def end_tangent(self, end):
        return self.basis.end_tangent(end)     # f > 0: the offset runs along its basis

    def speed(self, v):
        return self._f(self.basis.curvature(v)) * self.basis.speed(v)

    def arc_length(self, v):
        v = np.asarray(v, dtype=float)
        cuts = self.quadrature_cuts
        j = np.clip(np.searchsorted(cuts, v, side="right") - 1, 0, len(cuts) - 2)
        width = v - cuts[j]
        kappa, _, _, _, speed = self.basis.local(cuts[j][..., None] + width[..., None] * kronrod_x)
        partial = width * ((kappa * speed) @ kronrod_w)
        return self.basis.arc_length(v) + self.e * (self._cut_turn[j] + partial)

    def at_arc_length(self, s):
        """Span-space positions at offset arc lengths s: interpolated in a table, then two
        Newton steps ds_o/dv = speed."""
        if self._table is None:
            v = np.linspace(0, self.spans, INVERSE_SAMPLES * self.spans + 1)
            self._table = self.arc_length(v), v
        s = np.asarray(s, dtype=float)
        v = np.interp(s, *self._table)
        for _ in range(2):
            with np.errstate(divide="ignore", invalid="ignore"):
                step = (self.arc_length(v) - s) / self.speed(v)
            v = np.clip(v - np.where(np.isfinite(step), step, 0.0), 0.0, self.spans)
        return v

    # -- parameter spaces and features: the basis curve's ---------------------------------------
    def to_span_space(self, u):
        return self.basis.to_span_space(u)

    def to_parameter(self, v):
        return self.basis.to_parameter(v)

    def features(self):
        return self.basis.features()

    def knot_jumps(self, knots=None):
        before, after, turn = self.basis.knot_jumps(knots)
        return before / self._f(before), after / self._f(after), turn

    def seam(self, boundaries, trends):
        kind, before, after, turn = self.basis.seam(boundaries, trends)
        if before is None:
            return kind, before, after, turn
        return kind, before / self._f(before), after / self._f(after), turn


class _OffsetPoints:
    """Points of the offset curve at the basis NURBS parameters t (the `curve` of the field)."""

    def __init__(self, basis, e):
        self.basis, self.e = basis, e
        curve = basis.curve
        self.degree, self.rational, self.closed = curve.degree, curve.rational, curve.closed
        self.domain = curve.domain

    def point(self, t):
        field = self.basis
        v = field.to_span_space(t)
        i, tau = field._locate_spans(v)
        r1 = field._derivatives(i, tau, 1)[1]      # in the field's plane coordinates
        tangent = r1 / np.linalg.norm(r1, axis=-1, keepdims=True)
        points = field.curve.point(t)
        if points.shape[-1] == 2:
            left = np.stack([-tangent[..., 1], tangent[..., 0]], axis=-1)
        else:
            e1, e2 = plane_basis(field.normal)
            left = np.multiply.outer(-tangent[..., 1], e1) + np.multiply.outer(tangent[..., 0], e2)
        return points - self.e * left

