"""Datums and baseline or chain dimensioning (thesis 4.4, 4.5, 9.2) on real solids."""
from __future__ import annotations

import FreeCAD
import Part
import pytest

from algorithms.decisions.datums import datum_along, datums
from algorithms.decisions.records import Datum
from algorithms.features.bores import bores
from algorithms.output.wording import sentence
from supermodel_wb.adapter import model_for_hidden_lines

from .test_view_selection import example, face_at

V = FreeCAD.Vector


def stepped_block():
    """Three steps of 20 along x, 10 high each, 40 deep along y: its tall back at x = 0."""
    profile = [(0, 0), (60, 0), (60, 10), (40, 10), (40, 20), (20, 20), (20, 30), (0, 30)]
    wire = Part.makePolygon([V(x, 0, z) for x, z in profile + profile[:1]])
    return model_for_hidden_lines(Part.Face(wire).extrude(V(0, 40, 0)))


def plate_with_holes(centres, radius=4.0, size=(100.0, 40.0, 10.0)):
    plate = Part.makeBox(*size)
    for x, y in centres:
        plate = plate.cut(Part.makeCylinder(radius, size[2], V(x, y, 0)))
    return model_for_hidden_lines(plate.Solids[0])


def by_axis(records):
    return {r.parameters["direction"]: r for r in records}


def test_the_stepped_block_is_dimensioned_from_its_base_and_its_back():
    model = stepped_block()
    records = by_axis(datums(model))
    base, back = records["Z"], records["X"]
    assert base.code is back.code is Datum.BASE_FACE
    assert base.parameters["faces"] == [face_at(model, (30, 20, 0)).id]
    assert back.parameters["faces"] == [face_at(model, (0, 20, 15)).id]
    assert [lv.position for lv in back.levels] == pytest.approx([0, 20, 40, 60])
    scheme = back.parameters["scheme"]
    assert scheme.code is Datum.BASELINE_SMALLER_W
    assert (scheme.parameters["w_datum"], scheme.parameters["w_chain"]) == (1, 3)
    assert records["Y"].symmetric and not back.symmetric
    assert "the base the part stands on, at 0" in sentence(base)


def test_a_hard_interface_bore_is_the_datum_across_its_axis():
    model = plate_with_holes([(30, 20)])
    (bore,) = bores(model)
    classes = {f: "HardInterface" for f in bore.faces}
    along_x = datum_along(model, (1, 0, 0), classes)
    assert along_x.code is Datum.HARD_INTERFACE_AXIS
    assert along_x.parameters["faces"] == list(bore.faces)
    assert along_x.parameters["position"] == pytest.approx(30)
    assert [lv.position for lv in along_x.levels] == pytest.approx([0, 30, 100])
    assert along_x.struts == ((1, 0), (1, 2))
    # Along the bore's own axis it locates nothing: the plate stands on its base.
    assert datum_along(model, (0, 0, 1), classes).code is Datum.BASE_FACE


def test_a_symmetric_part_without_interfaces_stands_on_its_base_and_is_symmetric():
    model = plate_with_holes([(50, 20)])
    for record in datums(model):
        assert record.code is Datum.BASE_FACE, sentence(record)
    records = by_axis(datums(model))
    assert records["X"].symmetric and records["Y"].symmetric and records["Z"].symmetric
    assert records["X"].parameters["symmetry"].parameters["position"] == pytest.approx(50)
    assert "symmetric about 50" in sentence(records["X"])


def test_a_row_of_hard_interface_bores_at_one_pitch_is_chained():
    model = plate_with_holes([(20, 20), (50, 20), (80, 20)])
    classes = {f: "HardInterface" for b in bores(model) for f in b.faces}
    record = datum_along(model, (1, 0, 0), classes)
    assert record.code is Datum.HARD_INTERFACE_AXIS
    assert record.parameters["position"] == pytest.approx(20)
    scheme = record.parameters["scheme"]
    assert scheme.code is Datum.CHAIN_EQUAL_PITCH
    assert scheme.parameters["count"] == 2 and scheme.parameters["pitch"] == pytest.approx(30)
    # Levels 0, 20, 50, 80, 100 from the datum at 20: the pitches chained 20-50-80.
    assert set(record.struts) == {(1, 0), (1, 2), (1, 4), (2, 3)}
    assert scheme.parameters["w_kept"] == 2 and scheme.parameters["w_datum"] == 1
    assert "2 equal pitches of 30" in sentence(record)


def test_the_mounting_plate():
    model, _ = example("mounting_plate.FCStd")
    records = by_axis(datums(model))
    assert set(records) == {"X", "Y", "Z"}
    assert all(r.code is Datum.BASE_FACE for r in records.values())
    assert records["Z"].parameters["position"] == pytest.approx(0)
    assert records["X"].parameters["position"] == pytest.approx(-60)
    # Along x: the side, the corner holes' axes, the bore's axis, the holes, the side.
    assert [lv.position for lv in records["X"].levels] == pytest.approx([-60, -50, 0, 50, 60])
    assert records["X"].symmetric and records["Y"].symmetric and not records["Z"].symmetric
    assert records["X"].parameters["scheme"].parameters["w_chain"] == 4
    # The bore a hard interface: along x and y it becomes the datum, at the centre.
    (bore,) = [b for b in bores(model) if not b.plain]
    classes = {f: "HardInterface" for f in bore.faces}
    centred = by_axis(datums(model, classes))
    assert centred["X"].code is centred["Y"].code is Datum.HARD_INTERFACE_AXIS
    assert centred["X"].parameters["position"] == pytest.approx(0)
    assert centred["Z"].code is Datum.BASE_FACE
