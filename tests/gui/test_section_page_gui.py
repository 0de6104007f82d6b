"""GUI test of sectional views on the TechDraw page: FreeCAD's GUI under Xvfb runs
``section_page_macro.py`` once (Make drawing on the mounting plate, then on the ribbed
bracket); each test below checks one part of the record it writes.

What is checked is what TechDraw's page window draws (its QGraphicsScene), besides the
document objects: the section's hatch lines, the cutting-plane line with its arrows and
letters on the parent view, the titles. Positions are on the sheet in mm, y up.

The plate's section is hatched by TechDraw (a PAT hatch over its cut faces, in black).
The ribbed bracket's cut faces hold its rib cut lengthwise, which ISO 128-50 (thesis 8.3.3)
leaves unhatched: TechDraw's whole-face hatch is hidden there (CutSurfaceDisplay "Hide")
and the drawing adds its own hatching as thin continuous cosmetic lines and the rib's
junction lines as wide ones, which the page draws as cosmetic edges of the section.

The record, the main window's screenshot (``section_window.png``), the exported SVGs and
the pictures of the pages (``gui-section.png``, ``gui-section-ribbed.png``) are kept in
``out/gui/`` (override with ``SUPERMODEL_SECTION_PAGE_SCREENSHOT``); with
``SUPERMODEL_UPDATE_DOC_IMAGES=1`` the page pictures are also copied to ``docs/images/``.
"""
from __future__ import annotations

import math
import os
import shutil
import struct
from pathlib import Path

import pytest

from .gui_runner import REPO, gui_run_fixture, screenshot_of, step_of

gui_run = gui_run_fixture("section_page_macro.py", "SUPERMODEL_SECTION_PAGE_SCREENSHOT",
                          "section_window.png", "section_page.json")

#: Every test here reads the one FreeCAD run of ``gui_run``: with parallel workers
#: (pytest-xdist, --dist loadgroup) they all go to one worker, so FreeCAD runs once.
pytestmark = pytest.mark.xdist_group("gui_section_page")

#: Per example: the view carrying the cutting plane, the PNG of the page, the fewest edges
#: TechDraw's projection finds in the section, and how its cut surfaces are hatched:
#: TechDraw's PAT hatch, or ours as cosmetic lines (TechDraw's hidden).
EXAMPLES = {
    "plate": {"parent": "Top", "png": "gui-section.png", "min_edges": 10,
              "cut_surface_display": "PatHatch"},
    "ribbed": {"parent": "Front", "png": "gui-section-ribbed.png", "min_edges": 20,
               "cut_surface_display": "Hide"},
}
TITLE = "SECTION A-A"
KEYS = list(EXAMPLES)
#: The hatch pitches a drawing uses on the sheet (mm).
PITCHES = (3.0, 4.0, 5.0, 6.0, 8.0)
#: Cosmetic LineFormats (TechDraw style, weight in mm): our hatching, thin continuous
#: (thesis 8.5), and the rib junction lines, wide continuous (8.3.3); centre lines are
#: thin chain.
HATCH_FORMAT, JUNCTION_FORMAT, CHAIN_STYLE = (1, 0.25), (1, 0.5), 4
#: TechDraw's line styles as the page's pens draw them.
PEN_STYLES = {1: "solid", 2: "dash", 3: "dot", 4: "dashdot"}
#: The ribbed bracket's rib (see the macro's PROBES): a right triangle with legs of 30 mm,
#: its probe at the centre of its inscribed circle, this far from each leg (the junction
#: lines lie along the legs).
RIB_LEG_MM = 30.0
RIB_INRADIUS_MM = (2 * RIB_LEG_MM - math.hypot(RIB_LEG_MM, RIB_LEG_MM)) / 2


@pytest.fixture(scope="module", autouse=True)
def doc_images(gui_run):
    """With SUPERMODEL_UPDATE_DOC_IMAGES=1, the page pictures go to docs/images/ too."""
    if os.environ.get("SUPERMODEL_UPDATE_DOC_IMAGES") == "1":
        steps = {s["name"]: s for s in gui_run["steps"]}
        for key, example in EXAMPLES.items():
            step = steps.get(f"{key}: render page")
            if step and step["ok"]:
                shutil.copyfile(step["detail"]["path"], REPO / "docs" / "images" / example["png"])


def section_of(record, key):
    sections = step_of(record, f"{key}: section objects")["detail"]["sections"]
    assert len(sections) == 1, sections
    return sections[0]


def scene_of(record, key):
    return step_of(record, f"{key}: page scene")["detail"]


def pitch_of(section):
    """The section's hatch pitch on the sheet: TechDraw's PAT hatch's (HatchScale times the
    pattern's spacing) where TechDraw hatches, else the one the drawing's decision report
    gives (its cosmetic hatching's)."""
    if section["cut_surface_display"] == "PatHatch":
        return section["pitch_mm"]
    return section["report"]["pitch_on_sheet_mm"]


def cosmetic_of(record, key, line_format):
    """The section's cosmetic edges as the page window draws them, of one LineFormat
    (style, weight)."""
    drawn = scene_of(record, key)["views"][TITLE]
    return [e for e in drawn["cosmetic"]
            if (e["format"]["style"], e["format"]["weight"]) == line_format
            and e["format"]["visible"]]


def hatch_of(record, key):
    """The section's hatch lines on the page: TechDraw's (its cut faces' PAT hatch) and
    ours (thin continuous cosmetic edges)."""
    drawn = scene_of(record, key)["views"][TITLE]
    ours = [e["line"] for e in cosmetic_of(record, key, HATCH_FORMAT)]
    assert all(ours), "a cosmetic hatch line is drawn as more than one straight piece"
    return drawn["hatch"] + ours


def hatch_lines_near(probe):
    """TechDraw's hatch lines and our thin continuous cosmetic lines near a probe."""
    ours = [f for f in probe["cosmetic_near"] if (f["style"], f["weight"]) == HATCH_FORMAT]
    return probe["hatch_lines_near"] + len(ours)


def probe_named(record, key, part):
    return next(p for p in scene_of(record, key)["probes"] if p["name"].startswith(part))


def angle_of(segment):
    (x0, y0), (x1, y1) = segment
    return math.degrees(math.atan2(y1 - y0, x1 - x0)) % 180.0


def inside(point, rect):
    return rect[0] <= point[0] <= rect[2] and rect[1] <= point[1] <= rect[3]


def unit(vector):
    norm = math.sqrt(sum(v * v for v in vector))
    return [v / norm for v in vector]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def distance_to_segment(point, segment):
    (x0, y0), (x1, y1) = segment
    dx, dy = x1 - x0, y1 - y0
    t = max(0.0, min(1.0, ((point[0] - x0) * dx + (point[1] - y0) * dy) / (dx * dx + dy * dy)))
    return math.hypot(point[0] - x0 - t * dx, point[1] - y0 - t * dy)


def page_picture(record, key):
    """The page's PNG as an RGB PIL image and its pixels per mm."""
    detail = step_of(record, f"{key}: render page")["detail"]
    data = Path(detail["path"]).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert list(struct.unpack(">II", data[16:24])) == detail["size"]
    from PIL import Image  # pyvista's dependency, in the venv

    with Image.open(detail["path"]) as image:
        return image.convert("RGB"), detail["pixels_per_mm"]


def inked_pixels(image, pixels_per_mm, sheet_height, centre, radius):
    """Pixels not white within ``radius`` mm of the sheet point ``centre``."""
    return len(ink_near(image, pixels_per_mm, sheet_height, centre, radius))


def ink_near(image, pixels_per_mm, sheet_height, centre, radius):
    """The colours of the pixels not white within ``radius`` mm of the sheet point
    ``centre``."""
    cx, cy = centre[0] * pixels_per_mm, (sheet_height - centre[1]) * pixels_per_mm
    r = radius * pixels_per_mm
    found = []
    for x in range(int(cx - r), int(cx + r) + 1):
        for y in range(int(cy - r), int(cy + r) + 1):
            if (x - cx) ** 2 + (y - cy) ** 2 <= r * r and min(image.getpixel((x, y))) < 235:
                found.append(image.getpixel((x, y)))
    return found


def ink_across(image, pixels_per_mm, sheet_height, segment, at, reach=1.0):
    """How much ink a line of the picture has across it at the share ``at`` of
    ``segment``: the darkness summed over a profile ``reach`` mm either side,
    perpendicular to it, in mm of full black (a hairline gives about a pixel's)."""
    (x0, y0), (x1, y1) = segment
    length = math.dist(*segment)
    nx, ny = -(y1 - y0) / length, (x1 - x0) / length
    px, py = x0 + at * (x1 - x0), y0 + at * (y1 - y0)
    steps = int(2 * reach * pixels_per_mm * 4)
    darkness = 0.0
    for i in range(steps + 1):
        t = -reach + 2 * reach * i / steps
        x, y = (px + t * nx) * pixels_per_mm, (sheet_height - (py + t * ny)) * pixels_per_mm
        darkness += (255 - min(image.getpixel((int(x), int(y))))) / 255
    return darkness / 4 / pixels_per_mm


def black_ink(ink):
    """Whether the ink of a line, antialiased on white, is black: its darkest pixel dark
    and grey, and none of it coloured (TechDraw's default PAT hatch colour is green). A
    hairline at 45 degrees lying half way between two pixel rows is shared by both all
    along its length, so black ink can be as light as 215 there (seen on the ribbed
    bracket's section once the layout moved it by a fraction of a pixel)."""
    if not ink:
        return False
    darkest = min(ink, key=sum)
    return (sum(darkest) / 3 < 225 and max(darkest) - min(darkest) <= 40
            and all(max(c) - min(c) <= 60 for c in ink))


# --------------------------------------------------------------------- the objects
@pytest.mark.parametrize("key", KEYS)
def test_make_drawing_puts_a_section_view_on_the_page(gui_run, key):
    step_of(gui_run, f"{key}: open example")
    views = step_of(gui_run, f"{key}: make drawing")["detail"]["views"]
    assert views.get(TITLE) == "TechDraw::DrawViewSection", views
    assert EXAMPLES[key]["parent"] in views


@pytest.mark.parametrize("key", KEYS)
def test_the_section_is_a_drawviewsection_on_its_parent(gui_run, key):
    section = section_of(gui_run, key)
    assert section["type"] == "TechDraw::DrawViewSection"
    assert section["label"] == TITLE and section["caption"] == TITLE
    assert section["symbol"] == "A"
    assert section["base_view"] == EXAMPLES[key]["parent"] and section["base_in_page"]
    # Cut through the middle of these symmetric parts: half the material is kept.
    assert section["kept_volume"] == pytest.approx(section["source_volume"] / 2, rel=0.02)
    assert unit(section["normal"]) == pytest.approx(unit(section["direction"]))


@pytest.mark.parametrize("key", KEYS)
def test_the_decision_report_gives_the_sections_hatching(gui_run, key):
    report = section_of(gui_run, key)["report"]
    assert report, "the SuperModel object's DecisionReport has no sectional_view for it"
    assert report["role"] == "section" and report["angle_deg"] == 45.0, report
    assert report["pitch_on_sheet_mm"] in PITCHES, report
    # The ribbed bracket's rib is found (8.3.3); the plate has none.
    assert report["ribs"] == (1 if key == "ribbed" else 0), report


@pytest.mark.parametrize("key", ["plate"])
def test_techdraw_hatches_the_plates_cut_surface_with_its_pat_pattern(gui_run, key):
    section = section_of(gui_run, key)
    assert section["cut_surface_display"] == "PatHatch"
    assert section["pattern"] == "Diagonal4" and section["pattern_file"] == "FCPAT.pat"
    assert section["pitch_mm"] in PITCHES, section["pitch_mm"]
    assert section["pitch_mm"] == pytest.approx(section["report"]["pitch_on_sheet_mm"])
    assert not section["cosmetic_edges"] or all(
        e["style"] == CHAIN_STYLE for e in section["cosmetic_edges"]), \
        f"cosmetic lines besides centre lines: {section['cosmetic_edges']}"


@pytest.mark.parametrize("key", ["plate"])
def test_the_plates_pat_hatch_is_black(gui_run, key):
    """TechDraw's PAT hatch is green by default: the drawing sets its colour black."""
    section = section_of(gui_run, key)
    assert section["geom_hatch_color"] is not None, "no GeomHatchColor on the view provider"
    assert section["geom_hatch_color"][:3] == [0.0, 0.0, 0.0], section["geom_hatch_color"]
    pens = scene_of(gui_run, key)["views"][TITLE]["hatch_pens"]
    assert pens and {colour for colour, _ in pens} == {"#000000"}, pens
    # And so it is in the picture of the page: the ink along the hatch lines is grey, not
    # coloured.
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]
    for segment in scene_of(gui_run, key)["views"][TITLE]["hatch"]:
        middle = [(a + b) / 2 for a, b in zip(*segment)]
        ink = ink_near(image, ppm, height, middle, 0.3)
        assert black_ink(ink), (segment, ink)


@pytest.mark.parametrize("key", ["ribbed"])
def test_techdraws_hatch_is_hidden_on_the_ribbed_section(gui_run, key):
    """A rib cut lengthwise lies in the same cut face as the flanges, which TechDraw would
    hatch whole: its hatch is hidden, the drawing draws its own."""
    section = section_of(gui_run, key)
    assert section["type"] == "TechDraw::DrawViewSection"
    assert section["cut_surface_display"] == "Hide"
    drawn = scene_of(gui_run, key)["views"][TITLE]
    assert drawn["faces"] >= 1 and drawn["hatched_faces"] == 0 and drawn["hatch"] == [], drawn
    formats = {(e["style"], e["weight"]) for e in section["cosmetic_edges"]}
    assert {HATCH_FORMAT, JUNCTION_FORMAT} <= formats, formats


@pytest.mark.parametrize("key", KEYS)
def test_the_section_has_visible_edges_after_recompute(gui_run, key):
    section = section_of(gui_run, key)
    # getVisibleEdges() counts the cosmetic edges too: the projection's are the rest.
    projected = section["visible_edges"] - len(section["cosmetic_edges"])
    assert projected >= EXAMPLES[key]["min_edges"], section
    assert section["hidden_edges"] == 0  # ISO 128-50: no hidden lines in a section
    assert "Invalid" not in section["state"] and "Touched" not in section["state"]


# --------------------------------------------------------------------- the page window
@pytest.mark.parametrize("key", KEYS)
def test_make_drawing_opens_the_page_in_its_own_window(gui_run, key):
    page = step_of(gui_run, f"{key}: make drawing")["detail"]
    window = step_of(gui_run, f"{key}: page window")["detail"]
    assert window["opened_by_command"], window
    assert window["title"].startswith(page["label"]) and window["active"]
    assert window["widget"] == "TechDrawGui::MDIViewPage"
    assert window["graphics_view"] == "TechDrawGui::QGVPage"


@pytest.mark.parametrize("key", KEYS)
def test_the_page_window_draws_every_view_where_it_is_placed(gui_run, key):
    scene = scene_of(gui_run, key)
    views = step_of(gui_run, f"{key}: make drawing")["detail"]["views"]
    assert set(scene["views"]) == set(views)
    for name, offset in scene["offsets_from_xy"].items():
        assert offset == pytest.approx([0.0, 0.0], abs=0.05), name
    drawn = scene["views"][TITLE]
    assert drawn["type"] == "QGIViewSection"
    # One edge item for each edge getVisibleEdges() gives, cosmetic ones included.
    assert drawn["edges"] == section_of(gui_run, key)["visible_edges"]
    assert not scene["frame_overlaps"], scene["frame_overlaps"]


@pytest.mark.parametrize("key", KEYS)
def test_the_page_window_draws_the_sections_cosmetic_edges(gui_run, key):
    """Each cosmetic edge of the section is drawn, in its style: the last edge items are
    the cosmetic ones, in the order of CosmeticEdges (see the macro's cosmetic_items);
    the projection's edges before them are all continuous (no hidden lines)."""
    section = section_of(gui_run, key)
    drawn = scene_of(gui_run, key)["views"][TITLE]
    made = section["cosmetic_edges"]
    assert made and drawn["cosmetic_edges"] == len(made) == len(drawn["cosmetic"]), drawn
    assert [e["style"] for e in drawn["cosmetic"]] == \
        [PEN_STYLES[e["format"]["style"]] for e in drawn["cosmetic"]]
    chains = sum(1 for e in made if e["style"] == CHAIN_STYLE)
    assert drawn["edge_styles"].get("dashdot", 0) == chains, drawn["edge_styles"]
    assert set(drawn["edge_styles"]) <= {"solid", "dashdot"}, drawn["edge_styles"]
    assert all(e["length"] > 0 for e in drawn["cosmetic"])


@pytest.mark.parametrize("key", KEYS)
def test_the_cut_surface_is_hatched_at_45_degrees_and_the_pitch(gui_run, key):
    scene = scene_of(gui_run, key)
    section = section_of(gui_run, key)
    pitch = pitch_of(section)
    assert pitch in PITCHES, pitch
    hatch = hatch_of(gui_run, key)
    assert len(hatch) >= 5, hatch
    # FreeCAD 0.20 has no HatchRotation: the pattern's own 45 degrees; ours is at the
    # angle decided, 45 degrees here too.
    angles = {round(angle_of(s), 1) for s in hatch}
    assert angles == {45.0}, angles
    # The lines are the pitch apart on the sheet (one pattern over every cut face).
    offsets = sorted({round((a[1] - a[0]) / math.sqrt(2), 2) for a, _ in hatch})
    gaps = [q - p for p, q in zip(offsets, offsets[1:]) if q - p > 0.05]
    assert gaps and min(gaps) == pytest.approx(pitch, rel=0.02), gaps
    for gap in gaps:
        assert gap / pitch == pytest.approx(round(gap / pitch), abs=0.03)
    # All on the section's drawing.
    box = scene["views"][TITLE]["edges_rect"]
    assert all(inside(p, [box[0] - 0.1, box[1] - 0.1, box[2] + 0.1, box[3] + 0.1])
               for s in hatch for p in s), box
    if EXAMPLES[key]["cut_surface_display"] == "Hide":
        assert len(hatch) == section["report"]["hatch_lines"], (len(hatch), section["report"])
    others = {n: len(v["hatch"]) for n, v in scene["views"].items() if n != TITLE}
    assert not any(others.values()), f"hatch lines outside the section: {others}"


@pytest.mark.parametrize("key", KEYS)
def test_the_hatch_covers_the_cut_material_and_leaves_the_holes_open(gui_run, key):
    probes = [p for p in scene_of(gui_run, key)["probes"] if "rib" not in p["name"]]
    assert probes
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]
    for probe in probes:
        if probe["should_be_hatched"]:
            ink = inked_pixels(image, ppm, height, probe["sheet"], probe["radius"])
            assert hatch_lines_near(probe) >= 1 and ink > 0, (probe, ink)
        else:  # a hole: no hatch line (its centre line may cross it)
            assert hatch_lines_near(probe) == 0, probe


@pytest.mark.parametrize("key", ["ribbed"])
def test_the_rib_cut_lengthwise_is_left_unhatched(gui_run, key):
    """ISO 128-50 and thesis 8.3.3: the ribbed bracket's rib, cut lengthwise on x = 40, is
    not hatched on the page (nor is anything else drawn inside it), while the flanges
    around it are."""
    probe = probe_named(gui_run, key, "the rib")
    assert not probe["should_be_hatched"]
    box = scene_of(gui_run, key)["views"][TITLE]["edges_rect"]
    assert inside(probe["sheet"], box), (probe, box)  # the probe is on the section
    assert hatch_lines_near(probe) == 0 and not probe["cosmetic_near"], probe
    hatch = hatch_of(gui_run, key)
    nearest = min(distance_to_segment(probe["sheet"], s) for s in hatch)
    assert nearest > 0.9 * RIB_INRADIUS_MM, nearest  # the hatch stops at the rib's legs
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]
    assert inked_pixels(image, ppm, height, probe["sheet"], probe["radius"]) == 0


@pytest.mark.parametrize("key", ["ribbed"])
def test_the_rib_junction_lines_are_drawn_wide(gui_run, key):
    """The lines parting the rib from the flanges (8.3.3): two wide continuous cosmetic
    lines along the rib's legs, 60 mm in all at 1:1, one horizontal and one vertical on
    the sheet, each the rib's inradius from the probe at its inscribed circle's centre."""
    views = step_of(gui_run, f"{key}: section objects")["detail"]["views"]
    scale = views[TITLE]["scale"]
    assert scale == 1.0, scale
    junctions = cosmetic_of(gui_run, key, JUNCTION_FORMAT)
    assert len(junctions) == 2 and all(j["line"] for j in junctions), junctions
    assert sum(j["length"] for j in junctions) == pytest.approx(2 * RIB_LEG_MM * scale,
                                                                abs=0.5), junctions
    assert sorted(round(angle_of(j["line"])) % 180 for j in junctions) == [0, 90], junctions
    rib = probe_named(gui_run, key, "the rib")["sheet"]
    for junction in junctions:
        assert distance_to_segment(rib, junction["line"]) == pytest.approx(
            RIB_INRADIUS_MM * scale, abs=0.3), (junction, rib)
    # They are drawn: ink along them in the picture of the page.
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]
    for junction in junctions:
        for at in (0.25, 0.5, 0.75):
            assert ink_across(image, ppm, height, junction["line"], at) > 0.1, (junction, at)


@pytest.mark.parametrize("key", ["ribbed"])
def test_our_hatching_and_junction_lines_are_black(gui_run, key):
    lines = cosmetic_of(gui_run, key, HATCH_FORMAT) + cosmetic_of(gui_run, key, JUNCTION_FORMAT)
    assert lines and all(e["format"]["colour"] == [0.0, 0.0, 0.0] for e in lines)
    assert {e["colour"] for e in lines} == {"#000000"}
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]
    for line in lines:
        # A quarter, half and three quarters along: where one of them lies under another
        # line's end or a text, another shows the line's own ink.
        (x0, y0), (x1, y1) = line["line"]
        inks = [ink_near(image, ppm, height, [x0 + t * (x1 - x0), y0 + t * (y1 - y0)], 0.3)
                for t in (0.25, 0.5, 0.75)]
        assert any(black_ink(ink) for ink in inks), (line, inks)


@pytest.mark.xfail(strict=True, reason="FreeCAD 0.20's page window paints every edge, "
                   "outlines and cosmetic lines alike, with a zero-width pen (a hairline, "
                   "about a pixel wide): the junction lines' 0.5 mm weight does not show")
def test_the_junction_lines_look_wider_than_the_hatch_on_the_page(gui_run):
    key = "ribbed"
    image, ppm = page_picture(gui_run, key)
    height = scene_of(gui_run, key)["sheet"][3]

    def ink(lines):
        values = sorted(ink_across(image, ppm, height, e["line"], at)
                        for e in lines for at in (0.3, 0.5, 0.7))
        return values[len(values) // 2]

    wide, thin = ink(cosmetic_of(gui_run, key, JUNCTION_FORMAT)), \
        ink(cosmetic_of(gui_run, key, HATCH_FORMAT))
    assert wide >= 0.7 * JUNCTION_FORMAT[1] and wide >= 1.5 * thin, (wide, thin)


# --------------------------------------------------------------------- the cutting plane
@pytest.mark.parametrize("key", KEYS)
def test_the_cutting_plane_is_drawn_on_the_parent_with_arrows_and_letters(gui_run, key):
    section = section_of(gui_run, key)
    parent = scene_of(gui_run, key)["views"][EXAMPLES[key]["parent"]]
    assert section["base_show_section_line"] is True
    assert section["base_section_line_style"] == "DashDot"
    assert len(parent["section_lines"]) == 1, parent["section_lines"]
    line = parent["section_lines"][0]
    assert line["visible"]
    assert sorted(t["text"] for t in line["letters"]) == ["A", "A"]
    assert all(t["visible"] for t in line["letters"])
    assert len(line["arrows"]) == 2 and all(a["visible"] for a in line["arrows"])
    # The trace: the longest piece, through where the plane crosses the parent, a little
    # beyond the parent's outline at both ends.
    trace = max(line["lines"], key=lambda s: math.dist(*s))
    assert distance_to_segment(section["plane_on_base"], trace) < 0.5, (trace, section)
    box = parent["edges_rect"]
    along = unit([trace[1][0] - trace[0][0], trace[1][1] - trace[0][1]])
    ends = sorted(dot(p, along) for p in trace)
    extent = sorted(dot(c, along) for c in ([box[0], box[1]], [box[2], box[3]],
                                             [box[0], box[3]], [box[2], box[1]]))
    assert ends[0] < extent[0] and ends[1] > extent[-1], (trace, box)
    # The arrows point the way the section is seen (against its normal, as projected on
    # the parent), one at each end of the trace, each with its letter close by.
    right, up = section["base_right_up"]
    sight = unit([-dot(section["normal"], right), -dot(section["normal"], up)])
    for arrow in line["arrows"]:
        assert dot(arrow["points"], sight) > 0.99, (arrow, sight)
        assert min(math.dist(arrow["at"], end) for end in trace) < 0.5, (arrow, trace)
        letter = min(line["letters"], key=lambda t: math.dist(
            arrow["at"], ((t["rect"][0] + t["rect"][2]) / 2, (t["rect"][1] + t["rect"][3]) / 2)))
        centre = ((letter["rect"][0] + letter["rect"][2]) / 2,
                  (letter["rect"][1] + letter["rect"][3]) / 2)
        assert math.dist(arrow["at"], centre) < 10.0, (arrow, letter)


@pytest.mark.parametrize("key", KEYS)
def test_the_section_lies_where_its_arrows_point_in_first_angle(gui_run, key):
    assert "_first" in step_of(gui_run, f"{key}: make drawing")["detail"]["template"]
    section = section_of(gui_run, key)
    views = step_of(gui_run, f"{key}: section objects")["detail"]["views"]
    parent, drawn = views[EXAMPLES[key]["parent"]], views[TITLE]
    towards = unit([drawn["x"] - parent["x"], drawn["y"] - parent["y"]])
    right, up = section["base_right_up"]
    sight = unit([-dot(section["normal"], right), -dot(section["normal"], up)])
    assert dot(towards, sight) > 0.99, (towards, sight)


# --------------------------------------------------------------------- titles
@pytest.mark.parametrize("key", KEYS)
def test_the_section_is_titled_once_when_printed(gui_run, key):
    drawn = scene_of(gui_run, key)["views"][TITLE]
    assert [c["text"] for c in drawn["captions"] if c["visible"]] == [TITLE]
    printed = step_of(gui_run, f"{key}: as printed")["detail"]
    assert printed["visible_texts"][TITLE] == [TITLE]
    assert printed["visible_texts"][EXAMPLES[key]["parent"]] == ["A", "A"]
    svg = step_of(gui_run, f"{key}: export svg")["detail"]["counts"]
    assert svg[TITLE] == 1 and svg["A"] == 2, svg


@pytest.mark.parametrize("key", KEYS)
def test_no_title_lies_over_another_view_when_printed(gui_run, key):
    collisions = step_of(gui_run, f"{key}: as printed")["detail"]["title_collisions"]
    assert not collisions, collisions


@pytest.mark.parametrize("key", KEYS)
def test_no_title_lies_over_another_view_in_the_page_window(gui_run, key):
    collisions = scene_of(gui_run, key)["title_collisions"]
    assert not collisions, collisions


# --------------------------------------------------------------------- the run
@pytest.mark.parametrize("key", KEYS)
def test_the_page_picture_is_the_whole_sheet(gui_run, key):
    image, ppm = page_picture(gui_run, key)
    sheet = scene_of(gui_run, key)["sheet"]
    assert image.size[0] == round(sheet[2] * ppm) and abs(image.size[1] - sheet[3] * ppm) <= 1
    colours = image.resize((240, 170)).getcolors(maxcolors=100_000)
    assert colours is not None and len(colours) > 20, "the page picture is nearly uniform"


def test_the_main_window_screenshot_is_a_real_picture(gui_run):
    with screenshot_of(gui_run) as image:
        colours = image.convert("RGB").resize((200, 125)).getcolors(maxcolors=100_000)
    assert colours is not None and len(colours) > 50, "screenshot is nearly uniform"


def test_no_error_dialog_and_freecad_ends_by_the_macro(gui_run):
    assert gui_run["dialogs"] == []
    expected = 0 if gui_run["ok"] else 1
    assert gui_run["exit_code"] == expected, gui_run["log"]
