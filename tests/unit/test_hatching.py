"""Cross-hatching (thesis 8.5): angle, pitch and the scan-line method with islands."""
from __future__ import annotations

import math

import numpy as np
import pytest

from algorithms.decisions.hatching import hatch_angle, hatch_lines, hatch_pitch
from algorithms.drawing.primitives import Arc, Line, LineKind

V = LineKind.VISIBLE


def polygon(points):
    return [Line(a, b, V) for a, b in zip(points, points[1:] + points[:1])]


def circle(centre, radius):
    return [Arc(centre, radius, 0.0, 360.0, V)]


def hatched_area(lines, pitch):
    return sum(l.length() for l in lines) * pitch


def inside_polygon(point, points):
    x, y = point
    inside = False
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def test_a_plate_with_a_hole_is_hatched_around_the_hole():
    outline = [(0, 0), (100, 0), (100, 50), (0, 50)]
    hole = ((30.0, 25.0), 10.0)
    pitch = 1.0
    lines = hatch_lines([polygon(outline), circle(*hole)], 45.0, pitch)
    assert all(l.kind is LineKind.HATCH for l in lines)
    for line in lines:
        middle = np.mean([line.start, line.end], axis=0)
        assert inside_polygon(middle, outline)
        assert math.dist(middle, hole[0]) > hole[1]
        direction = np.subtract(line.end, line.start)
        assert math.degrees(math.atan2(direction[1], direction[0])) % 180 == pytest.approx(45)
    # Area by hatch length times pitch: within a few per cent of the true area.
    area = 100 * 50 - math.pi * 10 ** 2
    assert hatched_area(lines, pitch) == pytest.approx(area, rel=0.02)


def test_islands_and_arcs_in_the_boundary():
    ring = [circle((0.0, 0.0), 30.0), circle((0.0, 0.0), 12.0)]
    lines = hatch_lines(ring, 45.0, 0.5)
    assert hatched_area(lines, 0.5) == pytest.approx(math.pi * (30 ** 2 - 12 ** 2), rel=0.01)
    # A slot: two straight sides and two half circles, hatched across a join of them.
    slot = [Line((0.0, 0.0), (40.0, 0.0), V), Arc((40.0, 10.0), 10.0, 270.0, 90.0, V),
            Line((40.0, 20.0), (0.0, 20.0), V), Arc((0.0, 10.0), 10.0, 90.0, 270.0, V)]
    lines = hatch_lines([slot], 0.0, 0.5)
    assert hatched_area(lines, 0.5) == pytest.approx(40 * 20 + math.pi * 100, rel=0.01)


def test_hatching_lines_through_corners_count_each_corner_right():
    # A diamond hatched horizontally at a pitch that puts the middle line through its
    # side corners (y = 0): that line runs corner to corner, once.
    diamond = [(0, -10), (10, 0), (0, 10), (-10, 0)]
    pitch = 20 / 9
    lines = hatch_lines([polygon(diamond)], 0.0, pitch)
    assert len(lines) == 9
    middle = min(lines, key=lambda l: abs(l.start[1]))
    assert abs(middle.start[1]) < 1e-9 and middle.length() == pytest.approx(20.0)
    # Two triangles touching at a corner on a hatching line: no hatching bridges them.
    left = [(0, 0), (-10, 5), (-10, -5)]
    right = [(0, 0), (10, -5), (10, 5)]
    lines = hatch_lines([polygon(left), polygon(right)], 0.0, 10 / 11)
    assert any(abs(l.start[1]) < 1e-9 for l in lines)          # a line through the corner
    assert not any(min(l.start[0], l.end[0]) < -1e-9 < 1e-9 < max(l.start[0], l.end[0])
                   for l in lines)
    assert hatched_area(lines, 10 / 11) == pytest.approx(100.0, rel=0.03)


def test_hatching_is_at_45_degrees_unless_the_view_is_mostly_at_45():
    rectangle = polygon([(0, 0), (100, 0), (100, 50), (0, 50)])
    plain = hatch_angle(rectangle)
    assert plain.angle_deg == 45.0 and plain.view_class == "M1" and plain.share_in_bands == 0
    diamond = polygon([(0, -10), (10, 0), (0, 10), (-10, 0)]) + rectangle[:1]
    chamfered = hatch_angle(diamond)
    assert chamfered.view_class == "M2" and chamfered.share_in_bands == pytest.approx(0.8)
    # Not 45 or 135, and clear of the view's lines (at 0, 45 and 135 degrees) by 15.
    assert chamfered.angle_deg not in (45.0, 135.0)
    gaps = [abs((chamfered.angle_deg - a + 90) % 180 - 90) for a in (0, 45, 135)]
    assert min(gaps) >= 15.0


def test_pitch_is_five_per_cent_rounded_to_a_standard_pitch_on_the_sheet():
    assert hatch_pitch(100.0, 1.0) == pytest.approx(5.0)
    assert hatch_pitch(37.0, 1.0) == pytest.approx(2.0)       # 1.85 on the sheet -> 2
    assert hatch_pitch(100.0, 0.5) == pytest.approx(5.0)      # 2.5 on the sheet at 1:2
    assert hatch_pitch(400.0, 0.1) == pytest.approx(20.0)     # 2.0 on the sheet at 1:10


def test_a_clear_region_along_the_boundary_is_left_out_without_upsetting_the_rest():
    # A 20 x 10 section whose left half is a rib cut lengthwise (8.3.3): the rib's outline
    # runs along three sides of the boundary, so as an island it would pair the cuts
    # wrongly; taken away on its own it leaves exactly the right half hatched.
    outline = polygon([(0, 0), (20, 0), (20, 10), (0, 10)])
    rib = polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    pitch = 0.5
    lines = hatch_lines([outline], 45.0, pitch, clear=[rib])
    assert lines
    for line in lines:
        assert min(line.start[0], line.end[0]) >= 10 - 1e-9, (line.start, line.end)
    assert sum(l.length() for l in lines) * pitch == pytest.approx(100.0, rel=0.03)
