"""Headless FreeCAD tests.  FreeCAD must import here: a missing FreeCAD is an error, not a skip."""
import FreeCAD  # noqa: F401
import Part  # noqa: F401
