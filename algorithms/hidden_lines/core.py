"""SUPERMODEL's hidden-line algorithm (thesis 8.2), made fast.

Each contour of the view (every sharp edge, and the outline generators of curved faces)
is projected; its crossings with the other projected contours are found through a grid
of segments, so the cost follows the crossings, not edges x faces; between crossings the
visibility cannot change (a curve can only pass behind something at a contour), so each
span is classed visible or hidden by one depth query at its middle (``DepthIndex``).

Contours wholly behind one plane face are hidden whole, before any crossing is sought
(``occluders``). Edges without a slope discontinuity are no contours (3.4.2): seams of
full cylinders are not drawn, and tangent (C1) edges are projected apart, split by the
contours but splitting nothing, for Algorithm F to omit or thin. Lines stay lines; circles
become exact circular or elliptic arcs; other curves polylines. Every curve keeps the id
of the edge or face it came from.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..drawing.primitives import Arc, Ellipse, Line, LineKind, Polyline
from ..drawing.views import ViewSpec
from ..geometry import expand_ranges
from ..model.brep import BRepModel, CurveKind, Edge, SurfaceKind
from ..model.surfaces import FaceDomain, outward_normals, silhouettes
from .occluders import PlaneOccluders, chord_sagittas
from .visibility import DepthIndex, ModelTriangles

__all__ = ["HiddenLineCore", "HiddenLineResult", "project", "edge_classes", "SMOOTH_ANGLE_DEG"]

#: Faces meeting at an edge within this angle meet smoothly: the edge is not drawn.
SMOOTH_ANGLE_DEG = 0.5
#: Samples per turn of an outline that is a true circle (as many as a circular edge has).
CIRCLE_SAMPLES = 48
#: Segments within this sine of parallel can run along each other (30 degrees: two
#: samplings of one curve differ in direction by half the coarser one's turn at most).
_PARALLEL_SINE = 0.5


@dataclass(frozen=True)
class HiddenLineResult:
    """The curves of one view (view coordinates, model mm) and where the time went.

    ``tangent_curves`` are the visible and hidden spans of the tangent (C1) edges, kept
    apart: a drawing omits them or draws them thin (8.3.4), and they hide nothing.
    """

    curves: tuple
    timings: dict = field(default_factory=dict)
    tangent_edges: tuple[str, ...] = ()
    tangent_curves: tuple = ()


@dataclass
class _Contour:
    source: str
    points: np.ndarray                     # n x 3 samples along the curve
    shape: str                             # "line", "circle" or "other"
    faces: tuple[str, ...] = ()            # the faces the curve lies on
    centre: np.ndarray | None = None
    axis: np.ndarray | None = None
    radius: float = 0.0
    frame: tuple | None = None             # a circle's (e1, e2, angles), once asked for
    tangent: bool = False                  # a tangent edge: drawn apart, splits nothing


def _seam_edges(model: BRepModel) -> set[str]:
    seams = set()
    for face in model.faces:
        seen: set[str] = set()
        for loop in face.loops:
            for use in loop.uses:
                if use.edge in seen:
                    seams.add(use.edge)
                seen.add(use.edge)
    return seams


def edge_classes(model: BRepModel) -> dict[str, str]:
    """Each edge as "sharp", "smooth" (tangent faces, C1), "seam" or "degenerate"."""
    seams = _seam_edges(model)
    limit = math.cos(math.radians(SMOOTH_ANGLE_DEG))
    classes = {}
    for edge in model.edges:
        if edge.degenerate:
            classes[edge.id] = "degenerate"
            continue
        if edge.id in seams:
            classes[edge.id] = "seam"
            continue
        faces = model.faces_of_edge(edge.id)
        if len(faces) != 2:
            classes[edge.id] = "sharp"
            continue
        if edge.smooth is not None:  # the kernel's exact normals, not a mesh's
            classes[edge.id] = "smooth" if edge.smooth else "sharp"
            continue
        samples = edge.points[[len(edge.points) // 4, len(edge.points) // 2,
                               (3 * len(edge.points)) // 4]]
        first = outward_normals(model.face(faces[0]), samples)
        second = outward_normals(model.face(faces[1]), samples)
        smooth = np.all(np.einsum("ij,ij->i", first, second) > limit)
        classes[edge.id] = "smooth" if smooth else "sharp"
    return classes


@dataclass(frozen=True)
class _FoldTest:
    """Along a tangent edge, each chord's nearest triangle of each of its two faces' meshes:
    the triangle's side on the edge (``start``, ``end``, chords x 2 faces x 3) and its corner
    off the edge (``apex``). Where, in a view, both faces' apexes fall on one side of the
    edge or one of them on it (a face seen edge-on), the surface folds back there: the edge
    is the view's outline. No face's own outline finds it, lying on its boundary."""

    start: np.ndarray
    end: np.ndarray
    apex: np.ndarray


def _mesh_rim(face) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """The sides of a face's mesh that no other of its triangles shares, as (start, end,
    apex) points, the apex being the triangle's third corner; None without a mesh."""
    if face.mesh is None or len(face.mesh[1]) == 0:
        return None
    vertices, triangles = face.mesh
    pairs = np.sort(np.stack([triangles, np.roll(triangles, -1, axis=1)], axis=2)
                    .reshape(-1, 2), axis=1)
    apexes = np.roll(triangles, 1, axis=1).reshape(-1)
    _, inverse, counts = np.unique(pairs, axis=0, return_inverse=True, return_counts=True)
    once = counts[inverse.reshape(-1)] == 1
    return vertices[pairs[once, 0]], vertices[pairs[once, 1]], vertices[apexes[once]]


def _fold_test(edge: Edge, rims: list) -> _FoldTest:
    """Each chord of ``edge`` paired with the nearest rim triangle of each of its faces."""
    middles = (edge.points[:-1] + edge.points[1:]) / 2
    sides = []
    for start, end, apex in rims:
        nearest = np.argmin(_point_segment_distances(middles, start, end), axis=1)
        sides.append((start[nearest], end[nearest], apex[nearest]))
    return _FoldTest(*(np.stack(parts, axis=1) for parts in zip(*sides)))


def _point_segment_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances (points x segments) from each point to each segment a-b."""
    along = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", along, along), 1e-300)
    t = np.clip(np.einsum("pij,ij->pi", points[:, None, :] - a[None], along) / length2, 0, 1)
    feet = a[None] + t[..., None] * along[None]
    return np.linalg.norm(points[:, None, :] - feet, axis=2)


#: A face's apex within this sine of the edge's line in the view: the face is seen edge-on.
_EDGE_ON_SINE = 1e-3


def _outline_chords(test: _FoldTest, spec: ViewSpec) -> np.ndarray:
    """Which chords of a tangent edge are the view's outline (see :class:`_FoldTest`)."""
    start, end, apex = (spec.project(p.reshape(-1, 3)).reshape(len(p), 2, 2)
                        for p in (test.start, test.end, test.apex))
    # Both faces' sides measured across the first face's side of the edge, one way.
    along = end[:, :1] - start[:, :1]
    offset = apex - start
    across = along[..., 0] * offset[..., 1] - along[..., 1] * offset[..., 0]
    reach = np.linalg.norm(along, axis=2) * np.linalg.norm(test.apex - test.start, axis=2)
    edge_on = np.abs(across) <= _EDGE_ON_SINE * reach
    return edge_on.any(axis=1) | (across[:, 0] * across[:, 1] > 0)


def _split_at_outline(contour: _Contour, outline: np.ndarray) -> list[_Contour]:
    """A tangent edge's contour cut where it turns outline or back: the outline pieces
    are drawn and split others as sharp edges do."""
    if not outline.any():
        return [contour]
    change = np.flatnonzero(outline[1:] != outline[:-1]) + 1
    bounds = np.r_[0, change, len(outline)]
    return [_Contour(contour.source, contour.points[first:last + 1], contour.shape,
                     contour.faces, contour.centre, contour.axis, contour.radius,
                     tangent=not outline[first])
            for first, last in zip(bounds[:-1], bounds[1:])]


def _edge_contour(edge: Edge, model: BRepModel, tangent: bool = False) -> _Contour:
    shape = {CurveKind.LINE: "line", CurveKind.CIRCLE: "circle"}.get(edge.kind, "other")
    return _Contour(edge.id, edge.points, shape, model.faces_of_edge(edge.id),
                    None if edge.centre is None else np.asarray(edge.centre, dtype=float),
                    None if edge.axis is None else np.asarray(edge.axis, dtype=float),
                    edge.radius, tangent=tangent)


def _silhouette_contours(model: BRepModel, spec: ViewSpec, domains: dict) -> list[_Contour]:
    direction = np.asarray(spec.direction, dtype=float)
    contours = []
    for face in model.faces:
        if face.kind is SurfaceKind.PLANE:
            continue
        for run in silhouettes(face, model, direction, domains.get(face.id)):
            own = (face.id,)
            if face.kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE):
                contours.append(_Contour(face.id, run, "line", own))
            elif face.kind is SurfaceKind.SPHERE:
                contours.append(_Contour(face.id, run, "circle", own,
                                         np.asarray(face.surface.origin, dtype=float),
                                         direction, face.surface.radius))
            elif face.kind is SurfaceKind.TORUS and _seen_end_on(face, direction):
                # A torus seen along its axis outlines two true circles: draw them as such.
                centre = np.asarray(face.surface.origin, dtype=float)
                axis = np.asarray(face.surface.axis, dtype=float)
                offset = run - centre
                radius = float(np.linalg.norm(offset - np.outer(offset @ axis, axis),
                                              axis=1).mean())
                ring_centre = centre + float((offset @ axis).mean()) * axis
                ring = _Contour(face.id, run, "circle", own, ring_centre, axis, radius)
                contours.append(_resampled_arc(ring))
            else:
                contours.append(_Contour(face.id, run, "other", own))
    return contours


def _resampled_arc(contour: _Contour) -> _Contour:
    """A circular contour sampled at ``CIRCLE_SAMPLES`` per turn, its ends kept: an outline
    found as a true circle needs no more samples than a circular edge has."""
    e1, e2, angles = _circle_frame(contour)
    turn = abs(float(angles[-1] - angles[0]))
    count = max(2, math.ceil(turn / (2 * math.pi) * CIRCLE_SAMPLES) + 1)
    if count >= len(angles):
        return contour
    theta = np.linspace(angles[0], angles[-1], count)
    points = contour.centre + contour.radius * (np.outer(np.cos(theta), e1)
                                                + np.outer(np.sin(theta), e2))
    points[0], points[-1] = contour.points[0], contour.points[-1]
    return _Contour(contour.source, points, "circle", contour.faces, contour.centre,
                    contour.axis, contour.radius)


def _seen_end_on(face, direction: np.ndarray) -> bool:
    axis = np.asarray(face.surface.axis, dtype=float)
    return abs(abs(float(axis @ direction)) / float(np.linalg.norm(axis)) - 1.0) < 1e-9


def _project_all(polylines: list[np.ndarray], spec: ViewSpec) -> list[np.ndarray]:
    """Each polyline (n x 3) seen in the view, projected in one product."""
    ends = np.cumsum([len(p) for p in polylines])
    return np.split(spec.project(np.concatenate(polylines)), ends[:-1])


def _polyline_lengths(polylines: list[np.ndarray]) -> np.ndarray:
    """The length of each polyline, summed over all their chords at once."""
    counts = np.array([len(p) for p in polylines])
    points = np.concatenate(polylines)
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    # The "chord" from one polyline's last point to the next one's first is left out.
    within = np.ones(len(chords), dtype=bool)
    within[np.cumsum(counts)[:-1] - 1] = False
    per_polyline = np.repeat(np.arange(len(polylines)), counts)[:-1]
    return np.bincount(per_polyline[within], chords[within], minlength=len(polylines))


def _split_fractions(projected: list[np.ndarray], tolerance: float, sagittas: np.ndarray,
                     splitters: np.ndarray | None = None) -> list[np.ndarray]:
    """Where each projected polyline crosses, touches or overlaps another one.

    Returns per polyline the positions (in segment-index units: 2.5 is halfway along its
    third segment) at which visibility may change. A curve's end touches a polyline when it
    comes within ``tolerance`` of the true curve, which may lie a chord's sagitta away
    (``sagittas``, per polyline). Only polylines flagged in ``splitters`` (all by
    default) split others.
    """
    counts = np.array([max(len(points) - 1, 0) for points in projected], dtype=np.int64)
    if counts.sum() == 0:
        return [np.zeros(0) for _ in projected]
    p0 = np.concatenate([points[:-1] for points in projected if len(points) > 1])
    p1 = np.concatenate([points[1:] for points in projected if len(points) > 1])
    owner, index = expand_ranges(np.zeros(len(counts)), counts)
    reach = tolerance + np.asarray(sagittas, dtype=float)[owner]
    a, b = _candidate_pairs(p0, p1, reach).T
    keep = ~((owner[a] == owner[b]) & (np.abs(index[a] - index[b]) <= 1))
    a, b = a[keep], b[keep]
    found_owner, found_position, found_vertex = [], [], []
    for first, second in ((a, b), (b, a)):
        if splitters is not None:
            first, second = first[splitters[owner[second]]], second[splitters[owner[second]]]
        positions = _touch_positions(p0[first], p1[first], p0[second], p1[second],
                                     np.maximum(reach[first], reach[second]))
        hit_row, hit_column = np.nonzero(np.isfinite(positions))
        found_owner.append(owner[first[hit_row]])
        found_position.append(index[first[hit_row]] + positions[hit_row, hit_column])
        # The other polyline's sample that touches, or -1 for a crossing. Samples are
        # numbered over all polylines with a gap after each, so that a polyline's first
        # and last samples have no neighbour in the next or previous one.
        vertex = second[hit_row] + 2 * owner[second[hit_row]] + hit_column
        found_vertex.append(np.where(hit_column == 0, -1, vertex))
    found_owner, found_position = np.concatenate(found_owner), np.concatenate(found_position)
    found_vertex = np.concatenate(found_vertex)
    # A sample of another polyline lying on this one, with both its neighbours on it too,
    # is inside a stretch where the two run together: no curve ends or turns away there.
    vertices = int(counts.sum() + 2 * len(counts) + 1)
    touching = np.unique(found_owner * vertices + found_vertex)
    along = (found_vertex >= 0) \
        & np.isin(found_owner * vertices + found_vertex - 1, touching) \
        & np.isin(found_owner * vertices + found_vertex + 1, touching)
    found_owner, found_position = found_owner[~along], found_position[~along]
    order = np.argsort(found_owner, kind="stable")
    bounds = np.searchsorted(found_owner[order], np.arange(len(projected) + 1))
    ordered = found_position[order]
    return [ordered[bounds[i]:bounds[i + 1]] for i in range(len(projected))]


def _candidate_pairs(p0: np.ndarray, p1: np.ndarray, reach: np.ndarray) -> np.ndarray:
    """Segment pairs (i < j) whose boxes, widened by ``reach`` (per segment), overlap.

    Boxes are listed in each row of the view they span, sorted by their low x; a box
    meets the boxes after it in its row whose low x is at most its high x (so only boxes
    overlapping in x are paired, however many curves lie along one another), and a pair
    is kept only in the row that holds the lower edge of its boxes' overlap.
    """
    low = np.minimum(p0, p1) - reach[:, None]
    high = np.maximum(p0, p1) + reach[:, None]
    rows = int(np.clip(np.sqrt(len(p0)), 1, 2048))
    bottom, left = float(low[:, 1].min()), float(low[:, 0].min())
    height = max(float(high[:, 1].max()) - bottom, 1e-9) / rows * (1 + 1e-9)
    width = float(high[:, 0].max()) - left + 1.0   # a row's keys lie below the next row's

    def row_of(y):
        return np.minimum(np.floor((y - bottom) / height).astype(np.int64), rows - 1)

    first_row = row_of(low[:, 1])
    segment, row = expand_ranges(first_row, row_of(high[:, 1]) - first_row + 1)
    keys = row * width + (low[segment, 0] - left)
    order = np.argsort(keys, kind="stable")
    keys, segment, row = keys[order], segment[order], row[order]
    entry = np.arange(len(keys))
    reach_end = np.searchsorted(keys, row * width + (high[segment, 0] - left), side="right")
    first, second = expand_ranges(entry + 1, reach_end - entry - 1)
    i, j = segment[first], segment[second]
    overlap = (low[i, 1] <= high[j, 1]) & (low[j, 1] <= high[i, 1])
    first, i, j = first[overlap], i[overlap], j[overlap]
    home = row_of(np.maximum(low[i, 1], low[j, 1])) == row[first]
    return np.sort(np.stack([i[home], j[home]], axis=1), axis=1)


def _touch_positions(a0, a1, b0, b1, reach: np.ndarray) -> np.ndarray:
    """Positions t in [0, 1] along segments a where segments b cross, touch or overlap
    (b's ends within ``reach`` of a, per pair).

    Three columns: a proper crossing, and the projections of b's two ends when they lie
    on a, its ends included (T-junctions and collinear overlaps); NaN where there is none.
    """
    da, db = a1 - a0, b1 - b0
    cross = da[:, 0] * db[:, 1] - da[:, 1] * db[:, 0]
    offset = b0 - a0
    result = np.full((len(a0), 3), np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (offset[:, 0] * db[:, 1] - offset[:, 1] * db[:, 0]) / cross
        s = (offset[:, 0] * da[:, 1] - offset[:, 1] * da[:, 0]) / cross
        # Segments lying along each other within reach (two samplings of one circle, a
        # circle seen edge-on) cross at no meaningful point: where they part is found
        # from their ends below.
        length_a, length_b = np.linalg.norm(da, axis=1), np.linalg.norm(db, axis=1)
        b_off_a = np.maximum(np.abs(da[:, 0] * offset[:, 1] - da[:, 1] * offset[:, 0]),
                             np.abs(da[:, 0] * (b1 - a0)[:, 1] - da[:, 1] * (b1 - a0)[:, 0])) \
            / length_a
        a_off_b = np.maximum(np.abs(db[:, 0] * offset[:, 1] - db[:, 1] * offset[:, 0]),
                             np.abs(db[:, 0] * (a1 - b0)[:, 1] - db[:, 1] * (a1 - b0)[:, 0])) \
            / length_b
        # The shorter of two near-parallel segments lying within reach of the longer one's
        # line runs along it too: a circle's coarse chord and a finer sampling of it.
        shorter_off = np.where(length_a >= length_b, b_off_a, a_off_b)
        superposed = ((b_off_a <= reach) & (a_off_b <= reach)) | (
            (shorter_off <= reach) & (np.abs(cross) <= _PARALLEL_SINE * length_a * length_b))
        proper = (np.abs(cross) > 1e-9 * length_a * length_b) & ~superposed \
            & (t > 0) & (t < 1) & (s >= 0) & (s <= 1)
        result[proper, 0] = t[proper]
        length2 = np.einsum("ij,ij->i", da, da)
        for column, end in ((1, b0), (2, b1)):
            along = np.einsum("ij,ij->i", end - a0, da) / length2
            foot = a0 + along[:, None] * da
            # Ends included: a sample of b on a's sample must count as lying on a, or the
            # stretch where two samplings of one curve share samples is cut at every one.
            near = (np.linalg.norm(end - foot, axis=1) <= reach) & (along >= 0) & (along <= 1)
            result[near, column] = along[near]
    return result


def _point_at(points: np.ndarray, position):
    """The polyline's point at a position (or an array of them) in segment-index units."""
    k = np.minimum(np.floor(position).astype(int), len(points) - 2)
    f = np.asarray(position - k)[..., None]
    return points[k] * (1 - f) + points[k + 1] * f


def _fold_positions(contour: _Contour, spec: ViewSpec) -> list[float]:
    """Where a circle seen edge-on folds back on itself: its near and far halves overlap
    in the view, and each must be classed on its own."""
    if contour.shape != "circle" or abs(np.dot(contour.axis, spec.direction)) > 1e-6 \
            * np.linalg.norm(contour.axis):
        return []
    e1, e2, angles = _circle_frame(contour)
    # Along the view, the circle's depth is extreme where it folds: d . p'(theta) = 0.
    d = np.asarray(spec.direction, dtype=float)
    base = math.atan2(float(np.dot(e2, d)), float(np.dot(e1, d)))
    low, high = min(angles[0], angles[-1]), max(angles[0], angles[-1])
    folds = []
    for angle in (base - math.pi / 2, base + math.pi / 2):
        for turn in range(-3, 4):
            theta = angle + 2 * math.pi * turn
            if low < theta < high:
                folds.append(float(np.interp(theta, angles, np.arange(len(angles)))
                                   if angles[-1] > angles[0] else
                                   np.interp(-theta, -angles, np.arange(len(angles)))))
    return folds


@dataclass(frozen=True)
class _Spans:
    """The spans between consecutive cuts of every contour, contour after contour: which
    contour (``owner``) and where each begins and ends (segment-index units)."""

    owner: np.ndarray
    start: np.ndarray
    stop: np.ndarray


def _spans(contours: list[_Contour], splits: list[np.ndarray]) -> _Spans:
    """Each contour cut at its ends and at every split position strictly inside it."""
    lasts = np.array([len(c.points) - 1 for c in contours], dtype=float)
    owner = np.repeat(np.arange(len(contours)), [len(p) for p in splits])
    positions = np.concatenate([np.zeros(0)] + [np.asarray(p, dtype=float) for p in splits])
    inside = (positions > 1e-9) & (positions < lasts[owner] - 1e-9)
    owner = np.concatenate([owner[inside], np.arange(len(contours)), np.arange(len(contours))])
    positions = np.concatenate([positions[inside], np.zeros(len(contours)), lasts])
    order = np.lexsort((positions, owner))
    owner, positions = owner[order], positions[order]
    distinct = np.r_[True, (owner[1:] != owner[:-1]) | (positions[1:] != positions[:-1])]
    owner, positions = owner[distinct], positions[distinct]
    same = owner[1:] == owner[:-1]
    return _Spans(owner[:-1][same], positions[:-1][same], positions[1:][same])


def _span_middles(contours: list[_Contour], spans: _Spans) -> np.ndarray:
    """The point of each span's true curve at its middle: on a circle, not on its chords."""
    middle = (spans.start + spans.stop) / 2
    counts = np.array([len(c.points) for c in contours])
    k = np.minimum(np.floor(middle).astype(np.int64), counts[spans.owner] - 2)
    fraction = middle - k
    row = (np.cumsum(counts) - counts)[spans.owner] + k
    samples = np.concatenate([c.points for c in contours])
    result = samples[row] * (1 - fraction[:, None]) + samples[row + 1] * fraction[:, None]
    circle = np.array([c.shape == "circle" for c in contours])
    on_circle = circle[spans.owner]
    if on_circle.any():
        none = (np.zeros(3), np.zeros(3), None)
        frames = [_circle_frame(c) if c.shape == "circle" else none for c in contours]
        angles = np.concatenate([np.zeros(len(c.points)) if frame[2] is None else frame[2]
                                 for frame, c in zip(frames, contours)])
        rows, owners, f = row[on_circle], spans.owner[on_circle], fraction[on_circle]
        theta = angles[rows] * (1 - f) + angles[rows + 1] * f
        e1, e2 = (np.array([frame[axis] for frame in frames])[owners] for axis in (0, 1))
        centre = np.array([np.zeros(3) if c.centre is None else c.centre
                           for c in contours])[owners]
        radius = np.array([c.radius for c in contours])[owners, None]
        result[on_circle] = centre + radius * (np.cos(theta)[:, None] * e1
                                               + np.sin(theta)[:, None] * e2)
    return result


def _merged_runs(spans: _Spans, hidden_flags: np.ndarray):
    """Consecutive spans of one contour and equal visibility merged: (owner, start, stop,
    hidden) arrays, contour after contour."""
    if len(spans.owner) == 0:
        return spans.owner, spans.start, spans.stop, hidden_flags
    new = np.r_[True, (spans.owner[1:] != spans.owner[:-1])
                | (hidden_flags[1:] != hidden_flags[:-1])]
    first = np.flatnonzero(new)
    last = np.r_[first[1:], len(new)] - 1
    return spans.owner[first], spans.start[first], spans.stop[last], hidden_flags[first]


def _circle_frame(contour: _Contour) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(e1, e2, angles): the circle's plane frame and the unwrapped angle of each sample."""
    if contour.frame is None:
        contour.frame = _frame_of_circle(contour)
    return contour.frame


def _frame_of_circle(contour: _Contour) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    axis = contour.axis / np.linalg.norm(contour.axis)
    e1 = contour.points[0] - contour.centre
    e1 = e1 - np.dot(e1, axis) * axis
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    offsets = contour.points - contour.centre
    angles = np.unwrap(np.arctan2(offsets @ e2, offsets @ e1))
    return e1, e2, angles


def _conic(contour: _Contour, spec: ViewSpec, start: float, stop: float, kind: LineKind):
    """The projection of a circle's span as an exact Arc, Ellipse or (edge-on) Line."""
    e1, e2, angles = _circle_frame(contour)
    positions = np.arange(len(angles))
    theta0, theta1 = np.interp([start, stop], positions, angles)
    centre = spec.project(contour.centre[None, :])[0]
    radius = contour.radius
    conjugate = np.stack([spec.project(e1[None, :])[0], spec.project(e2[None, :])[0]], axis=1)
    u, sigma, vt = np.linalg.svd(conjugate)
    if np.linalg.det(u) < 0:
        u[:, 1] *= -1
        vt[1, :] *= -1
    major, minor = radius * sigma[0], radius * sigma[1]
    if minor < 1e-9 * max(radius, 1.0):  # the circle is seen edge-on: a line through c
        axis_dir = u[:, 0]
        k0, k1 = int(math.floor(start)), int(math.ceil(stop))
        along = (spec.project(contour.points[k0:k1 + 1]) - centre) @ axis_dir
        return Line(tuple(centre + along.min() * axis_dir), tuple(centre + along.max() * axis_dir),
                    kind, contour.source)
    rotation = math.degrees(math.atan2(u[1, 0], u[0, 0]))
    beta = math.atan2(vt[0, 1], vt[0, 0])
    if np.linalg.det(vt) > 0:
        t0, t1 = theta0 - beta, theta1 - beta
    else:
        t0, t1 = beta - theta0, beta - theta1
    if t1 < t0:
        t0, t1 = t1, t0
    full = abs(theta1 - theta0) >= 2 * math.pi - 1e-9
    start_deg, end_deg = (0.0, 360.0) if full else (math.degrees(t0), math.degrees(t1))
    if abs(major - minor) <= 1e-9 * max(major, 1.0):
        if full:
            return Arc(tuple(centre), major, 0.0, 360.0, kind, contour.source)
        return Arc(tuple(centre), major, start_deg + rotation, end_deg + rotation, kind,
                   contour.source)
    return Ellipse(tuple(centre), major, minor, rotation, start_deg, end_deg, kind,
                   contour.source)


def _curve(contour: _Contour, projected: np.ndarray, spec: ViewSpec, start: float, stop: float,
           hidden: bool):
    """One span of a contour (``projected`` is its samples in the view) as a drawn curve."""
    kind = LineKind.HIDDEN if hidden else LineKind.VISIBLE
    if contour.shape == "circle":
        return _conic(contour, spec, start, stop, kind)
    ends = _point_at(projected, np.array([start, stop])).tolist()
    if contour.shape == "line":
        return Line(tuple(ends[0]), tuple(ends[1]), kind, contour.source)
    k0, k1 = int(math.floor(start)) + 1, int(math.ceil(stop))
    points = [ends[0]] + projected[k0:k1].tolist() + [ends[1]]
    return Polyline(tuple(map(tuple, points)), kind, contour.source)


class HiddenLineCore:
    """Our hidden-line core on one model. What does not depend on the view (edge classes,
    the sharp edges, face domains, the triangles) is worked out once; :meth:`project`
    then draws any number of views.

    ``tolerance`` (mm) is how close projected curves must come to count as touching;
    by default a millionth of the model's size. Faces need their ``mesh``.
    """

    def __init__(self, model: BRepModel, tolerance: float | None = None):
        self.model = model
        low, high = model.bounding_box()
        size = max(float(np.linalg.norm(np.subtract(high, low))), 1e-9)
        self.tolerance = tolerance if tolerance is not None else 1e-6 * size
        self.depth_tolerance = 3 * model.mesh_deflection + 10 * self.tolerance
        classes = edge_classes(model)
        self.edge_contours = [_edge_contour(e, model) for e in model.edges
                              if classes[e.id] == "sharp"]
        self.edge_contours += [_edge_contour(e, model, tangent=True) for e in model.edges
                               if classes[e.id] == "smooth"]
        self.tangent_edges = tuple(e for e, c in classes.items() if c == "smooth")
        # Tangent edges by a freeform face: its mesh's rim misses an outline on its boundary.
        freeform = {f.id for f in model.faces if f.kind is SurfaceKind.OTHER}
        rims, self.fold_tests = {}, {}
        for number, contour in enumerate(self.edge_contours):
            if contour.tangent and len(contour.faces) == 2 and freeform & set(contour.faces):
                for face in contour.faces:
                    if face not in rims:
                        rims[face] = _mesh_rim(model.face(face))
                if all(rims[face] is not None for face in contour.faces):
                    self.fold_tests[number] = _fold_test(model.edge(contour.source),
                                                         [rims[f] for f in contour.faces])
        self.domains = {f.id: FaceDomain(f, model) for f in model.faces
                        if f.kind is not SurfaceKind.OTHER}
        self.occluders = PlaneOccluders(model, self.domains)
        self.triangles = ModelTriangles.of(model)
        self._vertex_points = {v.id: v.point for v in model.vertices}
        self._depth_index: DepthIndex | None = None

    def project(self, spec: ViewSpec, hidden: bool = True) -> HiddenLineResult:
        """The visible (and hidden) lines of the model in the view ``spec`` (thesis 8.2)."""
        model, tolerance = self.model, self.tolerance
        clock = time.perf_counter()
        timings = {}
        contours = self._edge_contours_in(spec) + _silhouette_contours(model, spec, self.domains)
        projected = _project_all([c.points for c in contours], spec)
        keep = np.flatnonzero(_polyline_lengths(projected) > 10 * tolerance)
        contours = [contours[i] for i in keep]
        projected = [projected[i] for i in keep]
        timings["contours"] = time.perf_counter() - clock

        clock = time.perf_counter()
        sagittas = chord_sagittas(projected)
        behind_one_face = self.occluders.wholly_hidden(
            [c.points for c in contours], projected, spec, self.depth_tolerance, tolerance,
            sagittas)
        timings["occluders"] = time.perf_counter() - clock

        clock = time.perf_counter()
        open_contours = np.flatnonzero(~behind_one_face)
        splits = [np.zeros(0) for _ in contours]
        splitters = np.array([not contours[i].tangent for i in open_contours], dtype=bool)
        for number, positions in zip(open_contours, _split_fractions(
                [projected[i] for i in open_contours], tolerance, sagittas[open_contours],
                splitters)):
            folds = _fold_positions(contours[number], spec)
            splits[number] = np.concatenate([positions, folds]) if folds else positions
        timings["crossings"] = time.perf_counter() - clock

        clock = time.perf_counter()
        open_list = [contours[i] for i in open_contours]
        spans = _spans(open_list, [splits[i] for i in open_contours])
        faces = self.triangles.face_numbers
        own = np.array([([faces[f] for f in c.faces[:2]] + [-1, -1])[:2] for c in open_list],
                       dtype=np.int64).reshape(-1, 2)
        occluded = np.zeros(0, dtype=bool)
        if len(spans.owner):
            index = DepthIndex(self.triangles, spec, self.depth_tolerance, tolerance,
                               repeated=False)
            occluded = index.occluded(_span_middles(open_list, spans), own[spans.owner])
        timings["visibility"] = time.perf_counter() - clock

        clock = time.perf_counter()
        drawn = {False: [], True: []}   # sharp edges and outlines; tangent edges
        for owner, start, stop, is_hidden in zip(*_merged_runs(spans, occluded)):
            if is_hidden and not hidden:
                continue
            number = open_contours[owner]
            drawn[contours[number].tangent].append(_curve(
                contours[number], projected[number], spec, start, stop, bool(is_hidden)))
        if hidden:
            for number in np.flatnonzero(behind_one_face):
                drawn[contours[number].tangent].append(_curve(
                    contours[number], projected[number], spec, 0.0,
                    float(len(contours[number].points) - 1), True))
        timings["curves"] = time.perf_counter() - clock
        return HiddenLineResult(tuple(drawn[False]), timings, self.tangent_edges,
                                tuple(drawn[True]))

    def _edge_contours_in(self, spec: ViewSpec) -> list[_Contour]:
        """The edges' contours in this view: tangent edges cut where they are its outline."""
        if not self.fold_tests:
            return self.edge_contours
        contours = []
        for number, contour in enumerate(self.edge_contours):
            test = self.fold_tests.get(number)
            contours += [contour] if test is None else _split_at_outline(
                contour, _outline_chords(test, spec))
        return contours

    def hidden_points(self, spec: ViewSpec, points: np.ndarray,
                      faces: tuple[str, ...] = ()) -> np.ndarray:
        """Which model points (n x 3) something of the solid hides in the view: the cheap
        query by which Algorithms B and D sample one face's Nodes (thesis 6.4, 7.3).
        ``faces`` are the faces the points lie on (up to two); they do not hide them."""
        own = [self.triangles.face_numbers[f] for f in faces[:2]]
        owners = np.tile(own + [-1] * (2 - len(own)), (len(points), 1))
        if self._depth_index is None or self._depth_index.spec != spec:
            self._depth_index = DepthIndex(self.triangles, spec, self.depth_tolerance,
                                           self.tolerance)
        return self._depth_index.occluded(np.asarray(points, dtype=float), owners)

    def visible_nodes(self, spec: ViewSpec, face_id: str) -> tuple[int, int]:
        """(visible, all) Nodes of a face in the view. A face turned away from the viewer
        shows none. Nodes that fall on one point of the view (the two ends of a face seen
        edge-on) count once, seen when the nearest is. A face is "clear" when at least
        half its Nodes are visible (thesis 6.4)."""
        face = self.model.face(face_id)
        nodes = self._face_nodes(face)
        facing = float(np.dot(face.normal, spec.direction))
        if face.kind is SurfaceKind.PLANE and facing < -1e-9:
            return 0, len(nodes)
        seen = ~self.hidden_points(spec, nodes, (face.id,))
        spot = np.round(spec.project(nodes) / (10 * self.tolerance)).astype(np.int64)
        _, group = np.unique(spot, axis=0, return_inverse=True)
        group = group.reshape(-1)
        return int(np.bincount(group, seen).astype(bool).sum()), int(group.max()) + 1

    def _face_nodes(self, face) -> np.ndarray:
        ends = {v for e in face.edge_ids() for v in self.model.edge(e).vertices}
        return np.array([self._vertex_points[v] for v in sorted(ends)], dtype=float)


def project(model: BRepModel, spec: ViewSpec, hidden: bool = True,
            tolerance: float | None = None) -> HiddenLineResult:
    """One view of ``model`` (see :class:`HiddenLineCore`; build that to draw several)."""
    return HiddenLineCore(model, tolerance).project(spec, hidden)
