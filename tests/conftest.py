"""Puts the repository and, where installed, FreeCAD's Python modules on sys.path."""
import glob
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
for lib in (os.environ.get("FREECAD_LIB"), *sorted(glob.glob("/usr/lib/freecad*/lib")),
            "/usr/lib/freecad-python3/lib"):
    if lib and os.path.isdir(lib) and lib not in sys.path:
        sys.path.append(lib)
        break
