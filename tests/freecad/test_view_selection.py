"""Algorithms A, B and C on the thesis's example objects, through the real kernel.

The examples are rebuilt from the thesis's prose and tables (resources/examples/manifest.json
says how); the decisions must be the ones the text reaches.
"""
from __future__ import annotations

import json
import os

import FreeCAD  # noqa: F401  (conftest puts FreeCAD on the path)
import numpy as np
import pytest

from algorithms.decisions.records import B, C
from algorithms.decisions.view_selection import (
    ARROWS,
    algorithm_a,
    choose_direction,
    parallel_sets,
    select_views,
    visibility_matrix,
)
from algorithms.drawing.primitives import Projection
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.output.wording import sentence
from supermodel_wb.adapter import model_for_hidden_lines

from .conftest import REPO

EXAMPLES = os.path.join(REPO, "resources", "examples")
with open(os.path.join(EXAMPLES, "manifest.json"), encoding="utf-8") as handle:
    MANIFEST = {e["file"]: e for e in json.load(handle)["examples"]}


def example(file_name: str):
    """(model, core) of one bundled example."""
    entry = MANIFEST[file_name]
    document = FreeCAD.openDocument(os.path.join(EXAMPLES, file_name))
    try:
        solid = document.getObject(entry["object"]).Shape.copy()
    finally:
        FreeCAD.closeDocument(document.Name)
    model = model_for_hidden_lines(solid)
    return model, HiddenLineCore(model)


def face_at(model, point):
    """The plane face through ``point`` (the manifest locates thesis surfaces by a point)."""
    return min((f for f in model.faces if f.kind.value == "plane"),
               key=lambda f: abs(np.dot(np.subtract(point, f.normal_point), f.normal))
               + np.linalg.norm(np.subtract(point, f.centroid)) * 1e-6)


def test_fig_6_1_visibility_matrix_is_table_6_2_and_algorithm_a_follows_steps_4_to_6():
    model, core = example("fig6_1_block.FCStd")
    expected = MANIFEST["fig6_1_block.FCStd"]["expected"]
    table = dict(expected["table_6_2"], **expected["model_deviation"])
    assert visibility_matrix(model, core).tolist() == [table[a] for a in ARROWS]
    result = algorithm_a(model, core)
    # Step 4 keeps the three-view strategies 16 (X' Y Z) and 20 (X Y Z), five visible normal
    # surfaces each; step 5 cannot part them (three hidden each) and step 6 finds no two-view
    # row among them: the lowest number stands where the thesis would pick at random.
    assert result.consequence[result.strategy, :2].tolist() == [5, 3]
    assert result.strategy + 1 == 16 and result.views == ("X'", "Y", "Z")


def test_fig_6_2_is_viewed_along_x_rather_than_x_prime():
    model, core = example("fig6_2_bracket.FCStd")
    x_set = next(s for s in parallel_sets(model) if abs(s.direction[0]) > 0.999)
    assert len(x_set.planes) == 2       # surfaces 4 and 5 of Table 6.4
    choice = choose_direction(model, x_set, core, None, np.random.default_rng(0))
    assert (choice.towards, choice.away) == (1, 1)
    assert choice.direction == pytest.approx((1.0, 0.0, 0.0))
    assert choice.steps[0].code in (B.EVEN_BIAS_KEPT, B.EVEN_BIAS_REVERSED)
    assert "exposure bias" in sentence(choice.steps[0])


def test_table_6_4_sets_of_the_bracket():
    model, _ = example("fig6_2_bracket.FCStd")
    counts = sorted(s.count for s in parallel_sets(model))
    assert counts == [1, 1, 1, 2, 3, 3, 3]


def test_fig_6_6_ends_along_x_prime_once_a_surface_is_sampled():
    model, core = example("fig6_6_hidden_steps.FCStd")
    selection = select_views(model, core, Projection.FIRST_ANGLE, pictorial=False)
    x_view = next(v for v in selection.views
                  if abs(v.spec.direction[0]) > 0.999)
    evidence = x_view.decision.evidence
    assert (evidence["N"], evidence["N_prime"]) == (2, 6)   # after the reversal
    assert evidence["odds"]["prior_odds"] >= 3
    assert evidence["sampled_face"] and evidence["sample_clear"] is False
    side = x_view.decision.parameters["side"]
    assert side.code is B.REVERSED_SAMPLE_UNCLEAR
    assert side.parameters == {"sampled": evidence["sampled_face"]}
    assert x_view.spec.direction[0] == pytest.approx(-1.0)


def test_fig_6_7_gets_x_and_y_prime_and_algorithm_c_decides_the_third_view():
    model, core = example("fig6_7_inclined_lug.FCStd")
    selection = select_views(model, core, Projection.THIRD_ANGLE, pictorial=False)
    directions = [tuple(np.round(v.spec.direction, 6)) for v in selection.views]
    assert directions[:2] in ([(1, 0, 0), (0, -1, 0)], [(0, -1, 0), (1, 0, 0)])
    rules = [v.decision.parameters["rule"] for v in selection.views[2:]] \
        + [r["rule"] for r in selection.evidence["rejected"]]
    # Both candidates for the third view, Z and the auxiliary A, were judged by the rules.
    assert len(rules) >= 2 and all(r.code.algorithm == "C" for r in rules)
    assert all(sentence(r).startswith("6.6") or r.code is C.NO_PARENT_VIEW for r in rules)


def open_example_object(doc_file: str):
    """(document, object) of a bundled example, left open for make_drawing."""
    entry = MANIFEST[doc_file]
    document = FreeCAD.openDocument(os.path.join(EXAMPLES, doc_file))
    return document, document.getObject(entry["object"])


def test_an_auxiliary_view_is_on_the_page_with_its_letter_and_arrow():
    import supermodel_wb

    # Without classes, rule 6.6.4 rejects the view along Y (9 Nodes/Centres against the
    # drawn views' 16); surface 9, an end the bracket is bolted by, is a hard interface.
    model, core = example("fig6_2_bracket.FCStd")
    plain = select_views(model, core, Projection.FIRST_ANGLE)
    rule = next(r["rule"] for r in plain.evidence["rejected"] if r["arrow"] == "Y")
    assert rule.code in (C.BOTH_INDICATORS_AGAINST, C.MIXED_EVIDENCE_AUXILIARY)
    assert "6.6.4" in sentence(rule)
    document, bracket = open_example_object("fig6_2_bracket.FCStd")
    try:
        face_9 = next(f"Face{i + 1}" for i, f in enumerate(bracket.Shape.Faces)
                      if f.Surface.__class__.__name__ == "Plane"
                      and abs(f.normalAt(0, 0).y) > 0.999)
        result = supermodel_wb.build_drawing(document, bracket,
                                             face_classes={face_9: "HardInterface"})
        views = {v.Label: v for v in result.page.Views}
        assert "View A" in views
        auxiliary = views["View A"]
        assert tuple(auxiliary.Direction) == pytest.approx((0.0, 1.0, 0.0))
        if "Caption" in auxiliary.PropertiesList:
            assert auxiliary.Caption.startswith("A")
        entry = next(v for v in result.report["views"] if v["name"] == "View A")
        assert entry["decision"]["algorithm"] == "Algorithm C (6.6)"
        assert entry["decision"]["criterion"].startswith("6.6.1")
        parent = next(v for v in result.drawing.views if v.name == "Top")
        arrows = [c for c in parent.curves if c.source == "arrow A"]
        assert len(arrows) == 2                     # shaft and closed head
        assert any(t.text == "A" for t in result.drawing.texts)
        # TechDraw's parent view carries the arrow as cosmetic lines: 1 shaft + 3 head sides.
        # (The plan may be drawn in section, for the drilled hole: found by its name.)
        top = next(v for v in result.page.Views if v.Name.endswith("_Top"))
        assert len(top.CosmeticEdges) >= 4
        without = supermodel_wb.build_drawing(document, bracket, auxiliary_views=False,
                                              face_classes={face_9: "HardInterface"})
        assert "View A" not in {v.Label for v in without.page.Views}
    finally:
        FreeCAD.closeDocument(document.Name)


def test_algorithm_a_through_the_api_draws_its_strategy():
    import supermodel_wb

    document, block = open_example_object("fig6_1_block.FCStd")
    try:
        result = supermodel_wb.build_drawing(document, block, view_selection="A")
        evidence = result.report["view_selection"]["algorithm_a"]
        assert evidence["strategy"] == 16
        directions = {tuple(np.round(v["direction"], 6)) for v in result.report["views"]
                      if v["kind"] == "exterior"}
        assert directions == {(-1, 0, 0), (0, 1, 0), (0, 0, 1)}
    finally:
        FreeCAD.closeDocument(document.Name)


def test_a_turned_part_is_drawn_across_and_along_its_axis(doc):
    """A stepped shaft along x: the axis set (ends, shoulders and cylinders) ranks first,
    the front view is across the axis with the shaft lying along the sheet, and the end
    view is along it."""
    import Part

    import supermodel_wb

    shaft = Part.makeCylinder(10, 120, FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(1, 0, 0))
    shaft = shaft.fuse(Part.makeCylinder(15, 30, FreeCAD.Vector(40, 0, 0),
                                         FreeCAD.Vector(1, 0, 0))).removeSplitter()
    feature = doc.addObject("Part::Feature", "Shaft")
    feature.Shape = shaft
    doc.recompute()
    result = supermodel_wb.build_drawing(doc, feature)
    views = {v["name"]: v for v in result.report["views"]}
    assert views["Front"]["direction"] == pytest.approx([0, -1, 0], abs=1e-9)
    assert views["Front"]["up"] == pytest.approx([0, 0, 1], abs=1e-9)
    end = next(v for name, v in views.items() if name not in ("Front", "Isometric"))
    assert abs(end["direction"][0]) == pytest.approx(1.0)
    assert result.report["view_selection"]["parallel_sets"][0]["direction"] == \
        pytest.approx([1, 0, 0], abs=1e-9)


def test_a_turned_disc_is_drawn_with_its_axis_horizontal(doc):
    """A flanged disc 90 across and 14 long: its diameter is its longest extent, but a
    turned part is drawn as it lies in the lathe, axis horizontal in the front view."""
    import Part

    import supermodel_wb

    disc = Part.makeCylinder(45, 14, FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(1, 0, 0))
    disc = disc.cut(Part.makeCylinder(15, 14, FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(1, 0, 0)))
    feature = doc.addObject("Part::Feature", "Disc")
    feature.Shape = disc
    doc.recompute()
    result = supermodel_wb.build_drawing(doc, feature)
    front = next(v for v in result.report["views"] if v["name"] == "Front")
    assert abs(front["direction"][0]) < 1e-9 and abs(front["up"][0]) < 1e-9
    assert result.report["view_selection"]["front_frame"]["turned"] is True
    assert "turned part" in front["decision"]["sentence"]
