"""The ``SuperModel`` document object: the source solid, its page and the options.

Proxies live in this module and must never move or be renamed: saved documents record
``supermodel_wb.objects.SuperModel`` (STYLE.md, the SheetMetal lesson). Properties are
(re)created by the idempotent :meth:`SuperModel.set_properties`, also run when an old
document is restored, so files made by earlier versions open.

The object is parametric: change an option property (Projection, Scale, Sections, ...)
and recompute, and the page is drawn again by :func:`supermodel_wb.build_drawing` with the
options the properties hold. ``DrawnOptions`` records the options the page was drawn
with; a page whose options differ from the properties is redrawn by
:class:`_RedrawBeforeRecompute` just before the document recomputes, not in
:meth:`SuperModel.execute` (see there for why), and in the transaction that is open, so
that the edit and the new page are one undoable step.
"""
from __future__ import annotations

import json
import traceback

import FreeCAD

from algorithms.options import DrawingOptions
from algorithms.standards import SHEET_SIZES, STANDARD_SCALES, format_scale

from .drawing_hook import build_drawing
from .errors import SuperModelError
from .face_records import rematch

__all__ = ["SuperModel", "SHEET_CHOICES", "SCALE_CHOICES", "OPTION_PROPERTIES",
           "largest_solid", "drawing_options", "show_options", "mark_drawn", "drawn_values",
           "needs_redraw"]

SHEET_CHOICES = ["auto"] + list(SHEET_SIZES)
SCALE_CHOICES = ["auto"] + [format_scale(s) for s in STANDARD_SCALES]

#: Each option property and the option of ``build_drawing`` it sets ("auto" and an empty
#: title are the option left to the algorithms: None).
OPTION_PROPERTIES = {
    "Projection": "projection", "Sheet": "sheet", "Scale": "scale",
    "HiddenLines": "hidden_lines", "PictorialView": "pictorial", "Title": "title",
    "ViewSelection": "view_selection", "AuxiliaryViews": "auxiliary_views",
    "Sections": "sections", "SectionMode": "section_mode",
    "SectionStrategy": "section_strategy",
}

_REDRAWS = "; changing it and recomputing redraws the page"
# (type, name, group, tooltip)
_PROPERTIES = (
    ("App::PropertyLink", "Source", "Source",
     "The object whose solid is drawn (set when the drawing is made)"),
    ("App::PropertyLink", "Page", "Drawing", "The TechDraw page made from the source"),
    ("App::PropertyEnumeration", "Projection", "Options",
     "first: first-angle projection (ISO, BS 8888); third: third-angle (ASME)" + _REDRAWS),
    ("App::PropertyEnumeration", "Sheet", "Options", "Sheet size, or auto" + _REDRAWS),
    ("App::PropertyEnumeration", "Scale", "Options", "ISO 5455 scale, or auto" + _REDRAWS),
    ("App::PropertyBool", "HiddenLines", "Options",
     "Show hidden detail in orthographic views" + _REDRAWS),
    ("App::PropertyBool", "PictorialView", "Options",
     "Add an isometric pictorial view" + _REDRAWS),
    ("App::PropertyString", "Title", "Options",
     "The title in the title block; empty: the part's label" + _REDRAWS),
    ("App::PropertyEnumeration", "ViewSelection", "Options",
     "B: thesis Algorithm B chooses the views; A: Algorithm A (exact, slower)" + _REDRAWS),
    ("App::PropertyBool", "AuxiliaryViews", "Options",
     "Let Algorithm C add auxiliary views (thesis 11.5.1)" + _REDRAWS),
    ("App::PropertyBool", "Sections", "Options",
     "Let Algorithm D draw views in section; off: exterior views only" + _REDRAWS),
    ("App::PropertyEnumeration", "SectionMode", "Options",
     "on-line: Algorithm D's fast evidence; off-line: a full hidden-line run first "
     "(thesis 7.3.8)" + _REDRAWS),
    ("App::PropertyEnumeration", "SectionStrategy", "Options",
     "Ask Algorithm E for a strategy of thesis 7.4 (S1-S6), taken where it can be "
     "carried out; auto: Algorithm E chooses" + _REDRAWS),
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
    ("App::PropertyString", "DrawnOptions", "Drawing",
     "The option properties the page was drawn with, as JSON"),
)
#: What a new property starts as: an enumeration's choices (the first is chosen) or a value.
_INITIAL = {
    "Projection": ["first", "third"], "Sheet": SHEET_CHOICES, "Scale": SCALE_CHOICES,
    "ViewSelection": ["B", "A"], "SectionMode": ["on-line", "off-line"],
    "SectionStrategy": ["auto", "S1", "S2", "S3", "S4", "S5", "S6"],
    "HiddenLines": True, "PictorialView": True, "AuxiliaryViews": True, "Sections": True,
}
# The links are made with the drawing: the page's views and the face classes belong to
# that source, so they are shown but not edited.
_READ_ONLY = ("Source", "Page", "FaceCount", "EdgeCount", "Volume", "Status",
              "DecisionReport", "FaceClasses", "UnmatchedFaces")
_EDITABLE, _SHOWN_READ_ONLY, _HIDDEN = 0, 1, 2


def largest_solid(shape):
    """The solid of largest volume in ``shape``, and how many solids it has."""
    solids = shape.Solids if shape is not None and not shape.isNull() else []
    if not solids:
        return None, 0
    return max(solids, key=lambda s: s.Volume), len(solids)


def _option_values(sm) -> dict:
    return {name: getattr(sm, name) for name in OPTION_PROPERTIES}


def drawing_options(sm) -> dict:
    """The options of ``build_drawing`` that ``sm``'s option properties ask for."""
    return {keyword: None if getattr(sm, name) in ("auto", "") else getattr(sm, name)
            for name, keyword in OPTION_PROPERTIES.items()}


def show_options(sm, values: dict | DrawingOptions) -> None:
    """Set the option properties: from option properties' ``values`` by name, or from the
    options a drawing was made with."""
    if isinstance(values, DrawingOptions):
        values = {name: _property_value(name, getattr(values, keyword))
                  for name, keyword in OPTION_PROPERTIES.items()}
    for name, value in values.items():
        setattr(sm, name, value)


def _property_value(name: str, option):
    if option is None:
        return "" if name == "Title" else "auto"
    return format_scale(option) if name == "Scale" else option


def mark_drawn(sm) -> None:
    """Record the option properties as those the page is drawn with."""
    sm.DrawnOptions = json.dumps(_option_values(sm), sort_keys=True)


def drawn_values(sm) -> dict:
    """The option properties the page was drawn with."""
    return json.loads(sm.DrawnOptions) if sm.DrawnOptions else {}


def needs_redraw(sm) -> bool:
    """Whether ``sm`` has a page not drawn with the options its properties hold."""
    return sm.Page is not None and _option_values(sm) != drawn_values(sm)


def _adopt_earlier_drawing(obj) -> None:
    """A page drawn before the object was parametric (a document of an earlier version):
    its options are taken as they are, so opening it redraws nothing. Those it had no
    property for are read off what was drawn: sections when Algorithm D judged the views,
    Algorithm A's views, a title other than the part's label."""
    report = json.loads(obj.DecisionReport or "{}").get("views", [])
    obj.Sections = any("section" in view for view in report)
    if any(view.get("decision", {}).get("algorithm", "").startswith("Algorithm A")
           for view in report):
        obj.ViewSelection = "A"
    template = obj.Page.Template
    title = template.EditableTexts.get("Title", "") if template is not None else ""
    if obj.Source is not None and title not in ("", obj.Source.Label):
        obj.Title = title
    mark_drawn(obj)


def _show_editable_options(obj) -> None:
    """Options can be edited when there is a page to redraw (an object made only to
    class faces has none)."""
    mode = _EDITABLE if obj.Page is not None else _SHOWN_READ_ONLY
    for name in OPTION_PROPERTIES:
        obj.setEditorMode(name, mode)


class SuperModel:
    """Proxy of the FeaturePython object that ties a source solid to its drawing."""

    def __init__(self, obj):
        obj.Proxy = self
        self.set_properties(obj)
        _RedrawBeforeRecompute.watch()

    def set_properties(self, obj) -> None:
        """Add any property ``obj`` lacks; safe to run again on restored documents."""
        for type_name, name, group, tooltip in _PROPERTIES:
            if name not in obj.PropertiesList:
                obj.addProperty(type_name, name, group, tooltip)
                if name in _INITIAL:
                    setattr(obj, name, _INITIAL[name])
        if obj.Page is not None and not obj.DrawnOptions:
            _adopt_earlier_drawing(obj)
        for name in _READ_ONLY:
            obj.setEditorMode(name, _SHOWN_READ_ONLY)
        obj.setEditorMode("DrawnOptions", _HIDDEN)
        _show_editable_options(obj)

    def onDocumentRestored(self, obj) -> None:
        self.set_properties(obj)
        _RedrawBeforeRecompute.watch()

    def onChanged(self, obj, prop: str) -> None:
        if prop == "Page" and "DrawnOptions" in obj.PropertiesList:
            _show_editable_options(obj)

    def execute(self, obj) -> None:
        """Re-read the source (the counts and the face classes follow the solid), and
        fail, with the reason, when the page could not be drawn with the options.

        The page is not redrawn here: objects removed during a recompute are removed by
        FreeCAD only at its end, by name, and on FreeCAD 0.20.2 again at the next
        recompute after an undo brought them back; and FreeCAD refuses the recompute the
        new page needs inside this one. :class:`_RedrawBeforeRecompute` redraws it first.
        """
        self._check_source(obj)
        if needs_redraw(obj):
            reason = getattr(self, "redraw_error", None) or (
                "recompute the document to redraw it")
            changed = sorted(name for name, value in drawn_values(obj).items()
                             if getattr(obj, name) != value)
            raise SuperModelError(f"{obj.Label}: the page is not drawn with the new "
                                  f"{', '.join(changed) or 'options'}: {reason}")

    def _check_source(self, obj) -> None:
        source = obj.Source
        solid, count = largest_solid(getattr(source, "Shape", None)) if source else (None, 0)
        if solid is None:
            obj.Status = "the source has no solid: nothing can be drawn"
            FreeCAD.Console.PrintWarning(f"{obj.Label}: {obj.Status}\n")
            return
        obj.FaceCount, obj.EdgeCount, obj.Volume = len(solid.Faces), len(solid.Edges), solid.Volume
        unmatched = rematch(obj, solid)
        status = "ok" if count == 1 else f"ok; {count} solids, the largest is drawn"
        if unmatched:
            status += (f"; {len(unmatched)} classed faces not found again, class them "
                       f"again: {', '.join(unmatched)}")
            FreeCAD.Console.PrintWarning(f"{obj.Label}: {status}\n")
        obj.Status = status

    def redraw(self, obj) -> None:
        """Draw the page again with the options the properties hold, the way
        ``make_drawing`` draws it; a failure is kept for :meth:`execute` to report, and
        leaves the page as it was."""
        self.redraw_error = _why_not_now(obj)
        if self.redraw_error:
            return
        try:
            build_drawing(obj.Document, obj.Source, supermodel=obj, **drawing_options(obj))
        except SuperModelError as error:
            self.redraw_error = str(error)
        except Exception as error:  # noqa: BLE001 - execute() reports it as obj's error
            FreeCAD.Console.PrintLog(traceback.format_exc())
            self.redraw_error = f"{type(error).__name__}: {error}"

    def dumps(self):
        return None

    def loads(self, state):
        return None

    # FreeCAD 0.20 calls these names; 0.21 and later call dumps/loads.
    __getstate__ = dumps
    __setstate__ = loads


def _why_not_now(obj) -> str | None:
    """Why the page cannot be redrawn just before this recompute, if it cannot: before
    the recompute the source may not be up to date yet."""
    if obj.Source is None:
        return "it has no source any more"
    if any("Touched" in o.State for o in [obj.Source] + obj.Source.OutListRecursive):
        return "the part changed too; recompute once more to redraw the page from it"
    return None


class _RedrawBeforeRecompute:
    """A document observer that redraws, just before a document recomputes, the pages of
    its SuperModel objects whose option properties changed.

    There FreeCAD has not yet queued the document's objects: the old page's views are
    removed at once, the new ones are recomputed with the rest, and what is done goes
    into the transaction already open (the property editor's, or a script's), so Undo
    takes back the edit and the new page together.
    """

    _watching = False

    @classmethod
    def watch(cls) -> None:
        """Install the observer once per FreeCAD session."""
        if not cls._watching:
            FreeCAD.addDocumentObserver(cls())
            cls._watching = True

    def slotBeforeRecomputeDocument(self, doc) -> None:
        for obj in [o for o in doc.Objects if isinstance(getattr(o, "Proxy", None), SuperModel)]:
            if needs_redraw(obj):
                obj.Proxy.redraw(obj)
