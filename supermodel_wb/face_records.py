"""The ``FaceClasses`` records of a ``SuperModel`` object, and finding them again.

``FaceClasses`` holds, as JSON by face name, each classed face's function class, where the
class came from, its thread and its geometric signature (thesis 4.5); ``UnmatchedFaces``
the faces not found again after the source changed. The document object keeps them up to
date on recompute (:func:`rematch`); ``supermodel_wb.taxonomy`` is the user's side. Both
read and write them here only, so neither module needs the other.
"""
from __future__ import annotations

import json

from algorithms.model.face_signatures import FaceSignature, match_faces, signatures

from .adapter import model_from_solid

__all__ = ["read_records", "store_records", "rematch"]


def read_records(sm) -> dict:
    """The face records of ``sm`` by face name (empty when nothing is classed)."""
    text = getattr(sm, "FaceClasses", "") or ""
    return json.loads(text) if text else {}


def store_records(sm, records: dict, unmatched: list[str] | None = None) -> None:
    """Write ``records`` (and, when given, the unmatched faces) to ``sm``."""
    sm.FaceClasses = json.dumps(records, sort_keys=True)
    if unmatched is not None:
        sm.UnmatchedFaces = json.dumps(unmatched)


def rematch(sm, solid) -> list[str]:
    """After the source recomputed to ``solid``: find every classed face again by its
    signature and rename its record; returns (and stores in ``UnmatchedFaces``) the faces
    that could not be found. Called by ``SuperModel.execute``, inside the recompute."""
    records = read_records(sm)
    if not records:
        return []
    new = signatures(model_from_solid(solid))
    old = {face: FaceSignature.from_dict(r["signature"]) for face, r in records.items()}
    matched, unmatched = match_faces(old, new)
    moved = {}
    for face, (new_face, confidence) in matched.items():
        moved[new_face] = dict(records[face], signature=new[new_face].as_dict(),
                               confidence=confidence)
    # An unmatched face keeps its record under its old name, marked, so nothing is lost.
    for face in unmatched:
        moved.setdefault(f"unmatched:{face}", dict(records[face], unmatched=True))
    store_records(sm, moved, unmatched)
    return unmatched
