"""The draughting history as records in the canonical form of the thesis (10.1, Table 10.2).

SUPERMODEL stored each draughting operation as (menu item, option, cursor address, first
real, second real) because the parameters a designer types are the ones a draughtsman
dimensions (hypothesis 10.1.1), and some routines imply more than they state: a rotation
a pitch circle, a translation a pitch line, the parallel and perpendicular routines
parallelism and squareness, scaling concentricity (10.1). A CAD feature tree is the same
record in other words; this module holds the record and the CAD-free rules that read it:
which sketch curves a constraint governs, the transformations of a pattern, and when two
surfaces are one.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..geometry import (
    Tolerances,
    coaxial,
    distance_to_line,
    parallel,
    perpendicular,
    same_surface,
    unit,
)
from .brep import Face, Surface, SurfaceKind

__all__ = [
    "HistoryRecord", "IMPLIED", "NO_GEOMETRY", "WHOLE_CURVE", "START", "END", "CENTRE",
    "PRIMITIVE_DIMENSIONS", "SketchCurve", "SketchReach", "HoleFaces", "sketch_reach",
    "constraint_value", "sketch_element_name", "surfaces_coincide", "share_an_axis",
    "primitive_faces", "planes_square_to", "planes_in", "planes_through", "coaxial_faces",
    "end_faces", "hole_faces", "polar_pattern_matrices", "linear_pattern_matrices",
    "mirror_matrices", "compose_transformations",
]

Point2 = tuple[float, float]
Vector3 = tuple[float, float, float]

#: What an operation implies beyond its numbers (10.1).
IMPLIED: dict[str, tuple[str, ...]] = {
    "PolarPattern": ("pitch circle", "equal spacing"),
    "LinearPattern": ("pitch line", "equal spacing"),
    "Mirrored": ("symmetry",),
    "Scaled": ("concentric",),
    "Symmetric": ("symmetry",),
    "Perpendicular": ("square",),
    "Parallel": ("parallel",),
    "Tangent": ("tangency",),
    "Equal": ("equal size",),
    "Revolution": ("concentric",),
    "Groove": ("concentric",),
}

#: The faces each dimension of a Part primitive governs: planes square to a local axis
#: (``x``, ``y``, ``z``), planes through the z axis (``around``: the ends of a part turn),
#: or the faces of a surface kind.
PRIMITIVE_DIMENSIONS: dict[str, dict[str, str]] = {
    "Box": {"Length": "x", "Width": "y", "Height": "z"},
    "Cylinder": {"Radius": "cylinder", "Height": "z", "Angle": "around"},
    "Cone": {"Radius1": "cone", "Radius2": "cone", "Height": "z", "Angle": "around"},
    "Sphere": {"Radius": "sphere"},
    "Torus": {"Radius1": "torus", "Radius2": "torus"},
}

#: FreeCAD's sketch point positions (Sketcher::PointPos) and reserved geometry indices.
WHOLE_CURVE, START, END, CENTRE = 0, 1, 2, 3
H_AXIS, V_AXIS, NO_GEOMETRY = -1, -2, -2000
_POSITION_NAMES = {START: ".start", END: ".end", CENTRE: ".centre"}


@dataclass(frozen=True)
class HistoryRecord:
    """One draughting operation (Table 10.2) and where it lives in the CAD model.

    ``operation`` is the routine (the menu item: ``Pad``, ``Radius``, ``PolarPattern``),
    ``option`` its variant (``TwoLengths``, ``ThroughAll``, a thread size), ``reference``
    what it was applied to (the cursor address: a sketch, an axis, sketch elements),
    ``value1``/``value2`` the numbers typed (mm, degrees, counts). ``source_object`` and
    ``source_property`` name the FreeCAD object and property to edit; ``faces`` and
    ``edges`` the final solid's elements the record governs; ``implied`` what it implies.
    """

    operation: str
    option: str
    reference: str
    value1: float
    value2: float
    source_object: str
    source_property: str
    faces: tuple[str, ...] = ()
    edges: tuple[str, ...] = ()
    implied: tuple[str, ...] = ()

    def as_dict(self) -> dict:
        """The record for report.json."""
        return {"operation": self.operation, "option": self.option,
                "reference": self.reference, "value1": self.value1, "value2": self.value2,
                "source_object": self.source_object, "source_property": self.source_property,
                "faces": list(self.faces), "edges": list(self.edges),
                "implied": list(self.implied)}


@dataclass(frozen=True)
class SketchCurve:
    """A sketch curve in sketch coordinates: ``kind`` is line, circle, arc or other."""

    kind: str
    start: Point2
    end: Point2
    centre: Point2 | None = None


@dataclass(frozen=True)
class SketchReach:
    """What a sketch constraint governs once the sketch is swept into a solid.

    ``curves``: sketch curves whose swept faces it sets; ``centres``: points whose
    concentric faces (a boss, a hole drilled there) it sets; ``corner``: it sets the
    edges where the curves' faces meet (swept from a point), not the faces themselves;
    ``implied``: what the constraint implies (10.1).
    """

    curves: tuple[int, ...] = ()
    centres: tuple[Point2, ...] = ()
    corner: bool = False
    implied: tuple[str, ...] = ()


def sketch_element_name(geometry: int, position: int) -> str:
    """The Sketcher's name of a constraint's reference: ``Edge2.end``, ``RootPoint``."""
    if geometry == H_AXIS:
        return "RootPoint" if position == START else "H_Axis"
    if geometry == V_AXIS:
        return "V_Axis"
    base = f"Edge{geometry + 1}" if geometry >= 0 else f"ExternalEdge{-geometry - 2}"
    return base + _POSITION_NAMES.get(position, "")


def sketch_reach(kind: str, references: list[tuple[int, int]],
                 curves: list[SketchCurve], tolerance: float = 1e-6) -> SketchReach:
    """The sketch elements a constraint of ``kind`` on ``references`` [(geometry, position)]
    governs (10.1: the parameters typed are the ones to dimension).

    Radius, Diameter, Angle, Equal, Parallel, Perpendicular and Tangent govern the curves
    they name. A distance governs, at each point it measures from, the lines meeting there
    square to the measurement (the faces a draughtsman dimensions between) or, from a
    centre, the concentric faces; a line it names as a whole is measured along itself; a
    point where no such line meets, every curve meeting there. Symmetric governs every
    curve meeting its two points; Coincident the edge swept from its point (where the
    curves meeting there meet in the solid), or concentricity when it joins two centres.
    The origin and the sketch axes are datums and govern nothing.
    """
    own = [(g, p) for g, p in references if 0 <= g < len(curves)]
    implied = IMPLIED.get(kind, ())
    if kind in ("Radius", "Diameter", "Angle", "Equal", "Parallel", "Perpendicular",
                "Tangent"):
        return SketchReach(curves=tuple(dict.fromkeys(g for g, _ in own)), implied=implied)
    if kind == "Coincident":
        if len(own) == 2 and all(p == CENTRE for _, p in own):
            return SketchReach(centres=(_point(curves[own[0][0]], CENTRE),),
                               implied=("concentric",))
        return SketchReach(_reach_at_points(curves, own[:1], None, tolerance).curves,
                           corner=True)
    if kind == "Symmetric":
        points = [(g, p) for g, p in own[:2] if p != WHOLE_CURVE]
        reach = _reach_at_points(curves, points, None, tolerance)
        return SketchReach(reach.curves, reach.centres, implied=implied)
    if kind in ("Distance", "DistanceX", "DistanceY"):
        return _distance_reach(kind, own, curves, tolerance)
    return SketchReach()


def constraint_value(kind: str, value: float) -> float:
    """The number a constraint records: mm for distances and radii, degrees for angles
    (FreeCAD keeps radians), none for geometric constraints."""
    if kind == "Angle":
        return float(np.degrees(value))
    return float(value) if kind in ("Distance", "DistanceX", "DistanceY", "Radius",
                                    "Diameter") else 0.0


def _distance_reach(kind: str, own: list[tuple[int, int]], curves: list[SketchCurve],
                    tolerance: float) -> SketchReach:
    whole = [g for g, p in own if p == WHOLE_CURVE and curves[g].kind == "line"]
    points = [(g, p) for g, p in own if p != WHOLE_CURVE]
    if whole and not points:  # the length of a line
        line = curves[whole[0]]
        return _reach_at_points(curves, [(whole[0], START), (whole[0], END)],
                                _measured_direction(kind, line.start, line.end), tolerance)
    if whole:  # from a point to a line: square to the line
        line = curves[whole[0]]
        dx, dy = np.subtract(line.end, line.start)
        reach = _reach_at_points(curves, points, (-dy, dx), tolerance)
        return SketchReach(tuple(dict.fromkeys(reach.curves + (whole[0],))), reach.centres)
    ends = [_point(curves[g], p) for g, p in points]
    if len(ends) == 1:  # measured from the sketch origin
        ends.insert(0, (0.0, 0.0))
    direction = _measured_direction(kind, ends[0], ends[1]) if ends else None
    return _reach_at_points(curves, points, direction, tolerance)


def _measured_direction(kind: str, start: Point2, end: Point2) -> Point2:
    if kind == "DistanceX":
        return (1.0, 0.0)
    if kind == "DistanceY":
        return (0.0, 1.0)
    return tuple(np.subtract(end, start))  # type: ignore[return-value]


def _reach_at_points(curves: list[SketchCurve], points: list[tuple[int, int]],
                     direction: Point2 | None, tolerance: float) -> SketchReach:
    """Lines meeting each point square to ``direction``; all curves meeting it when there
    is no direction or no such line; centres for centre points."""
    found: dict[int, None] = {}
    centres = []
    for geometry, position in points:
        point = _point(curves[geometry], position)
        if position == CENTRE:
            centres.append(point)
            continue
        meeting = [i for i, c in enumerate(curves) if _meets(c, point, tolerance)]
        square = [i for i in meeting if direction is not None and _square(curves[i], direction)]
        found.update(dict.fromkeys(square or meeting))
    return SketchReach(tuple(found), tuple(centres))


def _point(curve: SketchCurve, position: int) -> Point2:
    if position == CENTRE and curve.centre is not None:
        return curve.centre
    return curve.end if position == END else curve.start


def _meets(curve: SketchCurve, point: Point2, tolerance: float) -> bool:
    if curve.kind == "circle":
        return False
    return any(float(np.hypot(*np.subtract(end, point))) <= tolerance
               for end in (curve.start, curve.end))


def _square(curve: SketchCurve, direction: Point2) -> bool:
    return curve.kind == "line" and perpendicular(np.subtract(curve.end, curve.start), direction)


def surfaces_coincide(a: Surface, b: Surface, tolerance: float) -> bool:
    """Whether two faces lie on one surface (``geometry.same_surface``, lengths within
    ``tolerance``): the test that a face of the final solid was made by a feature (or
    primitive) whose face lies there. Other surfaces (B-splines) coincide when their
    types agree, leaving the decision to a point test."""
    if a.kind is SurfaceKind.OTHER and b.kind is SurfaceKind.OTHER:
        return a.type_name == b.type_name
    return same_surface(a, b, Tolerances(linear=tolerance))


_AXIAL = (SurfaceKind.CYLINDER, SurfaceKind.CONE, SurfaceKind.TORUS)


def share_an_axis(first: list[Surface], second: list[Surface], tolerance: float) -> bool:
    """Whether a surface of revolution of ``first`` is coaxial with one of ``second``:
    the concentricity two turned operands imply (10.1)."""
    tolerances = Tolerances(linear=tolerance)
    return any(a.kind in _AXIAL and b.kind in _AXIAL
               and coaxial(a.origin, a.axis, b.origin, b.axis, tolerances)
               for a in first for b in second)


def _rotation(point: Vector3, axis: Vector3, angle: float) -> np.ndarray:
    """4 x 4 rotation by ``angle`` (radians) about the line through ``point`` (Rodrigues)."""
    k = unit(axis)
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    rotation = np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * cross @ cross
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = np.asarray(point) - rotation @ np.asarray(point)
    return matrix


def polar_pattern_matrices(point: Vector3, axis: Vector3, angle_degrees: float,
                           occurrences: int, reversed_: bool = False) -> list[np.ndarray]:
    """The placements of a polar pattern's occurrences, the original's first: FreeCAD
    spreads a full turn over all of them and a part turn between the first and last."""
    if occurrences < 2:
        return [np.eye(4)]
    full = abs(angle_degrees - 360.0) < 1e-9
    step = np.radians(angle_degrees) / (occurrences if full else occurrences - 1)
    sign = -1.0 if reversed_ else 1.0
    return [_rotation(point, axis, sign * i * step) for i in range(occurrences)]


def linear_pattern_matrices(direction: Vector3, length: float, occurrences: int,
                            reversed_: bool = False) -> list[np.ndarray]:
    """The placements of a linear pattern's occurrences spread over ``length``."""
    if occurrences < 2:
        return [np.eye(4)]
    step = unit(direction) * length / (occurrences - 1) * (-1.0 if reversed_ else 1.0)
    matrices = []
    for i in range(occurrences):
        matrix = np.eye(4)
        matrix[:3, 3] = i * step
        matrices.append(matrix)
    return matrices


def mirror_matrices(point: Vector3, normal: Vector3) -> list[np.ndarray]:
    """The original and its mirror image in the plane through ``point`` square to ``normal``."""
    n = unit(normal)
    mirror = np.eye(4)
    mirror[:3, :3] = np.eye(3) - 2 * np.outer(n, n)
    mirror[:3, 3] = 2 * np.dot(point, n) * n
    return [np.eye(4), mirror]


def compose_transformations(steps: list[list[np.ndarray]]) -> list[np.ndarray]:
    """A MultiTransform's placements: each step applied to every result of the steps
    before it (FreeCAD's order: the new transformation after the old)."""
    result = [np.eye(4)]
    for matrices in steps:
        result = [new @ old for new in matrices for old in result]
    return result


# Which faces of a feature's solid a parameter governs -------------------------------------

def planes_square_to(faces: Sequence[Face], direction: Vector3) -> list[int]:
    """The planar faces whose normal runs along ``direction``."""
    return [i for i, f in enumerate(faces)
            if f.kind is SurfaceKind.PLANE and parallel(f.surface.axis, direction)]


def planes_in(faces: Sequence[Face], origin: Vector3, normal: Vector3,
              tolerance: float) -> list[int]:
    """The planar faces lying in the plane through ``origin`` square to ``normal``."""
    return [i for i in planes_square_to(faces, normal)
            if abs(float(np.dot(np.subtract(faces[i].normal_point, origin), unit(normal))))
            <= tolerance]


def planes_through(faces: Sequence[Face], point: Vector3, direction: Vector3,
                   tolerance: float) -> list[int]:
    """The planar faces containing the line through ``point`` along ``direction``."""
    return [i for i, f in enumerate(faces) if f.kind is SurfaceKind.PLANE
            and perpendicular(f.surface.axis, direction)
            and abs(float(np.dot(np.subtract(point, f.normal_point), f.surface.axis)))
            <= tolerance]


def coaxial_faces(faces: Sequence[Face], point: Vector3, direction: Vector3,
                  tolerance: float) -> list[int]:
    """The cylinders and cones turned about the line through ``point`` along ``direction``:
    the faces a sketched centre places (a boss, a hole drilled there)."""
    return [i for i, f in enumerate(faces)
            if f.kind in (SurfaceKind.CYLINDER, SurfaceKind.CONE)
            and parallel(f.surface.axis, direction)
            and distance_to_line(point, f.surface.origin, f.surface.axis) <= tolerance]


def primitive_faces(faces: Sequence[Face], governs: str, origin: Vector3,
                    axes: dict[str, Vector3], tolerance: float) -> list[int]:
    """The faces of a primitive one of its dimensions governs (:data:`PRIMITIVE_DIMENSIONS`);
    ``origin`` and ``axes`` (``x``, ``y``, ``z``) place the primitive in the solid."""
    if governs in axes:
        return planes_square_to(faces, axes[governs])
    if governs == "around":
        return planes_through(faces, origin, axes["z"], tolerance)
    return [i for i, f in enumerate(faces) if f.kind.value == governs]


def end_faces(faces: Sequence[Face], origin: Vector3, normal: Vector3, distance: float | None,
              tolerance: float) -> list[int]:
    """An extrusion's end faces: planes square to the sketch ``normal`` off the sketch plane;
    those ``distance`` from it when any lie there (a Pad or Pocket length), else all."""
    offsets = {i: abs(float(np.dot(np.subtract(faces[i].normal_point, origin), unit(normal))))
               for i in planes_square_to(faces, normal)}
    ends = [i for i, offset in offsets.items() if offset > tolerance]
    if distance is None:
        return ends
    return [i for i in ends if abs(offsets[i] - distance) <= tolerance] or ends


@dataclass(frozen=True)
class HoleFaces:
    """A drilled hole's faces by what sets them: the diameter, the depth, the hole cut."""

    bore: tuple[int, ...]
    bottom: tuple[int, ...]
    cut: tuple[int, ...]


def hole_faces(faces: Sequence[Face], depths: Sequence[tuple[float, float]], radius: float,
               tolerance: float) -> HoleFaces:
    """Split a hole's solid: the bore is its cylinder of ``radius`` (the narrowest when the
    kernel drilled another size, as for a thread), the bottom the faces reaching the
    deepest, the cut (counterbore, countersink) the rest below the sketch plane.
    ``depths`` gives each face's shallowest and deepest point below the sketch plane."""
    radii = {i: f.surface.radius for i, f in enumerate(faces) if f.kind is SurfaceKind.CYLINDER}
    bore = [i for i, r in radii.items() if abs(r - radius) <= tolerance] \
        or [i for i, r in radii.items() if r == min(radii.values())]
    deepest = max((deep for _, deep in depths), default=0.0)
    bottom = [i for i, (_, deep) in enumerate(depths)
              if i not in bore and deepest - deep <= tolerance]
    cut = [i for i, (_, deep) in enumerate(depths)
           if i not in bore and i not in bottom and deep > tolerance]
    return HoleFaces(tuple(bore), tuple(bottom), tuple(cut))
