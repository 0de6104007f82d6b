"""The words of the decisions: records (``algorithms.decisions.records``) into sentences
(issue 12, ADR 0009).

The core decides and records; this module alone says it, from tables of templates keyed
by code, one set of tables per language, so that report.json, report.md, the decision
panel and a translated GUI say the same thing. A template is a ``str.format`` string over
the record's parameters; a parameter that is itself a record (a clause) is worded first,
None words as nothing, a list is joined by the field's format spec (", " by default) and
an empty one words as the language's "none".

A record here is a record object or its report.json form, ``{"code", "parameters"}``
(:func:`algorithms.decisions.records.record_dict`), so a panel can word a stored report
again. Each language gives three tables: the sentence of every code, and for the codes of
views the criterion and the name of the algorithm that decided (report.json's
``criterion`` and ``algorithm``).
"""
from __future__ import annotations

import string
from collections.abc import Mapping
from dataclasses import dataclass

from ..decisions.records import (
    A,
    B,
    C,
    Code,
    D,
    Datum,
    Decided,
    Dimensioned,
    E,
    Hatching,
    SpacePlanning,
    Lines,
    ViewDecisionRecord,
    Views,
    is_record,
    record_dict,
)
from .report import ViewDecision

__all__ = ["Language", "LANGUAGES", "ENGLISH_SENTENCES", "ENGLISH_VIEWS", "sentence",
           "criterion", "algorithm_name", "worded", "view_decision"]

#: Algorithm B's words for a view's line of sight, shared by the views A and B choose.
_VIEWED_ALONG = "Viewed along arrow {arrow}: {normal_set}{side}."
_FRONT = " It is the front view: "
_E_CLASS = ("Class {model_class} ({interfaces} hard interface(s) left to dimension, unclear: "
            "{unclear}): {strategy}, {meaning} ")

#: Every code's words in English, as the reports have said them.
ENGLISH_SENTENCES: dict[Code, str] = {
    A.MOST_VISIBLE_NORMAL: "most visible normal surfaces: strategies {strategies}",
    A.FEWEST_HIDDEN_NORMAL: "fewest hidden normal surfaces: strategies {strategies}",
    A.ONLY_TWO_VIEWS: "only two views: strategies {strategies}",
    A.LOWEST_NUMBER: "tie among {count}: the lowest strategy number, {strategy}",
    A.STRATEGY_VIEW: "Algorithm A steps 4-6",
    A.DIRECTION_OF_STRATEGY: "Algorithm A strategy {strategy}",

    B.FIRST_SET: "most normal surfaces (6.4.1)",
    B.SQUARE_SET: "most normal surfaces square to the first (6.4.6)",
    B.NORMAL_SET_RANK: "the set of {count} surfaces normal to it ranks {rank} (Table 6.4)",
    B.NO_NORMAL_SET: "no surfaces are normal to it",
    B.N_PRIME_GREATER: "6.4.2: N' = {n_prime} > N = {n}: reversed",
    B.N_NOT_LESS: "6.4.2: N = {n} >= N' = {n_prime}: kept",
    B.EVEN_BIAS_REVERSED:
        "6.4.2: N = N' = {n}; exposure bias {towards:.4f} / {away:.4f} (Table 6.5): reversed",
    B.EVEN_BIAS_KEPT:
        "6.4.2: N = N' = {n}; exposure bias {towards:.4f} / {away:.4f} (Table 6.5): kept",
    B.EVEN_CONVENTION_REVERSED: "6.4.2: N = N' = {n}; exposure even: the CAD system's front, "
                                "right and top side: reversed",
    B.EVEN_CONVENTION_KEPT: "6.4.2: N = N' = {n}; exposure even: the CAD system's front, "
                            "right and top side: kept",
    B.NO_ODDS: "6.4.3: no normal plane faces: no odds to compute",
    B.PRIOR_ODDS: "6.4.3: C = {C}, Q = {Q}: D1 = {d1_top}/{d1_bottom} = {d1:.3g}",
    B.LOW_PRIOR_ODDS: "6.4.4: D1 < {threshold:g}: no sample; drawn as it is",
    B.NOTHING_TO_SAMPLE: "6.4.4: every normal surface has r = 0: nothing to sample",
    B.SAMPLE_CLEAR: "6.4.4: sampled {face} (r = {r:.3f}): {seen} of {nodes} Nodes visible, clear",
    B.SAMPLE_UNCLEAR:
        "6.4.4: sampled {face} (r = {r:.3f}): {seen} of {nodes} Nodes visible, unclear",
    B.UNCLEAR_REVERSED: "6.4.5: the surface is unclear: reversed",
    B.LOW_POSTERIOR_REVERSED:
        "6.4.5: D2 = {d2_top}/{d2_bottom} = {d2:.3g} < {threshold:g}: reversed",
    B.POSTERIOR_KEPT: "6.4.5: D2 = {d2_top}/{d2_bottom} = {d2:.3g}: kept",
    B.NO_SQUARE_SET: "no set of surfaces square to the first: a model axis square to it",
    B.NO_SURFACES_NORMAL: "no surfaces normal to it",
    B.REVERSED_MORE_NORMAL: "; more normal faces turn towards this side",
    B.REVERSED_EXPOSURE_BIAS:
        "; the normal faces are even, and more faces lean towards this side (Table 6.5)",
    B.REVERSED_CONVENTION:
        "; nothing in the part favours either side, so it is seen from the side CAD systems "
        "show first",
    B.REVERSED_SAMPLE_UNCLEAR:
        "; the opposite side was rejected because its sampled surface {sampled} is mostly "
        "hidden",
    B.REVERSED_LOW_POSTERIOR: "; the odds after the sample were too low for the other side",

    Views.FRONT_LONGEST_EXTENT: _VIEWED_ALONG + _FRONT + "the longest extent "
                                "({longest_extent_mm} mm) runs horizontally and the part "
                                "{standing}.",
    Views.FRONT_TURNED_AXIS: _VIEWED_ALONG + _FRONT + "the turned part's axis runs "
                             "horizontally and the part {standing}.",
    Views.PRINCIPAL: _VIEWED_ALONG,
    Views.ISOMETRIC: "An isometric view from the front, right and above helps reading.",
    Views.STANDARD_ARRANGEMENT: "No plane face or axis gives a viewing direction: the "
                                "standard views along the model axes are drawn.",
    Views.AT_LEAST_TWO_VIEWS: "axiom a of 6.2 (at least two views)",
    Views.ARRANGEMENT_FRONT: "the arrangement's front view: square to the longest extent and "
                             "to the up direction, which the two principal views look along",
    Views.STANDS_ON_LARGEST_BASE: "stands on its largest base, {up} up",
    Views.KEEPS_MODELLED_UP:
        "keeps its modelled up, {up}, its base there being at least half the largest",
    Views.NO_PLANE_BASE: "keeps its modelled up, {up}: it has no plane base",

    C.THIRD_VIEW: "A third view along arrow {arrow} is drawn: {rule}.",
    C.AUXILIARY_VIEW: "An auxiliary view {letter}, seen along {arrow} and projected from the "
                      "{parent} view, shows the {count} surfaces normal to it in true shape: "
                      "{rule}.",
    C.HARD_INTERFACE: "6.6.1: normal to a hard interface",
    C.ONLY_BOUNDARIES: "6.6.2: normal only to boundaries",
    C.FEWER_THAN_THREE: "6.6.3: normal to {count} surfaces, fewer than 3",
    C.BOTH_INDICATORS_FOR: "{nodes}; {quotient}",
    C.BOTH_INDICATORS_AGAINST: "{nodes}; {quotient}",
    C.MIXED_EVIDENCE_THIRD_VIEW:
        "{nodes}; {quotient}: on mixed evidence (11.2) drawn as the third view of the "
        "arrangement",
    C.MIXED_EVIDENCE_AUXILIARY:
        "{nodes}; {quotient}: on mixed evidence (11.2) not drawn as an auxiliary view",
    C.NO_PARENT_VIEW: "square to no drawn view: no auxiliary view can be projected",
    C.NODES_NOT_FEWER: "6.6.4: {nodes} Nodes/Centres, not fewer than the accepted views' {least}",
    C.NODES_FEWER: "6.6.4: {nodes} Nodes/Centres, fewer than the accepted views' {least}",
    C.QUOTIENT_WITHIN: "6.6.5: Q = {ellipses}/{arcs} within {limit:g}",
    C.QUOTIENT_EXCEEDS: "6.6.5: Q = {ellipses}/{arcs} exceeds {limit:g}",
    C.CLASSES_NOT_SET: "none set: rules 6.6.1-6.6.2 not applied",

    D.CLASSES_SET: "set",
    D.CLASSES_NOT_SET: "none set: every face a {default}",
    D.EXTERIOR_NO_NORMAL_SURFACE:
        "7.3.7: no normal surface has its open side towards the viewer: an exterior view",
    D.WEIGHTED_HIDDEN_NODES: "7.3.8: weighted hidden Nodes G = {g} against G_max = {g_max}",
    D.EXTERIOR_FEW_HIDDEN_NODES: "7.3.7: G = {g} < {g_max}: an exterior view",
    D.SURFACE_N: "7.3.2-7.3.3: surface N = {surface} ({face_class}, r = {r:.3f}): V = {visible} "
                 "of P = {points} Nodes/Centres visible",
    D.EXTERIOR_SURFACE_CLEAR: "7.3.7: V/P = {visible}/{points} > Q = 1/2: an exterior view",
    D.SUPERPOSED: "7.3.4: of T = {nearer} Nodes/Centres nearer than {surface}, S = "
                  "{superposed} lie over it or over surfaces beyond it",
    D.EXTERIOR_FEW_SUPERPOSED: "7.3.7: S/T = {superposed}/{nearer} < R = 2/3: an exterior view",
    D.CUT_JUST_BEFORE_N: "7.3.5: the model is cut by a plane normal to the view just before "
                         "{surface} (no hole axis or symmetry plane lies in front of it)",
    D.CUT_ON_CUSTOMARY_PLANE: "7.3.5: the model is cut by a plane normal to the view "
                              "{kinds: and }, the nearest in front of surface N",
    D.CUT_THROUGH_HOLE_AXES: "7.3.5: the model is cut by a plane normal to the view "
                             "{kinds: and } ({holes}), the nearest in front of surface N",
    D.NO_PROFILED_BORE: "7.2 (ADR 0006): no bore with more than a plain hole's profile is seen "
                        "side-on: the exterior view stands",
    D.NO_PROFILED_BORE_UNSHOWN: "7.2 (ADR 0006): no bore with more than a plain hole's profile "
                                "is seen side-on that no other view shows in section: the "
                                "exterior view stands",
    D.BREAK_EVEN_EVIDENCE:
        "7.2 (ADR 0006): of the weight {total_weight} of the surfaces this view dimensions "
        "({normal} normal, {on_bores} on {bores} profiled bores seen side-on), {clear_weight} "
        "is clear: P(M1) = {p_m1:.3f} against the break-even {break_even:.3f} (U(X22) = "
        "{section_utility})",
    D.EXTERIOR_ABOVE_BREAK_EVEN: "7.3.7: an exterior view",
    D.SECTION_BELOW_BREAK_EVEN:
        "7.3.5: the model is cut by a plane normal to the view through the axes of {holes} "
        "({kinds: and }), which reveals the most weight of hidden bores of distinct shapes, "
        "the nearest the viewer of equals",
    D.NOT_DRAWN_NO_PARENT: "Algorithm D calls for a section of the {view} view, but no view of "
                           "the drawing sees its plane edge-on to carry the cutting plane: the "
                           "exterior view is drawn",
    D.NOT_DRAWN_FAILED: "the section of the {view} view Algorithm D calls for could not be "
                        "made ({error}): the exterior view is drawn",

    E.HIGHEST_UTILITY: _E_CLASS + "(utility {utility:g}){passed_over}{failure}",
    E.AS_ASKED: _E_CLASS + "(as asked){passed_over}{failure}",
    E.S1: "do nothing: leave the sectioned model as it is",
    E.S2: "remove another part of the model: an offset section through the hidden interface",
    E.S3: "generate an additional sectional view",
    E.S4: "draw a revolved section on the view",
    E.S5: "draw a removed section beside the view",
    E.S6: "make an irregular break: a broken-out section",
    E.PASSED_OVER: "; passed over {passed:; }",
    E.PASSED: "{strategy} ({why})",
    E.NO_INTERFACE_HIDDEN: "no hard interface is left hidden",
    E.NOTHING_TO_STEP_FROM: "the first plane cuts no bore: there is nothing to step from",
    E.INTERFACES_OVERLAP: "the hidden interface overlaps the revealed ones in the view: no step "
                          "of the cutting plane can separate them",
    E.NO_VIEW_SEES_STEP: "no view sees the step of the cutting plane",
    E.BREAK_TAKES_REVEALED: "a break around the hidden interface would take away the revealed "
                            "ones in front of it",
    E.REVOLVED_ON_VIEW_LINES: "a revolved section of a plane parallel to the view would lie on "
                              "the view's own lines (module docstring)",
    E.NOT_CARRIED_OUT: "; it could not be carried out ({error}), so the section stays as it is",
    E.ADDITIONAL_SECTION_VIEW: "{label}: the additional section Algorithm E adds to the {view} "
                               "view's, on the plane through the interface the first section "
                               "still hides.",
    E.REMOVED_SECTION_VIEW: "{label}: the removed section Algorithm E adds to the {view} "
                            "view's, on the plane through the interface the first section "
                            "still hides.",

    Hatching.M1_AT_45: "{share:.0%} of the straight lines run near 45 or 135 degrees (class M1): "
                       "hatched at 45 degrees",
    Hatching.M2_FARTHEST_ANGLE: "{share:.0%} of the straight lines run near 45 or 135 degrees "
                                "(class M2): hatched at {angle:g} degrees, the customary angle "
                                "farthest from the view's lines",

    Lines.CORE_FAILED: "our hidden-line core failed on the {view} view ({error}); TechDraw's "
                       "projection is drawn",
    Lines.CORE_DISAGREES: "our hidden-line core agrees with TechDraw on only {percent:.1f}% of "
                          "the {view} view's lines; TechDraw's projection is drawn",
    Lines.CORE_OUT_OF_BUDGET: "our hidden-line core ran out of its {seconds:.0f} s budget; "
                              "TechDraw's projection is drawn for {views}",
    Lines.CORE_AGREES: "our hidden-line core and TechDraw agree on {percent:.1f}% of the "
                       "{view} view's lines; ours are drawn",
    Lines.ORACLE_CONFIRMS_CORE: "our hidden-line core agrees with TechDraw on only "
                                "{percent:.1f}% of the {view} view's lines; the oracle confirms "
                                "{ours_confirmed:.1f}% of ours ({ours_missing:.1f} mm missing) "
                                "and {kernel_confirmed:.1f}% of TechDraw's ({kernel_missing:.1f} "
                                "mm missing): ours are drawn",
    Lines.ORACLE_PREFERS_KERNEL: "our hidden-line core agrees with TechDraw on only "
                                 "{percent:.1f}% of the {view} view's lines; the oracle confirms "
                                 "only {ours_confirmed:.1f}% of ours ({ours_missing:.1f} mm "
                                 "missing) but {kernel_confirmed:.1f}% of TechDraw's "
                                 "({kernel_missing:.1f} mm missing): TechDraw's projection is "
                                 "drawn",
    Lines.ORACLE_FAULTS_BOTH_OURS_LESS: "our hidden-line core agrees with TechDraw on only "
                                        "{percent:.1f}% of the {view} view's lines and the "
                                        "oracle faults both, {ours_wrong:.1f} mm of ours wrong "
                                        "or missing against {kernel_wrong:.1f} mm of "
                                        "TechDraw's: ours are drawn",
    Lines.ORACLE_FAULTS_BOTH_KERNEL_LESS: "our hidden-line core agrees with TechDraw on only "
                                          "{percent:.1f}% of the {view} view's lines and the "
                                          "oracle faults both, {ours_wrong:.1f} mm of ours "
                                          "wrong or missing against {kernel_wrong:.1f} mm of "
                                          "TechDraw's: TechDraw's projection is drawn",
    SpacePlanning.VIEW_LEFT_OUT: "no room for the {view} view on {sheet}; it is left out",
    SpacePlanning.NOT_LEGIBLE: "the sheet is not yet legible: {text_overlaps} text(s) on "
                               "another, {text_struck} text(s) crossed by a line, "
                               "{line_crossings} dimension line(s) crossing another, "
                               "{crossing_outlines} crossing the outline, {off_frame} text(s) "
                               "off the frame (report.json legibility)",
    SpacePlanning.ENLARGED: "the sheet at {from_scale} on {from_sheet} was not legible: "
                            "drawn at {to_scale} on {to_sheet}, where it is clearer",
    SpacePlanning.NOT_CLEARER_ENLARGED: "the sheet at {from_scale} on {from_sheet} is not "
                                        "legible, and no clearer at {to_scale} on {to_sheet}",

    Datum.HARD_INTERFACE_PLANE: "datum along {direction}: {faces}, a hard interface, at "
                                "{position:g} (4.5.1); {symmetry}{scheme}",
    Datum.HARD_INTERFACE_AXIS: "datum along {direction}: the axis of the hard-interface bore "
                               "{faces}, at {position:g} (4.5.1); {symmetry}{scheme}",
    Datum.BASE_FACE: "datum along {direction}: {faces}, the largest plane facing {facing}, "
                     "the base the part stands on, at {position:g} (9.2); {symmetry}{scheme}",
    Datum.SYMMETRY_PLANE: "datum along {direction}: the plane of symmetry at {position:g}, no "
                          "plane faces that side; {symmetry}{scheme}",
    Datum.NO_DATUM: "no datum along {direction}: nothing to dimension from",
    Datum.SYMMETRIC: "the part is symmetric about {position:g}; ",
    Datum.BASELINE_SMALLER_W: "datum dimensioning: W = {w_datum:g} t against {w_chain:g} t "
                              "for a chain of the {levels} levels (4.4)",
    Datum.BASELINE_EQUAL_W: "datum dimensioning: W = {w_datum:g} t, as for a chain of the "
                            "{levels} levels (4.4); dimensions are taken from datums (9.2)",
    Datum.CHAIN_EQUAL_PITCH: "{count} equal pitches of {pitch:g} between hard-interface bores "
                             "are chained, the pitch matters (4.5): W = {w_kept:g} t against "
                             "{w_datum:g} t from the datum, {w_chain:g} t for a chain of all "
                             "{levels} levels",
    Dimensioned.HISTORY_VALUE: "the value the designer typed: {operation}.{property} = "
                               "{value:g} (10.1.1)",
    Dimensioned.HOLE_NOTE: "one note for {count} hole(s) of one shape ({code}, 11.5)",
    Dimensioned.PATTERN_PITCH: "{count} holes at a pitch of {pitch:g} along {direction}: "
                               "the pitch is stated once",
    Dimensioned.PITCH_CIRCLE: "{count} holes equally spaced on a pitch circle of "
                              "diameter {diameter:g}",
    Dimensioned.FEATURE_SIZE: "the {name} of a {feature}",
    Dimensioned.LOCATION: "{what} located along {direction} from the datum {datum}",
    Dimensioned.OVERALL_SIZE: "the overall size along {direction}",
    Dimensioned.REFERENCE_CLOSES_CHAIN: "the overall size along {direction} would close a "
                                        "chain: a reference dimension (ISO 129-1)",
    Dimensioned.BLEND_RADIUS: "{count} blend(s) of radius {radius:g}; their tangent Nodes "
                              "are dormant (9.2)",
    Dimensioned.SLOPE_ANGLE: "{what} set out at {angle:g}°, as designed: its run is no round "
                             "length (9.2, the dominant angle)",
    Dimensioned.POLAR_OFFSET: "the centre of {what} set out {distance:g} at {angle:g}° from "
                              "the centre of {datum}, as designed (10.1, Fig. 10.1)",
    Dimensioned.SYMMETRIC_PAIR: "two surfaces mirrored about the centre plane along "
                                "{direction}: sized across it, centred by the centre line "
                                "(ISO 129-1)",
    Dimensioned.ARC_RADIUS: "{count} arc(s) of radius {radius:g} that no blend explains: "
                            "radius and centre stated (Dormant Node axiom, 9.2)",
    Dimensioned.CHAMFER: "{count} chamfer(s) of {length:g} at {angle:g}°",
    Dimensioned.TURNED_DIAMETER: "a turned diameter of {diameter:g} on the axis along "
                                 "{direction}",
}
_ENGLISH_FRONT_VIEW = {"criterion": "{role}", "algorithm": "Algorithm {mode} ({thesis_section})"}
_ENGLISH_SECTION_VIEW = {"criterion": "Table 7.1, certainty", "algorithm": "E"}
#: The criterion and the deciding algorithm of each view's code, in English.
ENGLISH_VIEWS: dict[Code, dict[str, str]] = {
    Views.FRONT_LONGEST_EXTENT: _ENGLISH_FRONT_VIEW,
    Views.FRONT_TURNED_AXIS: _ENGLISH_FRONT_VIEW,
    Views.PRINCIPAL: {"criterion": "{role}", "algorithm": "Algorithm {mode}"},
    C.THIRD_VIEW: {"criterion": "{rule}", "algorithm": "Algorithm C (6.6)"},
    C.AUXILIARY_VIEW: {"criterion": "{rule}", "algorithm": "Algorithm C (6.6)"},
    Views.ISOMETRIC: {"criterion": "option", "algorithm": "pictorial view (6.1)"},
    Views.STANDARD_ARRANGEMENT: {"criterion": "no normal surfaces",
                                 "algorithm": "standard arrangement (ISO 5456-2)"},
    E.ADDITIONAL_SECTION_VIEW: _ENGLISH_SECTION_VIEW,
    E.REMOVED_SECTION_VIEW: _ENGLISH_SECTION_VIEW,
}


@dataclass(frozen=True)
class Language:
    """One language's words: every code's sentence, the criterion and the algorithm's name
    of every view's code, and the word for an empty list."""

    sentences: Mapping[str, str]
    views: Mapping[str, Mapping[str, str]]
    none: str

    @classmethod
    def of(cls, sentences: Mapping[Code, str], views: Mapping[Code, Mapping[str, str]],
           none: str) -> Language:
        return cls({c.key: t for c, t in sentences.items()},
                   {c.key: t for c, t in views.items()}, none)


#: The languages the decisions can be worded in, by code ("en", ...).
LANGUAGES: dict[str, Language] = {"en": Language.of(ENGLISH_SENTENCES, ENGLISH_VIEWS, "none")}


def _is_record(value) -> bool:
    """A record, or its stored form (a clause of a record read back from report.json)."""
    return is_record(value) or (isinstance(value, Mapping) and "code" in value
                                and "parameters" in value)


def _code_and_parameters(record) -> tuple[str, Mapping]:
    if isinstance(record, Mapping):
        return record["code"], record["parameters"]
    return record.code.key, record.parameters


class _Formatter(string.Formatter):
    """``str.format`` with clauses worded, None as nothing and lists joined by the spec."""

    def __init__(self, language: Language) -> None:
        self.language = language

    def format_field(self, value, format_spec: str) -> str:
        if value is None:
            return ""
        if _is_record(value):
            return self.word(value, "sentences")
        if isinstance(value, (list, tuple)):
            if not value:
                return self.language.none
            return (format_spec or ", ").join(self.format_field(v, "") for v in value)
        return format(value, format_spec)

    def word(self, record, table: str) -> str:
        code, parameters = _code_and_parameters(record)
        template = self.language.sentences[code] if table == "sentences" \
            else self.language.views[code][table]
        return self.vformat(template, (), parameters)


def sentence(record: Decided | Mapping, language: str = "en") -> str:
    """The record's words: the template of its code in ``language`` over its parameters."""
    return _Formatter(LANGUAGES[language]).word(record, "sentences")


def criterion(record: Decided | Mapping, language: str = "en") -> str:
    """A view's decision: the criterion that decided it (report.json's ``criterion``)."""
    return _Formatter(LANGUAGES[language]).word(record, "criterion")


def algorithm_name(record: Decided | Mapping, language: str = "en") -> str:
    """A view's decision: the algorithm that made it (report.json's ``algorithm``)."""
    return _Formatter(LANGUAGES[language]).word(record, "algorithm")


def worded(value, language: str = "en"):
    """``value`` (a record's evidence, an ``as_dict()`` of the core) ready for report.json:
    every record in it replaced by its sentence, tuples by lists."""
    if is_record(value):
        return sentence(value, language)
    if isinstance(value, Mapping):
        return {k: worded(v, language) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [worded(v, language) for v in value]
    return value


def view_decision(record: ViewDecisionRecord, language: str = "en") -> ViewDecision:
    """Why a view is on the sheet, in words, with the record's code and parameters."""
    return ViewDecision(algorithm=algorithm_name(record, language), chosen=record.chosen,
                        sentence=sentence(record, language),
                        evidence=worded(record.evidence, language),
                        criterion=criterion(record, language), runner_up=record.runner_up,
                        **record_dict(record))
