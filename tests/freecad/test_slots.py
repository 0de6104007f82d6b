"""Slots, keyways and pockets on real solids (issue 13 item 2): kinds, sizes, the points
each size is measured between, and the shapes that are no slot."""
from __future__ import annotations

import math
import os

import FreeCAD
import Part
import pytest

from algorithms.features.measures import CircleMeasure, LinearMeasure
from algorithms.features.slots import slot_features
from supermodel_wb.adapter import model_from_solid
from supermodel_wb.loaders import load_part
from supermodel_wb.objects import largest_solid

V = FreeCAD.Vector
#: The block every plate test cuts: 60 x 40 x 20, its top at z = 20.
BLOCK = (60.0, 40.0, 20.0)


def _cut(shape, *tools) -> Part.Shape:
    for tool in tools:
        shape = shape.cut(tool)
    return shape.removeSplitter().Solids[0]


def _block(*tools) -> Part.Shape:
    return _cut(Part.makeBox(*BLOCK), *tools)


def _stadium(length, width, height, at) -> Part.Shape:
    """A round-ended slot's tool along x: two cylinders ``length`` apart, centre to
    centre, joined by a box ``width`` wide; ``at`` the first centre at the bottom."""
    radius, (x, y, z) = width / 2, at
    return Part.makeCylinder(radius, height, V(x, y, z)).fuse(
        Part.makeCylinder(radius, height, V(x + length, y, z))).fuse(
        Part.makeBox(length, width, height, V(x, y - radius, z))).removeSplitter()


def _features(solid):
    return slot_features(model_from_solid(solid))


def _only(solid, kind):
    found = _features(solid)
    assert [f.kind for f in found] == [kind], found
    return found[0]


def _sizes(feature) -> dict[str, float]:
    return {s.name: s.value for s in feature.sizes}


def _check_vertices(solid, feature, allowed=()):
    """Every linear measure's points are vertices or circle centres of the solid."""
    model = model_from_solid(solid)
    known = [v.point for v in model.vertices] + [tuple(c) for c in model.centres()] + list(allowed)
    for size in feature.sizes:
        if isinstance(size.measure, LinearMeasure):
            for point in size.measure.points:
                assert any(sum((a - b) ** 2 for a, b in zip(point, k)) < 1e-12 for k in known), \
                    (size.name, point)


def test_a_rectangular_groove_across_a_block_has_its_width_and_depth():
    solid = _block(Part.makeBox(8, 50, 4, V(20, -5, 16)))
    slot = _only(solid, "slot")
    assert _sizes(slot) == pytest.approx({"width": 8.0, "depth": 4.0})
    width, depth = slot.sizes
    assert abs(width.measure.axis[0]) == pytest.approx(1.0)
    assert depth.measure.axis == pytest.approx((0, 0, 1))
    assert depth.measure.points[0][2] == pytest.approx(20.0)          # the opening plane
    assert depth.measure.points[1][2] == pytest.approx(16.0)          # the floor
    assert len(slot.faces) == 3                                       # two walls, the floor
    _check_vertices(solid, slot)


def test_two_equal_grooves_share_one_signature():
    solid = _block(Part.makeBox(8, 50, 4, V(10, -5, 16)), Part.makeBox(8, 50, 4, V(40, -5, 16)),
                   Part.makeBox(6, 50, 4, V(27, -5, 16)))
    found = _features(solid)
    assert len(found) == 3 and {f.kind for f in found} == {"slot"}
    signatures = [f.signature for f in found]
    assert len(set(signatures)) == 2                 # the narrower groove is another
    assert max(signatures.count(s) for s in signatures) == 2


def test_a_rectangular_notch_in_a_plate_edge_is_a_slot_with_its_end_as_floor():
    solid = _block(Part.makeBox(8, 15, 30, V(20, -5, -5)))
    slot = _only(solid, "slot")
    assert _sizes(slot) == pytest.approx({"width": 8.0, "depth": 10.0})    # the front face to y 10
    _check_vertices(solid, slot)


def test_a_u_notch_has_its_width_and_its_length_to_the_arc_centre():
    solid = _block(Part.makeBox(8, 15, 30, V(20, -5, -5)).fuse(
        Part.makeCylinder(4, 30, V(24, 10, -5))).removeSplitter())
    slot = _only(solid, "slot")
    assert _sizes(slot) == pytest.approx({"width": 8.0, "length": 10.0})
    length = next(s for s in slot.sizes if s.name == "length")
    assert length.measure.points[0] == pytest.approx((24, 10, 20))          # the arc's centre
    _check_vertices(solid, slot)


def test_a_round_ended_slot_through_a_plate_is_sized_centre_to_centre():
    solid = _block(_stadium(30, 8, 30, (15, 20, -5)))
    slot = _only(solid, "slot")
    assert _sizes(slot) == pytest.approx({"width": 8.0, "length": 30.0})
    length = next(s for s in slot.sizes if s.name == "length")
    assert sorted(p[0] for p in length.measure.points) == pytest.approx([15.0, 45.0])
    assert len(slot.faces) >= 4                                # two walls and two ends
    _check_vertices(solid, slot)


def test_a_blind_round_ended_slot_has_a_depth_too():
    solid = _block(_stadium(30, 8, 10, (15, 20, 14)))
    slot = _only(solid, "slot")
    assert _sizes(slot) == pytest.approx({"width": 8.0, "length": 30.0, "depth": 6.0})
    _check_vertices(solid, slot)


def test_a_rectangular_pocket_has_length_width_and_depth():
    solid = _block(Part.makeBox(30, 16, 5, V(10, 10, 15)))
    pocket = _only(solid, "pocket")
    assert _sizes(pocket) == pytest.approx({"length": 30.0, "width": 16.0, "depth": 5.0})
    assert len(pocket.faces) == 5
    _check_vertices(solid, pocket)


def test_a_pocket_with_round_corners_states_the_corner_radius():
    tool = Part.makeBox(30, 16, 5, V(10, 10, 15))
    upright = [e for e in tool.Edges if abs(e.Vertexes[0].Point.z - e.Vertexes[1].Point.z) > 1]
    solid = _block(tool.makeFillet(3, upright))
    pocket = _only(solid, "pocket")
    assert _sizes(pocket) == pytest.approx(
        {"length": 30.0, "width": 16.0, "depth": 5.0, "radius": 3.0})
    (radius,) = [s for s in pocket.sizes if s.name == "radius"]
    assert isinstance(radius.measure, CircleMeasure) and radius.kind == "radius"
    assert radius.measure.centre[2] == pytest.approx(20.0)         # the arc at the opening
    assert len(pocket.faces) == 9


SHAFT_RADIUS = 10.0


def _shaft(*tools) -> Part.Shape:
    return _cut(Part.makeCylinder(SHAFT_RADIUS, 60), *tools)


def test_a_key_seat_in_a_shaft_is_a_keyway_with_its_depth_to_the_far_side():
    # A 4 wide seat 4 deep (t1), 30 long: d - t1 = 20 - 4 = 16 (DIN 6885).
    solid = _shaft(Part.makeBox(4, 10, 30, V(-2, 6, 20)))
    keyway = _only(solid, "keyway")
    assert _sizes(keyway) == pytest.approx({"width": 4.0, "length": 30.0, "depth": 16.0})
    depth = next(s for s in keyway.sizes if s.name == "depth")
    assert depth.measure.points[0][1] == pytest.approx(6.0)                # on the floor
    far = depth.measure.points[1]
    assert (far[0], far[1]) == pytest.approx((0.0, -SHAFT_RADIUS))          # the far side
    assert far[2] in (pytest.approx(0.0), pytest.approx(60.0))             # on an end circle
    _check_vertices(solid, keyway, allowed=[far])


def test_a_key_seat_opposite_the_seam_measures_its_depth_to_a_seam_vertex():
    solid = _shaft(Part.makeBox(10, 4, 30, V(-16, -2, 20)))
    keyway = _only(solid, "keyway")
    assert _sizes(keyway) == pytest.approx({"width": 4.0, "length": 30.0, "depth": 16.0})
    _check_vertices(solid, keyway)                    # (10, 0, z) lies on the seam


def test_a_key_seat_running_off_the_shaft_end_has_the_length_of_its_walls():
    solid = _shaft(Part.makeBox(4, 10, 30, V(-2, 6, 40)))
    keyway = _only(solid, "keyway")
    assert _sizes(keyway) == pytest.approx({"width": 4.0, "length": 20.0, "depth": 16.0})


def test_a_round_ended_key_seat_is_sized_centre_to_centre():
    tool = _stadium(22, 6, 10, (-11, 0, 0))
    tool.rotate(V(0, 0, 0), V(0, 1, 0), 90)                  # the seat along the shaft's axis
    tool.rotate(V(0, 0, 0), V(0, 0, 1), 90)                  # cut downwards from +y
    tool.translate(V(0, 6.5, 30))
    keyway = _only(_shaft(tool), "keyway")
    assert _sizes(keyway) == pytest.approx({"width": 6.0, "length": 22.0, "depth": 16.5})
    assert len(keyway.faces) >= 5


def test_a_keyway_in_a_hub_has_its_depth_across_the_bore():
    # A Ø20 bore, the keyway's roof 13 from the axis: d + t2 = 20 + 3 = 23.
    hub = Part.makeCylinder(25, 30).cut(Part.makeCylinder(SHAFT_RADIUS, 30))
    keyway = _only(_cut(hub, Part.makeBox(4, 5, 40, V(-2, 8, -5))), "keyway")
    assert _sizes(keyway) == pytest.approx({"width": 4.0, "length": 30.0, "depth": 23.0})


@pytest.mark.parametrize("solid", [
    pytest.param(lambda: Part.makeBox(*BLOCK), id="plain-box"),
    pytest.param(lambda: _block(Part.makeBox(30, 50, 10, V(30, -5, 10))), id="stepped-block"),
    pytest.param(lambda: _block(Part.makeCylinder(4, 30, V(10, 10, -5)),
                                Part.makeCylinder(4, 30, V(50, 30, -5))), id="plate-with-holes"),
    pytest.param(lambda: _block(Part.makeBox(10, 10, 30, V(25, 15, -5))), id="square-window"),
    pytest.param(lambda: _cut(Part.makeCylinder(SHAFT_RADIUS, 60)), id="plain-shaft"),
])
def test_shapes_with_no_slot(solid):
    assert _features(solid()) == ()


def test_a_hexagon_socket_is_neither_a_slot_nor_a_pocket():
    corners = [V(30 + 6 * math.cos(math.radians(60 * k)), 20 + 6 * math.sin(math.radians(60 * k)),
                 14) for k in range(7)]
    socket = Part.Face(Part.makePolygon(corners)).extrude(V(0, 0, 10))
    assert _features(_block(socket)) == ()


def test_slots_of_a_corpus_part(corpus):
    # The caster cover's hub: a keyway 3.98 wide in its Ø16 bore, its roof 9.6 from the
    # axis: d + t2 = 16 + 1.6 = 17.6.
    path = os.path.join(corpus, "parts/General-Design-Parts/Caster_Cover__cover_or_retainer.STEP")
    part = load_part(path)
    try:
        found = _features(largest_solid(part.obj.Shape)[0])
    finally:
        FreeCAD.closeDocument(part.doc.Name)
    (keyway,) = found
    assert keyway.kind == "keyway"
    assert _sizes(keyway) == pytest.approx({"width": 3.98, "length": 33.6, "depth": 17.6},
                                           abs=1e-2)
