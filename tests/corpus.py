"""Where the shared corpus of real parts is, for the tests and the benchmarks alike.

The corpus (STEP parts from public repositories and two NIST test parts, with a README)
is not in this repository: it is looked for in ``$SUPERMODEL_CORPUS`` when that is set,
else in ``../shared/corpus`` beside the repository. Plain Python, no FreeCAD: the
benchmarks import it before FreeCAD, the test conftest before it sets FreeCAD up.
"""
from __future__ import annotations

import glob
import os

CORPUS_VARIABLE = "SUPERMODEL_CORPUS"
REPO_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: Beside the repository (a worktree next to the shared folder finds it the same way).
DEFAULT_CORPUS = os.path.normpath(os.path.join(REPO_DIR, "..", "shared", "corpus"))
PART_PATTERNS = ("*.step", "*.stp", "*.STEP", "*.STP")
#: Assemblies that reference other files: they must be refused with a clear message.
ASSEMBLIES = ("Rachet_Pawl_Mechanism.STEP", "Belt_Tensioner__Belt_Tensioner_Parts.STEP")


def corpus_candidate() -> str:
    """The one folder the corpus is looked for in: ``$SUPERMODEL_CORPUS`` when set (a
    wrong setting must fail, not fall back to another copy), else ``../shared/corpus``."""
    return os.path.normpath(os.environ.get(CORPUS_VARIABLE) or DEFAULT_CORPUS)


def find_corpus() -> str | None:
    """The corpus folder, or None when it is not there."""
    folder = corpus_candidate()
    return folder if os.path.isdir(folder) else None


def missing_corpus_message() -> str:
    """What to do when the corpus is missing: where it was looked for, how to point to it."""
    setting = os.environ.get(CORPUS_VARIABLE)
    where = (f"${CORPUS_VARIABLE} = {setting}" if setting
             else f"{DEFAULT_CORPUS} (../shared/corpus beside the repository; "
                  f"${CORPUS_VARIABLE} is not set)")
    return (f"the shared corpus of real parts is missing: looked in {where}. Get the corpus "
            f"folder (the one holding parts/, nist/ and README.md) and put it at "
            f"../shared/corpus beside the repository, or name it in ${CORPUS_VARIABLE} "
            f"(e.g. {CORPUS_VARIABLE}=/path/to/corpus ./supermodel test)")


def step_files(folder: str) -> list[str]:
    """Every STEP file below ``folder``, sorted by path (assemblies included)."""
    return sorted({f for pattern in PART_PATTERNS
                   for f in glob.glob(os.path.join(folder, "**", pattern), recursive=True)})


def is_assembly(path: str) -> bool:
    return os.path.basename(path) in ASSEMBLIES


def corpus_folder_or_exit(folder: str | None = None) -> str:
    """For the benchmarks: ``folder`` (a command-line choice) or the corpus found as the
    tests find it; ends the program with the missing-corpus message when it is not there."""
    if folder is None:
        folder = find_corpus()
    elif not os.path.isdir(folder):
        raise SystemExit(f"error: no corpus folder at {folder}")
    if folder is None:
        raise SystemExit(f"error: {missing_corpus_message()}")
    return folder
