"""SuperModel's GUI commands. Importing this module registers them with FreeCAD.

Each command runs its work through ``Gui.doCommandGui`` so that it shows in the Python
console and in recorded macros: the GUI and headless scripts share one code path.
"""
from __future__ import annotations

import FreeCAD as App
import FreeCADGui as Gui

import __main__

from .view_providers import icon_path, show_page

__all__ = ["COMMANDS", "MakeDrawingCommand", "FaceClassesCommand", "selected_solid_object"]

# The name the console code binds the result to, so the command can show its page.
RESULT_NAME = "supermodel_drawing"


def selected_solid_object():
    """The one selected object of the active document if it has a solid Shape, else None."""
    if App.ActiveDocument is None:
        return None
    selection = Gui.Selection.getSelection()
    if len(selection) != 1:
        return None
    shape = getattr(selection[0], "Shape", None)
    if shape is None or shape.isNull() or not shape.Solids:
        return None
    return selection[0]


def make_drawing_code(doc_name: str, obj_name: str, label: str) -> str:
    """The console code that makes a drawing of object ``obj_name`` in ``doc_name``, with
    FreeCAD's progress bar titled by the object's ``label``."""
    doc = f"App.getDocument({doc_name!r})"
    return (
        "import supermodel_wb\n"
        "from supermodel_wb.progress_bar import progress_bar\n"
        f"with progress_bar({'Drawing ' + label!r}) as progress:\n"
        f"    {RESULT_NAME} = supermodel_wb.make_drawing(\n"
        f"        {doc}, {doc}.getObject({obj_name!r}), progress=progress)"
    )


def _show_error(message: str) -> None:
    from PySide import QtGui

    QtGui.QMessageBox.critical(Gui.getMainWindow(), "SuperModel", message)


class _SolidCommand:
    """A command on the one selected solid: its icon, menu text and tool tip."""

    ICON = MENU = TIP = ""

    def GetResources(self):
        return {"Pixmap": icon_path(self.ICON), "MenuText": self.MENU, "ToolTip": self.TIP}

    def IsActive(self):
        return selected_solid_object() is not None


class MakeDrawingCommand(_SolidCommand):
    """Make a dimensioned TechDraw drawing of the selected solid."""

    ICON, MENU = "SuperModel_MakeDrawing.svg", "Make drawing"
    TIP = "Make a dimensioned TechDraw drawing of the selected solid"

    def Activated(self):
        obj = selected_solid_object()
        if obj is None:
            return
        doc = obj.Document
        pages_before = {o.Name for o in doc.Objects if o.isDerivedFrom("TechDraw::DrawPage")}
        try:
            Gui.doCommandGui(make_drawing_code(doc.Name, obj.Name, obj.Label))
        except Exception as error:  # noqa: BLE001
            # Any failure goes to the user; make_drawing has already aborted its transaction.
            App.Console.PrintError(f"SuperModel: {error}\n")
            _show_error(f"Could not make a drawing of {obj.Label}:\n\n{error}")
            return
        result = __main__.__dict__.get(RESULT_NAME)
        page = getattr(result, "Page", None)
        if page is None:  # the result has no Page link: fall back to the page it added
            new_pages = [o for o in doc.Objects
                         if o.isDerivedFrom("TechDraw::DrawPage") and o.Name not in pages_before]
            page = new_pages[0] if new_pages else None
        show_page(page)
        if result is not None:
            from .decision_panel import show_decision_panel

            show_decision_panel(result)


class FaceClassesCommand(_SolidCommand):
    """Open the face-class panel of the selected solid (thesis 4.5)."""

    ICON, MENU = "SuperModel_FaceClasses.svg", "Face classes"
    TIP = ("Give each face of the selected solid its function class (hard interface, "
           "guide, boundary...), with suggestions to confirm")

    def Activated(self):
        obj = selected_solid_object()
        if obj is None:
            return
        doc = f"App.getDocument({obj.Document.Name!r})"
        try:
            Gui.doCommandGui("import supermodel_wb.face_class_panel\n"
                             "supermodel_wb.face_class_panel.show_face_class_panel("
                             f"{doc}.getObject({obj.Name!r}))")
        except Exception as error:  # noqa: BLE001
            App.Console.PrintError(f"SuperModel: {error}\n")
            _show_error(f"Could not list the faces of {obj.Label}:\n\n{error}")


COMMANDS = ["SuperModel_MakeDrawing", "SuperModel_FaceClasses"]
Gui.addCommand("SuperModel_MakeDrawing", MakeDrawingCommand())
Gui.addCommand("SuperModel_FaceClasses", FaceClassesCommand())
