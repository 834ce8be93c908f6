# SPDX-License-Identifier: LGPL-2.1-or-later
"""The T-cubic segment's task panel and the dock with paper 000's maps.

TCubicTaskPanel (Gui.Control.showDialog, not modal): sliders for the stretch a and shear c
with live preview (the object recomputes), Auto, the two ends' Reverse flags, a feasibility
lamp with the object's Status, and the region of existence of fig. 5 for the current (a, c)
with the data's tangent intersection (p, q) marked.  OK commits the transaction the command
opened, Cancel aborts it: the object and every change made in the panel are one undo step.

MapsPanel (a dock): pointwise alpha and the curvature trend of the affine T-cubic over (a, t)
for a given c (figs. 3, 6, 7) and over (c, t) for a given a >= 0 (fig. 8; a = 0 is the limit
a -> 0+, core tcubic.zero_stretch_limit), in paper 000's colours, with the curvature extrema
drawn over them; or (Curves) the curves themselves painted in those colours (fig. 4).
"""
import math

import numpy as np
from PySide import QtCore, QtGui

import FreeCAD
import FreeCADGui

from .. import plots
from ..core import tcubic
from ..core.colours import aesthetic_colours
from ..core.hermite import hermite_data
from .commands import QT_TRANSLATE_NOOP, translate
from .panel_viewprovider import close_task_panel

try:
    from matplotlib.figure import Figure
    try:
        from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
    except ImportError:      # matplotlib < 3.5
        from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg
except ImportError:          # no matplotlib: the segment panels work without their plot
    Figure = FigureCanvasQTAgg = None
NO_PLOT = QT_TRANSLATE_NOOP("Aesthetic",
        "(The plot needs the Python package matplotlib: install it with the Addon Manager "
        "or pip.)")

A_RANGE = (0.05, 20.0)         # the a slider is logarithmic over it; both ranges hold
C_RANGE = (-5.0, 5.0)          # what the automatic mode finds (core tcubic A_SEARCH, C_SEARCH)
MAPS_A_RANGE = (0.0, A_RANGE[1])   # the maps have a limit at a = 0 (fig. 8), segments do not
SLIDER_STEPS = 1000
PREVIEW_DELAY_MS = 40          # a dragged slider recomputes once per pause, not per pixel
PLOT_MIN_SIZE = (200, 220)    # the plot shrinks with the task view (FreeCAD 0.20's is ~260)
LAMP = {True: "#1e9e3a", False: "#d0302a"}
# Fig. 5 tells the two monotone ranges of t > 0 (a < sqrt(6)/3) apart: (fill, edge, legend)
# for a range reaching t = +-inf (large |t|) and for one between two extrema (small |t|).
REGION_STYLES = {True: ("#9fc8ea", "#2a5d8a", "range to t = ±∞ (large |t|)"),
                 False: ("#f2c14e", "#9a6a00", "range between extrema (small |t|)")}
UNBOUNDED_VIEW = ((-1.0, 2.0), (0.0, 1.5))   # (p, q) shown of a lobe that reaches infinity
VIEW_MARGIN = 0.05                             # of the shown range, each side
MAPS_NAME = "AestheticTCubicMaps"
MAPS_SIZE = (1000, 470)        # width, height of a new maps dock: two maps side by side
FIG4_STRETCHES = (0.5, plots.A_FIG4_MIDDLE, 1.0, 2.0)
MAP_T = (-4.0, 4.0)
MAP_A = (0.1, 3.0)
MAP_SAMPLES = 291         # a step of 0.01 over MAP_A: a = 1 is a column
MAP_LEGEND = QT_TRANSLATE_NOOP("Aesthetic",
        "Colour: hue from α (blue α → −∞ next to a curvature maximum, green α ≈ 0.5, red "
        "α → +∞ next to a minimum); light where |κ| increases with t, saturated where it "
        "decreases.  Black: the curvature extrema (a segment must not cross one).")


# -- drawing (matplotlib only) ---------------------------------------------------------------
def tangent_intersection(obj):
    """(p, |q|) of the object's data in the normalised triangle, or None for bad data."""
    try:
        data = hermite_data(obj.Start, obj.StartTangent, obj.End, obj.EndTangent)
    except ValueError:
        return None
    p, q = data.triangle
    return (float(p), abs(float(q))) if np.isfinite(p) and np.isfinite(q) else None


def draw_region(axes, a, c, point=None, feasible=None):
    """Fig. 5: the region of existence for (a, c) in the (p, q) plane (q >= 0 half), each lobe
    coloured by its monotone range (`REGION_STYLES`), and the data's tangent intersection
    `point` coloured by `feasible`.  The view holds every bounded lobe whole; a lobe that
    reaches infinity (a range turning by more than pi) is shown over `UNBOUNDED_VIEW`."""
    axes.clear()
    shown = [np.array([[0.0, 0.0], [1.0, 0.0]])]
    unbounded, labelled = False, set()
    for lobe in tcubic.region_boundary(a, c, samples=60):
        r = lobe.monotone_range
        outer = math.inf in (abs(r.t_lo), abs(r.t_hi))
        fill, edge, label = REGION_STYLES[outer]
        axes.fill(*lobe.outline.T, color=fill, alpha=0.55, lw=0,
                  label=None if outer in labelled else label)
        axes.plot(*lobe.outline.T, color=edge, lw=0.8)
        labelled.add(outer)
        if r.phi_hi - r.phi_lo > math.pi * (1 + 1e-12):
            unbounded = True
        else:
            shown.append(lobe.outline)
    if unbounded:
        shown.append(np.array(UNBOUNDED_VIEW).T)
    axes.plot([0, 1], [0, 0], color="k", lw=1.5)
    if point is not None:
        p, q = point
        axes.plot([0, p, 1], [0, q, 0], color="#555555", lw=0.8, ls="--")
        axes.plot([p], [q], "o", ms=8, mec="k",
                  color=LAMP[bool(feasible)] if feasible is not None else "#888888")
        label = axes.annotate(f"(p, q) = ({p:.3f}, {q:.3f})", (p, q), textcoords="offset points",
                              xytext=(8, 6), fontsize=8)
        label.set_in_layout(False)   # else the layout shrinks the plot to keep it whole
        shown.append(np.array([[p, q]]))
    # The view: what `shown` holds, with a margin, made equal in aspect by widening one axis.
    # Limits left to autoscaling: fixed ones make matplotlib log "Ignoring fixed x limits to
    # fulfill fixed data aspect" at every draw.
    axes.ignore_existing_data_limits = True     # (the unbounded lobes are not to be held)
    axes.update_datalim(np.vstack(shown))
    axes.margins(VIEW_MARGIN)
    axes.autoscale_view()
    axes.set_aspect("equal", adjustable="datalim")
    axes.set_xlabel("p")
    axes.set_ylabel("q")
    axes.set_title(f"Region of existence\na = {a:.3g}, c = {c:.3g}"   # two lines: narrow panels
                   + (" (unbounded)" if unbounded else ""), fontsize=9)
    if len(labelled) > 1:
        axes.legend(fontsize=7, loc="upper right")
    axes.grid(True, lw=0.3)


def map_image(t, across, fixed, over):
    """RGB image (len(t), len(across), 3) of paper 000's colours: over 'a' (c = fixed) or
    'c' (a = fixed)."""
    grid_t, grid_x = np.meshgrid(t, across, indexing="ij")
    a, c = (grid_x, fixed) if over == "a" else (fixed, grid_x)
    alpha, trend = tcubic.curvature_map(grid_t, a, c)
    return aesthetic_colours(alpha.ravel(), trend.ravel()).reshape(grid_t.shape + (3,))


def _extrema_points(across, fixed, over):
    points = []
    for x in across:
        a, c = (x, fixed) if over == "a" else (fixed, x)
        points += [(x, t) for t, _ in tcubic.curvature_extrema(a, c)]
    return np.array(points).reshape(-1, 2)


def draw_map(axes, fixed, over, segment=None, samples=MAP_SAMPLES):
    """Alpha and trend over (a, t) for c = fixed (over='a') or over (c, t) for a = fixed
    (over='c'); t downwards as in the paper.  segment: (x, t0, t1) drawn as a bar."""
    axes.clear()
    span = MAP_A if over == "a" else C_RANGE
    across = np.linspace(*span, samples)
    t = np.linspace(*MAP_T, samples)
    # Pixel centres on the samples: the extent reaches half a step beyond them.
    dx, dt = across[1] - across[0], t[1] - t[0]
    axes.imshow(map_image(t, across, fixed, over), origin="upper", aspect="auto",
                extent=(span[0] - dx / 2, span[1] + dx / 2, MAP_T[1] + dt / 2,
                        MAP_T[0] - dt / 2), interpolation="nearest")
    extrema = _extrema_points(across, fixed, over)
    if len(extrema):
        axes.plot(*extrema.T, "k.", ms=1.2)
    if over == "a" and fixed == 0:
        axes.axvline(tcubic.A_CRITICAL, color="k", ls=":", lw=0.8)
    if segment is not None:
        x, t0, t1 = segment
        axes.plot([x, x], [t0, t1], color="k", lw=4, solid_capstyle="butt")
        axes.plot([x, x], [t0, t1], color="w", lw=1.5, solid_capstyle="butt")
    axes.set_xlim(*span)
    axes.set_ylim(MAP_T[1], MAP_T[0])
    axes.set_xlabel("a (stretch)" if over == "a" else "c (shear)")
    axes.set_ylabel("t")
    axes.set_title(f"α and monotonicity over (a, t), c = {fixed:.3g}" if over == "a" else
                   f"α and monotonicity over (c, t), a = {fixed:.3g}"
                   + (" (the limit a → 0+)" if fixed == 0 else ""), fontsize=9)


# -- the task panel ---------------------------------------------------------------------------
def _quietly(widget, value):
    """Set a check box, slider or spin box without its signals (no preview of our own
    update)."""
    widget.blockSignals(True)
    (widget.setChecked if isinstance(widget, QtGui.QCheckBox) else widget.setValue)(value)
    widget.blockSignals(False)


def _slider_to_a(position):
    lo, hi = map(math.log, A_RANGE)
    return math.exp(lo + (hi - lo) * position / SLIDER_STEPS)


def _a_to_slider(a):
    lo, hi = map(math.log, A_RANGE)
    return int(round(SLIDER_STEPS * (math.log(min(max(a, A_RANGE[0]), A_RANGE[1])) - lo)
                     / (hi - lo)))


def _slider_to_c(position):
    return C_RANGE[0] + (C_RANGE[1] - C_RANGE[0]) * position / SLIDER_STEPS


def _c_to_slider(c):
    c = min(max(c, C_RANGE[0]), C_RANGE[1])
    return int(round(SLIDER_STEPS * (c - C_RANGE[0]) / (C_RANGE[1] - C_RANGE[0])))


def _add_ends(layout, ends_text):
    if ends_text:
        ends = QtGui.QLabel(ends_text)
        ends.setWordWrap(True)
        layout.addWidget(ends)


def _slider_rows(grid, row, label, span, decimals, steps=SLIDER_STEPS):
    """Label and spin box on one row, the slider (0 .. steps) under them across the width:
    side by side the three do not fit a narrow task view."""
    slider = QtGui.QSlider(QtCore.Qt.Horizontal)
    slider.setRange(0, steps)
    box = QtGui.QDoubleSpinBox()
    box.setRange(*span)
    box.setDecimals(decimals)
    box.setSingleStep(0.01)
    grid.addWidget(QtGui.QLabel(label), row, 0)
    grid.addWidget(box, row, 1)
    grid.addWidget(slider, row + 1, 0, 1, 2)
    return slider, box


def _add_reverse_flags(layout):
    flags = QtGui.QHBoxLayout()
    boxes = (QtGui.QCheckBox(translate("Aesthetic", "Reverse start")),
             QtGui.QCheckBox(translate("Aesthetic", "Reverse end")))
    for box, tip in zip(boxes, (translate("Aesthetic", "Flip the tangent at the start"),
                                translate("Aesthetic", "Flip the tangent at the end"))):
        box.setToolTip(tip)
        flags.addWidget(box)
    flags.addStretch(1)
    layout.addLayout(flags)
    return boxes


class TCubicTaskPanel:
    """Task panel editing one TCubicSegment inside the document's open transaction."""

    def __init__(self, obj, ends_text=""):
        self.obj = obj
        self.document = obj.Document
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticTCubicPanel")
        self.form.setWindowTitle(translate("Aesthetic", "T-cubic segment"))
        layout = QtGui.QVBoxLayout(self.form)
        _add_ends(layout, ends_text)
        grid = QtGui.QGridLayout()
        self.a_slider, self.a_box = _slider_rows(grid, 0, translate("Aesthetic", "a (stretch)"),
                                                 A_RANGE, 3)
        self.c_slider, self.c_box = _slider_rows(grid, 2, translate("Aesthetic", "c (shear)"),
                                                 C_RANGE, 3)
        layout.addLayout(grid)
        self.auto = QtGui.QCheckBox(translate("Aesthetic", "Auto (straightest LCG)"))
        self.auto.setToolTip(translate("Aesthetic",
                "Search a and c for the smallest spread of alpha along the segment"))
        layout.addWidget(self.auto)
        self.reverse_start, self.reverse_end = _add_reverse_flags(layout)

        self._add_lamp_plot_and_timer(layout)
        self._show_object()
        self.a_slider.valueChanged.connect(lambda v: self._changed(self.a_box, _slider_to_a(v)))
        self.c_slider.valueChanged.connect(lambda v: self._changed(self.c_box, _slider_to_c(v)))
        self.a_box.valueChanged.connect(lambda v: self._changed(self.a_slider, _a_to_slider(v)))
        self.c_box.valueChanged.connect(lambda v: self._changed(self.c_slider, _c_to_slider(v)))
        for box in (self.auto, self.reverse_start, self.reverse_end):
            box.toggled.connect(lambda _: self._timer.start())

    def _changed(self, partner, value):
        """A slider or spin box changed: its partner follows, Auto goes off (the user picks
        a and c), and the preview follows once the user pauses."""
        _quietly(partner, value)
        _quietly(self.auto, False)
        self._timer.start()

    def preview(self):
        """Write the panel's values to the object, recompute it, show the result."""
        self._timer.stop()
        obj = self.obj
        obj.Auto = self.auto.isChecked()
        if not obj.Auto:
            obj.Stretch, obj.Shear = self.a_box.value(), self.c_box.value()
        obj.ReverseStart = self.reverse_start.isChecked()
        obj.ReverseEnd = self.reverse_end.isChecked()
        self.document.recompute()
        self._show_object()

    def _add_lamp_plot_and_timer(self, layout):
        """The feasibility lamp with its message, the plot, and the timer that previews a
        change once the slider pauses (shared with the LAC panel)."""
        lamp_row = QtGui.QHBoxLayout()
        self.lamp = QtGui.QLabel()
        self.lamp.setFixedSize(22, 22)
        self.message = QtGui.QLabel()
        self.message.setWordWrap(True)
        self.message.setTextInteractionFlags(QtCore.Qt.TextSelectableByMouse)
        lamp_row.addWidget(self.lamp, 0, QtCore.Qt.AlignTop)
        lamp_row.addWidget(self.message, 1)
        layout.addLayout(lamp_row)
        if Figure is None:
            self.figure = self.canvas = self.axes = None
            layout.addWidget(QtGui.QLabel(translate("Aesthetic", NO_PLOT)))
        else:
            self.figure = Figure(figsize=(4.2, 3.4), constrained_layout=True)
            self.canvas = FigureCanvasQTAgg(self.figure)
            self.canvas.setMinimumSize(*PLOT_MIN_SIZE)
            self.axes = self.figure.add_subplot(111)
            layout.addWidget(self.canvas, 1)
        self._timer = QtCore.QTimer(self.form)
        self._timer.setSingleShot(True)
        self._timer.setInterval(PREVIEW_DELAY_MS)
        self._timer.timeout.connect(self.preview)

    def _show_object(self):
        obj = self.obj
        for widget, value in ((self.a_box, obj.Stretch), (self.c_box, obj.Shear),
                              (self.a_slider, _a_to_slider(obj.Stretch)),
                              (self.c_slider, _c_to_slider(obj.Shear)),
                              (self.auto, obj.Auto),
                              (self.reverse_start, obj.ReverseStart),
                              (self.reverse_end, obj.ReverseEnd)):
            _quietly(widget, value)
        self._show_lamp(translate("Aesthetic", "<b>Feasible.</b> "),
                        translate("Aesthetic", "<b>No segment:</b> "),
                        translate("Aesthetic", "feasible"), translate("Aesthetic", "no segment"))
        if self.axes is None:
            return
        if obj.Stretch > 0:
            draw_region(self.axes, obj.Stretch, obj.Shear, tangent_intersection(obj), obj.Feasible)
        else:                     # typed into the property editor: no family, no region
            self.axes.clear()
            self.axes.set_title("no region: the stretch a must be > 0", fontsize=9)
        self.canvas.draw_idle()

    def _show_lamp(self, done, failed, done_tip="", failed_tip=""):
        """The lamp green or red by obj.Feasible, and the message: done or failed, then
        obj.Status (shared by the T-cubic, LAC, fit and fairing panels)."""
        feasible = bool(self.obj.Feasible)
        self.lamp.setStyleSheet(f"background-color: {LAMP[feasible]}; "
                                "border-radius: 11px; border: 1px solid #333333;")
        self.lamp.setToolTip(done_tip if feasible else failed_tip)
        self.message.setText((done if feasible else failed) + self.obj.Status)

    def _commit_and_replace(self, replace):
        """Preview what is pending, commit the panel's transaction, then replace() (its own
        undo step: it tells what it did) and close the panel."""
        self._commit()
        replace()
        self._close()

    # -- Gui.Control's calls ----------------------------------------------------------------
    def getStandardButtons(self):
        return QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel

    def accept(self):
        self._commit()
        self._close()
        return True

    def _commit(self):
        """Preview what is pending, then commit the panel's transaction."""
        if self._timer.isActive():
            self.preview()
        self.document.commitTransaction()

    def reject(self):
        self._timer.stop()
        self.document.abortTransaction()
        self.document.recompute()
        self._close()
        return True

    def _close(self):
        close_task_panel(self.document)


# -- the maps dock ----------------------------------------------------------------------------
class MapsPanel(QtGui.QDockWidget):
    """Figs. 3, 6, 7, 8 of paper 000: two maps side by side, the fixed c and a below."""

    def __init__(self, parent=None):
        super().__init__(translate("Aesthetic", "T-cubic maps"), parent)
        self.setObjectName(MAPS_NAME)
        self.segment = None       # (a, c, t0, t1) of a selected TCubicSegment
        self.figure = Figure(figsize=(10, 4), constrained_layout=True)
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumSize(520, 300)
        self.map_a = self.map_c = None     # the two maps' axes, while they are shown
        self.c_box, self.a_box = QtGui.QDoubleSpinBox(), QtGui.QDoubleSpinBox()
        for box, span, value in ((self.c_box, C_RANGE, 0.0), (self.a_box, MAPS_A_RANGE, 1.0)):
            box.setRange(*span)
            box.setDecimals(3)
            box.setSingleStep(0.05)
            box.setValue(value)
            box.valueChanged.connect(lambda _: self.redraw())
        controls = QtGui.QHBoxLayout()
        controls.addWidget(QtGui.QLabel(translate("Aesthetic", "Left map: c =")))
        controls.addWidget(self.c_box)
        controls.addSpacing(20)
        controls.addWidget(QtGui.QLabel(translate("Aesthetic", "Right map: a =")))
        controls.addWidget(self.a_box)
        controls.addSpacing(20)
        self.curves = QtGui.QCheckBox(translate("Aesthetic", "Curves (fig. 4)"))
        self.curves.setToolTip(translate(
            "Aesthetic", "The curves for a = {} at the left map's c, painted in the maps' "
            "colours").format(", ".join(f"{a:g}" for a in FIG4_STRETCHES)))
        self.curves.toggled.connect(lambda _: self.redraw())
        controls.addWidget(self.curves)
        controls.addStretch(1)
        close = QtGui.QPushButton(translate("Aesthetic", "Close"))
        close.clicked.connect(self.close)
        controls.addWidget(close)
        legend = QtGui.QLabel(translate("Aesthetic", MAP_LEGEND))
        legend.setWordWrap(True)
        body = QtGui.QWidget()
        column = QtGui.QVBoxLayout(body)
        column.addWidget(self.canvas, 1)
        column.addWidget(legend)
        column.addLayout(controls)
        self.setWidget(body)

    def show_family(self, a, c, segment=None):
        """Maps for the fixed a and c; segment: (t0, t1) of a segment of (a, c) to mark."""
        self.segment = segment and (a, c, *segment)
        _quietly(self.a_box, a)
        _quietly(self.c_box, c)
        self.redraw()

    def redraw(self):
        a, c = self.a_box.value(), self.c_box.value()
        bar = self.segment      # on a map only while its family is the one shown

        def same(x, y):
            return abs(x - y) < 10 ** -self.a_box.decimals()
        self.figure.clear()
        if self.curves.isChecked():
            self.map_a = self.map_c = None
            plots.draw_family(self.figure, FIG4_STRETCHES, c)
            self.canvas.draw_idle()
            return
        self.map_a, self.map_c = self.figure.subplots(1, 2)
        draw_map(self.map_a, c, "a", (bar[0], *bar[2:]) if bar and same(bar[1], c) else None)
        draw_map(self.map_c, a, "c", (bar[1], *bar[2:]) if bar and same(bar[0], a) else None)
        self.map_a.axvline(a, color="w", ls="--", lw=0.8)
        self.map_c.axvline(c, color="w", ls="--", lw=0.8)
        self.canvas.draw_idle()


def show_maps(a=1.0, c=0.0, segment=None):
    """Show the maps dock (created on first use) for (a, c); returns it."""
    window = FreeCADGui.getMainWindow()
    panel = window.findChild(QtGui.QDockWidget, MAPS_NAME)
    if panel is None:
        panel = MapsPanel(window)
        window.addDockWidget(QtCore.Qt.BottomDockWidgetArea, panel)
        window.resizeDocks([panel], [MAPS_SIZE[0]], QtCore.Qt.Horizontal)
        window.resizeDocks([panel], [MAPS_SIZE[1]], QtCore.Qt.Vertical)
    panel.show()
    panel.raise_()
    panel.show_family(a, c, segment)
    FreeCAD.Console.PrintMessage(f"T-cubic maps: a = {a:.4g}, c = {c:.4g}\n")
    return panel
