"""Centre lines: the chain lines a draughtsman adds to every hole and boss (ISO 128-24).

A full circle seen end-on gets a centre cross; a cylinder seen side-on gets its axis. Both
stand ``OVERSHOOT_MM`` beyond the feature on the sheet (DRAWING-CONVENTIONS: 2-3 mm), so
their length in view coordinates depends on the scale.
"""
from __future__ import annotations

import math

import numpy as np

from ..drawing.primitives import Line, LineKind
from ..drawing.views import ViewSpec
from ..model.brep import BRepModel, CurveKind, SurfaceKind

__all__ = ["with_symmetry_lines", "with_centre_marks", "centre_lines", "OVERSHOOT_MM"]

OVERSHOOT_MM = 3.0
_PARALLEL = 1e-6


def _round_key(point: np.ndarray, tolerance: float) -> tuple:
    return tuple(np.round(np.asarray(point) / tolerance).astype(int))


def centre_lines(model: BRepModel, spec: ViewSpec, scale: float,
                 cutting_depths: tuple[float, ...] | None = None,
                 cut: BRepModel | None = None) -> list[Line]:
    """Centre crosses of full circles facing the viewer and axes of full cylinders across it.

    In a section, ``cutting_depths`` are the depths (along the view direction) of its
    cutting planes: only the features they pass through get centre lines, those in front
    are cut away and those behind lie under the cut material. The crosses then come from
    the ``cut`` solid's model, whose circles include those the planes cut out of bores
    seen end-on; the axes from the whole ``model``, whose cut bores still close round.

    Kernels split circles into arcs and cylinders into half-cylinders, so arcs of one 3D
    circle and faces of one cylinder are summed before asking whether they close. Circles
    concentric in the view share one cross, sized by the largest; coaxial cylinders
    share one axis line spanning them all. Pictorial views get none.
    """
    if spec.cell is None:
        return []
    overshoot = OVERSHOOT_MM / scale
    # Centres and axes are keyed on a grid no finer than 1e-4 mm (a drawing's resolution
    # many times over), coarser when the model's own tolerance is.
    tolerance = max(model.tolerances.linear, 1e-4)
    direction = np.asarray(spec.direction)
    circles: dict[tuple, list] = {}
    for edge in (cut or model).edges:
        if edge.kind is not CurveKind.CIRCLE or edge.degenerate or edge.radius <= 0:
            continue
        if abs(abs(np.dot(edge.axis, direction)) - 1.0) > _PARALLEL:
            continue
        if not _on_cut(float(np.dot(edge.centre, direction)), cutting_depths, tolerance):
            continue
        key = _round_key(np.append(edge.centre, edge.radius), tolerance)
        circles.setdefault(key, [np.asarray(edge.centre), edge.radius, 0.0])[2] += \
            edge.length / edge.radius
    crosses: dict[tuple, tuple[np.ndarray, float]] = {}
    for centre, radius, angle in circles.values():
        if angle < _FULL_TURN:
            continue
        centre = spec.project(centre[None, :])[0]
        key = _round_key(centre, tolerance)
        if key not in crosses or crosses[key][1] < radius:
            crosses[key] = (centre, radius)
    lines = []
    for centre, radius in crosses.values():
        reach = radius + overshoot
        cx, cy = map(float, centre)
        lines.append(Line((cx - reach, cy), (cx + reach, cy), LineKind.CENTRE, "centre"))
        lines.append(Line((cx, cy - reach), (cx, cy + reach), LineKind.CENTRE, "centre"))
    return lines + _axis_lines(model, spec, overshoot, tolerance, cutting_depths)


def _on_cut(depth: float, cutting_depths: tuple[float, ...] | None, tolerance: float) -> bool:
    """Whether a feature at ``depth`` gets a centre line: always in an exterior view, in a
    section only on a cutting plane."""
    return cutting_depths is None or any(abs(depth - c) <= tolerance for c in cutting_depths)


def _axis_lines(model: BRepModel, spec: ViewSpec, overshoot: float,
                tolerance: float, cutting_depths: tuple[float, ...] | None) -> list[Line]:
    """Axis lines of cylinders whose axis lies across the view and that close round."""
    direction = np.asarray(spec.direction)
    cylinders: dict[tuple, list] = {}
    for face in model.faces:
        if face.kind is not SurfaceKind.CYLINDER:
            continue
        axis = np.asarray(face.surface.axis)
        if abs(np.dot(axis, direction)) > _PARALLEL:
            continue
        axis = axis if _is_canonical(axis) else -axis
        origin = np.asarray(face.surface.origin)
        foot = origin - np.dot(origin, axis) * axis
        if not _on_cut(float(np.dot(foot, direction)), cutting_depths, tolerance):
            continue
        edges = [model.edge(e) for e in face.edge_ids()]
        along = np.concatenate([(e.points - foot) @ axis for e in edges])
        key = _round_key(np.concatenate([foot, axis, [face.surface.radius]]), tolerance)
        entry = cylinders.setdefault(key, [foot, axis, np.inf, -np.inf, 0.0])
        entry[2], entry[3] = min(entry[2], along.min()), max(entry[3], along.max())
        entry[4] += _turned_angle(edges, axis, face.surface.radius)
    spans: dict[tuple, list] = {}
    for foot, axis, low, high, angle in cylinders.values():
        if angle < _FULL_TURN:
            continue
        p0, p1 = spec.project(np.array([foot + low * axis, foot + high * axis]))
        unit = (p1 - p0) / max(np.linalg.norm(p1 - p0), 1e-12)
        line_foot = p0 - np.dot(p0, unit) * unit
        key = _round_key(np.concatenate([line_foot, unit]), tolerance)
        t0, t1 = float(np.dot(p0, unit)), float(np.dot(p1, unit))
        entry = spans.setdefault(key, [line_foot, unit, t0, t1])
        entry[2], entry[3] = min(entry[2], t0), max(entry[3], t1)
    return [
        Line(tuple(map(float, foot + (t0 - overshoot) * unit)),
             tuple(map(float, foot + (t1 + overshoot) * unit)), LineKind.CENTRE, "axis")
        for foot, unit, t0, t1 in spans.values()
    ]


_FULL_TURN = 2 * np.pi * 0.999


def _is_canonical(v: np.ndarray) -> bool:
    """One of v and -v: the one whose first clearly non-zero component is positive."""
    for component in v:
        if abs(component) > _PARALLEL:
            return bool(component > 0)
    return True


def _turned_angle(edges, axis: np.ndarray, radius: float) -> float:
    """The angle a cylinder face turns: its longest run of boundary arcs at one end."""
    per_end: dict[int, float] = {}
    for edge in edges:
        if edge.kind is CurveKind.CIRCLE and not edge.degenerate \
                and abs(edge.radius - radius) <= 1e-6 * max(radius, 1.0):
            end = int(round(float(np.dot(edge.centre, axis)) * 1e4))
            per_end[end] = per_end.get(end, 0.0) + edge.length / edge.radius
    return max(per_end.values(), default=0.0)


def with_symmetry_lines(centres, planes, spec: ViewSpec, bounds, scale: float) -> tuple:
    """``centres`` with the centre line of each plane of symmetry (direction, position
    along it) the view sees edge on, across the view's box ``bounds`` (view coordinates)
    and ``OVERSHOOT_MM`` beyond it: what tells the reader a feature is centred on it (ISO
    129-1), so the dimensioning states no location from it. A hole's centre line on that
    line is left out: the symmetry line draws it, longer."""
    drawn = _symmetry_lines(planes, spec, bounds, scale)
    kept = tuple(c for c in centres if not any(_collinear(c, line) for line in drawn))
    return kept + drawn


def _collinear(curve, line: Line) -> bool:
    if not isinstance(curve, Line):
        return False
    (ax, ay), (bx, by) = line.start, line.end
    ux, uy = bx - ax, by - ay
    length = math.hypot(ux, uy)
    return all(abs((px - ax) * uy - (py - ay) * ux) / length < 1e-6
               for px, py in (curve.start, curve.end))


def _symmetry_lines(planes, spec: ViewSpec, bounds, scale: float) -> tuple[Line, ...]:
    if spec.cell is None:
        return ()
    x0, y0, x1, y1 = bounds
    overshoot = OVERSHOOT_MM / scale
    lines = []
    for direction, position in planes:
        d = np.asarray(direction, dtype=float)
        if abs(float(d @ np.asarray(spec.direction, dtype=float))) > 1e-6:
            continue
        across = spec.project((position * d)[None, :])[0]
        if abs(float(d @ np.asarray(spec.right, dtype=float))) > 1 - 1e-6:
            lines.append(Line((float(across[0]), y0 - overshoot),
                              (float(across[0]), y1 + overshoot), LineKind.CENTRE, "symmetry"))
        elif abs(float(d @ np.asarray(spec.up, dtype=float))) > 1 - 1e-6:
            lines.append(Line((x0 - overshoot, float(across[1])),
                              (x1 + overshoot, float(across[1])), LineKind.CENTRE, "symmetry"))
    return tuple(lines)


def with_centre_marks(centres, points, scale: float) -> tuple:
    """``centres`` with a centre mark (two short crossing chain lines, ``OVERSHOOT_MM``
    each way on the sheet) at each of ``points`` (view coordinates) that no two of their
    lines already cross at: the centre of an arc a dimension ends at must be seen (9.2:
    the Centre of an arc is a point to dimension)."""
    reach = OVERSHOOT_MM / scale
    lines = [c for c in centres if isinstance(c, Line)]
    marks: list[Line] = []
    for x, y in points:
        on = [c for c in lines + marks if _passes(c, (x, y))]
        if len(on) >= 2:
            continue
        marks += [Line((x - reach, y), (x + reach, y), LineKind.CENTRE, "centre mark"),
                  Line((x, y - reach), (x, y + reach), LineKind.CENTRE, "centre mark")]
    return tuple(centres) + tuple(marks)


def _passes(line: Line, point) -> bool:
    """Whether ``point`` lies on the segment ``line``."""
    (ax, ay), (bx, by) = line.start, line.end
    ux, uy = bx - ax, by - ay
    length = math.hypot(ux, uy)
    if length == 0.0:
        return False
    t = ((point[0] - ax) * ux + (point[1] - ay) * uy) / length ** 2
    return -1e-9 <= t <= 1 + 1e-9 and abs((point[0] - ax) * uy - (point[1] - ay) * ux) \
        / length < 1e-6
