#!/usr/bin/env python3
"""Build the bundled example parts and their manifest.

Run ``/usr/bin/python3 resources/examples/build_examples.py [OUT_DIR]`` from anywhere; it
writes ``<name>.FCStd`` for every example and ``manifest.json`` into ``OUT_DIR`` (default:
the folder of this script).  ``flange.scad`` is a hand-written OpenSCAD source that lives
next to this script; it is listed in the manifest but not built here.

The thesis examples (Figs. 6.1, 6.2, 6.6, 6.7, 7.3 and 10.1 of "Decision-making algorithms
in geometric modelling") are reconstructions: the figures are not in the text we have, so
each solid is rebuilt from the prose and the tables around it.  Every choice the text does
not pin down is written into the manifest next to the example.

Conventions used throughout (also written into the manifest):

* Millimetres; z is up.
* A thesis arrow ``X``/``Y``/``Z`` is a viewer on the +x/+y/+z side looking back towards
  the origin (sight direction -x, -y, -z); ``X'``/``Y'``/``Z'`` is the viewer on the
  negative side.  A flat surface is "orientated towards" an arrow when its *outward*
  normal points at the viewer, i.e. when the thesis's normal (which points into the
  solid) has a positive component along the sight direction.

Geometry is built with exact OCC primitives and booleans only, so two runs give the same
shapes (same volumes, areas and face lists).
"""
from __future__ import annotations

import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
if REPO_ROOT not in sys.path:
    sys.path.insert(0, REPO_ROOT)

from supermodel_wb.freecad_env import ensure_module_paths  # noqa: E402

ensure_module_paths()
# PartDesign's Python package is ``Mod/PartDesign/__init__.py``: its parent folder must be
# on sys.path too, or ``PartDesign::Body`` cannot be created from a plain Python.
for _mod_root in ("/usr/share/freecad/Mod", "/usr/lib/freecad/Mod"):
    if os.path.isdir(os.path.join(_mod_root, "PartDesign")) and _mod_root not in sys.path:
        sys.path.append(_mod_root)
        break

import FreeCAD  # noqa: E402
import Part  # noqa: E402
from FreeCAD import Placement, Rotation, Vector  # noqa: E402

SQ2 = math.sqrt(2.0)
TAN30 = math.tan(math.radians(30.0))

ARROWS = {
    "X": [1, 0, 0], "X'": [-1, 0, 0],
    "Y": [0, 1, 0], "Y'": [0, -1, 0],
    "Z": [0, 0, 1], "Z'": [0, 0, -1],
}


# --------------------------------------------------------------------------- helpers
def v(x, y, z=0.0):
    return Vector(float(x), float(y), float(z))


def polygon_face(points):
    pts = [v(*p) for p in points]
    return Part.Face(Part.makePolygon(pts + [pts[0]]))


def prism_xy(points, z0, z1):
    """Extrude a polygon given in the XY plane from z0 to z1."""
    face = polygon_face([(x, y, z0) for x, y in points])
    return face.extrude(v(0, 0, z1 - z0))


def prism_yz(points, x0, x1):
    """Extrude a polygon given in the YZ plane (as (y, z) pairs) from x0 to x1."""
    face = polygon_face([(x0, y, z) for y, z in points])
    return face.extrude(v(x1 - x0, 0, 0))


def prism_xz(points, y0, y1):
    """Extrude a polygon given in the XZ plane (as (x, z) pairs) from y0 to y1."""
    face = polygon_face([(x, y0, z) for x, z in points])
    return face.extrude(v(0, y1 - y0, 0))


def halfspace(point, outward, size=1000.0):
    """A big box filling the side of the plane (point, outward) that ``outward`` points to."""
    n = Vector(outward)
    n.normalize()
    box = Part.makeBox(size, size, size, v(-size / 2, -size / 2, 0))
    rot = Rotation(v(0, 0, 1), n)
    box.Placement = Placement(Vector(point), rot)
    return box


def clean_solid(shape):
    """One refined solid out of a boolean result."""
    shape = shape.removeSplitter()
    solids = shape.Solids
    if len(solids) != 1:
        raise RuntimeError(f"expected one solid, got {len(solids)}")
    solid = solids[0]
    if not solid.isValid():
        solid.fix(1e-7, 1e-7, 1e-7)
    return solid


def r(x, nd=4):
    return round(float(x), nd)


def face_ref(solid, point, expect_normal=None):
    """A manifest entry locating one face: a point on it and its outward unit normal."""
    p = v(*point)
    best = min(solid.Faces, key=lambda f: f.distToShape(Part.Vertex(p))[0])
    d = best.distToShape(Part.Vertex(p))[0]
    if d > 1e-6:
        raise RuntimeError(f"no face through {point} (nearest {d})")
    entry = {"point": [r(c, 6) for c in point], "type": best.Surface.__class__.__name__}
    if isinstance(best.Surface, Part.Plane):
        u, w = best.Surface.parameter(p)
        n = best.normalAt(u, w)
        entry["outward_normal"] = [r(c, 6) + 0.0 for c in n]
        if expect_normal is not None:
            e = Vector(*expect_normal)
            e.normalize()
            if (n - e).Length > 1e-6:
                raise RuntimeError(f"face at {point}: normal {n}, expected {e}")
    else:
        axis = best.Surface.Axis
        entry["axis"] = [r(c, 6) + 0.0 for c in axis]
    return entry


def save_single(doc_name, label, shape, out_dir):
    """Save ``shape`` as the only object (a Part::Feature) of ``<out_dir>/<doc_name>.FCStd``."""
    doc = FreeCAD.newDocument(doc_name)
    obj = doc.addObject("Part::Feature", doc_name)
    obj.Label = label
    obj.Shape = shape
    doc.recompute()
    save_as(doc, os.path.join(out_dir, doc_name + ".FCStd"))
    FreeCAD.closeDocument(doc.Name)


def save_as(doc, path):
    """Save without leaving FreeCAD's ``.FCStd1`` backup of the previous file behind."""
    if os.path.exists(path):
        os.remove(path)
    doc.saveAs(path)
    for backup in (path + "1", os.path.splitext(path)[0] + ".FCBak"):
        if os.path.exists(backup):
            os.remove(backup)


# --------------------------------------------------------------------------- Fig. 6.1
def fig6_1_block():
    """Stepped block with one vertical chamfer (Fig. 6.1, Tables 6.2 and 6.3)."""
    L, W, H = 80.0, 60.0, 50.0   # x length, y depth, z height
    t, h1 = 20.0, 20.0           # upright thickness (y), base height (z)
    c = 20.0                     # chamfer legs on the base's +x/+y vertical edge
    profile = [(0, 0), (W, 0), (W, h1), (t, h1), (t, H), (0, H)]
    body = prism_yz(profile, 0.0, L)
    cutter = prism_xy([(L - c, W), (L, W - c), (L + 10, W - c), (L + 10, W + 10),
                       (L - c, W + 10)], -1.0, H + 1.0)
    solid = clean_solid(body.cut(cutter))
    surfaces = {
        "front_x": face_ref(solid, (L, 10, 25), (1, 0, 0)),
        "back_x": face_ref(solid, (0, 10, 25), (-1, 0, 0)),
        "upright_face_y": face_ref(solid, (40, t, 35), (0, 1, 0)),
        "base_face_y": face_ref(solid, (30, W, 10), (0, 1, 0)),
        "rear_face_y": face_ref(solid, (40, 0, 25), (0, -1, 0)),
        "top_z": face_ref(solid, (40, 10, H), (0, 0, 1)),
        "step_z": face_ref(solid, (40, 40, h1), (0, 0, 1)),
        "bottom_z": face_ref(solid, (40, 30, 0), (0, 0, -1)),
        "shaded_inclined": face_ref(solid, (L - c / 2, W - c / 2, 10), (1, 1, 0)),
    }
    info = {
        "file": "fig6_1_block.FCStd",
        "object": "fig6_1_block",
        "label": "Fig. 6.1 simple polyhedral block",
        "thesis": {"figure": "Fig. 6.1", "section": "6.2 (Algorithm A)",
                   "tables": ["Table 6.2", "Table 6.3"]},
        "description": (
            "Nine plane faces, as the Visibility Matrix (Table 6.2) requires: the normal-"
            "surface totals per axis are X 1+1 = 2, Y 2+1 = 3 and Z 2+1 = 3, and the only "
            "other face (the shaded one, parallel to no other face) is counted as a parallel "
            "surface in the Z views and as a visible inclined surface from X and Y, so it is "
            "vertical with an outward normal in the +x/+y quadrant. The smallest solid with that "
            "inventory is an L-section bar (a 20 x 20 step removed along x from the top +y "
            "edge of an 80 x 60 x 50 block) whose low flange has its +x/+y vertical edge "
            "chamfered at 45 degrees (20 mm legs). It reproduces every count of Table 6.2 "
            "(visible/hidden normal surfaces, visible inclined surfaces, parallel surfaces "
            "seen from X, X', Y, Z and Z') except one cell: seen from Y' the step face (z=20) "
            "lies behind the full-height rear face, so it is a hidden parallel surface "
            "(Y' gives 4 visible + 1 hidden where the table prints 5 + 0). No arrangement of "
            "these nine faces makes the step visible from Y' while keeping the other rows, "
            "so the table is taken to count it loosely; choices not fixed by the text: all "
            "sizes and the 45 degree chamfer angle."
        ),
        "key_dimensions": {"length_x": L, "depth_y": W, "height_z": H,
                           "upright_thickness_y": t, "base_height_z": h1,
                           "chamfer_legs": c, "chamfer_angle_deg": 45.0},
        "expected": {
            "plane_faces_by_outward_normal": {
                "+X": 1, "-X": 1, "+Y": 2, "-Y": 1, "+Z": 2, "-Z": 1, "(1,1,0)": 1},
            "table_6_2": {
                "columns": ["visible normal", "hidden normal", "visible parallel",
                            "hidden parallel", "visible inclined"],
                "X": [1, 1, 6, 0, 1], "X'": [1, 1, 6, 0, 0], "Y": [2, 1, 5, 0, 1],
                "Y'": [1, 2, 5, 0, 0], "Z": [2, 1, 6, 0, 0], "Z'": [1, 2, 5, 1, 0]},
            "model_deviation": {"Y'": [1, 2, 4, 1, 0]},
        },
        "surfaces": surfaces,
    }
    return solid, info


# --------------------------------------------------------------------------- Fig. 6.2
def fig6_2_bracket():
    """V-shaped 45 degree bracket (Fig. 6.2, Tables 6.4 and 6.5)."""
    T = 12.0            # plate thickness (z)
    ta = 30.0           # arm A width (x), along +y
    la = 70.0           # arm A length from the outer corner
    tb = 30.0           # arm B width (perpendicular), along (1,-1)/sqrt2
    lb = 80.0           # arm B outer length
    c14 = 10.0          # 45 degree corner chamfer on arm A's end (surface 14), legs
    cv = 3.0            # vertical leg of the 30 degree edge chamfers 7 and 10
    ch = cv / TAN30     # horizontal leg (5.196)
    k13 = tb * SQ2      # face 13 is the plane x + y = k13
    k11 = lb * SQ2      # face 11 is the plane x - y = k11
    yc = k13 - ta       # inner corner (ta, yc)
    p11a = (lb / SQ2, -lb / SQ2)                       # outer end of face 6
    p11b = ((k11 + k13) / 2, (k13 - k11) / 2)          # face 11 meets face 13
    plan = [(0, 0), (0, la), (ta - c14, la), (ta, la - c14), (ta, yc), p11b, p11a]
    body = prism_xy(plan, 0.0, T)

    # Chamfers 7 (bottom) and 10 (top) along arm A's inner face 5 (x = ta), stopping on
    # the plane of face 13 so that they stay on arm A.
    arm_a_side = halfspace(v(0, k13, 0), (1, 1, 0))
    top = prism_xz([(ta - ch, T), (ta + 20, T - (20 + ch) * TAN30), (ta + 20, T + 5),
                    (ta - ch, T + 5)], -100.0, 200.0)
    bottom = prism_xz([(ta - ch, 0), (ta - ch, -5), (ta + 20, -5),
                       (ta + 20, (20 + ch) * TAN30)], -100.0, 200.0)
    body = body.cut(top.common(arm_a_side)).cut(bottom.common(arm_a_side))

    # Surface 2: vertical bolt hole through arm B, half way along and across it.
    u = v(1 / SQ2, -1 / SQ2)
    n = v(1 / SQ2, 1 / SQ2)
    hole2_c = u * 50.0 + n * (tb / 2)
    hole2_d = 9.0
    body = body.cut(Part.makeCylinder(hole2_d / 2, T + 2, v(hole2_c.x, hole2_c.y, -1)))

    # Surfaces 8 and 12: a blind drilled (tapping) hole in arm A's end face 9, along -y:
    # 8 is the cylinder, 12 the 118 degree drill point cone.
    d8, depth8 = 6.8, 14.0
    hx, hz = (ta - c14) / 2, T / 2
    cone_h = (d8 / 2) / math.tan(math.radians(59.0))
    drill = Part.makeCylinder(d8 / 2, depth8 + 1, v(hx, la + 1, hz), v(0, -1, 0))
    drill = drill.fuse(Part.makeCone(d8 / 2, 0.0, cone_h, v(hx, la - depth8, hz),
                                     v(0, -1, 0)))
    solid = clean_solid(body.cut(drill))

    def on_line(p, q, s=0.5):
        return (p[0] + (q[0] - p[0]) * s, p[1] + (q[1] - p[1]) * s)

    f13 = on_line((ta, yc), p11b, 0.6)
    f6 = on_line((0, 0), p11a)
    f11 = on_line(p11b, p11a)
    f14 = on_line((ta - c14, la), (ta, la - c14))
    surfaces = {
        "1": face_ref(solid, (10, 20, 0), (0, 0, -1)),
        "2": face_ref(solid, (hole2_c.x + hole2_d / 2, hole2_c.y, T / 2)),
        "3": face_ref(solid, (10, 20, T), (0, 0, 1)),
        "4": face_ref(solid, (0, 30, T / 2), (-1, 0, 0)),
        "5": face_ref(solid, (ta, 40, T / 2), (1, 0, 0)),
        "6": face_ref(solid, (f6[0], f6[1], T / 2), (-1, -1, 0)),
        "7": face_ref(solid, (ta - ch / 2, 40, cv / 2), (0.5, 0, -math.sqrt(3) / 2)),
        "8": face_ref(solid, (hx + d8 / 2, la - depth8 / 2, hz)),
        "9": face_ref(solid, (2, la, 2), (0, 1, 0)),
        "10": face_ref(solid, (ta - ch / 2, 40, T - cv / 2), (0.5, 0, math.sqrt(3) / 2)),
        "11": face_ref(solid, (f11[0], f11[1], T / 2), (1, -1, 0)),
        "12": face_ref(solid, (hx, la - depth8 - cone_h / 2, hz + d8 / 4)),
        "13": face_ref(solid, (f13[0], f13[1], T / 2), (1, 1, 0)),
        "14": face_ref(solid, (f14[0], f14[1], T / 2), (1, 1, 0)),
    }
    info = {
        "file": "fig6_2_bracket.FCStd",
        "object": "fig6_2_bracket",
        "label": "Fig. 6.2 bracket for surfaces at 45 degrees",
        "thesis": {"figure": "Fig. 6.2", "section": "6.3-6.4 (Algorithm B)",
                   "tables": ["Table 6.4", "Table 6.5"]},
        "description": (
            "Table 6.4's rotation data fix the 14 surfaces: 1,2,3 have axis/normal z; "
            "8,9,12 y; 4,5 x; 6,13,14 (1,1,0); 11 (1,-1,0); 7 and 10 (0.5,0,-+0.866), i.e. "
            "60 degrees to x. Table 6.5 calls 2, 8 and 12 'conical' (SUPERMODEL's curved "
            "surfaces: right or oblique cones, cylinders included) and gives the x-signs: 5, 7, "
            "10, 11, 13 face the X viewer, 4 and 6 the X' viewer. With only one y-normal plane "
            "(9), the y-axis curved surfaces cannot be a hole through a plate; they are taken "
            "as a blind drilled hole in face 9 (8 = cylinder, 12 = 118 degree drill point). "
            "Reconstruction: a 12 mm plate cut to a V in plan with two 30 mm arms at 135 "
            "degrees, so the end faces 9 (normal y) and 11 (normal (1,-1,0)) are at 45 degrees "
            "to each other (the two surfaces the bracket attaches); arm A (faces 4/5) runs "
            "along +y with end 9 and a 10 mm 45 degree corner chamfer (14, parallel to 6 and "
            "13); arm B (faces 6/13) runs along (1,-1,0) to end 11 and has the vertical bolt "
            "hole 2 (dia 9); 7 and 10 are 30 degree bevels (3 mm deep) on the bottom and top "
            "edges of face 5. The table's totals 3.4142 / 1.7071 (exposure bias 0.667 / 0.333) "
            "are reproduced over surfaces 1-13; Table 6.5 leaves out 14, which in this model "
            "faces X and raises the X total to 4.1213 (the conclusion, view along X, stands). "
            "The partial visibility of the shaded surface from Y' is not reproduced "
            "(no figure); sizes, thickness and hole sizes are choices."
        ),
        "key_dimensions": {"thickness_z": T, "arm_a_width": ta, "arm_a_length": la,
                           "arm_b_width": tb, "arm_b_outer_length": lb,
                           "arm_angle_deg": 135.0, "corner_chamfer_14": c14,
                           "bevel_7_10_deg_to_xy": 30.0, "bevel_7_10_depth": cv,
                           "hole_2_dia": hole2_d, "blind_hole_8_dia": d8,
                           "blind_hole_8_depth": depth8, "drill_point_deg": 118.0},
        "expected": {
            "table_6_4_sets": [
                {"count": 3, "surfaces": [8, 9, 12], "direction": [0, 1, 0]},
                {"count": 3, "surfaces": [6, 13, 14], "direction": [1, 1, 0]},
                {"count": 3, "surfaces": [1, 2, 3], "direction": [0, 0, 1]},
                {"count": 2, "surfaces": [4, 5], "direction": [1, 0, 0]},
                {"count": 1, "surfaces": [11], "direction": [1, -1, 0]},
                {"count": 1, "surfaces": [7], "direction": [0.5, 0, -0.866025]},
                {"count": 1, "surfaces": [10], "direction": [0.5, 0, 0.866025]},
            ],
            "plane_faces_by_outward_normal": {
                "-Z": 1, "+Z": 1, "-X": 1, "+X": 1, "+Y": 1, "(-1,-1,0)": 1, "(1,1,0)": 2,
                "(1,-1,0)": 1, "(0.5,0,-0.866)": 1, "(0.5,0,0.866)": 1},
            "table_6_5": {"positive_X_total": 3.4142, "negative_X_total": 1.7071,
                          "exposure_bias": [0.6667, 0.3333], "surfaces_counted": "1-13"},
            "with_surface_14": {"positive_X_total": 4.1213, "negative_X_total": 1.7071},
        },
        "surfaces": surfaces,
    }
    return solid, info


# --------------------------------------------------------------------------- Fig. 6.6
def fig6_6_hidden_steps():
    """Front wall hiding five stepped faces orientated the same way (Fig. 6.6, 7.2)."""
    L, W, H = 60.0, 100.0, 60.0     # x, y, z
    wall = 10.0                     # front wall (surface 1 at x = L) and side cheeks
    fronts = [40.0, 32.0, 24.0, 16.0, 8.0]   # x of surfaces 2..6
    strip = (W - 2 * wall) / len(fronts)      # 16 mm wide strips in y
    outline = [(0, 0), (L, 0), (L, W), (0, W)]
    body = prism_xy(outline, 0.0, H)
    slot = [(L - wall, wall), (L - wall, W - wall)]
    for i, xf in reversed(list(enumerate(fronts))):
        y1 = wall + strip * (i + 1)
        y0 = wall + strip * i
        slot += [(xf, y1), (xf, y0)]
    solid = clean_solid(body.cut(prism_xy(slot, -1.0, H + 1.0)))
    surfaces = {"1": face_ref(solid, (L, W / 2, H / 2), (1, 0, 0))}
    for i, xf in enumerate(fronts):
        surfaces[str(i + 2)] = face_ref(solid, (xf, wall + strip * (i + 0.5), H / 2), (1, 0, 0))
    surfaces["wall_inner"] = face_ref(solid, (L - wall, W / 2, H / 2), (-1, 0, 0))
    surfaces["back"] = face_ref(solid, (0, W / 2, H / 2), (-1, 0, 0))
    info = {
        "file": "fig6_6_hidden_steps.FCStd",
        "object": "fig6_6_hidden_steps",
        "label": "Fig. 6.6 many positive faces, few visible",
        "thesis": {"figure": "Fig. 6.6",
                   "section": "6.4 (Algorithm B) and 7.2 (evidence for sectioning)"},
        "description": (
            "Surfaces 1-6 are all normal to x and orientated towards arrow X, but only 1 (the "
            "100 x 60 front face of a 10 mm wall at x = 60) is visible along X; 2-6 are five "
            "16 mm wide strips of a stepped face behind the wall, at x = 40, 32, 24, 16 and 8, "
            "each smaller than 1, hidden by it, and all exposed at once if the model from "
            "surface 1 to just before surface 2 is removed (section plane between x = 40 and "
            "x = 50, Section 7.2). The wall is held by 10 mm side cheeks; the cavity between "
            "wall and steps is a slot through the part in z. x-normal faces: six facing X "
            "(1-6), two facing X' (the back x = 0 and the inside of the wall), so most normal "
            "surfaces share surface 1's orientation. Sizes, the number of strips per step and "
            "the through-slot are choices."
        ),
        "key_dimensions": {"length_x": L, "width_y": W, "height_z": H, "front_wall": wall,
                           "side_cheeks": wall, "step_strip_width": strip,
                           "step_faces_x": fronts, "section_plane_x_range": [fronts[0], L - wall]},
        "expected": {
            "plane_faces_by_outward_normal": {"+X": 6, "-X": 2},
            "visible_along_X": ["1"], "hidden_along_X": ["2", "3", "4", "5", "6"],
        },
        "surfaces": surfaces,
    }
    return solid, info


# --------------------------------------------------------------------------- Fig. 6.7
def fig6_7_inclined_lug():
    """Base with a slot and a lug inclined at 45 degrees (Fig. 6.7, Algorithm C)."""
    Lb, Wb, Tb = 100.0, 50.0, 15.0          # base x, y, z
    lug_x0, lug_x1 = 25.0, 75.0             # lug width in x
    lug_t = 15.0                            # lug thickness normal to its faces
    lug_top = 45.0                          # z of the lug's top face
    back_k = Wb - Tb                        # back face: y - z = back_k (35)
    front_k = back_k - lug_t * SQ2          # front face: y - z = front_k (13.79)
    lug = prism_yz([(front_k + Tb, Tb), (Wb, Tb), (back_k + lug_top, lug_top),
                    (front_k + lug_top, lug_top)], lug_x0, lug_x1)
    base = Part.makeBox(Lb, Wb, Tb)
    body = base.fuse(lug)
    # Slot through the base: 30 mm between end centres, 10 mm wide, rounded ends.
    sy, sw, sx0, sx1 = 14.0, 10.0, 35.0, 65.0
    slot = Part.makeBox(sx1 - sx0, sw, Tb + 2, v(sx0, sy - sw / 2, -1))
    slot = slot.fuse(Part.makeCylinder(sw / 2, Tb + 2, v(sx0, sy, -1)))
    slot = slot.fuse(Part.makeCylinder(sw / 2, Tb + 2, v(sx1, sy, -1)))
    body = body.cut(slot)
    # Through hole square to the inclined face (auxiliary direction A).
    a_dir = v(0, -1, 1)
    a_dir.normalize()
    hz = 32.0
    hp = v((lug_x0 + lug_x1) / 2, front_k + hz, hz)       # on the front face
    d_hole = 11.0
    hole = Part.makeCylinder(d_hole / 2, 30.0, hp + a_dir * 1.0, -a_dir)
    solid = clean_solid(body.cut(hole))
    up = v(0, 1, 1)
    up.normalize()
    lug_front = hp + up * (d_hole / 2 + 3)
    surfaces = {
        "lug_front_A": face_ref(solid, tuple(lug_front), tuple(a_dir)),
        "hole_A": face_ref(solid, tuple(hp - a_dir * 5.0 + up * (d_hole / 2)), None),
        "lug_back_A": face_ref(solid, (50, back_k + 40, 40), tuple(-a_dir)),
        "lug_top_Z": face_ref(solid, (50, 70, lug_top), (0, 0, 1)),
    }
    info = {
        "file": "fig6_7_inclined_lug.FCStd",
        "object": "fig6_7_inclined_lug",
        "label": "Fig. 6.7 part needing an auxiliary view",
        "thesis": {"figure": "Fig. 6.7", "section": "6.5 (auxiliary views) and 6.6 (Algorithm C)"},
        "description": (
            "Four surfaces normal to X, four normal to Y, three normal to Z and three "
            "normal to the auxiliary direction A = (0,-1,1)/sqrt2, as the text states, counted "
            "as Table 6.4 counts them (a hole's cylinder is a surface normal to its axis). A "
            "100 x 50 x 15 base (x-faces 2, y-faces 2, z-faces 2) carries a 50 mm wide, 15 mm "
            "thick lug leaning back at 45 degrees from the base's rear edge to a flat top at "
            "z = 45 (lug sides: 2 more x-faces; top: third z-face; front and back: two A-faces). "
            "A 30 x 10 slot with round ends through the base in front of the lug gives the "
            "third and fourth y-faces (its half-round ends are no whole surfaces of revolution "
            "and count for no direction), and a dia 11 hole square to the lug front gives the "
            "third A-surface and circles that are true only in a view along A (Algorithm C, "
            "rules 6.6.4-6.6.5). "
            "Views along X and Y' are the first two; the question is whether Z or A comes third. "
            "Sizes, the 45 degree lean and the hole and slot are choices."
        ),
        "key_dimensions": {"base": [Lb, Wb, Tb], "lug_width_x": lug_x1 - lug_x0,
                           "lug_thickness": lug_t, "lug_angle_deg": 45.0, "lug_top_z": lug_top,
                           "slot_length_centres": sx1 - sx0, "slot_width": sw,
                           "hole_dia": d_hole,
                           "auxiliary_direction_A": [0.0, r(-1 / SQ2), r(1 / SQ2)]},
        "expected": {
            "plane_faces_normal_to": {"X": 4, "Y": 4, "Z": 3, "A": 2},
            "surfaces_normal_to": {"X": 4, "Y": 4, "Z": 3, "A": 3},
        },
        "surfaces": surfaces,
    }
    return solid, info


# --------------------------------------------------------------------------- Fig. 7.3
def fig7_3_section_block():
    """Block with internal bores in two planes: single or compound section (Fig. 7.3)."""
    L, W, H = 100.0, 70.0, 50.0
    xp, xq = 30.0, 70.0                     # section planes P-P and Q-Q (normal to x)
    body = Part.makeBox(L, W, H)
    # Plane P: stepped horizontal bore along y at z = 25 (dia 24 x 15 from the front,
    # dia 14 through) and a vertical dia 8 hole from the top into it.
    bz = 25.0
    p_big = Part.makeCylinder(12.0, 16.0, v(xp, -1, bz), v(0, 1, 0))
    p_small = Part.makeCylinder(7.0, W + 2, v(xp, -1, bz), v(0, 1, 0))
    p_vert = Part.makeCylinder(4.0, H - bz + 1, v(xp, 50.0, bz), v(0, 0, 1))
    # Plane Q: vertical stepped bore at y = 35 (dia 20 x 30 deep from the top, dia 10 on
    # through the bottom) and a dia 10 blind cross hole along y from the back face.
    q_big = Part.makeCylinder(10.0, 31.0, v(xq, 35.0, H - 30.0), v(0, 0, 1))
    q_small = Part.makeCylinder(5.0, H + 2, v(xq, 35.0, -1), v(0, 0, 1))
    q_cross = Part.makeCylinder(5.0, W - 35.0 + 1, v(xq, W + 1, 12.0), v(0, -1, 0))
    cut = p_big.fuse([p_small, p_vert, q_big, q_small, q_cross])
    solid = clean_solid(body.cut(cut))
    info = {
        "file": "fig7_3_section_block.FCStd",
        "object": "fig7_3_section_block",
        "label": "Fig. 7.3 block with internal detail",
        "thesis": {"figure": "Fig. 7.3", "section": "7.2-7.3 (Algorithm D), 7.4 (Algorithm E)"},
        "description": (
            "A 100 x 70 x 50 block whose internal features lie in two planes normal to x, so a "
            "view along arrow X (from +x) shows them all as hidden detail while its outline "
            "stays a plain rectangle that can still be dimensioned. Plane P-P (x = 30): a "
            "stepped bore along y at z = 25 (dia 24 x 15 deep from the front face y = 0, dia 14 "
            "through) met by a dia 8 hole from the top at y = 50. Plane Q-Q (x = 70): a stepped "
            "bore down from the top at y = 35 (dia 20 x 30 deep, dia 10 through the bottom) met "
            "by a dia 10 blind cross hole from the back face at z = 12. Either plane alone is a "
            "sensible single section (each shows one group clearly); the compound section P-P "
            "& Q-Q (offset at any x between 30 and 70) shows everything. Feature sizes and "
            "positions are choices."
        ),
        "key_dimensions": {"block": [L, W, H], "section_plane_P_x": xp, "section_plane_Q_x": xq,
                           "P_bore": {"axis": "y", "z": bz, "dia_big": 24.0, "depth_big": 15.0,
                                      "dia_small": 14.0, "vertical_hole_dia": 8.0,
                                      "vertical_hole_y": 50.0},
                           "Q_bore": {"axis": "z", "y": 35.0, "dia_big": 20.0, "depth_big": 30.0,
                                      "dia_small": 10.0, "cross_hole_dia": 10.0,
                                      "cross_hole_z": 12.0, "cross_hole_depth": W - 35.0}},
        "expected": {"section_planes_x": [xp, xq], "view_with_hidden_detail": "X"},
        "surfaces": {},
    }
    return solid, info


# --------------------------------------------------------------------------- Fig. 10.1
def fig10_1_pear_plate():
    """Pear-shaped plate from the input of Tables 10.1 and 10.2 (Fig. 10.1)."""
    thickness = 5.0
    c1 = v(20.0, 30.0)                 # menu 41: cursor to (20, 30); A1 centre n1
    r1 = 10.0                          # menu 44: circle radius 10
    pol_r, pol_a = 30.0, 30.0          # menu 42: polar move 30 at 30 degrees
    c2 = c1 + v(pol_r * math.cos(math.radians(pol_a)), pol_r * math.sin(math.radians(pol_a)))
    r2 = 15.0                          # Table 10.2: 44 1 0 15. (Table 10.1 prints 7)
    r_hole = 7.0                       # menu 44: circle radius 7 about n1 (A5)
    flat_a = c1.x + 5.0                # menu 41 from n1 by (5, 10) then (0, -20): L3 x = 25
    flat_gap = 8.0                     # menu 55: line parallel to L3 at offset 8: L4
    flat_b = flat_a - flat_gap         # x = 17 (offset 90 degrees ahead of L3's direction)

    d = c2 - c1
    dist = d.Length
    base_ang = math.atan2(d.y, d.x)
    phi = math.acos((r1 - r2) / dist)  # external tangents: n . d = r1 - r2
    tangents = []
    for sgn in (1, -1):
        ang = base_ang + sgn * phi
        n = v(math.cos(ang), math.sin(ang))
        tangents.append((c1 + n * r1, c2 + n * r2, ang))
    (p1a, p2a, ang_a), (p1b, p2b, ang_b) = tangents
    # A3: the arc of A2 away from A1, between the tangent points (through c2 + d^ r2).
    far2 = c2 + v(math.cos(base_ang), math.sin(base_ang)) * r2
    a3 = Part.Arc(p2b, far2, p2a)
    near1 = c1 - v(math.cos(base_ang), math.sin(base_ang)) * r1
    a4 = Part.Arc(p1a, near1, p1b)
    outline_edges = [Part.LineSegment(p1b, p2b).toShape(), a3.toShape(),
                     Part.LineSegment(p2a, p1a).toShape(), a4.toShape()]
    outer = Part.Face(Part.Wire(Part.__sortEdges__(outline_edges)))
    hole_disc = Part.Face(Part.Wire(Part.makeCircle(r_hole, c1)))
    plate = outer.extrude(v(0, 0, thickness))
    hole_prism = hole_disc.extrude(v(0, 0, thickness + 2))
    hole_prism.translate(v(0, 0, -1))
    # The flats: keep only the part of the round hole between L4 (x = 17) and L3 (x = 25).
    keep = Part.makeBox(flat_gap, 4 * r_hole, thickness + 2, v(flat_b, c1.y - 2 * r_hole, -1))
    solid = clean_solid(plate.cut(hole_prism.common(keep)))
    half = math.sqrt(r_hole ** 2 - 5.0 ** 2)
    half_b = math.sqrt(r_hole ** 2 - 3.0 ** 2)
    surfaces = {
        "flat_L3": face_ref(solid, (flat_a, c1.y, thickness / 2), (-1, 0, 0)),
        "flat_L4": face_ref(solid, (flat_b, c1.y, thickness / 2), (1, 0, 0)),
        "tangent_L1": face_ref(solid, tuple((p1a + p2a) * 0.5 + v(0, 0, thickness / 2))),
        "tangent_L2": face_ref(solid, tuple((p1b + p2b) * 0.5 + v(0, 0, thickness / 2))),
        "arc_A3": face_ref(solid, (far2.x, far2.y, thickness / 2)),
        "arc_A4": face_ref(solid, (near1.x, near1.y, thickness / 2)),
    }
    info = {
        "file": "fig10_1_pear_plate.FCStd",
        "object": "fig10_1_pear_plate",
        "label": "Fig. 10.1 pear-shaped plate",
        "thesis": {"figure": "Fig. 10.1 (parameters Fig. 10.2)", "section": "10.1",
                   "tables": ["Table 10.1", "Table 10.2"]},
        "description": (
            "The flat surface of Table 10.2 (the canonical form of the input), extruded 5 mm in "
            "z (thickness not given; a plausible flat plate). A1: centre n1 = (20, 30) "
            "(menu 41), radius 10 (menu 44). A2: centre set out from n1 by polar coordinates "
            "radius 30 at 30 degrees (menu 42) = (45.981, 45.0), radius 15 (44 1 0 15.). "
            "External common tangents L1, L2 (menu 54) and arcs A3 (on A2) and A4 (on A1) make "
            "the pear. Hole A5: radius 7 about n1, with the flat L3 drawn from n1 + (5, 10) to "
            "n1 + (5, -10) (x = 25) and L4 parallel to it at offset 8 (menu 55, 8.), which can "
            "only lie inside the hole at x = 17; so the flats are 8 apart at 5 and 3 mm either "
            "side of the centre, exactly as the table's numbers give (the text's remark that the "
            "hole dimensions show symmetry is not borne out by them). Discrepancy: Table 10.1 "
            "prints A2 as 'circle radius 7' with n4 at (53, 45) where Table 10.2 has radius 15; "
            "Table 10.2, described as the complete set of routines, is followed here."
        ),
        "key_dimensions": {
            "thickness_z": thickness, "A1_centre": [r(c1.x), r(c1.y)], "A1_radius": r1,
            "A2_polar_from_A1": {"radius": pol_r, "angle_deg": pol_a},
            "A2_centre": [r(c2.x), r(c2.y)], "A2_radius": r2, "A2_radius_in_table_10_1": 7.0,
            "hole_radius": r_hole, "hole_centre": [r(c1.x), r(c1.y)],
            "flat_L3_x": flat_a, "flat_L4_x": flat_b, "flats_distance": flat_gap,
            "tangent_points": {"L1": [[r(p1a.x), r(p1a.y)], [r(p2a.x), r(p2a.y)]],
                               "L2": [[r(p1b.x), r(p1b.y)], [r(p2b.x), r(p2b.y)]]},
        },
        "table_10_2": [
            [40, 0, 0, 0.0, 0.0], [41, 0, 0, 20.0, 30.0], [3, 0, 0, 0.0, 0.0],
            [44, 1, 0, 10.0, 0.0], [42, 0, 2, 30.0, 30.0], [3, 0, 0, 0.0, 0.0],
            [44, 1, 0, 15.0, 0.0], [54, 1, 3, 0.0, 0.0], [4, 0, 0, 0.0, 0.0],
            [54, 2, 6, 0.0, 0.0], [4, 0, 6, 0.0, 0.0], [35, 0, 8, 0.0, 0.0],
            [1, 0, 8, 0.0, 0.0], [2, 0, 6, 0.0, 0.0], [7, 0, 6, 0.0, 0.0],
            [1, 0, 5, 0.0, 0.0], [2, 0, 7, 0.0, 0.0], [3, 0, 1, 0.0, 0.0],
            [35, 0, -1, 0.0, 0.0], [7, 0, 0, 0.0, 0.0], [44, 0, 0, 7.0, 0.0],
            [41, 0, 1, 5.0, 10.0], [1, 0, 0, 0.0, 0.0], [41, 0, 0, 0.0, -20.0],
            [2, 0, 0, 0.0, 0.0], [4, 0, 11, 0.0, 0.0], [50, 1, 0, 0.0, 0.0],
            [1, 0, 0, 0.0, 0.0], [50, 2, 0, 0.0, 0.0], [2, 0, 0, 0.0, 0.0],
            [34, 0, 0, 0.0, 0.0], [4, 0, 13, 0.0, 0.0], [55, 0, 15, 8.0, 0.0],
            [1, 0, 15, 0.0, 0.0], [2, 0, 13, 0.0, 0.0], [35, 0, 13, 0.0, 0.0],
            [7, 0, 13, 0.0, 0.0], [1, 0, 12, 0.0, 0.0], [2, 0, 14, 0.0, 0.0],
            [7, 0, 14, 0.0, 0.0]],
        "expected": {"plane_faces_by_outward_normal": {"+Z": 1, "-Z": 1, "+X": 1, "-X": 1},
                     "inclined_plane_faces": 2, "cylindrical_faces": 4,
                     "hole_half_chords": [r(half), r(half_b)]},
        "surfaces": surfaces,
    }
    return solid, info


# --------------------------------------------------------------------------- mounting plate
def mounting_plate(out_dir):
    """PartDesign Body: padded constrained sketch, counterbored Hole, patterned Pocket."""
    import Sketcher
    import PartDesign  # noqa: F401  (registers the PartDesign types)

    L, W, T = 120.0, 80.0, 15.0
    edge, d_corner = 10.0, 9.0
    d_bore, d_cb, cb_depth = 20.0, 32.0, 6.0

    doc = FreeCAD.newDocument("mounting_plate")
    body = doc.addObject("PartDesign::Body", "Body")
    body.Label = "Mounting plate"
    xy = body.Origin.OriginFeatures[3]  # XY_Plane
    for feat in body.Origin.OriginFeatures:
        if feat.Role == "XY_Plane":
            xy = feat

    # --- base sketch: a rectangle centred on the origin, fully constrained.
    sk = body.newObject("Sketcher::SketchObject", "PlateSketch")
    sk.Support = (xy, [""])
    sk.MapMode = "FlatFace"
    hx, hy = L / 2, W / 2
    pts = [v(-hx, -hy), v(hx, -hy), v(hx, hy), v(-hx, hy)]
    for i in range(4):
        sk.addGeometry(Part.LineSegment(pts[i], pts[(i + 1) % 4]), False)
    cons = []
    for i in range(4):
        cons.append(Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1))
    cons += [Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2),
             Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
             Sketcher.Constraint("Symmetric", 0, 1, 1, 2, -1, 1),
             Sketcher.Constraint("DistanceX", 0, 1, 0, 2, L),
             Sketcher.Constraint("DistanceY", 1, 1, 1, 2, W)]
    sk.addConstraint(cons)
    sk.renameConstraint(len(cons) - 2, "Length")
    sk.renameConstraint(len(cons) - 1, "Width")

    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sk
    pad.Length = T
    doc.recompute()

    # --- corner holes: one dia 9 circle pocketed through all, patterned 2 x 2.
    sk2 = body.newObject("Sketcher::SketchObject", "CornerHoleSketch")
    sk2.Support = (xy, [""])
    sk2.MapMode = "FlatFace"
    sk2.AttachmentOffset = Placement(v(0, 0, T), Rotation())
    sk2.addGeometry(Part.Circle(v(-hx + edge, -hy + edge), v(0, 0, 1), d_corner / 2), False)
    sk2.addConstraint([Sketcher.Constraint("Diameter", 0, d_corner),
                       Sketcher.Constraint("DistanceX", -1, 1, 0, 3, -hx + edge),
                       Sketcher.Constraint("DistanceY", -1, 1, 0, 3, -hy + edge)])
    sk2.renameConstraint(0, "CornerHoleDia")
    pocket = body.newObject("PartDesign::Pocket", "CornerHole")
    pocket.Profile = sk2
    pocket.Type = "ThroughAll"
    doc.recompute()

    pattern = body.newObject("PartDesign::MultiTransform", "CornerHolePattern")
    pattern.Originals = [pocket]
    # The sub-patterns are referenced by the MultiTransform before they join the Body, so
    # the Body treats them as MultiTransform children, not as steps of its solid chain
    # (what the PartDesign GUI does).
    lin_x = doc.addObject("PartDesign::LinearPattern", "PatternX")
    lin_x.Direction = (body.Origin.OriginFeatures[0], [""])   # X_Axis
    lin_x.Length = L - 2 * edge
    lin_x.Occurrences = 2
    lin_y = doc.addObject("PartDesign::LinearPattern", "PatternY")
    lin_y.Direction = (body.Origin.OriginFeatures[1], [""])   # Y_Axis
    lin_y.Length = W - 2 * edge
    lin_y.Occurrences = 2
    pattern.Transformations = [lin_x, lin_y]
    for sub in (lin_x, lin_y):
        body.addObject(sub)
        sub.Visibility = False
    body.Tip = pattern
    doc.recompute()

    # --- central counterbored bore: PartDesign::Hole from the top face.
    sk3 = body.newObject("Sketcher::SketchObject", "BoreSketch")
    sk3.Support = (xy, [""])
    sk3.MapMode = "FlatFace"
    sk3.AttachmentOffset = Placement(v(0, 0, T), Rotation())
    sk3.addGeometry(Part.Circle(v(0, 0), v(0, 0, 1), d_bore / 2), False)
    sk3.addConstraint([Sketcher.Constraint("Coincident", 0, 3, -1, 1),
                       Sketcher.Constraint("Diameter", 0, d_bore)])
    doc.recompute()
    hole = _counterbored_hole(doc, body, "CounterboredBore", sk3, d_bore, d_cb, cb_depth)
    body.Tip = hole
    for feat in body.Group:
        feat.Visibility = feat is hole
    body.Origin.Visibility = False
    body.Visibility = True
    doc.recompute()

    shape = body.Shape
    bad = [f.Name for f in body.Group if hasattr(f, "isValid") and not f.isValid()]
    if bad or not shape.isValid() or len(shape.Solids) != 1:
        raise RuntimeError(f"mounting plate did not build: {bad}")
    save_as(doc, os.path.join(out_dir, "mounting_plate.FCStd"))
    solid = shape.Solids[0].copy()
    features = [f.Name for f in body.Group]
    FreeCAD.closeDocument(doc.Name)

    info = {
        "file": "mounting_plate.FCStd",
        "object": "Body",
        "label": "Mounting plate",
        "thesis": {"figure": None, "section": "7 (sectional views through a bore), 10 (holes)"},
        "description": (
            "A 120 x 80 x 15 mounting plate built as a PartDesign Body so its feature history can "
            "be read: PlateSketch (rectangle centred on the origin, fully constrained: "
            "coincident corners, horizontal/vertical sides, symmetric about the origin, "
            "constraints 'Length' 120 and 'Width' 80) padded 15 mm up from z = 0; CornerHole, a "
            "dia 9 circle 10 mm in from the -x and -y edges pocketed through all; "
            "CornerHolePattern, a MultiTransform of two LinearPatterns (100 mm along x, 60 mm "
            "along y, 2 occurrences each) giving the four corner holes; CounterboredBore, a "
            "PartDesign::Hole at the centre, dia 20 through all with a dia 32 x 6 deep "
            "counterbore from the top face (z = 15). The Body's Tip is CounterboredBore. "
            "The natural drawing sections it through the bore (plane x = 0 or y = 0)."
        ),
        "key_dimensions": {"length_x": L, "width_y": W, "thickness_z": T,
                           "corner_hole_dia": d_corner, "corner_hole_edge_distance": edge,
                           "corner_hole_centres": [[s * (hx - edge), t * (hy - edge)]
                                                   for s in (-1, 1) for t in (-1, 1)],
                           "bore_dia": d_bore, "counterbore_dia": d_cb,
                           "counterbore_depth": cb_depth, "counterbore_side": "+z (top, z = 15)"},
        "features": features,
        "expected": {"hole_diameters": {"9.0": 4, "20.0": 1, "32.0": 1}},
        "surfaces": {},
    }
    return solid, info


# --------------------------------------------------------------------------- ribbed bracket
def ribbed_bracket():
    """L bracket with a triangular stiffening rib in its middle plane and a counterbored
    hole per flange."""
    W = 80.0                  # width along x
    D = 70.0                  # base depth along y
    H = 70.0                  # overall height
    t = 10.0                  # flange thickness
    rib_t, rib_leg = 8.0, 30.0
    d_hole, d_cb, cb_depth = 10.0, 16.0, 4.0
    base = Part.makeBox(W, D, t)
    upright = Part.makeBox(W, t, H, v(0, D - t, 0))
    rib = prism_yz([(D - t - rib_leg, t), (D - t, t), (D - t, t + rib_leg)],
                   W / 2 - rib_t / 2, W / 2 + rib_t / 2)
    body = base.fuse([upright, rib])
    base_hole = Part.makeCylinder(d_hole / 2, t + 2, v(W / 2, 15.0, -1))
    base_cb = Part.makeCylinder(d_cb / 2, cb_depth + 1, v(W / 2, 15.0, t - cb_depth))
    up_hole = Part.makeCylinder(d_hole / 2, t + 2, v(W / 2, D - t - 1, 55.0), v(0, 1, 0))
    up_cb = Part.makeCylinder(d_cb / 2, cb_depth + 1, v(W / 2, D - t - 1, 55.0), v(0, 1, 0))
    solid = clean_solid(body.cut(base_hole.fuse([base_cb, up_hole, up_cb])))
    info = {
        "file": "ribbed_bracket.FCStd",
        "object": "ribbed_bracket",
        "label": "Ribbed L bracket",
        "thesis": {"figure": None,
                   "section": "7 (sectional views: ribs cut lengthwise are not hatched)"},
        "description": (
            "An L bracket, 80 wide (x), base flange 70 deep (y) and upright flange 70 high (z), "
            "both 10 thick, the upright at the back (y = 60..70). A triangular rib 8 thick with "
            "30 mm legs sits in the middle plane x = 40 in the inside corner. Each flange has a "
            "dia 10 hole on the middle plane, counterbored dia 16 x 4 deep from the inside "
            "corner for a screw head: the base one vertical at y = 15, the upright one "
            "horizontal (along y) at z = 55, both clear of the rib. A section on the middle "
            "plane cuts the rib lengthwise (drawn without hatching by convention) and both "
            "holes; it is the one section that shows both counterbores (Algorithm D, ADR 0006)."
        ),
        "key_dimensions": {"width_x": W, "base_depth_y": D, "height_z": H, "flange_thickness": t,
                           "rib_thickness": rib_t, "rib_legs": rib_leg, "rib_plane_x": W / 2,
                           "hole_dia": d_hole, "counterbore_dia": d_cb,
                           "counterbore_depth": cb_depth, "base_hole_centre_y": 15.0,
                           "upright_hole_centre_z": 55.0},
        "expected": {"rib_plane_x": W / 2},
        "surfaces": {},
    }
    return solid, info


# --------------------------------------------------------------------------- dimensioning parts
# Three PartDesign Bodies whose sketches and features carry the sizes a draughtsman states, so
# the dimensioning can be measured against resources/examples/expected_dimensions.json.
def _new_body(doc_name, label):
    import PartDesign  # noqa: F401  (registers the PartDesign types)

    doc = FreeCAD.newDocument(doc_name)
    body = doc.addObject("PartDesign::Body", "Body")
    body.Label = label
    origin = {feat.Role: feat for feat in body.Origin.OriginFeatures}
    return doc, body, origin


def _sketch(body, name, plane, offset=None):
    sketch = body.newObject("Sketcher::SketchObject", name)
    sketch.Support = (plane, [""])
    sketch.MapMode = "FlatFace"
    if offset is not None:
        sketch.AttachmentOffset = offset
    return sketch


def _closed_polyline(sketch, points):
    """A closed polygon of sketch lines, corner to corner coincident; returns the line ids."""
    import Sketcher

    first = sketch.GeometryCount
    n = len(points)
    for i in range(n):
        sketch.addGeometry(Part.LineSegment(v(*points[i]), v(*points[(i + 1) % n])), False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", first + i, 2, first + (i + 1) % n, 1)
                          for i in range(n)])
    return list(range(first, first + n))


def _counterbored_hole(doc, body, name, profile, diameter, counterbore_diameter,
                       counterbore_depth):
    """A PartDesign Hole through all at the profile's circles, counterbored from its face."""
    hole = body.newObject("PartDesign::Hole", name)
    hole.Profile = profile
    doc.recompute()
    hole.Threaded = False
    hole.DepthType = "ThroughAll"
    hole.Diameter = diameter
    hole.HoleCutType = "Counterbore"
    hole.HoleCutDiameter = counterbore_diameter
    hole.HoleCutDepth = counterbore_depth
    hole.DrillPoint = "Flat"
    doc.recompute()
    return hole


def _pattern_2x2(doc, body, feature, name, pitch_x, pitch_y):
    """A MultiTransform of two LinearPatterns (2 along x, 2 along y) of ``feature``; the
    sub-patterns join the Body after the MultiTransform refers to them, as in mounting_plate."""
    pattern = body.newObject("PartDesign::MultiTransform", name)
    pattern.Originals = [feature]
    subs = []
    for axis, pitch in ((0, pitch_x), (1, pitch_y)):
        sub = doc.addObject("PartDesign::LinearPattern", name + "XY"[axis])
        sub.Direction = (body.Origin.OriginFeatures[axis], [""])
        sub.Length = pitch
        sub.Occurrences = 2
        subs.append(sub)
    pattern.Transformations = subs
    for sub in subs:
        body.addObject(sub)
        sub.Visibility = False
    body.Tip = pattern
    doc.recompute()
    return pattern


def _finish_body(doc, body, out_dir):
    """Show only the Tip, check the solid, save; returns (solid copy, feature names)."""
    for feat in body.Group:
        feat.Visibility = feat is body.Tip
    body.Origin.Visibility = False
    body.Visibility = True
    doc.recompute()
    bad = [f.Name for f in body.Group if hasattr(f, "isValid") and not f.isValid()]
    shape = body.Shape
    if bad or not shape.isValid() or len(shape.Solids) != 1:
        raise RuntimeError(f"{doc.Name} did not build: {bad}")
    save_as(doc, os.path.join(out_dir, doc.Name + ".FCStd"))
    solid = shape.Solids[0].copy()
    features = [f.Name for f in body.Group]
    FreeCAD.closeDocument(doc.Name)
    return solid, features


def counterbored_plate(out_dir):
    """PartDesign Body: a padded plate, one counterbored Hole patterned 2 x 2, a centre bore."""
    import Sketcher

    L, W, T = 120.0, 80.0, 20.0
    pitch_x, pitch_y = 90.0, 50.0
    d_hole, d_cb, cb_depth = 9.0, 15.0, 9.0
    d_bore = 20.0
    doc, body, origin = _new_body("counterbored_plate", "Counterbored plate")
    xy = origin["XY_Plane"]
    top = Placement(v(0, 0, T), Rotation())

    plate = _sketch(body, "PlateSketch", xy)
    hx, hy = L / 2, W / 2
    lines = _closed_polyline(plate, [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)])
    plate.addConstraint([Sketcher.Constraint("Horizontal", lines[0]),
                         Sketcher.Constraint("Horizontal", lines[2]),
                         Sketcher.Constraint("Vertical", lines[1]),
                         Sketcher.Constraint("Vertical", lines[3]),
                         Sketcher.Constraint("Symmetric", lines[0], 1, lines[1], 2, -1, 1),
                         Sketcher.Constraint("DistanceX", lines[0], 1, lines[0], 2, L),
                         Sketcher.Constraint("DistanceY", lines[1], 1, lines[1], 2, W)])
    plate.renameConstraint(plate.ConstraintCount - 2, "Length")
    plate.renameConstraint(plate.ConstraintCount - 1, "Width")
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = plate
    pad.Length = T
    doc.recompute()

    # One counterbored hole at the (-x, -y) grid corner; the pattern makes the other three.
    hole_sketch = _sketch(body, "CounterboreSketch", xy, top)
    hole_sketch.addGeometry(Part.Circle(v(-pitch_x / 2, -pitch_y / 2), v(0, 0, 1), d_hole / 2),
                            False)
    hole_sketch.addConstraint([Sketcher.Constraint("Diameter", 0, d_hole),
                               Sketcher.Constraint("DistanceX", -1, 1, 0, 3, -pitch_x / 2),
                               Sketcher.Constraint("DistanceY", -1, 1, 0, 3, -pitch_y / 2)])
    doc.recompute()
    hole = _counterbored_hole(doc, body, "CounterboredHole", hole_sketch, d_hole, d_cb, cb_depth)
    _pattern_2x2(doc, body, hole, "CounterboredHolePattern", pitch_x, pitch_y)

    bore_sketch = _sketch(body, "BoreSketch", xy, top)
    bore_sketch.addGeometry(Part.Circle(v(0, 0), v(0, 0, 1), d_bore / 2), False)
    bore_sketch.addConstraint([Sketcher.Constraint("Coincident", 0, 3, -1, 1),
                               Sketcher.Constraint("Diameter", 0, d_bore)])
    bore = body.newObject("PartDesign::Pocket", "Bore")
    bore.Profile = bore_sketch
    bore.Type = "ThroughAll"
    doc.recompute()
    body.Tip = bore
    solid, features = _finish_body(doc, body, out_dir)

    info = {
        "file": "counterbored_plate.FCStd",
        "object": "Body",
        "label": "Counterbored plate",
        "thesis": {"figure": None, "section": "10 (dimensioning: hole callouts, patterns)"},
        "description": (
            "A 120 x 80 x 20 plate for the dimensioning tests, a PartDesign Body: PlateSketch "
            "(rectangle symmetric about the origin, constraints 'Length' 120 and 'Width' 80) "
            "padded 20 up from z = 0; CounterboredHole, a PartDesign::Hole dia 9 through all "
            "with a dia 15 x 9 deep counterbore from the top face, at (-45, -25); "
            "CounterboredHolePattern, a MultiTransform of two LinearPatterns (90 along x, 50 "
            "along y, 2 occurrences each) making the 4 holes on a 90 x 50 grid centred on the "
            "plate; Bore, a dia 20 circle at the centre pocketed through all. A draughtsman "
            "states the grid's pitches and the callout 4x dia 9 THRU cbore dia 15 depth 9; "
            "the grid and the bore need no location, being symmetric about the centre lines."
        ),
        "key_dimensions": {"length_x": L, "width_y": W, "thickness_z": T,
                           "hole_pitch_x": pitch_x, "hole_pitch_y": pitch_y,
                           "hole_dia": d_hole, "counterbore_dia": d_cb,
                           "counterbore_depth": cb_depth,
                           "hole_centres": [[s * pitch_x / 2, t * pitch_y / 2]
                                            for s in (-1, 1) for t in (-1, 1)],
                           "bore_dia": d_bore},
        "features": features,
        "expected": {"hole_diameters": {"9.0": 4, "15.0": 4, "20.0": 1}},
        "surfaces": {},
    }
    return solid, info


def stepped_block(out_dir):
    """PartDesign Body: the stepped side profile (XZ plane) padded 60 deep along +y."""
    import Sketcher

    L, D = 100.0, 60.0
    steps = [(40.0, 50.0), (35.0, 30.0), (25.0, 15.0)]   # (length along x, height) per level
    doc, body, origin = _new_body("stepped_block", "Stepped block")
    profile = _sketch(body, "StepProfile", origin["XZ_Plane"])
    # Sketch x is model x, sketch y is model z. Outline: bottom, then down the steps from the
    # right end back to the top of the first level and the left end.
    x1, x2 = steps[0][0], steps[0][0] + steps[1][0]
    h1, h2, h3 = (h for _, h in steps)
    points = [(0, 0), (L, 0), (L, h3), (x2, h3), (x2, h2), (x1, h2), (x1, h1), (0, h1)]
    lines = _closed_polyline(profile, points)
    horizontal = lines[0::2]
    vertical = lines[1::2]
    cons = [Sketcher.Constraint("Horizontal", i) for i in horizontal]
    cons += [Sketcher.Constraint("Vertical", i) for i in vertical]
    cons.append(Sketcher.Constraint("Coincident", lines[0], 1, -1, 1))
    # The step lengths and heights as a draughtsman would take them from the sketch.
    named = [("Length", Sketcher.Constraint("DistanceX", lines[0], 1, lines[0], 2, L)),
             ("Height", Sketcher.Constraint("DistanceY", lines[7], 2, lines[7], 1, h1)),
             ("FirstStepLength", Sketcher.Constraint("DistanceX", lines[6], 2, lines[6], 1, x1)),
             ("MiddleHeight", Sketcher.Constraint("DistanceY", lines[0], 1, lines[5], 1, h2)),
             ("MiddleStepLength", Sketcher.Constraint("DistanceX", lines[4], 2, lines[4], 1,
                                                      steps[1][0])),
             ("LowHeight", Sketcher.Constraint("DistanceY", lines[1], 1, lines[1], 2, h3))]
    profile.addConstraint(cons + [c for _, c in named])
    for offset, (label, _) in enumerate(named):
        profile.renameConstraint(profile.ConstraintCount - len(named) + offset, label)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = profile
    pad.Length = D
    doc.recompute()
    if pad.Shape.BoundBox.YMin < -1e-9:
        # The XZ plane's sketch normal is -y: reverse so the block lies in y = 0..60.
        pad.Reversed = True
        doc.recompute()
    body.Tip = pad
    solid, features = _finish_body(doc, body, out_dir)
    info = {
        "file": "stepped_block.FCStd",
        "object": "Body",
        "label": "Stepped block",
        "thesis": {"figure": None, "section": "10 (dimensioning: chains and datums)"},
        "description": (
            "A block 100 long (x) and 60 deep (y) stepping down in three levels along x: "
            "height 50 over x = 0..40, 30 over x = 40..75 and 15 over x = 75..100. A "
            "PartDesign Body: StepProfile, the closed side outline in the XZ plane with the "
            "named constraints Length 100, Height 50, FirstStepLength 40, MiddleHeight 30, "
            "MiddleStepLength 35 and LowHeight 15, padded 60 along +y. Each step face and "
            "each riser is located once; the last level's length 25 follows from the others."
        ),
        "key_dimensions": {"length_x": L, "depth_y": D, "height_z": h1,
                           "levels": [{"x": [0.0, x1], "height": h1},
                                      {"x": [x1, x2], "height": h2},
                                      {"x": [x2, L], "height": h3}]},
        "features": features,
        "expected": {"plane_faces_by_outward_normal": {"+Z": 3, "-Z": 1, "+X": 3, "-X": 1,
                                                       "+Y": 1, "-Y": 1}},
        "surfaces": {},
    }
    return solid, info


def turned_shaft(out_dir):
    """PartDesign Body: a revolved stepped profile, end chamfers, a keyway and a cross hole."""
    import Sketcher

    sections = [(60.0, 30.0), (40.0, 40.0), (50.0, 25.0)]   # (length along x, diameter)
    chamfer = 1.0
    key_width, key_depth, key_length = 8.0, 4.0, 32.0
    cross_dia, cross_from_end = 6.0, 20.0
    length = sum(s[0] for s in sections)
    doc, body, origin = _new_body("turned_shaft", "Turned shaft")
    xy = origin["XY_Plane"]

    profile = _sketch(body, "ShaftProfile", xy)
    points = [(0.0, 0.0)]
    x = 0.0
    for section_length, dia in sections:
        points += [(x, dia / 2), (x + section_length, dia / 2)]
        x += section_length
    points.append((length, 0.0))
    lines = _closed_polyline(profile, points)
    # The last line runs back along the axis: horizontal from the origin, it lies on it.
    cons = [Sketcher.Constraint("Coincident", lines[0], 1, -1, 1)]
    cons += [Sketcher.Constraint("Horizontal", i) for i in lines[1::2]]
    cons += [Sketcher.Constraint("Vertical", i) for i in lines[0::2]]
    profile.addConstraint(cons)
    for k, (section_length, dia) in enumerate(sections):
        line = lines[1 + 2 * k]
        profile.addConstraint(Sketcher.Constraint("DistanceX", line, 1, line, 2,
                                                  section_length))
        profile.addConstraint(Sketcher.Constraint("DistanceY", -1, 1, line, 1, dia / 2))
        profile.renameConstraint(profile.ConstraintCount - 1, f"Radius{k + 1}")
    revolution = body.newObject("PartDesign::Revolution", "Revolution")
    revolution.Profile = profile
    revolution.ReferenceAxis = (origin["X_Axis"], [""])
    revolution.Angle = 360.0
    doc.recompute()

    def end_circle(feature, at_x, radius):
        for i, edge in enumerate(feature.Shape.Edges):
            curve = edge.Curve
            if (isinstance(curve, Part.Circle) and abs(curve.Center.x - at_x) < 1e-6
                    and abs(curve.Radius - radius) < 1e-6):
                return f"Edge{i + 1}"
        raise RuntimeError(f"no end circle r {radius} at x = {at_x}")

    end_chamfer = body.newObject("PartDesign::Chamfer", "EndChamfers")
    end_chamfer.Base = (revolution, [end_circle(revolution, 0.0, sections[0][1] / 2),
                                     end_circle(revolution, length, sections[-1][1] / 2)])
    end_chamfer.Size = chamfer
    doc.recompute()

    # Keyway: a round-ended slot sketched on the plane touching the top of the dia 30 journal,
    # centred on it (14 from the end and from the shoulder), pocketed 4 deep.
    r_journal = sections[0][1] / 2
    key_start = (sections[0][0] - key_length) / 2
    key_sketch = _sketch(body, "KeywaySketch", xy, Placement(v(0, 0, r_journal), Rotation()))
    half, straight0, straight1 = key_width / 2, key_start + key_width / 2, \
        key_start + key_length - key_width / 2
    key_sketch.addGeometry([
        Part.LineSegment(v(straight0, -half), v(straight1, -half)),
        Part.ArcOfCircle(Part.Circle(v(straight1, 0), v(0, 0, 1), half),
                         -math.pi / 2, math.pi / 2),
        Part.LineSegment(v(straight1, half), v(straight0, half)),
        Part.ArcOfCircle(Part.Circle(v(straight0, 0), v(0, 0, 1), half),
                         math.pi / 2, 3 * math.pi / 2)], False)
    key_sketch.addConstraint([
        Sketcher.Constraint("Tangent", 0, 2, 1, 1), Sketcher.Constraint("Tangent", 1, 2, 2, 1),
        Sketcher.Constraint("Tangent", 2, 2, 3, 1), Sketcher.Constraint("Tangent", 3, 2, 0, 1),
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Equal", 1, 3),
        # Equal end arcs tangent to one horizontal line: both centres on the x axis with one.
        Sketcher.Constraint("PointOnObject", 1, 3, -1),
        Sketcher.Constraint("Radius", 1, half),
        Sketcher.Constraint("DistanceX", 3, 3, 1, 3, key_length - key_width),
        Sketcher.Constraint("DistanceX", -1, 1, 3, 3, straight0)])
    keyway = body.newObject("PartDesign::Pocket", "Keyway")
    keyway.Profile = key_sketch
    keyway.Length = key_depth
    doc.recompute()

    # Cross hole: vertical (z), on the axis, 20 from the dia 25 end, through both sides.
    cross_x = length - cross_from_end
    cross_sketch = _sketch(body, "CrossHoleSketch", xy)
    cross_sketch.addGeometry(Part.Circle(v(cross_x, 0), v(0, 0, 1), cross_dia / 2), False)
    cross_sketch.addConstraint([Sketcher.Constraint("Diameter", 0, cross_dia),
                                Sketcher.Constraint("PointOnObject", 0, 3, -1),
                                Sketcher.Constraint("DistanceX", -1, 1, 0, 3, cross_x)])
    cross_hole = body.newObject("PartDesign::Pocket", "CrossHole")
    cross_hole.Profile = cross_sketch
    cross_hole.Type = "ThroughAll"
    cross_hole.Midplane = True
    doc.recompute()
    body.Tip = cross_hole
    solid, features = _finish_body(doc, body, out_dir)

    shoulders = [sum(s[0] for s in sections[:k + 1]) for k in range(len(sections) - 1)]
    info = {
        "file": "turned_shaft.FCStd",
        "object": "Body",
        "label": "Turned shaft",
        "thesis": {"figure": None, "section": "10 (dimensioning: turned parts, keyways)"},
        "description": (
            "A stepped shaft on the x axis, 150 long: dia 30 x 60 (x = 0..60), dia 40 x 40 "
            "(x = 60..100), dia 25 x 50 (x = 100..150). A PartDesign Body: ShaftProfile, the "
            "half outline in the XY plane (lengths and radii constrained), revolved 360 "
            "degrees about the X axis; EndChamfers 1 x 45 degrees on both end edges; Keyway, a "
            "round-ended slot 8 wide and 32 long sketched on the plane z = 15 touching the top "
            "of the dia 30 journal, centred on it (x = 14..46), pocketed 4 deep; CrossHole, a "
            "dia 6 circle on the axis at x = 130 (20 from the dia 25 end) pocketed through "
            "along z, both ways from the XY plane."
        ),
        "key_dimensions": {"length_x": length,
                           "sections": [{"length": s[0], "diameter": s[1]} for s in sections],
                           "shoulders_x": shoulders, "end_chamfer": chamfer,
                           "chamfer_angle_deg": 45.0, "keyway_width": key_width,
                           "keyway_depth": key_depth, "keyway_length": key_length,
                           "keyway_x": [key_start, key_start + key_length],
                           "cross_hole_dia": cross_dia, "cross_hole_x": cross_x,
                           "cross_hole_axis": "z"},
        "features": features,
        "expected": {"cylinder_diameters": {"25.0": 1, "30.0": 1, "40.0": 1, "6.0": 1,
                                            "8.0": 2}},
        "surfaces": {},
    }
    return solid, info


# --------------------------------------------------------------------------- main
PART_BUILDERS = [fig6_1_block, fig6_2_bracket, fig6_6_hidden_steps, fig6_7_inclined_lug,
                 fig7_3_section_block, fig10_1_pear_plate, ribbed_bracket]
#: Builders that save their own PartDesign document (a feature history, not one Part::Feature).
BODY_BUILDERS = [counterbored_plate, stepped_block, turned_shaft]

FLANGE_INFO = {
    "file": "flange.scad",
    "object": None,
    "label": "OpenSCAD round flange",
    "thesis": {"figure": None, "section": "input path for .scad files"},
    "description": (
        "Hand-written OpenSCAD source (not built by this script): a dia 100 x 12 round flange "
        "with a dia 50 hub 10 mm high on top, a dia 30 bore through both, and six dia 9 bolt "
        "holes on a 75 mm pitch circle made with a for loop and rotate(). Convert with "
        "'openscad -o /abs/out.csg flange.scad' (absolute output path) and import the CSG "
        "with FreeCAD's importCSG."
    ),
    "key_dimensions": {"flange_dia": 100.0, "flange_thickness": 12.0, "hub_dia": 50.0,
                       "hub_height": 10.0, "bore_dia": 30.0, "bolt_holes": 6,
                       "bolt_hole_dia": 9.0, "pitch_circle_dia": 75.0},
}


def build_all(out_dir=HERE):
    out_dir = os.path.abspath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    examples = []
    for builder in PART_BUILDERS:
        solid, info = builder()
        name = info["object"]
        save_single(name, info["label"], solid, out_dir)
        info["volume_mm3"] = r(solid.Volume, 3)
        info["faces"] = len(solid.Faces)
        examples.append(info)
    solid, info = mounting_plate(out_dir)
    info["volume_mm3"] = r(solid.Volume, 3)
    info["faces"] = len(solid.Faces)
    examples.insert(5, info)
    for body_builder in BODY_BUILDERS:
        solid, info = body_builder(out_dir)
        info["volume_mm3"] = r(solid.Volume, 3)
        info["faces"] = len(solid.Faces)
        examples.append(info)
    examples.append(FLANGE_INFO)
    manifest = {
        "description": "Example parts bundled with SuperModel; built by build_examples.py.",
        "units": "mm",
        "conventions": {
            "up": "+z",
            "arrows": ARROWS,
            "arrow_meaning": (
                "arrow D is a viewer on the D side of the part looking back along -D; a plane "
                "face is orientated towards D (thesis: its solid-side normal has a positive "
                "component along the arrow) when its outward normal . D > 0"),
            "surfaces": ("'surfaces' locate numbered thesis surfaces (or named ones) by a point "
                         "on the face, its outward normal (planes) or axis (curved faces)"),
        },
        "examples": examples,
    }
    with open(os.path.join(out_dir, "manifest.json"), "w", encoding="utf-8") as fh:
        json.dump(manifest, fh, indent=2)
        fh.write("\n")
    return manifest


def main(argv):
    out_dir = argv[1] if len(argv) > 1 else HERE
    manifest = build_all(out_dir)
    for ex in manifest["examples"]:
        print(f"{ex['file']:28s} volume {ex.get('volume_mm3', '-')}")


if __name__ == "__main__":
    main(sys.argv)
