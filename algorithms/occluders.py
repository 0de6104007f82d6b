"""Contours wholly behind one plane face: hidden without sequencing their crossings.

Thesis 8.2 compares each Edge with the projected area of the surfaces in front of it and
sequences the crossings along it. Most hidden detail of a machined part (every hole of a
plate seen from the side) lies wholly behind one large plane face. Such a contour is one
hidden span, and it cannot change the visibility of any other contour either: where it
crosses another contour, the face that hides it hides the other one too (the visibility
of a curve changes only where it passes behind a *visible* contour). Taking these
contours out before the crossings are found keeps the crossing work to what can be seen,
instead of growing with the square of the depth of stacked detail.

A contour is wholly behind face F when at every sample and chord middle F's plane is
nearer the viewer by more than the depth tolerance and the point lies inside F's loops
seen along the view (or within a margin of them: hidden detail usually runs right up to
the outline), and no chord of it crosses F's boundary away from its own ends: it cannot
leave F's area between samples. The margin covers the chords' departure from the true curves.
"""
from __future__ import annotations

import numpy as np

from .brep import BRepModel, Face, SurfaceKind
from .ragged import expand_ranges
from .segments import point_segment_distance
from .surfaces import FaceDomain
from .views import ViewSpec

__all__ = ["wholly_hidden", "chord_sagitta"]

#: Plane faces tried as occluders, largest projected area first.
MAX_OCCLUDERS = 16
#: An occluder must cover at least this share of the view's projected box.
MIN_OCCLUDER_SHARE = 0.01
_EDGE_ON = 1e-6


def chord_sagitta(points: np.ndarray) -> float:
    """How far the chords of a sampled curve may lie from the curve (n x 2 or n x 3).

    A circle sampled at angle steps t with chords of length L departs from them by
    r (1 - cos(t/2)), about L t / 8: estimated from the turn between chords.
    """
    if len(points) < 3:
        return 0.0
    chords = np.diff(points, axis=0)
    lengths = np.linalg.norm(chords, axis=1)
    unit = chords / np.where(lengths > 0, lengths, 1.0)[:, None]
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", unit[:-1], unit[1:]), -1.0, 1.0))
    return float((np.maximum(lengths[:-1], lengths[1:]) * turn).max() / 8.0)


def wholly_hidden(contours: list[np.ndarray], projected: list[np.ndarray], model: BRepModel,
                  spec: ViewSpec, domains: dict[str, FaceDomain], depth_tolerance: float,
                  margin: float, sagittas: np.ndarray) -> np.ndarray:
    """Which contours (3D samples, and the same projected, with its :func:`chord_sagitta`)
    lie wholly behind one plane face; ``margin`` (view mm) is how near its outline they
    may pass. ``domains`` holds the plane faces' :class:`FaceDomain` by face id."""
    hidden = np.zeros(len(contours), dtype=bool)
    if not contours:
        return hidden
    direction = np.asarray(spec.direction, dtype=float)
    for face in _plane_occluders(model, spec, projected):
        todo = np.flatnonzero(~hidden)
        if len(todo) == 0:
            break
        # The chords' middles too: a chord from one part of the outline to another that
        # crosses nothing between its ends lies wholly inside the face or wholly outside.
        tested = [np.concatenate([contours[i], (contours[i][:-1] + contours[i][1:]) / 2])
                  for i in todo]
        points = np.concatenate(tested)
        owner = np.repeat(np.arange(len(todo)), [len(t) for t in tested])
        normal = np.asarray(face.normal, dtype=float)
        # Along the line of sight to the face's plane: positive when the plane is nearer.
        towards = ((np.asarray(face.normal_point) - points) @ normal) / (normal @ direction)
        covered = domains[face.id].contains(points + np.outer(towards, direction))
        boundary, loop_sagitta = _boundary(face, model, spec)
        clear = margin + loop_sagitta + sagittas[todo]
        outside = np.flatnonzero(~covered & (towards > depth_tolerance))
        covered[outside] = _near(spec.project(points[outside]), boundary, clear[owner[outside]])
        behind = covered & (towards > depth_tolerance)
        candidates = np.flatnonzero(np.bincount(owner[~behind], minlength=len(todo)) == 0)
        if len(candidates):
            leaves = _crosses_boundary([projected[i] for i in todo[candidates]], boundary,
                                       clear[candidates])
            hidden[todo[candidates[~leaves]]] = True
    return hidden


def _plane_occluders(model: BRepModel, spec: ViewSpec, projected: list[np.ndarray]) -> list[Face]:
    """Plane faces not seen edge-on, largest projected area first."""
    direction = np.asarray(spec.direction, dtype=float)
    points = np.concatenate(projected)
    view_area = float(np.prod(np.ptp(points, axis=0))) if len(points) else 0.0
    scored = []
    for face in model.faces:
        if face.kind is not SurfaceKind.PLANE:
            continue
        facing = abs(float(np.dot(face.normal, direction)))
        if facing > _EDGE_ON and face.area * facing >= MIN_OCCLUDER_SHARE * view_area:
            scored.append((face.area * facing, face))
    scored.sort(key=lambda item: -item[0])
    return [face for _, face in scored[:MAX_OCCLUDERS]]


def _boundary(face: Face, model: BRepModel, spec: ViewSpec):
    """The face's loop chords seen in the view, (starts, ends), and their sagitta."""
    lines = [spec.project(model.edge(use.edge).points) for loop in face.loops
             for use in loop.uses]
    lines = [p for p in lines if len(p) > 1]
    segments = (np.concatenate([p[:-1] for p in lines]), np.concatenate([p[1:] for p in lines]))
    return segments, max(chord_sagitta(p) for p in lines)


def _near(points: np.ndarray, boundary: tuple[np.ndarray, np.ndarray],
          clear: np.ndarray) -> np.ndarray:
    """Which view points lie within ``clear`` (per point) of a boundary segment."""
    b0, b1 = boundary
    i, j = _box_pairs(points - clear[:, None], points + clear[:, None],
                      np.minimum(b0, b1), np.maximum(b0, b1))
    close = point_segment_distance(points[i], b0[j], b1[j]) <= clear[i]
    return np.bincount(i[close], minlength=len(points)) > 0


def _crosses_boundary(lines: list[np.ndarray], boundary: tuple[np.ndarray, np.ndarray],
                      clear: np.ndarray) -> np.ndarray:
    """For each polyline: does a chord of it cross a boundary segment with both its ends
    farther than ``clear`` (per polyline) from that segment? A chord ending on the outline
    does not leave the face; one passing over a hole or a notch of it does."""
    a0 = np.concatenate([p[:-1] for p in lines])
    a1 = np.concatenate([p[1:] for p in lines])
    owner = np.repeat(np.arange(len(lines)), [len(p) - 1 for p in lines])
    b0, b1 = boundary
    i, j = _box_pairs(np.minimum(a0, a1), np.maximum(a0, a1), np.minimum(b0, b1),
                      np.maximum(b0, b1))
    a0, a1, b0, b1 = a0[i], a1[i], b0[j], b1[j]
    away = (point_segment_distance(a0, b0, b1) > clear[owner[i]]) & \
        (point_segment_distance(a1, b0, b1) > clear[owner[i]])
    leaving = away & _cross(a0, a1, b0, b1)
    return np.bincount(owner[i[leaving]], minlength=len(lines)) > 0


def _box_pairs(low_a, high_a, low_b, high_b) -> tuple[np.ndarray, np.ndarray]:
    """(i, j): every box i of a that overlaps box j of b, through a grid over b."""
    if len(low_a) == 0 or len(low_b) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    origin = low_b.min(axis=0)
    size = int(np.clip(np.sqrt(len(low_b)) * 2, 1, 1024))
    cell = max(float((high_b.max(axis=0) - origin).max()), 1e-9) / size * (1 + 1e-9)

    def cells(low, high):
        c0 = np.clip(np.floor((low - origin) / cell).astype(np.int64), 0, size - 1)
        c1 = np.clip(np.floor((high - origin) / cell).astype(np.int64), 0, size - 1)
        nx = c1[:, 0] - c0[:, 0] + 1
        box, local = expand_ranges(np.zeros(len(low)), nx * (c1[:, 1] - c0[:, 1] + 1))
        return box, (c0[box, 1] + local // nx[box]) * size + c0[box, 0] + local % nx[box]

    b_box, b_key = cells(low_b, high_b)
    order = np.argsort(b_key, kind="stable")
    b_box, b_key = b_box[order], b_key[order]
    a_box, a_key = cells(low_a, high_a)
    start = np.searchsorted(b_key, a_key, side="left")
    row, slot = expand_ranges(start, np.searchsorted(b_key, a_key, side="right") - start)
    i, j = a_box[row], b_box[slot]
    pair = np.unique(i * len(low_b) + j)
    i, j = pair // len(low_b), pair % len(low_b)
    overlap = np.all((low_a[i] <= high_b[j]) & (low_b[j] <= high_a[i]), axis=1)
    return i[overlap], j[overlap]


def _cross(a0, a1, b0, b1) -> np.ndarray:
    """Whether 2D segments a and b cross, pairwise."""
    def side(p, q, r):
        return (q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0])

    return (side(a0, a1, b0) * side(a0, a1, b1) < 0) & (side(b0, b1, a0) * side(b0, b1, a1) < 0)
