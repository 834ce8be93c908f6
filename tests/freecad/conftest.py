"""Headless FreeCAD tests.  FreeCAD must import here: a missing FreeCAD is an error, not a skip."""
import FreeCAD
import Part  # noqa: F401  (loads the Part module into FreeCAD)
import pytest


@pytest.fixture
def doc(request):
    """A new document for the test, closed after it."""
    document = FreeCAD.newDocument(request.node.name.split("[")[0][:40])
    yield document
    FreeCAD.closeDocument(document.Name)
