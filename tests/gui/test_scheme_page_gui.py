"""GUI test of where TechDraw draws a dimension's text from its X/Y: FreeCAD's GUI under
Xvfb runs ``scheme_page_macro.py`` once; the tests read the page it exports as SVG.

The same "120" label at two X/Y on the Front view and at the first on the Top view: its
place on the sheet moves by exactly the change of X/Y in page mm (not times the views'
scale of 2), +Y up, and from one view to the other by exactly the change of the views'
X/Y. So X/Y are the text's place relative to the view's X/Y, page mm (techdraw_scheme).
"""
from __future__ import annotations

import pytest

from .gui_runner import gui_run_fixture, step_of

gui_run = gui_run_fixture("scheme_page_macro.py", "SUPERMODEL_SCHEME_PAGE_SCREENSHOT",
                          "scheme_window.png", "scheme_page.json")

pytestmark = pytest.mark.xdist_group("gui_scheme_page")


def _label_corners(gui_run) -> dict[str, tuple[float, float]]:
    """Each placed label's top left corner on the sheet, page mm, +Y up, by item name (the
    labels are listed in the order the dimensions were made)."""
    build, export = step_of(gui_run, "build")["detail"], step_of(gui_run, "export")["detail"]
    width_mm, height_mm = build["page_mm"]
    per_mm = export["viewbox_width"] / width_mm
    corners = [(x / per_mm, height_mm - y / per_mm)
               for text, x, y in export["texts"] if text == "120"]
    assert len(corners) == len(build["places"]), export["texts"]
    return {place[0]: corner for place, corner in zip(build["places"], corners)}


def test_the_page_is_built_shown_and_exported(gui_run):
    assert gui_run["exit_code"] == 0, gui_run["log"]
    for name in ("build", "show", "export"):
        step_of(gui_run, name)
    assert step_of(gui_run, "build")["detail"]["not_added"] == {}
    assert gui_run["dialogs"] == []


def test_x_y_move_the_text_in_page_mm_up(gui_run):
    corners = _label_corners(gui_run)
    places = {name: (x, y) for name, _, x, y in step_of(gui_run, "build")["detail"]["places"]}
    moved = [a - b for a, b in zip(corners["front_a"], corners["front_b"])]
    wanted = [a - b for a, b in zip(places["front_a"], places["front_b"])]
    assert moved == pytest.approx(wanted, abs=0.05)


def test_x_y_are_relative_to_the_views_position(gui_run):
    corners = _label_corners(gui_run)
    views = step_of(gui_run, "build")["detail"]["views"]
    moved = [a - b for a, b in zip(corners["top_a"], corners["front_a"])]
    assert moved == pytest.approx([a - b for a, b in zip(views["Top"], views["Front"])],
                                  abs=0.05)
