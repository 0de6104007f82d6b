"""Algorithm E (thesis 7.4): Table 7.1, the classes of model, the strategies passed over."""
from __future__ import annotations

import pytest

from algorithms.decisions.records import DecisionRecord, E
from algorithms.decisions.section_strategies import (
    MODEL_CLASSES,
    TABLE_7_1,
    Interface,
    algorithm_e,
    model_class,
    offset_step,
)


def interface(name, nodes, visible, extent=(0, 0, 1, 1)):
    return Interface(name, (name,), nodes, visible, 0.0, extent)


def test_table_7_1_as_printed():
    assert [TABLE_7_1[s][MODEL_CLASSES.index("M2")] for s in sorted(TABLE_7_1)] == \
        [0.5, 0.8, 0.7, 0.1, 0.2, 0.6]
    assert [TABLE_7_1[s][MODEL_CLASSES.index("M5")] for s in sorted(TABLE_7_1)] == \
        [0.5, 0.6, 0.5, 0.2, 0.2, 0.7]


@pytest.mark.parametrize("found, cls, strategy", [
    ([], "M1", "S1"),
    ([interface("bore", 6, 1)], "M2", "S2"),
    ([interface("bore", 6, 3)], "M3", "S1"),
    ([interface("a", 6, 4), interface("b", 4, 1)], "M4", "S1"),
    ([interface("a", 6, 1), interface("b", 4, 1)], "M5", "S6"),
])
def test_the_best_strategy_of_each_column(found, cls, strategy):
    assert model_class(found) == cls
    decision = algorithm_e(found, {})
    assert (decision.model_class, decision.strategy) == (cls, strategy)
    assert decision.utility == max(TABLE_7_1[s][MODEL_CLASSES.index(cls)] for s in TABLE_7_1)


def test_a_strategy_that_cannot_be_carried_out_passes_to_the_next():
    overlap = DecisionRecord(E.INTERFACES_OVERLAP)
    decision = algorithm_e([interface("bore", 6, 0)], {"S2": overlap})
    assert decision.strategy == "S3" and decision.utility == 0.7
    assert decision.passed_over == (("S2", overlap),)
    # Doing nothing is always possible, so it ends the search at the latest.
    everything = dict.fromkeys(("S2", "S3", "S6", "S5"), DecisionRecord(E.NO_INTERFACE_HIDDEN))
    assert algorithm_e([interface("bore", 6, 0)], everything).strategy == "S1"


def test_an_offset_step_separates_the_features_or_says_it_cannot():
    revealed = [(0, 0, 10, 10)]
    assert offset_step(revealed, [(20, 0, 30, 10)]) == (0, 15.0, True)
    assert offset_step(revealed, [(0, -30, 10, -20)]) == (1, -10.0, False)
    assert offset_step(revealed, [(5, 5, 30, 30)]) is None


def test_a_strategy_asked_for_is_taken_when_it_can_be_carried_out():
    found = [interface("bore", 6, 0)]
    assert algorithm_e(found, {}, asked="S6").strategy == "S6"
    # S4 is never drawn (module docstring): asked for, it is passed over with its reason.
    decision = algorithm_e(found, {}, asked="S4")
    assert decision.strategy == "S2" and decision.passed_over[0][0] == "S4"
    assert decision.passed_over[0][1].code is E.REVOLVED_ON_VIEW_LINES
    with pytest.raises(ValueError, match="unknown"):
        algorithm_e(found, {}, asked="S9")
