# SPDX-License-Identifier: LGPL-2.1-or-later
"""The base of the view providers whose objects are edited in a task panel, and of those
panels' undo step."""
import functools

import FreeCADGui
from PySide import QtCore, QtGui

from ..objects.base import recompute_alone

BADGE_COLOUR = "#e8a000"      # FreeCAD's warning amber: an ordinary problem, not a fault


class PanelViewProvider:
    """Double-click opens the task panel (FreeCAD's edit mode 0), closing the panel ends the
    edit; other edit modes (Transform, ...) stay FreeCAD's.  The tree icon (ICON, a path) gets a
    warning badge while the object reports a problem (`FeatureProxy.has_problem`: its Status
    says which).  Subclasses set TITLE (the object's kind, for messages), define panel(obj)
    (its task panel) and set self.Object in attach.  No state to save: dumps/loads (FreeCAD
    0.21, 1.x) and __getstate__/__setstate__ (0.20) return and take None."""
    ICON = ""
    TITLE = ""

    def getIcon(self):
        return problem_icon(self.ICON) if self._has_problem() else self.ICON

    def updateData(self, obj, prop):
        if prop in ("Status", "Feasible"):
            obj.ViewObject.signalChangeIcon()

    def _has_problem(self):
        obj = getattr(self, "Object", None)
        has_problem = getattr(getattr(obj, "Proxy", None), "has_problem", None)
        return bool(has_problem and has_problem(obj))

    def open_panel(self, vobj):
        if not self.can_open_panel():
            return False
        FreeCADGui.Control.showDialog(self.panel(vobj.Object))
        return True

    def can_open_panel(self):
        """False, with a message, while another task panel is open."""
        if not FreeCADGui.Control.activeDialog():
            return True
        from .commands import tell, translate
        tell(translate("Aesthetic", "{}: close the open task panel first.").format(
            translate("Aesthetic", self.TITLE)), warning=True)
        return False

    def doubleClicked(self, vobj):
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True

    def setEdit(self, vobj, mode=0):
        return self.open_panel(vobj) if mode == 0 else None

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        FreeCADGui.Control.closeDialog()
        return True

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


class OwnDisplayMode:
    """For a view provider that draws its object in a Coin node of its own (`unlit_root`),
    shown as display mode DISPLAY_MODE (Part's modes would draw the Shape itself)."""
    DISPLAY_MODE = ""

    def getDisplayModes(self, vobj):
        return [self.DISPLAY_MODE]

    def getDefaultDisplayMode(self):
        return self.DISPLAY_MODE

    def setDisplayMode(self, mode):
        return mode

    @staticmethod
    def unlit_root(name):
        """The root separator of the drawing: its colours exact, not shaded."""
        from pivy import coin
        root = coin.SoSeparator()
        root.setName(name)
        light = coin.SoLightModel()
        light.model = coin.SoLightModel.BASE_COLOR
        root.addChild(light)
        return root


class ObjectTaskPanel:
    """The undo step of a task panel that edits one object live (the comb's, the continuity
    check's): opened_transaction: the caller opened the document's transaction (the command
    that made the object); otherwise the panel opens one, named EDIT_TITLE.  OK keeps the
    changes in it; Cancel removes an object just made, or puts back the SETTINGS (property
    names) it had.  Subclasses may extend finish (before OK: pending edits) and stop (before
    either: timers, observers)."""
    EDIT_TITLE = ""
    SETTINGS = ()

    def __init__(self, obj, opened_transaction=False):
        self.obj = obj
        self.document = obj.Document
        self.created = opened_transaction
        if not opened_transaction:
            self.document.openTransaction(self.EDIT_TITLE)
        self.saved = {name: getattr(obj, name) for name in self.SETTINGS}

    def getStandardButtons(self):
        return QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel   # no int(): PySide6

    def finish(self):
        """The last edits before OK."""

    def stop(self):
        """Before the panel closes either way."""

    def accept(self):
        self.finish()
        self.stop()
        recompute_alone(self.obj)      # what the live edits left out, in the same undo step
        self.document.commitTransaction()
        self._close()
        return True

    def reject(self):
        self.stop()
        if self.created:      # Cancel of a creation leaves nothing (Draft's, PartDesign's way)
            self.document.abortTransaction()
            FreeCADGui.Control.closeDialog()
            return True
        for name, value in self.saved.items():
            if getattr(self.obj, name) != value:
                setattr(self.obj, name, value)
        recompute_alone(self.obj)
        self.document.abortTransaction()
        self._close()
        return True

    def _close(self):
        close_task_panel(self.document)
        self.document.recompute()


def close_task_panel(document):
    """Close the task dialog and leave edit mode if a double click opened it (unsetEdit)."""
    FreeCADGui.Control.closeDialog()
    gui_document = FreeCADGui.getDocument(document.Name)
    if gui_document is not None and gui_document.getInEdit() is not None:
        gui_document.resetEdit()


@functools.lru_cache(maxsize=None)
def problem_icon(path):
    """The icon at path with a warning badge (an amber disc with "!") in its lower right."""
    pixmap = QtGui.QIcon(path).pixmap(64, 64)
    painter = QtGui.QPainter(pixmap)
    painter.setRenderHint(QtGui.QPainter.Antialiasing)
    painter.setPen(QtGui.QPen(QtGui.QColor("white"), 3))
    painter.setBrush(QtGui.QColor(BADGE_COLOUR))
    badge = QtCore.QRect(30, 30, 32, 32)
    painter.drawEllipse(badge)
    font = painter.font()
    font.setBold(True)
    font.setPixelSize(26)
    painter.setFont(font)
    painter.drawText(badge, QtCore.Qt.AlignCenter, "!")
    painter.end()
    return QtGui.QIcon(pixmap)
