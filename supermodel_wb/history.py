"""The draughting history of a FreeCAD part, mapped onto its final solid (thesis 10.1).

Hypothesis 10.1.1: the parameters the designer typed are the right dimensions, and some
routines imply more (a rotation a pitch circle, a translation a pitch line, the parallel
and perpendicular routines parallelism and squareness). :func:`extract` reads them from
the feature tree as records in the canonical form of Table 10.2
(:class:`~algorithms.model.history_records.HistoryRecord`), each with the faces and edges of the
final solid it governs, found geometrically: a face of the final solid is governed when it
lies on, and overlaps, a governed face of the solid a feature added or removed, of a
primitive, or of a pattern's copy of either. The edges governed bound the governed faces
(for a radius only its circles; for a sketched point the edges its curves' faces share).

What each source governs:
- Box Length/Width/Height the faces square to its x/y/z axis; Cylinder and Cone radii the
  turned face, Height the end faces, Angle the cut faces; Sphere and Torus radii their
  face; a Placement (one record per moved axis and one for a rotation) all its faces.
  OpenSCAD's importer makes these primitives and booleans, so a .scad is read the same.
- Cut the faces its tools left; Fuse and Common the faces of all their operands; operands
  turned about one axis imply concentricity.
- Pad and Pocket Length/Length2 the end faces at that distance from the sketch; Hole
  Diameter the bore, Depth and DrillPointAngle the bottom, the hole cut its widening;
  Revolution and Groove Angle their end faces (none for a full turn); Fillet and Chamfer
  the faces they made. Patterns and Mirrored govern their copies, and a patterned
  feature's own records (and its sketch's) govern the copies too. A MultiTransform's Scaled
  step is recorded (it implies concentricity) but its copies are not mapped.
- Sketch constraints: the faces swept from the elements
  :func:`~algorithms.model.history_records.sketch_reach` names.
A plain shape (STEP, BREP) has no history: :func:`extract` returns [] and
:func:`history_note` says so.
"""
from __future__ import annotations

from dataclasses import dataclass
from math import degrees

import FreeCAD
import numpy as np
import Part

from algorithms.model.brep import Face
from algorithms.model.history_records import (
    IMPLIED,
    NO_GEOMETRY,
    PRIMITIVE_DIMENSIONS,
    HistoryRecord,
    SketchCurve,
    coaxial_faces,
    compose_transformations,
    constraint_value,
    end_faces,
    hole_faces,
    linear_pattern_matrices,
    mirror_matrices,
    planes_in,
    planes_through,
    polar_pattern_matrices,
    primitive_faces,
    share_an_axis,
    sketch_element_name,
    sketch_reach,
    surfaces_coincide,
)

from .adapter import model_from_solid
from .errors import SuperModelError

__all__ = ["extract", "history_note", "has_history", "HistoryRecord", "NO_HISTORY_NOTE"]

NO_HISTORY_NOTE = "imported shape: no draughting history"
#: How far apart (mm) two surfaces or points may lie and still be one.
TOLERANCE = 1e-4

_BOOLEANS = {"Cut": "Cut", "Fuse": "Fuse", "MultiFuse": "Fuse", "Common": "Common",
             "MultiCommon": "Common"}
_PROFILE_BASED = ("Pad", "Pocket", "Hole", "Revolution", "Groove")
_TRANSFORMED = ("LinearPattern", "PolarPattern", "Mirrored", "MultiTransform")
_PARTDESIGN = _PROFILE_BASED + ("Fillet", "Chamfer") + _TRANSFORMED
_SKETCH_CONSTRAINTS = ("Distance", "DistanceX", "DistanceY", "Radius", "Diameter", "Angle",
                       "Symmetric", "Equal", "Parallel", "Perpendicular", "Tangent",
                       "Coincident")
_SKETCH_AXES = {"H_Axis": (1, 0, 0), "V_Axis": (0, 1, 0), "N_Axis": (0, 0, 1)}
_MIRROR_NORMALS = {"H_Axis": (0, 1, 0), "V_Axis": (1, 0, 0), "": (0, 0, 1)}
_PATTERN_VALUES = {"PolarPattern": ("Angle", "Occurrences", "Axis"),
                   "LinearPattern": ("Length", "Occurrences", "Direction"),
                   "Mirrored": ("", "", "MirrorPlane"), "Scaled": ("Factor", "Occurrences", ""),
                   "MultiTransform": ("", "", "")}


def _kind(obj) -> str:
    return obj.TypeId.split("::")[-1]


def _part_kind(obj) -> str:
    """The kind of a Part workbench object (``Box``, ``Cut``); "" for any other."""
    return _kind(obj) if obj.TypeId.startswith("Part::") else ""


def _is_partdesign(obj) -> bool:
    return obj.TypeId.startswith("PartDesign::")


def _is_body(obj) -> bool:
    return obj.TypeId == "PartDesign::Body"


def _vector(point) -> tuple[float, float, float]:
    return (float(point.x), float(point.y), float(point.z))


def _turned(placement, direction) -> tuple[float, float, float]:
    return _vector(placement.Rotation.multVec(FreeCAD.Vector(*direction)))


@dataclass(frozen=True)
class _Piece:
    """One face of a shape with its neutral description (surface, a point inside it)."""

    face: Part.Face
    info: Face

    def holds(self, point) -> bool:
        return self.face.isInside(FreeCAD.Vector(*point), TOLERANCE, True)


def _pieces(shape: Part.Shape) -> list[_Piece]:
    return [_Piece(face, info) for solid in shape.Solids
            for face, info in zip(solid.Faces, model_from_solid(solid).faces)]


def _same_patch(a: _Piece, b: _Piece) -> bool:
    """Both faces lie on one surface and overlap (a point inside either lies in the other)."""
    return surfaces_coincide(a.info.surface, b.info.surface, TOLERANCE) \
        and (b.holds(a.info.normal_point) or a.holds(b.info.normal_point))


class _Target:
    """The final solid: its faces and edges under the names ``obj.Shape`` gives them."""

    def __init__(self, obj):
        shape = obj.Shape
        if shape.isNull() or not shape.Solids:
            raise SuperModelError(f"{obj.Label}: the draughting history needs a solid and this "
                                  "object has none; recompute it or choose a solid")
        self.shape = shape
        face_numbers = {f.hashCode(): i + 1 for i, f in enumerate(shape.Faces)}
        self._edge_numbers = {e.hashCode(): i + 1 for i, e in enumerate(shape.Edges)}
        self.pieces = {face_numbers[p.face.hashCode()]: p for p in _pieces(shape)}

    def faces_on(self, tool_pieces: list[_Piece]) -> tuple[str, ...]:
        return tuple(f"Face{n}" for n, piece in sorted(self.pieces.items())
                     if any(_same_patch(piece, tool) for tool in tool_pieces))

    def edges_of(self, faces: tuple[str, ...], radius: float | None) -> tuple[str, ...]:
        """The edges bounding ``faces`` (seams left out); with ``radius``, only its circles."""
        numbers = set()
        for name in faces:
            face = self.pieces[int(name[4:])].face
            numbers.update(self._edge_numbers[e.hashCode()] for e in face.Edges
                           if not e.isSeam(face) and (radius is None or _is_circle_of(e, radius)))
        return tuple(f"Edge{n}" for n in sorted(numbers))

    def shared_edges(self, faces: tuple[str, ...]) -> tuple[str, ...]:
        """The edges where two of ``faces`` meet."""
        counts: dict[int, int] = {}
        for name in faces:
            for number in {self._edge_numbers[e.hashCode()]
                           for e in self.pieces[int(name[4:])].face.Edges}:
                counts[number] = counts.get(number, 0) + 1
        return tuple(f"Edge{n}" for n in sorted(counts) if counts[n] > 1)


def _is_circle_of(edge: Part.Edge, radius: float) -> bool:
    return isinstance(edge.Curve, Part.Circle) and abs(edge.Curve.Radius - radius) <= TOLERANCE


class _Tool:
    """The solid a feature added or removed (or a primitive), placed in the final solid
    once per copy: ``placements`` (matrices) holds the original's placement first."""

    def __init__(self, shape: Part.Shape, placements: list[FreeCAD.Matrix]):
        self.shape = shape
        self.placements = placements
        self._placed: dict[tuple, tuple[Part.Shape, list[_Piece]]] = {}
        self.original = self._place(placements[0])[1]
        self.faces = [piece.info for piece in self.original]

    def _place(self, matrix: FreeCAD.Matrix) -> tuple[Part.Shape, list[_Piece]]:
        key = tuple(round(a, 9) for a in matrix.A)
        if key not in self._placed:
            shape = self.shape.copy()
            shape.transformShape(matrix)
            self._placed[key] = (shape, _pieces(shape))
        return self._placed[key]

    def pieces(self, indices, placements=None) -> list[_Piece]:
        """The original's faces ``indices`` in every copy (or in ``placements``)."""
        chosen = self.placements if placements is None else placements
        return [self._place(m)[1][i] for m in chosen for i in indices]

    def every_piece(self, placements=None) -> list[_Piece]:
        return self.pieces(range(len(self.original)), placements)


def _record(target: _Target, operation: str, source, prop: str, faces=(), value1=0.0,
            value2=0.0, option="", reference="", radius=None, edges=None, implied=()):
    edges = target.edges_of(faces, radius) if edges is None else edges
    return HistoryRecord(operation, option, reference, _clean(value1), _clean(value2),
                         source.Name, prop, tuple(faces), tuple(edges), tuple(implied))


def _clean(value) -> float:
    """A typed value without the float noise of placements and solvers (1e-9)."""
    return round(float(value), 9) + 0.0


# What makes an object ----------------------------------------------------------------

def _operands(obj) -> list:
    if _part_kind(obj) in ("Cut", "Fuse", "Common"):
        return [o for o in (obj.Base, obj.Tool) if o is not None]
    if _part_kind(obj) in ("MultiFuse", "MultiCommon"):
        return list(obj.Shapes)
    return []


def _feature_chain(tip) -> list:
    """The PartDesign features from the first to ``tip``, following BaseFeature."""
    chain = []
    while tip is not None and _is_partdesign(tip):
        chain.append(tip)
        tip = getattr(tip, "BaseFeature", None)
    return chain[::-1]


def _sources(obj) -> list:
    """Every object whose parameters make ``obj``."""
    if _is_body(obj):
        return [obj] + _feature_chain(obj.Tip)
    if _is_partdesign(obj):
        return _feature_chain(obj)
    return [obj] + [s for operand in _operands(obj) for s in _sources(operand)]


def has_history(obj) -> bool:
    """Whether ``obj`` was built from parameters this module reads (a plain shape was not)."""
    if _is_partdesign(obj):
        return _is_body(obj) or _kind(obj) in _PARTDESIGN
    return _part_kind(obj) in PRIMITIVE_DIMENSIONS or _part_kind(obj) in _BOOLEANS


def history_note(obj) -> str:
    """One line for the user: whose history was read and what was not, or that there is
    none (an imported shape)."""
    if not has_history(obj):
        return NO_HISTORY_NOTE if obj.TypeId == "Part::Feature" \
            else f"{obj.Label} ({obj.TypeId}): its draughting history is not read"
    unread = sorted({f"{s.Label} ({s.TypeId})" for s in _sources(obj) if not has_history(s)})
    return f"draughting history of {obj.Label}" + (
        f"; not read: {', '.join(unread)}" if unread else "")


def extract(obj) -> list[HistoryRecord]:
    """The draughting history of ``obj`` (thesis 10.1, Table 10.2), each record mapped to
    the faces and edges of ``obj.Shape`` it governs; [] for a shape without history."""
    if not has_history(obj):
        return []
    target = _Target(obj)
    records: list[HistoryRecord] = []
    for source in _sources(obj):
        if _is_body(source):
            records += _partdesign_records(target, source.Tip, source.Placement.toMatrix())
        elif source is obj and _is_partdesign(obj):
            records += _partdesign_records(target, obj, FreeCAD.Matrix())
        elif _part_kind(source) in PRIMITIVE_DIMENSIONS:
            records += _primitive_records(target, source)
        elif _part_kind(source) in _BOOLEANS:
            records.append(_boolean_record(target, source))
    return records


# Part primitives and booleans ------------------------------------------------------------

def _primitive_records(target: _Target, primitive) -> list[HistoryRecord]:
    tool = _Tool(primitive.Shape, [FreeCAD.Matrix()])
    placement = primitive.Placement
    axes = {"x": _turned(placement, (1, 0, 0)), "y": _turned(placement, (0, 1, 0)),
            "z": _turned(placement, (0, 0, 1))}
    records = []
    for prop, governs in PRIMITIVE_DIMENSIONS[_kind(primitive)].items():
        value = float(getattr(primitive, prop))
        if prop == "Angle" and value >= 360:
            continue
        chosen = primitive_faces(tool.faces, governs, _vector(placement.Base), axes, TOLERANCE)
        records.append(_record(target, _kind(primitive), primitive, prop,
                               target.faces_on(tool.pieces(chosen)), value, option=prop,
                               radius=value if prop.startswith("Radius") else None))
    faces = target.faces_on(tool.every_piece())
    records += [_record(target, "Placement", primitive, f"Placement.Base.{axis}", faces,
                        getattr(placement.Base, axis), option=axis)
                for axis in "xyz" if abs(getattr(placement.Base, axis)) > TOLERANCE]
    if abs(placement.Rotation.Angle) > 1e-12:
        axis = ", ".join(f"{c:.6g}" for c in placement.Rotation.Axis)
        records.append(_record(target, "Placement", primitive, "Placement.Rotation", faces,
                               degrees(placement.Rotation.Angle), option="rotation",
                               reference=f"axis ({axis})"))
    return records


def _boolean_record(target: _Target, boolean) -> HistoryRecord:
    """A Cut governs the faces its tools left in the solid, a Fuse or Common the faces of
    all its operands; operands turned about one axis imply concentricity."""
    operands = _operands(boolean)
    pieces = [_pieces(o.Shape) for o in operands]
    coaxial = any(share_an_axis([p.info.surface for p in a], [p.info.surface for p in b],
                                TOLERANCE) for i, a in enumerate(pieces) for b in pieces[i + 1:])
    kind = _BOOLEANS[_part_kind(boolean)]
    governing = pieces[1:] if kind == "Cut" else pieces
    return _record(target, kind, boolean, "Tool" if hasattr(boolean, "Tool") else "Shapes",
                   target.faces_on([p for operand in governing for p in operand]),
                   reference=", ".join(o.Name for o in operands),
                   implied=("concentric",) if coaxial else ())


# PartDesign ------------------------------------------------------------------------------

def _partdesign_records(target: _Target, tip, frame: FreeCAD.Matrix) -> list[HistoryRecord]:
    """The records of the features up to ``tip``; ``frame`` places the body in the solid."""
    chain = _feature_chain(tip)
    copies: dict[str, list[FreeCAD.Matrix]] = {}
    for feature in chain:
        if _kind(feature) in _TRANSFORMED:
            placed = [frame.multiply(FreeCAD.Matrix(*m.flatten()))
                      for m in _transformations(feature)[1:]]
            for original in feature.Originals:
                copies.setdefault(original.Name, [frame]).extend(placed)
    records = []
    for feature in chain:
        kind = _kind(feature)
        if kind in _PROFILE_BASED:
            tool = _Tool(_added_shape(feature), copies.get(feature.Name, [frame]))
            sketch = feature.Profile[0]
            plane = FreeCAD.Placement(frame).multiply(sketch.Placement)
            records += _FEATURE_READERS[kind](target, feature, tool, plane, frame)
            if sketch.isDerivedFrom("Sketcher::SketchObject"):
                records += _sketch_records(target, sketch, tool, plane)
        elif kind in ("Fillet", "Chamfer"):
            records.append(_dressup_record(target, feature, frame))
        elif kind in _TRANSFORMED:
            records += _pattern_records(target, feature, frame)
    return records


def _added_shape(feature) -> Part.Shape:
    """What a feature added or removed, in body coordinates (FreeCAD keeps it in the
    feature's own placement, which a body inherits from its first sketch)."""
    shape = feature.AddSubShape.copy()
    shape.Placement = feature.Placement.multiply(shape.Placement)
    return shape


def _extrusion_records(target, feature, tool, plane, frame) -> list[HistoryRecord]:
    """Pad and Pocket: each length governs the end faces lying that far from the sketch."""
    origin, normal = _vector(plane.Base), _turned(plane, (0, 0, 1))
    option = feature.Type + ", Midplane" * bool(feature.Midplane) \
        + ", Reversed" * bool(feature.Reversed)
    wanted = {"Length": float(feature.Length) / (2 if feature.Midplane else 1)}
    if feature.Type == "TwoLengths":
        wanted["Length2"] = float(feature.Length2)
    elif feature.Type != "Length":
        wanted = {"Type": None}
    return [_record(target, _kind(feature), feature, prop, target.faces_on(tool.pieces(
        end_faces(tool.faces, origin, normal, distance, TOLERANCE))),
        0.0 if distance is None else getattr(feature, prop), option=option,
        reference=feature.Profile[0].Name)
        for prop, distance in wanted.items()]


def _hole_records(target, hole, tool, plane, frame) -> list[HistoryRecord]:
    """Hole: the diameter governs the bore, the depth its bottom, the cut its widening."""
    origin, normal = _vector(plane.Base), _turned(plane, (0, 0, 1))
    depths = [_depth_span(piece.face, origin, normal) for piece in tool.original]
    parts = hole_faces(tool.faces, depths, float(hole.Diameter) / 2, TOLERANCE)
    sketch = hole.Profile[0].Name
    bottom = target.faces_on(tool.pieces(parts.bottom))
    records = [
        _record(target, "Hole", hole, "Diameter", target.faces_on(tool.pieces(parts.bore)),
                hole.Diameter, option=hole.ThreadSize if hole.Threaded else "",
                reference=sketch, radius=float(hole.Diameter) / 2),
        _record(target, "Hole", hole, "Depth", bottom,
                hole.Depth if hole.DepthType == "Dimension" else 0.0, option=hole.DepthType,
                reference=sketch)]
    if hole.DrillPoint == "Angled" and hole.DepthType == "Dimension":
        records.append(_record(target, "Hole", hole, "DrillPointAngle", bottom,
                               hole.DrillPointAngle, option="Angled", reference=sketch))
    if hole.HoleCutType not in ("None", ""):
        countersunk = "sink" in hole.HoleCutType.lower()
        records.append(_record(
            target, "Hole", hole, "HoleCutDiameter", target.faces_on(tool.pieces(parts.cut)),
            hole.HoleCutDiameter,
            hole.HoleCutCountersinkAngle if countersunk else hole.HoleCutDepth,
            option=hole.HoleCutType, reference=sketch, implied=("concentric",)))
    return records


def _depth_span(face: Part.Face, origin, normal) -> tuple[float, float]:
    """How far below the sketch plane a face starts and ends (its vertices' depths)."""
    depths = [abs(float(np.dot(np.subtract(_vector(v.Point), origin), normal)))
              for v in face.Vertexes] or [0.0]
    return min(depths), max(depths)


def _revolution_records(target, feature, tool, plane, frame) -> list[HistoryRecord]:
    """Revolution and Groove: the angle governs the end faces (none for a full turn)."""
    point, tip = (frame.multVec(v) for v in _line_of(feature.ReferenceAxis))
    ends = planes_through(tool.faces, _vector(point), _vector(tip - point), TOLERANCE)
    return [_record(target, _kind(feature), feature, "Angle", target.faces_on(tool.pieces(ends)),
                    feature.Angle, option="Midplane" if feature.Midplane else "",
                    reference=_link_name(feature.ReferenceAxis), implied=IMPLIED[_kind(feature)])]


_FEATURE_READERS = {"Pad": _extrusion_records, "Pocket": _extrusion_records,
                    "Hole": _hole_records, "Revolution": _revolution_records,
                    "Groove": _revolution_records}


def _dressup_record(target, feature, frame) -> HistoryRecord:
    """Fillet and Chamfer govern the faces they made (those on none of the base's faces)."""
    base = _Tool(feature.BaseFeature.Shape, [frame]).original
    tool = _Tool(feature.Shape, [frame])
    made = [i for i, piece in enumerate(tool.original)
            if not any(_same_patch(piece, b) for b in base)]
    faces = target.faces_on(tool.pieces(made))
    edges = f"{feature.Base[0].Name}: {', '.join(feature.Base[1])}"
    if _kind(feature) == "Fillet":
        return _record(target, "Fillet", feature, "Radius", faces, feature.Radius,
                       reference=edges)
    second = {"Two distances": "Size2", "Distance and Angle": "Angle"}.get(feature.ChamferType)
    return _record(target, "Chamfer", feature, "Size" + (f",{second}" if second else ""), faces,
                   feature.Size, getattr(feature, second) if second else 0.0,
                   option=feature.ChamferType, reference=edges)


def _link_name(link) -> str:
    obj, subs = link
    return f"{obj.Name}.{subs[0]}" if subs and subs[0] else obj.Name


def _line_of(link) -> tuple[FreeCAD.Vector, FreeCAD.Vector]:
    """A point and the point a unit further along (body coordinates) of an axis, an edge,
    or the normal line of a plane."""
    obj, subs = link
    sub = subs[0] if subs else ""
    base, rotation = obj.Placement.Base, obj.Placement.Rotation
    if obj.isDerivedFrom("Part::Part2DObject") and sub in _SKETCH_AXES:
        return base, base + rotation.multVec(FreeCAD.Vector(*_SKETCH_AXES[sub]))
    if obj.isDerivedFrom("App::Line"):
        return base, base + rotation.multVec(FreeCAD.Vector(1, 0, 0))
    if obj.isDerivedFrom("PartDesign::Line") or obj.isDerivedFrom("App::Plane") \
            or obj.isDerivedFrom("PartDesign::Plane"):
        return base, base + rotation.multVec(FreeCAD.Vector(0, 0, 1))
    element = obj.Shape.getElement(sub) if sub else None
    if isinstance(element, Part.Edge) and isinstance(element.Curve, Part.Line):
        return element.Vertexes[0].Point, element.Vertexes[0].Point + element.Curve.Direction
    if isinstance(element, Part.Face) and isinstance(element.Surface, Part.Plane):
        return element.CenterOfMass, element.CenterOfMass + element.Surface.Axis
    raise SuperModelError(f"cannot read the reference {_link_name(link)}: give an origin axis "
                          "or plane, a sketch axis, a straight edge or a flat face")


def _point_and_direction(link) -> tuple:
    point, tip = _line_of(link)
    return _vector(point), _vector(tip - point)


def _mirror_plane(link) -> tuple:
    obj, subs = link
    sub = subs[0] if subs else ""
    if obj.isDerivedFrom("Part::Part2DObject") and sub in _MIRROR_NORMALS:
        return _vector(obj.Placement.Base), _turned(obj.Placement, _MIRROR_NORMALS[sub])
    return _point_and_direction(link)


def _transformations(feature) -> list[np.ndarray]:
    """The placements (body coordinates) of a Transformed feature's copies, original first."""
    kind = _kind(feature)
    if kind == "PolarPattern":
        return polar_pattern_matrices(*_point_and_direction(feature.Axis), float(feature.Angle),
                                      feature.Occurrences, feature.Reversed)
    if kind == "LinearPattern":
        return linear_pattern_matrices(_point_and_direction(feature.Direction)[1],
                                       float(feature.Length), feature.Occurrences,
                                       feature.Reversed)
    if kind == "Mirrored":
        return mirror_matrices(*_mirror_plane(feature.MirrorPlane))
    if kind == "MultiTransform":
        return compose_transformations([_transformations(t) for t in feature.Transformations])
    return [np.eye(4)]  # Scaled: where FreeCAD puts the scaled copies is not modelled


def _pattern_records(target, feature, frame) -> list[HistoryRecord]:
    """A pattern governs its copies' faces; each step of a MultiTransform its own copies."""
    steps = list(feature.Transformations) if _kind(feature) == "MultiTransform" else []
    tools = [_Tool(_added_shape(o), [frame]) for o in feature.Originals
             if hasattr(o, "AddSubShape")]
    records = []
    for step in [feature] + steps:
        copies = [frame.multiply(FreeCAD.Matrix(*m.flatten())) for m in _transformations(step)[1:]]
        faces = target.faces_on([p for tool in tools for p in tool.every_piece(copies)])
        first, second, reference = _PATTERN_VALUES[_kind(step)]
        implied = IMPLIED.get(_kind(step), ()) if step is not feature or not steps \
            else tuple(dict.fromkeys(i for s in steps for i in IMPLIED.get(_kind(s), ())))
        records.append(_record(
            target, _kind(step), step, ",".join(p for p in (first, second) if p) or "Originals",
            faces, getattr(step, first) if first else 0.0,
            getattr(step, second) if second else 0.0,
            option="Reversed" if getattr(step, "Reversed", False) else "",
            reference=_link_name(getattr(step, reference)) if reference
            else ", ".join(o.Name for o in feature.Originals), implied=implied))
    return records


# Sketches --------------------------------------------------------------------------------

def _sketch_curves(sketch) -> list[SketchCurve]:
    curves = []
    for index, geometry in enumerate(sketch.Geometry):
        kind = {"LineSegment": "line", "Circle": "circle",
                "ArcOfCircle": "arc"}.get(type(geometry).__name__, "other")
        centre = sketch.getPoint(index, 3) if kind in ("circle", "arc") else None
        start, end = (centre, centre) if kind == "circle" else \
            (sketch.getPoint(index, 1), sketch.getPoint(index, 2))
        curves.append(SketchCurve(kind, (start.x, start.y), (end.x, end.y),
                                  (centre.x, centre.y) if centre is not None else None))
    return curves


def _sketch_records(target, sketch, tool, plane) -> list[HistoryRecord]:
    """Records of a profile's constraints, mapped through the solid its feature made."""
    curves = _sketch_curves(sketch)
    origin, normal = _vector(plane.Base), _turned(plane, (0, 0, 1))
    in_plane = planes_in(tool.faces, origin, normal, TOLERANCE)
    records = []
    for index, constraint in enumerate(sketch.Constraints):
        if constraint.Type not in _SKETCH_CONSTRAINTS:
            continue
        references = [(constraint.First, constraint.FirstPos),
                      (constraint.Second, constraint.SecondPos),
                      (constraint.Third, constraint.ThirdPos)]
        reach = sketch_reach(constraint.Type, references, curves)
        middles = [_vector(plane.multVec(_middle(sketch.Geometry[i]))) for i in reach.curves]
        chosen = {i for i, piece in enumerate(tool.original) if i not in in_plane
                  and any(piece.holds(m) for m in middles)}
        for centre in reach.centres:
            point = _vector(plane.multVec(FreeCAD.Vector(*centre, 0)))
            chosen.update(coaxial_faces(tool.faces, point, normal, TOLERANCE))
        faces = target.faces_on(tool.pieces(sorted(chosen)))
        edges = target.shared_edges(faces) if reach.corner else None
        faces = () if reach.corner else faces
        value, kind = constraint.Value, constraint.Type
        records.append(_record(
            target, kind, sketch,
            f"Constraints.{constraint.Name}" if constraint.Name else f"Constraints[{index}]",
            faces, constraint_value(kind, value),
            reference=", ".join(sketch_element_name(g, p) for g, p in references
                                if g != NO_GEOMETRY),
            radius={"Radius": value, "Diameter": value / 2}.get(kind), edges=edges,
            implied=reach.implied))
    return records


def _middle(geometry) -> FreeCAD.Vector:
    return geometry.value((geometry.FirstParameter + geometry.LastParameter) / 2)

