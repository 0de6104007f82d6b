"""Native TechDraw dimensions on our page (``techdraw_dimensions.add_dimension``).

A 100 x 60 x 20 plate, drawn at 2:1 (so the view's scale shows), with a dia 20 through
hole at (50, 30), an R8 fillet on its vertical edge at (100, 60) and a 30 degree chamfer
on its top edge at x = 100 (10 mm across, 10·tan 30° down). Every dimension is added,
the document saved, closed, reopened and recomputed: TechDraw's own measure of each
(``getRawValue()``) must then equal the callout's value.
"""
from __future__ import annotations

import math
import os

import FreeCAD
import numpy as np
import Part
import pytest

from algorithms.annotation.callouts import CalloutStyle, Tolerance, dimension_callout
from algorithms.drawing.primitives import Projection, TitleBlock
from algorithms.drawing.views import standard_views
from algorithms.sheet.layout import ViewBox, plan_layout
from supermodel_wb.techdraw_dimensions import (
    DimensionNotFound,
    DimensionRequest,
    add_dimension,
    format_spec,
)
from supermodel_wb.techdraw_page import build_page, wait_for_views

V = FreeCAD.Vector
CHAMFER_ANGLE_DEG, CHAMFER_WIDTH = 30.0, 10.0
CHAMFER_DROP = CHAMFER_WIDTH * math.tan(math.radians(CHAMFER_ANGLE_DEG))
FILLET_RADIUS = 8.0
SCALE = 2.0

pytestmark = pytest.mark.xdist_group("techdraw_dimension_pages")


def dimensioned_plate() -> Part.Shape:
    profile = Part.makePolygon([V(0, 0, 0), V(100, 0, 0), V(100, 0, 20 - CHAMFER_DROP),
                                V(100 - CHAMFER_WIDTH, 0, 20), V(0, 0, 20), V(0, 0, 0)])
    solid = Part.Face(profile).extrude(V(0, 60, 0))
    solid = solid.cut(Part.makeCylinder(10, 20, V(50, 30, 0)))
    corner = [e for e in solid.Edges if abs(e.BoundBox.XMin - 100) < 1e-6
              and abs(e.BoundBox.YMin - 60) < 1e-6 and e.BoundBox.ZLength > 1]
    return solid.makeFillet(FILLET_RADIUS, corner)


def make_page(doc, shape: Part.Shape | None = None):
    """The first-angle page at 2:1 of ``shape`` (the dimensioned plate when None) as the
    feature "Plate"; returns the page and its views by name."""
    feature = doc.addObject("Part::Feature", "Plate")
    feature.Shape = dimensioned_plate() if shape is None else shape
    doc.recompute()
    specs = standard_views(Projection.FIRST_ANGLE, pictorial=False)
    corners = np.array([tuple(v.Point) for v in feature.Shape.Vertexes])
    boxes = [ViewBox(s.name, (*s.project(corners).min(axis=0), *s.project(corners).max(axis=0)),
                     s.cell) for s in specs]
    layout = plan_layout(boxes, sheet="A2", scale=SCALE)
    page, views = build_page(doc, feature, "Plate", layout, list(zip(specs, boxes)),
                             TitleBlock("Plate"), "first", True, {})
    wait_for_views(page)
    return page, views


X_AXIS, Y_AXIS, Z_AXIS = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
TOP_EDGE = ((0.0, 0.0, 20.0), (100.0 - CHAMFER_WIDTH, 0.0, 20.0))
BOTTOM_EDGE = ((0.0, 0.0, 0.0), (100.0, 0.0, 0.0))
CHAMFER_EDGE = ((100.0 - CHAMFER_WIDTH, 0.0, 20.0), (100.0, 0.0, 20.0 - CHAMFER_DROP))
INCH = CalloutStyle(units="inch")

#: (view, request, TechDraw Type, References2D count, Arbitrary)
REQUESTS = {
    "width": ("Front", DimensionRequest(
        "linear", dimension_callout("linear", 100.0, tolerance=Tolerance(0.1, -0.2)),
        points=((0.0, 0.0, 0.0), (100.0, 0.0, 0.0)), axis=X_AXIS), "DistanceX", 2, False),
    "height": ("Front", DimensionRequest(
        "linear", dimension_callout("linear", 20.0, tolerance=Tolerance.plus_minus(0.1)),
        points=((0.0, 0.0, 0.0), (0.0, 0.0, 20.0)), axis=Z_AXIS), "DistanceY", 2, False),
    "depth": ("Top", DimensionRequest(
        "linear", dimension_callout("linear", 60.0),
        points=((0.0, 0.0, 20.0), (0.0, 60.0, 20.0)), axis=Y_AXIS), "DistanceY", 2, False),
    "width_inch": ("Top", DimensionRequest(
        "linear", dimension_callout("linear", 100.0, INCH),
        points=((0.0, 0.0, 20.0), (100.0, 0.0, 20.0)), axis=X_AXIS),
        "DistanceX", 2, True),
    "edge": ("Front", DimensionRequest(
        "distance", dimension_callout("linear", 90.0), points=TOP_EDGE), "Distance", 2, False),
    "hole": ("Top", DimensionRequest(
        "diameter", dimension_callout("diameter", 20.0, CalloutStyle(show_fit_limits=True),
                                      tolerance=Tolerance.of_fit("H7", 20.0)),
        centre=(50.0, 30.0, 20.0), radius=10.0), "Diameter", 1, False),
    "fillet": ("Top", DimensionRequest(
        "radius", dimension_callout("radius", FILLET_RADIUS),
        centre=(100.0 - FILLET_RADIUS, 60.0 - FILLET_RADIUS, 20.0), radius=FILLET_RADIUS),
        "Radius", 1, False),
    # TechDraw measures the sector the two edges are drawn in, from where their lines
    # cross: the chamfer against the bottom edge (parallel to the face it cuts) is 30°,
    "chamfer": ("Front", DimensionRequest(
        "angle", dimension_callout("angle", CHAMFER_ANGLE_DEG),
        lines=(BOTTOM_EDGE, CHAMFER_EDGE)), "Angle", 2, False),
    # against the face it cuts 150°;
    "chamfer_face": ("Front", DimensionRequest(
        "angle", dimension_callout("angle", 180.0 - CHAMFER_ANGLE_DEG,
                                   tolerance=Tolerance.plus_minus(0.5)),
        lines=(TOP_EDGE, CHAMFER_EDGE)), "Angle", 2, False),
    # and a 30° callout on those edges is text only (Arbitrary): TechDraw still measures 150°.
    "chamfer_face_as_30": ("Front", DimensionRequest(
        "angle", dimension_callout("angle", CHAMFER_ANGLE_DEG),
        lines=(TOP_EDGE, CHAMFER_EDGE)), "Angle", 2, True),
}
#: What TechDraw measures where it is not the callout's value.
MEASURED = {"chamfer_face_as_30": 180.0 - CHAMFER_ANGLE_DEG}


def _state(doc, names: dict[str, str]) -> dict[str, dict]:
    """What each dimension holds, by request key."""
    state = {}
    for key, name in names.items():
        dim = doc.getObject(name)
        view, subs = dim.References2D[0][0], [s for ref in dim.References2D for s in ref[1]]
        state[key] = {"raw": dim.getRawValue(), "type": dim.Type, "view": view.Name,
                      "subs": subs, "format": dim.FormatSpec, "arbitrary": dim.Arbitrary,
                      "measure": dim.MeasureType, "over": dim.OverTolerance.Value,
                      "under": dim.UnderTolerance.Value, "equal": dim.EqualTolerance,
                      "over_text": dim.FormatSpecOverTolerance,
                      "under_text": dim.FormatSpecUnderTolerance}
    return state


@pytest.fixture(scope="module")
def reopened(tmp_path_factory):
    """Dimensions added, their state read, the file saved, closed, reopened, recomputed
    and read again: (state before, state after, the reopened document)."""
    doc = FreeCAD.newDocument("SuperModelDimensions")
    doc.UndoMode = 0
    page, views = make_page(doc)
    page_name = page.Name
    names = {key: add_dimension(views[view], request)
             for key, (view, request, *_) in REQUESTS.items()}
    doc.recompute()
    before = _state(doc, names)
    path = os.path.join(str(tmp_path_factory.mktemp("dims")), "dimensions.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    doc = FreeCAD.openDocument(path)
    doc.recompute()
    wait_for_views(doc.getObject(page_name))
    after = _state(doc, names)
    yield before, after, doc
    FreeCAD.closeDocument(doc.Name)


@pytest.mark.parametrize("key", sorted(REQUESTS))
def test_dimension_type_references_and_text(reopened, key):
    before, _, _ = reopened
    view, request, dimension_type, reference_count, arbitrary = REQUESTS[key]
    got = before[key]
    assert got["type"] == dimension_type and got["measure"] == "Projected"
    assert got["view"] == f"Plate_{view}" and len(got["subs"]) == reference_count
    prefix = "Vertex" if request.kind in ("linear", "distance") else "Edge"
    assert all(s.startswith(prefix) for s in got["subs"])
    assert got["arbitrary"] is arbitrary
    if arbitrary:
        assert got["format"] == request.callout.main
    else:
        unit = "°" if request.kind == "angle" else ""   # TechDraw writes an angle's ° itself
        assert got["format"] == format_spec(request.callout, request.callout.value, unit)
        assert got["format"] % request.callout.value + unit == request.callout.main


@pytest.mark.parametrize("key", sorted(REQUESTS))
def test_techdraw_measures_the_callout_value_after_save_and_reopen(reopened, key):
    before, after, _ = reopened
    value = MEASURED.get(key, REQUESTS[key][1].callout.value)
    assert before[key]["raw"] == pytest.approx(value, abs=1e-6)
    assert after[key]["raw"] == pytest.approx(value, abs=1e-6)
    unchanged = {k: v for k, v in before[key].items() if k != "raw"}
    assert {k: v for k, v in after[key].items() if k != "raw"} == unchanged


def test_text_has_the_callouts_symbol_once(reopened):
    before, _, _ = reopened
    assert before["hole"]["format"] == "Ø%.0f H7"   # TechDraw's own ⌀ replaced
    assert before["fillet"]["format"] == "R%.0f"
    assert before["chamfer"]["format"] == "%.0f"   # TechDraw appends the ° of an angle
    assert before["width"]["format"] == "%.0f"


def test_deviations(reopened):
    before, _, _ = reopened
    width, height, hole = before["width"], before["height"], before["hole"]
    assert (width["over"], width["under"], width["equal"]) == pytest.approx((0.1, -0.2, False))
    assert (width["over_text"], width["under_text"]) == ("+0.1", "-0.2")
    assert height["equal"] is True and height["over"] == pytest.approx(0.1)
    assert height["under"] == pytest.approx(-0.1)
    assert (hole["over"], hole["under"]) == pytest.approx((0.021, 0.0))
    assert (hole["over_text"], hole["under_text"]) == ("+0.021", "0")
    assert before["depth"]["over"] == 0.0 and before["depth"]["under"] == 0.0
    angle = before["chamfer_face"]   # the degree sign is in the deviation texts
    assert angle["equal"] is True and angle["over"] == pytest.approx(0.5)
    assert (angle["over_text"], angle["under_text"]) == ("+0.5°", "-0.5°")


def test_format_spec_of_a_counted_callout():
    callout = dimension_callout("radius", 2.0, count=2)
    assert format_spec(callout, 2.0) == "2× R%.0f"
    assert format_spec(dimension_callout("linear", 12.5), 12.5) == "%.1f"
    assert format_spec(dimension_callout("linear", 12.5, CalloutStyle(decimal_sign=",")),
                       12.5) is None
    assert format_spec(dimension_callout("linear", 12.5), 12.0) is None


@pytest.mark.parametrize("view, request_", [
    ("Top", DimensionRequest("diameter", dimension_callout("diameter", 14.0),
                             centre=(50.0, 30.0, 20.0), radius=7.0)),
    ("Front", DimensionRequest("angle", dimension_callout("angle", 30.0),
                               lines=(((10.0, 0.0, 5.0), (20.0, 0.0, 5.0)), CHAMFER_EDGE))),
], ids=["no-circle", "no-edge"])
def test_a_request_matching_nothing_raises_and_adds_nothing(reopened, view, request_):
    _, _, doc = reopened
    view_object = doc.getObject(f"Plate_{view}")
    objects = [o.Name for o in doc.Objects]
    state = list(view_object.State)
    page = doc.getObject("Plate_Page")
    page_views = [v.Name for v in page.Views]
    with pytest.raises(DimensionNotFound, match=f"view {view}"):
        add_dimension(view_object, request_)
    assert [o.Name for o in doc.Objects] == objects
    assert [v.Name for v in page.Views] == page_views
    assert view_object.CosmeticVertexes == []
    assert list(view_object.State) == state   # nor is the view left to recompute


def test_a_point_the_view_has_no_vertex_at_gets_a_stand_in_not_shown(tmp_path):
    """A length to a point of an edge (no vertex there): TechDraw projects a cosmetic
    vertex from the model point, not shown, and measures to it, after reopening too."""
    doc = FreeCAD.newDocument("SuperModelStandIn")
    try:
        page, views = make_page(doc)
        name = add_dimension(views["Front"], DimensionRequest(
            "linear", dimension_callout("linear", 50.0),
            points=((0.0, 0.0, 0.0), (50.0, 0.0, 0.0)), axis=X_AXIS))
        stand_ins = views["Front"].CosmeticVertexes
        assert len(stand_ins) == 1 and not stand_ins[0].Show
        path, page_name = str(tmp_path / "stand_in.FCStd"), page.Name
        doc.saveAs(path)
        FreeCAD.closeDocument(doc.Name)
        doc = FreeCAD.openDocument(path)
        doc.recompute()
        wait_for_views(doc.getObject(page_name))
        assert doc.getObject(name).getRawValue() == pytest.approx(50.0, abs=1e-6)
    finally:
        FreeCAD.closeDocument(doc.Name)


def test_a_view_that_cannot_show_the_axis_raises(reopened):
    _, _, doc = reopened
    request = DimensionRequest("linear", dimension_callout("linear", 60.0),
                               points=((0.0, 0.0, 0.0), (0.0, 60.0, 0.0)), axis=Y_AXIS)
    with pytest.raises(ValueError, match="Front"):
        add_dimension(doc.getObject("Plate_Front"), request)
