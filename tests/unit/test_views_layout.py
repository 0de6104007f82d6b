"""View frames, the standard arrangement and the sheet/scale/placement rules (10.2)."""
import numpy as np
import pytest

from algorithms.drawing.primitives import Projection, Sheet
from algorithms.drawing.views import standard_views, view_frame
from algorithms.options import DrawingOptions, parse_scale
from algorithms.sheet.layout import VIEW_GAP_MM, LayoutError, ViewBox, plan_layout


def test_frames_are_right_handed_and_orthonormal():
    for spec in standard_views(Projection.FIRST_ANGLE) + standard_views(Projection.THIRD_ANGLE):
        d, r, u = map(np.array, (spec.direction, spec.right, spec.up))
        assert np.allclose(np.cross(r, u), d)
        assert np.isclose(np.linalg.norm(d), 1) and np.isclose(np.dot(r, u), 0)


def test_standard_views_follow_iso_5456():
    first = {s.name: s for s in standard_views(Projection.FIRST_ANGLE)}
    assert first["Front"].direction == (0.0, -1.0, 0.0) and first["Front"].up == (0, 0, 1)
    assert first["Top"].cell == (0, -1) and first["Left"].cell == (1, 0)
    assert first["Left"].direction == (-1.0, 0.0, 0.0)
    third = {s.name: s for s in standard_views(Projection.THIRD_ANGLE, pictorial=False)}
    assert set(third) == {"Front", "Top", "Right"}
    assert third["Top"].cell == (0, 1) and third["Right"].direction == (1.0, 0.0, 0.0)
    # The plan shares the front view's x: model X is to the right in both.
    assert first["Top"].right == first["Front"].right == (1.0, 0.0, 0.0)


def test_view_frame_of_a_plan_takes_y_as_up():
    d, right, up = view_frame((0, 0, 1))
    assert up == (0.0, 1.0, 0.0) and right == (1.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        view_frame((0, 0, 0))


def block_boxes(x, y, z, projection=Projection.FIRST_ANGLE, pictorial=True):
    """View extents of an x*y*z block at the origin, as the standard views see it."""
    corners = np.array([[i, j, k] for i in (0, x) for j in (0, y) for k in (0, z)], float)
    boxes = []
    for spec in standard_views(projection, pictorial):
        p = spec.project(corners)
        boxes.append(ViewBox(spec.name, (*p.min(axis=0), *p.max(axis=0)), spec.cell))
    return boxes


def test_small_block_goes_on_a4_enlarged_and_aligned():
    boxes = block_boxes(20, 10, 8)
    layout = plan_layout(boxes)
    assert layout.sheet.size == "A4" and layout.scale > 1
    front, top, left = (layout.sheet_bounds(b) for b in boxes[:3])
    # Plan below the front view and aligned with it; end view to its right, aligned.
    assert top[3] <= front[1] - VIEW_GAP_MM + 1e-9
    assert np.isclose(top[0], front[0]) and np.isclose(top[2], front[2])
    assert left[0] >= front[2] + VIEW_GAP_MM - 1e-9
    assert np.isclose(left[1], front[1]) and np.isclose(left[3], front[3])


def test_third_angle_plan_goes_above():
    boxes = block_boxes(60, 40, 30, Projection.THIRD_ANGLE)
    layout = plan_layout(boxes)
    front, top = layout.sheet_bounds(boxes[0]), layout.sheet_bounds(boxes[1])
    assert top[1] >= front[3] + VIEW_GAP_MM - 1e-9


def test_views_stay_inside_the_frame_and_clear_of_the_title_block():
    for size in [(20, 10, 8), (100, 60, 20), (300, 200, 150), (2000, 300, 150)]:
        boxes = block_boxes(*size)
        layout = plan_layout(boxes)
        area, title = layout.sheet.drawing_area(), layout.sheet.title_block()
        for box in boxes:
            if box.name in layout.omitted:
                continue
            b = layout.sheet_bounds(box)
            assert area[0] <= b[0] and b[2] <= area[2] and area[1] <= b[1] and b[3] <= area[3]
            assert not (b[0] < title[2] and title[0] < b[2] and b[1] < title[3] and title[1] < b[3])


def test_sheet_rule_prefers_full_size_then_reduces_on_a3():
    assert plan_layout(block_boxes(100, 60, 20)).scale == 1.0
    big = plan_layout(block_boxes(2000, 300, 150))
    assert big.sheet.size == "A3" and big.scale < 1


def test_fixed_sheet_and_scale_are_kept_or_refused():
    layout = plan_layout(block_boxes(100, 60, 20), sheet="A2", scale=2.0)
    assert (layout.sheet.size, layout.scale) == ("A2", 2.0)
    with pytest.raises(LayoutError, match="do not fit on A4"):
        plan_layout(block_boxes(100, 60, 20), sheet="A4", scale=5.0)
    with pytest.raises(LayoutError, match="unknown sheet"):
        plan_layout(block_boxes(10, 10, 10), sheet="Letter")


def test_pictorial_view_may_shrink_or_be_left_out():
    layout = plan_layout(block_boxes(100, 60, 20))
    assert layout.scales["Isometric"] <= layout.scale
    tight = plan_layout(block_boxes(100, 60, 20), sheet="A4", scale=1.0)
    assert "Isometric" in tight.omitted or tight.scales["Isometric"] <= 1.0


def test_options_are_checked_with_clear_messages():
    assert parse_scale("1:2") == 0.5 and parse_scale("2:1") == 2.0 and parse_scale("auto") is None
    with pytest.raises(ValueError, match="ISO 5455"):
        parse_scale("1:3")
    with pytest.raises(ValueError, match="form 1:2"):
        parse_scale("half")
    with pytest.raises(ValueError, match="first"):
        DrawingOptions(projection="second")
    assert DrawingOptions(scale="1:5").scale == 0.2
    assert DrawingOptions(projection="third").projection_method is Projection.THIRD_ANGLE
    assert Sheet("A3").width == 420
