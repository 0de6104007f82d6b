"""Centre lines from the model, the report record, and our DXF writer."""
import numpy as np
import pytest

from algorithms.annotation.centre_lines import OVERSHOOT_MM, centre_lines
from algorithms.drawing.primitives import (
    Arc,
    Drawing,
    Ellipse,
    Line,
    LineKind,
    Polyline,
    Projection,
    Sheet,
    TitleBlock,
    View,
    ViewKind,
)
from algorithms.drawing.views import standard_views
from algorithms.model.brep import (
    BRepModel,
    CurveKind,
    Edge,
    EdgeUse,
    Face,
    Loop,
    Surface,
    SurfaceKind,
)
from algorithms.output.dxf_writer import write_dxf
from algorithms.output.report import ViewDecision, drawing_report, report_markdown
from algorithms.output.svg_writer import write_svg
from tests.drawn_dxf import dxf_elements, empty_entities
from tests.drawn_svg import distance_to_drawn, view_elements


def circle_arc(edge_id, centre, radius, a0, a1, axis=(0, 0, 1)):
    t = np.radians(np.linspace(a0, a1, 13))
    pts = np.c_[centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t),
                np.full_like(t, centre[2])]
    return Edge(edge_id, CurveKind.CIRCLE, ("Vertex1",), pts, radius * np.radians(a1 - a0),
                centre=centre, axis=axis, radius=radius, closed=a1 - a0 >= 360)


def hole_model(split: bool):
    """A vertical hole of radius 5 at (10, 20), 8 deep: its circles, maybe split in halves."""
    edges = []
    for z, name in ((0.0, "a"), (8.0, "b")):
        if split:
            edges += [circle_arc(f"Edge{name}1", (10, 20, z), 5, 0, 180),
                      circle_arc(f"Edge{name}2", (10, 20, z), 5, 180, 360)]
        else:
            edges.append(circle_arc(f"Edge{name}", (10, 20, z), 5, 0, 360))
    uses = tuple(EdgeUse(e.id, False) for e in edges)
    face = Face("Face1", Surface(SurfaceKind.CYLINDER, (10, 20, 0), (0, 0, 1), 5), (1, 0, 0),
                (5, 20, 4), 1.0, (10, 20, 4), (Loop(uses, True),), convex=False)
    return BRepModel((face,), tuple(edges), (), 1.0)


@pytest.mark.parametrize("split", [False, True])
def test_hole_gets_a_cross_in_plan_and_an_axis_in_elevation(split):
    model = hole_model(split)
    views = {s.name: s for s in standard_views(Projection.FIRST_ANGLE)}
    cross = centre_lines(model, views["Top"], scale=2.0)
    assert len(cross) == 2 and all(line.kind is LineKind.CENTRE for line in cross)
    horizontal = [l for l in cross if l.start[1] == l.end[1]][0]
    assert horizontal.start[0] == pytest.approx(10 - 5 - OVERSHOOT_MM / 2)
    axis = centre_lines(model, views["Front"], scale=1.0)
    assert len(axis) == 1
    (x0, y0), (x1, y1) = axis[0].start, axis[0].end
    assert x0 == pytest.approx(10) and x1 == pytest.approx(10)
    assert sorted((y0, y1)) == pytest.approx([-OVERSHOOT_MM, 8 + OVERSHOOT_MM])
    assert centre_lines(model, views["Isometric"], scale=1.0) == []


def test_half_circle_gets_no_cross():
    edge = circle_arc("Edge1", (0, 0, 0), 5, 0, 180)
    model = BRepModel((), (edge,), (), 1.0)
    top = standard_views(Projection.FIRST_ANGLE)[1]
    assert centre_lines(model, top, 1.0) == []


def sample_drawing():
    curves = (Line((0, 0), (40, 0), LineKind.VISIBLE, "Edge1"),
              Line((0, 5), (40, 5), LineKind.HIDDEN),
              Arc((20, 10), 5, 0, 360, LineKind.VISIBLE),
              Arc((0, 10), 5, 90, 180, LineKind.VISIBLE),
              Ellipse((20, 20), 6, 3, 30, 0, 180, LineKind.VISIBLE),
              Polyline(((0, 0), (1, 1), (2, 0)), LineKind.CENTRE))
    view = View("Front", ViewKind.EXTERIOR, (0, -1, 0), (0, 0, 1), 2.0, (100, 100), curves)
    return Drawing(Sheet("A4"), TitleBlock("Part", scale=2.0), (view,))


def dxf_pairs(text):
    lines = text.splitlines()
    return list(zip(lines[::2], lines[1::2]))


def test_dxf_has_layers_line_types_and_entities_in_sheet_mm():
    pairs = dxf_pairs(write_dxf(sample_drawing()))
    assert pairs[-1] == ("0", "EOF")
    entities = [value for code, value in pairs if code == "0"]
    assert entities.count("LINE") == 2 and entities.count("CIRCLE") == 1
    assert entities.count("ARC") == 1 and entities.count("POLYLINE") == 2
    layers = {value for code, value in pairs if code == "8"}
    assert {"VISIBLE", "HIDDEN", "CENTRE"} <= layers
    # The first line runs from (100, 100) to (180, 100) on the sheet: scale 2.
    first = pairs.index(("0", "LINE"))
    coords = dict(pairs[first + 2:first + 6])
    assert float(coords["10"]) == 100 and float(coords["11"]) == 180
    circle = pairs.index(("0", "CIRCLE"))
    assert float(dict(pairs[circle + 1:circle + 5])["40"]) == 10


def test_dxf_leaves_out_curves_too_short_to_render():
    """As the SVG: a zero-length line or polyline, an arc of no sweep, is no entity."""
    drawing = sample_drawing()
    empty = (Line((3, 3), (3, 3), LineKind.VISIBLE), Polyline(((1, 1), (1, 1)), LineKind.HIDDEN),
             Arc((0, 0), 4, 45, 45, LineKind.HIDDEN))
    view = drawing.views[0]
    padded = Drawing(drawing.sheet, drawing.title_block,
                     (View(view.name, view.kind, view.direction, view.up, view.scale,
                           view.position, view.curves + empty),))
    assert write_dxf(padded) == write_dxf(drawing)


def test_dxf_writes_an_almost_whole_arc_so_that_it_renders():
    """An arc of 359.9999 degrees as one ARC would have equal start and end angles once
    written (nothing, or a whole circle, to a reader): it is ARCs of at most a third of a
    turn, end to end, whose angles sweep the whole arc."""
    arc = Arc((0, 0), 14, 90.00004, 449.99996, LineKind.HIDDEN)
    view = View("Front", ViewKind.EXTERIOR, (0, -1, 0), (0, 0, 1), 1.0, (100, 100), (arc,))
    pairs = dxf_pairs(write_dxf(Drawing(Sheet("A4"), TitleBlock("Part"), (view,))))
    starts = [i for i, pair in enumerate(pairs) if pair == ("0", "ARC")]
    angles = [(float(dict(pairs[i + 1:i + 7])["50"]), float(dict(pairs[i + 1:i + 7])["51"]))
              for i in starts]
    sweeps = [(end - start) % 360 for start, end in angles]
    assert len(angles) == 3 and all(0 < sweep <= 120 for sweep in sweeps)
    assert all(a[1] == b[0] for a, b in zip(angles, angles[1:]))
    assert sum(sweeps) == pytest.approx(arc.sweep_deg, abs=1e-5)


def test_the_dxf_read_back_lies_on_the_svg_read_back():
    """Both writers draw one drawing: each kind of line read back from the DXF lies on the
    same kind read back from the SVG, and the other way round (the readers are the
    integration tests' judges)."""
    drawing = sample_drawing()
    from_svg = view_elements(write_svg(drawing), "Front")
    from_dxf = dxf_elements(write_dxf(drawing))
    for kind in ("visible", "hidden", "centre"):
        svg_lines = [e for e in from_svg if e.kind == kind]
        dxf_lines = [e for e in from_dxf if e.kind == kind]
        for one, other in ((svg_lines, dxf_lines), (dxf_lines, svg_lines)):
            points = np.vstack([p for e in one for p in e.pieces])
            assert np.all(distance_to_drawn(points, other) <= 0.015), kind


def test_the_dxf_reader_finds_entities_that_draw_nothing():
    """An ARC whose angles are written equal and a LINE from a point to itself."""
    entities = ["0", "LINE", "8", "VISIBLE", "10", "1.0", "20", "2.0", "11", "1.0", "21", "2.0",
                "0", "ARC", "8", "HIDDEN", "10", "0.0", "20", "0.0", "40", "14.0",
                "50", "90.000000", "51", "90.000000",
                "0", "ARC", "8", "HIDDEN", "10", "0.0", "20", "0.0", "40", "14.0",
                "50", "90.000000", "51", "90.000001"]
    text = "\n".join(["0", "SECTION", "2", "ENTITIES", *entities, "0", "ENDSEC", "0", "EOF"])
    assert [entry.split()[0] for entry in empty_entities(text)] == ["LINE", "ARC"]


def test_report_has_the_stable_keys_and_reads_as_text():
    drawing = sample_drawing()
    decision = ViewDecision("standard arrangement", "Front", "the principal view.")
    solid = {"faces": 6, "edges": 12, "volume": 1000.0, "bbox": [0, 0, 0, 10, 10, 10]}
    report = drawing_report("part.step", solid, drawing, {"Front": decision},
                            {"total": 1.23456}, ["a warning"])
    assert list(report)[:3] == ["input", "solid", "sheet"]
    assert {"views", "dimensions", "timings_s", "warnings"} <= set(report)
    view = report["views"][0]
    assert view["scale"] == 2.0 and view["kind"] == "exterior"
    x0, y0, x1, y1 = drawing.views[0].sheet_bounds()
    assert view["sheet_position"] == pytest.approx([(x0 + x1) / 2, (y0 + y1) / 2], abs=1e-3)
    assert view["decision"]["algorithm"] == "standard arrangement"
    # The view looks along -y with z up: x = up × direction = +x. A model point P lands at
    # origin_on_sheet + scale * (P·x, P·up), where the writers put it.
    assert view["origin_on_sheet"] == [100, 100]
    x_axis = np.cross(view["up"], view["direction"])
    model_point = np.array([20.0, -7.0, 10.0])  # view coordinates (20, 10): the arc's centre
    on_sheet = np.array(view["origin_on_sheet"]) + view["scale"] * np.array(
        [model_point @ x_axis, model_point @ np.array(view["up"])])
    assert tuple(on_sheet) == pytest.approx(drawing.views[0].to_sheet((20, 10)))
    assert report["timings_s"]["total"] == 1.2346
    text = report_markdown(report)
    assert "Sheet A4 at 2:1, first-angle projection" in text
    assert "- a warning" in text and "**Front**" in text


def test_report_text_says_where_each_views_lines_came_from():
    drawing = sample_drawing()
    decision = ViewDecision("standard arrangement", "Front", "the principal view.")
    solid = {"faces": 6, "edges": 12, "volume": 1000.0, "bbox": [0, 0, 0, 10, 10, 10]}
    report = drawing_report("part.step", solid, drawing, {"Front": decision}, {}, [])
    report["views"][0]["hlr"] = {"drawn": "ours", "tolerance_mm": 0.05,
                                 "visible": {"ours_in_theirs": 1.0, "theirs_in_ours": 0.998},
                                 "hidden": {"ours_in_theirs": 0.999, "theirs_in_ours": None}}
    text = report_markdown(report)
    assert "SuperModel's hidden-line core; our core and TechDraw agree on visible 99.8%, " \
           "hidden 99.9% of the length (within 0.05 mm)." in text
