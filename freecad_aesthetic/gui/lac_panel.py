# SPDX-License-Identifier: LGPL-2.1-or-later
"""The LAC segment's task panel (Gui.Control.showDialog, not modal).

An alpha slider and spin box (ALPHA_RANGE) with live preview (the object recomputes once the
user pauses), the two ends' Reverse flags, a feasibility lamp with the object's Status, the
admissible alpha interval for the current data, and the logarithmic curvature graph of the
result (fa.analyze of its edge) with the straight line of slope alpha it should follow.  OK
commits the transaction the command opened, Cancel aborts it (as the T-cubic panel, whose
accept / reject this panel inherits).
"""
import math

import numpy as np
from PySide import QtGui

import freecad_aesthetic as fa
from .commands import translate
from .tcubic_panel import (TCubicTaskPanel, _add_ends, _add_reverse_flags, _quietly,
                           _slider_rows)

ALPHA_RANGE = (-3.0, 3.0)
SLIDER_STEPS = 600           # a step of 0.01 in alpha
LCG_SAMPLES_PER_SPAN = 8


def _slider_to_alpha(position):
    return ALPHA_RANGE[0] + (ALPHA_RANGE[1] - ALPHA_RANGE[0]) * position / SLIDER_STEPS


def _alpha_to_slider(alpha):
    alpha = min(max(alpha, ALPHA_RANGE[0]), ALPHA_RANGE[1])
    return int(round(SLIDER_STEPS * (alpha - ALPHA_RANGE[0]) / (ALPHA_RANGE[1] - ALPHA_RANGE[0])))


def range_text(alpha_range):
    if len(alpha_range) != 2:
        return translate("Aesthetic", "Admissible α: none (no LAC segment fits this data for "
                         "any α)")
    lo, hi = (("−∞" if x == -math.inf else "+∞" if x == math.inf else f"{x:.4g}")
              for x in alpha_range)
    return translate("Aesthetic", "Admissible α for this data: {} … {}").format(lo, hi)


def draw_lcg(axes, edge, alpha):
    """The LCG of `edge` (fa.analyze: x = log rho, y = log(rho |ds/drho|)) and the straight
    line of slope alpha through its middle point; None for no edge or a circle."""
    axes.clear()
    axes.set_xlabel("log ρ")
    axes.set_ylabel("log(ρ |ds/dρ|)")
    axes.grid(True, lw=0.3)
    if edge is None:
        axes.set_title("LCG: no segment", fontsize=9)
        return None
    samples = fa.analyze(edge).sample(LCG_SAMPLES_PER_SPAN)
    x, y = samples["lcg_x"], samples["lcg_y"]
    finite = np.isfinite(x) & np.isfinite(y)
    if finite.sum() < 2 or np.ptp(x[finite]) == 0:
        axes.set_title("LCG: a circular arc (constant curvature)", fontsize=9)
        return None
    x, y = x[finite], y[finite]
    axes.plot(x, y, ".", ms=3, color="#1f5fa8", label="the B-spline (fa.analyze)")
    middle = len(x) // 2
    ends = np.array([x.min(), x.max()])
    axes.plot(ends, y[middle] + alpha * (ends - x[middle]), color="#e8281c", lw=1.2,
              label=f"slope α = {alpha:.3g}")
    axes.legend(fontsize=8, loc="best")
    axes.set_title(f"Logarithmic curvature graph, α = {alpha:.3g}", fontsize=9)
    return x, y


class LACTaskPanel(TCubicTaskPanel):
    """Task panel editing one LACSegment inside the document's open transaction."""

    def __init__(self, obj, ends_text=""):       # widgets of its own: no super().__init__
        self.obj = obj
        self.document = obj.Document
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticLACPanel")
        self.form.setWindowTitle(translate("Aesthetic", "LAC segment"))
        layout = QtGui.QVBoxLayout(self.form)
        _add_ends(layout, ends_text)
        grid = QtGui.QGridLayout()
        self.alpha_slider, self.alpha_box = _slider_rows(grid, 0, translate("Aesthetic",
                "α (LCG slope)"), ALPHA_RANGE,
                                                         3, SLIDER_STEPS)
        layout.addLayout(grid)
        self.range_label = QtGui.QLabel()
        self.range_label.setWordWrap(True)
        layout.addWidget(self.range_label)
        self.reverse_start, self.reverse_end = _add_reverse_flags(layout)

        self._add_lamp_plot_and_timer(layout)
        self._show_object()
        self.alpha_slider.valueChanged.connect(
            lambda v: self._changed(self.alpha_box, _slider_to_alpha(v)))
        self.alpha_box.valueChanged.connect(
            lambda v: self._changed(self.alpha_slider, _alpha_to_slider(v)))
        for box in (self.reverse_start, self.reverse_end):
            box.toggled.connect(lambda _: self._timer.start())

    def _changed(self, partner, value):
        """A slider or spin box changed: its partner follows, the preview once the user
        pauses."""
        _quietly(partner, value)
        self._timer.start()

    def preview(self):
        """Write the panel's values to the object, recompute it, show the result."""
        self._timer.stop()
        obj = self.obj
        obj.Alpha = self.alpha_box.value()
        obj.ReverseStart = self.reverse_start.isChecked()
        obj.ReverseEnd = self.reverse_end.isChecked()
        self.document.recompute()
        self._show_object()

    def _show_object(self):
        obj = self.obj
        for widget, value in ((self.alpha_box, obj.Alpha),
                              (self.alpha_slider, _alpha_to_slider(obj.Alpha)),
                              (self.reverse_start, obj.ReverseStart),
                              (self.reverse_end, obj.ReverseEnd)):
            _quietly(widget, value)
        self._show_lamp(translate("Aesthetic", "<b>Feasible.</b> "),
                        translate("Aesthetic", "<b>No segment:</b> "),
                        translate("Aesthetic", "feasible"), translate("Aesthetic", "no segment"))
        self.show_range(obj)
        if self.axes is not None:      # (None without matplotlib)
            self.draw(obj)
            self.canvas.draw_idle()

    def show_range(self, obj):
        self.range_label.setText(range_text(list(obj.AlphaRange)))

    def draw(self, obj):
        edge = obj.Shape.Edge1 if obj.Feasible and len(obj.Shape.Edges) == 1 else None
        draw_lcg(self.axes, edge, obj.Alpha)
