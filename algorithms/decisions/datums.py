"""Datums, per model direction, and whether to dimension from them or in a chain (thesis
4.4, 4.5, 9.2; issue 13 item 3).

"Many objects are manufactured using dimensions taken from datum surfaces. Such surfaces
are likely to be flat and either to form part of the boundary of the shape or else be
physically accessible from the boundary" (9.2), and the draughtsman dimensions from the
surface that matters, not the one that happens to be at the left (Fig. 9.1's machined
surface A). Along each of the part's three principal directions (those of its largest sets
of parallel surfaces, 6.4.1) the datum is, in this order:

1. a Hard Interface plane normal to the direction (4.5.1: it mates accurately, so the
   other surfaces are placed from it), the largest, then the lowest;
2. else the axis of a Hard Interface bore square to the direction (a bore locating a pin
   or a shaft);
3. else the part's base face: the largest plane facing the direction's negative side, on
   which the part stands (9.2's flat, accessible surface);
4. else the plane of symmetry of the part across the direction, if it has one.

Whether the part is symmetric across the direction is recorded whichever datum is chosen.

The levels along the direction (plane faces normal to it, bore axes square to it) are then
the Nodes of Hillyard's chain (4.4, :mod:`.hillyard`), the datum one of them, and the
dimensions go from the datum (baseline) unless a chain does better: W of the baseline is
never larger, so datum dimensioning is kept except where function asks for a size
dimension (4.5: "a draughtsman is constrained to indicate a size dimension"): a row of
three or more Hard Interface bores of one shape at one pitch, which mate with a like row
on another part, is chained so the pitch is held.

The Dormant Node axiom (9.2) needs no rule here: the levels are surfaces and axes, never
the tangent Nodes where a blend meets a plane.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..features.bores import Bore, bores
from ..features.parallel_surfaces import ANGLE_TOLERANCE_DEG, plane_faces
from ..geometry import canonical_direction, unit
from ..model.brep import BRepModel
from ..model.function_classes import FUNCTION_CLASSES
from .hillyard import analyse_scheme, baseline_scheme, chain_scheme
from .records import Datum, DecisionRecord
from .view_selection import arrow_name, parallel_sets

__all__ = ["HARD_INTERFACE", "MIN_PITCHES", "Level", "DatumRecord", "principal_directions",
           "levels_along", "datums", "datum_along"]

HARD_INTERFACE = FUNCTION_CLASSES[0]
#: A row of bores is chained for its pitch from this many equal pitches (three bores) on.
MIN_PITCHES = 2

_MIRROR_BLOCK = 256
_COS_TOL = float(np.cos(np.radians(ANGLE_TOLERANCE_DEG)))


@dataclass(frozen=True)
class Level:
    """A Node of the direction's chain: a position along it and what lies there (plane
    faces normal to it, bore axes square to it, by their faces)."""

    position: float
    planes: tuple[str, ...] = ()
    axes: tuple[tuple[str, ...], ...] = ()


@dataclass(frozen=True)
class DatumRecord(DecisionRecord):
    """The datum along one direction, and the scheme: ``code`` why this datum (a
    :class:`~.records.Datum` code), ``parameters["scheme"]`` the clause deciding baseline
    or chain; the levels, the datum's index among them and the struts chosen."""

    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)
    levels: tuple[Level, ...] = ()
    datum_index: int | None = None
    struts: tuple[tuple[int, int], ...] = ()
    symmetric: bool = False


def principal_directions(model: BRepModel) -> list[np.ndarray]:
    """The part's three principal directions: the largest set of parallel surfaces (6.4.1),
    the largest square to it, and the direction square to both."""
    sets = [unit(s.direction) for s in parallel_sets(model)]
    first = sets[0] if sets else np.array([0.0, 0.0, 1.0])
    second = next((d for d in sets if abs(float(d @ first)) < 1 - _COS_TOL), None)
    if second is None:
        second = canonical_direction(unit(np.cross(first, _least_aligned_axis(first))))
    third = canonical_direction(unit(np.cross(first, second)))
    return [first, second, third]


def _least_aligned_axis(direction: np.ndarray) -> np.ndarray:
    return np.eye(3)[int(np.argmin(np.abs(direction)))]


def levels_along(model: BRepModel, direction, found: list[Bore] | None = None
                 ) -> tuple[Level, ...]:
    """The distinct positions along ``direction`` of the plane faces normal to it and the
    bore axes square to it, lowest first; positions within the model's linear tolerance
    are one level."""
    d = unit(direction)
    entries: list[tuple[float, str, object]] = []
    for face in plane_faces(model):
        if abs(float(np.dot(face.normal, d))) > _COS_TOL:
            entries.append((float(np.dot(face.normal_point, d)), "plane", face.id))
    for bore in bores(model) if found is None else found:
        if abs(float(np.dot(bore.axis, d))) < 1 - _COS_TOL:
            entries.append((float(np.dot(bore.point, d)), "axis", bore.faces))
    slack = max(model.tolerances.linear, 1e-6)
    levels: list[dict] = []
    for position, kind, what in sorted(entries, key=lambda e: e[0]):
        if not levels or position - levels[-1]["position"] > slack:
            levels.append({"position": position, "plane": [], "axis": []})
        levels[-1][kind].append(what)
    return tuple(Level(round(lv["position"], 9), tuple(lv["plane"]), tuple(lv["axis"]))
                 for lv in levels)


def datums(model: BRepModel, face_classes: Mapping[str, str] | None = None,
           tolerance: float = 1.0) -> list[DatumRecord]:
    """The datum and scheme along each principal direction (module docstring), W in
    units of ``tolerance`` (the same ± t on every dimension)."""
    found = bores(model)
    return [datum_along(model, d, face_classes or {}, tolerance, found)
            for d in principal_directions(model)]


def datum_along(model: BRepModel, direction, face_classes: Mapping[str, str],
                tolerance: float = 1.0, found: list[Bore] | None = None) -> DatumRecord:
    """The datum along one direction by the rules 1-4 of the module docstring, and the
    scheme Hillyard's W (4.4) and the bores' function (4.5) decide."""
    d = canonical_direction(unit(direction))
    found = bores(model) if found is None else found
    levels = list(levels_along(model, d, found))
    mid_plane = _symmetry_plane(model, d)
    code, faces, position, evidence = _choose_datum(model, d, face_classes, levels, found)
    if code is None and mid_plane is not None:
        code, faces, position = Datum.SYMMETRY_PLANE, (), mid_plane
        evidence = {}
    name = arrow_name(d)
    if code is None:
        return DatumRecord(Datum.NO_DATUM, {"direction": name}, {},
                           tuple(map(float, d)), tuple(levels))
    index = _level_index(levels, position)
    if index is None:
        levels.insert(_insertion(levels, position), Level(position))
        index = _level_index(levels, position)
    scheme, struts = _scheme(levels, index, face_classes, found, tolerance)
    symmetry = (DecisionRecord(Datum.SYMMETRIC, {"position": mid_plane})
                if mid_plane is not None else None)
    parameters = {"direction": name, "faces": list(faces), "position": position,
                  "facing": arrow_name(-d), "scheme": scheme, "symmetry": symmetry}
    evidence = {**evidence, "levels": [lv.position for lv in levels], "datum_level": index,
                "symmetry_plane": mid_plane}
    return DatumRecord(code, parameters, evidence, tuple(map(float, d)), tuple(levels),
                       index, struts, mid_plane is not None)


def _choose_datum(model: BRepModel, d: np.ndarray, face_classes: Mapping[str, str],
                  levels: list[Level], found: list[Bore]):
    """Rules 1-3: (code, faces, position, evidence), or Nones when none applies."""
    hard_planes = [model.face(f) for lv in levels for f in lv.planes
                   if face_classes.get(f) == HARD_INTERFACE]
    if hard_planes:
        best = min(hard_planes, key=lambda f: (-f.area, float(np.dot(f.normal_point, d))))
        return (Datum.HARD_INTERFACE_PLANE, (best.id,), _level_of(levels, best.id),
                {"hard_interface_planes": [f.id for f in hard_planes]})
    hard_axes = [b for b in found if abs(float(np.dot(b.axis, d))) < 1 - _COS_TOL
                 and any(face_classes.get(f) == HARD_INTERFACE for f in b.faces)]
    if hard_axes:
        best = min(hard_axes, key=lambda b: (-_bore_radius(b), float(np.dot(b.point, d))))
        return (Datum.HARD_INTERFACE_AXIS, best.faces, _level_of(levels, best.faces),
                {"hard_interface_axes": [list(b.faces) for b in hard_axes]})
    facing_down = [f for f in plane_faces(model) if float(np.dot(f.normal, d)) < -_COS_TOL]
    if facing_down:
        base = min(facing_down, key=lambda f: (-f.area, float(np.dot(f.normal_point, d))))
        return (Datum.BASE_FACE, (base.id,), _level_of(levels, base.id),
                {"area": base.area, "facing": arrow_name(-d)})
    return None, (), None, {}


def _bore_radius(bore: Bore) -> float:
    return max((row[1] for row in bore.shape), default=0.0)


def _level_of(levels: list[Level], what) -> float:
    return next(lv.position for lv in levels if what in lv.planes or what in lv.axes)


def _level_index(levels: list[Level], position: float) -> int | None:
    return next((i for i, lv in enumerate(levels) if abs(lv.position - position) < 1e-6), None)


def _insertion(levels: list[Level], position: float) -> int:
    return sum(1 for lv in levels if lv.position < position)


def _symmetry_plane(model: BRepModel, d: np.ndarray) -> float | None:
    """The mid plane of the part's extent along ``d`` if its Nodes and Centres mirror onto
    themselves across it (4.4: a symmetric part may be dimensioned from its centre plane).
    A complete circle's Node is left out: it lies anywhere on the circle, a Dormant Node
    (9.2), where the kernel happened to start the curve."""
    dormant = {v for e in model.edges if e.closed for v in e.vertices}
    nodes = [v.point for v in model.vertices if v.id not in dormant]
    points = np.vstack([np.array(nodes, dtype=float).reshape(-1, 3), model.centres()])
    extent = np.concatenate([e.points for e in model.edges]) @ d
    mid = float(extent.min() + extent.max()) / 2
    mirrored = points - 2 * ((points @ d) - mid)[:, None] * d
    slack = max(model.tolerances.linear, 1e-6) * 10
    # In blocks of rows, so a model of thousands of Nodes needs no n x n x 3 array at once.
    for start in range(0, len(points), _MIRROR_BLOCK):
        block = mirrored[start:start + _MIRROR_BLOCK]
        gaps = np.linalg.norm(block[:, None, :] - points[None, :, :], axis=2).min(axis=1)
        if not bool(np.all(gaps < slack)):
            return None
    return round(mid, 9)


def _scheme(levels: list[Level], datum: int, face_classes: Mapping[str, str],
            found: list[Bore], tolerance: float):
    """Baseline or chain (4.4): the clause and the struts. Hillyard's W of both; the
    baseline unless a row of Hard Interface bores at one pitch must be chained (4.5)."""
    count = len(levels)
    baseline, chain = baseline_scheme(count, datum), chain_scheme(count, datum)
    w_datum = analyse_scheme(count, baseline, datum, tolerance).worst_case
    w_chain = analyse_scheme(count, chain, datum, tolerance).worst_case
    parameters = {"levels": count, "w_datum": w_datum, "w_chain": w_chain}
    row = _pitched_row(levels, face_classes, found)
    if row:
        first = min(row, key=lambda i: abs(i - datum))
        ordered = sorted(row, key=lambda i: abs(i - datum))
        kept = [(datum, j) for j in range(count) if j != datum and (j not in row or j == first)]
        kept += [(a, b) for a, b in zip(ordered, ordered[1:])]
        w_kept = analyse_scheme(count, kept, datum, tolerance).worst_case
        pitch = abs(levels[row[1]].position - levels[row[0]].position)
        return (DecisionRecord(Datum.CHAIN_EQUAL_PITCH, {**parameters, "w_kept": w_kept,
                                                         "count": len(row) - 1, "pitch": pitch}),
                tuple(kept))
    code = Datum.BASELINE_EQUAL_W if abs(w_chain - w_datum) < 1e-9 else Datum.BASELINE_SMALLER_W
    return DecisionRecord(code, parameters), baseline


def _pitched_row(levels: list[Level], face_classes: Mapping[str, str],
                 found: list[Bore]) -> list[int]:
    """The levels of the longest row of Hard Interface bores of one shape at one pitch,
    if it has :data:`MIN_PITCHES` pitches or more; else empty."""
    by_faces = {b.faces: b for b in found}
    rows: dict[tuple, list[int]] = {}
    for index, level in enumerate(levels):
        for faces in level.axes:
            if any(face_classes.get(f) == HARD_INTERFACE for f in faces):
                indices = rows.setdefault(by_faces[faces].shape, [])
                if index not in indices:
                    indices.append(index)
    best: list[int] = []
    for indices in rows.values():
        gaps = np.diff([levels[i].position for i in indices])
        if len(gaps) >= MIN_PITCHES and np.allclose(gaps, gaps[0], atol=1e-6) \
                and len(indices) > len(best):
            best = indices
    return best
