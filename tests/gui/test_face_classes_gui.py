"""GUI test of the face-class panel: FreeCAD's GUI under Xvfb runs ``face_class_macro.py``
once; each test below checks one part of the record it writes.

The screenshot and the record are kept in ``out/gui/`` (``face_classes.png`` and
``face_classes.json``; override with ``SUPERMODEL_FACE_CLASSES_SCREENSHOT``) so a person
can look at them.
"""
from __future__ import annotations

import pytest

from .gui_runner import gui_run_fixture, screenshot_of, step_of

gui_run = gui_run_fixture("face_class_macro.py", "SUPERMODEL_FACE_CLASSES_SCREENSHOT",
                          "face_classes.png", "face_classes.json")

#: Every test here reads the one FreeCAD run of ``gui_run``: with parallel workers
#: (pytest-xdist, --dist loadgroup) they all go to one worker, so FreeCAD runs once.
pytestmark = pytest.mark.xdist_group("gui_face_classes")


def test_command_is_in_the_toolbar_and_menu_and_active_on_a_solid(gui_run):
    detail = step_of(gui_run, "activate workbench")["detail"]
    assert "Face classes" in detail["toolbar"] and "Face classes" in detail["menu"]
    step_of(gui_run, "open example")
    step_of(gui_run, "select solid")


def test_command_opens_the_panel_listing_every_face_with_the_legend(gui_run):
    step_of(gui_run, "run command")
    detail = step_of(gui_run, "lists all faces")["detail"]
    assert detail["rows"] == 13  # the mounting plate's faces
    assert detail["header"] == ["Face", "Class", "Kind", "Source", "Thread", "Proposal"]
    assert set(detail["kinds"].values()) >= {"plane", "cylinder"}
    assert detail["sources"] == ["default"]
    assert len(detail["legend"]) == 6


def test_a_class_chosen_in_the_combo_is_stored_coloured_and_one_undo_step(gui_run):
    detail = step_of(gui_run, "set class in combo")["detail"]
    assert detail["class"] == "Guide"
    assert detail["undo_name"].startswith(f"Set {detail['face']} to Guide")


def test_suggest_shows_proposals_with_confidence_and_rule_without_storing_them(gui_run):
    detail = step_of(gui_run, "suggest classes")["detail"]
    assert detail["pending"], detail
    for text, tooltip in detail["proposals"].values():
        class_name, confidence = text.split()
        assert 0 < float(confidence) <= 1 and tooltip.startswith("rule: ")
    assert all(detail["stored_unchanged"][f] == "Boundary" for f in detail["pending"])


def test_a_face_clicked_in_the_3d_view_selects_its_row(gui_run):
    detail = step_of(gui_run, "pick face in 3D")["detail"]
    assert detail["face"] in detail["detail"]


def test_a_row_selected_selects_its_face_in_the_3d_view(gui_run):
    step_of(gui_run, "row selects face")


def test_apply_suggestions_is_one_undoable_step(gui_run):
    detail = step_of(gui_run, "apply suggestions and undo")["detail"]
    assert set(detail["sources_shown"].values()) == {"suggested"}


def test_a_thread_typed_into_a_cylinder_row_is_stored(gui_run):
    detail = step_of(gui_run, "type a thread")["detail"]
    assert detail["record"]["threaded"] == "M10x1.5"
    assert detail["undo_name"].startswith(f"Set {detail['face']} to")


def test_screenshot_is_a_real_picture_with_class_colours(gui_run):
    with screenshot_of(gui_run) as image:
        pixels = image.convert("RGB").resize((400, 250)).getdata()
    # The hard-interface red (217, 41, 36) shades on the faces and shows in the legend.
    reddish = sum(1 for r, g, b in pixels if r > 150 and g < 90 and b < 90)
    assert reddish > 20, f"only {reddish} red pixels: are the faces coloured?"


def test_closing_restores_the_colours_and_removes_the_observers(gui_run):
    detail = step_of(gui_run, "close panel")["detail"]
    assert detail["closed"]


def test_freecad_ends_by_the_macro_not_by_a_crash_or_the_watchdog(gui_run):
    expected = 0 if gui_run["ok"] else 1
    assert gui_run["exit_code"] == expected, gui_run["log"]
