# SPDX-License-Identifier: LGPL-2.1-or-later
"""Recompute of a CurvatureComb on 20 edges x 200 teeth against a per-point OCC loop.

Run:  /usr/bin/python3 bench/bench_comb.py [--edges N] [--per-span K] [--repeats R] [--profile]

The baseline is what the Curves workbench's comb does, per tooth in a Python loop:
edge.valueAt(u), edge.curvatureAt(u), edge.normalAt(u); here it then builds the same Shape
(teeth as Part.makeLine, the envelope by Part.BSplineCurve.interpolate through the tips) at
the comb's own tooth parameters and scale, so both sides make the same geometry (checked: the
largest distance between their tips is printed).  Times are the best of R repeats, in this
run.  It reports and always exits 0: speed is measured here, never asserted.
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

from freecad_aesthetic.core.comb import AUTO_FRACTION, CombCurve, comb_size  # noqa: E402
from freecad_aesthetic.core.curvature import CurvatureField, fields  # noqa: E402
from freecad_aesthetic.fc.adapter import curve_and_range, to_nurbs  # noqa: E402
from freecad_aesthetic.objects.comb import make_comb  # noqa: E402
from table import record  # noqa: E402

V = FreeCAD.Vector
SPANS = 10
TARGET = 0.5          # issue 10: a recompute with the tooth edges, per the loop's time
ARRAYS_TARGET = 0.2   # ... and everything but the tooth edges


def wavy_edge(index, spans=SPANS):
    """A cubic B-spline of `spans` spans through a wave, a different one for every index."""
    x = np.linspace(0, 30, spans + 1)
    y = 2 * np.sin(0.5 * x + index) + 0.4 * np.sin(2.9 * x + 0.3 * index) + 6 * index
    curve = Part.BSplineCurve()
    curve.interpolate([V(a, b, 0) for a, b in zip(x, y)])
    return curve.toShape()


def best_time(job, repeats, before=None):
    best, result = math.inf, None
    for _ in range(repeats):
        if before:
            before()
        start = time.perf_counter()
        result = job()
        best = min(best, time.perf_counter() - start)
    return best, result


def occ_loop(edges, parameters):
    """Per tooth: point, |kappa| and principal normal from OCC, in a Python loop."""
    data = []
    for edge, us in zip(edges, parameters):
        points, kappas, normals = [], [], []
        for u in us:
            points.append(edge.valueAt(u))
            kappas.append(edge.curvatureAt(u))
            try:
                normals.append(edge.normalAt(u))
            except Part.OCCError:          # no normal where kappa = 0 (as the Curves wb does)
                normals.append(V(0, 0, 0))
        data.append((points, kappas, normals))
    return data


def occ_shape(data, scale, min_length):
    """The comb's Shape from the loop's data: convex side, i.e. away from OCC's normal."""
    teeth, envelopes = [], []
    for points, kappas, normals in data:
        tips = [p - n * (k * scale) for p, k, n in zip(points, kappas, normals)]
        teeth += [Part.makeLine(p, t) for p, t, k in zip(points, tips, kappas)
                  if k * scale > min_length]
        envelope = Part.BSplineCurve()
        envelope.interpolate(tips)
        envelopes.append(envelope.toShape())
    return Part.Compound(teeth + envelopes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edges", type=int, default=20)
    parser.add_argument("--per-span", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--profile", action="store_true", help="cProfile one cold recompute")
    args = parser.parse_args()

    doc = FreeCAD.newDocument("bench_comb")
    sources = []
    for i in range(args.edges):
        feature = doc.addObject("Part::Feature", f"Wave{i}")
        feature.Shape = wavy_edge(i)
        sources.append(feature)
    results = {}
    # One comb at a time in the document (a recompute after the sources move recomputes
    # every comb on them): alpha first, removed, then none, kept for the baseline below.
    for colouring, markers in (("alpha", True), ("none", False)):
        comb = make_comb(sources, per_span=args.per_span, refine=False, colouring=colouring,
                         markers=markers)
        offsets = iter(range(1, 10 ** 6))   # (0 would leave the sources where they are)

        def move_sources():     # a new Placement: every curve changes, no field is reused
            shift = next(offsets) * 1e-3
            for feature in sources:
                feature.Placement = FreeCAD.Placement(V(shift, 0, 0), FreeCAD.Rotation())

        def change_scale(comb=comb):
            comb.AutoScale = False
            comb.Scale = comb.Scale * (1.01 if comb.Scale < 100 else 0.99)

        cold, _ = best_time(doc.recompute, args.repeats, move_sources)
        warm, _ = best_time(doc.recompute, args.repeats, change_scale)
        results[colouring] = (cold, warm, comb)
        comb.AutoScale = True
        if colouring == "alpha":
            doc.removeObject(comb.Name)
        doc.recompute()
    comb = results["none"][2]
    teeth = comb.ToothCount
    print(f"comb: {args.edges} cubic B-spline edges x {SPANS} spans, {args.per_span} teeth per "
          f"span, refine off: {teeth} teeth, {len(comb.Shape.Edges) - teeth} envelope edges")

    # The baseline at the comb's own tooth parameters and scale.
    edges = [feature.Shape.Edges[0] for feature in sources]
    nurbs = [to_nurbs(*curve_and_range(edge))[0] for edge in edges]
    size = comb_size(nurbs)
    parameters = [CombCurve(CurvatureField(n), size, per_span=args.per_span,
                            refine=False).parameters.tolist() for n in nurbs]
    min_length = 1e-6 * size
    loop_time, data = best_time(lambda: occ_loop(edges, parameters), args.repeats)
    occ_scale = AUTO_FRACTION * size / max(max(k) for _, k, _ in data)
    shape_time, occ = best_time(lambda: occ_shape(data, occ_scale, min_length), args.repeats)
    baseline = loop_time + shape_time
    ours_tips = np.array([tuple(e.Vertexes[1].Point) for e in comb.Shape.Edges[:teeth]])
    occ_tips = np.array([tuple(e.Vertexes[1].Point) for e in occ.Edges[:teeth]])
    same = len(occ.Edges) == len(comb.Shape.Edges)
    gap = np.abs(ours_tips - occ_tips).max() / size if same else math.nan

    print(f"baseline: OCC loop (valueAt, curvatureAt, normalAt) {loop_time * 1e3:7.1f} ms"
          f" + the same Shape {shape_time * 1e3:5.1f} ms = {baseline * 1e3:7.1f} ms")
    print(f"          same geometry: {'yes' if same else 'NO: edge counts differ'}, largest "
          f"tip distance {gap:.1e} of the comb's size")
    for colouring, (cold, warm, _) in results.items():
        extra = "" if colouring == "none" else " and markers"
        record(f"comb recompute, {args.edges} edges moved, colouring {colouring}",
               cold * 1e3, baseline * 1e3, TARGET)
        print(f"comb, colouring {colouring}{extra}:")
        print(f"  recompute after the sources move: {cold * 1e3:7.1f} ms   ratio "
              f"{cold / baseline:6.3f}  (target <= {TARGET}: "
              f"{'met' if cold / baseline <= TARGET else 'MISSED'})")
        print(f"  recompute after a scale change:   {warm * 1e3:7.1f} ms   ratio "
              f"{warm / baseline:6.3f}")

    # Where a cold recompute goes, stage by stage (the same calls the comb makes).
    stages = {
        "adapter (to_nurbs)": lambda: [to_nurbs(*curve_and_range(e))[0] for e in edges],
        "curvature fields": lambda: fields(nurbs),
    }
    curve_fields = fields(nurbs)
    stages["comb samples (core)"] = lambda: [
        CombCurve(f, size, per_span=args.per_span, refine=False) for f in curve_fields]
    combs = stages["comb samples (core)"]()
    stages["teeth as Part.makeLine"] = lambda: [
        Part.makeLine(b, t) for c in combs for b, t in zip(
            map(tuple, c.points.tolist()), map(tuple, c.tips(occ_scale).tolist()))]
    print("a cold recompute, stage by stage:")
    times = {name: best_time(job, args.repeats)[0] for name, job in stages.items()}
    for name, seconds in times.items():
        print(f"  {name:24s} {seconds * 1e3:7.1f} ms")
    arrays = sum(times.values()) - times["teeth as Part.makeLine"]
    record(f"comb arrays without tooth edges, {args.edges} edges", arrays * 1e3,
           loop_time * 1e3, ARRAYS_TARGET)
    print(f"teeth as arrays, no Shape (adapter + fields + core) {arrays * 1e3:.1f} ms against the "
          f"OCC loop alone {loop_time * 1e3:.1f} ms: ratio {arrays / loop_time:.3f}")

    if args.profile:
        move = iter(range(10 ** 6, 2 * 10 ** 6))
        for feature in sources:
            feature.Placement = FreeCAD.Placement(V(next(move) * 1e-3, 0, 0), FreeCAD.Rotation())
        profiler = cProfile.Profile()
        profiler.runcall(doc.recompute)
        pstats.Stats(profiler).sort_stats("tottime").print_stats(20)
    FreeCAD.closeDocument(doc.Name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
