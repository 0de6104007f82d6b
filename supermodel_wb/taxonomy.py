"""Per-face function classes on the ``SuperModel`` object (thesis 4.5), kept across edits.

Each face of the source solid may carry a class, in the thesis's order of precedence:
Hard Interface, Soft Interface, Guide, Dam, Boundary, Signal; a face nobody classed is a
Boundary. With the class goes where it came from (``user``, ``suggested``) and, for
cylinders, a thread designation (C.22: "M6x1"). They live in the object's ``FaceClasses``
property as JSON with each face's signature, so that after the source recomputes (a Pad
length or a hole position edited) every face is found again geometrically
(``algorithms.model.face_signatures``, by ``supermodel_wb.face_records``); faces that
cannot be matched are listed in ``UnmatchedFaces`` and lose nothing silently. Every change
is one undoable transaction.
"""
from __future__ import annotations

import math

from algorithms.model.brep import SurfaceKind
from algorithms.model.face_signatures import signatures
from algorithms.model.function_classes import DEFAULT_CLASS, FUNCTION_CLASSES
from algorithms.standards import CLEARANCE_HOLES, COARSE_PITCH, TAPPING_DRILLS

from .adapter import model_from_solid
from .errors import SuperModelError
from .face_records import read_records, store_records
from .objects import SuperModel, largest_solid

__all__ = ["FUNCTION_CLASSES", "DEFAULT_CLASS", "attach", "supermodel_of", "set_face_class",
           "get_face_classes",
           "face_class_records", "suggest_face_classes", "apply_suggestions"]


def attach(doc, source):
    """The ``SuperModel`` object of ``source`` (made, in one transaction, if it has none):
    faces can be classed before any drawing is made."""
    found = supermodel_of(source)
    if found is not None:
        return found
    made = []

    def change():
        sm = doc.addObject("App::FeaturePython", f"{source.Name}_SuperModel")
        SuperModel(sm)
        sm.Label = f"{source.Label} SuperModel"
        sm.Source = source
        made.append(sm)

    _transaction_on(doc, f"Attach SuperModel to {source.Label}", change)
    doc.recompute()
    return made[0]


def supermodel_of(source):
    """The first ``SuperModel`` object whose source is ``source``, or None."""
    return next((o for o in source.InList if type(getattr(o, "Proxy", None)).__name__
                 == "SuperModel" and o.Source == source), None)


def _solid_model(sm):
    solid, _ = largest_solid(getattr(sm.Source, "Shape", None)) if sm.Source else (None, 0)
    if solid is None:
        raise SuperModelError(f"{sm.Label} has no source solid: link a solid to it first")
    return model_from_solid(solid)


def _transaction(sm, name: str, change) -> None:
    _transaction_on(sm.Document, name, change)


def _transaction_on(doc, name: str, change) -> None:
    """Run ``change`` as one undoable step; on error the document is as it was."""
    doc.openTransaction(name)
    try:
        change()
        doc.commitTransaction()
    except Exception:
        doc.abortTransaction()
        raise


def set_face_class(sm, face: str, class_name: str, threaded: str | None = None,
                   source: str = "user") -> None:
    """Give ``face`` ("Face3") of ``sm``'s source solid a function class (and a thread
    designation for a cylinder), as one undoable transaction."""
    if class_name not in FUNCTION_CLASSES:
        raise SuperModelError(f"{class_name!r} is no function class: use one of "
                              f"{', '.join(FUNCTION_CLASSES)}")
    model = _solid_model(sm)
    ids = {f.id: f for f in model.faces}
    if face not in ids:
        raise SuperModelError(f"{sm.Source.Label} has no {face}: its faces are Face1 to "
                              f"Face{len(model.faces)}")
    if threaded and ids[face].kind is not SurfaceKind.CYLINDER:
        raise SuperModelError(f"{face} is a {ids[face].kind.value}: only a cylinder can be "
                              "threaded")
    signature = signatures(model)[face].as_dict()

    def change():
        records = read_records(sm)
        records[face] = {"class": class_name, "source": source, "threaded": threaded or "",
                         "signature": signature}
        store_records(sm, records)

    _transaction(sm, f"Set {face} to {class_name}", change)


def get_face_classes(sm) -> dict[str, str]:
    """Every face of the source solid and its class (Boundary when nobody set one)."""
    records = read_records(sm)
    return {f.id: records.get(f.id, {}).get("class", DEFAULT_CLASS)
            for f in _solid_model(sm).faces}


def face_class_records(sm) -> list[dict]:
    """report.json's ``faces``: id, kind, class, class_source and threaded per face."""
    records = read_records(sm)
    return [{"id": f.id, "kind": f.kind.value,
             "class": records.get(f.id, {}).get("class", DEFAULT_CLASS),
             "class_source": records.get(f.id, {}).get("source", "default"),
             "threaded": records.get(f.id, {}).get("threaded", "")}
            for f in _solid_model(sm).faces]


def suggest_face_classes(sm) -> list[dict]:
    """Proposed classes with a confidence and the rule that proposes them (the user
    confirms with :func:`apply_suggestions`). The rules, in order; a face gets the first:

    1. A closed cavity's faces (the solid has a void): Dam, 0.8.
    2. A hole at a tapping-drill size (ISO 2306): threaded Mx hole, Hard Interface, 0.6.
    3. A hole at a whole-millimetre size up to 50 or an ISO 273 clearance size: a fit or
       a bolt hole, Hard Interface, 0.6.
    4. A hole longer than three diameters: an internal channel, Guide, 0.5.
    5. The base the part stands on (largest plane face on the outside): Hard Interface, 0.5.
    6. Many small free-form faces together (engraved or embossed text): Signal, 0.4.
    7. A large outer face (a tenth of the area or more): Boundary, 0.7.
    """
    solid, _ = largest_solid(sm.Source.Shape)
    model = model_from_solid(solid)
    total = sum(f.area for f in model.faces)
    void_faces = {f"Face{i + 1}" for i, face in enumerate(solid.Faces)
                  if len(solid.Shells) > 1 and any(face.isSame(g) for shell in solid.Shells[1:]
                                                   for g in shell.Faces)}
    planes = [f for f in model.faces if f.kind is SurfaceKind.PLANE]
    base = max(planes, key=lambda f: f.area).id if planes else None
    free_form = [f for f in model.faces if f.kind is SurfaceKind.OTHER and f.area < 0.005 * total]
    suggestions = []
    for face in model.faces:
        suggestion = _suggest(face, solid, void_faces, base, len(free_form) >= 10, total)
        if suggestion is not None:
            suggestions.append({"face": face.id, **suggestion})
    return suggestions


def _suggest(face, solid, void_faces, base, lettering, total) -> dict | None:
    hole = face.kind is SurfaceKind.CYLINDER and face.convex is False
    if face.id in void_faces:
        return {"class": "Dam", "confidence": 0.8, "rule": "face of a closed cavity"}
    if hole:
        diameter = 2 * face.surface.radius
        thread = next((m for m, drill in TAPPING_DRILLS.items()
                       if math.isclose(diameter, drill, abs_tol=0.05)), None)
        if thread is not None:
            return {"class": "HardInterface", "confidence": 0.6,
                    "threaded": f"M{thread:g}x{COARSE_PITCH[thread]:g}",
                    "rule": f"dia {diameter:g} is the tapping drill of M{thread:g}"}
        if (math.isclose(diameter, round(diameter), abs_tol=0.01) and diameter <= 50) or any(
                math.isclose(diameter, c, abs_tol=0.05) for c in CLEARANCE_HOLES.values()):
            return {"class": "HardInterface", "confidence": 0.6,
                    "rule": f"dia {diameter:g} is a standard fit or clearance size"}
        length = solid.Faces[int(face.id[4:]) - 1].Area / (math.pi * diameter)
        if length > 3 * diameter:
            return {"class": "Guide", "confidence": 0.5,
                    "rule": f"a bore {length:.0f} long, over three diameters: a channel"}
    if face.id == base:
        return {"class": "HardInterface", "confidence": 0.5, "rule": "the base it stands on"}
    if lettering and face.kind is SurfaceKind.OTHER and face.area < 0.005 * total:
        return {"class": "Signal", "confidence": 0.4, "rule": "small free-form faces: lettering"}
    if face.area >= 0.1 * total:
        return {"class": "Boundary", "confidence": 0.7, "rule": "a large outer face"}
    return None


def apply_suggestions(sm, suggestions: list[dict]) -> None:
    """Accept suggestions (all of them, or the ones the user kept), in one transaction."""
    model = _solid_model(sm)
    sigs = signatures(model)

    def change():
        records = read_records(sm)
        for s in suggestions:
            if s["class"] not in FUNCTION_CLASSES or s["face"] not in sigs:
                raise SuperModelError(f"cannot apply {s}: unknown class or face")
            records[s["face"]] = {"class": s["class"], "source": "suggested",
                                  "threaded": s.get("threaded", ""),
                                  "signature": sigs[s["face"]].as_dict()}
        store_records(sm, records)

    _transaction(sm, "Apply suggested face classes", change)
