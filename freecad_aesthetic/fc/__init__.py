"""The adapter between FreeCAD's Part geometry and the pure geometry core."""
