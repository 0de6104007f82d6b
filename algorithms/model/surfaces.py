"""Surface geometry of the neutral model: outward normals, face domains, silhouettes.

The hidden-line core (thesis 8.2) needs three things of a face: its outward normal at a
point (to tell open faces and smooth edges), whether a point of its surface lies inside
its trimmed area (to trim silhouettes), and its silhouette, the "outline generators" of a
curved face for one viewing direction. Analytic surfaces (cylinder, cone, sphere, torus)
are handled exactly in their own parameters; other surfaces by their triangulation.

A face's domain is the region its loops bound in the surface's parameter plane (u, v);
angular parameters are unwrapped along each loop, and a point is inside when a ray in
+v crosses the loops an odd number of times, counting the copies of the loops shifted
by whole turns (the surface is periodic in those parameters).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import expand_ranges, unit
from .brep import BRepModel, Face, SurfaceKind

__all__ = ["outward_normals", "FaceDomain", "face_domain", "silhouettes", "surface_frame"]

_TURN = 2.0 * np.pi
#: Loop samples this near (radians or mm) lie on one side of a rectangle in (u, v).
_FLAT = 1e-9
SILHOUETTE_SAMPLES = 240


def surface_frame(face: Face) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(origin, e1, e2, axis): an orthonormal frame of the surface, axis last."""
    origin = np.asarray(face.surface.origin, dtype=float)
    axis = unit(np.asarray(face.surface.axis, dtype=float))
    helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = unit(np.cross(axis, helper))
    e2 = np.cross(axis, e1)
    return origin, e1, e2, axis


def _cone_opening(face: Face, origin: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, float]:
    """The axis direction from the apex towards the face, and tan of the half angle."""
    towards = axis if np.dot(np.asarray(face.centroid) - origin, axis) >= 0 else -axis
    return towards, abs(np.tan(face.surface.semi_angle))


def outward_normals(face: Face, points: np.ndarray) -> np.ndarray:
    """Unit outward normals of ``face`` at surface points (n x 3)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    kind = face.kind
    if kind is SurfaceKind.PLANE:
        return np.tile(np.asarray(face.normal, dtype=float), (len(points), 1))
    sign = 1.0 if face.convex else -1.0
    origin, _, _, axis = surface_frame(face)
    offset = points - origin
    if kind is SurfaceKind.CYLINDER:
        return sign * unit(offset - np.outer(offset @ axis, axis))
    if kind is SurfaceKind.CONE:
        towards, slope = _cone_opening(face, origin, axis)
        radial = unit(offset - np.outer(offset @ towards, towards))
        return sign * unit(radial - slope * towards)
    if kind is SurfaceKind.SPHERE:
        return sign * unit(offset)
    if kind is SurfaceKind.TORUS:
        in_plane = unit(offset - np.outer(offset @ axis, axis))
        tube_centre = origin + face.surface.radius * in_plane
        return sign * unit(points - tube_centre)
    return _mesh_normals(face, points)


def _mesh_normals(face: Face, points: np.ndarray) -> np.ndarray:
    """Normals of the nearest triangle centres, oriented to the face's outward normal."""
    if face.mesh is None or len(face.mesh[1]) == 0:
        return np.tile(np.asarray(face.normal, dtype=float), (len(points), 1))
    vertices, triangles = face.mesh
    corners = vertices[triangles]
    normals = unit(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]))
    centres = corners.mean(axis=1)
    nearest_to_reference = np.argmin(np.linalg.norm(centres - np.asarray(face.normal_point),
                                                    axis=1))
    if np.dot(normals[nearest_to_reference], face.normal) < 0:
        normals = -normals
    nearest = np.argmin(((points[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2), axis=1)
    return normals[nearest]


class FaceDomain:
    """The trimmed area of a face in its parameter plane, for inside tests."""

    def __init__(self, face: Face, model: BRepModel):
        self.face = face
        self.periodic_u = face.kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE,
                                        SurfaceKind.SPHERE, SurfaceKind.TORUS)
        self.periodic_v = face.kind is SurfaceKind.TORUS
        self._frame = surface_frame(face)
        self.loops = [self._loop_polygon(loop, model) for loop in face.loops]
        self._pieces = [piece for p in self.loops for piece in self._shifted_pieces(p)]
        self._segments = np.vstack([piece.segments for piece in self._pieces]) \
            if self._pieces else np.zeros((0, 4))
        self._rectangles = _rectangles(self._pieces)

    @property
    def frame(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The surface's :func:`surface_frame`, worked out once."""
        return self._frame

    def parameters(self, points: np.ndarray) -> np.ndarray:
        """(u, v) of surface points: angle about the axis and height (or latitude)."""
        origin, e1, e2, axis = self._frame
        offset = np.asarray(points, dtype=float).reshape(-1, 3) - origin
        x, y, z = offset @ e1, offset @ e2, offset @ axis
        kind = self.face.kind
        if kind is SurfaceKind.PLANE:
            return np.c_[x, y]
        u = np.arctan2(y, x)
        if kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE):
            return np.c_[u, z]
        if kind is SurfaceKind.SPHERE:
            return np.c_[u, np.arctan2(z, np.hypot(x, y))]
        radial = np.hypot(x, y) - self.face.surface.radius
        return np.c_[u, np.arctan2(z, radial)]

    def _loop_polygon(self, loop, model: BRepModel) -> np.ndarray:
        chain = []
        for use in loop.uses:
            points = model.edge(use.edge).points
            chain.append(points[::-1] if use.reversed else points)
        points = np.vstack(chain)
        uv = self.parameters(points)
        if self.periodic_u:
            uv[:, 0] = _unwrapped_angles(uv[:, 0], self._on_axis(points))
        if self.periodic_v:
            uv[:, 1] = np.unwrap(uv[:, 1])
        return uv

    def _on_axis(self, points: np.ndarray) -> np.ndarray:
        """Which points lie on the surface's axis (a cone's apex, a sphere's poles), where
        the angle about the axis means nothing."""
        origin, _, _, axis = self._frame
        offset = points - origin
        radial = np.linalg.norm(offset - np.outer(offset @ axis, axis), axis=1)
        return radial <= 1e-9 * max(float(np.abs(offset).max()), 1.0)

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Which surface points (n x 3) lie inside the face's loops."""
        uv = self.parameters(points)
        return self.contains_uv(uv)

    def contains_uv(self, uv: np.ndarray) -> np.ndarray:
        """Which (u, v) lie inside: an odd number of loop segments cross the ray to +v.

        A closed loop changes the count's parity only for points inside it, so each loop
        (and each copy shifted by whole turns) meets only the points of its own box; a
        loop running once round the axis (a cylinder's rim) those below it. Points are
        sorted by u once, and within a loop each segment meets only the points of its u
        range: the cost follows the crossings, not points x segments.
        """
        uv = np.asarray(uv, dtype=float).reshape(-1, 2)
        if self._rectangles is not None:
            u_low, u_high, height = self._rectangles.T
            u, v = uv[:, :1], uv[:, 1:]
            above = ((u_low <= u) & (u < u_high) & (v < height)).sum(axis=1)
            return above % 2 == 1
        order = np.argsort(uv[:, 0], kind="stable")
        sorted_u = uv[order, 0]
        crossings = np.zeros(len(uv), dtype=np.int64)
        for piece in self._pieces:
            lo = np.searchsorted(sorted_u, piece.low[0], side="left")
            hi = np.searchsorted(sorted_u, piece.high[0], side="right")
            near = order[lo:hi]
            v = uv[near, 1]
            if piece.kind == "closed":
                near = near[(v >= piece.low[1]) & (v <= piece.high[1])]
            elif piece.kind == "round":
                near = near[v <= piece.high[1]]
            if len(near):
                crossings[near] += _ray_crossings(piece.segments, uv[near])
        return crossings % 2 == 1

    def _shifted_pieces(self, polygon: np.ndarray) -> list["_LoopPiece"]:
        """The loop's segments as rows (u0, v0, u1, v1), and their copies shifted by whole
        turns, one piece each."""
        start, end = polygon, np.roll(polygon, -1, axis=0)
        kind = "closed"
        if self.periodic_u and abs(polygon[-1, 0] - polygon[0, 0]) > np.pi:
            start, end = start[:-1], end[:-1]  # the closing segment jumps a whole turn
            kind = "round"
        elif self.periodic_v and abs(polygon[-1, 1] - polygon[0, 1]) > np.pi:
            kind = "open"                       # round the tube: no box bounds its effect
        u_shifts = [0.0]
        if self.periodic_u:
            low, high = polygon[:, 0].min(), polygon[:, 0].max()
            u_shifts = [k * _TURN for k in range(int(np.floor((-np.pi - high) / _TURN)),
                                                 int(np.ceil((np.pi - low) / _TURN)) + 1)]
        v_shifts = [-_TURN, 0.0, _TURN] if self.periodic_v else [0.0]
        base = np.hstack([start, end])
        pieces = []
        for du in u_shifts:
            for dv in v_shifts:
                segments = base + np.array([du, dv, du, dv])
                corners = segments.reshape(-1, 2)
                piece = _LoopPiece(segments, kind, corners.min(axis=0), corners.max(axis=0))
                if self._may_count(piece):
                    pieces.append(piece)
        return pieces

    def _may_count(self, piece: "_LoopPiece") -> bool:
        """Whether a copy of a loop can cross the ray of any point :meth:`parameters`
        gives: angles lie within half a turn of zero (a hair more, for nudged points)."""
        reach = np.pi + 1e-6
        if self.periodic_u and (piece.high[0] < -reach or piece.low[0] > reach):
            return False
        if not self.periodic_v or piece.kind == "open":
            return True
        if piece.kind == "round":
            return piece.high[1] >= -reach
        return piece.high[1] >= -reach and piece.low[1] <= reach

    def heights_inside(self, u: float) -> list[tuple[float, float]]:
        """The v intervals of the line at angle ``u`` that lie inside the face (exact)."""
        u0, v0, u1, v1 = self._segments.T
        straddles = (u0 <= u) != (u1 <= u)
        with np.errstate(divide="ignore", invalid="ignore"):
            v_at = v0 + (u - u0) / (u1 - u0) * (v1 - v0)
        crossings = np.sort(v_at[straddles]).tolist()
        return list(zip(crossings[::2], crossings[1::2]))


def _rectangles(pieces: list["_LoopPiece"]) -> np.ndarray | None:
    """(u_low, u_high, v) rows, one per height of each loop, when every loop is a
    rectangle in (u, v) or runs once round the axis at one height (a fillet ring, a half
    ring, a capped sphere), else None. A point (u, v) then crosses the loops above it
    once for every row with u_low <= u < u_high and v < v: an odd count is inside."""
    rows = []
    for piece in pieces:
        heights = _rectangle_heights(piece)
        if heights is None:
            return None
        rows += [(piece.low[0], piece.high[0], h) for h in heights]
    return np.array(rows) if rows else None


def _rectangle_heights(piece: "_LoopPiece") -> tuple[float, ...] | None:
    """(v,) of a loop once round the axis at one height v; (v0, v1) of a rectangle
    between heights v0 and v1 (each segment on one side, the top and bottom run once
    across); else None."""
    u0, v0, u1, v1 = piece.segments.T
    (low_u, low_v), (high_u, high_v) = piece.low, piece.high
    if piece.kind == "round":
        return (float(low_v),) if high_v - low_v <= _FLAT else None
    if piece.kind != "closed":
        return None
    sides = [(np.abs(v0 - level) <= _FLAT) & (np.abs(v1 - level) <= _FLAT)
             for level in (low_v, high_v)]
    ends = [(np.abs(u0 - level) <= _FLAT) & (np.abs(u1 - level) <= _FLAT)
            for level in (low_u, high_u)]
    if not np.all(sides[0] | sides[1] | ends[0] | ends[1]):
        return None
    runs = [np.abs(u1 - u0)[side & ~(ends[0] | ends[1])].sum() for side in sides]
    if any(abs(run - (high_u - low_u)) > 1e-6 for run in runs):
        return None
    return float(low_v), float(high_v)


def _unwrapped_angles(u: np.ndarray, undefined: np.ndarray) -> np.ndarray:
    """A loop's angles made continuous; at points where the angle is undefined (the
    apex, a pole) the loop runs along the apex line: the first half of each such run
    keeps the angle it came with, the second half takes the one it leaves with.

    Across the apex the angle may jump by anything (half a turn on a half cone), so each
    stretch after an apex is shifted by the whole turns that close the loop: a loop
    through the apex returns along the apex line and makes no net turn."""
    defined = np.flatnonzero(~undefined)
    if len(defined) == 0 or len(defined) == len(u):
        return np.unwrap(u)
    result = np.empty_like(u)
    result[defined] = np.unwrap(u[defined])
    gaps = np.flatnonzero(np.diff(defined) > 1) + 1     # stretches begin after an apex
    for start in defined[gaps]:
        turns = np.round((result[defined[-1]] - result[defined[0]]) / _TURN)
        result[start:] -= turns * _TURN
    for start, stop in _runs(undefined):
        before = result[start - 1] if start > 0 else result[defined[-1]]
        after = result[stop] if stop < len(u) else result[defined[0]]
        middle = (start + stop + 1) // 2
        result[start:middle], result[middle:stop] = before, after
    return result


@dataclass(frozen=True)
class _LoopPiece:
    """One loop of a face domain (or a copy shifted by whole turns) and its box.

    ``kind``: "closed" (a ring of segments: only points in its box can be inside it),
    "round" (once round the axis: it counts for the points below it), "open" (round the
    tube of a torus: it counts for every point of its u range).
    """

    segments: np.ndarray
    kind: str
    low: np.ndarray
    high: np.ndarray


def _ray_crossings(segments: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """For points (u, v) sorted by u: how many segments cross the ray from each to +v."""
    u0, v0, u1, v1 = segments.T
    sorted_u = uv[:, 0]
    # (u0 <= u) != (u1 <= u) is u in [min, max): a contiguous run of the sorted points.
    first = np.searchsorted(sorted_u, np.minimum(u0, u1), side="left")
    last = np.searchsorted(sorted_u, np.maximum(u0, u1), side="left")
    segment, point = expand_ranges(first, last - first)
    pu, pv = uv[point, 0], uv[point, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        v_at = v0[segment] + (pu - u0[segment]) / (u1[segment] - u0[segment]) \
            * (v1[segment] - v0[segment])
    return np.bincount(point[v_at > pv], minlength=len(uv))


def face_domain(face: Face, model: BRepModel) -> FaceDomain:
    return FaceDomain(face, model)


def _candidate_outlines(face: Face, direction: np.ndarray,
                        domain: FaceDomain) -> list[np.ndarray]:
    """3D curves where normal . d = 0: for cylinders and cones the generators already
    trimmed to the face (two points each); for spheres and tori samples of the whole
    outline on the untrimmed surface."""
    origin, e1, e2, axis = domain.frame
    d1, d2, da = direction @ e1, direction @ e2, direction @ axis
    theta = np.linspace(-np.pi, np.pi, SILHOUETTE_SAMPLES + 1)
    kind = face.kind
    if kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE):
        lateral = np.hypot(d1, d2)
        if lateral < 1e-9:
            return []
        slope, towards = 0.0, axis
        if kind is SurfaceKind.CONE:
            towards, slope = _cone_opening(face, origin, axis)
            da = direction @ towards
        ratio = slope * da / lateral
        if abs(ratio) > 1.0:
            return []
        base = np.arctan2(d2, d1)
        offsets = np.arccos(np.clip(ratio, -1, 1))
        sign = float(towards @ axis)
        curves = []
        for angle in (base + offsets, base - offsets):
            radial = np.cos(angle) * e1 + np.sin(angle) * e2
            u = float(np.arctan2(np.sin(angle), np.cos(angle)))
            for low, high in _union(domain.heights_inside(u + _NUDGE)
                                    + domain.heights_inside(u - _NUDGE)):
                s = np.array([low, high]) * sign
                if kind is SurfaceKind.CYLINDER:
                    curves.append(origin + np.outer(s, axis) + face.surface.radius * radial)
                else:
                    s = np.clip(s, 0.0, None)
                    curves.append(origin + np.outer(s, towards) + np.outer(s * slope, radial))
        return curves
    if kind is SurfaceKind.SPHERE:
        u = unit(np.cross(direction, e1 if abs(direction @ e1) < 0.9 else e2))
        w = np.cross(direction, u)
        r = face.surface.radius
        return [origin + r * (np.outer(np.cos(theta), u) + np.outer(np.sin(theta), w))]
    if kind is SurfaceKind.TORUS:
        return _torus_outlines(face, theta, (origin, e1, e2, axis), direction)
    return []


def _torus_outlines(face: Face, theta: np.ndarray, frame, direction) -> list[np.ndarray]:
    """Where cos(phi) (rho(theta).d) + sin(phi) (a.d) = 0: for each theta two tube angles.

    Seen nearly side-on the solution sweeps half the tube within a tiny change of theta
    (exactly side-on it is a whole tube circle at the theta where rho.d = 0); those
    jumps are filled with the tube arc at that theta.
    """
    origin, e1, e2, axis = frame
    big, small = face.surface.radius, face.surface.minor_radius
    g = (np.outer(np.cos(theta), e1) + np.outer(np.sin(theta), e2)) @ direction
    base_phi = np.unwrap(np.arctan2(-g, np.full(len(theta), axis @ direction)))
    curves = []
    jumps = np.flatnonzero(np.abs(np.diff(base_phi)) > _TUBE_JUMP)
    for offset in (0.0, np.pi):
        phi = base_phi + offset
        thetas, phis, last = [], [], 0
        for i in jumps:
            root = theta[i] - g[i] * (theta[i + 1] - theta[i]) / (g[i + 1] - g[i]) \
                if g[i + 1] != g[i] else theta[i]
            fill = np.linspace(phi[i], phi[i + 1], _TUBE_FILL)[1:-1]
            thetas += [theta[last:i + 1], np.full(len(fill), root)]
            phis += [phi[last:i + 1], fill]
            last = i + 1
        t, p = np.concatenate(thetas + [theta[last:]]), np.concatenate(phis + [phi[last:]])
        radial = np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2)
        ring = big + small * np.cos(p)
        curves.append(origin + radial * ring[:, None] + np.outer(small * np.sin(p), axis))
    return curves


_TUBE_JUMP = 0.3
_TUBE_FILL = 90


def _union(intervals: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Overlapping intervals merged."""
    merged: list[list[float]] = []
    for low, high in sorted(intervals):
        if merged and low <= merged[-1][1] + 1e-9:
            merged[-1][1] = max(merged[-1][1], high)
        else:
            merged.append([low, high])
    return [(a, b) for a, b in merged if b > a]


def silhouettes(face: Face, model: BRepModel, direction,
                domain: FaceDomain | None = None) -> list[np.ndarray]:
    """The face's outline generators seen along ``-direction``: 3D polylines on the face.

    Candidate curves on the whole surface are trimmed to the face's domain; each run
    of inside samples becomes one polyline, its ends refined by bisection onto the
    boundary. Mesh surfaces (kind other) use the triangulation's rim. ``domain`` is the
    face's :class:`FaceDomain` when the caller keeps one.
    """
    direction = unit(np.asarray(direction, dtype=float))
    if face.kind is SurfaceKind.PLANE:
        return []
    if face.kind is SurfaceKind.OTHER:
        return _mesh_silhouettes(face, direction)
    domain = domain or FaceDomain(face, model)
    if face.kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE):
        return _candidate_outlines(face, direction, domain)  # exact, already trimmed
    pieces = []  # (curve, start, stop) of each inside run
    for curve in _candidate_outlines(face, direction, domain):
        inside = _inside_either_side(domain, curve)
        pieces += [(curve, start, stop) for start, stop in _runs(inside)]
    # Bisect every run end that lies between samples onto the boundary, all at once.
    outside, inner = [], []
    for curve, start, stop in pieces:
        if start > 0:
            outside.append(curve[start - 1])
            inner.append(curve[start])
        if stop < len(curve):
            outside.append(curve[stop])
            inner.append(curve[stop - 1])
    ends = iter(_refine(domain, np.array(outside), np.array(inner)) if outside else [])
    runs = []
    for curve, start, stop in pieces:
        lo = next(ends) if start > 0 else curve[start]
        hi = next(ends) if stop < len(curve) else curve[stop - 1]
        run = np.vstack([lo, curve[start:stop], hi])
        if np.linalg.norm(run[-1] - run[0]) > 1e-9 or len(run) > 3:
            runs.append(run)
    return runs


def _inside_either_side(domain: FaceDomain, points: np.ndarray) -> np.ndarray:
    """Inside, or inside a hair away in u or v: an outline along a seam, a boundary
    generator or a tangent boundary (a fillet's rim seen end-on) still belongs to it."""
    uv = domain.parameters(points)
    nudges = np.array([(_NUDGE, 0.0), (-_NUDGE, 0.0), (0.0, _NUDGE), (0.0, -_NUDGE)])
    nudged = (uv[None, :, :] + nudges[:, None, :]).reshape(-1, 2)
    return domain.contains_uv(nudged).reshape(len(nudges), len(uv)).any(axis=0)


_NUDGE = 1e-7


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) index ranges where ``mask`` is true."""
    padded = np.r_[False, mask, False].astype(int)
    changes = np.flatnonzero(np.diff(padded))
    return list(zip(changes[::2], changes[1::2]))


def _refine(domain: FaceDomain, outside: np.ndarray, inside: np.ndarray,
            steps: int = 3, split: int = 16) -> np.ndarray:
    """Boundary points between outside and inside samples (k x 3 each): each step tests
    ``split - 1`` points between the two and keeps the piece where inside begins, so three
    steps narrow the gap 4,096-fold in three domain tests."""
    a, b = outside.copy(), inside.copy()
    fractions = np.arange(1, split) / split
    for _ in range(steps):
        trial = a[:, None, :] + fractions[None, :, None] * (b - a)[:, None, :]
        now_inside = _inside_either_side(domain, trial.reshape(-1, 3)).reshape(len(a), -1)
        # The first trial point inside (from the outside end), or b itself.
        first = np.where(now_inside.any(axis=1), now_inside.argmax(axis=1), split - 1)
        rows = np.arange(len(a))
        low = np.where((first > 0)[:, None], trial[rows, np.maximum(first - 1, 0)], a)
        high = np.where((first < split - 1)[:, None], trial[rows, np.minimum(first, split - 2)], b)
        a, b = low, high
    return b


def _mesh_silhouettes(face: Face, direction: np.ndarray) -> list[np.ndarray]:
    """Rim of a triangulated face: mesh edges between triangles facing and not facing d."""
    if face.mesh is None or len(face.mesh[1]) < 2:
        return []
    vertices, triangles = face.mesh
    corners = vertices[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    reference = np.argmin(np.linalg.norm(corners.mean(axis=1) - np.asarray(face.normal_point),
                                         axis=1))
    if np.dot(normals[reference], face.normal) < 0:
        normals = -normals
    facing = normals @ direction > 0
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]],
                                    triangles[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(triangles)), 3)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    edges, owner = edges[order], owner[order]
    same = np.all(edges[1:] == edges[:-1], axis=1)
    first, second = owner[:-1][same], owner[1:][same]
    rim = edges[:-1][same][facing[first] != facing[second]]
    return [vertices[pair] for pair in rim]
