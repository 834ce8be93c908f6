# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.fair (issue 15): fairing a 50-span cubic, and an audit on real CAD edges.

    /usr/bin/python3 bench/bench_fairing.py [--repeats N] [--corpus FOLDER] [--edges M]

Speed: the median over N runs of fa.fair of a 100 mm T-cubic piece as a 50-span cubic with
three poles moved 5 um across it (which makes 6 curvature extrema), tolerance 0.02 mm, the
extrema left to fa.fair (it removes them all) and asked for (0); against OCC's
Part.BSplineCurve.approximate of 1000 points of the same edge to the same tolerance (its
baseline in this run: the smoothing a user would do otherwise).  Target: <= 1 s median.
Audit: fa.fair at 1e-3 of each edge's length on up to M non-rational B-spline and Bezier edges
of the real files in FOLDER (../shared/corpus_real by default, read in place): how many are
faired, the documented errors of the others, any other exception (target: none), the extrema
before and after (target: never more), the largest distance from the source by OCC's
distToShape over the tolerance (target: <= 1; tolerances above 1e-6 mm only: below, OCC's
distance is its own rounding), the time per edge.  Reports and always exits 0:
speed is measured here, never asserted.
"""
import argparse
import collections
import os
import sys
import time

import bench_analyze  # noqa: F401  (puts the repository and FreeCAD on sys.path)

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402
import Part  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from bench_fit import CORPUS, edges  # noqa: E402
from table import median_ms, record  # noqa: E402

TESTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests")
sys.path[:0] = [TESTS, os.path.join(TESTS, "freecad")]      # the tests' curve and distance
from test_fairing_api import occ_distance, wiggly_curve  # noqa: E402


OCC_PRECISION = 1e-6     # mm: OCC's distToShape is not to be read below this


def speed(repeats):
    source = wiggly_curve(spans=50, move=0.005).toShape()
    before = len(fa.analyze(source).extrema)
    result = fa.fair(source, 0.02)
    free = median_ms([lambda: fa.fair(source, 0.02)] * repeats)
    zero = median_ms([lambda: fa.fair(source, 0.02, extrema=0)] * repeats)
    points = source.discretize(1000)
    occ = median_ms([lambda: Part.BSplineCurve().approximate(Points=points, Tolerance=0.02)]
                    * repeats)
    print(f"fa.fair of a 50-span cubic ({before} extrema -> {result.extrema_after}, deviation "
          f"{result.max_deviation:.4f} of 0.02): median {free:.0f} ms extrema free, {zero:.0f} "
          f"ms extrema = 0 over {repeats} (target <= 1000 ms: "
          f"{'met' if max(free, zero) <= 1000 else 'MISSED'}); OCC's approximate of 1000 "
          f"points to the same tolerance {occ:.0f} ms (ratio {free / occ:.2f})")
    record("fair, 50-span cubic, extrema free (median)", free, target=1000.0)
    record("fair, 50-span cubic, extrema = 0 (median)", zero, target=1000.0)
    record("fair / OCC approximate to the tolerance", free, occ)


def audit(folder, limit):
    outcomes, ratios, times = collections.Counter(), [], []
    before_total = after_total = changed = 0
    for name, edge in edges(folder, limit, planar_only=False):
        tolerance = 1e-3 * edge.Length
        start = time.perf_counter()
        try:
            result = fa.fair(edge, tolerance)
        except fa.FairingError as error:
            outcomes["FairingError: " + str(error).split(":")[1].strip()[:50]] += 1
            continue
        except ValueError as error:   # documented: a rational curve, a line
            outcomes["ValueError: " + str(error).split(":")[1].strip()[:50]] += 1
            continue
        except Exception as error:   # noqa: BLE001  (what the audit counts)
            outcomes[f"UNDOCUMENTED {type(error).__name__}: {str(error)[:60]}"] += 1
            continue
        finally:
            times.append(time.perf_counter() - start)
        outcomes["faired"] += 1
        if tolerance > OCC_PRECISION:        # (below it OCC's distance is its own rounding)
            ratios.append(occ_distance(edge, result.curve.toShape(), 50) / tolerance)
        before_total += result.extrema_before
        after_total += result.extrema_after
        changed += result.extrema_after < result.extrema_before
        if result.extrema_after > result.extrema_before:
            outcomes["MORE EXTREMA"] += 1
    print(f"audit: fa.fair at 1e-3 of the length on {sum(outcomes.values())} B-spline / Bezier "
          f"edges of {folder}:")
    for outcome, n in sorted(outcomes.items()):
        print(f"  {n:5d}  {outcome}")
    if ratios:
        print(f"  curvature extrema {before_total} -> {after_total} ({changed} edges changed); "
              f"OCC distance / tolerance: max {max(ratios):.4f}, median "
              f"{np.median(ratios):.3f}; time per edge median {1e3 * np.median(times):.0f} "
              f"ms, max {max(times):.1f} s")
        record("fair audit: largest OCC distance / tolerance", max(ratios), target=1.0,
               unit="")
        record("fair audit: extrema removed (of before)", before_total - after_total,
               before_total, unit="", lower_is_better=False)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--corpus", default=CORPUS)
    parser.add_argument("--edges", type=int, default=200)
    args = parser.parse_args()
    speed(args.repeats)
    if os.path.isdir(args.corpus):
        audit(args.corpus, args.edges)
    else:
        print(f"audit skipped: no corpus at {args.corpus}")


if __name__ == "__main__":
    main()
