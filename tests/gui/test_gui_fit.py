# SPDX-License-Identifier: LGPL-2.1-or-later
"""Runs gui_fit.py in FreeCAD's GUI under Xvfb with test_gui.py's runner."""
import os

import pytest

import test_gui

SCRIPT = os.path.join(test_gui.HERE, "gui_fit.py")


@pytest.fixture(scope="module")
def fit_result(tmp_path_factory):
    return test_gui.run_gui_script(SCRIPT, tmp_path_factory)


def test_fit_gui(fit_result):
    test_gui.assert_every_check_passed(fit_result)
    assert len(fit_result["checks"]) >= 20, sorted(fit_result["checks"])
