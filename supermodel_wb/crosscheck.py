"""Cross-check a hidden-line projection against TechDraw's two (issue 3).

For a solid and a list of views, three projections of each view are compared, per line
kind, with :func:`algorithms.hidden_lines.agreement.agreement` at 0.05 mm (1:1), as a drawing shows
them (:func:`algorithms.hidden_lines.view_lines.as_drawn`: superposed lines merged, TechDraw's lines on our
tangent edges left out), which is also how the drawing decides whose lines to draw:

* *ours*: a pluggable projector, by default our core (``algorithms.hidden_lines.core.project``
  on the neutral model); ``None`` leaves the ours columns blank;
* *projectEx*: ``TechDraw.projectEx`` in our view frame (:func:`.projection.project_view`),
  "theirs" in the report;
* *DrawViewPart*: a real TechDraw view on a throwaway page, exact hidden-line removal at
  scale 1, read back with ``getVisibleEdges``/``getHiddenEdges``.

With ``oracle``, each view's ours and projectEx (as drawn) are also judged by the
independent oracle (:mod:`algorithms.hidden_lines.oracle`): the share of each one's visible
and hidden length it confirms and the length of model lines it misses (issue 15).

DrawViewPart's edges are centred on the centre of the shape's box in the view and have y
pointing down (FreeCAD 0.20). Where the model origin lands is asked of TechDraw itself: a
cosmetic vertex made at the origin (``makeCosmeticVertex3d``) reads back as the origin's
place in the centred frame with y up. So a DrawViewPart point (x, y) is (x - ox, -y - oy)
in our frame, with (ox, oy) that vertex; no alignment to projectEx is involved.
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

import FreeCAD
import Part

from algorithms.drawing.primitives import Arc, Curve, Line, LineKind, Polyline, Projection
from algorithms.drawing.views import ViewSpec, standard_views, view_frame
from algorithms.hidden_lines.view_lines import as_drawn
from algorithms.hidden_lines.agreement import DEFAULT_TOLERANCE, Agreement, agreement
from algorithms.hidden_lines.oracle import ProjectionVerdict
from algorithms.output.overlay import OverlayLayer, overlay_svg

from .oracle_input import OracleSolid
from .projection import project_view
from .techdraw_page import model_origin_in_view, template_path

__all__ = [
    "ViewProjector", "OursFactory", "core_projector", "projectex_stand_in",
    "crosscheck_views", "drawviewpart_curves", "DrawViewPartSession", "ViewCheck",
    "crosscheck", "hlr_summary", "write_overlays",
]

#: Given one view, the curves (view frame, model mm at 1:1, kinds VISIBLE/HIDDEN), or a
#: result with ``curves`` and ``tangent_curves`` as our core gives.
ViewProjector = Callable[[ViewSpec], Sequence[Curve]]
#: Given a solid, its projector (builds whatever it needs, e.g. the neutral model, once).
OursFactory = Callable[[Part.Shape], ViewProjector]

KINDS = (("visible", LineKind.VISIBLE), ("hidden", LineKind.HIDDEN))
OURS_COLOUR, THEIRS_COLOUR, DRAWVIEWPART_COLOUR = "#1f5fbf", "#e07000", "#2a9d3a"
#: DrawViewPart's B-spline and ellipse edges are sampled this finely (fraction of the
#: tolerance), so sampling never shows as disagreement.
_DISCRETISE_FRACTION = 0.05
_WAIT_S = 600.0
#: The six principal directions not already among the drawing's views are added as these.
_PRINCIPAL = (
    ("Front", (0.0, -1.0, 0.0)), ("Rear", (0.0, 1.0, 0.0)),
    ("Top", (0.0, 0.0, 1.0)), ("Bottom", (0.0, 0.0, -1.0)),
    ("Left", (-1.0, 0.0, 0.0)), ("Right", (1.0, 0.0, 0.0)),
)


def core_projector(solid: Part.Shape) -> ViewProjector:
    """Our hidden-line core on ``solid``'s neutral model (built once)."""
    from algorithms.hidden_lines.core import HiddenLineCore

    from .adapter import model_for_hidden_lines

    core = HiddenLineCore(model_for_hidden_lines(solid))  # depth queries need face meshes
    return lambda spec: core.project(spec, hidden=True)


def projectex_stand_in(solid: Part.Shape) -> ViewProjector:
    """projectEx standing in for our core (to exercise the harness; agreement is trivially 1)."""
    return lambda spec: project_view(solid, spec, hidden=True).curves


def default_ours() -> tuple[OursFactory | None, str | None]:
    """(our core's factory, its label), or (None, None) while ``algorithms.hidden_lines.core``
    has no ``project``."""
    try:
        from algorithms.hidden_lines.core import HiddenLineCore  # noqa: F401
    except ImportError:
        return None, None
    return core_projector, "ours"


def crosscheck_views(projection: Projection = Projection.FIRST_ANGLE) -> list[ViewSpec]:
    """The drawing's views, then whichever of the six principal views they lack."""
    specs = standard_views(projection, pictorial=True)
    have = {tuple(round(v, 9) for v in s.direction) for s in specs}
    names = {s.name for s in specs}
    for name, direction in _PRINCIPAL:
        if direction in have or name in names:
            continue
        hint = (0.0, 1.0, 0.0) if abs(direction[2]) > 0.5 else (0.0, 0.0, 1.0)
        d, right, up = view_frame(direction, hint)
        specs.append(ViewSpec(name, specs[0].kind, d, right, up))
    return specs


def _timed(action, *args):
    started = time.perf_counter()
    result = action(*args)
    return result, time.perf_counter() - started


class DrawViewPartSession:
    """A throwaway document with ``solid`` and a page on our template, for DrawViewParts.

    Use as a context manager; the document is closed on exit.
    """

    def __init__(self, solid: Part.Shape, tolerance: float = DEFAULT_TOLERANCE,
                 wait_s: float = _WAIT_S) -> None:
        self.solid, self.tolerance, self.wait_s = solid, tolerance, wait_s
        self.doc = None
        self._count = 0

    def __enter__(self) -> "DrawViewPartSession":
        self.doc = FreeCAD.newDocument("SuperModelCrosscheck")
        self.doc.UndoMode = 0
        self.feature = self.doc.addObject("Part::Feature", "Solid")
        self.feature.Shape = self.solid
        self.page = self.doc.addObject("TechDraw::DrawPage", "Page")
        template = self.doc.addObject("TechDraw::DrawSVGTemplate", "Template")
        template.Template = template_path("A3", "first")
        self.page.Template = template
        self.doc.recompute()
        return self

    def __exit__(self, *exc) -> None:
        if self.doc is not None and self.doc.Name in FreeCAD.listDocuments():
            FreeCAD.closeDocument(self.doc.Name)
        self.doc = None

    def project(self, spec: ViewSpec, coarse: bool = False) -> tuple[list[Curve], float]:
        """The view's curves in our frame and the seconds TechDraw took (recompute until
        the edges are there). The view is removed afterwards."""
        self._count += 1
        view = self.doc.addObject("TechDraw::DrawViewPart", f"View{self._count}")
        self.page.addView(view)
        view.Source = [self.feature]
        view.Direction = FreeCAD.Vector(*spec.direction)
        view.XDirection = FreeCAD.Vector(*spec.right)
        view.ScaleType = "Custom"
        view.Scale = 1.0
        view.HardHidden = True
        view.SmoothVisible = False
        view.SeamVisible = False
        view.CoarseView = coarse
        started = time.perf_counter()
        self.doc.recompute()
        while not view.getVisibleEdges():
            if time.perf_counter() - started > self.wait_s:
                raise TimeoutError(f"DrawViewPart did not project {spec.name} in "
                                   f"{self.wait_s:.0f} s")
            time.sleep(0.01)
        elapsed = time.perf_counter() - started
        curves = drawviewpart_curves(view, self.tolerance * _DISCRETISE_FRACTION)
        self.page.removeView(view)
        self.doc.removeObject(view.Name)
        return curves, elapsed


def drawviewpart_curves(view, deflection: float) -> list[Curve]:
    """A computed DrawViewPart's visible and hidden edges in our view frame at 1:1."""
    scale = float(view.Scale)
    ox, oy = model_origin_in_view(view)

    def to_ours(p) -> tuple[float, float]:
        return ((float(p.x) - ox) / scale, (-float(p.y) - oy) / scale)

    curves: list[Curve] = []
    for edges, kind in ((view.getVisibleEdges(), LineKind.VISIBLE),
                        (view.getHiddenEdges(), LineKind.HIDDEN)):
        curves += [_edge_curve(edge, kind, to_ours, deflection * scale, scale) for edge in edges]
    return [c for c in curves if c is not None]


def _edge_curve(edge, kind: LineKind, to_ours, deflection: float, scale: float):
    """One 2D TechDraw edge as a curve of ours: lines and circles exact, the rest sampled."""
    name = type(edge.Curve).__name__
    first, last = edge.valueAt(edge.FirstParameter), edge.valueAt(edge.LastParameter)
    if name in ("Line", "LineSegment"):
        return Line(to_ours(first), to_ours(last), kind)
    if name == "Circle":
        centre = to_ours(edge.Curve.Center)
        radius = float(edge.Curve.Radius) / scale
        if edge.Closed:
            return Arc(centre, radius, 0.0, 360.0, kind)
        middle = to_ours(edge.valueAt((edge.FirstParameter + edge.LastParameter) / 2))
        a, m, b = to_ours(first), middle, to_ours(last)
        angles = [math.degrees(math.atan2(p[1] - centre[1], p[0] - centre[0])) for p in (a, b)]
        ccw = (m[0] - a[0]) * (b[1] - a[1]) - (m[1] - a[1]) * (b[0] - a[0]) > 0
        start, end = angles if ccw else angles[::-1]
        return Arc(centre, radius, start, end, kind)
    points = [to_ours(p) for p in edge.discretize(Deflection=deflection)]
    return Polyline(tuple(points), kind) if len(points) >= 2 else None


@dataclass
class ViewCheck:
    """The three projections of one view, their agreements and times."""

    spec: ViewSpec
    ours: list[Curve] | None
    projectex: list[Curve]
    drawviewpart: list[Curve] | None
    time_ours_s: float | None
    time_projectex_s: float
    time_drawviewpart_s: float | None
    agreements: dict[str, dict[str, Agreement]] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    #: The oracle's verdict on "ours" and "techdraw" (projectEx); empty when not asked.
    oracle: dict[str, ProjectionVerdict | None] = field(default_factory=dict)
    oracle_figures: dict = field(default_factory=dict)

    def _shares(self, pair: str, a: str, b: str) -> dict:
        result = {}
        for kind_name, _ in KINDS:
            found = self.agreements.get(pair, {}).get(kind_name)
            result[kind_name] = {
                f"{a}_in_{b}": None if found is None else round(found.a_in_b.share, 6),
                f"{b}_in_{a}": None if found is None else round(found.b_in_a.share, 6),
                f"{a}_length": None if found is None else round(found.a_in_b.total_length, 3),
                f"{b}_length": None if found is None else round(found.b_in_a.total_length, 3),
            }
        return result

    def largest_disagreements(self, count: int = 5) -> list[dict]:
        """The longest runs of any pair and direction, as dicts naming pair and direction."""
        runs = []
        for pair, kinds in self.agreements.items():
            a, b = pair.split("-")
            for found in kinds.values():
                runs += [(d, f"{a} not in {b}") for d in found.a_in_b.disagreements]
                runs += [(d, f"{b} not in {a}") for d in found.b_in_a.disagreements]
        runs.sort(key=lambda r: -r[0].length)
        return [dict(r[0].as_dict(), which=r[1]) for r in runs[:count]]

    def as_dict(self) -> dict:
        """The report record (the documented keys first; shares as fractions)."""
        main = self._shares("ours-theirs", "ours", "theirs")
        record = {
            "name": self.spec.name,
            "direction": [round(v, 6) for v in self.spec.direction],
            "visible": main["visible"],
            "hidden": main["hidden"],
            "time_ours_s": _round(self.time_ours_s),
            "time_projectex_s": _round(self.time_projectex_s),
            "time_drawviewpart_s": _round(self.time_drawviewpart_s),
            "ours_vs_drawviewpart": self._shares("ours-drawviewpart", "ours", "drawviewpart"),
            "projectex_vs_drawviewpart": self._shares("projectex-drawviewpart", "projectex",
                                                      "drawviewpart"),
            "largest_disagreements": self.largest_disagreements(),
        }
        if self.oracle:
            record["oracle"] = {
                name: None if verdict is None else verdict.as_dict()
                for name, verdict in self.oracle.items()}
            record["oracle"].update(self.oracle_figures)
        if self.warnings:
            record["warnings"] = list(self.warnings)
        return record


def _round(value: float | None) -> float | None:
    return None if value is None else round(value, 4)


def _compare(a: list[Curve] | None, b: list[Curve] | None,
             tolerance: float) -> dict[str, Agreement]:
    if a is None or b is None:
        return {}
    return {name: agreement(a, b, kind, tolerance) for name, kind in KINDS}


def crosscheck(solid: Part.Shape, specs: list[ViewSpec], ours: OursFactory | None = None,
               tolerance: float = DEFAULT_TOLERANCE, drawviewpart: bool = True,
               projected: dict[str, list[Curve]] | None = None,
               oracle: bool = False) -> list[ViewCheck]:
    """Project every view three ways and compare them (see the module docstring).

    ``ours`` is a factory (e.g. :func:`core_projector`); None leaves ours out.
    ``projected`` gives projectEx curves already made (by view name), whose time is then
    not measured. ``drawviewpart`` False skips TechDraw's page view (the slow one).
    ``oracle`` also judges ours and projectEx (as drawn) with the independent oracle
    (:mod:`algorithms.hidden_lines.oracle`, fed by :mod:`.oracle_input`).
    """
    judge, oracle_setup_s = None, None
    if oracle:
        judge, oracle_setup_s = _timed(OracleSolid, solid, None, tolerance)
    projector = None
    if ours is not None:
        try:
            projector = ours(solid)
        except Exception as error:  # noqa: BLE001  (a core under test may fail)
            failure = f"ours could not start: {type(error).__name__}: {error}"
    checks = []
    session = DrawViewPartSession(solid, tolerance) if drawviewpart else None
    if session is not None:
        session.__enter__()
    try:
        for spec in specs:
            warnings = [failure] if ours is not None and projector is None else []
            if projected is not None and spec.name in projected:
                theirs, time_theirs = list(projected[spec.name]), None
            else:
                result, time_theirs = _timed(project_view, solid, spec, True)
                theirs = list(result.curves)
                if result.warning:
                    warnings.append(result.warning)
            mine, time_mine, tangent = (None, None, [])
            if projector is not None:
                try:
                    mine, time_mine = _timed(projector, spec)
                    tangent = list(getattr(mine, "tangent_curves", ()))
                    mine = list(getattr(mine, "curves", mine))
                except Exception as error:  # noqa: BLE001  (a core under test may fail)
                    mine, time_mine = None, None
                    warnings.append(f"ours failed on {spec.name}: "
                                    f"{type(error).__name__}: {error}")
            dvp, time_dvp = (None, None)
            if session is not None:
                dvp, time_dvp = session.project(spec)
            drawn_mine, theirs, dvp = as_drawn(mine or [], tangent, theirs, dvp)
            mine = None if mine is None else drawn_mine
            check = ViewCheck(spec, mine, theirs, dvp, time_mine, time_theirs, time_dvp,
                              warnings=warnings)
            check.agreements = {
                "ours-theirs": _compare(mine, theirs, tolerance),
                "ours-drawviewpart": _compare(mine, dvp, tolerance),
                "projectex-drawviewpart": _compare(theirs, dvp, tolerance),
            }
            check.agreements = {k: v for k, v in check.agreements.items() if v}
            if judge is not None:
                _judge_view(check, judge, oracle_setup_s / len(specs))
            checks.append(check)
    finally:
        if session is not None:
            session.__exit__(None, None, None)
    return checks


def _judge_view(check: ViewCheck, judge: OracleSolid, setup_share_s: float) -> None:
    """The oracle's verdict on both projections of ``check``'s view, and its own figures
    (its seconds for the view, with its share of the solid's set-up)."""
    started = time.perf_counter()
    view = judge.view(check.spec)
    check.oracle = {"ours": None if check.ours is None else view.judge(check.ours),
                    "techdraw": view.judge(check.projectex)}
    check.oracle_figures = dict(view.figures(), time_s=round(
        time.perf_counter() - started + setup_share_s, 4), deflection_mm=judge.deflection)


def hlr_summary(solid: Part.Shape, specs: list[ViewSpec],
                projected: dict[str, list[Curve]] | None = None,
                ours: OursFactory | None = None, drawviewpart: bool = False,
                tolerance: float = DEFAULT_TOLERANCE) -> dict[str, dict]:
    """``hlr`` for report.json: per view name, agreement and times.

    Pass the projectEx curves the drawing already has as ``projected`` to avoid projecting
    twice. ``ours`` defaults to our core when it is there (else the ours shares are None);
    ``drawviewpart`` adds TechDraw's page-view projection (seconds per view, or minutes on
    big parts).
    """
    label = None
    if ours is None:
        ours, label = default_ours()
    summary = {}
    for check in crosscheck(solid, specs, ours, tolerance, drawviewpart, projected):
        record = check.as_dict()
        entry = {k: record[k] for k in ("visible", "hidden", "time_ours_s", "time_projectex_s",
                                        "time_drawviewpart_s")}
        entry["tolerance_mm"] = tolerance
        entry["ours"] = label or ("pluggable" if ours is not None else None)
        if drawviewpart:
            entry["projectex_vs_drawviewpart"] = record["projectex_vs_drawviewpart"]
            entry["ours_vs_drawviewpart"] = record["ours_vs_drawviewpart"]
        entry["largest_disagreements"] = record["largest_disagreements"][:3]
        summary[check.spec.name] = entry
    return summary


def _share_text(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.2f}%"


def write_overlays(checks: list[ViewCheck], out_dir: str, ours_label: str = "ours",
                   png: bool = True) -> list[str]:
    """Overlay SVGs (and PNGs) per view in ``out_dir``: NAME is ours against projectEx, and
    projectEx against DrawViewPart is NAME-techdraw (or NAME when there is no ours).
    Returns the paths written."""
    from .rendering import svg_to_png

    os.makedirs(out_dir, exist_ok=True)
    written = []
    for check in checks:
        pictures = []
        if check.ours is not None:
            pictures.append(("", "ours-theirs", [
                OverlayLayer(f"{ours_label} (wide)", OURS_COLOUR, tuple(check.ours)),
                OverlayLayer("TechDraw projectEx (thin)", THEIRS_COLOUR, tuple(check.projectex))],
                (ours_label, "projectEx")))
        if check.drawviewpart is not None:
            pictures.append(("-techdraw" if pictures else "", "projectex-drawviewpart", [
                OverlayLayer("TechDraw projectEx (wide)", THEIRS_COLOUR, tuple(check.projectex)),
                OverlayLayer("TechDraw DrawViewPart (thin)", DRAWVIEWPART_COLOUR,
                             tuple(check.drawviewpart))], ("projectEx", "DrawViewPart")))
        for suffix, pair, layers, names in pictures:
            written += _write_overlay(check, os.path.join(out_dir, check.spec.name + suffix),
                                      pair, layers, names, png, svg_to_png)
        for name, verdict in check.oracle.items():
            if verdict is not None:
                written += _write_oracle_overlay(check, name, verdict, out_dir, png, svg_to_png)
    return written


def _write_oracle_overlay(check: ViewCheck, name: str, verdict: ProjectionVerdict,
                          out_dir: str, png: bool, svg_to_png) -> list[str]:
    """NAME-oracle-ours / NAME-oracle-techdraw: the projection, with the runs the oracle
    contradicts and the model lines it does not draw ringed."""
    curves = check.ours if name == "ours" else check.projectex
    colour = OURS_COLOUR if name == "ours" else THEIRS_COLOUR
    label = "ours" if name == "ours" else "TechDraw projectEx"
    notes = [f"oracle: visible {_share_text(verdict.visible_correct)} confirmed, hidden "
             f"{_share_text(verdict.hidden_correct)} confirmed, missing "
             f"{verdict.missing:.2f} mm (visible {verdict.missing_visible:.2f}, hidden "
             f"{verdict.missing_hidden:.2f})",
             "ringed: drawn lines the oracle finds wrong, and model lines not drawn "
             "(kind = what the oracle says)", "hidden lines dashed"]
    highlights = sorted(verdict.wrong + verdict.missed, key=lambda d: -d.length)
    svg = overlay_svg([OverlayLayer(label, colour, tuple(curves))],
                      f"{check.spec.name}: the oracle on {label}", notes, highlights[:12])
    stem = os.path.join(out_dir, f"{check.spec.name}-oracle-{name}")
    return _written(stem, svg, png, svg_to_png)


def _written(stem: str, svg: str, png: bool, svg_to_png) -> list[str]:
    """STEM.svg written (and STEM.png from it with ``png``): the paths written."""
    with open(stem + ".svg", "w", encoding="utf-8") as handle:
        handle.write(svg)
    written = [stem + ".svg"]
    if png:
        svg_to_png(stem + ".svg", stem + ".png")
        written.append(stem + ".png")
    return written


def _write_overlay(check: ViewCheck, stem: str, pair: str, layers: list[OverlayLayer],
                   names: tuple[str, str], png: bool, svg_to_png) -> list[str]:
    """One overlay picture of ``pair``'s two projections, its shares in the legend."""
    found_by_kind = check.agreements.get(pair, {})
    notes, highlights = [], []
    for kind_name, found in found_by_kind.items():
        notes.append(f"{kind_name}: {names[0]} in {names[1]} {_share_text(found.a_in_b.share)}"
                     f", {names[1]} in {names[0]} {_share_text(found.b_in_a.share)}")
        highlights += [d for d in found.a_in_b.disagreements + found.b_in_a.disagreements
                       if d.length > found.tolerance]
    tolerance = next(iter(found_by_kind.values())).tolerance if found_by_kind else None
    notes.append("hidden lines dashed" + (f"; tolerance {tolerance:g} mm" if tolerance else ""))
    highlights.sort(key=lambda d: -d.length)
    svg = overlay_svg(layers, f"{check.spec.name}: {names[0]} vs {names[1]}", notes,
                      highlights[:12])
    return _written(stem, svg, png, svg_to_png)
