"""Our own DXF writer: the drawing model as AutoCAD R12 ASCII DXF, in sheet millimetres.

The DXF of a drawing is this writer's, from the drawing model as the SVG (TechDraw's writer
puts a view's visible and hidden lines on one layer with one line type, and leaves out the
cosmetic centre lines and the hatching). One layer per
line meaning (ISO 128: VISIBLE, HIDDEN, CENTRE, ...) with the R12 line types CONTINUOUS,
DASHED and CENTER, so any CAD program shows the line styles. R12 has no ellipse entity:
ellipse arcs become polylines, fine enough at the drawing's scale. Curves too short to
render are left out, as from the SVG (:mod:`.drawable`).

The dimensions go on the layer DIMENSIONS as the strokes every writer draws (LINEs, an
ARC for an angle, SOLID arrowheads) and a TEXT 3.5 mm high along the line, not as R12
DIMENSION entities (whose block each reader redraws its own way). Texts stay ASCII:
the diameter, degree and plus-minus signs as AutoCAD's %%c, %%d and %%p, any other
symbol (×, the hole symbols) as ``\\U+`` and its four hex digits (``\\U+00D7`` for ×),
which AutoCAD and ezdxf read.
"""
from __future__ import annotations

import math

from ..drawing.dimension_strokes import dimension_strokes
from ..drawing.primitives import (Arc, Dimension, Drawing, Ellipse, Line, LineKind, Polyline,
                                  View)
from .drawable import arc_piece_ends, is_drawable

__all__ = ["write_dxf", "LAYERS", "DIMENSION_LAYER"]

#: Layer per line kind: (layer name, R12 line type, AutoCAD colour number).
LAYERS = {
    LineKind.VISIBLE: ("VISIBLE", "CONTINUOUS", 7),
    LineKind.HIDDEN: ("HIDDEN", "DASHED", 8),
    LineKind.CENTRE: ("CENTRE", "CENTER", 1),
    LineKind.CUTTING_PLANE: ("CUTTING_PLANE", "CENTER", 1),
    LineKind.HATCH: ("HATCH", "CONTINUOUS", 3),
    LineKind.THIN: ("THIN", "CONTINUOUS", 3),
}
#: The dimensions' layer: (name, line type, colour).
DIMENSION_LAYER = ("DIMENSIONS", "CONTINUOUS", 2)
_AUTOCAD_SIGNS = {"\u00d8": "%%c", "\u2205": "%%c", "\u2300": "%%c", "\u00b0": "%%d",
                  "\u00b1": "%%p"}
_LINE_TYPES = {
    "CONTINUOUS": ("Solid line", []),
    "DASHED": ("Dashed __ __ __", [3.0, -0.75]),
    "CENTER": ("Center ____ _ ____", [6.0, -0.75, 0.125, -0.75]),
}
_ELLIPSE_SEGMENTS_PER_TURN = 144


def _pairs(*items) -> list[str]:
    """Group code / value pairs as DXF lines."""
    lines = []
    for code, value in zip(items[::2], items[1::2]):
        lines += [str(code), value if isinstance(value, str) else f"{value:.6f}"]
    return lines


def _tables() -> list[str]:
    out = _pairs(0, "SECTION", 2, "TABLES", 0, "TABLE", 2, "LTYPE", 70, "3")
    for name, (description, pattern) in _LINE_TYPES.items():
        out += _pairs(0, "LTYPE", 2, name, 70, "0", 3, description, 72, "65",
                      73, str(len(pattern)), 40, sum(abs(p) for p in pattern))
        for element in pattern:
            out += _pairs(49, element)
    layers = list(LAYERS.values()) + [DIMENSION_LAYER]
    out += _pairs(0, "ENDTAB", 0, "TABLE", 2, "LAYER", 70, str(len(layers)))
    for layer, line_type, colour in layers:
        out += _pairs(0, "LAYER", 2, layer, 70, "0", 62, str(colour), 6, line_type)
    return out + _pairs(0, "ENDTAB", 0, "ENDSEC")


def _polyline(points, layer: str) -> list[str]:
    out = _pairs(0, "POLYLINE", 8, layer, 66, "1", 70, "0")
    for x, y in points:
        out += _pairs(0, "VERTEX", 8, layer, 10, x, 20, y)
    return out + _pairs(0, "SEQEND", 8, layer)


def _arc(layer: str, centre, radius: float, start_deg: float, sweep_deg: float) -> list[str]:
    """ARCs in pieces as the SVG's (:func:`.drawable.arc_piece_ends`): an arc of almost a
    whole turn in one piece would have its start and end angles equal once written, which
    readers take for no arc at all (or for a whole circle)."""
    out: list[str] = []
    for end_deg in arc_piece_ends(start_deg, sweep_deg):
        out += _pairs(0, "ARC", 8, layer, 10, centre[0], 20, centre[1], 40, radius,
                      50, start_deg % 360, 51, end_deg % 360)
        start_deg = end_deg
    return out


def _entity(curve, view: View) -> list[str]:
    layer = LAYERS[curve.kind][0]
    scale = view.scale
    if isinstance(curve, Line):
        (x0, y0), (x1, y1) = view.to_sheet(curve.start), view.to_sheet(curve.end)
        return _pairs(0, "LINE", 8, layer, 10, x0, 20, y0, 11, x1, 21, y1)
    if isinstance(curve, Arc):
        cx, cy = view.to_sheet(curve.centre)
        if curve.is_full:
            return _pairs(0, "CIRCLE", 8, layer, 10, cx, 20, cy, 40, curve.radius * scale)
        return _arc(layer, (cx, cy), curve.radius * scale, curve.start_deg, curve.sweep_deg)
    if isinstance(curve, Ellipse):
        steps = max(8, math.ceil(_ELLIPSE_SEGMENTS_PER_TURN * curve.sweep_deg / 360))
        points = [view.to_sheet(curve.point_at(curve.start_deg + curve.sweep_deg * i / steps))
                  for i in range(steps + 1)]
        return _polyline(points, layer)
    if isinstance(curve, Polyline):
        return _polyline([view.to_sheet(p) for p in curve.points], layer)
    raise TypeError(f"cannot write a {type(curve).__name__} to DXF")


def _dxf_text(text: str) -> str:
    """``text`` in ASCII as R12 readers take it."""
    return "".join(_AUTOCAD_SIGNS.get(c, c if c.isascii() else f"\\U+{ord(c):04X}")
                   for c in text)


def _dimension_entities(dim: Dimension) -> list[str]:
    """A dimension's strokes and text on the DIMENSIONS layer."""
    layer = DIMENSION_LAYER[0]
    strokes = dimension_strokes(dim)
    segments = [(p, q) for _, p, q in strokes.lines]
    segments += list(zip(strokes.leader, strokes.leader[1:]))
    out: list[str] = []
    for (x0, y0), (x1, y1) in segments:
        if is_drawable(Line((x0, y0), (x1, y1), LineKind.THIN)):
            out += _pairs(0, "LINE", 8, layer, 10, x0, 20, y0, 11, x1, 21, y1)
    if strokes.arc is not None and is_drawable(strokes.arc):
        arc = strokes.arc
        out += _arc(layer, arc.centre, arc.radius, arc.start_deg, arc.sweep_deg)
    for arrow in strokes.arrows:
        (x0, y0), (x1, y1), (x2, y2) = arrow.outline()
        # A triangle is a SOLID with its third corner given twice.
        out += _pairs(0, "SOLID", 8, layer, 10, x0, 20, y0, 11, x1, 21, y1, 12, x2, 22, y2,
                      13, x2, 23, y2)
    x, y = dim.text_position
    # Horizontally centred (72 = 1) on the alignment point (11, 21), as the SVG's text.
    return out + _pairs(0, "TEXT", 8, layer, 10, x, 20, y, 40, dim.text_height,
                        1, _dxf_text(dim.display_text()), 50, dim.text_rotation_deg % 360,
                        72, "1", 11, x, 21, y)


def write_dxf(drawing: Drawing) -> str:
    """The views and dimensions of ``drawing`` as an R12 DXF document (sheet mm, origin
    bottom-left)."""
    out = _pairs(0, "SECTION", 2, "HEADER", 9, "$ACADVER", 1, "AC1009", 9, "$INSUNITS", 70, "4",
                 9, "$EXTMIN", 10, 0.0, 20, 0.0, 9, "$EXTMAX", 10, drawing.sheet.width,
                 20, drawing.sheet.height, 0, "ENDSEC")
    out += _tables()
    out += _pairs(0, "SECTION", 2, "ENTITIES")
    for view in drawing.views:
        for curve in view.curves:
            if is_drawable(curve, view.scale):
                out += _entity(curve, view)
    for dimension in drawing.dimensions:
        out += _dimension_entities(dimension)
    out += _pairs(0, "ENDSEC", 0, "EOF")
    return "\n".join(out) + "\n"
