"""How far two line drawings of one view agree: shares of length within a tolerance.

The cross-check of our hidden-line core against TechDraw (issue 3) asks, per view and per
line kind, what share of our lines' length lies within 0.05 mm (at 1:1) of theirs, and the
reverse. Curve set A is sampled densely along its length (spacing well under the
tolerance, each sample weighted by the length it stands for); set B is cut into short
chords whose sagitta is far below the tolerance. A sample is *covered* when its exact
distance to some chord of B is within the tolerance; candidate chords come from a uniform
grid hash (pure numpy, so it runs wherever numpy does). Runs of uncovered samples along one
curve of A are the disagreements, reported largest first with their length, place and the
curve's source id.

Covered length is measured on A's own curves, so the two directions differ: a line that B
draws twice still counts once, a line B lacks lowers only A-in-B.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.primitives import Arc, Curve, Ellipse, Line, LineKind, Point, Polyline
from ..geometry import expand_ranges, point_segment_distance

__all__ = [
    "DEFAULT_TOLERANCE", "Disagreement", "Coverage", "Agreement",
    "sample_curve", "sample_curves", "CurveSamples", "curve_chords", "SegmentGrid",
    "curve_grid", "points_covered", "true_runs", "coverage", "agreement",
]

#: mm at 1:1, as issue 3 asks.
DEFAULT_TOLERANCE = 0.05
#: Sample spacing along A, as a fraction of the tolerance.
SPACING_FRACTION = 0.5
#: Chords of B are at most this many tolerances long (shorter chords, smaller grid cells,
#: fewer candidates per sample) ...
CHORD_LENGTH_FRACTION = 2.0
#: ... and stray from the true curve by at most this fraction of the tolerance.
SAGITTA_FRACTION = 0.01
#: Samples handled per batch of candidate pairs (bounds the memory of the pair arrays).
_BATCH = 100_000
#: Points kept along a disagreement's path.
_PATH_POINTS = 48
#: Disagreements kept per direction.
DEFAULT_WORST = 10


@dataclass(frozen=True)
class Disagreement:
    """A run of one curve of A lying farther than the tolerance from every curve of B.

    ``gap`` is the largest distance from the run's samples to B's nearest chord, found
    among nearby chords only: ``math.inf`` when B has nothing within a few chord lengths.
    """

    length: float
    start: Point
    end: Point
    middle: Point
    source: str | None
    kind: LineKind
    gap: float
    #: Up to ``_PATH_POINTS`` samples along the run, for pictures.
    path: tuple[Point, ...] = ()

    def as_dict(self) -> dict:
        """JSON-ready, rounded to a micrometre."""
        return {
            "length": round(self.length, 4),
            "start": [round(v, 4) for v in self.start],
            "end": [round(v, 4) for v in self.end],
            "middle": [round(v, 4) for v in self.middle],
            "source": self.source,
            "kind": self.kind.value,
            "gap": None if math.isinf(self.gap) else round(self.gap, 4),
        }


@dataclass(frozen=True)
class Coverage:
    """How much of A's length lies within the tolerance of B.

    ``share`` is covered over total length; 1.0 when A has no length (nothing of A
    disagrees), so an empty A never hides a disagreement: it shows in B-in-A.
    """

    total_length: float
    covered_length: float
    disagreements: tuple[Disagreement, ...]

    @property
    def share(self) -> float:
        """Covered share of A's length, in [0, 1]."""
        if self.total_length <= 0.0:
            return 1.0
        return min(1.0, self.covered_length / self.total_length)

    @property
    def uncovered_length(self) -> float:
        """Length of A farther than the tolerance from B."""
        return max(0.0, self.total_length - self.covered_length)


@dataclass(frozen=True)
class Agreement:
    """Both directions for one line kind: A in B and B in A."""

    kind: LineKind | None
    tolerance: float
    a_in_b: Coverage
    b_in_a: Coverage


def _arc_steps(radius: float, sweep_rad: float, max_step: float, sagitta: float) -> int:
    """Pieces for a circular sweep with chords no longer than ``max_step`` and the sagitta."""
    by_length = radius * sweep_rad / max_step
    by_sagitta = 0.0
    if radius > sagitta:
        by_sagitta = sweep_rad / (2.0 * math.acos(1.0 - sagitta / radius))
    return max(1, math.ceil(max(by_length, by_sagitta)))


def sample_curve(curve: Curve, max_step: float, sagitta: float | None = None) -> np.ndarray:
    """Points (n x 2) along ``curve``, at most ``max_step`` apart, ends included.

    Points lie on the true curve; with ``sagitta`` the chords between them also stay that
    close to it (curved pieces only: lines and polylines are exact).
    """
    if max_step <= 0.0:
        raise ValueError(f"max_step must be positive, got {max_step!r}")
    sag = math.inf if sagitta is None else sagitta
    if isinstance(curve, Line):
        n = max(1, math.ceil(curve.length() / max_step))
        t = np.linspace(0.0, 1.0, n + 1)[:, None]
        return (1.0 - t) * np.asarray(curve.start, float) + t * np.asarray(curve.end, float)
    if isinstance(curve, Polyline):
        pts = np.asarray(curve.points, dtype=float)
        lengths = np.hypot(*(pts[1:] - pts[:-1]).T)
        pieces = np.maximum(1, np.ceil(lengths / max_step)).astype(int)
        seg = np.repeat(np.arange(len(lengths)), pieces)
        local = np.arange(pieces.sum()) - np.repeat(np.cumsum(pieces) - pieces, pieces)
        t = (local / pieces[seg])[:, None]
        out = pts[seg] + t * (pts[seg + 1] - pts[seg])
        return np.vstack([out, pts[-1:]])
    if isinstance(curve, Arc):
        sweep = math.radians(curve.sweep_deg)
        n = _arc_steps(curve.radius, sweep, max_step, sag)
        a = math.radians(curve.start_deg) + np.linspace(0.0, sweep, n + 1)
        return np.column_stack([curve.centre[0] + curve.radius * np.cos(a),
                                curve.centre[1] + curve.radius * np.sin(a)])
    if isinstance(curve, Ellipse):
        sweep = math.radians(curve.sweep_deg)
        # Per parametric step dt the speed is at most a and the chord's sagitta at most
        # a dt^2 / 8, both as on the circle of the major radius.
        n = _arc_steps(curve.major_radius, sweep, max_step, sag)
        t = math.radians(curve.start_deg) + np.linspace(0.0, sweep, n + 1)
        phi = math.radians(curve.rotation_deg)
        x = curve.major_radius * np.cos(t)
        y = curve.minor_radius * np.sin(t)
        return np.column_stack([curve.centre[0] + x * math.cos(phi) - y * math.sin(phi),
                                curve.centre[1] + x * math.sin(phi) + y * math.cos(phi)])
    raise TypeError(f"cannot sample a {type(curve).__name__}")


@dataclass(frozen=True)
class CurveSamples:
    points: np.ndarray   # (n, 2)
    weights: np.ndarray  # (n,) length each sample stands for
    curve: np.ndarray    # (n,) index of its curve
    closed: np.ndarray   # (curves,) whether the curve's ends meet


def sample_curves(curves: list[Curve], spacing: float) -> CurveSamples:
    points, weights, owner, closed = [], [], [], []
    for index, curve in enumerate(curves):
        pts = sample_curve(curve, spacing)
        steps = np.hypot(*(pts[1:] - pts[:-1]).T)
        w = np.zeros(len(pts))
        w[:-1] += steps / 2.0
        w[1:] += steps / 2.0
        points.append(pts)
        weights.append(w)
        owner.append(np.full(len(pts), index))
        closed.append(bool(np.hypot(*(pts[-1] - pts[0])) <= spacing * 1e-6))
    if not points:
        return CurveSamples(np.zeros((0, 2)), np.zeros(0), np.zeros(0, int), np.zeros(0, bool))
    return CurveSamples(np.vstack(points), np.concatenate(weights), np.concatenate(owner),
                    np.asarray(closed))


def curve_chords(curves: list[Curve], max_length: float,
                 sagitta: float) -> tuple[np.ndarray, ...]:
    """Starts and ends (m x 2 each) of short chords following ``curves``."""
    starts, ends = [], []
    for curve in curves:
        pts = sample_curve(curve, max_length, sagitta)
        starts.append(pts[:-1])
        ends.append(pts[1:])
    if not starts:
        return np.zeros((0, 2)), np.zeros((0, 2))
    return np.vstack(starts), np.vstack(ends)


class SegmentGrid:
    """Chords hashed by their midpoints into square cells of side ``cell``.

    A point within ``tolerance`` of a chord no longer than ``max_length`` lies within
    ``tolerance + max_length / 2`` of its midpoint; with cells that wide, its own cell and
    the eight around it hold every candidate.
    """

    def __init__(self, starts: np.ndarray, ends: np.ndarray, cell: float) -> None:
        self.starts, self.ends, self.cell = starts, ends, cell
        mids = (starts + ends) / 2.0
        self.origin = mids.min(axis=0) - cell if len(mids) else np.zeros(2)
        cells = np.floor((mids - self.origin) / cell).astype(np.int64)
        self.stride = int(cells[:, 1].max()) + 3 if len(cells) else 1
        keys = cells[:, 0] * self.stride + cells[:, 1]
        self.order = np.argsort(keys, kind="stable")
        self.keys = keys[self.order]

    def candidates(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(point index, chord index) pairs for chords in the 3 x 3 cells around each point."""
        cells = np.floor((points - self.origin) / self.cell).astype(np.int64)
        point_parts, chord_parts = [], []
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                cx, cy = cells[:, 0] + dx, cells[:, 1] + dy
                inside = (cx >= 0) & (cy >= 0) & (cy < self.stride)
                keys = np.where(inside, cx * self.stride + cy, -1)
                lo = np.searchsorted(self.keys, keys, side="left")
                hi = np.searchsorted(self.keys, keys, side="right")
                point_idx, slot = expand_ranges(lo, np.where(inside, hi - lo, 0))
                if len(slot) == 0:
                    continue
                point_parts.append(point_idx)
                chord_parts.append(self.order[slot])
        if not point_parts:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        return np.concatenate(point_parts), np.concatenate(chord_parts)


def curve_grid(curves: list[Curve], tolerance: float) -> SegmentGrid | None:
    """``curves`` as short chords (well inside ``tolerance`` of the true curves) in a grid
    for queries within ``tolerance``; None when there are no curves."""
    starts, ends = curve_chords(curves, CHORD_LENGTH_FRACTION * tolerance,
                                SAGITTA_FRACTION * tolerance)
    if not len(starts):
        return None
    longest = float(np.hypot(*(ends - starts).T).max())
    return SegmentGrid(starts, ends, tolerance + longest / 2.0)


def points_covered(points: np.ndarray, index: SegmentGrid | None, tolerance: float) -> np.ndarray:
    """Whether each point lies within ``tolerance`` of some chord."""
    covered = np.zeros(len(points), dtype=bool)
    if index is None:
        return covered
    for begin in range(0, len(points), _BATCH):
        chunk = points[begin:begin + _BATCH]
        pi, ci = index.candidates(chunk)
        if len(pi):
            d = point_segment_distance(chunk[pi], index.starts[ci], index.ends[ci])
            covered[pi[d <= tolerance] + begin] = True
    return covered


def _nearest_distances(points: np.ndarray, index: SegmentGrid | None) -> np.ndarray:
    """Distance from each point to the nearest chord among its candidates (inf if none)."""
    nearest = np.full(len(points), np.inf)
    if index is None or not len(points):
        return nearest
    pi, ci = index.candidates(points)
    if len(pi):
        np.minimum.at(nearest, pi, point_segment_distance(points[pi], index.starts[ci],
                                                         index.ends[ci]))
    return nearest


def true_runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) index ranges where ``flags`` is True."""
    padded = np.concatenate([[False], flags, [False]])
    change = np.flatnonzero(padded[1:] != padded[:-1])
    return list(zip(change[0::2].tolist(), change[1::2].tolist()))


def _disagreements(curves: list[Curve], samples: CurveSamples, uncovered: np.ndarray,
                   index: SegmentGrid | None, worst: int) -> tuple[Disagreement, ...]:
    distance = np.full(len(uncovered), np.inf)
    distance[uncovered] = _nearest_distances(samples.points[uncovered], index)
    found = []
    for index in np.unique(samples.curve[uncovered]).tolist():
        rows = np.flatnonzero(samples.curve == index)
        runs = [(rows[a:b]) for a, b in true_runs(uncovered[rows])]
        if samples.closed[index] and len(runs) > 1 and runs[0][0] == rows[0] \
                and runs[-1][-1] == rows[-1]:
            runs = [np.concatenate([runs[-1], runs[0]])] + runs[1:-1]
        for run in runs:
            curve = curves[index]
            found.append(Disagreement(
                length=float(samples.weights[run].sum()),
                start=tuple(map(float, samples.points[run[0]])),
                end=tuple(map(float, samples.points[run[-1]])),
                middle=tuple(map(float, samples.points[run[len(run) // 2]])),
                source=curve.source, kind=curve.kind,
                gap=float(distance[run].max()),
                path=tuple(map(tuple, samples.points[
                    run[np.linspace(0, len(run) - 1, min(len(run), _PATH_POINTS)).astype(int)]
                ].tolist())),
            ))
    found.sort(key=lambda d: -d.length)
    return tuple(found[:worst])


def coverage(a: list[Curve] | tuple[Curve, ...], b: list[Curve] | tuple[Curve, ...],
             tolerance: float = DEFAULT_TOLERANCE, worst: int = DEFAULT_WORST,
             spacing: float | None = None) -> Coverage:
    """How much of ``a``'s length lies within ``tolerance`` of ``b`` (exact chord distance).

    ``spacing`` (default half the tolerance) is the largest gap between samples of ``a``;
    a run's length is exact to about one spacing at each end.
    """
    if tolerance <= 0.0:
        raise ValueError(f"tolerance must be positive, got {tolerance!r}")
    a, b = list(a), list(b)
    spacing = spacing or SPACING_FRACTION * tolerance
    samples = sample_curves(a, spacing)
    total = float(samples.weights.sum())
    index = curve_grid(b, tolerance)
    covered = points_covered(samples.points, index, tolerance)
    return Coverage(
        total_length=total,
        covered_length=float(samples.weights[covered].sum()),
        disagreements=_disagreements(a, samples, ~covered, index, worst),
    )


def agreement(a: list[Curve] | tuple[Curve, ...], b: list[Curve] | tuple[Curve, ...],
              kind: LineKind | None = None, tolerance: float = DEFAULT_TOLERANCE,
              worst: int = DEFAULT_WORST) -> Agreement:
    """A in B and B in A for the curves of one ``kind`` (all curves when None).

    >>> from algorithms.drawing.primitives import Line, LineKind
    >>> ours = [Line((0, 0), (10, 0), LineKind.VISIBLE)]
    >>> theirs = [Line((0, 0.01), (5, 0.01), LineKind.VISIBLE)]
    >>> result = agreement(ours, theirs, LineKind.VISIBLE)
    >>> round(result.a_in_b.share, 2), round(result.b_in_a.share, 2)
    (0.5, 1.0)
    """
    if kind is not None:
        a = [c for c in a if c.kind is kind]
        b = [c for c in b if c.kind is kind]
    return Agreement(kind, tolerance, coverage(a, b, tolerance, worst),
                     coverage(b, a, tolerance, worst))
