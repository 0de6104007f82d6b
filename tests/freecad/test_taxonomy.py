"""Function classes on a PartDesign body: set, carried across edits, saved, undone."""
from __future__ import annotations

import json
import os
import sys

import FreeCAD
import pytest
from FreeCAD import Placement, Rotation, Vector

for _root in ("/usr/share/freecad/Mod", "/usr/lib/freecad/Mod"):
    if os.path.isdir(os.path.join(_root, "PartDesign")) and _root not in sys.path:
        sys.path.append(_root)
        break

import Part  # noqa: E402

from supermodel_wb import taxonomy  # noqa: E402
from supermodel_wb.errors import SuperModelError  # noqa: E402


def padded_body(doc):
    """A 60 x 40 plate padded 10 from a sketch, with a dia 10 hole cut by a subtractive
    cylinder and a dia 8.5 (M10 tapping) hole: (body, pad, hole feature)."""
    import PartDesign  # noqa: F401
    import Sketcher

    body = doc.addObject("PartDesign::Body", "Body")
    sketch = body.newObject("Sketcher::SketchObject", "Profile")
    corners = [Vector(0, 0, 0), Vector(60, 0, 0), Vector(60, 40, 0), Vector(0, 40, 0)]
    for a, b in zip(corners, corners[1:] + corners[:1]):
        sketch.addGeometry(Part.LineSegment(a, b))
    for i in range(4):
        sketch.addConstraint(Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1))
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sketch
    pad.Length = 10
    hole = body.newObject("PartDesign::SubtractiveCylinder", "Hole")
    hole.Radius, hole.Height = 5, 30
    hole.Placement = Placement(Vector(15, 20, -5), Rotation())
    tapped = body.newObject("PartDesign::SubtractiveCylinder", "Tapped")
    tapped.Radius, tapped.Height = 4.25, 30
    tapped.Placement = Placement(Vector(45, 20, -5), Rotation())
    doc.recompute()
    return body, pad, hole


def faces_where(shape, test):
    return [f"Face{i + 1}" for i, f in enumerate(shape.Faces) if test(f)]


def test_classes_survive_edits_save_and_undo(doc, tmp_path):
    body, pad, hole = padded_body(doc)
    sm = taxonomy.attach(doc, body)
    shape = body.Shape
    top = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                      and abs(f.CenterOfMass.z - 10) < 1e-6)[0]
    bottom = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                         and abs(f.CenterOfMass.z) < 1e-6)[0]
    bore = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                       and abs(f.Surface.Radius - 5) < 1e-6)[0]
    side = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                       and abs(f.CenterOfMass.x - 60) < 1e-6)[0]
    chosen = {top: "SoftInterface", bottom: "HardInterface", bore: "HardInterface",
              side: "Guide"}
    for face, name in chosen.items():
        taxonomy.set_face_class(sm, face, name)
    assert {f: c for f, c in taxonomy.get_face_classes(sm).items() if f in chosen} == chosen
    assert list(taxonomy.get_face_classes(sm).values()).count("Boundary") == \
        len(shape.Faces) - len(chosen)

    # Undo takes back the last class, redo gives it again.
    doc.undo()
    assert taxonomy.get_face_classes(sm)[side] == "Boundary"
    doc.redo()
    assert taxonomy.get_face_classes(sm)[side] == "Guide"

    # Two parameters edited: the pad grows to 15 and the hole moves; faces are renamed
    # by the kernel as it likes, the classes follow the faces.
    pad.Length = 15
    hole.Placement = Placement(Vector(20, 25, -5), Rotation())
    doc.recompute()
    shape = body.Shape
    new_top = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                          and abs(f.CenterOfMass.z - 15) < 1e-6)[0]
    new_bore = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                           and abs(f.Surface.Radius - 5) < 1e-6)[0]
    new_side = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                           and abs(f.CenterOfMass.x - 60) < 1e-6)[0]
    new_bottom = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                             and abs(f.CenterOfMass.z) < 1e-6)[0]
    classes = taxonomy.get_face_classes(sm)
    expected = {new_top: "SoftInterface", new_bottom: "HardInterface",
                new_bore: "HardInterface", new_side: "Guide"}
    kept = sum(classes[f] == c for f, c in expected.items())
    unmatched = json.loads(sm.UnmatchedFaces or "[]")
    assert kept + len(unmatched) == len(expected)
    assert kept / len(expected) >= 0.95, (classes, unmatched)
    assert sm.Status.startswith("ok")

    # Saved and reloaded: all kept.
    path = str(tmp_path / "classes.FCStd")
    doc.saveAs(path)
    sm_name = sm.Name
    FreeCAD.closeDocument(doc.Name)
    reopened = FreeCAD.openDocument(path)
    try:
        sm2 = reopened.getObject(sm_name)
        assert {f: c for f, c in taxonomy.get_face_classes(sm2).items() if f in expected} \
            == expected
    finally:
        FreeCAD.closeDocument(reopened.Name)


def test_a_face_that_is_gone_is_reported_not_reassigned(doc):
    body, pad, hole = padded_body(doc)
    sm = taxonomy.attach(doc, body)
    bore = faces_where(body.Shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                       and abs(f.Surface.Radius - 5) < 1e-6)[0]
    taxonomy.set_face_class(sm, bore, "HardInterface")
    body.removeObject(hole)          # the hole is gone: nothing can take its class
    doc.removeObject(hole.Name)
    doc.recompute()
    assert json.loads(sm.UnmatchedFaces) == [bore]
    assert "not found again" in sm.Status
    assert "HardInterface" not in taxonomy.get_face_classes(sm).values()


def test_bad_input_is_refused_and_changes_nothing(doc):
    body, _, _ = padded_body(doc)
    sm = taxonomy.attach(doc, body)
    before = sm.FaceClasses
    with pytest.raises(SuperModelError, match="no function class"):
        taxonomy.set_face_class(sm, "Face1", "Important")
    with pytest.raises(SuperModelError, match="has no Face99"):
        taxonomy.set_face_class(sm, "Face99", "Boundary")
    plane = faces_where(body.Shape, lambda f: f.Surface.__class__.__name__ == "Plane")[0]
    with pytest.raises(SuperModelError, match="only a cylinder"):
        taxonomy.set_face_class(sm, plane, "HardInterface", threaded="M6x1")
    assert sm.FaceClasses == before


def test_suggestions_name_their_rule_and_can_be_applied(doc):
    body, _, _ = padded_body(doc)
    sm = taxonomy.attach(doc, body)
    suggestions = {s["face"]: s for s in taxonomy.suggest_face_classes(sm)}
    shape = body.Shape
    tapped = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                         and abs(f.Surface.Radius - 4.25) < 1e-6)[0]
    bore = faces_where(shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                       and abs(f.Surface.Radius - 5) < 1e-6)[0]
    assert suggestions[tapped]["threaded"] == "M10x1.5"
    assert suggestions[bore]["class"] == "HardInterface" and "fit" in suggestions[bore]["rule"]
    assert all(0 < s["confidence"] <= 1 and s["rule"] for s in suggestions.values())
    taxonomy.apply_suggestions(sm, list(suggestions.values()))
    records = {r["id"]: r for r in taxonomy.face_class_records(sm)}
    assert records[tapped]["threaded"] == "M10x1.5"
    assert records[bore]["class_source"] == "suggested"


def test_a_drawing_reads_the_classes_and_reports_every_face(doc):
    import supermodel_wb

    body, _, _ = padded_body(doc)
    sm = taxonomy.attach(doc, body)
    bore = faces_where(body.Shape, lambda f: f.Surface.__class__.__name__ == "Cylinder"
                       and abs(f.Surface.Radius - 5) < 1e-6)[0]
    taxonomy.set_face_class(sm, bore, "HardInterface")
    result = supermodel_wb.build_drawing(doc, body)
    faces = {f["id"]: f for f in result.report["faces"]}
    assert len(faces) == len(body.Shape.Faces)
    assert faces[bore]["class"] == "HardInterface" and faces[bore]["class_source"] == "user"
    assert {f["class"] for i, f in faces.items() if i != bore} == {"Boundary"}
    assert taxonomy.get_face_classes(result.supermodel)[bore] == "HardInterface"


def test_the_report_carries_the_draughting_history(doc):
    import supermodel_wb

    body, pad, _ = padded_body(doc)
    result = supermodel_wb.build_drawing(doc, body)
    history = result.report["history"]
    length = next(r for r in history if r["source_object"] == "Pad"
                  and r["source_property"] == "Length")
    assert length["value1"] == pytest.approx(10.0)
    top = faces_where(body.Shape, lambda f: f.Surface.__class__.__name__ == "Plane"
                      and abs(f.CenterOfMass.z - 10) < 1e-6)
    assert set(top) <= set(length["faces"])
    assert "history" in result.report["history_note"]


def test_every_face_classed_keeps_its_class_through_edits_and_an_added_feature(doc):
    """All faces classed (the six classes in turn); two parameters edited and a feature
    added: the share of faces that keep their class is measured, and every face that did
    not is reported."""
    body, pad, hole = padded_body(doc)
    sm = taxonomy.attach(doc, body)

    def where(shape):
        """Each face by what it is (kind, rounded radius, normal side, centre), which the
        edits below leave alone for every face that still exists."""
        keys = {}
        for i, f in enumerate(shape.Faces):
            kind = f.Surface.__class__.__name__
            if kind == "Cylinder":
                key = (kind, round(f.Surface.Radius, 3), round(f.Surface.Center.x, 3) > 30)
            else:
                n = f.normalAt(*f.Surface.parameter(f.CenterOfMass))
                key = (kind, tuple(round(c) for c in n))
            keys[key] = f"Face{i + 1}"
        return keys

    before = where(body.Shape)
    assert len(before) == len(body.Shape.Faces)          # every face told apart
    given = {}
    for number, (key, face) in enumerate(sorted(before.items(), key=lambda kv: kv[1])):
        given[key] = taxonomy.FUNCTION_CLASSES[number % len(taxonomy.FUNCTION_CLASSES)]
        taxonomy.set_face_class(sm, face, given[key])
    pad.Length = 14
    hole.Placement = Placement(Vector(18, 22, -5), Rotation())
    extra = body.newObject("PartDesign::SubtractiveCylinder", "Extra")
    extra.Radius, extra.Height = 2, 30
    extra.Placement = Placement(Vector(30, 10, -5), Rotation())
    doc.recompute()
    after = where(body.Shape)
    classes = taxonomy.get_face_classes(sm)
    kept = [key for key, name in given.items() if classes.get(after.get(key)) == name]
    unmatched = json.loads(sm.UnmatchedFaces or "[]")
    share = len(kept) / len(given)
    print(f"{len(kept)} of {len(given)} classed faces kept their class ({share:.0%}); "
          f"unmatched: {unmatched}")
    assert share >= 0.95
    assert len(given) - len(kept) == len(unmatched)
    new_hole = next(name for key, name in after.items() if key[:2] == ("Cylinder", 2.0))
    assert classes[new_hole] == "Boundary"              # the new face is no one's
