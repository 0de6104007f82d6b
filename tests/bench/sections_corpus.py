"""Which corpus views Algorithms D and E draw in section, how, and at what cost.

Run: ``./supermodel run tests/bench/sections_corpus.py [CORPUS_DIR] [OUT_DIR]`` (default
corpus: found as the tests find it, ``$SUPERMODEL_CORPUS`` or ``../shared/corpus``). Each part
is drawn (all outputs, into OUT_DIR, default a temporary folder); the table gives per part
the views, the sections (title, role, Algorithm E's strategy and class of model), the
hatching (angle / pitch on the sheet), the ribs left unhatched, and the seconds spent in
the sectioning stage and in all.
"""
from __future__ import annotations

import os
import sys
import tempfile

from supermodel_wb.cli import draw_file
from supermodel_wb.errors import SuperModelError
from tests.corpus import corpus_folder_or_exit, step_files


def _row(name: str, report: dict) -> str:
    sections, hatching, ribs = [], set(), 0
    for view in report["views"]:
        drawn = view.get("sectional_view")
        if not drawn:
            continue
        strategy = drawn.get("algorithm_e") or {}
        sections.append(f"{view['name']}: {drawn['label']} {drawn['role']} "
                        f"{strategy.get('strategy', '')} {strategy.get('model_class', '')}".strip())
        hatching.add(f"{drawn['hatching']['angle_deg']:g}°/"
                     f"{drawn['hatching'].get('pitch_on_sheet_mm', 0):g}")
        ribs += sum(1 for r in drawn.get("ribs", []) if r.get("rib"))
    times = report["timings_s"]
    return (f"| {name} | {', '.join(v['name'] for v in report['views'])} | "
            f"{'; '.join(sections) or 'none'} | {', '.join(sorted(hatching))} | {ribs} | "
            f"{times.get('sectioning', 0.0):.2f} | {times.get('total', 0.0):.1f} |")


def main() -> int:
    folder = corpus_folder_or_exit(sys.argv[1] if len(sys.argv) > 1 else None)
    print("| part | views | sections (title, role, strategy, class) | hatch | ribs | "
          "sectioning s | total s |")
    print("|---|---|---|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as scratch:
        out = sys.argv[2] if len(sys.argv) > 2 else scratch
        for path in step_files(folder):
            name = os.path.basename(path)
            try:
                report = draw_file(path, out)
            except SuperModelError as error:
                print(f"| {name} | refused: {str(error)[:60]}... |", flush=True)
                continue
            print(_row(name, report), flush=True)
            for warning in report["warnings"]:
                if "section" in warning.lower():
                    print(f"|  | warning: {warning} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
