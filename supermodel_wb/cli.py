"""The command line: ``./supermodel draw INPUT [--out DIR]``, ``demo`` and ``run SCRIPT``.

``draw`` writes NAME.FCStd (source and page), NAME.svg, NAME.pdf, NAME.png, NAME.dxf,
NAME.report.json and NAME.report.md. Bad input exits 2 with one ``error: ...`` line on
stderr and writes nothing: the files are made in a scratch folder and moved into place
only when all of them exist. On a terminal, stderr shows how far the drawing has got on
one line, cleared at the end; elsewhere (a log, a pipe) nothing more is written.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import runpy
import sys
import tempfile
import time
from collections.abc import Iterator

from algorithms.progress import NO_PROGRESS, OpenStages, Progress, one_step

from .errors import SuperModelError
from .freecad_env import ensure_module_paths

__all__ = ["main", "draw_file", "DEMO_PART", "ProgressLine", "progress_on"]

REPO_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEMO_PART = os.path.join(REPO_DIR, "resources", "examples", "mounting_plate.FCStd")
OUTPUT_SUFFIXES = (".FCStd", ".svg", ".pdf", ".png", ".dxf", ".report.json", ".report.md")


class ProgressLine:
    """How far the drawing has got, on one line of the terminal ``stream``: written over
    at each step (and cut to the terminal's width, since a wrapped line cannot be), and
    cleared by :meth:`clear`."""

    def __init__(self, stream) -> None:
        self._stream = stream
        self._stages = OpenStages()
        self._shown = 0

    def step(self, stage: str, done: int, total: int) -> None:
        self._stages.step(stage, done, total)
        if done < total:  # an end is followed at once by the next start: not shown
            self._show(f"supermodel: {self._stages.line()}"[:self._columns() - 1])

    def _columns(self) -> int:
        """The terminal's width (a terminal that does not say: 80)."""
        try:
            return os.get_terminal_size(self._stream.fileno()).columns or 80
        except OSError:
            return 80

    def clear(self) -> None:
        self._show("")
        self._stream.write("\r")
        self._stream.flush()

    def _show(self, text: str) -> None:
        # Spaces over what is left of a longer line before.
        self._stream.write("\r" + text.ljust(self._shown))
        self._stream.flush()
        self._shown = len(text)


@contextlib.contextmanager
def progress_on(stream) -> Iterator[Progress]:
    """A :class:`ProgressLine` on ``stream`` if it is a terminal, cleared on leaving;
    else nobody listens (a log or a pipe gets nothing more)."""
    if not stream.isatty():
        yield NO_PROGRESS
        return
    line = ProgressLine(stream)
    try:
        yield line
    finally:
        line.clear()


def _timed(timings: dict, progress: Progress, name: str, action, *args):
    start = time.perf_counter()
    with one_step(progress, name):
        result = action(*args)
    timings[name] = time.perf_counter() - start
    return result


def draw_file(path: str, out_dir: str, progress: Progress = NO_PROGRESS, **options) -> dict:
    """Draw the part in ``path`` into ``out_dir``; returns the report. ``progress`` hears
    how far the drawing and the files have got."""
    import FreeCAD

    from algorithms.output.dxf_writer import write_dxf
    from algorithms.output.report import report_markdown
    from algorithms.output.svg_writer import write_svg

    from .api import build_drawing
    from .loaders import load_part
    from .rendering import svg_to_pdf, svg_to_png

    started = time.perf_counter()
    load_start = time.perf_counter()
    part = load_part(path)
    load_time = time.perf_counter() - load_start
    try:
        result = build_drawing(part.doc, part.obj, progress=progress, **options)
        report = result.report
        report["input"] = os.path.abspath(path)
        report["warnings"] = part.warnings + report["warnings"]
        timings = {"load": load_time}
        timings.update({k: v for k, v in report["timings_s"].items() if k != "total"})
        os.makedirs(out_dir, exist_ok=True)
        with tempfile.TemporaryDirectory(prefix=".supermodel-", dir=out_dir) as scratch:
            stem = os.path.join(scratch, part.name)
            svg = stem + ".svg"
            with open(svg, "w", encoding="utf-8") as handle:
                handle.write(_timed(timings, progress, "svg", write_svg, result.drawing))
            _timed(timings, progress, "pdf", svg_to_pdf, svg, stem + ".pdf")
            _timed(timings, progress, "png", svg_to_png, svg, stem + ".png")
            with open(stem + ".dxf", "w", encoding="ascii", errors="replace") as handle:
                handle.write(_timed(timings, progress, "dxf", write_dxf, result.drawing))
            _timed(timings, progress, "save", part.doc.saveAs, stem + ".FCStd")
            timings["total"] = time.perf_counter() - started
            report["timings_s"] = {k: round(v, 4) for k, v in timings.items()}
            with open(stem + ".report.json", "w", encoding="utf-8") as handle:
                json.dump(report, handle, indent=2)
            with open(stem + ".report.md", "w", encoding="utf-8") as handle:
                handle.write(report_markdown(report))
            missing = [s for s in OUTPUT_SUFFIXES if not os.path.isfile(stem + s)]
            if missing:
                raise RuntimeError(f"outputs not written: {', '.join(missing)}")
            for suffix in OUTPUT_SUFFIXES:
                os.replace(stem + suffix, os.path.join(out_dir, part.name + suffix))
    finally:
        FreeCAD.closeDocument(part.doc.Name)
    return report


def _options(args) -> dict:
    return {
        "projection": args.projection,
        "sheet": None if args.sheet == "auto" else args.sheet,
        "scale": args.scale,
        "hidden_lines": not args.no_hidden,
        "pictorial": not args.no_pictorial,
        "view_selection": args.views,
        "auxiliary_views": not args.no_auxiliary,
        "sections": not args.no_sections,
        "section_mode": "off-line" if args.off_line else "on-line",
        "section_strategy": args.section_strategy,
        "dimensions": not args.no_dimensions,
        "standard": args.standard,
        "units": args.units,
    }


def _add_drawing_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--projection", choices=("first", "third"), default="first",
                        help="first-angle (ISO, default) or third-angle (ASME)")
    parser.add_argument("--sheet", default="auto", help="A4, A3, A2, A1, A0 or auto")
    parser.add_argument("--scale", default="auto", help="an ISO 5455 scale (1:2, 2:1) or auto")
    parser.add_argument("--no-hidden", action="store_true", help="leave hidden lines out")
    parser.add_argument("--no-pictorial", action="store_true", help="no isometric view")
    parser.add_argument("--views", choices=("A", "B"), default="B",
                        help="view selection: thesis Algorithm B (default) or A (exact, slower)")
    parser.add_argument("--no-auxiliary", action="store_true",
                        help="no auxiliary views (Algorithm C judges the third view only)")
    parser.add_argument("--no-sections", action="store_true",
                        help="exterior views only (Algorithm D draws no section)")
    parser.add_argument("--off-line", action="store_true",
                        help="Algorithm D as for an off-line user: a full hidden-line run "
                             "gathers its evidence (thesis 7.3.8)")
    parser.add_argument("--section-strategy", choices=("S1", "S2", "S3", "S4", "S5", "S6"),
                        help="ask Algorithm E for a strategy of thesis 7.4 (taken where it "
                             "can be carried out)")
    parser.add_argument("--no-dimensions", action="store_true",
                        help="views only, no dimensions (Algorithm J is not run)")
    parser.add_argument("--standard", choices=("iso", "asme"), default="iso",
                        help="dimensions written to ISO 129-1 (default) or ASME Y14.5")
    parser.add_argument("--units", choices=("mm", "inch"), default="mm",
                        help="units the sheet prints (report.json stays in mm)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="supermodel", description=(
        "Automatic dimensioned engineering drawings from FreeCAD solids."))
    commands = parser.add_subparsers(dest="command", required=True)
    draw = commands.add_parser("draw", help="draw a part file (.FCStd .step .stp .brep .scad .csg)")
    draw.add_argument("input")
    _add_drawing_options(draw)
    demo = commands.add_parser("demo", help="draw the bundled mounting plate into out/demo")
    _add_drawing_options(demo)
    demo.set_defaults(out=os.path.join("out", "demo"))
    run = commands.add_parser("run", help="run a Python script with FreeCAD and SuperModel")
    run.add_argument("script")
    run.add_argument("script_args", nargs=argparse.REMAINDER)
    commands.add_parser("test", help="run all tests (handled by ./supermodel)")
    check = commands.add_parser("crosscheck", help="compare our hidden lines with TechDraw's")
    check.add_argument("input")
    check.add_argument("--json", action="store_true", help="print the agreement as JSON")
    check.add_argument("--out", help="overlay folder (default: out/crosscheck/NAME)")
    check.set_defaults(handler=_crosscheck_command)
    return parser


def _summary(report: dict, out_dir: str) -> str:
    sheet = report["sheet"]
    views = ", ".join(v["name"] for v in report["views"])
    return (f"drew {os.path.basename(report['input'])}: {sheet['size']} {sheet['scale_text']}, "
            f"views {views}, in {report['timings_s']['total']:.1f} s -> {out_dir}")


def _crosscheck_command(args) -> int:
    """``crosscheck INPUT [--json] [--out DIR]``: agreement per view, overlays in DIR."""
    import FreeCAD

    from .crosscheck import crosscheck, crosscheck_views, default_ours, write_overlays
    from .loaders import load_part
    from .objects import largest_solid

    try:
        part = load_part(args.input)
    except SuperModelError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    try:
        solid, _ = largest_solid(part.obj.Shape)
        ours, label = default_ours()
        checks = crosscheck(solid, crosscheck_views(), ours, oracle=True)
        out_dir = args.out or os.path.join("out", "crosscheck", part.name)
        write_overlays(checks, out_dir, label or "ours")
    finally:
        FreeCAD.closeDocument(part.doc.Name)
    views = [c.as_dict() for c in checks]
    if args.json:
        print(json.dumps({"input": os.path.abspath(args.input), "ours": label,
                          "overlays": os.path.abspath(out_dir), "views": views}, indent=2))
        return 0
    print(f"{part.name}: ours = {label or 'none yet (our core is not there)'}, overlays in "
          f"{out_dir}\n{'view':<10} {'kind':<8} {'ours in pEx':>11} {'pEx in ours':>11} "
          f"{'pEx in DVP':>11} {'DVP in pEx':>11}  times ours/pEx/DVP s")
    for view in views:
        for kind in ("visible", "hidden"):
            main, dvp = view[kind], view["projectex_vs_drawviewpart"][kind]
            cells = [main["ours_in_theirs"], main["theirs_in_ours"],
                     dvp["projectex_in_drawviewpart"], dvp["drawviewpart_in_projectex"]]
            times = "/".join("-" if view[t] is None else f"{view[t]:.3f}" for t in
                             ("time_ours_s", "time_projectex_s", "time_drawviewpart_s"))
            print(f"{view['name']:<10} {kind:<8} " + " ".join(
                f"{'-' if c is None else f'{100 * c:.2f}%':>11}" for c in cells)
                + (f"  {times}" if kind == "visible" else ""))
        print(f"{'':<10} oracle   " + "; ".join(
            f"{name}: visible {_percent(found['visible_correct'])}, hidden "
            f"{_percent(found['hidden_correct'])}, missing {found['missing']:.2f} mm"
            for name, found in view["oracle"].items()
            if name in ("ours", "techdraw") and found is not None))
    return 0


def _percent(share: float | None) -> str:
    return "-" if share is None else f"{100 * share:.2f}%"


def main(argv: list[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input (with an ``error:`` line)."""
    parser = _parser()
    args = parser.parse_args(argv)
    ensure_module_paths()
    if args.command == "test":
        parser.error("run tests with ./supermodel test")
    if getattr(args, "handler", None):
        return args.handler(args)
    if args.command == "run":
        if not os.path.isfile(args.script):
            print(f"error: {args.script}: no such script", file=sys.stderr)
            return 2
        sys.argv = [args.script] + args.script_args
        runpy.run_path(args.script, run_name="__main__")
        return 0
    path = DEMO_PART if args.command == "demo" else args.input
    try:
        with progress_on(sys.stderr) as progress:
            report = draw_file(path, args.out, progress, **_options(args))
    except SuperModelError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(_summary(report, args.out))
    for warning in report["warnings"]:
        print(f"warning: {warning}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
