"""Draw every corpus part and bundled example, or compare two such snapshots.

A refactoring must leave the drawings as they were. Run it before and after:

    ./supermodel run tools/drawing_snapshot.py draw OUT_DIR [--jobs N]
    ./supermodel run tools/drawing_snapshot.py compare BEFORE_DIR AFTER_DIR

``draw`` writes NAME.svg, NAME.report.json and NAME.report.md for each input into a folder
named after the input's path (the corpus is found as the tests find it:
``$SUPERMODEL_CORPUS`` or ``../shared/corpus``), one FreeCAD process per input, ``--jobs``
at a time; an input whose folder is already there is skipped, so a cut-off run resumes.
``compare`` prints every file whose content differs, timings, absolute paths and keys
added to report.json aside (it lists those), and exits 1 if any does.
"""
from __future__ import annotations

import argparse
import difflib
import glob
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from tests.corpus import corpus_folder_or_exit, step_files

REPO_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEPT_SUFFIXES = (".svg", ".report.json", ".report.md")
#: Report keys that change from run to run without the drawing changing: the input's
#: absolute path and, anywhere, times in seconds (keys ending in "_s").
VOLATILE_KEYS = ("input",)
SECONDS = re.compile(r"\d+(\.\d+)? s\b")
#: An example's path differs between two checkouts of the repo.
CHECKOUT_PATH = re.compile(r"\S*/(resources/examples/)")


def inputs() -> dict[str, str]:
    """Every input by its id: its path below the corpus or the repo, "/" written "__"."""
    corpus = corpus_folder_or_exit()
    parts = step_files(corpus)
    examples = glob.glob(os.path.join(REPO_DIR, "resources", "examples", "*.FCStd"))
    examples += glob.glob(os.path.join(REPO_DIR, "resources", "examples", "*.scad"))
    found = {os.path.relpath(f, corpus): f for f in parts}
    found.update({os.path.relpath(f, REPO_DIR): f for f in examples})
    return {key.replace(os.sep, "__"): found[key] for key in sorted(found)}


def draw_one(key: str, path: str, out_dir: str) -> str:
    """Draw ``path`` in its own process into ``out_dir/key``; returns one line of outcome."""
    folder = os.path.join(out_dir, key)
    if os.path.isdir(folder):
        return f"{key}: there already, skipped"
    scratch = os.path.join(out_dir, ".work", key)
    os.makedirs(scratch, exist_ok=True)
    completed = subprocess.run(
        [sys.executable, "-m", "supermodel_wb.cli", "draw", path, "--out", scratch],
        capture_output=True, text=True, check=False)
    kept = [n for n in os.listdir(scratch) if n.endswith(KEPT_SUFFIXES)]
    if completed.returncode:
        with open(os.path.join(scratch, "refused.txt"), "w", encoding="utf-8") as handle:
            handle.write(completed.stderr.strip().splitlines()[-1] if completed.stderr else "")
        kept.append("refused.txt")
    os.makedirs(folder + ".partial", exist_ok=True)
    for name in kept:
        os.replace(os.path.join(scratch, name), os.path.join(folder + ".partial", name))
    os.replace(folder + ".partial", folder)
    status = "drawn" if completed.returncode == 0 else f"exit {completed.returncode}"
    return f"{key}: {status}, {len(kept)} files"


def draw(out_dir: str, jobs: int) -> int:
    os.makedirs(out_dir, exist_ok=True)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for line in pool.map(lambda item: draw_one(*item, out_dir), inputs().items()):
            print(line, flush=True)
    return 0


def _without_times(value):
    if isinstance(value, dict):
        return {k: _without_times(v) for k, v in value.items()
                if not (k.endswith("_s") or k in VOLATILE_KEYS)}
    if isinstance(value, list):
        return [_without_times(v) for v in value]
    return value


def _as_before(after, before, added: set[str], path: str = ""):
    """``after`` without the keys ``before`` lacks (report.json only ever gains keys: an
    added key is not a change); their paths go to ``added``."""
    if isinstance(after, dict) and isinstance(before, dict):
        added.update(f"{path}.{k}" for k in after if k not in before)
        return {k: _as_before(v, before[k], added, f"{path}.{k}")
                for k, v in after.items() if k in before}
    if isinstance(after, list) and isinstance(before, list) and len(after) == len(before):
        return [_as_before(a, b, added, f"{path}[]") for a, b in zip(after, before)]
    return after


def _read(path: str) -> str:
    with open(path, encoding="utf-8") as handle:
        return handle.read()


def normalised_pair(before: str, after: str, added: set[str]) -> tuple[list[str], list[str]]:
    """The two files as compared: reports without times, paths and added keys."""
    old, new = _read(before), _read(after)
    if before.endswith(".report.json"):
        old_report = _without_times(json.loads(old))
        new_report = _as_before(_without_times(json.loads(new)), old_report, added)
        old, new = (json.dumps(r, indent=1, sort_keys=True) for r in (old_report, new_report))
    elif before.endswith(".report.md"):
        old, new = (CHECKOUT_PATH.sub(r"\1", SECONDS.sub("<time> s", t)) for t in (old, new))
    return old.splitlines(), new.splitlines()


def compare(before: str, after: str) -> int:
    def names(folder: str) -> set[str]:
        return {os.path.relpath(os.path.join(root, n), folder)
                for root, _, files in os.walk(folder) if ".work" not in root
                and not root.endswith(".partial")
                for n in files if n.endswith(KEPT_SUFFIXES) or n == "refused.txt"}

    left, right = names(before), names(after)
    differing = 0
    added: set[str] = set()
    for name in sorted(left ^ right):
        print(f"only in {'before' if name in left else 'after'}: {name}")
        differing += 1
    for name in sorted(left & right):
        old, new = normalised_pair(os.path.join(before, name), os.path.join(after, name), added)
        if old != new:
            differing += 1
            diff = list(difflib.unified_diff(old, new, "before", "after", lineterm="", n=0))
            print(f"differs: {name} ({len(diff)} diff lines)")
            print("\n".join(diff[:12]))
    if added:
        print("keys added to report.json:", ", ".join(sorted({p.replace("[]", "") for p in added})))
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
