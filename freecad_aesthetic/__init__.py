# SPDX-License-Identifier: LGPL-2.1-or-later
"""freecad-aesthetic: curvature analysis and aesthetic curve design for FreeCAD.

The macro API::

    import freecad_aesthetic as fa
    rep = fa.analyze(edge)          # Part.Edge or Part curve
    rep.extrema, rep.inflections, rep.pieces, rep.is_monotone
    rep.curvature(u), rep.alpha(u), rep.summary()
    reps = fa.analyze_many(edges)   # the same for many edges at once, several times faster
    for j in fa.joins(sketch):      # continuity where the edges meet, chained by shared ends
        j.edges, j.continuity, j.gap, j.angle, j.curvature, j.curvature_jump, j.dkappa_ds
    check = fa.make_continuity_check(sketch)   # the same as a parametric document object
    chain = fa.analyze_chain(sketch)   # one chain of edges analysed as one curve, in s
    chain.joins, chain.extrema, chain.inflections, chain.jumps, chain.pieces, chain.summary()
    chains = fa.analyze_chains(shape)  # every chain of the edges

    seg = fa.tcubic_hermite(p0, t0, p1, t1, a=None, c=None)   # G1 Hermite T-cubic segment
    seg.curve, seg.a, seg.c, seg.t_range, seg.alpha_range, seg.solutions
    fa.InfeasibleHermite            # raised when no segment exists (a ValueError)

    seg = fa.make_tcubic_segment((obj1, "Edge1", "Last"), (obj2, "Edge1", "First"))
    seg = fa.make_tcubic_segment(p0, p1, start_tangent=t0, end_tangent=t1, a=0.9)
                                    # parametric TCubicSegment document object
    seg = fa.lac_hermite(p0, t0, p1, t1, alpha)   # log-aesthetic G1 segment, any alpha
    seg.curve, seg.alpha, seg.errors               # non-rational B-spline, achieved errors
    fa.lac_feasible(p0, t0, p1, t1, alpha)        # -> bool
    seg = fa.make_lac_segment((obj1, "Edge1", "Last"), (obj2, "Edge1", "First"), alpha=-1)
                                    # parametric LACSegment document object
    blend = fa.lac_blend(p0, t0, k0, p1, t1, k1, alpha=None)   # G2 blend: two LAC pieces
    blend.curve, blend.alpha, blend.pieces, blend.junction, blend.slope_jump, blend.errors
    fa.lac_blend_feasible(p0, t0, k0, p1, t1, k1, alpha=None)   # -> bool
    blend = fa.lac_inflection_pair(p0, t0, p1, t1, alpha=-1)  # G1 S-shaped: pieces meet at an inflection
    blend = fa.make_blend((obj1, "Edge1", "Last"), (obj2, "Edge1", "First"), continuity="G2")
                                    # parametric LACBlend document object (alpha=None: chosen)
    fit = fa.fit_lac(edge_or_points, alpha=None)   # the nearest LAC: alpha, deviation, curve
    fit.alpha, fit.alpha_error, fit.lam, fit.curve, fit.max_deviation, fit.rms_deviation
    pieces = fa.fit_lac_pieces(edge)                # one fit per monotone piece, beside the LCG slope
    obj = fa.make_lac_fit((obj, "Edge1"))           # parametric LACFit document object
    faired = fa.fair(edge, tolerance=0.02, extrema=None, keep_ends="G2")   # fewer extrema, within 0.02
    faired.curve, faired.max_deviation, faired.extrema_before, faired.extrema_after, faired.pieces
    obj = fa.make_faired_curve((obj, "Edge1"), tolerance=0.02)   # parametric FairedCurve object
    comb = fa.make_comb(obj)        # parametric curvature comb: obj, (obj, ["Edge1"]), [...]

Every function checks its arguments first: a wrong kind is a TypeError, a bad value a
ValueError, and the message names the function, the argument, what it got and what it takes
(freecad_aesthetic.arguments).  Points and tangents: FreeCAD vectors or 2- / 3-sequences of
finite numbers (points within ±1e100); alpha, a, c: finite real numbers (not bools; a > 0);
tolerance: None or a dict of position / curvature / alpha, positive.  A make_* call is one
undo step (its own transaction unless one is open), and one that fails leaves nothing behind.

Everything here runs headless; nothing imports the GUI.  The geometry (numpy, scipy) is
imported on first use, so that the package, and the workbench's GUI inside it, loads without
scipy and can say what is missing.
"""
from . import arguments

__version__ = "0.1.0"
__all__ = ["analyze", "analyze_many", "analyze_nurbs", "joins", "analyze_chain",
           "analyze_chains", "make_continuity_check", "CurvatureReport", "make_comb", "tcubic_hermite",
           "make_tcubic_segment", "lac_hermite", "lac_feasible",
           "make_lac_segment", "lac_blend", "lac_blend_feasible", "lac_inflection_pair", "make_blend", "fit_lac", "fit_lac_pieces",
           "make_lac_fit", "fair", "make_faired_curve", "InfeasibleHermite", "FairingError"]


def __getattr__(name):
    """CurvatureReport, InfeasibleHermite and FairingError, imported on first use (see
    above)."""
    if name == "CurvatureReport":
        from .core import CurvatureReport
        return CurvatureReport
    if name == "InfeasibleHermite":
        from .core.hermite import InfeasibleHermite
        return InfeasibleHermite
    if name == "FairingError":
        from .core.fairing import FairingError
        return FairingError
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def analyze(edge, name=None):
    """Curvature analysis of a Part.Edge or a Part curve (BSplineCurve, BezierCurve, or
    anything with toBSpline / toNurbs).  Parameters in the report are the edge's own."""
    from .fc.adapter import analyze_shape
    return analyze_shape(edge, arguments.name("analyze", name, optional=True))


def analyze_many(edges, names=None):
    """[fa.analyze(edge, name) for each edge], computed together (the exact curvature of all
    the edges in one pass of array operations: for a selection of many small edges, several
    times faster), with one difference: an edge that cannot be analysed gives, in its place
    in the list, the exception fa.analyze would raise for it, so that it stops none of the
    others.  names: None, or one name (or None) per edge."""
    from .fc.adapter import analyze_shapes
    edges = arguments.items("analyze_many", "edges", edges,
                            "a list of Part.Edge or Part curves")
    names = [None] * len(edges) if names is None else arguments.items(
        "analyze_many", "names", names, "None or a list of names (str or None)")
    if len(names) != len(edges):
        raise ValueError(f"analyze_many: names has {len(names)} entries for {len(edges)} "
                         "edges: give one name (or None) per edge, or names=None")
    return analyze_shapes(edges, [arguments.name("analyze_many", n, optional=True)
                                  for n in names])


def joins(source, tolerances=None):
    """The joins of the edges of `source`, ordered into chains by shared ends: a list of Join
    (.edges in chain order, .point, .gap, .angle in radians, .curvature (before, after),
    .curvature_jump (relative), .dkappa_ds (before, after), .continuity 'none' | 'G0' | 'G1'
    | 'G2' | 'G3'), chain by chain (a closed chain has as many joins as edges), then every
    junction of three or more edges and every gap between free ends (continuity 'none').
    source: a Part shape (a wire, ...), a list of Part edges, a document object (a sketch),
    (object, ["Edge1", ...]) or a list of such.  tolerances: None or a dict of position
    (model units, default 0.001), angle (radians, 0.016 deg), curvature (relative jump,
    0.005), slope (relative jump of dkappa/ds, 0.05); see freecad_aesthetic.core.joins."""
    from .fc.joins import joins as find
    return find(source, tolerances)


def analyze_chain(source, tolerances=None):
    """The curvature analysis of a chain of edges as one curve (a ChainReport): s runs along
    the chain from its first edge (edges ordered and oriented by shared ends, as fa.joins
    does); .names, .reversed, .offsets (s at each edge's start), .length, .closed, .planar
    (curvature signed along the chain), .joins (fa.joins' Join of each), .extrema,
    .inflections and .jumps (ChainFeature: kind, s, edge, u on that edge, curvature, point;
    at a join, .join), .pieces (ChainPiece: s0, s1, trend, alpha range, LCG slope, R^2, LAC
    deviation, the edges it runs over: a piece runs across a G2 or G3 join where |kappa|
    keeps its trend; a G1 or G0 join is a jump and ends it), .is_monotone, curvature(s),
    alpha(s), points(s), locate(s), sample(), summary().  source: as fa.joins'; its edges
    must form one chain (ValueError naming the count otherwise: fa.analyze_chains takes
    several).  tolerances: fa.joins'.  See freecad_aesthetic.core.chain."""
    found = analyze_chains(source, tolerances)
    if len(found) != 1:
        raise ValueError(
            f"analyze_chain: the edges form {len(found)} chains (of "
            f"{', '.join(str(len(c.names)) for c in found)} edges; gaps and junctions of three "
            "or more edges end a chain): pass the edges of one, or use fa.analyze_chains")
    return found[0]


def analyze_chains(source, tolerances=None):
    """fa.analyze_chain of every chain of the edges of `source` (a list of ChainReport, in
    fa.joins' order of chains)."""
    from .fc.joins import chains
    return chains(source, tolerances)


def make_continuity_check(source, tolerances=None, name="ContinuityCheck"):
    """A parametric ContinuityCheck document object on `source` (a document object, (object,
    ["Edge1", ...]) or a list of such): fa.joins' results as properties (JoinEdges,
    JoinClasses, JoinPoints, JoinGaps, JoinAngles in degrees, JoinCurvatureJumps and
    JoinSlopeJumps in per cent), recomputed with its sources and saved with the file;
    tolerances as fa.joins' (the object keeps them as PositionTolerance, AngleTolerance in
    degrees, CurvatureTolerance and SlopeTolerance in per cent).  See
    freecad_aesthetic.objects.continuity."""
    from .objects.continuity import make_continuity_check as make
    return make(source, tolerances, name)


def analyze_nurbs(degree, knots, poles, weights=None, normal=None, name=""):
    """Curvature analysis of a NURBS curve given as arrays: degree >= 1, flat knots
    (non-decreasing), poles (n, 2) or (n, 3), weights (n, positive; None: non-rational),
    normal (None, or the plane normal a planar curve's signed curvature refers to); see
    CurvatureReport.  No FreeCAD needed."""
    from .core import analyze_nurbs as analyse
    where = "analyze_nurbs"
    return analyse(
        arguments.whole(where, "degree", degree, 1),
        arguments.array(where, "knots", knots, "a sequence of finite numbers (flat knots)"),
        arguments.array(where, "poles", poles, "an (n, 2) or (n, 3) array of finite numbers"),
        None if weights is None else arguments.array(
            where, "weights", weights, "None or a sequence of n positive numbers"),
        None if normal is None else arguments.vector(where, "normal", normal),
        arguments.name(where, name))


def make_comb(source, **settings):
    """A CurvatureComb document object on `source` (a document object: all its edges;
    (object, ["Edge1", ...]); or a list of such), recomputed.  Settings: scale (None: auto;
    else positive, and no tooth longer than 1e6 times the edges' size, or the comb is
    empty and its Status says so),
    mode ('curvature' | 'radius' | 'logarithmic'), side ('convex' | 'concave'), per_span or
    spacing, refine, envelope, markers, colouring ('alpha' | 'trend' | 'none'), name; see
    freecad_aesthetic.objects.comb.make_comb."""
    from .objects.comb import make_comb as make
    return make(source, **settings)


def tcubic_hermite(p0, t0, p1, t1, a=None, c=None, alpha=None):
    """G1 Hermite segment from an affine image of the Tschirnhausen cubic (paper 000): exact,
    a cubic B-spline with 4 poles, with monotone curvature.

    p0, p1: end points, t0, t1: tangent directions there (FreeCAD vectors or 2- / 3-sequences;
    a tangent's length is ignored).  a, c: stretch and shear of the family; None for both
    searches the family for the straightest LCG (smallest spread of alpha), or the alpha
    closest to `alpha` if given.  Returns a TCubicSegment (.curve: Part.BSplineCurve).
    Raises ValueError for bad data and InfeasibleHermite when no segment exists."""
    from .fc.segments import tcubic_hermite as solve
    return solve(p0, t0, p1, t1, a=a, c=c, alpha=alpha)


def make_tcubic_segment(start, end, *, start_tangent=None, end_tangent=None, a=1.0, c=0.0,
                        auto=False, alpha=None, document=None, name="TCubicSegment"):
    """A parametric TCubicSegment document object, recomputed.  start, end: (object, "EdgeN",
    "First" | "Last") for a vertex of an edge (the tangent continues the edge), or a point
    with start_tangent / end_tangent; see freecad_aesthetic.objects.tcubic_segment."""
    from .objects.tcubic_segment import make_tcubic_segment as make
    return make(start, end, start_tangent=start_tangent, end_tangent=end_tangent, a=a, c=c,
                auto=auto, alpha=alpha, document=document, name=name)


def lac_hermite(p0, t0, p1, t1, alpha, tolerance=None):
    """G1 Hermite log-aesthetic curve segment of slope alpha (paper 001; Yoshida & Saito) as
    a non-rational Part.BSplineCurve within `tolerance` (a dict: position (x chord, default
    1e-6), curvature (relative, 1e-5), alpha (0.01)), verified densely after construction.
    Returns an LACHermiteSegment (.curve, .alpha, .errors, .within_tolerance).  Raises
    ValueError for bad data and InfeasibleHermite outside the region for this alpha (its
    message gives the bound and the alpha range that works)."""
    from .fc.segments import lac_hermite as solve
    return solve(p0, t0, p1, t1, alpha, tolerance)


def lac_feasible(p0, t0, p1, t1, alpha):
    """Whether an LAC segment of slope alpha interpolates the G1 data (no solve)."""
    from .fc.segments import lac_feasible as feasible
    return feasible(p0, t0, p1, t1, alpha)


def make_lac_segment(start, end, *, start_tangent=None, end_tangent=None, alpha=0.0,
                     tolerance=None, document=None, name="LACSegment"):
    """A parametric LACSegment document object of LCG slope alpha, recomputed.  start, end:
    (object, "EdgeN", "First" | "Last") for a vertex of an edge (the tangent continues the
    edge), or a point with start_tangent / end_tangent; tolerance as lac_hermite's; see
    freecad_aesthetic.objects.lac_segment."""
    from .objects.lac_segment import make_lac_segment as make
    return make(start, end, start_tangent=start_tangent, end_tangent=end_tangent, alpha=alpha,
                tolerance=tolerance, document=document, name=name)


def lac_blend(p0, t0, k0, p1, t1, k1, alpha=None, tolerance=None):
    """G2 Hermite blend of two log-aesthetic pieces of one slope alpha, joined curvature-
    continuously (see freecad_aesthetic.core.lac_blend): the blend meets the end points,
    tangents and signed curvatures k0, k1 (counter-clockwise about the data plane's normal
    positive: +z for data in the xy plane; of opposite signs, S-shaped data, the two pieces
    meet at an inflection and the data fixes alpha; one of them zero, a straight neighbour,
    the piece there ends at its inflection and alpha < 0), as one non-rational
    Part.BSplineCurve verified as lac_hermite's (tolerance: the same dict), its ends exact:
    position, tangent to 1e-12 rad, curvature to 1e-9 relative.  alpha None chooses it: the
    alpha where dkappa/ds does not jump at the junction, else its smallest jump.  Returns an
    LACBlendSegment (.curve, .alpha, .pieces, .junction, .slope_jump, .monotone, .errors).
    Raises ValueError for bad data and InfeasibleHermite (.reason 's-shaped',
    'zero-curvature', 'turning', 'outside-region', 'precision') when no blend exists; its
    message names the alphas that work or says that a G1 blend does."""
    from .fc.segments import lac_blend as solve
    return solve(p0, t0, k0, p1, t1, k1, alpha, tolerance)


def lac_inflection_pair(p0, t0, p1, t1, alpha=-1.0, tolerance=None):
    """G1 blend of S-shaped data (the tangents on opposite sides of the chord): two LAC pieces
    of slope alpha < 0 meeting at an inflection, the pair that is one curve through it
    (point-symmetric there: for the clothoid, alpha = -1, a single clothoid), as one
    non-rational Part.BSplineCurve (the B-splines follow an inflection where the curvature is
    a polynomial there: alpha = -1, -1/2, -1/3, ...).  Returns an LACBlendSegment
    (.inflection True, .junction the inflection).  InfeasibleHermite ('not-s-shaped',
    's-shaped', 'precision') where there is none."""
    from .fc.segments import lac_inflection_pair as solve
    return solve(p0, t0, p1, t1, alpha, tolerance)


def lac_blend_feasible(p0, t0, k0, p1, t1, k1, alpha=None):
    """Whether fa.lac_blend returns a blend for the G2 data (at the default tolerances)."""
    from .fc.segments import lac_blend_feasible as feasible
    return feasible(p0, t0, k0, p1, t1, k1, alpha)


def make_blend(start, end, continuity="G2", alpha=None, *, start_tangent=None,
               end_tangent=None, start_curvature=None, end_curvature=None, tolerance=None,
               document=None, name="LACBlend"):
    """A parametric LACBlend document object, recomputed: fa.lac_blend between two edge ends
    (object, "EdgeN", "First" | "Last"), their position, tangent and curvature read from the
    edges (so it stays G2 when they change), or points with start_tangent / end_tangent and
    start_curvature / end_curvature.  continuity 'G2' | 'G1' (G1: fa.lac_hermite, the end
    curvatures free); alpha None chooses it (G2).  See freecad_aesthetic.objects.lac_blend."""
    from .objects.lac_blend import make_blend as make
    return make(start, end, continuity, alpha, start_tangent=start_tangent,
                end_tangent=end_tangent, start_curvature=start_curvature,
                end_curvature=end_curvature, tolerance=tolerance, document=document, name=name)


def fit_lac(source, u_range=None, alpha=None, weights=None):
    """The nearest log-aesthetic curve (least squares of the point-to-curve distances) to
    `source`: a Part.Edge or Part curve (optionally over u_range = (u0, u1) of its own
    parameters, e.g. a piece of fa.analyze; read as 401 points at equal arc-length steps), or
    points in order (FreeCAD vectors, an (N, 2) or (N, 3) array: measured data, near-planar;
    the plane is found).  alpha: None (fitted) or the slope to fit with; weights: one positive
    weight per point (points only).  Returns an LACFit: .alpha (.alpha_error, its standard
    error), .lam, .start_curvature, .end_curvature, .length, .turning, .start, .end, the
    tangents there, .normal, .curve (a Part.BSplineCurve of the fitted LAC, built and verified
    like lac_hermite's), .max_deviation, .rms_deviation, .distances, .points_used, summary().
    ValueError (core.lac_fit.FitError) for fewer than 5 points, points on a line, points out
    of order, 3-D points more than 1 % of their extent off a plane.  See
    freecad_aesthetic.core.lac_fit."""
    from .fc.fitting import fit_lac as fit
    return fit(source, u_range, alpha, weights)


def fit_lac_pieces(edge, alpha=None):
    """fa.fit_lac of each monotone piece of fa.analyze(edge): a list of FitPiece (.u_range,
    .trend, .lcg_slope and .lcg_r2 from the curvature, .fit an LACFit from the position, or
    None with .error saying why that piece has none; .alpha)."""
    from .fc.fitting import fit_lac_pieces as fit
    return fit(edge, alpha)


def make_lac_fit(source, u_range=None, alpha=None, document=None, name="LACFit"):
    """A parametric LACFit document object, recomputed: fa.fit_lac of `source`, (object,
    "EdgeN") for an edge (over u_range if given) or an object whose points are the data (a
    Points feature, a wire's vertices in order); alpha None fits it.  Its Shape is the fitted
    LAC; its results the fitted alpha, its standard error, lambda, the deviations and each
    point's distance.  freecad_aesthetic.objects.lac_fit.replace_with_fit(obj) puts the LAC
    in place of the source piece.  See freecad_aesthetic.objects.lac_fit."""
    from .objects.lac_fit import make_lac_fit as make
    return make(source, u_range, alpha, document, name)


def fair(edge, tolerance, extrema=None, keep_ends="G2", alpha=None):
    """The edge faired within `tolerance` (a length): a non-rational B-spline with the
    source's parameters, degree (>= 3) and knots whose curvature has at most the extrema asked
    for, its LCG pieces as straight as the tolerance allows.  edge: a Part.Edge or Part curve
    whose curve is a non-rational B-spline or Bezier curve.  extrema: None (the significant
    extrema are kept: those the curve cannot lose without moving by more than the tolerance)
    or the number of interior curvature extrema wanted (0: monotone curvature; at most the
    source's).  keep_ends: 'G0' | 'G1' | 'G2', the source's end points, tangents and
    curvatures kept exactly.  alpha: None, or pull each monotone piece toward an LAC of this
    slope.  Returns a Fairing: .curve, .max_deviation (<= tolerance), .extrema_before,
    .extrema_after, .pieces (LCG slope and R^2 each), .energy_before, .energy_after (L^3
    integral (dkappa/ds)^2 ds), summary().  fa.FairingError (a ValueError, with
    .smallest_tolerance when one that would do was found) where the tolerance does not allow
    the extrema asked for; ValueError for a line, a rational curve, bad arguments.  See
    freecad_aesthetic.core.fairing."""
    from .fc.fairing import fair as faired
    return faired(edge, tolerance, extrema, keep_ends, alpha)


def make_faired_curve(source, tolerance, extrema=None, keep_ends="G2", alpha=None,
                      document=None, name="FairedCurve"):
    """A parametric FairedCurve document object, recomputed: fa.fair of the edge `source`
    ((object, "EdgeN")).  Its Shape is the faired curve; its results the extrema before and
    after, the deviation and the energies.  freecad_aesthetic.objects.faired_curve.
    replace_with_faired(obj) puts it in place of the source edge.  See
    freecad_aesthetic.objects.faired_curve."""
    from .objects.faired_curve import make_faired_curve as make
    return make(source, tolerance, extrema, keep_ends, alpha, document, name)
