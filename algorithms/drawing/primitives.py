"""The drawing model: sheets, views of 2D curves, dimensions and texts, all immutable.

This is the neutral record between the view and dimensioning algorithms and the writers
(:mod:`.svg_writer`, the TechDraw adapter). It follows the thesis's data structure (3.3):
a graphics surface of Edges, each a line or circular arc with a line style (continuous,
dash, chain), and a text surface of strings with a height and an angle. We add ellipse
arcs and sampled curves, and name the line styles by their ISO 128-20 meaning
(:class:`LineKind`) instead of their pattern, so the writer chooses the pattern and the
weight (thesis 8.3.2: visible outlines two to three times as thick as the rest).

Coordinates: a view's curves are in view coordinates (model mm at 1:1, x right, y up,
origin at the projection of the model origin). Everything else (dimensions, texts, view
positions, sheet geometry) is in sheet mm with the origin at the bottom-left corner of
the sheet and y up, as TechDraw's page X/Y.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from enum import Enum
from typing import Union

from ..standards import ISO_LINE_WIDTHS, SHEET_SIZES

__all__ = [
    "LineKind", "ViewKind", "DimensionKind", "Projection", "Point", "Bounds",
    "Line", "Arc", "Ellipse", "Polyline", "Curve", "Text", "Dimension", "RunShare", "View",
    "Sheet", "TitleBlock", "Drawing", "LineWeights",
    "CHARACTER_WIDTH_RATIO", "aligned_text_rotation", "union_bounds", "curve_points",
]

Point = tuple[float, float]
#: (xmin, ymin, xmax, ymax)
Bounds = tuple[float, float, float, float]


class LineKind(Enum):
    """What a line means; the writer maps each to an ISO 128-20 line type and width."""

    VISIBLE = "visible"              # 01.2 continuous wide
    HIDDEN = "hidden"                # 02.1 dashed narrow
    CENTRE = "centre"                # 04.1 long-dash dotted narrow
    CUTTING_PLANE = "cutting_plane"  # 04.1 with 04.2 wide ends and changes of direction
    HATCH = "hatch"                  # 01.1 continuous narrow
    THIN = "thin"                    # 01.1 continuous narrow: dimension, extension, leader


class ViewKind(Enum):
    """The role of a view on the sheet."""

    EXTERIOR = "exterior"
    SECTION = "section"
    AUXILIARY = "auxiliary"
    PICTORIAL = "pictorial"


class DimensionKind(Enum):
    """ISO 129-1 dimension types that the writer can draw."""

    LINEAR = "linear"
    DIAMETER = "diameter"
    RADIUS = "radius"
    ANGLE = "angle"


class Projection(Enum):
    """ISO 5456-2 projection method, shown by the symbol in the title block."""

    FIRST_ANGLE = "first"
    THIRD_ANGLE = "third"


def union_bounds(boxes: list[Bounds] | tuple[Bounds, ...]) -> Bounds:
    """The smallest box holding every box in ``boxes`` (ValueError when empty)."""
    if not boxes:
        raise ValueError("cannot take the union of no bounds")
    return (
        min(b[0] for b in boxes), min(b[1] for b in boxes),
        max(b[2] for b in boxes), max(b[3] for b in boxes),
    )


def _ccw_sweep(start_deg: float, end_deg: float) -> float:
    """Counter-clockwise sweep in degrees from start to end, in (0, 360]; 0..360 is full."""
    sweep = (end_deg - start_deg) % 360.0
    if math.isclose(sweep, 0.0, abs_tol=1e-12) and not math.isclose(start_deg, end_deg):
        return 360.0
    return sweep


def _angles_in_sweep(start_deg: float, sweep_deg: float, candidates: list[float]) -> list[float]:
    """The candidate angles (degrees, any turn) that lie on the sweep from ``start_deg``."""
    return [a for a in candidates if (a - start_deg) % 360.0 <= sweep_deg + 1e-12]


@dataclass(frozen=True)
class Line:
    """A straight segment."""

    start: Point
    end: Point
    kind: LineKind
    source: str | None = None

    def bounds(self) -> Bounds:
        """(xmin, ymin, xmax, ymax)."""
        (x0, y0), (x1, y1) = self.start, self.end
        return (min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))

    def length(self) -> float:
        """Euclidean length."""
        return math.dist(self.start, self.end)


@dataclass(frozen=True)
class Arc:
    """A circular arc drawn counter-clockwise from ``start_deg`` to ``end_deg``; 0..360 = circle."""

    centre: Point
    radius: float
    start_deg: float
    end_deg: float
    kind: LineKind
    source: str | None = None

    def __post_init__(self) -> None:
        if not self.radius > 0.0:
            raise ValueError(f"an arc needs a positive radius, got {self.radius!r}")

    @property
    def sweep_deg(self) -> float:
        """Counter-clockwise sweep in (0, 360]."""
        return _ccw_sweep(self.start_deg, self.end_deg)

    @property
    def is_full(self) -> bool:
        """True for a whole circle."""
        return self.sweep_deg >= 360.0

    def point_at(self, angle_deg: float) -> Point:
        """The point of the circle at polar angle ``angle_deg``."""
        a = math.radians(angle_deg)
        return (self.centre[0] + self.radius * math.cos(a),
                self.centre[1] + self.radius * math.sin(a))

    def bounds(self) -> Bounds:
        """Exact box: the end points and every quadrant point the arc passes."""
        sweep = self.sweep_deg
        angles = [self.start_deg, self.start_deg + sweep]
        angles += _angles_in_sweep(self.start_deg, sweep, [0.0, 90.0, 180.0, 270.0])
        pts = [self.point_at(a) for a in angles]
        return union_bounds([(x, y, x, y) for x, y in pts])

    def length(self) -> float:
        """Arc length."""
        return self.radius * math.radians(self.sweep_deg)


@dataclass(frozen=True)
class Ellipse:
    """An ellipse arc: major axis at ``rotation_deg`` from +x; parametric angles, CCW.

    The point at parameter t is ``centre + a cos(t) u + b sin(t) v`` with ``u`` the major
    axis direction and ``v`` it turned 90 degrees counter-clockwise; 0..360 is the whole
    ellipse.
    """

    centre: Point
    major_radius: float
    minor_radius: float
    rotation_deg: float
    start_deg: float
    end_deg: float
    kind: LineKind
    source: str | None = None

    def __post_init__(self) -> None:
        if not (self.major_radius >= self.minor_radius > 0.0):
            raise ValueError(
                "an ellipse needs major_radius >= minor_radius > 0, got "
                f"{self.major_radius!r}, {self.minor_radius!r}"
            )

    @property
    def sweep_deg(self) -> float:
        """Counter-clockwise parametric sweep in (0, 360]."""
        return _ccw_sweep(self.start_deg, self.end_deg)

    @property
    def is_full(self) -> bool:
        """True for a whole ellipse."""
        return self.sweep_deg >= 360.0

    def point_at(self, t_deg: float) -> Point:
        """The point at parametric angle ``t_deg``."""
        t, phi = math.radians(t_deg), math.radians(self.rotation_deg)
        a_cos, b_sin = self.major_radius * math.cos(t), self.minor_radius * math.sin(t)
        return (self.centre[0] + a_cos * math.cos(phi) - b_sin * math.sin(phi),
                self.centre[1] + a_cos * math.sin(phi) + b_sin * math.cos(phi))

    def bounds(self) -> Bounds:
        """Exact box: end points and the parameters where dx/dt or dy/dt vanish."""
        a, b, phi = self.major_radius, self.minor_radius, math.radians(self.rotation_deg)
        tx = math.degrees(math.atan2(-b * math.sin(phi), a * math.cos(phi)))
        ty = math.degrees(math.atan2(b * math.cos(phi), a * math.sin(phi)))
        sweep = self.sweep_deg
        angles = [self.start_deg, self.start_deg + sweep]
        angles += _angles_in_sweep(self.start_deg, sweep, [tx, tx + 180.0, ty, ty + 180.0])
        pts = [self.point_at(t) for t in angles]
        return union_bounds([(x, y, x, y) for x, y in pts])

    def length(self) -> float:
        """Arc length by composite Simpson integration (relative error below 1e-9)."""
        a, b = self.major_radius, self.minor_radius
        t0, sweep = math.radians(self.start_deg), math.radians(self.sweep_deg)
        n = 2 * max(64, int(self.sweep_deg))

        def speed(t: float) -> float:
            return math.hypot(a * math.sin(t), b * math.cos(t))

        h = sweep / n
        total = speed(t0) + speed(t0 + sweep)
        total += sum((4 if i % 2 else 2) * speed(t0 + i * h) for i in range(1, n))
        return total * h / 3.0


@dataclass(frozen=True)
class Polyline:
    """A sampled curve (splines, intersections): straight pieces through ``points``."""

    points: tuple[Point, ...]
    kind: LineKind
    source: str | None = None

    def __post_init__(self) -> None:
        if len(self.points) < 2:
            raise ValueError("a polyline needs at least two points")

    def bounds(self) -> Bounds:
        """(xmin, ymin, xmax, ymax) of the points."""
        xs = [p[0] for p in self.points]
        ys = [p[1] for p in self.points]
        return (min(xs), min(ys), max(xs), max(ys))

    def length(self) -> float:
        """Sum of the piece lengths."""
        return sum(math.dist(p, q) for p, q in zip(self.points, self.points[1:]))


Curve = Union[Line, Arc, Ellipse, Polyline]

#: Character pitch per nominal height h (the capital height) for text boxes. ISO 3098 type B
#: gives about 0.6 h; osifont, which we render with, measures 0.64-0.66 h for digits and
#: dimension symbols, so boxes use 0.65 h.
CHARACTER_WIDTH_RATIO = 0.65


#: The angle between successive points when an arc or ellipse is taken as a polyline.
CURVE_STEP_DEG = 10.0


def curve_points(curve: "Curve") -> list[Point]:
    """A curve as a polyline through its points (arcs and ellipses every
    :data:`CURVE_STEP_DEG`), in the curve's own coordinates."""
    if isinstance(curve, Line):
        return [curve.start, curve.end]
    if isinstance(curve, (Arc, Ellipse)):
        steps = max(2, int(math.ceil(curve.sweep_deg / CURVE_STEP_DEG)))
        return [curve.point_at(curve.start_deg + curve.sweep_deg * i / steps)
                for i in range(steps + 1)]
    if isinstance(curve, Polyline):
        return list(curve.points)
    return []


def aligned_text_rotation(start: Point, end: Point) -> float:
    """ISO 129-1 method 1: text along ``start``-``end``, readable from the bottom or right.

    The result is the line's angle folded into (-90, 90] degrees, so vertical lines give
    90 (text reading upwards, seen from the right-hand side of the sheet).
    """
    angle = math.degrees(math.atan2(end[1] - start[1], end[0] - start[0]))
    while angle > 90.0 + 1e-9:
        angle -= 180.0
    while angle <= -90.0 + 1e-9:
        angle += 180.0
    return angle


def _text_box(position: Point, width: float, height: float, rotation_deg: float,
              anchor: str) -> Bounds:
    """Axis-aligned box of a text run ``width`` x ``height`` from its baseline anchor."""
    shift = {"start": 0.0, "middle": -0.5, "end": -1.0}.get(anchor)
    if shift is None:
        raise ValueError(f"anchor must be 'start', 'middle' or 'end', got {anchor!r}")
    r = math.radians(rotation_deg)
    ux, uy = math.cos(r), math.sin(r)
    vx, vy = -uy, ux
    x0 = shift * width
    corners = [(x0 + s * width, t * height) for s in (0.0, 1.0) for t in (0.0, 1.0)]
    pts = [(position[0] + s * ux + t * vx, position[1] + s * uy + t * vy) for s, t in corners]
    return union_bounds([(x, y, x, y) for x, y in pts])


@dataclass(frozen=True)
class Text:
    """A string on the sheet; ``position`` is the baseline anchor point in sheet mm.

    ``height`` is the ISO 3098 nominal height h in mm; ``anchor`` is "start", "middle" or
    "end" along the baseline; rotation is counter-clockwise in degrees (thesis 3.3.2).
    """

    position: Point
    text: str
    height: float = 3.5
    rotation_deg: float = 0.0
    anchor: str = "middle"

    def text_box(self) -> Bounds:
        """Approximate box in sheet mm: width 0.6 h per character, height h above baseline."""
        width = CHARACTER_WIDTH_RATIO * self.height * len(self.text)
        return _text_box(self.position, width, self.height, self.rotation_deg, self.anchor)


_DIMENSION_PREFIX = {DimensionKind.DIAMETER: "\u2300", DimensionKind.RADIUS: "R"}
#: A text that starts with a bare number ("20", "20 H7") still needs its symbol; one that
#: starts otherwise already has it or stands for itself ("Ø20", "4× Ø9 THRU", "(R5)", "M10").
_BARE_NUMBER = re.compile(r"[\d.,]+(\s|$)")
#: Gap between the dimension line and the foot of its text, sheet mm.
DIMENSION_TEXT_GAP = 1.0
DIMENSION_TEXT_HEIGHT = 3.5


@dataclass(frozen=True)
class RunShare:
    """A linear dimension's share of a running dimension (ISO 129-1 superimposed running
    dimensioning: one line from an origin, an arrow where each feature's projection line
    meets it, each value along its projection line). ``run`` names the run (one line of
    it: its members on one level); the member draws the run's line from ``draws_from``
    (the origin, or the end of the member before it on the line) to its own arrow, and,
    when ``origin``, the origin's circle and projection line."""

    run: str
    draws_from: Point
    origin: bool = False


@dataclass(frozen=True)
class Dimension:
    """One dimension, all geometry in sheet mm (ISO 129-1).

    ``dimension_line`` runs between the two terminators (for RADIUS the arrow is at the
    second point, on the arc; for ANGLE with ``arc_centre`` set the line is the arc about
    that centre from the first point counter-clockwise to the second). ``text_position`` is
    the baseline centre of the text; left as None it is set to the middle of the
    dimension line, ``DIMENSION_TEXT_GAP`` above it along ``text_rotation_deg``.
    ``arrows_outside`` draws the arrows outside the extension lines, for small spaces.
    ``name`` is the scheme item's it draws; ``leader`` a note's leader polyline from the
    arrow on the feature to the text (a hole callout, a chamfer), empty otherwise.
    ``tolerance`` is the deviations as printed after the text ("±0.1", "+0.1/-0.2").
    ``strategy`` says how the placement drew it (Fig. 10.4's S1-S8 for a linear one,
    Fig. 4.10's for a circle, "leader", "arc"), empty when nothing placed it.
    ``run``, set, makes it a member of a running dimension: ``dimension_line`` runs from
    the run's origin to its arrow, what it draws of it is :class:`RunShare`'s.
    """

    kind: DimensionKind
    value: float
    text: str
    view: str
    dimension_line: tuple[Point, Point]
    extension_lines: tuple[tuple[Point, Point], ...] = ()
    text_position: Point = None  # type: ignore[assignment]  # resolved in __post_init__
    text_rotation_deg: float = 0.0
    references: tuple[str, ...] = ()
    tolerance: str | None = None
    unit: str = "mm"
    text_height: float = DIMENSION_TEXT_HEIGHT
    arc_centre: Point | None = None
    arrows_outside: bool = False
    name: str = ""
    leader: tuple[Point, ...] = ()
    strategy: str = ""
    run: RunShare | None = None

    def __post_init__(self) -> None:
        if self.text_position is None:
            object.__setattr__(self, "text_position", self._default_text_position())

    def _default_text_position(self) -> Point:
        if self.kind is DimensionKind.ANGLE and self.arc_centre is not None:
            return self._angle_text_position()
        (x0, y0), (x1, y1) = self.dimension_line
        r = math.radians(self.text_rotation_deg)
        return ((x0 + x1) / 2.0 - DIMENSION_TEXT_GAP * math.sin(r),
                (y0 + y1) / 2.0 + DIMENSION_TEXT_GAP * math.cos(r))

    def _angle_text_position(self) -> Point:
        """Baseline centre of angle text just outside the arc, on its bisector."""
        assert self.arc_centre is not None
        (x0, y0), (x1, y1) = self.dimension_line
        cx, cy = self.arc_centre
        a0 = math.degrees(math.atan2(y0 - cy, x0 - cx))
        middle = a0 + _ccw_sweep(a0, math.degrees(math.atan2(y1 - cy, x1 - cx))) / 2
        return self.text_beside_arc(middle)

    def text_beside_arc(self, angle_deg: float) -> Point:
        """Baseline centre of an angle's text just outside its arc at ``angle_deg`` about
        ``arc_centre``, its box clear of the arc by the text gap."""
        assert self.arc_centre is not None
        cx, cy = self.arc_centre
        radius = math.dist(self.arc_centre, self.dimension_line[0])
        mid = math.radians(angle_deg)
        # Distance from the box centre to its edge towards the arc (support function).
        half_w = self.text_width() / 2
        r = math.radians(self.text_rotation_deg)
        ux, uy = math.cos(mid), math.sin(mid)
        along, across = ux * math.cos(r) + uy * math.sin(r), -ux * math.sin(r) + uy * math.cos(r)
        support = half_w * abs(along) + self.text_height / 2 * abs(across)
        distance = radius + DIMENSION_TEXT_GAP + support
        centre = (cx + distance * ux, cy + distance * uy)
        return (centre[0] + self.text_height / 2 * math.sin(r),
                centre[1] - self.text_height / 2 * math.cos(r))

    def main_text(self) -> str:
        """The text as drawn without its tolerance: the ISO symbol (diameter, R) put
        before a bare number, the degree sign after an angle."""
        prefix = _DIMENSION_PREFIX.get(self.kind, "")
        shown = prefix + self.text if _BARE_NUMBER.match(self.text) else self.text
        if self.kind is DimensionKind.ANGLE and not shown.endswith("\u00b0"):
            shown += "\u00b0"
        return shown

    def display_text(self) -> str:
        """The text as drawn: :meth:`main_text` and the tolerance after it."""
        shown = self.main_text()
        return f"{shown} {self.tolerance}" if self.tolerance else shown

    def text_width(self) -> float:
        """Length of the displayed text in sheet mm (:data:`CHARACTER_WIDTH_RATIO` h per
        character)."""
        return CHARACTER_WIDTH_RATIO * self.text_height * len(self.display_text())

    def text_box(self) -> Bounds:
        """Box of the displayed text in sheet mm (its width, h above the baseline)."""
        return _text_box(self.text_position, self.text_width(), self.text_height,
                         self.text_rotation_deg, "middle")


@dataclass(frozen=True)
class View:
    """One view: curves in view coordinates, placed at ``position`` and ``scale`` on the sheet.

    ``direction`` is the viewing direction (from the eye into the model) and ``up`` the
    model direction shown as sheet +y, both in model coordinates.
    """

    name: str
    kind: ViewKind
    direction: tuple[float, float, float]
    up: tuple[float, float, float]
    scale: float
    position: Point
    curves: tuple[Curve, ...]
    label: str | None = None

    def __post_init__(self) -> None:
        if not self.scale > 0.0:
            raise ValueError(f"a view scale must be positive, got {self.scale!r}")

    def bounds(self) -> Bounds:
        """Box of the curves in view coordinates; (0, 0, 0, 0) for a view with no curves."""
        if not self.curves:
            return (0.0, 0.0, 0.0, 0.0)
        return union_bounds([c.bounds() for c in self.curves])

    def to_sheet(self, point: Point) -> Point:
        """A view-coordinate point in sheet mm."""
        return (self.position[0] + self.scale * point[0],
                self.position[1] + self.scale * point[1])

    def sheet_bounds(self) -> Bounds:
        """Box of the curves on the sheet, scaled and positioned."""
        x0, y0 = self.to_sheet(self.bounds()[:2])
        x1, y1 = self.to_sheet(self.bounds()[2:])
        return (x0, y0, x1, y1)


FILING_MARGIN = 20.0
MARGIN = 10.0
TITLE_BLOCK_WIDTH = 180.0
#: Our ISO 7200 layout's height (the standard fixes only the 180 mm width).
TITLE_BLOCK_HEIGHT = 36.0


@dataclass(frozen=True)
class Sheet:
    """An ISO 5457 landscape sheet (:data:`~algorithms.standards.SHEET_SIZES`) with its
    frame and the ISO 7200 title block position."""

    size: str

    def __post_init__(self) -> None:
        if self.size not in SHEET_SIZES:
            raise ValueError(f"sheet size must be one of {', '.join(SHEET_SIZES)}, "
                             f"got {self.size!r}")

    @property
    def width(self) -> float:
        """Trimmed sheet width, mm."""
        return SHEET_SIZES[self.size][0]

    @property
    def height(self) -> float:
        """Trimmed sheet height, mm."""
        return SHEET_SIZES[self.size][1]

    def frame(self) -> Bounds:
        """The drawing frame: 20 mm from the left (filing) edge, 10 mm from the others."""
        return (FILING_MARGIN, MARGIN, self.width - MARGIN, self.height - MARGIN)

    def title_block(self) -> Bounds:
        """The title block, in the bottom-right corner of the frame."""
        x1, y0 = self.width - MARGIN, MARGIN
        return (x1 - TITLE_BLOCK_WIDTH, y0, x1, y0 + TITLE_BLOCK_HEIGHT)

    def drawing_area(self) -> Bounds:
        """The inside of the frame (views must also keep clear of the title block)."""
        return self.frame()


@dataclass(frozen=True)
class TitleBlock:
    """The ISO 7200 fields that the title block shows."""

    title: str
    drawing_number: str = ""
    scale: float = 1.0
    projection: Projection = Projection.FIRST_ANGLE
    material: str = ""
    drawn_by: str = "SuperModel"
    date: str = ""
    sheet_number: str = "1/1"
    general_tolerance: str = "ISO 2768-m"
    units: str = "mm"


@dataclass(frozen=True)
class Drawing:
    """A complete drawing: one sheet, its title block, views, dimensions and free texts."""

    sheet: Sheet
    title_block: TitleBlock
    views: tuple[View, ...]
    dimensions: tuple[Dimension, ...] = ()
    texts: tuple[Text, ...] = ()

    def __post_init__(self) -> None:
        names = [v.name for v in self.views]
        if len(names) != len(set(names)):
            raise ValueError(f"view names must be unique, got {names}")

    def view(self, name: str) -> View:
        """The view called ``name`` (KeyError when absent)."""
        for candidate in self.views:
            if candidate.name == name:
                return candidate
        raise KeyError(name)


@dataclass(frozen=True)
class LineWeights:
    """Line widths in mm: an ISO 128-20 line group, thick about 2 x thin, both of the
    series :data:`~algorithms.standards.ISO_LINE_WIDTHS`.

    The thesis (8.3.2, after BS 308) wants visible outlines two to three times as thick as
    the other lines; ISO 128-20 fixes 2:1 and groups the widths two steps apart in its
    series, so the allowed pairs are 0.25/0.13, 0.35/0.18, 0.5/0.25, 0.7/0.35, 1.0/0.5.
    """

    thick: float = 0.5
    thin: float = 0.25

    def __post_init__(self) -> None:
        allowed = ", ".join(f"{w:g}" for w in ISO_LINE_WIDTHS)
        steps = []
        for name in ("thick", "thin"):
            width = getattr(self, name)
            matches = [i for i, w in enumerate(ISO_LINE_WIDTHS) if math.isclose(width, w)]
            if not matches:
                raise ValueError(f"{name} line width {width!r} mm is not in the ISO 128 "
                                 f"series ({allowed} mm)")
            steps.append(matches[0])
        if steps[0] - steps[1] != 2:
            pairs = ", ".join(f"{ISO_LINE_WIDTHS[i + 2]:g}/{ISO_LINE_WIDTHS[i]:g}"
                              for i in range(len(ISO_LINE_WIDTHS) - 2))
            raise ValueError(f"thick {self.thick:g} mm must be twice thin {self.thin:g} mm "
                             f"(ISO 128 line groups thick/thin: {pairs})")

    def width(self, kind: LineKind) -> float:
        """Wide for visible outlines, narrow for every other kind (ISO 128-20, thesis 8.3.2)."""
        return self.thick if kind is LineKind.VISIBLE else self.thin

