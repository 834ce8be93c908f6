"""What the workbench's FeaturePython proxies share, as Draft's draftobjects/base.py does for
Draft: properties declared in tables, the upgrade of files saved by an older version, and state
saving for every FreeCAD version.  Headless: nothing here imports the GUI."""

PROXY_VERSION = 1
READ_ONLY_OUTPUT = 1 | 8    # App::Prop_ReadOnly | App::Prop_Output: the object writes them


def QT_TRANSLATE_NOOP(context, text):
    """Marks tool tips for translation (lupdate) without importing Qt."""
    return text


class FeatureProxy:
    """Base of a Part::FeaturePython proxy.

    Subclasses set TYPE, SETTINGS ((type, name, group, tool tip, default) rows) and RESULTS
    ((type, name, group, tool tip) rows, read-only outputs), and may override
    set_editor_modes."""
    TYPE = ""
    SETTINGS = ()
    RESULTS = ()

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
        self.set_editor_modes(obj)

    def set_editor_modes(self, obj):
        """Make the properties that another one writes read-only in the editor."""

    def onDocumentRestored(self, obj):
        self.ensure_properties(obj)

    # FreeCAD 0.20 saves a proxy with __getstate__/__setstate__, 0.21 and 1.x dumps/loads.
    def dumps(self):
        return {"Type": self.Type, "Version": PROXY_VERSION}

    def loads(self, state):
        self.Type = (state or {}).get("Type", self.TYPE)

    __getstate__ = dumps
    __setstate__ = loads
