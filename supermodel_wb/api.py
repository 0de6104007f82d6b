"""Headless entry point: ``make_drawing(doc, obj, **options)``, the same path as the GUI.

Everything that can fail on the user's input (no solid, impossible options, a layout
that cannot fit) is worked out before the document is touched; the document objects are
then made in one undoable transaction, aborted (and any leftovers removed) on error, so a
failed command leaves the document as it was.
"""
from __future__ import annotations

import datetime
import json
import time
from dataclasses import dataclass

from algorithms.drawing.primitives import Drawing, TitleBlock
from algorithms.options import DrawingOptions
from algorithms.output.dimension_report import dimension_entries, dimensioning_record
from algorithms.output.report import drawing_report
from algorithms.decisions.records import record_dict
from algorithms.output.wording import sentence, view_decision, worded
from algorithms.pipeline import DrawingPlan, PartToDraw, draw, section_records
from algorithms.progress import NO_PROGRESS, Progress, ProgressCallback, one_step
from algorithms.sheet.layout import LayoutError

from .adapter import model_for_hidden_lines
from .document import PageContent, add_to_document
from .errors import SuperModelError
from .history import extract as extract_history
from .history import history_note
from .kernel import FreeCADKernel
from .objects import largest_solid
from .taxonomy import DEFAULT_CLASS, face_class_records, get_face_classes, supermodel_of

__all__ = ["make_drawing", "build_drawing", "DrawingResult"]


@dataclass
class DrawingResult:
    """What one run made: the document object, its page, our drawing model, the report."""

    supermodel: object
    page: object
    drawing: Drawing
    report: dict


def make_drawing(doc, obj, progress=None, **options):
    """Draw ``obj``'s solid on a new TechDraw page; returns the ``SuperModel`` object.

    Options: ``projection`` ("first" or "third"), ``sheet`` ("A4".."A0", default
    automatic), ``scale`` ("1:2", 0.5, ...; default automatic), ``hidden_lines``,
    ``pictorial``, ``title``. ``progress`` hears how far the drawing has got: an
    :class:`algorithms.progress.Progress` or a function ``(stage, done, total)``.
    Raises :class:`SuperModelError` on bad input.
    """
    return build_drawing(doc, obj, progress=progress, **options).supermodel


def _as_progress(progress) -> Progress:
    """``progress`` as :func:`make_drawing` takes it (None, a Progress or a function)."""
    if progress is None:
        return NO_PROGRESS
    return progress if hasattr(progress, "step") else ProgressCallback(progress)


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


def build_drawing(doc, obj, supermodel=None, progress=None, **options) -> DrawingResult:
    """:func:`make_drawing` that also returns our drawing model and the report; given
    ``supermodel`` (a SuperModel object of ``obj``), its page is drawn again instead.
    ``progress`` hears of the model built, the drawing's stages and the page made."""
    started = time.perf_counter()
    try:
        opts = DrawingOptions(**options)
    except (TypeError, ValueError) as error:
        raise SuperModelError(f"bad option: {error}") from None
    solid, warnings = _solid_of(obj)
    progress = _as_progress(progress)
    with one_step(progress, "model"):
        model = model_for_hidden_lines(solid)
    model_seconds = time.perf_counter() - started
    face_classes, faces = _function_classes(obj, model, opts.face_classes)
    history = tuple(extract_history(obj))
    part = PartToDraw(model, FreeCADKernel(solid), obj.Label, obj.Name, face_classes, history)
    try:
        plan = draw(part, opts, lambda layout: TitleBlock(
            title=opts.title or obj.Label, drawing_number=obj.Name, scale=layout.scale,
            projection=opts.projection_method, date=datetime.date.today().isoformat()),
            progress)
    except LayoutError as error:
        raise SuperModelError(str(error)) from None
    placed_started = time.perf_counter()
    decisions = {s.name: view_decision(plan.views.chosen[s.name].decision)
                 for s, _ in plan.sheet.placed}
    evidence = worded(plan.views.selection.evidence)
    with one_step(progress, "techdraw_page"):
        supermodel, page, on_page = add_to_document(doc, obj, _page_content(plan, opts),
                                                    _panel_report(plan, decisions, evidence),
                                                    supermodel=supermodel)
    timings = {"model": model_seconds, **plan.timings,
               "techdraw_page": time.perf_counter() - placed_started}
    timings["total"] = time.perf_counter() - started
    report = drawing_report(obj.Label, _solid_summary(solid, model, plan.model.validation),
                            plan.drawing, decisions, timings,
                            warnings + list(plan.warnings) + [
                                f"dimension {name} is not on the TechDraw page: {why}"
                                for name, why in on_page.not_added.items()],
                            dimension_entries(plan.scheme, plan.drawing, on_page.added))
    report["dimensioning"] = dimensioning_record(plan.scheme, plan.timings)
    report["legibility"] = plan.legibility.as_report()
    if plan.enlargement is not None:
        report["sheet"]["enlarged"] = {**record_dict(plan.enlargement),
                                       "evidence": dict(plan.enlargement.evidence),
                                       "sentence": sentence(plan.enlargement)}
    report["view_selection"] = evidence
    report["faces"] = faces
    report["history"] = [r.as_dict() for r in history]
    report["history_note"] = history_note(obj)
    for view in report["views"]:
        lines = plan.sheet.lines[view["name"]]
        view["hlr"] = dict(lines.record)
        if lines.decision is not None:
            view["hlr"]["drawn_because"] = {**record_dict(lines.decision),
                                            "sentence": sentence(lines.decision)}
        view.update(section_records(plan, view["name"], view["scale"]))
    return DrawingResult(supermodel, page, plan.drawing, report)


def _page_content(plan: DrawingPlan, opts: DrawingOptions) -> PageContent:
    """What the TechDraw page is drawn from. Of the sections: by section view, the cut
    (planes, hatch angle and pitch on the sheet), our cut solid where TechDraw cannot cut
    the part itself, the cutting planes, our hatching and the rib junctions."""
    labels = {v.name: v.label for v in plan.drawing.views}
    sections = plan.views.sections.sections
    sectioned = plan.views.sectioned
    cuts = {s.spec.name: s.cut(plan.layout.scales[s.spec.name]) for s in sections
            if s.spec.name in labels}
    solids = {s.spec.name: s.geometry.shape for s in sections
              if s.spec.name in labels and _drawn_from_solid(s, sectioned)}
    hatching = {s.spec.name: s.geometry.hatching for s in sections}
    junctions = {s.spec.name: s.geometry.junctions for s in sections}
    placed = {d.name: d for d in plan.drawing.dimensions if d.name}
    return PageContent(plan.layout, list(plan.sheet.placed), plan.drawing.title_block, opts,
                       plan.annotations.centres, plan.annotations.arrows, labels,
                       (cuts, solids, plan.annotations.planes, hatching, junctions),
                       (tuple(i for i in plan.scheme.items if i.view in labels), placed))


def _drawn_from_solid(section, sectioned: dict) -> bool:
    """Whether TechDraw gets our cut solid for ``section`` rather than cutting the part
    itself: all but single-plane sections on an exterior view."""
    return section.role not in ("section", "additional") or section.parent in sectioned


def _panel_report(plan: DrawingPlan, decisions: dict, evidence: dict) -> str:
    """The decisions by view for the DecisionReport property and the GUI's panel."""
    return json.dumps({
        "views": [dict({"name": s.name, "decision": decisions[s.name].as_dict()},
                       **section_records(plan, s.name, plan.layout.scales[s.name]))
                  for s, _ in plan.sheet.placed],
        "view_selection": evidence})
