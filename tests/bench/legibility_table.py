"""The legibility of every drawing of a snapshot folder, as a table (issue 14's measure).

Run: ``.venv/bin/python tools/drawing_snapshot.py draw OUT --jobs 2`` (every corpus part and
example drawn), then ``.venv/bin/python tests/bench/legibility_table.py OUT``. Each row is
one drawing's ``report.json`` ``legibility``: overlapping texts, texts struck by a line,
dimension lines crossing each other, crossing the outline, texts off the frame, the
smallest gap between parallel dimension lines (mm), and how many dimensions it has; then
the time of placement (``timings_s``: ``dimension_room``, the room planned at each scale
tried, plus ``placement``, the final one) against the hidden-line stage (``project``),
with their medians and how placement grows with the number of dimensions.
"""
from __future__ import annotations

import glob
import json
import os
import statistics
import sys

COLUMNS = ("text_overlaps", "text_struck", "line_crossings", "crossing_outlines", "off_frame")


def rows(folder: str) -> list[tuple[str, dict, int, dict]]:
    """(drawing, its legibility, its dimension count, its timings) for each report under
    ``folder``."""
    found = []
    for path in sorted(glob.glob(os.path.join(folder, "*", "*.report.json"))):
        with open(path, encoding="utf-8") as handle:
            report = json.load(handle)
        if "legibility" in report:
            found.append((os.path.basename(os.path.dirname(path)), report["legibility"],
                          len(report["dimensions"]), report.get("timings_s", {})))
    return found


def placing_seconds(timings: dict) -> float:
    return timings.get("dimension_room", 0.0) + timings.get("placement", 0.0)


def print_times(found) -> None:
    timed = [(count, timings) for _, _, count, timings in found if "placement" in timings]
    if not timed:
        return
    print("\n| drawing | dimensions | project s | dimension_room s | placement s |")
    print("|---|---:|---:|---:|---:|")
    for name, _, count, timings in found:
        if "placement" in timings:
            print(f"| {name} | {count} | {timings.get('project', 0.0):.2f} | "
                  f"{timings.get('dimension_room', 0.0):.2f} | {timings['placement']:.2f} |")
    project = statistics.median(t.get("project", 0.0) for _, t in timed)
    placing = statistics.median(placing_seconds(t) for _, t in timed)
    per_dimension = [placing_seconds(t) / count for count, t in timed if count]
    print(f"\nmedian over {len(timed)} drawings: hidden lines (project) {project:.2f} s, "
          f"placement (room + final) {placing:.2f} s; per dimension median "
          f"{statistics.median(per_dimension) * 1000:.0f} ms")
    for low, high in ((0, 20), (20, 50), (50, 100), (100, 10 ** 6)):
        band = [placing_seconds(t) for count, t in timed if low <= count < high]
        if band:
            print(f"- {low}-{high if high < 10 ** 6 else 'more'} dimensions: {len(band)} "
                  f"drawings, placement median {statistics.median(band):.2f} s")


def main() -> int:
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        print("usage: legibility_table.py SNAPSHOT_FOLDER", file=sys.stderr)
        return 2
    found = rows(sys.argv[1])
    print(f"| drawing | dimensions | {' | '.join(COLUMNS)} | min gap mm |")
    print("|---|---:|" + "---:|" * (len(COLUMNS) + 1))
    for name, legibility, count, _ in found:
        gap = legibility.get("min_gap_mm")
        print(f"| {name} | {count} | " + " | ".join(str(legibility[c]) for c in COLUMNS)
              + f" | {'-' if gap is None else gap} |")
    totals = {c: sum(r[1][c] for r in found) for c in COLUMNS}
    legible = sum(1 for r in found if r[1]["legible"])
    print(f"\n{legible} of {len(found)} drawings legible; totals: "
          + ", ".join(f"{c} {v}" for c, v in totals.items()))
    print_times(found)
    return 0


if __name__ == "__main__":
    sys.exit(main())
