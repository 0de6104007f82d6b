"""GUI smoke test: FreeCAD's GUI under Xvfb runs ``gui_smoke_macro.py`` once; each test
below checks one part of the record it writes.

The screenshot and the record are kept in ``out/gui/`` (override with
``SUPERMODEL_GUI_SCREENSHOT``) so a person can look at them.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from .gui_runner import gui_run_fixture, screenshot_of, step_of

gui_run = gui_run_fixture("gui_smoke_macro.py", "SUPERMODEL_GUI_SCREENSHOT",
                          "screenshot.png", "result.json")

#: Every test here reads the one FreeCAD run of ``gui_run``: with parallel workers
#: (pytest-xdist, --dist loadgroup) they all go to one worker, so FreeCAD runs once.
pytestmark = pytest.mark.xdist_group("gui_smoke")


def test_workbench_activates_with_toolbar(gui_run):
    detail = step_of(gui_run, "activate workbench")["detail"]
    assert Path(detail["icon"]).is_file(), detail


def test_command_makes_a_page_with_views(gui_run):
    step_of(gui_run, "open example")
    step_of(gui_run, "select solid")
    pages = step_of(gui_run, "run command")["detail"]
    assert any(pages.values()), pages


def test_the_decision_panel_says_why_the_front_view_is_a_section(gui_run):
    detail = step_of(gui_run, "decision panel")["detail"]
    assert {"Algorithm D (on-line)", "Algorithm E", "hatching"} <= set(detail["front_children"])


def test_undo_removes_the_drawing_and_redo_restores_it(gui_run):
    step_of(gui_run, "undo")
    step_of(gui_run, "redo")


def test_an_edited_option_redraws_the_open_page_in_one_undo_step(gui_run):
    detail = step_of(gui_run, "redraw")["detail"]
    assert detail["template"].endswith("_third.svg"), detail
    step_of(gui_run, "undo redraw")


def test_screenshot_is_a_real_picture(gui_run):
    with screenshot_of(gui_run) as image:
        colours = image.convert("RGB").resize((200, 125)).getcolors(maxcolors=100_000)
    assert colours is not None and len(colours) > 50, "screenshot is nearly uniform"


def test_freecad_ends_by_the_macro_not_by_a_crash_or_the_watchdog(gui_run):
    expected = 0 if gui_run["ok"] else 1
    assert gui_run["exit_code"] == expected, gui_run["log"]
