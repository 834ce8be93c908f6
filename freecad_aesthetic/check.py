# SPDX-License-Identifier: LGPL-2.1-or-later
"""Curvature quality of CAD files, headless: every edge analysed, every chain's joins judged.

    python3 -m freecad_aesthetic.check FILE... [--json OUT] [--html OUT]
                                       [--require monotone|g0|g1|g2|g3 ...]
    freecadcmd -c "from freecad_aesthetic import check; check.main(['FILE', '--json', 'OUT'])"

Reads STEP, IGES, BREP and FCStd.  The chains: every wire of every face (its boundary), the
edges of a shape without faces together (a sketch, a wire), and the free edges of a shape
with faces.  Writes a JSON report (per edge: type, degree, spans, length, extrema,
inflections, jumps, monotone, and per piece its trend, alpha range, LCG fit and LAC
deviation; per join: the edges, continuity and figures; per chain, analysed as one curve
(`fa.analyze_chain`): its features along s and its pieces, which may run across G2 joins),
optionally an HTML page with the
plots of the first HTML_PLOTS edges embedded, prints a short table, and exits 1 when a
--require fails (monotone: every edge; gN: every join at least GN, a gap failing them all),
2 when a file cannot be read.  Progress goes to stderr.
"""
import argparse
import base64
import glob
import html
import io
import json
import math
import os
import sys

from .core.joins import CONTINUITIES

HTML_PLOTS = 20
REQUIREMENTS = ("monotone", "g0", "g1", "g2", "g3")
READABLE = (".step", ".stp", ".iges", ".igs", ".brep", ".brp", ".fcstd")
FREECAD_LIBS = ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib")


def _import_freecad():
    """FreeCAD and Part, from FreeCAD's own folder when plain python3 runs this."""
    try:
        import FreeCAD
    except ImportError:
        candidates = [os.environ.get("FREECAD_LIB"), *FREECAD_LIBS,
                      *sorted(glob.glob("/usr/lib/freecad*/lib"))]
        sys.path += [lib for lib in candidates if lib and os.path.isdir(lib)]
        import FreeCAD
    import Part
    return FreeCAD, Part


def shapes_of(path):
    """[(name, shape)] of a file: the whole shape of a STEP / IGES / BREP file, each object
    with a shape of an FCStd document (in global coordinates)."""
    FreeCAD, Part = _import_freecad()
    if not path.lower().endswith(".fcstd"):
        shape = Part.Shape()
        shape.read(path)
        return [(os.path.basename(path), shape)]
    from .fc.adapter import container_placement
    document = FreeCAD.openDocument(path, True)
    try:
        shapes = []
        for obj in document.Objects:
            if getattr(obj, "Shape", None) is None or obj.Shape.isNull() or not obj.Shape.Edges:
                continue
            shape = obj.Shape.copy()
            shape.Placement = container_placement(obj).multiply(shape.Placement)
            shapes.append((obj.Label, shape))
        return shapes
    finally:
        FreeCAD.closeDocument(document.Name)


def chains_of(shape):
    """[(label, [edge])]: each face's wires, then the edges in no face (all of them for a
    shape without faces).  The same edge in two faces' wires is one edge of the shape, with
    one `hashCode`."""
    result = [(f"Face{f + 1}.Wire{w + 1}", wire.Edges)
              for f, face in enumerate(shape.Faces) for w, wire in enumerate(face.Wires)]
    in_faces = {e.hashCode() for face in shape.Faces for e in face.Edges}
    result.append(("free edges", [e for e in shape.Edges if e.hashCode() not in in_faces]))
    return [(label, [e for e in edges if not e.Degenerated]) for label, edges in result
            if any(not e.Degenerated for e in edges)]


def edge_entry(name, edge, report):
    """The JSON of one edge's analysis (or of why it has none)."""
    entry = {"name": name, "type": type(edge.Curve).__name__ if _has_curve(edge) else None}
    if isinstance(report, Exception):
        entry["error"] = str(report)
        return entry
    curve = getattr(report.field, "curve", None)
    entry.update(
        degree=getattr(curve, "degree", None), spans=report.field.spans,
        length=report.length, planar=report.planar, monotone=report.is_monotone,
        straight=report.is_straight,
        extrema=[{"u": e.u, "kind": e.kind, "curvature": e.curvature, "s": e.s}
                 for e in report.extrema],
        inflections=list(report.inflections),
        jumps=[{"u": d.u, "before": d.curvature_before, "after": d.curvature_after,
                "tangent_turn": d.tangent_turn} for d in report.discontinuities],
        pieces=[] if report.is_straight else [
            {"u0": p.u0, "u1": p.u1, "trend": p.trend, "alpha_min": _number(p.alpha_min),
             "alpha_max": _number(p.alpha_max), "lcg_slope": _number(p.lcg_slope),
             "lcg_r2": _number(p.lcg_r2), "lac_deviation": _number(p.lac_deviation)}
            for p in report.pieces])
    return entry


def _has_curve(edge):
    try:
        edge.Curve
    except (TypeError, RuntimeError):
        return False
    return True


def _number(x):
    """JSON has no nan: null."""
    return None if x is None or not math.isfinite(x) else float(x)


def join_entry(chain, join):
    return {"chain": chain, "edges": list(join.edges), "continuity": join.continuity,
            "point": list(join.point), "gap": _number(join.gap), "angle": _number(join.angle),
            "curvature": [_number(k) for k in join.curvature],
            "curvature_jump": _number(join.curvature_jump),
            "dkappa_ds": [_number(k) for k in join.dkappa_ds]}


def chain_entry(wire, chain):
    """The JSON of one chain's analysis as one curve (`core.chain.ChainReport`)."""
    def feature(f):
        return {"kind": f.kind, "s": f.s, "edge": f.edge, "u": _number(f.u),
                "curvature": _number(f.curvature), "at_join": f.at_join,
                **({"after": _number(f.curvature_after)} if f.kind == "jump" else {})}
    return {"wire": wire, "edges": chain.names, "closed": chain.closed,
            "length": chain.length, "planar": chain.planar, "monotone": chain.is_monotone,
            "features": [feature(f) for f in sorted(chain.extrema + chain.inflections
                                                    + chain.jumps, key=lambda f: f.s)],
            "pieces": [{"s0": p.s0, "s1": p.s1, "trend": p.trend, "edges": list(p.edges),
                        "joins": p.joins, "alpha_min": _number(p.alpha_min),
                        "alpha_max": _number(p.alpha_max), "lcg_slope": _number(p.lcg_slope),
                        "lcg_r2": _number(p.lcg_r2), "lac_deviation": _number(p.lac_deviation)}
                       for p in chain.pieces]}


def check_file(path, progress=lambda text: None):
    """{"file", "edges": [...], "joins": [...], "chains": [...]} of one file."""
    import freecad_aesthetic as fa
    from .fc.joins import chains_of as chain_analyses, joins_of
    edges, joins, chains, reports = [], [], [], []
    for shape_name, shape in shapes_of(path):
        named = [(f"{shape_name}.Edge{k + 1}", e) for k, e in enumerate(shape.Edges)
                 if not e.Degenerated]
        progress(f"{os.path.basename(path)}: {shape_name}: {len(named)} edges")
        results = fa.analyze_many([e for _, e in named], [n for n, _ in named])
        edges += [edge_entry(n, e, r) for (n, e), r in zip(named, results)]
        reports += [r for r in results if not isinstance(r, Exception)]
        analysed = {e.hashCode(): (n, r) for (n, e), r in zip(named, results)}
        for label, chain in chains_of(shape):
            # The shape's own edges, whatever their orientation in a wire: analysed above.
            names, chain_reports = zip(*(analysed[e.hashCode()] for e in chain))
            wire = f"{shape_name}.{label}"
            try:
                found = joins_of(list(zip(names, chain)), reports=list(chain_reports))
                analyses = chain_analyses(list(zip(names, chain)), reports=list(chain_reports))
            except ValueError as error:        # an edge of it cannot be analysed
                joins.append({"chain": wire, "error": str(error)})
                continue
            joins += [join_entry(wire, j) for j in found]
            chains += [chain_entry(wire, c) for c in analyses]
    return {"file": path, "edges": edges, "joins": joins, "chains": chains}, reports


def failures(result, requirements):
    """[text] of every requirement the file's result fails."""
    found = []
    for requirement in requirements:
        if requirement == "monotone":
            found += [f"{e['name']}: curvature not monotone" for e in result["edges"]
                      if "error" not in e and not e["monotone"]]
            continue
        wanted = "G" + requirement[1:]
        found += [f"{' -> '.join(j['edges'])}: {j['continuity']}, {wanted} required"
                  for j in result["joins"] if "error" not in j
                  and CONTINUITIES.index(j["continuity"]) < CONTINUITIES.index(wanted)]
    return found


def table(result):
    edges = [e for e in result["edges"] if "error" not in e]
    classes = {}
    for j in result["joins"]:
        if "error" not in j:
            classes[j["continuity"]] = classes.get(j["continuity"], 0) + 1
    return (f"{result['file']}: {len(result['edges'])} edges ({len(edges)} analysed, "
            f"{sum(e['monotone'] for e in edges)} monotone, "
            f"{sum(len(e['extrema']) for e in edges)} extrema, "
            f"{sum(len(e['inflections']) for e in edges)} inflections); "
            f"{sum(classes.values())} joins: "
            + (", ".join(f"{k} {classes[k]}" for k in CONTINUITIES if k in classes)
               or "none"))


def html_page(results, reports):
    """A self-contained HTML report: the tables, the first HTML_PLOTS edges' plots."""
    from .plots import save_analysis_png
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Curvature check</title>"
             "<style>body{font-family:sans-serif}td,th{padding:2px 8px;text-align:left}"
             "</style></head><body><h1>Curvature check</h1>"]
    for result in results:
        parts.append(f"<h2>{html.escape(result['file'])}</h2><p>{html.escape(table(result))}"
                     "</p><table><tr><th>edge</th><th>type</th><th>length</th>"
                     "<th>monotone</th><th>extrema</th><th>inflections</th></tr>")
        for e in result["edges"]:
            cells = ([e["name"], e["type"], "", "", "", e["error"]] if "error" in e else
                     [e["name"], e["type"], f"{e['length']:.6g}", e["monotone"],
                      len(e["extrema"]), len(e["inflections"])])
            parts.append("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in cells)
                         + "</tr>")
        parts.append("</table><table><tr><th>chain</th><th>edges</th><th>continuity</th>"
                     "<th>gap</th><th>angle (deg)</th><th>curvature jump</th></tr>")
        for j in result["joins"]:
            cells = ([j["chain"], "", j["error"], "", "", ""] if "error" in j else
                     [j["chain"], " -> ".join(j["edges"]), j["continuity"], _short(j["gap"]),
                      _short(None if j["angle"] is None else math.degrees(j["angle"])),
                      _short(j["curvature_jump"])])
            parts.append("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in cells)
                         + "</tr>")
        parts.append("</table>")
    for report in reports[:HTML_PLOTS]:
        buffer = save_analysis_png(io.BytesIO(), report, dpi=80)
        parts.append(f"<h3>{html.escape(report.name)}</h3><img alt='plots' src='data:image/"
                     f"png;base64,{base64.b64encode(buffer.getvalue()).decode()}'>")
    parts.append("</body></html>")
    return "\n".join(parts)


def _short(x):
    return "" if x is None else f"{x:.3g}"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m freecad_aesthetic.check",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+", metavar="FILE")
    parser.add_argument("--json", metavar="OUT", help="write the report as JSON")
    parser.add_argument("--html", metavar="OUT", help="write the report as an HTML page")
    parser.add_argument("--require", action="append", default=[], choices=REQUIREMENTS,
                        help="exit 1 unless every edge is monotone / every join at least gN")
    args = parser.parse_args(argv)
    _import_freecad()
    results, reports, failed = [], [], []
    for path in args.files:
        if not path.lower().endswith(READABLE) or not os.path.isfile(path):
            print(f"check: cannot read {path}: not a file of "
                  f"{', '.join(READABLE)}", file=sys.stderr)
            return 2
        try:
            result, analysed = check_file(path, lambda text: print(text, file=sys.stderr))
        except Exception as error:         # OCC's reader, a broken document
            print(f"check: cannot read {path}: {error}", file=sys.stderr)
            return 2
        results.append(result)
        reports += analysed
        print(table(result))
        failed += failures(result, args.require)
    if args.json:
        with open(args.json, "w") as out:
            json.dump({"files": results, "requirements": args.require, "failures": failed},
                      out, indent=1)
    if args.html:
        with open(args.html, "w") as out:
            out.write(html_page(results, reports))
    for failure in failed:
        print(f"FAILED {failure}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
