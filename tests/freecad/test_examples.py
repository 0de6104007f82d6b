"""The bundled example parts (resources/examples): valid solids that match the thesis tables.

Run with ``./supermodel test -k examples`` (or ``.venv/bin/python -m pytest tests/freecad/test_examples.py``).
"""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.append("/usr/lib/freecad-python3/lib")
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if REPO_ROOT not in sys.path:
    sys.path.insert(0, REPO_ROOT)

from supermodel_wb.freecad_env import ensure_module_paths  # noqa: E402

ensure_module_paths()
for _mod_root in ("/usr/share/freecad/Mod", "/usr/lib/freecad/Mod"):
    if os.path.isdir(os.path.join(_mod_root, "PartDesign")) and _mod_root not in sys.path:
        sys.path.append(_mod_root)
        break

import FreeCAD  # noqa: E402
import Part  # noqa: E402
import pytest  # noqa: E402
from FreeCAD import Vector  # noqa: E402

EXAMPLES_DIR = os.path.join(REPO_ROOT, "resources", "examples")
BUILD_SCRIPT = os.path.join(EXAMPLES_DIR, "build_examples.py")
with open(os.path.join(EXAMPLES_DIR, "manifest.json"), encoding="utf-8") as _fh:
    MANIFEST = json.load(_fh)
PARTS = [ex for ex in MANIFEST["examples"] if ex["file"].endswith(".FCStd")]
BY_NAME = {os.path.splitext(ex["file"])[0]: ex for ex in MANIFEST["examples"]}
AXES = {"X": Vector(1, 0, 0), "Y": Vector(0, 1, 0), "Z": Vector(0, 0, 1)}
TOL = 1e-6

#: Many tests here share the module fixture ``solids``: with parallel workers (pytest-xdist,
#: --dist loadgroup) they all go to one worker, so the examples are opened once.
pytestmark = pytest.mark.xdist_group("examples_solids")


# --------------------------------------------------------------------------- helpers
def open_example(file_name, folder=EXAMPLES_DIR):
    """(doc, visible solid objects) of one example document."""
    import PartDesign  # noqa: F401  (PartDesign types must be known to load a Body)

    doc = FreeCAD.openDocument(os.path.join(folder, file_name))
    doc.recompute()
    # Top-level visible solids only: a PartDesign Body shows its Tip feature, which lives
    # inside the Body and is not a second object to draw.
    shown = [o for o in doc.Objects
             if getattr(o, "Visibility", False) and hasattr(o, "Shape") and o.Shape.Solids
             and o.getParentGeoFeatureGroup() is None]
    return doc, shown


@pytest.fixture(scope="module")
def solids():
    """Every example's final solid, by document name."""
    out = {}
    for ex in PARTS:
        doc, shown = open_example(ex["file"])
        out[os.path.splitext(ex["file"])[0]] = shown[0].Shape.copy()
        FreeCAD.closeDocument(doc.Name)
    return out


def plane_normal(face):
    u0, u1, v0, v1 = face.ParameterRange
    return face.normalAt((u0 + u1) / 2, (v0 + v1) / 2)


def plane_faces(shape):
    return [f for f in shape.Faces if isinstance(f.Surface, Part.Plane)]


def direction_key(vec, signed=True):
    """A short label for a unit direction: '+X', '-Z' or '(0.707,0.707,0)'."""
    vec = Vector(vec)
    vec.normalize()
    comps = [0.0 if abs(c) < 1e-9 else c for c in (vec.x, vec.y, vec.z)]
    if not signed:
        first = next(c for c in comps if c != 0.0)
        if first < 0:
            comps = [-c for c in comps]
    for name, axis in zip("XYZ", range(3)):
        if abs(abs(comps[axis]) - 1) < 1e-9:
            return ("+" if comps[axis] > 0 or not signed else "-") + name if signed else name
    return "(" + ",".join(f"{round(c, 3) + 0.0:.3f}".rstrip("0").rstrip(".") for c in comps) + ")"


def count_plane_normals(shape, signed=True):
    counts = {}
    for f in plane_faces(shape):
        key = direction_key(plane_normal(f), signed)
        counts[key] = counts.get(key, 0) + 1
    return counts


def normalize_expected(expected):
    """Manifest keys like '(1,1,0)' or '(0.5,0,-0.866)' -> the keys direction_key makes."""
    out = {}
    for key, n in expected.items():
        if key.startswith("("):
            comps = [float(c) for c in key.strip("()").split(",")]
            key = direction_key(Vector(*comps))
        out[key] = out.get(key, 0) + n
    return out


def inner_points(face, n=9):
    """Sample points strictly inside a face (grid over its parameter range)."""
    u0, u1, v0, v1 = face.ParameterRange
    pts = []
    for i in range(1, n + 1):
        for j in range(1, n + 1):
            u = u0 + (u1 - u0) * i / (n + 1)
            w = v0 + (v1 - v0) * j / (n + 1)
            p = face.valueAt(u, w)
            if face.isInside(p, 1e-7, True):
                pts.append(p)
    return pts


def occluded(shape, point, toward):
    """True if the ray from ``point`` towards the viewer at ``toward`` passes through material."""
    start = point + toward * 1e-3
    ray = Part.LineSegment(start, point + toward * 2000.0).toShape()
    return shape.common(ray).Length > 1e-6


def face_visible(shape, face, toward):
    """Visible from a viewer in direction ``toward``: front-facing and mostly unobstructed."""
    if isinstance(face.Surface, Part.Plane) and plane_normal(face).dot(toward) <= TOL:
        return False
    pts = inner_points(face)
    if not pts:
        return False
    clear = sum(1 for p in pts if not occluded(shape, p, toward))
    return clear * 2 > len(pts)


def face_at(shape, point):
    p = Part.Vertex(Vector(*point))
    best = min(shape.Faces, key=lambda f: f.distToShape(p)[0])
    assert best.distToShape(p)[0] < 1e-5, f"no face through {point}"
    return best


def arrow(name):
    return Vector(*MANIFEST["conventions"]["arrows"][name])


# --------------------------------------------------------------------------- every example
@pytest.mark.parametrize("example", PARTS, ids=[ex["file"] for ex in PARTS])
def test_example_opens_with_one_valid_closed_solid(example):
    doc, shown = open_example(example["file"])
    try:
        assert len(shown) == 1, [o.Name for o in shown]
        obj = shown[0]
        assert obj.Name == example["object"]
        assert obj.Label == example["label"]
        shape = obj.Shape
        assert shape.isValid()
        assert len(shape.Solids) == 1
        solid = shape.Solids[0]
        assert solid.isClosed()
        assert solid.Volume > 0
        assert solid.Volume == pytest.approx(example["volume_mm3"], abs=1e-3)
        assert len(solid.Faces) == example["faces"]
    finally:
        FreeCAD.closeDocument(doc.Name)


def test_manifest_lists_every_file_and_describes_it():
    files = sorted(f for f in os.listdir(EXAMPLES_DIR) if f.endswith((".FCStd", ".scad")))
    assert sorted(ex["file"] for ex in MANIFEST["examples"]) == files
    for ex in MANIFEST["examples"]:
        assert len(ex["description"]) > 100
        assert ex["key_dimensions"]
        assert "thesis" in ex


@pytest.mark.parametrize("name", [n for n, ex in BY_NAME.items() if ex.get("surfaces")])
def test_manifest_surface_references_match_the_solid(solids, name):
    shape = solids[name]
    for label, ref in BY_NAME[name]["surfaces"].items():
        face = face_at(shape, ref["point"])
        assert face.Surface.__class__.__name__ == ref["type"], label
        if "outward_normal" in ref:
            n = plane_normal(face)
            assert (n - Vector(*ref["outward_normal"])).Length < 1e-3, label


# --------------------------------------------------------------------------- Fig. 6.1
def test_fig6_1_face_inventory(solids):
    shape = solids["fig6_1_block"]
    expected = normalize_expected(
        BY_NAME["fig6_1_block"]["expected"]["plane_faces_by_outward_normal"])
    assert count_plane_normals(shape) == expected
    assert len(shape.Faces) == 9


def test_fig6_1_visibility_matrix_normal_and_inclined_columns(solids):
    """Table 6.2 columns 1, 2 and 5: visible / hidden normal surfaces, visible inclined."""
    shape = solids["fig6_1_block"]
    table = BY_NAME["fig6_1_block"]["expected"]["table_6_2"]
    for name in ("X", "X'", "Y", "Y'", "Z", "Z'"):
        toward = arrow(name)
        normal_vis = normal_hid = inclined_vis = 0
        for f in plane_faces(shape):
            cos = abs(plane_normal(f).dot(toward))
            if abs(cos - 1) < TOL:
                if face_visible(shape, f, toward):
                    normal_vis += 1
                else:
                    normal_hid += 1
            elif cos > TOL and face_visible(shape, f, toward):
                inclined_vis += 1
        row = table[name]
        assert (normal_vis, normal_hid, inclined_vis) == (row[0], row[1], row[4]), name
        parallel = sum(1 for f in plane_faces(shape) if abs(plane_normal(f).dot(toward)) < TOL)
        assert parallel == row[2] + row[3], name


# --------------------------------------------------------------------------- Fig. 6.2
def test_fig6_2_parallel_surface_sets_of_table_6_4(solids):
    shape = solids["fig6_2_bracket"]
    assert len(shape.Faces) == 14
    groups = {}
    for f in shape.Faces:
        if isinstance(f.Surface, Part.Plane):
            d = plane_normal(f)
        else:  # SUPERMODEL "conical" surfaces: their end arcs' planes are normal to the axis
            assert isinstance(f.Surface, (Part.Cylinder, Part.Cone))
            d = f.Surface.Axis
        key = direction_key(d, signed=False)
        groups[key] = groups.get(key, 0) + 1
    expected = {}
    for row in BY_NAME["fig6_2_bracket"]["expected"]["table_6_4_sets"]:
        expected[direction_key(Vector(*row["direction"]), signed=False)] = row["count"]
    assert groups == expected
    ranked = sorted(groups.values(), reverse=True)
    assert ranked == [3, 3, 3, 2, 1, 1, 1]
    assert [round(100 * n / 14, 2) for n in ranked] == [21.43, 21.43, 21.43, 14.29, 7.14,
                                                         7.14, 7.14]


def test_fig6_2_signed_normals_and_table_6_5_totals(solids):
    shape = solids["fig6_2_bracket"]
    ex = BY_NAME["fig6_2_bracket"]
    expected = normalize_expected(ex["expected"]["plane_faces_by_outward_normal"])
    assert count_plane_normals(shape) == expected
    f14 = face_at(shape, ex["surfaces"]["14"]["point"])
    x = arrow("X")
    pos = neg = 0.0
    pos14 = 0.0
    for f in plane_faces(shape):
        c = plane_normal(f).dot(x)
        if f.isSame(f14):
            pos14 += max(c, 0.0)
            continue
        pos += max(c, 0.0)
        neg += max(-c, 0.0)
    t65 = ex["expected"]["table_6_5"]
    assert pos == pytest.approx(t65["positive_X_total"], abs=1e-4)
    assert neg == pytest.approx(t65["negative_X_total"], abs=1e-4)
    assert pos / (pos + neg) == pytest.approx(t65["exposure_bias"][0], abs=1e-4)
    assert pos + pos14 == pytest.approx(ex["expected"]["with_surface_14"]["positive_X_total"],
                                        abs=1e-4)
    # Surfaces 7, 10, 11 and 13 are the inclined faces turned towards X (Section 6.4).
    for number in ("7", "10", "11", "13"):
        n = plane_normal(face_at(shape, ex["surfaces"][number]["point"]))
        assert 0 < n.dot(x) < 1 - TOL, number


def test_fig6_2_curved_surfaces_are_the_thesis_conical_ones(solids):
    shape = solids["fig6_2_bracket"]
    surf = BY_NAME["fig6_2_bracket"]["surfaces"]
    assert isinstance(face_at(shape, surf["2"]["point"]).Surface, Part.Cylinder)
    assert isinstance(face_at(shape, surf["8"]["point"]).Surface, Part.Cylinder)
    assert isinstance(face_at(shape, surf["12"]["point"]).Surface, Part.Cone)


# --------------------------------------------------------------------------- Fig. 6.6
def test_fig6_6_positive_faces_hidden_behind_surface_1(solids):
    shape = solids["fig6_6_hidden_steps"]
    ex = BY_NAME["fig6_6_hidden_steps"]
    counts = count_plane_normals(shape)
    assert counts["+X"] == 6 and counts["-X"] == 2
    x = arrow("X")
    faces = {k: face_at(shape, ex["surfaces"][k]["point"]) for k in "123456"}
    assert face_visible(shape, faces["1"], x)
    for k in "23456":
        assert not face_visible(shape, faces[k], x), k
        assert faces[k].Area < faces["1"].Area
    # Section 7.2: remove the model from surface 1 to just before surface 2.
    x_cut = ex["key_dimensions"]["section_plane_x_range"][0] + 1.0
    cut = shape.common(Part.makeBox(x_cut + 1, 200, 200, Vector(-1, -50, -50)))
    for k in "23456":
        p = Vector(*ex["surfaces"][k]["point"])
        f = face_at(cut, (p.x, p.y, p.z))
        assert face_visible(cut, f, x), k


# --------------------------------------------------------------------------- Fig. 6.7
def test_fig6_7_normal_counts_for_x_y_z_and_auxiliary_a(solids):
    shape = solids["fig6_7_inclined_lug"]
    a = Vector(*BY_NAME["fig6_7_inclined_lug"]["key_dimensions"]["auxiliary_direction_A"])
    a.normalize()
    dirs = {"X": AXES["X"], "Y": AXES["Y"], "Z": AXES["Z"], "A": a}
    counts = {k: 0 for k in dirs}
    for f in plane_faces(shape):
        n = plane_normal(f)
        hits = [k for k, d in dirs.items() if abs(abs(n.dot(d)) - 1) < TOL]
        assert len(hits) == 1, f"plane face with normal {n} is normal to none of X, Y, Z, A"
        counts[hits[0]] += 1
    assert counts == BY_NAME["fig6_7_inclined_lug"]["expected"]["plane_faces_normal_to"]
    # The hole is square to the inclined face: its circles are true only along A, and its
    # cylinder is the third surface normal to A (Table 6.4 counts surfaces of revolution).
    axes = [f.Surface.Axis for f in shape.Faces if isinstance(f.Surface, Part.Cylinder)]
    assert sum(1 for ax in axes if abs(abs(ax.dot(a)) - 1) < TOL) == 1


# --------------------------------------------------------------------------- Fig. 7.3
def test_fig7_3_view_along_x_is_all_hidden_detail(solids):
    import TechDraw

    shape = solids["fig7_3_section_block"]
    groups = TechDraw.projectEx(shape, arrow("X"))
    visible = sum(len(g.Edges) for g in groups[:5] if not g.isNull())
    hidden = sum(len(g.Edges) for g in groups[5:] if not g.isNull())
    assert visible == 4          # the outline only
    assert hidden >= 12          # bores, steps and cross holes


@pytest.mark.parametrize("plane", ["section_plane_P_x", "section_plane_Q_x"])
def test_fig7_3_each_single_section_plane_cuts_internal_detail(solids, plane):
    shape = solids["fig7_3_section_block"]
    x = BY_NAME["fig7_3_section_block"]["key_dimensions"][plane]
    bb = shape.BoundBox
    outer_area = bb.YLength * bb.ZLength
    # The cut face of a thin slice at the plane: bores cut lengthwise take a lot out of it.
    cut_area = shape.common(Part.makeBox(0.01, 200, 200, Vector(x, -50, -50))).Volume / 0.01
    assert cut_area < 0.85 * outer_area, plane
    # ... and the cut is bounded by more than the outer rectangle.
    wires = shape.slice(Vector(1, 0, 0), x)
    assert sum(len(w.Edges) for w in wires) > 4, plane


# --------------------------------------------------------------------------- Fig. 10.1
def test_fig10_1_pear_plate_follows_table_10_2(solids):
    shape = solids["fig10_1_pear_plate"]
    kd = BY_NAME["fig10_1_pear_plate"]["key_dimensions"]
    c1 = Vector(*kd["A1_centre"], 0)
    # Menu 42: A2's centre is 30 from n1 at 30 degrees.
    c2 = c1 + Vector(30 * math.cos(math.radians(30)), 30 * math.sin(math.radians(30)), 0)
    assert kd["A2_centre"] == pytest.approx([c2.x, c2.y], abs=1e-4)
    cyl = [f for f in shape.Faces if isinstance(f.Surface, Part.Cylinder)]
    radii = sorted(round(f.Surface.Radius, 6) for f in cyl)
    assert radii == [7.0, 7.0, 10.0, 15.0]
    for f in cyl:
        centre = f.Surface.Center
        ref = c2 if abs(f.Surface.Radius - 15) < 1e-6 else c1
        assert math.hypot(centre.x - ref.x, centre.y - ref.y) < 1e-4
    counts = count_plane_normals(shape)
    assert counts.pop("+Z") == 1 and counts.pop("-Z") == 1
    assert counts.pop("+X") == 1 and counts.pop("-X") == 1   # the two flats
    assert sum(counts.values()) == 2                          # the common tangents
    # Tangent faces touch both circles: distance from each centre equals its radius.
    for f in plane_faces(shape):
        n = plane_normal(f)
        if abs(n.z) > 0.5 or abs(abs(n.x) - 1) < TOL:
            continue
        p = f.Vertexes[0].Point
        assert abs((c1 - p).dot(n)) == pytest.approx(10.0, abs=1e-6)
        assert abs((c2 - p).dot(n)) == pytest.approx(15.0, abs=1e-6)
    xs = sorted(f.Vertexes[0].Point.x for f in plane_faces(shape)
                if abs(abs(plane_normal(f).x) - 1) < TOL)
    assert xs == pytest.approx([17.0, 25.0])
    bb = shape.BoundBox
    assert bb.ZLength == pytest.approx(kd["thickness_z"])


# --------------------------------------------------------------------------- mounting plate
def test_mounting_plate_is_a_partdesign_body_with_feature_history():
    doc, shown = open_example("mounting_plate.FCStd")
    try:
        assert [o.TypeId for o in shown] == ["PartDesign::Body"]
        body = shown[0]
        types = [f.TypeId for f in body.Group]
        for t in ("Sketcher::SketchObject", "PartDesign::Pad", "PartDesign::Pocket",
                  "PartDesign::MultiTransform", "PartDesign::LinearPattern", "PartDesign::Hole"):
            assert t in types, t
        assert body.Tip.TypeId == "PartDesign::Hole"
        sketch = doc.getObject("PlateSketch")
        assert sketch.solve() == 0
        if hasattr(sketch, "FullyConstrained"):
            assert sketch.FullyConstrained
        assert sketch.getDatum("Length").Value == pytest.approx(120.0)
        assert sketch.getDatum("Width").Value == pytest.approx(80.0)
        hole = body.Tip
        assert hole.HoleCutType == "Counterbore"
        assert hole.Diameter.Value == pytest.approx(20.0)
        assert hole.HoleCutDiameter.Value == pytest.approx(32.0)
        assert hole.HoleCutDepth.Value == pytest.approx(6.0)
        shape = body.Shape
        bb = shape.BoundBox
        assert (bb.XLength, bb.YLength, bb.ZLength) == pytest.approx((120.0, 80.0, 15.0))
        diameters = {}
        for f in shape.Faces:
            if isinstance(f.Surface, Part.Cylinder):
                d = round(2 * f.Surface.Radius, 6)
                diameters[d] = diameters.get(d, 0) + 1
        assert diameters == {9.0: 4, 20.0: 1, 32.0: 1}
        centres = sorted((round(f.Surface.Center.x, 6), round(f.Surface.Center.y, 6))
                         for f in shape.Faces
                         if isinstance(f.Surface, Part.Cylinder)
                         and abs(f.Surface.Radius - 4.5) < 1e-9)
        assert centres == [(-50.0, -30.0), (-50.0, 30.0), (50.0, -30.0), (50.0, 30.0)]
        cb_floor = [f for f in plane_faces(shape)
                    if abs(f.CenterOfMass.z - 9.0) < 1e-6 and abs(plane_normal(f).z - 1) < TOL]
        assert len(cb_floor) == 1
        expected = 120 * 80 * 15 - 4 * math.pi * 4.5 ** 2 * 15 - math.pi * 10 ** 2 * 9 \
            - math.pi * 16 ** 2 * 6
        assert shape.Volume == pytest.approx(expected, rel=1e-9)
    finally:
        FreeCAD.closeDocument(doc.Name)


# --------------------------------------------------------------------------- ribbed bracket
def test_ribbed_bracket_has_a_mid_plane_rib_and_a_hole_per_flange(solids):
    shape = solids["ribbed_bracket"]
    kd = BY_NAME["ribbed_bracket"]["key_dimensions"]
    xm = kd["rib_plane_x"]
    rib = [f for f in plane_faces(shape)
           if abs(abs(plane_normal(f).x) - 1) < TOL
           and abs(f.CenterOfMass.x - xm) <= kd["rib_thickness"] / 2 + 1e-6]
    assert len(rib) == 2
    for f in rib:
        assert len(f.Edges) == 3 and f.Area == pytest.approx(kd["rib_legs"] ** 2 / 2)
    holes = [f for f in shape.Faces if isinstance(f.Surface, Part.Cylinder)]
    cb = kd["counterbore_dia"]
    assert sorted(round(2 * f.Surface.Radius, 6) for f in holes) == [10.0, 10.0, cb, cb]
    axes = sorted(direction_key(f.Surface.Axis, signed=False) for f in holes)
    assert axes == ["Y", "Y", "Z", "Z"]
    for f in holes:
        assert abs(f.Surface.Center.x - xm) < 1e-6


# --------------------------------------------------------------------------- flange.scad
@pytest.mark.skipif(shutil.which("openscad") is None, reason="openscad not installed")
def test_flange_scad_converts_and_imports_as_one_solid(tmp_path):
    import importCSG

    csg = str(tmp_path / "flange.csg")
    run = subprocess.run(["openscad", "-o", csg, os.path.join(EXAMPLES_DIR, "flange.scad")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert os.path.isfile(csg)
    doc = FreeCAD.newDocument("flange_import")
    try:
        importCSG.insert(csg, doc.Name)
        doc.recompute()
        tops = [o for o in doc.Objects if not o.InList and hasattr(o, "Shape")]
        assert len(tops) == 1
        shape = tops[0].Shape
        assert shape.isValid() and len(shape.Solids) == 1
        kd = BY_NAME["flange"]["key_dimensions"]
        t, h = kd["flange_thickness"], kd["hub_height"]
        expected = math.pi / 4 * (kd["flange_dia"] ** 2 * t + kd["hub_dia"] ** 2 * h
                                  - kd["bore_dia"] ** 2 * (t + h)
                                  - kd["bolt_holes"] * kd["bolt_hole_dia"] ** 2 * t)
        assert shape.Volume == pytest.approx(expected, rel=1e-3)
    finally:
        FreeCAD.closeDocument(doc.Name)


# --------------------------------------------------------------------------- rebuild
def test_rebuilding_into_a_temp_dir_gives_the_same_parts(tmp_path):
    out = tmp_path / "examples"
    run = subprocess.run([sys.executable, BUILD_SCRIPT, str(out)], capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    with open(out / "manifest.json", encoding="utf-8") as fh:
        rebuilt = json.load(fh)
    assert [ex["file"] for ex in rebuilt["examples"]] == [ex["file"] for ex in MANIFEST["examples"]]
    for new, old in zip(rebuilt["examples"], MANIFEST["examples"]):
        assert new.get("volume_mm3") == old.get("volume_mm3"), new["file"]
        assert new.get("faces") == old.get("faces"), new["file"]
    for ex in PARTS:
        doc, shown = open_example(ex["file"], str(out))
        try:
            assert len(shown) == 1
            assert shown[0].Shape.Volume == pytest.approx(ex["volume_mm3"], abs=1e-3)
        finally:
            FreeCAD.closeDocument(doc.Name)
