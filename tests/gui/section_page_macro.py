"""Section page test, run as a FreeCAD macro: ``freecad section_page_macro.py`` (Xvfb).

For the mounting plate and then the ribbed bracket: opens the example, selects its solid,
runs ``SuperModel_MakeDrawing`` as the user does, waits for TechDraw's views, reads the
section view (``TechDraw::DrawViewSection``) and then what the page's tab in the GUI draws
of it: its QGraphicsScene, where TechDraw puts each view as a QGIView item with its edges
(the cosmetic ones last: centre lines, and on a section with a rib cut lengthwise our
hatching and the rib's junction lines, TechDraw's own hatch being hidden there), its cut
faces with their hatch lines, its label and caption, and on the section's parent view
the cutting-plane line with its arrows and letters. The hatching the drawing decided
(angle, pitch, ribs) is read from the SuperModel object's DecisionReport. The page is
also exported as SVG
(as the user would print it) and rendered from the scene to a PNG, the whole sheet
(``gui-section.png``, ``gui-section-ribbed.png``) beside the main window's screenshot; a
JSON record of every step is written before FreeCAD exits.

Positions in the record are on the sheet, in mm, y up (TechDraw's X/Y): the scene has
10 units a mm and y down.

Driven by ``test_section_page_gui.py``; writes ``out/gui/section_window.png``,
``section_page.json`` and the page PNGs beside it unless the environment says otherwise
(see ``macro_support.py``).
"""
import json
import math
import os

import FreeCAD as App
import FreeCADGui as Gui
from macro_support import REPO, MacroRun, last_free_solid, settle
from PySide import QtCore, QtGui

WORKBENCH = "SuperModelWorkbench"
COMMAND = "SuperModel_MakeDrawing"
#: key, example file, the PNG of its page.
EXAMPLES = (
    ("plate", "mounting_plate.FCStd", "gui-section.png"),
    ("ribbed", "ribbed_bracket.FCStd", "gui-section-ribbed.png"),
)
#: Points of the parts on their cutting planes (model mm), and whether the section should
#: show them hatched: cut material is, a hole is not, nor a rib cut lengthwise (ISO 128-50;
#: the ribbed bracket's rib fills the inside corner at x = 40, legs 30 from y = 60, z = 10:
#: the centre of its inscribed circle). Each is at least 0.75 pitch from any edge.
PROBES = {
    "plate": [("material right of the bore", (35.0, 0.0, 7.5), True),
              ("material left of the bore", (-35.0, 0.0, 7.5), True),
              ("the bore", (0.0, 0.0, 4.5), False)],
    "ribbed": [("base flange between hole and rib", (40.0, 40.0, 5.0), True),
               ("base flange in front of its hole", (40.0, 3.5, 3.0), True),
               ("upright above its hole", (40.0, 66.5, 66.5), True),
               ("the base flange's hole", (40.0, 15.0, 3.0), False),
               ("the rib, cut lengthwise", (40.0, 51.2, 18.8), False)],
}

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
EDGE, FACE, ARROW, SECTION_LINE = USER + 103, USER + 104, USER + 109, USER + 172
DIMENSION = USER + 106
LABEL, CAPTION, BORDER = USER + 135, USER + 180, USER + 136
TEXT_TYPES = {USER + 130, LABEL, CAPTION, 8}
VIEW_TYPES = {USER + 101, USER + 102, USER + 108}
PATH = 2
REZ = 10.0  # scene units a mm (TechDraw's Rez::guiX)

run = MacroRun("section page", "section_window.png", "section_page.json")
state = {}


# --------------------------------------------------------------------- scene helpers
def type_name(item):
    return QGI_TYPES.get(item.type(), str(item.type()))


def descendants(item):
    for child in item.childItems():
        yield child
        yield from descendants(child)


def own_descendants(item):
    """A view's own items: its dimensions are children of its item (TechDraw's
    addDimToParent) but are the page's annotations, not the view's drawing."""
    for child in item.childItems():
        if child.type() == DIMENSION:
            continue
        yield child
        yield from own_descendants(child)


def item_text(item):
    """The plain text of a text item TechDraw made (QGCustomText, -Label, QGICaption)."""
    import shiboken2
    from PySide2 import QtWidgets

    graphics_object = item.toGraphicsObject()
    if graphics_object is None:
        return None
    text_item = shiboken2.wrapInstance(shiboken2.getCppPointer(graphics_object)[0],
                                       QtWidgets.QGraphicsTextItem)
    return text_item.toPlainText()


def as_path_item(item):
    """A TechDraw path item (QGIPrimPath, QGIArrow: types PySide does not know) as the
    QGraphicsPathItem it is, to read its path."""
    import shiboken2
    from PySide2 import QtWidgets

    if isinstance(item, QtWidgets.QGraphicsPathItem):
        return item
    return shiboken2.wrapInstance(shiboken2.getCppPointer(item)[0], QtWidgets.QGraphicsPathItem)


def to_mm(point):
    """A scene point on the sheet: mm, y up."""
    return (point.x() / REZ, -point.y() / REZ)


def mm_rect(rect):
    """A scene rectangle on the sheet: [x0, y0, x1, y1] in mm, y up."""
    return [round(rect.left() / REZ, 2), round(-rect.bottom() / REZ, 2),
            round(rect.right() / REZ, 2), round(-rect.top() / REZ, 2)]


def union(rects):
    if not rects:
        return None
    return [min(r[0] for r in rects), min(r[1] for r in rects),
            max(r[2] for r in rects), max(r[3] for r in rects)]


def intersects(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def path_points(item):
    """The points of a path item's path on the sheet (mm, y up), each with whether it
    starts a new piece."""
    path_item = as_path_item(item)
    path = path_item.path()
    points = []
    for i in range(path.elementCount()):
        element = path.elementAt(i)
        x, y = to_mm(path_item.mapToScene(QtCore.QPointF(element.x, element.y)))
        points.append((x, y, bool(element.isMoveTo())))
    return points


def segments(item):
    """The straight pieces of a path item on the sheet: [[x0, y0], [x1, y1]] in mm."""
    pieces, previous = [], None
    for x, y, move in path_points(item):
        if previous is not None and not move and (x, y) != previous:
            pieces.append([[round(previous[0], 3), round(previous[1], 3)],
                           [round(x, 3), round(y, 3)]])
        previous = (x, y)
    return pieces


def arrow_direction(item):
    """Where an arrowhead (a filled triangle) points on the sheet, a unit vector with y
    up: from the middle of its shortest side to the opposite corner."""
    corners = []
    for x, y, _ in path_points(item):
        if all(abs(x - a) > 1e-6 or abs(y - b) > 1e-6 for a, b in corners):
            corners.append((x, y))
    if len(corners) < 3:
        return None
    corners = corners[:3]
    sides = [((corners[i][0] - corners[j][0]) ** 2 + (corners[i][1] - corners[j][1]) ** 2,
              i, j, 3 - i - j) for i, j in ((0, 1), (0, 2), (1, 2))]
    _, i, j, k = min(sides)
    dx = corners[k][0] - (corners[i][0] + corners[j][0]) / 2
    dy = corners[k][1] - (corners[i][1] + corners[j][1]) / 2
    norm = math.hypot(dx, dy) or 1.0
    return [round(dx / norm, 4), round(dy / norm, 4)]


def distance_to_segment(point, segment):
    (x0, y0), (x1, y1) = segment
    px, py = point
    dx, dy = x1 - x0, y1 - y0
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((px - x0) * dx + (py - y0) * dy) / length2))
    return math.hypot(px - (x0 + t * dx), py - (y0 + t * dy))


# --------------------------------------------------------------------- steps
def manifest():
    with open(os.path.join(REPO, "resources", "examples", "manifest.json")) as f:
        return {e["file"]: e for e in json.load(f)["examples"]}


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


def part_views(page):
    """The page's views of the part: its dimensions are views of the page too, drawn by
    the scene as dimensions, not as views."""
    return [v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewPart")]


def make_drawing(key):
    """Make drawing as the user does: select the solid, run the toolbar command."""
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
                "template": os.path.basename(page.Template.Template),
                "views": {v.Label: v.TypeId for v in part_views(page)}}
    return step


def view_axes(view):
    """The view's right and up directions in the model (TechDraw: up = Direction x X)."""
    direction, right = view.Direction, view.XDirection
    return right, direction.cross(right)


def kept_solid(view):
    """What a section keeps of its source: TechDraw removes what lies on the side its
    SectionNormal points to."""
    import Part

    shape = view.Source[0].Shape
    normal = App.Vector(view.SectionNormal).normalize()
    size = shape.BoundBox.DiagonalLength * 4
    tool = Part.makeBox(size, size, size, App.Vector(-size / 2, -size / 2, 0))
    tool.Placement = App.Placement(view.SectionOrigin, App.Rotation(App.Vector(0, 0, 1),
                                                                    normal))
    return shape.cut(tool)


def to_sheet(view, centre, point):
    """A model point on the sheet (mm, y up), in a view centred on ``centre`` as TechDraw
    centres its views (the middle of the shape's box at the view's X, Y)."""
    right, up = view_axes(view)
    offset = App.Vector(*point) - centre
    return [round(view.X.Value + view.Scale * offset.dot(right), 3),
            round(view.Y.Value + view.Scale * offset.dot(up), 3)]


def reported_sections(page):
    """What the drawing's decision report says of each sectional view, by its label: the
    hatching decided (angle, pitch on the sheet, lines) and the ribs found (8.3.3). It is
    the ``DecisionReport`` of the SuperModel object whose Page is ``page`` (what the
    decision panel shows; report.json's ``sectional_view``)."""
    owners = [o for o in page.InList if getattr(o, "DecisionReport", "")
              and getattr(o, "Page", None) is page]
    if not owners:
        raise AssertionError(f"no SuperModel object with a DecisionReport links {page.Label}")
    found = {}
    for view in json.loads(owners[0].DecisionReport).get("views", []):
        drawn = view.get("sectional_view")
        if not drawn:
            continue
        hatching = drawn.get("hatching", {})
        found[drawn["label"]] = {
            "view": view["name"], "role": drawn.get("role"),
            "angle_deg": hatching.get("angle_deg"),
            "pitch_on_sheet_mm": hatching.get("pitch_on_sheet_mm"),
            "hatch_lines": hatching.get("lines"),
            "ribs": sum(1 for r in drawn.get("ribs", []) if r.get("rib")),
        }
    return found


def cosmetic_format(edge):
    """A cosmetic edge's LineFormat: style (1 continuous, 4 chain), weight in mm, colour,
    shown."""
    style, weight, colour, visible = edge.Format
    return {"style": int(style), "weight": round(float(weight), 4),
            "colour": [round(c, 3) for c in colour[:3]], "visible": bool(visible)}


def section_objects(key):
    """The page's DrawViewSections, their parents and what TechDraw computed of them."""
    def step():
        from supermodel_wb.techdraw_page import pat_pattern

        page = state[key]["page"]
        page.Document.recompute()
        sections = [v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewSection")]
        if not sections:
            raise AssertionError(f"no TechDraw::DrawViewSection on {page.Label}: "
                                 f"{[(v.Label, v.TypeId) for v in page.Views]}")
        found = []
        state[key]["pitch"], state[key]["probes"] = {}, {}
        reported = reported_sections(page)
        for view in sections:
            base = view.BaseView
            pat_pitch = None
            if view.CutSurfaceDisplay == "PatHatch":
                _, spacing = pat_pattern(view.FileGeomPattern, view.NameGeomPattern)
                pat_pitch = round(view.HatchScale * spacing, 4)
            report = reported.get(view.Label) or next(
                (r for label, r in reported.items() if view.Label.startswith(label)), {})
            kept = kept_solid(view)
            centre = kept.BoundBox.Center
            provider = view.ViewObject
            # The pitch the probes are measured with: TechDraw's (PAT) hatch's, else the
            # one the drawing decided (its cosmetic hatching's).
            pitch = pat_pitch or report.get("pitch_on_sheet_mm")
            if not pitch:
                raise AssertionError(f"{view.Label}: no hatch pitch (CutSurfaceDisplay "
                                     f"{view.CutSurfaceDisplay}, report {report})")
            state[key]["pitch"][view.Name] = pitch
            state[key]["probes"][view.Name] = [(name, to_sheet(view, centre, point), hatched)
                                              for name, point, hatched in PROBES.get(key, [])]
            found.append({
                "name": view.Name, "label": view.Label, "type": view.TypeId,
                "caption": getattr(view, "Caption", None),
                "base_view": base.Label if base is not None else None,
                "base_type": base.TypeId if base is not None else None,
                "base_in_page": base is not None and base in page.Views,
                "symbol": view.SectionSymbol,
                "cut_surface_display": view.CutSurfaceDisplay,
                "pattern": view.NameGeomPattern,
                "pattern_file": os.path.basename(view.FileGeomPattern),
                "pitch_mm": pat_pitch,
                "report": report,
                "cosmetic_edges": [cosmetic_format(e) for e in view.CosmeticEdges],
                "line_width": float(getattr(provider, "LineWidth", 0.0)),
                "geom_hatch_color": (list(provider.GeomHatchColor)
                                     if "GeomHatchColor" in provider.PropertiesList else None),
                "normal": list(view.SectionNormal), "origin": list(view.SectionOrigin),
                "direction": list(view.Direction), "x_direction": list(view.XDirection),
                "section_direction": view.SectionDirection,
                "source": [o.Name for o in view.Source],
                "visible_edges": len(view.getVisibleEdges()),
                "hidden_edges": len(view.getHiddenEdges()),
                "state": list(view.State),
                "kept_volume": round(kept.Volume, 1),
                "source_volume": round(view.Source[0].Shape.Volume, 1),
                "kept_centre": list(centre),
                "view_provider": {p: str(getattr(provider, p)) for p in provider.PropertiesList
                                  if "Color" in p or "Hatch" in p or p in ("KeepLabel",
                                                                          "Weight")},
                "base_direction": list(base.Direction),
                "base_right_up": [list(v) for v in view_axes(base)],
                "base_show_section_line": getattr(base.ViewObject, "ShowSectionLine", None),
                "base_section_line_style": str(getattr(base.ViewObject, "SectionLineStyle",
                                                       "")),
                # Where the cutting plane crosses the parent, by TechDraw's centring.
                "plane_on_base": to_sheet(base, base.Source[0].Shape.BoundBox.Center,
                                          tuple(view.SectionOrigin)),
            })
        state[key]["sections"] = sections
        return {"sections": found,
                "views": {v.Label: {"type": v.TypeId, "x": v.X.Value, "y": v.Y.Value,
                                    "scale": v.Scale}
                          for v in part_views(page)}}
    return step


def page_window(key):
    """The page's tab in the main window: an MDI window holding TechDraw's QGraphicsView."""
    def step():
        page = state[key]["page"]
        if page.ViewObject is None:
            raise AssertionError(f"{page.Name} has no view object")
        mdi = Gui.getMainWindow().findChild(QtGui.QMdiArea)

        def windows():
            return [w for w in mdi.subWindowList()
                    if w.widget() is not None and page.Label in w.windowTitle()]

        opened_by_command = bool(windows())
        if not opened_by_command:  # open it as a double click in the tree does
            page.ViewObject.doubleClicked()
            settle(0.5)
        if not windows():
            raise AssertionError(f"no page window titled {page.Label!r} among "
                                 f"{[w.windowTitle() for w in mdi.subWindowList()]}")
        window = windows()[-1]
        mdi.setActiveSubWindow(window)
        window.showMaximized()
        settle(0.3)
        Gui.SendMsgToActiveView("ViewFit")
        settle(0.5)
        graphics = window.findChildren(QtGui.QGraphicsView)
        if not graphics:
            raise AssertionError(f"the page window {window.windowTitle()!r} has no "
                                 "QGraphicsView")
        state[key]["graphics"] = graphics[0]
        return {"title": window.windowTitle(), "opened_by_command": opened_by_command,
                "active": mdi.activeSubWindow() is window,
                "widget": window.widget().metaObject().className(),
                "graphics_view": graphics[0].metaObject().className(),
                "active_view": type(Gui.activeView()).__name__,
                "items": len(graphics[0].scene().items())}
    return step


def texts_of(parts, kinds, visible_only=False):
    return [{"text": item_text(c), "rect": mm_rect(c.sceneBoundingRect()),
             "visible": c.isVisible()}
            for c in parts if c.type() in kinds and item_text(c)
            and (c.isVisible() or not visible_only)]


#: Qt's pen styles by number (Qt::PenStyle).
PEN_STYLES = {0: "none", 1: "solid", 2: "dash", 3: "dot", 4: "dashdot", 5: "dashdotdot",
              6: "custom"}


def pen_of(item):
    """The pen a path item was last painted with: colour as "#rrggbb", width in mm (the
    scene's units over REZ; FreeCAD 0.20's page paints its edges with width 0, a
    hairline), style name."""
    pen = as_path_item(item).pen()
    style = pen.style()
    number = int(style) if not hasattr(style, "value") else int(style.value)
    return {"colour": pen.color().name(), "width": round(pen.widthF() / REZ, 4),
            "style": PEN_STYLES.get(number, str(number))}


def drawn_line(item):
    """An edge as the page window draws it: its pen, its length on the sheet and, when it
    is one straight piece, its ends."""
    pieces = segments(item)
    return dict(pen_of(item), length=round(sum(math.dist(*p) for p in pieces), 3),
                line=pieces[0] if len(pieces) == 1 else None)


def cosmetic_items(edges, view):
    """The page window's cosmetic edges of ``view``, each with the LineFormat it was made
    with. TechDraw appends a view's cosmetic edges, in the order of its CosmeticEdges, to
    the edges its projection found, and makes a QGIEdge for each in that order (all of
    them on one z level here, a section having no hidden lines): the last edge items are
    the cosmetic ones. Their pens' styles are recorded beside the formats' to check it."""
    formats = [cosmetic_format(e) for e in getattr(view, "CosmeticEdges", [])]
    if not formats or len(formats) > len(edges):
        return [], len(formats)
    drawn = edges[len(edges) - len(formats):]
    return [dict(drawn_line(item), format=f) for item, f in zip(drawn, formats)], len(formats)


def view_item_summary(item, view=None):
    """A view as the page window draws it: its edges (the cosmetic ones of ``view`` with
    their formats), texts, hatch and section lines."""
    parts = list(own_descendants(item))
    counts = {}
    for child in parts:
        counts[type_name(child)] = counts.get(type_name(child), 0) + 1
    edges = [c for c in parts if c.type() == EDGE and c.isVisible()]
    faces = [c for c in parts if c.type() == FACE]
    fills = [g for face in faces for g in descendants(face)
             if g.type() == PATH and g.isVisible()]
    hatch = [s for g in fills for s in segments(g)]
    edge_styles = {}
    for edge in edges:
        style = pen_of(edge)["style"]
        edge_styles[style] = edge_styles.get(style, 0) + 1
    cosmetic, cosmetic_count = cosmetic_items(edges, view) if view is not None else ([], 0)
    section_lines = []
    for line in (c for c in parts if c.type() == SECTION_LINE):
        inner = list(descendants(line))
        arrows = [c for c in inner if c.type() == ARROW]
        section_lines.append({
            "visible": line.isVisible(),
            "rect": mm_rect(line.sceneBoundingRect()),
            "arrows": [{"at": [round(v, 2) for v in to_mm(c.scenePos())],
                        "points": arrow_direction(c), "visible": c.isVisible()}
                       for c in arrows],
            "letters": texts_of(inner, TEXT_TYPES),
            "lines": [s for c in inner if c.type() == PATH for s in segments(c)],
        })
    frames = [c for c in parts if c.type() == BORDER]
    return {"type": type_name(item), "rect": mm_rect(item.sceneBoundingRect()),
            "frame": mm_rect(frames[0].sceneBoundingRect()) if frames else None,
            "frame_visible": bool(frames) and frames[0].isVisible(),
            "edges": len(edges),
            "edge_styles": edge_styles,
            "cosmetic": cosmetic, "cosmetic_edges": cosmetic_count,
            "hatch_pens": sorted({(pen_of(g)["colour"], pen_of(g)["width"]) for g in fills}),
            "edges_rect": union([mm_rect(e.sceneBoundingRect()) for e in edges]),
            "labels": texts_of(parts, {LABEL}), "captions": texts_of(parts, {CAPTION}),
            "visible_texts": [t["text"] for t in texts_of(parts, TEXT_TYPES, True)],
            "counts": counts, "faces": len(faces),
            "hatched_faces": sum(1 for f in faces
                                 if any(g.type() == PATH for g in descendants(f))),
            "hatch": hatch, "section_lines": section_lines}


def title_collisions(views):
    """Titles over another view's drawing: a caption, or a shown label, crossing the box
    of another view's edges."""
    collisions = []
    for name, summary in views.items():
        for text in summary["captions"] + summary["labels"]:
            if not text["visible"]:
                continue
            for other, other_summary in views.items():
                box = other_summary["edges_rect"]
                if other != name and box and intersects(text["rect"], box):
                    collisions.append({"title": text["text"], "of": name, "over": other,
                                       "title_rect": text["rect"], "edges_rect": box})
    return collisions


def scene_views(key):
    """The views of the page's scene, by label (see :func:`view_item_summary`), and where
    each view's item sits from its X, Y."""
    scene = state[key]["graphics"].scene()
    by_label = {v.Label: v for v in part_views(state[key]["page"])}
    views, placed = {}, {}
    for item in scene.items():
        if item.type() not in VIEW_TYPES:
            continue
        labels = [item_text(c) for c in descendants(item) if c.type() == LABEL]
        own = [t for t in labels if t in by_label]
        summary = view_item_summary(item, by_label[own[0]] if own else None)
        name = own[0] if own else f"?{len(views)}"
        views[name] = summary
        if own:
            view = by_label[name]
            x, y = to_mm(item.scenePos())
            placed[name] = [round(x - view.X.Value, 2), round(y - view.Y.Value, 2)]
    return views, placed


def frame_toggle(key):
    """The page window's "Toggle Frames" action (its context menu's)."""
    window = state[key]["graphics"].parentWidget()
    while window is not None and window.metaObject().className() != "TechDrawGui::MDIViewPage":
        window = window.parentWidget()
    actions = [a for a in (window.findChildren(QtGui.QAction) if window else [])
               if "frame" in a.text().replace("&", "").lower()]
    if not actions:
        raise AssertionError("the page window has no Toggle Frames action")
    return actions[0]


def as_printed(key):
    """The page window with TechDraw's frames off, as the page prints: the titles then
    shown, and whether one lies over another view's drawing."""
    def step():
        toggle = frame_toggle(key)
        toggle.trigger()
        settle(1.0)
        try:
            views, _ = scene_views(key)
        finally:
            toggle.trigger()
            settle(0.5)
        frames_shown = [n for n, v in views.items() if v["frame_visible"]]
        if frames_shown:
            raise AssertionError(f"{toggle.text()!r} left the frames of {frames_shown}")
        return {"action": toggle.text(),
                "visible_texts": {n: v["visible_texts"] for n, v in views.items()},
                "title_collisions": title_collisions(views)}
    return step


def paint_scene(key):
    """Paint the whole scene once off screen, so every item has painted with its pen
    (TechDraw's edges set theirs as they paint), whether or not the window shows it."""
    scene = state[key]["graphics"].scene()
    image = QtGui.QImage(400, 300, QtGui.QImage.Format_ARGB32)
    image.fill(QtGui.QColor("white"))
    painter = QtGui.QPainter(image)
    scene.render(painter, QtCore.QRectF(0, 0, 400, 300), sheet_rect(key))
    painter.end()


def page_scene(key):
    """What the page window draws: each TechDraw view of the scene, by its label."""
    def step():
        settle(0.5)
        page = state[key]["page"]
        paint_scene(key)
        views, placed = scene_views(key)
        collisions = title_collisions(views)
        frames = []
        names = sorted(views)
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                if views[a]["frame"] and views[b]["frame"] and \
                        intersects(views[a]["frame"], views[b]["frame"]):
                    frames.append([a, b])
        probes = []
        for view in state[key]["sections"]:
            record = views.get(view.Label)
            if record is None:
                continue
            pitch = state[key]["pitch"][view.Name]
            for name, sheet, hatched in state[key]["probes"][view.Name]:
                radius = 0.75 * pitch
                near = sum(1 for s in record["hatch"]
                           if distance_to_segment(sheet, s) <= radius)
                cosmetic = [e["format"] for e in record["cosmetic"]
                            if e["line"] and distance_to_segment(sheet, e["line"]) <= radius]
                probes.append({"section": view.Label, "name": name, "sheet": sheet,
                               "radius": round(radius, 3), "hatch_lines_near": near,
                               "cosmetic_near": cosmetic, "should_be_hatched": hatched})
        return {"views": views, "offsets_from_xy": placed, "title_collisions": collisions,
                "frame_overlaps": frames, "probes": probes,
                "sheet": [0.0, 0.0, float(page.Template.Width), float(page.Template.Height)]}
    return step


def export_svg(key):
    """The page exported as SVG from the GUI, as it prints: which titles it shows."""
    def step():
        import TechDrawGui

        page = state[key]["page"]
        path = os.path.join(os.path.dirname(run.screenshot_path), f"section_{key}.svg")
        if os.path.exists(path):
            os.remove(path)
        TechDrawGui.exportPageAsSvg(page, path)
        settle(0.3)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        return {"path": path, "bytes": len(text),
                "counts": {label: text.count(f">{label}<") for label in
                           sorted({v.Label for v in part_views(page)}
                                  | {str(getattr(v, "Caption", "")) for v in part_views(page)}
                                  | {"A"}) if label}}
    return step


def sheet_rect(key):
    """The sheet in scene coordinates: the template's corner (0, 0) at the scene's origin,
    y up the sheet being y down the scene, REZ units a mm."""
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
        return {"path": path, "size": [width, height],
                "pixels_per_mm": width / float(state[key]["page"].Template.Width)}
    return step


# --------------------------------------------------------------------- sequence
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
    ok = ok and run.step(f"{key}: section objects", section_objects(key))
    if ok and run.step(f"{key}: page window", page_window(key)):
        # Let the page's views paint in their tab before reading and rendering them.
        QtCore.QTimer.singleShot(1500, lambda: after_paint(key, png))
        return
    QtCore.QTimer.singleShot(200, next_example)


def after_paint(key, png):
    run.step(f"{key}: page scene", page_scene(key))
    run.step(f"{key}: render page", render_page(key, png))
    run.step(f"{key}: as printed", as_printed(key))
    run.step(f"{key}: export svg", export_svg(key))
    if state["queue"]:
        Gui.Control.closeDialog()  # the decision panel, before the next drawing
        settle(0.3)
    QtCore.QTimer.singleShot(200, next_example)


run.start(run_steps)
