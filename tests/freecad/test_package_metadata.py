"""package.xml as FreeCAD reads it: an invalid one stops FreeCAD's GUI from starting, and the
Addon Manager installs the Python dependencies it lists (matplotlib optional: the workbench
works without its plots, see tests/gui/test_gui_missing.py)."""
import os

import FreeCAD

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_freecad_reads_package_xml():
    metadata = FreeCAD.Metadata(os.path.join(REPO, "package.xml"))
    assert metadata.Name == "Aesthetic Curves"
    assert [w.Classname for w in metadata.Content["workbench"]] == ["AestheticWorkbench"]
    depends = {(d["package"] if isinstance(d, dict) else d): d for d in metadata.Depend}
    assert set(depends) == {"numpy", "scipy", "matplotlib"}
    if all(isinstance(d, dict) and "optional" in d for d in depends.values()):
        # FreeCAD 0.21 and newer read the attribute (0.20 ignores it)
        assert {name for name, d in depends.items() if d["optional"]} == {"matplotlib"}
