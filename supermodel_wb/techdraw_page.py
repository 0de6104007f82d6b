"""The native TechDraw page: DrawPage, our ISO 7200 template, one DrawViewPart per view.

TechDraw keeps its own projection of each view, so the page stays live and editable:
when the source changes, the views follow. A view's X/Y on the page is the centre of the
view, as TechDraw places it; we put that at the centre of the view's extent in the layout.

Sectional views (ISO 128-40/-44/-50) are TechDraw's own where it can make them:

* a single-plane section is a ``DrawViewSection`` on its parent view. TechDraw cuts away
  the material on the side ``SectionNormal`` points to and projects the rest along
  ``Direction``; both are the section view's direction (our normal, towards the viewer),
  which keeps exactly the material behind the plane (checked on FreeCAD 0.20.2: a part
  with a rib on one side only shows the rib when, and only when, the kept side holds it).
  ``SectionDirection`` (which way the arrows point on the parent) does not change the cut
  on 0.20.2; it is set to agree with the normal anyway, since some versions build the
  cut from it.
* an offset (stepped) section is a ``DrawComplexSection`` (FreeCAD 1.0 and later) whose
  cutting tool is a hidden wire feature along the cutting line, with the "Offset"
  strategy. FreeCAD 0.20 has no such type: the view is then a plain DrawViewPart of a
  hidden Part::Feature holding the cut solid, which the caller passes (TechDraw draws
  neither its cut surfaces' hatching nor its cutting plane then).

The cut surfaces get a geometric (PAT) hatch at our angle and pitch; see
:func:`hatch_cut_surface`.

TechDraw draws the cutting plane of a DrawViewSection (or DrawComplexSection) on its parent
itself, when the GUI shows the page; the drawing adds no cosmetic copy of it. FreeCAD 0.20
(seen in its SVG export, ISO convention of its preferences) draws the plane's trace across
the parent, a little beyond its outline, as a chain line (SectionLineStyle, set to
"DashDot") at the parent's LineWidth, so thick all along rather than thin with thick ends;
at each end a short extension on the viewer's side as the shaft of an arrow whose head
sits on the line's end pointing the way the section is seen (against SectionNormal), and
the letter (SectionSymbol) by each arrow. Where TechDraw makes no section object (the
offset fallback) :func:`add_cutting_planes` draws the plane with cosmetic lines.
"""
from __future__ import annotations

import os
import time

import FreeCAD
import numpy as np
import Part

from algorithms.decisions.sectioning import SectionCut
from algorithms.drawing.primitives import Line, LineKind, Polyline, TitleBlock, ViewKind
from algorithms.drawing.views import ViewSpec, section_title, view_title
from algorithms.annotation.viewing_arrows import CUTTING_PLANE_END_LENGTH, cutting_plane_ends
from algorithms.sheet.layout import Layout, ViewBox
from algorithms.standards import format_scale

__all__ = ["build_page", "add_centre_lines", "add_viewing_arrows", "add_cutting_planes",
           "add_section_hatching",
           "template_path", "wait_for_views", "view_centre", "hatch_cut_surface",
           "pat_pattern", "SECTION_HATCH_PATTERN",
           "model_origin_in_view"]

# TechDraw's LineFormat: style 4 is dash-dot (ISO 128 long-dash dotted), weight in mm.
_CHAIN_STYLE, _CONTINUOUS_STYLE = 4, 1
_THIN_WEIGHT_MM, _VISIBLE_WEIGHT_MM = 0.25, 0.5

#: The PAT pattern of the cut surfaces: one family of 45 degree lines, 4 mm apart, in the
#: pattern file every FreeCAD ships (it has no "ansi31").
SECTION_HATCH_PATTERN = "Diagonal4"
_PAT_FILE = os.path.join("Mod", "TechDraw", "PAT", "FCPAT.pat")
#: How a section's cut surfaces are shown when the geometric hatch cannot be set up.
_FALLBACK_CUT_SURFACES = ("SvgHatch", "Hatch", "Color")

_TEMPLATES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                          "resources", "templates")


def template_path(sheet: str, projection: str) -> str:
    """Our ISO 7200 template for a sheet size and a projection method ("first"/"third")."""
    path = os.path.join(_TEMPLATES, f"{sheet}_Landscape_SuperModel_{projection}.svg")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"the page template {path} is missing: reinstall SuperModel")
    return path


def view_centre(layout: Layout, box: ViewBox) -> tuple[float, float]:
    """Sheet position of the centre of a view's extent: TechDraw's X/Y for the view."""
    x0, y0, x1, y1 = layout.sheet_bounds(box)
    return ((x0 + x1) / 2, (y0 + y1) / 2)


def _title_fields(title: TitleBlock) -> dict[str, str]:
    return {
        "Title": title.title,
        "DrawingNumber": title.drawing_number,
        "Scale": format_scale(title.scale),
        "Material": title.material,
        "DrawnBy": title.drawn_by,
        "Date": title.date,
        "Sheet": title.sheet_number,
        "GeneralTolerance": title.general_tolerance,
        "Units": title.units,
    }


def build_page(doc, source, name: str, layout: Layout, views: list[tuple[ViewSpec, ViewBox]],
               title: TitleBlock, projection: str, hidden_lines: bool,
               labels: dict[str, str | None], sections: dict[str, SectionCut] | None = None,
               section_solids: dict[str, Part.Shape] | None = None):
    """Add a page with a DrawViewPart per view to ``doc``; returns the page and the views
    by name. ``labels`` are the views' captions (an auxiliary view's letter, a scale).

    Orthographic views show hidden lines when ``hidden_lines``; pictorial views never do.
    Tangent edges and seams stay off, as in our own SVG.

    A view named in ``sections`` is drawn in section (see the module notes), captioned
    "SECTION A-A", without hidden lines (ISO 128-50); its parent is made first. An offset
    section on a FreeCAD without DrawComplexSection needs its cut solid in
    ``section_solids`` (by view name). The box of a section should be the extent of the
    cut solid in the view: TechDraw centres a section on what is left of the part.
    """
    sections = sections or {}
    section_solids = section_solids or {}
    page = doc.addObject("TechDraw::DrawPage", f"{name}_Page")
    page.Label = f"{name} drawing"
    template = doc.addObject("TechDraw::DrawSVGTemplate", f"{name}_Template")
    template.Template = template_path(layout.sheet.size, projection)
    page.Template = template
    fields = dict(template.EditableTexts)
    fields.update({k: v for k, v in _title_fields(title).items() if k in fields})
    template.EditableTexts = fields
    page.Scale = layout.scale
    specs = {spec.name: spec for spec, _ in views}
    made = {}
    for spec, box in _parents_first(views, sections, section_solids):
        cut = sections.get(spec.name)
        object_name = f"{name}_{spec.name}"
        if cut is None:
            view = _exterior_view(doc, object_name, source, spec, hidden_lines)
            caption = labels.get(spec.name)
        else:
            view = _sectional_view(doc, object_name, source, cut, made.get(cut.parent),
                                   specs[cut.parent], section_solids.get(spec.name))
            caption = view_title(section_title(cut.letter), layout.scales[spec.name],
                                 layout.scale)
            view.Label = caption
        made[spec.name] = view
        page.addView(view)
        _orient(view, spec)
        view.ScaleType = "Custom"
        view.Scale = layout.scales[spec.name]
        view.X, view.Y = view_centre(layout, box)
        view.SmoothVisible = False
        view.SeamVisible = False
        if "Caption" in view.PropertiesList and caption:
            view.Caption = caption
    return page, made


def _exterior_view(doc, object_name: str, source, spec: ViewSpec, hidden_lines: bool):
    """A DrawViewPart of ``source``, with hidden lines when asked (never in a pictorial)."""
    view = doc.addObject("TechDraw::DrawViewPart", object_name)
    view.Label = spec.name
    view.Source = [source]
    view.HardHidden = hidden_lines and spec.kind is not ViewKind.PICTORIAL
    return view


def _parents_first(views: list[tuple[ViewSpec, ViewBox]], sections: dict[str, SectionCut],
                   drawn_from_solids) -> list:
    """``views`` reordered so that each section TechDraw cuts itself comes after the view
    carrying its cutting plane (a section drawn from its cut solid, in
    ``drawn_from_solids``, needs none first). Raises ``ValueError`` when that view is not
    among ``views``, or is cut from the section itself."""
    names = {spec.name for spec, _ in views}

    def cut_by_techdraw(view_name: str) -> bool:
        return view_name in sections and (view_name not in drawn_from_solids
                                          or sections[view_name].offset)

    def depth(view_name: str) -> int:
        chain = [view_name]
        while cut_by_techdraw(chain[-1]):
            cut = sections[chain[-1]]
            if cut.parent not in names or cut.parent in chain:
                raise ValueError(f"the section {cut.letter}-{cut.letter} of the {chain[-1]} "
                                 f"view needs its parent view {cut.parent!r} on the page, "
                                 "not cut from it")
            chain.append(cut.parent)
        return len(chain)

    return sorted(views, key=lambda item: depth(item[0].name))


def _orient(view, spec: ViewSpec) -> None:
    """Look along the spec's direction with its ``right`` as the view's X."""
    view.Direction = FreeCAD.Vector(*spec.direction)
    if "XDirection" in view.PropertiesList:
        view.XDirection = FreeCAD.Vector(*spec.right)


def _sectional_view(doc, object_name: str, source, cut: SectionCut, parent_view,
                    parent: ViewSpec, cut_solid: Part.Shape | None):
    """The view of ``cut``, without hidden lines (ISO 128-50): a DrawViewSection for one
    plane; for an offset section a DrawComplexSection, or where FreeCAD has none, a
    DrawViewPart of ``cut_solid``."""
    view = _section_object(doc, object_name, cut, cut_solid)
    view.HardHidden = False
    if not view.isDerivedFrom("TechDraw::DrawViewSection"):
        return view
    view.BaseView = parent_view
    view.Source = [source]
    point, normal = cut.planes[0]
    view.SectionNormal = FreeCAD.Vector(*normal)
    view.SectionOrigin = _section_origin(source.Shape, point, normal)
    view.SectionDirection = _section_direction(view, parent, normal)
    view.SectionSymbol = cut.letter
    hatch_cut_surface(view, cut)
    _show_cutting_plane(parent_view)
    return view


def _section_object(doc, object_name: str, cut: SectionCut, cut_solid: Part.Shape | None):
    """The TechDraw object a section is made as (see :func:`_sectional_view`): an offset
    section a DrawComplexSection where FreeCAD has it; otherwise a given ``cut_solid`` is
    drawn as it is (an offset section before FreeCAD 1.0, a broken-out or removed
    section, a section whose parent is cut from another section); else a
    DrawViewSection."""
    if cut.offset:
        try:
            view = doc.addObject("TechDraw::DrawComplexSection", object_name)
        except TypeError:  # FreeCAD before 1.0 has no such type
            return _cut_solid_view(doc, object_name, cut, cut_solid)
        view.CuttingToolWireObject = _cutting_line_feature(doc, f"{object_name}_CuttingLine",
                                                           cut)
        view.ProjectionStrategy = "Offset"
        return view
    if cut_solid is not None:
        return _cut_solid_view(doc, object_name, cut, cut_solid)
    return doc.addObject("TechDraw::DrawViewSection", object_name)


def _show_cutting_plane(parent_view) -> None:
    """In the GUI, have TechDraw draw the section's cutting plane on its parent: shown,
    with the line between its ends (FreeCAD 1.0's IncludeCutLine), as a chain line where
    the style is named (0.20; later versions keep the style of the preferences), with its
    marks (1.0's SectionLineMarks, the wide pieces at changes of direction)."""
    if not FreeCAD.GuiUp or parent_view.ViewObject is None:
        return
    provider = parent_view.ViewObject
    settings = provider.PropertiesList
    for flag in ("ShowSectionLine", "IncludeCutLine", "SectionLineMarks"):
        if flag in settings:
            setattr(provider, flag, True)
    if ("SectionLineStyle" in settings and provider.getTypeIdOfProperty("SectionLineStyle")
            == "App::PropertyEnumeration"
            and "DashDot" in provider.getEnumerationsOfProperty("SectionLineStyle")):
        provider.SectionLineStyle = "DashDot"


def _section_origin(shape: Part.Shape, point, normal) -> FreeCAD.Vector:
    """The point of the cutting plane nearest the centre of the part's box.

    TechDraw replaces a SectionOrigin outside the part's box by the box's centre (which
    would move the plane); any point of the plane cuts the same.
    """
    centre = np.array(tuple(shape.BoundBox.Center))
    p, n = np.asarray(point, dtype=float), np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    return FreeCAD.Vector(*(centre - np.dot(centre - p, n) * n))


#: TechDraw's SectionDirection names and where they point on the parent view.
_SECTION_DIRECTIONS = (("Right", (1.0, 0.0)), ("Left", (-1.0, 0.0)), ("Up", (0.0, 1.0)),
                       ("Down", (0.0, -1.0)))


def _section_direction(view, parent: ViewSpec, normal) -> str:
    """SectionDirection: the way the section is seen as drawn on the parent view (where
    its arrows point, against the normal); "Aligned" (FreeCAD 0.21 and later) when that
    is none of the four, else the nearest of them."""
    sight = -parent.project(np.asarray([normal], dtype=float))[0]
    sight = sight / np.linalg.norm(sight)
    name, towards = max(_SECTION_DIRECTIONS, key=lambda item: float(np.dot(item[1], sight)))
    choices = view.getEnumerationsOfProperty("SectionDirection")
    if float(np.dot(towards, sight)) < 1.0 - 1e-9 and "Aligned" in choices:
        return "Aligned"
    return name


def _cutting_line_feature(doc, object_name: str, cut: SectionCut):
    """A hidden wire feature along the cutting line: a DrawComplexSection's cutting tool."""
    feature = doc.addObject("Part::Feature", object_name)
    feature.Shape = Part.makePolygon([FreeCAD.Vector(*p) for p in cut.profile])
    feature.Label = f"Cutting line {cut.letter}-{cut.letter}"
    feature.Visibility = False
    return feature


def _cut_solid_view(doc, object_name: str, cut: SectionCut, cut_solid: Part.Shape | None):
    """A section TechDraw cannot make itself: a DrawViewPart of a hidden Part::Feature
    holding ``cut_solid``."""
    if cut_solid is None:
        raise ValueError(f"the section {cut.letter}-{cut.letter} needs its cut solid "
                         "(section_solids): TechDraw cannot make it on this FreeCAD")
    feature = doc.addObject("Part::Feature", f"{object_name}_CutSolid")
    feature.Shape = cut_solid
    feature.Label = f"Section {cut.letter}-{cut.letter} cut solid"
    feature.Visibility = False
    view = doc.addObject("TechDraw::DrawViewPart", object_name)
    view.Source = [feature]
    return view


def pat_pattern(path: str, name: str) -> tuple[float, float]:
    """(angle in degrees, line spacing in mm) of a one-line pattern ``name`` in the PAT
    file ``path``: its line "angle, x0, y0, dx, dy" repeats every ``dy`` square to itself.
    Raises ``LookupError`` when the file has no such pattern or it has several lines."""
    with open(path, encoding="utf-8", errors="replace") as pat:
        lines = [line.strip() for line in pat if line.strip() and not line.startswith(";")]
    starts = [i for i, line in enumerate(lines)
              if line.startswith("*") and line[1:].split(",")[0].strip().lower() == name.lower()]
    if not starts:
        raise LookupError(f"{path} has no pattern {name!r}")
    body = []
    for line in lines[starts[0] + 1:]:
        if line.startswith("*"):
            break
        body.append(line)
    if len(body) != 1:
        raise LookupError(f"the pattern {name!r} in {path} is not one family of lines")
    angle, _, _, _, spacing = (float(v) for v in body[0].split(",")[:5])
    return angle, abs(spacing)


def hatch_cut_surface(view, cut: SectionCut) -> None:
    """Hatch a section's cut surfaces with the PAT pattern :data:`SECTION_HATCH_PATTERN`
    at ``cut.hatch_pitch_mm`` apart on the sheet and ``cut.hatch_angle_deg``.

    TechDraw lays the pattern on the cut faces as they lie on the sheet (already at the
    view's scale) and multiplies its spacing by HatchScale, so HatchScale is the pitch
    over the pattern's spacing, whatever the view's scale (FreeCAD's sources, 0.20 to 1.0;
    measured with ``TechDraw.makeGeomHatch``). HatchRotation (FreeCAD 0.21 and later)
    turns the pattern counter-clockwise to our angle; FreeCAD 0.20 has no such property,
    and its hatch stays at the pattern's 45 degrees. When the pattern cannot be set up
    the cut surfaces get TechDraw's SVG hatch or a plain colour instead, with a warning.
    A section with ribs cut lengthwise (``cut.ribs``) gets no hatch of TechDraw's, which
    would cover whole faces, ribs and all: :func:`add_section_hatching` draws ours.
    """
    if cut.ribs:
        view.CutSurfaceDisplay = "Hide"
        return
    try:
        path = os.path.join(FreeCAD.getResourceDir(), _PAT_FILE)
        angle, spacing = pat_pattern(path, SECTION_HATCH_PATTERN)
        view.CutSurfaceDisplay = "PatHatch"
        view.FileGeomPattern = path
        view.NameGeomPattern = SECTION_HATCH_PATTERN
        view.HatchScale = cut.hatch_pitch_mm / spacing
        if "HatchRotation" in view.PropertiesList:
            view.HatchRotation = cut.hatch_angle_deg - angle
        _black_hatch(view)
    except (OSError, LookupError, ValueError, TypeError, AttributeError, ArithmeticError,
            RuntimeError) as error:
        shown = view.getEnumerationsOfProperty("CutSurfaceDisplay")
        view.CutSurfaceDisplay = next(m for m in _FALLBACK_CUT_SURFACES if m in shown)
        FreeCAD.Console.PrintWarning(
            f"SuperModel: section {cut.letter}-{cut.letter} is shown as "
            f"{view.CutSurfaceDisplay}, not hatched at {cut.hatch_angle_deg:g} degrees and "
            f"{cut.hatch_pitch_mm:g} mm: {error}\n")


def _black_hatch(view) -> None:
    """In the GUI, hatch lines in black (TechDraw's default colour for them is green)."""
    provider = view.ViewObject if FreeCAD.GuiUp else None
    if provider is not None and "GeomHatchColor" in provider.PropertiesList:
        provider.GeomHatchColor = (0.0, 0.0, 0.0)


def add_centre_lines(views: dict, specs: list[ViewSpec],
                     centre_lines: dict[str, list[Line]]) -> None:
    """Centre lines (view coordinates, per view name) as thin chain cosmetic lines.

    TechDraw projects their 3D ends itself, so they sit exactly on its geometry; it
    needs the view computed first (``wait_for_views``), or it crashes.
    """
    _cosmetic_lines(views, specs, centre_lines, _CHAIN_STYLE, _THIN_WEIGHT_MM)


def add_viewing_arrows(views: dict, specs: list[ViewSpec], arrows: dict[str, tuple]) -> None:
    """Auxiliary views' arrows (lines and closed heads, view coordinates) as continuous
    cosmetic lines on their parent views; same conditions as :func:`add_centre_lines`."""
    segments = {name: [s for curve in curves for s in _segments(curve)]
                for name, curves in arrows.items()}
    _cosmetic_lines(views, specs, segments, _CONTINUOUS_STYLE, _VISIBLE_WEIGHT_MM)


def add_cutting_planes(views: dict, specs: list[ViewSpec], sections: dict[str, SectionCut],
                       planes: dict[str, tuple]) -> None:
    """The cutting planes TechDraw does not draw itself, as cosmetic lines on the parents:
    those of sections that are no DrawViewSection (an offset section on FreeCAD before
    1.0). ``planes`` holds per section view name its plane's curves on the parent (view
    coordinates, as ``algorithms.annotation.viewing_arrows.cutting_plane`` makes them): the chain
    line thin chain with wide pieces at its ends and changes of direction (ISO 128-40),
    the arrows continuous. Same conditions as :func:`add_centre_lines`; the letters are
    the caller's, as for :func:`add_viewing_arrows`."""
    chains: dict[str, list[Line]] = {}
    solid: dict[str, list[Line]] = {}
    for name, cut in sections.items():
        if name not in planes or views[name].isDerivedFrom("TechDraw::DrawViewSection"):
            continue
        scale = float(views[cut.parent].Scale)
        for curve in planes[name]:
            if isinstance(curve, Polyline) and curve.kind is LineKind.CUTTING_PLANE:
                chains.setdefault(cut.parent, []).extend(_segments(curve))
                solid.setdefault(cut.parent, []).extend(
                    Line(tuple(a), tuple(b), LineKind.VISIBLE)
                    for piece in cutting_plane_ends(curve.points, CUTTING_PLANE_END_LENGTH / scale)
                    for a, b in zip(piece, piece[1:]))
            else:
                solid.setdefault(cut.parent, []).extend(_segments(curve))
    _cosmetic_lines(views, specs, chains, _CHAIN_STYLE, _THIN_WEIGHT_MM)
    _cosmetic_lines(views, specs, solid, _CONTINUOUS_STYLE, _VISIBLE_WEIGHT_MM)


def add_section_hatching(views: dict, specs: list[ViewSpec], sections: dict[str, SectionCut],
                         hatching: dict[str, tuple], junctions: dict[str, tuple]) -> None:
    """Our hatching (8.5, thin) and rib junction lines (8.3.3, wide), view coordinates, as
    cosmetic lines on the sections TechDraw does not hatch itself: those drawn from our
    cut solid, and those with ribs cut lengthwise (:func:`hatch_cut_surface`). Same
    conditions as :func:`add_centre_lines`."""
    ours = [name for name, cut in sections.items() if name in views and
            (cut.ribs or not views[name].isDerivedFrom("TechDraw::DrawViewSection"))]
    _cosmetic_lines(views, specs, {n: list(hatching.get(n, ())) for n in ours},
                    _CONTINUOUS_STYLE, _THIN_WEIGHT_MM)
    _cosmetic_lines(views, specs, {n: list(junctions.get(n, ())) for n in ours},
                    _CONTINUOUS_STYLE, _VISIBLE_WEIGHT_MM)


def _segments(curve) -> list[Line]:
    points = [curve.start, curve.end] if isinstance(curve, Line) else list(curve.points)
    return [Line(a, b, LineKind.VISIBLE) for a, b in zip(points[:-1], points[1:])]


def _cosmetic_lines(views: dict, specs: list[ViewSpec], lines: dict[str, list[Line]],
                    style: int, weight: float) -> None:
    for spec in specs:
        for line in lines.get(spec.name, []):
            views[spec.name].makeCosmeticLine3D(
                _model_point(spec, line.start), _model_point(spec, line.end), style, weight)


def _model_point(spec: ViewSpec, point) -> FreeCAD.Vector:
    """A 3D point that projects onto ``point`` (view coordinates) in this view."""
    u, v = point
    return FreeCAD.Vector(*(u * r + v * w for r, w in zip(spec.right, spec.up)))


def wait_for_views(page, timeout_s: float = 300.0) -> None:
    """Recompute and wait until every view of ``page`` has its edges.

    DrawViewPart runs hidden-line removal in threads on FreeCAD 1.0 and later; a page
    read or exported too early has empty views. Raises ``TimeoutError``.

    While the document recomputes (SuperModel redraws a page just before a recompute)
    FreeCAD refuses a nested recompute: the template, the views (listed by
    :func:`build_page` after those they depend on) and the page are then recomputed one
    by one.
    """
    if page.Document.Recomputing:
        for obj in [page.Template, *page.Views, page]:
            obj.recompute()
    else:
        page.Document.recompute()
    deadline = time.monotonic() + timeout_s
    pending = [v for v in page.Views if v.isDerivedFrom("TechDraw::DrawViewPart")]
    while pending:
        pending = [v for v in pending if not v.getVisibleEdges()]
        if not pending:
            return
        if time.monotonic() > deadline:
            names = ", ".join(v.Label for v in pending)
            raise TimeoutError(f"TechDraw did not finish projecting {names} in {timeout_s:.0f} s")
        _process_events()
        time.sleep(0.05)


def _process_events() -> None:
    """Let FreeCAD's GUI thread deliver finished projections, when there is a GUI."""
    if FreeCAD.GuiUp:
        from PySide import QtGui

        QtGui.QApplication.processEvents()


def model_origin_in_view(view) -> tuple[float, float]:
    """Where the model origin lies in ``view``'s unscaled, centred, y-up frame. TechDraw
    centres the projected shape on its own centroid; a cosmetic vertex at the origin,
    removed straight away, tells where that puts it."""
    tag = view.makeCosmeticVertex3d(FreeCAD.Vector(0.0, 0.0, 0.0))
    try:
        point = view.getCosmeticVertex(tag).Point
    finally:
        view.removeCosmeticVertex(tag)
    return float(point.x), float(point.y)
