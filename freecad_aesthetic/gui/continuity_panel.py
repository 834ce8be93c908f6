# SPDX-License-Identifier: LGPL-2.1-or-later
"""The continuity check's task panel (Gui.Control.showDialog, not modal): the joins in a
table, the tolerances editable live.

A row picked in the table selects its join in the 3D view (the check's VertexN, ringed by
the view provider); a join picked in the 3D view picks its row.  A tolerance changed sets the
check's property and recomputes it at once.  OK keeps the changes; Cancel puts back the
tolerances the check had, or removes the check the command has just made.  The panel closes
the document's transaction: opened by the command (the check and the panel's changes are one
undo step) or by the panel itself when it edits an existing check.
"""
import math

from PySide import QtCore, QtGui

import FreeCADGui

from ..core.colours import CONTINUITY_COLOURS
from ..core.joins import ROUNDING
from ..objects.base import recompute_alone
from .commands import QT_TRANSLATE_NOOP, translate
from .panel_viewprovider import ObjectTaskPanel
from .continuity_viewprovider import CLASS_LABELS

# (property, label, unit suffix, decimals, minimum, maximum, step)
TOLERANCE_BOXES = (
    ("PositionTolerance", QT_TRANSLATE_NOOP("Aesthetic", "Position"), " mm", 6, 1e-6, 100.0,
     1e-3),
    ("AngleTolerance", QT_TRANSLATE_NOOP("Aesthetic", "Angle"), " °", 4, 1e-4, 90.0, 1e-2),
    ("CurvatureTolerance", QT_TRANSLATE_NOOP("Aesthetic", "Curvature jump"), " %", 3, 1e-3,
     100.0, 0.1),
    ("SlopeTolerance", QT_TRANSLATE_NOOP("Aesthetic", "dκ/ds jump"), " %", 3, 1e-3, 100.0, 1.0),
)
COLUMNS = (QT_TRANSLATE_NOOP("Aesthetic", "Join"), QT_TRANSLATE_NOOP("Aesthetic", "Class"),
           QT_TRANSLATE_NOOP("Aesthetic", "Gap (mm)"), QT_TRANSLATE_NOOP("Aesthetic", "Angle (°)"),
           QT_TRANSLATE_NOOP("Aesthetic", "Δκ (%)"), QT_TRANSLATE_NOOP("Aesthetic", "Δκ′ (%)"))
LEGEND = (("none", QT_TRANSLATE_NOOP("Aesthetic", "gap")),
          ("G0", QT_TRANSLATE_NOOP("Aesthetic", "G0 corner")),
          ("G1", QT_TRANSLATE_NOOP("Aesthetic", "G1 tangent")),
          ("G2", QT_TRANSLATE_NOOP("Aesthetic", "G2 curvature")),
          ("G3", QT_TRANSLATE_NOOP("Aesthetic", "G3 curvature rate")),
          ("junction", QT_TRANSLATE_NOOP("Aesthetic", "junction of 3+ edges")))



class ContinuityTaskPanel(ObjectTaskPanel):
    """Shows and edits one ContinuityCheck (its undo step: `ObjectTaskPanel`)."""
    EDIT_TITLE = "Edit continuity check"
    SETTINGS = tuple(name for name, *_ in TOLERANCE_BOXES)

    def __init__(self, obj, opened_transaction=False):
        super().__init__(obj, opened_transaction)
        self.form = QtGui.QWidget()
        self.form.setObjectName("AestheticContinuityPanel")
        self.form.setWindowTitle(translate("Aesthetic", "Continuity check"))
        column = QtGui.QVBoxLayout(self.form)

        legend = QtGui.QLabel(legend_html())
        legend.setWordWrap(True)
        column.addWidget(legend)
        grid = QtGui.QGridLayout()
        self.boxes = {}
        for row, (name, label, suffix, decimals, low, high, step) in enumerate(TOLERANCE_BOXES):
            box = QtGui.QDoubleSpinBox()
            box.setDecimals(decimals)
            box.setRange(low, high)
            box.setSingleStep(step)
            box.setSuffix(suffix)
            box.setValue(_value(getattr(obj, name)))
            box.setToolTip(obj.getDocumentationOfProperty(name))
            box.valueChanged.connect(lambda value, name=name: self._apply(name, value))
            grid.addWidget(QtGui.QLabel(translate("Aesthetic", label)), row, 0)
            grid.addWidget(box, row, 1)
            self.boxes[name] = box
        column.addLayout(grid)
        self.labels = QtGui.QCheckBox(translate("Aesthetic", "Class labels in the 3D view"))
        vobj = obj.ViewObject
        self.labels.setChecked(bool(getattr(vobj, "Labels", True)))
        self.labels.setEnabled(vobj is not None and "Labels" in vobj.PropertiesList)
        self.labels.toggled.connect(self._labels_toggled)
        column.addWidget(self.labels)
        self.summary = QtGui.QLabel()
        self.summary.setWordWrap(True)
        column.addWidget(self.summary)
        self.table = QtGui.QTableWidget(0, len(COLUMNS))
        self.table.setObjectName("AestheticJoins")
        self.table.setHorizontalHeaderLabels([translate("Aesthetic", c) for c in COLUMNS])
        self.table.setEditTriggers(QtGui.QAbstractItemView.NoEditTriggers)
        self.table.setSelectionBehavior(QtGui.QAbstractItemView.SelectRows)
        self.table.setSelectionMode(QtGui.QAbstractItemView.ExtendedSelection)
        self.table.verticalHeader().setVisible(False)
        self.table.setToolTip(translate("Aesthetic", "Pick a join to select it in the 3D view"))
        self.table.setMinimumHeight(220)
        self.table.itemSelectionChanged.connect(self._rows_picked)
        column.addWidget(self.table, 1)
        self._syncing = False
        self._show_joins()
        FreeCADGui.Selection.addObserver(self)

    # -- the table shows the object ----------------------------------------------------------
    def _show_joins(self):
        obj = self.obj
        classes = list(obj.JoinClasses)
        columns = (list(obj.JoinEdges), classes, *(list(getattr(obj, name)) for name in
                   ("JoinGaps", "JoinAngles", "JoinCurvatureJumps", "JoinSlopeJumps")))
        scale = max([1.0] + [abs(x) for p in obj.JoinPoints for x in p])
        floors = {2: ROUNDING * scale, 3: math.degrees(ROUNDING)}     # as Join's own text
        self._syncing = True
        self.table.setRowCount(len(classes))
        for row, values in enumerate(zip(*columns)):
            junction = values[1] == "junction"
            for col, value in enumerate(values):
                text = (value if col < 2 else "" if junction and col > 2
                        else "0" if value < floors.get(col, 0) else f"{value:.3g}")
                item = QtGui.QTableWidgetItem(text)
                if col >= 2:
                    item.setTextAlignment(QtCore.Qt.AlignRight | QtCore.Qt.AlignVCenter)
                if col == 1:
                    item.setBackground(QtGui.QColor.fromRgbF(*CONTINUITY_COLOURS[value]))
                    item.setForeground(QtGui.QColor("white" if value in ("none", "G3",
                                                                         "junction")
                                                    else "black"))
                self.table.setItem(row, col, item)
        self.table.resizeColumnsToContents()
        self._syncing = False
        self._select_rows(self._selected_joins())
        if obj.Status:
            self.summary.setText(translate("Aesthetic", "No joins: {}").format(obj.Status))
        else:
            self.summary.setText(summary_text(classes))

    def _selected_joins(self):
        proxy = getattr(self.obj.ViewObject, "Proxy", None)
        return proxy.selected_joins() if hasattr(proxy, "selected_joins") else []

    def _select_rows(self, rows):
        self._syncing = True
        self.table.clearSelection()
        mode = QtCore.QItemSelectionModel.Select | QtCore.QItemSelectionModel.Rows
        model = self.table.selectionModel()
        for row in rows:
            model.select(self.table.model().index(row, 0), mode)
        if rows:
            self.table.scrollTo(self.table.model().index(rows[0], 0))
        self._syncing = False

    # -- the 3D view and the table follow each other ------------------------------------------
    def _rows_picked(self):
        if self._syncing:
            return
        rows = sorted({index.row() for index in self.table.selectionModel().selectedRows()})
        self._syncing = True
        FreeCADGui.Selection.clearSelection()
        for row in rows:
            FreeCADGui.Selection.addSelection(self.document.Name, self.obj.Name,
                                              f"Vertex{row + 1}")
        self._syncing = False

    def _selection_changed(self, *args):
        if not self._syncing:
            self._select_rows(self._selected_joins())

    addSelection = removeSelection = setSelection = clearSelection = _selection_changed

    # -- the object follows the widgets -------------------------------------------------------
    def _apply(self, name, value):
        setattr(self.obj, name, value)
        recompute_alone(self.obj)
        self._show_joins()

    def _labels_toggled(self, on):
        vobj = self.obj.ViewObject
        if vobj is not None and "Labels" in vobj.PropertiesList:
            vobj.Labels = on

    def stop(self):      # (`ObjectTaskPanel`: OK and Cancel)
        FreeCADGui.Selection.removeObserver(self)


def _value(quantity):
    """A property's number (a Length or Angle quantity's Value, in mm or degrees)."""
    return float(getattr(quantity, "Value", quantity))


def _hex(rgb):
    return "#" + "".join(f"{round(255 * c):02x}" for c in rgb)


def legend_html():
    """The classes' colours and meanings, worst to best."""
    entries = [f'<span style="color:{_hex(CONTINUITY_COLOURS[c])}">●</span>&nbsp;'
               + translate("Aesthetic", text) for c, text in LEGEND]
    return "<b>" + translate("Aesthetic", "Joins") + "</b>: " + ", ".join(entries)


def summary_text(classes):
    """'7 joins: 1 gap, 6 G2' (the worst first)."""
    counts = [(c, classes.count(c)) for c, _ in LEGEND if c in classes]
    if not classes:
        return translate("Aesthetic", "No joins: the edges do not meet.")
    text = (translate("Aesthetic", "1 join: {}") if len(classes) == 1
            else translate("Aesthetic", "{} joins: {}").format(len(classes), "{}"))
    return text.format(", ".join(f"{n} {CLASS_LABELS.get(c, c)}" for c, n in counts))
