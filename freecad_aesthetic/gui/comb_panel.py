# SPDX-License-Identifier: LGPL-2.1-or-later
"""The curvature comb's task panel (Gui.Control.showDialog, not modal).

Every change sets the comb's property and recomputes it at once, live (`live_edit`: the view
provider draws the comb's arrays; the Shape with its OCC edges waits).  OK builds the Shape
and keeps the changes; Cancel puts back the settings the comb had when the panel opened, or
removes the comb the command has just made.
The panel closes the document's transaction: opened by the command (the comb and the panel's
changes are one undo step) or by the panel itself when it edits an existing comb.
"""
import math

from PySide import QtCore, QtGui

import FreeCADGui

from ..fc.units import user_length_unit
from .commands import QT_TRANSLATE_NOOP, translate
from .panel_viewprovider import ObjectTaskPanel
from ..objects.comb import COLOURINGS, DENSITY_MODES, MODES, SETTINGS, live_edit

SETTING_NAMES = [name for _, name, _, _, _ in SETTINGS if name != "Sources"]
SLIDER_STEPS = 1000        # the scale slider spans SLIDER_DECADES around the scale it starts
SLIDER_DECADES = 1.0       # from: 10x shorter to 10x longer teeth
SCALE_DECIMALS = 6
SLIDER_DELAY_MS = 40       # a dragged slider recomputes once per pause, not per pixel
LEGEND = QT_TRANSLATE_NOOP("Aesthetic",
        "<b>Colour</b>: hue from α (blue α → −∞, green, red α → +∞); light where |κ| "
        "increases, saturated where it decreases; grey where undefined.<br><b>Marks</b>: "
        "black ● max |κ|, black ■ min |κ|, magenta ● inflection.")


class CombTaskPanel(ObjectTaskPanel):
    """Edits one CurvatureComb live (its undo step: `ObjectTaskPanel`)."""
    EDIT_TITLE, SETTINGS = "Edit curvature comb", SETTING_NAMES

    def __init__(self, obj, opened_transaction=False):
        super().__init__(obj, opened_transaction)
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticCombPanel")
        self.form.setWindowTitle(translate("Aesthetic", "Curvature comb"))
        grid = QtGui.QGridLayout(self.form)

        self.auto = QtGui.QCheckBox(translate("Aesthetic", "Auto scale"))
        self.auto.setToolTip(translate("Aesthetic",
                "The tallest tooth is a fifth of the edges' size"))
        self.scale = QtGui.QDoubleSpinBox()
        self.scale.setDecimals(SCALE_DECIMALS)
        self.scale.setRange(0.0, 1e9)
        self.scale.setToolTip(translate("Aesthetic",
                "Tooth length per unit of the mode's quantity"))
        self.slider = QtGui.QSlider(QtCore.Qt.Horizontal)
        self.slider.setRange(-SLIDER_STEPS, SLIDER_STEPS)
        self.slider.setToolTip(translate("Aesthetic", "Teeth up to 10x shorter or longer"))
        self.mode = _combo(MODES)
        self.flip = QtGui.QCheckBox(translate("Aesthetic", "Flip side"))
        self.flip.setToolTip(translate("Aesthetic",
                "Teeth towards the centre of curvature (the concave side)"))
        self.density = _combo(DENSITY_MODES)
        self.per_span = QtGui.QSpinBox()
        self.per_span.setRange(*_constraint_range("TeethPerSpan"))
        # In the unit FreeCAD's unit schema shows the comb in (ToothSpacing stays in mm), to
        # 1e-4 mm whatever the unit (a comb shown in metres needs 7 decimals).
        self.spacing_unit = user_length_unit(obj.Shape.BoundBox.DiagonalLength
                                             if not obj.Shape.isNull() else 1.0)
        unit_size = self.spacing_unit[1]
        self.spacing = QtGui.QDoubleSpinBox()
        self.spacing.setDecimals(4 + max(0, math.ceil(math.log10(unit_size))))
        self.spacing.setRange(1e-4 / unit_size, 1e6 / unit_size)
        self.spacing.setSuffix(f" {self.spacing_unit[0]}")
        self.refine = QtGui.QCheckBox(translate("Aesthetic", "Refine"))
        self.refine.setToolTip(translate("Aesthetic",
                "More teeth where the curvature changes fast"))
        self.envelope = QtGui.QCheckBox(translate("Aesthetic", "Envelope"))
        self.envelope.setToolTip(translate("Aesthetic", "The curve through the tooth tips"))
        self.markers = QtGui.QCheckBox(translate("Aesthetic", "Markers"))
        self.markers.setToolTip(translate("Aesthetic",
                "Marks at the curvature extrema and inflections"))
        self.colouring = _combo(COLOURINGS)
        # Two columns, label and widget (None: the widget across both), to fit the narrow
        # task view of FreeCAD 0.20's Combo View.
        rows = ((QT_TRANSLATE_NOOP("Aesthetic", "Scale"), self.scale), (None, self.auto),
                (None, self.slider), (QT_TRANSLATE_NOOP("Aesthetic", "Mode"), self.mode),
                (None, self.flip), (QT_TRANSLATE_NOOP("Aesthetic", "Density"), self.density),
                (QT_TRANSLATE_NOOP("Aesthetic", "Per span"), self.per_span),
                (QT_TRANSLATE_NOOP("Aesthetic", "Spacing"), self.spacing), (None, self.refine),
                (None, self.envelope), (None, self.markers),
                (QT_TRANSLATE_NOOP("Aesthetic", "Colouring"), self.colouring))
        for row, (text, widget) in enumerate(rows):
            if text:
                grid.addWidget(QtGui.QLabel(translate("Aesthetic", text)), row, 0)
                grid.addWidget(widget, row, 1)
            else:
                grid.addWidget(widget, row, 0, 1, 2)
        legend = QtGui.QLabel(translate("Aesthetic", LEGEND))
        legend.setWordWrap(True)
        grid.addWidget(legend, len(rows), 0, 1, 2)
        self._show_settings()
        self.slider_origin = obj.Scale

        self.auto.toggled.connect(self._auto_changed)
        self.scale.valueChanged.connect(self._scale_typed)
        self.slider.valueChanged.connect(self._slider_moved)
        self._pending_scale = None
        self._slider_timer = QtCore.QTimer(self.form)
        self._slider_timer.setSingleShot(True)
        self._slider_timer.setInterval(SLIDER_DELAY_MS)
        self._slider_timer.timeout.connect(self._apply_pending_scale)
        self.mode.currentTextChanged.connect(self._mode_changed)
        self.flip.toggled.connect(
            lambda on: self._apply("Side", "Concave" if on else "Convex"))
        self.density.currentTextChanged.connect(self._density_changed)
        self.per_span.valueChanged.connect(lambda n: self._apply("TeethPerSpan", n))
        self.spacing.valueChanged.connect(
            lambda x: self._apply("ToothSpacing", x * self.spacing_unit[1]))
        for name, box in (("Refine", self.refine), ("Envelope", self.envelope),
                          ("Markers", self.markers)):
            box.toggled.connect(lambda on, name=name: self._apply(name, on))
        self.colouring.currentTextChanged.connect(lambda text: self._apply("Colouring", text))

    # -- the widgets show the object ---------------------------------------------------------
    def _show_settings(self):
        obj = self.obj
        widgets = (self.auto, self.scale, self.slider, self.mode, self.flip, self.density,
                   self.per_span, self.spacing, self.refine, self.envelope, self.markers,
                   self.colouring)
        for widget in widgets:
            widget.blockSignals(True)
        self.auto.setChecked(obj.AutoScale)
        self.scale.setValue(obj.Scale)
        self.slider.setValue(0)
        self.mode.setCurrentText(obj.Mode)
        self.flip.setChecked(obj.Side == "Concave")
        self.density.setCurrentText(obj.DensityMode)
        self.per_span.setValue(obj.TeethPerSpan)
        self.spacing.setValue(obj.ToothSpacing.Value / self.spacing_unit[1])
        self.refine.setChecked(obj.Refine)
        self.envelope.setChecked(obj.Envelope)
        self.markers.setChecked(obj.Markers)
        self.colouring.setCurrentText(obj.Colouring)
        for widget in widgets:
            widget.blockSignals(False)
        self._enable_density()

    def _enable_density(self):
        per_span = self.obj.DensityMode == "Per span"
        self.per_span.setEnabled(per_span)
        self.spacing.setEnabled(not per_span)

    # -- the object follows the widgets -----------------------------------------------------
    def _apply(self, name, value):
        setattr(self.obj, name, value)
        with live_edit(self.obj):
            self.obj.recompute()
        if self.obj.ViewObject is not None:
            self.obj.ViewObject.Proxy.redraw()
        FreeCADGui.updateGui()

    def _auto_changed(self, on):
        self._apply("AutoScale", on)
        self._show_scale()

    def _mode_changed(self, text):
        self._apply("Mode", text)
        self._show_scale()        # re-derived for the new mode (`objects.comb.build`)

    def _show_scale(self):
        self.scale.blockSignals(True)
        self.scale.setValue(self.obj.Scale)
        self.scale.blockSignals(False)
        self._restart_slider()

    def _manual_scale(self, value):
        if self.obj.AutoScale:
            self.auto.blockSignals(True)
            self.auto.setChecked(False)
            self.auto.blockSignals(False)
            self.obj.AutoScale = False
        self._apply("Scale", value)

    def _scale_typed(self, value):
        self._manual_scale(value)
        self._restart_slider()

    def _slider_moved(self, position):
        """The spin box follows at once; the comb once the slider pauses."""
        self._pending_scale = self.slider_origin * 10 ** (SLIDER_DECADES * position
                                                          / SLIDER_STEPS)
        self.scale.blockSignals(True)
        self.scale.setValue(self._pending_scale)
        self.scale.blockSignals(False)
        self._slider_timer.start()

    def _apply_pending_scale(self):
        self._slider_timer.stop()
        if self._pending_scale is not None:
            value, self._pending_scale = self._pending_scale, None
            self._manual_scale(value)

    def _restart_slider(self):
        """The slider starts again from the current scale, at its middle."""
        self.slider_origin = self.obj.Scale
        self.slider.blockSignals(True)
        self.slider.setValue(0)
        self.slider.blockSignals(False)

    def _density_changed(self, text):
        self._apply("DensityMode", text)
        self._enable_density()

    # -- the task dialog's buttons (`ObjectTaskPanel`) ---------------------------------------
    def finish(self):
        self._apply_pending_scale()

    def stop(self):
        self._slider_timer.stop()


def _combo(options):
    combo = QtGui.QComboBox()
    combo.addItems(list(options))
    return combo


def _constraint_range(name):
    """(minimum, maximum) of an IntegerConstraint property, from SETTINGS' default."""
    for _, setting, _, _, default in SETTINGS:
        if setting == name:
            return default[1], default[2]
    raise KeyError(name)
