"""GUI test of native dimensions on the TechDraw page: FreeCAD's GUI under Xvfb runs
``dimension_page_macro.py`` once; the tests read the texts of the page it exports as SVG.

Headless FreeCAD 0.20 cannot show a dimension's text (its ``getText()`` leaves the number
out); the GUI writes prefix, number and suffix from FormatSpec, then an angle's degree
sign itself, and the deviations apart (or "± deviation" when they are equal).
"""
from __future__ import annotations

from collections import Counter

import pytest

from .gui_runner import gui_run_fixture, step_of

gui_run = gui_run_fixture("dimension_page_macro.py", "SUPERMODEL_DIMENSION_PAGE_SCREENSHOT",
                          "dimension_window.png", "dimension_page.json")

pytestmark = pytest.mark.xdist_group("gui_dimension_page")

#: What the sheet shows for the requests of tests/freecad/test_techdraw_dimensions.py:
#: each callout's text, the deviations apart when they differ.
EXPECTED = ["100", "+0.1", "-0.2",            # width 100 +0.1/-0.2
            "20 ± 0.1",                         # height 20 ±0.1
            "60",                               # depth
            "3.937",                            # width in inches: Arbitrary text
            "90",                               # the top edge, a Distance
            "Ø20 H7", "+0.021", "0",            # the hole, one diameter sign
            "R8",                               # the fillet
            "30°",                              # chamfer against the bottom edge
            "150° ± 0.5°",                      # chamfer against the face it cuts
            "30°"]                              # the same edges, 30° as Arbitrary text


def test_the_page_is_built_shown_and_exported(gui_run):
    assert gui_run["exit_code"] == 0, gui_run["log"]
    for name in ("build", "show", "export"):
        step_of(gui_run, name)
    assert gui_run["dialogs"] == []


def test_every_dimension_shows_its_callout_text(gui_run):
    texts = Counter(step_of(gui_run, "export")["detail"]["texts"])
    missing = Counter(EXPECTED) - texts
    assert not missing, f"not on the sheet: {dict(missing)}; texts: {dict(texts)}"


def test_no_symbol_or_unit_is_doubled(gui_run):
    texts = step_of(gui_run, "export")["detail"]["texts"]
    assert not [t for t in texts if "⌀" in t or "ØØ" in t or "°°" in t or "RR" in t]
