"""The hidden-line cross-check: TechDraw's two projections agree in our frame; the command."""
from __future__ import annotations

import json
import subprocess
import sys

import FreeCAD
import Part
import pytest

from algorithms.drawing.primitives import LineKind
from algorithms.drawing.views import ViewSpec
from supermodel_wb.crosscheck import (
    DrawViewPartSession,
    crosscheck,
    crosscheck_views,
    hlr_summary,
    projectex_stand_in,
    write_overlays,
)

from .conftest import REPO, plate_with_hole

VIEWS = ("Front", "Top", "Isometric")


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "supermodel_wb.cli", *args], cwd=REPO,
                          capture_output=True, text=True, timeout=600)


def off_centre_part() -> Part.Shape:
    """An L-block away from the origin with two holes off its centre: any error in the
    DrawViewPart frame (centring, y flip, x direction) shows."""
    solid = Part.makeBox(80, 50, 30, FreeCAD.Vector(10, 20, 5))
    solid = solid.cut(Part.makeBox(40, 50, 15, FreeCAD.Vector(50, 20, 20)))
    solid = solid.cut(Part.makeCylinder(6, 30, FreeCAD.Vector(25, 35, 5)))
    solid = solid.cut(Part.makeCylinder(5, 90, FreeCAD.Vector(0, 58, 12), FreeCAD.Vector(1, 0, 0)))
    return solid.removeSplitter()


def specs(names=VIEWS):
    return [s for s in crosscheck_views() if s.name in names]


def test_views_are_the_drawing_s_plus_the_principal_six():
    names = [s.name for s in crosscheck_views()]
    assert names == ["Front", "Top", "Left", "Isometric", "Rear", "Bottom", "Right"]
    directions = {tuple(round(v) for v in s.direction) for s in crosscheck_views()
                  if s.name != "Isometric"}
    assert len(directions) == 6


@pytest.mark.parametrize("make", [plate_with_hole, off_centre_part])
def test_projectex_and_drawviewpart_agree_in_our_frame(make):
    checks = crosscheck(make(), specs())
    assert [c.spec.name for c in checks] == list(VIEWS)
    for check in checks:
        record = check.as_dict()["projectex_vs_drawviewpart"]
        assert record["visible"]["projectex_length"] > 0
        for kind in ("visible", "hidden"):
            shares = record[kind]
            # As drawn: a hidden line under a visible one is merged away in both.
            if shares["projectex_length"] == shares["drawviewpart_length"] == 0:
                continue
            assert shares["projectex_in_drawviewpart"] >= 0.995, (check.spec.name, kind, shares)
            assert shares["drawviewpart_in_projectex"] >= 0.995, (check.spec.name, kind, shares)
        assert check.time_projectex_s > 0 and check.time_drawviewpart_s > 0


def test_a_wrong_frame_would_be_caught():
    """Mirrored x for DrawViewPart (XDirection flipped) must disagree with projectEx."""
    solid = off_centre_part()
    spec = specs(("Top",))[0]
    mirrored = ViewSpec("Top", spec.kind, spec.direction,
                        tuple(-v for v in spec.right), spec.up)
    with DrawViewPartSession(solid) as session:
        dvp, _ = session.project(mirrored)
    from algorithms.hidden_lines.agreement import agreement
    from supermodel_wb.projection import project_view

    theirs = project_view(solid, spec).curves
    assert agreement(theirs, dvp, LineKind.VISIBLE).a_in_b.share < 0.9


def test_stand_in_ours_agrees_fully_and_overlays_are_pngs(tmp_path):
    checks = crosscheck(plate_with_hole(), specs(("Front",)), projectex_stand_in,
                        drawviewpart=False)
    record = checks[0].as_dict()
    assert record["visible"]["ours_in_theirs"] == 1.0
    assert record["hidden"]["theirs_in_ours"] == 1.0
    assert record["time_drawviewpart_s"] is None
    written = write_overlays(checks, str(tmp_path))
    pngs = [p for p in written if p.endswith(".png")]
    assert pngs and all(open(p, "rb").read(8) == b"\x89PNG\r\n\x1a\n" for p in pngs)


def test_hlr_summary_for_the_report():
    summary = hlr_summary(plate_with_hole(), specs(("Top",)), ours=projectex_stand_in)
    entry = summary["Top"]
    assert entry["visible"]["ours_in_theirs"] == 1.0 and entry["tolerance_mm"] == 0.05
    assert {"time_ours_s", "time_projectex_s", "time_drawviewpart_s"} <= set(entry)
    json.dumps(summary)


def test_crosscheck_command_json_and_overlays(tmp_path):
    part = tmp_path / "plate.brep"
    plate_with_hole().exportBrep(str(part))
    out = tmp_path / "overlays"
    result = run_cli("crosscheck", str(part), "--json", "--out", str(out))
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    names = [v["name"] for v in report["views"]]
    assert names == [s.name for s in crosscheck_views()]
    for view in report["views"]:
        assert {"name", "direction", "visible", "hidden", "time_ours_s", "time_projectex_s",
                "time_drawviewpart_s"} <= set(view)
        for kind in ("visible", "hidden"):
            assert {"ours_in_theirs", "theirs_in_ours"} <= set(view[kind])
            for share in (view[kind]["ours_in_theirs"], view[kind]["theirs_in_ours"]):
                assert share is None or 0.0 <= share <= 1.0
            assert view["projectex_vs_drawviewpart"][kind]["projectex_in_drawviewpart"] >= 0.995
        assert len(view["direction"]) == 3
        with open(out / f"{view['name']}.png", "rb") as handle:
            assert handle.read(8) == b"\x89PNG\r\n\x1a\n"


def test_crosscheck_command_table(tmp_path):
    part = tmp_path / "plate.brep"
    plate_with_hole().exportBrep(str(part))
    result = run_cli("crosscheck", str(part), "--out", str(tmp_path / "o"))
    assert result.returncode == 0, result.stderr
    assert "Isometric" in result.stdout and "hidden" in result.stdout


@pytest.mark.parametrize("name", ["missing.step", "notes.txt"])
def test_crosscheck_bad_input_exits_2(tmp_path, name):
    path = tmp_path / name
    if name.endswith(".txt"):
        path.write_text("not a part")
    result = run_cli("crosscheck", str(path), "--json", "--out", str(tmp_path / "o"))
    assert result.returncode == 2
    assert result.stderr.strip().splitlines()[-1].startswith("error: ")
    assert not (tmp_path / "o").exists()
