"""Whose lines a view is drawn with: ours unless the oracle finds ours wrong where the
kernel's are right (issue 15). The policy alone on the oracle's figures, then on a box
whose projections are made wrong on purpose and whose oracle is built from its corners."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from algorithms.decisions.line_policy import (
    CONFIRMED_NEEDED,
    TimeBudget,
    choose_lines,
    own_or_techdraw,
)
from algorithms.decisions.records import Lines
from algorithms.drawing.primitives import LineKind
from algorithms.drawing.views import ISOMETRIC_DIRECTION, ViewKind, view_spec
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.hidden_lines.oracle import (
    ModelLine,
    ProjectionVerdict,
    RayCaster,
    SourceKind,
    ViewOracle,
)
from algorithms.kernel import KernelError, KernelProjection
from algorithms.output.wording import sentence

from .polyhedra import BOX_FACES, box_points, polyhedron, with_meshes


def verdict(visible=(100.0, 100.0), hidden=(20.0, 20.0), missing=(0.0, 0.0)):
    """A verdict from (length, confirmed) per kind and (visible, hidden) missing."""
    return ProjectionVerdict(visible[0], visible[1], hidden[0], hidden[1], *missing)


RIGHT = verdict()
HALF_HIDDEN_WRONG = verdict(hidden=(20.0, 10.0))


def test_where_they_agree_ours_are_drawn_and_the_oracle_is_not_needed():
    decision = choose_lines("Front", 0.999, None, None, True)
    assert decision.code is Lines.CORE_AGREES and decision.evidence["drawn"] == "ours"


def test_ours_confirmed_are_drawn_whatever_the_kernel_s():
    for kernel in (RIGHT, HALF_HIDDEN_WRONG):
        decision = choose_lines("Front", 0.9, RIGHT, kernel, True)
        assert decision.code is Lines.ORACLE_CONFIRMS_CORE
        assert decision.evidence["drawn"] == "ours"


def test_the_kernel_s_are_drawn_only_where_ours_are_wrong_and_theirs_right():
    decision = choose_lines("Front", 0.9, HALF_HIDDEN_WRONG, RIGHT, True)
    assert decision.code is Lines.ORACLE_PREFERS_KERNEL
    assert decision.evidence["drawn"] == "techdraw"
    assert decision.parameters["ours_confirmed"] == 50.0
    assert decision.parameters["kernel_confirmed"] == 100.0
    # Just under the bar is wrong; at the bar is right.
    at_bar = verdict(visible=(100.0, 100.0 * CONFIRMED_NEEDED))
    assert choose_lines("Front", 0.9, at_bar, RIGHT, True).evidence["drawn"] == "ours"
    under = verdict(visible=(100.0, 100.0 * CONFIRMED_NEEDED - 0.01))
    assert choose_lines("Front", 0.9, under, RIGHT, True).evidence["drawn"] == "techdraw"


def test_lines_missed_fault_a_projection_hidden_ones_only_where_the_view_draws_them():
    lacking_hidden = verdict(missing=(0.0, 5.0))
    assert choose_lines("Front", 0.9, lacking_hidden, RIGHT, True).code \
        is Lines.ORACLE_PREFERS_KERNEL
    assert choose_lines("Iso", 0.9, lacking_hidden, RIGHT, False).code \
        is Lines.ORACLE_CONFIRMS_CORE
    # Half a millimetre may be missed on any view (corners within the tolerance).
    assert choose_lines("Front", 0.9, verdict(missing=(0.4, 0.0)), RIGHT, True).code \
        is Lines.ORACLE_CONFIRMS_CORE


def test_when_both_are_wrong_the_less_wrong_is_drawn_ours_on_a_tie():
    worse = verdict(hidden=(20.0, 5.0))
    assert choose_lines("Top", 0.5, HALF_HIDDEN_WRONG, worse, True).code \
        is Lines.ORACLE_FAULTS_BOTH_OURS_LESS
    decision = choose_lines("Top", 0.5, worse, HALF_HIDDEN_WRONG, True)
    assert decision.code is Lines.ORACLE_FAULTS_BOTH_KERNEL_LESS
    assert decision.evidence["drawn"] == "techdraw"
    assert (decision.parameters["ours_wrong"], decision.parameters["kernel_wrong"]) == (15, 10)
    assert choose_lines("Top", 0.5, worse, worse, True).evidence["drawn"] == "ours"


def test_without_the_oracle_s_word_the_kernel_s_are_drawn_as_before():
    decision = choose_lines("Top", 0.9, None, None, True, "KernelError: none here")
    assert decision.code is Lines.CORE_DISAGREES
    assert decision.evidence == {"drawn": "techdraw", "oracle_error": "KernelError: none here"}


def test_the_decisions_are_worded_with_their_figures():
    assert sentence(choose_lines("Top", 0.9, HALF_HIDDEN_WRONG, RIGHT, True)) == (
        "our hidden-line core agrees with TechDraw on only 90.0% of the Top view's lines; "
        "the oracle confirms only 50.0% of ours (0.0 mm missing) but 100.0% of TechDraw's "
        "(0.0 mm missing): TechDraw's projection is drawn")
    assert sentence(choose_lines("Top", 0.9, RIGHT, HALF_HIDDEN_WRONG, True)).endswith(
        "the oracle confirms 100.0% of ours (0.0 mm missing) and 50.0% of TechDraw's "
        "(0.0 mm missing): ours are drawn")
    assert sentence(choose_lines("Top", 0.9965, None, None, True)) == (
        "our hidden-line core and TechDraw agree on 99.7% of the Top view's lines; ours are "
        "drawn")
    assert "10.0 mm of TechDraw's: TechDraw's projection is drawn" in sentence(
        choose_lines("Top", 0.5, verdict(hidden=(20.0, 5.0)), HALF_HIDDEN_WRONG, True))


# -- the policy on a box: its isometric view has three hidden edges -----------------------

ISOMETRIC = view_spec("Isometric", ViewKind.PICTORIAL, ISOMETRIC_DIRECTION)
CORNERS = box_points(0, 0, 0, 40, 30, 20)


def box_oracle(spec, deadline=None) -> ViewOracle:
    """The oracle of the box from its corners alone: its twelve edges and its faces."""
    model = polyhedron(CORNERS, BOX_FACES)
    lines = [ModelLine(np.asarray(e.points, float), SourceKind.SHARP, e.id) for e in model.edges]
    triangles = [[loop[0][0], loop[0][k], loop[0][k + 1]] for loop in BOX_FACES
                 for k in (1, 2)]
    caster = RayCaster(np.array(CORNERS, float), np.array(triangles))
    return ViewOracle(spec, lines, caster, deflection=0.0, size=60.0, deadline=deadline)


def flipped(curves, to=LineKind.VISIBLE):
    """Hidden curves drawn as ``to`` (a projection made wrong on purpose)."""
    return tuple(replace(c, kind=to) if c.kind is LineKind.HIDDEN else c for c in curves)


class BoxKernel:
    """A kernel projecting ``curves`` and offering the box's oracle (or not)."""

    def __init__(self, curves, has_oracle=True):
        self.curves, self.has_oracle = tuple(curves), has_oracle

    def project(self, spec, hidden):
        return KernelProjection(self.curves)

    def oracle(self, spec, deadline=None):
        if not self.has_oracle:
            raise KernelError("no oracle here")
        return box_oracle(spec, deadline)


class FlippingCore:
    """Our core, its hidden lines drawn visible."""

    def __init__(self, core):
        self.core = core

    def project(self, spec, hidden):
        result = self.core.project(spec, hidden)
        return replace(result, curves=list(flipped(result.curves)))


@pytest.fixture(scope="module")
def core():
    return HiddenLineCore(with_meshes(polyhedron(CORNERS, BOX_FACES)))


def lines_of(kernel, core):
    return own_or_techdraw(kernel, core, ISOMETRIC, True, TimeBudget(float("inf")))


def test_the_box_s_right_projection_agrees_with_itself_and_the_oracle_is_not_asked(core):
    right = core.project(ISOMETRIC, True).curves
    assert any(c.kind is LineKind.HIDDEN for c in right)
    lines = lines_of(BoxKernel(right), core)
    assert lines.source == "ours" and lines.decision.code is Lines.CORE_AGREES
    assert "oracle" not in lines.record


def test_a_wrong_kernel_projection_no_longer_puts_ours_aside(core):
    right = core.project(ISOMETRIC, True).curves
    lines = lines_of(BoxKernel(flipped(right)), core)
    assert lines.source == "ours" and lines.record["drawn"] == "ours"
    assert lines.decision.code is Lines.ORACLE_CONFIRMS_CORE
    oracle = lines.record["oracle"]
    assert oracle["ours"]["visible_correct"] >= 0.995
    assert oracle["ours"]["hidden_correct"] >= 0.995
    assert oracle["techdraw"]["hidden_correct"] is None
    assert oracle["techdraw"]["missing_hidden"] > 50.0        # the three back edges, 90 mm
    assert oracle["time_s"] >= 0 and oracle["rays"] > 0


def test_our_core_wrong_and_the_kernel_right_draws_the_kernel_s(core):
    right = core.project(ISOMETRIC, True).curves
    lines = lines_of(BoxKernel(right), FlippingCore(core))
    assert lines.source == "techdraw" and lines.curves == tuple(right)
    assert lines.decision.code is Lines.ORACLE_PREFERS_KERNEL
    assert lines.decision.parameters["ours_missing"] > 50.0


def test_without_an_oracle_a_disagreement_draws_the_kernel_s_and_says_why(core):
    right = core.project(ISOMETRIC, True).curves
    lines = lines_of(BoxKernel(flipped(right), has_oracle=False), core)
    assert lines.source == "techdraw" and lines.decision.code is Lines.CORE_DISAGREES
    assert lines.record["oracle"] == {"error": "KernelError: no oracle here"}


def test_once_the_oracle_has_spent_its_budget_a_disagreement_draws_the_kernel_s(core):
    right = core.project(ISOMETRIC, True).curves
    kernel, budget = BoxKernel(flipped(right)), TimeBudget(float("inf"))
    oracle_budget = TimeBudget(60.0)
    first = own_or_techdraw(kernel, core, ISOMETRIC, True, budget, oracle_budget)
    assert first.decision.code is Lines.ORACLE_CONFIRMS_CORE and oracle_budget.left < 60.0
    oracle_budget.spend(oracle_budget.left)
    second = own_or_techdraw(kernel, core, ISOMETRIC, True, budget, oracle_budget)
    assert second.source == "techdraw" and second.decision.code is Lines.CORE_DISAGREES
    assert second.record["oracle"] == {"skipped": "the oracle used up its 60 s for this drawing"}


def test_an_oracle_running_past_its_budget_is_stopped_and_the_kernel_s_drawn(core):
    right = core.project(ISOMETRIC, True).curves
    # Left over, but too little for a single ray: the clock stops it on its first cast.
    oracle_budget = TimeBudget(1e-9)
    lines = own_or_techdraw(BoxKernel(flipped(right)), core, ISOMETRIC, True,
                            TimeBudget(float("inf")), oracle_budget)
    assert lines.source == "techdraw" and lines.decision.code is Lines.CORE_DISAGREES
    assert lines.record["oracle"] == {
        "error": "OracleOutOfTime: the oracle ran past the time it was given"}
    assert oracle_budget.left < 0
