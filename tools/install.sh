#!/usr/bin/env bash
# Install what SuperModel needs, idempotently: Debian packages, then a venv (.venv) that sees
# Debian's Python packages and FreeCAD, plus pyvista/vtk and pytest-xdist (parallel tests)
# from PyPI.
# Quiet when everything is already there; one line per step otherwise.
set -euo pipefail

REPO_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$REPO_DIR/.venv"
VENV_PY="$VENV/bin/python"
FREECAD_LIB=/usr/lib/freecad-python3/lib
DEBIAN_PACKAGES=(freecad openscad xvfb xauth poppler-utils python3-venv python3-pytest
                 libegl1 libegl-mesa0 libgl1-mesa-dri librsvg2-bin)
PIP_PACKAGES=(pyvista vtk pytest-xdist)

# The stamp names this script's content and the repo's place (written into the .pth).
SCRIPT_HASH="$( (cat "${BASH_SOURCE[0]}"; echo "$REPO_DIR") | sha256sum | cut -c1-16)"
STAMP="$VENV/.supermodel-install-$SCRIPT_HASH"

# Fast path: this exact script already ran to the end and the venv still works.
if [[ -f "$STAMP" && -x "$VENV_PY" ]]; then
    exit 0
fi

step() { echo "install: $*"; }

as_root() {
    if [[ "$(id -u)" == 0 ]]; then
        "$@"
    elif command -v sudo >/dev/null; then
        sudo "$@"
    else
        echo "install: need root (or sudo) to run: $*" >&2
        exit 1
    fi
}

is_installed() {
    [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" == "install ok installed" ]]
}

missing=()
for pkg in "${DEBIAN_PACKAGES[@]}"; do
    is_installed "$pkg" || missing+=("$pkg")
done
if (( ${#missing[@]} )); then
    export DEBIAN_FRONTEND=noninteractive
    step "apt-get update"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null
    step "apt-get install ${missing[*]}"
    as_root env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Debian's python, not whatever (pyenv, conda) comes first on PATH: FreeCAD's modules are
# built against it and the venv must see its site-packages (numpy, PySide2, pytest).
if [[ ! -x "$VENV_PY" ]] || ! "$VENV_PY" -c "import sys; sys.exit(sys.base_prefix != '/usr')"; then
    step "create $VENV"
    rm -rf "$VENV"
    /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi

SITE_PACKAGES="$("$VENV_PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
PTH="$SITE_PACKAGES/supermodel.pth"
PTH_CONTENT="$(printf '%s\n%s' "$FREECAD_LIB" "$REPO_DIR")"
if [[ ! -f "$PTH" || "$(cat "$PTH")" != "$PTH_CONTENT" ]]; then
    step "write $PTH"
    printf '%s\n' "$PTH_CONTENT" > "$PTH"
fi

to_install=()
for pkg in "${PIP_PACKAGES[@]}"; do
    "$VENV_PY" -m pip show -q "$pkg" >/dev/null 2>&1 || to_install+=("$pkg")
done
if ! "$VENV_PY" -c "import pytest" >/dev/null 2>&1; then
    to_install+=(pytest)
fi
if (( ${#to_install[@]} )); then
    step "pip install ${to_install[*]}"
    "$VENV_PY" -m pip install -q --disable-pip-version-check "${to_install[@]}"
fi

# Check the result from a neutral folder, so the .pth (not the current folder) does the work.
if ! (cd / && "$VENV_PY" -c "import FreeCAD, Part, TechDraw, pyvista, supermodel_wb.freecad_env") \
        >/dev/null 2>&1; then
    echo "install: the venv cannot import FreeCAD, pyvista and supermodel_wb; run:" >&2
    echo "  cd / && $VENV_PY -c 'import FreeCAD, Part, TechDraw, pyvista, supermodel_wb'" >&2
    exit 1
fi

rm -f "$VENV"/.supermodel-install-*
touch "$STAMP"
step "done"
