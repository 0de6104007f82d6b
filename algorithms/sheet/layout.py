"""Space planning: the sheet, the scale and where each view goes (thesis 10.2).

Orthographic views keep their projection alignment (ISO 5456-2): views in one column
share their x positions (the plan lines up under or over the front view), views in one
row share their y positions. The pictorial view goes into free space at the same scale
or, failing that, at a smaller standard scale.

The sheet and scale rule, stated so a draughtsman can check it: take the smallest of A4,
A3 and A2 on which the views fit at full size (1:1) or larger, and on it the largest
standard scale (ISO 5455) that fits; a part too large for that is drawn on A3 at the
largest reduction that fits. Options fix the sheet, the scale, or both.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..drawing.primitives import Bounds, Sheet
from ..standards import SHEET_SIZES, STANDARD_SCALES

__all__ = ["ViewBox", "Layout", "LayoutError", "plan_layout", "VIEW_GAP_MM", "VIEW_LABEL_HEIGHT",
           "VIEW_LABEL_GAP", "LABEL_ROOM_MM"]

#: Clear space between views on the sheet, room for a row of dimensions (ISO 129-1:
#: first dimension line about 10 mm from the outline, text above it).
VIEW_GAP_MM = 20.0
#: Clear space kept from the frame and the title block.
MARGIN_MM = 8.0
#: A view's title ("SECTION A-A"): its text height and its gap above the view, sheet mm.
VIEW_LABEL_HEIGHT = 5.0
VIEW_LABEL_GAP = 6.0
#: Room kept under a titled view for its title, sheet mm.
LABEL_ROOM_MM = VIEW_LABEL_GAP + VIEW_LABEL_HEIGHT + 1.0
_PREFERRED_SHEETS = ("A4", "A3", "A2")
_FALLBACK_SHEET = "A3"


class LayoutError(ValueError):
    """The views cannot be placed as asked; the message says what to change."""


@dataclass(frozen=True)
class ViewBox:
    """A view to place: its name, its extent in view coordinates at 1:1, and its cell.

    ``cell`` (column, row) as in :class:`algorithms.drawing.views.ViewSpec`; ``None`` places
    the view freely. ``label_room_mm`` is kept clear under the view for its title
    ("SECTION A-A"), in sheet mm.
    """

    name: str
    bounds: Bounds
    cell: tuple[int, int] | None = None
    label_room_mm: float = 0.0


@dataclass(frozen=True)
class Layout:
    """The plan: sheet, scale of the orthographic views, and per view its origin on the
    sheet (where the view's coordinate origin lands, sheet mm) and its own scale."""

    sheet: Sheet
    scale: float
    origins: dict[str, tuple[float, float]]
    scales: dict[str, float]
    omitted: tuple[str, ...] = ()

    def sheet_bounds(self, box: ViewBox) -> Bounds:
        """Where ``box`` lies on the sheet."""
        return _placed(box, self.scales[box.name], self.origins[box.name])


def _placed(box: ViewBox, scale: float, origin: tuple[float, float]) -> Bounds:
    """The sheet area a placed view takes, its title's room under it included."""
    x0, y0, x1, y1 = box.bounds
    ox, oy = origin
    return (ox + x0 * scale, oy + y0 * scale - box.label_room_mm, ox + x1 * scale,
            oy + y1 * scale)


def _overlaps(a: Bounds, b: Bounds, gap: float = 0.0) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def _inside(inner: Bounds, outer: Bounds) -> bool:
    return (inner[0] >= outer[0] - 1e-9 and inner[1] >= outer[1] - 1e-9
            and inner[2] <= outer[2] + 1e-9 and inner[3] <= outer[3] + 1e-9)


def _shrink(b: Bounds, by: float) -> Bounds:
    return (b[0] + by, b[1] + by, b[2] - by, b[3] - by)


def _arrange_grid(boxes: list[ViewBox], scale: float) -> dict[str, tuple[float, float]]:
    """Origins of the cell views relative to the front view's origin at (0, 0).

    Column c's views share one x origin, row r's one y origin; neighbouring columns and
    rows are ``VIEW_GAP_MM`` apart at their nearest extents.
    """
    columns = sorted({b.cell[0] for b in boxes})
    rows = sorted({b.cell[1] for b in boxes})
    left = {c: min(b.bounds[0] for b in boxes if b.cell[0] == c) * scale for c in columns}
    right = {c: max(b.bounds[2] for b in boxes if b.cell[0] == c) * scale for c in columns}
    low = {r: min(b.bounds[1] for b in boxes if b.cell[1] == r) * scale for r in rows}
    high = {r: max(b.bounds[3] for b in boxes if b.cell[1] == r) * scale for r in rows}
    x = {0: 0.0}
    for c in [c for c in columns if c > 0]:
        x[c] = x[c - 1] + right[c - 1] + VIEW_GAP_MM - left[c]
    for c in sorted([c for c in columns if c < 0], reverse=True):
        x[c] = x[c + 1] + left[c + 1] - VIEW_GAP_MM - right[c]
    y = {0: 0.0}
    for r in [r for r in rows if r > 0]:
        y[r] = y[r - 1] + high[r - 1] + VIEW_GAP_MM - low[r]
    for r in sorted([r for r in rows if r < 0], reverse=True):
        y[r] = y[r + 1] + low[r + 1] - VIEW_GAP_MM - high[r]
    return {b.name: (x[b.cell[0]], y[b.cell[1]]) for b in boxes}


def _place_grid(sheet: Sheet, boxes: list[ViewBox], scale: float):
    """Origins for the cell views on ``sheet``, or None when they do not fit.

    The group is centred in the drawing area; if it then covers the title block it is
    centred in the band above the title block, then pushed up, then left.
    """
    relative = _arrange_grid(boxes, scale)
    placed = [_placed(b, scale, relative[b.name]) for b in boxes]
    gx0, gy0 = min(p[0] for p in placed), min(p[1] for p in placed)
    gx1, gy1 = max(p[2] for p in placed), max(p[3] for p in placed)
    area = _shrink(sheet.drawing_area(), MARGIN_MM)
    title = sheet.title_block()
    width, height = gx1 - gx0, gy1 - gy0
    if width > area[2] - area[0] or height > area[3] - area[1]:
        return None
    centre_x = (area[0] + area[2] - width) / 2
    centre_y = (area[1] + area[3] - height) / 2
    above_title = (title[3] + MARGIN_MM + area[3] - height) / 2
    for left, bottom in ((centre_x, centre_y), (centre_x, max(above_title, area[1])),
                         (centre_x, area[3] - height), (area[0], area[3] - height)):
        shift = (left - gx0, bottom - gy0)
        origins = {name: (ox + shift[0], oy + shift[1]) for name, (ox, oy) in relative.items()}
        rects = [_placed(b, scale, origins[b.name]) for b in boxes]
        if not any(_overlaps(r, title, MARGIN_MM) for r in rects):
            return origins
    return None


def _place_free(sheet: Sheet, box: ViewBox, scale: float, taken: list[Bounds]):
    """An origin for a freely placed view clear of ``taken`` and the title block."""
    area = _shrink(sheet.drawing_area(), MARGIN_MM)
    x0, y0, x1, y1 = box.bounds
    width, height = (x1 - x0) * scale, (y1 - y0) * scale + box.label_room_mm
    obstacles = taken + [sheet.title_block()]
    # Candidate lower-left corners: the area's corners, and beside or below each obstacle.
    xs = [area[0], area[2] - width] + [o[2] + VIEW_GAP_MM for o in obstacles] \
        + [o[0] - VIEW_GAP_MM - width for o in obstacles]
    ys = [area[3] - height, area[1]] + [o[1] - VIEW_GAP_MM - height for o in obstacles] \
        + [o[3] + VIEW_GAP_MM for o in obstacles]
    for cy in sorted(set(ys), reverse=True):
        for cx in sorted(set(xs), reverse=True):
            rect = (cx, cy, cx + width, cy + height)
            if _inside(rect, area) and not any(_overlaps(rect, o, VIEW_GAP_MM / 2)
                                               for o in obstacles):
                return (cx - x0 * scale, cy + box.label_room_mm - y0 * scale)
    return None


def _try(sheet: Sheet, grid: list[ViewBox], free: list[ViewBox], scale: float):
    origins = _place_grid(sheet, grid, scale)
    if origins is None:
        return None
    scales = {b.name: scale for b in grid}
    taken = [_placed(b, scale, origins[b.name]) for b in grid]
    omitted = []
    for box in free:
        for free_scale in [s for s in STANDARD_SCALES if s <= scale][:2]:
            origin = _place_free(sheet, box, free_scale, taken)
            if origin is not None:
                origins[box.name], scales[box.name] = origin, free_scale
                taken.append(_placed(box, free_scale, origin))
                break
        else:
            omitted.append(box.name)
    return Layout(sheet, scale, origins, scales, tuple(omitted))


def _best_on_sheet(sheet: Sheet, grid, free, scale: float | None):
    """The largest scale at which the orthographic views fit; one step smaller when that
    makes room for a free view (a pictorial or auxiliary view) the larger one leaves out."""
    candidates = [scale] if scale else list(STANDARD_SCALES)
    for number, candidate in enumerate(candidates):
        layout = _try(sheet, grid, free, candidate)
        if layout is None:
            continue
        if layout.omitted and number + 1 < len(candidates):
            smaller = _try(sheet, grid, free, candidates[number + 1])
            if smaller is not None and not smaller.omitted:
                return smaller
        return layout
    return None


def plan_layout(boxes: list[ViewBox], sheet: str | None = None,
                scale: float | None = None) -> Layout:
    """Choose sheet and scale and place the views (thesis 10.2; rule in the module doc).

    ``sheet`` ("A4".."A0") and ``scale`` fix those choices. Pictorial (cell-less) views
    that find no room are listed in ``Layout.omitted``. Raises :class:`LayoutError` when
    the orthographic views cannot fit as asked.
    """
    grid = [b for b in boxes if b.cell is not None]
    free = [b for b in boxes if b.cell is None]
    if not grid:
        raise LayoutError("no orthographic view to place")
    if sheet is not None and sheet not in SHEET_SIZES:
        raise LayoutError(f"unknown sheet {sheet!r}: use one of {', '.join(SHEET_SIZES)}")
    if sheet is not None:
        layout = _best_on_sheet(Sheet(sheet), grid, free, scale)
        if layout is None:
            raise LayoutError(
                f"the views do not fit on {sheet} at "
                f"{'scale ' + str(scale) if scale else 'any standard scale'}: "
                "choose a larger sheet or a smaller scale"
            )
        return layout
    for name in _PREFERRED_SHEETS:
        layout = _best_on_sheet(Sheet(name), grid, free, scale)
        if layout is not None and (scale is not None or layout.scale >= 1.0):
            return layout
    for name in ((_FALLBACK_SHEET,) + tuple(SHEET_SIZES)) if scale is None else tuple(SHEET_SIZES):
        layout = _best_on_sheet(Sheet(name), grid, free, scale)
        if layout is not None:
            return layout
    raise LayoutError("the views fit on no sheet up to A0 at any standard scale")
