"""The hidden-line oracle's pure parts: outlines on a mesh, rays, verdicts and figures."""
from __future__ import annotations

import time

import numpy as np
import pytest

from algorithms.drawing.primitives import Line, LineKind
from algorithms.drawing.views import ViewKind, view_spec
from algorithms.hidden_lines.oracle import (
    ModelLine,
    OracleOutOfTime,
    ProjectionVerdict,
    RayCaster,
    SourceKind,
    Verdict,
    ViewOracle,
    silhouette_crossings,
    tangents,
    thinned_polyline,
)

FRONT = view_spec("Front", ViewKind.EXTERIOR, (0.0, -1.0, 0.0))   # x right, z up, -y near


def cylinder_mesh(radius=5.0, height=10.0, segments=36):
    """A side-only cylinder about z: two rings of vertices, radial unit normals."""
    angles = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    ring = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])
    vertices = np.vstack([np.column_stack([ring, np.zeros(segments)]),
                          np.column_stack([ring, np.full(segments, height)])])
    normals = np.vstack([np.column_stack([np.cos(angles), np.sin(angles),
                                          np.zeros(segments)])] * 2)
    i = np.arange(segments)
    j = (i + 1) % segments
    triangles = np.vstack([np.column_stack([i, j, j + segments]),
                           np.column_stack([i, j + segments, i + segments])])
    return vertices, triangles, normals


def test_a_cylinder_seen_side_on_has_two_straight_outlines_at_its_radius():
    vertices, triangles, normals = cylinder_mesh()
    points, chains = silhouette_crossings(vertices, triangles, normals, FRONT.direction)
    assert len(chains) == 2
    for chain in chains:
        line = points[chain]
        assert np.ptp(line[:, 0]) < 1e-9 and abs(abs(line[0, 0]) - 5.0) < 0.05
        assert np.ptp(line[:, 2]) == pytest.approx(10.0)
        assert np.abs(line[:, 1]).max() < 0.5          # on the mesh, near y = 0


def test_a_cylinder_seen_end_on_has_no_outline():
    vertices, triangles, normals = cylinder_mesh()
    points, chains = silhouette_crossings(vertices, triangles, normals, (0.0, 0.0, 1.0))
    assert chains == [] and len(points) == 0


def square(y=0.0, size=10.0):
    """A square facing the viewer of FRONT at depth -y: x and z from 0 to ``size``."""
    vertices = np.array([[0, y, 0], [size, y, 0], [size, y, size], [0, y, size]], float)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def test_rays_find_what_is_in_front_beyond_the_skip():
    caster = RayCaster(*square())
    behind = np.array([[5.0, 5.0, 5.0], [5.0, 0.005, 5.0], [20.0, 5.0, 5.0], [5.0, -1.0, 5.0]])
    assert caster.blocked(behind, FRONT.direction, 0.01).tolist() == [True, False, False, False]
    assert caster.rays == 4


def test_a_grazing_hit_is_asked_of_the_exact_geometry_and_a_square_one_is_not():
    """The square seen at a slant of 10 deg from its plane: rays from points just off it
    hit it grazing, and the exact answer given decides; seen square on, never asked."""
    vertices, triangles = square()
    asked = []

    def clear_of_it(origin, direction, start, distance, owner):
        asked.append(owner)
        return distance + 1.0

    def through_it(origin, direction, start, distance, owner):
        asked.append(owner)
        return None

    slant = np.array([0.0, -np.cos(np.radians(80.0)), np.sin(np.radians(80.0))])
    origin = np.array([[5.0, 0.5, 1.0]])        # behind the square, rising past it
    owners = np.zeros(2, np.int64)
    assert RayCaster(vertices, triangles, owners, clear_of_it).blocked(
        origin, slant, 0.01).tolist() == [False]
    assert asked == [0]
    assert RayCaster(vertices, triangles, owners, through_it).blocked(
        origin, slant, 0.01).tolist() == [True]
    asked.clear()
    behind = np.array([[5.0, 5.0, 5.0]])
    assert RayCaster(vertices, triangles, owners, clear_of_it).blocked(
        behind, FRONT.direction, 0.01).tolist() == [True]
    assert asked == []


def plate_and_line():
    """The square, its four edges, and a line 5 behind it at z = 5 from x -5 to 15."""
    vertices, triangles = square()
    corners = vertices[[0, 1, 2, 3, 0]]
    lines = [ModelLine(corners[i:i + 2], SourceKind.SHARP, f"Edge{i + 1}") for i in range(4)]
    lines.append(ModelLine(np.array([[-5.0, 5.0, 5.0], [15.0, 5.0, 5.0]]), SourceKind.SHARP,
                           "Edge5"))
    return ViewOracle(FRONT, lines, RayCaster(vertices, triangles), deflection=0.001,
                      size=30.0)


def drawn(square_kind=LineKind.VISIBLE, middle_kind=LineKind.HIDDEN):
    outline = [Line((0, 0), (10, 0), square_kind), Line((10, 0), (10, 10), square_kind),
               Line((10, 10), (0, 10), square_kind), Line((0, 10), (0, 0), square_kind)]
    return outline + [Line((-5, 5), (0, 5), LineKind.VISIBLE),
                      Line((0, 5), (10, 5), middle_kind),
                      Line((10, 5), (15, 5), LineKind.VISIBLE)]


def verdict_at(oracle, point, along=(1.0, 0.0)) -> Verdict:
    return Verdict(int(oracle.verdicts(np.array([point], float), np.array([along], float))[0]))


def test_a_line_behind_a_plate_is_hidden_there_and_visible_beside_it():
    oracle = plate_and_line()
    assert verdict_at(oracle, (5.0, 5.0)) is Verdict.HIDDEN
    assert verdict_at(oracle, (-3.0, 5.0)) is Verdict.VISIBLE
    assert verdict_at(oracle, (12.0, 5.0)) is Verdict.VISIBLE
    assert verdict_at(oracle, (5.0, 0.0)) is Verdict.VISIBLE            # the plate's edge
    assert verdict_at(oracle, (10.0, 2.0), (0.0, 1.0)) is Verdict.VISIBLE
    assert verdict_at(oracle, (5.0, 3.0)) is Verdict.NONE               # on the face only
    # A line crossing the plate's edge is judged by itself, not by the edge it crosses.
    assert verdict_at(oracle, (0.0, 5.0), (0.0, 1.0)) is Verdict.VISIBLE


def test_the_right_projection_is_confirmed_in_full_and_misses_nothing():
    oracle = plate_and_line()
    verdict = oracle.judge(drawn())
    assert verdict.visible_length == pytest.approx(50.0)
    assert verdict.hidden_length == pytest.approx(10.0)
    # Where the line passes behind the plate's sides (twice) the oracle places the change
    # within a tolerance either way.
    wrong = sum(d.length for d in verdict.wrong)
    assert wrong <= 2 * 2 * oracle.tolerance
    assert verdict.visible_confirmed + verdict.hidden_confirmed == pytest.approx(60.0 - wrong)
    assert verdict.missing <= 2 * 2 * oracle.tolerance


def test_a_hidden_run_drawn_visible_is_wrong_and_leaves_the_hidden_line_missing():
    verdict = plate_and_line().judge(drawn(middle_kind=LineKind.VISIBLE))
    assert verdict.hidden_correct is None
    assert verdict.visible_length == pytest.approx(60.0)
    assert verdict.visible_confirmed == pytest.approx(50.0, abs=0.15)
    assert verdict.missing_hidden == pytest.approx(10.0, abs=0.15)
    assert verdict.wrong[0].length == pytest.approx(10.0, abs=0.15)
    assert verdict.wrong[0].kind is LineKind.VISIBLE
    assert verdict.missed[0].kind is LineKind.HIDDEN


def oracle_tolerance() -> float:
    return plate_and_line().tolerance


def test_visible_edges_drawn_hidden_are_wrong_and_missing_as_visible():
    verdict = plate_and_line().judge(drawn(square_kind=LineKind.HIDDEN))
    assert verdict.hidden_length == pytest.approx(50.0)
    assert verdict.hidden_confirmed == pytest.approx(10.0, abs=0.15)
    assert verdict.missing_visible == pytest.approx(40.0, abs=4 * oracle_tolerance())


def test_a_spurious_line_is_not_confirmed_and_a_dropped_one_is_missing():
    oracle = plate_and_line()
    right = oracle.judge(drawn())
    spurious = oracle.judge(drawn() + [Line((2.0, 2.0), (8.0, 2.0), LineKind.VISIBLE)])
    assert spurious.visible_confirmed == pytest.approx(right.visible_confirmed)
    assert spurious.visible_length - right.visible_length == pytest.approx(6.0)
    assert spurious.wrong[0].length == pytest.approx(6.0)
    assert spurious.missing == pytest.approx(right.missing)
    dropped = oracle.judge(drawn()[1:])                         # the bottom edge left out
    # ... but for its ends, within the tolerance of the sides that are drawn.
    assert dropped.missing_visible - right.missing_visible == pytest.approx(
        10.0 - 2 * oracle.tolerance, abs=oracle.tolerance / 2)
    assert dropped.visible_confirmed == pytest.approx(right.visible_confirmed - 10.0, abs=0.05)


def test_a_line_in_the_face_it_lies_on_is_visible_within_the_depth_tolerance():
    vertices, triangles = square()
    on_face = ModelLine(np.array([[2.0, 0.004, 3.0], [8.0, 0.004, 3.0]]), SourceKind.SHARP,
                        "Edge1")
    oracle = ViewOracle(FRONT, [on_face], RayCaster(vertices, triangles), deflection=0.001,
                        size=30.0)
    assert oracle.depth_tolerance == pytest.approx(0.01)          # at least the minimum
    assert verdict_at(oracle, (5.0, 3.0)) is Verdict.VISIBLE
    deeper = ViewOracle(FRONT, [ModelLine(on_face.points + [0.0, 0.02, 0.0], SourceKind.SHARP,
                                          "Edge1")],
                        RayCaster(vertices, triangles), deflection=0.001, size=30.0)
    assert verdict_at(deeper, (5.0, 3.0)) is Verdict.HIDDEN


def test_a_line_right_behind_a_visible_edge_is_masked_and_a_hidden_copy_there_is_wrong():
    oracle = plate_and_line()
    behind = ModelLine(np.array([[0.0, 5.0, 0.0], [10.0, 5.0, 0.0]]), SourceKind.SHARP, "Edge6")
    masked = ViewOracle(FRONT, oracle.lines + [behind], oracle.caster, deflection=0.001,
                        size=30.0)
    assert masked.figures()["masked"] > 0
    assert verdict_at(masked, (5.0, 0.0)) is Verdict.VISIBLE
    right = masked.judge(drawn())
    assert right.missing < 0.15                       # the line under the edge is not asked for
    copy = masked.judge(drawn() + [Line((0, 0), (10, 0), LineKind.HIDDEN)])
    assert copy.hidden_length == pytest.approx(20.0)
    assert copy.hidden_confirmed == pytest.approx(10.0, abs=0.15)


def test_smooth_edges_judge_a_line_drawn_on_them_only_and_are_never_missing():
    vertices, triangles = square()
    smooth = ModelLine(np.array([[2.0, -1.0, 3.0], [8.0, -1.0, 3.0]]), SourceKind.SMOOTH,
                       "Edge1")
    oracle = ViewOracle(FRONT, [smooth], RayCaster(vertices, triangles), deflection=0.001,
                        size=30.0)
    assert verdict_at(oracle, (5.0, 3.0)) is Verdict.VISIBLE
    assert oracle.judge([]).missing == 0.0


def test_a_circle_seen_edge_on_masks_its_far_half_under_its_near_half():
    angles = np.linspace(0.0, 2 * np.pi, 721)
    circle = np.column_stack([5 * np.cos(angles), 5 * np.sin(angles), np.zeros_like(angles)])
    oracle = ViewOracle(FRONT, [ModelLine(circle, SourceKind.SHARP, "Edge1")],
                        RayCaster(np.zeros((0, 3)), np.zeros((0, 3))), deflection=0.001,
                        size=10.0)
    samples = oracle.samples
    far, near = samples.points3d[:, 1] > 0.5, samples.points3d[:, 1] < -0.5
    assert samples.masked[far].mean() > 0.9 and not samples.masked[near].any()
    verdict = oracle.judge([Line((-5, 0), (5, 0), LineKind.VISIBLE)])
    assert verdict.visible_correct > 0.99 and verdict.missing < 0.15


def test_tangents_follow_each_curve_and_stop_at_its_ends():
    points = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [5.0, 5.0], [5.0, 6.0]])
    owner = np.array([0, 0, 0, 1, 1])
    found = tangents(points, owner)
    assert np.allclose(found[:3], [[1.0, 0.0]] * 3)
    assert np.allclose(found[3:], [[0.0, 1.0]] * 2)
    assert tangents(np.array([[1.0, 1.0]]), np.array([0])).tolist() == [[0.0, 0.0]]


def test_a_thinned_line_keeps_its_ends_and_spaces_its_points_by_the_step_in_the_view():
    basis = np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])          # FRONT: x and z
    line = np.array([[0.0, 0.0, 0.0], [0.0, 7.0, 0.0], [1.0, 7.0, 0.0]])    # first piece end on
    thinned = thinned_polyline(line, 0.1, basis)
    assert np.allclose(thinned[0], line[0]) and np.allclose(thinned[-1], line[-1])
    gaps = np.linalg.norm(np.diff(thinned @ basis, axis=0), axis=1)
    assert gaps.max() <= 0.1 + 1e-9 and len(thinned) <= 12


def test_shares_are_none_without_length():
    verdict = ProjectionVerdict(0.0, 0.0, 4.0, 3.0, 0.0, 1.0)
    assert verdict.visible_correct is None and verdict.hidden_correct == 0.75
    assert verdict.as_dict()["missing"] == 1.0


def test_rays_stop_once_past_their_deadline():
    caster = RayCaster(*square())
    behind = np.array([[5.0, 5.0, 5.0]])
    in_time = time.monotonic() + 60.0
    assert caster.blocked(behind, FRONT.direction, 0.01, deadline=in_time).tolist() == [True]
    with pytest.raises(OracleOutOfTime):
        caster.blocked(behind, FRONT.direction, 0.01, deadline=time.monotonic() - 1.0)
