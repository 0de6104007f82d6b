"""Algorithm F (thesis 8.3): superposed edges, tangent edges, weights and ISO 6410 threads."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from algorithms.drawing.primitives import (
    Arc,
    Ellipse,
    Line,
    LineKind,
    LineWeights,
    Polyline,
    Projection,
)
from algorithms.drawing.views import standard_views
from algorithms.hidden_lines.clarification import (
    ROOT_ARC_END_DEG,
    ROOT_ARC_START_DEG,
    ClarifyOptions,
    Continuity,
    choose_line_weights,
    clarify,
    edge_continuity,
    merge_superposed,
    superposition_tolerance,
)
from algorithms.model.brep import (
    BRepModel,
    CurveKind,
    Edge,
    EdgeUse,
    Face,
    Loop,
    Surface,
    SurfaceKind,
)

from algorithms.decisions.line_policy import ViewLines, clarified

from .polyhedra import unit_cube

V, H, T, C = LineKind.VISIBLE, LineKind.HIDDEN, LineKind.THIN, LineKind.CENTRE
VIEWS = {s.name: s for s in standard_views(Projection.FIRST_ANGLE)}


def by_source(curves, source):
    return [c for c in curves if c.source == source]


# --- 8.3.1 superposed edges -------------------------------------------------------------

def test_hidden_line_under_a_visible_one_disappears():
    visible = Line((0.0, 0.0), (40.0, 0.0), V, "Edge1")
    hidden = Line((5.0, 0.04), (30.0, 0.03), H, "Edge2")
    curves, decisions = merge_superposed([visible, hidden], 0.1)
    assert curves == [visible]
    (decision,) = decisions
    assert (decision.action, decision.count, decision.sources) == \
        ("dropped_under_nearer", 1, ("Edge2",))


def test_partial_overlap_is_trimmed_to_the_exact_remainder():
    hidden = Line((0.0, 0.0), (10.0, 0.0), H, "Edge1")
    visible = Line((7.0, 0.0), (3.0, 0.0), V, "Edge2")
    curves, decisions = merge_superposed([hidden, visible], 0.1)
    assert curves == [Line((0.0, 0.0), (3.0, 0.0), H, "Edge1"),
                      Line((7.0, 0.0), (10.0, 0.0), H, "Edge1"), visible]
    assert decisions[0].action == "trimmed" and decisions[0].evidence["pieces"] == 2


def test_overlapping_lines_of_one_kind_keep_the_longer_and_trim_the_other():
    long = Line((0.0, 0.0), (0.0, 20.0), V, "Edge1")
    short = Line((0.0, 30.0), (0.0, 15.0), V, "Edge2")
    curves, _ = merge_superposed([short, long], 0.1)
    assert curves == [Line((0.0, 30.0), (0.0, 20.0), V, "Edge2"), long]


def test_oblique_lines_and_lines_either_side_of_the_angle_wrap_merge():
    a = Line((0.0, 0.0), (10.0, 1e-9), V, "Edge1")     # direction angle ~0
    b = Line((8.0, 0.0), (2.0, -1e-9), H, "Edge2")     # angle ~pi, reversed
    c = Line((1.0, 1.0), (9.0, 9.0), V, "Edge3")
    d = Line((9.0 + 0.05, 9.0 - 0.05), (4.0 + 0.05, 4.0 - 0.05), V, "Edge4")
    curves, decisions = merge_superposed([a, b, c, d], 0.1)
    assert curves == [a, c]
    assert {x.action: x.sources for x in decisions} == {
        "dropped_under_nearer": ("Edge2",), "collapsed_duplicate": ("Edge4",)}


def test_parallel_lines_apart_and_collinear_lines_apart_are_left_alone():
    curves = [Line((0, 0), (10, 0), V, "Edge1"), Line((0, 0.5), (10, 0.5), H, "Edge2"),
              Line((12, 0), (20, 0), H, "Edge3")]
    merged, decisions = merge_superposed(curves, 0.1)
    assert merged == curves and decisions == []


def test_two_identical_visible_arcs_become_one():
    first = Arc((5.0, 5.0), 3.0, 0.0, 360.0, V, "Edge1")
    second = Arc((5.0, 5.0), 3.0, 0.0, 360.0, V, "Edge2")
    curves, decisions = merge_superposed([first, second], 0.1)
    assert curves == [first]
    assert decisions[0].action == "collapsed_duplicate" and decisions[0].sources == ("Edge2",)


def test_arcs_on_one_circle_are_trimmed_by_angle_through_zero():
    visible = Arc((0.0, 0.0), 10.0, 90.0, 270.0, V, "Edge1")
    hidden = Arc((0.02, 0.0), 10.01, 0.0, 180.0, H, "Edge2")
    wrap = Arc((0.0, 0.0), 10.0, 300.0, 120.0, H, "Edge3")  # through 0 degrees
    curves, _ = merge_superposed([visible, hidden, wrap], 0.1)
    # Hidden Edge2 (0..180) and Edge3 (300..120) leave 300..90 outside the visible arc;
    # the longer Edge2 (radius 10.01) keeps 0..90 and Edge3 the rest, 300..0.
    assert [c for c in curves if c.kind is H] == [
        Arc((0.02, 0.0), 10.01, 0.0, 90.0, H, "Edge2"),
        Arc((0.0, 0.0), 10.0, 300.0, 0.0, H, "Edge3")]


def test_a_visible_arc_inside_a_hidden_circle_cuts_it():
    hidden = Arc((0.0, 0.0), 4.0, 0.0, 360.0, H, "Edge1")
    visible = Arc((0.0, 0.0), 4.0, 45.0, 135.0, V, "Edge2")
    curves, _ = merge_superposed([hidden, visible], 0.1)
    (piece,) = by_source(curves, "Edge1")
    assert (piece.start_deg, piece.end_deg) == (135.0, 45.0)


def test_tolerance_scales_with_the_drawing_scale():
    assert superposition_tolerance(1.0) == pytest.approx(0.1)
    assert superposition_tolerance(2.0) == pytest.approx(0.05)
    assert superposition_tolerance(0.2) == pytest.approx(0.5)
    visible = Line((0, 0), (10, 0), V, "Edge1")
    hidden = Line((0, 0.08), (10, 0.08), H, "Edge2")
    model = unit_cube()
    at_full = clarify([visible, hidden], model, VIEWS["Front"], 1.0)
    at_double = clarify([visible, hidden], model, VIEWS["Front"], 2.0)
    at_fifth = clarify([visible, Line((0, 0.4), (10, 0.4), H, "Edge2")], model,
                       VIEWS["Front"], 0.2)
    assert at_full.curves == (visible,) and at_fifth.curves == (visible,)
    assert at_double.curves == (visible, hidden)
    assert at_double.tolerance == pytest.approx(0.05)


def test_ellipses_and_polylines_merge_by_sampling():
    visible = Ellipse((0.0, 0.0), 10.0, 4.0, 30.0, 0.0, 360.0, V, "Edge1")
    hidden = Ellipse((0.0, 0.0), 10.0, 4.0, 30.0, 0.0, 360.0, H, "Edge2")
    half = Ellipse((0.0, 0.0), 10.0, 4.0, 30.0, 270.0, 90.0, V, "Face9")
    line = Line((-20.0, 0.0), (20.0, 0.0), V, "Edge3")
    across = Polyline(((0.0, -5.0), (0.0, 0.0), (0.1, 5.0)), V, "Edge4")  # crosses the line
    along = Polyline(((-10.0, 0.03), (0.0, 0.02), (5.0, 0.0), (5.0, 8.0)), H, "Edge5")
    curves, decisions = merge_superposed([visible, hidden, half, line, across, along], 0.1)
    assert by_source(curves, "Edge2") == [] and by_source(curves, "Face9") == []
    assert by_source(curves, "Edge4") == [across]
    (rest,) = by_source(curves, "Edge5")
    assert rest.points[0][0] == pytest.approx(5.0, abs=0.1) and rest.points[-1] == (5.0, 8.0)
    assert {d.action for d in decisions} == {"dropped_under_nearer", "collapsed_duplicate",
                                             "trimmed"}


def test_lines_and_arcs_merge_under_better_curves_of_other_types():
    """A hidden line under a visible polyline (TechDraw gives some straight edges as
    B-splines) and a hidden arc under a visible ellipse of the same circle are merged."""
    outline = Polyline(((0.0, 0.0), (5.0, 0.0), (10.0, 0.0), (10.0, 4.0)), V, "Edge1")
    under = Line((2.0, 0.01), (10.0, 0.01), H, "Edge2")
    beyond = Line((-6.0, 0.0), (6.0, 0.0), H, "Edge3")
    circle = Ellipse((30.0, 0.0), 5.0, 5.0, 0.0, 0.0, 360.0, V, "Edge4")
    arc = Arc((30.0, 0.0), 5.0, 0.0, 180.0, H, "Edge5")
    curves, _ = merge_superposed([outline, under, beyond, circle, arc], 0.05)
    assert by_source(curves, "Edge2") == [] and by_source(curves, "Edge5") == []
    (rest,) = by_source(curves, "Edge3")
    assert rest.start == (-6.0, 0.0) and rest.end[0] == pytest.approx(0.0, abs=0.1)
    assert by_source(curves, "Edge1") == [outline] and by_source(curves, "Edge4") == [circle]


def test_a_short_hidden_piece_lying_wholly_under_a_visible_arc_is_dropped():
    """A hidden piece shorter than the run a steep crossing covers (about 11.5
    tolerances) was kept for one: lying wholly on the visible arc, it crosses nothing (the
    bearing housing's left view kept 8.65 mm of such pieces of its small rounds' edges)."""
    arc = Arc((0.0, 0.0), 1.0, 0.0, 90.0, V, "Face122")
    angles = np.radians(np.linspace(20.0, 35.0, 6))
    piece = Polyline(tuple((0.995 * math.cos(t), 0.995 * math.sin(t)) for t in angles), H,
                     "Edge384")
    assert piece.length() < 0.3
    crossing = Line((0.6, 0.0), (0.9, 0.9), H, "Edge5")   # crosses the arc: kept whole
    # A short visible edge along it keeps its end, a vertex of the drawing (a short edge
    # at the caster cover's hub slot was lost, leaving its vertex 0.06 mm off the lines).
    edge = replace(piece, kind=V, source="Edge7")
    curves, _ = merge_superposed([arc, piece, crossing, edge], 0.05)
    assert by_source(curves, "Edge384") == []
    assert by_source(curves, "Edge5") == [crossing] and by_source(curves, "Face122") == [arc]
    assert by_source(curves, "Edge7") == [edge]


def test_other_kinds_pass_through_in_order():
    centre = Line((0, 0), (10, 0), C, "axis")
    visible = Line((0, 0), (10, 0), V, "Edge1")
    curves, _ = merge_superposed([centre, visible, visible], 0.1)
    assert curves == [centre, visible]


def thousands_of_curves() -> list:
    """4000 random visible lines, 1000 hidden twins of them, 1000 circles and 500 twins of
    those: the workload of this test and of tests/bench/merge_and_agreement.py."""
    rng = np.random.default_rng(7)
    n = 4000
    starts = rng.uniform(0, 300, (n, 2))
    angles = rng.uniform(0, math.pi, n)
    ends = starts + rng.uniform(1, 40, n)[:, None] * np.c_[np.cos(angles), np.sin(angles)]
    visible = [Line(tuple(a), tuple(b), V, f"Edge{i}") for i, (a, b) in
               enumerate(zip(starts, ends))]
    hidden = [Line(c.start, c.end, H, f"Edge{n + i}") for i, c in enumerate(visible[:1000])]
    arcs = [Arc(tuple(p), 2.0, 0.0, 360.0, V, f"Edge{2 * n + i}") for i, p in
            enumerate(starts[:1000])]
    return visible + hidden + arcs + arcs[:500]


def test_thousands_of_curves_merge_exactly():
    curves, decisions = merge_superposed(thousands_of_curves(), 0.1)
    counts = {d.action: d.count for d in decisions}
    assert counts["dropped_under_nearer"] == 1000
    assert counts["collapsed_duplicate"] == 500
    assert len([c for c in curves if c.kind is H]) == 0


# --- seams and tangent edges (3.4.2, 8.3) -----------------------------------------------

def filleted_corner() -> BRepModel:
    """A plane z=0 (Face1) running tangentially into a convex cylinder about x (Face2) along
    Edge1, a plane x=0 (Face3) meeting the plane at Edge2 (sharp), and a seam Edge3 used
    twice by the cylinder."""
    line = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0]])
    edges = (
        Edge("Edge1", CurveKind.LINE, ("Vertex1", "Vertex2"), line, 10.0),
        Edge("Edge2", CurveKind.LINE, ("Vertex1", "Vertex3"),
             np.array([[0.0, 0.0, 0.0], [0.0, 10.0, 0.0]]), 10.0),
        Edge("Edge3", CurveKind.LINE, ("Vertex4", "Vertex5"),
             np.array([[0.0, 0.0, -4.0], [10.0, 0.0, -4.0]]), 10.0),
    )
    plane = Face("Face1", Surface(SurfaceKind.PLANE, (0, 0, 0), (0, 0, 1)), (0, 0, 1),
                 (5, 5, 0), 1.0, (5, 5, 0),
                 (Loop((EdgeUse("Edge1", False), EdgeUse("Edge2", True)), True),))
    cylinder = Face("Face2", Surface(SurfaceKind.CYLINDER, (0, 0, -2), (1, 0, 0), 2.0),
                    (0, 0, 1), (5, 0, 0), 1.0, (5, 0, -2),
                    (Loop((EdgeUse("Edge1", True), EdgeUse("Edge3", False),
                           EdgeUse("Edge3", True)), True),), convex=True)
    wall = Face("Face3", Surface(SurfaceKind.PLANE, (0, 0, 0), (-1, 0, 0)), (-1, 0, 0),
                (0, 5, -1), 1.0, (0, 5, -1), (Loop((EdgeUse("Edge2", False),), True),))
    return BRepModel((plane, cylinder, wall), edges, (), 1.0)


def test_edge_continuity_finds_tangent_sharp_and_seam_edges():
    assert edge_continuity(filleted_corner()) == {
        "Edge1": Continuity.TANGENT, "Edge2": Continuity.SHARP, "Edge3": Continuity.SEAM}


def test_tangent_edges_thin_or_omitted_and_seams_never_drawn():
    model = filleted_corner()
    spec = VIEWS["Top"]
    curves = [Line((0, 0), (10, 0), V, "Edge1"), Line((0, 0), (0, 10), V, "Edge2"),
              Line((0, 0), (10, 0.001), H, "Edge1"), Line((0, -4), (10, -4), V, "Edge3")]
    omit = clarify(curves, model, spec, 1.0, ClarifyOptions(tangent_edges="omit"))
    assert omit.curves == (curves[1],)
    assert omit.counts() == {"seam_dropped": 1, "tangent_omitted": 2}
    thin = clarify(curves, model, spec, 1.0, ClarifyOptions(tangent_edges="thin"))
    assert thin.curves == (Line((0, 0), (10, 0), T, "Edge1"), curves[1])
    assert thin.counts() == {"seam_dropped": 1, "tangent_omitted": 1, "tangent_thin": 1}


def test_tangent_curves_flagged_by_the_core_are_tangent_whatever_the_model_says():
    flagged = Line((0, 5), (10, 5), V, "Edge9")
    outline = Line((0, 5), (4, 5), V, "Edge2")
    result = clarify([outline], unit_cube(), VIEWS["Front"], 1.0,
                     ClarifyOptions(tangent_edges="thin"), tangent_curves=[flagged])
    # The visible outline beats the thin tangent line where they coincide.
    assert result.curves == (outline, Line((4.0, 5.0), (10.0, 5.0), T, "Edge9"))
    with pytest.raises(ValueError, match="tangent_edges"):
        ClarifyOptions(tangent_edges="dashed")


def test_the_kernels_measure_of_smoothness_decides_where_it_was_taken():
    """A B-spline face's normals come from its mesh: the kernel's exact measure
    (``Edge.smooth``) decides between sharp and tangent; seams stay seams."""
    model = filleted_corner()
    measured = {"Edge1": False, "Edge2": True, "Edge3": False}
    edges = tuple(replace(e, smooth=measured[e.id]) for e in model.edges)
    model = BRepModel(model.faces, edges, (), 1.0)
    assert edge_continuity(model) == {
        "Edge1": Continuity.SHARP, "Edge2": Continuity.TANGENT, "Edge3": Continuity.SEAM}


def test_the_kernels_lines_are_clarified_where_they_are_drawn():
    """Where TechDraw's projection is drawn, Algorithm F still runs: its hidden line under
    a visible one goes (ISO 128: the visible line alone), and so does its line on a
    tangent edge, known by where it lies (on our core's span of the tangent edge, not on
    another of our lines), whatever visibility either gives it."""
    outline = Line((0.0, 0.0), (0.0, 10.0), V)        # Edge2, sharp
    under = Line((0.0, 2.0), (0.0, 8.0), H)           # a hidden edge behind it
    on_tangent = Line((0.0, 0.0), (10.0, 0.0), V)     # Edge1, tangent: ours says hidden
    elsewhere = Line((0.0, 20.0), (10.0, 20.0), H)
    ours = (Line((0, 0), (0, 10), V, "Edge2"), Line((0, 0), (10, 0), H, "Edge1"))
    lines = ViewLines((outline, under, on_tangent, elsewhere), "techdraw", {"drawn": "techdraw"},
                      ours=ours)
    drawn = clarified(lines, filleted_corner(), VIEWS["Top"], 1.0)
    assert drawn.curves == (outline, elsewhere)
    assert drawn.record["tangent_left_out_mm"] == pytest.approx(10.0)
    assert drawn.record["clarification"] == {"dropped_under_nearer": 1}
    assert drawn.record["drawn"] == "techdraw"


def test_the_kernels_lines_keep_what_lies_on_our_other_lines():
    """A tangent edge's span under one of our sharp lines tells nothing: the kernel's line
    there is that sharp line, and stays; so does everything when our core gave nothing."""
    outline = Line((0.0, 0.0), (0.0, 10.0), V)
    ours = (Line((0, 0), (0, 10), V, "Edge2"),)
    tangent_span = (Line((0, 0), (0, 10), H, "Edge1"),)
    lines = ViewLines((outline,), "techdraw", {}, tangent_curves=tangent_span, ours=ours)
    assert clarified(lines, filleted_corner(), VIEWS["Top"], 1.0).curves == (outline,)
    alone = ViewLines((outline, outline), "techdraw", {})
    assert clarified(alone, filleted_corner(), VIEWS["Top"], 1.0).curves == (outline,)


# --- 8.3.2 weights ----------------------------------------------------------------------

@pytest.mark.parametrize("sheet, thick, thin", [
    ("A4", 0.5, 0.25), ("A3", 0.5, 0.25), ("A2", 0.7, 0.35), ("A1", 0.7, 0.35),
    ("A0", 0.7, 0.35)])
def test_line_weights_follow_the_sheet(sheet, thick, thin):
    choice = choose_line_weights(sheet, 0.5)
    assert choice.weights == LineWeights(thick, thin)
    assert choice.decision.rule == "8.3.2" and choice.decision.evidence["sheet"] == sheet


def test_line_weights_reject_unknown_sheets():
    with pytest.raises(ValueError, match="A4"):
        choose_line_weights("Letter", 1.0)


# --- 8.3.4 threads ----------------------------------------------------------------------

def test_thread_designations_are_checked_with_the_options():
    with pytest.raises(ValueError, match="Face1"):
        ClarifyOptions(threads={"Face1": "UNC 1/4"})


def circle_edge(edge_id, centre, radius, axis):
    axis = np.asarray(axis, float)
    u = np.cross(axis, [0, 0, 1] if abs(axis[2]) < 0.9 else [1, 0, 0])
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    t = np.linspace(0, 2 * np.pi, 33)
    pts = np.asarray(centre) + radius * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * w)
    return Edge(edge_id, CurveKind.CIRCLE, ("Vertex1",), pts, 2 * np.pi * radius,
                centre=tuple(centre), axis=tuple(axis), radius=radius, closed=True)


def cylinder_between(face_id, radius, x0, x1, convex, axis=(1, 0, 0), names=("Edge1", "Edge2")):
    """A cylinder face about ``axis`` through the origin from x0 to x1, its two circles and
    seam; the end planes are left out (their edges are the circles)."""
    axis_v = np.asarray(axis, float)
    a = circle_edge(names[0], tuple(x0 * axis_v), radius, axis)
    b = circle_edge(names[1], tuple(x1 * axis_v), radius, axis)
    seam_pts = np.array([a.points[0], b.points[0]])
    seam = Edge(f"{face_id}Seam", CurveKind.LINE, ("Vertex1", "Vertex2"), seam_pts,
                abs(x1 - x0))
    point = a.points[0] + axis_v * (x1 - x0) / 2
    radial = point - (point @ axis_v) * axis_v
    normal = radial / np.linalg.norm(radial) * (1 if convex else -1)
    loop = Loop((EdgeUse(a.id, False), EdgeUse(seam.id, False), EdgeUse(b.id, True),
                 EdgeUse(seam.id, True)), True)
    face = Face(face_id, Surface(SurfaceKind.CYLINDER, (0, 0, 0), tuple(axis), radius),
                tuple(normal), tuple(point), 1.0, tuple((x0 + x1) / 2 * axis_v), (loop,),
                convex=convex)
    return face, (a, b, seam)


def threaded_shaft() -> BRepModel:
    """A shaft of diameter 10 along x from 0 to 20 (Face1, to be M10), then a shoulder."""
    face, edges = cylinder_between("Face1", 5.0, 0.0, 20.0, True)
    return BRepModel((face,), edges, (), 1.0)


def shaft_side_curves():
    return [Line((0, 5), (20, 5), V, "Face1"), Line((0, -5), (20, -5), V, "Face1"),
            Line((0, -5), (0, 5), V, "Edge1"), Line((20, -8), (20, 8), V, "Edge2"),
            Line((0, 5), (20, 5), V, "Face1Seam")]


def test_m10_external_thread_in_side_view_has_thick_crest_and_thin_root_lines():
    # At 2:1 the thread depth, 0.81 mm, is 1.62 mm on the sheet: more than ISO 6410-1's
    # least gap (twice the 0.5 mm thick line), so the root lies at its true diameter.
    result = clarify(shaft_side_curves(), threaded_shaft(), VIEWS["Front"], 2.0,
                     ClarifyOptions(threads={"Face1": "M10"}))
    root = 10 - 1.0825 * 1.5
    assert root == pytest.approx(8.376, abs=1e-3)
    crest = sorted((c for c in result.curves if c.source == "Face1"), key=lambda c: c.start[1])
    assert [(c.kind, c.start[1], c.end[1]) for c in crest] == [(V, -5.0, -5.0), (V, 5.0, 5.0)]
    thin = sorted((c for c in result.curves if c.kind is T), key=lambda c: c.start[1])
    assert len(thin) == 2
    for line, side in zip(thin, (-1, 1)):
        assert line.start[1] == pytest.approx(side * root / 2, abs=1e-4)
        assert line.end[1] == pytest.approx(side * root / 2, abs=1e-4)
        assert sorted((line.start[0], line.end[0])) == pytest.approx([0.0, 20.0])
    # The thread limits fall on the end edge and the shoulder and merge into them.
    assert by_source(result.curves, "Edge1") == [Line((0, -5), (0, 5), V, "Edge1")]
    assert by_source(result.curves, "Face1.thread_limit") == []
    (drawn,) = [d for d in result.decisions if d.action == "thread_drawn"]
    assert drawn.evidence["root_diameter"] == pytest.approx(root, abs=1e-4)
    assert drawn.evidence["root_gap_widened"] is False
    assert "seam_dropped" in result.counts()


@pytest.mark.parametrize("thick, root_diameter", [(0.5, 8.0), (0.7, 7.2)])
def test_root_lines_keep_the_iso_6410_least_gap_from_the_crest(thick, root_diameter):
    # At 1:1 the M10 depth (0.81 mm) is below twice the thick line: the root moves inwards.
    options = ClarifyOptions(threads={"Face1": "M10"}, weights=LineWeights(thick, thick / 2))
    result = clarify(shaft_side_curves(), threaded_shaft(), VIEWS["Front"], 1.0, options)
    roots = by_source(result.curves, "Face1.thread_root")
    assert sorted(abs(c.start[1]) * 2 for c in roots) == pytest.approx([root_diameter] * 2)
    (drawn,) = [d for d in result.decisions if d.action == "thread_drawn"]
    assert drawn.evidence["root_gap_widened"] is True


def test_m10_external_thread_in_end_view_has_a_three_quarter_root_circle():
    curves = [Arc((0, 0), 5.0, 0, 360, V, "Edge1"), Arc((0, 0), 5.0, 0, 360, H, "Edge2")]
    result = clarify(curves, threaded_shaft(), VIEWS["Left"], 2.0,
                     ClarifyOptions(threads={"Face1": "M10"}))
    assert by_source(result.curves, "Edge1") == [curves[0]]
    assert by_source(result.curves, "Edge2") == []
    (root,) = [c for c in result.curves if c.kind is T]
    assert isinstance(root, Arc) and root.radius == pytest.approx(8.376 / 2, abs=1e-3)
    # About three quarters, open in the upper right quadrant, the ends clear of the centre
    # lines: the arc crosses 90, 180, 270 and 0 degrees and misses 20..70.
    assert (root.start_deg, root.end_deg) == (ROOT_ARC_START_DEG, ROOT_ARC_END_DEG)
    assert 260.0 <= root.sweep_deg <= 300.0
    for angle, on_arc in ((20.0, False), (45.0, False), (70.0, False), (90.0, True),
                          (180.0, True), (270.0, True), (0.0, True)):
        assert ((angle - root.start_deg) % 360 <= root.sweep_deg) is on_arc


def test_the_chamfer_circle_is_left_out_of_the_end_view():
    face, (a, b, seam) = cylinder_between("Face1", 5.0, 1.0, 20.0, True)
    tip = circle_edge("Edge9", (0.0, 0.0, 0.0), 4.2, (1, 0, 0))
    cone = Face("Face3", Surface(SurfaceKind.CONE, (-5.25, 0, 0), (1, 0, 0),
                                 semi_angle=math.atan(0.8)),
                (-0.6, 0, 0.8), (0.5, 0, 4.6), 1.0, (0.5, 0, 0),
                (Loop((EdgeUse("Edge9", False), EdgeUse("Edge1", True)), True),))
    model = BRepModel((face, cone), (a, b, seam, tip), (), 1.0)
    curves = [Arc((0, 0), 5.0, 0, 360, V, "Edge1"), Arc((0, 0), 4.2, 0, 360, V, "Edge9")]
    result = clarify(curves, model, VIEWS["Left"], 2.0, ClarifyOptions(threads={"Face1": "M10"}))
    assert by_source(result.curves, "Edge9") == []
    assert by_source(result.curves, "Edge1") == [curves[0]]
    assert len(by_source(result.curves, "Face1.thread_root")) == 1


def test_a_thread_without_a_limit_line_gets_one_thick_across_the_major_diameter():
    shaft = threaded_shaft()
    curves = [Line((0, 5), (20, 5), V, "Face1"), Line((0, -5), (20, -5), V, "Face1")]
    result = clarify(curves, shaft, VIEWS["Front"], 1.0, ClarifyOptions(threads={"Face1": "M10"}))
    limits = by_source(result.curves, "Face1.thread_limit")
    assert sorted(c.start[0] for c in limits) == [0.0, 20.0]
    assert all(c.kind is V and abs(c.start[1] - c.end[1]) == pytest.approx(10.0) for c in limits)


def tapped_plate(hole_diameter: float) -> BRepModel:
    """A vertical hole through a plate 8 thick at (20, 15): Face1, circles Edge1 (top)
    and Edge2 (bottom)."""
    face, edges = cylinder_between("Face1", hole_diameter / 2, 0.0, 8.0, False, axis=(0, 0, 1))
    shift = np.array([20.0, 15.0, 0.0])
    moved = tuple(Edge(e.id, e.kind, e.vertices, e.points + shift, e.length,
                       centre=None if e.centre is None else tuple(np.asarray(e.centre) + shift),
                       axis=e.axis, radius=e.radius, closed=e.closed) for e in edges)
    surface = Surface(SurfaceKind.CYLINDER, (20.0, 15.0, 0.0), (0, 0, 1), hole_diameter / 2)
    face = Face("Face1", surface, face.normal, tuple(np.asarray(face.normal_point) + shift),
                1.0, (20.0, 15.0, 4.0), face.loops, convex=False)
    return BRepModel((face,), moved, (), 1.0)


def test_m6_internal_thread_modelled_at_the_major_diameter_in_plan():
    minor = 6 - 1.0825
    curves = [Arc((20, 15), 3.0, 0, 360, V, "Edge2"), Arc((20, 15), 3.0, 0, 360, H, "Edge1")]
    result = clarify(curves, tapped_plate(6.0), VIEWS["Top"], 2.0,
                     ClarifyOptions(threads={"Face1": "M6x1"}))
    crest = by_source(result.curves, "Face1")
    assert len(crest) == 1 and crest[0].kind is V and crest[0].is_full
    assert crest[0].radius == pytest.approx(minor / 2, abs=1e-3)
    (root,) = by_source(result.curves, "Face1.thread_root")
    assert (root.kind, root.radius, root.sweep_deg) == (T, 3.0, 290.0)
    assert by_source(result.curves, "Edge1") == by_source(result.curves, "Edge2") == []
    (drawn,) = [d for d in result.decisions if d.action == "thread_drawn"]
    assert drawn.evidence["external"] is False and drawn.evidence["replaced"] == ["Edge1",
                                                                                   "Edge2"]


def test_m6_internal_thread_modelled_at_the_tap_drill_keeps_its_edge_as_crest():
    curves = [Arc((20, 15), 2.5, 0, 360, V, "Edge2")]
    result = clarify(curves, tapped_plate(5.0), VIEWS["Top"], 2.0,
                     ClarifyOptions(threads={"Face1": "M6"}))
    assert by_source(result.curves, "Edge2") == curves
    (root,) = by_source(result.curves, "Face1.thread_root")
    assert root.radius == pytest.approx(3.0) and root.kind is T


def test_hidden_internal_thread_in_side_view_is_all_dashed_thin():
    # Front view of the plate: the hole is hidden, the plate's top and bottom are visible.
    curves = [Line((17, 0), (17, 8), H, "Face1"), Line((23, 0), (23, 8), H, "Face1"),
              Line((0, 0), (40, 0), V, "Edge10"), Line((0, 8), (40, 8), V, "Edge11")]
    result = clarify(curves, tapped_plate(6.0), VIEWS["Front"], 2.0,
                     ClarifyOptions(threads={"Face1": "M6x1"}))
    thread = [c for c in result.curves if c.source and c.source.startswith("Face1")]
    assert thread and all(c.kind is H for c in thread)
    offsets = sorted(round(abs(c.start[0] - 20.0), 4) for c in thread)
    assert offsets == [round((6 - 5 * math.sqrt(3) / 8) / 2, 4)] * 2 + [3.0] * 2
    # Hidden thread limits lie under the plate's visible faces and are dropped.
    assert by_source(result.curves, "Face1.thread_limit") == []
    assert len(result.curves) == 6


def test_threads_on_oblique_views_misfits_and_unseen_faces_are_recorded_not_drawn():
    shaft = threaded_shaft()
    iso = VIEWS["Isometric"]
    oblique = clarify([Line((0, 0), (1, 1), V, "Face1")], shaft, iso, 1.0,
                      ClarifyOptions(threads={"Face1": "M10"}))
    assert oblique.curves == (Line((0, 0), (1, 1), V, "Face1"),)
    assert [d.action for d in oblique.decisions] == ["thread_oblique"]
    misfit = clarify([], shaft, VIEWS["Front"], 1.0, ClarifyOptions(threads={"Face1": "M16"}))
    assert [d.action for d in misfit.decisions] == ["thread_misfit"]
    unseen = clarify([], shaft, VIEWS["Front"], 1.0, ClarifyOptions(threads={"Face1": "M10"}))
    assert [d.action for d in unseen.decisions] == ["thread_unseen"]
    missing = clarify([], shaft, VIEWS["Front"], 1.0, ClarifyOptions(threads={"Face7": "M10"}))
    assert [d.action for d in missing.decisions] == ["thread_no_face"]


# --- on the hidden-line core's own output ------------------------------------------------

def test_the_cores_superposed_back_edges_are_dropped_under_the_front_outline():
    from algorithms.hidden_lines.core import project

    from .polyhedra import BOX_FACES, box_points, polyhedron, with_meshes

    box = with_meshes(polyhedron(box_points(0, 0, 0, 100, 60, 20), BOX_FACES))
    core = project(box, VIEWS["Front"])
    result = clarify(core.curves, box, VIEWS["Front"], 1.0)
    assert all(c.kind is V for c in result.curves)
    assert sum(c.length() for c in result.curves) == pytest.approx(2 * 100 + 2 * 20)
    assert result.counts() == {"dropped_under_nearer": 4}
