"""The command line: every input kind, every output, and clean failures (exit 2)."""
from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios

import FreeCAD
import Part
import pytest

from supermodel_wb.cli import OUTPUT_SUFFIXES

from .conftest import REPO, corpus_assemblies, plate_with_hole

FLANGE_SCAD = """
difference() {
    cylinder(h = 12, r = 40, $fn = 96);
    translate([0, 0, -1]) cylinder(h = 14, r = 12, $fn = 64);
    for (i = [0 : 5]) rotate([0, 0, i * 60]) translate([28, 0, -1]) cylinder(h = 14, r = 4, $fn = 32);
}
"""


def run_cli(*args, cwd=REPO):
    return subprocess.run([sys.executable, "-m", "supermodel_wb.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def assert_all_outputs(folder, name):
    for suffix in OUTPUT_SUFFIXES:
        path = os.path.join(folder, name + suffix)
        assert os.path.getsize(path) > 0, path
    with open(os.path.join(folder, name + ".png"), "rb") as handle:
        assert handle.read(8) == b"\x89PNG\r\n\x1a\n"
    with open(os.path.join(folder, name + ".pdf"), "rb") as handle:
        assert handle.read(5) == b"%PDF-"
    with open(os.path.join(folder, name + ".dxf")) as handle:
        assert "ENTITIES" in handle.read()
    with open(os.path.join(folder, name + ".report.json")) as handle:
        return json.load(handle)


def assert_report_schema(report):
    assert set(report) >= {"input", "solid", "views", "dimensions", "timings_s", "warnings"}
    assert set(report["solid"]) >= {"faces", "edges", "volume", "bbox"}
    assert len(report["solid"]["bbox"]) == 6
    for view in report["views"]:
        assert set(view) >= {"name", "kind", "direction", "up", "scale", "sheet_position",
                             "decision"}
        assert view["kind"] in ("exterior", "section", "auxiliary", "pictorial")
        assert set(view["decision"]) >= {"algorithm", "evidence", "chosen", "alternatives"}
    assert report["timings_s"]["total"] > 0


@pytest.fixture
def step_file(tmp_path):
    path = str(tmp_path / "plate.step")
    plate_with_hole().exportStep(path)
    return path


def test_draw_step_writes_every_output(step_file, tmp_path):
    out = str(tmp_path / "out")
    run = run_cli("draw", step_file, "--out", out)
    assert run.returncode == 0, run.stderr
    report = assert_all_outputs(out, "plate")
    assert_report_schema(report)
    assert report["solid"]["faces"] == 7 and report["warnings"] == []
    # The plate's end view is normal to two surfaces only: rule 6.6.3 leaves it out.
    assert [v["name"] for v in report["views"]] == ["Front", "Top", "Isometric"]
    assert [r["arrow"] for r in report["view_selection"]["rejected"]] == ["X"]
    assert "drew plate.step" in run.stdout
    # Not a terminal: no progress line, nothing on stderr but what was there before.
    assert "\r" not in run.stderr and "supermodel:" not in run.stderr
    # The saved document holds the source, the page and the SuperModel object.
    doc = FreeCAD.openDocument(os.path.join(out, "plate.FCStd"))
    try:
        types = {o.TypeId for o in doc.Objects}
        assert {"Part::Feature", "TechDraw::DrawPage", "TechDraw::DrawViewPart"} <= types
        assert any(getattr(o, "Proxy", None).__class__.__name__ == "SuperModel"
                   for o in doc.Objects)
    finally:
        FreeCAD.closeDocument(doc.Name)
    svg = open(os.path.join(out, "plate.svg")).read()
    assert 'class="visible"' in svg and 'class="hidden"' in svg and 'class="centre"' in svg


def run_cli_on_a_terminal(*args, columns):
    """The command line with stderr on a pseudo-terminal ``columns`` wide (stdout piped):
    (exit code, stdout, every byte written to the terminal)."""
    terminal, child_end = pty.openpty()
    fcntl.ioctl(child_end, termios.TIOCSWINSZ, struct.pack("HHHH", 24, columns, 0, 0))
    with subprocess.Popen([sys.executable, "-m", "supermodel_wb.cli", *args], cwd=REPO,
                          stdout=subprocess.PIPE, stderr=child_end, text=True) as process:
        os.close(child_end)
        written = b""
        while True:  # read as it comes: a full terminal would block the command
            ready, _, _ = select.select([terminal], [], [], 600)
            try:
                chunk = os.read(terminal, 65536) if ready else b""
            except OSError:  # the command has ended and closed its end
                chunk = b""
            if not chunk:
                break
            written += chunk
        os.close(terminal)
        stdout = process.stdout.read()
        return process.wait(timeout=60), stdout, written.decode()


def test_a_terminal_shows_the_progress_on_one_line_cleared_at_the_end(step_file, tmp_path):
    code, stdout, terminal = run_cli_on_a_terminal("draw", step_file, "--out",
                                                   str(tmp_path / "out"), columns=60)
    assert code == 0, terminal
    assert "drew plate.step" in stdout and "supermodel:" not in stdout
    # Qt's complaint as TechDraw makes the page (FreeCAD's own, with or without a terminal).
    terminal = re.sub(r"QCoreApplication::applicationFilePath: [^\r\n]*\r\n", "", terminal)
    # One line written over: carriage returns, never a new line (the plate has no warning).
    assert "\n" not in terminal and terminal.count("\r") > 20, terminal
    shown = [line.rstrip() for line in terminal.split("\r")]
    assert all(len(line) < 60 for line in shown), max(shown, key=len)
    for stage in ("supermodel: model", "supermodel: drawing 0/6 > validate",
                  "supermodel: drawing 3/6 > project", "supermodel: drawing 5/6 > layout",
                  "supermodel: techdraw_page", "supermodel: svg", "supermodel: save"):
        assert stage in shown, (stage, shown)
    # Views placed one by one, with counts (cut to the terminal's 60 columns).
    assert any(line.startswith("supermodel: drawing 5/6 > layout > compose > placem")
               for line in shown), shown
    # Cleared at the end: spaces over the last line, the cursor back at its start.
    assert terminal.endswith("\r") and shown[-2] == "" and terminal.rstrip("\r")[-1] == " "


def test_draw_brep_fcstd_scad_and_csg(tmp_path):
    brep = str(tmp_path / "block.brep")
    Part.makeBox(30, 20, 10).exportBrep(brep)
    doc = FreeCAD.newDocument("Saved")
    feature = doc.addObject("Part::Feature", "Block")
    feature.Shape = plate_with_hole()
    fcstd = str(tmp_path / "saved_part.FCStd")
    doc.saveAs(fcstd)
    FreeCAD.closeDocument(doc.Name)
    scad = tmp_path / "flange.scad"
    scad.write_text(FLANGE_SCAD)
    csg = str(tmp_path / "flange_csg.csg")
    subprocess.run(["openscad", "-o", csg, str(scad)], check=True, capture_output=True)
    out = str(tmp_path / "out")
    for path, name, faces in ((brep, "block", 6), (fcstd, "saved_part", 7),
                              (str(scad), "flange", 3 + 1 + 6), (csg, "flange_csg", 10)):
        run = run_cli("draw", path, "--out", out)
        assert run.returncode == 0, (path, run.stderr)
        report = assert_all_outputs(out, name)
        assert report["solid"]["faces"] == faces, path


def test_several_solids_are_reported(tmp_path):
    path = str(tmp_path / "two.step")
    Part.makeCompound([Part.makeBox(5, 5, 5),
                       Part.makeBox(20, 20, 20, FreeCAD.Vector(30, 0, 0))]).exportStep(path)
    out = str(tmp_path / "out")
    run = run_cli("draw", path, "--out", out)
    assert run.returncode == 0, run.stderr
    report = assert_all_outputs(out, "two")
    assert report["solid"]["volume"] == pytest.approx(8000)
    assert any("largest" in w for w in report["warnings"])


def bad_inputs(tmp_path):
    text = tmp_path / "notes.txt"
    text.write_text("not a part")
    broken = tmp_path / "broken.step"
    broken.write_text("ISO-10303-21;\nthis is not STEP\n")
    bad_scad = tmp_path / "bad.scad"
    bad_scad.write_text("cube([10, 10, 10]")
    wire = tmp_path / "wire.brep"
    Part.makePolygon([FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 0, 0)]).exportBrep(str(wire))
    return [str(tmp_path / "missing.step"), str(text), str(broken), str(bad_scad), str(wire)]


def assert_refused(path, out) -> str:
    """Run ``draw`` on bad input ``path``: exit 2, one ``error:`` line naming the file, no
    output in ``out``. Returns the error output."""
    run = run_cli("draw", path, "--out", str(out))
    assert run.returncode == 2, (path, run.stdout, run.stderr)
    lines = [line for line in run.stderr.splitlines() if line.startswith("error:")]
    assert len(lines) == 1, (path, run.stderr)
    assert os.path.basename(path) in lines[0]
    assert not out.exists() or not os.listdir(out), path
    return run.stderr


def test_bad_input_exits_2_with_one_error_line_and_no_output(tmp_path):
    for path in bad_inputs(tmp_path):
        assert_refused(path, tmp_path / "out")


@pytest.mark.usefixtures("corpus")  # without the corpus: a failure saying how to get it
def test_assemblies_are_refused_with_a_message_that_says_what_to_do(tmp_path):
    assemblies = corpus_assemblies()
    assert len(assemblies) == 2, assemblies
    for path in assemblies:
        stderr = assert_refused(path, tmp_path / "out")
        assert "assembly" in stderr and "export the part" in stderr


def test_bad_option_exits_2(step_file, tmp_path):
    run = run_cli("draw", step_file, "--out", str(tmp_path / "out"), "--scale", "1:3")
    assert run.returncode == 2 and "error: bad option" in run.stderr
    assert not (tmp_path / "out").exists()


def test_run_executes_a_user_script_with_freecad_and_supermodel(tmp_path):
    script = tmp_path / "script.py"
    script.write_text(
        "import sys, FreeCAD, Part, supermodel_wb\n"
        "doc = FreeCAD.newDocument('S')\n"
        "box = doc.addObject('Part::Box', 'Box')\n"
        "doc.recompute()\n"
        "sm = supermodel_wb.make_drawing(doc, box, projection='third')\n"
        "print('page', sm.Page.TypeId, len([v for v in sm.Page.Views\n"
        "      if v.isDerivedFrom('TechDraw::DrawViewPart')]), sys.argv[1])\n"
    )
    launcher = os.path.join(REPO, "supermodel")
    run = subprocess.run([launcher, "run", str(script), "hello"], capture_output=True,
                         text=True, timeout=300, cwd=str(tmp_path))
    assert run.returncode == 0, run.stderr
    assert "page TechDraw::DrawPage 3 hello" in run.stdout
