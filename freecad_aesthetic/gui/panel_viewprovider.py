"""The base of the view providers whose objects are edited in a task panel."""
import FreeCADGui


class PanelViewProvider:
    """Double-click opens the task panel (FreeCAD's edit mode 0), closing the panel ends the
    edit; other edit modes (Transform, ...) stay FreeCAD's.  Subclasses define
    open_panel(vobj) -> bool.  No state to save: dumps/loads (FreeCAD 0.21, 1.x) and
    __getstate__/__setstate__ (0.20) return and take None."""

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
