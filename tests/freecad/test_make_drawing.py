"""make_drawing: the TechDraw page, the SuperModel object, undo, failure, save and reload."""
from __future__ import annotations

import os

import FreeCAD
import Part
import pytest

import supermodel_wb
from algorithms.pipeline import DRAWING_STAGES
from algorithms.standards import STANDARD_SCALES
from supermodel_wb.errors import SuperModelError


def views_by_label(page):
    """The page's views of the part (its dimensions are views of the page too)."""
    return {v.Label: v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewPart")}


def test_first_angle_page_with_the_chosen_views(doc, plate):
    result = supermodel_wb.build_drawing(doc, plate)
    sm, page = result.supermodel, result.page
    assert sm.Source is plate and sm.Page is page
    assert page.TypeId == "TechDraw::DrawPage"
    # The page's template is the sheet the layout chose (with the room its dimensions
    # take), first angle, and its title block says the drawing's scale.
    sheet = result.report["sheet"]
    assert os.path.basename(page.Template.Template) == \
        f"{sheet['size']}_Landscape_SuperModel_first.svg"
    assert page.Template.EditableTexts["Title"] == "Plate"
    assert page.Template.EditableTexts["Scale"] == sheet["scale_text"] == "1:1"
    views = views_by_label(page)
    # Algorithm B: the hole's axis and the two large faces make Z the first direction; it
    # is vertical, so it is drawn as the plan of the front view along Y'. The end view is
    # normal to two surfaces only (rule 6.6.3).
    assert set(views) == {"Front", "Top", "Isometric"}
    assert page.Scale in STANDARD_SCALES
    front, top = views["Front"], views["Top"]
    assert tuple(front.Direction) == pytest.approx((0, -1, 0))
    assert tuple(top.Direction) == pytest.approx((0, 0, 1))
    # First angle: plan below the front view, aligned.
    assert top.Y.Value < front.Y.Value and top.X.Value == pytest.approx(front.X.Value)
    assert front.HardHidden and not views["Isometric"].HardHidden
    assert len(front.getVisibleEdges()) >= 4 and len(front.getHiddenEdges()) >= 2
    decisions = {v["name"]: v["decision"] for v in result.report["views"]}
    assert decisions["Top"]["chosen"] == "Z" and "6.4.1" in decisions["Top"]["criterion"]
    assert result.report["view_selection"]["rejected"][0]["rule"].startswith("6.6.3")
    # Our drawing model has the same views at the same places as the page.
    for view in result.drawing.views:
        x0, y0, x1, y1 = view.sheet_bounds()
        if view.kind.value != "pictorial":
            assert ((x0 + x1) / 2, (y0 + y1) / 2) == pytest.approx(
                (views[view.name].X.Value, views[view.name].Y.Value), abs=1e-6)


def test_a_progress_function_hears_the_model_the_drawing_and_the_page(doc, plate):
    heard = []
    result = supermodel_wb.build_drawing(doc, plate, progress=lambda *step: heard.append(step))
    ends = [stage for stage, done, total in heard if done == total]
    assert ends[0] == "model" and ends[-1] == "techdraw_page" and "drawing" in ends
    stages = len(DRAWING_STAGES)
    assert [step for step in heard if step[0] == "drawing"][-1] == ("drawing", stages, stages)
    # The report times the stages the progress names, the layout's parts among them.
    timings = result.report["timings_s"]
    assert {"layout", "sheet_layout", "dimension_room", "annotate", "compose",
            "placement", "view_lines"} <= set(timings)
    assert timings["layout"] >= timings["compose"] >= timings["placement"]


@pytest.fixture
def notched_block(doc):
    """A block with a corner notch: three surfaces normal to each axis, no arcs, so
    Algorithm C draws the third view too."""
    feature = doc.addObject("Part::Feature", "Notched")
    block = Part.makeBox(100, 60, 40)
    feature.Shape = block.cut(Part.makeBox(30, 20, 20, FreeCAD.Vector(0, 0, 20)))
    doc.recompute()
    return feature


def _placement_agrees(views, projection: str) -> None:
    """Each view sits where ISO 5456-2 puts it for its viewer's side of the front view."""
    front = views["Front"]
    d = FreeCAD.Vector(front.Direction)
    x_dir = FreeCAD.Vector(front.XDirection)
    up = d.cross(x_dir)
    sign = 1 if projection == "third" else -1
    for name, view in views.items():
        if name in ("Front", "Isometric"):
            continue
        direction = FreeCAD.Vector(view.Direction)
        if abs(direction.dot(up)) > 0.99:
            above = view.Y.Value > front.Y.Value
            assert above == (sign * direction.dot(up) > 0), name
            assert view.X.Value == pytest.approx(front.X.Value)
        else:
            right = view.X.Value > front.X.Value
            assert right == (sign * direction.dot(x_dir) > 0), name
            assert view.Y.Value == pytest.approx(front.Y.Value)


@pytest.mark.parametrize("projection", ["first", "third"])
def test_three_views_are_placed_by_the_projection_method(doc, notched_block, projection):
    result = supermodel_wb.build_drawing(doc, notched_block, projection=projection)
    views = views_by_label(result.page)
    assert len([n for n in views if n != "Isometric"]) == 3
    _placement_agrees(views, projection)
    third = next(v["decision"] for v in result.report["views"]
                 if v["decision"]["algorithm"].startswith("Algorithm C"))
    assert third["criterion"].startswith("6.6.4") and "6.6.5" in third["criterion"]
    assert os.path.basename(result.page.Template.Template).endswith(f"_{projection}.svg")


def test_options_fix_sheet_and_scale(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate, sheet="A3", scale="1:2", pictorial=False)
    assert sm.Page.Scale == 0.5 and sm.Sheet == "A3" and sm.Scale == "1:2"
    assert "Isometric" not in views_by_label(sm.Page)
    assert os.path.basename(sm.Page.Template.Template).startswith("A3_")


def test_large_part_is_reduced_to_a_standard_scale(doc):
    big = doc.addObject("Part::Feature", "Beam")
    big.Shape = Part.makeBox(2000, 300, 150)
    doc.recompute()
    sm = supermodel_wb.make_drawing(doc, big)
    assert sm.Page.Scale in STANDARD_SCALES and sm.Page.Scale < 1


def test_undo_removes_everything_and_redo_brings_it_back(doc, plate):
    before = {o.Name for o in doc.Objects}
    supermodel_wb.make_drawing(doc, plate)
    made = {o.Name for o in doc.Objects} - before
    assert any(doc.getObject(n).TypeId == "TechDraw::DrawPage" for n in made)
    doc.undo()
    assert {o.Name for o in doc.Objects} == before
    doc.redo()
    assert {o.Name for o in doc.Objects} - before == made


@pytest.mark.parametrize("options, message", [
    ({"projection": "second"}, "projection"),
    ({"scale": "1:3"}, "ISO 5455"),
    ({"sheet": "B5"}, "sheet"),
    ({"sheet": "A4", "scale": "5:1"}, "do not fit on A4"),
])
def test_bad_options_fail_cleanly_and_leave_the_document(doc, plate, options, message):
    before = [o.Name for o in doc.Objects]
    with pytest.raises(SuperModelError, match=message):
        supermodel_wb.make_drawing(doc, plate, **options)
    assert [o.Name for o in doc.Objects] == before


def test_object_without_solid_is_refused(doc):
    sketchy = doc.addObject("Part::Feature", "Wire")
    sketchy.Shape = Part.makePolygon([FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 0, 0)])
    before = [o.Name for o in doc.Objects]
    with pytest.raises(SuperModelError, match="no closed solid"):
        supermodel_wb.make_drawing(doc, sketchy)
    assert [o.Name for o in doc.Objects] == before


def test_several_solids_draw_the_largest_and_warn(doc):
    pair = doc.addObject("Part::Feature", "Pair")
    pair.Shape = Part.makeCompound([Part.makeBox(10, 10, 10),
                                    Part.makeBox(40, 40, 40, FreeCAD.Vector(50, 0, 0))])
    doc.recompute()
    result = supermodel_wb.build_drawing(doc, pair)
    assert result.report["solid"]["volume"] == pytest.approx(64000)
    assert any("2 solids" in w for w in result.report["warnings"])


def test_supermodel_object_survives_save_and_reload(doc, plate, tmp_path):
    sm_name = supermodel_wb.make_drawing(doc, plate, projection="third", sheet="A3").Name
    path = str(tmp_path / "saved.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    reopened = FreeCAD.openDocument(path)
    try:
        restored = reopened.getObject(sm_name)
        assert type(restored.Proxy).__module__ == "supermodel_wb.objects"
        assert restored.Source.Name == "Plate" and restored.Page.TypeId == "TechDraw::DrawPage"
        assert (restored.Projection, restored.Sheet) == ("third", "A3")
        assert restored.FaceCount == 7 and restored.Volume == pytest.approx(plate_volume())
        # The object follows its source: a new solid updates the counts on recompute.
        restored.Source.Shape = Part.makeBox(10, 10, 10)
        restored.touch()
        reopened.recompute()
        assert restored.FaceCount == 6 and restored.Volume == pytest.approx(1000)
    finally:
        FreeCAD.closeDocument(reopened.Name)


def plate_volume():
    return 100 * 60 * 20 - 3.141592653589793 * 100 * 20


def test_centre_lines_are_on_the_techdraw_page(doc, plate):
    page = supermodel_wb.make_drawing(doc, plate).Page
    views = views_by_label(page)
    top_circle = [e for e in views["Top"].getVisibleEdges() if e.Curve.TypeId == "Part::GeomCircle"]
    assert len(top_circle) == 1
    centre = top_circle[0].Curve.Center
    # The plan's centre cross: two chain lines through the hole's centre. The plate is
    # symmetric and its hole centred, so they are its lines of symmetry, across the
    # whole view and 3 mm past it (the dimensions then locate nothing from them).
    tags = [c.Tag for c in views["Top"].CosmeticEdges] if hasattr(views["Top"], "CosmeticEdges") else []
    lines = [views["Top"].getCosmeticEdge(t) for t in tags]
    assert len(lines) == 2
    assert sorted(round((line.End - line.Start).Length, 6) for line in lines) == [66, 106]
    for line in lines:
        middle = (line.Start + line.End) * 0.5
        assert (middle - centre).Length < 1e-6
    # The front view shows the hole's axis; the pictorial view has no centre lines.
    assert len(views["Front"].CosmeticEdges) == 1
    assert len(views["Isometric"].CosmeticEdges) == 0


def test_a_second_drawing_in_one_document_gets_its_own_page(doc, plate):
    first = supermodel_wb.make_drawing(doc, plate)
    second = supermodel_wb.make_drawing(doc, plate, projection="third")
    assert first.Page != second.Page
    assert len(views_by_label(first.Page)) == len(views_by_label(second.Page)) == 3
    # Plan: a centre cross; front view: the hole axis.
    assert sum(len(v.CosmeticEdges) for v in views_by_label(second.Page).values()) == 3


def test_hidden_line_preference_is_set_only_when_the_user_never_chose():
    from supermodel_wb.preferences import _GROUP, ensure_dashed_hidden_lines

    group = FreeCAD.ParamGet(_GROUP)
    group.RemInt("HiddenLine")
    assert ensure_dashed_hidden_lines() is True and group.GetInt("HiddenLine") == 1
    group.SetInt("HiddenLine", 0)
    assert ensure_dashed_hidden_lines() is False and group.GetInt("HiddenLine") == 0
    group.RemInt("HiddenLine")


def test_views_are_drawn_from_our_core_when_it_agrees_with_techdraw(doc, plate):
    report = supermodel_wb.build_drawing(doc, plate).report
    for view in report["views"]:
        hlr = view["hlr"]
        assert hlr["drawn"] == "ours", view["name"]
        assert hlr["visible"]["ours_in_theirs"] >= 0.995
        assert hlr["visible"]["theirs_in_ours"] >= 0.995
        assert hlr["time_ours_s"] > 0 and hlr["time_projectex_s"] > 0
        # Why: they agree, so the oracle was not asked.
        assert hlr["drawn_because"]["code"] == "Lines.CORE_AGREES" and "oracle" not in hlr
        assert hlr["drawn_because"]["sentence"].endswith("; ours are drawn")
    front = next(v for v in report["views"] if v["name"] == "Front")
    assert front["hlr"]["hidden"]["theirs_in_ours"] >= 0.995
    # Algorithm F dropped the hidden back edges lying under the visible outline.
    assert front["hlr"]["clarification"].get("dropped_under_nearer", 0) >= 4


def test_out_of_budget_views_fall_back_to_techdraw(plate):
    from algorithms.drawing.primitives import Projection
    from algorithms.drawing.views import standard_views
    from supermodel_wb.adapter import model_for_hidden_lines
    from algorithms.decisions.line_policy import TimeBudget, own_or_techdraw
    from supermodel_wb.kernel import FreeCADKernel

    spec = standard_views(Projection.FIRST_ANGLE)[0]
    solid = plate.Shape.Solids[0]
    lines = own_or_techdraw(FreeCADKernel(solid), model_for_hidden_lines(solid), spec, True,
                            TimeBudget(0.0))
    assert lines.source == "techdraw" and "skipped" in lines.record
    assert any(c.kind.value == "hidden" for c in lines.curves)
