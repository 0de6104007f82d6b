"""Drawings with sections: Algorithms D and E, the cut, the hatching, the cutting plane and
the TechDraw page, on the bundled examples (issue 6's acceptance cases)."""
from __future__ import annotations

import json
import os

import FreeCAD
import numpy as np
import pytest

import supermodel_wb
from algorithms.drawing.primitives import LineKind, Polyline, ViewKind

from .test_view_selection import EXAMPLES, MANIFEST


@pytest.fixture
def drawn():
    """build_drawing on a bundled example; the document is closed afterwards."""
    opened = []

    def draw(file_name, **options):
        document = FreeCAD.openDocument(os.path.join(EXAMPLES, file_name))
        opened.append(document.Name)
        part = document.getObject(MANIFEST[file_name]["object"]) \
            if "object" in MANIFEST[file_name] else \
            max((o for o in document.Objects if getattr(o, "Shape", None) and o.Shape.Solids
                 and o.TypeId == "PartDesign::Body"), key=lambda o: o.Shape.Volume)
        return part, supermodel_wb.build_drawing(document, part, **options)

    yield draw
    for name in opened:
        FreeCAD.closeDocument(name)


def _views(result):
    return {v.name: v for v in result.drawing.views}, \
        {v["name"]: v for v in result.report["views"]}


def test_the_mounting_plate_is_drawn_in_section_through_its_counterbored_bore(drawn):
    part, result = drawn("mounting_plate.FCStd")
    views, report = _views(result)
    front = views["Front"]
    assert front.kind is ViewKind.SECTION and front.label == "SECTION A-A"
    section = report["Front"]["sectional_view"]
    assert section["parent"] == "Top" and section["letter"] == "A"
    assert section["algorithm_e"]["model_class"] == "M1"
    assert section["algorithm_e"]["strategy"] == "S1"
    # 8.5: 45 degrees, pitch 5 % of the distance covered rounded to a standard pitch.
    hatching = [c for c in front.curves if c.kind is LineKind.HATCH]
    assert section["hatching"]["angle_deg"] == 45.0 and len(hatching) > 10
    for line in hatching:
        direction = np.subtract(line.end, line.start)
        assert np.degrees(np.arctan2(direction[1], direction[0])) % 180 == pytest.approx(45.0)
    assert section["hatching"]["pitch_mm"] in (4.0, 5.0, 6.0, 8.0)
    # No hatch line crosses the bore: the section through its axis leaves it open.
    solid = part.Shape
    spec_right = np.cross(np.array(front.up), -np.array(front.direction))
    for line in hatching:
        u, v = np.mean([line.start, line.end], axis=0)
        point = FreeCAD.Vector(*(u * spec_right + v * np.array(front.up)))
        assert solid.isInside(point, 1e-6, True), (u, v)
    # The cutting plane on the plan, with the letter by each arrow.
    plane = [c for c in views["Top"].curves if c.kind is LineKind.CUTTING_PLANE]
    assert len(plane) == 1 and isinstance(plane[0], Polyline)
    assert [t.text for t in result.drawing.texts].count("A") == 2
    # TechDraw: a DrawViewSection on the plan, hatched at the same pitch.
    page_views = {v.Label: v for v in result.page.Views}
    native = page_views["SECTION A-A"]
    assert native.isDerivedFrom("TechDraw::DrawViewSection")
    assert native.BaseView is page_views["Top"]
    assert native.SectionSymbol == "A" and native.CutSurfaceDisplay == "PatHatch"
    assert native.HatchScale * 4.0 == pytest.approx(section["hatching"]["pitch_mm"])
    # The SuperModel object keeps the decisions for the decision panel (JSON): the front
    # view's section there is the one the report gives.
    stored = {v["name"]: v for v in json.loads(result.supermodel.DecisionReport)["views"]}
    assert stored["Front"]["sectional_view"]["label"] == "SECTION A-A"
    assert stored["Front"]["sectional_view"] == json.loads(json.dumps(section))
    assert "Algorithm D" not in " ".join(result.report["warnings"])


def test_the_fig_6_1_block_has_no_section(drawn):
    _, result = drawn("fig6_1_block.FCStd")
    views, report = _views(result)
    assert all(v.kind is not ViewKind.SECTION for v in views.values())
    assert all(not v.get("section", {}).get("section", False) for v in report.values())


def test_fig_7_3_gets_an_offset_section_through_both_groups_of_bores(drawn):
    _, result = drawn("fig7_3_section_block.FCStd")
    views, report = _views(result)
    sections = [v for v in views.values() if v.kind is ViewKind.SECTION]
    assert sections
    front = report["Front"]["sectional_view"]
    # Algorithm E: one unclear interface left behind the first plane (class M2), and
    # Table 7.1's best for M2 is S2, an offset section: two planes, a stepped line.
    assert front["algorithm_e"]["model_class"] == "M2"
    assert front["algorithm_e"]["strategy"] == "S2" and front["role"] == "offset"
    assert len({r["depth"] for r in front["removals"]}) == 2
    plane = next(c for c in views[front["parent"]].curves if c.kind is LineKind.CUTTING_PLANE)
    assert len(plane.points) == 4
    # FreeCAD without DrawComplexSection draws it from our cut solid, hatched by us.
    page_views = {v.Label: v for v in result.page.Views}
    native = page_views[views["Front"].label]
    if not native.isDerivedFrom("TechDraw::DrawViewSection"):
        assert native.Source[0].TypeId == "Part::Feature"
        assert len(native.CosmeticEdges) >= front["hatching"]["lines"]


@pytest.mark.parametrize("asked, role", [("S3", "additional"), ("S5", "removed"),
                                         ("S6", "broken-out")])
def test_fig_7_3_with_each_strategy_of_algorithm_e(drawn, asked, role):
    """7.4's other strategies, asked for: an additional section (S3), a removed section
    (S5: the cut faces alone) or a broken-out section (S6), each on the plane of the
    interface the first section hides."""
    _, result = drawn("fig7_3_section_block.FCStd", section_strategy=asked)
    views, report = _views(result)
    front = report["Front"]["sectional_view"]
    assert front["algorithm_e"]["strategy"] == asked
    page_views = {v.Label: v for v in result.page.Views}
    if role == "broken-out":
        assert front["role"] == "broken-out" and len(front["removals"]) == 2
        assert front["removals"][1]["region"] is not None
        # The edge of the break is a thin line (ISO 128-20), not an outline.
        assert any(c.kind is LineKind.THIN for c in views["Front"].curves)
        native = page_views[views["Front"].label]
        assert native.Source[0].TypeId == "Part::Feature"
        return
    extra = next(v for v in report.values() if v.get("sectional_view", {}).get("role") == role)
    assert extra["decision"]["algorithm"] == "E"
    drawing_view = views[extra["name"]]
    assert drawing_view.kind is ViewKind.SECTION
    # Titled with its letters, and its scale where the free room made it smaller.
    letter = extra["sectional_view"]["letter"]
    assert drawing_view.label.startswith(f"SECTION {letter}-{letter}")
    assert drawing_view.label == f"SECTION {letter}-{letter}" or "(1:" in drawing_view.label
    hatch = [c for c in drawing_view.curves if c.kind is LineKind.HATCH]
    outline = [c for c in drawing_view.curves if c.kind is LineKind.VISIBLE]
    assert hatch and outline
    # Two cutting planes on the parent, two letters each.
    letters = [t.text for t in result.drawing.texts]
    assert letters.count(extra["sectional_view"]["letter"]) == 2
    if role == "removed":
        # Nothing behind the plane: the outline is the cut faces' loops only, and TechDraw
        # draws those faces, hatched with our lines.
        native = page_views[drawing_view.label]
        assert native.Source[0].Shape.ShapeType == "Compound"
        assert all(f.Surface.__class__.__name__ == "Plane" for f in native.Source[0].Shape.Faces)
        assert len(native.CosmeticEdges) >= len(hatch)


def test_no_sections_when_the_company_allows_none(drawn):
    _, result = drawn("mounting_plate.FCStd", sections=False)
    assert all(v.kind is not ViewKind.SECTION for v in result.drawing.views)


def test_off_line_algorithm_d_weighs_the_hidden_nodes_first(drawn):
    _, result = drawn("mounting_plate.FCStd", section_mode="off-line")
    _, report = _views(result)
    steps = report["Front"]["section"]["steps"]
    assert report["Front"]["section"]["mode"] == "off-line" and steps[0].startswith("7.3.8")
    # G is far below G_max for a plate (its hidden Nodes are few): the steps keep the
    # exterior view, and 7.2's bore evidence then sections it all the same.
    assert report["Front"]["kind"] == "section"


def test_the_ribbed_bracket_is_sectioned_on_its_mid_plane_with_the_rib_unhatched(drawn):
    """One section shows both counterbores: the side view on x = 40, which cuts the rib
    lengthwise; the rib's triangle (30 mm legs in the inside corner) is not hatched."""
    _, result = drawn("ribbed_bracket.FCStd")
    views, report = _views(result)
    sectioned = [name for name, v in views.items() if v.kind is ViewKind.SECTION]
    assert len(sectioned) == 1
    view = views[sectioned[0]]
    section = report[view.name]["sectional_view"]
    assert section["removals"][0]["depth"] == pytest.approx(
        40.0 * float(np.dot(view.direction, (1.0, 0.0, 0.0))))
    assert [r["face"] for r in section["ribs"] if r["rib"]]
    right = np.cross(np.array(view.up), -np.array(view.direction))
    for line in (c for c in view.curves if c.kind is LineKind.HATCH):
        u, v = np.mean([line.start, line.end], axis=0)
        point = u * right + v * np.array(view.up)
        y, z = point[1], point[2]
        # Inside the rib: above the base (z > 10), before the upright (y < 60), under the
        # hypotenuse from (y 30, z 10) to (y 60, z 40).
        assert not (y < 60 - 1e-6 and z > 10 + 1e-6 and z - 10 < y - 30 - 1e-6), (y, z)
    # TechDraw would hatch the whole cut face, rib and all: the section stays TechDraw's
    # own, with our hatching and the rib's junction lines as cosmetic lines.
    native = next(v for v in result.page.Views if v.Label == view.label)
    assert native.isDerivedFrom("TechDraw::DrawViewSection")
    assert native.CutSurfaceDisplay == "Hide"
    hatch = [c for c in view.curves if c.kind is LineKind.HATCH]
    assert len(native.CosmeticEdges) >= len(hatch) + 2


def test_a_pattern_of_counterbores_is_sectioned_once(doc):
    """Two like counterbored holes, one behind the other as the front view sees them: the
    section through the front one shows the other's shape too (ISO 129-1 dimensions a
    pattern once, "2 x ..."), so Algorithm E finds nothing left hidden (class M1)."""
    import Part

    plate = Part.makeBox(120, 80, 15)
    for y in (20.0, 60.0):
        plate = plate.cut(Part.makeCylinder(5, 17, FreeCAD.Vector(60, y, -1)))
        plate = plate.cut(Part.makeCylinder(8, 7, FreeCAD.Vector(60, y, 9)))
    feature = doc.addObject("Part::Feature", "Pattern")
    feature.Shape = plate.removeSplitter()
    doc.recompute()
    result = supermodel_wb.build_drawing(doc, feature)
    sections = [v for v in result.report["views"] if v.get("sectional_view")]
    assert len(sections) == 1, [v["name"] for v in sections]
    assert sections[0]["sectional_view"]["algorithm_e"]["model_class"] == "M1"


def test_a_broken_out_section_reaches_forward_to_a_bore_the_first_plane_cut_away(doc):
    """The first plane goes through the far counterbored and countersunk hole; a plain
    counterbored hole in front of it is cut away with the material and shown nowhere
    (Algorithm E: unclear). Asked for S6, the break keeps the material in front of the
    first plane around that hole and cuts it on the hole's own plane."""
    import Part

    block = Part.makeBox(100, 60, 30)
    far = Part.makeCylinder(4, 32, FreeCAD.Vector(25, 40, -1)).fuse(
        [Part.makeCylinder(7, 9, FreeCAD.Vector(25, 40, 22)),
         Part.makeCone(4, 7, 3, FreeCAD.Vector(25, 40, -0.0001))])
    near = Part.makeCylinder(3, 32, FreeCAD.Vector(75, 15, -1)).fuse(
        Part.makeCylinder(6, 6, FreeCAD.Vector(75, 15, 25)))
    feature = doc.addObject("Part::Feature", "Holes")
    feature.Shape = block.cut(far).cut(near).removeSplitter()
    doc.recompute()
    plain = supermodel_wb.build_drawing(doc, feature)
    front = next(v for v in plain.report["views"] if v["name"] == "Front")["sectional_view"]
    assert front["removals"][0]["depth"] == pytest.approx(-40.0)
    interfaces = front["algorithm_e"]["interfaces"]
    assert any(i["V"] == 0 and i["depth"] == pytest.approx(-15.0) for i in interfaces)
    result = supermodel_wb.build_drawing(doc, feature, section_strategy="S6")
    front = next(v for v in result.report["views"] if v["name"] == "Front")["sectional_view"]
    assert front["role"] == "broken-out"
    section = next(s for s in result.drawing.views if s.name == "Front")
    cut = next(o for o in doc.Objects if o.TypeId == "Part::Feature"
               and o.Name.endswith("_CutSolid") and o.InList)
    kept, gone = FreeCAD.Vector(65, 20, 15), FreeCAD.Vector(40, 20, 15)
    assert cut.Shape.isInside(kept, 1e-6, True) and not cut.Shape.isInside(gone, 1e-6, True)
    assert any(c.kind is LineKind.THIN for c in section.curves)      # the break
