# SPDX-License-Identifier: LGPL-2.1-or-later
"""Chains of edges and the continuity at their joins.

Edges are chained by shared ends: end points within the position tolerance are one node (a
union of all pairs that close, so a cluster of nearly coincident ends is one node).  A node
of two edge ends is a join; a node of one is a free end; a node of three or more is a
junction, where chains stop (which way a chain goes on there is not guessed).  A chain that
comes back to its first node is closed and has as many joins as edges.  A chain runs the way
most of its edges do (a sketch or wire drawn one way reads that way).  A free end whose
nearest other free end lies within GAP_SEARCH of the edges' size (but outside the position
tolerance) is reported as a gap, with continuity 'none'.

At a join from edge a (its end, along the chain) to edge b (its start):

    gap             |P_b - P_a|
    angle           the angle between their unit tangents, atan2(|t_a x t_b|, t_a . t_b)
    curvature       (kappa_a, kappa_b), signed against the chain's plane normal when the whole
                    chain lies in one plane, else |kappa|
    curvature_jump  |kappa_b - kappa_a| / max(|kappa_a|, |kappa_b|) (0 when both are zero)
    dkappa_ds       (kappa_s before, after), along the chain; dkappa_ds_jump relative, like
                    the curvature's

and the continuity is the first condition that fails, in this order: gap > position ->
'none'; angle > angle -> 'G0'; curvature_jump > curvature -> 'G1'; the dkappa/ds jump (relative
like the curvature's) > slope -> 'G2'; else 'G3'.  A curvature (a slope) below STRAIGHT_KAPPA
/ size (/ size^2) counts as zero: a radius of a billion sizes is straight, as the curvature
analysis says.  Reversing an edge along its chain reverses its tangent and its signed
curvature and keeps the slope of the signed curvature (kappa'(s) of the reversed curve is
kappa' at the mirrored point); an unsigned slope changes sign.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

CONTINUITIES = ("none", "G0", "G1", "G2", "G3")
TOLERANCES = {"position": 1e-3,                  # model units (mm)
              "angle": math.radians(0.016),      # radians
              "curvature": 5e-3,                 # relative jump
              "slope": 5e-2}                     # relative jump of dkappa/ds
GAP_SEARCH = 0.01          # free ends this close (of the edges' size) are a gap, not apart
STRAIGHT_KAPPA = 1e-9      # |kappa| x size below this is zero (curvature.STRAIGHT_KAPPA)
PLANE_RTOL = 1e-9          # of the size: a chain this close to one plane is planar
ROUNDING = 1e-11           # angles below this (radians), gaps below this x the coordinates'
                           # size: the rounding of evaluating the ends, shown as 0


@dataclass(frozen=True)
class EdgeEnds:
    """What a join needs of one edge, along its own parameter: end points, unit tangents,
    curvatures and their slopes at (start, end), the plane normal its curvature is signed
    against (None: unsigned, a 3-D edge; a straight edge has curvature 0 anyway), and its
    size (the scale of the floors: a closed edge's ends are one point)."""
    points: tuple
    tangents: tuple
    curvatures: tuple
    slopes: tuple
    normal: tuple
    straight: bool
    size: float


@dataclass(frozen=True)
class Join:
    """The continuity where one edge of a chain meets the next (see the module docstring)."""
    edges: tuple           # references of the edges, in chain order (more at a junction)
    point: tuple           # where they meet (the end of the first)
    gap: float
    angle: float           # radians
    curvature: tuple       # (before, after)
    curvature_jump: float  # relative
    dkappa_ds: tuple       # (before, after)
    continuity: str        # 'none' | 'G0' | 'G1' | 'G2' | 'G3'
    dkappa_ds_jump: float  # relative, like curvature_jump

    def __str__(self):
        if len(self.edges) > 2:
            return f"junction of {', '.join(self.edges)}: {self.continuity}"
        k0, k1, s0, s1 = (x + 0.0 for x in (*self.curvature, *self.dkappa_ds))   # no -0
        gap, angle = self.shown_gap_and_angle()
        return (f"{self.edges[0]} -> {self.edges[1]}: {self.continuity}, gap {gap:.3g}, "
                f"angle {math.degrees(angle):.3g} deg, curvature {k0:.6g} -> {k1:.6g} "
                f"(jump {100 * self.curvature_jump:.3g} %), dkappa/ds {s0:.6g} -> {s1:.6g}")


    def shown_gap_and_angle(self):
        """(gap, angle) with the rounding of the ends' evaluation shown as 0 (ROUNDING)."""
        scale = max([1.0] + [abs(x) for x in self.point])
        return (0.0 if self.gap < ROUNDING * scale else self.gap,
                0.0 if self.angle < ROUNDING else self.angle)


@dataclass(frozen=True)
class Chain:
    """Edges in chain order: (index into the edges given, reversed along the chain)."""
    edges: tuple
    closed: bool


def tolerances_with(overrides):
    """TOLERANCES with the given entries replaced (None: the defaults)."""
    return dict(TOLERANCES, **(overrides or {}))


def chains(ends, tolerance):
    """(chains, junctions, gaps) of edges whose end points are ends[k] = (start, end).

    junctions: [[(edge, end), ...]] at nodes of three or more edge ends; gaps: [((edge, end),
    (edge, end))] of free ends nearest to each other within GAP_SEARCH of the edges' size."""
    points = np.asarray(ends, dtype=float).reshape(-1, 3)      # edge k: rows 2k, 2k + 1
    node = _cluster(points, tolerance)
    members = {}
    for row, n in enumerate(node):
        members.setdefault(n, []).append(row)
    visited = np.zeros(len(points) // 2, dtype=bool)
    found = []

    def walk(edge, entry):
        order, closed = [], False
        while True:
            visited[edge] = True
            order.append((edge, entry == 1))
            exit_row = 2 * edge + 1 - entry
            following = [r for r in members[node[exit_row]] if r != exit_row]
            if len(following) != 1:
                break
            edge, entry = divmod(following[0], 2)
            if visited[edge]:
                closed = edge == order[0][0]
                break
        if 2 * sum(back for _, back in order) > len(order):   # run the way most edges do
            order = order[:1] + order[:0:-1] if closed else order[::-1]
            order = [(k, not back) for k, back in order]
        return Chain(tuple(order), closed)

    starts = [row for rows in members.values() if len(rows) != 2 for row in rows]
    for row in starts:
        if not visited[row // 2]:
            found.append(walk(*divmod(row, 2)))
    for edge in range(len(visited)):          # what is left runs in loops
        if not visited[edge]:
            found.append(walk(edge, 0))
    junctions = [[divmod(r, 2) for r in rows] for rows in members.values() if len(rows) > 2]
    return found, junctions, _gaps(points, node, members)


def _cluster(points, tolerance):
    """Node index of every point: points within `tolerance`, chained, share one."""
    parent = np.arange(len(points))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for i, j in cKDTree(points).query_pairs(tolerance):
        parent[root(i)] = root(j)
    return np.array([root(i) for i in range(len(points))])


def _gaps(points, node, members):
    free = np.array([rows[0] for rows in members.values() if len(rows) == 1], dtype=int)
    if len(free) < 2:
        return []
    reach = GAP_SEARCH * float(np.linalg.norm(np.ptp(points, axis=0)))
    distance, nearest = cKDTree(points[free]).query(points[free], k=2)
    pairs = {tuple(sorted((int(free[i]), int(free[j[1]]))))
             for i, (d, j) in enumerate(zip(distance, nearest)) if d[1] <= reach
             and free[j[1]] // 2 != free[i] // 2}
    return [(divmod(a, 2), divmod(b, 2)) for a, b in sorted(pairs)]


def chain_normal(edges, chain, size):
    """The plane normal of a chain whose edges lie in one plane (their end points, and the
    normals of the curved ones, agree to PLANE_RTOL), else None."""
    normals = [np.array(edges[k].normal) for k, _ in chain.edges
               if not edges[k].straight and edges[k].normal is not None]
    curved = [edges[k] for k, _ in chain.edges if not edges[k].straight]
    if any(e.normal is None for e in curved):
        return None
    points = np.array([p for k, _ in chain.edges for p in edges[k].points])
    if normals:
        normal = normals[0]
        if any(abs(abs(n @ normal) - 1) > PLANE_RTOL for n in normals):
            return None
    else:                                   # only straight edges: the plane of their ends
        centred = points - points.mean(axis=0)
        if len(points) < 3 or np.linalg.matrix_rank(centred, tol=PLANE_RTOL * size) > 2:
            return None
        normal = np.linalg.svd(centred)[2][-1]
    if np.ptp(points @ normal) > PLANE_RTOL * size:
        return None
    return normal


def along(ends, reversed_, normal, side):
    """(point, tangent, kappa, kappa_s) of an edge at the `side` (0 start, 1 end) of its
    stretch along the chain; kappa signed against `normal` (None: unsigned)."""
    at = 1 - side if reversed_ else side
    tangent = np.array(ends.tangents[at]) * (-1.0 if reversed_ else 1.0)
    kappa, slope = ends.curvatures[at], ends.slopes[at]
    if normal is not None:
        sign = 1.0 if ends.normal is None or np.dot(ends.normal, normal) > 0 else -1.0
        kappa, slope = sign * kappa, sign * slope
        if reversed_:
            kappa = -kappa
    else:
        slope = slope * (math.copysign(1.0, kappa) if kappa else 1.0)
        kappa = abs(kappa)
        if reversed_:
            slope = -slope
    return np.array(ends.points[at]), tangent, kappa, slope


def join(names, before, after, tolerances, size):
    """The Join between (point, tangent, kappa, slope) `before` (end of the first edge) and
    `after` (start of the next)."""
    (p, t, k0, s0), (q, u, k1, s1) = before, after
    gap = float(np.linalg.norm(q - p))
    angle = float(math.atan2(np.linalg.norm(np.cross(t, u)), float(t @ u)))
    jump = _relative(k0, k1, STRAIGHT_KAPPA / size)
    slope_jump = _relative(s0, s1, STRAIGHT_KAPPA / size ** 2)
    if gap > tolerances["position"]:
        continuity = "none"
    elif angle > tolerances["angle"]:
        continuity = "G0"
    elif jump > tolerances["curvature"]:
        continuity = "G1"
    elif slope_jump > tolerances["slope"]:
        continuity = "G2"
    else:
        continuity = "G3"
    return Join(tuple(names), tuple(map(float, p)), gap, angle, (float(k0), float(k1)),
                float(jump), (float(s0), float(s1)), continuity, float(slope_jump))


def _relative(a, b, floor):
    """|b - a| / max(|a|, |b|), with values below floor taken as zero."""
    a, b = (x if abs(x) >= floor else 0.0 for x in (a, b))
    largest = max(abs(a), abs(b))
    return abs(b - a) / largest if largest else 0.0


def junction(names, points):
    """The Join reported where three or more edges meet (no continuity is judged)."""
    points = np.asarray(points)
    spread = float(np.max(np.linalg.norm(points - points[0], axis=1)))
    nan = math.nan
    return Join(tuple(names), tuple(map(float, points[0])), spread, nan, (nan, nan), nan,
                (nan, nan), "none", nan)


def chain_joins(edges, names, chain, tolerances, size):
    """The joins along a chain (its last to its first too when it is closed)."""
    normal = chain_normal(edges, chain, size)
    steps = list(zip(chain.edges[:-1], chain.edges[1:]))
    if chain.closed:
        steps.append((chain.edges[-1], chain.edges[0]))
    return [join((names[a], names[b]), along(edges[a], ra, normal, 1),
                 along(edges[b], rb, normal, 0), tolerances, size)
            for (a, ra), (b, rb) in steps]


def edges_size(edges):
    """The scale of the floors for a set of EdgeEnds: the box of their ends, or the largest
    edge (a closed edge's ends are one point)."""
    ends = np.reshape([e.points for e in edges], (-1, 3))
    return max(float(np.linalg.norm(np.ptp(ends, axis=0))), *(e.size for e in edges))


def all_joins(edges, names, tolerances=None):
    """Every join, junction and gap of the edges (EdgeEnds, with names): [Join], chain by
    chain in order, then the junctions, then the gaps."""
    tolerances = tolerances_with(tolerances)
    ends = [e.points for e in edges]
    size = edges_size(edges)
    found, junctions, gaps = chains(ends, tolerances["position"])
    result = [j for chain in found for j in chain_joins(edges, names, chain, tolerances, size)]
    result += [junction([names[k] for k, _ in meeting],
                        [edges[k].points[end] for k, end in meeting]) for meeting in junctions]
    for (a, end_a), (b, end_b) in gaps:
        chain = Chain(((a, end_a == 0), (b, end_b == 1)), False)
        result += chain_joins(edges, names, chain, tolerances, size)
    return result
