"""Ribs and webs cut lengthwise: drawn in outside view, left out of the hatching (8.3.3).

British Standard 308 (like ISO 128-50: "ribs, webs ... cut lengthwise are not hatched")
makes an exception to the hatching of a section where the cutting plane passes
lengthwise through a rib or web: with only a little material behind the plane, hatching
the whole cut area gives a misleading impression of bulk, so the rib is shown in outside
view. Algorithm F (thesis 8.3.3) decides it with three tests on each putative rib, a face
of the solid left behind the plane:

a) it is a flat surface with its open side away from the viewing direction: the rib's far
   side, which for a plane through the rib's middle is parallel to the plane at half the
   rib's thickness behind it;
b) it lies entirely within the area cut by the section plane, so the cut face covers it;
c) its relative distance (6.4: r = (x - x_min) / (x_max - x_min), here with the section
   plane at 0 and the far end of the cut solid at 1) does not exceed the rib factor R.

A face that passes all three has its outline drawn with continuous lines instead of
hidden ones; that outline adds circuits to the graph in the section plane, which changes
the output of the cross-hatching of 8.5: the rib's region is left clear.

The rib factor. The thesis leaves R to "fine-tuning in the selection of what is a
reasonable thickness to qualify as a rib". What test (c) measures, for a rib of thickness
t cut on its mid-plane, is the half-thickness t/2 over the depth L of the cut solid behind
the plane; when the plane is the part's middle plane L is half the part's width W along
the view, so r = t / W. R = 0.2 lets a rib up to a fifth of the part's width qualify.
Design rules for cast and moulded parts make a rib half to three quarters as thick as the
wall it stiffens, and those walls are a small share of the part, so real ribs come well
under it: the ribbed bracket's 8 mm rib across an 80 mm part has r = 0.1, half the limit.
A web, boss or wall a quarter of the part's width or thicker (r >= 0.25) is bulk that the
hatching should show, and fails.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..drawing.primitives import Arc, Line, LineKind
from ..drawing.views import ViewSpec
from ..geometry import perpendicular, unit
from ..model.brep import BRepModel, Face, SurfaceKind

__all__ = ["RIB_FACTOR", "RibCandidate", "RibFinding", "find_ribs", "face_outline"]

#: R of 8.3.3: the largest relative distance behind the section plane of a rib's far face
#: (see the module docstring for the choice).
RIB_FACTOR = 0.2
#: The points tested along outlines, per extent of the part in the view.
_SAMPLES_PER_EXTENT = 200


@dataclass(frozen=True)
class RibCandidate:
    """One putative rib of 8.3.3: the face, the evidence of tests (a), (b) and (c), and its
    outline in view coordinates (its loops as continuous lines); ``junctions`` are the
    outline lines inside the cut area, where the rib meets hatched material."""

    face: str
    tests: dict
    outline: tuple[tuple[Line, ...], ...]
    junctions: tuple[Line, ...]

    @property
    def failed(self) -> tuple[str, ...]:
        """The tests failed, by their letter in 8.3.3."""
        return tuple(name for name, evidence in self.tests.items() if not evidence["passed"])

    def as_dict(self) -> dict:
        """The evidence as plain data for the report."""
        return {"face": self.face, "rib": not self.failed, "tests": self.tests,
                "failed": list(self.failed),
                "junction_lines": len(self.junctions),
                "junction_length": round(float(sum(l.length() for l in self.junctions)), 6)}


@dataclass(frozen=True)
class RibFinding:
    """The ribs of one section (8.3.3) and the putative ribs rejected, at rib factor R."""

    rib_factor: float
    found: tuple[RibCandidate, ...] = ()
    rejected: tuple[RibCandidate, ...] = ()

    def outline_loops(self) -> list[list[Line]]:
        """The ribs' outlines as loops: the circuits 8.3.3 adds to the section's graph,
        which the hatching of 8.5 leaves clear."""
        return [list(loop) for rib in self.found for loop in rib.outline]

    def junction_lines(self) -> list[Line]:
        """The outline lines between the ribs and the hatched material, drawn continuous."""
        return [line for rib in self.found for line in rib.junctions]

    def records(self) -> tuple[dict, ...]:
        """The evidence of every putative rib as plain data, the ribs first."""
        return tuple(candidate.as_dict() for candidate in self.found + self.rejected)


def find_ribs(model: BRepModel, spec: ViewSpec, plane_depth: float, cut_loops: list[list],
              rib_factor: float = RIB_FACTOR, tolerance: float | None = None) -> RibFinding:
    """8.3.3: the ribs of the section whose cut solid is ``model``, seen by ``spec``, cut by
    the plane at ``plane_depth`` along ``spec.direction``, whose cut faces are the closed
    ``cut_loops`` (Lines and Arcs in view coordinates, holes included).

    Every face that shows as an area in the view, the cut faces excepted, is a putative
    rib and takes the three tests; those passing all of them are the ribs. ``tolerance``
    (view mm) is how near a point may lie to a boundary to count as on it; by default the
    kernel's tolerance or the edges' sampling, whichever is coarser. A plane whose normal
    is square to the view within the model's angular tolerance is seen edge-on."""
    d = unit(spec.direction)
    points = np.concatenate([e.points for e in model.edges])
    extent = float(np.ptp(spec.project(points), axis=0).max())
    tol = tolerance if tolerance is not None else _tolerance(model, extent)
    cut_segments = _segments(cut_loops, chord_error=tol / 4)
    step = extent / _SAMPLES_PER_EXTENT
    cut_depth = plane_depth - float((points @ d).min())
    if cut_depth <= tol:
        raise ValueError("the cut solid has no depth behind the section plane")
    found, rejected = [], []
    for face in _putative_ribs(model, d, plane_depth, tol):
        outline = face_outline(model, face.id, spec)
        outline_segments = _segments([list(loop) for loop in outline], chord_error=tol)
        tests = {
            "a": _flat_with_open_side_away(face, d, model.tolerances.angular),
            "b": _within_cut_area(outline_segments, cut_segments, step, tol),
            "c": _relative_distance(_face_points(model, face), d, plane_depth, cut_depth,
                                    rib_factor),
        }
        candidate = RibCandidate(face.id, tests, outline,
                                 _junctions(outline, cut_segments, tol))
        (rejected if candidate.failed else found).append(candidate)
    return RibFinding(rib_factor, tuple(found), tuple(rejected))


def face_outline(model: BRepModel, face_id: str, spec: ViewSpec) -> tuple[tuple[Line, ...], ...]:
    """A face's loops in view coordinates, each a closed run of continuous lines along its
    edges' samples (8.3.3: the rib's outline converted to continuous edges)."""
    loops = []
    for loop in model.face(face_id).loops:
        lines = []
        for use in loop.uses:
            edge = model.edge(use.edge)
            seen = spec.project(edge.points[::-1] if use.reversed else edge.points)
            lines += [Line(tuple(map(float, a)), tuple(map(float, b)), LineKind.VISIBLE, edge.id)
                      for a, b in zip(seen, seen[1:]) if np.linalg.norm(b - a) > 0]
        loops.append(tuple(lines))
    return tuple(loops)


def _tolerance(model: BRepModel, extent: float) -> float:
    """How near a boundary counts as on it: the model's linear tolerance (ten kernel
    tolerances), the chords the curved edges are sampled by, or a millionth of the
    section, whichever is coarsest."""
    return max(model.tolerances.at_scale(extent), 2 * model.mesh_deflection)


def _putative_ribs(model: BRepModel, d: np.ndarray, plane_depth: float, tol: float):
    """8.3.3's putative ribs: the cut solid's faces that show as an area in the view (not
    planes seen edge-on) and are not the cut faces on the section plane."""
    for face in model.faces:
        if face.kind is SurfaceKind.PLANE:
            along = float(np.dot(face.normal, d))
            if perpendicular(face.normal, d, model.tolerances.angular):
                continue
            if along > 0 and abs(float(np.dot(face.normal_point, d)) - plane_depth) <= tol:
                continue
        yield face


def _face_points(model: BRepModel, face: Face) -> np.ndarray:
    return np.concatenate([model.edge(e).points for e in face.edge_ids()])


def _flat_with_open_side_away(face: Face, d: np.ndarray, edge_on: float) -> dict:
    """Test (a) of 8.3.3: a plane whose outward normal (its open side, 8.2) points away
    from the viewer, not seen edge-on (square to the view within ``edge_on`` radians)."""
    along = float(np.dot(face.normal, d))
    return {"surface": face.kind.value, "normal_along_view": round(along, 6),
            "passed": face.kind is SurfaceKind.PLANE and along < -math.sin(edge_on)}


def _within_cut_area(outline: np.ndarray, cut: np.ndarray, step: float, tol: float) -> dict:
    """Test (b) of 8.3.3: the face's projected region lies within the cut area. Beside
    every sample of the face's outline, just inside the face, the point must lie in the
    cut area; and no sample of the cut area's boundary may lie inside the face (a hole of
    the cut area over the face)."""
    points, normals = _samples_along(outline, step)
    beside = [points + 3 * tol * normals, points - 3 * tol * normals]
    inner = np.where(_inside(beside[0], outline)[:, None], beside[0], beside[1])
    outside = ~(_inside(inner, cut) | (_distance_to(inner, cut) <= tol))
    cut_points, _ = _samples_along(cut, step)
    covered = _inside(cut_points, outline) & (_distance_to(cut_points, outline) > tol)
    return {"outline_points": len(points), "outline_points_outside": int(outside.sum()),
            "cut_boundary_points_inside": int(covered.sum()),
            "passed": not outside.any() and not covered.any()}


def _relative_distance(points: np.ndarray, d: np.ndarray, plane_depth: float,
                       cut_depth: float, rib_factor: float) -> dict:
    """Test (c) of 8.3.3: the relative distance of the face's farthest point, the section
    plane at 0 and the far end of the cut solid at 1, is at most the rib factor."""
    behind = plane_depth - float((points @ d).min())
    r = behind / cut_depth
    return {"depth_behind_plane": round(behind, 6), "cut_depth": round(cut_depth, 6),
            "relative_distance": round(r, 6), "rib_factor": rib_factor,
            "passed": r <= rib_factor}


def _junctions(outline, cut: np.ndarray, tol: float) -> tuple[Line, ...]:
    """The outline lines whose middles lie inside the cut area, off its boundary: where
    the rib meets material that is hatched (the rest run along the cut face's outline)."""
    lines = [line for loop in outline for line in loop]
    if not lines:
        return ()
    middles = np.array([np.add(l.start, l.end) / 2 for l in lines])
    inside = _inside(middles, cut) & (_distance_to(middles, cut) > tol)
    return tuple(line for line, keep in zip(lines, inside) if keep)


def _segments(loops: list[list], chord_error: float) -> np.ndarray:
    """The loops' edges as straight segments (m x 2 x 2); arcs by chords that stray from
    them by at most ``chord_error``."""
    segments = []
    for edge in (e for loop in loops for e in loop):
        if isinstance(edge, Line):
            segments.append((edge.start, edge.end))
        elif isinstance(edge, Arc):
            points = _arc_points(edge, chord_error)
            segments += list(zip(points, points[1:]))
        else:
            raise TypeError(f"a section loop holds lines and arcs, not {type(edge).__name__}")
    return np.array(segments, dtype=float).reshape(-1, 2, 2)


def _arc_points(arc: Arc, chord_error: float) -> list:
    """Points along an arc, close enough that no chord strays by more than ``chord_error``."""
    span = 2 * math.acos(max(-1.0, 1 - chord_error / arc.radius))
    count = max(2, math.ceil(math.radians(arc.sweep_deg) / span))
    return [arc.point_at(arc.start_deg + arc.sweep_deg * k / count) for k in range(count + 1)]


def _samples_along(segments: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Points along the segments at most ``step`` apart, at the middles of equal pieces
    (so never at a corner), with each segment's unit normal."""
    points, normals = [], []
    for a, b in segments:
        length = float(np.linalg.norm(b - a))
        if length == 0:
            continue
        count = max(1, math.ceil(length / step))
        t = (np.arange(count) + 0.5) / count
        points.append(a + t[:, None] * (b - a))
        normals.append(np.tile([(a - b)[1] / length, (b - a)[0] / length], (count, 1)))
    if not points:
        return np.zeros((0, 2)), np.zeros((0, 2))
    return np.concatenate(points), np.concatenate(normals)


def _inside(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Whether each point lies in the region the closed segments bound, by the even-odd
    rule (holes and islands alike): a ray to +u crosses the boundary an odd number of times."""
    p = points[:, None, :]
    a, b = segments[None, :, 0, :], segments[None, :, 1, :]
    straddles = (a[..., 1] > p[..., 1]) != (b[..., 1] > p[..., 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        u = a[..., 0] + (p[..., 1] - a[..., 1]) * (b[..., 0] - a[..., 0]) / (b[..., 1] - a[..., 1])
    return (straddles & (u > p[..., 0])).sum(axis=1) % 2 == 1


def _distance_to(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Each point's distance to the nearest of the segments."""
    a = segments[None, :, 0, :]
    ab = segments[None, :, 1, :] - a
    ap = points[:, None, :] - a
    length2 = np.maximum((ab ** 2).sum(axis=-1), 1e-300)
    t = np.clip((ap * ab).sum(axis=-1) / length2, 0.0, 1.0)
    return np.linalg.norm(ap - t[..., None] * ab, axis=-1).min(axis=1)
