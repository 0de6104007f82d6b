"""Depth queries for one view: is anything of the solid nearer the viewer than a point?

The thesis's 8.2 compares an Edge with every surface's projected area. Here the faces'
triangulations are projected once per view and a query point meets only the triangles
whose box holds it, so the cost stays far below points x faces. Triangles seen edge-on
are dropped: they hide nothing.

Two ways find those triangles. Asked many times in one view (Algorithms B and D sample
faces' Nodes), the triangles are listed once per cell of a grid on the view plane. Asked
once (the hidden-line core's span middles: a few thousand points against a hundred
thousand triangles), listing every triangle per cell would cost more than the queries;
instead the points are sorted into rows, and each triangle meets the points of the rows
its box spans whose x lies within it (``_sweep_pairs``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing.views import ViewSpec
from ..geometry import expand_ranges
from ..model.brep import BRepModel

__all__ = ["DepthIndex", "ModelTriangles"]

_MAX_GRID = 1024
_MAX_ROWS = 4096
#: Triangles spanning at least this many more rows are clipped to each row.
_CLIPPED_ROWS = 2
_COARSE_GRID = 32
_MAX_CELLS_PER_TRIANGLE = 256
_PAIRS_PER_CHUNK = 2_000_000
_BARYCENTRIC_SLACK = 1e-7


@dataclass(frozen=True)
class ModelTriangles:
    """Every face's mesh triangles in one array (t x 3 corners x 3), each wound
    counter-clockwise about its outward normal, with its face number and its normal
    (twice its area long): built once per model, projected once per view."""

    corners: np.ndarray
    faces: np.ndarray
    face_numbers: dict
    normals: np.ndarray
    extent: float

    @classmethod
    def of(cls, model: BRepModel) -> "ModelTriangles":
        meshed = [(number, f) for number, f in enumerate(model.faces)
                  if f.mesh is not None and len(f.mesh[1])]
        corners = np.concatenate([_outward_wound(f) for _, f in meshed]) if meshed \
            else np.zeros((0, 3, 3))
        normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        extent = float(np.ptp(corners.reshape(-1, 3), axis=0).max()) if len(corners) else 1.0
        return cls(corners,
                   np.concatenate([np.full(len(f.mesh[1]), number) for number, f in meshed])
                   if meshed else np.zeros(0, dtype=np.int64),
                   {f.id: number for number, f in enumerate(model.faces)}, normals, extent)


def _outward_wound(face) -> np.ndarray:
    """The face's triangles (k x 3 x 3), reversed if the mesh winds them inwards: one mesh
    winds all its triangles alike, so the triangle nearest the face's reference point
    decides against the face's outward normal there."""
    corners = face.mesh[0][face.mesh[1]]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    nearest = np.argmin(np.linalg.norm(corners.mean(axis=1) - np.asarray(face.normal_point),
                                       axis=1))
    return corners[:, ::-1] if np.dot(normals[nearest], face.normal) < 0 else corners


class DepthIndex:
    """Projected triangles of a model in one view, bucketed in a grid."""

    def __init__(self, triangles: ModelTriangles, spec: ViewSpec, depth_tolerance: float,
                 margin: float = 0.0, repeated: bool = True):
        self.spec = spec
        self.repeated = repeated
        self.depth_tolerance = depth_tolerance
        self.margin = margin
        self.face_numbers = triangles.face_numbers
        # Twice each triangle's area seen in the view, positive when it faces the viewer.
        area2 = triangles.normals @ np.cross(spec.right, spec.up)
        scale = max(triangles.extent, 1e-9)
        # Only triangles facing the viewer: a line of sight from a point towards the viewer
        # that enters the (closed) solid also leaves it, through a face turned towards the
        # viewer and nearer still. Triangles seen edge-on hide nothing either.
        keep = np.flatnonzero(area2 > 1e-12 * scale * scale)
        corners = triangles.corners[keep]
        self._xy = corners @ np.array([spec.right, spec.up], dtype=float).T   # t x 3 x 2
        self._z = corners @ np.asarray(spec.direction, dtype=float)           # t x 3
        self._area2 = area2[keep]
        self._face = triangles.faces[keep]
        # How squarely each triangle faces the viewer (cosine of its normal to the view):
        # depth gaps are measured square to the triangle, so that a steep triangle next
        # to a point on the curved surface it approximates does not hide the point.
        self._facing = self._area2 / np.linalg.norm(triangles.normals[keep], axis=1)
        # Slack per corner coordinate that widens each triangle by ``margin`` across each
        # side: a point on a triangle's side, within the touching tolerance, is covered.
        a, b, c = self._xy[:, 0], self._xy[:, 1], self._xy[:, 2]
        sides = np.stack([np.linalg.norm(c - b, axis=1), np.linalg.norm(a - c, axis=1),
                          np.linalg.norm(b - a, axis=1)], axis=1)
        self._slack = margin * sides / np.abs(self._area2)[:, None] + _BARYCENTRIC_SLACK
        # The nearest depth a point within the widened triangle can take (corners'
        # weights may fall below zero by the slack).
        z_low, z_high = self._z.min(axis=1), self._z.max(axis=1)
        self._nearest = z_high + (z_high - z_low) * self._slack.sum(axis=1)
        self._low = self._xy.min(axis=1) - margin
        self._high = self._xy.max(axis=1) + margin
        self._grids: list[_Grid] | None = None

    def _build_grid(self) -> None:
        """A fine grid for ordinary triangles and a coarse one for long slivers (a plane's
        fan triangles seen slanting), which would otherwise fill every cell of their box."""
        xy = self._xy
        size = int(np.clip(np.sqrt(len(xy)) * 2, 1, _MAX_GRID))
        fine = _Grid(xy, np.arange(len(xy)), size, self.margin)
        large = fine.rejected
        self._grids = [fine]
        if len(large):
            self._grids.append(_Grid(xy, large, _COARSE_GRID, self.margin))

    def occluded(self, points: np.ndarray, own_faces: np.ndarray | None = None) -> np.ndarray:
        """For model points (n x 3): True where the solid lies nearer the viewer.

        ``own_faces`` (n x 2 face numbers, -1 for none) are the faces each point lies on.
        A curved face hides its own far side (the back of a cylinder's base circle), but
        its triangles are not widened for the point: widened, an edge-on triangle next to
        the face's own outline or edge would hide it.
        """
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        if own_faces is None:
            own_faces = np.full((len(points), 2), -1)
        result = np.zeros(len(points), dtype=bool)
        if len(self._xy) == 0 or len(points) == 0:
            return result
        p2 = self.spec.project(points)
        pz = self.spec.depth(points)
        if self.repeated:
            if self._grids is None:
                self._build_grid()
            chunk = max(1, _PAIRS_PER_CHUNK // 256)  # bound the memory of the pairs
            batches = [[grid.candidates(p2[i:i + chunk]) for grid in self._grids]
                       for i in range(0, len(points), chunk)]
            batches = [(np.concatenate([p for p, _ in pairs]) + i,
                        np.concatenate([t for _, t in pairs]))
                       for i, pairs in zip(range(0, len(points), chunk), batches)]
        else:
            batches = _sweep_pairs(self._xy, self._low, self._high, p2, self.margin)
        for point_of_pair, tri in batches:
            self._judge(p2, pz, own_faces, point_of_pair, tri, result)
        return result

    def _judge(self, p2, pz, own_faces, point_of_pair, tri, result) -> None:
        """Mark in ``result`` the points of the pairs whose triangle covers them nearer
        the viewer by more than the depth tolerance."""
        # A triangle whose nearest reach is not ahead of the point by the tolerance cannot
        # hide it (gaps shrink square to the triangle): most layers behind a point go here.
        ahead = self._nearest[tri] - pz[point_of_pair] > self.depth_tolerance
        point_of_pair, tri = point_of_pair[ahead], tri[ahead]
        a, b, c = self._xy[tri, 0], self._xy[tri, 1], self._xy[tri, 2]
        p = p2[point_of_pair]
        area2 = self._area2[tri]
        u = ((b[:, 0] - p[:, 0]) * (c[:, 1] - p[:, 1]) - (c[:, 0] - p[:, 0]) * (b[:, 1] - p[:, 1]))
        v = ((c[:, 0] - p[:, 0]) * (a[:, 1] - p[:, 1]) - (a[:, 0] - p[:, 0]) * (c[:, 1] - p[:, 1]))
        u, v = u / area2, v / area2
        w = 1.0 - u - v
        foreign = (self._face[tri] != own_faces[point_of_pair, 0]) & \
            (self._face[tri] != own_faces[point_of_pair, 1])
        slack = np.where(foreign[:, None], self._slack[tri], _BARYCENTRIC_SLACK)
        inside = (u >= -slack[:, 0]) & (v >= -slack[:, 1]) & (w >= -slack[:, 2])
        zt = self._z[tri]
        depth = u * zt[:, 0] + v * zt[:, 1] + w * zt[:, 2]
        gap = (depth - pz[point_of_pair]) * self._facing[tri]
        nearer = inside & (gap > self.depth_tolerance)
        result[point_of_pair[nearer]] = True


def _sweep_pairs(xy: np.ndarray, low: np.ndarray, high: np.ndarray, p2: np.ndarray,
                 margin: float):
    """(point, triangle) pairs, in batches of bounded size, of the view points ``p2`` that
    may lie in the triangles ``xy`` widened by ``margin`` (their boxes ``low``, ``high``):
    the points sorted in rows and by x within a row, each triangle meets the run of each
    row it spans whose x lies within the part of the triangle in that row. A sliver
    slanting across the view meets only the points along it, not those of its box."""
    p_low, p_high = p2.min(axis=0), p2.max(axis=0)
    near = np.flatnonzero(np.all((low <= p_high) & (high >= p_low), axis=1))
    rows = int(np.clip(4 * np.sqrt(len(p2)), 1, _MAX_ROWS))
    height = max(float(p_high[1] - p_low[1]), 1e-9) / rows * (1 + 1e-9)
    width = float(p_high[0] - p_low[0]) + 1.0   # a row's keys lie below the next row's
    point_row = np.minimum(((p2[:, 1] - p_low[1]) / height).astype(np.int64), rows - 1)
    keys = point_row * width + (p2[:, 0] - p_low[0])
    order = np.argsort(keys, kind="stable")
    keys = keys[order]
    first_row = np.maximum(np.floor((low[near, 1] - p_low[1]) / height), 0).astype(np.int64)
    last_row = np.minimum(np.floor((high[near, 1] - p_low[1]) / height), rows - 1) \
        .astype(np.int64)
    spans, row = expand_ranges(first_row, last_row - first_row + 1)
    x0, x1 = low[near[spans], 0], high[near[spans], 0]
    # A triangle over a few rows meets little more than itself in its box; one over many
    # (a sliver) is clipped to each row.
    tall = np.flatnonzero((last_row - first_row)[spans] >= _CLIPPED_ROWS)
    band = p_low[1] + row[tall] * height
    x_low, x_high = _x_range_in_band(xy[near[spans[tall]]], band - margin,
                                     band + height + margin)
    x0[tall] = np.maximum(x_low - margin, x0[tall])
    x1[tall] = np.minimum(x_high + margin, x1[tall])
    x0, x1 = np.maximum(x0 - p_low[0], 0.0), np.minimum(x1 - p_low[0], width - 1.0)
    start = np.searchsorted(keys, row * width + x0, side="left")
    # A triangle may miss a row its box spans (then x1 < x0): no points.
    counts = np.maximum(np.searchsorted(keys, row * width + x1, side="right") - start, 0)
    # Batches of whole spans, each with about _PAIRS_PER_CHUNK pairs at most.
    bounds = np.searchsorted(np.cumsum(counts), np.arange(1, counts.sum() // _PAIRS_PER_CHUNK
                                                          + 1) * _PAIRS_PER_CHUNK)
    for piece in np.split(np.arange(len(spans)), bounds):
        span_of_pair, slot = expand_ranges(start[piece], counts[piece])
        yield order[slot], near[spans[piece][span_of_pair]]


def _x_range_in_band(corners: np.ndarray, bottom: np.ndarray, top: np.ndarray):
    """The x range of each triangle (k x 3 x 2) where it lies between heights ``bottom``
    and ``top`` (per triangle): the ends of its sides clipped to the band."""
    start, end = corners, np.roll(corners, -1, axis=1)
    dy = end[:, :, 1] - start[:, :, 1]
    level = dy == 0
    with np.errstate(divide="ignore", invalid="ignore"):
        t_bottom = (bottom[:, None] - start[:, :, 1]) / dy
        t_top = (top[:, None] - start[:, :, 1]) / dy
    inside_band = (start[:, :, 1] >= bottom[:, None]) & (start[:, :, 1] <= top[:, None])
    # A level side lies wholly in the band or wholly outside it (then t0 > t1).
    t0 = np.where(level, np.where(inside_band, 0.0, 1.0),
                  np.clip(np.minimum(t_bottom, t_top), 0, 1))
    t1 = np.where(level, np.where(inside_band, 1.0, 0.0),
                  np.clip(np.maximum(t_bottom, t_top), 0, 1))
    meets = t0 <= t1
    dx = end[:, :, 0] - start[:, :, 0]
    x0, x1 = start[:, :, 0] + t0 * dx, start[:, :, 0] + t1 * dx
    return (np.where(meets, np.minimum(x0, x1), np.inf).min(axis=1),
            np.where(meets, np.maximum(x0, x1), -np.inf).max(axis=1))


class _Grid:
    """Triangles (``members`` of ``xy``) listed per cell of a ``size`` x ``size`` grid.

    Triangles whose box would cover more than ``_MAX_CELLS_PER_TRIANGLE`` cells are left
    out and named in ``rejected``, unless the grid is already coarse.
    """

    def __init__(self, xy: np.ndarray, members: np.ndarray, size: int, margin: float):
        self.size = size
        self.rejected = np.zeros(0, dtype=np.int64)
        if len(members) == 0:
            self.origin, self.cell = np.zeros(2), 1.0
            self.starts, self.members = np.zeros(size * size + 1, dtype=np.int64), members
            return
        corners = xy[members]
        low = corners.reshape(-1, 2).min(axis=0) - margin
        high = corners.reshape(-1, 2).max(axis=0) + margin
        self.origin = low
        self.cell = max(float((high - low).max()), 1e-9) / size * (1 + 1e-9)
        c0 = np.floor((corners.min(axis=1) - margin - low) / self.cell).astype(np.int64)
        c1 = np.minimum(np.floor((corners.max(axis=1) + margin - low) / self.cell)
                        .astype(np.int64), size - 1)
        nx, ny = c1[:, 0] - c0[:, 0] + 1, c1[:, 1] - c0[:, 1] + 1
        counts = nx * ny
        if size > _COARSE_GRID:
            too_big = counts > _MAX_CELLS_PER_TRIANGLE
            self.rejected = members[too_big]
            counts = np.where(too_big, 0, counts)
        index, local = expand_ranges(np.zeros(len(counts)), counts)
        keys = (c0[index, 1] + local // nx[index]) * size + c0[index, 0] + local % nx[index]
        order = np.argsort(keys, kind="stable")
        self.members = members[index[order]]
        self.starts = np.searchsorted(keys[order], np.arange(size * size + 1))

    def candidates(self, p2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(point index, triangle index) pairs of the points' cells."""
        cell = np.floor((p2 - self.origin) / self.cell).astype(np.int64)
        query = np.flatnonzero(np.all((cell >= 0) & (cell < self.size), axis=1))
        keys = cell[query, 1] * self.size + cell[query, 0]
        starts = self.starts[keys]
        rows, slots = expand_ranges(starts, self.starts[keys + 1] - starts)
        return query[rows], self.members[slots]
