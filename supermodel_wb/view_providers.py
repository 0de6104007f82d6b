"""View provider of the SuperModel document object, and GUI helpers it shares.

Imported only when ``FreeCAD.GuiUp``; it needs FreeCADGui but nothing at import time
beyond that, so importing it costs nothing.
"""
from __future__ import annotations

import os

import FreeCADGui as Gui

__all__ = ["ICON_DIR", "ViewProviderSuperModel", "icon_path", "show_page"]

ICON_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        "resources", "icons")


def icon_path(name: str) -> str:
    """Absolute path of the icon file ``name`` in ``resources/icons``."""
    return os.path.join(ICON_DIR, name)


def show_page(page) -> bool:
    """Open a TechDraw page in its own tab, as double-clicking it in the tree does.

    Returns whether a view of the page could be asked for.
    """
    if page is None or getattr(page, "ViewObject", None) is None:
        return False
    view_object = page.ViewObject
    if hasattr(view_object, "doubleClicked"):
        view_object.doubleClicked()
    else:
        view_object.show()
    # Fit the sheet in its tab once the tab is active and laid out.
    from PySide import QtCore

    QtCore.QTimer.singleShot(100, lambda: Gui.SendMsgToActiveView("ViewFit"))
    return True


def _paint_views_after_recompute(page) -> None:
    """Have TechDraw paint ``page``'s views again, from the event loop, once the page's
    document is not recomputing."""
    from PySide import QtCore

    def paint() -> None:
        try:
            recomputing, views = page.Document.Recomputing, page.Views
        except ReferenceError:  # the page went (an undo of the drawing) before this ran
            return
        if recomputing:
            QtCore.QTimer.singleShot(0, paint)
            return
        for view in views:
            view.requestPaint()

    QtCore.QTimer.singleShot(0, paint)


class ViewProviderSuperModel:
    """Shows the SuperModel object in the tree with its icon, the page as its child."""

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.ViewObject = vobj

    def getIcon(self):
        return icon_path("SuperModel.svg")

    def updateData(self, obj, prop: str) -> None:
        """When the page was drawn again (``DrawnOptions`` set: a redraw, or an undo of
        one), paint its views once more when the document has finished recomputing: a
        tab showing the page lays out a view moved onto it before the recompute has
        finished the view, its caption on top of its label."""
        if prop == "DrawnOptions" and getattr(obj, "Page", None) is not None:
            _paint_views_after_recompute(obj.Page)

    def claimChildren(self):
        page = self._page()
        return [page] if page is not None else []

    def doubleClicked(self, vobj):
        return show_page(self._page())

    def _page(self):
        vobj = getattr(self, "ViewObject", None)
        obj = getattr(vobj, "Object", None) if vobj is not None else None
        return getattr(obj, "Page", None) if obj is not None else None

    # Nothing to save: everything is recomputed from the document object's properties.
    def dumps(self):
        return None

    def loads(self, state):
        return None

    def __getstate__(self):
        return None

    def __setstate__(self, state):
        return None
