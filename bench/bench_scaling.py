# SPDX-License-Identifier: LGPL-2.1-or-later
"""How fa.analyze's cost grows with the spans, what a rational 3-D curve costs against a
planar polynomial one, and what fa.analyze_many saves on many small edges (issue 10's
targets; measured, printed and recorded, never asserted).

Run:  /usr/bin/python3 bench/bench_scaling.py [--repeats R] [--largest N]

- cost per span of fa.analyze on cubics of 1k, 10k and 100k spans (target: flat, <= 10 us);
- fa.analyze of the 10k-span cubic against OCC's curvature(u) at 10 points per span in a
  Python loop (target <= 0.5);
- fa.analyze of a rational 3-D cubic against the planar polynomial one of as many spans
  (target <= 2);
- fa.analyze_many of 200 edges of 10 spans against fa.analyze of each.
"""
import argparse
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.append(os.environ.get("FREECAD_LIB", "/usr/lib/freecad-python3/lib"))

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402
import Part  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from bench_analyze import best_time, sketch_edges, wavy_bspline  # noqa: E402
from table import record  # noqa: E402

PER_SPAN_TARGET = 10.0     # microseconds per span, issue 10
OCC_SAMPLES_PER_SPAN = 10
OCC_TARGET = 0.5
RATIONAL_3D_TARGET = 2.0


def rational_3d(curve, seed=3):
    """The same knots and poles lifted out of the plane, with random weights."""
    rng = np.random.default_rng(seed)
    poles = [FreeCAD.Vector(p.x, p.y, 2 * math.sin(0.3 * p.x) + rng.uniform(-0.2, 0.2))
             for p in curve.getPoles()]
    weights = list(rng.uniform(0.5, 2.0, len(poles)))
    lifted = Part.BSplineCurve()
    lifted.buildFromPolesMultsKnots(poles, curve.getMultiplicities(), curve.getKnots(), False,
                                    curve.Degree, weights)
    return lifted


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--largest", type=int, default=100_000)
    args = parser.parse_args()

    print("cost per span of fa.analyze (cubic, planar):")
    per_span = {}
    for spans in (1000, 10_000, args.largest):
        curve = wavy_bspline(spans)
        fa.analyze(curve)
        seconds, _ = best_time(lambda: fa.analyze(curve), args.repeats if spans < 50_000 else 1)
        per_span[spans] = seconds / spans * 1e6
        print(f"  {spans:7d} spans: {seconds * 1e3:9.1f} ms, {per_span[spans]:6.2f} us/span")
        record(f"analyze() per span, {spans}-span cubic", per_span[spans], None,
               PER_SPAN_TARGET, unit="us")
    print(f"  growth 1k -> {args.largest // 1000}k spans per span: "
          f"{per_span[args.largest] / per_span[1000]:.2f} (flat: 1)")

    curve = wavy_bspline(10_000)
    ours, _ = best_time(lambda: fa.analyze(curve), args.repeats)
    u = np.linspace(curve.FirstParameter, curve.LastParameter, OCC_SAMPLES_PER_SPAN * 10_000)
    occ, _ = best_time(lambda: [curve.curvature(x) for x in u], args.repeats)
    print(f"10k-span cubic: analyze {ours * 1e3:.1f} ms, OCC curvature at "
          f"{OCC_SAMPLES_PER_SPAN} points per span {occ * 1e3:.1f} ms: ratio {ours / occ:.3f} "
          f"(target <= {OCC_TARGET})")
    record(f"analyze(), 10k-span cubic, vs OCC at {OCC_SAMPLES_PER_SPAN} per span",
           ours * 1e3, occ * 1e3, OCC_TARGET)

    planar = wavy_bspline(1000)
    lifted = rational_3d(planar)
    report = fa.analyze(lifted)
    assert not report.planar
    flat, _ = best_time(lambda: fa.analyze(planar), args.repeats)
    rational, _ = best_time(lambda: fa.analyze(lifted), args.repeats)
    print(f"1000 spans: rational 3-D {rational * 1e3:.1f} ms, planar polynomial "
          f"{flat * 1e3:.1f} ms: ratio {rational / flat:.3f} (target <= {RATIONAL_3D_TARGET})")
    record("analyze(), rational 3-D vs planar polynomial, 1000 spans", rational * 1e3,
           flat * 1e3, RATIONAL_3D_TARGET)

    edges = sketch_edges(200)
    fa.analyze_many(edges)
    together, _ = best_time(lambda: fa.analyze_many(edges), args.repeats)
    alone, _ = best_time(lambda: [fa.analyze(e) for e in edges], args.repeats)
    print(f"200 edges of 10 spans: analyze_many {together * 1e3:.1f} ms, analyze of each "
          f"{alone * 1e3:.1f} ms: ratio {together / alone:.3f}")
    record("analyze_many(), 200 edges x 10 spans, vs analyze() of each", together * 1e3,
           alone * 1e3)
    return 0


if __name__ == "__main__":
    sys.exit(main())
