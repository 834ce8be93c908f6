# SPDX-License-Identifier: LGPL-2.1-or-later
"""The user's length unit, from FreeCAD's unit schema (Edit > Preferences > General > Units):
what the GUI's summaries, plots and panels show lengths and curvatures in.  Model values
stay in millimetres, FreeCAD's internal length unit."""
import FreeCAD

SYMBOLS = {'"': "in", "'": "ft"}     # schema symbols that read badly in labels


def user_length_unit(magnitude=1.0):
    """(name, millimetres per unit) in which the current schema shows a length of about
    `magnitude` mm (schemas pick by size: Standard shows 100 mm in mm, 100 m in m)."""
    units = FreeCAD.Units
    _, factor, name = units.schemaTranslate(units.Quantity(max(abs(magnitude), 1e-12),
                                                           units.Length), units.getSchema())
    return SYMBOLS.get(name, name), float(factor)


def user_length(value):
    """A length in mm as the user's unit schema shows it (with its unit)."""
    return FreeCAD.Units.Quantity(float(value), FreeCAD.Units.Length).UserString
