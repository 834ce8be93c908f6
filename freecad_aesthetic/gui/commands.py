# SPDX-License-Identifier: LGPL-2.1-or-later
"""GUI commands: Analyze curvature, Clear analysis.  Importing this module registers them."""
import os
import time

import numpy as np
from PySide import QtGui

import FreeCAD
import FreeCADGui

from . import overlay, readout

ICONS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__)))), "resources", "icons")
STATUS_SECONDS = 10
FULL_SUMMARIES = 8         # more edges analysed at once get one line each
PROGRESS_SECONDS = 0.1     # repaints while analysing: often enough to look alive, no more
ANALYSED_AT_ONCE = 50      # edges per fa.analyze_many call: most of its speed, and progress
# User-visible text goes through Qt's translation (FreeCAD loads translations/ in InitGui):
# commands' texts in their command's context, the rest in "Aesthetic".
translate = FreeCAD.Qt.translate
QT_TRANSLATE_NOOP = FreeCAD.Qt.QT_TRANSLATE_NOOP
# Keyboard shortcuts (each command's "Accel"): Y then a letter; no command of Std, Part,
# PartDesign, Sketcher or Draft uses a shortcut starting with Y (tests/gui/gui_analyze.py).


def tell(message, warning=False):
    """A message in the Report view and the status bar: never a dialog."""
    (FreeCAD.Console.PrintWarning if warning else FreeCAD.Console.PrintMessage)(message + "\n")
    FreeCADGui.getMainWindow().statusBar().showMessage(message, STATUS_SECONDS * 1000)


def made_through_console(title, call, kind):
    """The object of type `kind` that the make_* call (Python text) makes when run through the
    console (so that a macro repeats it) inside a new transaction named `title`; None, the
    transaction aborted and a line in the Report view, when it makes none."""
    document = FreeCAD.ActiveDocument
    document.openTransaction(title)
    FreeCADGui.addModule("freecad_aesthetic")
    FreeCADGui.doCommand(f"freecad_aesthetic.{call}")
    obj = document.ActiveObject
    if getattr(getattr(obj, "Proxy", None), "Type", None) == kind:
        return obj
    document.abortTransaction()
    tell(translate("Aesthetic", "{}: nothing was made (see the Report view)").format(title),
         True)
    return None


def source_text(pairs):
    """Python text of [(object, [sub-element names])] as the macro API takes it (an object
    alone for all its edges): the commands run it with FreeCADGui.doCommand, so that the macro
    recorder writes a line that replays them."""
    references = []
    for obj, names in pairs:
        reference = (f"FreeCAD.getDocument({obj.Document.Name!r})"
                     f".getObject({obj.Name!r})")
        references.append(f"({reference}, {list(names)!r})" if names else reference)
    return f"[{', '.join(references)}]"


def selection_source(selection):
    """(a make_* source as Python text (`source_text`), [problem]) for a getSelectionEx()
    list: the picked edges of 3D-view selections, whole objects picked in the tree."""
    pairs, problems = [], []
    for item in selection:
        obj = item.Object
        edges = [name for name in item.SubElementNames if name.startswith("Edge")]
        problems += [f"{obj.Label}.{name} is not an edge" for name in item.SubElementNames
                     if not name.startswith("Edge")]
        shape = getattr(obj, "Shape", None)
        if edges:
            pairs.append((obj, edges))
        elif item.SubElementNames:
            continue
        elif shape is not None and not shape.isNull() and shape.Edges:
            pairs.append((obj, []))
        else:
            problems.append(f"{obj.Label} has no edges")
    return (source_text(pairs) if pairs else None), problems


def make_from_selection(title, call):
    """(object, [problem]): `call(source)`, the Python text of a make_* call of the macro API
    on the source text (`selection_source`), run on the selected edges with FreeCADGui.doCommand (the macro recorder
    writes it) in a transaction the caller's task panel closes; (None, [problem]) with a
    message when there is nothing to make it of or the call refuses (nothing is left)."""
    document = FreeCAD.ActiveDocument
    selection = FreeCADGui.Selection.getSelectionEx()
    if document is None or not selection:
        tell(translate("Aesthetic", "{}: nothing selected. Select edges in the 3D view or "
                       "objects in the tree.").format(title), warning=True)
        return None, []
    source, problems = selection_source(selection)
    for problem in problems:
        FreeCAD.Console.PrintWarning(
            translate("Aesthetic", "{}: skipped {}").format(title, problem) + "\n")
    if source is None:
        tell(translate("Aesthetic", "{}: no edges in the selection ({}).").format(
            title, "; ".join(problems)), warning=True)
        return None, problems
    before = set(document.Objects)
    document.openTransaction(title)
    try:
        FreeCADGui.doCommand("import freecad_aesthetic as fa")
        FreeCADGui.doCommand("fa." + call(source))
    except Exception as error:       # whatever the make_* function refuses: say so
        document.abortTransaction()
        tell(translate("Aesthetic", "{}: {}").format(title, error), warning=True)
        return None, problems
    made = [o for o in document.Objects if o not in before]
    if not made:
        document.abortTransaction()
        tell(translate("Aesthetic", "{}: nothing was made (see the Report view).").format(
            title), warning=True)
        return None, problems
    FreeCADGui.Selection.clearSelection()
    return made[0], problems


def skipped_text(problems):
    """The tail of a command's status message when part of the selection was skipped."""
    return (translate("Aesthetic", "; {} skipped (see the Report view)").format(len(problems))
            if problems else "")


def source_pairs(source):
    """[(object, [names])] of a macro API source (`fc.adapter.source_links`' forms)."""
    from ..fc.adapter import source_links
    return [link if isinstance(link, tuple) else (link, [])
            for link in source_links(source, "analyze_sources")]


def selected_edges(pairs):
    """([(label, edge, placement, key)], [problem]) for [(object, [names])]: the named edges,
    all edges of an object without names.  `placement` takes the object's shape to global
    coordinates (it differs from identity inside a Part or Body); key: (document, object,
    "EdgeN", the edge's hashCode()): how FreeCAD's selection names the edge, and which shape
    it was."""
    from ..fc.adapter import container_placement, edges_of
    edges, problems = [], []
    for obj, names in pairs:
        placement = container_placement(obj)
        for subnames in ([[s] for s in names] or [None]):
            try:
                edges += [(label, edge, placement,
                           (obj.Document.Name, obj.Name, label.rsplit(".", 1)[1],
                            edge.hashCode()))
                          for label, edge in edges_of(obj, subnames)]
            except ValueError as error:
                problems.append(str(error))
    return edges, problems


last_reports = []    # the reports of the last analysis (a macro may read them)


def analyze_selection():
    """Analyse the selected edges (`analyze_sources`, run as a recorded macro line).  Returns
    the reports."""
    from .requirements import available
    if not available(translate("Aesthetic", "Analyze curvature"), "numpy", "scipy"):
        return []
    selection = FreeCADGui.Selection.getSelectionEx()
    if not selection:
        tell(translate("Aesthetic", "Analyze curvature: nothing selected. Select edges in "
                       "the 3D view or objects in the tree."), warning=True)
        return []
    pairs = [(item.Object, list(item.SubElementNames)) for item in selection]
    FreeCADGui.doCommand("from freecad_aesthetic.gui import commands as aesthetic_commands")
    FreeCADGui.doCommand(f"aesthetic_commands.analyze_sources({source_text(pairs)})")
    return last_reports


def analyze_sources(source):
    """Analyse the edges of `source` (an object: all its edges; (object, ["Edge1", ...]); or a
    list of such) as the Analyze command does: summaries to the Report view, the plot panel
    (edges that meet end to end as one chain each: `chained`), the overlay in the active 3D
    view.  Returns the edges' reports (also in `last_reports`)."""
    global last_reports
    import freecad_aesthetic as fa
    from .requirements import available
    edges, problems = selected_edges(source_pairs(source))
    reports, drawn = [], []
    progress = FreeCAD.Base.ProgressIndicator()
    progress.start("Analysing curvature...", 2 * len(edges))    # analyse, then draw, each

    shown = [time.monotonic()]

    def step():          # the GUI repaints every PROGRESS_SECONDS, not after every edge
        progress.next()
        if time.monotonic() - shown[0] > PROGRESS_SECONDS:
            QtGui.QApplication.processEvents()
            shown[0] = time.monotonic()

    placements, keys = [], []
    try:
        for start in range(0, len(edges), ANALYSED_AT_ONCE):
            chunk = edges[start:start + ANALYSED_AT_ONCE]
            results = fa.analyze_many([edge for _, edge, _, _ in chunk],
                                      [label for label, _, _, _ in chunk])
            for (label, _, placement, key), report in zip(chunk, results):
                if isinstance(report, Exception):   # a shape the core cannot take: say so
                    problems.append(f"{label}: cannot analyse: {report}")
                else:
                    reports.append(report)
                    placements.append(placement)
                    keys.append(key)
                    drawn.append((report, _placed_points(report, placement)))
                step()
        view = FreeCADGui.ActiveDocument.ActiveView
        if reports and hasattr(view, "getSceneGraph"):   # not a drawing or spreadsheet view
            overlay.show(view, overlay.build_overlay(drawn, step))
    finally:
        progress.stop()
    last_reports = reports
    shown = chained(reports, placements, problems)
    readout.remember(reports, placements, keys, shown)
    if reports:
        FreeCAD.Console.PrintMessage(report_text(shown) + "\n")
    for problem in problems:
        FreeCAD.Console.PrintWarning(
            translate("Aesthetic", "Analyze curvature: {}").format(problem) + "\n")
    if not reports:
        tell(translate("Aesthetic", "Analyze curvature: nothing to analyse. {}").format(
            problems[0] if problems else translate("Aesthetic", "The selection has no edges.")),
            warning=True)
        return reports
    if available(translate("Aesthetic", "Analyze curvature: drawing the plots"), "matplotlib"):
        from . import panel                 # matplotlib's Qt canvas only when needed
        tell(translate("Aesthetic", "Analyze curvature: drawing the plots of {} curve(s)...")
             .format(min(len(shown), panel.PLOTTED_AT_ONCE)))
        panel.show_analysis(shown)
    extrema = sum(len(r.extrema) for r in reports)
    inflections = sum(len(r.inflections) for r in reports)
    chains = sum(len(getattr(r, "names", ())) > 1 for r in shown)
    tell(translate("Aesthetic", "Analyze curvature: {} edge(s), {} extremum(a), {} "
                   "inflection(s)").format(len(reports), extrema, inflections)
         + (translate("Aesthetic", "; {} chain(s) of edges plotted as one curve each").format(
             chains) if chains else "")
         + skipped_text(problems), warning=bool(problems))
    return reports


def chained(reports, placements, problems):
    """The reports as the panel shows them: edges that meet end to end, in chains of two or
    more (`fa.analyze_chains`, the preferences' join tolerances), one ChainReport per chain;
    the other edges alone.  An edge whose ends cannot be evaluated stays alone (a problem)."""
    from ..core.chain import chain_reports
    from ..fc.joins import edge_ends
    from . import preferences
    if len(reports) < 2:
        return list(reports)
    try:
        ends = [edge_ends(r, p) for r, p in zip(reports, placements)]
    except ValueError as error:
        problems.append(f"not chained: {error}")
        return list(reports)
    return chain_reports(reports, ends, [r.name for r in reports],
                         preferences.join_tolerances(), lone_edges_alone=True)


def report_text(reports):
    """Every report's summary (an edge's or a chain's), or for more than FULL_SUMMARIES of
    them one line each (pages of summaries would bury the Report view; fa.analyze(edge) or
    fa.analyze_chain(edges) .summary() gives one's), in the user's length unit
    (`length_unit`)."""
    unit = length_unit(reports)
    if len(reports) <= FULL_SUMMARIES:
        return "\n\n".join(r.summary(unit) for r in reports)
    return "\n".join([f"Curvature analysis of {len(reports)} curves (one line each; "
                       ".summary() of fa.analyze(edge) or fa.analyze_chain(edges) for the "
                       "details of one):"]
                      + ["  " + r.digest(unit) for r in reports])


def length_unit(reports):
    """(name, mm per unit): the unit FreeCAD's unit schema shows the longest edge in."""
    from ..fc.units import user_length_unit
    return user_length_unit(max((r.length for r in reports), default=1.0))


def _placed_points(report, placement):
    """points(u): the report's curve points at u, placed (in global coordinates)."""
    matrix = np.array(placement.toMatrix().A).reshape(4, 4)

    def points(u):
        return report.points(np.asarray(u, dtype=float)) @ matrix[:3, :3].T + matrix[:3, 3]
    return points


class AnalyzeCurvature:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticAnalyze.svg"),
                "Accel": "Y, A",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_AnalyzeCurvature", "Analyze curvature"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_AnalyzeCurvature",
                    "Curvature extrema, inflections, monotone pieces and their "
                    "logarithmic curvature graph (slope alpha) of the selected edges, "
                    "or of all edges of the selected objects")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and bool(FreeCADGui.Selection.getSelection())

    def Activated(self):
        analyze_selection()


class ClearAnalysis:
    def GetResources(self):
        return {"Pixmap": os.path.join(ICONS, "AestheticClear.svg"),
                "Accel": "Y, X",
                "MenuText": QT_TRANSLATE_NOOP("Aesthetic_ClearAnalysis", "Clear analysis"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "Aesthetic_ClearAnalysis",
                    "Remove the painted curves, feature markers and read-out marks from "
                    "the 3D views")}

    def IsActive(self):
        return overlay.shown() or readout.shown()

    def Activated(self):
        removed = overlay.clear()
        readout.forget()
        tell(translate("Aesthetic", "Clear analysis: removed the analysis from {} view(s)")
             .format(removed))


COMMANDS = {"Aesthetic_AnalyzeCurvature": AnalyzeCurvature(),
            "Aesthetic_ClearAnalysis": ClearAnalysis()}
for _name, _command in COMMANDS.items():
    FreeCADGui.addCommand(_name, _command)
