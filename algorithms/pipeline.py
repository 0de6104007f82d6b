"""The drawing as a pipeline of stages, each from immutable data to immutable data.

    part ─model─▶ checked model + core ─views─▶ views chosen (A, B, C)
         ─sections─▶ sections (D, E, hatching) ─lines─▶ each view's lines (core ⇄ kernel)
         ─annotations─▶ centre lines, arrows, cutting planes (at a scale)
         ─layout─▶ sheet, scale, places (the views' boxes *with* their annotations, 10.2)
         ─sheet─▶ the drawing (Algorithm F at the scale, titles, letters, title block)

Each stage is a function that can be tested, timed and replaced alone; :func:`draw` runs
them in order and times them. Dimensions (Algorithm J) will be one more annotation stage,
run before the layout, whose room the layout keeps like the arrows'. What needs the CAD
kernel reaches the stages through :class:`algorithms.kernel.Kernel`.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from .annotation.callouts import CalloutStyle
from .annotation.centre_lines import centre_lines, with_centre_marks, with_symmetry_lines
from .annotation.viewing_arrows import (LETTER_GAP_MM, LETTER_HEIGHT_MM, cutting_plane,
                                        room_for_arrow, viewing_arrow)
from .decisions.view_selection import SelectedView, ViewSelection, select_views
from .drawing.primitives import Drawing, Sheet, Text, TitleBlock, View, union_bounds
from .dimensioning.hidden_detail import select_hidden_detail
from .dimensioning.items import DimensionScheme, measure_ends
from .dimensioning.placement import clear_letters, dimension_room, place_dimensions
from .dimensioning.scheme import dimension_scheme
from .dimensioning.shown import shown_points
from .drawing.views import ViewSpec, view_title
from .features.measures import CircleMeasure
from .hidden_lines.core import HiddenLineCore
from .decisions.line_policy import (ORACLE_BUDGET_S, TimeBudget, ViewLines, clarified,
                                    own_or_techdraw)
from .kernel import Kernel
from .model.brep import BRepModel
from .model.history_records import HistoryRecord
from .model.validation import ValidationReport, validate
from .options import DrawingOptions
from .decisions.records import E, DecisionRecord, Lines, SpacePlanning, ViewDecisionRecord
from .output.legibility import Legibility, measure_legibility
from .output.wording import sentence, worded
from .progress import NO_PROGRESS, Progress, StageTimes, counted, one_step
from .sections.plan import DrawnSection, SectionPlan, hatch_alike, plan_sections
from .sheet.layout import (LABEL_ROOM_MM, VIEW_LABEL_GAP, VIEW_LABEL_HEIGHT, Layout, LayoutError,
                           ViewBox, plan_layout)
from .standards import SHEET_SIZES, STANDARD_SCALES, format_scale

__all__ = ["PartToDraw", "ModelStage", "ViewsStage", "LinesStage", "Annotations",
           "SheetStage", "DrawingPlan", "check_model", "choose_views", "plan_view_sections",
           "project_lines", "dimension", "annotate", "lay_out", "compose_sheet", "draw",
           "DRAWING_STAGES"]

#: The stages :func:`draw` runs, in order: the steps of its progress and its timings' keys.
#: The sheet's legibility is measured inside "layout", which may lay it out again larger.
DRAWING_STAGES = ("validate", "view_selection", "sectioning", "project", "dimensioning",
                  "layout")


@dataclass(frozen=True)
class PartToDraw:
    """The pipeline's input: the part's neutral model, its kernel, its faces' function
    classes (None: all Boundaries), its name and label for the title block, and its
    draughting history (10.1: the values the designer typed, which the dimensions state)."""

    model: BRepModel
    kernel: Kernel
    label: str
    name: str
    face_classes: dict[str, str] | None = None
    history: tuple[HistoryRecord, ...] = ()


@dataclass(frozen=True)
class ModelStage:
    """The checked model and our hidden-line core on it (and what building it took)."""

    part: PartToDraw
    validation: ValidationReport
    core: HiddenLineCore
    core_seconds: float
    warnings: tuple[str, ...]


@dataclass(frozen=True)
class ViewsStage:
    """The views to draw, in section where Algorithm D says so: their specs in drawing
    order, the decision behind each, and the sections."""

    selection: ViewSelection
    sections: SectionPlan
    chosen: dict[str, SelectedView]
    specs: tuple[ViewSpec, ...]

    @property
    def sectioned(self) -> dict[str, DrawnSection]:
        return self.sections.by_view()


@dataclass(frozen=True)
class LinesStage:
    """Each view's lines, by view name, and the warnings projecting them gave (the
    kernel's own words, and records of why the kernel's lines are drawn)."""

    lines: dict[str, ViewLines]
    warnings: tuple


@dataclass(frozen=True)
class Annotations:
    """What is drawn on the views besides their lines, at one scale: per view the curves
    (centre lines, viewing arrows, cutting planes) and the letters by the arrows and
    cutting planes as (view, point, letter)."""

    centres: dict[str, tuple] = field(default_factory=dict)
    arrows: dict[str, tuple] = field(default_factory=dict)
    planes: dict[str, tuple] = field(default_factory=dict)
    letters: tuple[tuple[str, tuple[float, float], str], ...] = ()

    def on_parent(self, sections: SectionPlan) -> dict[str, tuple]:
        """The cutting planes by the view that carries them."""
        carried: dict[str, tuple] = {}
        for section in sections.sections:
            if section.spec.name in self.planes:
                carried[section.parent] = carried.get(section.parent, ()) \
                    + self.planes[section.spec.name]
        return carried


@dataclass(frozen=True)
class SheetStage:
    """The drawing, its views' lines after Algorithm F, and the views placed."""

    drawing: Drawing
    lines: dict[str, ViewLines]
    placed: tuple[tuple[ViewSpec, ViewBox], ...]


@dataclass(frozen=True)
class DrawingPlan:
    """Everything the pipeline made: what the page builder and the report read."""

    model: ModelStage
    views: ViewsStage
    lines: LinesStage
    scheme: DimensionScheme
    layout: Layout
    annotations: Annotations
    sheet: SheetStage
    timings: dict[str, float]
    warnings: tuple[str, ...]
    legibility: Legibility = Legibility()
    #: The first sheet, a text on it at fault, drawn again larger (10.2), kept or not;
    #: None if not tried.
    enlargement: DecisionRecord | None = None

    @property
    def drawing(self) -> Drawing:
        return self.sheet.drawing


def check_model(part: PartToDraw) -> ModelStage:
    """The model checked (its problems become warnings) and our core built on it."""
    validation = validate(part.model)
    started = time.perf_counter()
    core = HiddenLineCore(part.model)
    return ModelStage(part, validation, core, time.perf_counter() - started,
                      tuple(f"model check: {p}" for p in validation.problems))


def choose_views(stage: ModelStage, options: DrawingOptions) -> ViewSelection:
    """Chapter 6: Algorithm B (or A) for the principal views, C for the others."""
    return select_views(stage.part.model, stage.core, options.projection_method,
                        options.view_selection, options.auxiliary_views, options.pictorial,
                        stage.part.face_classes)


def plan_view_sections(stage: ModelStage, selection: ViewSelection,
                       options: DrawingOptions) -> ViewsStage:
    """Chapter 7: Algorithm D on each orthographic view, E on each section it calls for;
    the views as drawn, the sections Algorithm E adds after the others."""
    part = stage.part
    specs = [v.spec for v in selection.views] if options.sections else []
    plan = plan_sections(part.kernel, part.model, stage.core, specs, part.face_classes,
                         [v.letter for v in selection.views if v.letter],
                         options.section_mode == "on-line", options.section_strategy)
    sectioned = plan.by_view()
    chosen = {v.spec.name: v for v in selection.views}
    chosen.update({s.spec.name: SelectedView(s.spec, _section_decision(s))
                   for s in plan.sections if s.spec.cell is None})
    drawn = [sectioned[v.spec.name].spec if v.spec.name in sectioned else v.spec
             for v in selection.views] + plan.extra_specs
    return ViewsStage(selection, plan, chosen, tuple(drawn))


def project_lines(stage: ModelStage, views: ViewsStage, options: DrawingOptions,
                  progress: Progress = NO_PROGRESS) -> LinesStage:
    """8.2: each view's lines from our core, checked against the kernel's projection (a
    section's from the core on the cut solid); the kernel's where they disagree and the
    oracle finds ours wrong where the kernel's are right, or our core has spent its time
    budget. Why the kernel's are drawn is a warning. ``progress`` hears of each view
    projected (on a large part most of the drawing's time)."""
    budget, oracle_budget = TimeBudget(), TimeBudget(ORACLE_BUDGET_S)
    budget.spend(stage.core_seconds)
    sectioned = views.sectioned
    lines = {s.name: _section_lines(sectioned[s.name]) if s.name in sectioned else
             own_or_techdraw(stage.part.kernel, stage.core, s,
                             options.hidden_lines and s.cell is not None, budget, oracle_budget)
             for s in counted(progress, "view_lines", views.specs)}
    warnings: list = []
    skipped = [name for name, v in lines.items() if "skipped" in v.record]
    if skipped:
        warnings.append(DecisionRecord(Lines.CORE_OUT_OF_BUDGET, {
            "seconds": budget.seconds, "views": ", ".join(skipped)}))
    for view in lines.values():
        warnings += view.warnings
        if view.source == "techdraw" and "skipped" not in view.record:
            warnings.append(view.decision)
    return LinesStage(lines, tuple(warnings))


def dimension(stage: ModelStage, views: ViewsStage, lines: LinesStage,
              options: DrawingOptions) -> DimensionScheme:
    """Algorithm J's scheme (10.4): what is dimensioned on which view, to the points each
    view's lines show; empty when the drawing is asked without dimensions."""
    if not options.dimensions:
        return DimensionScheme(())
    part = stage.part
    shown = {name: shown_points(view.curves) for name, view in lines.lines.items()}
    return dimension_scheme(part.model, views.specs, part.face_classes, part.history,
                            CalloutStyle(options.standard, options.units), shown)


def view_boxes(views: ViewsStage, lines: LinesStage) -> list[ViewBox]:
    """Each view's extent at 1:1, its cell, and the room its title needs."""
    return [ViewBox(s.name, union_bounds([c.bounds() for c in lines.lines[s.name].curves]),
                    s.cell, LABEL_ROOM_MM if s.cell is None or s.name in views.sectioned
                    else 0.0)
            for s in views.specs]


def annotation_room(views: ViewsStage, boxes: list[ViewBox], scale: float,
                    scheme: DimensionScheme = DimensionScheme(()),
                    lines: LinesStage | None = None,
                    progress: Progress = NO_PROGRESS) -> list[ViewBox]:
    """``boxes`` widened at ``scale`` by the room beside each parent view for its auxiliary
    views' arrows and its sections' cutting planes and letters, and around each view for
    its dimensions (10.2: a view's box is known only with its dimensions, placed against
    the view's ``lines``, without which no room is kept for them; sheet mm, so it depends
    on the scale); ``progress`` hears of each view's dimensions planned."""
    room = {b.name: b.bounds for b in boxes}
    chosen = views.chosen
    for selected in chosen.values():
        if selected.parent in room:
            room[selected.parent] = room_for_arrow(chosen[selected.parent].spec,
                                                   selected.spec.direction,
                                                   room[selected.parent], scale)
    planes: dict[str, list] = {}
    letters_about: dict[str, list] = {}
    for section in views.sections.sections:
        if section.parent in room:
            parent = chosen[section.parent].spec
            curves, letters = cutting_plane(parent, section.profile, section.spec.direction,
                                            room[section.parent], scale, "room")
            room[section.parent] = union_bounds(
                [room[section.parent]] + [c.bounds() for c in curves]
                + [(x - 3 / scale, y - 3 / scale, x + 3 / scale, y + 3 / scale)
                   for x, y in letters])
            planes.setdefault(section.parent, []).extend(curves)
            letters_about.setdefault(section.parent, []).extend(
                Text((x * scale, y * scale), "A", LETTER_HEIGHT_MM).text_box()
                for x, y in letters)
    specs = {s.name: s for s in views.specs}
    for b in counted(progress, "dimension_room", boxes):
        items = scheme.on_view(b.name) if lines is not None else ()
        if items:
            room[b.name] = union_bounds([room[b.name], dimension_room(
                items, specs[b.name], tuple(lines.lines[b.name].curves)
                + tuple(planes.get(b.name, ())), b.bounds, scale, b.label_room_mm > 0,
                letters_about.get(b.name, ()))])
    return [ViewBox(b.name, room[b.name], b.cell, b.label_room_mm) for b in boxes]


def lay_out(views: ViewsStage, boxes: list[ViewBox], options: DrawingOptions,
            room: Callable[[ViewsStage, list[ViewBox], float], list[ViewBox]] = annotation_room
            ) -> Layout:
    """10.2: the sheet, the scale and the views' places, each view's box with the room its
    annotations take. That room is in sheet mm, so it depends on the scale: planned with
    the room at 1:1 for a first sheet and scale; then the largest standard scale, from
    the largest the views alone take on that sheet (an enlargement for a small part,
    whose dimensions take less of it in model mm the larger it is drawn) down, at which
    the views fit with the room at that scale: on that sheet, or on a larger one at no
    more than the first scale. Fitting mostly gets easier as the scale falls, so the
    scale is found by halving the candidates, each room planned once (then the larger
    ones passed over). When the dimensions drove the scale to a quarter of the first
    or below, a larger scale on a larger sheet is tried too (:func:`_drawn_larger`).

    Raises :class:`algorithms.sheet.layout.LayoutError` when the views cannot fit."""
    if options.scale:
        return plan_layout(room(views, boxes, options.scale), options.sheet, options.scale)
    rooms: dict[float, list[ViewBox]] = {}

    def room_at(scale: float) -> list[ViewBox]:
        if scale not in rooms:
            rooms[scale] = room(views, boxes, scale)
        return rooms[scale]

    first = plan_layout(room_at(1.0), options.sheet, None)
    sheet = options.sheet or first.sheet.size
    try:
        largest = max(first.scale, plan_layout(boxes, sheet, None).scale)
    except LayoutError:
        largest = first.scale
    scales = sorted((s for s in STANDARD_SCALES if s <= largest), reverse=True)

    def fitted(scale: float) -> Layout | None:
        boxed = room_at(scale)
        larger_sheet = options.sheet is None and scale <= first.scale
        for on in (sheet, None) if larger_sheet else (sheet,):
            try:
                return plan_layout(boxed, on, scale)
            except LayoutError:
                continue
        return None

    found = _largest_fitting(scales, fitted)
    if options.sheet is None and (found is None
                                  or found.scale * _CROWDED_BY <= first.scale):
        found = _drawn_larger(boxes, room_at, found) or found
    if found is None:
        raise LayoutError(f"the views with their dimensions fit on no sheet up to A0 at a "
                          f"standard scale up to {format_scale(first.scale)}")
    return found


#: When the dimensions make the scale fall to a quarter of the first plan's or less, it
#: is they, not the part, that set the scale: a larger sheet at a larger scale is tried.
_CROWDED_BY = 4.0


def _drawn_larger(boxes: list[ViewBox], room_at: Callable[[float], list[ViewBox]],
                  found: Layout | None) -> Layout | None:
    """When the dimensions made the scale fall far below the first plan's, a larger
    scale on any sheet up to the largest: a running dimension's values that crowd into many
    tiers at a small scale stand in one or two drawn larger. The largest standard scale
    above ``found``'s, up to what the views alone take on the largest sheet, that fits;
    None when none does."""
    largest_sheet = max(SHEET_SIZES, key=lambda name: SHEET_SIZES[name][0] * SHEET_SIZES[name][1])
    try:
        largest = plan_layout(boxes, largest_sheet, None).scale
    except LayoutError:
        return None
    for scale in sorted((s for s in STANDARD_SCALES
                         if s <= largest and (found is None or s > found.scale)), reverse=True):
        try:
            return plan_layout(room_at(scale), None, scale)
        except LayoutError:
            continue
    return None


def _largest_fitting(scales: list[float], fitted: Callable[[float], Layout | None]
                     ) -> Layout | None:
    """The layout at the first of ``scales`` (largest first) that fits. Fitting mostly
    gets easier as the scale falls (parallel dimensions take the same sheet mm at any
    scale), so bisection finds one; but a running dimension's values crowd into more
    tiers the smaller it is drawn, so the larger scales bisection passed over are tried
    after it, largest first."""
    low, high, best, failed = 0, len(scales) - 1, None, set()
    while low <= high:
        middle = (low + high) // 2
        layout = fitted(scales[middle])
        if layout is None:
            failed.add(middle)
            low = middle + 1
        else:
            best, high = (middle, layout), middle - 1
    for index in range(len(scales) if best is None else best[0]):
        layout = None if index in failed else fitted(scales[index])
        if layout is not None:
            return layout
    return None if best is None else best[1]


def enlarged_layout(views: ViewsStage, boxes: list[ViewBox], options: DrawingOptions,
                    room: Callable[[ViewsStage, list[ViewBox], float], list[ViewBox]],
                    layout: Layout) -> Layout | None:
    """10.2 again, when the sheet on ``layout`` came out with a text at fault: its room
    was planned with the usual positions only, and a view its dimensions crowd (the text
    keeps its size in sheet mm) is clearer drawn larger. The next standard scale up, on
    the same sheet or a larger one; None when the scale or sheet is the user's, or
    nothing larger fits."""
    larger = [s for s in STANDARD_SCALES if s > layout.scale]
    if options.scale or not larger:
        return None
    scale = min(larger)
    boxed = room(views, boxes, scale)
    for on in (options.sheet,) if options.sheet else (layout.sheet.size, None):
        try:
            return plan_layout(boxed, on, scale)
        except LayoutError:
            continue
    return None


def _faults(legibility: Legibility) -> tuple[int, int]:
    """What makes a sheet illegible, the done-when's faults before lines over outlines."""
    counts = legibility.as_report()
    return (sum(counts[k] for k in ("text_overlaps", "text_struck", "line_crossings",
                                    "off_frame")), counts["crossing_outlines"])


def _enlargement(drawn, redrawn) -> DecisionRecord:
    """Whether the sheet drawn larger (``redrawn``) is kept: when it has fewer faults."""
    (_, layout, _, _, before), (_, larger, _, _, after) = drawn, redrawn
    clearer = _faults(after) < _faults(before)
    return DecisionRecord(SpacePlanning.ENLARGED if clearer else
                          SpacePlanning.NOT_CLEARER_ENLARGED, {
        "from_scale": format_scale(layout.scale), "to_scale": format_scale(larger.scale),
        "from_sheet": layout.sheet.size, "to_sheet": larger.sheet.size},
        {"faults_before": list(_faults(before)), "faults_after": list(_faults(after))})


def annotate(stage: ModelStage, views: ViewsStage, placed, layout: Layout,
             scheme: DimensionScheme = DimensionScheme(())) -> Annotations:
    """The centre lines (the scheme's planes of symmetry among them), viewing arrows and
    cutting planes of the placed views at the layout's scales."""
    sectioned = views.sectioned
    centres = {s.name: with_centre_marks(with_symmetry_lines(
        centre_lines(stage.part.model, s, layout.scales[s.name],
                     _cutting_depths(sectioned.get(s.name)),
                     _model_of(sectioned.get(s.name), None)),
        scheme.symmetry, s, b.bounds, layout.scales[s.name]),
        _dimensioned_centres(stage.part.model, scheme, s), layout.scales[s.name])
        for s, b in placed}
    arrows, letters = _viewing_arrows(views.chosen, placed, layout)
    planes = _cutting_planes(views.sections, placed, layout, letters)
    return Annotations(centres, arrows, planes, tuple(letters))


def _hidden_detail(lines: ViewLines, scheme: DimensionScheme, spec: ViewSpec,
                   scale: float) -> ViewLines:
    """Algorithm G (8.4) on a dimensioned view: the hidden detail its dimensions need,
    and the rest that does not crowd it; its record says what was left out."""
    items = scheme.on_view(spec.name)
    if not items:
        return lines
    points = [p for item in items for p in measure_ends(item.measure)]
    circles = [(tuple(spec.project(np.array([i.measure.centre], dtype=float))[0]),
                i.measure.radius) for i in items if isinstance(i.measure, CircleMeasure)]
    detail = select_hidden_detail(
        lines.curves, spec.project(np.array(points, dtype=float).reshape(-1, 3)), scale,
        circles)
    return replace(lines, curves=detail.curves,
                   record={**lines.record, "hidden_detail": detail.as_dict()})


def _dimensioned_centres(model: BRepModel, scheme: DimensionScheme, spec: ViewSpec) -> list:
    """Where the view's dimensions end at the centre of a circle or arc (view
    coordinates), each once."""
    centres = model.centres()
    if not len(centres):
        return []
    slack = max(model.tolerances.linear, 1e-6) * 10
    ends = [p for item in scheme.on_view(spec.name) for p in measure_ends(item.measure)]
    found = [p for p in ends
             if float(np.min(np.linalg.norm(centres - np.asarray(p), axis=1))) <= slack]
    return list(dict.fromkeys(tuple(np.round(spec.project(np.array([p]))[0], 9))
                              for p in found))


def compose_sheet(stage: ModelStage, views: ViewsStage, lines: LinesStage, layout: Layout,
                  annotations: Annotations, placed, title: TitleBlock,
                  scheme: DimensionScheme = DimensionScheme(()),
                  progress: Progress = NO_PROGRESS) -> SheetStage:
    """The drawing: each placed view's lines after Algorithm F (8.3) at its scale, its
    annotations, sections' hatching and rib junctions, its title, its dimensions; the
    letters by arrows and cutting planes; the sheet and title block. ``progress`` hears
    of each view's dimensions placed."""
    sectioned = views.sectioned
    carried = annotations.on_parent(views.sections)
    clarified_lines = {s.name: _hidden_detail(clarified(
        lines.lines[s.name], _model_of(sectioned.get(s.name), stage.part.model), s,
        layout.scales[s.name]), scheme, s, layout.scales[s.name]) for s, _ in placed}
    drawn = tuple(
        View(s.name, s.kind, s.direction, s.up, layout.scales[s.name], layout.origins[s.name],
             tuple(clarified_lines[s.name].curves) + annotations.centres[s.name]
             + annotations.arrows.get(s.name, ()) + carried.get(s.name, ())
             + (sectioned[s.name].geometry.junctions + sectioned[s.name].geometry.hatching
                if s.name in sectioned else ()),
             label=_view_label(views.chosen[s.name], sectioned.get(s.name),
                               layout.scales[s.name], layout.scale))
        for s, _ in placed)
    by_name = {v.name: v for v in drawn}
    texts = tuple(Text(by_name[parent].to_sheet(point), letter, LETTER_HEIGHT_MM)
                  for parent, point, letter in annotations.letters if parent in by_name)
    sheet = Sheet(layout.sheet.size)
    labels = [Text(((v.sheet_bounds()[0] + v.sheet_bounds()[2]) / 2,
                    v.sheet_bounds()[1] - VIEW_LABEL_GAP - VIEW_LABEL_HEIGHT), v.label,
                   VIEW_LABEL_HEIGHT).text_box() for v in drawn if v.label and v.curves]
    dimensions = place_dimensions(scheme.items, [(by_name[s.name], s) for s, _ in placed],
                                  [t.text_box() for t in texts] + labels, sheet.frame(),
                                  [sheet.title_block()], progress)
    drawing = Drawing(sheet, title, drawn, dimensions, clear_letters(texts, dimensions, drawn))
    return SheetStage(drawing, {**lines.lines, **clarified_lines}, tuple(placed))


class _Stopwatch:
    """Runs through :data:`DRAWING_STAGES`: each is reported as it starts and ends, and
    as a step of "drawing". Reported through ``timed``, they and the stages they report
    inside are timed on the way."""

    def __init__(self, progress: Progress) -> None:
        self._drawing = progress
        self.timed = StageTimes(progress)
        self._start(0)

    @property
    def timings(self) -> dict[str, float]:
        return self.timed.seconds

    def lap(self, name: str) -> None:
        """The stage ``name``, under way, has ended; the next one starts."""
        self.timed.step(name, 1, 1)
        self._start(DRAWING_STAGES.index(name) + 1)

    def _start(self, done: int) -> None:
        self._drawing.step("drawing", done, len(DRAWING_STAGES))
        if done < len(DRAWING_STAGES):
            self.timed.step(DRAWING_STAGES[done], 0, 1)


def draw(part: PartToDraw, options: DrawingOptions,
         title_block: Callable[[Layout], TitleBlock],
         progress: Progress = NO_PROGRESS) -> DrawingPlan:
    """Every stage in order, timed; ``title_block`` fills the title block once the
    layout's scale is known; ``progress`` hears how far the drawing has got (a side
    channel: nothing drawn depends on it). Raises
    :class:`algorithms.sheet.layout.LayoutError` when the views cannot fit the sheet."""
    clock = _Stopwatch(progress)
    model = check_model(part)
    clock.lap("validate")
    selection = choose_views(model, options)
    clock.lap("view_selection")
    views = plan_view_sections(model, selection, options)
    clock.lap("sectioning")
    lines = project_lines(model, views, options, clock.timed)
    clock.lap("project")
    scheme = dimension(model, views, lines, options)
    clock.lap("dimensioning")
    boxes = view_boxes(views, lines)
    room = partial(annotation_room, scheme=scheme, lines=lines, progress=clock.timed)
    with one_step(clock.timed, "sheet_layout"):
        layout = lay_out(views, boxes, options, room)

    def composed(layout: Layout):
        """The sheet on ``layout``, and how legible it is."""
        hatched = replace(views, sections=hatch_alike(views.sections, layout.scale))
        placed = [(s, b) for s, b in zip(views.specs, boxes) if s.name not in layout.omitted]
        with one_step(clock.timed, "annotate"):
            annotations = annotate(model, hatched, placed, layout, scheme)
        with one_step(clock.timed, "compose"):
            sheet = compose_sheet(model, hatched, lines, layout, annotations, placed,
                                  title_block(layout), scheme, clock.timed)
        with one_step(clock.timed, "legibility"):
            return hatched, layout, annotations, sheet, measure_legibility(sheet.drawing)

    drawn = composed(layout)
    enlarged, enlargement = None, None
    # A text a reader cannot read is worth a larger scale or sheet; a dimension line over
    # an outline alone is not (a draughtsman accepts one before a sheet twice the size).
    texts_faulted, _ = _faults(drawn[-1])
    if texts_faulted:
        with one_step(clock.timed, "sheet_layout"):
            enlarged = enlarged_layout(views, boxes, options, room, layout)
    if enlarged is not None:
        redrawn = composed(enlarged)
        enlargement = _enlargement(drawn, redrawn)
        drawn = redrawn if enlargement.code is SpacePlanning.ENLARGED else drawn
    views, layout, annotations, sheet, legibility = drawn
    clock.lap("layout")
    warnings = model.warnings + tuple(
        w if isinstance(w, str) else sentence(w) for w in views.sections.warnings
        + lines.warnings + tuple(DecisionRecord(SpacePlanning.VIEW_LEFT_OUT, {
            "view": name, "sheet": layout.sheet.size}) for name in layout.omitted)
        + _illegible(legibility))
    return DrawingPlan(model, views, lines, scheme, layout, annotations, sheet, clock.timings,
                       warnings, legibility, enlargement)


def _illegible(legibility: Legibility) -> tuple[DecisionRecord, ...]:
    """The warning a sheet that is not legible gets (issue 14: never shipped silently)."""
    if legibility.legible:
        return ()
    counts = legibility.as_report()
    return (DecisionRecord(SpacePlanning.NOT_LEGIBLE, {k: counts[k] for k in (
        "text_overlaps", "text_struck", "line_crossings", "crossing_outlines", "off_frame")}),)


def section_records(plan: DrawingPlan, name: str, scale: float) -> dict:
    """A view's Algorithm D decision ("section") and, drawn in section, what was drawn
    and Algorithm E's decision ("sectional_view"), for report.json and the panel."""
    records = {}
    sections = plan.views.sections
    if name in sections.decisions:
        records["section"] = sections.decisions[name].as_dict()
    if name in plan.views.sectioned:
        records["sectional_view"] = plan.views.sectioned[name].as_dict(scale)
    return worded(records)


def _view_label(selected, section: DrawnSection | None, scale: float,
                sheet_scale: float) -> str | None:
    """A section is titled "SECTION A-A" (ISO 128-40), an auxiliary view with its arrow's
    letter; a view drawn at another scale than the sheet's says so under it (ISO 5455)."""
    if scale == sheet_scale:
        return section.label if section else selected.letter
    return view_title(section.label if section else (selected.letter or
                                                     selected.spec.name.upper()),
                      scale, sheet_scale)


def _section_decision(section: DrawnSection) -> ViewDecisionRecord:
    """The decision record of a view Algorithm E added (S3, S5)."""
    code = E.ADDITIONAL_SECTION_VIEW if section.role == "additional" else E.REMOVED_SECTION_VIEW
    return ViewDecisionRecord(code, {"label": section.label, "view": section.decision.view},
                              section.as_dict(), chosen=section.role)


def _section_lines(section: DrawnSection) -> ViewLines:
    """A section's lines as a view's: from our core on the cut solid (a removed section's
    are its cut faces' outlines, drawn as they are)."""
    source = "ours" if section.geometry.model is not None else "cut faces"
    record = {"drawn": "ours", "of": "the cut solid" if source == "ours" else "the cut faces"}
    return ViewLines(tuple(section.geometry.curves), source, record,
                     tangent_curves=tuple(section.geometry.tangent_curves))


def _model_of(section: DrawnSection | None, model):
    return section.geometry.model if section and section.geometry.model else model


def _cutting_depths(section: DrawnSection | None) -> tuple[float, ...] | None:
    """The depths of a section's cutting planes (for its centre lines)."""
    return tuple(r.depth for r in section.removals) if section else None


def _cutting_planes(plan: SectionPlan, placed, layout: Layout, letters: list) -> dict:
    """Each section's cutting plane with its arrows on its parent view, by section view
    name; the letters by the arrows go to ``letters``, each moved out along its line
    until it is clear of the letters already there (close parallel planes)."""
    boxes = {s.name: (s, b) for s, b in placed}
    planes = {}
    for section in plan.sections:
        if section.parent not in boxes or section.spec.name not in boxes:
            continue
        parent, box = boxes[section.parent]
        scale = layout.scales[parent.name]
        taken = [p for name, p, _ in letters if name == parent.name]
        gap = LETTER_GAP_MM
        while True:
            curves, points = cutting_plane(parent, section.profile, section.spec.direction,
                                           box.bounds, scale, f"section {section.letter}", gap)
            if all(math.dist(p, q) * scale >= LETTER_HEIGHT_MM for p in points for q in taken) \
                    or gap > 10 * LETTER_HEIGHT_MM:
                break
            gap += LETTER_HEIGHT_MM
        planes[section.spec.name] = curves
        letters += [(parent.name, point, section.letter) for point in points]
    return planes


def _viewing_arrows(chosen: dict, placed, layout: Layout):
    """The arrows auxiliary views put on their parent views, and their letters."""
    boxes = {s.name: b for s, b in placed}
    arrows: dict[str, tuple] = {}
    letters = []
    for spec, _ in placed:
        selected = chosen[spec.name]
        if selected.parent is None or selected.parent not in boxes:
            continue
        parent = chosen[selected.parent].spec
        curves, point = viewing_arrow(parent, spec.direction, boxes[parent.name].bounds,
                                      layout.scales[parent.name], f"arrow {selected.letter}")
        arrows[parent.name] = arrows.get(parent.name, ()) + curves
        letters.append((parent.name, point, selected.letter))
    return arrows, letters
