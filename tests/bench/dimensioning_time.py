"""What dimensioning adds to a drawing's time, part by part, on the shared corpus.

Run: ``./supermodel run tests/bench/dimensioning_time.py [CORPUS_DIR]``. Each part is drawn
twice in this one process, without dimensions and with them (everything else alike), and
the table gives both totals, what the second adds, and the time of the scheme itself
(``timings_s.dimensioning``). The median of the added share is the issue's measure
(at most 25 %). The first part is drawn once more before, so that neither of its two
drawings pays for loading FreeCAD's modules.
"""
from __future__ import annotations

import os
import statistics
import sys
import tempfile

from supermodel_wb.cli import draw_file
from supermodel_wb.errors import SuperModelError
from tests.corpus import corpus_folder_or_exit, step_files


def _drawn(path: str, out: str, dimensions: bool) -> dict | None:
    try:
        return draw_file(path, out, dimensions=dimensions)
    except SuperModelError:
        return None


def main() -> int:
    folder = corpus_folder_or_exit(sys.argv[1] if len(sys.argv) > 1 else None)
    print("| part | faces | without s | with s | added | scheme s | dimensions |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    shares = []
    with tempfile.TemporaryDirectory() as out:
        for index, path in enumerate(step_files(folder)):
            name = os.path.basename(path)
            bare = _drawn(path, out, False)
            if bare is None:
                print(f"| {name} | refused | | | | | |")
                continue
            if index == 0:
                bare = _drawn(path, out, False)
            dimensioned = _drawn(path, out, True)
            without, with_ = bare["timings_s"]["total"], dimensioned["timings_s"]["total"]
            share = (with_ - without) / without
            shares.append(share)
            print(f"| {name} | {dimensioned['solid']['faces']} | {without:.2f} | {with_:.2f} | "
                  f"{100 * share:+.0f}% | {dimensioned['timings_s'].get('dimensioning', 0):.2f} | "
                  f"{len(dimensioned['dimensions'])} |", flush=True)
    if shares:
        print(f"\nmedian added share: {100 * statistics.median(shares):+.1f}% over "
              f"{len(shares)} parts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
