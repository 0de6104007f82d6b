"""Agreement of our hidden-line core with TechDraw on every corpus part and example.

Run: ``./supermodel run tests/bench/agreement_corpus.py [--corpus DIR] [--views all]
[--only NAME ...]``.

Each view (the drawing's four, or with ``--views all`` also the rest of the six
principal views) is projected by our core and by ``projectEx`` and compared as the
drawing does (``algorithms.hidden_lines.view_lines``: after merging superposed lines, within
0.05 mm). One row per view: the four shares (visible ours-in-theirs, theirs-in-ours,
hidden the same), the worst, and both times; then how many views reach 99.5%, 99%, 95%,
90%, and the median worst share and times.
"""
from __future__ import annotations

import argparse
import glob
import os
import statistics
import sys

from supermodel_wb.freecad_env import ensure_module_paths

ensure_module_paths()

import FreeCAD  # noqa: E402

from algorithms.hidden_lines.core import HiddenLineCore  # noqa: E402
from supermodel_wb.adapter import model_for_hidden_lines  # noqa: E402
from supermodel_wb.crosscheck import crosscheck_views  # noqa: E402
from supermodel_wb.errors import SuperModelError  # noqa: E402
from supermodel_wb.loaders import load_part  # noqa: E402
from supermodel_wb.objects import largest_solid  # noqa: E402
from algorithms.decisions.line_policy import TimeBudget, own_or_techdraw  # noqa: E402
from supermodel_wb.kernel import FreeCADKernel  # noqa: E402
from tests.corpus import corpus_folder_or_exit, step_files  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.normpath(os.path.join(HERE, "..", "..", "resources", "examples"))
THRESHOLDS = (0.995, 0.99, 0.95, 0.9)


def part_files(corpus: str | None) -> list[str]:
    """The corpus's STEP files (``corpus``, else found as the tests find it), then the
    bundled examples."""
    examples = glob.glob(os.path.join(EXAMPLES, "*.FCStd")) + \
        glob.glob(os.path.join(EXAMPLES, "*.scad"))
    return step_files(corpus_folder_or_exit(corpus)) + sorted(examples)


def view_rows(path: str, all_views: bool) -> list[dict]:
    part = load_part(path)
    try:
        solid, _ = largest_solid(part.obj.Shape)
        core = HiddenLineCore(model_for_hidden_lines(solid))
        specs = crosscheck_views()
        specs = specs if all_views else specs[:4]
        rows = []
        for spec in specs:
            lines = own_or_techdraw(FreeCADKernel(solid), core, spec, True, TimeBudget(float("inf")))
            record = lines.record
            shares = [record.get(kind, {}).get(way) for kind in ("visible", "hidden")
                      for way in ("ours_in_theirs", "theirs_in_ours")]
            judged = [s for s in shares if s is not None]
            rows.append({"part": os.path.basename(path), "view": spec.name, "shares": shares,
                         "worst": min(judged) if judged else None,
                         "ours": record.get("time_ours_s"), "theirs": record["time_projectex_s"],
                         "error": record.get("error")})
        return rows
    finally:
        FreeCAD.closeDocument(part.doc.Name)


def _cell(value) -> str:
    return "–" if value is None else f"{value:.4f}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", help="the corpus folder (default: $SUPERMODEL_CORPUS, "
                                         "else ../shared/corpus beside the repository)")
    parser.add_argument("--views", choices=("drawing", "all"), default="drawing")
    parser.add_argument("--only", nargs="*", default=(),
                        help="parts whose file name contains one of these")
    args = parser.parse_args(argv)
    print("| part | view | vis ours⊂theirs | vis theirs⊂ours | hid ours⊂theirs | "
          "hid theirs⊂ours | worst | ours s | projectEx s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    rows = []
    for path in part_files(args.corpus):
        if args.only and not any(word in os.path.basename(path) for word in args.only):
            continue
        try:
            found = view_rows(path, args.views == "all")
        except SuperModelError as error:
            print(f"| {os.path.basename(path)} | – | {error} |", flush=True)
            continue
        for row in found:
            print(f"| {row['part']} | {row['view']} | "
                  + " | ".join(_cell(s) for s in row["shares"])
                  + f" | {_cell(row['worst'])} | {_cell(row['ours'])} | {_cell(row['theirs'])} |"
                  + (f" error: {row['error']}" if row["error"] else ""), flush=True)
        rows += found
    judged = [r["worst"] for r in rows if r["worst"] is not None]
    print(f"\n{len(rows)} views, {len(judged)} judged")
    for threshold in THRESHOLDS:
        print(f"worst share >= {threshold}: {sum(w >= threshold for w in judged)}")
    if judged:
        print(f"median worst share {statistics.median(judged):.4f}")
    timed = [r for r in rows if r["ours"] is not None]
    if timed:
        print(f"median seconds per view: ours {statistics.median(r['ours'] for r in timed):.3f}, "
              f"projectEx {statistics.median(r['theirs'] for r in timed):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
