"""The written drawing is the drawing (issue 15): real parts drawn to files, and the SVG and
DXF read back by ``tests.drawn_svg`` and ``tests.drawn_dxf`` (not by the writers' code) show
what the report says.

- Every element written renders: no zero-length line, no arc whose ends coincide.
- No hidden line lies under a visible one, whichever projection is drawn (the screw's
  end view, the caster cover's isometric and the belt tensioner part's plan are
  TechDraw's); on that plan no line is drawn on a tangent edge.
- report.json's ``origin_on_sheet`` maps model points onto the SVG exactly: a model point
  P lies at origin_on_sheet + scale * (P·x, P·up), x = up × direction, sheet y up. Each
  view's vertices in sight, the vertices of a section's cut face and the straight edges
  and circles drawn are found on drawn lines within 0.05 mm.
"""
from __future__ import annotations

import os

import FreeCAD
import numpy as np
import pytest

from supermodel_wb.cli import draw_file
from supermodel_wb.loaders import load_part
from supermodel_wb.objects import largest_solid
from tests.drawn_dxf import dxf_elements, empty_entities
from tests.drawn_svg import (distance_to_drawn, empty_elements, hidden_lying_under_visible,
                             hidden_under_visible_mm, view_elements)
from tests.model_on_sheet import (cut_face_vertices, drawn_lines, drawn_on_tangent_edges_mm,
                                  is_in_sight, mapped_edges, on_sheet, vertices_in_sight)

from .conftest import REPO

#: One worker draws the six parts once (a module fixture), the others go on with the rest.
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("written_drawing")]

#: How far (sheet mm) a mapped model point may lie from the drawn line it should be on.
ON_SHEET_MM = 0.05
#: A hidden line is under a visible one where it runs within this of it (sheet mm) ...
UNDER_MM = 0.05
#: ... for longer than Algorithm F calls a crossing (11.5 times its 0.1 mm on the sheet).
CROSSING_MM = 1.5

EXAMPLE = os.path.join(REPO, "resources", "examples", "fig7_3_section_block.FCStd")
CORPUS_PARTS = {
    "pawl": ("parts", "ratchet-and-pawl-mechanism", "Pawl.STEP"),
    "caster_cover": ("parts", "General-Design-Parts", "Caster_Cover__cover_or_retainer.STEP"),
    "screw": ("parts", "ratchet-and-pawl-mechanism", "Screw.STEP"),
    "sheet_metal_bracket": ("parts", "General-Design-Parts",
                            "General-purpose_bracket__Sheet_Metal_Exercise_006.STEP"),
    "belt_tensioner_part2": ("parts", "General-Design-Parts", "Belt_Tensioner__Part2.STEP"),
}
ALL = ["example", *CORPUS_PARTS]


class Drawn:
    """One part drawn to files: its report, its SVG's text and the solid drawn."""

    def __init__(self, path: str, out: str) -> None:
        self.report = draw_file(path, out)
        stem = next(n for n in os.listdir(out) if n.endswith(".svg"))[:-len(".svg")]
        with open(os.path.join(out, stem + ".svg"), encoding="utf-8") as handle:
            self.svg = handle.read()
        with open(os.path.join(out, stem + ".dxf"), encoding="ascii") as handle:
            self.dxf = handle.read()
        part = load_part(path)
        self.solid = largest_solid(part.obj.Shape)[0].copy()
        FreeCAD.closeDocument(part.doc.Name)

    def view(self, name: str) -> dict:
        return next(v for v in self.report["views"] if v["name"] == name)


@pytest.fixture(scope="module")
def drawn(tmp_path_factory, corpus):
    """Each part drawn once for the module, on first use."""
    made: dict[str, Drawn] = {}

    def of(name: str) -> Drawn:
        if name not in made:
            path = EXAMPLE if name == "example" else os.path.join(corpus, *CORPUS_PARTS[name])
            made[name] = Drawn(path, str(tmp_path_factory.mktemp(name)))
        return made[name]
    return of


@pytest.mark.parametrize("name", ALL)
def test_every_written_element_renders(drawn, name):
    """Before: the caster cover's SVG held 5 elements that render as nothing (zero-length
    polylines; an arc of 359.999 degrees written as one arc has coinciding ends); now none
    in the SVG, nor in the DXF (an ARC of almost a whole turn had equal angles)."""
    assert empty_elements(drawn(name).svg) == []
    assert empty_entities(drawn(name).dxf) == []


@pytest.mark.parametrize("name", ALL)
def test_no_hidden_line_lies_under_a_visible_one(drawn, name):
    """Before (tests/bench/written_drawing.py on main): 179 mm of hidden lines lay under
    visible ones in the screw's Right view, whose lines are TechDraw's, and 1 126 mm in
    the belt tensioner part's plan. Now none in any view of the SVG, nor in the DXF."""
    result = drawn(name)
    for view in result.report["views"]:
        assert hidden_under_visible_mm(result.svg, view["name"], UNDER_MM, CROSSING_MM) == 0, \
            (view["name"], view["hlr"].get("drawn"))
    assert hidden_lying_under_visible(dxf_elements(result.dxf), UNDER_MM, CROSSING_MM) == 0


@pytest.mark.parametrize("name", ["belt_tensioner_part2"])
def test_these_drawings_show_techdraws_lines(drawn, name):
    """The parts above whose TechDraw lines are drawn in some orthographic view, so that
    the test above checks Algorithm F on TechDraw's lines too. (The screw's Right view was
    one until the oracle confirmed our core's lines there; belt tensioner Part2's Top view
    disagrees with TechDraw and its oracle needs far more than a drawing's 30 s for it.)"""
    assert any(v["hlr"].get("drawn") == "techdraw" for v in drawn(name).report["views"]
               if v["kind"] != "pictorial")


def test_the_dxf_is_the_drawing(drawn):
    """The DXF is written from the same drawing: hidden lines on their own dashed layer,
    and the DXF's lines are the SVG's."""
    result = drawn("screw")
    text = result.dxf
    pairs = list(zip(text.splitlines()[::2], text.splitlines()[1::2]))
    assert ("8", "HIDDEN") in pairs and ("8", "VISIBLE") in pairs and ("8", "CENTRE") in pairs
    in_dxf = drawn_lines(dxf_elements(text))
    for view in result.report["views"]:
        for element in drawn_lines(view_elements(result.svg, view["name"])):
            same_kind = [e for e in in_dxf if e.kind == element.kind]
            assert np.all(distance_to_drawn(np.vstack(element.pieces), same_kind) <= ON_SHEET_MM)


@pytest.mark.parametrize("name", ALL)
def test_origin_on_sheet_maps_model_points_onto_the_drawn_lines(drawn, name):
    """The pawl's plan and two views of the sheet-metal bracket were found up to 1.5 mm
    off where sheet_position said: sheet_position is the centre of everything drawn in the
    view, its centre lines too. origin_on_sheet is exact: model points land on drawn
    lines, in every view, sections and pictorials too."""
    result = drawn(name)
    kinds = set()
    for view in result.report["views"]:
        elements = drawn_lines(view_elements(result.svg, view["name"]))
        if view["kind"] == "section":
            points = cut_face_vertices(result.solid, view)
        else:
            points = vertices_in_sight(result.solid, view)
        assert len(points), view["name"]
        gaps = distance_to_drawn(on_sheet(view, points), elements)
        assert np.all(gaps <= ON_SHEET_MM), (view["name"], gaps.max())
        kinds.add(view["kind"])
        if view["kind"] == "section":
            continue
        # The model's lines and circles our core drew, by name: all along them on the edge
        # mapped (exact curves both; a sampled one strays by its chords).
        checked = 0
        for element in elements:
            if not (element.source or "").startswith("Edge"):
                continue
            edge = result.solid.Edges[int(element.source[4:]) - 1]
            if type(edge.Curve).__name__ not in ("Line", "LineSegment", "Circle"):
                continue
            gaps = distance_to_drawn(np.vstack(element.pieces), mapped_edges([edge], view))
            assert np.all(gaps <= ON_SHEET_MM), (view["name"], element.source, gaps.max())
            checked += 1
        assert checked or view["hlr"].get("drawn") == "techdraw", view["name"]
    if name in ("example", "caster_cover"):
        assert "section" in kinds


def test_the_caster_covers_r14_circle_is_drawn_whole(drawn):
    """The caster cover's r14 circles seen end on in its plan (the hub's, four of them
    one behind the other) were once one SVG arc of 359.999 degrees, whose ends coincide
    once rounded: nothing rendered. Now the whole circle, mapped through origin_on_sheet,
    lies on drawn lines of the kind FreeCAD's own ray test gives: visible where one of the
    circles is in sight (hidden ones behind it merged under it), else hidden."""
    result = drawn("caster_cover")
    view = result.view("Bottom")
    circles = [e for e in result.solid.Edges if type(e.Curve).__name__ == "Circle"
               and abs(e.Curve.Radius - 14.0) < 1e-6
               and abs(abs(e.Curve.Axis.dot(FreeCAD.Vector(*view["direction"]))) - 1) < 1e-9]
    assert len(circles) > 1
    in_sight = any(is_in_sight(result.solid, circle.valueAt(circle.FirstParameter),
                               view["direction"]) for circle in circles)
    kind = "visible" if in_sight else "hidden"
    lines = [e for e in view_elements(result.svg, "Bottom") if e.kind == kind]
    (mapped,) = mapped_edges(circles[:1], view)
    assert np.all(distance_to_drawn(mapped.pieces[0], lines) <= ON_SHEET_MM), kind


def test_no_line_is_drawn_on_a_tangent_edge_of_the_belt_tensioner_parts_plan(drawn):
    """Belt tensioner part 2's plan is TechDraw's (our core agrees with it on 66% of the
    hidden length): TechDraw drew 67 mm of tangent B-spline edges under an arm visible
    (OCCT calls them sharp, and our core's mesh normals did too). In the SVG, no line now
    lies on a tangent edge away from every sharp edge, except where the edge is on the
    outline of a face seen edge-on (a boss's wall, whose rim is filleted)."""
    result = drawn("belt_tensioner_part2")
    view = result.view("Top")
    assert view["hlr"]["drawn"] == "techdraw" and view["hlr"]["tangent_left_out_mm"] > 60
    wrongly_drawn = drawn_on_tangent_edges_mm(
        result.solid, view, drawn_lines(view_elements(result.svg, "Top")), UNDER_MM, CROSSING_MM)
    assert wrongly_drawn == 0.0
