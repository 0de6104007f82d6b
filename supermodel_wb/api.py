"""Headless entry point: ``make_drawing(doc, obj, **options)``, the same path as the GUI.

Everything that can fail on the user's input (no solid, impossible options, a layout
that cannot fit) is worked out before the document is touched; the document objects are
then made in one undoable transaction, aborted (and any leftovers removed) on error, so a
failed command leaves the document as it was.
"""
from __future__ import annotations

import datetime
import json
import math
import time
from dataclasses import dataclass

from algorithms.annotation.centre_lines import centre_lines
from algorithms.annotation.viewing_arrows import (
    LETTER_GAP_MM,
    LETTER_HEIGHT_MM,
    cutting_plane,
    room_for_arrow,
    viewing_arrow,
)
from algorithms.decisions.records import E, ViewDecisionRecord
from algorithms.decisions.view_selection import SelectedView, select_views
from algorithms.drawing.primitives import Drawing, Sheet, Text, TitleBlock, View, union_bounds
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.model.validation import validate
from algorithms.options import DrawingOptions
from algorithms.output.report import ViewDecision, drawing_report
from algorithms.output.svg_writer import VIEW_LABEL_GAP, VIEW_LABEL_HEIGHT
from algorithms.output.wording import sentence, view_decision, worded
from algorithms.sheet.layout import LayoutError, ViewBox, plan_layout
from algorithms.standards import format_scale

from .adapter import model_for_hidden_lines
from .document import add_to_document
from .drawn_sections import DrawnSection, hatch_alike, plan_sections
from .errors import SuperModelError
from .history import extract as extract_history
from .history import history_note
from .objects import largest_solid
from .taxonomy import DEFAULT_CLASS, face_class_records, get_face_classes, supermodel_of
from .view_lines import TimeBudget, ViewLines, clarified, own_or_techdraw

__all__ = ["make_drawing", "build_drawing", "DrawingResult"]

#: Room kept under a titled view for its title, sheet mm.
LABEL_ROOM_MM = VIEW_LABEL_GAP + VIEW_LABEL_HEIGHT + 1.0


@dataclass
class DrawingResult:
    """What one run made: the document object, its page, our drawing model, the report."""

    supermodel: object
    page: object
    drawing: Drawing
    report: dict


class _Stopwatch:
    def __init__(self) -> None:
        self.timings: dict[str, float] = {}
        self._start = self._last = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.timings[name] = self.timings.get(name, 0.0) + now - self._last
        self._last = now

    def total(self) -> None:
        self.timings["total"] = time.perf_counter() - self._start


def make_drawing(doc, obj, **options):
    """Draw ``obj``'s solid on a new TechDraw page; returns the ``SuperModel`` object.

    Options: ``projection`` ("first" or "third"), ``sheet`` ("A4".."A0", default
    automatic), ``scale`` ("1:2", 0.5, ...; default automatic), ``hidden_lines``,
    ``pictorial``, ``title``. Raises :class:`SuperModelError` on bad input.
    """
    return build_drawing(doc, obj, **options).supermodel


def _view_decision(selected) -> ViewDecision:
    return view_decision(selected.decision)


def _function_classes(obj, model, given: dict | None):
    """The faces' function classes for the algorithms (those given, else those kept on
    an existing SuperModel object of ``obj``) and report.json's ``faces``."""
    existing = supermodel_of(obj)
    if given is None and existing is not None and existing.FaceClasses:
        return get_face_classes(existing), face_class_records(existing)
    classes = given or {}
    return (given, [{"id": f.id, "kind": f.kind.value,
                     "class": classes.get(f.id, DEFAULT_CLASS),
                     "class_source": "user" if f.id in classes else "default",
                     "threaded": ""} for f in model.faces])


def _solid_of(obj):
    shape = getattr(obj, "Shape", None)
    solid, count = largest_solid(shape)
    if solid is None:
        kind = "no shape" if shape is None or shape.isNull() else f"a {shape.ShapeType} shape"
        raise SuperModelError(
            f"{obj.Label} has {kind} with no closed solid: select a solid (a Part or "
            "PartDesign body), or make one from the faces with Part > Shape builder"
        )
    warnings = []
    if count > 1:
        warnings.append(
            f"{obj.Label} holds {count} solids; the largest (volume {solid.Volume:.1f} mm³) "
            "is drawn, the others are left out"
        )
    return solid, warnings


def _solid_summary(solid, model, validation) -> dict:
    box = solid.optimalBoundingBox() if hasattr(solid, "optimalBoundingBox") else solid.BoundBox
    return {
        "faces": len(model.faces),
        "edges": len(model.edges),
        "volume": round(float(solid.Volume), 4),
        "bbox": [round(float(v), 4) for v in
                 (box.XMin, box.YMin, box.ZMin, box.XMax, box.YMax, box.ZMax)],
        "surface_kinds": model.kind_counts(),
        "validation": validation.as_dict(),
    }


def build_drawing(doc, obj, **options) -> DrawingResult:
    """:func:`make_drawing` that also returns our drawing model and the report."""
    clock = _Stopwatch()
    try:
        opts = DrawingOptions(**options)
    except (TypeError, ValueError) as error:
        raise SuperModelError(f"bad option: {error}") from None
    solid, warnings = _solid_of(obj)
    model = model_for_hidden_lines(solid)
    clock.lap("model")
    validation = validate(model)
    warnings += [f"model check: {p}" for p in validation.problems]
    clock.lap("validate")

    budget = TimeBudget()
    started = time.perf_counter()
    core = HiddenLineCore(model)
    budget.spend(time.perf_counter() - started)
    face_classes, faces = _function_classes(obj, model, opts.face_classes)
    selection = select_views(model, core, opts.projection_method, opts.view_selection,
                             opts.auxiliary_views, opts.pictorial, face_classes)
    clock.lap("view_selection")
    plan = plan_sections(solid, model, core, [v.spec for v in selection.views] if opts.sections
                         else [], face_classes, [v.letter for v in selection.views if v.letter],
                         opts.section_mode == "on-line", opts.section_strategy)
    warnings += [sentence(w) for w in plan.warnings]
    sectioned = plan.by_view()
    chosen = {v.spec.name: v for v in selection.views}
    chosen.update({s.spec.name: SelectedView(s.spec, _section_decision(s))
                   for s in plan.sections if s.spec.cell is None})
    specs = [sectioned[v.spec.name].spec if v.spec.name in sectioned else v.spec
             for v in selection.views] + plan.extra_specs
    clock.lap("sectioning")
    views_hlr = {s.name: _section_lines(sectioned[s.name]) if s.name in sectioned else
                 own_or_techdraw(solid, core, s, opts.hidden_lines and s.cell is not None, budget)
                 for s in specs}
    skipped = [name for name, v in views_hlr.items() if "skipped" in v.record]
    if skipped:
        warnings.append(f"our hidden-line core ran out of its {budget.seconds:.0f} s budget; "
                        f"TechDraw's projection is drawn for {', '.join(skipped)}")
    projected = {name: v.curves for name, v in views_hlr.items()}
    warnings += [w for v in views_hlr.values() for w in v.warnings]
    clock.lap("project")
    boxes = [ViewBox(s.name, union_bounds([c.bounds() for c in projected[s.name]]), s.cell,
                     LABEL_ROOM_MM if s.cell is None or s.name in sectioned else 0.0)
             for s in specs]
    try:
        layout = _plan_with_arrows(boxes, chosen, opts, plan.sections)
    except LayoutError as error:
        raise SuperModelError(str(error)) from None
    warnings += [f"no room for the {name} view on {layout.sheet.size}; it is left out"
                 for name in layout.omitted]
    placed = [(s, b) for s, b in zip(specs, boxes) if s.name not in layout.omitted]
    title = TitleBlock(
        title=opts.title or obj.Label,
        drawing_number=obj.Name,
        scale=layout.scale,
        projection=opts.projection_method,
        date=datetime.date.today().isoformat(),
    )
    hatch_alike(plan, layout.scale)
    centres = {s.name: centre_lines(model, s, layout.scales[s.name],
                                    _cutting_depths(sectioned.get(s.name)),
                                    _model_of(sectioned.get(s.name), None)) for s, _ in placed}
    arrows, letters = _viewing_arrows(chosen, placed, layout)
    planes = _cutting_planes(plan, placed, layout, letters)
    on_parent = {}
    for section in plan.sections:
        if section.spec.name in planes:
            on_parent[section.parent] = on_parent.get(section.parent, ()) \
                + planes[section.spec.name]
    views = tuple(
        View(s.name, s.kind, s.direction, s.up, layout.scales[s.name], layout.origins[s.name],
             tuple(clarified(views_hlr[s.name], _model_of(sectioned.get(s.name), model), s,
                             layout.scales[s.name]))
             + tuple(centres[s.name]) + arrows.get(s.name, ()) + on_parent.get(s.name, ())
             + (sectioned[s.name].geometry.junctions + sectioned[s.name].geometry.hatching
                if s.name in sectioned else ()),
             label=_view_label(chosen[s.name], sectioned.get(s.name), layout.scales[s.name],
                               layout.scale))
        for s, _ in placed
    )
    by_name = {v.name: v for v in views}
    texts = tuple(Text(by_name[parent].to_sheet(point), letter, LETTER_HEIGHT_MM)
                  for parent, point, letter in letters if parent in by_name)
    drawing = Drawing(Sheet(layout.sheet.size), title, views, texts=texts)
    clock.lap("layout")

    decisions = {s.name: _view_decision(chosen[s.name]) for s, _ in placed}
    decision_report = json.dumps({
        "views": [dict({"name": s.name, "decision": decisions[s.name].as_dict()},
                       **_section_records(plan, sectioned, s.name, layout.scales[s.name]))
                  for s, _ in placed],
        "view_selection": worded(selection.evidence)})
    labels = {v.name: v.label for v in views}
    cuts = {s.spec.name: s.cut(layout.scales[s.spec.name]) for s in plan.sections
            if s.spec.name in labels}
    solids = {s.spec.name: s.geometry.shape for s in plan.sections
              if s.spec.name in labels and _drawn_from_solid(s, sectioned)}
    hatching = {s.spec.name: s.geometry.hatching for s in plan.sections}
    junctions = {s.spec.name: s.geometry.junctions for s in plan.sections}
    supermodel, page = add_to_document(doc, obj, layout, placed, title, opts, centres,
                                       arrows, labels, decision_report,
                                        (cuts, solids, planes, hatching, junctions))
    clock.lap("techdraw_page")
    clock.total()
    report = drawing_report(obj.Label, _solid_summary(solid, model, validation), drawing,
                            decisions, clock.timings, warnings)
    report["view_selection"] = worded(selection.evidence)
    report["faces"] = faces
    report["history"] = [r.as_dict() for r in extract_history(obj)]
    report["history_note"] = history_note(obj)
    for view in report["views"]:
        view["hlr"] = views_hlr[view["name"]].record
        view.update(_section_records(plan, sectioned, view["name"], view["scale"]))
    return DrawingResult(supermodel, page, drawing, report)


def _view_label(selected, section: DrawnSection | None, scale: float,
                sheet_scale: float) -> str | None:
    """A section is titled "SECTION A-A" (ISO 128-40), an auxiliary view with its arrow's
    letter; a view drawn at another scale than the sheet's says so under it (ISO 5455)."""
    name = section.label if section else (selected.letter or selected.spec.name.upper())
    if scale == sheet_scale:
        return section.label if section else selected.letter
    return f"{name} ({format_scale(scale)})"


def _section_records(plan, sectioned: dict, name: str, scale: float) -> dict:
    """A view's Algorithm D decision ("section") and, drawn in section, what was drawn
    and Algorithm E's decision ("sectional_view"), for report.json and the panel."""
    records = {}
    if name in plan.decisions:
        records["section"] = plan.decisions[name].as_dict()
    if name in sectioned:
        records["sectional_view"] = sectioned[name].as_dict(scale)
    return worded(records)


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
    return ViewLines(list(section.geometry.curves), source, record,
                     tangent_curves=list(section.geometry.tangent_curves))


def _model_of(section: DrawnSection | None, model):
    return section.geometry.model if section and section.geometry.model else model


def _cutting_depths(section: DrawnSection | None) -> tuple[float, ...] | None:
    """The depths of a section's cutting planes (for its centre lines)."""
    return tuple(r.depth for r in section.removals) if section else None


def _cutting_planes(plan, placed, layout, letters: list) -> dict[str, tuple]:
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


def _drawn_from_solid(section: DrawnSection, sectioned: dict) -> bool:
    """Whether TechDraw gets our cut solid for ``section`` rather than cutting the part
    itself: all but single-plane sections on an exterior view."""
    return section.role not in ("section", "additional") or section.parent in sectioned


def _plan_with_arrows(boxes: list[ViewBox], chosen: dict, opts, sections):
    """The layout, with room beside each parent view for its auxiliary views' arrows and
    its sections' cutting planes. The room is in sheet mm, so it depends on the scale:
    planned at 1:1, then again at the scale that came out."""
    def widened(scale):
        room = {b.name: b.bounds for b in boxes}
        for selected in chosen.values():
            if selected.parent in room:
                room[selected.parent] = room_for_arrow(chosen[selected.parent].spec,
                                                       selected.spec.direction,
                                                       room[selected.parent], scale)
        for section in sections:
            if section.parent in room:
                parent = chosen[section.parent].spec
                curves, letters = cutting_plane(parent, section.profile,
                                                section.spec.direction,
                                                room[section.parent], scale, "room")
                room[section.parent] = union_bounds(
                    [room[section.parent]] + [c.bounds() for c in curves]
                    + [(x - 3 / scale, y - 3 / scale, x + 3 / scale, y + 3 / scale)
                       for x, y in letters])
        return [ViewBox(b.name, room[b.name], b.cell, b.label_room_mm) for b in boxes]

    needs_room = any(v.parent for v in chosen.values()) or bool(sections)
    layout = plan_layout(widened(opts.scale or 1.0), opts.sheet, opts.scale)
    if needs_room and layout.scale != (opts.scale or 1.0):
        layout = plan_layout(widened(layout.scale), opts.sheet, opts.scale)
    return layout


def _viewing_arrows(chosen: dict, placed, layout):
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
