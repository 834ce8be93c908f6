# SPDX-License-Identifier: LGPL-2.1-or-later
"""The ContinuityCheck document object: the joins of linked edges (`fa.joins`), kept up to
date with them and saved with the file.

    check = make_continuity_check(sketch)
    check = make_continuity_check([(a, ["Edge1", "Edge2"]), b], tolerances={"angle": 1e-3})

Its results, one entry per join in `fa.joins`' order: JoinEdges ("A -> B"; at a junction
all its edges), JoinClasses ('none', 'G0' .. 'G3'; 'junction' where three or more edges
meet), JoinPoints, JoinGaps (mm), JoinAngles (degrees), JoinCurvatureJumps and
JoinSlopeJumps (per cent, relative); 0 where a junction has no figure.  Its Shape is a
compound of the join points, so the joins can be seen and picked without the workbench (with
it, gui/continuity_viewprovider.py marks them by class).  A
broken source empties the results and sets Status (`FeatureProxy.report_problem`).

Headless: nothing here imports the GUI.
"""
import math

import FreeCAD
import Part

from .. import arguments
from ..core.joins import TOLERANCES, tolerances_with
from ..fc.adapter import links_document, placed_edges, property_links, source_links
from ..fc.joins import joins_of
from .base import FeatureProxy, recompute_alone, transaction

SOURCE_ERRORS = (ValueError, TypeError, IndexError, Part.OCCError)

SETTINGS = (
    ("App::PropertyLinkSubListGlobal", "Sources", "Continuity",
     "The edges whose joins are checked: whole objects (all their edges) or picked edges",
     None),
    ("App::PropertyLength", "PositionTolerance", "Tolerances",
     "Ends closer than this meet (G0); farther apart they are a gap", TOLERANCES["position"]),
    ("App::PropertyAngle", "AngleTolerance", "Tolerances",
     "Tangents within this angle are continuous (G1)", math.degrees(TOLERANCES["angle"])),
    ("App::PropertyFloat", "CurvatureTolerance", "Tolerances",
     "Curvature jump, per cent of the larger curvature, within which a join is G2",
     100 * TOLERANCES["curvature"]),
    ("App::PropertyFloat", "SlopeTolerance", "Tolerances",
     "Jump of dkappa/ds, per cent of the larger, within which a join is G3",
     100 * TOLERANCES["slope"]),
)
RESULTS = (
    ("App::PropertyInteger", "JoinCount", "Continuity data", "Number of joins"),
    ("App::PropertyStringList", "JoinEdges", "Continuity data",
     "The edges of each join, in chain order ('A -> B')"),
    ("App::PropertyStringList", "JoinClasses", "Continuity data",
     "'none' (a gap), 'G0' (a corner), 'G1', 'G2', 'G3', or 'junction'"),
    ("App::PropertyVectorList", "JoinPoints", "Continuity data", "Where each join is"),
    ("App::PropertyFloatList", "JoinGaps", "Continuity data", "Distance between the ends, mm"),
    ("App::PropertyFloatList", "JoinAngles", "Continuity data",
     "Angle between the tangents, degrees"),
    ("App::PropertyFloatList", "JoinCurvatureJumps", "Continuity data",
     "Curvature jump, per cent of the larger curvature"),
    ("App::PropertyFloatList", "JoinSlopeJumps", "Continuity data",
     "Jump of dkappa/ds, per cent of the larger"),
    ("App::PropertyString", "Status", "Continuity data",
     "Why the last recompute found no joins (a deleted source); empty when it did"),
)
NUMBERS = ("JoinGaps", "JoinAngles", "JoinCurvatureJumps", "JoinSlopeJumps")


class ContinuityCheck(FeatureProxy):
    """Proxy of a Part::FeaturePython continuity check."""
    TYPE, SETTINGS, RESULTS = "ContinuityCheck", SETTINGS, RESULTS

    def execute(self, obj):
        try:
            tolerances = object_tolerances(obj)
            named = placed_edges(property_links(obj))
            if not named:
                raise ValueError("no source edges: the linked objects were deleted, or none "
                                 "were given")
            found = joins_of(named, tolerances)
        except SOURCE_ERRORS as error:
            return self._fail(obj, str(error))
        obj.Status = ""
        self.problem_solved()
        for name, values in results(found).items():
            setattr(obj, name, values)
        obj.Shape = (Part.Compound([Part.Vertex(*j.point) for j in found]) if found
                     else Part.Shape())

    def has_problem(self, obj):
        return bool(obj.Status)

    def _fail(self, obj, problem):
        for name, values in results([]).items():
            setattr(obj, name, values)
        obj.Shape = Part.Shape()
        self.report_problem(obj, "Continuity check", problem)


def object_tolerances(obj):
    """fa.joins' tolerances from the object's properties (degrees and per cents)."""
    tolerances = {"position": obj.PositionTolerance.Value,
                  "angle": math.radians(obj.AngleTolerance.Value),
                  "curvature": obj.CurvatureTolerance / 100,
                  "slope": obj.SlopeTolerance / 100}
    bad = [name for name, value in tolerances.items() if not value > 0]
    if bad:
        raise ValueError(f"the tolerances must be positive ({', '.join(bad)} is not)")
    return tolerances


def results(found):
    """Property values of a list of Joins."""
    def number(x):
        return x if math.isfinite(x) else 0.0
    junction = [len(j.edges) > 2 for j in found]
    return {"JoinCount": len(found),
            "JoinEdges": [" -> ".join(j.edges) for j in found],
            "JoinClasses": ["junction" if at else j.continuity
                            for j, at in zip(found, junction)],
            "JoinPoints": [FreeCAD.Vector(*j.point) for j in found],
            "JoinGaps": [number(j.gap) for j in found],
            "JoinAngles": [number(math.degrees(j.angle)) for j in found],
            "JoinCurvatureJumps": [number(100 * j.curvature_jump) for j in found],
            "JoinSlopeJumps": [number(100 * j.dkappa_ds_jump) for j in found]}


def make_continuity_check(source, tolerances=None, name="ContinuityCheck"):
    """A ContinuityCheck on `source` (a document object, (object, ["Edge1", ...]) or a list of
    such), recomputed; tolerances: as fa.joins'.  One undo step."""
    where = "make_continuity_check"
    tolerances = tolerances_with(arguments.tolerance(where, tolerances, TOLERANCES))
    links = source_links(source, where)
    name = arguments.name(where, name)
    document = links_document(links)
    with transaction(document, name):
        obj = document.addObject("Part::FeaturePython", name)
        ContinuityCheck(obj)
        obj.Sources = links
        obj.PositionTolerance = tolerances["position"]
        obj.AngleTolerance = math.degrees(tolerances["angle"])
        obj.CurvatureTolerance = 100 * tolerances["curvature"]
        obj.SlopeTolerance = 100 * tolerances["slope"]
        if FreeCAD.GuiUp:      # the GUI layer draws it; imported only with a GUI
            from ..gui.continuity_viewprovider import ViewProviderContinuityCheck
            ViewProviderContinuityCheck(obj.ViewObject)
        recompute_alone(obj)
    return obj
