"""Algorithm J's scheme for the whole model (thesis 10.4; issue 13): what is dimensioned.

1. The sizes (:mod:`.sizes`): each hole or pattern one note, each radius, diameter and
   chamfer once (equal ones together), an arc no feature explains by its radius.
2. Per principal direction, the locations (:mod:`.locations`): the Levels there joined
   to the datum (:mod:`..decisions.datums`: a hard interface, else the base face, else a
   plane of symmetry) by the sizes already stated, the overall size, and datum
   dimensions for the rest, so every Level is fixed once and none twice.
3. Where the values come from: the draughting history first (the values the designer
   typed are the right dimensions, 10.1.1, Fig. 9.6): an item whose faces and value a
   history record has takes its source from it, and a record's length between two
   planes of one direction is a size of that direction's chain before any feature's.
4. Each item on the view where what it measures is seen true (:mod:`.view_choice`),
   toleranced by the class of its surface (:mod:`.tolerancing`), and all in class order:
   Hard Interfaces first, Signals last (10.1, 10.4.1-10.4.9).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from ..annotation.callouts import DEFAULT_STYLE, CalloutStyle, dimension_callout
from ..decisions.datums import datum_along, principal_directions
from ..decisions.records import DecisionRecord, Dimensioned
from ..decisions.view_selection import arrow_name
from ..drawing.primitives import ViewKind
from ..drawing.views import ViewSpec
from ..features.bores import bores
from ..features.form_features import form_features
from ..features.holes import HoleFeatures, hole_features
from ..features.measures import AngleMeasure, LinearMeasure
from ..geometry import canonical_direction, unit
from ..model.brep import BRepModel
from ..model.function_classes import precedence
from ..model.history_records import HistoryRecord
from .items import DimensionItem, DimensionScheme, Source
from .levels import Level, level_point, levels_along
from .locations import Strut, close_chain
from .polar import PolarOffset, polar_offsets
from .slopes import Slope, sloping_faces, v_pairs
from .shown import ShownPoints
from .sizes import BLEND_KINDS, SizeStatement, arc_statements, form_statements, hole_statements
from .tolerancing import tolerance_for
from .view_choice import view_along, view_square_to, view_square_to_lines

__all__ = ["dimension_scheme"]

_PARALLEL = 1.0 - 1e-6
_VALUE_SLACK = 1e-6


@dataclass
class _Context:
    model: BRepModel
    views: tuple[ViewSpec, ...]
    face_classes: Mapping[str, str]
    history: tuple[HistoryRecord, ...]
    style: CalloutStyle
    shown: Mapping[str, ShownPoints]
    items: list[DimensionItem] = field(default_factory=list)
    undetermined: list[str] = field(default_factory=list)
    omitted: list[str] = field(default_factory=list)
    symmetry: list[tuple] = field(default_factory=list)
    explained: set[str] = field(default_factory=set)
    polar: list[PolarOffset] = field(default_factory=list)
    slopes: list[Slope] = field(default_factory=list)

    def function_class(self, faces) -> str | None:
        classes = [self.face_classes.get(f) for f in faces]
        named = [c for c in classes if c]
        return min(named, key=precedence) if named else None

    def history_source(self, faces, values, diameter: bool = False, length: bool = False
                       ) -> tuple[Source, DecisionRecord] | None:
        """The record that typed one of ``values`` for one of ``faces``, if any; a
        ``diameter`` is also the double of a typed radius; a ``length`` is never a typed
        diameter or radius that happens to be equal."""
        faces = set(faces)
        factors = (1.0, 2.0) if diameter else (1.0,)
        for record in self.history:
            if not faces.intersection(record.faces) or length and any(
                    word in record.source_property.lower() for word in ("diameter", "radius")):
                continue
            for typed in (record.value1, record.value2):
                if typed and any(abs(k * typed - v) <= _VALUE_SLACK
                                 for v in values for k in factors):
                    return (Source("history", f"{record.source_object}.{record.source_property}"),
                            DecisionRecord(Dimensioned.HISTORY_VALUE, {
                                "operation": record.source_object,
                                "property": record.source_property, "value": typed}))
        return None

    def shows(self, spec: ViewSpec, point) -> int:
        """How ``spec``'s lines show a model point: 2 visible, 1 hidden, 0 not at all."""
        shown = self.shown.get(spec.name)
        if shown is None:
            return 0
        return shown.visibility(spec.project(np.asarray([point], dtype=float))[0])

    def add(self, prefix: str, item: DimensionItem) -> None:
        number = sum(1 for i in self.items if i.name.startswith(prefix + ".")) + 1
        self.items.append(replace(item, name=f"{prefix}.{number}"))


def dimension_scheme(model: BRepModel, specs: Sequence[ViewSpec],
                     face_classes: Mapping[str, str] | None = None,
                     history: Sequence[HistoryRecord] = (),
                     style: CalloutStyle = DEFAULT_STYLE,
                     shown: Mapping[str, ShownPoints] | None = None) -> DimensionScheme:
    """The scheme for ``model`` drawn on the views ``specs`` (pictorial ones carry no
    dimensions), from its face classes and draughting history, written in ``style``;
    ``shown`` has each view's points (:func:`.shown.shown_points` of its lines), so
    dimensions end at points a view shows, visible ones first."""
    views = tuple(s for s in specs if s.kind is not ViewKind.PICTORIAL)
    context = _Context(model, views, face_classes or {}, tuple(history), style, shown or {})
    found = hole_features(model)
    forms = form_features(model)
    statements, linear_sizes = form_statements(forms, style)
    statements = hole_statements(found, style) + statements
    explained = {f for s in statements for f in s.faces} | {
        f for feature in forms for f in feature.faces}
    statements += arc_statements(model, explained, style)
    context.explained = explained
    for statement in statements:
        _state_size(context, statement)
    dormant = {f for feature in forms if feature.kind in BLEND_KINDS for f in feature.faces}
    directions = [canonical_direction(unit(d)) for d in principal_directions(model)]
    in_patterns = {f for pattern in found.patterns for f in pattern.faces}
    context.polar = polar_offsets(model, directions, dormant | in_patterns)
    for offset in context.polar:
        _state_polar(context, offset)
    context.slopes = sloping_faces(model, views, directions, explained | dormant)
    _state_slopes(context)
    datum_records, hillyard = [], []
    for direction in directions:
        record, w = _locate_along(context, direction, found, linear_sizes, dormant)
        datum_records.append(record)
        hillyard.append(w)
    items = sorted(context.items, key=lambda i: precedence(i.function_class))
    return DimensionScheme(tuple(items), tuple(datum_records), tuple(context.undetermined),
                           stated_twice(items), tuple(hillyard),
                           symmetry=tuple(context.symmetry), omitted=tuple(context.omitted))


def stated_twice(items) -> tuple[str, ...]:
    """The items that state what another already does: a length between the same two
    positions along the same direction, or a size of the same faces and value."""
    seen: dict[tuple, str] = {}
    twice = []
    for item in items:
        measure = item.measure
        if isinstance(measure, LinearMeasure):
            axis = canonical_direction(unit(measure.axis))
            low, high = sorted(round(float(np.dot(p, axis)), 6) for p in measure.points)
            key = ("linear", tuple(np.round(axis, 6)), low, high)
        else:
            key = (item.kind, tuple(item.references), round(item.callout.value, 6))
        if key in seen:
            twice.append(f"{item.name} repeats {seen[key]}")
        else:
            seen[key] = item.name
    return tuple(twice)


def _state_size(context: _Context, statement: SizeStatement) -> None:
    """One size on the view that shows it true, toleranced by its class."""
    measure = statement.measure
    if isinstance(measure, AngleMeasure):
        view = view_square_to_lines(context.views, measure.lines)
    elif isinstance(measure, LinearMeasure):
        view = _view_square_to_measure(context, measure)
    else:
        view, _ = view_along(context.views, measure.axis, statement.prefer, statement.entry_axis,
                             lambda spec: context.shows(spec, measure.centre))
    if view is None:
        context.undetermined.append(f"{statement.feature} {', '.join(statement.faces)}")
        return
    function_class = context.function_class(statement.faces)
    callout = statement.callout
    tolerance = tolerance_for(callout.kind, callout.value, function_class, statement.internal)
    if tolerance is not None and len(callout.values) == 1:
        callout = dimension_callout(callout.kind, callout.value, context.style,
                                    count=callout.count, tolerance=tolerance)
    found = context.history_source(statement.faces, [v for _, v in callout.values],
                                   callout.kind == "diameter")
    source, reason = found or (Source("feature", statement.feature), _size_reason(statement))
    prefix = "chamfer" if statement.feature == "chamfer" else {
        "diameter": "diameter", "radius": "radius"}.get(callout.kind, "size")
    context.add("hole" if statement.leader and statement.feature.startswith("hole") else prefix,
                DimensionItem("", callout, view.name, statement.faces, measure, source, reason,
                              function_class, leader=statement.leader))


def _view_square_to_measure(context: _Context, measure: LinearMeasure) -> ViewSpec | None:
    """The view a feature's own length (a chamfer's leg) is seen true on: square to it,
    showing both its ends best (visible first), an exterior view first."""
    candidates = [s for s in context.views
                  if abs(float(np.asarray(s.direction, dtype=float) @ np.asarray(measure.axis)))
                  < 1e-6]
    return max(candidates, default=None, key=lambda s: (
        min(context.shows(s, p) for p in measure.points), s.kind is not ViewKind.SECTION,
        -context.views.index(s)))


def _state_slopes(context: _Context) -> None:
    """Each sloping face set out by an angle, a V of two as its included angle."""
    paired = v_pairs(context.slopes)
    in_pairs = {s.face for a, b, _ in paired for s in (a, b)}
    statements = [((a.face, b.face), a.view, angle.value, angle) for a, b, angle in paired]
    statements += [((s.face,), s.view, s.angle_deg, s.measure) for s in context.slopes
                   if s.face not in in_pairs]
    for faces, view, angle, measure in statements:
        reason = DecisionRecord(Dimensioned.SLOPE_ANGLE, {"angle": angle,
                                                          "what": ", ".join(faces)})
        context.add("angle", DimensionItem(
            "", dimension_callout("angle", angle, context.style), view, faces, measure,
            Source("geometry", "sloping_face"), reason, context.function_class(faces)))


def _state_polar(context: _Context, offset: PolarOffset) -> None:
    """A centre set out from another: the distance along the line of centres and its
    angle, on the view along their axes."""
    view, _ = view_along(context.views, offset.axis, ("along",))
    faces = offset.first_faces + offset.second_faces
    if view is None:
        context.undetermined.append(f"polar offset of {', '.join(offset.second_faces)}: "
                                    "no view along its axis")
        return
    function_class = context.function_class(faces)
    reason = DecisionRecord(Dimensioned.POLAR_OFFSET, {
        "distance": offset.distance, "angle": offset.angle_deg,
        "what": ", ".join(offset.second_faces), "datum": ", ".join(offset.first_faces)})
    source = Source("geometry", "polar_offset")
    for prefix, callout, measure in (
            ("polar", dimension_callout("linear", offset.distance, context.style), offset.line),
            ("polar_angle", dimension_callout("angle", offset.angle_deg, context.style),
             offset.angle)):
        context.add(prefix, DimensionItem("", callout, view.name, faces, measure, source,
                                          reason, function_class, ", ".join(offset.first_faces)))


def _size_reason(statement: SizeStatement) -> DecisionRecord:
    callout = statement.callout
    if statement.feature.startswith("hole"):
        return DecisionRecord(Dimensioned.HOLE_NOTE, {"count": callout.count,
                                                      "code": statement.feature})
    if statement.feature == "pitch_circle":
        return DecisionRecord(Dimensioned.PITCH_CIRCLE, {"count": callout.count,
                                                         "diameter": callout.value})
    if statement.feature == "chamfer":
        return DecisionRecord(Dimensioned.CHAMFER, {"count": callout.count,
                                                    "length": callout.values[0][1],
                                                    "angle": callout.values[1][1]})
    if statement.feature in ("turned_diameter", "boss"):
        return DecisionRecord(Dimensioned.TURNED_DIAMETER, {
            "diameter": callout.value, "direction": arrow_name(statement.axis)})
    if callout.kind == "radius":
        code = Dimensioned.ARC_RADIUS if statement.feature == "arc" else Dimensioned.BLEND_RADIUS
        return DecisionRecord(code, {"count": callout.count, "radius": callout.value})
    return DecisionRecord(Dimensioned.FEATURE_SIZE, {"name": callout.kind,
                                                     "feature": statement.feature})


def _locate_along(context: _Context, d: np.ndarray, found: HoleFeatures, linear_sizes,
                  dormant: set[str]) -> tuple:
    """The chain along ``d`` closed from its datum; its struts stated as items."""
    model = context.model
    record = datum_along(model, d, dict(context.face_classes), 1.0, bores(model))
    levels = list(levels_along(model, d, dormant, context.explained))
    name = arrow_name(d)
    if not levels:
        return record, {"direction": name, "levels": 0, "w": None}
    slack = max(model.tolerances.linear, 1e-6) * 10
    datum_position = record.parameters.get("position", levels[0].position)
    datum = min(range(len(levels)), key=lambda k: abs(levels[k].position - datum_position))
    sizes = (_history_struts(context, d) + _feature_struts(d, linear_sizes)
             + _pattern_struts(d, found) + _hole_step_struts(model, d, found, levels, slack))
    sizes += _tangent_struts(model, d, sizes, levels, slack)
    sizes += [Strut(float(np.dot(o.first, d)), float(np.dot(o.first, d)), "implied", None,
                    (float(np.dot(o.second, d)),))
              for o in context.polar if abs(float(np.dot(o.axis, d))) < 1e-6]
    # A slope's far corner follows from its near one; a corner at a blend is no Level.
    at_level = [lv.position for lv in levels]
    sizes += [Strut(start, start, "implied", None, (end,))
              for start, end in ((float(np.dot(s.start, d)), float(np.dot(s.end, d)))
                                 for s in context.slopes
                                 if abs(abs(float(np.dot(s.across, d))) - 1) < 1e-6)
              if all(any(abs(p - q) <= slack for q in at_level) for p in (start, end))]
    owned = {f for hole in found.holes for f in _own_faces(hole)}
    mirror = record.evidence.get("symmetry_plane") if record.symmetric else None
    chain = close_chain(levels, datum, sizes, _overall(model, d, levels),
                        lambda group: _location(group, levels[datum].position, owned), slack,
                        mirror)
    datum_text = f"{name}: {', '.join(record.parameters.get('faces') or ()) or 'symmetry'}"
    home = view_square_to(context.views, d, [tuple(model.face(f).surface.axis)
                                             for lv in levels for f in lv.axial])
    for strut, i, j, reference in chain.kept:
        if strut.what != "implied":
            _state_strut(context, d, (levels[i], levels[j]), strut, reference, datum_text, home)
    context.omitted += [f"{name} {s.what} {abs(s.high - s.low):g}" for s in chain.dropped
                        if s.what != "implied"]
    context.undetermined += [f"{name} level at {levels[k].position:g} "
                             f"({', '.join(levels[k].faces) or 'pattern centre'})"
                             for k in chain.undetermined]
    if chain.mirror_used:
        context.symmetry.append((tuple(map(float, d)), float(mirror)))
    return record, {"direction": name, "levels": len(levels), "datum": datum_text,
                    "scheme": "datum", "symmetric": chain.mirror_used,
                    "w": chain.worst_case}


def _history_struts(context: _Context, d: np.ndarray) -> list[Strut]:
    """A record's length between two planes normal to ``d`` (Pad.Length, Box.Height)."""
    struts = []
    face_ids = {f.id for f in context.model.faces}
    for record in context.history:
        planes = [context.model.face(f) for f in record.faces
                  if f in face_ids and context.model.face(f).kind.name == "PLANE"
                  and abs(float(np.dot(context.model.face(f).normal, d))) > _PARALLEL]
        positions = sorted({round(float(np.dot(p.normal_point, d)), 9) for p in planes})
        for value in (record.value1, record.value2):
            if value and len(positions) >= 2 and abs(positions[-1] - positions[0] - value) \
                    <= _VALUE_SLACK:
                struts.append(Strut(positions[0], positions[-1], "history", record))
    return struts


def _feature_struts(d: np.ndarray, linear_sizes) -> list[Strut]:
    struts = []
    for feature, size in linear_sizes:
        measure = size.measure
        if isinstance(measure, LinearMeasure) and abs(float(np.dot(unit(measure.axis), d))) \
                > _PARALLEL:
            low, high = sorted(float(np.dot(p, d)) for p in measure.points)
            struts.append(Strut(low, high, "feature", (feature, size)))
    return struts


def _pattern_struts(d: np.ndarray, found: HoleFeatures) -> list[Strut]:
    """A grid's pitch along ``d`` (fixing its other members), a pitch circle's members
    fixed by its diameter from its centre, a mirrored pair's spacing."""
    struts = []
    for pattern in found.patterns:
        if abs(float(np.dot(unit(pattern.axis), d))) > 1e-6:
            continue
        positions = sorted({round(float(np.dot(h.entry_point, d)), 6) for h in pattern.holes})
        if pattern.kind == "pitch_circle":
            centre = float(np.dot(pattern.layout.centre, d))
            struts.append(Strut(centre, centre, "implied", None, tuple(positions)))
        elif len(positions) >= 2 and pattern.kind in ("grid", "mirrored_pair"):
            struts.append(Strut(positions[0], positions[1], "pitch", (pattern, len(positions) - 1),
                                tuple(positions[2:])))
    return struts


def _own_faces(hole) -> tuple[str, ...]:
    """A hole's faces with those of its counterbores and countersinks."""
    return hole.faces + sum((t.faces for t in (hole.entry, hole.exit) if t), ())


def _hole_step_struts(model: BRepModel, d: np.ndarray, found: HoleFeatures,
                      levels: list[Level], slack: float) -> list[Strut]:
    """A hole along ``d`` fixes the Levels of its own planes (a counterbore's step, a
    flat bottom) from its entry, where that is a Level: its note states them."""
    positions = [lv.position for lv in levels]
    struts = []
    for hole in found.holes:
        if abs(float(np.dot(unit(hole.axis), d))) < _PARALLEL:
            continue
        entry = float(np.dot(hole.entry_point, d))
        planes = [float(np.dot(model.face(f).normal_point, d)) for f in _own_faces(hole)
                  if model.face(f).kind.name == "PLANE"]
        if planes and any(abs(entry - p) <= slack for p in positions):
            struts.append(Strut(entry, entry, "implied", None, tuple(planes)))
    return struts


def _tangent_struts(model: BRepModel, d: np.ndarray, sizes: list[Strut], levels: list[Level],
                    slack: float) -> list[Strut]:
    """A size ending on no Level but tangent to a cylinder whose axis is one (a keyway's
    depth to the far side of its shaft, d - t1) ends where that cylinder's diameter puts
    it: fixed from the axis, not located again."""
    axes = {f: lv.position for lv in levels for f in lv.axial}
    positions = [lv.position for lv in levels]
    struts = []
    for strut in sizes:
        for end in (strut.low, strut.high):
            if any(abs(end - p) <= slack for p in positions):
                continue
            for face_id, axis_position in axes.items():
                if abs(abs(end - axis_position) - model.face(face_id).surface.radius) <= slack:
                    struts.append(Strut(axis_position, axis_position, "implied", None, (end,)))
                    break
    return struts


def _overall(model: BRepModel, d: np.ndarray, levels: list[Level]) -> Strut | None:
    """The overall size when the part's extent along ``d`` ends at plane Levels."""
    extent = np.concatenate([e.points for e in model.edges]) @ d
    low, high = levels[0], levels[-1]
    slack = max(model.tolerances.linear, 1e-6) * 10
    if low.planes and high.planes and abs(low.position - extent.min()) <= slack \
            and abs(high.position - extent.max()) <= slack and len(levels) > 1:
        return Strut(low.position, high.position, "overall")
    return None


def _location(group: list[Level], datum_position: float, owned: set[str]) -> Strut:
    """The datum dimension to a piece of the chain: to a centre when it has one (a
    hole's axis is located, its walls follow from its size), else to a surface of the
    part rather than a hole's own step (a flange's face, not the counterbore's floor its
    note already fixes), the nearest the datum."""
    centres = [lv for lv in group if lv.axial]
    surfaces = [lv for lv in group if any(f not in owned for f in lv.planes)]
    target = min(centres or surfaces or group, key=lambda lv: abs(lv.position - datum_position))
    return Strut(datum_position, target.position, "location", target)


def _state_strut(context: _Context, d: np.ndarray, ends: tuple[Level, Level], strut: Strut,
                 reference: bool, datum_text: str, home: ViewSpec | None) -> None:
    """A kept strut as a linear dimension, on the view that best shows its ends, or the
    direction's home view (where most of its centres are seen) when its ends are planes,
    so one direction's dimensions stay together."""
    model = context.model
    first, second = ends
    faces = first.faces + second.faces
    end_axes = [tuple(model.face(f).surface.axis) for f in first.axial + second.axial]
    preferred = view_square_to(context.views, d, end_axes) if end_axes else home
    name = arrow_name(d)
    if preferred is None:
        context.undetermined.append(f"{name} {strut.what} {abs(strut.high - strut.low):g}: "
                                    "no view shows it true length")
        return
    view, points = _best_shown(context, d, ends, preferred)
    measure = LinearMeasure(tuple(map(float, d)), points)
    value = abs(second.position - first.position)
    function_class = context.function_class(faces)
    count = strut.payload[1] if strut.what == "pitch" and strut.payload[1] > 1 else 1
    tolerance = None if reference else tolerance_for("linear", value, function_class)
    callout = dimension_callout("linear", value, context.style, count=count,
                                tolerance=tolerance, reference=reference)
    source, reason = _strut_source(context, strut, faces, value, name, datum_text, reference)
    located = strut.what == "location"
    context.add(f"{name}.{strut.what}", DimensionItem(
        "", callout, view.name, faces, measure, source, reason, function_class,
        datum_text if located else None, name))


def _best_shown(context: _Context, d: np.ndarray, ends: tuple[Level, Level],
                preferred: ViewSpec) -> tuple[ViewSpec, tuple]:
    """The view square to ``d`` whose points show both ends best (visible before
    hidden, 9.3: not to hidden lines where another view shows the feature; an exterior
    view before a section, whose cut moves the vertices), ``preferred`` on a tie, with
    the two points."""
    best = None
    for index, spec in enumerate(context.views):
        if abs(float(np.asarray(spec.direction, dtype=float) @ d)) > 1e-6:
            continue
        shown = context.shown.get(spec.name)
        found = [level_point(context.model, level, spec, d, shown) for level in ends]
        score = (min(f[1] for f in found), spec.kind is not ViewKind.SECTION,
                 spec.name == preferred.name, -index)
        if best is None or score > best[0]:
            best = (score, spec, (found[0][0], found[1][0]))
    return best[1], best[2]


def _strut_source(context: _Context, strut: Strut, faces, value: float, name: str,
                  datum_text: str, reference: bool) -> tuple[Source, DecisionRecord]:
    history = context.history_source(faces, [value], length=True)
    if strut.what == "history":
        record = strut.payload
        return (Source("history", f"{record.source_object}.{record.source_property}"),
                DecisionRecord(Dimensioned.HISTORY_VALUE, {
                    "operation": record.source_object, "property": record.source_property,
                    "value": value}))
    if history:
        return history
    if strut.what == "overall":
        code = Dimensioned.REFERENCE_CLOSES_CHAIN if reference else Dimensioned.OVERALL_SIZE
        return Source("geometry", "overall_size"), DecisionRecord(code, {"direction": name})
    if strut.what == "feature":
        feature, size = strut.payload
        return (Source("feature", feature.kind),
                DecisionRecord(Dimensioned.FEATURE_SIZE, {"name": size.name,
                                                          "feature": feature.kind}))
    if strut.what == "symmetric":
        return (Source("geometry", "symmetric_pair"),
                DecisionRecord(Dimensioned.SYMMETRIC_PAIR, {"direction": name}))
    if strut.what == "pitch":
        pattern, pitches = strut.payload
        return (Source("feature", f"pattern.{pattern.kind}"),
                DecisionRecord(Dimensioned.PATTERN_PITCH, {
                    "count": pattern.count, "pitch": value, "direction": name}))
    target = strut.payload
    what = f"the axis of {', '.join(target.axial)}" if target.axial else \
        ", ".join(target.planes) if target.planes else \
        f"the corner of the sloping {', '.join(target.sloping)}" if target.sloping else \
        f"the point at {target.position:g}"
    return (Source("geometry", "location"),
            DecisionRecord(Dimensioned.LOCATION, {"what": what, "direction": name,
                                                  "datum": datum_text}))


