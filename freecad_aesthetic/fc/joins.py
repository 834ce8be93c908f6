# SPDX-License-Identifier: LGPL-2.1-or-later
"""Joins of FreeCAD edges: the edges of a source in global coordinates, analysed together
(`analyze_many`), their ends taken from the exact analysis, chained and judged by
`core.joins`."""
import numpy as np
import Part

from .. import arguments
from ..core.chain import chain_reports
from ..core.joins import TOLERANCES, EdgeEnds, all_joins
from .adapter import analyze_shapes, placed_edges, source_links

SOURCE = ("a Part shape (a wire, a compound), a list of Part edges, a document object (a "
          "sketch, a Part feature), (object, ['Edge1', ...]) or a list of such")


def labelled_edges(source, where="joins"):
    """[(name, edge)] of a joins source, in global coordinates: Part shapes give 'Edge1', ...
    in order; objects give 'Label.EdgeN' (`adapter.placed_edges`)."""
    shapes = [source] if isinstance(source, Part.Shape) else source
    if isinstance(shapes, (list, tuple)) and shapes and all(
            isinstance(s, Part.Shape) for s in shapes):
        edges = [e for s in shapes for e in s.Edges if not e.Degenerated]
        return [(f"Edge{k + 1}", e) for k, e in enumerate(edges)]
    try:
        links = source_links(source, where)
    except TypeError:
        raise TypeError(f"{where}: source must be {SOURCE}, got {source!r}") from None
    return placed_edges(links)


def edge_ends(report, placement=None):
    """core.joins.EdgeEnds of a CurvatureReport: its curve's ends, exactly; placed by a
    FreeCAD Placement if given (the report's edge in an object's own frame)."""
    u = np.array(report.domain)
    points = report.points(u)
    tangents = np.array(report.end_tangents())
    if not (np.all(np.isfinite(points)) and np.all(np.isfinite(tangents))):
        raise ValueError(f"the ends of {report.name} cannot be evaluated")
    normal = report.normal
    if placement is not None:
        matrix = np.array(placement.toMatrix().A).reshape(4, 4)
        rotation = matrix[:3, :3]
        points = points @ rotation.T + matrix[:3, 3]
        tangents = tangents @ rotation.T
        normal = None if normal is None else tuple((rotation @ normal).tolist())
    return EdgeEnds(tuple(map(tuple, points.tolist())), tuple(map(tuple, tangents.tolist())),
                    tuple(report.curvature(u).tolist()),
                    tuple(report.curvature_slope(u).tolist()), normal,
                    report.is_straight, report.field.size)


def joins(source, tolerances=None):
    """[core.joins.Join] of the edges of `source` (see `labelled_edges`), chain by chain, then
    the junctions and the gaps; tolerances: a dict overriding TOLERANCES' entries."""
    return joins_of(*_named_source("joins", source, tolerances))


def joins_of(named, tolerances=None, reports=None):
    """`joins` of [(name, edge)]; ValueError naming an edge that cannot be analysed.
    reports: their analyses (`analyze_shapes`' results) if already made."""
    reports = _analysed(named, reports, "joins")
    return all_joins([edge_ends(r) for r in reports], [name for name, _ in named], tolerances)


def chains(source, tolerances=None):
    """[core.chain.ChainReport] of the chains of the edges of `source` (`labelled_edges`)."""
    return chains_of(*_named_source("analyze_chains", source, tolerances))


def chains_of(named, tolerances=None, reports=None):
    """`chains` of [(name, edge)] (reports: as for `joins_of`)."""
    reports = _analysed(named, reports, "analyze_chains")
    return chain_reports(reports, [edge_ends(r) for r in reports],
                         [name for name, _ in named], tolerances)


def _named_source(where, source, tolerances):
    """([(name, edge)], tolerances) of a joins source, checked."""
    tolerances = arguments.tolerance(where, tolerances, TOLERANCES)
    named = labelled_edges(source, where)
    if not named:
        raise ValueError(f"{where}: the source has no edges")
    return named, tolerances


def _analysed(named, reports, where):
    """The analyses of [(name, edge)], made unless given; ValueError naming an edge that
    cannot be analysed."""
    if reports is None:
        reports = analyze_shapes([edge for _, edge in named], [name for name, _ in named])
    for (name, _), report in zip(named, reports):
        if isinstance(report, Exception):
            raise ValueError(f"{where}: cannot analyse {name}: {report}")
    return reports
