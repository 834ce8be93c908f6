"""freecad-aesthetic: curvature analysis and aesthetic curve design for FreeCAD.

The macro API::

    import freecad_aesthetic as fa
    rep = fa.analyze(edge)          # Part.Edge or Part curve
    rep.extrema, rep.inflections, rep.pieces, rep.is_monotone
    rep.curvature(u), rep.alpha(u), rep.summary()

Everything here runs headless; nothing imports the GUI.
"""
from .core import CurvatureReport, analyze_nurbs

__version__ = "0.1.0"


def analyze(edge, name=None):
    """Curvature analysis of a Part.Edge or a Part curve (BSplineCurve, BezierCurve, or
    anything with toBSpline / toNurbs).  Parameters in the report are the edge's own."""
    from .fc.adapter import analyze_shape
    return analyze_shape(edge, name)
