"""The hole features recognised on every corpus part and example, and their cost.

Run: ``./supermodel run tests/bench/holes_corpus.py [CORPUS_DIR]`` (default corpus: found
as the tests find it, ``$SUPERMODEL_CORPUS`` or ``../shared/corpus``). One row per part:
the holes by code (``hole.through.counterbore`` ...) with their diameters, the threads
inferred, the patterns (kind and count; rows x columns, PCD), the bores read as no hole,
and the seconds :func:`~algorithms.features.holes.hole_features` took (the model built
beforehand, not counted).
"""
from __future__ import annotations

import glob
import os
import sys
import time
from collections import Counter

from supermodel_wb.freecad_env import ensure_module_paths

ensure_module_paths()

import FreeCAD

from algorithms.features.holes import HoleFeatures, hole_features
from supermodel_wb.adapter import model_from_solid
from supermodel_wb.errors import SuperModelError
from supermodel_wb.loaders import load_part
from supermodel_wb.objects import largest_solid
from tests.corpus import corpus_folder_or_exit, is_assembly, step_files

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.normpath(os.path.join(HERE, "..", "..", "resources", "examples"))


def _layout(pattern) -> str:
    layout = pattern.layout
    if pattern.kind == "grid":
        return f" {layout.rows}x{layout.columns} {layout.column_pitch:g}/{layout.row_pitch:g}"
    if pattern.kind == "pitch_circle":
        return f" PCD {layout.diameter:.6g}{' EQS' if layout.equally_spaced else ''}"
    return ""


def _row(name: str, found: HoleFeatures, seconds: float) -> str:
    kinds = Counter(f"{h.code} Ø{h.diameter:.4g}" for h in found.holes)
    threads = Counter(h.thread.designation for h in found.holes if h.thread)
    patterns = [f"{p.count}x {p.kind}{_layout(p)} Ø{p.holes[0].diameter:.4g}"
                for p in found.patterns]
    return (f"| {name} | {len(found.holes)} | "
            f"{'; '.join(f'{n}x {k}' for k, n in sorted(kinds.items())) or '-'} | "
            f"{', '.join(f'{n}x {t}' for t, n in threads.items()) or '-'} | "
            f"{'; '.join(patterns) or '-'} | {len(found.unrecognised)} | {seconds:.3f} |")


def main() -> int:
    folder = corpus_folder_or_exit(sys.argv[1] if len(sys.argv) > 1 else None)
    paths = [p for p in step_files(folder) if not is_assembly(p)]
    paths += sorted(glob.glob(os.path.join(EXAMPLES, "*.FCStd")))
    print("| part | holes | by code and diameter | threads inferred | patterns | "
          "not holes | s |")
    print("|---|---:|---|---|---|---:|---:|")
    for path in paths:
        name = os.path.basename(path)
        try:
            part = load_part(path)
        except SuperModelError as error:
            print(f"| {name} | refused: {str(error)[:60]} |", flush=True)
            continue
        try:
            solid, _ = largest_solid(part.obj.Shape)
            model = model_from_solid(solid)
            start = time.perf_counter()
            found = hole_features(model)
            print(_row(name, found, time.perf_counter() - start), flush=True)
        finally:
            FreeCAD.closeDocument(part.doc.Name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
