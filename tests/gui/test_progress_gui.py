"""GUI test of the progress bar: FreeCAD's GUI under Xvfb runs ``progress_macro.py``
once, making a drawing with the toolbar command while FreeCAD's real progress indicator
is watched; each test below checks one part of the record it writes.

The screenshot, taken while the bar is on screen, and the record are kept in
``out/gui/`` (``progress.png`` and ``progress.json``; override with
``SUPERMODEL_PROGRESS_SCREENSHOT``) so a person can look at them.
"""
from __future__ import annotations

import pytest

from supermodel_wb.progress_bar import BAR_STEPS

from .gui_runner import gui_run_fixture, screenshot_of, step_of

gui_run = gui_run_fixture("progress_macro.py", "SUPERMODEL_PROGRESS_SCREENSHOT",
                          "progress.png", "progress.json")

#: Every test here reads the one FreeCAD run of ``gui_run`` (see test_gui_smoke.py).
pytestmark = pytest.mark.xdist_group("gui_progress")


def test_the_command_starts_moves_and_stops_freecads_progress_indicator(gui_run):
    step_of(gui_run, "watch the indicator")
    step_of(gui_run, "make plate")
    detail = step_of(gui_run, "run command")["detail"]
    assert detail["pages"] == 1
    assert detail["calls"][0] == ["start", "Drawing Plate", BAR_STEPS]
    assert detail["calls"][-1] == ["stop"]
    # Moved forward through most of the drawing, never past its end.
    assert BAR_STEPS // 2 < detail["next_calls"] < BAR_STEPS


def test_the_status_bar_shows_the_bar_and_names_the_stages(gui_run):
    detail = step_of(gui_run, "run command")["detail"]
    values = [value for _, value, _ in detail["bar"]]
    assert values == sorted(values) and values[-1] > BAR_STEPS // 2
    assert {maximum for _, _, maximum in detail["bar"]} == {BAR_STEPS}
    assert any(visible for visible, _, _ in detail["bar"])
    assert not detail["bar_after"]
    messages = " | ".join(detail["messages"])
    assert "Drawing Plate: drawing 3/6 > project > view_lines" in messages, messages


def test_a_screenshot_was_taken_while_the_bar_was_on_screen(gui_run):
    with screenshot_of(gui_run) as image:
        colours = image.convert("RGB").resize((200, 125)).getcolors(maxcolors=100_000)
    assert colours is not None and len(colours) > 50, "screenshot is nearly uniform"


def test_freecad_ends_by_the_macro_not_by_a_crash_or_the_watchdog(gui_run):
    assert gui_run["exit_code"] == (0 if gui_run["ok"] else 1), gui_run["log"]
