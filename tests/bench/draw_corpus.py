"""Time ``draw`` on every part of the shared corpus and print a table.

Run: ``./supermodel run tests/bench/draw_corpus.py [CORPUS_DIR]`` (default: the corpus
found as the tests find it, ``$SUPERMODEL_CORPUS`` or ``../shared/corpus``). Each part is
drawn in this one process (load, model, projection, TechDraw page, SVG/PDF/PNG/DXF, save);
the columns are seconds from the report's timings.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time

from supermodel_wb.cli import draw_file
from supermodel_wb.errors import SuperModelError
from tests.corpus import corpus_folder_or_exit, step_files

COLUMNS = ("load", "model", "project", "techdraw_page", "dxf", "total")


def main() -> int:
    folder = corpus_folder_or_exit(sys.argv[1] if len(sys.argv) > 1 else None)
    print(f"| part | faces | sheet | {' | '.join(COLUMNS)} |")
    print("|---|---:|---|" + "---:|" * len(COLUMNS))
    with tempfile.TemporaryDirectory() as out:
        for path in step_files(folder):
            name = os.path.basename(path)
            started = time.perf_counter()
            try:
                report = draw_file(path, out)
            except SuperModelError as error:
                elapsed = time.perf_counter() - started
                print(f"| {name} | - | refused in {elapsed:.2f} s: {str(error)[:60]}... |")
                continue
            times = report["timings_s"]
            sheet = report["sheet"]
            cells = " | ".join(f"{times.get(c, 0.0):.2f}" for c in COLUMNS)
            print(f"| {name} | {report['solid']['faces']} | {sheet['size']} "
                  f"{sheet['scale_text']} | {cells} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
