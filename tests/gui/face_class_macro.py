"""Face-class panel test, run as a FreeCAD macro: ``freecad face_class_macro.py`` (Xvfb).

Opens the mounting plate, selects its solid, runs ``SuperModel_FaceClasses``, sets a class
with the panel's combo box, asks for suggestions, picks a face in the 3D view with a
mouse click, selects a row, takes a screenshot, applies the suggestions (undo, redo),
types a thread into a hole's row and closes the panel; writes a JSON record of every step
and exits. Driven by ``test_face_classes_gui.py``; writes ``out/gui/face_classes.png`` and
``face_classes.json`` beside it unless the environment says otherwise (see
``macro_support.py``).
"""
import os

import FreeCAD as App
import FreeCADGui as Gui
from macro_support import REPO, MacroRun, last_free_solid, settle
from PySide import QtCore, QtGui

WORKBENCH = "SuperModelWorkbench"
COMMAND = "SuperModel_FaceClasses"
EXAMPLE = os.path.join("resources", "examples", "mounting_plate.FCStd")
TABLE_NAME = "SuperModelFaceClassTable"

run = MacroRun("face classes", "face_classes.png", "face_classes.json")
state = {}


def same_colours(a, b, tol=0.01):
    return len(a) == len(b) and all(
        all(abs(x - y) <= tol for x, y in zip(ca[:3], cb[:3])) for ca, cb in zip(a, b))


def table():
    tables = Gui.getMainWindow().findChildren(QtGui.QTableWidget, TABLE_NAME)
    if not tables:
        raise AssertionError("no face-class table in the main window")
    return tables[0]


def rows():
    t = table()
    return [t.item(r, 0).text() for r in range(t.rowCount())]


def cell(face, column):
    t = table()
    return t.item(rows().index(face), column)


def taxonomy():
    import supermodel_wb.taxonomy

    return supermodel_wb.taxonomy


def panel_module():
    import supermodel_wb.face_class_panel

    return supermodel_wb.face_class_panel


def activate_workbench():
    Gui.activateWorkbench(WORKBENCH)
    actions = [a.objectName() for t in Gui.getMainWindow().findChildren(QtGui.QToolBar)
               if t.objectName() == "SuperModel" for a in t.actions()]
    # FreeCAD names a toolbar action after its command (Std_... or SuperModel_...).
    texts = [a.text() for t in Gui.getMainWindow().findChildren(QtGui.QToolBar)
             if t.objectName() == "SuperModel" for a in t.actions()]
    menus = [a.text() for m in Gui.getMainWindow().menuBar().actions()
             if m.text().replace("&", "") == "SuperModel" and m.menu()
             for a in m.menu().actions()]
    if "Face classes" not in texts or "Face classes" not in menus:
        raise AssertionError(f"Face classes not in the toolbar {texts} or the menu {menus}")
    return {"toolbar": texts, "menu": menus, "action_names": actions}


def open_example():
    doc = App.openDocument(os.path.join(REPO, EXAMPLE))
    doc.recompute()
    state["doc"], state["solid"] = doc, last_free_solid(doc, EXAMPLE)
    Gui.activeDocument().activeView().viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    return {"solid": state["solid"].Name, "faces": len(state["solid"].Shape.Faces)}


def select_solid():
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(state["solid"])
    command = Gui.Command.get(COMMAND)
    if command is None:
        raise AssertionError(f"{COMMAND} is not registered")
    if not command.isActive():
        raise AssertionError(f"{COMMAND} is not active with the solid selected")
    return [o.Name for o in Gui.Selection.getSelection()]


def run_command():
    Gui.runCommand(COMMAND)
    settle()
    if run.record["dialogs"]:
        raise AssertionError(f"error dialog: {run.record['dialogs'][-1]}")
    if not Gui.Control.activeDialog():
        raise AssertionError("no task panel open after the command")
    panel = panel_module().active_panel()
    if panel is None:
        raise AssertionError("the open task panel is not the face-class panel")
    state["panel"], state["sm"] = panel, panel.supermodel
    state["display"] = panel.display
    state["saved_colours"] = [tuple(c) for c in panel._saved_colours]
    # The task pane took width from the 3D view: fit the solid in what is left.
    Gui.activeDocument().activeView().viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    settle()
    return {"supermodel": state["sm"].Name, "display": panel.display.Name,
            "shown_while_open": [o.Name for o in panel._hidden]}


def lists_all_faces():
    listed = rows()
    solid_faces = len(state["solid"].Shape.Solids[0].Faces)
    expected = [f"Face{i + 1}" for i in range(solid_faces)]
    if listed != expected:
        raise AssertionError(f"rows {listed}, expected {expected}")
    t = table()
    header = [t.horizontalHeaderItem(c).text() for c in range(t.columnCount())]
    kinds = {f: cell(f, 2).text() for f in listed}
    sources = {cell(f, 3).text() for f in listed}
    legend = [w.text() for w in Gui.getMainWindow().findChildren(QtGui.QLabel)
              if w.objectName().startswith("legend_")]
    if legend != list(taxonomy().FUNCTION_CLASSES):
        raise AssertionError(f"legend {legend}")
    return {"rows": len(listed), "header": header, "kinds": kinds, "sources": sorted(sources),
            "legend": legend}


def pick_face_to_set():
    """A hole (cylinder) face: set it to Guide, a class no suggestion rule gives it."""
    kinds = {f: cell(f, 2).text() for f in rows()}
    return next(f for f, k in kinds.items() if k == "cylinder")


def set_class_in_combo():
    face = pick_face_to_set()
    doc = state["doc"]
    undo_before = doc.UndoCount
    colour_before = state["panel"].face_colour(face)
    combo = table().cellWidget(rows().index(face), 1)
    combo.setCurrentIndex(combo.findData("Guide"))  # as the user choosing it from the list
    settle()
    classes = taxonomy().get_face_classes(state["sm"])
    if classes[face] != "Guide":
        raise AssertionError(f"get_face_classes says {face} is {classes[face]}")
    colour = state["panel"].face_colour(face)
    expected = panel_module().CLASS_COLOURS["Guide"]
    if not same_colours([colour], [expected]) or same_colours([colour], [colour_before]):
        raise AssertionError(f"{face} colour {colour}, was {colour_before}, Guide is {expected}")
    if doc.UndoCount != undo_before + 1:
        raise AssertionError(f"undo steps {undo_before} -> {doc.UndoCount}, expected one more")
    if cell(face, 3).text() != "user":
        raise AssertionError(f"source column says {cell(face, 3).text()}")
    state["user_face"] = face
    return {"face": face, "class": classes[face], "colour": colour,
            "colour_before": colour_before, "undo_name": doc.UndoNames[0]}


def suggest():
    buttons = [b for b in Gui.getMainWindow().findChildren(QtGui.QPushButton)
               if b.text() == "Suggest classes"]
    if not buttons:
        raise AssertionError("no Suggest classes button")
    buttons[0].click()
    settle()
    proposals = {f: (cell(f, 5).text(), cell(f, 5).toolTip()) for f in rows()
                 if cell(f, 5).text()}
    expected = {s["face"] for s in taxonomy().suggest_face_classes(state["sm"])}
    if not proposals or set(proposals) != expected:
        raise AssertionError(f"proposals shown {sorted(proposals)}, rules give {sorted(expected)}")
    if not all(tip.startswith("rule: ") for _, tip in proposals.values()):
        raise AssertionError(f"a proposal without its rule: {proposals}")
    proposed = [f for f in rows() if cell(f, 3).text() == "proposed"]
    user_face = state["user_face"]
    if user_face in proposed or taxonomy().get_face_classes(state["sm"])[user_face] != "Guide":
        raise AssertionError(f"the user's {user_face} was overridden by a proposal")
    apply_button = [b for b in Gui.getMainWindow().findChildren(QtGui.QPushButton)
                    if b.text() == "Apply suggestions"][0]
    if not apply_button.isEnabled():
        raise AssertionError("Apply suggestions is not enabled with proposals shown")
    panel = state["panel"]
    painted = {f: panel.face_colour(f) for f in proposed}
    wrong = [f for f in proposed if not same_colours(
        [painted[f]], [panel_module().CLASS_COLOURS[panel.shown_class(f)]])]
    if wrong:
        raise AssertionError(f"proposed faces not painted in their proposed class: {wrong}")
    state["proposed"] = proposed
    return {"proposals": proposals, "pending": proposed,
            "stored_unchanged": taxonomy().get_face_classes(state["sm"])}


def viewer_widget():
    """The 3D view's viewport (a QOpenGLWidget in a QuarterWidget): it receives the mouse."""
    for widget in Gui.getMainWindow().findChildren(QtGui.QWidget):
        parent = widget.parentWidget()
        if widget.metaObject().className() == "QOpenGLWidget" and widget.isVisible() and \
                parent is not None and parent.metaObject().className().endswith("QuarterWidget"):
            return widget
    raise AssertionError("no visible 3D viewer")


def click(widget, x, y):
    point = QtCore.QPointF(x, y)
    for kind, buttons in ((QtCore.QEvent.MouseMove, QtCore.Qt.NoButton),
                          (QtCore.QEvent.MouseButtonPress, QtCore.Qt.LeftButton),
                          (QtCore.QEvent.MouseButtonRelease, QtCore.Qt.NoButton)):
        button = QtCore.Qt.NoButton if kind == QtCore.QEvent.MouseMove else QtCore.Qt.LeftButton
        event = QtGui.QMouseEvent(kind, point, button, buttons, QtCore.Qt.NoModifier)
        QtGui.QApplication.sendEvent(widget, event)
        settle(0.15)


def pick_in_3d():
    """Click a face in the 3D view with the mouse; its row must become the selected one."""
    view = Gui.ActiveDocument.ActiveView
    viewport = viewer_widget()
    height = viewport.height()
    panel, display = state["panel"], state["display"]
    table().setCurrentCell(0, 0)
    settle()
    tried = []
    # A face the isometric view shows: try each face's centre until the view reports it.
    for face in rows()[::-1]:
        index = panel.face_index[face]
        centre = display.Shape.Faces[index].CenterOfMass
        x, y = view.getPointOnScreen(centre)
        info = view.getObjectInfo((x, y))
        tried.append((face, x, y, info and info.get("Component")))
        if not info or info.get("Component") != f"Face{index + 1}":
            continue
        if face == rows()[table().currentRow()]:
            continue
        Gui.Selection.clearSelection()
        click(viewport, x, height - 1 - y)  # Coin counts y from the bottom, Qt from the top
        selected = [(s.ObjectName, list(s.SubElementNames)) for s in Gui.Selection.getSelectionEx()]
        row = table().currentRow()
        if rows()[row] != face:
            raise AssertionError(f"clicked {face} at {x},{y}: selection {selected}, "
                                 f"row {rows()[row]} is selected")
        state["picked"] = face
        return {"face": face, "screen": [x, y], "selection": selected, "row": row,
                "detail": panel.detail.text()}
    raise AssertionError(f"no face found under its own centre: {tried}")


def row_selects_face():
    face = next(f for f in rows() if f != state.get("picked"))
    table().setCurrentCell(rows().index(face), 0)
    settle()
    index = state["panel"].face_index[face]
    selected = [(s.ObjectName, list(s.SubElementNames)) for s in Gui.Selection.getSelectionEx()]
    if (state["display"].Name, [f"Face{index + 1}"]) not in selected:
        raise AssertionError(f"row {face} selected, the 3D selection is {selected}")
    # Back to the picked face, so that the screenshot shows it selected.
    table().setCurrentCell(rows().index(state.get("picked", face)), 0)
    settle()
    return {"face": face, "selection": selected}


def apply_and_undo():
    doc, sm = state["doc"], state["sm"]
    before = taxonomy().get_face_classes(sm)
    undo_before = doc.UndoCount
    [b for b in Gui.getMainWindow().findChildren(QtGui.QPushButton)
     if b.text() == "Apply suggestions"][0].click()
    settle()
    applied = taxonomy().get_face_classes(sm)
    records = {r["id"]: r for r in taxonomy().face_class_records(sm)}
    expected = {f: state["panel"].proposals[f]["class"] for f in state["proposed"]}
    if {f: applied[f] for f in expected} != expected:
        raise AssertionError(f"applied {applied}, proposals {expected}")
    if any(records[f]["class_source"] != "suggested" for f in expected):
        raise AssertionError(f"sources after apply: {records}")
    if doc.UndoCount != undo_before + 1:
        raise AssertionError(f"undo steps {undo_before} -> {doc.UndoCount}: not one step")
    shown = {f: cell(f, 3).text() for f in expected}
    doc.undo()
    settle()
    undone = taxonomy().get_face_classes(sm)
    if undone != before:
        raise AssertionError(f"after undo {undone}, before apply {before}")
    # The panel follows the undo (its document observer refreshes it).
    combos = {f: table().cellWidget(rows().index(f), 1).currentData() for f in rows()}
    if combos != undone:
        raise AssertionError(f"panel shows {combos} after undo, stored {undone}")
    doc.redo()
    settle()
    if taxonomy().get_face_classes(sm) != applied:
        raise AssertionError("redo did not restore the applied classes")
    return {"applied": expected, "sources_shown": shown, "undo_name": doc.UndoNames[0]
            if doc.UndoNames else None}


def type_thread():
    """Type a thread designation into a cylinder's Thread cell; a plane's is read-only."""
    face = next(f for f in rows() if cell(f, 2).text() == "cylinder" and f != state["user_face"])
    plane = next(f for f in rows() if cell(f, 2).text() == "plane")
    if cell(plane, 4).flags() & QtCore.Qt.ItemIsEditable:
        raise AssertionError(f"{plane}'s thread cell is editable")
    before = taxonomy().get_face_classes(state["sm"])[face]
    cell(face, 4).setText("M10x1.5")  # as the user typing it in
    settle()
    record_ = {r["id"]: r for r in taxonomy().face_class_records(state["sm"])}[face]
    if record_["threaded"] != "M10x1.5" or record_["class"] != before:
        raise AssertionError(f"after typing the thread: {record_}")
    return {"face": face, "record": record_, "undo_name": state["doc"].UndoNames[0]}


def close_panel():
    display, panel = state["display"], state["panel"]
    box = [b for b in Gui.getMainWindow().findChildren(QtGui.QDialogButtonBox) if b.isVisible()
           and b.button(QtGui.QDialogButtonBox.Close) is not None]
    if not box:
        raise AssertionError("no Close button on the task panel")
    box[0].button(QtGui.QDialogButtonBox.Close).click()
    settle()
    if Gui.Control.activeDialog():
        raise AssertionError("a task dialog is still open")
    colours = [tuple(c) for c in display.ViewObject.DiffuseColor]
    if not same_colours(colours, state["saved_colours"]):
        raise AssertionError(f"colours after close {colours[:3]}..., before "
                             f"{state['saved_colours'][:3]}...")
    shown_again = [o.Name for o in panel._hidden if o.ViewObject.Visibility]
    if shown_again:
        raise AssertionError(f"{shown_again} were hidden before the panel and are shown now")
    if panel_module().active_panel() is not None:
        raise AssertionError("the panel is still registered as open")
    # The observer is gone: a face picked now must not reach the closed panel.
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(display.Document.Name, display.Name, "Face1")
    settle()
    classes = taxonomy().get_face_classes(state["sm"])
    return {"colours": colours[:2], "closed": panel._closed, "classes_kept": classes}


def run_steps():
    Gui.getMainWindow().showMaximized()
    ok = run.step("activate workbench", activate_workbench)
    ok = run.step("open example", open_example) and ok
    if ok and run.step("select solid", select_solid) and run.step("run command", run_command):
        run.step("lists all faces", lists_all_faces)
        run.step("set class in combo", set_class_in_combo)
        run.step("suggest classes", suggest)
        run.step("pick face in 3D", pick_in_3d)
        run.step("row selects face", row_selects_face)
        # Let the 3D view repaint with the classes' colours before the screenshot.
        QtCore.QTimer.singleShot(1500, after_screenshot_wait)
        return
    run.finish()


def after_screenshot_wait():
    run.step("screenshot", run.save_screenshot)
    run.step("apply suggestions and undo", apply_and_undo)
    run.step("type a thread", type_thread)
    run.step("close panel", close_panel)
    run.finish()


run.start(run_steps)
