"""Scheme text position test, run as a FreeCAD macro: ``freecad scheme_page_macro.py`` (Xvfb).

Builds the plate of ``tests/freecad/test_techdraw_scheme.py``, puts its overall length
"120" on its Front view at two X/Y and on its Top view at the first
(``add_scheme_dimensions``; horizontal DistanceX texts, which TechDraw does not turn), shows
the page and exports it as SVG: the record holds each text's place on the exported sheet
and each view's X/Y, so the test sees what TechDraw's GUI does with a dimension's X/Y.

Driven by ``test_scheme_page_gui.py``; writes ``out/gui/scheme_page.json`` and
``scheme_page.svg`` beside it unless the environment says otherwise.
"""
import re
import sys

import FreeCAD as App
from macro_support import REPO, MacroRun, exported_page_svg, show_page

sys.path.insert(0, REPO)

run = MacroRun("scheme page", "scheme_window.png", "scheme_page.json")
#: (item name, view, X, Y): the same text at two places on one view, and on another view.
PLACES = (("front_a", "Front", 10.0, 20.0), ("front_b", "Front", -15.0, -40.0),
          ("top_a", "Top", 10.0, 20.0))
state = {}


def build():
    from supermodel_wb.freecad_env import ensure_module_paths

    ensure_module_paths()
    from algorithms.annotation.callouts import dimension_callout
    from algorithms.features.measures import LinearMeasure
    from supermodel_wb.techdraw_scheme import add_scheme_dimensions
    from tests.freecad.test_techdraw_dimensions import X_AXIS, make_page
    from tests.freecad.test_techdraw_scheme import LENGTH, THICKNESS, item, scheme_plate

    doc = App.newDocument("SuperModelSchemeGui")
    page, views = make_page(doc, scheme_plate())
    # The front edge of the bottom (Front view) and of the top face (Top view).
    lengths = {view: LinearMeasure(X_AXIS, ((0.0, 0.0, z), (LENGTH, 0.0, z)))
               for view, z in (("Front", 0.0), ("Top", THICKNESS))}
    callout = dimension_callout("linear", LENGTH)
    result = add_scheme_dimensions(views, [item(name, view, lengths[view], callout)
                                           for name, view, _, _ in PLACES])
    for name, _, x, y in PLACES:
        dimension = doc.getObject(result.added[name])
        dimension.X, dimension.Y = x, y
    doc.recompute()
    state["page"] = page
    return {"views": {name: [view.X.Value, view.Y.Value] for name, view in views.items()},
            "places": [list(place) for place in PLACES],
            "page_mm": [page.Template.Width.Value, page.Template.Height.Value],
            "not_added": result.not_added}


def show():
    return show_page(state["page"])


def export():
    path, svg = exported_page_svg(state["page"], run.result_path, "scheme_page.svg")
    width = float(re.search(r'viewBox="0 0 ([\d.]+) [\d.]+"', svg).group(1))
    # Each text item is a group translated to the top left corner of its label.
    texts = [[m.group(3), float(m.group(1)), float(m.group(2))] for m in re.finditer(
        r'transform="matrix\(1,0,0,1,([-\d.]+),([-\d.]+)\)"[^>]*>\s*<text[^>]*>([^<]*)</text>',
        svg)]
    return {"path": path, "viewbox_width": width, "texts": texts}


def run_steps():
    run.steps_in_order((("build", build), ("show", show), ("export", export)))


run.start(run_steps)
