"""How far a drawing has got: a side channel beside the pipeline's immutable stages.

A stage reports ``step(stage, done, total)``: ``done`` of its ``total`` steps are finished,
0 as it starts and ``total`` once it has ended. Stages nest: the drawing's own stages are
the steps of ``"drawing"``, and a stage that works view by view reports its views inside
the drawing stage it runs in. What listens (a terminal line, FreeCAD's progress bar, the
stage timings) only observes: no decision depends on it.
"""
from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Protocol, TypeVar

__all__ = ["Progress", "NO_PROGRESS", "ProgressCallback", "counted", "one_step", "StageTimes",
           "OpenStages"]

Item = TypeVar("Item")


class Progress(Protocol):
    """What listens to a drawing's progress."""

    def step(self, stage: str, done: int, total: int) -> None:
        """``done`` of ``stage``'s ``total`` steps are finished (0: it starts; ``total``:
        it has ended)."""


class _NoProgress:
    def step(self, stage: str, done: int, total: int) -> None:
        """Nobody listens."""


#: The default: progress reported to nobody.
NO_PROGRESS: Progress = _NoProgress()


@dataclass(frozen=True)
class ProgressCallback:
    """A plain function ``report(stage, done, total)`` as a :class:`Progress`."""

    report: Callable[[str, int, int], object]

    def step(self, stage: str, done: int, total: int) -> None:
        self.report(stage, done, total)


def counted(progress: Progress, stage: str, items: Iterable[Item]) -> Iterator[Item]:
    """``items`` one by one, reporting ``stage`` as started before the first and one step
    further after each (nothing when there are none)."""
    items = list(items)
    if not items:
        return
    progress.step(stage, 0, len(items))
    for done, item in enumerate(items, 1):
        yield item
        progress.step(stage, done, len(items))


@contextmanager
def one_step(progress: Progress, stage: str) -> Iterator[None]:
    """Report ``stage``, a stage of one step, as started on entry and ended on exit."""
    progress.step(stage, 0, 1)
    yield
    progress.step(stage, 1, 1)


class StageTimes:
    """A :class:`Progress` that passes every step on to ``then`` and adds up the seconds
    each stage was under way, from its start to its end (a stage run at several tried
    scales counts all its runs)."""

    def __init__(self, then: Progress = NO_PROGRESS) -> None:
        self.seconds: dict[str, float] = {}
        self._then = then
        self._started: dict[str, float] = {}

    def step(self, stage: str, done: int, total: int) -> None:
        now = time.perf_counter()
        if done == 0:
            self._started[stage] = now
        if done == total and stage in self._started:
            self.seconds[stage] = self.seconds.get(stage, 0.0) + now - self._started.pop(stage)
        self._then.step(stage, done, total)


class OpenStages:
    """A :class:`Progress` that knows the stages under way, outermost first, as (stage,
    done, total): what a progress line shows and how much of the whole is done."""

    def __init__(self) -> None:
        self.open: list[tuple[str, int, int]] = []

    def step(self, stage: str, done: int, total: int) -> None:
        names = [name for name, _, _ in self.open]
        if stage in names:
            del self.open[names.index(stage):]
        if done < total:
            self.open.append((stage, done, total))

    def line(self) -> str:
        """The stages under way, e.g. ``drawing 5/6 > layout > placement 2/4`` (a stage of
        one step without a count)."""
        return " > ".join(stage if total == 1 else f"{stage} {done}/{total}"
                          for stage, done, total in self.open)

    def fraction(self) -> float:
        """How much of the outermost stage is done, counting each open inner stage as
        its share of the step it runs in (0 when nothing is under way)."""
        share = 0.0
        for _, done, total in reversed(self.open):
            share = (done + share) / total
        return share
