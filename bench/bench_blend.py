# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.lac_blend (issue 13): one solve + B-spline, and an audit of seeded random G2 data.

    /usr/bin/python3 bench/bench_blend.py [--cases N] [--audit M]

Speed: the median over N blends made from known two-piece LACs (alpha in [-2, 3], turnings
0.3 .. 4 rad, the generating alpha given) of fa.lac_blend, against fa.lac_hermite (today's G1
LAC segment of the same alpha between the same ends, its baseline in this run); and the median
with alpha free.  Target: <= 50 ms median for alpha given.  Audit: M random G2 data sets
(either orientation and curvature sign, scales 1e-2 .. 1e2, random alpha; S-shaped data,
which fixes alpha, with alpha None): how many give a
blend (each checked against OCC at its ends), an InfeasibleHermite (by reason), or any other
exception (target: none), whether fa.lac_blend_feasible agrees on every one, and whether
each blend has the stated profile (fa.analyze: at most one extremum, none when monotone; an S
blend one inflection).  Reports and
always exits 0: speed is measured here, never asserted.
"""
import argparse
import collections
import math
import os
import sys
import time

import bench_analyze  # noqa: F401  (puts the repository and FreeCAD on sys.path)

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from table import median_ms, record  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "tests", "freecad"))
from test_lac_blend_api import known_g2_data, random_g2_data  # noqa: E402


def audit(count):
    rng = np.random.default_rng(2027)
    outcomes, disagreements, misses = collections.Counter(), 0, 0
    for _ in range(count):
        data = random_g2_data(rng)
        alpha = float(rng.uniform(-2, 3))
        if data[2] * data[5] < 0:
            alpha = None      # S-shaped G2 data fixes alpha
        try:
            blend = fa.lac_blend(*data, alpha=alpha)
            outcomes["blend"] += 1
            curve = blend.curve
            chord = math.dist(data[0], data[3])
            report = fa.analyze(curve)
            profile = ((len(report.inflections), len(report.extrema)) == (1, 0) if
                       blend.inflection else (len(report.inflections), len(report.extrema))
                       == (0, 0 if blend.monotone else 1))
            if not ((curve.value(curve.LastParameter) - FreeCAD.Vector(*data[3])).Length
                    <= 1e-12 * chord and abs(curve.curvature(curve.LastParameter)
                                             / abs(data[5]) - 1) <= 1e-9 and profile):
                misses += 1
            made = True
        except fa.InfeasibleHermite as error:
            outcomes[f"InfeasibleHermite {error.reason}"] += 1
            made = False
        except Exception as error:   # noqa: BLE001  (what the audit counts)
            outcomes[f"other: {type(error).__name__}: {error}"] += 1
            continue
        disagreements += fa.lac_blend_feasible(*data, alpha=alpha) != made
    return outcomes, disagreements, misses


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cases", type=int, default=30)
    parser.add_argument("--audit", type=int, default=1000)
    args = parser.parse_args()
    rng = np.random.default_rng(5)
    cases, refused = [], 0
    while len(cases) < args.cases:
        case = known_g2_data(rng)
        try:
            fa.lac_blend(*case[1], alpha=case[0])          # (imports and caches, the first)
        except fa.InfeasibleHermite:     # 'precision': a piece beyond what doubles hold
            refused += 1
            continue
        cases.append(case)
    given = median_ms([lambda c=c: fa.lac_blend(*c[1], alpha=c[0]) for c in cases])
    g1 = median_ms([lambda c=c: fa.lac_hermite(c[1][0], c[1][1], c[1][3], c[1][4], c[0])
                    for c in cases if fa.lac_feasible(c[1][0], c[1][1], c[1][3], c[1][4], c[0])])
    free = median_ms([lambda c=c: fa.lac_blend(*c[1]) for c in cases[:10]])
    print(f"fa.lac_blend, alpha given: median {given:.1f} ms over {len(cases)} blends "
          f"(target <= 50 ms: {'met' if given <= 50 else 'MISSED'}); fa.lac_hermite on the "
          f"same ends: {g1:.1f} ms (ratio {given / g1:.2f})")
    print(f"fa.lac_blend, alpha free: median {free:.1f} ms over 10; known blends refused "
          f"(InfeasibleHermite 'precision') on the way: {refused}")
    record("lac_blend, alpha given (median)", given, target=50.0)
    record("lac_blend / lac_hermite", given, g1)
    record("lac_blend, alpha free (median)", free)
    if args.audit:
        start = time.perf_counter()
        outcomes, disagreements, misses = audit(args.audit)
        print(f"audit of {args.audit} random G2 data sets in {time.perf_counter() - start:.0f} s:")
        for outcome, n in sorted(outcomes.items()):
            print(f"  {n:5d}  {outcome}")
        print(f"  lac_blend_feasible disagreements: {disagreements}; blends missing their "
              f"end figures (OCC) or their curvature profile (fa.analyze): {misses}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
