"""Decision theory of thesis chapter 5 and eqs. 6.1-6.8 (algorithms.decisions.odds).

The expected numbers are the thesis's own worked examples, typed from the text; where the
text and its arithmetic disagree the arithmetic is asserted and the text quoted.
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from algorithms.decisions.odds import (
    Choice,
    bayes_update,
    clear_surface_odds,
    complexity_table,
    expected_utility,
    maximax,
    maximin,
    minimax_regret,
    partial_averages,
    poisson_complexity,
    ranked_expected_range,
    regret_matrix,
    utilities,
)

EXTERIOR, SECTIONAL = 0, 1
#: 5.3: rows exterior and sectional view, columns simple and complex model.
VIEW_UTILITIES = [[1, 1 / 3], [0, 2 / 3]]

#: Table 5.3: rows exterior and single-plane sectional view, classes by decreasing probability.
RANKED_UTILITIES = [[0.7, 1.0, 0.2, 0.1], [0.9, 0.0, 0.8, 0.5]]

#: Table 5.2 as printed: total surfaces and probability.
TABLE_5_2 = """
3 0.000000002   4 0.000000041   5 0.000000412   6 0.00000275   7 0.0000137   8 0.000055
9 0.000183   10 0.000523   11 0.00131   12 0.00291   13 0.00582   14 0.0106   15 0.0176
16 0.0271   17 0.0387   18 0.0516   19 0.0646   20 0.0760   21 0.0844   22 0.0888   23 0.0888
24 0.0846   25 0.0769   26 0.0669   27 0.0557   28 0.0449   29 0.0343   30 0.0254   31 0.0181
32 0.0125   33 0.0083   34 0.0054   35 0.0034   36 0.0020   37 0.0012   38 0.00068
39 0.00038   40 0.00021
"""
#: Rows where the printed value is not e^-20 20^k / k! rounded to the printed digits.
TABLE_5_2_MISPRINTS = {
    28: "0.0446",   # k = 25 gives 0.044588; printed "0.0449"
    38: "0.00069",  # k = 35 gives 0.00068537, truncated rather than rounded; printed "0.00068"
}


def printed_table_5_2() -> dict[int, str]:
    cells = TABLE_5_2.split()
    return {int(n): p for n, p in zip(cells[::2], cells[1::2])}


# -- utilities (5.3) -----------------------------------------------------------------------


def test_equal_intervals_give_the_view_utilities_of_5_3():
    # "the decision maker accepts an equal interval between utilities": payoffs 3 > 2 > 1 > 0.
    np.testing.assert_allclose(utilities([[3, 1], [0, 2]]), VIEW_UTILITIES)


def test_utilities_of_a_cost_run_from_the_worst_to_the_best():
    minutes = [[10, 40], [20, 30]]
    np.testing.assert_allclose(utilities(minutes, worst=40, best=10), [[1, 0], [2 / 3, 1 / 3]])


@pytest.mark.parametrize("payoffs, worst, best", [([[5, 5], [5, 5]], None, None),
                                                  ([[1, 2]], 3, 3)])
def test_utilities_reject_equal_worst_and_best(payoffs, worst, best):
    with pytest.raises(ValueError, match="no utility scale"):
        utilities(payoffs, worst, best)


@pytest.mark.parametrize("payoffs", [[1, 2], [[]], [[1, math.nan]]])
def test_utilities_reject_what_is_not_a_payoff_matrix(payoffs):
    with pytest.raises(ValueError):
        utilities(payoffs)


# -- decisions under uncertainty (5.3) -------------------------------------------------------


def test_maximin_draws_an_exterior_view():
    choice = maximin(VIEW_UTILITIES)
    assert (choice.strategy, choice.runner_up, choice.criterion) == (EXTERIOR, SECTIONAL, "maximin")
    assert choice.scores == pytest.approx((1 / 3, 0))


def test_maximax_follows_the_numbers_not_the_text():
    # 5.3: "he would probably decide to draw a sectional view because the utility of
    # (sectional, complex) is greater than that of (exterior, simple)". It is not: 2/3 < 1,
    # so MAXIMAX draws the exterior view.
    choice = maximax(VIEW_UTILITIES)
    assert (choice.strategy, choice.runner_up) == (EXTERIOR, SECTIONAL)
    assert choice.scores == pytest.approx((1, 2 / 3))


def test_minimax_regret_draws_an_exterior_view():
    np.testing.assert_allclose(regret_matrix(VIEW_UTILITIES), [[0, 1 / 3], [1, 0]])
    choice = minimax_regret(VIEW_UTILITIES)
    assert (choice.strategy, choice.runner_up, choice.criterion) == \
        (EXTERIOR, SECTIONAL, "minimax regret")
    assert choice.scores == pytest.approx((1 / 3, 1))
    assert choice.irrelevant_alternatives == () and choice.superseded is None


def test_an_irrelevant_alternative_hands_the_choice_to_maximin():
    a_over_b = utilities([[5, 10], [7, 4]], worst=0, best=12)
    assert minimax_regret(a_over_b).strategy == 0
    # C raises the best utility of the first class, so A's regret there (7) outgrows B's
    # largest (6): minimax regret would now prefer B to A although C is not chosen. A is
    # irrelevant too: without it the best of the second class falls to 4 and C beats B.
    with_c = utilities([[5, 10], [7, 4], [12, 0]])
    choice = minimax_regret(with_c)
    assert minimax_regret(with_c[1:]).strategy == 1
    assert choice.irrelevant_alternatives == (0, 2)
    assert (choice.superseded.strategy, choice.superseded.criterion) == (1, "minimax regret")
    assert choice.superseded.scores == pytest.approx((7 / 12, 6 / 12, 10 / 12))
    assert choice == Choice(0, 1, "maximin", (5 / 12, 4 / 12, 0.0), (0, 2),
                            choice.superseded)


def test_ties_go_to_the_lowest_row():
    tied = [[0, 1 / 3, 1], [1, 2 / 3, 1], [1, 1 / 3, 0]]
    assert (maximax(tied).strategy, maximax(tied).runner_up) == (0, 1)
    # The greatest regrets, 1 - 2/3 and 2/3 - 1/3, differ in the last bit; they still tie.
    assert minimax_regret([[2 / 3, 2 / 3], [1, 1 / 3]]).strategy == 0


def test_a_single_strategy_has_no_runner_up():
    assert minimax_regret([[0.2, 0.4]]) == Choice(0, None, "minimax regret", (0.0,))


# -- decisions under risk (5.3, eqs. 5.1-5.4) ------------------------------------------------


def test_expected_utilities_of_the_views_are_0_8_and_0_2():
    np.testing.assert_allclose(expected_utility(VIEW_UTILITIES, [0.7, 0.3]), [0.8, 0.2])


@pytest.mark.parametrize("probabilities", [[0.7, 0.4], [0.7], [1.2, -0.2], [math.nan, 1]])
def test_expected_utility_rejects_what_is_not_a_distribution(probabilities):
    with pytest.raises(ValueError):
        expected_utility(VIEW_UTILITIES, probabilities)


def test_one_visible_surface_makes_a_simple_model_twice_as_likely():
    posterior = bayes_update([0.5, 0.5], [2 / 3, 1 / 3])
    np.testing.assert_allclose(posterior, [2 / 3, 1 / 3])
    # A second visible surface multiplies in again (the multiplication law): 4 to 1.
    np.testing.assert_allclose(bayes_update(posterior, [2 / 3, 1 / 3]), [0.8, 0.2])


@pytest.mark.parametrize("prior, likelihoods, message", [
    ([0.5, 0.5], [0, 0], "impossible"),
    ([0.5, 0.5], [0.5], "likelihoods"),
    ([0.5, 0.5], [1.5, 0.5], "likelihoods"),
    ([0.5, 0.6], [0.5, 0.5], "sum to 1"),
])
def test_bayes_update_rejects_bad_input(prior, likelihoods, message):
    with pytest.raises(ValueError, match=message):
        bayes_update(prior, likelihoods)


# -- ranked probabilities (5.3.2-5.3.7, Tables 5.3 and 5.4) ----------------------------------


def test_partial_averages_of_table_5_4():
    exterior, sectional = (partial_averages(row) for row in RANKED_UTILITIES)
    assert [round(a, 2) for a in exterior] == [0.70, 0.85, 0.63, 0.50]
    assert [round(a, 2) for a in sectional] == [0.90, 0.45, 0.57, 0.55]


def test_ranked_probabilities_make_maximax_draw_the_section():
    (exterior_min, exterior_max), (sectional_min, sectional_max) = \
        ranked_expected_range(RANKED_UTILITIES)
    assert (exterior_max, exterior_min) == pytest.approx((0.85, 0.50))
    assert (sectional_max, sectional_min) == pytest.approx((0.90, 0.45))
    # "If there were no information about the probabilities ... the maximax criterion would
    # indicate the drawing of an exterior view ... it is now indicated by the maximax criterion."
    assert maximax(RANKED_UTILITIES).strategy == EXTERIOR
    assert sectional_max > exterior_max


def test_ranked_range_bounds_every_ranked_distribution():
    # The linear programme of 5.3.5-5.3.7 solved by sampling, independently of its solution.
    rng = np.random.default_rng(5)
    ranked = -np.sort(-rng.dirichlet(np.ones(4), size=2000), axis=1)
    first_j = [np.r_[np.full(j, 1 / j), np.zeros(4 - j)] for j in range(1, 5)]
    for row, (low, high) in zip(RANKED_UTILITIES, ranked_expected_range(RANKED_UTILITIES)):
        sampled = ranked @ row
        assert low - 1e-12 <= sampled.min() and sampled.max() <= high + 1e-12
        attained = [p @ row for p in first_j]
        assert min(attained) == pytest.approx(low) and max(attained) == pytest.approx(high)


@pytest.mark.parametrize("values", [[], [[0.1, 0.2]]])
def test_partial_averages_want_one_strategy(values):
    with pytest.raises(ValueError):
        partial_averages(values)


# -- the prior on complexity (Table 5.2) -----------------------------------------------------


def test_table_5_2_to_its_printed_precision():
    for surfaces, printed in printed_table_5_2().items():
        expected = TABLE_5_2_MISPRINTS.get(surfaces, printed)
        digits = len(expected.split(".")[1])
        assert round(poisson_complexity(surfaces), digits) == float(expected), surfaces


def test_models_worth_designing_for_have_11_to_37_surfaces():
    table = dict(complexity_table())
    assert list(table) == list(range(3, 41))
    peak = max(table.values())
    assert table[22] == pytest.approx(table[23]) == pytest.approx(peak)
    likely = [n for n, p in table.items() if p > peak / 100]
    assert (likely[0], likely[-1]) == (11, 37)
    assert likely == list(range(11, 38))


def test_complexity_is_counted_above_the_base_model():
    assert poisson_complexity(2) == 0.0
    assert poisson_complexity(23) == poisson_complexity(20, base_surfaces=0)
    assert sum(p for _, p in complexity_table(range(3, 200))) == pytest.approx(1.0)
    assert poisson_complexity(5, mean_complexity=1, base_surfaces=3) == pytest.approx(
        math.exp(-1) / 2)


def test_poisson_complexity_rejects_bad_input():
    with pytest.raises(ValueError, match="positive"):
        poisson_complexity(10, mean_complexity=0)
    with pytest.raises(TypeError):
        poisson_complexity(10.5)


# -- clear surfaces (eqs. 6.1-6.8) -------------------------------------------------------------


def test_four_towards_and_two_away_give_odds_42_22_then_26_6():
    odds = clear_surface_odds(4, 2)
    assert (odds["C"], odds["Q"], odds["m"]) == (64, 42, 26)
    assert odds["prior_odds_fraction"] == (42, 22)
    assert odds["posterior_odds_fraction"] == (26, 6)
    assert odds["prior_odds"] == pytest.approx(42 / 22)
    assert odds["posterior_odds"] == pytest.approx(26 / 6)


@pytest.mark.parametrize("towards, away", itertools.product(range(1, 5), range(0, 4)))
def test_closed_forms_count_the_combinations(towards, away):
    # Enumerate every clear/unclear combination; surface 0 is the one sampled along X.
    favouring = favouring_with_one_clear = against_with_one_clear = 0
    for clear in itertools.product((False, True), repeat=towards + away):
        more_along_x = sum(clear[:towards]) > sum(clear[towards:])
        favouring += more_along_x
        favouring_with_one_clear += more_along_x and clear[0]
        against_with_one_clear += not more_along_x and clear[0]
    odds = clear_surface_odds(towards, away)
    assert odds["C"] == 2 ** (towards + away)
    assert (odds["Q"], odds["m"]) == (favouring, favouring_with_one_clear)
    assert odds["prior_odds_fraction"] == (favouring, 2 ** (towards + away) - favouring)
    assert odds["posterior_odds_fraction"] == (favouring_with_one_clear, against_with_one_clear)


def test_nothing_facing_away_gives_infinite_posterior_odds():
    odds = clear_surface_odds(3, 0)
    assert odds["posterior_odds"] == math.inf
    assert odds["prior_odds"] == 7.0  # only "all unclear" is against


@pytest.mark.parametrize("towards, away, error", [(0, 2, ValueError), (3, -1, ValueError),
                                                  (2.5, 1, TypeError)])
def test_clear_surface_odds_reject_bad_counts(towards, away, error):
    with pytest.raises(error):
        clear_surface_odds(towards, away)
