# SPDX-License-Identifier: LGPL-2.1-or-later
"""python3 -m freecad_aesthetic.check on files written here from known curves: the JSON
holds the edges' analysis and the joins' classes those curves have by construction, and the
exit code gates on --require."""
import json
import math
import os
import subprocess
import sys

import FreeCAD
import Part
import pytest

from freecad_aesthetic import check
from helpers import CORPUS, REPO

V = FreeCAD.Vector


def profile():
    """A line, a tangent arc (G1: curvature 0 -> 0.1), a tangent arc of another radius (G1),
    then a corner (G0) into a last line: an open wire of four edges."""
    line = Part.makeLine(V(-10, 0, 0), V(0, 0, 0))
    first = Part.ArcOfCircle(Part.Circle(V(0, 10, 0), V(0, 0, 1), 10), -math.pi / 2, 0).toShape()
    second = Part.ArcOfCircle(Part.Circle(V(5, 10, 0), V(0, 0, 1), 5), 0, math.pi / 2).toShape()
    corner = Part.makeLine(V(5, 15, 0), V(5, 25, 0))
    return Part.Wire([line, first, second, corner])


def run(*args):
    result = subprocess.run([sys.executable, "-m", "freecad_aesthetic.check", *args],
                            capture_output=True, text=True, timeout=300, cwd=REPO)
    return result.returncode, result.stdout, result.stderr


@pytest.fixture(scope="module")
def step_file(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("check") / "profile.step")
    profile().exportStep(path)
    return path


def test_the_json_report_holds_the_edges_and_the_joins_they_were_built_with(step_file,
                                                                             tmp_path):
    out = str(tmp_path / "report.json")
    page = str(tmp_path / "report.html")
    code, stdout, stderr = run(step_file, "--json", out, "--html", page)
    assert code == 0, stdout + stderr
    report = json.load(open(out))
    (result,) = report["files"]
    edges = result["edges"]
    assert len(edges) == 4 and all("error" not in e for e in edges)
    assert sorted(round(e["length"], 9) for e in edges) == sorted(
        round(x, 9) for x in (10.0, 10 * math.pi / 2, 5 * math.pi / 2, 10.0))
    assert all(e["monotone"] for e in edges) and sum(e["straight"] for e in edges) == 2
    classes = sorted(j["continuity"] for j in result["joins"])
    assert classes == ["G0", "G1", "G1"], result["joins"]
    corner = next(j for j in result["joins"] if j["continuity"] == "G0")
    assert corner["angle"] == pytest.approx(math.pi / 2, rel=1e-9)
    jumps = sorted(j["curvature_jump"] for j in result["joins"] if j["continuity"] == "G1")
    assert jumps == pytest.approx([0.5, 1.0], rel=1e-9)    # 0.1 -> 0.2; 0 -> 0.1
    assert "4 edges" in stdout and "G1 2" in stdout
    (chain,) = result["chains"]            # the wire as one curve: 3 jumps, 4 constant pieces
    assert len(chain["edges"]) == 4 and not chain["closed"] and not chain["monotone"]
    assert chain["length"] == pytest.approx(20 + 7.5 * math.pi, rel=1e-12)
    assert [f["kind"] for f in chain["features"]] == ["jump"] * 3
    assert all(f["at_join"] for f in chain["features"])
    assert [p["trend"] for p in chain["pieces"]] == ["constant"] * 4
    text = open(page).read()
    assert text.startswith("<!DOCTYPE html>") and "data:image/png;base64," in text


def test_require_fails_on_a_join_below_the_class_and_on_a_non_monotone_edge(step_file,
                                                                           tmp_path):
    code, stdout, _ = run(step_file, "--require", "g1")
    assert code == 1 and stdout.count("FAILED") == 1 and "G0, G1 required" in stdout
    assert run(step_file, "--require", "g0")[0] == 0
    wavy = Part.BSplineCurve()
    wavy.interpolate([V(x, math.sin(x), 0) for x in range(9)])
    path = str(tmp_path / "wavy.brep")
    wavy.toShape().exportBrep(path)
    code, stdout, _ = run(path, "--require", "monotone")
    assert code == 1 and "not monotone" in stdout
    assert run(path)[0] == 0


def test_an_unreadable_file_exits_2_and_says_why(tmp_path):
    missing = str(tmp_path / "nothing.step")
    code, _, stderr = run(missing)
    assert code == 2 and "cannot read" in stderr
    text_file = tmp_path / "notes.txt"
    text_file.write_text("no geometry")
    assert run(str(text_file))[0] == 2


def test_an_fcstd_document_is_checked_object_by_object(tmp_path):
    document = FreeCAD.newDocument("CheckDoc")
    try:
        wire = document.addObject("Part::Feature", "Profile")
        wire.Shape = profile()
        document.recompute()
        path = str(tmp_path / "doc.FCStd")
        document.saveAs(path)
    finally:
        FreeCAD.closeDocument(document.Name)
    assert check.main([path, "--json", str(tmp_path / "doc.json")]) == 0
    (result,) = json.load(open(tmp_path / "doc.json"))["files"]
    assert {e["name"].split(".")[0] for e in result["edges"]} == {"Profile"}
    assert sorted(j["continuity"] for j in result["joins"]) == ["G0", "G1", "G1"]
    assert os.path.exists(path)


def test_a_real_step_file_is_checked_whole(tmp_path):
    """bug32596_abc_0_13.step: 230 edges, lines converted to NURBS whose domain end rounded
    past the last knot (their end points were NaN, and the chain's plane failed)."""
    path = os.path.join(CORPUS, "bug32596_abc_0_13.step")
    assert check.main([path, "--json", str(tmp_path / "abc.json")]) == 0
    (result,) = json.load(open(tmp_path / "abc.json"))["files"]
    assert len(result["edges"]) > 200 and all("error" not in j for j in result["joins"])
    assert all(all(map(math.isfinite, j["point"])) for j in result["joins"])
    # Each face boundary as one curve: its pieces cover it end to end, its features lie on it.
    assert result["chains"] and sum(len(c["edges"]) for c in result["chains"]) >= 200
    for chain in result["chains"]:
        length = chain["length"]
        covered = sum(p["s1"] - p["s0"] for p in chain["pieces"])
        assert covered == pytest.approx(length, rel=1e-9, abs=1e-12), chain["wire"]
        assert all(-1e-9 * length <= f["s"] <= length * (1 + 1e-9) for f in chain["features"])
