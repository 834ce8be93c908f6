# SPDX-License-Identifier: LGPL-2.1-or-later
"""What the workbench's FeaturePython proxies share, as Draft's draftobjects/base.py does for
Draft: properties declared in tables, the upgrade of files saved by an older version, and state
saving for every FreeCAD version, and the undo step of a make_* function.  Headless: nothing
here imports the GUI."""
from contextlib import contextmanager

import FreeCAD

PROXY_VERSION = 1
READ_ONLY_OUTPUT = 1 | 8    # App::Prop_ReadOnly | App::Prop_Output: the object writes them
PROGRESS_MIN_STEPS = 20     # less work shows no progress bar


def QT_TRANSLATE_NOOP(context, text):
    """Marks tool tips for translation (lupdate) without importing Qt."""
    return text


class FeatureProxy:
    """Base of a Part::FeaturePython proxy.

    Subclasses set TYPE, SETTINGS ((type, name, group, tool tip, default) rows) and RESULTS
    ((type, name, group, tool tip) rows, read-only outputs), RENAMED ((old name, new name)
    rows: a file saved with the old property gets the new one with its value), and may
    override set_editor_modes."""
    TYPE = ""
    SETTINGS = ()
    RESULTS = ()
    RENAMED = ()

    def __init__(self, obj):
        obj.Proxy = self
        self.Type = self.TYPE
        self.ensure_properties(obj)

    def ensure_properties(self, obj):
        """Add the properties obj lacks (a new one, or one saved by an older version) with
        their defaults, and bring enumerations up to date keeping their value."""
        present = obj.PropertiesList
        for kind, name, group, tip, default in self.SETTINGS:
            enumeration = kind == "App::PropertyEnumeration"
            if name not in present:
                obj.addProperty(kind, name, group, QT_TRANSLATE_NOOP("App::Property", tip))
                if default is not None:
                    setattr(obj, name, list(default) if enumeration else default)
            elif enumeration and list(obj.getEnumerationsOfProperty(name)) != list(default):
                value = getattr(obj, name)
                setattr(obj, name, list(default))
                setattr(obj, name, value if value in default else default[0])
        for kind, name, group, tip in self.RESULTS:
            if name not in present:
                obj.addProperty(kind, name, group, QT_TRANSLATE_NOOP("App::Property", tip),
                                READ_ONLY_OUTPUT)
        for old, new in self.RENAMED:
            if old in present:
                setattr(obj, new, getattr(obj, old))
                obj.removeProperty(old)
        self.set_editor_modes(obj)

    def set_editor_modes(self, obj):
        """Make the properties that another one writes read-only in the editor."""

    # -- ordinary failures -----------------------------------------------------------------
    def has_problem(self, obj):
        """Whether obj's last recompute ended in an ordinary failure (`report_problem`)."""
        return False

    def report_problem(self, obj, what, problem):
        """An ordinary failure (data no result fits, a deleted or broken source): the reason in
        obj.Status and one Console warning while the reason stays the same, and no exception.
        execute raising would make FreeCAD print a traceback and "Recompute failed!" and pop
        the Report view up at every preview step for what is the user's data, not a fault;
        the tree shows the state instead (the view provider's icon gets a warning badge)."""
        obj.Status = problem
        message = f"{what} {obj.Label}: {problem}"
        if getattr(self, "_warned", None) != message:
            FreeCAD.Console.PrintWarning(message + "\n")
            self._warned = message

    def problem_solved(self):
        """The next failure warns again, even with the same reason."""
        self._warned = None

    @staticmethod
    def read_only_while(obj, rules):
        """rules: ((switch, (names...)), ...): the named properties are read-only in the
        editor while the switch property is set (a link, a flag).  Properties not there yet
        are passed over: a file being restored adds them one by one, in its own order."""
        present = set(obj.PropertiesList)
        for switch, names in rules:
            if switch in present:
                for name in names:
                    if name in present:
                        obj.setEditorMode(name, 1 if getattr(obj, switch) else 0)

    def onDocumentRestored(self, obj):
        self.ensure_properties(obj)

    # FreeCAD 0.20 saves a proxy with __getstate__/__setstate__, 0.21 and 1.x dumps/loads.
    def dumps(self):
        return {"Type": self.Type, "Version": PROXY_VERSION}

    def loads(self, state):
        self.Type = (state or {}).get("Type", self.TYPE)

    __getstate__ = dumps
    __setstate__ = loads


def recompute_alone(obj):
    """obj.recompute(), then marked up to date: FreeCAD's obj.recompute() leaves the object
    touched (a document recompute does not), so the next document recompute would compute it
    all again."""
    obj.recompute()
    obj.purgeTouched()


@contextmanager
def progress(title, steps):
    """step() for work of `steps` steps, shown in FreeCAD's progress bar (which also keeps the
    window repainting) when there are PROGRESS_MIN_STEPS or more.  FreeCAD shows only the
    outermost bar: none inside Document.recompute or a recursive obj.recompute(True)."""
    if steps < PROGRESS_MIN_STEPS:
        yield lambda: None
        return
    indicator = FreeCAD.Base.ProgressIndicator()
    indicator.start(title, steps)
    try:
        yield indicator.next
    finally:
        indicator.stop()


@contextmanager
def transaction(document, name):
    """One undo step for a make_* call on `document`: a transaction named `name`, opened when
    undo is on and none is open (a GUI command opens its own, which is left alone), committed
    on success and aborted on an exception.  Whatever the call added is removed on an
    exception, also with undo off (headless documents), so a failed call leaves no half-made
    object (FreeCAD 0.20 crashes on a dangling link after an undo)."""
    before = {obj.Name for obj in document.Objects}
    # Without undo (UndoMode 0) there is no step to make, and FreeCAD 0.20 would keep the
    # transaction active application-wide after the commit.
    opened = document.UndoMode and not (document.HasPendingTransaction
                                        or FreeCAD.getActiveTransaction())
    if opened:
        document.openTransaction(name)
    try:
        yield
    except BaseException:
        if opened:
            document.abortTransaction()
        for obj in document.Objects:
            if obj.Name not in before:
                document.removeObject(obj.Name)
        raise
    if opened:
        document.commitTransaction()
