"""Hillyard's rigidity matrix and W (thesis 4.4): chain and baseline schemes, loops and
gaps, and the thesis's own matrix and closed forms."""
from __future__ import annotations

import numpy as np
import pytest

from algorithms.decisions.hillyard import (
    MEAN_POINT,
    analyse_scheme,
    baseline_scheme,
    chain_scheme,
    rigidity_matrix,
)


@pytest.mark.parametrize("count", [2, 3, 4, 7])
def test_a_chain_accumulates_to_n_minus_one_tolerances_at_its_last_node(count):
    analysis = analyse_scheme(count, chain_scheme(count), tolerances=0.1)
    assert analysis.rigid
    assert analysis.worst_case == pytest.approx((count - 1) * 0.1)
    assert analysis.worst_node == count - 1
    assert np.allclose(analysis.displacements, 0.1 * np.arange(count))


@pytest.mark.parametrize("count", [2, 3, 4, 7])
def test_a_baseline_keeps_every_node_within_one_tolerance(count):
    analysis = analyse_scheme(count, baseline_scheme(count), tolerances=0.1)
    assert analysis.rigid
    assert analysis.worst_case == pytest.approx(0.1)
    assert analysis.displacements[0] == 0.0


def test_a_chain_from_a_middle_datum_runs_both_ways():
    assert chain_scheme(5, start=2) == ((2, 3), (3, 4), (2, 1), (1, 0))
    assert analyse_scheme(5, chain_scheme(5, 2), datum=2).worst_case == pytest.approx(2.0)


def test_tolerances_may_differ_per_strut():
    analysis = analyse_scheme(3, chain_scheme(3), tolerances=[0.1, 0.3])
    assert analysis.worst_case == pytest.approx(0.4)


def test_a_closed_loop_is_redundant():
    analysis = analyse_scheme(3, [(0, 1), (1, 2), (0, 2)])
    assert analysis.redundant == ((0, 2),)
    assert analysis.complete and not analysis.rigid
    assert analysis.worst_case is None and analysis.inverse is None


def test_a_missing_strut_leaves_its_nodes_free():
    analysis = analyse_scheme(4, [(0, 1), (2, 3)])
    assert analysis.free_nodes == (2, 3)
    assert not analysis.complete and analysis.worst_case is None


def test_the_thesis_matrix_of_fig_4_14_is_singular():
    # 4.4's R for four Nodes: the mean row, then struts a-b, b-c, a-c: abc is over-
    # constrained (the loop) and cd under-constrained (d is joined to nothing).
    expected = np.array([[0.25, 0.25, 0.25, 0.25], [1, -1, 0, 0], [0, 1, -1, 0], [1, 0, -1, 0]])
    struts = [(0, 1), (1, 2), (0, 2)]
    assert np.allclose(rigidity_matrix(4, struts, MEAN_POINT), expected)
    assert np.linalg.matrix_rank(expected) == 3
    analysis = analyse_scheme(4, struts, MEAN_POINT)
    assert analysis.redundant == ((0, 2),) and not analysis.complete


@pytest.mark.parametrize("count", [2, 3, 4, 5])
def test_the_thesis_closed_forms_against_the_derivation(count):
    # W_datum = T holds with a Node as datum; W_size = 0.5 (n + 1 - 2/n) T holds with
    # neither fixing but n = 2 (see the module docstring): we record the disagreement.
    thesis_size = 0.5 * (count + 1 - 2 / count)
    node_chain = analyse_scheme(count, chain_scheme(count)).worst_case
    mean_chain = analyse_scheme(count, chain_scheme(count), MEAN_POINT).worst_case
    mean_datum = analyse_scheme(count, baseline_scheme(count), MEAN_POINT).worst_case
    assert analyse_scheme(count, baseline_scheme(count)).worst_case == pytest.approx(1.0)
    assert node_chain == pytest.approx(count - 1)
    assert mean_chain == pytest.approx((count - 1) / 2)
    assert mean_datum == pytest.approx((2 * count - 3) / count)
    assert thesis_size == pytest.approx(mean_chain + (count - 1) / count)
    assert (thesis_size == pytest.approx(node_chain)) == (count == 2)
