"""Hole features: each bore read as a drilled hole, its ends, its thread, its pattern.

The thesis dimensions a part's interior surfaces from the view across them (7.1) and
leaves hole notes and repeated features to future work: one callout for a hole, and for
a repeated one "4x dia 6 EQ SP" (11.4-11.5). For a part with no draughting history the
values of those notes are recognised here on the neutral model, from the bores of
:func:`~algorithms.features.bores.bores`:

- a **hole** is a run of coaxial concave cylinders and cones, open at one end (blind) or
  both (through). Its entry end is the one with a counterbore or countersink (the larger
  when both ends have one: the screw head's side), the open end of a blind hole, and for
  a plain through hole the end the axis's canonical direction points out of (a plate's
  top face: the face its plan view shows). Depths are measured along the axis from the
  entry plane, the farthest point of the entry end (ISO 129-1: a depth from the surface).
- a blind hole's **bottom** is flat (a disc square to the axis) or a drill point (a cone
  to its apex; its included angle, 118 degrees for a twist drill, ISO 5419). Its depth is
  that of the full diameter (ISO 15786 notes the depth of a drilled hole without its
  point); the length to the tip is kept too.
- a **counterbore** is a larger coaxial cylinder at an end, with a flat step; a
  **countersink** a coaxial cone widening to an end (its diameter at the surface and its
  included angle, 90 degrees for ISO 10642 screws).
- a **thread** is inferred, not read: a cosmetic thread is not in the B-rep, but a hole
  drilled to an ISO 2306 tapping size (or modelled at the ISO 965 basic minor diameter,
  as some CAD systems do) is a candidate for the ISO 261 coarse thread it is drilled for.
- **patterns** of holes of one signature with parallel axes: :mod:`.hole_patterns`.

Everything is a record with the faces it was read from and a kind code; no words.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import canonical_direction, parallel
from ..model.brep import BRepModel, SurfaceKind
from ..standards import CLEARANCE_HOLES, COARSE_PITCH, TAPPING_DRILLS, THREAD_DEPTH_FACTOR
from .bores import SQUARE_END_ANGLE, Bore, bores
from .hole_patterns import HolePattern, hole_patterns

__all__ = [
    "DIAMETER_SLACK",
    "EndTreatment",
    "Hole",
    "HoleFeatures",
    "ThreadInference",
    "hole_features",
    "holes",
    "neighbouring_faces",
    "thread_for_diameter",
]

#: Two lengths along a hole's axis or two diameters within this many mm are one: the
#: finest a drawing states a size to is 0.01 mm, and a modelled drill size is exact, so
#: the slack tells 6.6 (a clearance hole) from 6.8 (a tapping drill) with room to spare.
DIAMETER_SLACK = 0.005


def _rounded(value: float | None, digits: int) -> float | None:
    return None if value is None else round(value, digits)


@dataclass(frozen=True)
class EndTreatment:
    """A counterbore or a countersink at one end of a hole (ISO 129-1 symbols ⌴ and ⌵).

    ``diameter`` is the counterbore's, or the countersink's at the surface; ``depth`` is
    along the axis from the end's plane (a countersink's is that of its cone);
    ``angle_deg`` a countersink's included angle, None for a counterbore."""

    kind: str
    diameter: float
    depth: float
    angle_deg: float | None
    faces: tuple[str, ...]

    @property
    def signature(self) -> tuple:
        return (self.kind, round(self.diameter, 3), round(self.depth, 3),
                _rounded(self.angle_deg, 2))


@dataclass(frozen=True)
class ThreadInference:
    """An ISO 261 coarse thread inferred from the hole's drill size, not read from the
    model: ``source`` is "tapping_drill" (ISO 2306) or "minor_diameter" (ISO 965)."""

    designation: str
    nominal: float
    pitch: float
    source: str


@dataclass(frozen=True)
class Hole:
    """A hole (7.1's interior surface read as a drilling), with its evidence.

    ``kind`` is "through" or "blind"; ``diameter`` the hole's own (the smallest
    cylinder); ``depth`` a blind hole's full-diameter depth from the entry plane (None
    through); ``length`` from the entry plane to the exit plane or to the tip; ``bottom``
    "flat" or "drill_point" (None through) with ``point_angle_deg``; ``entry`` and
    ``exit`` the ends' treatments; ``axis`` points from the entry into the part;
    ``entry_point`` is on the axis in the entry plane; ``entry_faces`` the faces the
    hole opens into there."""

    kind: str
    diameter: float
    depth: float | None
    length: float
    bottom: str | None
    point_angle_deg: float | None
    entry: EndTreatment | None
    exit: EndTreatment | None
    thread: ThreadInference | None
    axis: tuple[float, float, float]
    entry_point: tuple[float, float, float]
    entry_faces: tuple[str, ...]
    faces: tuple[str, ...]

    @property
    def code(self) -> str:
        """"hole.<through|blind>[.<bottom>][.<entry treatment>][.exit_<treatment>]
        [.thread]", e.g. "hole.through.counterbore"."""
        parts = ["hole", self.kind, self.bottom,
                 self.entry.kind if self.entry else None,
                 f"exit_{self.exit.kind}" if self.exit else None,
                 "thread" if self.thread else None]
        return ".".join(p for p in parts if p)

    @property
    def signature(self) -> tuple:
        """The hole's shape whatever its place, its axis line's direction included:
        holes of one signature are the same hole (n x the same, or one pattern)."""
        line = tuple(round(float(c), 6) for c in canonical_direction(np.asarray(self.axis)))
        return (self.kind, round(self.diameter, 3), _rounded(self.depth, 3),
                round(self.length, 3), self.bottom, _rounded(self.point_angle_deg, 2),
                self.entry.signature if self.entry else None,
                self.exit.signature if self.exit else None, line)


@dataclass(frozen=True)
class HoleFeatures:
    """The holes of a model, their patterns, and the bores read as no hole (a stepped
    bore, a crossing, a void), each by its faces."""

    holes: tuple[Hole, ...]
    patterns: tuple[HolePattern, ...]
    unrecognised: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class _Segment:
    """One coaxial surface of a bore along its axis: from ``low`` to ``high`` (positions
    along the axis), with its radius at each end (a cone's ``apex`` end reaches 0)."""

    kind: SurfaceKind
    low: float
    high: float
    r_low: float
    r_high: float
    semi_angle: float
    faces: tuple[str, ...]


def hole_features(model: BRepModel) -> HoleFeatures:
    """Every hole of the model (:func:`holes`) and their patterns
    (:func:`~algorithms.features.hole_patterns.hole_patterns`): the facts of 11.4-11.5's
    hole notes and "4x dia 6 EQ SP"."""
    found, unrecognised = holes(model)
    return HoleFeatures(found, hole_patterns(model, found), unrecognised)


def holes(model: BRepModel) -> tuple[tuple[Hole, ...], tuple[tuple[str, ...], ...]]:
    """(holes, unrecognised bores' faces): each bore split into its runs of touching
    surfaces along the axis (two holes drilled towards each other on one axis line are
    two; one through two lugs is one, :func:`_bridged`), each run read as a hole or left
    unrecognised."""
    found: list[Hole] = []
    unrecognised: list[tuple[str, ...]] = []
    for bore in bores(model):
        for run in _runs(_segments(model, bore)):
            hole = _hole(model, bore, run)
            if hole is None:
                unrecognised.append(tuple(sorted(f for s in run for f in s.faces)))
            else:
                found.append(hole)
    return tuple(found), tuple(unrecognised)


def thread_for_diameter(diameter: float) -> ThreadInference | None:
    """The ISO 261 coarse thread a hole of ``diameter`` is drilled for, or None.

    A tapping size that is also an ISO 273 clearance size claims no thread: Ø17.5 is
    M20's tapping drill and M16's clearance hole. Nor does a whole millimetre (Ø5 for
    M6, Ø14 for M16): it is as likely the round size a designer types for a plain hole,
    and the corpus's belt tensioner base notes its two Ø14 holes as plain "14.00" and
    its Ø10.2 as "M12". A thread claimed for a plain hole makes a wrong part where a
    plain diameter for a tapped one is only a missing note, so the doubtful reading is
    the plain one; a tapping size of its own (6.8, 10.2) is the evidence of a thread."""
    if any(abs(diameter - c) <= DIAMETER_SLACK for c in CLEARANCE_HOLES.values()) or abs(
            diameter - round(diameter)) <= DIAMETER_SLACK:
        return None
    for nominal, drill in TAPPING_DRILLS.items():
        if abs(diameter - drill) <= DIAMETER_SLACK:
            return ThreadInference(f"M{nominal:g}", nominal, COARSE_PITCH[nominal],
                                   "tapping_drill")
    for nominal, pitch in COARSE_PITCH.items():
        if abs(diameter - (nominal - THREAD_DEPTH_FACTOR * pitch)) <= DIAMETER_SLACK:
            return ThreadInference(f"M{nominal:g}", nominal, pitch, "minor_diameter")
    return None


def _segments(model: BRepModel, bore: Bore) -> list[_Segment]:
    """The bore's surfaces, in order along the axis: the faces of one surface whose
    spans along the axis touch made one (a kernel splits a hole into halves), those
    apart made one only across an open gap (:func:`_bridged`)."""
    axis = np.asarray(bore.axis)
    surfaces: dict[tuple, list] = {}
    for face_id in bore.faces:
        face = model.face(face_id)
        apex = float(np.dot(face.surface.origin, axis))
        key = (face.kind, round(face.surface.radius, 4), round(face.surface.semi_angle, 6),
               round(apex, 4) if face.kind is SurfaceKind.CONE else None)
        surfaces.setdefault(key, []).append(_segment(model, axis, [face]))
    merged = [_merged(group) for pieces in surfaces.values() for group in _runs(
        sorted(pieces, key=lambda s: (s.low, s.high)))]
    return _bridged(model, axis, sorted(merged, key=lambda s: (s.low, s.high)))


def _bridged(model: BRepModel, axis: np.ndarray, pieces: list[_Segment]) -> list[_Segment]:
    """The pieces with the cylinders of one radius joined across the gaps nothing
    closes: a hole drilled through two lugs or across a tube is one hole through both
    walls, as a draughtsman notes it ("Ø50.2 THRU"); two holes drilled towards each
    other (a drill point, a flat bottom or a counterbore in the gap) stay two."""
    ids = {f for p in pieces for f in p.faces}
    kept = [p for p in pieces if p.kind is not SurfaceKind.CYLINDER]
    by_radius: dict[float, list[_Segment]] = {}
    for piece in pieces:
        if piece.kind is SurfaceKind.CYLINDER:
            by_radius.setdefault(round(piece.r_low, 4), []).append(piece)
    for group in by_radius.values():
        chain = [group[0]]
        for piece in group[1:]:
            below = chain[-1]
            closed = any(p.high > below.high + DIAMETER_SLACK and p.low < piece.low - DIAMETER_SLACK
                         for p in pieces if p is not below and p is not piece)
            if closed or _bottom(model, axis, ids, below, below.high) or _bottom(
                    model, axis, ids, piece, piece.low):
                chain.append(piece)
            else:
                chain[-1] = _merged([below, piece])
        kept.extend(chain)
    return sorted(kept, key=lambda s: (s.low, s.high))


def _merged(pieces: list[_Segment]) -> _Segment:
    """One surface's touching pieces as one segment."""
    low = min(pieces, key=lambda s: s.low)
    high = max(pieces, key=lambda s: s.high)
    return _Segment(low.kind, low.low, high.high, low.r_low, high.r_high, low.semi_angle,
                    tuple(sorted(f for s in pieces for f in s.faces)))


def _segment(model: BRepModel, axis: np.ndarray, faces: list) -> _Segment:
    surface = faces[0].surface
    along = np.concatenate([model.edge(e).points for f in faces for e in f.edge_ids()]) @ axis
    low, high = float(along.min()), float(along.max())
    if surface.kind is not SurfaceKind.CONE:
        return _Segment(surface.kind, low, high, surface.radius, surface.radius, 0.0,
                        tuple(f.id for f in faces))
    # A drill point's seam runs to the apex, so the edges' span reaches it.
    apex = float(np.dot(surface.origin, axis))
    semi_angle = abs(surface.semi_angle)    # OCCT signs it by the cone's parametrisation
    slope = math.tan(semi_angle)
    return _Segment(surface.kind, low, high, abs(low - apex) * slope, abs(high - apex) * slope,
                    semi_angle, tuple(f.id for f in faces))


def _runs(segments: list[_Segment]) -> list[list[_Segment]]:
    """The segments in runs that touch end to end along the axis."""
    runs: list[list[_Segment]] = []
    for segment in segments:
        if runs and segment.low <= max(s.high for s in runs[-1]) + DIAMETER_SLACK:
            runs[-1].append(segment)
        else:
            runs.append([segment])
    return runs


def _hole(model: BRepModel, bore: Bore, run: list[_Segment]) -> Hole | None:
    """The run read as a hole, or None when it is none (closed at both ends: a void; or
    more than one hole cylinder: a stepped bore)."""
    axis, foot = np.asarray(bore.axis), np.asarray(bore.point)
    ids = {f for s in run for f in s.faces}
    low, high = run[0].low, max(s.high for s in run)
    bottom_low = _bottom(model, axis, ids, min(run, key=lambda s: s.low), low)
    bottom_high = _bottom(model, axis, ids, max(run, key=lambda s: s.high), high)
    if bottom_low and bottom_high:
        return None
    from_low = [_from_end(s, low, +1) for s in run]
    from_high = sorted((_from_end(s, high, -1) for s in run), key=lambda s: s.low)
    if bottom_high or (not bottom_low and _enters_low(model, from_low, from_high)):
        profile, sign, bottom = from_low, 1.0, bottom_high
    else:
        profile, sign, bottom = from_high, -1.0, bottom_low
    read = _read_profile(model, profile, bottom is not None)
    if read is None:
        return None
    entry, cylinder, exit_, point = read
    t_entry = low if sign > 0 else high
    flat = (bottom[1],) if bottom and bottom[0] == "flat" else ()
    faces = ids | set(flat) | set(entry.faces if entry else ()) | set(exit_.faces if exit_ else ())
    plain_ends = all(t is None or t.kind == "countersink" for t in (entry, exit_))
    return Hole(
        kind="blind" if bottom else "through", diameter=2.0 * cylinder.r_low,
        depth=cylinder.high if bottom else None,
        length=(point.high if point else cylinder.high) if bottom else high - low,
        bottom=bottom[0] if bottom else None,
        point_angle_deg=math.degrees(2.0 * point.semi_angle) if point else None,
        entry=entry, exit=exit_,
        thread=thread_for_diameter(2.0 * cylinder.r_low) if plain_ends else None,
        axis=tuple(map(float, sign * axis)),
        entry_point=tuple(map(float, foot + t_entry * axis)),
        entry_faces=_entry_faces(model, axis, ids, profile[0], t_entry),
        faces=tuple(sorted(faces)))


def _from_end(segment: _Segment, end: float, sign: float) -> _Segment:
    """The segment measured from the bore's ``end`` into the part (``sign`` +1 from the
    low end, -1 from the high end): ``low`` is then its depth nearer that end."""
    if sign > 0:
        return _Segment(segment.kind, segment.low - end, segment.high - end, segment.r_low,
                        segment.r_high, segment.semi_angle, segment.faces)
    return _Segment(segment.kind, end - segment.high, end - segment.low, segment.r_high,
                    segment.r_low, segment.semi_angle, segment.faces)


def _bottom(model: BRepModel, axis: np.ndarray, ids: set, segment: _Segment,
            end: float) -> tuple[str, str | None] | None:
    """("drill_point", None) when the run ends at ``end`` in a cone's apex, ("flat",
    face) when in a plane square to the axis there whose edges all bound the run (the
    disc at the bottom; an entry face has edges of its own), else None: the end is open."""
    radius = segment.r_low if abs(segment.low - end) < abs(segment.high - end) else segment.r_high
    if segment.kind is SurfaceKind.CONE and radius <= DIAMETER_SLACK:
        return ("drill_point", None)
    square = max(SQUARE_END_ANGLE, model.tolerances.angular)
    for face_id in sorted(neighbouring_faces(model, segment.faces) - ids):
        face = model.face(face_id)
        if (face.kind is SurfaceKind.PLANE and parallel(face.normal, axis, square)
                and abs(float(np.dot(face.normal_point, axis)) - end) <= DIAMETER_SLACK
                and all(set(model.faces_of_edge(e)) & ids for e in face.edge_ids())):
            return ("flat", face_id)
    return None


def neighbouring_faces(model: BRepModel, faces) -> set[str]:
    """The faces across the edges of ``faces`` (by id), theirs included."""
    return {n for f in faces for e in model.face(f).edge_ids() for n in model.faces_of_edge(e)}


def _enters_low(model: BRepModel, from_low: list[_Segment], from_high: list[_Segment]) -> bool:
    """Whether a through hole is entered from its low end: the end with a treatment, the
    larger when both have one (the screw head's side); with none, the high end, out of
    which the canonical axis points (the face a plan view along it shows)."""
    at_low = _treatment(model, from_low)[0]
    at_high = _treatment(model, from_high)[0]
    if at_low is None or at_high is None:
        return at_high is None and at_low is not None
    return at_low.diameter > at_high.diameter + DIAMETER_SLACK


def _read_profile(model: BRepModel, profile: list[_Segment], blind: bool):
    """(entry treatment, hole cylinder, exit treatment, drill point) of a profile
    measured from the entry, or None when it is no single hole cylinder between them."""
    entry, rest = _treatment(model, profile)
    exit_, point = None, None
    if blind:
        if len(rest) == 2 and rest[1].kind is SurfaceKind.CONE and rest[1].r_high <= DIAMETER_SLACK:
            point, rest = rest[1], rest[:1]
    elif rest:
        length = rest[-1].high
        flipped = [_from_end(s, length, -1) for s in reversed(rest)]
        exit_, flipped = _treatment(model, flipped)
        rest = [_from_end(s, length, -1) for s in reversed(flipped)]
    if len(rest) != 1 or rest[0].kind is not SurfaceKind.CYLINDER:
        return None
    return entry, rest[0], exit_, point


def _treatment(model: BRepModel, profile: list[_Segment]):
    """(treatment at the profile's open end or None, the rest of the profile): a cone
    widening to the end onto the hole's cylinder is a countersink, a larger cylinder
    with a flat step down to a smaller one a counterbore."""
    if len(profile) < 2:
        return None, profile
    first, second = profile[0], profile[1]
    if second.kind is not SurfaceKind.CYLINDER:
        return None, profile
    if (first.kind is SurfaceKind.CONE and first.r_low > first.r_high + DIAMETER_SLACK
            and abs(first.r_high - second.r_low) <= DIAMETER_SLACK):
        angle = math.degrees(2.0 * first.semi_angle)
        return EndTreatment("countersink", 2.0 * first.r_low, first.high - first.low, angle,
                            first.faces), profile[1:]
    if first.kind is SurfaceKind.CYLINDER and first.r_low > second.r_low + DIAMETER_SLACK:
        step = (neighbouring_faces(model, first.faces)
                & neighbouring_faces(model, second.faces)) - set(first.faces) - set(second.faces)
        steps = {f for f in step if model.face(f).kind is SurfaceKind.PLANE}
        if steps:
            return EndTreatment("counterbore", 2.0 * first.r_low, first.high - first.low,
                                None, tuple(sorted(set(first.faces) | steps))), profile[1:]
    return None, profile


def _entry_faces(model: BRepModel, axis: np.ndarray, ids: set, first: _Segment,
                 t_entry: float) -> tuple[str, ...]:
    """The faces the hole opens into: across the entry segment's edges that reach the
    entry plane."""
    faces: set[str] = set()
    for face_id in first.faces:
        for edge_id in model.face(face_id).edge_ids():
            along = model.edge(edge_id).points @ axis
            if np.min(np.abs(along - t_entry)) <= DIAMETER_SLACK:
                faces.update(model.faces_of_edge(edge_id))
    return tuple(sorted(faces - ids))
