"""The dimensioning scheme on the TechDraw page: each :class:`DimensionItem` a native
DrawViewDimension on its view, its text where our placement put it.

An item says what it measures in model terms (``algorithms.features.measures``);
:func:`dimension_request` turns that into the request ``techdraw_dimensions`` resolves
against the view's own vertices and edges:

* a :class:`LinearMeasure` is a "linear" request (its points along its axis);
* a :class:`CircleMeasure` seen along its axis is a "diameter" or "radius" request, by
  the callout's kind; a note on a leader (a hole callout "4× Ø9 THRU ⌴Ø15 ↧9", a chamfer
  on a hole's edge "2×45°") is a Diameter dimension on the circle with the whole callout
  as its text (``format_spec``: a printf spec when TechDraw can print it from the
  diameter, else Arbitrary text), which TechDraw's GUI is told to draw level on a
  shoulder at the end of a leader (``_NOTE_STYLE``);
* a :class:`CircleMeasure` whose axis lies in the view's plane is a diameter seen side
  on: a "linear" request across the silhouette, between ``centre ± radius·n`` (``n`` in
  the view's plane, square to the axis), printing the callout with its Ø. TechDraw's
  silhouette (outline) edges of a cylinder end on its end circle exactly there, as
  vertices of the view (checked on 0.20.2: a Ø24 boss seen from the front has vertices
  at x = 68 and 92 at its top); a hole's silhouette is hidden, and hidden lines have no
  vertices, so a hole's diameter seen side on is not found;
* an :class:`AngleMeasure` is an "angle" request between its two edges.

Where TechDraw puts a dimension's text (FreeCAD 0.19 to 1.x, the same code:
QGIViewDimension::updateView centres the label at ``(X, -Y)`` in the dimension's
graphics item, and QGSPage::addDimToParent makes that item a child of its view's at the
view's origin): ``X``/``Y`` are the centre of the text, in page mm (the view's scale
does not apply), +Y up, relative to the view's own ``X``/``Y``, which is where TechDraw
centres the view's geometry. Seen on 0.20.2's exported page
(tests/gui/test_scheme_page_gui.py): the text moves by exactly the change of X/Y in page
mm, up for +Y, not times the view's scale, and by exactly the change of the views' X/Y
from one view to another. DrawPage.addView leaves a dimension's X/Y as they are (it
centres only other views on the page), and they are saved with the document. Our
placement gives a text's baseline centre; TechDraw's label box is taken to be centred
half a text height above it, which is near but not exactly TechDraw's box (its margins
and line height are the font's).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np

from algorithms.dimensioning.items import DimensionItem
from algorithms.drawing.primitives import Dimension
from algorithms.features.measures import AngleMeasure, CircleMeasure, LinearMeasure
from algorithms.geometry import unit

from .techdraw_dimensions import (
    DimensionNotFound,
    DimensionRequest,
    add_dimension,
    page_of,
    reference_drift,
)
from .techdraw_page import model_origin_in_view, wait_for_views

__all__ = ["SchemeDimensions", "add_scheme_dimensions", "dimension_request", "dimension_xy"]

#: How TechDraw's GUI draws a note on a leader (ViewProviderDimension, FreeCAD 0.20 to
#: 1.x): "ISO Referencing" sets the text level on a shoulder line, "Reduced" draws one
#: line from the circle to the shoulder, arrow on the circle. TechDraw's default ("ISO
#: Oriented", "Normal") draws a diameter line through the centre out to the text turned
#: along it (seen on 0.20.2's exported page of the counterbored plate).
_NOTE_STYLE = (("StandardAndStyle", "ISO Referencing"), ("RenderingExtent", "Reduced"))
#: How far from 0 or 1 the cosine of a circle's axis and the view's direction may be for
#: the view to see the circle as a circle, or side on.
_SQUARE = 1e-9


class SchemeDimensions(NamedTuple):
    """What :func:`add_scheme_dimensions` did: ``added`` item name → the
    DrawViewDimension's object Name; ``not_added`` item name → why it is not on the page."""

    added: dict[str, str]
    not_added: dict[str, str]


def add_scheme_dimensions(views_by_name: Mapping[str, object], items: Sequence[DimensionItem],
                          placed: Mapping[str, Dimension] | None = None,
                          model_origins: Mapping[str, tuple[float, float]] | None = None,
                          ) -> SchemeDimensions:
    """Put every item on its view (``views_by_name``: our view names to computed
    DrawViewParts on one page, as ``build_page`` returns them).

    References are chosen from the views' final projection (the page is recomputed
    first) and checked once the page is recomputed with its dimensions: an item the page
    cannot show (no such view, the view lacks its vertex or edge, the view sees its axis
    foreshortened, the references name other geometry after the recompute) is left out
    and said why in ``not_added``; the document then holds no dimension of it. An item in ``placed`` (our placement's
    dimensions by item name, sheet mm) gets its text where placement put it: relative to
    the view's X/Y, or, given ``model_origins`` (where the layout put each view's model
    origin on the sheet, ``Layout.origins``), relative to the geometry TechDraw draws,
    which is exact even where TechDraw centres a view elsewhere than the layout did.
    """
    placed = placed or {}
    model_origins = model_origins or {}
    page = page_of(next(iter(views_by_name.values()))) if views_by_name else None
    if page is not None:
        wait_for_views(page)   # references are chosen from the views' final projection
    added: dict[str, str] = {}
    not_added: dict[str, str] = {}
    requests: dict[str, DimensionRequest] = {}
    anchors: dict[str, np.ndarray] = {}
    for item in items:
        view = views_by_name.get(item.view)
        if view is None:
            not_added[item.name] = f"the page has no {item.view} view"
            continue
        try:
            requests[item.name] = dimension_request(item, view)
            position = None
            if item.name in placed:
                if item.view not in anchors:
                    anchors[item.view] = _text_anchor(view, model_origins.get(item.view))
                position = dimension_xy(placed[item.name], anchors[item.view])
            added[item.name] = add_dimension(view, requests[item.name], position)
            if item.leader:
                _draw_as_note(view.Document.getObject(added[item.name]))
        except (DimensionNotFound, ValueError) as error:
            not_added[item.name] = str(error)
    if added:
        _remove_drifted(page, {name: requests[name] for name in added}, added, not_added)
    return SchemeDimensions(added, not_added)


def _draw_as_note(dimension) -> None:
    """Have TechDraw's GUI draw a note on a leader as one: its text level on a shoulder
    (``_NOTE_STYLE``). Made without the GUI, a dimension has no view object to say so:
    the page then shows TechDraw's preferred style (a diameter line through the centre
    to a text along it) until the page is drawn again in the GUI."""
    view_object = getattr(dimension, "ViewObject", None)
    if view_object is None:
        return
    for name, value in _NOTE_STYLE:
        if name in view_object.PropertiesList:
            setattr(view_object, name, value)


def _remove_drifted(page, requests: Mapping[str, DimensionRequest], added: dict[str, str],
                    not_added: dict[str, str]) -> None:
    """Recompute the page (its dimensions for the first time, any view the dimensions'
    stand-ins touched again) and take off it each dimension whose references no longer
    measure its request, saying why in ``not_added``. Its stand-ins stay, not shown:
    removing one would renumber the cosmetic vertices after it, which other dimensions
    name."""
    wait_for_views(page)
    for name, request in requests.items():
        why = reference_drift(page.Document.getObject(added[name]), request)
        if why is not None:
            page.Document.removeObject(added.pop(name))
            not_added[name] = why


def dimension_request(item: DimensionItem, view) -> DimensionRequest:
    """The request for ``item`` on ``view`` (see the module notes). Raises ``ValueError``
    when the view cannot show the item's circle as the item states it."""
    measure = item.measure
    if isinstance(measure, LinearMeasure):
        return DimensionRequest("linear", item.callout, points=measure.points,
                                axis=measure.axis)
    if isinstance(measure, AngleMeasure):
        return DimensionRequest("angle", item.callout, lines=measure.lines)
    if isinstance(measure, CircleMeasure):
        return _circle_request(item, measure, view)
    raise ValueError(f"item {item.name}: no TechDraw dimension measures a "
                     f"{type(measure).__name__}")


def _circle_request(item: DimensionItem, circle: CircleMeasure, view) -> DimensionRequest:
    """A diameter or radius where the view sees the circle as one, a linear diameter
    across the silhouette where it sees the circle side on."""
    direction = unit(tuple(view.Direction))
    axis = unit(circle.axis)
    along = abs(float(axis @ direction))
    kind = "diameter" if item.leader else item.callout.kind
    if along >= 1.0 - _SQUARE:
        if kind not in ("diameter", "radius"):
            raise ValueError(f"view {view.Label}: a {kind} callout on a circle")
        return DimensionRequest(kind, item.callout, centre=circle.centre, radius=circle.radius)
    if along > _SQUARE:
        raise ValueError(f"view {view.Label} sees the axis {circle.axis} of the circle at "
                         f"{circle.centre} obliquely: it shows the circle as an ellipse")
    if item.leader or kind != "diameter":
        what = "a note on a leader" if item.leader else f"a {kind}"
        raise ValueError(f"view {view.Label} sees the circle at {circle.centre} side on: "
                         f"{what} is drawn where the circle is seen as a circle")
    across = np.cross(direction, axis)
    centre = np.asarray(circle.centre, dtype=float)
    ends = tuple(tuple(float(c) for c in centre + side * circle.radius * across)
                 for side in (-1.0, 1.0))
    return DimensionRequest("linear", item.callout, points=ends,
                            axis=tuple(float(c) for c in across))


def _text_anchor(view, model_origin: tuple[float, float] | None) -> np.ndarray:
    """The sheet point our placement's positions are taken relative to, for a dimension's
    X/Y: the view's X/Y; given where the layout put the view's model origin, that point
    moved by where TechDraw draws the model origin from the view's X/Y (its unscaled
    offset times the view's scale)."""
    if model_origin is None:
        # X/Y are App::PropertyDistance on DrawView from 0.20 to 1.x: Quantities in mm.
        return np.array([view.X.Value, view.Y.Value])
    drawn_offset = float(view.Scale) * np.array(model_origin_in_view(view))
    return np.asarray(model_origin, dtype=float) - drawn_offset


def dimension_xy(dimension: Dimension, anchor) -> tuple[float, float]:
    """A DrawViewDimension's X/Y for the text our placement put at
    ``dimension.text_position`` (the baseline's centre, sheet mm): the centre of the
    text, half a text height up from its baseline, relative to ``anchor``."""
    turn = math.radians(dimension.text_rotation_deg)
    up = np.array([-math.sin(turn), math.cos(turn)])
    centre = np.asarray(dimension.text_position, dtype=float) + dimension.text_height / 2 * up
    x, y = centre - np.asarray(anchor, dtype=float)
    return float(x), float(y)
