"""Native sectional views on the TechDraw page (``techdraw_page.build_page(sections=...)``).

A 100 x 60 x 20 plate with a counterbored hole (dia 16 through, dia 28 x 8 deep from the
top) at (50, 30) is cut on the plane y = 30 through the hole's axis and seen from the
front; the cutting plane is drawn on the plan (first angle, below the front view).
"""
from __future__ import annotations

import os

import FreeCAD
import numpy as np
import Part
import pytest
import TechDraw

from algorithms.decisions.sectioning import SectionCut
from algorithms.drawing.primitives import Line, LineKind, Polyline, Projection, TitleBlock
from algorithms.drawing.views import standard_views
from algorithms.annotation.viewing_arrows import CUTTING_PLANE_END_LENGTH
from algorithms.sheet.layout import ViewBox, plan_layout
from supermodel_wb.crosscheck import drawviewpart_curves
from supermodel_wb.techdraw_page import (
    SECTION_HATCH_PATTERN,
    add_cutting_planes,
    build_page,
    hatch_cut_surface,
    pat_pattern,
    view_centre,
    wait_for_views,
)

V = FreeCAD.Vector
HOLE_RADIUS, BORE_RADIUS, BORE_DEPTH = 8.0, 14.0, 8.0
HATCH_ANGLE_DEG, HATCH_PITCH_MM = 30.0, 2.5
FRONT_CUT = SectionCut("Front", "Top", "A", (((50.0, 30.0, 10.0), (0.0, -1.0, 0.0)),),
                       ((0.0, 30.0, 20.0), (100.0, 30.0, 20.0)), HATCH_ANGLE_DEG, HATCH_PITCH_MM)
#: An offset section through two holes at different depths, stepping at x = 50.
OFFSET_CUT = SectionCut("Front", "Top", "B",
                        (((25.0, 20.0, 10.0), (0.0, -1.0, 0.0)),
                         ((75.0, 40.0, 10.0), (0.0, -1.0, 0.0))),
                        ((0.0, 20.0, 20.0), (50.0, 20.0, 20.0), (50.0, 40.0, 20.0),
                         (100.0, 40.0, 20.0)), 45.0, 2.0, "offset")


def _has_complex_section() -> bool:
    """Whether this FreeCAD has TechDraw's DrawComplexSection (1.0 and later)."""
    probe = FreeCAD.newDocument("SuperModelProbe")
    try:
        probe.addObject("TechDraw::DrawComplexSection", "Probe")
        return True
    except TypeError:
        return False
    finally:
        FreeCAD.closeDocument(probe.Name)


HAS_COMPLEX_SECTION = _has_complex_section()

#: The tests here share the module fixtures ``section_page`` and ``offset_page``: with
#: parallel workers (pytest-xdist, --dist loadgroup) they all go to one worker, so each
#: page is built once.
pytestmark = pytest.mark.xdist_group("techdraw_section_pages")


def counterbored_plate() -> Part.Shape:
    box = Part.makeBox(100, 60, 20)
    hole = Part.makeCylinder(HOLE_RADIUS, 20, V(50, 30, 0))
    bore = Part.makeCylinder(BORE_RADIUS, BORE_DEPTH, V(50, 30, 20 - BORE_DEPTH))
    return box.cut(hole).cut(bore).Solids[0]


def two_hole_plate() -> Part.Shape:
    """The plate with two dia 10 through holes, at (25, 20) and (75, 40)."""
    box = Part.makeBox(100, 60, 20)
    for x, y in ((25, 20), (75, 40)):
        box = box.cut(Part.makeCylinder(5, 20, V(x, y, 0)))
    return box.Solids[0]


def stepped_cut(solid: Part.Shape) -> Part.Shape:
    """What the offset cut keeps: y >= 20 left of x = 50, y >= 40 right of it."""
    front = Part.makeBox(60, 30, 40, V(-10, -10, -10)).fuse(
        Part.makeBox(70, 50, 40, V(50, -10, -10)))
    return solid.cut(front).Solids[0]


def boxes_for(shape: Part.Shape, specs) -> list[ViewBox]:
    """Each view's extent of ``shape`` (its vertices; the plates' outlines are straight)."""
    corners = np.array([tuple(v.Point) for v in shape.Vertexes])
    return [ViewBox(s.name, (*s.project(corners).min(axis=0), *s.project(corners).max(axis=0)),
                    s.cell) for s in specs]


def make_page(doc, shape: Part.Shape, cut: SectionCut, cut_solid: Part.Shape | None = None):
    """The plate in ``doc`` and its page with ``cut`` as the front view; returns the
    feature, the layout, the placed (spec, box) pairs, the page and its views."""
    feature = doc.addObject("Part::Feature", "Plate")
    feature.Shape = shape
    doc.recompute()
    specs = standard_views(Projection.FIRST_ANGLE, pictorial=False)
    boxes = boxes_for(shape, specs)
    if cut_solid is not None:  # a section's box is the extent of what is left of the part
        boxes = [boxes_for(cut_solid, [s])[0] if s.name == cut.view else b
                 for s, b in zip(specs, boxes)]
    layout = plan_layout(boxes)
    placed = list(zip(specs, boxes))
    page, views = build_page(doc, feature, "Plate", layout, placed, TitleBlock("Plate"), "first",
                             True, {}, sections={cut.view: cut},
                             section_solids=None if cut_solid is None else {cut.view: cut_solid})
    wait_for_views(page)
    return feature, layout, placed, page, views


def fresh_document(name: str):
    document = FreeCAD.newDocument(name)
    document.UndoMode = 0
    return document


@pytest.fixture(scope="module")
def section_page():
    """The plate's page with the section A-A (built and computed once)."""
    document = fresh_document("SuperModelSections")
    yield make_page(document, counterbored_plate(), FRONT_CUT)
    FreeCAD.closeDocument(document.Name)


def lines_in_model_frame(view) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """The view's visible straight edges in the front view's frame, model mm: (x, z)."""
    return [(c.start, c.end) for c in drawviewpart_curves(view, 0.01)
            if isinstance(c, Line) and c.kind is LineKind.VISIBLE]


def vertical_lines_at(lines, x: float, z0: float, z1: float, tol: float = 1e-3) -> bool:
    """Whether ``lines`` hold a vertical line at ``x`` covering z0..z1."""
    return any(abs(a[0] - x) < tol and abs(b[0] - x) < tol
               and min(a[1], b[1]) <= z0 + tol and max(a[1], b[1]) >= z1 - tol
               for a, b in lines)


def test_section_is_a_drawviewsection_on_the_plan(section_page):
    _, layout, placed, _, views = section_page
    section, top = views["Front"], views["Top"]
    assert section.TypeId == "TechDraw::DrawViewSection"
    assert section.BaseView is top and top.TypeId == "TechDraw::DrawViewPart"
    assert section.Source[0].Name == "Plate"
    assert tuple(section.SectionNormal) == (0.0, -1.0, 0.0)
    assert tuple(section.Direction) == (0.0, -1.0, 0.0)
    assert tuple(section.XDirection) == (1.0, 0.0, 0.0)
    # The plane's point is moved within the plane to the middle of the part's box.
    assert tuple(section.SectionOrigin) == pytest.approx((50.0, 30.0, 10.0))
    assert section.SectionDirection == "Up"  # on the plan, the arrows point up (+y)
    assert section.SectionSymbol == "A"
    assert section.Label == "SECTION A-A"
    if "Caption" in section.PropertiesList:
        assert section.Caption == "SECTION A-A"
    assert section.HardHidden is False and section.getHiddenEdges() == []
    box = dict((s.name, b) for s, b in placed)["Front"]
    assert section.Scale == layout.scales["Front"]
    assert (float(section.X), float(section.Y)) == pytest.approx(view_centre(layout, box))


def kept_behind(solid: Part.Shape, point, normal) -> Part.Shape:
    """The part of ``solid`` on the far side of the plane from its ``normal``."""
    p, n = V(*point), V(*normal)
    return solid.cut(Part.Face(Part.Plane(p, n)).makeHalfSpace(p + n))


def test_section_shows_the_material_behind_the_plane(section_page):
    feature, _, _, _, views = section_page
    lines = lines_in_model_frame(views["Front"])
    points = np.array([p for line in lines for p in line])
    # Just the cut's outline, seen from the front: x and z of what is left.
    kept = kept_behind(feature.Shape, *FRONT_CUT.planes[0]).BoundBox
    assert points.min(axis=0) == pytest.approx((kept.XMin, kept.ZMin), abs=1e-3)
    assert points.max(axis=0) == pytest.approx((kept.XMax, kept.ZMax), abs=1e-3)
    # The hole cut through its axis: its walls below the counterbore, the counterbore's
    # walls above; seen from the front half (the wrong side) there would be none.
    bore_floor = 20.0 - BORE_DEPTH
    for x in (50 - HOLE_RADIUS, 50 + HOLE_RADIUS):
        assert vertical_lines_at(lines, x, 0.0, bore_floor)
    for x in (50 - BORE_RADIUS, 50 + BORE_RADIUS):
        assert vertical_lines_at(lines, x, bore_floor, 20.0)
    # Nothing is drawn inside the hole's cut, which is empty.
    inside = [(a, b) for a, b in lines if 50 - HOLE_RADIUS + 1e-3 < (a[0] + b[0]) / 2
              < 50 + HOLE_RADIUS - 1e-3 and abs(a[0] - b[0]) < 1e-3]
    assert inside == []


def test_section_hatch_has_our_pitch_and_angle(section_page):
    section = section_page[4]["Front"]
    assert section.CutSurfaceDisplay == "PatHatch"
    assert section.NameGeomPattern == SECTION_HATCH_PATTERN
    assert os.path.isfile(section.FileGeomPattern)
    angle, spacing = pat_pattern(section.FileGeomPattern, section.NameGeomPattern)
    assert angle == 45.0
    assert spacing * section.HatchScale == pytest.approx(HATCH_PITCH_MM)
    if "HatchRotation" in section.PropertiesList:
        assert section.HatchRotation == pytest.approx(HATCH_ANGLE_DEG - 45.0)


def test_techdraws_hatch_lines_are_our_pitch_apart(section_page):
    """TechDraw's own PAT line maker, on a sheet-size face at the section's HatchScale."""
    section = section_page[4]["Front"]
    lines = TechDraw.makeGeomHatch(Part.makePlane(60, 30), section.HatchScale,
                                   section.NameGeomPattern, section.FileGeomPattern).Edges
    across = V(-1, 1, 0).normalize()
    offsets = sorted({round(e.Vertexes[0].Point.dot(across), 6) for e in lines})
    assert len(offsets) > 5
    assert np.diff(offsets) == pytest.approx(HATCH_PITCH_MM)


def test_pat_pattern_reads_one_family_of_lines(tmp_path):
    pat = tmp_path / "test.pat"
    pat.write_text("; test\n*Slant, 30 degrees 3 mm\n30,0,0,0,3.0\n*Grid, two\n0,0,0,0,5\n"
                   "90,0,0,0,5\n")
    assert pat_pattern(str(pat), "slant") == (30.0, 3.0)
    with pytest.raises(LookupError):
        pat_pattern(str(pat), "Grid")
    with pytest.raises(LookupError):
        pat_pattern(str(pat), "Missing")


def test_cut_surface_falls_back_when_the_pattern_is_missing(monkeypatch):
    document = fresh_document("SuperModelHatchFallback")
    try:
        section = document.addObject("TechDraw::DrawViewSection", "Section")
        monkeypatch.setattr("supermodel_wb.techdraw_page.SECTION_HATCH_PATTERN", "NoSuchPattern")
        hatch_cut_surface(section, FRONT_CUT)
        assert section.CutSurfaceDisplay in ("SvgHatch", "Hatch", "Color")
        assert section.CutSurfaceDisplay != "PatHatch"
    finally:
        FreeCAD.closeDocument(document.Name)


def test_a_section_needs_its_parent_on_the_page():
    document = fresh_document("SuperModelNoParent")
    try:
        feature = document.addObject("Part::Feature", "Plate")
        feature.Shape = counterbored_plate()
        specs = [s for s in standard_views(Projection.FIRST_ANGLE, pictorial=False)
                 if s.name != "Top"]
        boxes = boxes_for(feature.Shape, specs)
        with pytest.raises(ValueError, match="Top"):
            build_page(document, feature, "Plate", plan_layout(boxes), list(zip(specs, boxes)),
                       TitleBlock("Plate"), "first", True, {}, sections={"Front": FRONT_CUT})
    finally:
        FreeCAD.closeDocument(document.Name)


def test_section_survives_save_and_reload(tmp_path):
    document = fresh_document("SuperModelSectionSave")
    make_page(document, counterbored_plate(), FRONT_CUT)
    path = str(tmp_path / "section.FCStd")
    document.saveAs(path)
    FreeCAD.closeDocument(document.Name)
    reopened = FreeCAD.openDocument(path)
    try:
        section = reopened.getObject("Plate_Front")
        assert section.TypeId == "TechDraw::DrawViewSection"
        assert section.BaseView.Name == "Plate_Top"
        assert section.Label == "SECTION A-A" and section.SectionSymbol == "A"
        assert tuple(section.SectionNormal) == (0.0, -1.0, 0.0)
        assert section.CutSurfaceDisplay == "PatHatch"
        assert section.NameGeomPattern == SECTION_HATCH_PATTERN
        assert section.HatchScale == pytest.approx(HATCH_PITCH_MM / 4.0)
        page = reopened.getObject("Plate_Page")
        for view in page.Views:
            view.touch()
        wait_for_views(page)
        lines = lines_in_model_frame(section)
        assert vertical_lines_at(lines, 50 - HOLE_RADIUS, 0.0, 20.0 - BORE_DEPTH)
    finally:
        FreeCAD.closeDocument(reopened.Name)


@pytest.fixture(scope="module")
def offset_page():
    """The two-hole plate's page with the offset section B-B."""
    document = fresh_document("SuperModelOffsetSection")
    solid = two_hole_plate()
    yield solid, make_page(document, solid, OFFSET_CUT, stepped_cut(solid))
    FreeCAD.closeDocument(document.Name)


def test_offset_section_falls_back_to_the_cut_solid_before_freecad_1(offset_page):
    if HAS_COMPLEX_SECTION:
        pytest.skip("this FreeCAD makes offset sections as DrawComplexSection")
    solid, (_, _, _, _, views) = offset_page
    section = views["Front"]
    assert section.TypeId == "TechDraw::DrawViewPart"
    held = section.Source[0]
    assert held.TypeId == "Part::Feature" and held.Visibility is False
    assert held.Shape.Volume == pytest.approx(stepped_cut(solid).Volume)
    assert section.Label == "SECTION B-B"
    if "Caption" in section.PropertiesList:
        assert section.Caption == "SECTION B-B"
    assert section.HardHidden is False
    lines = lines_in_model_frame(section)
    for x in (20.0, 30.0, 70.0, 80.0):  # both holes cut through their axes
        assert vertical_lines_at(lines, x, 0.0, 20.0)
    assert vertical_lines_at(lines, 50.0, 0.0, 20.0)  # the step between the two planes


def test_offset_section_is_a_complex_section_from_freecad_1(offset_page):
    if not HAS_COMPLEX_SECTION:
        pytest.skip("DrawComplexSection is FreeCAD 1.0 and later")
    _, (_, _, _, _, views) = offset_page
    section = views["Front"]
    assert section.TypeId == "TechDraw::DrawComplexSection"
    assert section.ProjectionStrategy == "Offset" and section.BaseView is views["Top"]
    profile = [tuple(v.Point) for v in section.CuttingToolWireObject.Shape.Vertexes]
    assert profile == [pytest.approx(p) for p in OFFSET_CUT.profile]
    assert section.Label == "SECTION B-B"


def test_offset_section_without_its_cut_solid_is_refused():
    if HAS_COMPLEX_SECTION:
        pytest.skip("this FreeCAD makes offset sections itself")
    document = fresh_document("SuperModelOffsetNoSolid")
    try:
        feature = document.addObject("Part::Feature", "Plate")
        feature.Shape = two_hole_plate()
        specs = standard_views(Projection.FIRST_ANGLE, pictorial=False)
        boxes = boxes_for(feature.Shape, specs)
        with pytest.raises(ValueError, match="cut solid"):
            build_page(document, feature, "Plate", plan_layout(boxes), list(zip(specs, boxes)),
                       TitleBlock("Plate"), "first", True, {}, sections={"Front": OFFSET_CUT})
    finally:
        FreeCAD.closeDocument(document.Name)


def test_cosmetic_cutting_plane_where_techdraw_draws_none(offset_page, section_page):
    _, (_, layout, placed, _, views) = offset_page
    line = Polyline(((-10.0, 20.0), (50.0, 20.0), (50.0, 40.0), (110.0, 40.0)),
                    LineKind.CUTTING_PLANE)
    arrow = Polyline(((-10.0, 20.0), (-9.0, 23.5), (-11.0, 23.5), (-10.0, 20.0)),
                     LineKind.VISIBLE)
    top = views["Top"]
    before = len(top.CosmeticEdges)
    add_cutting_planes(views, [s for s, _ in placed], {"Front": OFFSET_CUT},
                       {"Front": (line, arrow)})
    added = top.CosmeticEdges[before:]
    if HAS_COMPLEX_SECTION:
        assert added == []  # TechDraw draws a DrawComplexSection's cutting plane itself
    else:
        chain = [e for e in added if e.Format[:2] == (4, 0.25)]
        wide = [e for e in added if e.Format[:2] == (1, 0.5)]
        assert len(chain) == 3 and len(chain) + len(wide) == len(added)
        # Wide pieces at both ends and on both sides of both corners, 6 mm on the sheet;
        # the arrow's head (3 sides) is drawn wide too.
        end_mm = CUTTING_PLANE_END_LENGTH / layout.scales["Top"]
        pieces = [e for e in wide if (e.End - e.Start).Length == pytest.approx(end_mm)]
        assert len(pieces) == 6 and len(wide) == 6 + 3
    # Nothing is added to the parent of a DrawViewSection: TechDraw draws that one.
    _, _, single_placed, _, single_views = section_page
    plan = single_views["Top"]
    count = len(plan.CosmeticEdges)
    add_cutting_planes(single_views, [s for s, _ in single_placed], {"Front": FRONT_CUT},
                       {"Front": (line,)})
    assert len(plan.CosmeticEdges) == count
