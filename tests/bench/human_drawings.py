"""Compare our drawings with the human ones of the corpus, part by part (issue 13, Measure).

Run: ``.venv/bin/python tests/bench/human_drawings.py OUT_FOLDER``

``OUT_FOLDER`` is what ``tools/drawing_snapshot.py draw OUT_FOLDER`` writes: a folder per
input named after its path below the corpus with "/" written "__"
(``parts__General-Design-Parts__Belt_Tensioner__Part2.STEP``), holding ``NAME.report.json``.
The human's dimensions are in ``tests/bench/human_drawings/<pdf stem>.json``, read off the
SolidWorks PDFs beside the STEP files (their ``pdf`` and ``steps`` are paths below the
corpus). Per sheet it prints the distinct values they state that we do not, those we state
that they do not, and how many statements each side makes; a sheet that draws several parts
is compared with our drawings of all of them together. Plain Python, no FreeCAD.
"""
from __future__ import annotations

import glob
import json
import os
import sys
from dataclasses import dataclass

REPO_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if REPO_ROOT not in sys.path:
    sys.path.insert(0, REPO_ROOT)

from tests.bench.dimension_match import (VALUE_TOLERANCE, DimensionValue,  # noqa: E402
                                         distinct_values)
from tests.dimension_expectations import stated_values  # noqa: E402

HUMAN_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "human_drawings")


@dataclass(frozen=True)
class Comparison:
    """One sheet: distinct values only they state, only we state, both state; and how many
    dimension statements each side makes (a callout with three values is one)."""
    only_human: tuple[DimensionValue, ...]
    only_ours: tuple[DimensionValue, ...]
    shared: tuple[DimensionValue, ...]
    human_count: int
    our_count: int


def values_of(dimensions: list[dict]) -> list[DimensionValue]:
    """Distinct (kind, value) pairs stated by report.json-like dimension entries (every
    value of a callout counts)."""
    return distinct_values(DimensionValue(v["kind"], round(float(v["value"]), 6))
                           for entry in dimensions for v in stated_values(entry))


def _equal(a: DimensionValue, b: DimensionValue) -> bool:
    return a.kind == b.kind and abs(a.value - b.value) <= VALUE_TOLERANCE + 1e-9


def compare(human_dimensions: list[dict], our_dimensions: list[dict]) -> Comparison:
    """The human's dimensions against ours, value by value (same kind, to the tolerance)."""
    theirs, ours = values_of(human_dimensions), values_of(our_dimensions)
    shared = tuple(h for h in theirs if any(_equal(h, o) for o in ours))
    return Comparison(only_human=tuple(h for h in theirs if h not in shared),
                      only_ours=tuple(o for o in ours if not any(_equal(o, h) for h in shared)),
                      shared=shared, human_count=len(human_dimensions),
                      our_count=len(our_dimensions))


def our_reports(out_folder: str, step: str) -> list[dict]:
    """The report(s) drawn for one STEP (a path below the corpus) in ``out_folder``."""
    folder = os.path.join(out_folder, step.replace("/", "__"))
    reports = []
    for path in sorted(glob.glob(os.path.join(folder, "*.report.json"))):
        with open(path, encoding="utf-8") as handle:
            reports.append(json.load(handle))
    return reports


def human_sheets(folder: str = HUMAN_DIR) -> dict[str, dict]:
    sheets = {}
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        with open(path, encoding="utf-8") as handle:
            sheets[os.path.splitext(os.path.basename(path))[0]] = json.load(handle)
    return sheets


def _listed(values) -> str:
    return " ".join(str(v) for v in values) or "-"


def markdown(name: str, comparison: Comparison) -> str:
    return "\n".join([
        f"### {name}",
        "",
        "| | human | ours |",
        "| --- | --- | --- |",
        f"| statements | {comparison.human_count} | {comparison.our_count} |",
        f"| distinct values | {len(comparison.shared) + len(comparison.only_human)} "
        f"| {len(comparison.shared) + len(comparison.only_ours)} |",
        f"| shared | {len(comparison.shared)} | {len(comparison.shared)} |",
        f"| stated only here | {_listed(comparison.only_human)} | {_listed(comparison.only_ours)} |",
        "",
    ])


def main(argv: list[str]) -> int:
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    out_folder = argv[1]
    totals = {"sheets": 0, "human": 0, "ours": 0, "shared": 0, "only_human": 0, "only_ours": 0}
    for name, sheet in human_sheets().items():
        steps = sheet.get("steps") or ([sheet["step"]] if sheet.get("step") else [])
        reports = [r for step in steps for r in our_reports(out_folder, step)]
        if not sheet["dimensions"] or not reports:
            why = "no dimensions on the sheet" if not sheet["dimensions"] else \
                "no STEP in the corpus" if not steps else "not drawn in " + out_folder
            print(f"### {name}\n\nskipped: {why}\n")
            continue
        ours = [d for report in reports for d in report.get("dimensions", [])]
        comparison = compare(sheet["dimensions"], ours)
        print(markdown(name, comparison))
        totals["sheets"] += 1
        totals["human"] += len(comparison.shared) + len(comparison.only_human)
        totals["ours"] += len(comparison.shared) + len(comparison.only_ours)
        totals["shared"] += len(comparison.shared)
        totals["only_human"] += len(comparison.only_human)
        totals["only_ours"] += len(comparison.only_ours)
    print("## Totals (distinct values per sheet, summed)\n")
    print("| sheets | human | ours | shared | only human | only ours |")
    print("| --- | --- | --- | --- | --- | --- |")
    print("| " + " | ".join(str(totals[k]) for k in totals) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
