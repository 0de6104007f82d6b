"""Decision theory for choosing what to draw (thesis chapter 5, with eqs. 6.1-6.8).

The thesis casts each drawing decision as a game against nature (5.2, 5.3): the rows of a
utility matrix are the strategies S_i (what to draw), its columns the classes of model M_j
(what the object probably is), as in Table 5.1. What is known of the classes' probabilities
picks the rule:

- nothing (decision making under uncertainty): MAXIMIN, MAXIMAX or MINIMAX REGRET, the last
  checked for the independence of irrelevant alternatives (Colman);
- the probabilities (under risk): expected utility (eq. 5.1), revised by Bayes' theorem when
  information is bought by processing the model (eqs. 5.1-5.4);
- only their ranking (incomplete knowledge): the extreme expected utilities are the smallest
  and largest partial averages (5.3.2-5.3.7, Table 5.4).

The prior on model complexity is Poisson (Table 5.2), and the odds that a viewing direction
shows more clear surfaces than its opposite come from counting combinations (6.4, eqs.
6.1-6.8). Every rule returns what it compared as well as what it chose.
"""
from __future__ import annotations

import dataclasses
import math
import operator
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Choice", "bayes_update", "clear_surface_odds", "complexity_table", "expected_utility",
    "maximax", "maximin", "minimax_regret", "partial_averages", "poisson_complexity",
    "ranked_expected_range", "regret_matrix", "utilities",
]

#: Scores closer than this are tied (1 - 2/3 and 1/3 differ in the last bit).
TIE_TOLERANCE = 1e-9
#: How far probabilities may sum from 1: they are often typed as rounded decimals.
PROBABILITY_TOLERANCE = 1e-9


@dataclass(frozen=True)
class Choice:
    """A strategy (row) chosen from a utility matrix, with the evidence.

    ``scores`` holds per strategy the number the criterion compared: the smallest utility for
    MAXIMIN, the largest for MAXIMAX, the largest regret for MINIMAX REGRET (where the least
    wins). Ties go to the lowest row index, for the winner and the runner-up alike.
    ``irrelevant_alternatives`` lists the strategies whose removal changed the MINIMAX REGRET
    winner; when there are any the choice is MAXIMIN's, and ``superseded`` holds the rejected
    MINIMAX REGRET choice.
    """

    strategy: int
    runner_up: int | None
    criterion: str
    scores: tuple[float, ...]
    irrelevant_alternatives: tuple[int, ...] = ()
    superseded: Choice | None = None


def _matrix(values) -> np.ndarray:
    """``values`` as a finite float matrix of strategies (rows) by classes of model."""
    matrix = np.asarray(values, dtype=float)
    if matrix.ndim != 2 or 0 in matrix.shape:
        raise ValueError(f"expected strategies as rows and classes of model as columns, "
                         f"got an array of shape {matrix.shape}")
    if not np.isfinite(matrix).all():
        raise ValueError("payoffs and utilities must be finite")
    return matrix


def _best(scores: np.ndarray, candidates: list[int]) -> int:
    """The lowest-indexed candidate whose score ties with the highest."""
    top = max(scores[i] for i in candidates)
    return next(i for i in candidates if scores[i] >= top - TIE_TOLERANCE)


def _choose(scores: np.ndarray, criterion: str, least_wins: bool = False) -> Choice:
    """The winner and runner-up by ``scores``, ties to the lowest row index."""
    ranking = -scores if least_wins else scores
    rows = list(range(len(scores)))
    winner = _best(ranking, rows)
    others = [row for row in rows if row != winner]
    runner_up = _best(ranking, others) if others else None
    return Choice(winner, runner_up, criterion, tuple(float(s) for s in scores))


def utilities(payoffs, worst: float | None = None, best: float | None = None) -> np.ndarray:
    """Utilities U(X_ij) = (X_ij - X0)/(X1 - X0) of a payoff matrix (5.3).

    X0 (``worst``) is the least desirable consequence and X1 (``best``) the most desirable, so
    the least desirable has utility 0 and the most desirable 1: an interval scale. They default
    to the matrix's minimum and maximum, larger payoffs being better; for a cost such as drawing
    time pass the largest as ``worst`` and the smallest as ``best``.
    """
    matrix = _matrix(payoffs)
    x0 = float(matrix.min() if worst is None else worst)
    x1 = float(matrix.max() if best is None else best)
    if x1 == x0:
        raise ValueError(f"the worst and best consequences are both {x0}: no utility scale")
    return (matrix - x0) / (x1 - x0)


def maximin(U) -> Choice:
    """MAXIMIN (5.3), the cautious rule: the strategy whose smallest utility is largest."""
    return _choose(_matrix(U).min(axis=1), "maximin")


def maximax(U) -> Choice:
    """MAXIMAX (5.3): the strategy whose largest utility is the largest."""
    return _choose(_matrix(U).max(axis=1), "maximax")


def regret_matrix(U) -> np.ndarray:
    """Savage's regrets (5.3): how far each utility falls short of the best for its class."""
    matrix = _matrix(U)
    return matrix.max(axis=0) - matrix


def _least_greatest_regret(matrix: np.ndarray) -> Choice:
    """MINIMAX REGRET without the irrelevant-alternatives check."""
    return _choose(regret_matrix(matrix).max(axis=1), "minimax regret", least_wins=True)


def minimax_regret(U) -> Choice:
    """MINIMAX REGRET (Savage, 5.3), checked for the independence of irrelevant alternatives.

    A new strategy can raise the best utility of a class and so switch the choice between two
    old ones (Colman). The thesis uses the rule only "provided a check is made on irrelevant
    alternatives": the choice is recomputed with each other strategy removed, and if a removal
    changes the winner among those left, MAXIMIN decides instead, since it judges each strategy
    by its own utilities alone and no alternative can sway it. The strategies whose removal
    mattered and the rejected choice are kept in the returned :class:`Choice`.
    """
    matrix = _matrix(U)
    choice = _least_greatest_regret(matrix)
    rows = range(len(matrix))

    def winner_without(removed: int) -> int:
        kept = [row for row in rows if row != removed]
        return kept[_least_greatest_regret(matrix[kept]).strategy]

    violations = tuple(row for row in rows
                       if row != choice.strategy and winner_without(row) != choice.strategy)
    if not violations:
        return choice
    return dataclasses.replace(maximin(matrix), irrelevant_alternatives=violations,
                               superseded=choice)


def _distribution(values, size: int, what: str) -> np.ndarray:
    """``values`` as ``size`` non-negative probabilities summing to 1."""
    probabilities = np.asarray(values, dtype=float)
    if probabilities.shape != (size,):
        raise ValueError(f"expected {size} {what}, one per class of model, "
                         f"got shape {probabilities.shape}")
    if not np.isfinite(probabilities).all() or (probabilities < 0).any():
        raise ValueError(f"{what} must be finite and non-negative, got {probabilities}")
    if abs(probabilities.sum() - 1.0) > PROBABILITY_TOLERANCE:
        raise ValueError(f"{what} must sum to 1, got {probabilities.sum()}")
    return probabilities


def expected_utility(U, probabilities) -> np.ndarray:
    """Each strategy's utility U(S_i) = sum_j P_j U(X_ij) (von Neumann-Morgenstern, eq. 5.1)."""
    matrix = _matrix(U)
    return matrix @ _distribution(probabilities, matrix.shape[1], "probabilities")


def bayes_update(prior, likelihoods) -> np.ndarray:
    """Posterior p(M_j | I and K) of each class after information I (Bayes, eqs. 5.1-5.4).

    The posterior is proportional to the prior p(M_j | K) times the likelihood
    p(I | M_j and K) (eq. 5.1 of 5.3, 5.2, 5.3), normalised to sum to 1 (5.4). Successive
    independent pieces of information are successive updates (the multiplication law).
    """
    before = np.asarray(prior, dtype=float)
    before = _distribution(before, before.size, "prior probabilities")
    likelihood = np.asarray(likelihoods, dtype=float)
    if likelihood.shape != before.shape or not ((likelihood >= 0) & (likelihood <= 1)).all():
        raise ValueError(f"expected {before.size} likelihoods between 0 and 1, got {likelihood}")
    joint = before * likelihood
    if joint.sum() == 0:
        raise ValueError("the information is impossible under every class of model")
    return joint / joint.sum()


def partial_averages(utilities) -> list[float]:
    """Partial averages (1/j) sum_{k<=j} U(X_k) of one strategy's utilities (Table 5.4).

    The classes must come in decreasing order of probability. Maximising or minimising the
    expected utility over such ranked probabilities is a linear programme (5.3.2-5.3.7) whose
    optimum has a single non-zero Q_j, equal to 1/j: its extremes are among these averages.
    """
    values = np.asarray(utilities, dtype=float)
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"expected one strategy's utilities, got shape {values.shape}")
    return [float(a) for a in np.cumsum(values) / np.arange(1, values.size + 1)]


def ranked_expected_range(U) -> list[tuple[float, float]]:
    """Per strategy, the (minimum, maximum) expected utility when the classes' probabilities
    are only ranked, columns in decreasing order of probability (5.3.5-5.3.7, Table 5.4)."""
    return [(min(a), max(a)) for a in map(partial_averages, _matrix(U))]


def poisson_complexity(total_surfaces: int, mean_complexity: float = 20.0,
                       base_surfaces: int = 3) -> float:
    """Prior probability that a model has ``total_surfaces`` surfaces (5.3, Table 5.2).

    Complexity k is the number of surfaces above the "base" model (one conical and two flat
    circular surfaces), Poisson with mean 20, i.e. 23 surfaces in all: e^-mean mean^k / k!.
    A model below the base cannot be built, so its probability is 0.
    """
    complexity = operator.index(total_surfaces) - operator.index(base_surfaces)
    if not mean_complexity > 0:
        raise ValueError(f"the mean complexity must be positive, got {mean_complexity}")
    if complexity < 0:
        return 0.0
    # In logs: mean^k and k! overflow a float long before their ratio underflows.
    return math.exp(complexity * math.log(mean_complexity) - mean_complexity
                    - math.lgamma(complexity + 1))


def complexity_table(total_surfaces: Iterable[int] = range(3, 41), mean_complexity: float = 20.0,
                     base_surfaces: int = 3) -> list[tuple[int, float]]:
    """(surfaces, probability) rows of Table 5.2, by :func:`poisson_complexity`."""
    return [(n, poisson_complexity(n, mean_complexity, base_surfaces)) for n in total_surfaces]


def _surface_count(value: int, name: str, minimum: int) -> int:
    count = operator.index(value)
    if count < minimum:
        raise ValueError(f"{name} counts surfaces and must be at least {minimum}, got {count}")
    return count


def _odds(favouring: int, against: int) -> float:
    return favouring / against if against else math.inf


def clear_surface_odds(n_towards: int, n_away: int) -> dict[str, int | float | tuple[int, int]]:
    """Odds that viewing along X shows more clear surfaces than along X' (6.4, eqs. 6.1-6.8).

    Each of the N normal surfaces facing X and N' facing X' may be clear or unclear, the
    C = 2^(N+N') combinations (6.1) being equally likely. Q of them (6.2) show more clear
    surfaces along X (class M1): prior odds Q/(C-Q) (6.3, 6.4). m of those (6.5) have one
    particular surface facing X clear; as exactly half of all combinations have it clear,
    finding it clear gives odds m/(2^(N+N'-1) - m) (6.6-6.8).

    Counts are exact integers. The odds are floats (``math.inf`` when no combination is
    against M1) and also (numerator, denominator) pairs unreduced, as the thesis prints them
    (42/22, 26/6), under ``prior_odds_fraction`` and ``posterior_odds_fraction``.
    """
    towards = _surface_count(n_towards, "n_towards", 1)
    away = _surface_count(n_away, "n_away", 0)
    total = 2 ** (towards + away)
    # With i clear along X, the combinations along X' that show fewer: j <= min(i-1, N').
    fewer_away = {i: sum(math.comb(away, j) for j in range(min(i - 1, away) + 1))
                  for i in range(1, towards + 1)}
    favouring = sum(math.comb(towards, i) * fewer_away[i] for i in fewer_away)
    favouring_with_one_clear = sum(math.comb(towards - 1, i - 1) * fewer_away[i]
                                   for i in fewer_away)
    against_with_one_clear = total // 2 - favouring_with_one_clear
    return {
        "C": total,
        "Q": favouring,
        "m": favouring_with_one_clear,
        "prior_odds": _odds(favouring, total - favouring),
        "posterior_odds": _odds(favouring_with_one_clear, against_with_one_clear),
        "prior_odds_fraction": (favouring, total - favouring),
        "posterior_odds_fraction": (favouring_with_one_clear, against_with_one_clear),
    }
