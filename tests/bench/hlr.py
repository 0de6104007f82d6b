"""Benchmark hidden-line removal: ours, projectEx, DrawViewPart exact and CoarseView.

Run: ``./supermodel run tests/bench/hlr.py [--quick] [--max-holes N] [--no-corpus]
[--no-drawviewpart] [--no-coarse] [--dvp-timeout S] [--stand-in] [--agreement]
[--no-oracle] [--cpu] [--corpus DIR]`` (``--max-holes 0``: the corpus only). A CoarseView that
times out keeps computing in TechDraw's thread and makes the next ones time out too: on the
corpus, run with ``--no-coarse``.

Parts: every part of the shared corpus (the two assemblies that reference other files are
skipped) and a generated plate with 50, 100, 200, 400 and 800 filleted through holes. Views:
front, top, side and isometric. All four methods run in this one process, one after the
other on the same solid and view; DrawViewPart's clock stops when its edges are there.
The table gives seconds per view and the ratios projectEx/ours and DrawViewPart/ours; the
summary gives the median view's ratios and each method's growth exponent in the number of
faces (least-squares slope of log time over log faces, 100 to 800 holes, summed over the
four views). "ours model s" is the one-off cost of our neutral model (adapter, face meshes,
the core's view-independent set-up); "ours_with_model" spreads it over the four views.

The oracle (``algorithms.hidden_lines.oracle``, independent of our core) judges ours and
projectEx as a drawing compares them: the share of each one's visible and hidden length it
confirms, the model lines it finds that each lacks (mm), and its own seconds per view;
"ours~pEx" is the two projections' agreement (the least share both ways) and "drawn" whose
lines the drawing's policy (``algorithms.decisions.line_policy``) would draw. The oracle's
summary counts the corpus views and the plates apart, and lists, for every view where it
confirms less than 99.5% of ours, the longest runs it finds wrong or missing.

"ours" is our core (``algorithms.hidden_lines.core.project``) when it is there; until then the
column is blank, or with ``--stand-in`` projectEx stands in and the column says so.
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time

from supermodel_wb.freecad_env import ensure_module_paths

ensure_module_paths()

import FreeCAD  # noqa: E402
import Part  # noqa: E402

from algorithms.decisions.line_policy import CONFIRMED_NEEDED, choose_lines  # noqa: E402
from algorithms.drawing.primitives import LineKind, Projection  # noqa: E402
from algorithms.drawing.views import standard_views  # noqa: E402
from algorithms.hidden_lines.agreement import agreement  # noqa: E402
from supermodel_wb.crosscheck import (  # noqa: E402
    DrawViewPartSession,
    default_ours,
    projectex_stand_in,
)
from algorithms.hidden_lines.view_lines import agreement_shares, as_drawn  # noqa: E402
from supermodel_wb.errors import SuperModelError  # noqa: E402
from supermodel_wb.loaders import load_part  # noqa: E402
from supermodel_wb.objects import largest_solid  # noqa: E402
from supermodel_wb.oracle_input import OracleSolid  # noqa: E402
from supermodel_wb.projection import project_view  # noqa: E402
from tests.corpus import corpus_folder_or_exit, is_assembly, step_files  # noqa: E402

HOLE_COUNTS = (50, 100, 200, 400, 800)
QUICK_HOLE_COUNTS = (50, 100, 200)
GROWTH_RANGE = (100, 800)
METHODS = ("ours", "projectex", "dvp_exact", "dvp_coarse")
HOLE_RADIUS, FILLET_RADIUS, PITCH, THICKNESS = 3.0, 1.0, 10.0, 8.0
#: Runs listed per view where the oracle faults ours.
FINDINGS_PER_VIEW = 4


def holed_plate(holes: int) -> Part.Shape:
    """A plate with ``holes`` through holes on a near-square grid, their top edges
    filleted: one cut by the compound of all the cylinders (they do not overlap, so no
    fuse is needed), then one fillet of all the top circles (toroidal faces, as a CAD
    fillet leaves)."""
    columns = math.ceil(math.sqrt(holes))
    rows = math.ceil(holes / columns)
    plate = Part.makeBox(columns * PITCH, rows * PITCH, THICKNESS)
    cylinders = [Part.makeCylinder(HOLE_RADIUS, THICKNESS + 2, FreeCAD.Vector(
        (index % columns + 0.5) * PITCH, (index // columns + 0.5) * PITCH, -1))
        for index in range(holes)]
    drilled = plate.cut(Part.makeCompound(cylinders))
    rims = [e for e in drilled.Edges if isinstance(e.Curve, Part.Circle)
            and abs(e.Curve.Center.z - THICKNESS) < 1e-6]
    return drilled.makeFillet(FILLET_RADIUS, rims).Solids[0]


def corpus_files(folder: str | None) -> list[str]:
    """The corpus's single parts (``folder``, else the corpus found as the tests find it)."""
    return [f for f in step_files(corpus_folder_or_exit(folder)) if not is_assembly(f)]


#: The clock the timings read: wall time, or with ``--cpu`` this process's CPU time (on a
#: machine shared with other work, wall time counts theirs too; projectEx and our core
#: both compute in this thread).
_clock = time.perf_counter


def _timed(action, *args):
    started = _clock()
    result = action(*args)
    return result, _clock() - started


def _min_share(a, b) -> float:
    shares = []
    for kind in (LineKind.VISIBLE, LineKind.HIDDEN):
        found = agreement(a, b, kind)
        shares += [found.a_in_b.share, found.b_in_a.share]
    return min(shares)


def bench_solid(name: str, solid: Part.Shape, ours_factory, args) -> list[dict]:
    """One row per view: seconds per method (None when not run), and the oracle's shares."""
    specs = standard_views(Projection.FIRST_ANGLE, pictorial=True)
    projector, model_s = None, None
    if ours_factory is not None:
        projector, model_s = _timed(ours_factory, solid)
    judge, oracle_setup_s = (_timed(OracleSolid, solid) if args.oracle else (None, None))
    rows = []
    with DrawViewPartSession(solid, wait_s=args.dvp_timeout) as session:
        for spec in specs:
            row = {"part": name, "faces": len(solid.Faces), "view": spec.name,
                   "model_s": model_s}
            theirs, row["projectex"] = _timed(project_view, solid, spec, True)
            mine = None
            if projector:
                mine, row["ours"] = _timed(projector, spec)
            else:
                row["ours"] = None
            if judge is not None:
                row.update(_oracle_columns(judge, spec, mine, theirs.curves,
                                           oracle_setup_s / len(specs)))
            row["dvp_exact"] = row["dvp_coarse"] = row["agreement"] = None
            if args.drawviewpart:
                exact, row["dvp_exact"] = _drawviewpart(session, spec, False)
                if args.coarse:
                    _, row["dvp_coarse"] = _drawviewpart(session, spec, True)
                if args.agreement and exact is not None:
                    row["agreement"] = _min_share(theirs.curves, exact)
            if row["ours"] is not None:
                row["ours_with_model"] = row["ours"] + model_s / len(specs)
            rows.append(row)
            print(_row_text(row), flush=True)
    return rows


def _oracle_columns(judge: OracleSolid, spec, mine, theirs: list, setup_share_s: float) -> dict:
    """The oracle's shares and missing length for ours and projectEx, as drawn (superposed
    lines merged, TechDraw's lines on our tangent edges left out), and its seconds."""
    started = time.perf_counter()
    ours_curves = list(getattr(mine, "curves", mine or []))
    tangent = list(getattr(mine, "tangent_curves", ()))
    drawn_ours, drawn_theirs = as_drawn(ours_curves, tangent, theirs)
    view = judge.view(spec)
    columns = {}
    verdicts = {}
    for name, curves in (("ours", drawn_ours if mine is not None else None),
                         ("pex", drawn_theirs)):
        verdict = verdicts[name] = None if curves is None else view.judge(curves)
        columns[f"{name}_visible_ok"] = None if verdict is None else verdict.visible_correct
        columns[f"{name}_hidden_ok"] = None if verdict is None else verdict.hidden_correct
        columns[f"{name}_missing"] = None if verdict is None else verdict.missing
    columns["oracle_s"] = time.perf_counter() - started + setup_share_s
    columns["oracle_rays"] = view.rays
    if mine is not None:
        shares = [v for kind in (LineKind.VISIBLE, LineKind.HIDDEN)
                  for v in agreement_shares(drawn_ours, drawn_theirs, kind).values()
                  if v is not None]
        columns["agree"] = min(shares, default=1.0)
        decision = choose_lines(spec.name, columns["agree"], verdicts["ours"],
                                verdicts["pex"], True)
        columns["drawn"] = decision.evidence["drawn"]
        columns["ours_runs"] = [("wrong", d) for d in verdicts["ours"].wrong] \
            + [("missed", d) for d in verdicts["ours"].missed]
    return columns


def _drawviewpart(session: DrawViewPartSession, spec, coarse: bool):
    """(curves, seconds), or (None, None) when DrawViewPart gives up or times out."""
    try:
        return session.project(spec, coarse=coarse)
    except TimeoutError as error:
        print(f"|  {error} | | | | | | | | |", flush=True)
        return None, None


def _seconds(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def _ratio(top: float | None, bottom: float | None) -> str:
    return "-" if top is None or not bottom else f"{top / bottom:.2f}"


def _row_text(row: dict) -> str:
    cells = [row["part"][:44], str(row["faces"]), row["view"], _seconds(row["model_s"])]
    cells += [_seconds(row[m]) for m in METHODS]
    cells += [_ratio(row["projectex"], row["ours"]), _ratio(row["dvp_exact"], row["ours"])]
    if row.get("agreement") is not None:
        cells.append(f"{100 * row['agreement']:.2f}%")
    if "oracle_s" in row:
        for name in ("ours", "pex"):
            cells += [_percent(row[f"{name}_visible_ok"]), _percent(row[f"{name}_hidden_ok"]),
                      "-" if row[f"{name}_missing"] is None else f"{row[f'{name}_missing']:.2f}"]
        cells.append(_seconds(row["oracle_s"]))
        if "agree" in row:
            cells += [_percent(row["agree"]), row["drawn"]]
    return "| " + " | ".join(cells) + " |"


def _percent(share: float | None) -> str:
    return "-" if share is None else f"{100 * share:.2f}%"


def _confirmed(row: dict, name: str) -> bool:
    """Whether the oracle confirms CONFIRMED_NEEDED of the visible and hidden length."""
    return all(row[f"{name}_{k}"] is None or row[f"{name}_{k}"] >= CONFIRMED_NEEDED
               for k in ("visible_ok", "hidden_ok"))


def oracle_summary(rows: list[dict]) -> list[str]:
    """Per group of views (the corpus, the plates): median over views of each oracle
    figure, and the views where both shares (those that exist) are at least
    CONFIRMED_NEEDED; then the longest runs where the oracle faults ours."""
    judged = [r for r in rows if "oracle_s" in r]
    if not judged:
        return []
    lines = ["", f"| views | oracle on | median visible confirmed | median hidden confirmed | "
             f"median missing mm | views >= {100 * CONFIRMED_NEEDED:g}% | drawn by the policy |",
             "|---|---|---:|---:|---:|---:|---:|"]
    groups = (("corpus", [r for r in judged if not r["part"].startswith("plate ")]),
              ("plates", [r for r in judged if r["part"].startswith("plate ")]))
    for group, members in groups:
        for name, label in (("ours", "ours"), ("pex", "TechDraw projectEx")):
            present = [r for r in members if r[f"{name}_missing"] is not None]
            if not present:
                continue
            medians = []
            for key in ("visible_ok", "hidden_ok", "missing"):
                values = [r[f"{name}_{key}"] for r in present if r[f"{name}_{key}"] is not None]
                medians.append(statistics.median(values) if values else None)
            good = sum(_confirmed(r, name) for r in present)
            drawn = sum(r.get("drawn") == ("ours" if name == "ours" else "techdraw")
                        for r in present)
            lines.append(f"| {group} | {label} | {_percent(medians[0])} | "
                         f"{_percent(medians[1])} | "
                         f"{'-' if medians[2] is None else f'{medians[2]:.2f}'} | "
                         f"{good} of {len(present)} | {drawn} |")
    times = [r["oracle_s"] for r in judged]
    lines.append(f"\noracle seconds per view (its set-up shared over the views): median "
                 f"{statistics.median(times):.2f}, max {max(times):.2f}")
    faulted = [r for r in judged if r.get("ours_runs") is not None and not _confirmed(r, "ours")]
    if faulted:
        lines += ["", "Where the oracle faults ours (longest runs: wrong = drawn but "
                  "contradicted, missed = a model line not drawn; kind as drawn or as the "
                  "oracle says; view-plane mm):", "",
                  "| part | view | ours vis ok | ours hid ok | run | kind | mm | source | "
                  "middle (view mm) |", "|---|---|---:|---:|---|---|---:|---|---|"]
        for r in faulted:
            runs = sorted(r["ours_runs"], key=lambda pair: -pair[1].length)
            for what, run in runs[:FINDINGS_PER_VIEW]:
                lines.append(f"| {r['part'][:44]} | {r['view']} | "
                             f"{_percent(r['ours_visible_ok'])} | {_percent(r['ours_hidden_ok'])}"
                             f" | {what} | {run.kind.value} | {run.length:.2f} | {run.source} | "
                             f"({run.middle[0]:.1f}, {run.middle[1]:.1f}) |")
    return lines


def growth_exponent(faces: list[int], seconds: list[float]) -> float | None:
    """Least-squares slope of log(seconds) over log(faces); None with fewer than 2 points."""
    pairs = [(math.log(f), math.log(s)) for f, s in zip(faces, seconds) if s and s > 0]
    if len(pairs) < 2:
        return None
    mx = statistics.fmean(p[0] for p in pairs)
    my = statistics.fmean(p[1] for p in pairs)
    sxx = sum((x - mx) ** 2 for x, _ in pairs)
    return sum((x - mx) * (y - my) for x, y in pairs) / sxx if sxx else None


def summary(rows: list[dict], hole_rows: dict[int, list[dict]]) -> list[str]:
    in_range = sorted(n for n in hole_rows if GROWTH_RANGE[0] <= n <= GROWTH_RANGE[1])
    span = f"{in_range[0]}-{in_range[-1]}" if in_range else "none"
    lines = ["", "| method | median s per view | median ratio to ours | growth exponent "
             f"({span} holes) |", "|---|---:|---:|---:|"]
    for method in ("ours_with_model",) + METHODS:
        times = [r[method] for r in rows if r.get(method) is not None]
        ratios = [r[method] / r["ours"] for r in rows if r.get(method) is not None and r["ours"]]
        faces = [hole_rows[n][0]["faces"] for n in in_range]
        totals = [sum(r.get(method) or 0.0 for r in hole_rows[n]) for n in in_range]
        exponent = growth_exponent(faces, totals) if all(totals) else None
        lines.append(f"| {method} | {_seconds(statistics.median(times) if times else None)} | "
                     f"{'-' if not ratios else f'{statistics.median(ratios):.2f}'} | "
                     f"{'-' if exponent is None else f'{exponent:.2f}'} |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="hlr.py", description=__doc__.split("\n")[0])
    parser.add_argument("--corpus", help="the corpus folder (default: $SUPERMODEL_CORPUS, "
                                         "else ../shared/corpus beside the repository)")
    parser.add_argument("--quick", action="store_true",
                        help=f"holes {', '.join(map(str, QUICK_HOLE_COUNTS))} only, no corpus")
    parser.add_argument("--max-holes", type=int, default=max(HOLE_COUNTS))
    parser.add_argument("--no-corpus", action="store_true")
    parser.add_argument("--cpu", action="store_true",
                        help="time in this process's CPU seconds instead of wall seconds")
    parser.add_argument("--no-drawviewpart", dest="drawviewpart", action="store_false")
    parser.add_argument("--no-coarse", dest="coarse", action="store_false",
                        help="leave out DrawViewPart's CoarseView")
    parser.add_argument("--dvp-timeout", type=float, default=600.0,
                        help="seconds to wait for one DrawViewPart before giving it up")
    parser.add_argument("--stand-in", action="store_true",
                        help="time projectEx in the ours column when our core is missing")
    parser.add_argument("--no-oracle", dest="oracle", action="store_false",
                        help="leave out the oracle's verdict on ours and projectEx")
    parser.add_argument("--agreement", action="store_true",
                        help="add the smallest projectEx/DrawViewPart share per view")
    args = parser.parse_args(argv)
    if args.cpu:
        global _clock
        _clock = time.process_time

    ours_factory, label = default_ours()
    if ours_factory is None and args.stand_in:
        ours_factory, label = projectex_stand_in, "STAND-IN: projectEx, not our core"
    print(f"ours = {label or 'none (algorithms.hidden_lines.project is not there yet)'}")
    oracle_head = (" ours vis ok | ours hid ok | ours missing mm | pEx vis ok | pEx hid ok | "
                   "pEx missing mm | oracle s | ours~pEx | drawn |") if args.oracle else ""
    print("| part | faces | view | ours model s | ours s | projectEx s | DVP exact s | "
          "DVP coarse s | pEx/ours | DVP/ours |" + (" pEx~DVP |" if args.agreement else "")
          + oracle_head)
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|" + ("---:|" if args.agreement else "")
          + ("---:|" * 8 + "---|" if args.oracle else ""))
    rows, hole_rows = [], {}
    counts = QUICK_HOLE_COUNTS if args.quick else HOLE_COUNTS
    for holes in [n for n in counts if n <= args.max_holes]:
        solid, build_s = _timed(holed_plate, holes)
        print(f"|  plate, {holes} holes built in {build_s:.1f} s | | | | | | | | |", flush=True)
        hole_rows[holes] = bench_solid(f"plate {holes} holes", solid, ours_factory, args)
        rows += hole_rows[holes]
    if not (args.quick or args.no_corpus):
        for path in corpus_files(args.corpus):
            try:
                part = load_part(path)
            except SuperModelError as error:
                print(f"| {os.path.basename(path)} | refused: {error} |")
                continue
            try:
                solid, _ = largest_solid(part.obj.Shape)
                rows += bench_solid(part.name, solid, ours_factory, args)
            except Exception as error:  # noqa: BLE001  (one part failing must not end the run)
                print(f"| {part.name} | failed: {type(error).__name__}: {error} |")
            finally:
                FreeCAD.closeDocument(part.doc.Name)
    print("\n".join(summary(rows, hole_rows) + oracle_summary(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
