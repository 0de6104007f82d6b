"""How many of the human draughtsman's dimensions our drawing of each NIST test part states.

Run: ``./supermodel run tests/bench/nist_dimensions.py [CORPUS_DIR] [--keep OUT_DIR]``
(default corpus: found as the tests find it). For each ``nist/*.stp`` with its
``*.dims.json`` (the human's dimensions, read from the file's semantic PMI):

1. a copy with the PMI stripped (:mod:`tests.bench.step_pmi`) is written to a temporary
   folder, shown to hold no dimension, tolerance or datum entity, and loaded to check it
   is the same solid (volume and face count) as the original: the drawing is made from
   it, so it cannot read the answers;
2. ``draw_file`` draws the copy; the ``dimensions`` of its report are what the drawing
   states;
3. as a separate baseline, the values the recognised hole features already know
   (diameters, counterbores, countersinks, blind depths, pattern pitches and PCDs);
4. both are matched against the human's distinct values (:mod:`tests.bench.dimension_match`).
"""
from __future__ import annotations

import glob
import json
import os
import sys
import tempfile
from collections import Counter

from supermodel_wb.freecad_env import ensure_module_paths

ensure_module_paths()

import FreeCAD
import Part

from algorithms.features.holes import HoleFeatures, hole_features
from supermodel_wb.adapter import model_for_hidden_lines
from supermodel_wb.cli import draw_file
from tests.bench.dimension_match import DimensionValue, Match, human_values, match, report_values
from tests.bench.step_pmi import answer_entities, dangling_references, strip_pmi
from tests.corpus import corpus_folder_or_exit

#: Equal volumes to this share: the copy holds the same B-rep entities, read the same way.
VOLUME_TOLERANCE = 1e-9


def nist_parts(corpus: str) -> list[tuple[str, str]]:
    """(STEP file, its ``*.dims.json``) for every NIST part that has both."""
    pairs = []
    for step in sorted(glob.glob(os.path.join(corpus, "nist", "*.stp"))):
        dims = os.path.splitext(step)[0] + ".dims.json"
        if os.path.isfile(dims):
            pairs.append((step, dims))
    return pairs


def write_stripped_copy(step: str, folder: str) -> tuple[str, dict[str, int]]:
    """The PMI-stripped copy of ``step`` in ``folder``, and what was removed by type.
    Raises AssertionError when the copy still holds an answer or a dangling reference."""
    with open(step, encoding="utf-8", errors="surrogateescape") as handle:
        result = strip_pmi(handle.read())
    left = answer_entities(result.text)
    assert not left, f"{step}: the stripped copy still holds {left}"
    dangling = dangling_references(result.text)
    assert not dangling, f"{step}: the stripped copy refers to missing #{sorted(dangling)[:5]}"
    copy = os.path.join(folder, os.path.basename(step))
    with open(copy, "w", encoding="utf-8", errors="surrogateescape") as handle:
        handle.write(result.text)
    return copy, result.removed_by_type


def solid_of(path: str) -> Part.Shape:
    shape = Part.read(path)
    if len(shape.Solids) != 1:
        raise AssertionError(f"{path}: {len(shape.Solids)} solids, expected 1")
    return shape.Solids[0]


def assert_same_solid(original: Part.Shape, copy: Part.Shape, name: str) -> None:
    """The stripped copy must be the part the human dimensioned, not a damaged one."""
    if len(copy.Faces) != len(original.Faces):
        raise AssertionError(f"{name}: {len(copy.Faces)} faces, original {len(original.Faces)}")
    if abs(copy.Volume - original.Volume) > VOLUME_TOLERANCE * abs(original.Volume):
        raise AssertionError(f"{name}: volume {copy.Volume}, original {original.Volume}")


def hole_feature_values(found: HoleFeatures) -> list[DimensionValue]:
    """Every value the recognised hole features could state, by report kind."""
    values = []
    for hole in found.holes:
        values.append(DimensionValue("diameter", hole.diameter))
        if hole.depth is not None:
            values.append(DimensionValue("linear", hole.depth))
        for end in (hole.entry, hole.exit):
            if end is not None:
                values += [DimensionValue("diameter", end.diameter),
                           DimensionValue("linear", end.depth)]
                if end.angle_deg is not None:
                    values.append(DimensionValue("angle", end.angle_deg))
    for pattern in found.patterns:
        layout = pattern.layout
        if pattern.kind == "grid":
            values += [DimensionValue("linear", p) for p in (layout.column_pitch, layout.row_pitch)
                       if p]
        elif pattern.kind == "pitch_circle":
            values.append(DimensionValue("diameter", layout.diameter))
    return values


def measure_part(step: str, dims_path: str, scratch: str) -> dict:
    """One part's row: the human's values, the drawing's, the hole features'."""
    name = os.path.basename(step)
    with open(dims_path, encoding="utf-8") as handle:
        dims = json.load(handle)
    copy, removed = write_stripped_copy(step, scratch)
    original, stripped = solid_of(step), solid_of(copy)
    assert_same_solid(original, stripped, name)
    report = draw_file(copy, os.path.join(scratch, "drawing"))
    features = hole_features(model_for_hidden_lines(stripped))
    human = human_values(dims)
    # A location given only by its tolerance has no value to match; listed, not scored.
    valueless = Counter(d["kind"] for d in dims["dimensions"] if d.get("value") is None)
    return {
        "valueless": valueless,
        "name": name, "human": human, "annotations": len(dims["dimensions"]),
        "removed": sum(removed.values()), "faces": len(stripped.Faces),
        "drawing": match(human, report_values(report)),
        "drawing_count": len(report.get("dimensions", [])),
        "holes": match(human, hole_feature_values(features)),
    }


def _share(found: Match) -> str:
    return f"{len(found.found)} ({found.share:.0%})"


def print_table(rows: list[dict]) -> None:
    print("| part | human distinct values | human annotations | stated by the drawing | "
          "stated by hole features (baseline) | our annotations / theirs |")
    print("|---|---:|---:|---:|---:|---:|")
    for row in rows:
        print(f"| {row['name']} | {len(row['human'])} | {row['annotations']} | "
              f"{_share(row['drawing'])} | {_share(row['holes'])} | "
              f"{row['drawing_count']} / {row['annotations']} |")
    print()
    for row in rows:
        print(f"{row['name']}: PMI stripped ({row['removed']} entities removed, "
              f"{row['faces']} faces, same volume)")
        print(f"  human values: {', '.join(map(str, row['human']))}")
        valueless = ", ".join(f"{n}x {k}" for k, n in sorted(row["valueless"].items()))
        print(f"  human annotations without a value (not scored): {valueless or '-'}")
        print(f"  not stated by the drawing: "
              f"{', '.join(map(str, row['drawing'].missing)) or '-'}")
        print(f"  known to the hole features: {', '.join(map(str, row['holes'].found)) or '-'}")
        print(f"  not known to the hole features: "
              f"{', '.join(map(str, row['holes'].missing)) or '-'}")


def main(argv: list[str]) -> int:
    keep = None
    if "--keep" in argv:
        index = argv.index("--keep")
        keep = argv[index + 1]
        argv = argv[:index] + argv[index + 2:]
    corpus = corpus_folder_or_exit(argv[0] if argv else None)
    parts = nist_parts(corpus)
    if not parts:
        raise SystemExit(f"error: no nist/*.stp with a *.dims.json in {corpus}")
    rows = []
    for step, dims in parts:
        with tempfile.TemporaryDirectory(prefix="supermodel-nist-") as scratch:
            folder = os.path.join(keep, os.path.basename(step)) if keep else scratch
            os.makedirs(folder, exist_ok=True)
            rows.append(measure_part(step, dims, folder))
        for document in list(FreeCAD.listDocuments()):
            FreeCAD.closeDocument(document)
    print_table(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
