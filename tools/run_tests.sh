#!/usr/bin/env bash
# Run every test suite with the venv's Python: unit (pure algorithms), freecad (integration)
# and gui (FreeCAD's GUI under Xvfb). All suites run; any failure fails the run.
# Extra arguments go to every pytest call, e.g.
#   ./supermodel test -m "not slow"     leave out the slow tests (the corpus drawings)
#   ./supermodel test -x -k section     stop at the first failure; tests named *section*
# The freecad and gui suites run in parallel, one pytest-xdist worker per core (the unit
# suite takes seconds: starting workers would cost about what they save);
# SUPERMODEL_TEST_JOBS=1 runs each suite in one process (for --pdb, or output in order).
set -uo pipefail

REPO_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY="$REPO_DIR/.venv/bin/python"
export VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow
cd "$REPO_DIR"

JOBS="${SUPERMODEL_TEST_JOBS:-$(nproc)}"
parallel=()
if (( JOBS > 1 )); then
    # loadgroup: tests marked xdist_group (those sharing a module fixture, such as one
    # FreeCAD GUI run) stay on one worker; every other test goes to whichever is free.
    parallel=(-n "$JOBS" --dist loadgroup)
fi

has_tests() {
    [[ -n "$(find "$1" -name 'test_*.py' -o -name '*_test.py' 2>/dev/null | head -1)" ]]
}

seconds_since() {
    local start="$1"
    echo "$(( $(date +%s) - start ))"
}

run_started="$(date +%s)"
failed=()
timings=()
for suite in unit freecad gui; do
    dir="tests/$suite"
    if ! has_tests "$dir"; then
        echo "== tests/$suite: no tests yet, skipped"
        continue
    fi
    echo "== tests/$suite"
    suite_started="$(date +%s)"
    # FreeCAD's settings folders: tests/freecad/conftest.py gives each test process its own,
    # tests/gui/gui_runner.py each FreeCAD GUI run.
    workers=()
    [[ "$suite" != unit ]] && workers=("${parallel[@]}")
    "$PY" -m pytest -q "${workers[@]}" "$dir" "$@"
    rc=$?
    timings+=("tests/$suite $(seconds_since "$suite_started") s")
    case $rc in
        0) ;;
        5) echo "== tests/$suite: no tests collected, skipped" ;;
        *) failed+=("$suite") ;;
    esac
done

total="$(seconds_since "$run_started")"
echo "== wall time: $(printf '%s, ' "${timings[@]}")total $((total / 60)) min $((total % 60)) s" \
     "($JOBS parallel workers)"
if (( ${#failed[@]} )); then
    echo "FAILED suites: ${failed[*]}"
    exit 1
fi
echo "all suites passed"
