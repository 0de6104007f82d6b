"""Decisions as records (issue 12): each carries its code and parameters, and the wording
gives the sentences the reports said before the records (expected strings taken from the
reference reports of the corpus and the bundled examples)."""
from __future__ import annotations

import json

import pytest

from algorithms.decisions.hatching import HatchDecision, hatch_angle
from algorithms.decisions.records import (
    A,
    B,
    C,
    Code,
    D,
    DecisionRecord,
    E,
    Hatching,
    Lines,
    SpacePlanning,
    ViewDecisionRecord,
    Views,
    record_dict,
)
from algorithms.decisions.section_strategies import Interface, algorithm_e
from algorithms.decisions.sectioning import SectionPlane, algorithm_d, choose_plane
from algorithms.decisions.view_selection import algorithm_c, parallel_sets, select_views
from algorithms.drawing.primitives import Line, LineKind, Projection
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.output import wording
from algorithms.output.wording import (
    LANGUAGES,
    Language,
    algorithm_name,
    criterion,
    sentence,
    view_decision,
    worded,
)

from .test_view_selection import l_prism

#: The codes a view's decision has: each needs a criterion and an algorithm's name too.
VIEW_CODES = (Views.FRONT_LONGEST_EXTENT, Views.FRONT_TURNED_AXIS, Views.PRINCIPAL,
              Views.ISOMETRIC, Views.STANDARD_ARRANGEMENT, C.THIRD_VIEW, C.AUXILIARY_VIEW,
              E.ADDITIONAL_SECTION_VIEW, E.REMOVED_SECTION_VIEW)


def record(code: Code, **parameters) -> DecisionRecord:
    return DecisionRecord(code, parameters)


def test_every_code_has_its_words_in_english():
    english = LANGUAGES["en"]
    codes = [c for family in Code.__subclasses__() for c in family]
    assert {A, B, C, Views, D, E, Hatching, Lines, SpacePlanning} <= set(Code.__subclasses__())
    assert sorted(c.key for c in codes) == sorted(english.sentences)
    assert sorted(c.key for c in VIEW_CODES) == sorted(english.views)
    assert all(set(english.views[c.key]) == {"criterion", "algorithm"} for c in VIEW_CODES)
    assert B.FIRST_SET.key == "B.FIRST_SET" and D.SURFACE_N.algorithm == "D"


def principal(arrow, count, rank, side=None, role=B.FIRST_SET, **front):
    normal_set = record(B.NORMAL_SET_RANK, count=count, rank=rank) if count \
        else record(B.NO_NORMAL_SET)
    return {"mode": "B", "arrow": arrow, "normal_set": normal_set, "side": side,
            "role": record(role), **front}


@pytest.mark.parametrize("code, parameters, algorithm, expected", [
    (Views.PRINCIPAL, principal("Y'", 8, 2, record(B.REVERSED_SAMPLE_UNCLEAR, sampled="Face17")),
     "Algorithm B", "Viewed along arrow Y': the set of 8 surfaces normal to it ranks 2 "
     "(Table 6.4); the opposite side was rejected because its sampled surface Face17 is "
     "mostly hidden."),
    (Views.PRINCIPAL, principal("X'", 2, 2, record(B.REVERSED_EXPOSURE_BIAS), B.SQUARE_SET),
     "Algorithm B", "Viewed along arrow X': the set of 2 surfaces normal to it ranks 2 "
     "(Table 6.4); the normal faces are even, and more faces lean towards this side "
     "(Table 6.5)."),
    (Views.PRINCIPAL, principal("Z", 0, None, role=Views.AT_LEAST_TWO_VIEWS), "Algorithm B",
     "Viewed along arrow Z: no surfaces are normal to it."),
    (Views.FRONT_LONGEST_EXTENT,
     principal("X'", 8, 1, record(B.REVERSED_SAMPLE_UNCLEAR, sampled="Face8"),
               thesis_section="6.4", longest_extent_mm=100.0,
               standing=record(Views.KEEPS_MODELLED_UP, up="Z")), "Algorithm B (6.4)",
     "Viewed along arrow X': the set of 8 surfaces normal to it ranks 1 (Table 6.4); the "
     "opposite side was rejected because its sampled surface Face8 is mostly hidden. It is "
     "the front view: the longest extent (100.0 mm) runs horizontally and the part keeps its "
     "modelled up, Z, its base there being at least half the largest."),
    (Views.FRONT_TURNED_AXIS,
     principal("X", 0, None, role=Views.ARRANGEMENT_FRONT, thesis_section="6.4",
               longest_extent_mm=30.0, standing=record(Views.NO_PLANE_BASE, up="Y")),
     "Algorithm B (6.4)", "Viewed along arrow X: no surfaces are normal to it. It is the front "
     "view: the turned part's axis runs horizontally and the part keeps its modelled up, Y: "
     "it has no plane base."),
    (C.THIRD_VIEW, {"arrow": "X", "rule": record(
        C.MIXED_EVIDENCE_THIRD_VIEW, nodes=record(C.NODES_FEWER, nodes=18, least=23),
        quotient=record(C.QUOTIENT_WITHIN, ellipses=0, arcs=8, limit=0.25))},
     "Algorithm C (6.6)", "A third view along arrow X is drawn: 6.6.4: 18 Nodes/Centres, fewer "
     "than the accepted views' 23; 6.6.5: Q = 0/8 within 0.25: on mixed evidence (11.2) drawn "
     "as the third view of the arrangement."),
    (E.ADDITIONAL_SECTION_VIEW, {"label": "SECTION B-B", "view": "Front"}, "E",
     "SECTION B-B: the additional section Algorithm E adds to the Front view's, on the plane "
     "through the interface the first section still hides."),
    (Views.ISOMETRIC, {}, "pictorial view (6.1)",
     "An isometric view from the front, right and above helps reading."),
])
def test_a_views_record_words_as_the_reference_reports(code, parameters, algorithm, expected):
    decision = ViewDecisionRecord(code, parameters, chosen="X")
    assert sentence(decision) == expected
    assert algorithm_name(decision) == algorithm
    # Stored in report.json as code and parameters, it words the same again (the panel).
    stored = json.loads(json.dumps(record_dict(decision)))
    assert stored["code"] == code.key and sentence(stored) == expected


def test_the_criterion_is_the_role_or_the_rule():
    role = ViewDecisionRecord(Views.PRINCIPAL, principal("Z", 3, 2, role=B.SQUARE_SET))
    assert criterion(role) == "most normal surfaces square to the first (6.4.6)"
    rule = record(C.FEWER_THAN_THREE, count=2)
    third = ViewDecisionRecord(C.THIRD_VIEW, {"arrow": "Z", "rule": rule})
    assert criterion(third) == "6.6.3: normal to 2 surfaces, fewer than 3"


@pytest.mark.parametrize("step, expected", [
    (record(B.N_PRIME_GREATER, n_prime=12, n=11), "6.4.2: N' = 12 > N = 11: reversed"),
    (record(B.EVEN_BIAS_REVERSED, n=1, towards=0.45166, away=0.54834),
     "6.4.2: N = N' = 1; exposure bias 0.4517 / 0.5483 (Table 6.5): reversed"),
    (record(B.EVEN_CONVENTION_KEPT, n=13),
     "6.4.2: N = N' = 13; exposure even: the CAD system's front, right and top side: kept"),
    (record(B.PRIOR_ODDS, C=1024, Q=968, d1_top=968, d1_bottom=56, d1=968 / 56),
     "6.4.3: C = 1024, Q = 968: D1 = 968/56 = 17.3"),
    (record(D.BREAK_EVEN_EVIDENCE, total_weight=10, normal=1, on_bores=4, bores=1,
            clear_weight=2, p_m1=0.2, break_even=4 / 9, section_utility=0.9),
     "7.2 (ADR 0006): of the weight 10 of the surfaces this view dimensions (1 normal, 4 on 1 "
     "profiled bores seen side-on), 2 is clear: P(M1) = 0.200 against the break-even 0.444 "
     "(U(X22) = 0.9)"),
    (record(D.SECTION_BELOW_BREAK_EVEN, holes=["Face10", "Face3"],
            kinds=["through hole axes", "symmetry plane"], p_m1=0.2, break_even=4 / 9),
     "7.3.5: the model is cut by a plane normal to the view through the axes of Face10, "
     "Face3 (through hole axes and symmetry plane), which reveals the most weight of hidden "
     "bores of distinct shapes, the nearest the viewer of equals"),
    (record(C.BOTH_INDICATORS_AGAINST, nodes=record(C.NODES_FEWER, nodes=12, least=16),
            quotient=record(C.QUOTIENT_EXCEEDS, ellipses=6, arcs=2, limit=0.25)),
     "6.6.4: 12 Nodes/Centres, fewer than the accepted views' 16; 6.6.5: Q = 6/2 exceeds 0.25"),
    (record(C.NO_PARENT_VIEW), "square to no drawn view: no auxiliary view can be projected"),
])
def test_a_step_words_as_the_reference_reports(step, expected):
    assert sentence(step) == expected


def test_choose_plane_records_why_with_the_reference_words():
    before = SectionPlane(1.0, ("just before Face15",))
    plane, why = choose_plane([before], before, 0.5, "Face15")
    assert plane is before and why.code is D.CUT_JUST_BEFORE_N
    assert sentence(why) == ("7.3.5: the model is cut by a plane normal to the view just "
                             "before Face15 (no hole axis or symmetry plane lies in front of it)")
    holes = SectionPlane(2.0, ("through hole axes", "symmetry plane"),
                         ("Face13", "Face14", "Face3", "Face4", "Face11", "Face6"))
    symmetry = SectionPlane(3.0, ("symmetry plane",))
    _, why = choose_plane([symmetry, holes, before], before, 0.5, "Face15")
    assert why.code is D.CUT_THROUGH_HOLE_AXES and why.parameters["holes"] == list(holes.holes)
    assert sentence(why) == ("7.3.5: the model is cut by a plane normal to the view through "
                             "hole axes and symmetry plane (Face13, Face14, Face3, Face4, "
                             "Face11, Face6), the nearest in front of surface N")
    _, why = choose_plane([symmetry, before], before, 0.5, "Face15")
    assert sentence(why) == ("7.3.5: the model is cut by a plane normal to the view symmetry "
                             "plane, the nearest in front of surface N")


def test_algorithm_e_records_its_strategy_and_the_ones_passed_over():
    found = [Interface("Face19+Face48", ("Face19", "Face48"), 8, 0, 0.0, (0, 0, 1, 1)),
             Interface("Face21+Face51", ("Face21", "Face51"), 8, 1, 0.0, (0, 0, 1, 1))]
    infeasible = {"S6": DecisionRecord(E.BREAK_TAKES_REVEALED),
                  "S2": DecisionRecord(E.INTERFACES_OVERLAP)}
    decision = algorithm_e(found, infeasible)
    assert decision.code is E.HIGHEST_UTILITY and decision.parameters["model_class"] == "M5"
    assert decision.parameters["unclear"] == ["Face19+Face48", "Face21+Face51"]
    assert sentence(decision) == (
        "Class M5 (2 hard interface(s) left to dimension, unclear: Face19+Face48, "
        "Face21+Face51): S1, do nothing: leave the sectioned model as it is (utility 0.5); "
        "passed over S6 (a break around the hidden interface would take away the revealed "
        "ones in front of it); S2 (the hidden interface overlaps the revealed ones in the "
        "view: no step of the cutting plane can separate them)")
    assert sentence(algorithm_e([], {})) == (
        "Class M1 (0 hard interface(s) left to dimension, unclear: none): S1, do nothing: "
        "leave the sectioned model as it is (utility 1)")
    asked = algorithm_e(found[:1], {}, asked="S6")
    assert asked.code is E.AS_ASKED and sentence(asked).endswith("broken-out section (as asked)")


def test_hatching_records_its_class_and_share():
    square = [Line((0, 0), (1, 0), LineKind.VISIBLE), Line((1, 0), (1, 1), LineKind.VISIBLE)]
    plain = hatch_angle(square)
    assert plain.code is Hatching.M1_AT_45 and plain.parameters == {"share": 0.0, "angle": 45.0}
    assert sentence(plain) == ("0% of the straight lines run near 45 or 135 degrees (class M1):"
                               " hatched at 45 degrees")
    assert sentence(HatchDecision(30.0, "M2", 0.63)) == (
        "63% of the straight lines run near 45 or 135 degrees (class M2): hatched at 30 "
        "degrees, the customary angle farthest from the view's lines")


def test_the_selected_views_carry_codes_and_parameters():
    model = l_prism()
    selection = select_views(model, HiddenLineCore(model), Projection.FIRST_ANGLE)
    front, top, isometric = (v.decision for v in selection.views)
    assert front.code is Views.FRONT_LONGEST_EXTENT and front.chosen == "Y"
    assert front.parameters["role"].code is B.FIRST_SET
    assert front.parameters["normal_set"].parameters == {"count": 3, "rank": 1}
    assert front.parameters["standing"] == DecisionRecord(Views.STANDS_ON_LARGEST_BASE,
                                                          {"up": "Z"})
    assert [s.code for s in front.evidence["steps"]] == [B.N_NOT_LESS, B.PRIOR_ODDS,
                                                         B.LOW_PRIOR_ODDS]
    assert top.code is Views.PRINCIPAL and top.parameters["role"].code is B.SQUARE_SET
    assert isometric.code is Views.ISOMETRIC
    rejected = selection.evidence["rejected"][0]
    assert rejected["rule"] == DecisionRecord(C.FEWER_THAN_THREE, {"count": 2})
    entry = view_decision(front).as_dict()
    assert entry["algorithm"] == "Algorithm B (6.4)"
    assert entry["criterion"] == "most normal surfaces (6.4.1)"
    assert entry["evidence"]["steps"][0] == "6.4.2: N = 2 >= N' = 1: kept"
    assert entry["code"] == "Views.FRONT_LONGEST_EXTENT"
    assert entry["parameters"]["role"] == {"code": "B.FIRST_SET", "parameters": {}}
    json.dumps(entry)
    assert worded(selection.evidence)["rejected"][0]["rule"] == \
        "6.6.3: normal to 2 surfaces, fewer than 3"


def test_algorithm_a_records_its_steps():
    model = l_prism()
    selection = select_views(model, HiddenLineCore(model), Projection.FIRST_ANGLE, mode="A")
    steps = selection.evidence["algorithm_a"]["steps"]
    assert [s.code for s in steps] == [A.MOST_VISIBLE_NORMAL, A.FEWEST_HIDDEN_NORMAL,
                                       A.ONLY_TWO_VIEWS, A.LOWEST_NUMBER]
    assert sentence(steps[-1]) == "tie among 2: the lowest strategy number, 16"
    assert sentence(steps[0]) == "most visible normal surfaces: strategies 16, 20"
    front = selection.views[0].decision
    assert front.parameters["role"].code is A.STRATEGY_VIEW
    assert algorithm_name(front) == "Algorithm A (6.2)"
    assert criterion(front) == "Algorithm A steps 4-6"


def test_algorithm_c_and_d_record_the_deciding_rule():
    model = l_prism()
    sets = parallel_sets(model)
    x_set = next(s for s in sets if abs(s.direction[0]) > 0.9)
    verdict = algorithm_c(model, x_set, [s for s in sets if s is not x_set])
    assert verdict.rule.code is C.FEWER_THAN_THREE and verdict.rule.parameters == {"count": 2}
    assert verdict.evidence["classes"] == DecisionRecord(C.CLASSES_NOT_SET)
    spec = select_views(model, HiddenLineCore(model), Projection.FIRST_ANGLE).views[0].spec
    decision = algorithm_d(model, HiddenLineCore(model), spec)
    assert [s.code for s in decision.steps] == [D.SURFACE_N, D.EXTERIOR_SURFACE_CLEAR,
                                                D.NO_PROFILED_BORE]
    assert decision.code is D.NO_PROFILED_BORE and decision.parameters == {}
    assert decision.steps[0].parameters["visible"] == 4
    entry = worded(decision.as_dict())
    assert entry["code"] == "D.NO_PROFILED_BORE"
    assert entry["steps"][1] == "7.3.7: V/P = 4/4 > Q = 1/2: an exterior view"
    assert entry["evidence"]["classes"] == "none set: every face a Boundary"


def test_a_second_language_is_one_more_set_of_tables(monkeypatch):
    english = LANGUAGES["en"]
    pseudo = Language({k: "<" + t + ">" for k, t in english.sentences.items()},
                      {k: {key: "<" + t + ">" for key, t in v.items()}
                       for k, v in english.views.items()}, "<none>")
    monkeypatch.setitem(wording.LANGUAGES, "xx", pseudo)
    step = record(C.FEWER_THAN_THREE, count=2)
    assert sentence(step, "xx") == "<6.6.3: normal to 2 surfaces, fewer than 3>"
    third = ViewDecisionRecord(C.THIRD_VIEW, {"arrow": "Z", "rule": step})
    assert criterion(third, "xx") == "<<6.6.3: normal to 2 surfaces, fewer than 3>>"
    assert algorithm_e([], {}).parameters["unclear"] == []
    assert "unclear: <none>" in sentence(algorithm_e([], {}), "xx")


def test_the_fallbacks_to_the_kernels_lines_are_worded_as_before():
    """Whose lines a view is drawn with, and a view left out: the sentences the reports
    printed before these were records (pin.STEP's drawing, its core out of time)."""
    assert sentence(DecisionRecord(Lines.CORE_DISAGREES, {"view": "Top", "percent": 10.2415})) \
        == ("our hidden-line core agrees with TechDraw on only 10.2% of the Top view's lines; "
            "TechDraw's projection is drawn")
    assert sentence(DecisionRecord(Lines.CORE_OUT_OF_BUDGET,
                                   {"seconds": 8.0, "views": "Top, Isometric"})) \
        == ("our hidden-line core ran out of its 8 s budget; TechDraw's projection is drawn "
            "for Top, Isometric")
    assert sentence(DecisionRecord(SpacePlanning.VIEW_LEFT_OUT,
                                   {"view": "Isometric", "sheet": "A4"})) \
        == "no room for the Isometric view on A4; it is left out"
