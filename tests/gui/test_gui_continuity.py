# SPDX-License-Identifier: LGPL-2.1-or-later
"""Runs gui_continuity.py in FreeCAD's GUI under Xvfb with test_gui.py's runner."""
import os

import pytest

import test_gui

SCRIPT = os.path.join(test_gui.HERE, "gui_continuity.py")


@pytest.fixture(scope="module")
def continuity_result(tmp_path_factory):
    return test_gui.run_gui_script(SCRIPT, tmp_path_factory)


def test_continuity_gui(continuity_result):
    test_gui.assert_every_check_passed(continuity_result)
    assert len(continuity_result["checks"]) >= 20, sorted(continuity_result["checks"])
