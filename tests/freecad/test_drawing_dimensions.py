"""The drawing's dimensions on the TechDraw page (issues 13 item 8, 14 item 7): every
dimension of the report is a native DrawViewDimension whose own measure, after the saved
file is opened again and its views projected again, is the value the report states, whose
references still name the geometry the report says it measures, and whose text sits where
our placement put it."""
from __future__ import annotations

import json
import os
from typing import NamedTuple

import FreeCAD
import numpy as np
import pytest

import supermodel_wb
from supermodel_wb.loaders import load_part
from supermodel_wb.techdraw_page import wait_for_views
from tests.dimension_expectations import expected_dimensions, missing, stated_twice
from tests.legibility_recheck import assert_agrees, assert_legible

from .conftest import REPO, example_files
from .page_geometry import POSITION_TOLERANCE_MM, ViewFrame, expected_xy, reference_mismatch

EXAMPLES_DIR = os.path.join(REPO, "resources", "examples")
with open(os.path.join(EXAMPLES_DIR, "manifest.json"), encoding="utf-8") as manifest:
    OBJECTS = {e["file"].rsplit(".", 1)[0]: e["object"] for e in json.load(manifest)["examples"]
               if e["file"].endswith(".FCStd")}
#: Every example part.
EXAMPLES = tuple(os.path.basename(f).rsplit(".", 1)[0] for f in example_files())
#: What the page does not carry, and why. What TechDraw 0.20 cannot carry: the inclined
#: bracket's tapped hole runs along y, which no view looks along, so its note is on the
#: section seeing it side on; its chamfer's leg runs along x, oblique in every view that
#: shows it; the inclined lug's hole runs along its slope, seen side on in every view.
#: Not yet right in the scheme: the section block's Ø8 hole from the top is noted on
#: SECTION B-B, whose cut (z = 12) takes the hole away.
NOT_ON_PAGE = {"fig6_2_bracket": {"hole.1", "chamfer.1"}, "fig6_7_inclined_lug": {"hole.1"},
               "fig7_3_section_block": {"hole.3"}}


class Reopened(NamedTuple):
    part: str
    report: dict
    doc: object
    #: Where our layout put each view's model origin on the sheet, by view name.
    layout_origins: dict


@pytest.fixture(scope="module", params=EXAMPLES)
def reopened(request, tmp_path_factory) -> Reopened:
    """An example part drawn, saved, closed and reopened (:func:`_drawn_and_reopened`)."""
    doc = FreeCAD.openDocument(os.path.join(EXAMPLES_DIR, f"{request.param}.FCStd"))
    yield from _drawn_and_reopened(request.param, doc, doc.getObject(OBJECTS[request.param]),
                                   tmp_path_factory)


def _drawn_and_reopened(name: str, doc, obj, tmp_path_factory):
    """``obj`` drawn, its document saved, closed and reopened, every view of its page then
    projected again (touched, as an edit of the part would), and recomputed: TechDraw's
    index references (Edge3, Vertex5) name whatever the new projection numbers so."""
    result = supermodel_wb.build_drawing(doc, obj)
    saved = os.path.join(str(tmp_path_factory.mktemp("dimensions")), f"{name}.FCStd")
    doc.saveAs(saved)
    page_name = result.page.Name
    FreeCAD.closeDocument(doc.Name)
    doc = FreeCAD.openDocument(saved)
    page = doc.getObject(page_name)
    for view in page.Views:
        if view.isDerivedFrom("TechDraw::DrawViewPart"):
            view.touch()
    doc.recompute()
    wait_for_views(page)
    yield Reopened(name, result.report, doc,
                   {view.name: view.position for view in result.drawing.views})
    FreeCAD.closeDocument(doc.Name)


#: Holes along a rail, each located from its left end: a running dimension.
RAIL_HOLES_X = (12.0, 25.0, 41.0, 55.0, 62.0, 80.0, 96.0, 103.0, 121.0)


@pytest.fixture(scope="module")
def rail(tmp_path_factory) -> Reopened:
    """A rail 135 x 24 x 8 with nine Ø5 through holes at uneven pitches along it."""
    import Part
    doc = FreeCAD.newDocument("Rail")
    solid = Part.makeBox(135.0, 24.0, 8.0)
    for x in RAIL_HOLES_X:
        solid = solid.cut(Part.makeCylinder(2.5, 8.0, FreeCAD.Vector(x, 12.0, 0.0)))
    obj = doc.addObject("Part::Feature", "Rail")
    obj.Shape = solid
    doc.recompute()
    yield from _drawn_and_reopened("rail", doc, obj, tmp_path_factory)


def test_a_running_dimension_is_on_the_page_each_member_native_and_in_place(rail):
    running = [e for e in rail.report["dimensions"] if e["placement"] == "running"]
    assert len(running) >= len(RAIL_HOLES_X)
    assert len({e["run"]["name"] for e in running}) >= 1
    assert sum(e["run"]["origin_circle"] is not None for e in running) >= 1
    assert rail.report["legibility"]["legible"], rail.report["legibility"]["details"]
    assert_agrees(rail.report)
    # The checks every example's page passes, on the rail's.
    test_techdraws_measure_is_the_reports_value_after_reopening(rail)
    test_references_still_name_what_the_report_measures_after_reopening(rail)
    test_each_text_sits_where_our_placement_put_it_after_reopening(rail)


def _on_page(reopened: Reopened):
    """(report entry, its DrawViewDimension) for every dimension on the page."""
    return [(entry, reopened.doc.getObject(entry["techdraw"]))
            for entry in reopened.report["dimensions"] if entry["techdraw"]]


def test_every_dimension_is_on_the_page_or_said_why(reopened):
    part, report = reopened.part, reopened.report
    assert report["dimensions"], "the drawing states no dimension"
    left_off = {d["name"] for d in report["dimensions"] if d["techdraw"] is None}
    assert left_off == NOT_ON_PAGE.get(part, set())
    for name in left_off:
        assert any(f"dimension {name} is not on the TechDraw page" in w
                   for w in report["warnings"])


def test_techdraws_measure_is_the_reports_value_after_reopening(reopened):
    for entry, dimension in _on_page(reopened):
        assert dimension.TypeId == "TechDraw::DrawViewDimension"
        assert dimension.getRawValue() == pytest.approx(entry["value"], abs=1e-6), entry["name"]


def test_references_still_name_what_the_report_measures_after_reopening(reopened):
    """A distance's vertices lie at its ends along its axis (or either side of a circle
    seen side on), a diameter's or radius's edge is its circle, an angle's edges lie on
    its lines or its three vertices at its ends and apex; stand-ins included."""
    mismatches = {entry["name"]: reference_mismatch(dimension, entry)
                  for entry, dimension in _on_page(reopened)}
    assert {name: why for name, why in mismatches.items() if why} == {}


def test_each_text_sits_where_our_placement_put_it_after_reopening(reopened):
    """X/Y is the centre of the report's text box, from where TechDraw draws the view's
    model origin (see techdraw_scheme): a note on a leader's too, on its shoulder."""
    frames, misplaced = {}, {}
    for entry, dimension in _on_page(reopened):
        view = dimension.References2D[0][0]
        frame = frames.setdefault(view.Name, ViewFrame.of(view))
        wanted = expected_xy(entry, frame, reopened.layout_origins[entry["view"]])
        got = np.array([dimension.X.Value, dimension.Y.Value])
        if np.linalg.norm(got - wanted) > POSITION_TOLERANCE_MM:
            misplaced[entry["name"]] = (tuple(got.round(3)), tuple(wanted.round(3)))
    assert misplaced == {}


def test_each_example_is_legible_by_the_report_and_by_the_recheck(reopened):
    """Issue 14's done-when on the examples: no text on text, no text struck, no crossing
    dimension lines, no text off the frame (nor a dimension line through an outline),
    as the report says and as the recheck finds from the report's geometry alone."""
    assert_agrees(reopened.report)
    assert_legible(reopened.report)


def test_the_openscad_flange_is_legible_by_the_report_and_by_the_recheck():
    part = load_part(os.path.join(EXAMPLES_DIR, "flange.scad"))
    try:
        report = supermodel_wb.build_drawing(part.doc, part.obj).report
    finally:
        FreeCAD.closeDocument(part.doc.Name)
    assert_agrees(report)
    assert_legible(report)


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
