"""The SuperModel object is parametric: an option property changed and the document
recomputed redraws its page, on real TechDraw objects, in one undoable step."""
from __future__ import annotations

import json
import os

import FreeCAD
import pytest

import supermodel_wb
from supermodel_wb import taxonomy
from supermodel_wb.objects import OPTION_PROPERTIES, drawing_options

from .test_view_selection import EXAMPLES


def edit_as_the_property_editor_does(doc, sm, **values):
    """Set properties and recompute inside one transaction, as FreeCAD's property editor
    does (AutoTransactionData, the default): the transaction opens at the edit and
    closes after the recompute it runs."""
    FreeCAD.setActiveTransaction(f"Edit {sm.Name}.{next(iter(values))}")
    for name, value in values.items():
        setattr(sm, name, value)
    doc.recompute()
    FreeCAD.closeActiveTransaction()


def by_label(page):
    return {v.Label: v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewPart")}


def page_state(sm) -> dict:
    """What a redraw changes, to compare before and after."""
    page = sm.Page
    return {"page": (page.Name, page.Label), "scale": page.Scale,
            "template": os.path.basename(page.Template.Template),
            "texts": dict(page.Template.EditableTexts),
            "views": sorted((v.Name, v.Label, tuple(v.Direction), v.X.Value, v.Y.Value,
                             v.HardHidden) for v in page.Views
                            if v.isDerivedFrom("TechDraw::DrawViewPart")),
            "dimensions": sum(1 for v in page.Views
                              if v.isDerivedFrom("TechDraw::DrawViewDimension"))}


@pytest.fixture
def mounting_plate():
    """The bundled mounting plate (its front view is drawn in section), undo on."""
    document = FreeCAD.openDocument(os.path.join(EXAMPLES, "mounting_plate.FCStd"))
    document.UndoMode = 1
    body = max((o for o in document.Objects if o.TypeId == "PartDesign::Body"),
               key=lambda o: o.Shape.Volume)
    yield document, body
    FreeCAD.closeDocument(document.Name)


def test_projection_redraws_the_page_and_undo_brings_both_back(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate)
    first = page_state(sm)
    page, front, top = sm.Page, by_label(sm.Page)["Front"], by_label(sm.Page)["Top"]
    assert top.Y.Value < front.Y.Value  # first angle: the plan below the front view

    edit_as_the_property_editor_does(doc, sm, Projection="third")
    third = page_state(sm)
    assert sm.Page is page and third["page"] == first["page"]  # the same page, redrawn
    assert third["template"].endswith("_third.svg") and first["template"].endswith("_first.svg")
    views = by_label(sm.Page)
    assert set(views) == {"Front", "Top", "Isometric"}
    assert views["Top"].Y.Value > views["Front"].Y.Value  # third angle: the plan above
    assert tuple(views["Top"].Direction) == pytest.approx((0, 0, 1))
    assert sm.isValid() and doc.UndoNames[0] == f"Edit {sm.Name}.Projection"
    assert len(doc.UndoNames) == 2 and len(views["Front"].getHiddenEdges()) >= 2

    doc.undo()  # one step: the old value and the old page together
    assert sm.Projection == "first" and page_state(sm) == first
    doc.recompute()
    assert page_state(sm) == first and sm.isValid()
    doc.redo()
    doc.recompute()
    assert sm.Projection == "third" and page_state(sm) == third


def test_hidden_lines_edited_by_a_script_redraw_in_a_step_of_their_own(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate)
    assert len(by_label(sm.Page)["Front"].getHiddenEdges()) >= 2
    sm.HiddenLines = False  # no transaction open: the redraw opens one
    doc.recompute()
    front = by_label(sm.Page)["Front"]
    assert not front.HardHidden and front.getHiddenEdges() == []
    assert doc.UndoNames[0] == f"Redraw {sm.Label}"
    doc.undo()
    doc.recompute()
    front = by_label(sm.Page)["Front"]
    assert sm.HiddenLines and front.HardHidden and len(front.getHiddenEdges()) >= 2
    assert sm.isValid()


def test_scale_sheet_and_title_redraw_the_page(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate, sheet="A3")
    edit_as_the_property_editor_does(doc, sm, Scale="1:2", Title="Bracket")
    page = sm.Page
    assert page.Scale == 0.5 and all(v.Scale == 0.5 for v in page.Views
                                     if v.Label != "Isometric")
    assert page.Template.EditableTexts["Scale"] == "1:2"
    assert page.Template.EditableTexts["Title"] == "Bracket"
    edit_as_the_property_editor_does(doc, sm, Sheet="A4", PictorialView=False)
    assert os.path.basename(sm.Page.Template.Template).startswith("A4_")
    assert set(by_label(sm.Page)) == {"Front", "Top"} and sm.isValid()


def test_a_scale_that_cannot_fit_fails_and_leaves_the_page(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate, sheet="A4")
    before, names = page_state(sm), sorted(o.Name for o in doc.Objects)
    edit_as_the_property_editor_does(doc, sm, Scale="5:1")
    assert not sm.isValid() and "do not fit on A4" in sm.getStatusString()
    assert "Scale" in sm.getStatusString()
    assert page_state(sm) == before and sorted(o.Name for o in doc.Objects) == names
    # Corrected, it is drawn; undone twice, the document is back where it was.
    edit_as_the_property_editor_does(doc, sm, Scale="1:2")
    assert sm.isValid() and sm.Page.Scale == 0.5
    doc.undo()
    doc.undo()
    doc.recompute()
    assert sm.Scale == "auto" and page_state(sm) == before and sm.isValid()


def test_an_option_changed_with_the_part_waits_for_the_part(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate)
    before = page_state(sm)
    plate.Shape = plate.Shape.copy()  # the part is touched, not yet recomputed
    sm.Projection = "third"
    doc.recompute()
    assert not sm.isValid() and "recompute once more" in sm.getStatusString()
    assert page_state(sm) == before
    doc.recompute()
    assert sm.isValid() and page_state(sm)["template"].endswith("_third.svg")


def test_sections_are_an_option_that_redraws(mounting_plate):
    doc, body = mounting_plate
    sm = supermodel_wb.make_drawing(doc, body)
    sections = [v for v in sm.Page.Views if v.isDerivedFrom("TechDraw::DrawViewSection")]
    assert [v.Label for v in sections] == ["SECTION A-A"]
    edit_as_the_property_editor_does(doc, sm, Sections=False)
    assert set(by_label(sm.Page)) == {"Front", "Top", "Isometric"}
    assert not any(v.isDerivedFrom("TechDraw::DrawViewSection") for v in sm.Page.Views)
    assert not any(o.Label.startswith("SECTION") for o in doc.Objects)
    doc.undo()
    doc.recompute()
    assert [v.Label for v in sm.Page.Views
            if v.isDerivedFrom("TechDraw::DrawViewSection")] == ["SECTION A-A"]


def test_a_drawing_made_without_sections_redraws_without_them(mounting_plate):
    doc, body = mounting_plate
    sm = supermodel_wb.make_drawing(doc, body, sections=False, section_strategy="S1")
    assert sm.Sections is False and sm.SectionStrategy == "S1"
    edit_as_the_property_editor_does(doc, sm, Projection="third")
    assert not any(v.isDerivedFrom("TechDraw::DrawViewSection") for v in sm.Page.Views)
    assert sm.isValid() and sm.Page.Template.Template.endswith("_third.svg")


def test_face_classes_survive_a_redraw(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate)
    taxonomy.set_face_class(sm, "Face1", "HardInterface")
    doc.recompute()  # the records as the object keeps them across recomputes
    classes = sm.FaceClasses
    edit_as_the_property_editor_does(doc, sm, Projection="third")
    assert sm.isValid() and sm.FaceClasses == classes
    assert taxonomy.get_face_classes(sm)["Face1"] == "HardInterface"


def test_every_editable_option_reaches_build_drawing(doc, plate):
    sm = supermodel_wb.make_drawing(doc, plate, projection="third", scale="1:2",
                                    view_selection="B", auxiliary_views=False,
                                    section_mode="off-line", title="Bracket")
    options = drawing_options(sm)
    assert set(options) == set(OPTION_PROPERTIES.values())
    assert options == {"projection": "third", "sheet": None, "scale": "1:2",
                       "hidden_lines": True, "pictorial": True, "title": "Bracket",
                       "view_selection": "B", "auxiliary_views": False, "sections": True,
                       "section_mode": "off-line", "section_strategy": None}
    for name in OPTION_PROPERTIES:
        assert sm.getEditorMode(name) == [], name
    for name in ("Source", "Page", "FaceClasses", "DecisionReport"):
        assert "ReadOnly" in sm.getEditorMode(name), name
    assert "Hidden" in sm.getEditorMode("DrawnOptions")


def test_an_object_with_no_page_shows_its_options_read_only(doc, plate):
    sm = taxonomy.attach(doc, plate)
    assert all("ReadOnly" in sm.getEditorMode(name) for name in OPTION_PROPERTIES)
    sm.Projection = "third"
    doc.recompute()
    assert sm.isValid()


def test_a_drawing_of_an_earlier_version_opens_as_drawn(doc, plate, tmp_path):
    """A document saved before the object was parametric: no DrawnOptions and none of
    the newer options. It opens without a redraw and takes what its page shows."""
    sm = supermodel_wb.make_drawing(doc, plate, sections=False, title="Bracket")
    for name in ("DrawnOptions", "Title", "ViewSelection", "AuxiliaryViews", "Sections",
                 "SectionMode", "SectionStrategy"):
        sm.removeProperty(name)
    before, name = page_state(sm), sm.Name
    path = str(tmp_path / "earlier.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    reopened = FreeCAD.openDocument(path)
    try:
        reopened.UndoMode = 1
        restored = reopened.getObject(name)
        assert json.loads(restored.DrawnOptions)["Projection"] == "first"
        assert (restored.Sections, restored.Title, restored.ViewSelection) == \
            (False, "Bracket", "B")
        reopened.recompute()
        assert page_state(restored) == before and restored.isValid()
        edit_as_the_property_editor_does(reopened, restored, Projection="third")
        assert restored.isValid() and restored.Page.Template.EditableTexts["Title"] == "Bracket"
        assert page_state(restored)["template"].endswith("_third.svg")
    finally:
        FreeCAD.closeDocument(reopened.Name)
