from __future__ import annotations

from .gui_runner import gui_run_fixture, step_of

gui_run = gui_run_fixture("section_page_macro.py", "SUPERMODEL_SECTION_PAGE_SCREENSHOT",
                          "section_window.png", "section_page.json")


def test_draft(gui_run):
    assert gui_run["ok"], gui_run["log"]
