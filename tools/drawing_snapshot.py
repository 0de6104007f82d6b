"""Draw every corpus part and bundled example, or compare two such snapshots.

A refactoring must leave the drawings as they were. Run it before and after:

    ./supermodel run tools/drawing_snapshot.py draw OUT_DIR [--jobs N]
    ./supermodel run tools/drawing_snapshot.py compare BEFORE_DIR AFTER_DIR

``draw`` writes NAME.svg, NAME.report.json and NAME.report.md for each input (the corpus
is found as the tests find it: ``$SUPERMODEL_CORPUS`` or ``../shared/corpus``), one
FreeCAD process per input, ``--jobs`` at a time. ``compare`` prints every file whose
content differs, timings and absolute paths aside, and exits 1 if any does.
"""
from __future__ import annotations

import argparse
import difflib
import glob
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

REPO_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEPT_SUFFIXES = (".svg", ".report.json", ".report.md")
#: Report keys that change from run to run without the drawing changing.
VOLATILE_KEYS = ("timings_s", "input")


def corpus_folder() -> str:
    folder = os.environ.get("SUPERMODEL_CORPUS") or os.path.join(REPO_DIR, "..", "shared",
                                                                  "corpus")
    if not os.path.isdir(folder):
        sys.exit(f"error: no corpus at {folder}; set SUPERMODEL_CORPUS to its folder")
    return os.path.normpath(folder)


def inputs() -> list[str]:
    corpus = corpus_folder()
    parts = {f for p in ("*.step", "*.stp", "*.STEP", "*.STP")
             for f in glob.glob(os.path.join(corpus, "**", p), recursive=True)}
    examples = glob.glob(os.path.join(REPO_DIR, "resources", "examples", "*.FCStd"))
    examples += glob.glob(os.path.join(REPO_DIR, "resources", "examples", "*.scad"))
    return sorted(parts) + sorted(examples)


def draw_one(path: str, out_dir: str) -> str:
    """Draw ``path`` in its own process; returns one line of outcome."""
    name = os.path.basename(path)
    scratch = os.path.join(out_dir, ".work", name)
    os.makedirs(scratch, exist_ok=True)
    completed = subprocess.run(
        [sys.executable, "-m", "supermodel_wb.cli", "draw", path, "--out", scratch],
        capture_output=True, text=True, check=False)
    kept = 0
    for produced in os.listdir(scratch):
        if produced.endswith(KEPT_SUFFIXES):
            os.replace(os.path.join(scratch, produced), os.path.join(out_dir, produced))
            kept += 1
    status = "drawn" if completed.returncode == 0 else f"exit {completed.returncode}"
    if completed.returncode:
        with open(os.path.join(out_dir, name + ".refused.txt"), "w", encoding="utf-8") as f:
            f.write(completed.stderr.strip().splitlines()[-1] if completed.stderr else "")
    return f"{name}: {status}, {kept} files"


def draw(out_dir: str, jobs: int) -> int:
    os.makedirs(out_dir, exist_ok=True)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for line in pool.map(lambda p: draw_one(p, out_dir), inputs()):
            print(line, flush=True)
    return 0


def normalised(path: str) -> list[str]:
    with open(path, encoding="utf-8") as handle:
        text = handle.read()
    if path.endswith(".report.json"):
        report = json.loads(text)
        for key in VOLATILE_KEYS:
            report.pop(key, None)
        text = json.dumps(report, indent=1, sort_keys=True)
    elif path.endswith(".report.md"):
        text = "\n".join(line for line in text.splitlines()
                         if "timing" not in line.lower() and " s |" not in line)
    return text.splitlines()


def compare(before: str, after: str) -> int:
    def names(folder: str) -> set[str]:
        return {n for n in os.listdir(folder)
                if n.endswith(KEPT_SUFFIXES) or n.endswith(".refused.txt")}

    left, right = names(before), names(after)
    differing = 0
    for name in sorted(left ^ right):
        print(f"only in {'before' if name in left else 'after'}: {name}")
        differing += 1
    for name in sorted(left & right):
        old, new = normalised(os.path.join(before, name)), normalised(os.path.join(after, name))
        if old != new:
            differing += 1
            diff = list(difflib.unified_diff(old, new, "before", "after", lineterm="", n=0))
            print(f"differs: {name} ({len(diff)} diff lines)")
            print("\n".join(diff[:12]))
    print(f"{len(left & right)} files compared, {differing} differ")
    return 1 if differing else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    draw_parser = commands.add_parser("draw")
    draw_parser.add_argument("out_dir")
    draw_parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    compare_parser = commands.add_parser("compare")
    compare_parser.add_argument("before")
    compare_parser.add_argument("after")
    args = parser.parse_args()
    if args.command == "draw":
        return draw(os.path.abspath(args.out_dir), args.jobs)
    return compare(args.before, args.after)


if __name__ == "__main__":
    sys.exit(main())
