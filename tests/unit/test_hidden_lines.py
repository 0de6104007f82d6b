"""Our hidden-line core (thesis 8.2) on hand-built solids, no CAD kernel involved."""
import numpy as np
import pytest

from algorithms.drawing.primitives import Line, LineKind, Projection
from algorithms.drawing.views import standard_views
from algorithms.hidden_lines.core import _split_fractions, edge_classes, project
from algorithms.hidden_lines.occluders import chord_sagittas
from algorithms.hidden_lines.visibility import DepthIndex, ModelTriangles
from algorithms.model.brep import BRepModel

from .polyhedra import BOX_FACES, block_with_square_hole, box_points, polyhedron, with_meshes


def lengths(curves, kind):
    return sum(c.length() for c in curves if c.kind is kind)


def views():
    return {s.name: s for s in standard_views(Projection.FIRST_ANGLE)}


def test_box_front_view_has_its_outline_visible_and_its_back_hidden():
    box = with_meshes(polyhedron(box_points(0, 0, 0, 100, 60, 20), BOX_FACES))
    result = project(box, views()["Front"])
    visible = [c for c in result.curves if c.kind is LineKind.VISIBLE]
    hidden = [c for c in result.curves if c.kind is LineKind.HIDDEN]
    assert lengths(visible, LineKind.VISIBLE) == pytest.approx(2 * 100 + 2 * 20)
    # The back face's edges lie exactly behind the front outline: hidden, superposed.
    assert lengths(hidden, LineKind.HIDDEN) == pytest.approx(2 * 100 + 2 * 20)
    assert all(isinstance(c, Line) and c.source.startswith("Edge") for c in result.curves)
    # Edges seen end-on (along the view direction) are not drawn.
    assert len(result.curves) == 8


def test_isometric_box_hides_the_three_back_edges():
    box = with_meshes(polyhedron(box_points(0, 0, 0, 10, 10, 10), BOX_FACES))
    result = project(box, views()["Isometric"])
    assert len([c for c in result.curves if c.kind is LineKind.VISIBLE]) == 9
    assert len([c for c in result.curves if c.kind is LineKind.HIDDEN]) == 3
    assert not project(box, views()["Isometric"], hidden=False).curves[0].kind is LineKind.HIDDEN


def test_hole_walls_are_hidden_in_the_front_view_and_visible_in_plan():
    block = with_meshes(block_with_square_hole())
    front = project(block, views()["Front"]).curves
    # The hole's four vertical edges show as hidden lines at x = 10 and x = 20, two
    # superposed at each, the plate's height long.
    vertical_hidden = [c for c in front if c.kind is LineKind.HIDDEN
                       and abs(c.start[0] - c.end[0]) < 1e-9 and 10 <= c.start[0] <= 20]
    assert sum(c.length() for c in vertical_hidden) == pytest.approx(4 * 10)
    assert {round(c.start[0]) for c in vertical_hidden} == {10, 20}
    plan = project(block, views()["Top"]).curves
    inner = [c for c in plan if c.kind is LineKind.VISIBLE
             and 10 <= min(c.start[0], c.end[0]) and max(c.start[0], c.end[0]) <= 20
             and 10 <= min(c.start[1], c.end[1]) and max(c.start[1], c.end[1]) <= 20]
    assert sum(c.length() for c in inner) == pytest.approx(40)


def test_a_crossing_splits_an_edge_into_visible_and_hidden_spans():
    # A tall thin wall in front of a long low bar: the bar's top edge passes behind it.
    bar = polyhedron(box_points(0, 10, 0, 100, 20, 10), BOX_FACES)
    wall = polyhedron(box_points(40, 0, 0, 60, 5, 30), BOX_FACES)
    faces = bar.faces + tuple(type(f)(**{**f.__dict__, "id": f"Face{int(f.id[4:]) + 6}"})
                              for f in wall.faces)
    edges = bar.edges + tuple(type(e)(**{**e.__dict__, "id": f"Edge{int(e.id[4:]) + 12}"})
                              for e in wall.edges)
    faces = tuple(type(f)(**{**f.__dict__, "loops": tuple(
        type(l)(tuple(type(u)(f"Edge{int(u.edge[4:]) + 12}", u.reversed) for u in l.uses), l.outer)
        for l in f.loops)}) if int(f.id[4:]) > 6 else f for f in faces)
    model = with_meshes(BRepModel(faces, edges, bar.vertices, 1.0))
    curves = project(model, views()["Front"]).curves
    top = [c for c in curves if isinstance(c, Line) and c.start[1] == pytest.approx(10)
           and c.end[1] == pytest.approx(10) and c.source in ("Edge5", "Edge7")]
    visible = sum(c.length() for c in top if c.kind is LineKind.VISIBLE)
    hidden = sum(c.length() for c in top if c.kind is LineKind.HIDDEN)
    # The bar's front top edge is hidden only where the wall stands before it; its back
    # top edge is hidden all along, behind the bar's own front face.
    assert visible == pytest.approx(100 - 20)
    assert hidden == pytest.approx(20 + 100)
    assert len([c for c in top if c.kind is LineKind.VISIBLE]) == 2


def _splits(polylines: list[np.ndarray]) -> list[list[float]]:
    found = _split_fractions(polylines, 1e-6, chord_sagittas(polylines))
    return [sorted({round(float(p), 6) for p in positions}) for positions in found]


def test_a_curve_ending_on_another_s_sample_splits_it_there():
    # The stem of a T ends exactly on a sample between two chords of the bar.
    bar = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    stem = np.array([[1.0, 0.0], [1.0, 1.0]])
    assert _splits([bar, stem]) == [[1.0], [0.0]]


def test_two_samplings_of_one_arc_do_not_cut_each_other_at_shared_samples():
    angles = np.linspace(0, np.pi / 2, 33)
    fine = 10 * np.c_[np.cos(angles), np.sin(angles)]
    coarse = fine[::8]
    assert _splits([coarse, fine])[1] == [0.0, 32.0]


def test_a_curve_s_last_sample_is_no_neighbour_of_the_next_curve_s_first():
    # The second curve runs along the base and ends on it; the third starts on it
    # elsewhere. The second's end is where the base may change visibility.
    base = np.array([[0.0, 0.0], [4.0, 0.0]])
    along = np.array([[0.0, 0.0], [1.0, 0.0]])
    stem = np.array([[3.0, 0.0], [3.0, 1.0]])
    assert _splits([base, along, stem])[0] == [0.0, 0.25, 0.75]


def test_depth_index_answers_node_queries():
    box = with_meshes(polyhedron(box_points(0, 0, 0, 10, 10, 10), BOX_FACES))
    index = DepthIndex(ModelTriangles.of(box), views()["Front"], depth_tolerance=1e-6)
    nodes = box.nodes()
    hidden = index.occluded(nodes + np.array([0, 1e-3, 0]) * (nodes[:, 1:2] > 5))
    # The four nodes on the far side (y = 10) are behind the front face.
    assert hidden.tolist() == (nodes[:, 1] > 5).tolist()



@pytest.mark.parametrize("view", ["Front", "Isometric"])
def test_one_pass_depth_queries_answer_as_the_triangle_grid_does(view):
    # A block with a square hole seen from the front and slanting, queried at random points
    # through its volume and on its own edges: both ways of pairing points with triangles
    # must judge every point alike.
    model = with_meshes(block_with_square_hole())
    triangles = ModelTriangles.of(model)
    low, high = (np.asarray(v, dtype=float) for v in model.bounding_box())
    rng = np.random.default_rng(15)
    points = np.vstack([low + rng.random((4000, 3)) * (high - low),
                        np.concatenate([e.points for e in model.edges])])
    answers = [DepthIndex(triangles, views()[view], 1e-6, 1e-6, repeated=repeated)
               .occluded(points) for repeated in (True, False)]
    assert 0 < answers[0].sum() < len(points)
    assert answers[1].tolist() == answers[0].tolist()



def test_one_pass_depth_queries_meet_slanting_slivers_as_the_grid_does():
    # Long thin triangles at random slants and depths over random points: a sliver's box
    # spans rows the sliver itself misses, or meets only beside the points (which lie in a
    # band across the view), and points near its sides must still meet it.
    rng = np.random.default_rng(7)
    spec = views()["Front"]
    start = rng.uniform(0, 100, (300, 2))
    end = start + rng.normal(0, 40, (300, 2))
    side = rng.normal(0, 0.5, (300, 2))
    flat = np.stack([start, end, start + side], axis=1)              # view x, view y
    depth = rng.uniform(-50, 50, (300, 3))
    basis = np.array([spec.right, spec.up, spec.direction], dtype=float)
    corners = np.concatenate([flat, depth[:, :, None]], axis=2) @ basis
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    facing = normals @ np.asarray(spec.direction, dtype=float) > 0
    corners = np.where(facing[:, None, None], corners, corners[:, ::-1])
    normals = np.where(facing[:, None], normals, -normals)
    triangles = ModelTriangles(corners, np.arange(300), {}, normals, 150.0)
    points = np.concatenate([rng.uniform((40, -20), (60, 120), (3000, 2)),
                             rng.uniform(-50, 50, (3000, 1))],
                            axis=1) @ basis
    answers = [DepthIndex(triangles, spec, 1e-6, 1e-3, repeated=repeated).occluded(points)
               for repeated in (True, False)]
    assert 0 < answers[0].sum() < len(points)
    assert answers[1].tolist() == answers[0].tolist()


def test_edge_classes_of_a_box_are_all_sharp():
    box = polyhedron(box_points(0, 0, 0, 1, 1, 1), BOX_FACES)
    assert set(edge_classes(box).values()) == {"sharp"}


def test_plane_face_domains_know_holes_far_from_the_face_s_origin():
    """Plane parameters are lengths, not angles: a hole 20 mm from the face's reference
    point must not be dropped as if it lay beyond half a turn."""
    from algorithms.model.surfaces import FaceDomain

    points = box_points(0, 0, 0, 60, 60, 10) + box_points(45, 45, 0, 55, 55, 10)
    bottom = [[0, 3, 2, 1], [8, 9, 10, 11]]
    top = [[4, 5, 6, 7], [12, 15, 14, 13]]
    walls = [[[8, 12, 13, 9]], [[9, 13, 14, 10]], [[10, 14, 15, 11]], [[11, 15, 12, 8]]]
    plate = polyhedron(points, [bottom, top] + BOX_FACES[2:] + walls)
    domain = FaceDomain(plate.faces[1], plate)
    points = np.array([[50.0, 50.0, 10.0], [20.0, 20.0, 10.0], [70.0, 50.0, 10.0]])
    assert domain.contains(points).tolist() == [False, True, False]
