# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.joins and fa.analyze_chain on a 200-edge chain against fa.analyze of each of its edges
(issue 12's target: <= 1.2; printed and recorded, never asserted).

Run:  /usr/bin/python3 bench/bench_joins.py [--edges N] [--repeats R]

The chain: one wavy cubic of 10 spans per edge, cut at its knots into curves of 10 spans
(`segment`, each edge its own curve, as in a sketch), so consecutive edges share their ends
(C2 joins: G2 or G3).
"""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.append(os.environ.get("FREECAD_LIB", "/usr/lib/freecad-python3/lib"))

import FreeCAD  # noqa: E402,F401
import Part  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from bench_analyze import best_time, wavy_bspline  # noqa: E402
from table import record  # noqa: E402

TARGET_RATIO = 1.2


def chain(edges, spans=10):
    curve = wavy_bspline(edges * spans)
    knots = curve.getKnots()
    pieces = []
    for k in range(edges):
        piece = curve.copy()
        piece.segment(knots[k * spans], knots[(k + 1) * spans])
        pieces.append(piece.toShape())
    return pieces


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edges", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    edges = chain(args.edges)
    found = fa.joins(edges)
    classes = {c: sum(j.continuity == c for j in found) for c in ("G2", "G3")}
    joined, _ = best_time(lambda: fa.joins(edges), args.repeats)
    alone, _ = best_time(lambda: [fa.analyze(e) for e in edges], args.repeats)
    print(f"{args.edges}-edge chain: {len(found)} joins {classes}; fa.joins {joined * 1e3:.1f} ms,"
          f" fa.analyze of each edge {alone * 1e3:.1f} ms: ratio {joined / alone:.3f} "
          f"(target <= {TARGET_RATIO})")
    record(f"joins(), {args.edges}-edge chain, vs analyze() of each edge", joined * 1e3,
           alone * 1e3, TARGET_RATIO)
    analysed = fa.analyze_chain(edges)
    across = sum(p.joins for p in analysed.pieces)
    chained, _ = best_time(lambda: fa.analyze_chain(edges).pieces, args.repeats)
    print(f"fa.analyze_chain: {len(analysed.pieces)} pieces ({across} joins inside them), "
          f"{chained * 1e3:.1f} ms: ratio {chained / alone:.3f} (target <= {TARGET_RATIO})")
    record(f"analyze_chain(), {args.edges}-edge chain, vs analyze() of each edge",
           chained * 1e3, alone * 1e3, TARGET_RATIO)
    twenty, _ = best_time(lambda: fa.joins(edges[:21]), args.repeats)
    print(f"20 joins: {twenty * 1e3:.1f} ms (expected order: under 50 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
