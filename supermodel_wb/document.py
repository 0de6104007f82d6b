"""The drawing in the document: the TechDraw page and the SuperModel object, made in one
undoable transaction; on failure the transaction is aborted and any leftovers removed, so
the document is as it was."""
from __future__ import annotations

import FreeCAD

from algorithms.standards import format_scale

from .objects import SuperModel
from .techdraw_page import (
    add_centre_lines,
    add_cutting_planes,
    add_section_hatching,
    add_viewing_arrows,
    build_page,
    wait_for_views,
)

__all__ = ["add_to_document"]


def add_to_document(doc, obj, layout, placed, title, opts, centres, arrows, labels,
                     decision_report: str, sections: tuple):
    """The page and the SuperModel object, in one transaction; nothing left on failure."""
    cuts, section_solids, planes, hatching, junctions = sections
    before = {o.Name for o in doc.Objects}
    doc.openTransaction("Make drawing")
    try:
        page, views = build_page(doc, obj, obj.Name, layout, placed, title, opts.projection,
                                 opts.hidden_lines, labels, sections=cuts,
                                 section_solids=section_solids)
        supermodel = doc.addObject("App::FeaturePython", f"{obj.Name}_SuperModel")
        SuperModel(supermodel)
        supermodel.Label = f"{obj.Label} SuperModel"
        supermodel.Source = obj
        supermodel.Page = page
        supermodel.Projection = opts.projection
        supermodel.Sheet = opts.sheet or "auto"
        supermodel.Scale = _scale_choice(opts.scale)
        supermodel.HiddenLines = opts.hidden_lines
        supermodel.PictorialView = opts.pictorial
        supermodel.DecisionReport = decision_report
        earlier = next((o for o in obj.InList if o is not supermodel
                        and getattr(o, "FaceClasses", "")), None)
        if earlier is not None:  # the classes set before this drawing come with it
            supermodel.FaceClasses = earlier.FaceClasses
        if FreeCAD.GuiUp:
            from .view_providers import ViewProviderSuperModel

            ViewProviderSuperModel(supermodel.ViewObject)
        wait_for_views(page)
        add_centre_lines(views, [spec for spec, _ in placed], centres)
        add_viewing_arrows(views, [spec for spec, _ in placed], arrows)
        add_cutting_planes(views, [spec for spec, _ in placed], cuts, planes)
        add_section_hatching(views, [spec for spec, _ in placed], cuts, hatching, junctions)
        doc.commitTransaction()
    except Exception:
        doc.abortTransaction()
        for name in [o.Name for o in doc.Objects if o.Name not in before][::-1]:
            if doc.getObject(name) is not None:
                doc.removeObject(name)
        raise
    return supermodel, page


def _scale_choice(scale: float | None) -> str:
    return "auto" if scale is None else format_scale(scale)
