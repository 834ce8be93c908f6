# SPDX-License-Identifier: LGPL-2.1-or-later
"""The LAC fit's task panel (Gui.Control.showDialog, not modal).

The source; Automatic α (the fit finds it) or an α slider and spin box (the fit uses it), with
live preview once the user pauses; a lamp with the object's Status (the fitted α and its
standard error); the deviation, max and RMS, in the user's units; two plots: the logarithmic
curvature graph of the source (fa.analyze, over the fitted range) and of the fit (with its line
of slope α), and each point's distance from the fit along the curve (the 3D view shows the
same as the deviation comb).  Replace puts the fitted LAC in place of the source piece
(objects.lac_fit.replace_with_fit: its own undo step, after the fit's) and closes the panel.
OK commits the transaction the command opened, Cancel aborts it.
"""
import numpy as np
from PySide import QtGui

import freecad_aesthetic as fa
from ..fc.units import user_length
from ..objects.lac_fit import replace_with_fit, source_data
from .commands import tell, translate
from .lac_panel import ALPHA_RANGE, SLIDER_STEPS, _alpha_to_slider, _slider_to_alpha
from .tcubic_panel import TCubicTaskPanel, _add_ends, _quietly, _slider_rows

LCG_SAMPLES_PER_SPAN = 8
PLOT_HEIGHT = 380          # two plots stacked


def source_lcg(obj):
    """(x, y) of the source edge's LCG over the fitted range, or None (points, a circle)."""
    try:
        source, u_range = source_data(obj)
    except (ValueError, AttributeError):
        return None
    if not hasattr(source, "Curve"):
        return None
    samples = fa.analyze(source).sample(LCG_SAMPLES_PER_SPAN)
    keep = np.isfinite(samples["lcg_x"]) & np.isfinite(samples["lcg_y"])
    if u_range is not None:
        keep &= (samples["u"] >= u_range[0]) & (samples["u"] <= u_range[1])
    return (samples["lcg_x"][keep], samples["lcg_y"][keep]) if keep.sum() > 1 else None


def draw_fit(lcg_axes, deviation_axes, obj, source=None):
    """The source's LCG and the fit's with its line of slope alpha; the points' distances."""
    for axes in (lcg_axes, deviation_axes):
        axes.clear()
        axes.grid(True, lw=0.3)
    lcg_axes.set_xlabel("log ρ")
    lcg_axes.set_ylabel("log(ρ |ds/dρ|)")
    if source is not None:
        lcg_axes.plot(*source, ".", ms=2.5, color="#8a8a8a", label="source")
    if obj.Feasible and len(obj.Shape.Edges) == 1:
        samples = fa.analyze(obj.Shape.Edge1).sample(LCG_SAMPLES_PER_SPAN)
        x, y = samples["lcg_x"], samples["lcg_y"]
        keep = np.isfinite(x) & np.isfinite(y)
        if keep.sum() > 1 and np.ptp(x[keep]) > 0:
            x, y = x[keep], y[keep]
            lcg_axes.plot(x, y, "-", lw=1.2, color="#1f5fa8", label="fit")
            middle = len(x) // 2
            ends = np.array([x.min(), x.max()])
            lcg_axes.plot(ends, y[middle] + obj.Alpha * (ends - x[middle]), "--",
                          color="#e8281c", lw=1.0, label=f"slope α = {obj.Alpha:.3g}")
            # the view: the fit's log rho range with a margin (a noisy source's LCG runs far
            # off, to log rho ~ 40 next to a near-inflection), its y range and the middle of
            # the source's there (noise in dkappa/ds scatters the source's y)
            pad = max(1.0, 0.5 * np.ptp(x))
            lcg_axes.set_xlim(x.min() - pad, x.max() + pad)
            ys = [y.min(), y.max()]
            if source is not None:
                inside = (source[0] >= x.min() - pad) & (source[0] <= x.max() + pad)
                if inside.sum() > 2:
                    ys += list(np.percentile(source[1][inside], [10, 90]))
            pad = max(1.0, 0.2 * np.ptp(ys))
            lcg_axes.set_ylim(min(ys) - pad, max(ys) + pad)
        distances = np.asarray(obj.Distances)
        deviation_axes.plot(np.linspace(0, 1, len(distances)), distances, color="#e8a000",
                            lw=1.0)
        deviation_axes.set_title(f"max {user_length(obj.MaxDeviation.Value)}", fontsize=8)
    deviation_axes.set_xlabel("point (along the curve)")
    deviation_axes.set_ylabel("distance")
    if lcg_axes.lines:
        lcg_axes.legend(fontsize=7, loc="best")
    lcg_axes.set_title(f"LCG, α = {obj.Alpha:.3g}", fontsize=9)


class FitTaskPanel(TCubicTaskPanel):
    """Task panel editing one LACFit inside the document's open transaction."""

    def __init__(self, obj, source_text=""):       # widgets of its own: no super().__init__
        self.obj = obj
        self.document = obj.Document
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticFitPanel")
        self.form.setWindowTitle(translate("Aesthetic", "Fit LAC"))
        layout = QtGui.QVBoxLayout(self.form)
        _add_ends(layout, source_text)
        self.auto = QtGui.QCheckBox(translate("Aesthetic", "Automatic α (fitted)"))
        self.auto.setToolTip(translate("Aesthetic", "Fit α too; otherwise the fit keeps the α "
                                       "set below"))
        layout.addWidget(self.auto)
        grid = QtGui.QGridLayout()
        self.alpha_slider, self.alpha_box = _slider_rows(
            grid, 0, translate("Aesthetic", "α (LCG slope)"), ALPHA_RANGE, 3, SLIDER_STEPS)
        layout.addLayout(grid)
        self.deviation = QtGui.QLabel()
        self.deviation.setWordWrap(True)
        layout.addWidget(self.deviation)
        self.replace = QtGui.QPushButton(translate("Aesthetic", "Replace"))
        self.replace.setToolTip(translate(
            "Aesthetic", "Put the LAC in place of the source piece (between its ends, with "
            "its end tangents: G1 with its neighbours where that is possible) and close"))
        layout.addWidget(self.replace)
        self._add_lamp_plot_and_timer(layout)
        if self.figure is not None:
            self.figure.clear()
            self.axes = self.figure.subplots(2, 1)
            self.canvas.setMinimumHeight(PLOT_HEIGHT)
        self._source_lcg = source_lcg(obj)
        self.replacement = None
        self._show_object()
        self.auto.toggled.connect(lambda _: self._timer.start())
        self.alpha_slider.valueChanged.connect(
            lambda v: self._changed(self.alpha_box, _slider_to_alpha(v)))
        self.alpha_box.valueChanged.connect(
            lambda v: self._changed(self.alpha_slider, _alpha_to_slider(v)))
        self.replace.clicked.connect(self.replace_source)

    def _changed(self, partner, value):
        _quietly(partner, value)
        self._timer.start()

    def preview(self):
        self._timer.stop()
        self.obj.AutoAlpha = self.auto.isChecked()
        if not self.obj.AutoAlpha:
            self.obj.Alpha = self.alpha_box.value()
        self.document.recompute()
        self._show_object()

    def _show_object(self):
        obj = self.obj
        for widget, value in ((self.auto, obj.AutoAlpha), (self.alpha_box, obj.Alpha),
                              (self.alpha_slider, _alpha_to_slider(obj.Alpha))):
            _quietly(widget, value)
        for widget in (self.alpha_box, self.alpha_slider):
            widget.setEnabled(not obj.AutoAlpha)
        self.replace.setEnabled(bool(obj.Feasible))
        self._show_lamp(translate("Aesthetic", "<b>Fitted.</b> "),
                        translate("Aesthetic", "<b>No fit:</b> "))
        self.deviation.setText(translate("Aesthetic", "Deviation: max {}, RMS {} over {} "
                                         "points").format(user_length(obj.MaxDeviation.Value),
                                                          user_length(obj.RmsDeviation.Value),
                                                          obj.PointsUsed)
                               if obj.Feasible else "")
        if self.figure is not None:
            draw_fit(*self.axes, obj, self._source_lcg)
            self.canvas.draw_idle()

    def replace_source(self):
        """Commit the fit, replace the source (its own undo step), close the panel."""
        self._commit_and_replace(self._replace)

    def _replace(self):
        try:
            self.replacement = replace_with_fit(self.obj)
        except (ValueError, TypeError) as error:
            tell(translate("Aesthetic", "Fit LAC: nothing replaced: {}").format(error), True)
        else:
            replaced = self.replacement
            tell(translate("Aesthetic", "Fit LAC: {} replaced by {}: {}").format(
                self.obj.Source[0].Label, replaced.object.Label, replaced.message),
                warning=not replaced.g1_kept)
