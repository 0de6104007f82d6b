"""The drawing's dimensions on the TechDraw page (issue 13 item 8): every dimension of the
report is a native DrawViewDimension whose own measure, after the saved file is opened
again and recomputed, is the value the report states."""
from __future__ import annotations

import glob
import json
import os

import FreeCAD
import pytest

import supermodel_wb
from supermodel_wb.loaders import load_part
from supermodel_wb.techdraw_page import wait_for_views
from tests.dimension_expectations import expected_dimensions, missing, stated_twice
from tests.legibility_recheck import assert_agrees

from .conftest import REPO

EXAMPLES_DIR = os.path.join(REPO, "resources", "examples")
with open(os.path.join(EXAMPLES_DIR, "manifest.json"), encoding="utf-8") as manifest:
    OBJECTS = {e["file"].rsplit(".", 1)[0]: e["object"] for e in json.load(manifest)["examples"]
               if e["file"].endswith(".FCStd")}
#: The issue's own test parts and two of the thesis's.
EXAMPLES = ("counterbored_plate", "stepped_block", "ribbed_bracket", "turned_shaft",
            "fig10_1_pear_plate", "mounting_plate", "fig6_2_bracket")
#: What TechDraw 0.20 cannot carry, and why: the inclined bracket's tapped hole runs
#: along y, which no view looks along, so its note is on the section seeing it side on;
#: its chamfer's leg runs along x, oblique in every view that shows it.
NOT_ON_PAGE = {"fig6_2_bracket": {"hole.1", "chamfer.1"}}
#: The examples ``reopened`` does not draw: drawn once here, for the legibility recheck.
OTHER_EXAMPLES = sorted(
    os.path.basename(p) for p in glob.glob(os.path.join(EXAMPLES_DIR, "*.FCStd"))
    + glob.glob(os.path.join(EXAMPLES_DIR, "*.scad"))
    if os.path.basename(p).rsplit(".", 1)[0] not in EXAMPLES)


@pytest.fixture(scope="module", params=EXAMPLES)
def reopened(request, tmp_path_factory):
    """(part, report, the reopened document) for an example part drawn, saved and reopened."""
    doc = FreeCAD.openDocument(os.path.join(EXAMPLES_DIR, f"{request.param}.FCStd"))
    result = supermodel_wb.build_drawing(doc, doc.getObject(OBJECTS[request.param]))
    saved = os.path.join(str(tmp_path_factory.mktemp("dimensions")), f"{request.param}.FCStd")
    doc.saveAs(saved)
    page_name = result.page.Name
    FreeCAD.closeDocument(doc.Name)
    doc = FreeCAD.openDocument(saved)
    doc.recompute()
    wait_for_views(doc.getObject(page_name))
    yield request.param, result.report, doc
    FreeCAD.closeDocument(doc.Name)


def test_every_dimension_is_on_the_page_or_said_why(reopened):
    part, report, _ = reopened
    assert report["dimensions"], "the drawing states no dimension"
    left_off = {d["name"] for d in report["dimensions"] if d["techdraw"] is None}
    assert left_off == NOT_ON_PAGE.get(part, set())
    for name in left_off:
        assert any(f"dimension {name} is not on the TechDraw page" in w
                   for w in report["warnings"])


def test_techdraws_measure_is_the_reports_value_after_reopening(reopened):
    _, report, doc = reopened
    for entry in (d for d in report["dimensions"] if d["techdraw"]):
        dimension = doc.getObject(entry["techdraw"])
        assert dimension.TypeId == "TechDraw::DrawViewDimension"
        assert dimension.getRawValue() == pytest.approx(entry["value"], abs=1e-6), entry["name"]


def test_the_legibility_recheck_finds_what_the_report_says(reopened):
    _, report, _ = reopened
    assert_agrees(report)


@pytest.mark.parametrize("file_name", OTHER_EXAMPLES)
def test_the_legibility_recheck_finds_what_the_report_says_on_the_other_examples(file_name):
    part = load_part(os.path.join(EXAMPLES_DIR, file_name))
    try:
        assert_agrees(supermodel_wb.build_drawing(part.doc, part.obj).report)
    finally:
        FreeCAD.closeDocument(part.doc.Name)


@pytest.mark.parametrize("part", ("counterbored_plate", "stepped_block", "ribbed_bracket",
                                  "turned_shaft", "fig10_1_pear_plate"))
def test_a_draughtsman_finds_every_size_and_location_once(part):
    doc = FreeCAD.openDocument(os.path.join(EXAMPLES_DIR, f"{part}.FCStd"))
    try:
        report = supermodel_wb.build_drawing(doc, doc.getObject(OBJECTS[part])).report
    finally:
        FreeCAD.closeDocument(doc.Name)
    assert missing(expected_dimensions(part), report["dimensions"]) == []
    assert stated_twice(report["dimensions"]) == []
    assert report["dimensioning"]["undetermined"] == []
    assert report["dimensioning"]["redundant"] == []


def test_dimensions_can_be_left_off_or_written_to_asme_in_inches(doc, plate):
    assert supermodel_wb.build_drawing(doc, plate, dimensions=False).report["dimensions"] == []
    report = supermodel_wb.build_drawing(doc, plate, standard="asme", units="inch").report
    texts = [d["text"] for d in report["dimensions"]]
    assert "∅.787 THRU" in texts                   # the Ø20 hole, ASME's symbol, inches
    hole = next(d for d in report["dimensions"] if d["text"] == "∅.787 THRU")
    assert hole["value"] == 20.0 and hole["unit"] == "inch"   # report values stay in mm


def test_a_bad_dimensioning_option_says_what_to_use(doc, plate):
    with pytest.raises(supermodel_wb.SuperModelError, match="use 'iso'"):
        supermodel_wb.build_drawing(doc, plate, standard="din")
    assert doc.Objects == [plate]
