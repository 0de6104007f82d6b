"""Integration tests run in FreeCAD's own Python: the real Part, TechDraw and importers."""
from __future__ import annotations

import atexit
import glob
import os
import shutil
import tempfile


def _own_freecad_settings_folders() -> None:
    """Give this test process FreeCAD settings folders of its own.

    FreeCAD reads XDG_DATA_HOME and XDG_CONFIG_HOME once, when it is imported, and writes
    its user.cfg there when the process ends: pytest-xdist workers (PYTEST_XDIST_WORKER)
    sharing one pair would overwrite each other's settings, and a run from a developer's
    shell would change their own FreeCAD's. So each process gets a fresh pair, removed at
    exit; the command-line tests' subprocesses inherit it. Must run before FreeCAD loads.
    """
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    home = tempfile.mkdtemp(prefix=f"supermodel-freecad-{worker}-")
    for variable, name in (("XDG_DATA_HOME", "data"), ("XDG_CONFIG_HOME", "config")):
        os.makedirs(os.path.join(home, name))
        os.environ[variable] = os.path.join(home, name)
    # Registered before FreeCAD is imported, so it runs after FreeCAD's own exit handlers.
    atexit.register(shutil.rmtree, home, ignore_errors=True)


_own_freecad_settings_folders()

import pytest  # noqa: E402

from supermodel_wb.freecad_env import ensure_module_paths  # noqa: E402
from tests.corpus import find_corpus, is_assembly, missing_corpus_message, step_files  # noqa: E402

ensure_module_paths()

import FreeCAD  # noqa: E402
import Part  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
#: None when the corpus is missing: the tests that need it then fail (see ``corpus``).
CORPUS = find_corpus()
#: The one parameter of a corpus test when there is no corpus: the test runs, and fails.
CORPUS_MISSING = pytest.param(None, id="corpus-missing")


def _corpus_step_files() -> list[str]:
    """The corpus's STEP files, largest first: the largest take longest to draw, and
    starting them first lets parallel workers finish together."""
    return sorted(step_files(CORPUS), key=lambda f: (-os.path.getsize(f), f))


def corpus_parts() -> list:
    """Parameters for a test of every single-part corpus file."""
    if CORPUS is None:
        return [CORPUS_MISSING]
    return [f for f in _corpus_step_files() if not is_assembly(f)]


def corpus_assemblies() -> list:
    """Parameters for a test of every corpus assembly (bad input)."""
    if CORPUS is None:
        return [CORPUS_MISSING]
    return [f for f in _corpus_step_files() if is_assembly(f)]


@pytest.fixture(scope="session")
def corpus() -> str:
    """The corpus folder. Every test of corpus files asks for it, so that a missing corpus
    is a failure saying how to get it, not tests quietly left out."""
    if CORPUS is None:
        pytest.fail(missing_corpus_message(), pytrace=False)
    return CORPUS


def corpus_ids(path) -> str:
    """A corpus test's id: the file's name."""
    return os.path.basename(str(path))


def example_files() -> list[str]:
    return sorted(glob.glob(os.path.join(REPO, "resources", "examples", "*.FCStd")))


def pytest_collection_modifyitems(items):
    """The slow tests first (stable order otherwise): with parallel workers, the longest
    tests then start early and the short ones fill in at the end. (A module with a module
    fixture should not mix slow and quick tests: split apart, it would build it twice.)"""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture
def doc():
    document = FreeCAD.newDocument("SuperModelTest")
    document.UndoMode = 1
    name = document.Name
    yield document
    if name in FreeCAD.listDocuments():
        FreeCAD.closeDocument(name)


def plate_with_hole() -> "Part.Shape":
    """100 x 60 x 20 block with a dia 20 through hole at its centre."""
    box = Part.makeBox(100, 60, 20)
    return box.cut(Part.makeCylinder(10, 20, FreeCAD.Vector(50, 30, 0))).Solids[0]


@pytest.fixture
def plate(doc):
    feature = doc.addObject("Part::Feature", "Plate")
    feature.Shape = plate_with_hole()
    doc.recompute()
    return feature
