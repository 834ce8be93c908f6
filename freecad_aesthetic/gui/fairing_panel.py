# SPDX-License-Identifier: LGPL-2.1-or-later
"""The fairing's task panel (Gui.Control.showDialog, not modal).

The source; the tolerance; Automatic extrema (the significant ones kept) or the number wanted;
which end conditions are kept; optionally the LCG slope each piece is pulled toward; a lamp
with the object's Status; the extrema before and after and the deviation; the curvature
against arc length of the source (grey) and of the faired curve.  The 3D view shows both
curvature combs (the view provider's).  A change previews once the user pauses; while the
fairing runs, the panel says which stage it is at and the window repaints (user input waits,
so nothing starts a second fairing meanwhile).  Replace puts the faired curve in place of the
source (objects.faired_curve.replace_with_faired: its own undo step, after the fairing's) and
closes the panel.  OK commits the transaction the command opened, Cancel aborts it.
"""
from PySide import QtCore, QtGui

from ..fc.units import user_length
from ..objects.faired_curve import replace_with_faired
from .commands import tell, translate
from .tcubic_panel import TCubicTaskPanel, _add_ends, _quietly

CURVATURE_SAMPLES_PER_SPAN = 16
TOLERANCE_RANGE = (1e-4, 1e4)     # mm (the spin box shows 4 decimals)
ALPHA_RANGE = (-10.0, 10.0)
MAX_EXTREMA = 999


def draw_curvatures(axes, result):
    """kappa(s) of the source (grey) and of the faired curve, the extrema marked."""
    axes.clear()
    axes.grid(True, lw=0.3)
    axes.set_xlabel("s")
    axes.set_ylabel("κ")
    if result is None:
        return
    for report, style, label in ((result.report_before, dict(color="#8a8a8a", lw=1.0),
                                  translate("Aesthetic", "source")),
                                 (result.report_after, dict(color="#1f5fa8", lw=1.4),
                                  translate("Aesthetic", "faired"))):
        samples = report.sample(CURVATURE_SAMPLES_PER_SPAN)
        axes.plot(samples["s"], samples["curvature"], label=label, **style)
        extrema = report.extrema
        if extrema:
            axes.plot([e.s for e in extrema], [e.curvature for e in extrema], "o", ms=3.5,
                      color=style["color"])
    axes.legend(fontsize=7, loc="best")
    axes.set_title(translate("Aesthetic", "curvature extrema {} → {}").format(
        result.extrema_before, result.extrema_after), fontsize=9)


class FairingTaskPanel(TCubicTaskPanel):
    """Task panel editing one FairedCurve inside the document's open transaction."""

    def __init__(self, obj, source_text=""):       # widgets of its own: no super().__init__
        self.obj = obj
        self.document = obj.Document
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticFairingPanel")
        self.form.setWindowTitle(translate("Aesthetic", "Fair curve"))
        layout = QtGui.QVBoxLayout(self.form)
        _add_ends(layout, source_text)
        grid = QtGui.QGridLayout()
        self.tolerance = QtGui.QDoubleSpinBox()
        self.tolerance.setDecimals(4)
        self.tolerance.setRange(*TOLERANCE_RANGE)
        self.tolerance.setSuffix(" mm")
        self.tolerance.setToolTip(translate("Aesthetic", "The largest distance the faired "
                                            "curve may have from the source"))
        grid.addWidget(QtGui.QLabel(translate("Aesthetic", "Tolerance")), 0, 0)
        grid.addWidget(self.tolerance, 0, 1)
        self.auto = QtGui.QCheckBox(translate("Aesthetic", "Automatic extrema"))
        self.auto.setToolTip(translate("Aesthetic", "Keep the significant curvature extrema "
                                       "(those the curve cannot lose within the tolerance) "
                                       "and remove the rest"))
        self.extrema = QtGui.QSpinBox()
        self.extrema.setRange(0, MAX_EXTREMA)
        self.extrema.setToolTip(translate("Aesthetic", "Interior curvature extrema wanted (0: "
                                          "monotone curvature)"))
        grid.addWidget(self.auto, 1, 0, 1, 2)
        grid.addWidget(QtGui.QLabel(translate("Aesthetic", "Extrema")), 2, 0)
        grid.addWidget(self.extrema, 2, 1)
        self.keep_ends = QtGui.QComboBox()
        self.keep_ends.addItems(["G2", "G1", "G0"])
        self.keep_ends.setToolTip(translate("Aesthetic", "What is kept of the source's ends "
                                            "exactly: G0 points, G1 and tangents, G2 and "
                                            "curvatures (the joins with its neighbours)"))
        grid.addWidget(QtGui.QLabel(translate("Aesthetic", "Keep ends")), 3, 0)
        grid.addWidget(self.keep_ends, 3, 1)
        self.use_alpha = QtGui.QCheckBox(translate("Aesthetic", "Pull toward α"))
        self.use_alpha.setToolTip(translate("Aesthetic", "Pull each monotone piece toward a "
                                            "log-aesthetic curve of this LCG slope"))
        self.alpha = QtGui.QDoubleSpinBox()
        self.alpha.setDecimals(3)
        self.alpha.setRange(*ALPHA_RANGE)
        self.alpha.setSingleStep(0.1)
        grid.addWidget(self.use_alpha, 4, 0, 1, 2)
        grid.addWidget(QtGui.QLabel("α"), 5, 0)
        grid.addWidget(self.alpha, 5, 1)
        grid.setColumnStretch(1, 1)
        layout.addLayout(grid)
        self.counts = QtGui.QLabel()
        self.counts.setWordWrap(True)
        layout.addWidget(self.counts)
        self.replace = QtGui.QPushButton(translate("Aesthetic", "Replace"))
        self.replace.setToolTip(translate(
            "Aesthetic", "Put the faired curve in place of the source edge (its ends kept as "
            "chosen, so the joins with its neighbours stay) and close"))
        layout.addWidget(self.replace)
        self._add_lamp_plot_and_timer(layout)
        self.replacement = None
        self._busy = False
        self._show_object()
        for signal in (self.tolerance.valueChanged, self.extrema.valueChanged,
                       self.alpha.valueChanged, self.auto.toggled, self.use_alpha.toggled,
                       self.keep_ends.currentIndexChanged):
            signal.connect(lambda *_: self._timer.start())
        self.replace.clicked.connect(self.replace_source)

    def preview(self):
        self._timer.stop()
        obj = self.obj
        obj.Tolerance = self.tolerance.value()
        obj.AutoExtrema = self.auto.isChecked()
        if not obj.AutoExtrema:
            obj.Extrema = self.extrema.value()
        obj.KeepEnds = self.keep_ends.currentText()
        obj.UseAlpha = self.use_alpha.isChecked()
        obj.Alpha = self.alpha.value()
        self._busy = True
        obj.Proxy.progress = self._progress
        try:
            self.document.recompute()
        finally:
            obj.Proxy.progress = None
            self._busy = False
        self._show_object()

    def _progress(self, text):
        """The fairing's stage in the panel; the window repaints, user input waits."""
        self.message.setText(text)
        QtGui.QApplication.processEvents(QtCore.QEventLoop.ExcludeUserInputEvents)

    def _show_object(self):
        obj = self.obj
        for widget, value in ((self.tolerance, obj.Tolerance.Value), (self.auto, obj.AutoExtrema),
                              (self.extrema, obj.Extrema), (self.use_alpha, obj.UseAlpha),
                              (self.alpha, obj.Alpha)):
            _quietly(widget, value)
        self.keep_ends.blockSignals(True)
        self.keep_ends.setCurrentIndex(max(0, self.keep_ends.findText(obj.KeepEnds)))
        self.keep_ends.blockSignals(False)
        self.extrema.setEnabled(not obj.AutoExtrema)
        self.alpha.setEnabled(obj.UseAlpha)
        self.replace.setEnabled(bool(obj.Feasible))
        self._show_lamp(translate("Aesthetic", "<b>Faired.</b> "),
                        translate("Aesthetic", "<b>Not faired:</b> "))
        if obj.Feasible:
            self.counts.setText(translate(
                "Aesthetic", "Curvature extrema: {} → {}; deviation {} (tolerance {})").format(
                obj.ExtremaBefore, obj.ExtremaAfter, user_length(obj.MaxDeviation.Value),
                user_length(obj.Tolerance.Value)))
        elif obj.SmallestTolerance.Value > 0:
            self.counts.setText(translate("Aesthetic", "A tolerance of {} would allow it")
                                .format(user_length(obj.SmallestTolerance.Value)))
        else:
            self.counts.setText("")
        if self.figure is not None:
            draw_curvatures(self.axes, getattr(obj.Proxy, "result", None) if obj.Feasible
                            else None)
            self.canvas.draw_idle()

    def replace_source(self):
        """Commit the fairing, replace the source (its own undo step), close the panel."""
        self._commit_and_replace(self._replace)

    def _replace(self):
        try:
            self.replacement = replace_with_faired(self.obj)
        except (ValueError, TypeError) as error:
            tell(translate("Aesthetic", "Fair curve: nothing replaced: {}").format(error), True)
        else:
            tell(translate("Aesthetic", "Fair curve: {} replaced by {} (ends kept {})").format(
                self.obj.Source[0].Label, self.replacement.Label, self.obj.KeepEnds))
