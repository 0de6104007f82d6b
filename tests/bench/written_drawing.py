"""The written drawing read back: what renders, what lies under what, where the model is.

Run: ``./supermodel run tests/bench/written_drawing.py [--out DIR] [PART ...]`` (default:
issue 15's parts, found in the corpus as the tests find it).

Each part is drawn to files (``draw_file``) and its SVG and DXF are read back by
``tests.drawn_svg`` and ``tests.drawn_dxf``. One row per view: which projection is drawn,
the mm of hidden lines under visible ones in the SVG (runs over 1.5 mm within 0.05 mm),
the worst distance from a model point mapped through ``origin_on_sheet`` to the drawn lines
(vertices in sight; a section's cut-face vertices), how far ``sheet_position`` is from the
centre of the model's own box on the sheet, and the mm drawn on tangent edges away from
any line a drawing keeps. Then per part: the SVG elements and DXF entities that render as
nothing and the DXF's hidden-under-visible mm. Without ``origin_on_sheet`` in the report
(an older drawing) the figures that need it are ``-``.
"""
from __future__ import annotations

import argparse
import os
import sys

from supermodel_wb.freecad_env import ensure_module_paths

ensure_module_paths()

import FreeCAD  # noqa: E402
import numpy as np  # noqa: E402

from supermodel_wb.cli import draw_file  # noqa: E402
from supermodel_wb.loaders import load_part  # noqa: E402
from supermodel_wb.objects import largest_solid  # noqa: E402
from tests.corpus import corpus_folder_or_exit  # noqa: E402
from tests.drawn_dxf import dxf_elements, empty_entities  # noqa: E402
from tests.drawn_svg import (distance_to_drawn, empty_elements,  # noqa: E402
                             hidden_lying_under_visible, hidden_under_visible_mm,
                             view_elements)
from tests.model_on_sheet import (cut_face_vertices, drawn_lines,  # noqa: E402
                                  drawn_on_tangent_edges_mm, mapped_edges, on_sheet,
                                  vertices_in_sight)

UNDER_MM, CROSSING_MM = 0.05, 1.5
ISSUE_PARTS = [("ratchet-and-pawl-mechanism", "Pawl.STEP"),
               ("ratchet-and-pawl-mechanism", "Screw.STEP"),
               ("General-Design-Parts", "Caster_Cover__cover_or_retainer.STEP"),
               ("General-Design-Parts", "General-purpose_bracket__Sheet_Metal_Exercise_006.STEP"),
               ("General-Design-Parts", "Belt_Tensioner__Part2.STEP")]


def _files(stem_dir: str) -> tuple[str, str]:
    stem = next(n for n in os.listdir(stem_dir) if n.endswith(".svg"))[:-len(".svg")]
    texts = []
    for suffix in (".svg", ".dxf"):  # an older drawing's DXF (TechDraw's) is not ASCII
        with open(os.path.join(stem_dir, stem + suffix), encoding="utf-8",
                  errors="replace") as handle:
            texts.append(handle.read())
    return texts[0], texts[1]


def _view_row(solid, view: dict, svg: str) -> list[str]:
    under = hidden_under_visible_mm(svg, view["name"], UNDER_MM, CROSSING_MM)
    row = [view["name"], view["hlr"].get("drawn") or "-", f"{under:.1f}"]
    if "origin_on_sheet" not in view:
        return row + ["-", "-", "-"]
    points = (cut_face_vertices(solid, view) if view["kind"] == "section"
              else vertices_in_sight(solid, view))
    gaps = distance_to_drawn(on_sheet(view, points),
                             drawn_lines(view_elements(svg, view["name"])), reach=5.0)
    box = np.vstack([e.pieces[0] for e in mapped_edges(solid.Edges, view)])
    centre = (box.min(axis=0) + box.max(axis=0)) / 2
    offset = float(np.linalg.norm(np.array(view["sheet_position"]) - centre))
    tangent = 0.0 if view["kind"] == "section" else drawn_on_tangent_edges_mm(
        solid, view, drawn_lines(view_elements(svg, view["name"])), UNDER_MM, CROSSING_MM)
    return row + [f"{gaps.max():.4f}", f"{offset:.3f}", f"{tangent:.1f}"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("parts", nargs="*")
    parser.add_argument("--out", default=os.path.join("out", "bench-written-drawing"))
    parser.add_argument("--corpus")
    args = parser.parse_args()
    parts = args.parts or [os.path.join(corpus_folder_or_exit(args.corpus), "parts", *p)
                           for p in ISSUE_PARTS]
    print("| part | view | drawn | hidden under visible mm | origin error max mm "
          "| sheet_position off mm | on tangent edges mm |")
    print("|---|---|---|---|---|---|---|")
    totals = []
    for path in parts:
        name = os.path.splitext(os.path.basename(path))[0]
        out = os.path.join(args.out, name)
        report = draw_file(path, out)
        svg, dxf = _files(out)
        part = load_part(path)
        solid = largest_solid(part.obj.Shape)[0].copy()
        FreeCAD.closeDocument(part.doc.Name)
        for view in report["views"]:
            print("| " + " | ".join([name[:40], *_view_row(solid, view, svg)]) + " |")
            sys.stdout.flush()
        totals.append((name, len(empty_elements(svg)), len(empty_entities(dxf)),
                       hidden_lying_under_visible(dxf_elements(dxf), UNDER_MM, CROSSING_MM)))
    print("\n| part | empty SVG elements | empty DXF entities | DXF hidden under visible mm |")
    print("|---|---|---|---|")
    for name, svg_empty, dxf_empty, dxf_under in totals:
        print(f"| {name[:40]} | {svg_empty} | {dxf_empty} | {dxf_under:.1f} |")


if __name__ == "__main__":
    main()
