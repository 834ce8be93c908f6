# SPDX-License-Identifier: LGPL-2.1-or-later
"""Runs gui_fairing.py in FreeCAD's GUI under Xvfb with test_gui.py's runner."""
import os

import pytest

import test_gui

SCRIPT = os.path.join(test_gui.HERE, "gui_fairing.py")


@pytest.fixture(scope="module")
def fairing_result(tmp_path_factory):
    return test_gui.run_gui_script(SCRIPT, tmp_path_factory)


def test_fairing_gui(fairing_result):
    test_gui.assert_every_check_passed(fairing_result)
    assert len(fairing_result["checks"]) >= 20, sorted(fairing_result["checks"])
