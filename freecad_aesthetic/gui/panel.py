# SPDX-License-Identifier: LGPL-2.1-or-later
"""The analysis panel: a dock widget (not modal) with the plots and the reports' summaries.

One panel per main window, found again by its object name and reused for each analysis.  It
docks at the bottom, plots side by side; moved to a side, it stacks them.  More than
PLOTTED_AT_ONCE edges are listed one line each: the plots and the full summaries are those of
the rows picked in the list (the first PLOTTED_AT_ONCE at first), since hundreds of curves in
one plot can't be read and would take seconds to draw.  A shown curve is an edge's report or a
chain's (`core.chain.ChainReport`: edges that meet end to end, plotted as one curve).  A click
in the curvature plot reads the curve there (`readout`); a read-out is marked in the plots.
"""
import math

import numpy as np
from matplotlib.figure import Figure
from PySide import QtCore, QtGui

import FreeCADGui

from .. import plots
from . import readout
from .commands import QT_TRANSLATE_NOOP, length_unit, report_text, translate

try:
    from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg, NavigationToolbar2QT
except ImportError:      # matplotlib < 3.5
    from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg, NavigationToolbar2QT

PANEL_NAME = "AestheticAnalysisPanel"
PANEL_HEIGHT = 430
TEXT_WIDTH = 380     # the summary's lines are long
PLOTTED_AT_ONCE = 8
PICK_DELAY_MS = 60   # a drag over the list's rows redraws once, when it pauses
SIDE_AREAS = (QtCore.Qt.LeftDockWidgetArea, QtCore.Qt.RightDockWidgetArea)
LEGEND = QT_TRANSLATE_NOOP("Aesthetic",
        "<b>Marks</b> (3D view and plots): black ● max |κ|, black ■ min |κ|, magenta ● "
        "inflection, magenta ■ curvature jump.<br><b>Colour</b>: hue from α (blue α → −∞, "
        "green, red α → +∞); light where |κ| increases, saturated where it decreases; grey "
        "where α is undefined (lines, arcs).")


class AnalysisPanel(QtGui.QDockWidget):
    def __init__(self, parent=None):
        super().__init__(translate("Aesthetic", "Curvature analysis"), parent)
        self.setObjectName(PANEL_NAME)
        self.reports = []      # all the analysed edges
        self.shown = []        # the plotted ones
        self.figure = Figure(figsize=(12, 3.5), constrained_layout=True)
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumSize(360, 220)
        plots_side = QtGui.QWidget()
        column = QtGui.QVBoxLayout(plots_side)
        column.setContentsMargins(0, 0, 0, 0)
        self.toolbar = NavigationToolbar2QT(self.canvas, plots_side)
        column.addWidget(self.toolbar)
        column.addWidget(self.canvas, 1)
        self.canvas.mpl_connect("button_press_event", self._clicked)
        self.axes = ()         # (curvature, LCG, alpha) of the last drawing
        self.unit = ("mm", 1.0)
        self._marks = []

        legend = QtGui.QLabel(translate("Aesthetic", LEGEND))
        legend.setWordWrap(True)
        self.edge_list = QtGui.QListWidget()
        self.edge_list.setObjectName("AestheticAnalysisEdges")
        self.edge_list.setSelectionMode(QtGui.QAbstractItemView.ExtendedSelection)
        self.edge_list.setToolTip(translate("Aesthetic", "Pick the edges to plot and to read in "
                                            "full below (Ctrl or Shift for several)"))
        self.edge_list.itemSelectionChanged.connect(lambda: self._pick_timer.start())
        self._pick_timer = QtCore.QTimer(self)
        self._pick_timer.setSingleShot(True)
        self._pick_timer.setInterval(PICK_DELAY_MS)
        self._pick_timer.timeout.connect(self.show_picked)
        self.summary = QtGui.QPlainTextEdit()
        self.summary.setReadOnly(True)
        self.summary.setLineWrapMode(QtGui.QPlainTextEdit.WidgetWidth)
        self.summary.setFont(QtGui.QFontDatabase.systemFont(QtGui.QFontDatabase.FixedFont))
        clear = QtGui.QPushButton(translate("Aesthetic", "Clear analysis"))
        clear.setToolTip(translate("Aesthetic",
                "Remove the painted curves and markers from the 3D view"))
        clear.clicked.connect(lambda: FreeCADGui.runCommand("Aesthetic_ClearAnalysis"))
        close = QtGui.QPushButton(translate("Aesthetic", "Close"))
        close.clicked.connect(self.close)
        buttons = QtGui.QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(clear)
        buttons.addWidget(close)
        text_side = QtGui.QWidget()
        text_side.setMinimumWidth(TEXT_WIDTH)
        column = QtGui.QVBoxLayout(text_side)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(legend)
        column.addWidget(self.edge_list, 1)
        column.addWidget(self.summary, 1)
        column.addLayout(buttons)

        self.splitter = QtGui.QSplitter(QtCore.Qt.Horizontal)
        self.splitter.addWidget(plots_side)
        self.splitter.addWidget(text_side)
        self.splitter.setStretchFactor(0, 3)
        self.splitter.setStretchFactor(1, 1)
        self.setWidget(self.splitter)
        self.dockLocationChanged.connect(self._follow_dock_area)
        self.canvas.mpl_connect("resize_event", self._follow_canvas_shape)
        self._drawn_side_by_side = None

    def show_reports(self, reports):
        self.reports = list(reports)
        listed = len(self.reports) > PLOTTED_AT_ONCE
        self.edge_list.blockSignals(True)
        self.edge_list.clear()
        if listed:
            unit = length_unit(self.reports)
            self.edge_list.addItems([r.digest(unit) for r in self.reports])
            for row in range(PLOTTED_AT_ONCE):
                self.edge_list.item(row).setSelected(True)
        self.edge_list.blockSignals(False)
        self.edge_list.setVisible(listed)
        self.show_picked()

    def show_picked(self):
        """Plot and detail the edges picked in the list (all of them when not listed)."""
        self._pick_timer.stop()
        if self.edge_list.isHidden():
            self.shown = list(self.reports)
        else:
            rows = sorted(self.edge_list.row(item) for item in self.edge_list.selectedItems())
            self.shown = [self.reports[row] for row in rows]
        self.summary.setPlainText(report_text(self.shown) if self.shown else
                                  translate("Aesthetic", "Pick edges in the list to plot them."))
        self.redraw()

    def redraw(self):
        self._marks = []
        if self.shown:
            self.unit = length_unit(self.shown)
            self.axes = plots.draw_analysis(self.figure, self.shown,   # layout: the canvas'
                                            *self.unit)
            self._drawn_side_by_side = plots.side_by_side(self.figure)
        else:
            self.figure.clear()
            self.axes = ()
        self.canvas.draw_idle()

    # -- the read-out at a point (gui/readout.py) ------------------------------------------
    def mark(self, found):
        """Mark a readout.Reading in the curvature and alpha plots, if its curve is shown."""
        for artist in self._marks:
            artist.remove()
        self._marks = []
        item = found.chain if found.chain is not None else found.report
        if not self.axes or not any(shown is item for shown in self.shown):
            self.canvas.draw_idle()
            return
        size = self.unit[1]
        s = (found.chain_s if found.chain is not None else found.s) / size
        kappa_axes, _, alpha_axes = self.axes
        style = dict(color=readout.MARK_COLOUR, zorder=8)
        self._marks += kappa_axes.plot([s], [found.curvature * size], marker="X",
                                       markersize=11, markeredgecolor="white", **style)
        for axes in (kappa_axes, alpha_axes):
            self._marks.append(axes.axvline(s, linewidth=0.9, linestyle="--", **style))
        if math.isfinite(found.alpha):
            self._marks += alpha_axes.plot([s], [found.alpha], marker="X", markersize=9,
                                           markeredgecolor="white", **style)
        self.canvas.draw_idle()

    def _clicked(self, event):
        """A click in the curvature plot (not zooming or panning) reads the plotted curve
        nearest to it at the clicked arc length."""
        if not self.axes or event.inaxes is not self.axes[0] or self.toolbar.mode:
            return
        size = self.unit[1]
        s = event.xdata * size
        near = [(abs(_curvature_at(item, s) * size - event.ydata), index)
                for index, item in enumerate(self.shown) if 0 <= s <= item.length]
        if near:
            item = self.shown[min(near)[1]]
            readout.show(readout.read_at_arc_length(item, s))

    def _follow_dock_area(self, area):
        side = area in SIDE_AREAS
        self.splitter.setOrientation(QtCore.Qt.Vertical if side else QtCore.Qt.Horizontal)

    def _follow_canvas_shape(self, event):
        if self._drawn_side_by_side not in (None, plots.side_by_side(self.figure)):
            self.redraw()


def _curvature_at(item, s):
    """Curvature of a plotted report or chain at arc length s."""
    if hasattr(item, "locate"):
        return float(item.curvature(np.array([s]))[0])
    return float(item.curvature(item.at_arc_length(np.array([s])))[0])


def find_panel():
    """The main window's analysis panel if it is open, else None."""
    panel = FreeCADGui.getMainWindow().findChild(QtGui.QDockWidget, PANEL_NAME)
    return panel if panel is not None and panel.isVisible() else None


def show_analysis(reports):
    """Show `reports` in the main window's panel, creating it on first use."""
    window = FreeCADGui.getMainWindow()
    panel = window.findChild(QtGui.QDockWidget, PANEL_NAME)
    if panel is None:
        panel = AnalysisPanel(window)
        window.addDockWidget(QtCore.Qt.BottomDockWidgetArea, panel)
        window.resizeDocks([panel], [PANEL_HEIGHT], QtCore.Qt.Vertical)
    panel.show()
    panel.raise_()
    QtGui.QApplication.processEvents()     # lay the dock out: the plots follow its shape
    panel.show_reports(reports)
    return panel
