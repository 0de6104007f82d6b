"""FreeCAD's progress bar, moved by a drawing's progress (:mod:`algorithms.progress`).

The bar runs once for the whole drawing: FreeCAD shows it only when one run lasts over
two seconds, so a bar per stage would never appear. It moves with the share of the
drawing done, and the status bar names the stages under way. FreeCAD's sequencer takes
care of the rest: it lets the GUI repaint as the bar moves and keeps the user's clicks
out until it stops.
"""
from __future__ import annotations

import contextlib
from collections.abc import Iterator

import FreeCAD as App

from algorithms.progress import NO_PROGRESS, OpenStages, Progress

__all__ = ["freecad_progress_indicator", "ProgressBar", "progress_bar", "BAR_STEPS"]

#: The bar's steps: the share of the drawing done, in thousandths.
BAR_STEPS = 1000


def freecad_progress_indicator():
    """A new progress indicator of this FreeCAD (0.20's ``FreeCAD.Base.ProgressIndicator``,
    with ``start(text, steps)``, ``next()`` and ``stop()``), or None where it has none of
    that kind. Its methods are only seen on an instance."""
    make = getattr(getattr(App, "Base", None), "ProgressIndicator", None)
    indicator = make() if make is not None else None
    if indicator is None or not all(hasattr(indicator, m) for m in ("start", "next", "stop")):
        return None
    return indicator


def _show_status(text: str) -> None:
    if App.GuiUp:
        import FreeCADGui as Gui

        Gui.getMainWindow().statusBar().showMessage(text)


class ProgressBar:
    """A :class:`algorithms.progress.Progress` that moves ``indicator`` (started) with the
    share done, never back (a stage run again at another scale starts again at 0), and
    shows ``title`` and the stages under way in the status bar."""

    def __init__(self, title: str, indicator) -> None:
        self._title = title
        self._indicator = indicator
        self._stages = OpenStages()
        self._shown = 0
        indicator.start(title, BAR_STEPS)

    def step(self, stage: str, done: int, total: int) -> None:
        self._stages.step(stage, done, total)
        reached = int(self._stages.fraction() * BAR_STEPS)
        for _ in range(reached - self._shown):
            self._indicator.next()
        self._shown = max(self._shown, reached)
        if done < total:
            _show_status(f"{self._title}: {self._stages.line()}")

    def stop(self) -> None:
        """Stop the bar (FreeCAD's sequencer clears the status bar)."""
        self._indicator.stop()


@contextlib.contextmanager
def progress_bar(title: str) -> Iterator[Progress]:
    """A :class:`ProgressBar` titled ``title``, stopped on leaving; where FreeCAD has no
    progress indicator, nobody listens."""
    indicator = freecad_progress_indicator()
    if indicator is None:
        yield NO_PROGRESS
        return
    bar = ProgressBar(title, indicator)
    try:
        yield bar
    finally:
        bar.stop()
