"""The drawing in the document: the TechDraw page and the SuperModel object.

A new drawing is made in one undoable transaction; on failure the transaction is aborted
and any leftovers removed, so the document is as it was. A redraw (an option property of
the SuperModel object changed) draws a new page and moves its content onto the object's
page, which keeps its name, its label and any tab showing it; see :func:`_redraw`.
"""
from __future__ import annotations

from typing import NamedTuple

import FreeCAD

from .techdraw_scheme import SchemeDimensions, add_scheme_dimensions
from .objects import OPTION_PROPERTIES, SuperModel, drawn_values, mark_drawn, show_options
from .techdraw_page import (
    add_centre_lines,
    add_cutting_planes,
    add_section_hatching,
    add_viewing_arrows,
    build_page,
    wait_for_views,
)

__all__ = ["PageContent", "add_to_document"]


class PageContent(NamedTuple):
    """What the page is drawn from: the layout, the placed views, the title block, the
    options, the centre lines and arrows by view, the view titles, the sections'
    (cuts, cut solids, cutting planes, hatching, rib junctions) by section view, and the
    dimensions: the scheme's items and our placement of them by item name."""

    layout: object
    placed: list
    title: object
    opts: object
    centres: dict
    arrows: dict
    labels: dict
    sections: tuple
    dimensions: tuple = ((), {})


def add_to_document(doc, obj, drawing: PageContent, decision_report: str, supermodel=None):
    """The page and the SuperModel object, in one transaction; nothing left on failure:
    (SuperModel object, page, the dimensions put on the page and those left off).

    Given ``supermodel`` (a SuperModel object of ``obj`` with a page), that page is drawn
    again instead, and the object records the drawing's options as those it is drawn with.
    """
    opts = drawing.opts
    if supermodel is not None:
        dimensions = _redraw(doc, supermodel, drawing, decision_report)
        return supermodel, supermodel.Page, dimensions
    before = {o.Name for o in doc.Objects}
    doc.openTransaction("Make drawing")
    try:
        page, views = _build_page(doc, obj, drawing)
        supermodel = doc.addObject("App::FeaturePython", f"{obj.Name}_SuperModel")
        SuperModel(supermodel)
        supermodel.Label = f"{obj.Label} SuperModel"
        supermodel.Source = obj
        supermodel.Page = page
        _record_drawing(supermodel, opts, decision_report)
        earlier = next((o for o in obj.InList if o is not supermodel
                        and getattr(o, "FaceClasses", "")), None)
        if earlier is not None:  # the classes set before this drawing come with it
            supermodel.FaceClasses = earlier.FaceClasses
        if FreeCAD.GuiUp:
            from .view_providers import ViewProviderSuperModel

            ViewProviderSuperModel(supermodel.ViewObject)
        dimensions = _annotate(page, views, drawing)
        doc.commitTransaction()
    except Exception:
        doc.abortTransaction()
        _remove_made(doc, before)
        raise
    return supermodel, page, dimensions


def _build_page(doc, obj, drawing: PageContent):
    cuts, section_solids = drawing.sections[:2]
    return build_page(doc, obj, obj.Name, drawing.layout, drawing.placed, drawing.title,
                      drawing.opts.projection, drawing.opts.hidden_lines, drawing.labels,
                      sections=cuts, section_solids=section_solids)


def _annotate(page, views, drawing: PageContent) -> SchemeDimensions:
    """Centre lines, arrows, cutting planes, hatching and dimensions: they need the views
    computed."""
    cuts, _, planes, hatching, junctions = drawing.sections
    specs = [spec for spec, _ in drawing.placed]
    wait_for_views(page)
    add_centre_lines(views, specs, drawing.centres)
    add_viewing_arrows(views, specs, drawing.arrows)
    add_cutting_planes(views, specs, cuts, planes)
    add_section_hatching(views, specs, cuts, hatching, junctions)
    items, placed = drawing.dimensions
    return add_scheme_dimensions(views, items, placed, model_origins=drawing.layout.origins)


def _record_drawing(supermodel, opts, decision_report: str) -> None:
    show_options(supermodel, opts)
    mark_drawn(supermodel)
    supermodel.DecisionReport = decision_report


def _redraw(doc, supermodel, drawing: PageContent, decision_report: str) -> SchemeDimensions:
    """Draw ``supermodel``'s page again, in the transaction that is open (the edit of the
    option is then undone with it), else in one of its own, "Redraw ...".

    The new page is built beside the old one, then its template, scale and views move
    onto the old page and the old page's drawing is removed. Until then the old drawing's
    objects carry stand-in labels, so the new ones get the labels they are given; on
    failure they get theirs back and everything new is removed.
    """
    page = supermodel.Page
    old = _drawing_on(page)
    labels = {o.Name: o.Label for o in old}
    wanted = {name: getattr(supermodel, name) for name in OPTION_PROPERTIES}
    own = _opens_own_transaction(doc)
    if own:
        _record_option_edit(doc, supermodel, wanted)
    before = {o.Name for o in doc.Objects}
    try:
        for item in old:
            item.Label = f"{item.Name} (redrawn)"
        new_page, views = _build_page(doc, supermodel.Source, drawing)
        dimensions = _annotate(new_page, views, drawing)
        _move_drawing(doc, new_page, page, old)
        _record_drawing(supermodel, drawing.opts, decision_report)
        if own:
            doc.commitTransaction()
    except Exception:
        if own:
            doc.abortTransaction()
            show_options(supermodel, wanted)  # the edit stays, to be corrected
        _remove_made(doc, before)
        for name, label in labels.items():
            if doc.getObject(name) is not None:
                doc.getObject(name).Label = label
        raise
    return dimensions


def _opens_own_transaction(doc) -> bool:
    """Whether a redraw needs a transaction of its own: undo is on and none is open."""
    return bool(doc.UndoMode) and not doc.HasPendingTransaction \
        and FreeCAD.getActiveTransaction() is None


def _record_option_edit(doc, supermodel, wanted: dict) -> None:
    """Open the redraw's own transaction with the option edit in it: the edit was made
    outside any transaction, so Undo would keep the new options with the old page (and
    the next recompute would redraw again). The drawn values are put back unrecorded,
    and the edit made again inside the transaction."""
    show_options(supermodel, drawn_values(supermodel))
    doc.openTransaction(f"Redraw {supermodel.Label}")
    show_options(supermodel, wanted)


def _drawing_on(page) -> list:
    """What a redraw of ``page`` replaces, dependent objects first: its views of parts
    (with the dimensions and annotations on them) and the hidden features only they show
    (cut solids, cutting lines). Views on the page that stand on their own, such as a
    note or an image the user added, stay."""
    views = [v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewPart")]
    names = {v.Name for v in views}
    dependent = [v for v in page.Views if v.Name not in names
                 and any(o.Name in names for o in v.OutList)]
    names |= {v.Name for v in dependent}
    helpers = [o for v in views for o in v.OutList if o.TypeId == "Part::Feature"
               and all(i.Name in names for i in o.InList)]
    old = dependent + views + helpers
    return _dependents_first(list({o.Name: o for o in old}.values()))


def _dependents_first(objects: list) -> list:
    """``objects`` ordered so that each comes before those of them it links to (FreeCAD
    0.20.2's ``TopologicalSortedObjects`` loses objects after an undo and a redo)."""
    names, seen, ordered = {o.Name for o in objects}, set(), []

    def visit(obj) -> None:
        seen.add(obj.Name)
        for target in obj.OutList:
            if target.Name in names and target.Name not in seen:
                visit(target)
        ordered.append(obj)

    for obj in objects:
        if obj.Name not in seen:
            visit(obj)
    return ordered[::-1]


def _move_drawing(doc, new_page, page, old: list) -> None:
    """Give ``page`` the template, scale and views of ``new_page``, then remove
    ``new_page`` (emptied first: a page takes its views and template with it), the
    ``old`` drawing and the old template.

    The views move as a list, not by ``addView``, which would centre them on the sheet
    and might rescale them. The template is replaced, not given the new file: an undo
    restores a changed file after its texts, and the template then resets its texts
    from the file. The old one is touched before it goes: TechDraw's tab of a page
    draws its template again only when that is touched, and an undo brings it back as
    it was removed."""
    gone = {o.Name for o in old}
    kept = [v for v in page.Views if v.Name not in gone]
    views, template, scale = list(new_page.Views), new_page.Template, new_page.Scale
    new_page.Views = []
    new_page.Template = None
    doc.removeObject(new_page.Name)
    old_template = page.Template
    page.Template = template
    page.Scale = scale
    page.Views = kept + views
    for item in old:
        if doc.getObject(item.Name) is not None:  # a view takes its dimensions with it
            doc.removeObject(item.Name)
    if old_template is not None:
        label = old_template.Label
        old_template.touch()
        doc.removeObject(old_template.Name)
        template.Label = label


def _remove_made(doc, before: set) -> None:
    """Remove the objects made since ``before`` (the names then), dependents first."""
    for name in [o.Name for o in doc.Objects if o.Name not in before][::-1]:
        if doc.getObject(name) is not None:
            doc.removeObject(name)
