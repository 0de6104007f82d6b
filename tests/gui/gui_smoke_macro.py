"""GUI smoke test, run as a FreeCAD macro: ``freecad gui_smoke_macro.py`` (under Xvfb).

Activates the SuperModel workbench, makes a drawing of a solid with the toolbar command,
undoes and redoes it, redraws it with an edited option and undoes that, takes a
screenshot, writes a JSON record of every step and exits.
Driven by ``test_gui_smoke.py``; writes ``out/gui/screenshot.png`` and ``result.json``
beside it unless the environment says otherwise (see ``macro_support.py``).
"""
import os

import FreeCAD as App
import FreeCADGui as Gui
from macro_support import REPO, MacroRun, last_free_solid, settle
from PySide import QtCore, QtGui

WORKBENCH = "SuperModelWorkbench"
COMMAND = "SuperModel_MakeDrawing"
EXAMPLE = os.path.join("resources", "examples", "mounting_plate.FCStd")

run = MacroRun("gui smoke", "screenshot.png", "result.json")
state = {}


def drawing_pages(doc):
    return [o for o in doc.Objects if o.isDerivedFrom("TechDraw::DrawPage")]


def page_summary(doc):
    pages = drawing_pages(doc)
    if not pages:
        raise AssertionError("no TechDraw::DrawPage in the document")
    views = {p.Name: [v.Name for v in p.Views] for p in pages}
    if not any(views.values()):
        raise AssertionError(f"pages have no views: {views}")
    return views


def activate_workbench():
    Gui.activateWorkbench(WORKBENCH)
    active = type(Gui.activeWorkbench()).__name__
    if active != WORKBENCH:
        raise AssertionError(f"active workbench is {active}")
    toolbars = [t.objectName() for t in Gui.getMainWindow().findChildren(QtGui.QToolBar)
                if t.isVisible()]
    if "SuperModel" not in toolbars:
        raise AssertionError(f"no SuperModel toolbar among {toolbars}")
    return {"workbench": active, "icon": Gui.activeWorkbench().Icon}


def open_example():
    path = os.path.join(REPO, EXAMPLE)
    if os.path.exists(path):
        doc = App.openDocument(path)
        source = EXAMPLE
    else:
        doc = App.newDocument("GuiSmoke")
        box = doc.addObject("Part::Box", "Box")
        box.Length, box.Width, box.Height = 80, 50, 10
        source = "a Part::Box (no example file yet)"
    doc.recompute()
    state["doc"], state["solid"] = doc, last_free_solid(doc, source)
    Gui.SendMsgToActiveView("ViewFit")
    Gui.activeDocument().activeView().viewIsometric()
    return {"source": source, "solid": state["solid"].Name}


def select_solid():
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(state["solid"])
    command = Gui.Command.get(COMMAND) if hasattr(Gui, "Command") else None
    if command is not None and not command.isActive():
        raise AssertionError(f"{COMMAND} is not active with the solid selected")
    return [o.Name for o in Gui.Selection.getSelection()]


def run_command():
    Gui.runCommand(COMMAND)
    QtGui.QApplication.processEvents()
    if run.record["dialogs"]:
        raise AssertionError(f"error dialog: {run.record['dialogs'][-1]}")
    return page_summary(state["doc"])


def decision_panel():
    """The panel the command opens after the drawing: one row per drawn view."""
    dialog = Gui.Control.activeDialog()
    if not dialog:
        raise AssertionError("no task panel open after Make drawing")
    panels = [w for w in Gui.getMainWindow().findChildren(QtGui.QTreeWidget)
              if w.headerItem().text(0) == "View"]
    if not panels:
        raise AssertionError("the open task panel is not the decision panel")
    tree = panels[0]
    rows = [tree.topLevelItem(i).text(0) for i in range(tree.topLevelItemCount())]
    if "Front" not in rows:
        raise AssertionError(f"no Front view among the panel's rows {rows}")
    front = tree.topLevelItem(rows.index("Front"))
    children = [front.child(i).text(0) for i in range(front.childCount())]
    # The plate's front view is drawn in section: Algorithms D and E say why.
    for wanted in ("Algorithm D (on-line)", "Algorithm E", "hatching"):
        if wanted not in children:
            raise AssertionError(f"the Front row has no {wanted!r} among {children}")
    return {"rows": rows, "front": front.text(1), "front_children": children}


def undo():
    state["doc"].undo()
    pages = drawing_pages(state["doc"])
    if pages:
        raise AssertionError(f"pages left after undo: {[p.Name for p in pages]}")


def redo():
    state["doc"].redo()
    summary = page_summary(state["doc"])
    page = drawing_pages(state["doc"])[0]
    page.ViewObject.doubleClicked()
    return summary


def page_tabs():
    return [w.windowTitle() for w in Gui.getMainWindow().findChildren(QtGui.QMdiSubWindow)]


def redraw_edited_option():
    """Projection edited as the property editor edits it (one transaction around the
    edit and the recompute it runs), the page open in its tab: the page is redrawn in
    place, its tab stays, and the edit with the new page is one undo step."""
    doc = state["doc"]
    sm = next(o for o in doc.Objects if type(getattr(o, "Proxy", None)).__name__ == "SuperModel")
    page, old_views = sm.Page, sorted(v.Name for v in sm.Page.Views)
    state["supermodel"], state["old_views"] = sm, old_views
    App.setActiveTransaction(f"Edit {sm.Name}.Projection")
    sm.Projection = "third"
    doc.recompute()
    App.closeActiveTransaction()
    settle(1.0)
    template = os.path.basename(page.Template.Template)
    if not sm.isValid() or sm.Page is not page or not template.endswith("_third.svg"):
        raise AssertionError(f"not redrawn: {sm.getStatusString()}, {template}")
    if sorted(v.Name for v in page.Views) == old_views:
        raise AssertionError("the page kept its old views")
    if not any(page.Label in title for title in page_tabs()):
        raise AssertionError(f"the page's tab closed: {page_tabs()}")
    if doc.UndoNames[0] != f"Edit {sm.Name}.Projection":
        raise AssertionError(f"undo steps {doc.UndoNames}")
    return {"template": template, "tabs": page_tabs(), "undo": doc.UndoNames[:2]}


def undo_redraw():
    doc, sm = state["doc"], state["supermodel"]
    doc.undo()
    doc.recompute()
    settle(1.0)
    views = sorted(v.Name for v in sm.Page.Views)
    if sm.Projection != "first" or views != state["old_views"] or not sm.isValid():
        raise AssertionError(f"undo left {sm.Projection}, {views}")
    return {"views": views, "tabs": page_tabs()}


def run_steps():
    Gui.getMainWindow().showMaximized()
    run.step("activate workbench", activate_workbench)
    run.step("open example", open_example)
    if "solid" in state:
        run.step("select solid", select_solid)
        if run.step("run command", run_command):
            run.step("decision panel", decision_panel)
            run.step("undo", undo)
            if run.step("redo", redo) and run.step("redraw", redraw_edited_option):
                run.step("undo redraw", undo_redraw)
    # Let the page's views and the 3D view paint before the screenshot.
    QtCore.QTimer.singleShot(
        2500, lambda: (run.step("screenshot", run.save_screenshot), run.finish()))


run.start(run_steps)
