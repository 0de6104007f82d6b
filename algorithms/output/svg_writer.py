"""Write a :class:`~.drawing.Drawing` as a standalone SVG in millimetres.

The root element is ``width="420mm" height="297mm" viewBox="0 0 420 297"``; sheet
coordinates (y up) are written as ``svg_y = sheet height - y`` on every coordinate, not by
a flipping transform, so texts stay upright and stroke widths and dash lengths are plain
sheet millimetres.

Line types follow ISO 128-20 with the element lengths in multiples of d, the width of the
line being drawn (ISO 128-20, 5.1): hidden = dashed narrow (type 02: dash 12d, gap 3d);
centre = long-dash dotted narrow (type 04: long dash 24d, gap 3d, dot 0.5d, gap 3d); the
cutting plane is type 04 narrow, wide (thick) at its ends and at changes of direction.
Each curve's dash array comes from :func:`.line_types.fitted_dash_array`: compensated for
round caps and stretched so that the curve starts and ends with a dash. Visible lines are
wide (thick), every other kind narrow (thin): the thesis's 8.3.2 thick/thin distinction,
done with the stroke width instead of the thesis's parallel pen strokes. Curves too short
to render are left out and arcs are written in pieces of at most a third of a turn, a
full circle as three, so that every element written renders where it should
(:mod:`.drawable`).

Each curve element carries ``class`` (the :class:`~.drawing.LineKind` value) and, when it
has one, ``data-source``; views are ``<g id="view-NAME">`` groups; dimensions are ``<g
class="dimension">`` groups with ``data-kind``, ``data-view``, ``data-name`` and
``data-references``, drawn from :func:`~.drawing.dimension_strokes.dimension_strokes` (a
note's leader is a ``polyline class="thin leader"`` with a filled arrow on the feature).
"""
from __future__ import annotations

from xml.sax.saxutils import escape, quoteattr

from ..drawing.primitives import (
    Arc,
    Curve,
    Dimension,
    Drawing,
    Ellipse,
    Line,
    LineKind,
    LineWeights,
    Point,
    Polyline,
    Text,
    View,
)
from ..annotation.viewing_arrows import cutting_plane_ends
from ..drawing.dimension_strokes import (ARROW_ANGLE_DEG, ARROW_LENGTH, Arrow,
                                         dimension_strokes)
from ..sheet.layout import VIEW_LABEL_GAP, VIEW_LABEL_HEIGHT
from .drawable import arc_piece_ends, is_drawable
from .line_types import fitted_dash_array
from .sheet_svg import FONT_FAMILY, FONT_SIZE_PER_HEIGHT, sheet_svg_fragment, svg_number

__all__ = ["write_svg", "ARROW_LENGTH", "ARROW_ANGLE_DEG"]

#: A tolerance's deviations one text size smaller than the nominal (ISO 3098: 3.5 to 2.5).
TOLERANCE_HEIGHT_RATIO = 2.5 / 3.5

class _Canvas:
    """Sheet-to-SVG coordinate helper for one drawing."""

    def __init__(self, height: float) -> None:
        self.height = height

    def xy(self, p: Point) -> str:
        """``x,y`` of a sheet point in SVG coordinates."""
        return f"{svg_number(p[0])},{svg_number(self.height - p[1])}"


def _stroke_attrs(kind: LineKind, weights: LineWeights, length: float, closed: bool,
                  source: str | None, width: float | None = None,
                  extra_class: str = "") -> str:
    classes = kind.value + (f" {extra_class}" if extra_class else "")
    attrs = f' class="{classes}" stroke-width="{svg_number(width or weights.width(kind))}"'
    dashes = fitted_dash_array(kind, weights, length, closed) if width is None else ()
    if dashes:
        attrs += f' stroke-dasharray="{" ".join(svg_number(v) for v in dashes)}"'
    if source is not None:
        attrs += f" data-source={quoteattr(source)}"
    return attrs


def _arc_path(canvas: _Canvas, rx: float, ry: float, rotation_deg: float, point_at,
              start_deg: float, sweep_deg: float) -> str:
    """SVG path of an elliptical (or circular) arc in pieces of at most a third of a turn
    (:func:`.drawable.arc_piece_ends`), so that no piece's ends coincide and rounding them
    cannot move the arc; CCW on the sheet is sweep-flag 0 in SVG."""
    arc = f"A {svg_number(rx)} {svg_number(ry)} {svg_number(-rotation_deg)} 0 0"
    pieces = " ".join(f"{arc} {canvas.xy(point_at(end))}"
                      for end in arc_piece_ends(start_deg, sweep_deg))
    return f"M {canvas.xy(point_at(start_deg))} {pieces}"


def _sheet_curve(curve: Curve, view: View) -> Curve:
    """The curve scaled and moved into sheet mm."""
    s = view.scale
    if isinstance(curve, Line):
        return Line(view.to_sheet(curve.start), view.to_sheet(curve.end), curve.kind,
                    curve.source)
    if isinstance(curve, Arc):
        return Arc(view.to_sheet(curve.centre), curve.radius * s, curve.start_deg,
                   curve.end_deg, curve.kind, curve.source)
    if isinstance(curve, Ellipse):
        return Ellipse(view.to_sheet(curve.centre), curve.major_radius * s,
                       curve.minor_radius * s, curve.rotation_deg, curve.start_deg,
                       curve.end_deg, curve.kind, curve.source)
    return Polyline(tuple(view.to_sheet(p) for p in curve.points), curve.kind, curve.source)


def _points_svg(canvas: _Canvas, points: tuple[Point, ...] | list[Point]) -> str:
    return " ".join(canvas.xy(p) for p in points)


def _curve_svg(canvas: _Canvas, curve: Curve, weights: LineWeights) -> str:
    """One sheet-space curve as an SVG element (a group for cutting planes)."""
    attrs = _stroke_attrs(curve.kind, weights, curve.length(),
                          isinstance(curve, (Arc, Ellipse)) and curve.is_full, curve.source)
    if isinstance(curve, Arc):
        d = _arc_path(canvas, curve.radius, curve.radius, 0.0, curve.point_at,
                      curve.start_deg, curve.sweep_deg)
        return f'<path d="{d}"{attrs}/>'
    if isinstance(curve, Ellipse):
        d = _arc_path(canvas, curve.major_radius, curve.minor_radius, curve.rotation_deg,
                      curve.point_at, curve.start_deg, curve.sweep_deg)
        return f'<path d="{d}"{attrs}/>'
    points = (curve.start, curve.end) if isinstance(curve, Line) else curve.points
    if isinstance(curve, Line):
        (x1, y1), (x2, y2) = canvas.xy(curve.start).split(","), canvas.xy(curve.end).split(",")
        element = f'<line x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}"{attrs}/>'
    else:
        element = f'<polyline points="{_points_svg(canvas, points)}"{attrs}/>'
    if curve.kind is not LineKind.CUTTING_PLANE:
        return element
    ends = "".join(
        f'<polyline points="{_points_svg(canvas, piece)}"'
        f'{_stroke_attrs(curve.kind, weights, 0.0, False, None, weights.thick, "end")}/>'
        for piece in cutting_plane_ends(points))
    source = f" data-source={quoteattr(curve.source)}" if curve.source else ""
    return f'<g class="cutting_plane"{source}>{element}{ends}</g>'


def _text_svg(canvas: _Canvas, position: Point, text: str, height: float, rotation_deg: float,
              anchor: str, css_class: str, extra: str = "", tail: str = "") -> str:
    """A text element; ``tail`` is markup after the text inside it (a tspan)."""
    x, y = canvas.xy(position).split(",")
    rotate = f' transform="rotate({svg_number(-rotation_deg)} {x} {y})"' if rotation_deg else ""
    return (f'<text class="{css_class}" x="{x}" y="{y}" '
            f'font-size="{svg_number(height * FONT_SIZE_PER_HEIGHT)}" '
            f'text-anchor="{anchor}" font-family="{FONT_FAMILY}" fill="#000" stroke="none"'
            f'{rotate}{extra}>{escape(text)}{tail}</text>')


def _view_svg(canvas: _Canvas, view: View, weights: LineWeights) -> str:
    body = "".join(_curve_svg(canvas, _sheet_curve(c, view), weights) for c in view.curves
                   if is_drawable(c, view.scale))
    label = ""
    if view.label and view.curves:
        x0, y0, x1, _ = view.sheet_bounds()
        label = _text_svg(canvas, ((x0 + x1) / 2, y0 - VIEW_LABEL_GAP - VIEW_LABEL_HEIGHT),
                          view.label, VIEW_LABEL_HEIGHT, 0.0, "middle", "view-label")
    return (f"<g id={quoteattr('view-' + view.name)} class=\"view\" "
            f'data-kind="{view.kind.value}" data-scale="{svg_number(view.scale)}">'
            f"{body}{label}</g>")


def _arrow_svg(canvas: _Canvas, arrow: Arrow) -> str:
    tip, left, right = arrow.outline()
    return (f'<path class="arrow" d="M {canvas.xy(tip)} L {canvas.xy(left)} '
            f'L {canvas.xy(right)} Z" fill="#000" stroke="none"/>')


def _thin_line(canvas: _Canvas, p: Point, q: Point, weights: LineWeights, role: str) -> str:
    (x1, y1), (x2, y2) = canvas.xy(p).split(","), canvas.xy(q).split(",")
    return (f'<line class="thin {role}" x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}" '
            f'stroke-width="{svg_number(weights.thin)}"/>')


def _dimension_text_svg(canvas: _Canvas, dim: Dimension) -> str:
    """The text; a tolerance one size smaller after the nominal (ISO 129-1 allows the
    deviations a size smaller than the nominal's)."""
    tolerance = ""
    if dim.tolerance:
        size = svg_number(TOLERANCE_HEIGHT_RATIO * dim.text_height * FONT_SIZE_PER_HEIGHT)
        tolerance = f'<tspan class="tolerance" font-size="{size}"> {escape(dim.tolerance)}</tspan>'
    return _text_svg(canvas, dim.text_position, dim.main_text(), dim.text_height,
                     dim.text_rotation_deg, "middle", "dimension-text", tail=tolerance)


def _dimension_svg(canvas: _Canvas, dim: Dimension, weights: LineWeights) -> str:
    strokes = dimension_strokes(dim)
    parts = [_thin_line(canvas, p, q, weights, role) for role, p, q in strokes.lines
             if is_drawable(Line(p, q, LineKind.THIN))]
    if strokes.arc is not None and is_drawable(strokes.arc):
        arc = strokes.arc
        d = _arc_path(canvas, arc.radius, arc.radius, 0.0, arc.point_at, arc.start_deg,
                      arc.sweep_deg)
        parts.append(f'<path class="thin dimension-line" d="{d}" '
                     f'stroke-width="{svg_number(weights.thin)}"/>')
    if strokes.leader and is_drawable(Polyline(strokes.leader, LineKind.THIN)):
        points = _points_svg(canvas, strokes.leader)
        parts.append(f'<polyline class="thin leader" points="{points}" '
                     f'stroke-width="{svg_number(weights.thin)}"/>')
    parts += [_arrow_svg(canvas, arrow) for arrow in strokes.arrows]
    parts.append(_dimension_text_svg(canvas, dim))
    refs = quoteattr(" ".join(dim.references))
    return (f'<g class="dimension" data-kind="{dim.kind.value}" data-view={quoteattr(dim.view)} '
            f'data-name={quoteattr(dim.name)} '
            f'data-value="{svg_number(dim.value)}" data-unit={quoteattr(dim.unit)} '
            f'data-references={refs}>{"".join(parts)}</g>')


def _free_text_svg(canvas: _Canvas, text: Text) -> str:
    return _text_svg(canvas, text.position, text.text, text.height, text.rotation_deg,
                     text.anchor, "text")


def write_svg(drawing: Drawing, weights: LineWeights = LineWeights()) -> str:
    """The drawing as a standalone SVG document (a string), sized in mm.

    Order, bottom to top: sheet (frame, title block), views, dimensions, free texts.
    """
    sheet = drawing.sheet
    canvas = _Canvas(sheet.height)
    w, h = svg_number(sheet.width), svg_number(sheet.height)
    views = "".join(_view_svg(canvas, v, weights) for v in drawing.views)
    dims = "".join(_dimension_svg(canvas, d, weights) for d in drawing.dimensions)
    texts = "".join(_free_text_svg(canvas, t) for t in drawing.texts)
    return "\n".join([
        '<?xml version="1.0" encoding="UTF-8" standalone="no"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{w}mm" height="{h}mm" '
        f'viewBox="0 0 {w} {h}" data-weights="{svg_number(weights.thick)}/'
        f'{svg_number(weights.thin)}">',
        f"<title>{escape(drawing.title_block.title)}</title>",
        sheet_svg_fragment(sheet, drawing.title_block, weights),
        f'<g id="views" fill="none" stroke="#000" stroke-linecap="round" '
        f'stroke-linejoin="round">{views}</g>',
        f'<g id="dimensions" fill="none" stroke="#000" stroke-linecap="round">{dims}</g>',
        f'<g id="texts" fill="#000">{texts}</g>',
        "</svg>",
        "",
    ])
