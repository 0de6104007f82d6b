"""Face signatures: finding a face again after the model changes (thesis 4.5 needs it).

The function of a surface (4.5) is the designer's knowledge, not the kernel's: when a Pad
length or a hole position is edited and the solid recomputes, the kernel renames faces
freely. A face is found again by what it is, not by its name: its surface kind, normal or
axis, radius, area, centroid and the kinds of its neighbours. Each match carries a
confidence; a face without a confident match is reported, never guessed.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .brep import BRepModel, SurfaceKind

__all__ = ["FaceSignature", "signatures", "match_faces", "MATCH_THRESHOLD"]

#: Below this confidence a face is reported as unmatched rather than reassigned.
MATCH_THRESHOLD = 0.7


@dataclass(frozen=True)
class FaceSignature:
    """What identifies a face across recomputes; ``size`` is the model's box diagonal."""

    kind: str
    direction: tuple[float, float, float]
    radius: float
    area: float
    centroid: tuple[float, float, float]
    neighbours: tuple[str, ...]
    size: float

    def as_dict(self) -> dict:
        return {"kind": self.kind, "direction": list(self.direction), "radius": self.radius,
                "area": self.area, "centroid": list(self.centroid),
                "neighbours": list(self.neighbours), "size": self.size}

    @classmethod
    def from_dict(cls, data: dict) -> "FaceSignature":
        return cls(data["kind"], tuple(data["direction"]), data["radius"], data["area"],
                   tuple(data["centroid"]), tuple(data["neighbours"]), data["size"])


def signatures(model: BRepModel) -> dict[str, FaceSignature]:
    """Every face's signature, by face id."""
    low, high = model.bounding_box()
    size = max(float(np.linalg.norm(np.subtract(high, low))), 1e-9)
    kinds = {f.id: f.kind.value for f in model.faces}
    result = {}
    for face in model.faces:
        neighbours = sorted(kinds[other] for edge in face.edge_ids()
                            for other in model.faces_of_edge(edge) if other != face.id)
        direction = face.normal if face.kind is SurfaceKind.PLANE else face.surface.axis
        d = np.asarray(direction, dtype=float)
        d = d / max(float(np.linalg.norm(d)), 1e-12)
        result[face.id] = FaceSignature(
            face.kind.value, tuple(round(float(c), 9) for c in d),
            round(float(face.surface.radius), 9), round(float(face.area), 9),
            tuple(round(float(c), 9) for c in face.centroid), tuple(neighbours),
            round(size, 9))
    return result


def _similarity(old: FaceSignature, new: FaceSignature) -> float:
    """How alike two faces are, 0 to 1: kind and direction must agree; radius, area,
    position and neighbours weigh in."""
    if old.kind != new.kind:
        return 0.0
    alignment = abs(float(np.dot(old.direction, new.direction)))
    if old.kind == SurfaceKind.PLANE.value:
        alignment = float(np.dot(old.direction, new.direction))   # a plane keeps its side
    if alignment < 0.999:
        return 0.0
    def closeness(a, b):
        return 1.0 - min(abs(a - b) / max(abs(a), abs(b), 1e-9), 1.0)
    radius = closeness(old.radius, new.radius) if old.radius or new.radius else 1.0
    area = closeness(old.area, new.area)
    shift = float(np.linalg.norm(np.subtract(old.centroid, new.centroid)))
    position = 1.0 - min(shift / (0.25 * max(old.size, new.size)), 1.0)
    a, b = list(old.neighbours), list(new.neighbours)
    common = sum(min(a.count(k), b.count(k)) for k in set(a) | set(b))
    neighbours = common / max(len(a), len(b), 1)
    # Position weighs most: two equal holes differ only in where they are.
    return 0.25 * radius + 0.15 * area + 0.40 * position + 0.20 * neighbours


def match_faces(old: dict[str, FaceSignature], new: dict[str, FaceSignature]
                ) -> tuple[dict[str, tuple[str, float]], list[str]]:
    """Old face id -> (new face id, confidence), best pairs first, each new face used
    once; and the old faces left without a confident match."""
    pairs = sorted(((_similarity(o, n), old_id, new_id) for old_id, o in old.items()
                    for new_id, n in new.items()), reverse=True)
    matched: dict[str, tuple[str, float]] = {}
    taken: set[str] = set()
    for score, old_id, new_id in pairs:
        if score < MATCH_THRESHOLD:
            break
        if old_id in matched or new_id in taken:
            continue
        matched[old_id] = (new_id, round(score, 4))
        taken.add(new_id)
    return matched, sorted(set(old) - set(matched), key=_face_number)


def _face_number(face_id: str) -> tuple[int, str]:
    digits = "".join(c for c in face_id if c.isdigit())
    return (int(digits) if digits else 0, face_id)
