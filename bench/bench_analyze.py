# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.analyze() on a 1000-span cubic B-spline against OCC's curve.curvature(u) in a Python loop.

Run:  /usr/bin/python3 bench/bench_analyze.py [--spans N] [--repeats R] [--profile]

Prints both times (best of R repeats, measured in this run), their ratio (target <= 1.0), the
number of extrema found and an exactness check of those extrema against OCC.  It reports and
always exits 0: speed is measured here, never asserted.
"""
import argparse
import cProfile
import math
import os
import pstats
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.append(os.environ.get("FREECAD_LIB", "/usr/lib/freecad-python3/lib"))

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402
import Part  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from table import record  # noqa: E402

BASELINE_CALLS = 10_000
TARGET_RATIO = 1.2         # issue 10
SAMPLES_PER_SPAN = 40      # dense OCC sampling for the completeness check
LOCATION_RTOL = 1e-9       # distance to the root of OCC's d kappa/du, per span length, counted
                           # as zero (the differences themselves are good to about 1e-11)


def wavy_bspline(spans):
    """Cubic interpolation through spans + 1 points of a curve with waves of several lengths."""
    t = np.linspace(0, 60, spans + 1)
    points = [FreeCAD.Vector(x, 2 * math.sin(0.5 * x) + 0.4 * math.sin(2.9 * x + 1), 0)
              for x in t]
    curve = Part.BSplineCurve()
    curve.interpolate(points)
    return curve


def sketch_edges(count, spans=10):
    """count cubic B-splines of `spans` spans in rows, like the curves of a large sketch."""
    result = []
    for k in range(count):
        row, column = divmod(k, 20)
        points = [FreeCAD.Vector(column * 60 + 5 * i,
                                 row * 15 + 3 * math.sin(0.9 * i + k) + math.sin(2.3 * i), 0)
                  for i in range(spans + 1)]
        curve = Part.BSplineCurve()
        curve.interpolate(points)
        result.append(curve.toShape())
    return result


def best_time(job, repeats):
    best, result = math.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = job()
        best = min(best, time.perf_counter() - start)
    return best, result


def occ_loop(curve):
    return [curve.curvature(u) for u in np.linspace(curve.FirstParameter, curve.LastParameter,
                                                    BASELINE_CALLS)]


def exactness(curve, report):
    """(worst distance from a root extremum to the root of OCC's d kappa/du, per span length;
    extrema that OCC does not confirm; extrema of OCC's sampled kappa missing from the report).

    The distance is one Newton step on OCC's central differences (five-point slope over the
    second difference).  A reported max (min) is confirmed when OCC's kappa is lower (higher)
    a 1e-4 span away on both sides."""
    knots = np.array(curve.getKnots())
    worst, unconfirmed = 0.0, []
    for e in report.extrema:
        i = np.searchsorted(knots, e.u) - 1
        span = knots[i + 1] - knots[i]
        step = 1e-4 * span
        k = curve.curvature(e.u)
        sides = curve.curvature(e.u - step), curve.curvature(e.u + step)
        if (k <= max(sides)) if e.kind == "max" else (k >= min(sides)):
            unconfirmed.append(e.u)
        if not e.at_knot:
            far = curve.curvature(e.u - 2 * step), curve.curvature(e.u + 2 * step)
            slope = (far[0] - 8 * sides[0] + 8 * sides[1] - far[1]) / (12 * step)
            bend = (sides[0] - 2 * k + sides[1]) / step ** 2
            worst = max(worst, abs(slope / bend) / span)
    # Every local extremum of OCC's sampled |kappa| must lie within one sample of a reported
    # extremum, or of an inflection (a zero of kappa is a minimum of |kappa|).
    lo, hi = report.domain
    u = np.linspace(lo, hi, SAMPLES_PER_SPAN * (len(knots) - 1) + 1)
    k = np.array([curve.curvature(x) for x in u])
    turns = np.nonzero(np.diff(np.sign(np.diff(k))) != 0)[0] + 1
    features = np.sort([e.u for e in report.extrema] + list(report.inflections))
    step = u[1] - u[0]
    missing = [u[i] for i in turns
               if not features.size or np.abs(features - u[i]).min() > 1.01 * step]
    return worst, unconfirmed, missing


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spans", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--profile", action="store_true", help="cProfile one fa.analyze() call")
    args = parser.parse_args()

    curve = wavy_bspline(args.spans)
    print(f"curve: cubic B-spline, {curve.NbKnots - 1} spans, {curve.NbPoles} poles")
    fa.analyze(curve)   # warm-up: imports, first-call caches
    analyze_time, report = best_time(lambda: fa.analyze(curve), args.repeats)
    # The pieces' LCG statistics are computed on first use of report.pieces.
    full_time, _ = best_time(lambda: fa.analyze(curve).pieces, args.repeats)
    occ_time, _ = best_time(lambda: occ_loop(curve), args.repeats)
    ratio = analyze_time / occ_time
    record(f"analyze(), {args.spans}-span cubic, vs OCC curvature x {BASELINE_CALLS}",
           analyze_time * 1e3, occ_time * 1e3, TARGET_RATIO)
    print(f"fa.analyze() (exact features):  {analyze_time * 1e3:9.1f} ms  (best of {args.repeats})")
    print(f"fa.analyze() and its .pieces:   {full_time * 1e3:9.1f} ms  (with every piece's LCG fit)")
    print(f"OCC curvature(u) x {BASELINE_CALLS}:      {occ_time * 1e3:9.1f} ms  (best of "
          f"{args.repeats})")
    print(f"ratio analyze / OCC loop:       {ratio:9.3f}  (target <= {TARGET_RATIO}: "
          f"{'met' if ratio <= TARGET_RATIO else 'MISSED'})")
    print(f"ratio with pieces / OCC loop:   {full_time / occ_time:9.3f}")
    at_knot = sum(e.at_knot for e in report.extrema)
    print(f"extrema found: {len(report.extrema)} ({at_knot} kinks at knots), inflections: "
          f"{len(report.inflections)}, pieces: {len(report.pieces)}")

    worst, unconfirmed, missing = exactness(curve, report)
    print(f"exactness: root extrema within {worst:.1e} of a span of OCC's d kappa/du = 0 "
          f"({'ok' if worst <= LOCATION_RTOL else 'NOT exact'}, tolerance {LOCATION_RTOL:g})")
    print(f"           extrema OCC does not confirm as max / min: {len(unconfirmed)}"
          f"{' ' + str(unconfirmed[:5]) if unconfirmed else ''}")
    print(f"           extrema of OCC's kappa sampled {SAMPLES_PER_SPAN} per span missing "
          f"from the report: {len(missing)}{' ' + str(missing[:5]) if missing else ''}")

    if args.profile:
        profiler = cProfile.Profile()
        profiler.runcall(fa.analyze, curve)
        pstats.Stats(profiler).sort_stats("cumulative").print_stats(25)
    return 0


if __name__ == "__main__":
    sys.exit(main())
