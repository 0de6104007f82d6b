"""An independent judge of a view's hidden lines: which drawn lines are right, what is missing.

Two projections of each view (our core's and TechDraw's) used to be compared only with each
other (:mod:`.agreement`), which cannot say which one is right. The oracle decides from the
solid alone, by a method that shares nothing with our core (issue 15): no face meshes,
occluder sets or depth queries of :mod:`.core`, :mod:`.visibility` or :mod:`.occluders`.

**What it is fed** (plain arrays, built from the solid by the FreeCAD side,
``supermodel_wb.oracle_input``): the model lines, each a fine 3D polyline with its kind
(a sharp edge, a smooth (tangent) edge, or the outline of a curved face in this view,
whose points lie exactly on the surface), and a triangle mesh of the whole solid made for
the oracle with its own linear deflection ``deflection``. :func:`silhouette_crossings`
finds where a curved face's exact normals turn perpendicular to the view on that mesh.

**How a model point is judged.** Every line is resampled every ``MODEL_STEP_FRACTION`` x
``tolerance`` (model mm, in the view plane);
a sample is *hidden* when the ray from it towards the viewer hits any triangle further
than the depth tolerance ``depth_tolerance`` (default ``DEPTH_FRACTION`` x the
deflection, and at least ``MIN_DEPTH_TOLERANCE``) from it, else *visible*: VTK's cell
locator casts the rays (:class:`RayCaster`). A hit on a triangle within ``GRAZING_DEGREES``
of the ray is asked of the exact B-rep (:data:`GrazeCheck`): a ray leaving an outline runs
within a deflection of the curved face beside it for longer than the depth tolerance. The mesh lies within the deflection of the
true surfaces, so a surface nearer than that may or may not be found: the depth tolerance
keeps the ray's own faces (whose triangles pass within a deflection of its start) from
hiding it. Rays that graze a surface are only ambiguous for lines lying behind a nearer
one at the same place (a ray running along a face leaves it at an edge or an outline of
that face, itself a model line): those are settled by the nearest line (below), so the
ambiguity never reaches a verdict. An outline's own ray is tangent to its face; its point
is on the exact surface and the mesh's chords lie inside the curvature, so an outline of a
cylinder seen side on is visible and a bore's outline is hidden behind the material around
it, as they should be.

Rays are cast where visibility can change, not at every sample: visibility along a line
changes only where its image passes an outline or edge *nearer* to the viewer, so a sample
is cast when a nearer line's image comes within ``tolerance`` + a sample step of it, and
otherwise at least every ``RAY_STEP_FRACTION`` x the size of the part (and at each line's
ends); between two cast samples with the same verdict the others take it, between two
that differ every sample is cast.

**The nearest line decides.** A sample of a required line (sharp edge or outline) is
*masked* when another required line's image lies within half the tolerance of it and
more than the depth tolerance nearer (a box's back edge under its front edge): it takes no
further part, so a hidden line lying exactly under a visible one is the visible one, and
a place where two lines coincide counts once. Smooth edges are never required (a drawing
leaves tangent edges out) and never mask a required line, but a drawn line lying only on
one is judged by it.

**Judging a projection** (:meth:`ViewOracle.judge`): each drawn curve is sampled every
half tolerance (:func:`.agreement.sample_curves`); a sample's verdict comes from the
unmasked model-line segments within ``tolerance`` of it in the view plane (required ones
when any, else smooth ones): the nearest of them to the viewer and those within the depth
tolerance of it; *visible* when all of these are, *hidden* when all are, *either* where
they differ (the place where a line passes behind an outline, within the tolerance), and
*none* when no model line projects there (a spurious line). A visible sample is confirmed
by *visible* or *either*, a hidden one by *hidden* or *either*. ``missing`` is the length
(model mm in the view plane) of unmasked required samples that no drawn line of their
verdict's kind covers within the tolerance.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

try:    # FreeCAD's own Python (the GUI) may have no VTK: the drawing goes on without the oracle
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import mutable, vtkIdList, vtkPoints
    from vtkmodules.vtkCommonDataModel import (
        vtkCellArray,
        vtkCellLocator,
        vtkGenericCell,
        vtkPolyData,
    )
    HAS_VTK = True
except ImportError:
    HAS_VTK = False

from ..drawing.primitives import Curve, LineKind
from ..drawing.views import ViewSpec
from .agreement import (
    DEFAULT_TOLERANCE,
    Disagreement,
    SegmentGrid,
    curve_grid,
    points_covered,
    sample_curves,
    true_runs,
)

__all__ = [
    "SourceKind", "ModelLine", "Verdict", "silhouette_crossings", "RayCaster",
    "ViewOracle", "ProjectionVerdict", "tangents", "resample_polyline",
    "thinned_polyline", "PARALLEL_DEGREES",
    "DEPTH_FRACTION", "MIN_DEPTH_TOLERANCE", "GRAZING_DEGREES", "GrazeCheck",
    "OracleOutOfTime", "check_time",
]

#: The depth tolerance as a multiple of the mesh's deflection: the triangles of a ray's own
#: faces lie within a deflection of its start, and a little further along a ray leaving
#: them at a slant.
DEPTH_FRACTION = 5.0
#: ... and at least this (mm), for the exact planar faces of a finely meshed small part.
MIN_DEPTH_TOLERANCE = 0.01
#: Model lines are resampled this often in the view (a multiple of the tolerance); a
#: sample's verdict holds half-way to the next, so a change of visibility is placed to
#: within the tolerance.
MODEL_STEP_FRACTION = 2.0
#: Rays are cast at least this often along a line (a fraction of the part's size).
RAY_STEP_FRACTION = 0.01
#: A normal this close to perpendicular to the view counts as facing it (a cylinder seen
#: end on is all outline, and draws none of it: its base circles are its image).
_ZERO_NORMAL = 1e-9
#: A model line judges a drawn one, or masks another, only where their images run within
#: this angle of each other (where lines cross, each is judged by its own source).
PARALLEL_DEGREES = 20.0
_PARALLEL_COSINE = math.cos(math.radians(PARALLEL_DEGREES))
#: A masked sample this close to the nearer line (a fraction of the tolerance) lies under
#: it; one further away is near it only, and may be drawn either way.
_UNDER_FRACTION = 0.01
#: Samples handled per batch of candidate pairs (bounds the memory of the pair arrays).
_BATCH = 100_000
#: Runs kept for pictures.
_WORST = 20
_PATH_POINTS = 48


class SourceKind(Enum):
    """What a model line is."""

    SHARP = "sharp"            # an edge between faces meeting at an angle
    SMOOTH = "smooth"          # an edge between tangent faces: never required
    OUTLINE = "outline"        # where a curved face turns away from the viewer


class Verdict(Enum):
    """The oracle's word on one place of a view."""

    NONE = 0        # no model line projects there
    VISIBLE = 1
    HIDDEN = 2
    EITHER = 3      # a line passing behind an outline there, within the tolerance


@dataclass(frozen=True)
class ModelLine:
    """A model line in 3D: ``points`` (n x 3, n >= 2) along it, its kind and its name."""

    points: np.ndarray
    kind: SourceKind
    source: str


def silhouette_crossings(vertices: np.ndarray, triangles: np.ndarray, normals: np.ndarray,
                         direction) -> tuple[np.ndarray, list[np.ndarray]]:
    """Where a curved face's outline crosses its mesh, seen along ``direction``.

    ``normals`` are the face's exact unit normals at the mesh ``vertices`` (either sense).
    The outline is where the normal is perpendicular to the view: on each mesh edge whose
    ends' normals point to opposite sides of the view plane, the crossing is interpolated
    linearly; each triangle with a sign change joins its two crossings. Returns the crossing
    points (k x 3, on the mesh edges: put them onto the exact surface before use) and the
    chains through them (index arrays, each a path or a closed loop of at least two).
    """
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    if not len(triangles):
        return np.zeros((0, 3)), []
    g = np.asarray(normals, dtype=float) @ np.asarray(direction, dtype=float)
    facing = g > -_ZERO_NORMAL
    pairs = np.stack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]], 1)
    crossing = facing[pairs[..., 0]] != facing[pairs[..., 1]]
    rows = np.flatnonzero(crossing.sum(axis=1) == 2)
    if not len(rows):
        return np.zeros((0, 3)), []
    ends = np.sort(pairs[rows][crossing[rows]], axis=1)         # two mesh edges per row
    keys, slot = np.unique(ends, axis=0, return_inverse=True)
    slot = slot.reshape(-1, 2)
    ga, gb = g[keys[:, 0]], g[keys[:, 1]]
    t = (ga / (ga - gb))[:, None]
    verts = np.asarray(vertices, dtype=float)
    points = (1.0 - t) * verts[keys[:, 0]] + t * verts[keys[:, 1]]
    return points, _chains(slot, len(points))


def _chains(segments: np.ndarray, count: int) -> list[np.ndarray]:
    """Paths and loops through points joined by ``segments`` (each point in at most two)."""
    neighbours: list[list[int]] = [[] for _ in range(count)]
    for a, b in segments.tolist():
        if a != b:
            neighbours[a].append(b)
            neighbours[b].append(a)
    seen = np.zeros(count, dtype=bool)
    chains = []
    # Paths start at their ends; what is left are loops.
    starts = [i for i in range(count) if len(neighbours[i]) == 1]
    starts += [i for i in range(count) if len(neighbours[i]) > 1]
    for start in starts:
        if seen[start]:
            continue
        chain, previous, current = [start], -1, start
        seen[start] = True
        while True:
            following = [n for n in neighbours[current] if n != previous and not seen[n]]
            if not following:
                if len(chain) > 2 and start in neighbours[current]:
                    chain.append(start)      # a closed loop
                break
            previous, current = current, following[0]
            seen[current] = True
            chain.append(current)
        if len(chain) >= 2:
            chains.append(np.asarray(chain))
    return chains


#: A mesh hit whose triangle's normal lies within this of square to the ray grazes it: the
#: ray runs within a deflection of the true surface there (a ray leaving an outline or a
#: tangent edge), so the mesh alone cannot say whether it enters the material.
GRAZING_DEGREES = 30.0
_GRAZING_COSINE = math.sin(math.radians(GRAZING_DEGREES))
#: The direction of the rays counting crossings (inside or out): square to no face a part
#: is likely to have.
_PARITY_DIRECTION = np.array([0.5477, 0.3651, 0.7528]) / np.linalg.norm([0.5477, 0.3651, 0.7528])
#: Grazing hits confirmed along one ray before it is taken as blocked.
_GRAZES_PER_RAY = 8

#: ``graze(origin, direction, start, distance, owner)``: the exact answer for a ray from
#: ``start`` along it whose mesh hit at ``distance`` grazes face ``owner``: None where the
#: ray passes through the material at that face, else the distance along it from which
#: it is clear of the face.
GrazeCheck = Callable[[np.ndarray, np.ndarray, float, float, int], "float | None"]


class OracleOutOfTime(RuntimeError):
    """The oracle ran past the time it was given (a drawing's budget for it)."""


#: Rays cast between two looks at the clock.
_RAYS_PER_CHECK = 64


def check_time(deadline: float | None) -> None:
    """Raise :class:`OracleOutOfTime` once ``time.monotonic()`` is past ``deadline``
    (None: no limit)."""
    if deadline is not None and time.monotonic() > deadline:
        raise OracleOutOfTime("the oracle ran past the time it was given")


class RayCaster:
    """Rays against a triangle mesh (VTK's cell locator): is anything in front of a point?

    ``owners`` (the face of each triangle) and ``graze`` (:data:`GrazeCheck`, exact, from
    the B-rep) settle hits that graze a curved face: there the mesh, within a deflection of
    the surface, lies on either side of a ray tangent to it. A ray whose way to such a hit
    lies inside the solid half-way (well clear of the mesh, by the parity of crossings)
    leaves the material there: blocked without asking.
    """

    def __init__(self, vertices: np.ndarray, triangles: np.ndarray,
                 owners: np.ndarray | None = None, graze: GrazeCheck | None = None) -> None:
        if not HAS_VTK:
            raise ImportError("the hidden-line oracle casts its rays with VTK, which this "
                              "Python lacks: install pyvista (./tools/install.sh does)")
        vertices = np.ascontiguousarray(vertices, dtype=float).reshape(-1, 3)
        triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        self.triangle_count = len(triangles)
        points = vtkPoints()
        points.SetData(numpy_to_vtk(vertices, deep=True))
        cells = vtkCellArray()
        cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(triangles) + 1, 3,
                                                        dtype=np.int64), deep=True),
                      numpy_to_vtkIdTypeArray(triangles.ravel().copy(), deep=True))
        self._mesh = vtkPolyData()
        self._mesh.SetPoints(points)
        self._mesh.SetPolys(cells)
        self._locator = vtkCellLocator()
        self._locator.SetDataSet(self._mesh)
        self._locator.BuildLocator()
        if len(vertices):
            self._low, self._high = vertices.min(axis=0), vertices.max(axis=0)
        else:
            self._low = self._high = np.zeros(3)
        corners = vertices[triangles] if len(triangles) else np.zeros((0, 3, 3))
        self._normals = _unit(np.cross(corners[:, 1] - corners[:, 0],
                                       corners[:, 2] - corners[:, 0]))
        self._owners = owners
        self._graze = graze if owners is not None else None
        self.rays = 0
        self.grazes = 0

    def blocked(self, origins: np.ndarray, direction, skip: float,
                deadline: float | None = None) -> np.ndarray:
        """For each origin (n x 3), whether the ray towards ``direction`` (unit) meets the
        solid further than ``skip`` from it: a mesh hit, unless it grazes a face and the
        exact check finds the ray clear of it (then the ray goes on from there). Each ray
        ends where it leaves the mesh's box, so it is no longer than it must be. Past
        ``deadline`` (:func:`check_time`) it raises :class:`OracleOutOfTime`."""
        origins = np.asarray(origins, dtype=float).reshape(-1, 3)
        d = np.asarray(direction, dtype=float)
        result = np.zeros(len(origins), dtype=bool)
        if not len(origins) or not self.triangle_count:
            return result
        with np.errstate(divide="ignore", invalid="ignore"):
            exits = np.where(d > 0, (self._high + 1.0 - origins) / d,
                             np.where(d < 0, (self._low - 1.0 - origins) / d, np.inf))
        reach = np.maximum(np.min(exits, axis=1), 2.0 * skip)
        t, x, pcoords = mutable(0.0), [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        sub, cell_id, cell = mutable(0), mutable(0), vtkGenericCell()
        intersect = self._locator.IntersectWithLine
        for i, origin in enumerate(origins):
            if i % _RAYS_PER_CHECK == 0:
                check_time(deadline)
            start = skip
            for _ in range(_GRAZES_PER_RAY + 1):
                p, q = (origin + start * d).tolist(), (origin + reach[i] * d).tolist()
                if start >= reach[i] or not intersect(p, q, 1e-9, t, x, pcoords, sub,
                                                      cell_id, cell):
                    break
                distance = start + float(t) * (reach[i] - start)
                hit = int(cell_id)
                if self._graze is None or abs(self._normals[hit] @ d) >= _GRAZING_COSINE:
                    result[i] = True
                    break
                self.grazes += 1
                if self._inside(origin + 0.5 * (start + distance) * d, skip):
                    result[i] = True        # it leaves the material there, at a slant
                    break
                clear = self._graze(origin, d, skip, distance, int(self._owners[hit]))
                if clear is None:
                    result[i] = True
                    break
                start = max(clear, distance) + skip
            else:
                result[i] = True
        self.rays += len(origins)
        return result

    def _inside(self, point: np.ndarray, clearance: float) -> bool:
        """Whether ``point``, more than ``clearance`` from the mesh, is inside the solid:
        an odd count of crossings on a ray from it in a direction square to no face a
        part is likely to have (crossings on a shared triangle edge counted once)."""
        closest, cell_id, sub, dist2 = [0.0, 0.0, 0.0], mutable(0), mutable(0), mutable(0.0)
        self._locator.FindClosestPoint(point.tolist(), closest, cell_id, sub, dist2)
        if float(dist2) <= clearance ** 2:
            return False
        far = point + _PARITY_DIRECTION * float(np.linalg.norm(self._high - self._low) + 1.0)
        crossings, cells = vtkPoints(), vtkIdList()
        self._locator.IntersectWithLine(point.tolist(), far.tolist(), 1e-9, crossings, cells)
        hits = np.array([crossings.GetPoint(k) for k in range(crossings.GetNumberOfPoints())])
        if not len(hits):
            return False
        along = np.sort((hits - point) @ _PARITY_DIRECTION)
        return bool((np.count_nonzero(np.diff(along) > 1e-9) + 1) % 2)


def resample_polyline(points: np.ndarray, step: float,
                      basis: np.ndarray | None = None) -> np.ndarray:
    """Points along a 3D polyline at most ``step`` apart, its own points included; with
    ``basis`` (3 x 2) measured on their images ``points @ basis``, so that a piece seen
    end on keeps its two ends only."""
    points = np.asarray(points, dtype=float)
    pieces3d = points[1:] - points[:-1]
    lengths = np.linalg.norm(pieces3d if basis is None else pieces3d @ basis, axis=1)
    pieces = np.maximum(1, np.ceil(lengths / step)).astype(int)
    seg = np.repeat(np.arange(len(lengths)), pieces)
    local = np.arange(pieces.sum()) - np.repeat(np.cumsum(pieces) - pieces, pieces)
    t = (local / pieces[seg])[:, None]
    return np.vstack([points[seg] + t * (points[seg + 1] - points[seg]), points[-1:]])


def thinned_polyline(points: np.ndarray, step: float, basis: np.ndarray) -> np.ndarray:
    """:func:`resample_polyline` on the images, then only the points where the image has
    entered another ``step`` (and both ends) kept, and the one before such a point where
    it lies more than ``step`` from the last kept one: no two points more than ``step``
    apart in the view and at most two per step, each one of the line's own where they
    were dense (the exact points of a curve stay exact)."""
    dense = resample_polyline(points, step, basis)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm((dense[1:] - dense[:-1]) @ basis,
                                                          axis=1))])
    bucket = np.floor(arc / step)
    keep = np.append(True, bucket[1:] != bucket[:-1])
    keep[-1] = True
    kept = np.flatnonzero(keep)
    # Dense points are at most a step apart, so the one before a far kept point lies in
    # the same step as the last kept one.
    far = kept[1:][arc[kept[1:]] - arc[kept[:-1]] > step]
    keep[far - 1] = True
    return dense[keep]


def _unit(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length; rows shorter than 1e-12 become zero."""
    length = np.linalg.norm(vectors, axis=1)
    out = np.zeros_like(vectors)
    good = length > 1e-12
    out[good] = vectors[good] / length[good, None]
    return out


def tangents(points: np.ndarray, owner: np.ndarray) -> np.ndarray:
    """Unit tangents (n x 2) at samples along curves: from the neighbours on the same
    ``owner`` (a central difference, one-sided at the ends); zero where there are none."""
    n = len(points)
    if n == 0:
        return np.zeros((0, 2))
    same_next = np.append(owner[1:] == owner[:-1], False)
    same_prev = np.append(False, owner[1:] == owner[:-1])
    ahead = np.where(same_next[:, None], np.roll(points, -1, axis=0), points)
    behind = np.where(same_prev[:, None], np.roll(points, 1, axis=0), points)
    return _unit(ahead - behind)


def _segment_pairs(points: np.ndarray, grid: SegmentGrid, starts: np.ndarray,
                   ends: np.ndarray, radius: float, along: np.ndarray | None = None):
    """(point, segment, parameter along it, how far the point lies beyond the segment's
    ends along it) for segments within ``radius`` of each point, in batches. With
    ``along`` (the points' unit tangents), only segments running within
    ``PARALLEL_DEGREES`` of them: a line crossing a drawn one is not what it draws."""
    directions = _unit(ends - starts) if along is not None else None
    for begin in range(0, len(points), _BATCH):
        chunk = points[begin:begin + _BATCH]
        pi, si = grid.candidates(chunk)
        if not len(pi):
            continue
        if along is not None:
            cosine = np.abs(np.einsum("ij,ij->i", along[pi + begin], directions[si]))
            keep = (cosine >= _PARALLEL_COSINE) | ~along[pi + begin].any(axis=1)
            pi, si = pi[keep], si[keep]
        a, b = starts[si], ends[si]
        ab = b - a
        length2 = np.einsum("ij,ij->i", ab, ab)
        with np.errstate(divide="ignore", invalid="ignore"):
            s = np.where(length2 > 0, np.einsum("ij,ij->i", chunk[pi] - a, ab) / length2, 0.0)
        beyond = np.maximum(-s, s - 1.0) * np.sqrt(length2)
        s = np.clip(s, 0.0, 1.0)
        gap = np.linalg.norm(chunk[pi] - (a + s[:, None] * ab), axis=1)
        near = gap <= radius
        yield pi[near] + begin, si[near], s[near], beyond[near]


@dataclass(frozen=True)
class ProjectionVerdict:
    """The oracle's figures for one projection of a view.

    Lengths are model mm in the view plane. ``wrong`` are runs of the projection's lines
    whose kind the oracle contradicts (or where no model line is), ``missed`` runs of model
    lines that it does not draw, longest first.
    """

    visible_length: float
    visible_confirmed: float
    hidden_length: float
    hidden_confirmed: float
    missing_visible: float
    missing_hidden: float
    wrong: tuple[Disagreement, ...] = ()
    missed: tuple[Disagreement, ...] = ()

    @property
    def visible_correct(self) -> float | None:
        """Share of the visible length the oracle confirms; None with no visible length."""
        return _share(self.visible_confirmed, self.visible_length)

    @property
    def hidden_correct(self) -> float | None:
        """Share of the hidden length the oracle confirms; None with no hidden length."""
        return _share(self.hidden_confirmed, self.hidden_length)

    @property
    def missing(self) -> float:
        """Length of model lines, visible or hidden, that the projection does not draw."""
        return self.missing_visible + self.missing_hidden

    def as_dict(self, worst: int = 3) -> dict:
        """JSON-ready: the three figures first, then the lengths and the largest runs."""
        def rounded(value: float | None) -> float | None:
            return None if value is None else round(value, 6)

        return {
            "visible_correct": rounded(self.visible_correct),
            "hidden_correct": rounded(self.hidden_correct),
            "missing": round(self.missing, 3),
            "missing_visible": round(self.missing_visible, 3),
            "missing_hidden": round(self.missing_hidden, 3),
            "visible_length": round(self.visible_length, 3),
            "hidden_length": round(self.hidden_length, 3),
            "largest_wrong": [d.as_dict() for d in self.wrong[:worst]],
            "largest_missed": [d.as_dict() for d in self.missed[:worst]],
        }


def _share(part: float, whole: float) -> float | None:
    return None if whole <= 0.0 else min(1.0, part / whole)


@dataclass
class _ModelSamples:
    """Every model line resampled, with what the oracle decided at each sample."""

    points3d: np.ndarray     # (n, 3)
    points: np.ndarray       # (n, 2) in the view plane
    depth: np.ndarray        # (n,) towards the viewer
    line: np.ndarray         # (n,) index of the model line
    required: np.ndarray     # (n,) a sharp edge or an outline
    joined: np.ndarray       # (n,) sample i and i + 1 are on one line
    tangent: np.ndarray      # (n, 2) unit, of the image
    masked: np.ndarray = field(default=None)   # type: ignore[assignment]
    under: np.ndarray = field(default=None)    # type: ignore[assignment]
    cast: np.ndarray = field(default=None)     # type: ignore[assignment]
    hidden: np.ndarray = field(default=None)   # type: ignore[assignment]


class ViewOracle:
    """The oracle for one view of one solid (see the module docstring).

    ``lines`` are the solid's model lines for this view, ``caster`` its mesh, ``size`` the
    part's size (its box diagonal, mm), ``deflection`` the mesh's; past ``deadline``
    (``time.monotonic()``) the rays stop with :class:`OracleOutOfTime`.
    """

    def __init__(self, spec: ViewSpec, lines: list[ModelLine], caster: RayCaster,
                 deflection: float, size: float, tolerance: float = DEFAULT_TOLERANCE,
                 depth_tolerance: float | None = None, deadline: float | None = None) -> None:
        self.spec, self.lines, self.caster = spec, list(lines), caster
        self.deadline = deadline
        self.tolerance = tolerance
        self.depth_tolerance = depth_tolerance if depth_tolerance is not None else max(
            DEPTH_FRACTION * deflection, MIN_DEPTH_TOLERANCE)
        self.direction = np.asarray(spec.direction, dtype=float)
        self.step = MODEL_STEP_FRACTION * tolerance
        self.ray_step = max(RAY_STEP_FRACTION * size, tolerance)
        rays_before = caster.rays
        self.samples = self._sample()
        self._mask_and_mark()
        self._cast()
        self.rays = caster.rays - rays_before
        self._active_grid()

    # -- the model's side -----------------------------------------------------------------
    def _sample(self) -> _ModelSamples:
        parts, owners = [], []
        basis = np.array([self.spec.right, self.spec.up], dtype=float).T
        for index, line in enumerate(self.lines):
            pts = np.asarray(line.points, dtype=float).reshape(-1, 3)
            if len(pts) < 2:
                continue
            parts.append(thinned_polyline(pts, self.step, basis))
            owners.append(np.full(len(parts[-1]), index))
        points3d = np.vstack(parts) if parts else np.zeros((0, 3))
        line = np.concatenate(owners) if owners else np.zeros(0, np.int64)
        kinds = np.array([ln.kind is not SourceKind.SMOOTH for ln in self.lines], dtype=bool)
        points = self.spec.project(points3d)
        return _ModelSamples(
            points3d=points3d, points=points, tangent=tangents(points, line),
            depth=self.spec.depth(points3d), line=line,
            required=kinds[line] if len(line) else np.zeros(0, bool),
            joined=np.append(line[1:] == line[:-1], False) if len(line) else np.zeros(0, bool))

    def _segments(self, keep: np.ndarray) -> np.ndarray:
        """Start indices of the segments (i, i + 1) with an end kept: where a line comes out
        from under a nearer one, its image goes on right from the junction."""
        s = self.samples
        return np.flatnonzero(s.joined & (keep | np.append(keep[1:], False)))

    def _mask_and_mark(self) -> None:
        """Masked samples, and those whose ray must be cast (a nearer line close by)."""
        s, n = self.samples, len(self.samples.depth)
        s.masked, s.cast, s.under = np.zeros(n, bool), np.zeros(n, bool), np.zeros(n, bool)
        if not n:
            return
        first = np.append(True, ~s.joined[:-1])
        last = ~s.joined
        along = np.zeros(n)
        steps = np.linalg.norm(s.points3d[1:] - s.points3d[:-1], axis=1)
        along[1:] = np.where(s.joined[:-1], steps, 0.0)
        # Arc length from each line's start, for casting every ray_step.
        arc = np.cumsum(along) - np.maximum.accumulate(np.where(first, np.cumsum(along), 0.0))
        coarse = np.append(True, np.floor(arc[1:] / self.ray_step) !=
                           np.floor(arc[:-1] / self.ray_step)) | first | last
        segments = self._segments(np.ones(n, bool))
        if not len(segments):
            s.cast = coarse
            return
        a, b = s.points[segments], s.points[segments + 1]
        radius = self.tolerance + self.step / 2.0
        grid = SegmentGrid(a, b, radius + float(np.hypot(*(b - a).T).max()) / 2.0)
        # A line's image near a point of its own (a line seen steeply) neither hides nor
        # masks it; a part of it whose image folds back there does (a circle seen edge on).
        directions = _unit(b - a)
        arc2d = np.cumsum(np.append(0.0, np.hypot(*(s.points[1:] - s.points[:-1]).T)))
        near = np.zeros(n, bool)
        for pi, si, t, beyond in _segment_pairs(s.points, grid, a, b, radius):
            seg = segments[si]
            depth = (1.0 - t) * s.depth[seg] + t * s.depth[seg + 1]
            # Along the line to the segment's nearest point, not to its start: a short
            # piece of a line receding steeply ends within the radius of the next samples.
            at = (1.0 - t) * arc2d[seg] + t * arc2d[seg + 1]
            own = (s.line[seg] == s.line[pi]) & (np.abs(at - arc2d[pi]) <= radius)
            nearer = (depth > s.depth[pi] + self.depth_tolerance) & ~own
            near[pi[nearer]] = True
            gap = np.linalg.norm(s.points[pi] - ((1.0 - t)[:, None] * s.points[seg]
                                                 + t[:, None] * s.points[seg + 1]), axis=1)
            # Required lines are masked by required ones only; smooth ones by any.
            parallel = np.abs(np.einsum("ij,ij->i", s.tangent[pi], directions[si])) \
                >= _PARALLEL_COSINE
            masks = nearer & parallel & (gap <= self.tolerance / 2.0) \
                & ~self._past_end(seg, beyond) \
                & (s.required[seg] | ~s.required[pi])
            s.masked[pi[masks]] = True
            s.under[pi[masks & (gap <= _UNDER_FRACTION * self.tolerance)]] = True
        # A masked sample not right under the nearer line (a bore's outline leaving its
        # end circle tangentially) keeps its ray: where it differs, either kind is right.
        s.cast = (coarse | near | s.masked) & ~s.under

    def _cast(self) -> None:
        """Rays where marked; between cast samples that differ, at every sample."""
        s = self.samples
        n = len(s.depth)
        s.hidden = np.zeros(n, bool)
        done = np.zeros(n, bool)
        todo = s.cast.copy()
        live = ~s.under
        index = np.arange(n)
        while todo.any():
            rows = np.flatnonzero(todo)
            s.hidden[rows] = self.caster.blocked(s.points3d[rows], self.direction,
                                                 self.depth_tolerance, self.deadline)
            done |= todo
            # The nearest cast sample before and after each sample on its line.
            before = np.maximum.accumulate(np.where(done, index, -1))
            after = np.minimum.accumulate(np.where(done, index, n)[::-1])[::-1]
            b, a = np.clip(before, 0, n - 1), np.clip(after, 0, n - 1)
            # A line's end may be masked and never cast: its last cast sample then holds.
            from_before = (before >= 0) & (s.line[b] == s.line)
            from_after = (after < n) & (s.line[a] == s.line)
            differ = from_before & from_after & (s.hidden[b] != s.hidden[a])
            todo = differ & ~done & live
            fill = ~done & ~differ
            s.hidden[fill & from_before] = s.hidden[b[fill & from_before]]
            only_after = fill & ~from_before & from_after
            s.hidden[only_after] = s.hidden[a[only_after]]

    def _active_grid(self) -> None:
        """The unmasked segments, for the projections' queries."""
        s = self.samples
        self._active = self._query_grid(~s.masked)
        self._shadow = self._query_grid(s.masked & ~s.under)

    def _query_grid(self, keep: np.ndarray) -> tuple | None:
        """(segment starts, their images' ends, grid) of the kept samples' segments."""
        s = self.samples
        seg = self._segments(keep)
        # Pieces seen end on are points in the view: they draw no line.
        seg = seg[np.hypot(*(s.points[seg + 1] - s.points[seg]).T) > 1e-9]
        if not len(seg):
            return None
        a, b = s.points[seg], s.points[seg + 1]
        longest = float(np.hypot(*(b - a).T).max())
        return seg, a, b, SegmentGrid(a, b, self.tolerance + longest / 2.0)

    def _pairs(self, grid: tuple | None, points: np.ndarray, along: np.ndarray):
        """(point, sample starting the segment, parameter, past a line's end) of the
        segments of ``grid`` within the tolerance of ``points``, running along them."""
        empty = np.zeros(0, np.int64)
        if grid is None:
            return empty, empty, np.zeros(0), np.zeros(0, bool)
        seg, a, b, index = grid
        found = [(pi, seg[si], t, self._past_end(seg[si], beyond)) for pi, si, t, beyond
                 in _segment_pairs(points, index, a, b, self.tolerance, along)]
        if not found:
            return empty, empty, np.zeros(0), np.zeros(0, bool)
        return tuple(np.concatenate(column) for column in zip(*found))

    def _past_end(self, seg: np.ndarray, beyond: np.ndarray) -> np.ndarray:
        """Whether points lie beyond the end of a line (not of a piece of it) along it."""
        s = self.samples
        opens = np.append(True, ~s.joined[:-1])[seg]       # the line's first piece
        closes = ~s.joined[seg + 1]                          # ... its last
        return (beyond > 1e-6) & (opens | closes)

    # -- verdicts -------------------------------------------------------------------------
    def verdicts(self, points: np.ndarray, along: np.ndarray) -> np.ndarray:
        """The oracle's :class:`Verdict` value (int array) at view-plane ``points`` (n x 2)
        on lines running along ``along`` (unit tangents, n x 2; zero: any way)."""
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        n = len(points)
        result = np.full(n, Verdict.NONE.value)
        if self._active is None or not n:
            return result
        s = self.samples
        pi, seg, t, past = self._pairs(self._active, points, along)
        if not len(pi):
            return result
        depth = (1.0 - t) * s.depth[seg] + t * s.depth[seg + 1]
        hidden = np.where(t < 0.5, s.hidden[seg], s.hidden[seg + 1])
        # Required lines first, else smooth ones; lines passing by a point first, else
        # those ending just short of it (where one line ends and another goes on).
        passing = ~past
        for rank in ("required", "passing"):
            preferred = s.required[seg] if rank == "required" else passing
            has = np.zeros(n, bool)
            has[pi[preferred]] = True
            use = preferred == has[pi]
            pi, seg, depth, hidden, passing = (pi[use], seg[use], depth[use], hidden[use],
                                               passing[use])
        front = np.full(n, -np.inf)
        np.maximum.at(front, pi, depth)
        group = depth >= front[pi] - self.depth_tolerance
        seen_visible, seen_hidden = np.zeros(n, bool), np.zeros(n, bool)
        seen_visible[pi[group & ~hidden]] = True
        seen_hidden[pi[group & hidden]] = True
        result[seen_visible] = Verdict.VISIBLE.value
        result[seen_hidden] = Verdict.HIDDEN.value
        result[seen_visible & seen_hidden] = Verdict.EITHER.value
        pi, seg, t, _ = self._pairs(self._shadow, points, along)
        hidden = np.where(t < 0.5, s.hidden[seg], s.hidden[seg + 1])
        known = result[pi] != Verdict.NONE.value
        differs = known & (hidden != (result[pi] == Verdict.HIDDEN.value))
        result[pi[differs]] = Verdict.EITHER.value
        return result

    def judge(self, curves: list[Curve] | tuple[Curve, ...]) -> ProjectionVerdict:
        """The oracle's figures for a projection's visible and hidden ``curves``."""
        spacing = self.tolerance / 2.0
        lengths, confirmed, wrong = {}, {}, []
        for kind, accepted in ((LineKind.VISIBLE, (Verdict.VISIBLE, Verdict.EITHER)),
                               (LineKind.HIDDEN, (Verdict.HIDDEN, Verdict.EITHER))):
            chosen = [c for c in curves if c.kind is kind]
            points, weights, owner, along = _pieces(chosen, spacing)
            found = self.verdicts(points, along)
            good = np.isin(found, [v.value for v in accepted])
            lengths[kind] = float(weights.sum())
            confirmed[kind] = float(weights[good].sum())
            wrong += _runs_along(points, weights, owner, ~good, [c.source for c in chosen],
                                 kind)
        missing, missed = self._missing(curves)
        wrong.sort(key=lambda d: -d.length)
        return ProjectionVerdict(
            visible_length=lengths[LineKind.VISIBLE], visible_confirmed=confirmed[LineKind.VISIBLE],
            hidden_length=lengths[LineKind.HIDDEN], hidden_confirmed=confirmed[LineKind.HIDDEN],
            missing_visible=missing[LineKind.VISIBLE], missing_hidden=missing[LineKind.HIDDEN],
            wrong=tuple(wrong[:_WORST]), missed=missed)

    def _missing(self, curves) -> tuple[dict[LineKind, float], tuple[Disagreement, ...]]:
        """Length of unmasked required model lines no drawn line of their kind covers."""
        s = self.samples
        rows = np.flatnonzero(s.required & ~s.masked)
        found = self.verdicts(s.points[rows], s.tangent[rows])
        weights = self._sample_weights()[rows]
        covered = {kind: points_covered(s.points[rows], curve_grid(
            [c for c in curves if c.kind is kind], self.tolerance), self.tolerance)
            for kind in (LineKind.VISIBLE, LineKind.HIDDEN)}
        lacking = ((found == Verdict.VISIBLE.value) & ~covered[LineKind.VISIBLE]) \
            | ((found == Verdict.HIDDEN.value) & ~covered[LineKind.HIDDEN]) \
            | ((found == Verdict.EITHER.value)
               & ~(covered[LineKind.VISIBLE] | covered[LineKind.HIDDEN]))
        # A place where a line passes behind an outline counts as visible.
        kind_of = np.where(found == Verdict.HIDDEN.value, 1, 0)
        missing = {LineKind.VISIBLE: float(weights[lacking & (kind_of == 0)].sum()),
                   LineKind.HIDDEN: float(weights[lacking & (kind_of == 1)].sum())}
        runs = []
        for kind_code, kind in ((0, LineKind.VISIBLE), (1, LineKind.HIDDEN)):
            flags = lacking & (kind_of == kind_code)
            runs += _runs_along(s.points[rows], weights, s.line[rows], flags,
                                [ln.source for ln in self.lines], kind)
        runs.sort(key=lambda d: -d.length)
        return missing, tuple(runs[:_WORST])

    def _sample_weights(self) -> np.ndarray:
        """The view-plane length each model sample stands for."""
        s = self.samples
        steps = np.hypot(*(s.points[1:] - s.points[:-1]).T) * s.joined[:-1]
        weights = np.zeros(len(s.points))
        weights[:-1] += steps / 2.0
        weights[1:] += steps / 2.0
        return weights

    def figures(self) -> dict:
        """What the oracle itself did for this view: samples, rays, masked share."""
        s = self.samples
        return {"model_samples": int(len(s.depth)), "rays": int(self.rays),
                "masked": int(s.masked.sum()), "tolerance_mm": self.tolerance,
                "depth_tolerance_mm": round(self.depth_tolerance, 6)}


def _pieces(curves: list[Curve], spacing: float) -> tuple[np.ndarray, ...]:
    """The middles of pieces at most ``spacing`` long along ``curves``, with their lengths,
    curve index and unit direction. Middles, not ends: where a drawn line ends on another,
    no sample stands on the junction, where either kind would be right."""
    samples = sample_curves(curves, spacing)
    pairs = np.flatnonzero(samples.curve[1:] == samples.curve[:-1])
    a, b = samples.points[pairs], samples.points[pairs + 1]
    return ((a + b) / 2.0, np.hypot(*(b - a).T), samples.curve[pairs], _unit(b - a))


def _runs_along(points: np.ndarray, weights: np.ndarray, owner: np.ndarray, flags: np.ndarray,
                sources: list, kind: LineKind) -> list[Disagreement]:
    """Runs of flagged samples, each on one owner (a curve or a model line)."""
    found = []
    breaks = np.append(owner[1:] != owner[:-1], True)
    # A run must not cross from one owner to the next.
    for start, stop in true_runs(flags):
        cut = np.flatnonzero(breaks[start:stop - 1]) + start + 1
        for lo, hi in zip(np.concatenate([[start], cut]), np.concatenate([cut, [stop]])):
            run = np.arange(lo, hi)
            length = float(weights[run].sum())
            if not len(run) or length <= 0.0:
                continue
            keep = run[np.linspace(0, len(run) - 1, min(len(run), _PATH_POINTS)).astype(int)]
            found.append(Disagreement(
                length=length, start=tuple(map(float, points[run[0]])),
                end=tuple(map(float, points[run[-1]])),
                middle=tuple(map(float, points[run[len(run) // 2]])),
                source=sources[int(owner[run[0]])], kind=kind, gap=math.inf,
                path=tuple(map(tuple, points[keep].tolist()))))
    return found
