"""Geometry the stages share: directions, surfaces, tolerances and vectorised ranges.

One definition each of what every stage asks of the model's geometry: a unit vector
(:func:`unit`), whether two directions are one line (:func:`parallel`) or square
(:func:`perpendicular`), whether two axis lines are one (:func:`coaxial`), whether two
faces lie on one surface (:func:`same_surface`), and how near counts as equal
(:class:`Tolerances`, derived from the model's own tolerance). The thesis's algorithms
compare surfaces by their normals and axes throughout (3.4, 6.4's sets of parallel
surfaces, 7.3's normal surfaces, 8.3.1's superposed edges); they need one answer.

A zero vector has no direction. :func:`unit` returns it unchanged (the zero vector, not
NaN: rows of a batch may be degenerate, a cone's apex or a point on an axis), and every
test of direction answers no for it: it is neither parallel nor perpendicular to
anything, so a degenerate axis never joins a set of parallel surfaces. Callers that need
a direction (a view's) check for it themselves.

The vectorised ranges are the one numpy idiom behind every grid query of the hidden-line
core: a grid lookup gives, for each query, a run ``[start, start + count)`` of a sorted
array; ``expand_ranges`` lists every (query, slot) pair of those runs without a loop.

Nothing here imports the rest of the package: surfaces are read by their attributes
(``kind``, ``origin``, ``axis``, ``radius``, ``minor_radius``, ``semi_angle``, as
``model.brep.Surface`` has them), their kind by its value.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

__all__ = [
    "KERNEL_CONFUSION", "LINEAR_PER_KERNEL", "ANGULAR_TOLERANCE", "RELATIVE_TOLERANCE",
    "Tolerances", "unit", "parallel", "perpendicular", "canonical_direction",
    "any_perpendicular", "distance_to_line", "coaxial", "same_surface",
    "expand_ranges", "point_segment_distance", "box_pairs",
]

#: OCCT's Precision::Confusion, mm: the finest distance the kernel tells apart, and the
#: vertex tolerance of a solid made in FreeCAD (``BRepModel.tolerance``'s default).
KERNEL_CONFUSION = 1e-7
#: Two points this many kernel tolerances apart are one point: each end of a comparison
#: (a face's origin, another face's point) may be off by the kernel's tolerance, and an
#: order of magnitude covers both with room; the adapter, the centre lines and the rib
#: test already used ten times the kernel's tolerance. 1e-6 mm on a FreeCAD model.
LINEAR_PER_KERNEL = 10.0
#: Two directions within this angle (radians) are one, at the least: the angle the
#: comparisons of normals and axes had been written with before :class:`Tolerances`.
ANGULAR_TOLERANCE = 1e-6
#: A share of a length below which two lengths are one, whatever the model: a millionth
#: (of a part's depth along a view, say), far below what a drawing shows.
RELATIVE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class Tolerances:
    """How near counts as equal on one model: three different things.

    ``linear`` (mm) is a distance below which two points, planes or axis lines are one;
    ``angular`` (radians) an angle below which two directions are one; ``relative`` a
    share of a length (a part's depth, a radius) below which two lengths are one, a
    numeric resolution that does not follow the model. The defaults are a FreeCAD
    model's (:meth:`for_model` with the kernel's 1e-7 mm): 1e-6 mm, 1e-6 rad, 1e-6.
    Pure numeric guards (a division by a length that may be zero) are not tolerances
    and stay where they are.
    """

    linear: float = LINEAR_PER_KERNEL * KERNEL_CONFUSION
    angular: float = ANGULAR_TOLERANCE
    relative: float = RELATIVE_TOLERANCE

    def __post_init__(self) -> None:
        for name in ("linear", "angular", "relative"):
            value = getattr(self, name)
            if not (value > 0.0 and math.isfinite(value)):
                raise ValueError(f"a {name} tolerance must be positive and finite, got {value!r}")

    @classmethod
    def for_model(cls, kernel_tolerance: float, size: float) -> Tolerances:
        """The tolerances of a model whose kernel tolerance (its largest vertex tolerance,
        ``BRepModel.tolerance``) is ``kernel_tolerance`` and whose extent (the diagonal of
        its box) is ``size``, both mm.

        ``linear`` is :data:`LINEAR_PER_KERNEL` kernel tolerances, never below the
        kernel's finest (:data:`KERNEL_CONFUSION`): 1e-6 mm on a FreeCAD model, 1e-2 mm on
        a STEP import whose vertices are 1e-3 mm apart. ``angular`` is the angle by which
        a direction must turn to move the part's far end by ``linear`` (directions closer
        than that are one anywhere on the part), never below :data:`ANGULAR_TOLERANCE`: a
        FreeCAD model over 1 mm keeps 1e-6 rad, the 1e-3 mm import of a 100 mm part gets
        1e-4 rad.
        """
        linear = LINEAR_PER_KERNEL * max(float(kernel_tolerance), KERNEL_CONFUSION)
        angular = max(ANGULAR_TOLERANCE, linear / size) if size > 0.0 else ANGULAR_TOLERANCE
        return cls(linear, angular)

    def at_scale(self, length: float) -> float:
        """The slack of a comparison of lengths about ``length`` long (depths across a
        part, say): the ``relative`` share of it, never finer than ``linear``. On a FreeCAD
        model that is a millionth of the length, or 1e-6 mm below 1 mm."""
        return max(self.relative * float(length), self.linear)


def unit(v) -> np.ndarray:
    """``v`` scaled to length 1 along its last axis (a vector, or rows of them); a zero
    vector (row) stays zero: it has no direction (see the module docstring).

    >>> unit((3.0, 0.0, 4.0)).tolist(), unit((0.0, 0.0, 0.0)).tolist()
    ([0.6, 0.0, 0.8], [0.0, 0.0, 0.0])
    """
    v = np.asarray(v, dtype=float)
    if v.ndim == 1:
        # NumPy's norm of one vector and its norms of rows may differ in the last bit;
        # each is kept as it was, so that drawings repeat to the bit.
        norm = float(np.linalg.norm(v))
        return v / norm if norm > 0.0 else np.zeros_like(v)
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 0.0, norm, 1.0)


def _cosine(a, b) -> float | None:
    """|cos| of the angle between the lines along ``a`` and ``b``; None if either is zero."""
    ua, ub = unit(a), unit(b)
    if not (ua.any() and ub.any()):
        return None
    return abs(float(np.dot(ua, ub)))


def parallel(a, b, angle: float = ANGULAR_TOLERANCE) -> bool:
    """Whether the lines along ``a`` and ``b`` make at most ``angle`` radians, in either
    sense (a face's normal and its opposite are one line); False for a zero vector."""
    cosine = _cosine(a, b)
    return cosine is not None and cosine >= math.cos(angle)


def perpendicular(a, b, angle: float = ANGULAR_TOLERANCE) -> bool:
    """Whether ``a`` and ``b`` are square within ``angle`` radians; False for a zero
    vector."""
    cosine = _cosine(a, b)
    return cosine is not None and cosine <= math.sin(angle)


def canonical_direction(v) -> np.ndarray:
    """One of ±v for a line of directions: its largest component positive (x before y
    before z on ties), so a set's direction reads as X, Y or Z rather than X', Y', Z'."""
    v = np.asarray(v, dtype=float)
    k = int(np.argmax(np.abs(v) + np.array([3e-9, 2e-9, 1e-9])))
    return v if v[k] > 0 else -v


def any_perpendicular(direction) -> np.ndarray:
    """A unit vector square to ``direction``: the model axis least along it, made square."""
    d = unit(direction)
    axis = np.eye(3)[int(np.argmin(np.abs(d)))]
    return unit(axis - np.dot(axis, d) * d)


def distance_to_line(point, origin, axis) -> float:
    """The distance of ``point`` from the line through ``origin`` along ``axis``."""
    offset = np.subtract(point, origin)
    direction = unit(axis)
    return float(np.linalg.norm(offset - np.dot(offset, direction) * direction))


def coaxial(origin_a, axis_a, origin_b, axis_b, tolerances: Tolerances = Tolerances()) -> bool:
    """Whether two axis lines (a point on each and its direction) are one line."""
    return parallel(axis_a, axis_b, tolerances.angular) \
        and distance_to_line(origin_b, origin_a, axis_a) <= tolerances.linear


class SurfaceLike(Protocol):
    """What :func:`same_surface` reads of a surface (``model.brep.Surface``)."""

    kind: Any
    origin: Any
    axis: Any
    radius: float
    minor_radius: float
    semi_angle: float


def same_surface(a: SurfaceLike, b: SurfaceLike, tolerances: Tolerances = Tolerances()) -> bool:
    """Whether two surfaces are one, within ``tolerances``: the halves of a split
    cylinder, a face and what a cut left of it (3.4's surfaces, whatever face they bound).

    The surface, not the face: a plane is one whichever side its material lies on, and a
    cone is the whole double cone about its axis (OCCT's cone runs through its apex), so
    its semi-angle compares unsigned. Planes: parallel normals and no offset between
    them; cylinders: one axis line and radius; cones: one apex, axis line and semi-angle;
    spheres: one centre and radius; tori: one centre, axis and both radii. Surfaces of
    other kinds cannot be told apart by their parameters and are never one here.
    """
    kind = getattr(a.kind, "value", a.kind)
    if kind != getattr(b.kind, "value", b.kind) or kind not in _SAME_SURFACE_TESTS:
        return False
    return _SAME_SURFACE_TESTS[kind](a, b, tolerances)


def _near(x: float, y: float, tolerance: float) -> bool:
    return abs(x - y) <= tolerance


def _same_plane(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    offset = float(np.dot(np.subtract(b.origin, a.origin), unit(a.axis)))
    return parallel(a.axis, b.axis, tol.angular) and abs(offset) <= tol.linear


def _same_cylinder(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    return coaxial(a.origin, a.axis, b.origin, b.axis, tol) \
        and _near(a.radius, b.radius, tol.linear)


def _same_cone(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    return _same_centre(a, b, tol) and parallel(a.axis, b.axis, tol.angular) \
        and _near(abs(a.semi_angle), abs(b.semi_angle), tol.angular)


def _same_centre(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    return float(np.linalg.norm(np.subtract(a.origin, b.origin))) <= tol.linear


def _same_sphere(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    return _same_centre(a, b, tol) and _near(a.radius, b.radius, tol.linear)


def _same_torus(a: SurfaceLike, b: SurfaceLike, tol: Tolerances) -> bool:
    return _same_sphere(a, b, tol) and parallel(a.axis, b.axis, tol.angular) \
        and _near(a.minor_radius, b.minor_radius, tol.linear)


_SAME_SURFACE_TESTS = {"plane": _same_plane, "cylinder": _same_cylinder, "cone": _same_cone,
                       "sphere": _same_sphere, "torus": _same_torus}


def expand_ranges(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, slot) for every slot of the ranges ``[starts[row], starts[row] + counts[row])``."""
    counts = np.asarray(counts, dtype=np.int64)
    rows = np.repeat(np.arange(len(counts)), counts)
    within = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    return rows, np.repeat(np.asarray(starts, dtype=np.int64), counts) + within


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact distance from each point p to the segment a-b (row-wise, n x 2 each)."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(denom > 0.0, denom, 1.0), 0.0, 1.0)
    return np.hypot(*(p - (a + t[:, None] * ab)).T)


def box_pairs(low_a, high_a, low_b, high_b) -> tuple[np.ndarray, np.ndarray]:
    """(i, j): every box i of a that overlaps box j of b, through a grid over b."""
    if len(low_a) == 0 or len(low_b) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    origin = low_b.min(axis=0)
    size = int(np.clip(np.sqrt(len(low_b)) * 2, 1, 1024))
    cell = max(float((high_b.max(axis=0) - origin).max()), 1e-9) / size * (1 + 1e-9)

    def cells(low, high):
        c0 = np.clip(np.floor((low - origin) / cell).astype(np.int64), 0, size - 1)
        c1 = np.clip(np.floor((high - origin) / cell).astype(np.int64), 0, size - 1)
        nx = c1[:, 0] - c0[:, 0] + 1
        box, local = expand_ranges(np.zeros(len(low)), nx * (c1[:, 1] - c0[:, 1] + 1))
        return box, (c0[box, 1] + local // nx[box]) * size + c0[box, 0] + local % nx[box]

    b_box, b_key = cells(low_b, high_b)
    order = np.argsort(b_key, kind="stable")
    b_box, b_key = b_box[order], b_key[order]
    a_box, a_key = cells(low_a, high_a)
    start = np.searchsorted(b_key, a_key, side="left")
    row, slot = expand_ranges(start, np.searchsorted(b_key, a_key, side="right") - start)
    i, j = a_box[row], b_box[slot]
    pair = np.unique(i * len(low_b) + j)
    i, j = pair // len(low_b), pair % len(low_b)
    overlap = np.all((low_a[i] <= high_b[j]) & (low_b[j] <= high_a[i]), axis=1)
    return i[overlap], j[overlap]
