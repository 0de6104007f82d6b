"""Write SuperModel's TechDraw page templates into resources/templates/.

One file per ISO sheet (A4..A0, landscape) and projection method, drawn by
``algorithms.output.sheet_svg.template_svg`` so templates and our own SVG drawings share one
title block. Run from anywhere: ``.venv/bin/python tools/make_templates.py [--check]``;
``--check`` reports (exit 1) templates that are missing or out of date instead of writing.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from algorithms.drawing.primitives import Projection  # noqa: E402
from algorithms.output.sheet_svg import template_file_name, template_svg  # noqa: E402
from algorithms.standards import SHEET_SIZES  # noqa: E402

TEMPLATE_DIR = REPO / "resources" / "templates"


def expected_templates() -> dict[Path, str]:
    """Every template path with the text it should hold."""
    return {TEMPLATE_DIR / template_file_name(size, projection): template_svg(size, projection)
            for size in SHEET_SIZES for projection in Projection}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="report stale templates instead of writing them")
    args = parser.parse_args(argv)
    stale = []
    for path, text in expected_templates().items():
        if path.exists() and path.read_text(encoding="utf-8") == text:
            continue
        if args.check:
            stale.append(path)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path.relative_to(REPO)}")
    for path in stale:
        print(f"out of date: {path.relative_to(REPO)} (run tools/make_templates.py)")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
