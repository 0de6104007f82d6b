"""A dimensioning scheme's items as native TechDraw dimensions
(``techdraw_scheme.add_scheme_dimensions``).

A 120 x 80 x 20 plate, drawn at 2:1, with a dia 20 through hole at (30, 40), four
counterbored holes (dia 9 through, counterbore dia 15 deep 9) 12 mm in from its corners
and a dia 24 boss 15 high at (80, 40) on top. Hand-written scheme items are added, the
document saved, closed, reopened and recomputed, its views projected again: TechDraw's own
measure of each (``getRawValue()``) must then equal the item's measure, its references
name the geometry the item measures, and its text show the callout.
"""
from __future__ import annotations

import math
import os

import FreeCAD
import Part
import pytest

from algorithms.annotation.callouts import (
    HoleNote,
    Tolerance,
    chamfer_callout,
    dimension_callout,
    hole_callout,
)
from algorithms.decisions.records import DecisionRecord, Dimensioned
from algorithms.dimensioning.items import DimensionItem, Source
from algorithms.drawing.primitives import Dimension, DimensionKind
from algorithms.features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from algorithms.output.dimension_report import measure_record
from supermodel_wb import techdraw_dimensions, techdraw_scheme
from supermodel_wb.techdraw_dimensions import _view_frame, reference_drift
from supermodel_wb.techdraw_page import wait_for_views
from supermodel_wb.techdraw_scheme import add_scheme_dimensions, dimension_request, dimension_xy

from .page_geometry import reference_mismatch
from .test_techdraw_dimensions import SCALE, X_AXIS, Z_AXIS, make_page

V = FreeCAD.Vector
LENGTH, WIDTH, THICKNESS = 120.0, 80.0, 20.0
HOLE_CENTRE, HOLE_RADIUS = (30.0, 40.0), 10.0
BOSS_CENTRE, BOSS_RADIUS, BOSS_HEIGHT = (80.0, 40.0), 12.0, 15.0
CORNER_INSET = 12.0
COUNTERBORED = HoleNote(9.0, count=4, through=True, counterbore_diameter=15.0,
                        counterbore_depth=9.0)
TEXT_HEIGHT = 3.5

pytestmark = pytest.mark.xdist_group("techdraw_scheme_pages")


def scheme_plate() -> Part.Shape:
    plate = Part.makeBox(LENGTH, WIDTH, THICKNESS)
    plate = plate.fuse(Part.makeCylinder(BOSS_RADIUS, BOSS_HEIGHT, V(*BOSS_CENTRE, THICKNESS)))
    plate = plate.cut(Part.makeCylinder(HOLE_RADIUS, THICKNESS, V(*HOLE_CENTRE, 0)))
    floor = THICKNESS - COUNTERBORED.counterbore_depth
    for x in (CORNER_INSET, LENGTH - CORNER_INSET):
        for y in (CORNER_INSET, WIDTH - CORNER_INSET):
            plate = plate.cut(Part.makeCylinder(COUNTERBORED.diameter / 2, THICKNESS, V(x, y, 0)))
            plate = plate.cut(Part.makeCylinder(COUNTERBORED.counterbore_diameter / 2,
                                                COUNTERBORED.counterbore_depth, V(x, y, floor)))
    return plate.removeSplitter()


def item(name, view, measure, callout, leader=False) -> DimensionItem:
    return DimensionItem(name, callout, view, (), measure, Source("geometry", "test"),
                         DecisionRecord(Dimensioned.LOCATION), leader=leader)


TOP_FACE_CORNER = (0.0, 0.0, THICKNESS)


def _angle_to_hole() -> float:
    """The angle at the top face's corner from the X edge to the hole's centre."""
    return math.degrees(math.atan2(HOLE_CENTRE[1], HOLE_CENTRE[0]))
HOLE = CircleMeasure((*HOLE_CENTRE, THICKNESS), Z_AXIS, HOLE_RADIUS)
BOSS_TOP = CircleMeasure((*BOSS_CENTRE, THICKNESS + BOSS_HEIGHT), Z_AXIS, BOSS_RADIUS)
#: item, TechDraw Type, FormatSpec, Arbitrary, what TechDraw measures
ADDED = {
    "length": (item("length", "Front", LinearMeasure(X_AXIS, ((0, 0, 0), (LENGTH, 0, 0))),
                    dimension_callout("linear", LENGTH, tolerance=Tolerance(0.1, -0.2))),
               "DistanceX", "%.0f", False, LENGTH),
    "hole_location": (item("hole_location", "Top", LinearMeasure(
        X_AXIS, (TOP_FACE_CORNER, (*HOLE_CENTRE, THICKNESS))),
        dimension_callout("linear", HOLE_CENTRE[0])), "DistanceX", "%.0f", False, 30.0),
    "hole_diameter": (item("hole_diameter", "Top", HOLE, dimension_callout("diameter", 20.0)),
                      "Diameter", "Ø%.0f", False, 20.0),
    # The whole hole note is the Diameter's text, TechDraw printing the diameter.
    "counterbored": (item("counterbored", "Top", CircleMeasure(
        (CORNER_INSET, CORNER_INSET, THICKNESS - COUNTERBORED.counterbore_depth), Z_AXIS,
        COUNTERBORED.diameter / 2), hole_callout(COUNTERBORED), leader=True),
        "Diameter", "4× Ø%.0f THRU ⌴Ø15 ↧9", False, COUNTERBORED.diameter),
    # A chamfer note states no diameter: its text is Arbitrary, on the hole's circle.
    "hole_chamfer": (item("hole_chamfer", "Top", HOLE, chamfer_callout(1.5), leader=True),
                     "Diameter", "1.5×45°", True, 20.0),
    # The boss seen from the front: across its silhouette at its top.
    "boss_diameter": (item("boss_diameter", "Front", BOSS_TOP,
                           dimension_callout("diameter", 2 * BOSS_RADIUS)),
                      "DistanceX", "Ø%.0f", False, 2 * BOSS_RADIUS),
    "corner_angle": (item("corner_angle", "Top", AngleMeasure(
        ((TOP_FACE_CORNER, (LENGTH, 0.0, THICKNESS)), (TOP_FACE_CORNER, (0.0, WIDTH, THICKNESS))),
        90.0), dimension_callout("angle", 90.0)), "Angle", "%.0f", False, 90.0),
    # A hole's silhouette is hidden in the front view, and hidden lines have no vertices:
    # the dimension ends at stand-ins, cosmetic vertices TechDraw projects (not shown).
    "hole_side_on": (item("hole_side_on", "Front", HOLE, dimension_callout("diameter", 20.0)),
                     "DistanceX", "Ø%.0f", False, 20.0),
    "no_vertex": (item("no_vertex", "Front", LinearMeasure(X_AXIS, ((0, 0, 0), (50.0, 0, 0))),
                       dimension_callout("linear", 50.0)), "DistanceX", "%.0f", False, 50.0),
    # An angle whose leg is no edge of the view: three points, the second its apex.
    "centre_angle": (item("centre_angle", "Top", AngleMeasure(
        ((TOP_FACE_CORNER, (LENGTH, 0.0, THICKNESS)),
         (TOP_FACE_CORNER, (*HOLE_CENTRE, THICKNESS))),
        _angle_to_hole()), dimension_callout("angle", _angle_to_hole())),
        "Angle3Pt", "%.2f", False, _angle_to_hole()),
}
#: item, what the reason says
NOT_ADDED = {
    "no_view": (item("no_view", "Auxiliary A", HOLE, dimension_callout("diameter", 20.0)),
                "the page has no Auxiliary A view"),
    "radius_side_on": (item("radius_side_on", "Front", BOSS_TOP,
                            dimension_callout("radius", BOSS_RADIUS)), "side on"),
    "note_side_on": (item("note_side_on", "Front", BOSS_TOP, chamfer_callout(1.0), leader=True),
                     "side on"),
}
#: Where our placement put two texts (sheet mm, baseline centre), and the model point the
#: second one's text is centred on (its view given the layout's model origin).
LENGTH_TEXT = (150.0, 250.0)
DIAMETER_TEXT_AT_MODEL_POINT = (50.0, 40.0, THICKNESS)
LAYOUT_ORIGIN_SHIFT = (3.0, -2.0)


def placed_dimension(name: str, view: str, text_position) -> Dimension:
    return Dimension(DimensionKind.LINEAR, 0.0, "", view, ((0.0, 0.0), (1.0, 0.0)),
                     text_position=text_position, text_height=TEXT_HEIGHT, name=name)


def _placement(views):
    """Our placement's two texts, and the layout's model origin of the Top view: where
    TechDraw draws it moved by LAYOUT_ORIGIN_SHIFT, the text at the model point
    DIAMETER_TEXT_AT_MODEL_POINT as that layout draws it; and the X/Y each should get."""
    top = views["Top"]
    frame = _view_frame(top)
    drawn_origin = [top.X.Value + SCALE * frame.origin[0], top.Y.Value + SCALE * frame.origin[1]]
    layout_origin = tuple(o + s for o, s in zip(drawn_origin, LAYOUT_ORIGIN_SHIFT))
    point = frame.project(DIAMETER_TEXT_AT_MODEL_POINT) - frame.origin
    text = (layout_origin[0] + SCALE * point[0],
            layout_origin[1] + SCALE * point[1] - TEXT_HEIGHT / 2)
    placed = {"length": placed_dimension("length", "Front", LENGTH_TEXT),
              "hole_diameter": placed_dimension("hole_diameter", "Top", text)}
    front = views["Front"]
    expected = {"length": (LENGTH_TEXT[0] - front.X.Value,
                           LENGTH_TEXT[1] + TEXT_HEIGHT / 2 - front.Y.Value),
                # centred on the model point as TechDraw draws it, relative to the view
                "hole_diameter": tuple(SCALE * frame.project(DIAMETER_TEXT_AT_MODEL_POINT))}
    return placed, {"Top": layout_origin}, expected


def _state(doc, names: dict[str, str]) -> dict[str, dict]:
    state = {}
    for key, name in names.items():
        dim = doc.getObject(name)
        state[key] = {"raw": dim.getRawValue(), "type": dim.Type, "format": dim.FormatSpec,
                      "arbitrary": dim.Arbitrary, "view": dim.References2D[0][0].Label,
                      "xy": (dim.X.Value, dim.Y.Value), "over": dim.OverTolerance.Value,
                      "under": dim.UnderTolerance.Value,
                      "over_text": dim.FormatSpecOverTolerance,
                      "under_text": dim.FormatSpecUnderTolerance}
    return state


@pytest.fixture(scope="module")
def reopened(tmp_path_factory):
    """The scheme added, its state read, the file saved, closed, reopened, recomputed
    and read again: (result, state before, state after, expected X/Y, the document)."""
    doc = FreeCAD.newDocument("SuperModelScheme")
    doc.UndoMode = 0
    page, views = make_page(doc, scheme_plate())
    page_name = page.Name
    placed, origins, expected_xy = _placement(views)
    items = [entry[0] for entry in (*ADDED.values(), *NOT_ADDED.values())]
    result = add_scheme_dimensions(views, items, placed, origins)
    doc.recompute()
    before = _state(doc, result.added)
    path = os.path.join(str(tmp_path_factory.mktemp("scheme")), "scheme.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    doc = FreeCAD.openDocument(path)
    page = doc.getObject(page_name)
    for view in page.Views:   # projected again, as an edit of the part would
        if view.isDerivedFrom("TechDraw::DrawViewPart"):
            view.touch()
    doc.recompute()
    wait_for_views(page)
    yield result, before, _state(doc, result.added), expected_xy, doc
    FreeCAD.closeDocument(doc.Name)


def test_every_item_the_page_can_show_is_added_and_the_rest_reported(reopened):
    result = reopened[0]
    assert sorted(result.added) == sorted(ADDED)
    assert sorted(result.not_added) == sorted(NOT_ADDED)
    for name, (_, reason) in NOT_ADDED.items():
        assert reason in result.not_added[name]


@pytest.mark.parametrize("name", sorted(ADDED))
def test_techdraw_measures_the_item_and_shows_its_callout_after_reopening(reopened, name):
    _, before, after, _, _ = reopened
    scheme_item, dimension_type, spec, arbitrary, measured = ADDED[name]
    for state in (before[name], after[name]):
        assert state["raw"] == pytest.approx(measured, abs=1e-6)
        assert state["type"] == dimension_type and state["view"] == scheme_item.view
        assert (state["format"], state["arbitrary"]) == (spec, arbitrary)
    # TechDraw writes an angle's ° itself.
    unit = "°" if dimension_type in ("Angle", "Angle3Pt") else ""
    shown = spec if arbitrary else spec % measured + unit
    assert shown == scheme_item.callout.main


@pytest.mark.parametrize("name", sorted(ADDED))
def test_references_name_what_the_item_measures_after_reopening(reopened, name):
    """Every kind: distances (stand-ins among them), diameters, notes on leaders, angles
    between edges and of three points."""
    result, doc = reopened[0], reopened[-1]
    scheme_item, _, _, _, measured = ADDED[name]
    entry = {"measures": measure_record(scheme_item.measure), "value": measured}
    assert reference_mismatch(doc.getObject(result.added[name]), entry) is None


def test_deviations_come_from_the_callout(reopened):
    _, before, after, _, _ = reopened
    for state in (before["length"], after["length"]):
        assert (state["over"], state["under"]) == pytest.approx((0.1, -0.2))
        assert (state["over_text"], state["under_text"]) == ("+0.1", "-0.2")


@pytest.mark.parametrize("name", ["length", "hole_diameter"])
def test_placed_text_is_where_placement_put_it_after_reopening(reopened, name):
    _, before, after, expected, _ = reopened
    assert before[name]["xy"] == pytest.approx(expected[name], abs=1e-6)
    assert after[name]["xy"] == pytest.approx(expected[name], abs=1e-6)


def test_unplaced_text_keeps_techdraws_default(reopened):
    assert reopened[2]["hole_location"]["xy"] == (0.0, 0.0)


def _unchanged_after(doc, add) -> None:
    """Run ``add`` and check it left the document as it was."""
    page = doc.getObject("Plate_Page")
    objects, page_views = [o.Name for o in doc.Objects], [v.Name for v in page.Views]
    views = [o for o in doc.Objects if o.isDerivedFrom("TechDraw::DrawViewPart")]
    states = [list(v.State) for v in views]
    stand_ins = [[c.Tag for c in v.CosmeticVertexes] for v in views]
    add()
    assert [o.Name for o in doc.Objects] == objects
    assert [v.Name for v in page.Views] == page_views
    assert [[c.Tag for c in v.CosmeticVertexes] for v in views] == stand_ins
    assert [list(v.State) for v in views] == states   # nor is a view left to recompute


def _views(doc) -> dict:
    return {name: doc.getObject(f"Plate_{name}") for name in ("Front", "Top")}


def test_items_the_view_cannot_show_leave_the_document_as_it_was(reopened):
    doc = reopened[-1]
    items = [entry[0] for entry in NOT_ADDED.values()]

    def add():
        result = add_scheme_dimensions(_views(doc), items)
        assert result.added == {} and sorted(result.not_added) == sorted(NOT_ADDED)

    _unchanged_after(doc, add)


def test_a_dimension_techdraw_refuses_is_removed_and_reported(reopened, monkeypatch):
    doc = reopened[-1]

    def refuse(*_):
        raise ValueError("TechDraw refused the text")

    monkeypatch.setattr(techdraw_dimensions, "_set_text", refuse)

    def add():
        result = add_scheme_dimensions(_views(doc), [ADDED["length"][0],
                                                     ADDED["no_vertex"][0]])
        assert result.not_added == {"length": "TechDraw refused the text",
                                    "no_vertex": "TechDraw refused the text"}

    _unchanged_after(doc, add)


def test_a_dimension_the_edited_part_moved_away_from_says_so(doc):
    """TechDraw keeps a dimension's index references when the part changes: after the
    hole moves, they name other geometry (or none), and the check says which."""
    doc.UndoMode = 0
    page, views = make_page(doc, scheme_plate())
    items = [ADDED[name][0] for name in ("hole_location", "hole_diameter", "length")]
    result = add_scheme_dimensions(views, items)
    assert sorted(result.added) == sorted(i.name for i in items)
    moved = Part.makeBox(LENGTH, WIDTH, THICKNESS).cut(
        Part.makeCylinder(HOLE_RADIUS, THICKNESS, V(HOLE_CENTRE[0] + 15.0, HOLE_CENTRE[1], 0)))
    doc.getObject("Plate").Shape = moved
    wait_for_views(page)
    drift = {i.name: reference_drift(doc.getObject(result.added[i.name]),
                                     dimension_request(i, views[i.view])) for i in items}
    assert drift["length"] is None
    for name in ("hole_location", "hole_diameter"):
        assert "after Top was projected again" in drift[name]


def test_a_dimension_whose_references_drift_is_taken_off_and_said_why(doc, monkeypatch):
    doc.UndoMode = 0
    page, views = make_page(doc, scheme_plate())

    def drifted_length(dimension, request):
        return "drifted" if request.callout.value == LENGTH else None

    monkeypatch.setattr(techdraw_scheme, "reference_drift", drifted_length)
    result = add_scheme_dimensions(views, [ADDED["length"][0], ADDED["hole_location"][0]])
    assert result.not_added == {"length": "drifted"}
    assert list(result.added) == ["hole_location"]
    dimensions = [v.Name for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewDimension")]
    assert dimensions == [result.added["hole_location"]]
    assert [o.Name for o in doc.Objects if o.TypeId == "TechDraw::DrawViewDimension"] == dimensions


def test_dimension_xy_is_the_texts_centre_across_its_baseline():
    vertical = Dimension(DimensionKind.LINEAR, 0.0, "", "Front", ((0.0, 0.0), (0.0, 1.0)),
                         text_position=(10.0, 20.0), text_rotation_deg=90.0,
                         text_height=TEXT_HEIGHT)
    assert dimension_xy(vertical, (4.0, 5.0)) == pytest.approx((6.0 - TEXT_HEIGHT / 2, 15.0))
