"""Dimension page test, run as a FreeCAD macro: ``freecad dimension_page_macro.py`` (Xvfb).

Builds the dimensioned plate's page of ``tests/freecad/test_techdraw_dimensions.py`` with
all its dimensions (``techdraw_dimensions.add_dimension``), shows the page in the GUI, and
exports it as SVG as the user would print it: the record holds every text on the sheet,
so the test sees what TechDraw's GUI writes for each dimension (FormatSpec, its own unit
and symbol, the deviations), which headless FreeCAD cannot show.

Driven by ``test_dimension_page_gui.py``; writes ``out/gui/dimension_page.json`` and
``dimension_page.svg`` beside it unless the environment says otherwise.
"""
import re
import sys

import FreeCAD as App
from macro_support import REPO, MacroRun, exported_page_svg, show_page

sys.path.insert(0, REPO)

run = MacroRun("dimension page", "dimension_window.png", "dimension_page.json")
state = {}


def build():
    from supermodel_wb.freecad_env import ensure_module_paths

    ensure_module_paths()
    from supermodel_wb.techdraw_dimensions import add_dimension
    from tests.freecad.test_techdraw_dimensions import REQUESTS, make_page

    doc = App.newDocument("SuperModelDimensionsGui")
    page, views = make_page(doc)
    names = {key: add_dimension(views[view], request)
             for key, (view, request, *_) in REQUESTS.items()}
    doc.recompute()
    state["page"] = page
    return names


def show():
    return show_page(state["page"])


def export():
    path, svg = exported_page_svg(state["page"], run.result_path, "dimension_page.svg")
    texts = [re.sub(r"<[^>]+>", "", t).strip() for t in re.findall(r"<text[^>]*>(.*?)</text>",
                                                                     svg, re.DOTALL)]
    return {"path": path, "texts": [t for t in texts if t]}


def run_steps():
    run.steps_in_order((("build", build), ("show", show), ("export", export)))


run.start(run_steps)
