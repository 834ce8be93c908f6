# SPDX-License-Identifier: LGPL-2.1-or-later
"""fa.fit_lac (issue 14): a fit of 1000 points, and an audit on real CAD edges.

    /usr/bin/python3 bench/bench_fit.py [--cases N] [--corpus FOLDER] [--edges M]

Speed: the median over N fits of 1000 noisy points (1e-4 x chord) of seeded known LACs (alpha
in [-2, 3], curvature ratio e^0.5 .. e^3, turning 0.5 .. 3 rad) of the core fit
(core.lac_fit.fit: alpha free) and of fa.fit_lac (the fit and its verified B-spline), against
OCC's Part.BSplineCurve.approximate of the same points (its baseline in this run).  Target:
<= 200 ms median for the fit.  Audit: fa.fit_lac_pieces on up to M planar B-spline and Bezier
edges of the real files in FOLDER (../shared/corpus_real by default, read in place): how many
pieces get a fit, which documented errors the others raise, any other exception (target:
none), the fits' deviations and how far the fitted alpha lies from the LCG slope.  Reports and
always exits 0: speed is measured here, never asserted.
"""
import argparse
import collections
import glob
import os
import sys
import time

import bench_analyze  # noqa: F401  (puts the repository and FreeCAD on sys.path)

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402
import Part  # noqa: E402

import freecad_aesthetic as fa  # noqa: E402
from freecad_aesthetic.core import lac, lac_fit  # noqa: E402
from table import median_ms, record  # noqa: E402

CORPUS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "..",
                      "shared", "corpus_real")


def known_points(rng):
    alpha = float(rng.uniform(-2, 3))
    turn, log_ratio = float(rng.uniform(0.5, 3)), float(rng.uniform(0.5, 3))
    curve, _ = lac.standard_segment(alpha, turn, log_ratio)
    z = curve.integral(np.linspace(0.0, turn, 1000))
    points = np.column_stack([z.real, z.imag, np.zeros(len(z))])
    chord = abs(z[-1] - z[0])
    return alpha, points + rng.normal(0.0, 1e-4 * chord, points.shape) * [1, 1, 0]


def speed(count):
    rng = np.random.default_rng(14)
    cases = [known_points(rng) for _ in range(count)]
    lac_fit.fit(cases[0][1])                     # (imports and caches, the first)
    core = median_ms([lambda p=p: lac_fit.fit(p) for _, p in cases])
    full = median_ms([lambda p=p: fa.fit_lac(p) for _, p in cases])
    vectors = [[FreeCAD.Vector(*q) for q in p] for _, p in cases]
    occ = median_ms([lambda v=v: Part.BSplineCurve().approximate(Points=v) for v in vectors])
    errors = [abs(lac_fit.fit(p).alpha - a) for a, p in cases]
    print(f"core fit of 1000 points: median {core:.0f} ms over {count} (target <= 200 ms: "
          f"{'met' if core <= 200 else 'MISSED'}); fa.fit_lac with its B-spline {full:.0f} ms; "
          f"OCC's approximate of the same points {occ:.0f} ms (ratio {core / occ:.2f})")
    print(f"  alpha recovered within {np.max(errors):.3g} (median {np.median(errors):.2g}) "
          "at noise 1e-4 x chord")
    record("fit_lac core, 1000 points (median)", core, target=200.0)
    record("fit_lac with B-spline (median)", full)
    record("fit_lac core / OCC approximate", core, occ)


def edges(folder, limit, planar_only=True):
    """Up to `limit` (name, edge) of the B-spline and Bezier edges (planar ones only, unless
    not planar_only) of the real files in folder."""
    for path in sorted(glob.glob(os.path.join(folder, "*"))):
        ext = path.lower().rsplit(".", 1)[-1]
        try:
            if ext == "fcstd":
                doc = FreeCAD.openDocument(path)
                shapes = [o.Shape for o in doc.Objects
                          if not getattr(o, "Shape", Part.Shape()).isNull()]
                FreeCAD.closeDocument(doc.Name)
            elif ext in ("brep", "brp", "rle"):
                shape = Part.Shape()
                shape.importBrep(path)
                shapes = [shape]
            elif ext in ("igs", "iges", "step", "stp"):
                shapes = [Part.read(path)]
            else:
                continue
        except Exception:      # noqa: BLE001  (a file FreeCAD cannot read)
            continue
        for shape in shapes:
            for edge in shape.Edges:
                if _kind(edge) in ("Part::GeomBSplineCurve", "Part::GeomBezierCurve") \
                        and edge.Length > 0 and (not planar_only or _planar(edge)):
                    yield f"{os.path.basename(path)}", edge
                    limit -= 1
                    if limit <= 0:
                        return


def _kind(edge):
    try:
        return edge.Curve.TypeId
    except (TypeError, Part.OCCError):      # a curve type FreeCAD does not wrap
        return None


def _planar(edge):
    try:
        return edge.findPlane() is not None
    except Exception:      # noqa: BLE001
        return False


def _reason(message):
    """A short class of a documented error's message: what the B-spline missed, or the
    FitError's first words."""
    if "cannot be built as a B-spline" in message:
        missed = message[message.find("(", message.find("double precision")) + 1:]
        return "B-spline: " + ", ".join(part.split(" error")[0].split(" off")[0].strip()
                                       for part in missed.split(")")[0].split(";"))
    return message.split("fit_lac: ")[-1].split("(")[0].split(":")[0].strip()[:60]


def audit(folder, limit):
    outcomes, deviations, gaps = collections.Counter(), [], []
    start, count = time.perf_counter(), 0
    for name, edge in edges(folder, limit):
        count += 1
        try:
            pieces = fa.fit_lac_pieces(edge)
        except Exception as error:   # noqa: BLE001  (what the audit counts)
            outcomes[f"analyze raised {type(error).__name__}"] += 1
            continue
        for piece in pieces:
            if piece.fit is not None:
                outcomes["fitted"] += 1
                deviations.append(piece.fit.max_deviation / max(piece.fit.length, 1e-300))
                if np.isfinite(piece.lcg_slope) and piece.fit.alpha_error < 0.1:
                    gaps.append(abs(piece.fit.alpha - piece.lcg_slope))
            else:
                outcomes["no fit: " + _reason(piece.error)] += 1
    print(f"audit: fit_lac_pieces on {count} planar B-spline / Bezier edges of {folder} in "
          f"{time.perf_counter() - start:.0f} s:")
    for outcome, n in sorted(outcomes.items()):
        print(f"  {n:5d}  {outcome}")
    if deviations:
        print(f"  max deviation / length of the fits: median {np.median(deviations):.2g}, 90% "
              f"{np.percentile(deviations, 90):.2g}; |fitted alpha - LCG slope| where alpha "
              f"is determined (standard error < 0.1, {len(gaps)} pieces): median "
              f"{np.median(gaps):.2g}, within 0.1 {np.mean(np.array(gaps) < 0.1):.0%}, "
              f"within 0.5 {np.mean(np.array(gaps) < 0.5):.0%}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cases", type=int, default=20)
    parser.add_argument("--corpus", default=CORPUS)
    parser.add_argument("--edges", type=int, default=300)
    args = parser.parse_args()
    speed(args.cases)
    if args.edges and os.path.isdir(args.corpus):
        audit(args.corpus, args.edges)
    return 0


if __name__ == "__main__":
    sys.exit(main())
