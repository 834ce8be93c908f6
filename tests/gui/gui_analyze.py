# SPDX-License-Identifier: LGPL-2.1-or-later
"""The Analyze / Clear commands in FreeCAD's real GUI.  Run inside FreeCAD, not by pytest:

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/gui_analyze.py

(as root with QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox).  The workbench must be in FreeCAD's
Mod folder (`make install`, or test_gui.py's temporary one).  Writes a JSON result (path in
$FA_GUI_RESULT, default test-output/gui-analyze.json), a screenshot to test-output/,
and ends FreeCAD with os._exit(0 if every check passed else 1).
"""
import os
import sys

import FreeCAD
import FreeCADGui
import Part
from pivy import coin
from PySide import QtCore, QtGui

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from gui_harness import (OUTPUT, check, children, close_start_page, frame_from_top,
                         marker_positions, named, on_edge, report_text, screenshot, select,
                         settle, start, status_text, window, wavy_bspline)

SCREENSHOTS = (os.path.join(OUTPUT, "screenshot-analyze.png"),)   # `make screenshots`: docs/
ANALYZE, CLEAR = "Aesthetic_AnalyzeCurvature", "Aesthetic_ClearAnalysis"


def overlay_node():
    scene = FreeCADGui.ActiveDocument.ActiveView.getSceneGraph()
    for index in range(scene.getNumChildren()):
        if scene.getChild(index).getName() == "AestheticAnalysis":
            return scene.getChild(index)
    return None


def run():
    import freecad_aesthetic as fa
    window().resize(QtGui.QApplication.primaryScreen().availableGeometry().size())
    workbenches = FreeCADGui.listWorkbenches()
    check("workbench registered", "AestheticWorkbench" in workbenches,
          f"Mod folder {FreeCAD.getUserAppDataDir()}Mod")
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    settle()
    check("workbench active", FreeCADGui.activeWorkbench().name() == "AestheticWorkbench",
          FreeCADGui.activeWorkbench().name())
    wb = FreeCADGui.getWorkbench("AestheticWorkbench")
    check("workbench menu text and class", wb.MenuText == "Aesthetic Curves"
          and wb.GetClassName() == "Gui::PythonWorkbench", wb.MenuText)
    check("workbench icon exists", os.path.isfile(wb.Icon), wb.Icon)
    toolbar = wb.getToolbarItems()
    check("toolbar has both commands",
          any({ANALYZE, CLEAR} <= set(items) for items in toolbar.values()), toolbar)
    check("commands registered", {ANALYZE, CLEAR} <= set(FreeCADGui.listCommands()))
    close_start_page()

    document = FreeCAD.newDocument("AestheticGui")
    wavy = document.addObject("Part::Feature", "Wavy")
    wavy.Shape = wavy_bspline().toShape()
    # A placement off the origin: the overlay must follow the shape, not the curve's local frame.
    wavy.Placement = FreeCAD.Placement(FreeCAD.Vector(5, 10, 0), FreeCAD.Rotation(0, 0, 0))
    box = document.addObject("Part::Box", "Box")
    box.Placement.Base = FreeCAD.Vector(0, -40, 0)
    document.recompute()
    FreeCADGui.SendMsgToActiveView("ViewFit")
    settle()

    # Nothing selected: the command is greyed out, and run anyway it only talks.
    FreeCADGui.Selection.clearSelection()
    settle(0.1)
    check("analyze inactive without a selection", not FreeCADGui.Command.get(ANALYZE).isActive())
    from freecad_aesthetic.gui import commands
    reports = commands.analyze_selection()
    check("nothing selected: a message, no analysis", reports == [] and "nothing selected"
          in status_text(), status_text())

    # A face: a message in the status bar and Report view, no traceback, no overlay.
    select(document, box, "Face1")
    before = report_text()
    FreeCADGui.runCommand(ANALYZE)
    settle()
    news = report_text()[len(before):]
    check("face: a message", "not an edge" in status_text() and "not an edge" in news,
          status_text())
    check("face: no traceback", "Traceback" not in news, news[-300:])
    check("face: no overlay", overlay_node() is None)

    # A whole object from the tree: all its edges, straight lines included.
    select(document, box)
    FreeCADGui.runCommand(ANALYZE)
    settle()
    node = overlay_node()
    curves = named(node, "curve") if node else []
    check("box: one painted curve per edge", len(curves) == len(box.Shape.Edges),
          f"{len(curves)} curves for {len(box.Shape.Edges)} edges")
    check("box: straight edges have no markers", node is not None and all(
        not marker_positions(named(node, kind)[0])
        for kind in ("max", "min", "inflection", "discontinuity")))
    document.removeObject(box.Name)
    document.recompute()

    # The wavy B-spline's Edge1, picked as in the 3D view.
    select(document, wavy, "Edge1")
    check("analyze active with an edge selected", FreeCADGui.Command.get(ANALYZE).isActive())
    before = report_text()
    FreeCADGui.runCommand(ANALYZE)
    FreeCADGui.SendMsgToActiveView("ViewFit")
    settle()
    edge = wavy.Shape.Edge1
    expected = fa.analyze(edge)
    node = overlay_node()
    check("overlay in the scene graph", node is not None)
    counts = {kind: len(marker_positions(named(node, kind)[0])) for kind in
              ("max", "min", "inflection", "discontinuity")} if node else {}
    wanted = {"max": sum(e.kind == "max" for e in expected.extrema),
              "min": sum(e.kind == "min" for e in expected.extrema),
              "inflection": len(expected.inflections),
              "discontinuity": len(expected.discontinuities)}
    check("marker count = extrema + inflections of fa.analyze",
          counts == wanted and sum(wanted.values()) >= 5, f"{counts} vs {wanted}")
    markers = [p for kind in wanted for p in (marker_positions(named(node, kind)[0])
                                              if node else [])]
    check("markers lie on the placed edge", markers and all(on_edge(edge, p) for p in markers),
          f"{len(markers)} markers")
    curve = named(node, "curve")[0] if node else None
    if curve is not None:
        coordinates = [c for c in children(curve) if isinstance(c, coin.SoCoordinate3)][0]
        vertices = [tuple(v.getValue()) for v in coordinates.point.getValues()]
        lines = [c for c in children(named(curve, "paint")[0]) if isinstance(c, coin.SoLineSet)][0]
        check("painted curve lies on the placed edge",
              len(vertices) > 100 and all(on_edge(edge, p) for p in vertices[::7]),
              f"{len(vertices)} vertices")
        check("painted curve: one polyline per monotone piece",
              lines.numVertices.getNum() == len(expected.pieces),
              f"{lines.numVertices.getNum()} lines, {len(expected.pieces)} pieces")
    else:
        check("painted curve present", False)

    panel = window().findChild(QtGui.QDockWidget, "AestheticAnalysisPanel")
    check("plot panel visible", panel is not None and panel.isVisible())
    check("no modal dialog", QtGui.QApplication.activeModalWidget() is None)
    check("plot panel has the three plots", panel is not None and len(panel.figure.axes) >= 3,
          len(panel.figure.axes) if panel else None)
    check("plot panel shows the summary", panel is not None
          and "Wavy.Edge1" in panel.summary.toPlainText())
    news = report_text()[len(before):]
    check("summary in the Report view", "Curvature analysis: Wavy.Edge1" in news
          and "inflection at u" in news, news[:200])
    check("status bar reports the analysis", "1 edge(s)" in status_text(), status_text())
    console = window().findChild(QtGui.QPlainTextEdit, "Python console")
    line = ("aesthetic_commands.analyze_sources([(FreeCAD.getDocument('AestheticGui')"
            ".getObject('Wavy'), ['Edge1'])])")
    check("macro records a replayable analyze_sources line", console is not None
          and line in console.toPlainText(),
          console.toPlainText()[-300:] if console else "no Python console")
    FreeCADGui.runCommand(CLEAR)
    FreeCADGui.Selection.clearSelection()
    from freecad_aesthetic.gui import commands as aesthetic_commands
    replayed = eval(line, {"aesthetic_commands": aesthetic_commands, "FreeCAD": FreeCAD})
    settle()
    replayed_node = overlay_node()
    check("the recorded line replays the analysis, without a selection",
          [r.name for r in replayed] == ["Wavy.Edge1"] and replayed_node is not None
          and sum(len(marker_positions(named(replayed_node, k)[0])) for k in wanted)
          == sum(wanted.values()), [r.name for r in replayed])

    FreeCADGui.Selection.clearSelection()
    frame_from_top(FreeCADGui.ActiveDocument.ActiveView, wavy.Shape.BoundBox)
    size = screenshot(SCREENSHOTS)
    check("screenshot saved", all(os.path.getsize(p) > 50000 for p in SCREENSHOTS), size)

    # Docked at a side, the panel stacks its plots.
    window().addDockWidget(QtCore.Qt.RightDockWidgetArea, panel)
    window().resizeDocks([panel], [560], QtCore.Qt.Horizontal)
    settle(0.5)
    tops = [a.get_position().y0 for a in panel.figure.axes[:3]]
    check("panel at the side stacks the plots", panel.splitter.orientation() == QtCore.Qt.Vertical
          and tops == sorted(tops, reverse=True) and tops[0] > tops[-1],
          f"axes tops {tops}, canvas {panel.canvas.size()}")

    # Shortcuts: Y and a letter, clashing with none of the workbenches a stylist has open.
    ours = {name: FreeCADGui.Command.get(name).getShortcut() for name in FreeCADGui.listCommands()
            if name.startswith("Aesthetic_")}
    check("the main commands have Y shortcuts", all(ours.get(name, "").startswith("Y, ") for
          name in (ANALYZE, CLEAR, "Aesthetic_CurvatureComb", "Aesthetic_TCubicSegment",
                   "Aesthetic_LACSegment", "Aesthetic_CheckContinuity", "Aesthetic_Blend",
                   "Aesthetic_FitLAC", "Aesthetic_FairCurve"))
          and len(set(ours.values()) - {""}) == 9, ours)
    for workbench in ("PartWorkbench", "PartDesignWorkbench", "SketcherWorkbench",
                      "DraftWorkbench"):
        FreeCADGui.activateWorkbench(workbench)    # their commands get registered
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    theirs = {name: FreeCADGui.Command.get(name).getShortcut() for name in FreeCADGui.listCommands()
              if not name.startswith("Aesthetic_")}
    clashes = {name: key for name, key in theirs.items() if key and (
        key.split(",")[0].strip() == "Y" or key in ours.values())}
    check("no shortcut of Std, Part, PartDesign, Sketcher, Draft starts with Y", not clashes,
          clashes)

    # Many edges: listed one line each; plotted and detailed are the picked rows.
    many = document.addObject("Part::Feature", "Many")
    many.Shape = Part.Compound([wavy_bspline().toShape().translated(FreeCAD.Vector(0, 30 * k, 0))
                                for k in range(12)])
    document.recompute()
    select(document, many)
    FreeCADGui.runCommand(ANALYZE)
    settle()
    edge_list = panel.edge_list
    names = [f"Many.Edge{k + 1}" for k in range(12)]
    rows = [edge_list.item(r).text() for r in range(edge_list.count())]
    check("many edges: one list row per edge, named", edge_list.isVisible() and
          [r.split(":")[0] for r in rows] == names, rows[:3])
    key = [t.get_text() for t in panel.figure.axes[0].get_legend().get_texts()]
    check("many edges: the first rows picked and plotted", len(edge_list.selectedItems()) == 8
          and [k for k in key if k[0].isdigit()] == [f"{n}: {name}" for n, name in
                                                     enumerate(names[:8], 1)], key)
    edge_list.clearSelection()
    edge_list.item(10).setSelected(True)
    settle()
    text = panel.summary.toPlainText()
    check("a picked row: its full summary, only its curve plotted",
          text.startswith("Curvature analysis: Many.Edge11") and "Edge10" not in text
          and "inflection at u" in text and panel.shown == [panel.reports[10]], text[:80])
    select(document, wavy, "Edge1")
    FreeCADGui.runCommand(ANALYZE)
    settle()
    check("one edge again: no list", not edge_list.isVisible() and edge_list.count() == 0)

    # Clear, and the second analysis reused the one panel.
    check("clear active with an overlay", FreeCADGui.Command.get(CLEAR).isActive())
    FreeCADGui.runCommand(CLEAR)
    settle()
    check("clear removed the overlay", overlay_node() is None)
    check("clear inactive afterwards", not FreeCADGui.Command.get(CLEAR).isActive())
    check("one panel reused", len([d for d in window().findChildren(QtGui.QDockWidget)
                                   if d.objectName() == "AestheticAnalysisPanel"]) == 1)


start(run, "gui-analyze.json")
