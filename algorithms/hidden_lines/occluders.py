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

from ..drawing.views import ViewSpec
from ..geometry import box_pairs, expand_ranges, point_segment_distance
from ..model.brep import BRepModel, SurfaceKind
from ..model.surfaces import FaceDomain

__all__ = ["PlaneOccluders", "chord_sagitta", "chord_sagittas"]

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
    return float(chord_sagittas([points])[0])


def chord_sagittas(polylines: list[np.ndarray]) -> np.ndarray:
    """:func:`chord_sagitta` of each polyline, in one pass over all their chords."""
    sagittas = np.zeros(len(polylines))
    chord_counts = np.array([max(len(p) - 1, 0) for p in polylines])
    if chord_counts.sum() < 2:
        return sagittas
    chords = np.concatenate([np.diff(p, axis=0) for p in polylines if len(p) > 1])
    owner = np.repeat(np.arange(len(polylines)), chord_counts)
    lengths = np.linalg.norm(chords, axis=1)
    # A repeated sample (an outline's end refined onto a sample) has no direction: the
    # turn is measured across it, not as a right angle to nothing.
    real = lengths > 0
    chords, owner, lengths = chords[real], owner[real], lengths[real]
    if len(chords) < 2:
        return sagittas
    unit = chords / lengths[:, None]
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", unit[:-1], unit[1:]), -1.0, 1.0))
    # Only the turns between two chords of one polyline count.
    bend = np.where(owner[:-1] == owner[1:], np.maximum(lengths[:-1], lengths[1:]) * turn, 0.0)
    np.maximum.at(sagittas, owner[:-1], bend / 8.0)
    return sagittas


class PlaneOccluders:
    """The model's plane faces as occluders: what does not depend on the view (their
    outlines as chords, with their sagitta) is gathered once.

    ``domains`` holds the plane faces' :class:`FaceDomain` by face id.
    """

    def __init__(self, model: BRepModel, domains: dict[str, FaceDomain]):
        def outline(face):
            return [p for p in (model.edge(use.edge).points for loop in face.loops
                                for use in loop.uses) if len(p) > 1]

        self.faces = [f for f in model.faces if f.kind is SurfaceKind.PLANE and outline(f)]
        self.domains = domains
        self.normals = np.array([f.normal for f in self.faces], dtype=float).reshape(-1, 3)
        self.areas = np.array([f.area for f in self.faces], dtype=float)
        outlines = [outline(f) for f in self.faces]
        self.sagittas = np.array([chord_sagittas(lines).max() for lines in outlines])
        # Every face's chords, face after face: starts, ends and where each face's begin.
        self.chord_starts = np.concatenate([np.zeros((0, 3))] + [p[:-1] for lines in outlines
                                                                 for p in lines])
        self.chord_ends = np.concatenate([np.zeros((0, 3))] + [p[1:] for lines in outlines
                                                               for p in lines])
        self.first_chord = np.r_[0, np.cumsum([sum(len(p) - 1 for p in lines)
                                               for lines in outlines])]

    def wholly_hidden(self, contours: list[np.ndarray], projected: list[np.ndarray],
                      spec: ViewSpec, depth_tolerance: float, margin: float,
                      sagittas: np.ndarray) -> np.ndarray:
        """Which contours (3D samples, and the same projected, with their
        :func:`chord_sagittas`) lie wholly behind one plane face; ``margin`` (view mm) is
        how near its outline they may pass."""
        hidden = np.zeros(len(contours), dtype=bool)
        if not contours:
            return hidden
        direction = np.asarray(spec.direction, dtype=float)
        points, first_point, middle = _samples_and_middles(contours)
        counts = np.array([len(c) for c in contours])
        flat = np.concatenate(projected)
        low = np.minimum.reduceat(flat, np.cumsum(counts) - counts)
        high = np.maximum.reduceat(flat, np.cumsum(counts) - counts)
        chord_starts, chord_ends = spec.project(self.chord_starts), spec.project(self.chord_ends)
        for number in self._occluders(spec, flat):
            face = self.faces[number]
            chords = slice(self.first_chord[number], self.first_chord[number + 1])
            boundary = chord_starts[chords], chord_ends[chords]
            clear = margin + self.sagittas[number] + sagittas
            # Only contours whose box lies within the face's (widened) box can be behind it.
            inside_box = np.all((low >= np.minimum(*boundary).min(axis=0) - clear[:, None])
                                & (high <= np.maximum(*boundary).max(axis=0) + clear[:, None]),
                                axis=1)
            todo = np.flatnonzero(~hidden & inside_box)
            if len(todo) == 0:
                continue
            rows, slots = expand_ranges(first_point[todo],
                                        first_point[todo + 1] - first_point[todo])
            at = points[slots]
            normal = self.normals[number]
            # Along the line of sight to the face's plane: positive when the plane is nearer.
            towards = ((np.asarray(face.normal_point) - at) @ normal) / (normal @ direction)
            behind = towards > depth_tolerance
            covered = np.zeros(len(at), dtype=bool)
            covered[behind] = self.domains[face.id].contains(
                at[behind] + np.outer(towards[behind], direction))
            outside = np.flatnonzero(~covered & behind)
            # Samples lie on their curve: only a chord's middle strays by its sagitta.
            near_enough = np.where(middle[slots[outside]], clear[todo[rows[outside]]],
                                   margin + self.sagittas[number])
            covered[outside] = _near(spec.project(at[outside]), boundary, near_enough)
            candidates = np.flatnonzero(np.bincount(rows[~(covered & behind)],
                                                    minlength=len(todo)) == 0)
            if len(candidates):
                leaves = _crosses_boundary([projected[i] for i in todo[candidates]], boundary,
                                           clear[todo[candidates]])
                hidden[todo[candidates[~leaves]]] = True
        return hidden

    def _occluders(self, spec: ViewSpec, view_points: np.ndarray) -> np.ndarray:
        """Plane faces (numbers) not seen edge-on and large enough, largest projected area
        first."""
        facing = np.abs(self.normals @ np.asarray(spec.direction, dtype=float))
        view_area = float(np.prod(np.ptp(view_points, axis=0)))
        seen = self.areas * facing
        large = np.flatnonzero((facing > _EDGE_ON) & (seen >= MIN_OCCLUDER_SHARE * view_area))
        return large[np.argsort(-seen[large], kind="stable")][:MAX_OCCLUDERS]


def _samples_and_middles(contours: list[np.ndarray]
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each contour's samples and its chords' middles, contour after contour, where each
    contour's points begin, and which points are middles. A chord from one part of an
    outline to another that crosses nothing between its ends lies wholly inside the face
    or wholly outside: its middle tells which."""
    samples = np.concatenate(contours)
    counts = np.array([len(c) for c in contours])
    owner = np.repeat(np.arange(len(contours)), counts)
    chords = np.flatnonzero(owner[1:] == owner[:-1])
    points = np.concatenate([samples, (samples[chords] + samples[chords + 1]) / 2])
    order = np.argsort(np.r_[owner, owner[chords]], kind="stable")
    middle = np.r_[np.zeros(len(samples), dtype=bool), np.ones(len(chords), dtype=bool)]
    return points[order], np.r_[0, np.cumsum(2 * counts - 1)], middle[order]


def _near(points: np.ndarray, boundary: tuple[np.ndarray, np.ndarray],
          clear: np.ndarray) -> np.ndarray:
    """Which view points lie within ``clear`` (per point) of a boundary segment."""
    b0, b1 = boundary
    i, j = box_pairs(points - clear[:, None], points + clear[:, None],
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
    i, j = box_pairs(np.minimum(a0, a1), np.maximum(a0, a1), np.minimum(b0, b1),
                      np.maximum(b0, b1))
    a0, a1, b0, b1 = a0[i], a1[i], b0[j], b1[j]
    away = (point_segment_distance(a0, b0, b1) > clear[owner[i]]) & \
        (point_segment_distance(a1, b0, b1) > clear[owner[i]])
    leaving = away & _cross(a0, a1, b0, b1)
    return np.bincount(owner[i[leaving]], minlength=len(lines)) > 0


def _cross(a0, a1, b0, b1) -> np.ndarray:
    """Whether 2D segments a and b cross, pairwise."""
    def side(p, q, r):
        return (q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0])

    return (side(a0, a1, b0) * side(a0, a1, b1) < 0) & (side(b0, b1, a0) * side(b0, b1, a1) < 0)
