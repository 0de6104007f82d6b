"""Blends, chamfers, turned diameters and bosses on real solids (issue 13 item 2)."""
from __future__ import annotations

import math
import os
from collections import Counter

import FreeCAD
import Part
import pytest

from algorithms.features.blends import blend_features
from algorithms.features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from algorithms.features.turned import turned_features
from supermodel_wb.adapter import model_from_solid
from supermodel_wb.loaders import load_part
from supermodel_wb.objects import largest_solid

V = FreeCAD.Vector


def _blends(shape):
    return blend_features(model_from_solid(shape.Solids[0]))


def _turned(shape):
    return turned_features(model_from_solid(shape.Solids[0]))


def _signatures(features) -> Counter:
    return Counter(f.signature for f in features)


def _vertical_edges(shape, height):
    return [e for e in shape.Edges
            if abs(e.Vertexes[0].Point.z - e.Vertexes[-1].Point.z) == pytest.approx(height)]


def test_a_box_with_its_four_vertical_edges_rounded_has_four_r5_rounds():
    box = Part.makeBox(100, 60, 20)
    found = _blends(box.makeFillet(5.0, _vertical_edges(box, 20)))
    assert _signatures(found) == {("round", 5.0): 4}
    corners = set()
    for feature in found:
        ((size,),) = (feature.sizes,)
        assert (size.name, size.kind, size.value) == ("radius", "radius", pytest.approx(5.0))
        assert isinstance(size.measure, CircleMeasure) and size.measure.radius == pytest.approx(5.0)
        assert abs(size.measure.axis[2]) == pytest.approx(1.0)    # about the vertical edge
        corners.add(tuple(round(c) for c in size.measure.centre[:2]))
    assert corners == {(5, 5), (95, 5), (5, 55), (95, 55)}      # 5 in from each corner


def _l_bracket():
    """An L: a 60 x 40 x 10 base and a 10 thick upright 50 high at x = 0..10."""
    return Part.makeBox(60, 40, 10).fuse(Part.makeBox(10, 40, 50)).removeSplitter().Solids[0]


def test_the_inside_corner_of_an_l_bracket_filleted_is_a_fillet():
    bracket = _l_bracket()
    (inside,) = [e for e in bracket.Edges if all(
        (v.Point.x, v.Point.z) == pytest.approx((10, 10)) for v in e.Vertexes)]
    (fillet,) = _blends(bracket.makeFillet(3.0, [inside]))
    assert fillet.kind == "fillet" and fillet.signature == ("fillet", 3.0)
    assert fillet.sizes[0].measure.centre[0::2] == pytest.approx((13.0, 13.0))


def test_a_2_by_45_chamfer_has_leg_2_and_angle_45():
    box = Part.makeBox(100, 60, 20)
    top = [e for e in box.Edges if all(v.Point.z == pytest.approx(20) for v in e.Vertexes)]
    found = _blends(box.makeChamfer(2.0, top))
    assert _signatures(found) == {("chamfer", 2.0, 45.0): 4}
    for feature in found:
        setback, angle = feature.sizes
        assert (setback.name, setback.kind, angle.name, angle.kind) == (
            "chamfer", "linear", "angle", "angle")
        assert isinstance(setback.measure, LinearMeasure)
        assert setback.measure.value == pytest.approx(2.0)     # between two model vertices
        assert isinstance(angle.measure, AngleMeasure) and angle.measure.value == pytest.approx(45)


def test_an_unequal_chamfer_states_its_longer_leg_and_the_angle_to_that_face():
    box = Part.makeBox(100, 60, 20)
    (edge,) = [e for e in box.Edges if all(v.Point.z == pytest.approx(20) for v in e.Vertexes)
               and all(v.Point.y == pytest.approx(0) for v in e.Vertexes)]
    (chamfer,) = _blends(box.makeChamfer(3.0, 1.5, [edge]))
    setback, angle = chamfer.sizes
    assert setback.value == pytest.approx(3.0) and setback.measure.value == pytest.approx(3.0)
    assert angle.value == pytest.approx(math.degrees(math.atan(1.5 / 3.0)))


def _turned_shaft():
    """A Ø30 x 40 shaft with a Ø20 x 30 step on its end, both ends chamfered 1 x 45°."""
    shaft = Part.makeCylinder(15, 40).fuse(Part.makeCylinder(10, 30, V(0, 0, 40)))
    shaft = shaft.removeSplitter().Solids[0]
    ends = [e for e in shaft.Edges
            if e.Vertexes[0].Point.z in (pytest.approx(0), pytest.approx(70))]
    return shaft.makeChamfer(1.0, ends)


def test_a_stepped_shaft_has_two_turned_diameters_30_and_20():
    found = _turned(_turned_shaft())
    assert sorted((f.kind, f.sizes[0].value) for f in found) == [
        ("turned_diameter", pytest.approx(20.0)), ("turned_diameter", pytest.approx(30.0))]
    for feature in found:
        size = feature.sizes[0]
        assert (size.name, size.kind) == ("diameter", "diameter")
        assert size.measure.radius == pytest.approx(size.value / 2)
        assert size.measure.centre[:2] == pytest.approx((0, 0))     # on the axis
        assert feature.signature[2] == (0.0, 0.0, 1.0)


def test_the_shaft_s_chamfered_ends_are_two_conical_chamfers():
    found = _blends(_turned_shaft())
    assert _signatures(found) == {("chamfer", 1.0, 45.0): 2}


def test_two_journals_of_one_diameter_are_two_features_of_one_signature():
    shaft = Part.makeCylinder(10, 20).fuse(Part.makeCylinder(15, 20, V(0, 0, 20))).fuse(
        Part.makeCylinder(10, 20, V(0, 0, 40))).removeSplitter().Solids[0]
    found = _turned(shaft)
    assert _signatures(found) == {("turned_diameter", 20.0, (0.0, 0.0, 1.0)): 2,
                                  ("turned_diameter", 30.0, (0.0, 0.0, 1.0)): 1}


def _plate_with_boss(fillet=0.0):
    plate = Part.makeBox(100, 80, 10).fuse(Part.makeCylinder(10, 15, V(50, 40, 10)))
    plate = plate.removeSplitter().Solids[0]
    if fillet:
        foot = [e for e in plate.Edges if isinstance(e.Curve, Part.Circle)
                and e.Vertexes[0].Point.z == pytest.approx(10)]
        plate = plate.makeFillet(fillet, foot)
    return plate


def test_a_cylinder_standing_on_a_plate_is_a_boss():
    (boss,) = _turned(_plate_with_boss())
    assert boss.kind == "boss" and boss.sizes[0].value == pytest.approx(20.0)
    assert boss.signature == ("boss", 20.0, (0.0, 0.0, 1.0))
    assert boss.sizes[0].measure.centre[:2] == pytest.approx((50, 40))


def test_a_boss_with_a_fillet_at_its_foot_is_still_a_boss_and_the_fillet_a_fillet():
    solid = _plate_with_boss(fillet=2.0)
    assert [f.kind for f in _turned(solid)] == ["boss"]
    (fillet,) = _blends(solid)
    assert fillet.signature == ("fillet", 2.0)               # the torus at its foot


def _plate_with_slot():
    """A 100 x 60 x 10 plate with a through slot 10 wide, its ends half-round R5."""
    tool = Part.makeBox(30, 10, 12, V(35, 25, -1)).fuse(
        [Part.makeCylinder(5, 12, V(x, 30, -1)) for x in (35, 65)])
    return Part.makeBox(100, 60, 10).cut(tool).removeSplitter().Solids[0]


def _lug():
    """A 40 x 20 x 10 bar with a half-round end about a Ø10 hole at x = 40."""
    bar = Part.makeBox(40, 20, 10).fuse(Part.makeCylinder(10, 10, V(40, 10, 0)))
    bar = bar.removeSplitter().cut(Part.makeCylinder(5, 12, V(40, 10, -1)))
    return bar.Solids[0]


def test_a_slot_s_round_ends_are_not_blends():
    assert _blends(_plate_with_slot()) == ()


def test_a_lug_s_half_round_end_round_its_hole_is_not_a_round():
    assert _blends(_lug()) == ()


def test_an_end_arc_that_meets_the_sides_at_an_angle_is_not_a_round():
    # A quarter-turn arc about (30, 10) from corner (40, 0) to corner (40, 20): it turns
    # less than half a turn, but meets the sides at 45 degrees.
    disc = Part.makeCylinder(math.hypot(10, 10), 10, V(30, 10, 0))
    bar = Part.makeBox(30, 20, 10).fuse(Part.makeBox(45, 20, 10).common(disc))
    assert _blends(bar.removeSplitter()) == ()


def test_a_plain_pin_is_one_turned_diameter_and_no_blend():
    pin = Part.makeCylinder(4, 30)
    assert [(f.kind, f.sizes[0].value) for f in _turned(pin)] == [
        ("turned_diameter", pytest.approx(8.0))]
    assert _blends(pin) == ()


def test_holes_and_their_countersinks_are_neither_diameters_nor_chamfers():
    sink = Part.makeCone(3.3, 7.2, 3.9, V(30, 30, 10 - 2.9))
    plate = Part.makeBox(60, 60, 10).cut(Part.makeCylinder(3.3, 12, V(30, 30, -1)).fuse(sink))
    solid = plate.Solids[0]
    assert _turned(solid) == () and _blends(solid) == ()


def _corpus_solid_features(corpus: str, relative: str):
    part = load_part(os.path.join(corpus, relative))
    try:
        model = model_from_solid(largest_solid(part.obj.Shape)[0])
        return blend_features(model), turned_features(model)
    finally:
        FreeCAD.closeDocument(part.doc.Name)


def test_the_ratchet_sleeve_as_its_drawing_dimensions_it(corpus):
    # sleeve.pdf: "2.00 X 45°" at both ends of the Ø80 sleeve.
    blends, turned = _corpus_solid_features(corpus, "parts/ratchet-and-pawl-mechanism/sleeve.STEP")
    assert _signatures(blends) == {("chamfer", 2.0, 45.0): 4}     # outside and bore, each end
    assert [(f.kind, round(f.sizes[0].value, 3)) for f in turned] == [("turned_diameter", 80.0)]


def test_the_rail_s_bends_are_r1_inside_and_r6_outside(corpus):
    # Rail.pdf notes its bends "UP 90° R 1" on 5 mm sheet: R1 inside, R1 + 5 outside.
    blends, _ = _corpus_solid_features(corpus, "parts/ratchet-and-pawl-mechanism/Rail.STEP")
    assert _signatures(blends) == {("fillet", 1.0): 4, ("round", 6.0): 4}


def test_the_ratchet_bracket_s_half_round_lug_ends_are_not_rounds(corpus):
    # Bracket.pdf dimensions its lug ends R50 round the Ø50.2 holes: arcs located by their
    # centres, each split by the kernel into two quarter faces.
    blends, _ = _corpus_solid_features(corpus, "parts/ratchet-and-pawl-mechanism/Bracket.STEP")
    assert ("round", 50.0) not in _signatures(blends)
    assert _signatures(blends) == {("fillet", 12.0): 2, ("round", 17.0): 2}


def test_the_screw_s_diameters_and_chamfers(corpus):
    blends, turned = _corpus_solid_features(corpus, "parts/ratchet-and-pawl-mechanism/Screw.STEP")
    assert sorted(round(f.sizes[0].value, 3) for f in turned) == [10.0, 12.0, 16.0, 25.0]
    assert _signatures(blends) == {("chamfer", 2.0, 45.0): 4}
