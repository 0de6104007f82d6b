"""The ``SuperModel`` document object: the source solid, its page and the options.

Proxies live in this module and must never move or be renamed: saved documents record
``supermodel_wb.objects.SuperModel`` (STYLE.md, the SheetMetal lesson). Properties are
(re)created by the idempotent :meth:`SuperModel.set_properties`, also run when an old
document is restored, so files made by earlier versions open.
"""
from __future__ import annotations

import FreeCAD

from algorithms.standards import SHEET_SIZES, STANDARD_SCALES, format_scale

__all__ = ["SuperModel", "SHEET_CHOICES", "SCALE_CHOICES", "largest_solid"]

SHEET_CHOICES = ["auto"] + list(SHEET_SIZES)
SCALE_CHOICES = ["auto"] + [format_scale(s) for s in STANDARD_SCALES]

# (type, name, group, tooltip)
_PROPERTIES = (
    ("App::PropertyLink", "Source", "Source", "The object whose solid is drawn"),
    ("App::PropertyLink", "Page", "Drawing", "The TechDraw page made from the source"),
    ("App::PropertyEnumeration", "Projection", "Options",
     "first: first-angle projection (ISO, BS 8888); third: third-angle (ASME)"),
    ("App::PropertyEnumeration", "Sheet", "Options", "Sheet size, or auto"),
    ("App::PropertyEnumeration", "Scale", "Options", "ISO 5455 scale, or auto"),
    ("App::PropertyBool", "HiddenLines", "Options", "Show hidden detail in orthographic views"),
    ("App::PropertyBool", "PictorialView", "Options", "Add an isometric pictorial view"),
    ("App::PropertyInteger", "FaceCount", "Solid", "Faces of the drawn solid"),
    ("App::PropertyInteger", "EdgeCount", "Solid", "Edges of the drawn solid"),
    ("App::PropertyFloat", "Volume", "Solid", "Volume of the drawn solid, mm^3"),
    ("App::PropertyString", "Status", "Solid", "What the last check of the source found"),
    ("App::PropertyString", "DecisionReport", "Drawing",
     "Why each view was drawn (thesis chapter 6), as JSON: the decision panel shows it"),
    ("App::PropertyString", "FaceClasses", "Function",
     "Function class of each face (thesis 4.5) with its signature, as JSON: set them with "
     "supermodel_wb.taxonomy or the face class panel"),
    ("App::PropertyString", "UnmatchedFaces", "Function",
     "Classed faces not found again after the source changed, as JSON: class them again"),
)
_READ_ONLY = ("FaceCount", "EdgeCount", "Volume", "Status", "DecisionReport", "FaceClasses",
              "UnmatchedFaces")


def largest_solid(shape):
    """The solid of largest volume in ``shape``, and how many solids it has."""
    solids = shape.Solids if shape is not None and not shape.isNull() else []
    if not solids:
        return None, 0
    return max(solids, key=lambda s: s.Volume), len(solids)


class SuperModel:
    """Proxy of the FeaturePython object that ties a source solid to its drawing."""

    def __init__(self, obj):
        obj.Proxy = self
        self.set_properties(obj)

    def set_properties(self, obj) -> None:
        """Add any property ``obj`` lacks; safe to run again on restored documents."""
        for type_name, name, group, tooltip in _PROPERTIES:
            if name not in obj.PropertiesList:
                obj.addProperty(type_name, name, group, tooltip)
                if name == "Projection":
                    obj.Projection = ["first", "third"]
                elif name == "Sheet":
                    obj.Sheet = SHEET_CHOICES
                elif name == "Scale":
                    obj.Scale = SCALE_CHOICES
                elif name in ("HiddenLines", "PictorialView"):
                    setattr(obj, name, True)
        for name in _READ_ONLY:
            obj.setEditorMode(name, 1)

    def onDocumentRestored(self, obj) -> None:
        self.set_properties(obj)

    def execute(self, obj) -> None:
        """Re-read the source: the counts follow the solid when the model changes."""
        source = obj.Source
        solid, count = largest_solid(getattr(source, "Shape", None)) if source else (None, 0)
        if solid is None:
            obj.Status = "the source has no solid: nothing can be drawn"
            FreeCAD.Console.PrintWarning(f"{obj.Label}: {obj.Status}\n")
            return
        obj.FaceCount, obj.EdgeCount, obj.Volume = len(solid.Faces), len(solid.Edges), solid.Volume
        from .taxonomy import rematch  # the taxonomy reads this module: imported late

        unmatched = rematch(obj)
        status = "ok" if count == 1 else f"ok; {count} solids, the largest is drawn"
        if unmatched:
            status += (f"; {len(unmatched)} classed faces not found again, class them "
                       f"again: {', '.join(unmatched)}")
            FreeCAD.Console.PrintWarning(f"{obj.Label}: {status}\n")
        obj.Status = status

    def dumps(self):
        return None

    def loads(self, state):
        return None

    # FreeCAD 0.20 calls these names; 0.21 and later call dumps/loads.
    __getstate__ = dumps
    __setstate__ = loads
