"""Decisions as data (issue 12; STYLE.md: "a decision is data").

Every decision the algorithms make is a record: a **code** naming what was decided and
why, the **parameters** its words use (names, counts, measures) and the **evidence**.
The core writes no sentence: ``algorithms.output.wording`` turns a record into its words
from a table of templates keyed by code, one table per language, so that the report, the
decision panel and a translated GUI say the same thing.

The codes are grouped by algorithm, one Enum each: A, B and C of chapter 6 (6.2, 6.4,
6.6), the arrangement of the views (6.1, ISO 5456-2), D and E of chapter 7 (7.3, 7.4),
the hatching of 8.5, whose lines a view is drawn with (8.2) and the space planning (10.2).
A code's :attr:`Code.key`, such as ``"B.FIRST_SET"``, is what
report.json stores and what the templates are keyed by.

Some records are clauses of others (the side a view looks from is a clause of the view's
decision): a parameter may hold a record, which is worded first.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum, auto
from typing import Protocol

__all__ = ["Code", "A", "B", "C", "Views", "D", "E", "Hatching", "Lines", "SpacePlanning", "Datum",
           "Dimensioned",
           "Decided",
           "DecisionRecord",
           "ViewDecisionRecord", "is_record", "record_dict"]


class Code(Enum):
    """What was decided and why; the algorithm is the Enum it belongs to."""

    @property
    def algorithm(self) -> str:
        return type(self).__name__

    @property
    def key(self) -> str:
        """``"<algorithm>.<outcome>"``: the key of the code's templates and in report.json."""
        return f"{self.algorithm}.{self.name}"


class A(Code):
    """Algorithm A (6.2): steps 4-6 narrowing the strategies of Table 6.1."""

    MOST_VISIBLE_NORMAL = auto()    # step 4, {strategies}
    FEWEST_HIDDEN_NORMAL = auto()   # step 5, {strategies}
    ONLY_TWO_VIEWS = auto()         # step 6, {strategies}
    LOWEST_NUMBER = auto()          # a tie, {count} strategies: {strategy}, the lowest
    STRATEGY_VIEW = auto()          # why a direction is drawn: it is in the chosen strategy
    DIRECTION_OF_STRATEGY = auto()  # the direction's one step, {strategy}


class B(Code):
    """Algorithm B (6.4): which lines of sight, and which side of each."""

    FIRST_SET = auto()              # why a direction: the set with most normal surfaces (6.4.1)
    SQUARE_SET = auto()             # the next set square to the first (6.4.6)
    NORMAL_SET_RANK = auto()        # the set a view shows: {count} surfaces, ranked {rank}
    NO_NORMAL_SET = auto()          # no surfaces are normal to the view
    # 6.4.2: the counts N and N' (after any reversal, N is the count towards the viewer).
    N_PRIME_GREATER = auto()        # {n_prime} > {n}: reversed
    N_NOT_LESS = auto()             # {n} >= {n_prime}: kept
    EVEN_BIAS_REVERSED = auto()     # N = N' = {n}; exposure bias {towards} / {away}
    EVEN_BIAS_KEPT = auto()
    EVEN_CONVENTION_REVERSED = auto()   # N = N' = {n}, exposure even: the CAD convention
    EVEN_CONVENTION_KEPT = auto()
    # 6.4.3-6.4.5: the odds and the sample.
    NO_ODDS = auto()                # no normal plane faces
    PRIOR_ODDS = auto()             # {C}, {Q}, D1 = {d1_top}/{d1_bottom} = {d1}
    LOW_PRIOR_ODDS = auto()         # D1 < {threshold}: no sample
    NOTHING_TO_SAMPLE = auto()      # every normal surface has r = 0
    SAMPLE_CLEAR = auto()           # {face} (r = {r}): {seen} of {nodes} Nodes visible
    SAMPLE_UNCLEAR = auto()
    UNCLEAR_REVERSED = auto()
    LOW_POSTERIOR_REVERSED = auto()     # D2 = {d2_top}/{d2_bottom} = {d2} < {threshold}
    POSTERIOR_KEPT = auto()
    # Directions that no set decides.
    NO_SQUARE_SET = auto()          # a model axis square to the first direction
    NO_SURFACES_NORMAL = auto()     # the arrangement's front direction has no set
    # Why a view looks from its side: the rule that reversed the direction.
    REVERSED_MORE_NORMAL = auto()
    REVERSED_EXPOSURE_BIAS = auto()
    REVERSED_CONVENTION = auto()
    REVERSED_SAMPLE_UNCLEAR = auto()    # {sampled}
    REVERSED_LOW_POSTERIOR = auto()


class Views(Code):
    """The arrangement of the views (6.1, axiom a of 6.2, ISO 5456-2, ADR 0005)."""

    FRONT_LONGEST_EXTENT = auto()   # the front view: the longest extent runs horizontally
    FRONT_TURNED_AXIS = auto()      # the front view: a turned part's axis runs horizontally
    PRINCIPAL = auto()              # a principal view beside the front view
    ISOMETRIC = auto()              # the pictorial view, by option
    STANDARD_ARRANGEMENT = auto()   # no plane face or axis gives a direction
    AT_LEAST_TWO_VIEWS = auto()     # why a direction: axiom a of 6.2
    ARRANGEMENT_FRONT = auto()      # why a direction: the front view of the arrangement
    STANDS_ON_LARGEST_BASE = auto()     # the part's up, {up}
    KEEPS_MODELLED_UP = auto()          # {up}, its base there at least half the largest
    NO_PLANE_BASE = auto()              # {up}: it has no plane base


class C(Code):
    """Algorithm C (6.6): whether a third or an auxiliary view is drawn, by which rule."""

    THIRD_VIEW = auto()             # {arrow}, {rule}
    AUXILIARY_VIEW = auto()         # {letter}, {arrow}, {parent}, {count}, {rule}
    HARD_INTERFACE = auto()         # 6.6.1
    ONLY_BOUNDARIES = auto()        # 6.6.2
    FEWER_THAN_THREE = auto()       # 6.6.3, {count}
    BOTH_INDICATORS_FOR = auto()    # 6.6.4 and 6.6.5, {nodes} and {quotient} clauses
    BOTH_INDICATORS_AGAINST = auto()
    MIXED_EVIDENCE_THIRD_VIEW = auto()      # 11.2: drawn as the third view
    MIXED_EVIDENCE_AUXILIARY = auto()       # 11.2: not drawn as an auxiliary view
    NO_PARENT_VIEW = auto()         # square to no drawn view
    NODES_NOT_FEWER = auto()        # 6.6.4 clause, {nodes}, {least}
    NODES_FEWER = auto()
    QUOTIENT_WITHIN = auto()        # 6.6.5 clause, {ellipses}/{arcs}, {limit}
    QUOTIENT_EXCEEDS = auto()
    CLASSES_NOT_SET = auto()        # evidence: rules 6.6.1-6.6.2 not applied


class D(Code):
    """Algorithm D (7.3) and 7.2's evidence on bores (ADR 0006), step by step."""

    CLASSES_SET = auto()            # evidence: the faces have classes
    CLASSES_NOT_SET = auto()        # evidence: every face a {default}
    EXTERIOR_NO_NORMAL_SURFACE = auto()
    WEIGHTED_HIDDEN_NODES = auto()  # 7.3.8, {g}, {g_max}
    EXTERIOR_FEW_HIDDEN_NODES = auto()
    SURFACE_N = auto()              # 7.3.2-7.3.3, {surface} ({face_class}, {r}): {visible}/{points}
    EXTERIOR_SURFACE_CLEAR = auto()
    SUPERPOSED = auto()             # 7.3.4, {nearer}, {surface}, {superposed}
    EXTERIOR_FEW_SUPERPOSED = auto()
    CUT_JUST_BEFORE_N = auto()      # 7.3.5, {surface}
    CUT_ON_CUSTOMARY_PLANE = auto()     # {kinds}, no hole on it
    CUT_THROUGH_HOLE_AXES = auto()      # {kinds}, {holes}
    NO_PROFILED_BORE = auto()       # 7.2: the exterior view stands
    NO_PROFILED_BORE_UNSHOWN = auto()   # ... that no other view shows in section
    BREAK_EVEN_EVIDENCE = auto()    # 7.2: the weights, P(M1) and the break-even
    EXTERIOR_ABOVE_BREAK_EVEN = auto()
    SECTION_BELOW_BREAK_EVEN = auto()   # 7.3.5 through the hidden bores, {holes}, {kinds}
    NOT_DRAWN_NO_PARENT = auto()    # called for, but no view carries the plane: {view}
    NOT_DRAWN_FAILED = auto()       # called for, but could not be made: {view}, {error}


class E(Code):
    """Algorithm E (7.4): the strategy for a sectional view, and why others were not."""

    HIGHEST_UTILITY = auto()        # the best strategy of Table 7.1's column
    AS_ASKED = auto()               # the strategy the user asked for
    S1 = auto()                     # the strategies' meanings
    S2 = auto()
    S3 = auto()
    S4 = auto()
    S5 = auto()
    S6 = auto()
    PASSED_OVER = auto()            # {passed}: the strategies passed over
    PASSED = auto()                 # one of them, {strategy}, {why}
    NO_INTERFACE_HIDDEN = auto()    # why a strategy cannot be carried out ...
    NOTHING_TO_STEP_FROM = auto()
    INTERFACES_OVERLAP = auto()
    NO_VIEW_SEES_STEP = auto()
    BREAK_TAKES_REVEALED = auto()
    REVOLVED_ON_VIEW_LINES = auto()
    NOT_CARRIED_OUT = auto()        # the strategy failed on the model: {error}
    ADDITIONAL_SECTION_VIEW = auto()    # the view S3 adds, {label}, {view}
    REMOVED_SECTION_VIEW = auto()       # the view S5 adds


class Hatching(Code):
    """The hatching angle (8.5)."""

    M1_AT_45 = auto()               # {share} of the lines near 45/135 degrees: class M1
    M2_FARTHEST_ANGLE = auto()      # class M2: the customary {angle} farthest from them


class Lines(Code):
    """Whose lines a view is drawn with (8.2): our core's, checked against the kernel's and,
    where they disagree, judged by the oracle (issue 15)."""

    CORE_FAILED = auto()            # our core raised on {view}: {error}; the kernel's drawn
    CORE_DISAGREES = auto()         # agreement {percent} % on {view}, below the bar
    CORE_OUT_OF_BUDGET = auto()     # the core's {seconds} s spent; the kernel's for {views}
    # Issue 15: the oracle decides where the two disagree (ADR 0013).
    CORE_AGREES = auto()            # {percent} % on {view}: ours drawn, the oracle not asked
    ORACLE_CONFIRMS_CORE = auto()   # {ours_confirmed} % of ours confirmed: ours drawn
    ORACLE_PREFERS_KERNEL = auto()  # ours faulted, the kernel's confirmed: the kernel's drawn
    ORACLE_FAULTS_BOTH_OURS_LESS = auto()     # {ours_wrong} <= {kernel_wrong} mm: ours drawn
    ORACLE_FAULTS_BOTH_KERNEL_LESS = auto()   # {kernel_wrong} < {ours_wrong} mm: the kernel's


class SpacePlanning(Code):
    """The space planning (10.2)."""

    VIEW_LEFT_OUT = auto()          # no room for {view} on {sheet}
    NOT_LEGIBLE = auto()            # {text_overlaps} overlaps, {text_struck} struck, ...
    ENLARGED = auto()               # illegible at {from_scale}: clearer at {to_scale}, kept
    NOT_CLEARER_ENLARGED = auto()   # illegible at {from_scale}: no clearer at {to_scale}


class Datum(Code):
    """The datum along a direction (4.4, 4.5, 9.2) and baseline or chain dimensioning."""

    HARD_INTERFACE_PLANE = auto()   # {direction}: {faces}, a Hard Interface, at {position}
    HARD_INTERFACE_AXIS = auto()    # {direction}: the axis of the Hard Interface bore {faces}
    BASE_FACE = auto()              # {direction}: {faces}, the base it stands on
    SYMMETRY_PLANE = auto()         # {direction}: the plane of symmetry at {position}
    NO_DATUM = auto()               # {direction}: nothing to dimension from
    SYMMETRIC = auto()              # clause: symmetric about {position}
    BASELINE_SMALLER_W = auto()     # W {w_datum} < {w_chain} over {levels} levels: baseline
    BASELINE_EQUAL_W = auto()       # W equal: baseline, as drawings are made (9.2)
    CHAIN_EQUAL_PITCH = auto()      # {count} equal pitches of {pitch}: chained, W {w_kept}


class Dimensioned(Code):
    """Why an item of the dimensioning scheme is stated (Algorithm J, 10.4; 9.2; 11.5)."""

    HISTORY_VALUE = auto()        # {operation}.{property} = {value}: the value typed (10.1.1)
    HOLE_NOTE = auto()            # {count} hole(s) {code}: one note (11.5)
    PATTERN_PITCH = auto()        # a grid of {count} at pitch {pitch} along {direction}
    PITCH_CIRCLE = auto()         # {count} holes on a pitch circle of diameter {diameter}
    FEATURE_SIZE = auto()         # the {name} of a {feature}
    LOCATION = auto()             # {what} located along {direction} from {datum}
    OVERALL_SIZE = auto()         # the part's overall size along {direction}
    REFERENCE_CLOSES_CHAIN = auto()  # the overall size along {direction} closes a chain
    BLEND_RADIUS = auto()         # {count} blend(s) of radius {radius} (Dormant Node, 9.2)
    SLOPE_ANGLE = auto()          # {what} set out at {angle} (9.2, the dominant angle)
    POLAR_OFFSET = auto()         # {what} set out {distance} at {angle} from {datum} (10.1)
    SYMMETRIC_PAIR = auto()       # mirrored about the centre plane along {direction}
    ARC_RADIUS = auto()           # an arc of radius {radius}, its centre located (9.2)
    CHAMFER = auto()              # {count} chamfer(s) {length} x {angle}
    TURNED_DIAMETER = auto()      # a turned diameter {diameter} on the axis {direction}


class Decided(Protocol):
    """What every decision record offers the wording: its code and parameters."""

    @property
    def code(self) -> Code: ...

    @property
    def parameters(self) -> Mapping[str, object]: ...


@dataclass(frozen=True)
class DecisionRecord:
    """One decision, or one step or clause of one: its code, its parameters and its
    evidence."""

    code: Code
    parameters: Mapping[str, object] = field(default_factory=dict)
    evidence: Mapping[str, object] = field(default_factory=dict)

    @property
    def algorithm(self) -> str:
        return self.code.algorithm


@dataclass(frozen=True)
class ViewDecisionRecord(DecisionRecord):
    """Why a view is drawn (chapter 6): the decision, the direction chosen (an arrow's
    name or the view's) and the one passed over."""

    chosen: str = ""
    runner_up: str | None = None


def is_record(value) -> bool:
    """Whether ``value`` is a decision record (anything :class:`Decided`)."""
    return isinstance(getattr(value, "code", None), Code)


def _json(value):
    if isinstance(value, Code):
        return value.key
    if is_record(value):
        return record_dict(value)
    if isinstance(value, Mapping):
        return {k: _json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json(v) for v in value]
    return value


def record_dict(record: Decided) -> dict:
    """A record's ``code`` and ``parameters`` for report.json, clauses nested as the same:
    enough to word it again in any language."""
    return {"code": record.code.key, "parameters": _json(record.parameters)}
