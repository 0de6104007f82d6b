"""Depth queries for one view: is anything of the solid nearer the viewer than a point?

The thesis's 8.2 compares an Edge with every surface's projected area. Here the faces'
triangulations are projected once per view into a uniform grid on the view plane; a
query point then meets only the triangles of its grid cell, so the cost stays far below
points x faces. Triangles seen edge-on are dropped: they hide nothing.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing.views import ViewSpec
from ..geometry import expand_ranges
from ..model.brep import BRepModel

__all__ = ["DepthIndex", "ModelTriangles"]

_MAX_GRID = 1024
_COARSE_GRID = 32
_MAX_CELLS_PER_TRIANGLE = 256
_PAIRS_PER_CHUNK = 2_000_000
_BARYCENTRIC_SLACK = 1e-7


@dataclass(frozen=True)
class ModelTriangles:
    """Every face's mesh triangles in one array (t x 3 corners x 3), each wound
    counter-clockwise about its outward normal, with its face number: built once per
    model, projected once per view."""

    corners: np.ndarray
    faces: np.ndarray
    face_numbers: dict

    @classmethod
    def of(cls, model: BRepModel) -> "ModelTriangles":
        meshed = [(number, f) for number, f in enumerate(model.faces)
                  if f.mesh is not None and len(f.mesh[1])]
        corners = [_outward_wound(f) for _, f in meshed]
        return cls(np.concatenate(corners) if corners else np.zeros((0, 3, 3)),
                   np.concatenate([np.full(len(f.mesh[1]), number) for number, f in meshed])
                   if meshed else np.zeros(0, dtype=np.int64),
                   {f.id: number for number, f in enumerate(model.faces)})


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
                 margin: float = 0.0):
        self.spec = spec
        self.depth_tolerance = depth_tolerance
        self.margin = margin
        self.face_numbers = triangles.face_numbers
        basis = np.array([spec.right, spec.up], dtype=float).T
        xy = triangles.corners @ basis                      # t x 3 x 2
        z = triangles.corners @ np.asarray(spec.direction)  # t x 3
        a, b, c = xy[:, 0], xy[:, 1], xy[:, 2]
        area2 = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        scale = max(float(np.ptp(xy.reshape(-1, 2), axis=0).max()) if len(xy) else 1.0, 1e-9)
        # Only triangles facing the viewer: a line of sight from a point towards the viewer
        # that enters the (closed) solid also leaves it, through a face turned towards the
        # viewer and nearer still. Triangles seen edge-on hide nothing either.
        keep = area2 > 1e-12 * scale * scale
        self._xy, self._z, self._area2 = xy[keep], z[keep], area2[keep]
        self._face = triangles.faces[keep]
        # How squarely each triangle faces the viewer (cosine of its normal to the view):
        # depth gaps are measured square to the triangle, so that a steep triangle next
        # to a point on the curved surface it approximates does not hide the point.
        corners = triangles.corners[keep]
        self._facing = self._area2 / np.linalg.norm(
            np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
        # Slack per corner coordinate that widens each triangle by ``margin`` across each
        # side: a point on a triangle's side, within the touching tolerance, is covered.
        a, b, c = self._xy[:, 0], self._xy[:, 1], self._xy[:, 2]
        sides = np.stack([np.linalg.norm(c - b, axis=1), np.linalg.norm(a - c, axis=1),
                          np.linalg.norm(b - a, axis=1)], axis=1)
        self._slack = margin * sides / np.abs(self._area2)[:, None] + _BARYCENTRIC_SLACK
        self._build_grid()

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
        self._large = large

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
        chunk = max(1, _PAIRS_PER_CHUNK // 256)
        if len(points) > chunk:  # bound the memory of the point-triangle pairs
            return np.concatenate([self.occluded(points[i:i + chunk], own_faces[i:i + chunk])
                                   for i in range(0, len(points), chunk)])
        result = np.zeros(len(points), dtype=bool)
        if len(self._xy) == 0 or len(points) == 0:
            return result
        p2 = self.spec.project(points)
        pz = self.spec.depth(points)
        pairs = [grid.candidates(p2) for grid in self._grids]
        point_of_pair = np.concatenate([p for p, _ in pairs])
        tri = np.concatenate([t for _, t in pairs])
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
        np.logical_or.at(result, point_of_pair[nearer], True)
        return result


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
