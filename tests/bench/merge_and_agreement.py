"""Time the merge of superposed lines (8.3.1) and the agreement measure on many curves.

Run: ``./supermodel run tests/bench/merge_and_agreement.py``. The workloads are the unit
tests' (tests/unit/test_clarification.py, tests/unit/test_agreement.py), which check the
results; this prints how long they take, best of three.
"""
from __future__ import annotations

import time

from algorithms.drawing.primitives import LineKind
from algorithms.hidden_lines.agreement import agreement
from algorithms.hidden_lines.clarification import merge_superposed
from tests.unit.test_agreement import circles_and_their_polylines
from tests.unit.test_clarification import thousands_of_curves


def best_of_three(action) -> float:
    times = []
    for _ in range(3):
        started = time.perf_counter()
        action()
        times.append(time.perf_counter() - started)
    return min(times)


def main() -> None:
    curves = thousands_of_curves()
    seconds = best_of_three(lambda: merge_superposed(curves, 0.1))
    print(f"merge_superposed, {len(curves)} curves: {seconds:.2f} s")
    ours, theirs = circles_and_their_polylines()
    seconds = best_of_three(lambda: agreement(ours, theirs, LineKind.VISIBLE))
    print(f"agreement, {len(ours)} circles against {len(theirs)} polylines: {seconds:.2f} s")


if __name__ == "__main__":
    main()
