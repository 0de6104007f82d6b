"""The drawing's dimensions on the TechDraw page (issue 13 item 8): every dimension of the
report is a native DrawViewDimension whose own measure, after the saved file is opened
again and recomputed, is the value the report states."""
from __future__ import annotations

import json
import os

import FreeCAD
import pytest

import supermodel_wb
from supermodel_wb.techdraw_page import wait_for_views

from .conftest import REPO

EXAMPLES_DIR = os.path.join(REPO, "resources", "examples")
with open(os.path.join(EXAMPLES_DIR, "manifest.json"), encoding="utf-8") as manifest:
    OBJECTS = {e["file"].rsplit(".", 1)[0]: e["object"] for e in json.load(manifest)["examples"]
               if e["file"].endswith(".FCStd")}
#: The issue's own test parts and two of the thesis's.
EXAMPLES = ("counterbored_plate", "stepped_block", "ribbed_bracket", "turned_shaft",
            "fig10_1_pear_plate", "mounting_plate", "fig6_2_bracket")


@pytest.fixture(scope="module", params=EXAMPLES)
def reopened(request, tmp_path_factory):
    """(report, the reopened document) for an example part drawn, saved and reopened."""
    doc = FreeCAD.openDocument(os.path.join(EXAMPLES_DIR, f"{request.param}.FCStd"))
    result = supermodel_wb.build_drawing(doc, doc.getObject(OBJECTS[request.param]))
    saved = os.path.join(str(tmp_path_factory.mktemp("dimensions")), f"{request.param}.FCStd")
    doc.saveAs(saved)
    page_name = result.page.Name
    FreeCAD.closeDocument(doc.Name)
    doc = FreeCAD.openDocument(saved)
    doc.recompute()
    wait_for_views(doc.getObject(page_name))
    yield result.report, doc
    FreeCAD.closeDocument(doc.Name)


def test_every_dimension_is_on_the_page(reopened):
    report, _ = reopened
    assert report["dimensions"], "the drawing states no dimension"
    missing = [d["name"] for d in report["dimensions"] if d["techdraw"] is None]
    assert missing == []


def test_techdraws_measure_is_the_reports_value_after_reopening(reopened):
    report, doc = reopened
    for entry in report["dimensions"]:
        dimension = doc.getObject(entry["techdraw"])
        assert dimension.TypeId == "TechDraw::DrawViewDimension"
        assert dimension.getRawValue() == pytest.approx(entry["value"], abs=1e-6), entry["name"]
