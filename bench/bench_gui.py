# SPDX-License-Identifier: LGPL-2.1-or-later
"""The interactive paths at 200 edges in FreeCAD's real GUI, timed (printed, never asserted).

Run under Xvfb, with the workbench installed (`make install`):

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad bench/bench_gui.py [edges]

The edges: a sketch-like set of cubic B-splines of 10 spans each (interpolated waves), as one
compound object, all picked in the 3D view.  Timed, each from the call to the end of the
events it queues: Analyze curvature (analysis, Report view, overlay, plot panel); Curvature
comb creation (the command with its task panel); scale-slider steps in the panel; OK (the
committed comb); a recompute of the comb after its source moved.  Prints one table and
writes it to $FA_BENCH_RESULT (default test-output/bench-gui.json), then ends FreeCAD.
FA_BENCH_PROFILE=<job> (analyze, comb create, slider step, OK (commit), source moved) prints
a cProfile of that job (also saved beside the result, as bench-gui.pstats).
"""
import cProfile
import json
import os
import pstats
import sys
import time
import traceback

import FreeCAD
import FreeCADGui
import Part
from PySide import QtCore, QtGui

EDGES = int(sys.argv[-1]) if sys.argv[-1].isdigit() else 200
SPANS = 10
SLIDER_STEPS = 5
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULT = os.environ.get("FA_BENCH_RESULT", os.path.join(ROOT, "test-output", "bench-gui.json"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # FreeCAD runs us as a file
from bench_analyze import sketch_edges  # noqa: E402
from table import record  # noqa: E402

TARGETS = {"analyze": 0.5, "comb create": 0.5, "slider step": 0.1}   # seconds, issue 10


def settled():
    for _ in range(3):
        QtGui.QApplication.processEvents()


def timed(job, name=None):
    """Seconds of job() and the events it queued; with $FA_BENCH_PROFILE = name, a cProfile
    of it is printed too."""
    profile = name is not None and os.environ.get("FA_BENCH_PROFILE") == name
    profiler = cProfile.Profile() if profile else None
    start = time.perf_counter()
    if profiler:
        profiler.enable()
    job()
    settled()
    if profiler:
        profiler.disable()
        pstats.Stats(profiler).sort_stats("cumulative").print_stats(40)
        profiler.dump_stats(os.path.join(os.path.dirname(RESULT), "bench-gui.pstats"))
    return time.perf_counter() - start


def run():
    document = FreeCAD.newDocument("BenchGui")
    source = document.addObject("Part::Feature", "Curves")
    source.Shape = Part.Compound(sketch_edges(EDGES, SPANS))
    document.recompute()
    FreeCADGui.activateWorkbench("AestheticWorkbench")
    FreeCADGui.SendMsgToActiveView("ViewFit")
    settled()
    names = [f"Edge{i + 1}" for i in range(EDGES)]

    def pick():
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(source, names)
        settled()

    times = {}
    # Warm-up on one edge: the first command of a session imports the geometry and
    # matplotlib (about a second), which the timings below leave out.
    FreeCADGui.Selection.addSelection(source, ["Edge1"])
    FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature")
    FreeCADGui.runCommand("Aesthetic_ClearAnalysis")
    pick()
    times["analyze"] = timed(lambda: FreeCADGui.runCommand("Aesthetic_AnalyzeCurvature"),
                             "analyze")
    FreeCADGui.runCommand("Aesthetic_ClearAnalysis")
    pick()
    from freecad_aesthetic.gui.comb_commands import create_comb   # the command's Activated
    made = []
    seen_progress = []
    watch = QtCore.QTimer()       # fires in the events the progress bar processes
    watch.timeout.connect(lambda: seen_progress.append(any(
        bar.isVisible() for bar in FreeCADGui.getMainWindow().findChildren(QtGui.QProgressBar))))
    watch.start(100)
    times["comb create"] = timed(lambda: made.append(create_comb()), "comb create")
    watch.stop()
    panel = made[0]
    slider = panel.slider
    def slider_step(position):
        """One step, to the redrawn comb: the panel waits for the slider to pause (its
        debounce delay, included here) before it recomputes."""
        slider.setValue(position)
        while getattr(panel, "_slider_timer", None) and panel._slider_timer.isActive():
            QtGui.QApplication.processEvents()
            time.sleep(0.002)

    steps = [timed(lambda p=p: slider_step(p), "slider step") for p in
             range(50, 50 * (SLIDER_STEPS + 1), 50)]
    times["slider step"] = sum(steps) / len(steps)
    times["slider step (worst)"] = max(steps)
    comb = panel.obj
    times["OK (commit)"] = timed(panel.accept, "OK (commit)")
    teeth = comb.ToothCount
    placement = source.Placement
    placement.Base = FreeCAD.Vector(1, 0, 0)

    def move():
        source.Placement = placement
        document.recompute()
    times["source moved"] = timed(move, "source moved")
    rows = [(job, seconds, TARGETS.get(job)) for job, seconds in times.items()]
    for job, seconds, target in rows:
        record(f"GUI, {EDGES} edges: {job}", seconds, target=target, unit="s")
    print(f"\n{EDGES} edges of {SPANS} spans, {teeth} teeth; progress bar seen during comb "
          f"creation: {'yes' if any(seen_progress) else 'no'}")
    print(f"{'job':22s} {'seconds':>9s} {'target':>8s}")
    for job, seconds, target in rows:
        verdict = "" if target is None else ("met" if seconds <= target else "missed")
        print(f"{job:22s} {seconds:9.3f} {target if target else '':>8} {verdict}")
    os.makedirs(os.path.dirname(RESULT), exist_ok=True)
    with open(RESULT, "w") as out:
        json.dump({"edges": EDGES, "teeth": teeth, "seconds": times}, out, indent=1)


def main():
    try:
        run()
        code = 0
    except Exception:
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    os._exit(code)


QtCore.QTimer.singleShot(0, main)
