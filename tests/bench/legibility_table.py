"""The legibility of every drawing of a snapshot folder, as a table (issue 14's measure).

Run: ``.venv/bin/python tools/drawing_snapshot.py draw OUT --jobs 2`` (every corpus part and
example drawn), then ``.venv/bin/python tests/bench/legibility_table.py OUT``. Each row is
one drawing's ``report.json`` ``legibility``: overlapping texts, texts struck by a line,
dimension lines crossing each other, crossing the outline, texts off the frame, the
smallest gap between parallel dimension lines (mm), and how many dimensions it has.
"""
from __future__ import annotations

import glob
import json
import os
import sys

COLUMNS = ("text_overlaps", "text_struck", "line_crossings", "crossing_outlines", "off_frame")


def rows(folder: str) -> list[tuple[str, dict, int]]:
    """(drawing, its legibility, its dimension count) for each report under ``folder``."""
    found = []
    for path in sorted(glob.glob(os.path.join(folder, "*", "*.report.json"))):
        with open(path, encoding="utf-8") as handle:
            report = json.load(handle)
        if "legibility" in report:
            found.append((os.path.basename(os.path.dirname(path)), report["legibility"],
                          len(report["dimensions"])))
    return found


def main() -> int:
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        print("usage: legibility_table.py SNAPSHOT_FOLDER", file=sys.stderr)
        return 2
    found = rows(sys.argv[1])
    print(f"| drawing | dimensions | {' | '.join(COLUMNS)} | min gap mm |")
    print("|---|---:|" + "---:|" * (len(COLUMNS) + 1))
    for name, legibility, count in found:
        gap = legibility.get("min_gap_mm")
        print(f"| {name} | {count} | " + " | ".join(str(legibility[c]) for c in COLUMNS)
              + f" | {'-' if gap is None else gap} |")
    totals = {c: sum(r[1][c] for r in found) for c in COLUMNS}
    legible = sum(1 for r in found if r[1]["legible"])
    print(f"\n{legible} of {len(found)} drawings legible; totals: "
          + ", ".join(f"{c} {v}" for c, v in totals.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
