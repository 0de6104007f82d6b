"""Algorithm D (thesis 7.3) on the thesis's example objects, through the real kernel."""
from __future__ import annotations

import numpy as np
import pytest

from algorithms.decisions.sectioning import Removal, algorithm_d, section_break_even, section_planes
from algorithms.drawing.primitives import ViewKind
from algorithms.drawing.views import ViewSpec, view_frame

from .test_view_selection import MANIFEST, example, face_at


def view_along(direction):
    d, right, up = view_frame(direction)
    return ViewSpec("View", ViewKind.EXTERIOR, d, right, up)


def test_break_even_of_the_worked_example():
    # 7.3: with U(X22) = 0.9 the strategies are equally attractive at P = 4/9.
    assert section_break_even(0.9) == pytest.approx(4 / 9)
    with pytest.raises(ValueError):
        section_break_even(0.3)


def test_the_fig_6_1_block_gets_no_section():
    model, core = example("fig6_1_block.FCStd")
    for arrow in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        for online in (True, False):
            decision = algorithm_d(model, core, view_along(arrow), online=online)
            assert not decision.section, (arrow, online, decision.steps)


def _strips(model):
    surfaces = MANIFEST["fig6_6_hidden_steps.FCStd"]["surfaces"]
    return {k: face_at(model, surfaces[k]["point"]).id for k in "123456"}


def test_fig_6_6_is_cut_just_before_surface_2_when_the_steps_matter():
    """7.2: removing the model from surface 1 to just before surface 2 shows surfaces 2-6.
    With no classes, surface 1 (nearest, wholly visible) is surface N and the view stays
    exterior; with 2-6 hard interfaces, N is surface 2, mostly hidden, and the wall in
    front of it lies over it: the section plane goes just before it."""
    model, core = example("fig6_6_hidden_steps.FCStd")
    spec = view_along((1, 0, 0))
    strips = _strips(model)
    plain = algorithm_d(model, core, spec)
    assert not plain.section and plain.surface == strips["1"]
    classes = {strips[k]: "HardInterface" for k in "23456"}
    for online in (True, False):
        decision = algorithm_d(model, core, spec, classes, online=online)
        assert decision.section, decision.steps
        assert decision.surface == strips["2"]
        assert 40.0 < decision.plane_point[0] < 41.0
        assert decision.plane_normal == pytest.approx((1.0, 0.0, 0.0))
        assert decision.evidence["S"] >= 2 / 3 * decision.evidence["T"]
    assert decision.evidence["G"] >= 100


def test_customary_planes_through_hole_axes_and_of_symmetry():
    # Fig. 7.3: the two section planes of the figure, P-P at x = 30 and Q-Q at x = 70.
    model, _ = example("fig7_3_section_block.FCStd")
    planes = section_planes(model, (1.0, 0.0, 0.0))
    expected = MANIFEST["fig7_3_section_block.FCStd"]["expected"]["section_planes_x"]
    assert sorted(p.depth for p in planes) == pytest.approx(expected)
    assert all(p.kinds == ("through hole axes",) and len(p.holes) >= 2 for p in planes)
    # The mounting plate seen from the front: the counterbored bore's plane is also the
    # plate's plane of symmetry; the corner holes give one plane per row.
    model, _ = example("mounting_plate.FCStd")
    planes = section_planes(model, (0.0, -1.0, 0.0))
    assert [p.kinds for p in planes].count(("through hole axes", "symmetry plane")) == 1
    assert len(planes) == 3
    # The Fig. 6.1 block has no hole and no symmetry across x.
    model, _ = example("fig6_1_block.FCStd")
    assert section_planes(model, (1.0, 0.0, 0.0)) == []


def test_the_drawing_reports_algorithm_d_for_each_orthographic_view():
    """Algorithm B already looks at Fig. 6.6 from X' (its sample found X unclear): from
    there no normal surface hides behind another, and D keeps every view exterior, with
    its evidence in the report."""
    import os

    import FreeCAD

    import supermodel_wb

    from .test_view_selection import EXAMPLES

    model, _ = example("fig6_6_hidden_steps.FCStd")
    classes = {face_id: "HardInterface" for key, face_id in _strips(model).items()
               if key != "1"}
    entry = MANIFEST["fig6_6_hidden_steps.FCStd"]
    document = FreeCAD.openDocument(os.path.join(EXAMPLES, "fig6_6_hidden_steps.FCStd"))
    try:
        part = document.getObject(entry["object"])
        result = supermodel_wb.build_drawing(document, part, face_classes=classes)
        views = {v["name"]: v for v in result.report["views"]}
        assert views["Front"]["direction"] == pytest.approx([-1.0, 0.0, 0.0], abs=1e-9)
        for name, view in views.items():
            if name == "Isometric":
                assert "section" not in view
                continue
            assert view["section"]["section"] is False
            assert any(step.startswith("7.3.7") for step in view["section"]["steps"])
            assert view["section"]["steps"][-1].startswith("7.2 (ADR 0006): no bore")
        assert not any("Algorithm D" in w for w in result.report["warnings"])
    finally:
        FreeCAD.closeDocument(document.Name)


def test_a_section_on_plane_p_p_of_fig_7_3_is_hatched_on_the_cut_faces_only():
    import os

    import FreeCAD

    from algorithms.kernel import KernelError
    from algorithms.sections.views import section_view
    from supermodel_wb.kernel import FreeCADKernel

    from .test_view_selection import EXAMPLES

    entry = MANIFEST["fig7_3_section_block.FCStd"]
    document = FreeCAD.openDocument(os.path.join(EXAMPLES, "fig7_3_section_block.FCStd"))
    try:
        solid = document.getObject(entry["object"]).Shape.copy()
    finally:
        FreeCAD.closeDocument(document.Name)
    spec = view_along((1, 0, 0))
    section = section_view(FreeCADKernel(solid), spec, [Removal(30.0)], scale=1.0)
    # 8.5: the block's lines are horizontal and vertical (class M1): 45 degrees; the pitch
    # is 5 % of the distance covered, rounded to a standard pitch (about 4 to 6 mm here).
    assert section.angle.angle_deg == 45.0 and section.angle.view_class == "M1"
    assert 3.0 <= section.pitch <= 6.0
    assert all(l.kind.value == "hatch" for l in section.hatching)
    # Every hatch line lies on the cut faces: its middle, put back on the plane x = 30,
    # is inside the cut solid's faces there and not in a bore.
    right, up = np.array(spec.right), np.array(spec.up)
    cut_faces_area = section.cut_area
    assert 0 < cut_faces_area < 70 * 50
    for line in section.hatching:
        u, v = np.mean([line.start, line.end], axis=0)
        point = FreeCAD.Vector(*(u * right + v * up))
        point.x = 30.0
        assert solid.isInside(point, 1e-6, True), (u, v)
    assert sum(l.length() for l in section.hatching) * section.pitch == pytest.approx(
        cut_faces_area, rel=0.05)
    with pytest.raises(KernelError, match="leaves nothing|cuts no material"):
        section_view(FreeCADKernel(solid), spec, [Removal(-10.0)], scale=1.0)


def _section_of_example(name, direction, point):
    import os

    import FreeCAD

    from algorithms.sections.views import section_view
    from supermodel_wb.kernel import FreeCADKernel

    from .test_view_selection import EXAMPLES

    document = FreeCAD.openDocument(os.path.join(EXAMPLES, name))
    try:
        solid = document.getObject(MANIFEST[name]["object"]).Shape.copy()
    finally:
        FreeCAD.closeDocument(document.Name)
    spec = view_along(direction)
    return spec, section_view(FreeCADKernel(solid), spec, [Removal(float(np.dot(point, spec.direction)))],
                              scale=1.0)


def _inside_triangle(point, corners, margin):
    """Whether ``point`` lies inside the triangle, at least ``margin`` from its sides."""
    signs = []
    for a, b in zip(corners, np.roll(corners, -1, axis=0)):
        edge = b - a
        signs.append((edge[0] * (point[1] - a[1]) - edge[1] * (point[0] - a[0]))
                     / np.linalg.norm(edge))
    return all(s > margin for s in signs) or all(s < -margin for s in signs)


@pytest.mark.parametrize("direction", [(1, 0, 0), (-1, 0, 0)])
def test_the_rib_of_the_ribbed_bracket_cut_lengthwise_is_not_hatched(direction):
    """8.3.3: the section on the bracket's middle plane x = 40 cuts its 8 mm rib
    lengthwise; the rib's far side, 4 behind the plane (r = 4/40), passes the three tests.
    Its triangle (30 mm legs in the inside corner) is left clear, the flanges hatched, and
    the rib's junctions with the flanges drawn continuous."""
    from algorithms.drawing.primitives import Line, LineKind

    entry = MANIFEST["ribbed_bracket.FCStd"]
    x = entry["key_dimensions"]["rib_plane_x"]
    spec, section = _section_of_example("ribbed_bracket.FCStd", direction, (x, 0.0, 0.0))
    (rib,) = [record for record in section.ribs if record["rib"]]
    assert rib["tests"]["c"]["depth_behind_plane"] == pytest.approx(4.0)
    assert rib["tests"]["c"]["relative_distance"] == pytest.approx(0.1)
    corners = spec.project(np.array([[x, 30.0, 10.0], [x, 60.0, 10.0], [x, 60.0, 40.0]]))
    for line in section.hatching:
        for t in (0.25, 0.5, 0.75):
            point = np.add(line.start, t * np.subtract(line.end, line.start))
            assert not _inside_triangle(point, corners, 1e-6), (line.start, line.end)
    rib_area = 30.0 * 30.0 / 2
    hatched = sum(l.length() for l in section.hatching) * section.pitch
    assert hatched == pytest.approx(section.cut_area - rib_area, rel=0.03)

    # The junctions on the base's top (z = 10) and the upright's face (y = 60), hidden
    # behind the cut face, are drawn as visible lines; the hypotenuse is the cut's outline.
    def ends(points):
        return frozenset(tuple(np.round(p, 6)) for p in points)

    visible = {ends([c.start, c.end]) for c in section.curves + section.junctions
               if isinstance(c, Line) and c.kind is LineKind.VISIBLE}
    assert {ends(corners[[0, 1]]), ends(corners[[1, 2]]), ends(corners[[2, 0]])} <= visible
    assert rib["junction_lines"] == 2 and rib["junction_length"] == pytest.approx(60.0)


def test_the_fig_7_3_block_has_no_rib():
    """The block cut on plane P-P: its far end, a plane facing away, lies at relative
    distance 1 (and the through bore leaves part of it outside the cut area); the bores
    are curved: nothing passes all three tests of 8.3.3."""
    _, section = _section_of_example("fig7_3_section_block.FCStd", (1, 0, 0), (30.0, 0.0, 0.0))
    assert section.ribs and not any(record["rib"] for record in section.ribs)
    failed = [(record["tests"]["a"]["surface"], record["failed"]) for record in section.ribs]
    assert [f for surface, f in failed if surface == "plane"] == [["b", "c"]]
    assert all("a" in f for surface, f in failed if surface != "plane")


def test_a_cut_that_parts_the_material_behind_the_plane_keeps_every_piece():
    """A fork seen from the front, cut behind its slot's mouth: both prongs are drawn and
    hatched, not only the larger."""
    import FreeCAD
    import Part

    from algorithms.sections.views import section_view
    from supermodel_wb.kernel import FreeCADKernel

    fork = Part.makeBox(100, 60, 20).cut(Part.makeBox(40, 41, 22, FreeCAD.Vector(30, 20, -1)))
    spec = view_along((0, -1, 0))
    section = section_view(FreeCADKernel(fork), spec, [Removal(-30.0)], scale=1.0)
    assert len(section.shape.Solids) == 2
    assert section.cut_area == pytest.approx(2 * 30 * 20)
    hatched = sum(l.length() for l in section.hatching) * section.pitch
    assert hatched == pytest.approx(section.cut_area, rel=0.05)
    right, up = np.array(spec.right), np.array(spec.up)
    xs = [float(np.mean([l.start, l.end], axis=0) @ [right[0], up[0]])
          for l in section.hatching]
    assert min(xs) < 30 and max(xs) > 70           # on both prongs, either side of the slot


@pytest.mark.slow  # the fuzzy boolean on a large housing: about 20 s
def test_a_part_the_exact_boolean_leaves_whole_is_cut_fuzzily(corpus):
    """nist_ctc_02 (a STEP housing): OCCT's exact boolean with the removal prism on its
    bearing bores' plane keeps the whole part; the fuzzy one cuts it."""
    import os

    import FreeCAD

    from supermodel_wb.loaders import load_part
    from supermodel_wb.objects import largest_solid
    from algorithms.sections.views import section_view
    from supermodel_wb.kernel import FreeCADKernel

    path = os.path.join(corpus, "nist", "nist_ctc_02_asme1_ap242-e2.stp")
    loaded = load_part(path)
    try:
        solid = largest_solid(loaded.obj.Shape)[0].copy()
    finally:
        FreeCAD.closeDocument(loaded.doc.Name)
    spec = view_along((0, 0, -1))
    section = section_view(FreeCADKernel(solid), spec, [Removal(185.0)], scale=0.1)
    assert section.shape.Volume < 0.6 * solid.Volume
    assert section.cut_area > 5e4 and section.hatching
