# SPDX-License-Identifier: LGPL-2.1-or-later
"""Plots of curvature analyses: curvature, the logarithmic curvature graph, pointwise alpha.

Matplotlib only, no pyplot and no Qt: `draw_analysis` fills any Figure, so the GUI panel draws
on a Qt canvas and `save_analysis_png` on an Agg canvas, headless.  Curves are painted with
paper 000's scheme (hue from alpha, light where |kappa| increases, saturated where it
decreases), the colours the 3D overlay uses.  Each plot's lines go into a few collections,
not one artist per piece, so that a selection of many edges still draws in a moment.
"""
import numpy as np

from .core.colours import CONTINUITY_COLOURS, aesthetic_colours

TREND_SIGN = {"increasing": 1, "decreasing": -1, "constant": 0}

# Feature marks, shared with the 3D overlay: black for extrema, magenta (outside the
# scheme's red..blue hues) for inflections and curvature jumps.
FEATURE_COLOURS = {"max": (0.05, 0.05, 0.05), "min": (0.05, 0.05, 0.05),
                   "inflection": (0.85, 0.0, 0.85), "discontinuity": (0.85, 0.0, 0.85)}
FEATURE_MARKERS = {"max": "o", "min": "s", "inflection": "o", "discontinuity": "s"}
FEATURE_LABELS = {"max": "max |κ|", "min": "min |κ|", "inflection": "inflection",
                  "discontinuity": "curvature jump"}

OUTLINE = "0.3"              # dark edge under painted lines: light tones stay visible on white
ALPHA_VIEW = (-4.0, 5.0)     # widest alpha range shown: alpha runs to +-inf at extrema
REFERENCE_ALPHAS = {-1.0: "clothoid", 1.0: "log spiral", 2.0: "involute"}
SAMPLES_PER_SPAN = 64
SAMPLE_BUDGET = 3000         # points per plot (several per pixel of the panel): many edges
MIN_SAMPLES_PER_SPAN = 2     # get fewer samples each, down to this many
MAX_LEGEND_PIECES = 10       # pieces in the LCG's key (more would cover the plot)
MAX_ALPHA_LABELS = 12
MIN_LABELLED_PIECE = 0.1     # fraction of the arc length a piece needs for its alpha label
MAX_NAMED_REPORTS = 8
A_FIG4_MIDDLE = 0.8165       # just above sqrt(6)/3: fig. 4's curves round the critical stretch


def painted_colours(report, alpha, piece):
    """RGB rows in paper 000's scheme for points of the report with pointwise alpha, on the
    pieces of the given indices (`report.alpha_sample`, or `sample`'s "alpha" and "piece")."""
    return aesthetic_colours(alpha, np.array(report.trends)[piece])


def feature_points(report, unit_size=1.0):
    """{kind: [(s, curvature)]} of the report's extrema, inflections and jumps (both sides),
    in a length unit of unit_size model units."""
    points = {kind: [] for kind in FEATURE_LABELS}
    for e in report.extrema:
        points[e.kind].append((e.s / unit_size, e.curvature * unit_size))
    for f in report.inflections:      # a curve's are parameters, a chain's ChainFeatures
        s = f.s if hasattr(f, "s") else float(report.arc_length(f))
        points["inflection"].append((s / unit_size, 0.0))
    for d in report.discontinuities:
        points["discontinuity"] += [(d.s / unit_size, d.curvature_before * unit_size),
                                    (d.s / unit_size, d.curvature_after * unit_size)]
    return points


def draw_analysis(figure, reports, unit="mm", unit_size=1.0):
    """Draw curvature against arc length, the LCG per piece with its fitted line, and
    pointwise alpha against arc length into `figure` (cleared first).

    reports: a CurvatureReport or a ChainReport (a chain of edges as one curve: its joins are
    vertical lines labelled by class), or a list of them.  A figure wider than 1.6 times its
    height gets the three plots side by side, otherwise one above the other.  unit: the length
    unit the axes are in, of unit_size model units (("in", 25.4) for inches of a model in mm).
    """
    if not isinstance(reports, (list, tuple)):
        reports = [reports]
    figure.clear()
    shape = (1, 3) if side_by_side(figure) else (3, 1)
    kappa_axes, lcg_axes, alpha_axes = figure.subplots(*shape).ravel()
    spans = sum(report.spans for report in reports)
    per_span = int(np.clip(SAMPLE_BUDGET / max(spans, 1), MIN_SAMPLES_PER_SPAN,
                           SAMPLES_PER_SPAN))
    samples = [report.sample(per_span) for report in reports]
    colours = [painted_colours(r, s["alpha"], s["piece"]) for r, s in zip(reports, samples)]
    samples = [_in_unit(sample, unit_size) for sample in samples]
    _draw_curvature(kappa_axes, reports, samples, colours, unit, unit_size)
    _draw_lcg(lcg_axes, reports, samples, unit, unit_size)
    _draw_alpha(alpha_axes, reports, samples, colours, unit, unit_size)
    return kappa_axes, lcg_axes, alpha_axes


def _in_unit(sample, size):
    """A `CurvatureReport.sample` with lengths in a unit of `size` model units: s / size,
    curvature * size, and both LCG coordinates (logs of lengths) less log(size)."""
    if size == 1.0:
        return sample
    shift = np.log(size)
    return dict(sample, s=sample["s"] / size, curvature=sample["curvature"] * size,
                lcg_x=sample["lcg_x"] - shift, lcg_y=sample["lcg_y"] - shift)


def side_by_side(figure):
    """Whether draw_analysis puts the plots side by side in `figure` (else stacks them)."""
    width, height = figure.get_size_inches()
    return width > 1.6 * height


def save_analysis_png(path, reports, size=(15, 4.6), dpi=110, unit="mm", unit_size=1.0):
    """Write draw_analysis's plots to a PNG file (a path, or a binary file object such as
    io.BytesIO), headless (Agg canvas, no pyplot, no Qt); returns path."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    figure = Figure(figsize=size, dpi=dpi, constrained_layout=True)
    FigureCanvasAgg(figure)
    draw_analysis(figure, reports, unit, unit_size)
    figure.savefig(path)
    return path


def draw_family(figure, stretches=(0.5, A_FIG4_MIDDLE, 1.0, 2.0), c=0.0, t_range=(-2.5, 2.5),
                samples=401):
    """Paper 000's fig. 4: the curves of the affine T-cubic for each stretch a (shear c) side
    by side, painted by pointwise alpha and the curvature trend (the scheme above), the
    curvature extrema marked; into `figure` (cleared first).  Returns the axes."""
    from .core import tcubic
    figure.clear()
    t, points, alpha, trend, extrema = tcubic.painted_family(stretches, c, t_range, samples)
    axes = np.atleast_1d(figure.subplots(1, len(points)))
    for ax, a, xy, values, signs, marks in zip(axes, np.atleast_1d(stretches), points, alpha,
                                               trend, extrema):
        piece = np.concatenate([[0], np.cumsum(np.diff(signs) != 0)])   # colours jump there
        colours = aesthetic_colours(values, signs)
        _add_painted(ax, [_segments(xy[:, 0], xy[:, 1], piece, colours)])
        if marks:
            at = tcubic.point(np.array([x for x, _ in marks]), a, c)
            ax.plot(*at.T, linestyle="none", marker="o", markersize=6,
                    color=FEATURE_COLOURS["max"], markeredgecolor="white", zorder=5)
        ax.autoscale_view()
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"a = {a:.3g}, c = {c:.3g}", fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(True, linewidth=0.4, alpha=0.5)
    return axes


def save_family_png(path, stretches=(0.5, A_FIG4_MIDDLE, 1.0, 2.0), c=0.0, size=None, dpi=110,
                    **options):
    """Write draw_family's curves to a PNG file, headless (Agg canvas, no pyplot, no Qt)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    count = len(np.atleast_1d(stretches))
    figure = Figure(figsize=size or (3.2 * count, 3.6), dpi=dpi, constrained_layout=True)
    FigureCanvasAgg(figure)
    draw_family(figure, stretches, c, **options)
    figure.savefig(path)
    return path


# -- painted lines ----------------------------------------------------------------------------
def _segments(x, y, piece, colours):
    """Segments between consecutive samples of one piece (none across a feature, so colours
    jump there as they do on the curve), each with its mean colour."""
    keep = (piece[:-1] == piece[1:]) & np.isfinite(y[:-1]) & np.isfinite(y[1:])
    segments = np.stack([np.column_stack([x[:-1], y[:-1]]),
                         np.column_stack([x[1:], y[1:]])], axis=1)
    return segments[keep], ((colours[:-1] + colours[1:]) / 2)[keep]


def _lines(segments, **style):
    """A matplotlib LineCollection (imported here: the module's constants and colours serve
    the 3D overlay, which must not need matplotlib)."""
    from matplotlib.collections import LineCollection
    return LineCollection(segments, **style)


def _add_painted(axes, parts):
    """parts: [(segments, colours)].  Two collections: a dark outline and the colours."""
    if not parts:
        return
    segments = np.concatenate([p[0] for p in parts])
    colours = np.concatenate([p[1] for p in parts])
    # The outline in one colour is one path (segments apart by NaN): a collection of a path
    # per segment costs ten times more to build and draw.
    apart = np.concatenate([segments, np.full((len(segments), 1, 2), np.nan)], axis=1)
    axes.plot(*apart.reshape(-1, 2).T, color=OUTLINE, linewidth=4.2, zorder=2,
              solid_capstyle="butt", scalex=False, scaley=False)
    axes.add_collection(_lines(segments, colors=colours, linewidths=2.6, zorder=3))


def _add_dashed(axes, segments, label=None):
    if segments:
        axes.add_collection(_lines(segments, colors="black", linewidths=1.0,
                                   linestyles="--", zorder=4, label=label))


# -- the three plots ---------------------------------------------------------------------------
def _draw_joins(axes, reports, unit_size, labelled):
    """A chain's joins as vertical lines in their class colours (`CONTINUITY_COLOURS`), the
    class written at the top when `labelled`."""
    for report in reports:
        for s, join in getattr(report, "join_positions", list)():
            colour = CONTINUITY_COLOURS[join.continuity]
            axes.axvline(s / unit_size, color=colour, linewidth=1.4, zorder=1.5)
            if labelled:
                axes.text(s / unit_size, 0.99, f" {join.continuity}", color=colour,
                          fontsize=7, fontweight="bold", ha="left", va="top", zorder=6,
                          transform=axes.get_xaxis_transform())


def _draw_curvature(axes, reports, samples, colours, unit, unit_size):
    axes.axhline(0.0, color="0.6", linewidth=0.8, zorder=1)
    _draw_joins(axes, reports, unit_size, labelled=True)
    _add_painted(axes, [_segments(s["s"], s["curvature"], s["piece"], c)
                        for s, c in zip(samples, colours)])
    jumps = [[(d.s / unit_size, d.curvature_before * unit_size),
              (d.s / unit_size, d.curvature_after * unit_size)]
             for r in reports for d in r.discontinuities]
    if jumps:
        axes.add_collection(_lines(jumps, colors=[FEATURE_COLOURS["discontinuity"]],
                                   linewidths=1.2, linestyles=":", zorder=3))
    marks = {kind: [] for kind in FEATURE_LABELS}
    for report in reports:
        for kind, points in feature_points(report, unit_size).items():
            marks[kind] += points
    for kind, points in marks.items():
        if points:
            s, kappa = np.array(points).T
            axes.plot(s, kappa, linestyle="none", marker=FEATURE_MARKERS[kind], markersize=7,
                      color=FEATURE_COLOURS[kind], markeredgecolor="white", zorder=5,
                      label=FEATURE_LABELS[kind])
    if 1 < len(reports) <= MAX_NAMED_REPORTS:
        # Each curve's number as a marker at its end, named in the key: names written beside
        # the curves would lie on each other where curves end close together.
        for number, (report, sample) in enumerate(zip(reports, samples), 1):
            axes.plot(sample["s"][-1], sample["curvature"][-1], linestyle="none",
                      marker=f"${number}$", markersize=8, color="0.2", zorder=6,
                      label=f"{number}: {report.name}")
    axes.autoscale_view()
    axes.set_xlabel(f"arc length s [{unit}]")
    axes.set_ylabel(f"curvature κ [1/{unit}]")
    planar = all(r.planar for r in reports)
    axes.set_title("Curvature κ" + (" (signed)" if planar else " (unsigned)"), fontsize=10)
    if axes.get_legend_handles_labels()[0]:
        entries = len(axes.get_legend_handles_labels()[0])
        axes.legend(fontsize=7, loc="best", ncol=2 if entries > 4 else 1)
    axes.grid(True, linewidth=0.4, alpha=0.5)


def _lcg_window(report, sample, index, unit_size=1.0):
    """LCG points of piece `index` in the window of its fit, away from the features at its
    ends where the LCG runs off to infinity (sample in a unit of unit_size model units)."""
    piece = report.pieces[index]
    s = sample["s"] * unit_size
    if piece.lcg_s0 < 0:      # a closed chain's piece across its start: s0 < 0
        s = np.where(s > piece.lcg_s1, s - report.length, s)
    on = (sample["piece"] == index) & (s >= piece.lcg_s0) & (s <= piece.lcg_s1)
    x, y = sample["lcg_x"][on], sample["lcg_y"][on]
    finite = np.isfinite(x) & np.isfinite(y)
    return x[finite], y[finite]


def _draw_lcg(axes, reports, samples, unit, unit_size):
    painted, fitted, legend = [], [], []
    several = len(reports) > 1
    for number, (report, sample) in enumerate(zip(reports, samples), 1):
        piece_colours = aesthetic_colours([p.lcg_slope for p in report.pieces],
                                          [TREND_SIGN[p.trend] for p in report.pieces])
        for index, piece in enumerate(report.pieces):
            x, y = _lcg_window(report, sample, index, unit_size)
            if piece.trend == "constant" or len(x) < 2:
                continue
            colour = piece_colours[index:index + 1]
            painted.append(_segments(x, y, np.zeros(len(x)), np.repeat(colour, len(x), 0)))
            if np.isfinite(piece.lcg_slope):
                ends = np.array([x.min(), x.max()])
                # y = a x + b in model units is y' = a x' + b + (a - 1) log(size) in the unit
                intercept = piece.lcg_intercept + (piece.lcg_slope - 1) * np.log(unit_size)
                fitted.append(np.column_stack([ends, piece.lcg_slope * ends + intercept]))
            legend.append((colour[0], piece_label(report, index, number if several else None,
                                                  unit_size)))
    _add_painted(axes, painted)
    _add_dashed(axes, fitted)
    if painted:
        points = np.concatenate([p[0].reshape(-1, 2) for p in painted])
        axes.set_xlim(*_padded(points[:, 0]))
        axes.set_ylim(*_padded(points[:, 1]))
    else:
        axes.text(0.5, 0.5, "no LCG: curvature constant or zero", ha="center",
                  va="center", transform=axes.transAxes, fontsize=9, color="0.4")
    axes.set_xlabel(f"log ρ   (ρ in {unit})")
    axes.set_ylabel(f"log(ρ |ds/dρ|)   ({unit})")
    axes.set_title("Log curvature graph (dashed: fits)", fontsize=10)
    if 0 < len(legend) <= MAX_LEGEND_PIECES:     # the key: which line is which piece
        handles = [axes.plot([], [], color=c, linewidth=2.6)[0] for c, _ in legend]
        axes.legend(handles, [text for _, text in legend], fontsize=6.5, loc="best",
                    title="piece (arc length): fitted α", title_fontsize=6.5,
                    handlelength=1.2, labelspacing=0.25, borderpad=0.3)
    axes.grid(True, linewidth=0.4, alpha=0.5)


def piece_label(report, index, number=None, unit_size=1.0):
    """The LCG key's entry of piece `index` of report: its arc-length range (where to find
    it in the other plots, in a unit of unit_size model units) and its fitted alpha, after the
    curve's number in the curvature plot when several curves are drawn."""
    piece = report.pieces[index]
    fitted = f"{piece.lcg_slope:.3g}" if np.isfinite(piece.lcg_slope) else "—"
    curve = f"{number}: " if number is not None else ""
    return (f"{curve}s {piece.s0 / unit_size:.3g}–{piece.s1 / unit_size:.3g}: "
            f"α {fitted}")


def _padded(values, pad=0.08):
    lo, hi = float(values.min()), float(values.max())
    margin = pad * (hi - lo) if hi > lo else max(1.0, abs(lo)) * 0.1
    return lo - margin, hi + margin


def _alpha_limits(samples, reports):
    alphas = np.concatenate([s["alpha"] for s in samples])
    slopes = np.array([p.lcg_slope for r in reports for p in r.pieces], dtype=float)
    inside = np.concatenate([alphas, slopes])
    inside = inside[np.isfinite(inside)]
    lo, hi = ((np.quantile(inside, 0.05), np.quantile(inside, 0.95)) if inside.size
              else (-1.0, 2.0))
    lo, hi = max(min(lo, -1.0), ALPHA_VIEW[0]), min(max(hi, 1.0), ALPHA_VIEW[1])
    return lo - 0.5, hi + 0.5


def _draw_alpha(axes, reports, samples, colours, unit, unit_size):
    lo, hi = _alpha_limits(samples, reports)
    references = {a: name for a, name in REFERENCE_ALPHAS.items() if lo < a < hi}
    for alpha in references:
        axes.axhline(alpha, color="0.55", linewidth=0.8, linestyle=":", zorder=1)
    _draw_joins(axes, reports, unit_size, labelled=False)
    named = axes.secondary_yaxis("right")
    named.set_yticks(list(references))
    named.set_yticklabels(list(references.values()), fontsize=7, color="0.35")
    # Clipped just outside the view, so the lines still leave it at their true slopes.
    _add_painted(axes, [_segments(s["s"], np.clip(s["alpha"], lo - 1.0, hi + 1.0),
                                  s["piece"], c) for s, c in zip(samples, colours)])
    pieces = [(r, p) for r in reports for p in r.pieces if np.isfinite(p.lcg_slope)]
    _add_dashed(axes, [[(p.s0 / unit_size, p.lcg_slope), (p.s1 / unit_size, p.lcg_slope)]
                       for _, p in pieces], label="fitted LCG slope")
    labelled = [p for r, p in pieces if p.s1 - p.s0 >= MIN_LABELLED_PIECE * r.length
                and lo < p.lcg_slope < hi]
    # Several curves' labels would lie on each other (their arc lengths overlap); the LCG's
    # key gives their fitted alphas.
    if len(reports) == 1 and len(labelled) <= MAX_ALPHA_LABELS:
        for p in labelled:
            axes.annotate(f"{p.lcg_slope:.2f}", ((p.s0 + p.s1) / 2 / unit_size, p.lcg_slope),
                          xytext=(0, 3), textcoords="offset points", ha="center",
                          fontsize=7, zorder=6)
    axes.autoscale_view(scaley=False)
    axes.set_ylim(lo, hi)
    axes.set_xlabel(f"arc length s [{unit}]")
    axes.set_ylabel("α")
    axes.set_title("Pointwise α (±∞ at extrema)", fontsize=10)
    if pieces:
        axes.legend(fontsize=7, loc="lower right")
    axes.grid(True, linewidth=0.4, alpha=0.5)
