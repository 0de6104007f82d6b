"""An overlay picture of two projections of one view, to look at where they disagree.

Each layer's curves are drawn in its own colour (visible continuous, hidden dashed), the
first layer wide and underneath, the second thin on top, so where they agree the thin line
runs inside the wide one; disagreements (from :mod:`.agreement`) are ringed. A legend
names the layers and prints the shares. Pure SVG text: no FreeCAD, no rendering.
"""
from __future__ import annotations

from dataclasses import dataclass
from xml.sax.saxutils import escape

import numpy as np

from ..drawing.primitives import Bounds, Curve, LineKind, union_bounds
from ..hidden_lines.agreement import Disagreement, sample_curve

__all__ = ["OverlayLayer", "overlay_svg", "HIGHLIGHT_COLOUR"]

HIGHLIGHT_COLOUR = "#d6007e"
_WIDTH_PX = 1600
_MARGIN_PX = 40
_LEGEND_PX = 30
#: Drawn curves stray from the true ones by at most this many pixels.
_SAGITTA_PX = 0.1


@dataclass(frozen=True)
class OverlayLayer:
    """One projection: its label in the legend, its colour and its curves."""

    label: str
    colour: str
    curves: tuple[Curve, ...]


def _frame(layers: list[OverlayLayer]) -> Bounds:
    boxes = [c.bounds() for layer in layers for c in layer.curves]
    return union_bounds(boxes) if boxes else (0.0, 0.0, 1.0, 1.0)


def _points_attr(points: np.ndarray) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in points)


def overlay_svg(layers: list[OverlayLayer], title: str, legend_notes: list[str] = (),
                highlights: list[Disagreement] = (), width_px: int = _WIDTH_PX) -> str:
    """The SVG text: ``layers`` (first wide, later thin), rings on ``highlights``.

    ``legend_notes`` are extra legend lines (the shares, the times).
    """
    x0, y0, x1, y1 = _frame(list(layers))
    span = max(x1 - x0, y1 - y0, 1e-6)
    room = width_px - 2 * _MARGIN_PX
    scale = min(room / max(x1 - x0, 1e-6 * span), room / max(y1 - y0, 1e-6 * span))
    legend_lines = len(layers) + len(legend_notes) + (1 if highlights else 0) + 1
    top = _MARGIN_PX + _LEGEND_PX * legend_lines
    height_px = int(top + (y1 - y0) * scale + _MARGIN_PX)

    def to_px(points: np.ndarray) -> np.ndarray:
        return np.column_stack([_MARGIN_PX + (points[:, 0] - x0) * scale,
                                top + (y1 - points[:, 1]) * scale])

    step = 4.0 / scale
    sagitta = _SAGITTA_PX / scale
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width_px}" height="{height_px}" '
        f'viewBox="0 0 {width_px} {height_px}">',
        f'<rect width="{width_px}" height="{height_px}" fill="white"/>',
        f'<text x="{_MARGIN_PX}" y="{_MARGIN_PX}" font-family="sans-serif" font-size="22" '
        f'font-weight="bold">{escape(title)}</text>',
    ]
    for depth, layer in enumerate(layers):
        width = 5.0 if depth == 0 else 1.6
        opacity = 0.45 if depth == 0 else 1.0
        for curve in layer.curves:
            dash = ' stroke-dasharray="10,6"' if curve.kind is LineKind.HIDDEN else ""
            pts = to_px(sample_curve(curve, step, sagitta))
            parts.append(f'<polyline fill="none" stroke="{layer.colour}" '
                         f'stroke-opacity="{opacity}" stroke-width="{width}"{dash} '
                         f'stroke-linecap="round" points="{_points_attr(pts)}"/>')
    for run in highlights:
        pts = to_px(np.array(run.path or (run.start, run.middle, run.end)))
        middle = to_px(np.array([run.middle]))[0]
        radius = 14.0
        parts.append(f'<polyline fill="none" stroke="{HIGHLIGHT_COLOUR}" stroke-opacity="0.35" '
                     f'stroke-width="9" stroke-linecap="round" points="{_points_attr(pts)}"/>')
        parts.append(f'<circle cx="{middle[0]:.2f}" cy="{middle[1]:.2f}" r="{radius:.2f}" '
                     f'fill="none" stroke="{HIGHLIGHT_COLOUR}" stroke-width="2"/>')
    legend = [(layer.colour, layer.label) for layer in layers]
    if highlights:
        legend.append((HIGHLIGHT_COLOUR, "ringed: the largest disagreements"))
    legend += [(None, note) for note in legend_notes]
    for row, (colour, text) in enumerate(legend):
        y = _MARGIN_PX + _LEGEND_PX * (row + 1)
        x = _MARGIN_PX
        if colour:
            parts.append(f'<line x1="{x}" y1="{y - 6}" x2="{x + 40}" y2="{y - 6}" '
                         f'stroke="{colour}" stroke-width="4"/>')
            x += 50
        parts.append(f'<text x="{x}" y="{y}" font-family="sans-serif" font-size="18">'
                     f'{escape(text)}</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"
