"""Hole features on real solids (issue 13 item 2): kinds, ends, threads and patterns."""
from __future__ import annotations

import math
import os

import FreeCAD
import Part
import pytest

from algorithms.features.holes import hole_features
from supermodel_wb.adapter import model_from_solid
from supermodel_wb.loaders import load_part
from supermodel_wb.objects import largest_solid

from .conftest import REPO

V = FreeCAD.Vector
DEPTH = 20.0


def _plate(*tools, size=(100.0, 80.0, DEPTH)) -> Part.Shape:
    shape = Part.makeBox(*size)
    for tool in tools:
        shape = shape.cut(tool)
    return shape.Solids[0]


def _drill(x, y, radius, depth=DEPTH + 2.0):
    """A tool for a hole drilled down from the top face z = DEPTH to ``depth``."""
    return Part.makeCylinder(radius, depth, V(x, y, DEPTH - depth))


def _features(solid):
    return hole_features(model_from_solid(solid))


def _only_hole(solid):
    found = _features(solid)
    assert len(found.holes) == 1, found
    return found.holes[0]


def test_a_plain_through_hole_is_entered_from_the_top():
    hole = _only_hole(_plate(_drill(30, 30, 5.0)))
    assert (hole.kind, hole.code, hole.depth, hole.bottom) == ("through", "hole.through", None, None)
    assert hole.diameter == pytest.approx(10.0) and hole.length == pytest.approx(DEPTH)
    assert hole.axis == pytest.approx((0, 0, -1)) and hole.entry_point == pytest.approx((30, 30, DEPTH))
    assert hole.entry_faces and hole.thread is None


def test_a_blind_flat_bottomed_hole_has_its_depth_from_the_entry_face():
    hole = _only_hole(_plate(_drill(30, 30, 4.0, depth=12.0)))
    assert (hole.kind, hole.bottom, hole.code) == ("blind", "flat", "hole.blind.flat")
    assert hole.depth == pytest.approx(12.0) and hole.length == pytest.approx(12.0)
    assert hole.axis == pytest.approx((0, 0, -1))
    assert len(hole.faces) == 2                                # the cylinder and its disc


def test_two_blind_holes_on_one_axis_line_are_two_holes():
    below = Part.makeCylinder(4.0, 7.0, V(30, 30, -1.0))
    found = _features(_plate(_drill(30, 30, 4.0, depth=6.0), below))
    assert sorted(h.code for h in found.holes) == ["hole.blind.flat"] * 2
    assert sorted(h.axis[2] for h in found.holes) == pytest.approx([-1.0, 1.0])
    assert sorted(h.depth for h in found.holes) == pytest.approx([6.0, 6.0])


def test_a_hole_through_two_lugs_is_one_hole_through_both():
    lugs = Part.makeBox(60, 20, 40).cut(Part.makeBox(40, 20, 20, V(20, 0, 10)))   # a U
    found = _features(lugs.cut(Part.makeCylinder(4.0, 50.0, V(40, 10, -5))).Solids[0])
    (hole,) = found.holes
    assert hole.code == "hole.through" and hole.length == pytest.approx(40.0)
    assert len(hole.faces) == 2 and found.patterns == ()


def test_a_blind_drilled_hole_has_a_118_degree_point():
    radius, depth = 3.0, 12.0
    point = radius / math.tan(math.radians(59.0))
    tool = _drill(30, 30, radius, depth).fuse(
        Part.makeCone(0.0, radius, point, V(30, 30, DEPTH - depth - point)))
    hole = _only_hole(_plate(tool))
    assert (hole.kind, hole.bottom) == ("blind", "drill_point")
    assert hole.point_angle_deg == pytest.approx(118.0)
    assert hole.depth == pytest.approx(depth) and hole.length == pytest.approx(depth + point)


def test_a_counterbored_hole_has_its_counterbore_at_the_entry():
    tool = _drill(40, 40, 4.5).fuse(Part.makeCylinder(7.5, 9.0 + 1.0, V(40, 40, DEPTH - 9.0)))
    hole = _only_hole(_plate(tool))
    assert hole.code == "hole.through.counterbore" and hole.diameter == pytest.approx(9.0)
    assert (hole.entry.diameter, hole.entry.depth) == pytest.approx((15.0, 9.0))
    assert hole.axis == pytest.approx((0, 0, -1)) and hole.entry_point == pytest.approx((40, 40, DEPTH))
    assert len(hole.entry.faces) == 2 and hole.thread is None   # counterbore and its step


def test_a_counterbore_from_below_makes_the_bottom_the_entry():
    tool = _drill(40, 40, 4.5).fuse(Part.makeCylinder(7.5, 9.0 + 1.0, V(40, 40, -1.0)))
    hole = _only_hole(_plate(tool))
    assert hole.code == "hole.through.counterbore"
    assert hole.axis == pytest.approx((0, 0, 1)) and hole.entry_point == pytest.approx((40, 40, 0))


def test_a_countersunk_hole_has_its_diameter_at_the_surface_and_its_angle():
    sink = 6.2                                   # radius at the surface, a 90 degree cone
    tool = _drill(40, 40, 3.3).fuse(
        Part.makeCone(3.3, sink + 1.0, sink + 1.0 - 3.3, V(40, 40, DEPTH - (sink - 3.3))))
    hole = _only_hole(_plate(tool))
    assert hole.code == "hole.through.countersink" and hole.diameter == pytest.approx(6.6)
    assert hole.entry.diameter == pytest.approx(12.4) and hole.entry.angle_deg == pytest.approx(90.0)
    assert hole.entry.depth == pytest.approx(sink - 3.3) and hole.thread is None


def test_both_ends_countersunk_enter_by_the_larger():
    top = Part.makeCone(3.0, 8.0, 5.0, V(40, 40, DEPTH - 4.0))
    bottom = Part.makeCone(6.0, 3.0, 3.0, V(40, 40, -1.0))
    hole = _only_hole(_plate(_drill(40, 40, 3.0).fuse(top).fuse(bottom)))
    assert hole.code == "hole.through.countersink.exit_countersink"
    assert hole.entry.diameter == pytest.approx(14.0) and hole.exit.diameter == pytest.approx(10.0)
    assert hole.axis == pytest.approx((0, 0, -1))


def test_an_m8_tapping_hole_is_a_candidate_thread():
    hole = _only_hole(_plate(_drill(30, 30, 3.4, depth=15.0)))
    assert hole.code == "hole.blind.flat.thread"
    assert (hole.thread.designation, hole.thread.pitch, hole.thread.source) == (
        "M8", 1.25, "tapping_drill")


def test_a_clearance_hole_claims_no_thread():
    hole = _only_hole(_plate(_drill(30, 30, 3.3)))
    assert (hole.code, hole.thread) == ("hole.through", None)


def test_a_2_by_3_grid():
    tools = [_drill(20 + 25 * i, 20 + 30 * j, 3.0) for i in range(3) for j in range(2)]
    found = _features(_plate(*tools))
    (pattern,) = found.patterns
    assert (pattern.kind, pattern.count) == ("grid", 6)
    grid = pattern.layout
    assert (grid.rows, grid.columns) == (2, 3)
    assert (grid.column_pitch, grid.row_pitch) == pytest.approx((25.0, 30.0))
    assert grid.column_direction == pytest.approx((1, 0, 0))


def test_six_holes_on_a_pcd_60_circle_round_a_bore():
    tools = [_drill(50 + 30 * math.cos(math.radians(15 + 60 * k)),
                    40 + 30 * math.sin(math.radians(15 + 60 * k)), 3.0) for k in range(6)]
    found = _features(_plate(_drill(50, 40, 12.0), *tools))
    (pattern,) = found.patterns
    assert (pattern.kind, pattern.count) == ("pitch_circle", 6)
    circle = pattern.layout
    assert circle.diameter == pytest.approx(60.0) and circle.equally_spaced
    assert circle.start_angle_deg == pytest.approx(15.0) and circle.centre[:2] == pytest.approx((50, 40))
    assert len(found.holes) == 7


def test_four_holes_square_round_a_bore_are_a_bolt_circle_not_a_grid():
    tools = [_drill(50 + sx * 20, 40 + sy * 20, 3.0) for sx in (-1, 1) for sy in (-1, 1)]
    (pattern,) = _features(_plate(_drill(50, 40, 10.0), *tools)).patterns
    assert pattern.kind == "pitch_circle" and pattern.layout.equally_spaced
    assert pattern.layout.diameter == pytest.approx(40 * math.sqrt(2))
    assert pattern.layout.start_angle_deg == pytest.approx(45.0)


def test_unequally_spaced_holes_on_a_circle_are_a_pitch_circle_not_equally_spaced():
    tools = [_drill(50 + 30 * math.cos(math.radians(a)), 40 + 30 * math.sin(math.radians(a)), 3.0)
             for a in (0, 100, 200)]
    (pattern,) = _features(_plate(*tools)).patterns
    assert pattern.kind == "pitch_circle" and not pattern.layout.equally_spaced


def test_a_pair_mirrored_about_the_mid_plane():
    (pattern,) = _features(_plate(_drill(20, 50, 3.0), _drill(80, 50, 3.0))).patterns
    assert pattern.kind == "mirrored_pair"
    assert pattern.layout.normal == pytest.approx((1, 0, 0)) and pattern.layout.point[0] == pytest.approx(50)


def test_a_pair_off_the_mid_plane_is_only_the_same():
    (pattern,) = _features(_plate(_drill(20, 50, 3.0), _drill(70, 50, 3.0))).patterns
    assert (pattern.kind, pattern.layout, pattern.count) == ("same", None, 2)


def test_the_mounting_plate_example(doc):
    path = os.path.join(REPO, "resources", "examples", "mounting_plate.FCStd")
    document = FreeCAD.openDocument(path)
    try:
        solid = next(o.Shape for o in document.Objects
                     if hasattr(o, "Shape") and o.Shape.Solids and not o.InList).Solids[0]
        found = _features(solid)
    finally:
        FreeCAD.closeDocument(document.Name)
    codes = sorted(h.code for h in found.holes)
    print(codes, [(p.kind, p.count, p.layout) for p in found.patterns])
    assert codes.count("hole.through") == 4 and codes.count("hole.through.counterbore") == 1
    (pattern,) = found.patterns
    assert (pattern.kind, pattern.layout.rows, pattern.layout.columns) == ("grid", 2, 2)


def _corpus_features(corpus: str, relative: str):
    part = load_part(os.path.join(corpus, relative))
    try:
        return _features(largest_solid(part.obj.Shape)[0])
    finally:
        FreeCAD.closeDocument(part.doc.Name)


def _by_diameter(found) -> dict[float, list]:
    holes: dict[float, list] = {}
    for hole in found.holes:
        holes.setdefault(round(hole.diameter, 3), []).append(hole)
    return holes


def test_nist_ctc_01_holes_and_their_patterns(corpus):
    # Its draughtsmen dimension Ø35, Ø25 and Ø20 (nist_ctc_01 *.dims.json).
    found = _corpus_features(corpus, "nist/nist_ctc_01_asme1_ap242-e1.stp")
    holes = _by_diameter(found)
    assert sorted((d, len(h)) for d, h in holes.items()) == [(20.0, 2), (25.0, 4), (35.0, 4)]
    assert {h.code for h in holes[35.0] + holes[25.0]} == {"hole.through"}
    drilled = holes[20.0][0]
    assert drilled.code == "hole.blind.drill_point" and drilled.point_angle_deg == pytest.approx(118.0)
    assert drilled.depth == pytest.approx(45.0) and drilled.axis == pytest.approx((0, 1, 0))
    layouts = {round(p.holes[0].diameter): (p.kind, p.layout) for p in found.patterns}
    assert layouts[35][0] == layouts[25][0] == "grid" and layouts[20][0] == "mirrored_pair"
    assert (layouts[35][1].column_pitch, layouts[35][1].row_pitch) == pytest.approx((650, 350))
    assert (layouts[25][1].column_pitch, layouts[25][1].row_pitch) == pytest.approx((320, 90))


def test_the_caster_cover_has_four_chamfered_holes_on_a_pcd_80(corpus):
    found = _corpus_features(
        corpus, "parts/General-Design-Parts/Caster_Cover__cover_or_retainer.STEP")
    assert [h.code for h in found.holes] == ["hole.through.countersink"] * 4
    for hole in found.holes:                     # the 1 x 45 degree chamfer at the mouth
        assert (hole.diameter, hole.entry.diameter, hole.entry.angle_deg) == pytest.approx(
            (8.0, 10.0, 90.0))
    (pattern,) = found.patterns
    assert pattern.kind == "pitch_circle" and pattern.layout.equally_spaced
    assert pattern.layout.diameter == pytest.approx(80.0)


def test_the_chinery_flange_has_eight_bolt_holes_round_its_bore(corpus):
    found = _corpus_features(corpus, "parts/Chinery-Prototype/flange.step")
    (pattern,) = found.patterns
    assert (pattern.kind, pattern.count, round(pattern.holes[0].diameter, 3)) == (
        "pitch_circle", 8, 18.0)
    assert pattern.layout.diameter == pytest.approx(160.0) and pattern.layout.equally_spaced


def test_tapped_and_plain_holes_as_the_human_drawings_note_them(corpus):
    # Bracket.pdf: "M12x1.75 - 6H THRU" for its Ø10.2 and "50.20 THRU"; the belt
    # tensioner base notes its Ø10.2 as M12 and its two Ø14 as plain 14.00.
    bracket = _by_diameter(_corpus_features(corpus, "parts/ratchet-and-pawl-mechanism/Bracket.STEP"))
    assert bracket[10.2][0].thread.designation == "M12" and bracket[50.2][0].thread is None
    base = _corpus_features(corpus, "parts/General-Design-Parts/Belt_Tensioner__Part_1.STEP")
    holes = _by_diameter(base)
    assert holes[10.2][0].thread.designation == "M12"
    assert [h.thread for h in holes[14.0]] == [None, None]
    assert [p.kind for p in base.patterns] == ["mirrored_pair"]
