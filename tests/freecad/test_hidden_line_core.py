"""Our hidden-line core on curved solids, against TechDraw's projectEx and against geometry."""
from __future__ import annotations

import math

import numpy as np

import FreeCAD
import Part
import pytest

from algorithms.drawing.primitives import Arc, Ellipse, LineKind, Polyline
from algorithms.hidden_lines.agreement import sample_curve
from algorithms.hidden_lines.clarification import merge_superposed
from algorithms.hidden_lines.core import HiddenLineCore
from supermodel_wb.adapter import model_for_hidden_lines
from supermodel_wb.crosscheck import crosscheck_views
from supermodel_wb.kernel import FreeCADKernel
from algorithms.decisions.line_policy import AGREEMENT_NEEDED, TimeBudget, own_or_techdraw
from tests.model_on_sheet import is_in_sight


def cone_frustum():
    return Part.makeCone(10, 4, 20)


def half_cone_point():
    """A drill point halved: each cone face runs from its seam to its apex, where the
    angle about the axis means nothing (its loop steps half a turn across the apex)."""
    point = Part.makeCone(10, 0, 12)
    return point.cut(Part.makeBox(30, 30, 30, FreeCAD.Vector(-15, 0, -5))).Solids[0]


def slotted_plate():
    """A plate with a through slot (a box and two cylinders cut out): the slot's flat
    sides meet its round ends tangentially, but the boolean records no continuity, so
    TechDraw draws those tangent edges as sharp ones."""
    plate = Part.makeBox(60, 30, 8)
    slot = Part.makeBox(20, 10, 10, FreeCAD.Vector(20, 10, -1))
    for x in (20, 40):
        slot = slot.fuse(Part.makeCylinder(5, 10, FreeCAD.Vector(x, 15, -1)))
    return plate.cut(slot.removeSplitter()).removeSplitter().Solids[0]


def capped_sphere():
    cap = Part.makeBox(30, 30, 30, FreeCAD.Vector(-15, -15, 3))
    return Part.makeSphere(10).cut(cap).Solids[0]


def boss_on_plate():
    plate = Part.makeBox(60, 40, 6)
    boss = Part.makeCylinder(8, 14, FreeCAD.Vector(20, 20, 6))
    hole = Part.makeCylinder(4, 30, FreeCAD.Vector(20, 20, -1))
    return plate.fuse(boss).cut(hole).removeSplitter().Solids[0]


@pytest.mark.parametrize("make", [lambda: Part.makeCylinder(10, 20), cone_frustum,
                                  half_cone_point, capped_sphere, boss_on_plate, slotted_plate])
def test_curved_solids_agree_with_techdraw_in_every_view(make):
    """The far half of a base circle is hidden by the solid's own curved face; a circle
    ends exactly where the outline generators touch it (within a chord's sagitta)."""
    solid = make()
    core = HiddenLineCore(model_for_hidden_lines(solid))
    for spec in crosscheck_views():
        record = own_or_techdraw(FreeCADKernel(solid), core, spec, True,
                                 TimeBudget(float("inf"))).record
        shares = [v for kind in ("visible", "hidden") for v in record[kind].values()
                  if v is not None]
        assert min(shares) >= AGREEMENT_NEEDED, (spec.name, record)


def test_a_torus_outline_is_visible_where_techdraw_draws_its_seam_hidden():
    """TechDraw (projectEx and DrawViewPart) draws the outer outline of a torus seen
    side-on as hidden where the surface's seam circle lies under it. It is the outline of
    the nearest surface there: visible."""
    solid = Part.makeTorus(20, 5)
    spec = next(s for s in crosscheck_views() if s.name == "Front")
    curves = HiddenLineCore(model_for_hidden_lines(solid)).project(spec).curves
    # The rings' far halves lie under their near halves: a drawing shows each line once.
    curves, _ = merge_superposed(curves, 0.05)
    visible = [c for c in curves if c.kind is LineKind.VISIBLE]
    outer = [c for c in visible if isinstance(c, (Polyline, Arc, Ellipse))]
    rightmost = max(max(p[0] for p in c.points) if isinstance(c, Polyline)
                    else c.centre[0] + c.radius if isinstance(c, Arc) else c.centre[0] + c.major
                    for c in outer)
    leftmost = min(min(p[0] for p in c.points) if isinstance(c, Polyline)
                   else c.centre[0] - c.radius if isinstance(c, Arc) else c.centre[0] - c.major
                   for c in outer)
    assert math.isclose(rightmost, 25.0, abs_tol=0.01)
    assert math.isclose(leftmost, -25.0, abs_tol=0.01)
    length = sum(c.length() for c in visible)
    # Two straight lines of 40 mm and the two outer half circles of radius 5.
    assert length == pytest.approx(2 * 40 + 2 * math.pi * 5, rel=0.01)



def filleted_hole_plate():
    plate = Part.makeBox(30, 20, 8).cut(Part.makeCylinder(4, 10, FreeCAD.Vector(15, 10, -1)))
    rims = [e for e in plate.Edges if isinstance(e.Curve, Part.Circle)]
    return plate.makeFillet(1.5, rims).Solids[0]


def half_ring():
    return Part.makeTorus(20, 5, FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), -180, 180, 180)


@pytest.mark.parametrize("make", [filleted_hole_plate, capped_sphere, half_ring,
                                  lambda: Part.makeTorus(20, 5)])
def test_a_rectangular_domain_answers_as_its_loops_counted_one_by_one(make):
    """A face whose loops are rectangles in (u, v) or run once round the axis at one
    height (a fillet ring, a half ring, a capped sphere) is inside within them: the short
    cut must give what counting the loops' crossings gives, at and near the loops too."""
    from algorithms.model.brep import SurfaceKind
    from algorithms.model.surfaces import FaceDomain

    model = model_for_hidden_lines(make())
    rng = np.random.default_rng(3)
    banded = 0
    for face in model.faces:
        if face.kind not in (SurfaceKind.TORUS, SurfaceKind.SPHERE):
            continue
        domain = FaceDomain(face, model)
        loops = domain.loops
        # Angles as the surface's parameters give them: within half a turn of zero.
        uv = np.vstack([rng.uniform(-math.pi, math.pi, (3000, 2))] + [
            (l + rng.normal(0, 1e-6, l.shape) + math.pi) % (2 * math.pi) - math.pi
            for l in loops])
        short_cut = domain.contains_uv(uv)
        banded += domain._rectangles is not None
        domain._rectangles = None
        assert short_cut.tolist() == domain.contains_uv(uv).tolist(), face.id
        assert short_cut.any()
    assert banded


def test_tangent_edges_come_apart_with_their_visibility():
    solid = slotted_plate()
    core = HiddenLineCore(model_for_hidden_lines(solid))
    spec = next(s for s in crosscheck_views() if s.name == "Isometric")
    result = core.project(spec)
    sources = {c.source for c in result.tangent_curves}
    assert sources and sources <= set(result.tangent_edges)
    assert not sources & {c.source for c in result.curves}
    kinds = {c.kind for c in result.tangent_curves}
    # Four tangent lines at the top of the slot are seen, those at its bottom are not.
    assert kinds == {LineKind.VISIBLE, LineKind.HIDDEN}


def two_freeform_halves():
    """A solid of revolution whose profile is two B-spline arcs meeting tangentially at
    the equator: two freeform faces, a tangent edge between them."""
    radius, height = 10.0, 6.0
    halves = []
    for sign in (-1.0, 1.0):
        ellipse = Part.Ellipse(FreeCAD.Vector(0, 0, 0), radius, height)
        arc = Part.Edge(ellipse.toBSpline(0.0 if sign > 0 else -math.pi / 2,
                                          math.pi / 2 if sign > 0 else 0.0))
        arc.rotate(FreeCAD.Vector(), FreeCAD.Vector(1, 0, 0), 90)   # into the x-z plane
        halves.append(arc)
    top, bottom = FreeCAD.Vector(0, 0, height), FreeCAD.Vector(0, 0, -height)
    axis = Part.LineSegment(bottom, top).toShape()
    wire = Part.Wire(Part.__sortEdges__(halves + [axis]))
    solid = Part.Face(wire).revolve(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 360)
    return Part.Solid(Part.Shell(solid.Faces)) if solid.ShapeType != "Solid" else solid


def test_a_tangent_edge_is_drawn_where_the_surface_folds_back_at_it():
    """The equator of two freeform halves is a tangent edge: not drawn in the front view
    (the surface runs on across it) but the whole outline in the top view, where both
    halves fall inside it; neither half's own outline finds it, lying on its boundary."""
    solid = two_freeform_halves()
    model = model_for_hidden_lines(solid)
    core = HiddenLineCore(model)
    equator = [e for e in core.tangent_edges
               if abs(model.edge(e).points[:, 2]).max() < 1e-6]
    assert len(equator) == 1
    views = {s.name: s for s in crosscheck_views()}
    top = core.project(views["Top"])
    drawn = [c for c in top.curves if c.source == equator[0]]
    assert {c.kind for c in drawn} == {LineKind.VISIBLE}
    assert sum(c.length() for c in drawn) == pytest.approx(2 * math.pi * 10, rel=0.01)
    front = core.project(views["Front"])
    # Only at its two ends, where the front view grazes it, does it fold back.
    assert sum(c.length() for c in front.curves if c.source == equator[0]) < 0.1 * 20
    assert {c.kind for c in front.tangent_curves if c.source == equator[0]} \
        == {LineKind.VISIBLE, LineKind.HIDDEN}


def plate_with_rounded_concave_side():
    """A 16 mm plate with a corner cut away by a cylinder of radius 100 (a concave side
    wall), the wall's top and bottom edges rounded (r 0.2): tori. In the isometric view,
    seen from below, the bottom round's outline is the plate's outline and the top
    round's runs behind the plate near the middle of the wall, where the wall is seen
    edge-on (the caster cover's slotted arms)."""
    plate = Part.makeBox(40, 16, 40, FreeCAD.Vector(0, -16, -40))
    cut = Part.makeCylinder(100, 30, FreeCAD.Vector(93.7, -20, -93.7), FreeCAD.Vector(0, 1, 0))
    solid = plate.cut(cut).Solids[0]
    wall = next(f for f in solid.Faces if type(f.Surface).__name__ == "Cylinder")
    rims = [e for e in wall.Edges if type(e.Curve).__name__ == "Circle"]
    return solid.makeFillet(0.2, rims).Solids[0]


def test_small_rounds_outlines_are_hidden_where_freecad_finds_material_in_front():
    """Each drawn piece of the rounds' outlines has the visibility FreeCAD's own ray test
    gives its model point (the round's point on the line of sight through the drawn
    point). The outline of a round starts on its tangent edge with the wall, where its
    first sample was repeated: a chord of no length counted as a right-angle turn, and
    that sagitta (0.3 mm on the caster cover) let the bottom round's outline, 0.13-0.2 mm
    beside the bottom face's edge, pass as wholly behind that face; hidden, it did not cut
    the top round's outline where it passes behind the plate."""
    solid = plate_with_rounded_concave_side()
    spec = next(s for s in crosscheck_views() if s.name == "Isometric")
    towards = FreeCAD.Vector(*spec.direction)
    rounds = {f"Face{i + 1}": face for i, face in enumerate(solid.Faces)
              if type(face.Surface).__name__ == "Toroid"}
    assert len(rounds) == 2
    curves = [c for c in HiddenLineCore(model_for_hidden_lines(solid)).project(spec).curves
              if c.source in rounds]
    checked = {LineKind.VISIBLE: [0, 0], LineKind.HIDDEN: [0, 0]}   # agree, disagree
    for curve in curves:
        for x, y in sample_curve(curve, 0.5)[1:-1]:   # ends: where visibility changes
            through = FreeCAD.Vector(*(x * np.array(spec.right) + y * np.array(spec.up)))
            sight = Part.LineSegment(through - towards * 200, through + towards * 200)
            _, pairs, _ = rounds[curve.source].distToShape(sight.toShape())
            checked[curve.kind][is_in_sight(solid, pairs[0][0], spec.direction)
                                == (curve.kind is LineKind.VISIBLE)] += 1
    for kind, (disagree, agree) in checked.items():
        assert agree > 5 and disagree <= 1, (kind, checked)
