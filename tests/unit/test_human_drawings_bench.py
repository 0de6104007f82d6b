"""The human-drawing bench (tests/bench/human_drawings.py) on a made-up report, and the
human sheets it reads (no FreeCAD)."""
import json
import os

import pytest

from tests.bench.dimension_match import DimensionValue
from tests.bench.human_drawings import compare, human_sheets, main, our_reports

HUMAN = [
    {"kind": "linear", "value": 60.0, "count": 1, "text": "60.00"},
    {"kind": "diameter", "value": 22.0, "count": 1, "text": "Ø22.00"},
    {"kind": "linear", "value": 2.0, "count": 1, "text": "2.00 X 45°",
     "values": [{"kind": "linear", "value": 2.0}, {"kind": "angle", "value": 45.0}]},
    {"kind": "linear", "value": 2.0, "count": 1, "text": "2.00 X 45°",
     "values": [{"kind": "linear", "value": 2.0}, {"kind": "angle", "value": 45.0}]},
    {"kind": "diameter", "value": 12.0, "count": 1, "text": "Ø12.00 THRU"},
]
OURS = [
    {"name": "d1", "kind": "linear", "value": 60.004, "count": 1, "text": "60",
     "values": [{"kind": "linear", "value": 60.004}]},
    {"name": "d2", "kind": "diameter", "value": 12.0, "count": 2, "text": "2× Ø12 ↧10",
     "values": [{"kind": "diameter", "value": 12.0}, {"kind": "linear", "value": 10.0}]},
    {"name": "d3", "kind": "radius", "value": 22.0, "count": 1, "text": "R22"},
]


def test_values_are_compared_by_kind_and_tolerance_each_counted_once():
    result = compare(HUMAN, OURS)
    assert result.shared == (DimensionValue("diameter", 12.0), DimensionValue("linear", 60.0))
    assert result.only_human == (DimensionValue("angle", 45.0), DimensionValue("diameter", 22.0),
                                 DimensionValue("linear", 2.0))
    # A radius 22 is not the human's diameter 22; the callout's depth 10 is a value we state.
    assert result.only_ours == (DimensionValue("linear", 10.0), DimensionValue("radius", 22.0))
    assert (result.human_count, result.our_count) == (5, 3)


def test_nothing_on_either_side():
    result = compare([], [])
    assert result.shared == result.only_human == result.only_ours == ()


def write_report(out, step, dimensions):
    folder = out / step.replace("/", "__")
    folder.mkdir(parents=True)
    (folder / "part.report.json").write_text(json.dumps({"dimensions": dimensions}))


def test_reports_are_found_in_the_drawing_snapshot_layout(tmp_path):
    step = "parts/ratchet-and-pawl-mechanism/sleeve.STEP"
    write_report(tmp_path, step, OURS)
    assert our_reports(str(tmp_path), step) == [{"dimensions": OURS}]
    assert our_reports(str(tmp_path), "parts/elsewhere.STEP") == []


def test_main_prints_a_table_per_drawn_sheet_and_totals(tmp_path, capsys):
    write_report(tmp_path, "parts/ratchet-and-pawl-mechanism/sleeve.STEP", OURS)
    assert main(["human_drawings.py", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "### sleeve\n\n| | human | ours |" in out
    assert "skipped: not drawn in" in out
    assert "skipped: no dimensions on the sheet" in out
    assert "## Totals" in out


@pytest.mark.parametrize("name,sheet", sorted(human_sheets().items()))
def test_every_human_sheet_is_well_formed(name, sheet):
    assert sheet["pdf"].endswith(name + ".pdf")
    steps = sheet.get("steps") or [sheet["step"]]
    assert sheet["step"] is None or sheet["step"] in steps
    for step in filter(None, steps):
        assert step.lower().endswith(".step")
    for dim in sheet["dimensions"]:
        assert dim["kind"] in ("linear", "diameter", "radius", "angle")
        assert dim["value"] > 0 and dim["count"] >= 1 and dim["text"]
        for value in dim.get("values", []):
            assert value["kind"] in ("linear", "diameter", "radius", "angle")
    assert isinstance(sheet["notes"], str)


def test_all_eighteen_corpus_pdfs_have_a_sheet():
    assert len(human_sheets()) == 18
    assert all(os.path.basename(s["pdf"]) == n + ".pdf" for n, s in human_sheets().items())
