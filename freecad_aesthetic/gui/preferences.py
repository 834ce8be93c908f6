# SPDX-License-Identifier: LGPL-2.1-or-later
"""The workbench's preferences (Edit > Preferences > Aesthetic Curves): the defaults the GUI
commands use for what they make.  The page, resources/ui/preferences.ui, writes the same
entries of the PARAMETERS group (its widgets' prefEntry names are the keys of DEFAULTS; a test
holds the two together).  The macro API keeps its own documented defaults: a script gives the
same result on every machine."""
import math

import FreeCAD

PARAMETERS = "User parameter:BaseApp/Preferences/Mod/AestheticCurves"
COLOURINGS = ("Alpha", "Trend", "None")        # the page's combo box order
MARKER_SIZES = (5, 7, 9)                       # pixels: Coin's filled markers come in these
DEFAULTS = {
    "TeethPerSpan": 20,
    "Colouring": 0,                            # index into COLOURINGS
    "MarkerSize": 2,                           # index into MARKER_SIZES: 9 px, FreeCAD's own
    "CombColour": (0.1, 0.3, 0.75),            # the teeth with colouring None
    "TCubicColour": (0.1, 0.45, 0.85),         # apart from the black edges they join
    "LACColour": (0.15, 0.65, 0.3),            # and from the T-cubics
    "LACAlpha": -1.0,                          # the clothoid: the curve designers know
    "TCubicAuto": True,                        # the straightest LCG (paper 000's search)
    # New continuity checks, in the units the page shows (fa.joins' defaults, TOLERANCES):
    "JoinPositionTolerance": 0.001,            # mm
    "JoinAngleTolerance": 0.016,               # degrees
    "JoinCurvatureTolerance": 0.5,             # per cent of the larger curvature
    "JoinSlopeTolerance": 5.0,                 # per cent of the larger dkappa/ds
}


def _group():
    return FreeCAD.ParamGet(PARAMETERS)


def _integer(name):
    return _group().GetInt(name, DEFAULTS[name])


def teeth_per_span():
    return max(1, _integer("TeethPerSpan"))


def colouring():
    index = _integer("Colouring")
    return COLOURINGS[index] if 0 <= index < len(COLOURINGS) else COLOURINGS[0]


def marker_size():
    index = _integer("MarkerSize")
    return MARKER_SIZES[index] if 0 <= index < len(MARKER_SIZES) else MARKER_SIZES[-1]


def colour(name):
    """(r, g, b) in 0..1 of a colour entry (Gui::PrefColorButton stores 0xRRGGBBAA)."""
    default = DEFAULTS[name]
    return rgb(_group().GetUnsigned(name, _pack(default)))


def rgb(packed):
    """(r, g, b) in 0..1 of a colour packed as 0xRRGGBBAA (FreeCAD's colour parameters)."""
    return tuple(((packed >> shift) & 0xFF) / 255 for shift in (24, 16, 8))


def lac_alpha():
    return _group().GetFloat("LACAlpha", DEFAULTS["LACAlpha"])


def tcubic_auto():
    return _group().GetBool("TCubicAuto", DEFAULTS["TCubicAuto"])


def join_tolerances():
    """fa.joins' tolerances (mm, radians, fractions) from the page's (mm, degrees, per cent);
    an entry that is not positive gives the default."""
    def read(name):
        value = _group().GetFloat(name, DEFAULTS[name])
        return value if value > 0 else DEFAULTS[name]
    return {"position": read("JoinPositionTolerance"),
            "angle": math.radians(read("JoinAngleTolerance")),
            "curvature": read("JoinCurvatureTolerance") / 100,
            "slope": read("JoinSlopeTolerance") / 100}


def _pack(rgb):
    r, g, b = (int(round(255 * c)) for c in rgb)
    return (r << 24) | (g << 16) | (b << 8)
