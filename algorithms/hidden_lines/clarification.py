"""Algorithm F: clarify the hidden-line core's output for a working drawing (thesis 8.3).

The hidden-surface algorithm's output "is not always well-suited for inclusion in a working
drawing" (8.2, 8.3). This module post-processes one view of it, in this order:

1. Seams and smooth edges (3.4.2): an edge with no slope discontinuity across it (the seam
   of a full cylinder, the line between two halves of one cylinder) is never drawn.
2. Tangent (C1) edges between different surfaces (a fillet meeting a plane) are omitted or
   drawn continuous thin, by option (:class:`ClarifyOptions`).
3. Conventional screw threads (8.3.4, ISO 6410-1) on cylinder faces flagged threaded.
4. Superposed edges (8.3.1): curves that coincide within a tolerance of the drawing's
   resolution are merged; where they overlap the nearer one is kept (the thesis eliminates
   "the Edge with the greater relative distance").

Line weights (8.3.2) are a per-sheet choice, :func:`choose_line_weights`; the thesis's
parallel pen strokes become the stroke width of the SVG writer.

Every step returns what it decided as :class:`Decision` records with counts and the ids of
the curves concerned, so the report and the tests read the same record (STYLE.md).
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from enum import Enum

import numpy as np

from ..drawing.primitives import (
    Arc,
    Curve,
    Ellipse,
    Line,
    LineKind,
    LineWeights,
    Polyline,
)
from ..drawing.views import ViewSpec
from ..geometry import box_pairs, coaxial, expand_ranges, point_segment_distance, same_surface
from ..model.brep import BRepModel, CurveKind, Face, SurfaceKind
from ..standards import SHEET_SIZES, ThreadSpec, parse_thread
from .core import edge_classes

__all__ = [
    "Decision", "ClarifyOptions", "ClarifiedView", "Continuity", "WeightChoice",
    "ThreadDrawing", "clarify", "superposition_tolerance", "merge_superposed", "remove_covered",
    "edge_continuity", "choose_line_weights", "thread_curves",
    "SHEET_TOLERANCE_MM", "ROOT_ARC_START_DEG", "ROOT_ARC_END_DEG", "MIN_THREAD_GAP_MM",
]

#: Curves closer than this on the sheet are one line to the eye: 0.1 mm is a fifth of a
#: 0.5 mm visible line and below the 0.13 mm thinnest ISO 128 line (thesis 8.3.1: the
#: plotter's resolution).
SHEET_TOLERANCE_MM = 0.1
#: ISO 6410-1: the root in the end view is about three quarters of a circle, preferably
#: open in the upper right quadrant (view coordinates, counter-clockwise from +x). The ends
#: run 10 degrees past the centre lines into that quadrant, so that neither ends on a
#: centre line (where it would read as part of its dash): 290 degrees, open from 10 to 80.
ROOT_ARC_START_DEG = 80.0
ROOT_ARC_END_DEG = 10.0
#: ISO 6410-1: crest and root lines at least twice the thick line width or 0.7 mm apart on
#: the sheet, whichever is larger.
MIN_THREAD_GAP_MM = 0.7
#: A sampled curve loses a run near a better curve only if the run is at least this many
#: tolerances long: a crossing steeper than about 10 degrees (2 / sin 10 deg) never cuts.
_MIN_COVERED_RUN = 2.0 / math.sin(math.radians(10.0))

# Nearer first (thesis 8.3.1): visible outlines, then visible tangent lines, then hidden.
_RANK = {LineKind.VISIBLE: 0, LineKind.THIN: 1, LineKind.HIDDEN: 2}


@dataclass(frozen=True)
class Decision:
    """One thing Algorithm F decided: the rule (thesis section), the action, how many curves,
    their source ids, a plain sentence, and the evidence (tolerances, diameters)."""

    rule: str
    action: str
    count: int
    sources: tuple[str, ...]
    reason: str
    evidence: Mapping[str, object] = field(default_factory=dict)


class Continuity(Enum):
    """How the two sides of an edge meet (thesis 3.4.2: seams have no slope discontinuity)."""

    SHARP = "sharp"      # a real crease: drawn
    TANGENT = "tangent"  # C1 between different surfaces (fillet to plane): by option
    SEAM = "seam"        # one surface on both sides (seam, split cylinder): never drawn


@dataclass(frozen=True)
class ClarifyOptions:
    """What the user chooses for Algorithm F (thesis 11.5.1).

    ``tangent_edges`` "omit" (default, as TechDraw) or "thin" (continuous thin, ISO 128-20
    type 01.1); ``sheet_tolerance`` the superposition tolerance in sheet mm;
    ``threads`` maps a cylinder face id to its designation, e.g. ``{"Face3": "M6x1"}``;
    ``weights`` the drawing's line group, which sets the least crest-to-root gap.
    """

    tangent_edges: str = "omit"
    sheet_tolerance: float = SHEET_TOLERANCE_MM
    threads: Mapping[str, str] = field(default_factory=dict)
    weights: LineWeights = field(default_factory=LineWeights)

    def __post_init__(self) -> None:
        if self.tangent_edges not in ("omit", "thin"):
            raise ValueError(f"tangent_edges {self.tangent_edges!r} is unknown: use 'omit' "
                             "or 'thin'")
        if not self.sheet_tolerance > 0.0:
            raise ValueError(f"sheet_tolerance must be positive, got {self.sheet_tolerance!r}")
        for face_id, designation in self.threads.items():
            try:
                parse_thread(designation)
            except ValueError as error:
                raise ValueError(f"thread on {face_id}: {error}") from None


@dataclass(frozen=True)
class ClarifiedView:
    """Algorithm F's result for one view: the curves to draw, what was decided, and the
    superposition tolerance used (view mm)."""

    curves: tuple[Curve, ...]
    decisions: tuple[Decision, ...]
    tolerance: float

    def counts(self) -> dict[str, int]:
        """Curves concerned per action, e.g. ``{"dropped_under_nearer": 3}``."""
        totals: dict[str, int] = {}
        for decision in self.decisions:
            totals[decision.action] = totals.get(decision.action, 0) + decision.count
        return totals


def superposition_tolerance(scale: float, sheet_tolerance: float = SHEET_TOLERANCE_MM,
                            model_tolerance: float = 0.0) -> float:
    """The 8.3.1 tolerance in view (model) mm: ``sheet_tolerance`` on the sheet over the
    scale, never below the kernel's own tolerance. At 1:1 0.1 mm; at 2:1 0.05; at 1:5 0.5."""
    if not scale > 0.0:
        raise ValueError(f"a scale must be positive, got {scale!r}")
    return max(sheet_tolerance / scale, model_tolerance)


def clarify(curves: Sequence[Curve], model: BRepModel, spec: ViewSpec, scale: float,
            options: ClarifyOptions = ClarifyOptions(),
            tangent_curves: Sequence[Curve] = ()) -> ClarifiedView:
    """Algorithm F (thesis 8.3) on one view's curves from the hidden-line core.

    ``curves`` are in view coordinates with ``source`` "EdgeN" or "FaceN"; edges the model
    shows to be seams are dropped and tangent edges omitted or thinned (those in
    ``tangent_curves``, as the core may flag them, count as tangent whatever the model
    says); threads in ``options.threads`` are drawn by ISO 6410; last, superposed curves are
    merged within :func:`superposition_tolerance`. Kinds other than visible, hidden and
    thin (centre lines, hatching) pass through untouched.
    """
    tolerance = superposition_tolerance(scale, options.sheet_tolerance, model.tolerance)
    decisions: list[Decision] = []
    continuity = edge_continuity(model)
    kept = _apply_continuity(list(curves), list(tangent_curves), continuity,
                             options.tangent_edges, decisions)
    for face_id, designation in options.threads.items():
        min_gap = max(MIN_THREAD_GAP_MM, 2.0 * options.weights.thick) / scale
        drawn = thread_curves(kept, model, spec, face_id, parse_thread(designation), tolerance,
                              min_gap)
        decisions.append(drawn.decision)
        if drawn.added:
            kept = [c for c in kept if c.source not in drawn.replaced] + list(drawn.added)
    merged, merge_decisions = merge_superposed(kept, tolerance, scale)
    decisions += merge_decisions
    return ClarifiedView(tuple(merged), tuple(decisions), tolerance)


# ---------------------------------------------------------------------------------------
# Seams and tangent edges (3.4.2)


def edge_continuity(model: BRepModel) -> dict[str, Continuity]:
    """Classify every edge as sharp, tangent or seam (thesis 3.4.2).

    The hidden-line core's :func:`~.hidden_lines.edge_classes` finds seams (an edge used
    twice by one face) and smooth edges (outward normals agreeing along the edge); a smooth
    edge between two faces on one surface (the halves of a split cylinder) is a seam here
    too, and every other smooth edge is tangent. Degenerate edges are left out.
    """
    result: dict[str, Continuity] = {}
    for edge_id, cls in edge_classes(model).items():
        if cls == "seam":
            result[edge_id] = Continuity.SEAM
        elif cls == "smooth":
            faces = [model.face(f) for f in model.faces_of_edge(edge_id)]
            same = len(faces) == 2 and same_surface(faces[0].surface, faces[1].surface,
                                                     model.tolerances)
            result[edge_id] = Continuity.SEAM if same else Continuity.TANGENT
        elif cls == "sharp":
            result[edge_id] = Continuity.SHARP
    return result


def _apply_continuity(curves: list[Curve], tangent_curves: list[Curve],
                      continuity: Mapping[str, Continuity], tangent_edges: str,
                      decisions: list[Decision]) -> list[Curve]:
    """Drop seams; omit or thin tangent edges (hidden tangent spans are always omitted)."""
    seams: list[str] = []
    omitted: list[str] = []
    thinned: list[str] = []
    kept: list[Curve] = []
    flagged = [(c, True) for c in tangent_curves]
    for curve, is_tangent in [(c, False) for c in curves] + flagged:
        state = continuity.get(curve.source or "")
        if state is Continuity.SEAM:
            seams.append(curve.source or "")
            continue
        if (is_tangent or state is Continuity.TANGENT) and curve.kind in _RANK:
            if tangent_edges == "thin" and curve.kind is not LineKind.HIDDEN:
                kept.append(replace(curve, kind=LineKind.THIN))
                thinned.append(curve.source or "")
            else:
                omitted.append(curve.source or "")
            continue
        kept.append(curve)
    if seams:
        decisions.append(Decision(
            "3.4.2", "seam_dropped", len(seams), tuple(seams),
            f"{_curves(len(seams))} lay on seams or between faces of one surface, where "
            f"there is no slope discontinuity, and {_were(len(seams))} not drawn"))
    if omitted:
        decisions.append(Decision(
            "8.3", "tangent_omitted", len(omitted), tuple(omitted),
            f"{_curves(len(omitted))} of tangent edges {_were(len(omitted))} left out"
            + (" (hidden tangent edges are never drawn)" if tangent_edges == "thin" else ""),
            {"tangent_edges": tangent_edges}))
    if thinned:
        decisions.append(Decision(
            "8.3", "tangent_thin", len(thinned), tuple(thinned),
            f"{_curves(len(thinned))} of tangent edges {_were(len(thinned))} drawn continuous thin "
            "(ISO 128-20 01.1)", {"tangent_edges": tangent_edges}))
    return kept


# ---------------------------------------------------------------------------------------
# Superposed edges (8.3.1)


def _neighbour_pairs(cells: np.ndarray, owners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Owner pairs (i < j) whose integer cells (m x k) differ by at most one per coordinate."""
    if len(cells) < 2:
        return np.zeros(0, int), np.zeros(0, int)
    low = cells.min(axis=0) - 1
    span = cells.max(axis=0) - low + 2
    strides = np.cumprod(np.r_[1, span[:-1]]).astype(np.int64)
    keys = (cells - low) @ strides
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    firsts, seconds = [], []
    for offset in itertools.product((-1, 0, 1), repeat=cells.shape[1]):
        query = (cells + np.asarray(offset) - low) @ strides
        lo = np.searchsorted(sorted_keys, query, "left")
        rows, slots = expand_ranges(lo, np.searchsorted(sorted_keys, query, "right") - lo)
        if not len(rows):
            continue
        firsts.append(owners[rows])
        seconds.append(owners[order[slots]])
    i, j = np.concatenate(firsts), np.concatenate(seconds)
    keep = i < j
    pairs = np.unique(np.c_[i[keep], j[keep]], axis=0)
    return pairs[:, 0], pairs[:, 1]


def _components(n: int, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Connected-component label (the smallest member index) of each of n nodes."""
    label = np.arange(n)
    if not len(i):
        return label
    while True:
        low = np.minimum(label[i], label[j])
        new = label.copy()
        np.minimum.at(new, i, low)
        np.minimum.at(new, j, low)
        new = new[new]
        if np.array_equal(new, label):
            return label
        label = new


def _groups(labels: np.ndarray) -> list[np.ndarray]:
    """Indices sharing a label, for labels held by two or more nodes."""
    order = np.argsort(labels, kind="stable")
    bounds = np.flatnonzero(np.diff(labels[order])) + 1
    return [g for g in np.split(order, bounds) if len(g) > 1]


def _line_groups(lines: list[Line], tolerance: float) -> list[np.ndarray]:
    """Groups of lines on one supporting line within ``tolerance`` that overlap.

    Lines are bucketed by direction angle (cells of tolerance / extent, so two lines in one
    cell part by at most the tolerance across the view) and by offset from the view centre
    (cells of the tolerance), then each candidate pair is checked exactly: both ends of the
    shorter lie within the tolerance of the longer's supporting line, and they overlap.
    """
    p0 = np.array([ln.start for ln in lines], float)
    p1 = np.array([ln.end for ln in lines], float)
    d = p1 - p0
    length = np.linalg.norm(d, axis=1)
    usable = np.flatnonzero(length > tolerance * 1e-6)
    if len(usable) < 2:
        return []
    centre = (np.vstack([p0, p1]).min(axis=0) + np.vstack([p0, p1]).max(axis=0)) / 2
    extent = max(float(np.ptp(np.vstack([p0, p1]), axis=0).max()), tolerance)
    theta = np.mod(np.arctan2(d[usable, 1], d[usable, 0]), math.pi)
    normal = np.c_[-np.sin(theta), np.cos(theta)]
    offset = np.sum(normal * (p0[usable] - centre), axis=1)
    step = tolerance / extent
    # Lines near theta = pi also go in as their twins near theta = 0 (offset negated).
    wrap = theta > math.pi - 2 * step
    cells = np.c_[np.floor(np.r_[theta, theta[wrap] - math.pi] / step),
                  np.floor(np.r_[offset, -offset[wrap]] / tolerance)].astype(np.int64)
    i, j = _neighbour_pairs(cells, np.r_[usable, usable[wrap]])
    if not len(i):
        return []
    longer = np.where(length[i] >= length[j], i, j)
    shorter = np.where(length[i] >= length[j], j, i)
    u = d[longer] / length[longer][:, None]
    n = np.c_[-u[:, 1], u[:, 0]]
    a0, a1 = p0[shorter] - p0[longer], p1[shorter] - p0[longer]
    near = (np.abs(np.sum(a0 * n, axis=1)) <= tolerance) \
        & (np.abs(np.sum(a1 * n, axis=1)) <= tolerance)
    s0, s1 = np.sum(a0 * u, axis=1), np.sum(a1 * u, axis=1)
    overlap = (np.maximum(s0, s1) >= -tolerance) & (np.minimum(s0, s1) <= length[longer]
                                                    + tolerance)
    keep = near & overlap
    return _groups(_components(len(lines), i[keep], j[keep]))


def _arc_groups(arcs: list[Arc], tolerance: float) -> list[np.ndarray]:
    """Groups of arcs on one circle: centres and radii within ``tolerance``."""
    if len(arcs) < 2:
        return []
    params = np.array([(a.centre[0], a.centre[1], a.radius) for a in arcs], float)
    cells = np.floor(params / tolerance).astype(np.int64)
    i, j = _neighbour_pairs(cells, np.arange(len(arcs)))
    if not len(i):
        return []
    keep = (np.linalg.norm(params[i, :2] - params[j, :2], axis=1) <= tolerance) \
        & (np.abs(params[i, 2] - params[j, 2]) <= tolerance)
    return _groups(_components(len(arcs), i[keep], j[keep]))


def _winners(covered: np.ndarray, priority: np.ndarray) -> np.ndarray:
    """Per elementary segment, the member covering it with the best priority (-1: none)."""
    big = np.where(covered, priority[:, None], np.iinfo(np.int64).max)
    best = np.argmin(big, axis=0)
    return np.where(covered.any(axis=0), best, -1)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last + 1) of each run of True in a 1-D mask."""
    padded = np.r_[False, mask, False].astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return list(zip(edges[::2], edges[1::2]))


@dataclass
class _Outcome:
    """What happened to one input curve in the merge."""

    pieces: list[Curve]
    intact: bool = True
    lost_to_nearer: bool = False
    lost_to_same: bool = False


def _record_losses(outcome: _Outcome, rank: int, winner_ranks: np.ndarray) -> None:
    outcome.lost_to_nearer |= bool(np.any(winner_ranks < rank))
    outcome.lost_to_same |= bool(np.any(winner_ranks >= rank))


def _losers(covered: np.ndarray, group: list[int], priority: np.ndarray, ranks: np.ndarray,
            outcomes: list[_Outcome]):
    """For curves sharing a supporting line or circle, cut into the intervals ``covered``
    (members x intervals): each member that loses some interval to a better one, as
    (member, its outcome marked not intact, the intervals it keeps)."""
    winners = _winners(covered, priority[group])
    for m, k in enumerate(group):
        mine = covered[m]
        won = mine & (winners == m)
        if np.array_equal(won, mine):
            continue
        outcome = outcomes[k]
        outcome.intact = False
        _record_losses(outcome, ranks[k], ranks[group[winners[mine & ~won]]])
        yield m, outcome, won


def _merge_lines(lines: list[Line], priority: np.ndarray, ranks: np.ndarray,
                 tolerance: float) -> list[_Outcome]:
    """Interval arithmetic along each shared supporting line (exact for lines on lines)."""
    outcomes = [_Outcome([ln]) for ln in lines]
    for group in _line_groups(lines, tolerance):
        members = [lines[k] for k in group]
        ref = max(members, key=Line.length)
        origin = np.asarray(ref.start, float)
        u = (np.asarray(ref.end, float) - origin) / ref.length()
        ta = np.array([np.dot(np.asarray(m.start) - origin, u) for m in members])
        tb = np.array([np.dot(np.asarray(m.end) - origin, u) for m in members])
        lo, hi = np.minimum(ta, tb), np.maximum(ta, tb)
        breaks = np.unique(np.r_[lo, hi])
        mids = (breaks[:-1] + breaks[1:]) / 2
        covered = (lo[:, None] <= mids) & (mids <= hi[:, None])
        for m, outcome, won in _losers(covered, group, priority, ranks, outcomes):
            member = members[m]
            outcome.pieces = []
            span = tb[m] - ta[m]
            for first, last in _runs(won):
                t0, t1 = breaks[first], breaks[last]
                if t1 - t0 < tolerance:
                    continue
                s = sorted(((t0 - ta[m]) / span, (t1 - ta[m]) / span))
                start, end = np.asarray(member.start), np.asarray(member.end)
                outcome.pieces.append(replace(
                    member, start=tuple(map(float, start + s[0] * (end - start))),
                    end=tuple(map(float, start + s[1] * (end - start)))))
    return outcomes


def _merge_arcs(arcs: list[Arc], priority: np.ndarray, ranks: np.ndarray,
                tolerance: float) -> list[_Outcome]:
    """Angular interval arithmetic on each shared circle (exact for arcs on arcs)."""
    outcomes = [_Outcome([a]) for a in arcs]
    for group in _arc_groups(arcs, tolerance):
        members = [arcs[k] for k in group]
        start = np.array([m.start_deg % 360.0 for m in members])
        sweep = np.array([m.sweep_deg for m in members])
        full = sweep >= 360.0
        breaks = np.unique(np.r_[0.0, start, (start + sweep) % 360.0, 360.0])
        mids = (breaks[:-1] + breaks[1:]) / 2
        covered = full[:, None] | (np.mod(mids - start[:, None], 360.0) < sweep[:, None])
        for m, outcome, won in _losers(covered, group, priority, ranks, outcomes):
            member = members[m]
            runs = _runs(won)
            if len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == len(won):
                first = runs.pop(0)  # join the run through 360 degrees with the one from 0
                runs[-1] = (runs[-1][0], runs[-1][1] + first[1])
            outcome.pieces = []
            for first, last in runs:
                a0 = breaks[first]
                a1 = breaks[last] if last <= len(won) else 360.0 + breaks[last - len(won)]
                if math.radians(a1 - a0) * member.radius < tolerance:
                    continue
                outcome.pieces.append(replace(member, start_deg=float(a0),
                                              end_deg=float(a1 % 360.0)))
    return outcomes


def _sample(curve: Curve, spacing: float, limit: int = 4096) -> tuple[np.ndarray, np.ndarray]:
    """Points along a curve at about ``spacing`` and their parameter (degrees, arclength)."""
    if isinstance(curve, Line):
        count = int(min(limit, max(2, math.ceil(curve.length() / spacing) + 1)))
        s = np.linspace(0.0, 1.0, count)
        p0, p1 = np.asarray(curve.start, float), np.asarray(curve.end, float)
        return p0 + s[:, None] * (p1 - p0), s * curve.length()
    if isinstance(curve, (Arc, Ellipse)):
        a = curve.radius if isinstance(curve, Arc) else curve.major_radius
        b = curve.radius if isinstance(curve, Arc) else curve.minor_radius
        phi = 0.0 if isinstance(curve, Arc) else math.radians(curve.rotation_deg)
        sweep = curve.sweep_deg
        count = int(min(limit, max(16, math.ceil(a * math.radians(sweep) / spacing) + 1)))
        t = curve.start_deg + np.linspace(0.0, sweep, count)
        tr = np.radians(t)
        x, y = a * np.cos(tr), b * np.sin(tr)
        c = np.asarray(curve.centre, float)
        points = c + np.c_[x * math.cos(phi) - y * math.sin(phi),
                           x * math.sin(phi) + y * math.cos(phi)]
        return points, t
    vertices = np.asarray(curve.points, float)
    arclength = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(vertices, axis=0), axis=1))]
    count = int(min(limit, max(2, math.ceil(arclength[-1] / spacing) + 1)))
    s = np.linspace(0.0, arclength[-1], count)
    return np.c_[np.interp(s, arclength, vertices[:, 0]),
                 np.interp(s, arclength, vertices[:, 1])], s


def _distance_to_polyline(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Distance from each point (m x 2) to a polyline (k x 2), in chunks."""
    a, b = vertices[:-1], vertices[1:]
    ab = b - a
    denominator = np.maximum(np.sum(ab * ab, axis=1), 1e-300)
    result = np.empty(len(points))
    chunk = max(1, 2_000_000 // max(len(a), 1))
    for first in range(0, len(points), chunk):
        p = points[first:first + chunk, None, :]
        t = np.clip(np.sum((p - a) * ab, axis=2) / denominator, 0.0, 1.0)
        gap = p - (a + t[..., None] * ab)
        result[first:first + chunk] = np.sqrt(np.min(np.sum(gap * gap, axis=2), axis=1))
    return result


def _distance_to(points: np.ndarray, curve: Curve, tolerance: float) -> np.ndarray:
    """Distance from each point to an arc (exact) or an ellipse (to within a twentieth of
    the tolerance); lines and polylines are met through :func:`_cover_by_segments`."""
    if isinstance(curve, Arc):
        v = points - np.asarray(curve.centre, float)
        on_sweep = curve.is_full | (np.mod(np.degrees(np.arctan2(v[:, 1], v[:, 0]))
                                           - curve.start_deg, 360.0) <= curve.sweep_deg)
        radial = np.abs(np.linalg.norm(v, axis=1) - curve.radius)
        ends = np.array([curve.point_at(curve.start_deg), curve.point_at(curve.end_deg)])
        to_ends = np.min(np.linalg.norm(points[:, None, :] - ends, axis=2), axis=1)
        return np.where(on_sweep, radial, to_ends)
    # Ellipse: chords whose sagitta a dt^2 / 8 (at the sharpest end) stays below tol / 20.
    step = math.sqrt(0.4 * tolerance / curve.major_radius)
    spacing = curve.minor_radius * step
    return _distance_to_polyline(points, _sample(curve, spacing, 8192)[0])


def _merge_sampled(curves: list[Curve], indices: list[int], priority: np.ndarray,
                   ranks: np.ndarray, tolerance: float) -> dict[int, _Outcome]:
    """Ellipses and polylines: drop the runs of samples lying on a better curve of any type."""
    boxes = np.array([c.bounds() for c in curves], float)
    outcomes = {}
    for k in indices:
        outcomes[k] = _Outcome([curves[k]])
        _trim_sampled(outcomes[k], curves[k], _better_near(k, boxes, priority, tolerance),
                      curves, boxes, ranks, int(ranks[k]), tolerance)
    return outcomes


def remove_covered(curves: Sequence[Curve], covers: Sequence[Curve], tolerance: float,
                   same_kind: bool = True) -> list[Curve]:
    """``curves`` with the parts lying within ``tolerance`` of a curve of ``covers`` (of
    the same kind, unless ``same_kind`` is false) cut away, by sampling as the merge of
    8.3.1 does (a crossing is not a cover). Used to leave tangent edges out of a
    comparison."""
    pool = list(covers) + list(curves)
    if not covers or not curves:
        return list(curves)
    boxes = np.array([c.bounds() for c in pool], float)
    ranks = np.zeros(len(pool), dtype=np.int64)
    kinds = np.array([c.kind.value for c in covers])
    result: list[Curve] = []
    for k in range(len(covers), len(pool)):
        curve = pool[k]
        low, high = boxes[k, :2] - tolerance, boxes[k, 2:] + tolerance
        near = np.all(boxes[:len(covers), :2] <= high, axis=1) \
            & np.all(boxes[:len(covers), 2:] >= low, axis=1) \
            & ((kinds == curve.kind.value) | (not same_kind))
        outcome = _Outcome([curve])
        _trim_sampled(outcome, curve, np.flatnonzero(near).tolist(), pool, boxes, ranks, 0,
                      tolerance)
        result += outcome.pieces
    return result


def _merge_across_types(curves: list[Curve], outcomes: dict[int, _Outcome],
                        priority: np.ndarray, ranks: np.ndarray, tolerance: float) -> None:
    """Lines and arcs left by the exact merges, trimmed by sampling where they lie on a
    better curve of another type (a hidden line under a visible polyline or ellipse)."""
    boxes = np.array([c.bounds() for c in curves], float)
    for k, curve in enumerate(curves):
        if not isinstance(curve, (Line, Arc)) or not outcomes[k].pieces:
            continue
        better = [o for o in _better_near(k, boxes, priority, tolerance)
                  if type(curves[o]) is not type(curve)]
        if not better:
            continue
        pieces = []
        for piece in outcomes[k].pieces:
            trimmed = _Outcome([piece])
            _trim_sampled(trimmed, piece, better, curves, boxes, ranks, int(ranks[k]), tolerance)
            pieces += trimmed.pieces
            if not trimmed.intact:
                outcomes[k].intact = False
            outcomes[k].lost_to_nearer |= trimmed.lost_to_nearer
            outcomes[k].lost_to_same |= trimmed.lost_to_same
        outcomes[k].pieces = pieces


def _better_near(k: int, boxes: np.ndarray, priority: np.ndarray, tolerance: float) -> list[int]:
    low, high = boxes[k, :2] - tolerance, boxes[k, 2:] + tolerance
    near = np.all(boxes[:, :2] <= high, axis=1) & np.all(boxes[:, 2:] >= low, axis=1)
    return np.flatnonzero(near & (priority < priority[k])).tolist()


def _trim_sampled(outcome: _Outcome, curve: Curve, better: list[int], curves: list[Curve],
                  boxes: np.ndarray, ranks: np.ndarray, rank: int, tolerance: float) -> None:
    """Sample ``curve`` at half the tolerance and cut away the runs lying within the
    tolerance of a ``better`` curve; covered runs shorter than about 11.5 tolerances are
    kept (a crossing is not a superposition) unless the whole curve lies on better ones,
    some of a nearer kind, and kept runs shorter than the tolerance dropped. ``outcome`` gets the pieces."""
    if not better:
        return
    points, params = _sample(curve, tolerance / 2)
    step = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))]
    covered = np.zeros((len(better), len(points)), bool)
    straight = [row for row, o in enumerate(better) if isinstance(curves[o], (Line, Polyline))]
    _cover_by_segments(covered, points, [curves[better[row]] for row in straight], straight,
                       tolerance)
    for row, o in enumerate(better):
        if isinstance(curves[o], (Line, Polyline)):
            continue
        near = np.all((points >= boxes[o, :2] - tolerance)
                      & (points <= boxes[o, 2:] + tolerance), axis=1)
        if near.any():
            covered[row, near] = _distance_to(points[near], curves[o], tolerance) <= tolerance
    hit = covered.any(axis=0)
    # A curve lying wholly on better ones, nearer kinds among them, crosses none of them,
    # however short it is (a hidden piece of a round's edge under the visible arc it was
    # split from). Short curves of the nearest kind stay: the end of a short visible edge
    # is a vertex of the drawing.
    under_nearer = bool(hit.all()) and any(ranks[o] < rank for o in better)
    for first, last in _runs(hit):
        if step[last - 1] - step[first] < _MIN_COVERED_RUN * tolerance and not under_nearer:
            hit[first:last] = False
    for first, last in _runs(~hit):
        if step[last - 1] - step[first] < tolerance and (first > 0 or last < len(hit)):
            hit[first:last] = True
    if not hit.any():
        return
    outcome.intact = False
    winner_ranks = np.array([ranks[better[w]] for w in np.argmax(covered[:, hit], axis=0)])
    _record_losses(outcome, rank, winner_ranks)
    runs = _runs(~hit)
    closed = curve.is_full if isinstance(curve, (Arc, Ellipse)) \
        else not isinstance(curve, Line) and curve.points[0] == curve.points[-1]
    if closed and len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == len(hit):
        first = runs.pop(0)  # the kept run through the closing point is one piece
        outcome.pieces = [_piece(curve, params, *run) for run in runs[:-1]]
        outcome.pieces.append(_wrapped_piece(curve, params, runs[-1][0], first[1]))
    else:
        outcome.pieces = [_piece(curve, params, first, last) for first, last in runs]


def _cover_by_segments(covered: np.ndarray, points: np.ndarray, covers: list, rows: list[int],
                       tolerance: float) -> None:
    """Mark in ``covered[rows[k]]`` the points within ``tolerance`` of lines and polylines
    ``covers[k]``: all their segments at once, paired with the points through a grid."""
    if not covers:
        return
    chains = [np.array([c.start, c.end], float) if isinstance(c, Line)
              else np.asarray(c.points, float) for c in covers]
    a = np.concatenate([chain[:-1] for chain in chains])
    b = np.concatenate([chain[1:] for chain in chains])
    owner = np.repeat(np.asarray(rows), [len(chain) - 1 for chain in chains])
    i, j = box_pairs(points - tolerance, points + tolerance, np.minimum(a, b), np.maximum(a, b))
    close = point_segment_distance(points[i], a[j], b[j]) <= tolerance
    covered[owner[j[close]], i[close]] = True


def _wrapped_piece(curve: Curve, params: np.ndarray, first: int, last: int) -> Curve:
    """The part of a closed sampled curve from sample ``first`` round to ``last - 1``."""
    if isinstance(curve, (Arc, Ellipse)):
        t0 = params[first] % 360.0
        return replace(curve, start_deg=float(t0), end_deg=float(params[last - 1] % 360.0))
    tail, head = _piece(curve, params, first, len(params)), _piece(curve, params, 0, last)
    return replace(curve, points=tail.points + head.points[1:])


def _piece(curve: Curve, params: np.ndarray, first: int, last: int) -> Curve:
    """The part of a sampled curve between samples ``first`` and ``last - 1``."""
    t0, t1 = params[first], params[last - 1]
    if isinstance(curve, Line):
        start, end = np.asarray(curve.start, float), np.asarray(curve.end, float)
        length = max(curve.length(), 1e-12)
        return replace(curve, start=tuple((start + (end - start) * t0 / length).tolist()),
                       end=tuple((start + (end - start) * t1 / length).tolist()))
    if isinstance(curve, (Arc, Ellipse)):
        return replace(curve, start_deg=float(t0 % 360.0),
                       end_deg=float(t0 % 360.0 + (t1 - t0)))
    vertices = np.asarray(curve.points, float)
    arclength = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(vertices, axis=0), axis=1))]
    inside = (arclength > t0) & (arclength < t1)
    s = np.r_[t0, arclength[inside], t1]
    points = np.c_[np.interp(s, arclength, vertices[:, 0]), np.interp(s, arclength, vertices[:, 1])]
    return replace(curve, points=tuple(map(tuple, points.tolist())))


def merge_superposed(curves: Sequence[Curve], tolerance: float,
                     scale: float = 1.0) -> tuple[list[Curve], list[Decision]]:
    """Thesis 8.3.1: reintegrate curves that should be superposed.

    Visible, thin and hidden curves lying within ``tolerance`` (view mm) of each other are
    merged where they overlap: the nearer kind wins (visible, then thin, then hidden), and
    among one kind the longer curve, then the earlier one. Lines on lines are trimmed by
    exact intervals along their shared supporting line, arcs on arcs of one circle by
    angular intervals, ellipses and polylines by sampling. A curve kept whole is returned as
    it came; pieces keep the kind and ``source`` of their curve; remnants shorter than the
    tolerance are dropped. Other kinds pass through. Order follows the input.
    """
    mergeable = [k for k, c in enumerate(curves) if c.kind in _RANK]
    subset = [curves[k] for k in mergeable]
    ranks = np.array([_RANK[c.kind] for c in subset], dtype=np.int64)
    lengths = np.array([c.length() for c in subset])
    order = np.lexsort((np.arange(len(subset)), -lengths, ranks))
    priority = np.empty(len(subset), dtype=np.int64)
    priority[order] = np.arange(len(subset))
    outcomes: dict[int, _Outcome] = {}
    for cls, merge in ((Line, _merge_lines), (Arc, _merge_arcs)):
        local = [k for k, c in enumerate(subset) if isinstance(c, cls)]
        if local:
            for k, outcome in zip(local, merge([subset[k] for k in local], priority[local],
                                               ranks[local], tolerance)):
                outcomes[k] = outcome
    sampled = [k for k, c in enumerate(subset) if isinstance(c, (Ellipse, Polyline))]
    outcomes.update(_merge_sampled(subset, sampled, priority, ranks, tolerance))
    _merge_across_types(subset, outcomes, priority, ranks, tolerance)
    by_input = dict(zip(mergeable, (outcomes[k] for k in range(len(subset)))))
    result: list[Curve] = []
    for k, curve in enumerate(curves):
        result.extend(by_input[k].pieces if k in by_input else [curve])
    return result, _merge_decisions([by_input[k] for k in mergeable], subset, tolerance, scale)


def _curves(count: int) -> str:
    return f"{count} curve" if count == 1 else f"{count} curves"


def _were(count: int) -> str:
    return "was" if count == 1 else "were"


def _merge_decisions(outcomes: list[_Outcome], curves: list[Curve], tolerance: float,
                     scale: float) -> list[Decision]:
    evidence = {"tolerance_mm": tolerance, "sheet_tolerance_mm": tolerance * scale,
                "scale": scale}
    under = [c.source or "" for o, c in zip(outcomes, curves) if not o.pieces and o.lost_to_nearer]
    same = [c.source or "" for o, c in zip(outcomes, curves)
            if not o.pieces and not o.lost_to_nearer and not o.intact]
    trimmed = [c.source or "" for o, c in zip(outcomes, curves) if o.pieces and not o.intact]
    pieces = sum(len(o.pieces) for o in outcomes if o.pieces and not o.intact)
    decisions = []
    at = f"within {tolerance:.4g} mm ({tolerance * scale:.3g} mm on the sheet)"
    if under:
        decisions.append(Decision(
            "8.3.1", "dropped_under_nearer", len(under), tuple(under),
            f"{_curves(len(under))} lay {at} on nearer curves and "
            f"{_were(len(under))} dropped: the nearer is kept", evidence))
    if same:
        decisions.append(Decision(
            "8.3.1", "collapsed_duplicate", len(same), tuple(same),
            f"{_curves(len(same))} duplicated curves of the same kind {at} and "
            f"{_were(len(same))} collapsed into them", evidence))
    if trimmed:
        decisions.append(Decision(
            "8.3.1", "trimmed", len(trimmed), tuple(trimmed),
            f"{_curves(len(trimmed))} partly overlapped nearer or equal curves {at} and "
            f"{_were(len(trimmed))} trimmed to the {pieces} pieces that remain",
            {**evidence, "pieces": pieces}))
    return decisions


# ---------------------------------------------------------------------------------------
# Line weights (8.3.2)


@dataclass(frozen=True)
class WeightChoice:
    """The chosen ISO 128 line group and why."""

    weights: LineWeights
    decision: Decision


def choose_line_weights(sheet_size: str, scale: float) -> WeightChoice:
    """Thesis 8.3.2 by ISO 128-20: visible 0.5 / thin 0.25 on A4 and A3, 0.7 / 0.35 on A2
    and larger.

    ISO 128-20 chooses the line group by the sheet (and the kind and density of drawing);
    the width series grows by sqrt 2, the A-series step, so an A2 drawing at 0.7/0.35
    copied down to A3 reads as 0.5/0.25. The scale does not move the group (it moves what
    is drawn, not how thick a line the eye needs); it is kept as evidence.
    """
    if sheet_size not in SHEET_SIZES:
        raise ValueError(f"sheet size must be one of {', '.join(SHEET_SIZES)}, "
                         f"got {sheet_size!r}")
    large = sheet_size not in ("A4", "A3")
    weights = LineWeights(0.7, 0.35) if large else LineWeights(0.5, 0.25)
    return WeightChoice(weights, Decision(
        "8.3.2", "line_weights", 1, (),
        f"visible lines {weights.thick:g} mm, thin and hidden {weights.thin:g} mm: the ISO 128 "
        f"line group for {sheet_size} ({'A2 and larger' if large else 'A4 and A3'})",
        {"sheet": sheet_size, "scale": scale, "thick_mm": weights.thick,
         "thin_mm": weights.thin}))


# ---------------------------------------------------------------------------------------
# Screw threads (8.3.4, ISO 6410-1)

@dataclass(frozen=True)
class ThreadDrawing:
    """A thread's conventional curves for one view and the sources of the curves they
    replace (the face's own outline or circles)."""

    added: tuple[Curve, ...]
    replaced: frozenset[str]
    decision: Decision


def _thread_radii(face: Face, thread: ThreadSpec, external: bool) -> tuple[float, float] | None:
    """(crest, root) radii, None when the face's diameter is more than a pitch from both.

    The modelled surface keeps its own diameter; the other one is the designation's. An
    external thread is modelled at the major diameter (the crest). A tapped hole may be
    modelled at the minor diameter (the crest: the tap-drill model) or at the major (then
    the modelled surface is the root); the nearer one is taken.
    """
    radius = face.surface.radius
    at_major = abs(2 * radius - thread.nominal)
    at_minor = abs(2 * radius - thread.minor)
    if external:
        return (radius, thread.minor / 2) if at_major <= thread.pitch else None
    if min(at_major, at_minor) > thread.pitch:
        return None
    return (thread.minor / 2, radius) if at_major < at_minor else (radius, thread.nominal / 2)


def _is_external(face: Face) -> bool:
    """Convex cylinder (material inside): a shaft, so an external thread (thesis 8.3.4)."""
    if face.convex is not None:
        return face.convex
    origin, axis = np.asarray(face.surface.origin, float), np.asarray(face.surface.axis, float)
    v = np.asarray(face.normal_point, float) - origin
    radial = v - (v @ axis) / (axis @ axis) * axis
    return float(radial @ np.asarray(face.normal, float)) > 0.0


def thread_curves(curves: Sequence[Curve], model: BRepModel, spec: ViewSpec, face_id: str,
                  thread: ThreadSpec, tolerance: float, min_gap: float = 0.0) -> ThreadDrawing:
    """Thesis 8.3.4 by ISO 6410-1: the conventional representation of a thread on a face.

    Crest thick (continuous wide), root thin (continuous narrow); external threads have the
    crest at the major diameter, internal ones at the minor. Side view: the root lines run
    parallel to the axis beside each span of the face's outline, with the same visibility,
    and the thread limit is a line across the major diameter at each end of the face (where
    the end is a free end it falls on the end's own edge and 8.3.1 merges it). End view:
    the crest a full circle, the root about three quarters of a circle open in the upper
    right quadrant, and the chamfer circles next to the thread left out. Hidden threads are
    dashed thin throughout. Where crest and root would lie closer than ``min_gap`` (view
    mm; ISO 6410-1 asks for twice the thick width or 0.7 mm on the sheet) the root moves
    out to that gap. The visibility of every added
    curve follows the curves the hidden-line core gave for the face, so nothing is added
    for a face the view does not show. Oblique views are left alone.
    """
    label = f"{face_id} {thread.designation}"
    try:
        face = model.face(face_id)
    except KeyError:
        return _no_thread(face_id, f"{label}: the model has no such face", "thread_no_face")
    if face.kind is not SurfaceKind.CYLINDER:
        return _no_thread(face_id, f"{label}: only cylinders carry threads, this is a "
                          f"{face.kind.value}", "not_cylinder")
    external = _is_external(face)
    radii = _thread_radii(face, thread, external)
    side = "external" if external else "internal"
    if radii is None:
        return _no_thread(face_id, f"{label}: the face's diameter {2 * face.surface.radius:g} "
                          f"mm does not fit an {side} {thread.designation}", "thread_misfit")
    crest, root = radii
    widened = abs(crest - root) < min_gap
    if widened:
        root = crest - min_gap if external else crest + min_gap
    axis = np.asarray(face.surface.axis, float)
    axis = axis / np.linalg.norm(axis)
    along = abs(float(axis @ np.asarray(spec.direction, float)))
    evidence = {"designation": thread.designation, "external": external,
                "crest_diameter": 2 * crest, "root_diameter": 2 * root,
                "pitch": thread.pitch, "root_gap_widened": widened}
    if along > 1.0 - 1e-6:
        added, replaced = _thread_end_view(curves, model, spec, face, crest, root, tolerance)
        view = "end view"
    elif along < 1e-6:
        added, replaced = _thread_side_view(curves, model, spec, face, crest, root, tolerance)
        view = "side view"
    else:
        return _no_thread(face_id, f"{label}: the axis is oblique to the view, so the thread "
                          "is not drawn conventionally", "thread_oblique", evidence)
    if not added:
        return _no_thread(face_id, f"{label}: the face shows no outline in this view",
                          "thread_unseen", evidence)
    hidden = all(c.kind is LineKind.HIDDEN for c in added)
    reason = (f"{label} {side}, {view}: crest \u2300{2 * crest:.4g} "
              f"{'dashed thin' if hidden else 'thick'}, root \u2300{2 * root:.4g} "
              f"{'dashed thin' if hidden else 'thin'} (ISO 6410-1)")
    return ThreadDrawing(tuple(added), frozenset(replaced),
                         Decision("8.3.4", "thread_drawn", len(added), (face_id,), reason,
                                  {**evidence, "view": view, "replaced": sorted(replaced)}))


def _no_thread(face_id: str, reason: str, action: str,
               evidence: Mapping[str, object] | None = None) -> ThreadDrawing:
    return ThreadDrawing((), frozenset(), Decision("8.3.4", action, 0, (face_id,), reason,
                                                   dict(evidence or {})))


def _thread_side_view(curves: Sequence[Curve], model: BRepModel, spec: ViewSpec, face: Face,
                      crest: float, root: float,
                      tolerance: float) -> tuple[list[Curve], set[str]]:
    """Crest and root lines beside each outline span of the face, and the thread limits."""
    origin = np.asarray(face.surface.origin, float)
    axis = np.asarray(face.surface.axis, float)
    axis = axis / np.linalg.norm(axis)
    o2 = spec.project(origin[None, :])[0]
    u2 = spec.project(axis[None, :])[0]
    u2 = u2 / np.linalg.norm(u2)
    n2 = np.array([-u2[1], u2[0]])
    spans = [c for c in curves if c.source == face.id and isinstance(c, Line)
             and c.kind in _RANK]
    points = np.vstack([model.edge(e).points for e in face.edge_ids()])
    t_low, t_high = float(((points - origin) @ axis).min()), float(((points - origin) @ axis).max())
    major = max(crest, root)
    root_source = f"{face.id}.thread_root"

    def at(t: float, offset: float) -> tuple[float, float]:
        return tuple(map(float, o2 + t * u2 + offset * n2))  # type: ignore[return-value]

    added: list[Curve] = []
    ends: dict[float, list[LineKind]] = {t_low: [], t_high: []}
    for span in spans:
        ends_2d = np.array([span.start, span.end], float) - o2
        t0, t1 = ends_2d @ u2
        side = 1.0 if float(np.mean(ends_2d @ n2)) >= 0.0 else -1.0
        hidden = span.kind is LineKind.HIDDEN
        added.append(Line(at(t0, side * crest), at(t1, side * crest),
                          LineKind.HIDDEN if hidden else LineKind.VISIBLE, face.id))
        added.append(Line(at(t0, side * root), at(t1, side * root),
                          LineKind.HIDDEN if hidden else LineKind.THIN, root_source))
        for t_end, kinds in ends.items():
            if min(abs(t0 - t_end), abs(t1 - t_end)) <= tolerance:
                kinds.append(span.kind)
    for t_end, kinds in ends.items():
        if kinds:
            kind = LineKind.VISIBLE if any(k is not LineKind.HIDDEN for k in kinds) \
                else LineKind.HIDDEN
            added.append(Line(at(t_end, -major), at(t_end, major), kind,
                              f"{face.id}.thread_limit"))
    return added, {face.id} if added else set()


def _chamfer_circles(model: BRepModel, face: Face, circles: set[str], low: float,
                     high: float) -> set[str]:
    """Circles of coaxial cones (chamfers, countersinks) beside the thread, radius in
    [low, high]: ISO 6410-1 leaves them out of the end view."""
    found = set()
    for edge_id in circles:
        for other_id in model.faces_of_edge(edge_id):
            other = model.face(other_id)
            if other.kind is not SurfaceKind.CONE or not coaxial(
                    face.surface.origin, face.surface.axis, other.surface.origin,
                    other.surface.axis, model.tolerances):
                continue
            for candidate in other.edge_ids():
                edge = model.edge(candidate)
                if candidate not in circles and edge.kind is CurveKind.CIRCLE \
                        and low <= edge.radius <= high:
                    found.add(candidate)
    return found


def _thread_end_view(curves: Sequence[Curve], model: BRepModel, spec: ViewSpec, face: Face,
                     crest: float, root: float,
                     tolerance: float) -> tuple[list[Curve], set[str]]:
    """The crest circle and the three-quarter root circle about the projected axis; the
    face's own circles are replaced when they are not the crest, chamfer circles dropped."""
    radius = face.surface.radius
    circles = {e for e in face.edge_ids()
               if model.edge(e).kind is CurveKind.CIRCLE
               and abs(model.edge(e).radius - radius) <= tolerance}
    shown = [c for c in curves if c.source in circles and isinstance(c, Arc)
             and c.kind in _RANK]
    if not shown:
        return [], set()
    depth = abs(crest - root)
    chamfers = _chamfer_circles(model, face, circles, min(crest, root) - depth - tolerance,
                                max(crest, root) + depth + tolerance)
    centre = tuple(map(float, spec.project(np.asarray(face.surface.origin, float)[None, :])[0]))
    hidden = all(c.kind is LineKind.HIDDEN for c in shown)
    root_arc = Arc(centre, root, ROOT_ARC_START_DEG, ROOT_ARC_END_DEG,
                   LineKind.HIDDEN if hidden else LineKind.THIN, f"{face.id}.thread_root")
    if abs(crest - radius) <= tolerance:
        return [root_arc], chamfers
    crest_circle = Arc(centre, crest, 0.0, 360.0,
                       LineKind.HIDDEN if hidden else LineKind.VISIBLE, face.id)
    return [crest_circle, root_arc], circles | chamfers
