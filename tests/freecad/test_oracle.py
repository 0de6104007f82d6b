"""The hidden-line oracle on real solids whose answer is known by construction (issue 15).

Each part is built so that where a line is visible or hidden follows from its dimensions
alone; the oracle must say so, confirm TechDraw's projectEx there, and catch a projection
made wrong on purpose with the right figures.
"""
from __future__ import annotations

import math

import FreeCAD
import numpy as np
import Part
import pytest

from algorithms.drawing.primitives import Line, LineKind
from algorithms.drawing.views import ViewKind, view_spec
from algorithms.hidden_lines.oracle import (
    DEPTH_FRACTION,
    MIN_DEPTH_TOLERANCE,
    SourceKind,
    Verdict,
)
from algorithms.hidden_lines.view_lines import as_drawn
from supermodel_wb.oracle_input import OracleSolid, _array, _normals
from supermodel_wb.projection import project_view

V = FreeCAD.Vector
FRONT = view_spec("Front", ViewKind.EXTERIOR, (0.0, -1.0, 0.0))     # x right, z up
TOP = view_spec("Top", ViewKind.EXTERIOR, (0.0, 0.0, 1.0))          # x right, y up
ISOMETRIC = view_spec("Isometric", ViewKind.PICTORIAL, (1.0, -1.0, 1.0))


def verdict_at(oracle, point, along=(1.0, 0.0)) -> Verdict:
    """The oracle's word at one view point, on a line running ``along``."""
    return Verdict(int(oracle.verdicts(np.array([point], float), np.array([along], float))[0]))


def box_behind_box() -> Part.Shape:
    """A slab carrying a low wide box in front (x 10-30, z 5-20) and a tall narrow one
    behind it (x 15-25, y 30-40, z 5-35): seen from the front, the tall box's vertical
    edges are hidden up to z = 20 and visible above it."""
    slab = Part.makeBox(40, 40, 5)
    near = Part.makeBox(20, 10, 15, V(10, 0, 5))
    far = Part.makeBox(10, 10, 30, V(15, 30, 5))
    return slab.fuse([near, far]).removeSplitter().Solids[0]


def bored_plate() -> Part.Shape:
    """A 40 x 10 x 30 plate with a dia 10 bore along y through (20, z 15)."""
    plate = Part.makeBox(40, 10, 30)
    return plate.cut(Part.makeCylinder(5, 10, V(20, 0, 15), V(0, 1, 0))).Solids[0]


def sphere_before_bar() -> Part.Shape:
    """A sphere of radius 10 at the origin in front of a bar (x -30..30, y 20-25, z -4..4),
    joined to it by a dia 6 rod along y: seen from the front the bar's long edges at
    z = +-4 pass behind the sphere for |x| < sqrt(100 - 16)."""
    bar = Part.makeBox(60, 5, 8, V(-30, 20, -4))
    rod = Part.makeCylinder(3, 20, V(0, 0, 0), V(0, 1, 0))
    return bar.fuse([Part.makeSphere(10), rod]).removeSplitter().Solids[0]


def projectex(solid, spec):
    return as_drawn([], [], project_view(solid, spec, True).curves)[1]


@pytest.fixture(scope="module")
def boxes():
    return box_behind_box(), OracleSolid(box_behind_box())


def test_the_far_box_s_edges_are_hidden_where_the_near_box_covers_them(boxes):
    _, solid = boxes
    oracle = solid.view(FRONT)
    for x in (15.0, 25.0):
        assert verdict_at(oracle, (x, 12.0), (0.0, 1.0)) is Verdict.HIDDEN
        assert verdict_at(oracle, (x, 28.0), (0.0, 1.0)) is Verdict.VISIBLE
    assert verdict_at(oracle, (20.0, 35.0)) is Verdict.VISIBLE       # its top edge
    assert verdict_at(oracle, (20.0, 20.0)) is Verdict.VISIBLE       # the near box's top
    assert verdict_at(oracle, (20.0, 5.0)) is Verdict.HIDDEN         # ... its back, at the foot
    assert verdict_at(oracle, (5.0, 12.0), (0.0, 1.0)) is Verdict.NONE


def test_projectex_of_the_boxes_is_confirmed_and_complete(boxes):
    part, solid = boxes
    for spec in (FRONT, TOP, ISOMETRIC):
        verdict = solid.view(spec).judge(projectex(part, spec))
        assert verdict.visible_correct >= 0.995, spec.name
        assert verdict.hidden_correct is None or verdict.hidden_correct >= 0.995, spec.name
        assert verdict.missing < 0.5, spec.name
    hidden = solid.view(FRONT).judge(projectex(part, FRONT))
    # The far box's verticals, x = 15 and 25, z 5-20, and the near box's back edge on the
    # slab (z = 5, x 10-30: the near box's front face is flush with the slab's, so no
    # visible line lies over it), and nothing else is hidden.
    assert hidden.hidden_length == pytest.approx(15.0 + 15.0 + 20.0, abs=0.1)


def test_a_flipped_a_spurious_and_a_dropped_line_are_caught_with_their_lengths(boxes):
    part, solid = boxes
    oracle = solid.view(FRONT)
    drawn = projectex(part, FRONT)
    right = oracle.judge(drawn)
    hidden_line = max((c for c in drawn if c.kind is LineKind.HIDDEN), key=lambda c: c.length())
    flipped = [Line(c.start, c.end, LineKind.VISIBLE) if c is hidden_line else c for c in drawn]
    verdict = oracle.judge(flipped)
    flipped_length = hidden_line.length()             # the near box's back edge, 20 mm
    assert flipped_length == pytest.approx(20.0)
    assert verdict.visible_length == pytest.approx(right.visible_length + flipped_length)
    assert verdict.visible_confirmed == pytest.approx(right.visible_confirmed, abs=0.05)
    # Missing but within a tolerance of where the two hidden verticals cross it and of its
    # ends, where the near box's visible sides meet it.
    tolerance = oracle.tolerance
    assert flipped_length - 6.5 * tolerance <= verdict.missing_hidden <= flipped_length
    assert verdict.wrong[0].length == pytest.approx(flipped_length, abs=2 * tolerance)

    spurious = drawn + [Line((2.0, 3.0), (8.0, 3.0), LineKind.VISIBLE)]   # on the slab's face
    verdict = oracle.judge(spurious)
    assert verdict.visible_length == pytest.approx(right.visible_length + 6.0)
    assert verdict.visible_confirmed == pytest.approx(right.visible_confirmed)
    assert verdict.missing == pytest.approx(right.missing, abs=0.01)

    top_edge = [c for c in drawn if c.kind is LineKind.VISIBLE and c.length() > 9.9
                and min(c.start[1], c.end[1]) > 34.9]
    assert len(top_edge) == 1
    verdict = oracle.judge([c for c in drawn if c is not top_edge[0]])
    assert verdict.missing_visible == pytest.approx(10.0, abs=0.15)
    assert verdict.visible_correct == pytest.approx(right.visible_correct, abs=1e-3)
    assert verdict.missed[0].kind is LineKind.VISIBLE


def test_a_bore_end_on_shows_its_circles_and_side_on_hides_its_generators():
    part = bored_plate()
    solid = OracleSolid(part)
    front = solid.view(FRONT)
    for angle in range(0, 360, 30):
        a = math.radians(angle)
        on_circle = (20.0 + 5.0 * math.cos(a), 15.0 + 5.0 * math.sin(a))
        assert verdict_at(front, on_circle, (-math.sin(a), math.cos(a))) is Verdict.VISIBLE
    top = solid.view(TOP)
    for x in (15.0, 25.0):                      # the bore's outlines seen from above
        assert verdict_at(top, (x, 5.0), (0.0, 1.0)) is Verdict.HIDDEN
    for spec in (FRONT, TOP, ISOMETRIC):
        verdict = solid.view(spec).judge(projectex(part, spec))
        assert verdict.visible_correct >= 0.995, spec.name
        assert verdict.hidden_correct is None or verdict.hidden_correct >= 0.995, spec.name
        assert verdict.missing < 0.5, spec.name


def test_a_sphere_in_front_of_a_bar_hides_its_edges_and_shows_its_outline():
    part = sphere_before_bar()
    solid = OracleSolid(part)
    front = solid.view(FRONT)
    reach = math.sqrt(100.0 - 16.0)
    for z in (4.0, -4.0):
        assert verdict_at(front, (0.0, z)) is Verdict.HIDDEN
        assert verdict_at(front, (reach - 1.0, z)) is Verdict.HIDDEN
        assert verdict_at(front, (reach + 1.0, z)) is Verdict.VISIBLE
        assert verdict_at(front, (-20.0, z)) is Verdict.VISIBLE
    for angle in (30, 90, 150, 210, 270, 330):   # the outline, clear of the bar's edges
        a = math.radians(angle)
        assert verdict_at(front, (10 * math.cos(a), 10 * math.sin(a)),
                          (-math.sin(a), math.cos(a))) is Verdict.VISIBLE
    verdict = front.judge(projectex(part, FRONT))
    assert verdict.visible_correct >= 0.995 and verdict.hidden_correct >= 0.995
    # The bar's long edges behind the sphere, and the rod's circle on the bar.
    assert verdict.hidden_length == pytest.approx(4 * reach + 2 * math.pi * 3.0, abs=0.2)
    assert verdict.missing < 0.5


def bore_with_rounded_mouth() -> Part.Shape:
    """A 60 x 20 x 60 plate with a dia 30 bore along y through (30, z 30), its front rim
    rounded r 3 (the bearing housing's bore mouth): seen from the front, the round's
    tangent edge with the bore (the circle r 15 at y = 3) is the bore's outline, and
    nothing lies in front of it, as the round flares outwards towards the viewer."""
    plate = Part.makeBox(60, 20, 60)
    bored = plate.cut(Part.makeCylinder(15, 20, V(30, 0, 30), V(0, 1, 0)))
    rim = [e for e in bored.Edges if isinstance(e.Curve, Part.Circle)
           and abs(e.Curve.Radius - 15.0) < 1e-6 and abs(e.Curve.Center.y) < 1e-6]
    return bored.makeFillet(3.0, rim).Solids[0]


def rounded_drum() -> Part.Shape:
    """A drum r 20, 30 long along x, both rims rounded r 1: a convex solid, so every
    point of its outline is visible from anywhere (the belt tensioner's rounded rims)."""
    drum = Part.makeCylinder(20, 30, V(0, 0, 0), V(1, 0, 0))
    return drum.makeFillet(1.0, [e for e in drum.Edges if isinstance(e.Curve, Part.Circle)])


def outline_samples(oracle, source_part: str):
    """The oracle's hidden flags on the samples of outlines whose name has
    ``source_part``."""
    lines = [i for i, line in enumerate(oracle.lines)
             if line.kind is SourceKind.OUTLINE and source_part in line.source]
    rows = np.isin(oracle.samples.line, lines)
    return oracle.samples.hidden[rows], rows.sum()


def test_a_bore_s_outline_at_a_rounded_mouth_is_visible_though_its_rays_graze_the_round():
    part = bore_with_rounded_mouth()
    front = OracleSolid(part).view(FRONT)
    hidden, count = outline_samples(front, "outline")
    assert count > 100
    assert not hidden.any()
    verdict = front.judge(projectex(part, FRONT))
    assert verdict.visible_correct >= 0.995 and verdict.missing < 0.5


def test_every_outline_of_a_convex_drum_is_visible_from_any_side():
    part = rounded_drum()
    solid = OracleSolid(part)
    for spec in (ISOMETRIC, view_spec("Oblique", ViewKind.PICTORIAL, (0.4, -1.0, 0.25))):
        oracle = solid.view(spec)
        hidden, count = outline_samples(oracle, "outline")
        assert count > 100, spec.name
        assert not hidden.any(), spec.name
        assert oracle.caster.grazes > 0, spec.name       # the case was met, and settled


def test_an_edge_behind_the_drum_stays_hidden_where_its_ray_leaves_the_drum_at_a_slant():
    """The far rim's round seen through the drum: each ray runs inside the material and
    leaves it through the near side, grazing or not; hidden all the same."""
    part = rounded_drum()
    oracle = OracleSolid(part).view(view_spec("Oblique", ViewKind.PICTORIAL, (0.4, -1.0, 0.25)))
    s = oracle.samples
    behind = (s.points3d[:, 0] < 0.5) & (s.points3d @ np.array([0.0, 1.0, 0.0]) > 5.0)
    assert behind.sum() > 50
    assert s.hidden[behind & ~s.masked].all()


def test_the_oracle_s_figures_name_its_tolerances():
    solid = OracleSolid(bored_plate())
    figures = solid.view(ISOMETRIC).figures()
    assert figures["tolerance_mm"] == 0.05
    assert figures["depth_tolerance_mm"] == pytest.approx(
        max(DEPTH_FRACTION * solid.deflection, MIN_DEPTH_TOLERANCE), abs=1e-6)
    assert 0 < figures["rays"] <= figures["model_samples"]


def test_the_closed_form_normals_are_occt_s_on_every_analytic_surface():
    shapes = [Part.makeCylinder(3, 5, V(1, 2, 3), V(0.3, 0.2, 1)),
              Part.makeCone(4, 1, 6, V(1, 0, 0), V(1, 1, 0)), Part.makeCone(1, 4, 6),
              Part.makeSphere(5, V(1, 1, 1)), Part.makeTorus(10, 2, V(0, 1, 0), V(0, 0.5, 1))]
    checked = set()
    for shape in shapes:
        for face in shape.Faces:
            if isinstance(face.Surface, Part.Plane):
                continue
            points, _ = face.tessellate(0.05)
            exact = _array(face.normalAt(*face.Surface.parameter(p)) for p in points)
            found = _normals(face, _array(points), points)
            cosines = np.abs(np.einsum("ij,ij->i", exact, found))
            assert cosines.min() == pytest.approx(1.0, abs=1e-9), type(face.Surface).__name__
            checked.add(type(face.Surface).__name__)
    assert checked == {"Cylinder", "Cone", "Sphere", "Toroid"}
