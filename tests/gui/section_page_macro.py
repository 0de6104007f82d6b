"""Section page test, run as a FreeCAD macro: ``freecad section_page_macro.py`` (Xvfb).

For the mounting plate and the ribbed bracket in turn: opens the example, selects its solid,
runs ``SuperModel_MakeDrawing``, waits for TechDraw's views, reads the section view
(``TechDraw::DrawViewSection``) and what the GUI's page window draws of it: the
QGraphicsScene of the page's tab, where the section's cut faces carry their hatch lines
and its parent view the cutting-plane line with arrows and letters. Each page is rendered
from that scene to a PNG (``gui-section.png``, ``gui-section-ribbed.png``) beside the main
window's screenshot, and a JSON record of every step is written before FreeCAD exits.

Driven by ``test_section_page_gui.py``; writes ``out/gui/section_window.png`` and
``section_page.json`` beside it unless the environment says otherwise (see
``macro_support.py``).
"""
import json
import os

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

from macro_support import REPO, MacroRun, last_free_solid, settle

WORKBENCH = "SuperModelWorkbench"
COMMAND = "SuperModel_MakeDrawing"
EXAMPLES = (
    # (key, example file, the PNG of its page)
    ("plate", "mounting_plate.FCStd", "gui-section.png"),
    ("ribbed", "ribbed_bracket.FCStd", "gui-section-ribbed.png"),
)

# TechDraw's QGraphicsItem::type() values (src/Mod/TechDraw/Gui/QGIUserTypes.h, 0.20).
USER = 65536
QGI_TYPES = {
    USER + 101: "QGIView", USER + 102: "QGIViewPart", USER + 103: "QGIEdge",
    USER + 104: "QGIFace", USER + 105: "QGIVertex", USER + 106: "QGIViewDimension",
    USER + 108: "QGIViewSection", USER + 109: "QGIArrow", USER + 110: "QGIViewCollection",
    USER + 130: "QGCustomText", USER + 133: "QGCustomRect", USER + 135: "QGCustomLabel",
    USER + 136: "QGCustomBorder", USER + 150: "QGITemplate", USER + 153: "QGISVGTemplate",
    USER + 160: "TemplateTextField", USER + 170: "QGIPrimPath", USER + 171: "QGICMark",
    USER + 172: "QGISectionLine", USER + 174: "QGICenterLine", USER + 180: "QGICaption",
    2: "path", 3: "rect", 6: "line", 8: "text", 9: "simpletext", 10: "group",
}
TEXT_TYPES = {USER + 130, USER + 135, USER + 180, 8}
VIEW_TYPES = {USER + 101, USER + 102, USER + 108}
REZ = 10.0  # scene units a mm (TechDraw's Rez::guiX)

run = MacroRun("section page", "section_window.png", "section_page.json")
state = {}


def manifest():
    with open(os.path.join(REPO, "resources", "examples", "manifest.json")) as f:
        return {e["file"]: e for e in json.load(f)["examples"]}


def type_name(item):
    return QGI_TYPES.get(item.type(), str(item.type()))


def item_text(item):
    """The plain text of a text item TechDraw made (QGCustomText, QGCustomLabel)."""
    import shiboken2
    from PySide2 import QtWidgets

    graphics_object = item.toGraphicsObject()
    if graphics_object is None:
        return None
    text_item = shiboken2.wrapInstance(shiboken2.getCppPointer(graphics_object)[0],
                                       QtWidgets.QGraphicsTextItem)
    return text_item.toPlainText()


def as_path_item(item):
    """A TechDraw path item (QGIPrimPath, QGIArrow: no type PySide knows) as a
    QGraphicsPathItem, to read its path."""
    import shiboken2
    from PySide2 import QtWidgets

    if isinstance(item, QtWidgets.QGraphicsPathItem):
        return item
    return shiboken2.wrapInstance(shiboken2.getCppPointer(item)[0], QtWidgets.QGraphicsPathItem)


def scene_points(item):
    """The points of a path item's path, in scene coordinates (y down)."""
    path_item = as_path_item(item)
    path = path_item.path()
    points = []
    for i in range(path.elementCount()):
        element = path.elementAt(i)
        p = path_item.mapToScene(QtCore.QPointF(element.x, element.y))
        points.append((p.x(), p.y(), bool(element.isMoveTo())))
    return points


def arrow_direction(item):
    """Where an arrowhead (a filled triangle) points on the sheet, as a unit vector with y
    up: from the middle of its shortest side to the opposite corner."""
    corners = []
    for x, y, _ in scene_points(item):
        if all(abs(x - a) > 1e-6 or abs(y - b) > 1e-6 for a, b in corners):
            corners.append((x, y))
    if len(corners) < 3:
        return None
    corners = corners[:3]
    sides = [(((corners[i][0] - corners[j][0]) ** 2 + (corners[i][1] - corners[j][1]) ** 2),
              i, j, 3 - i - j) for i, j in ((0, 1), (0, 2), (1, 2))]
    _, i, j, k = min(sides)
    mx, my = (corners[i][0] + corners[j][0]) / 2, (corners[i][1] + corners[j][1]) / 2
    dx, dy = corners[k][0] - mx, -(corners[k][1] - my)
    norm = (dx * dx + dy * dy) ** 0.5 or 1.0
    return [round(dx / norm, 4), round(dy / norm, 4)]


def line_angles(item):
    """The sheet angles (degrees, 0..180, y up) of a path item's straight pieces."""
    angles, previous = [], None
    for x, y, move in scene_points(item):
        if previous is not None and not move:
            dx, dy = x - previous[0], -(y - previous[1])
            if abs(dx) + abs(dy) > 1e-6:
                import math

                angles.append(round(math.degrees(math.atan2(dy, dx)) % 180.0, 2))
        previous = (x, y)
    return angles


def descendants(item):
    for child in item.childItems():
        yield child
        yield from descendants(child)


def rect_of(rect):
    return [round(v, 1) for v in (rect.x(), rect.y(), rect.width(), rect.height())]


def activate_workbench():
    Gui.activateWorkbench(WORKBENCH)
    active = type(Gui.activeWorkbench()).__name__
    if active != WORKBENCH:
        raise AssertionError(f"active workbench is {active}")
    return {"workbench": active}


def open_example(key, file_name):
    def step():
        doc = App.openDocument(os.path.join(REPO, "resources", "examples", file_name))
        doc.recompute()
        name = manifest()[file_name].get("object")
        solid = doc.getObject(name) if name else None
        if solid is None:
            solid = last_free_solid(doc, file_name)
        state[key] = {"doc": doc, "solid": solid}
        Gui.activeDocument().activeView().viewIsometric()
        Gui.SendMsgToActiveView("ViewFit")
        return {"document": doc.Name, "solid": solid.Name, "label": solid.Label}
    return step


def make_drawing(key):
    """Make drawing, as the user does: select the solid, run the toolbar command."""
    def step():
        doc, solid = state[key]["doc"], state[key]["solid"]
        Gui.Selection.clearSelection()
        Gui.Selection.addSelection(solid)
        if not Gui.Command.get(COMMAND).isActive():
            raise AssertionError(f"{COMMAND} is not active with {solid.Name} selected")
        before = {o.Name for o in doc.Objects if o.isDerivedFrom("TechDraw::DrawPage")}
        dialogs = len(run.record["dialogs"])
        Gui.runCommand(COMMAND)
        settle(0.5)
        if len(run.record["dialogs"]) > dialogs:
            raise AssertionError(f"error dialog: {run.record['dialogs'][-1]}")
        pages = [o for o in doc.Objects
                 if o.isDerivedFrom("TechDraw::DrawPage") and o.Name not in before]
        if len(pages) != 1:
            raise AssertionError(f"Make drawing added {len(pages)} pages")
        page = pages[0]
        from supermodel_wb.techdraw_page import wait_for_views

        wait_for_views(page, timeout_s=90)
        settle(1.0)
        state[key]["page"] = page
        return {"page": page.Name, "label": page.Label,
                "views": {v.Label: v.TypeId for v in page.Views}}
    return step


def section_objects(key):
    """The page's DrawViewSections, their parents and what TechDraw computed of them."""
    def step():
        page = state[key]["page"]
        page.Document.recompute()
        sections = [v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewSection")]
        if not sections:
            raise AssertionError(f"no TechDraw::DrawViewSection on {page.Label}: "
                                 f"{[(v.Label, v.TypeId) for v in page.Views]}")
        found = []
        for view in sections:
            base = view.BaseView
            found.append({
                "name": view.Name, "label": view.Label, "type": view.TypeId,
                "caption": getattr(view, "Caption", None),
                "base_view": base.Label if base is not None else None,
                "base_name": base.Name if base is not None else None,
                "base_in_page": base is not None and base in page.Views,
                "symbol": view.SectionSymbol,
                "cut_surface_display": view.CutSurfaceDisplay,
                "pattern": view.NameGeomPattern,
                "pattern_file": os.path.basename(view.FileGeomPattern),
                "hatch_scale": view.HatchScale,
                "normal": list(view.SectionNormal), "origin": list(view.SectionOrigin),
                "direction": list(view.Direction),
                "section_direction": view.SectionDirection,
                "source": [o.Name for o in view.Source],
                "visible_edges": len(view.getVisibleEdges()),
                "hidden_edges": len(view.getHiddenEdges()),
                "touched": "Touched" in view.State, "invalid": "Invalid" in view.State,
                "base_visible_edges": len(base.getVisibleEdges()) if base is not None else 0,
                "base_direction": list(base.Direction) if base is not None else None,
                "base_x_direction": list(base.XDirection) if base is not None else None,
                "show_section_line": getattr(base.ViewObject, "ShowSectionLine", None)
                if base is not None else None,
                "section_line_style": str(getattr(base.ViewObject, "SectionLineStyle", ""))
                if base is not None else None,
            })
        state[key]["sections"] = sections
        return {"sections": found,
                "views": {v.Label: {"type": v.TypeId, "x": v.X.Value, "y": v.Y.Value,
                                    "scale": v.Scale}
                          for v in page.Views}}
    return step


def page_window(key):
    """The page's tab in the main window (an MDI window holding a QGraphicsView)."""
    def step():
        page = state[key]["page"]
        if page.ViewObject is None:
            raise AssertionError(f"{page.Name} has no view object")
        mdi = Gui.getMainWindow().findChild(QtGui.QMdiArea)
        windows = [w for w in mdi.subWindowList()
                   if w.widget() is not None and page.Label in w.windowTitle()]
        if not windows:
            # Opened like a double click in the tree when the command did not.
            page.ViewObject.doubleClicked()
            settle(0.5)
            windows = [w for w in mdi.subWindowList()
                       if w.widget() is not None and page.Label in w.windowTitle()]
        if not windows:
            raise AssertionError(f"no page window titled {page.Label!r} among "
                                 f"{[w.windowTitle() for w in mdi.subWindowList()]}")
        window = windows[-1]
        mdi.setActiveSubWindow(window)
        window.showMaximized()
        settle(0.3)
        Gui.SendMsgToActiveView("ViewFit")
        settle(0.5)
        graphics = window.findChildren(QtGui.QGraphicsView)
        if not graphics:
            raise AssertionError(f"the page window {window.windowTitle()!r} has no "
                                 "QGraphicsView")
        state[key]["window"], state[key]["graphics"] = window, graphics[0]
        return {"title": window.windowTitle(), "active": mdi.activeSubWindow() is window,
                "widget": window.widget().metaObject().className(),
                "graphics_view": graphics[0].metaObject().className(),
                "active_view": type(Gui.activeView()).__name__,
                "items": len(graphics[0].scene().items())}
    return step


def view_item_summary(item):
    """A QGIView of the page: its texts, its children by kind, its hatch and section lines."""
    parts = list(descendants(item))
    counts = {}
    for child in parts:
        counts[type_name(child)] = counts.get(type_name(child), 0) + 1
    texts = [t for t in (item_text(c) for c in parts if c.type() in TEXT_TYPES) if t]
    faces = [c for c in parts if c.type() == USER + 104]
    hatch_lines = [sum(1 for g in descendants(face) if g.type() in (2, 6)) for face in faces]
    angles = sorted({a for face in faces for g in descendants(face) if g.type() == 2
                     for a in line_angles(g)})
    section_lines = []
    for line in (c for c in parts if c.type() == USER + 172):
        inner = list(descendants(line))
        section_lines.append({
            "visible": line.isVisible(),
            "rect": rect_of(line.sceneBoundingRect()),
            "arrow_directions": [arrow_direction(c) for c in inner if c.type() == USER + 109],
            "arrow_positions": [[round(c.scenePos().x(), 1), round(c.scenePos().y(), 1)]
                                for c in inner if c.type() == USER + 109],
            "letters": [[item_text(c), rect_of(c.sceneBoundingRect())]
                        for c in inner if c.type() in TEXT_TYPES],
            "arrows": sum(1 for c in inner if c.type() == USER + 109),
            "arrows_visible": sum(1 for c in inner if c.type() == USER + 109 and c.isVisible()),
            "texts": [t for t in (item_text(c) for c in inner if c.type() in TEXT_TYPES) if t],
            "parts": sorted({type_name(c) for c in inner}),
        })
    return {"type": type_name(item), "rect": rect_of(item.sceneBoundingRect()),
            "texts": texts, "counts": counts, "faces": len(faces),
            "hatch_lines_per_face": hatch_lines, "hatch_angles": angles,
            "section_lines": section_lines,
            "pos": [round(item.scenePos().x(), 1), round(item.scenePos().y(), 1)],
            "visible_texts": [t for t in (item_text(c) for c in parts
                                          if c.type() in TEXT_TYPES and c.isVisible()) if t]}


def page_scene(key):
    """What the page window draws: each TechDraw view of the scene, found by its label."""
    def step():
        scene = state[key]["graphics"].scene()
        settle(0.5)
        views = [i for i in scene.items() if i.type() in VIEW_TYPES]
        summaries = [view_item_summary(i) for i in views]
        by_label = {}
        labels = {v.Label for v in state[key]["page"].Views}
        for item, summary in zip(views, summaries):
            own = [t for t in summary["texts"] if t in labels]
            by_label.setdefault(own[0] if own else f"?{len(by_label)}", summary)
        # The scene's scale: a view's item sits at its X, -Y (mm) times REZ.
        rez = {}
        for view in state[key]["page"].Views:
            if view.Label in by_label and abs(view.X.Value) > 1:
                rez[view.Label] = round(by_label[view.Label]["pos"][0] / view.X.Value, 3)
        sheet = sheet_rect(key)
        overlaps = []
        names = [n for n in by_label if not n.startswith("?")]
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                ra = QtCore.QRectF(*by_label[a]["rect"])
                rb = QtCore.QRectF(*by_label[b]["rect"])
                if ra.intersects(rb):
                    common = ra.intersected(rb)
                    overlaps.append([a, b, rect_of(common)])
        outside = [n for n in names
                   if not sheet.contains(QtCore.QRectF(*by_label[n]["rect"]))]
        return {"views": by_label, "totals": _totals(scene.items()), "rez": rez,
                "overlaps": overlaps, "outside_sheet": outside, "sheet": rect_of(sheet)}
    return step


def _totals(items):
    totals = {}
    for item in items:
        totals[type_name(item)] = totals.get(type_name(item), 0) + 1
    return totals


def sheet_rect(key):
    """The sheet in scene coordinates: TechDraw puts its template's (0, 0) corner at the
    scene's origin, y up the sheet being y down the scene, at 10 scene units a mm."""
    template = state[key]["page"].Template
    width, height = float(template.Width) * REZ, float(template.Height) * REZ
    return QtCore.QRectF(0.0, -height, width, height)


def render_page(key, file_name):
    """The page window's scene, the whole sheet, rendered to a PNG 2400 pixels wide."""
    def step():
        scene = state[key]["graphics"].scene()
        sheet = sheet_rect(key)
        width = 2400
        height = int(round(width * sheet.height() / sheet.width()))
        image = QtGui.QImage(width, height, QtGui.QImage.Format_ARGB32)
        image.fill(QtGui.QColor("white"))
        painter = QtGui.QPainter(image)
        painter.setRenderHint(QtGui.QPainter.Antialiasing)
        painter.setRenderHint(QtGui.QPainter.TextAntialiasing)
        scene.render(painter, QtCore.QRectF(0, 0, width, height), sheet)
        painter.end()
        path = os.path.join(os.path.dirname(run.screenshot_path), file_name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if not image.save(path, "PNG"):
            raise AssertionError(f"could not save {path}")
        # Where each view lies in the picture, to look at (and test) its pixels.
        k = width / sheet.width()
        boxes = {}
        for item in scene.items():
            if item.type() in VIEW_TYPES:
                r = item.sceneBoundingRect()
                label = next((t for t in (item_text(c) for c in descendants(item)
                                          if c.type() == USER + 135) if t), type_name(item))
                boxes[label] = [round((r.x() - sheet.x()) * k), round((r.y() - sheet.y()) * k),
                                round(r.width() * k), round(r.height() * k)]
        return {"path": path, "size": [width, height], "sheet": rect_of(sheet),
                "pixels_per_mm": k * REZ, "boxes": boxes}
    return step


def close_panel():
    Gui.Control.closeDialog()
    settle(0.3)


def run_steps():
    Gui.getMainWindow().showMaximized()
    run.step("activate workbench", activate_workbench)
    state["queue"] = list(EXAMPLES)
    QtCore.QTimer.singleShot(200, next_example)


def next_example():
    if not state["queue"]:
        QtCore.QTimer.singleShot(
            500, lambda: (run.step("screenshot", run.save_screenshot), run.finish()))
        return
    key, file_name, png = state["queue"].pop(0)
    ok = run.step(f"{key}: open example", open_example(key, file_name))
    ok = ok and run.step(f"{key}: make drawing", make_drawing(key))
    if ok:
        run.step(f"{key}: section objects", section_objects(key))
        if run.step(f"{key}: page window", page_window(key)):
            # Let the page's views paint in their tab before reading and rendering them.
            QtCore.QTimer.singleShot(1500, lambda: after_paint(key, png))
            return
    QtCore.QTimer.singleShot(200, next_example)


def after_paint(key, png):
    run.step(f"{key}: page scene", page_scene(key))
    run.step(f"{key}: render page", render_page(key, png))
    if state["queue"]:
        close_panel()
    QtCore.QTimer.singleShot(200, next_example)


run.start(run_steps)
