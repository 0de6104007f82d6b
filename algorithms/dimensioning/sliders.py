"""Linear dimensions as the sliders of thesis 10.3-10.4.5.

A slider is a dimension line as long as what it measures (10.3.1), free to slide along
the parallel projection lines from its two attractors (10.3.2): the feature points it
dimensions, nodes or centres the view shows. Where it settles is a level along the
normal of one side of the view:

- It comes in from that side (10.4.5.1: the side of the two with fewer parallel sliders
  when its pull is the same; otherwise the one nearer its attractors, the usual one,
  below or right, by a little) and stops a fixed distance (ISO 129-1: 10 mm) from the
  view's Edges in its strip (10.3.4), or one line spacing (7 mm, twice the text and more)
  outside a parallel slider whose projection lines it would cross (10.4.5.2). A slider
  whose projection lines it would not cross it passes, changing places (10.3.5,
  10.4.5.3, Fig. 10.6): so a smaller dimension ends nearer the view than a larger one.
- Inside the view (strategies S1-S5 and S8 of Fig. 10.4), nearer its attractors, when
  that position crosses nothing, keeps its text clear and saves enough projection line
  to be worth the space (weights.INTERNAL_EVIDENCE_MM); outside (S6, S7) otherwise.
- Its text centred on it, or staggered along it, or beyond an end, whichever is clear;
  a slider whose text or line cannot be made clear where it is moves out one spacing
  and the side settles again.
- Many locations from one datum along one direction (:data:`RUNNING_FROM` or more) are
  not stacked one spacing apart, as parallel dimensions, but drawn as one running
  dimension (ISO 129-1 superimposed running dimensioning): one line from the datum's
  origin circle, an arrow where each feature's projection line meets it, each value
  along its projection line beyond the line. Where values would stand too near one
  another to read, the later ones go to a second line of the run beyond the first one's
  values (its next tier), and so on: a few lines instead of one per location.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from ..drawing.dimension_strokes import OUTSIDE_ARROW_OVERRUN
from ..drawing.dimension_strokes import ORIGIN_RADIUS
from ..drawing.primitives import DIMENSION_TEXT_GAP, Dimension, Point, RunShare, aligned_text_rotation
from .field import Field, strokes_of
from .weights import (INTERNAL_EVIDENCE_MM, OTHER_SIDE_MM, PULL, STAGGER_MM, TEXT_BEYOND_MM,
                      Assessment, assess, clearest)

__all__ = ["Slider", "Membership", "settle_sliders", "running_members", "RUNNING_FROM",
           "FIRST_LINE_MM", "LINE_SPACING_MM",
           "EXTENSION_GAP_MM", "EXTENSION_OVERRUN_MM", "ARROW_ROOM_MM", "TEXT_CLEARANCE_MM"]

FIRST_LINE_MM = 10.0
LINE_SPACING_MM = 7.0
EXTENSION_GAP_MM = 1.0
EXTENSION_OVERRUN_MM = 2.0
#: The room one arrowhead takes on a dimension line.
ARROW_ROOM_MM = 3.5
#: Clear space kept around a text: to the extension lines, to another text.
TEXT_CLEARANCE_MM = 1.0
#: How often a side settles again after sliders moved out (each move is one spacing), and
#: how often one slider may move out: a fault that five spacings do not clear is not
#: one that distance clears, and is left for the legibility measure to report.
SETTLING_ROUNDS = 10
#: Two attractors this near along a slider share one projection line.
_SHARED_MM = 0.05
MOVES_OUT = 5
#: Up to five parallel dimensions from one datum read at a glance, ISO 129-1's usual
#: parallel dimensioning; from six on, one datum's locations along one direction on one
#: view are a running dimension, whose one line takes the room of the many.
RUNNING_FROM = 6
#: Where a running dimension's value starts along its projection line, beyond the line.
RUN_TEXT_START_MM = DIMENSION_TEXT_GAP
#: Clear space along a running dimension's line between one value and the next value
#: (more than the field's text gap, so they do not read as one number), and between a
#: value and a projection line it stands beside (more than the field's text margin).
RUN_TEXT_CLEARANCE_MM = 2.0
RUN_LINE_CLEARANCE_MM = 0.6
#: A running dimension is another form than the parallel dimensions a reader expects
#: from datum dimensioning: it is drawn when its tiers take at most this share of the
#: room the parallels would (a staircase of tiers with a value or two each is not).
RUN_ROOM_SHARE = 0.5

Vector = tuple[float, float]


def _dot(p, q) -> float:
    return float(p[0] * q[0] + p[1] * q[1])


def _along(p: Point, u, distance: float) -> Point:
    return (p[0] + distance * u[0], p[1] + distance * u[1])


def text_up(rotation_deg: float) -> Vector:
    """The direction a text's letters stand up in (where "above its line" is)."""
    r = math.radians(rotation_deg)
    return (-math.sin(r), math.cos(r))


@dataclass(frozen=True)
class Membership:
    """A slider's place in a running dimension: the run's name, the origin attractor (the
    datum point whose projection line the run draws), how far its tier (its line of the
    run) lies beyond the run's first line, where along the line its
    share of it starts (the origin, or the member before it on its tier), whether it
    draws the origin (one member of each tier), and the side of its projection line its
    value stands on (+1 or -1 along the line: away from the origin)."""

    run: str
    origin: Point
    tier_offset: float
    draws_from: float
    draws_origin: bool
    text_side: float


@dataclass(frozen=True)
class Slider:
    """One linear dimension to settle: its owner number, its prototype (texts, kind), its
    attractors on the sheet (a location's datum point first), the direction it measures
    (right or up) and the normals of the sides it may go to, the usual one first;
    ``datum`` names the datum and direction a location is measured from (empty for a
    size), ``member`` its place in a running dimension, when it is in one."""

    owner: int
    proto: Dimension
    attractors: tuple[Point, Point]
    along: Vector
    sides: tuple[Vector, ...]
    datum: str = ""
    member: Membership | None = None

    @property
    def key(self) -> int | str:
        """What moves together: a slider alone, or a whole running dimension."""
        return self.member.run if self.member else self.owner

    @property
    def depth(self) -> float:
        """How far beyond its line it reaches outwards: a running dimension's value
        stands along its projection line; any other's text lies within a spacing."""
        return RUN_TEXT_START_MM + self.proto.text_width() if self.member else 0.0

    @property
    def span(self) -> tuple[float, float]:
        a, b = (_dot(p, self.along) for p in self.attractors)
        return (min(a, b), max(a, b))

    @property
    def space(self) -> float:
        lo, hi = self.span
        return hi - lo

    def text_slots(self, wide: bool = False) -> list[tuple[float, float]]:
        """Where its text's centre may go along its line, with what each costs: the
        middle, staggered along the line, then beyond either end; ``wide``, at every
        tenth of the room along it and further beyond the ends too. A running
        dimension's member has one place, at its arrow."""
        if self.member:
            return [(_dot(self.attractors[1], self.along), 0.0)]
        lo, hi = self.span
        width, space = self.proto.text_width(), self.space
        slots = []
        steps = (0.25, 0.5, 0.75, 1.0) if wide else (0.5, 1.0)
        if width + 2 * TEXT_CLEARANCE_MM <= space:
            middle, room = (lo + hi) / 2, (space - width) / 2 - TEXT_CLEARANCE_MM
            slots.append((middle, 0.0))
            for step, fraction in enumerate(steps, 1):
                slots += [(middle + sign * fraction * room, STAGGER_MM * step)
                          for sign in (1.0, -1.0)]
        beyond = OUTSIDE_ARROW_OVERRUN + TEXT_CLEARANCE_MM + width / 2
        for further in (0.0, width + TEXT_CLEARANCE_MM) if wide else (0.0,):
            slots += [(hi + beyond + further, TEXT_BEYOND_MM + further),
                      (lo - beyond - further, TEXT_BEYOND_MM + 1.0 + further)]
        return slots

    def arrows_outside(self, text_at: float) -> bool:
        if self.member:
            return False
        lo, hi = self.span
        inside = lo < text_at < hi
        return self.space < 2 * ARROW_ROOM_MM + (self.proto.text_width() if inside else 0.0)

    def extent(self, text_at: float) -> tuple[float, float]:
        """What it covers along its line with its text at ``text_at``: a running
        dimension's member its share of the line, its value and the origin it draws."""
        if self.member:
            end = _dot(self.attractors[1], self.along)
            covered = [self.member.draws_from, end,
                       *run_text_span(self, self.member.text_side)]
            if self.member.draws_origin:
                at = _dot(self.member.origin, self.along)
                covered += [at - ORIGIN_RADIUS, at + ORIGIN_RADIUS]
            return (min(covered), max(covered))
        lo, hi = self.span
        overrun = OUTSIDE_ARROW_OVERRUN if self.arrows_outside(text_at) else 0.0
        half = self.proto.text_width() / 2 + TEXT_CLEARANCE_MM
        return (min(lo - overrun, text_at - half), max(hi + overrun, text_at + half))

    def drawn(self, normal: Vector, level: float, text_at: float) -> Dimension:
        """The dimension with its line at ``level`` along ``normal`` and its text's
        centre at ``text_at`` along it."""
        if self.member:
            return self._drawn_running(normal, level)
        ends = sorted(self.attractors, key=lambda p: _dot(p, self.along))
        line = tuple(_along(p, normal, level - _dot(p, normal)) for p in ends)
        extension = [e for e in (_projection_line(p, q, normal, level)
                                 for p, q in zip(ends, line)) if e is not None]
        rotation = aligned_text_rotation(line[0], line[1])
        middle = _along(line[0], self.along, text_at - _dot(line[0], self.along))
        return replace(self.proto, dimension_line=line, extension_lines=tuple(extension),
                       text_rotation_deg=rotation, arrows_outside=self.arrows_outside(text_at),
                       text_position=_along(middle, text_up(rotation), DIMENSION_TEXT_GAP))

    def _drawn_running(self, normal: Vector, level: float) -> Dimension:
        """A running dimension's member at ``level``: its line from the origin to its
        arrow, of which it draws its share, its projection line (and the origin's, when it
        draws the origin) and its value along its projection line beyond the line."""
        member = self.member
        assert member is not None
        origin, end = (_along(p, normal, level - _dot(p, normal))
                       for p in (member.origin, self.attractors[1]))
        extension = [_projection_line(p, q, normal, level) for p, q in
                     ((self.attractors[1], end),) + (((member.origin, origin),)
                                                     if member.draws_origin else ())]
        rotation = run_text_rotation(normal)
        height = self.proto.text_height
        centre = _along(_along(end, normal, RUN_TEXT_START_MM + self.proto.text_width() / 2),
                        self.along, member.text_side * (DIMENSION_TEXT_GAP + height / 2))
        text_position = _along(centre, text_up(rotation), -height / 2)
        draws_from = _along(origin, self.along, member.draws_from - _dot(origin, self.along))
        return replace(self.proto, dimension_line=(origin, end),
                       extension_lines=tuple(e for e in extension if e is not None),
                       text_rotation_deg=rotation, arrows_outside=False,
                       text_position=text_position,
                       run=RunShare(member.run, draws_from, member.draws_origin))

    def pull(self, normal: Vector, level: float) -> float:
        """10.3.3: the sum of its distances to its attractors at ``level``."""
        return sum(abs(level - _dot(p, normal)) for p in self.attractors)


def _projection_line(feature: Point, on_line: Point, normal: Vector, level: float
                     ) -> tuple[Point, Point] | None:
    """The projection line from ``feature`` to its dimension line at ``level`` (a gap at
    the feature, an overrun past the line), or None when the line runs through it."""
    reach = level - _dot(feature, normal)
    if abs(reach) <= EXTENSION_GAP_MM:
        return None
    sign = 1.0 if reach > 0 else -1.0
    return (_along(feature, normal, sign * EXTENSION_GAP_MM),
            _along(on_line, normal, sign * EXTENSION_OVERRUN_MM))


def run_text_rotation(normal: Vector) -> float:
    """A running dimension's values stand along its projection lines (ISO 129-1),
    readable from the bottom or the right."""
    return aligned_text_rotation((0.0, 0.0), normal)


def run_text_span(slider: Slider, side: float) -> tuple[float, float]:
    """Where a running dimension member's value lies along the run's line: beside its
    projection line, on the ``side`` (+1 or -1 along the line) it stands on."""
    end = _dot(slider.attractors[1], slider.along)
    near = end + side * DIMENSION_TEXT_GAP
    far = end + side * (DIMENSION_TEXT_GAP + slider.proto.text_height)
    return (min(near, far), max(near, far))


@dataclass
class _Side:
    """The sliders on one side of a view, the innermost (nearest the view) first."""

    normal: Vector
    members: list[Slider] = field(default_factory=list)


@dataclass
class _State:
    """The working state of one view's sliders while they settle."""

    edges: _Edges                          # the view's own segments
    sides: dict[Vector, _Side]
    text_at: dict[int, float]
    raised: dict[int | str, float]         # how far each (or each run) was moved out
    levels: dict[int, float] = field(default_factory=dict)
    inner: dict[int, Dimension] = field(default_factory=dict)
    crossed_over: set[int] = field(default_factory=set)
    thorough: bool = True                  # a text no usual slot clears tries the wide set


class _Edges:
    """A view's own segments (sheet mm, (N, 4)), with their coordinates along and across
    each slider direction kept once, so that a strip's reach is a few comparisons."""

    def __init__(self, segments: np.ndarray) -> None:
        self.segments = segments
        self._projected: dict[tuple[Vector, Vector], tuple[np.ndarray, ...]] = {}
        self._reach: dict[tuple, float] = {}

    def _along_and_across(self, u: Vector, n: Vector) -> tuple[np.ndarray, ...]:
        key = (u, n)
        if key not in self._projected:
            a, b = self.segments[:, :2], self.segments[:, 2:]
            sa, sb = a @ np.asarray(u), b @ np.asarray(u)
            self._projected[key] = (sa, sb, np.minimum(sa, sb), np.maximum(sa, sb),
                                    a @ np.asarray(n), b @ np.asarray(n))
        return self._projected[key]

    def reach(self, u: Vector, n: Vector, lo: float, hi: float) -> float:
        """How far along ``n`` the segments reach between ``lo`` and ``hi`` along ``u``
        (-inf when none lies there)."""
        key = (u, n, round(lo, 6), round(hi, 6))
        if key not in self._reach:
            self._reach[key] = self._measured_reach(u, n, lo, hi)
        return self._reach[key]

    def _measured_reach(self, u: Vector, n: Vector, lo: float, hi: float) -> float:
        if not len(self.segments):
            return -math.inf
        sa, sb, low, high, na, nb = self._along_and_across(u, n)
        index = np.flatnonzero((high >= lo) & (low <= hi))
        if not len(index):
            return -math.inf
        sa, sb, na, nb = sa[index], sb[index], na[index], nb[index]
        flat = np.abs(sb - sa) < 1e-12
        denominator = np.where(flat, 1.0, sb - sa)
        t0 = np.clip((lo - sa) / denominator, 0.0, 1.0)
        t1 = np.clip((hi - sa) / denominator, 0.0, 1.0)
        t0, t1 = np.where(flat, 0.0, np.minimum(t0, t1)), np.where(flat, 1.0, np.maximum(t0, t1))
        return float(np.max(np.maximum(na + t0 * (nb - na), na + t1 * (nb - na))))


def _blocking_level(edges: _Edges, slider: Slider, normal: Vector, extent) -> float:
    """How far along ``normal`` the view's Edges reach in the slider's strip (its extent
    along its line): where it comes to rest, :data:`FIRST_LINE_MM` beyond (10.3.4)."""
    reach = max(_dot(p, normal) for p in slider.attractors)
    return max(reach, edges.reach(slider.along, normal, *extent)) + FIRST_LINE_MM


def _overlap(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] < b[1] and b[0] < a[1]


def _crosses_projection_lines(mover: Slider, extent, other: Slider) -> bool:
    """Whether ``mover`` passing ``other`` would cross its projection lines: one of
    ``other``'s attractors lies within ``mover``'s extent, and is not one of the
    mover's own (a projection line the two share is not crossed, 9.3.6)."""
    own = [_dot(p, mover.along) for p in mover.attractors]
    return any(extent[0] < at < extent[1] and min(abs(at - o) for o in own) > _SHARED_MM
               for at in (_dot(p, other.along) for p in other.attractors))


def _arrive(state: _State, slider: Slider, side: _Side) -> None:
    """10.4.5.1-10.4.5.3: ``slider`` comes in from outside all of ``side``'s sliders. A
    parallel slider it overlaps whose projection lines it would cross stops it, outside
    that one; one whose projection lines it would not cross it passes (changes places
    with). Those it does not overlap do not stand in its way, nor does it come between
    the members of a running dimension."""
    side.members.insert(_outside_runs(side.members, _stop(state, slider, side)), slider)


def _stop(state: _State, slider: Slider, side: _Side) -> int:
    """Where among ``side``'s sliders (innermost first) ``slider`` comes to rest."""
    extent = slider.extent(state.text_at[slider.owner])
    position = len(side.members)
    for index in range(len(side.members) - 1, -1, -1):
        other = side.members[index]
        if not _overlap(extent, other.extent(state.text_at[other.owner])):
            continue
        if _crosses_projection_lines(slider, extent, other):
            break
        position = index
    return position


def _outside_runs(members: list[Slider], position: int) -> int:
    """``position``, or past the running dimension it would fall within."""
    while 0 < position < len(members) and members[position - 1].member \
            and members[position].key == members[position - 1].key:
        position += 1
    return position


def _arrive_run(state: _State, run: list[Slider], side: _Side) -> None:
    """A running dimension comes in as one: it rests where the first of its members to
    be stopped rests, all of them together."""
    position = _outside_runs(side.members, max(_stop(state, m, side) for m in run))
    side.members[position:position] = run


def _settle_levels(state: _State, side: _Side) -> None:
    """Each slider's level, innermost first: clear of the Edges in its strip (and moved
    out as far as it had to be), and one spacing outside every slider inside it that it
    overlaps (outside the values of a running dimension). A running dimension's members
    share its first line's level, each tier beyond it by its offset."""
    members = side.members
    extents = [s.extent(state.text_at[s.owner]) for s in members]
    settled: list[tuple[Slider, tuple[float, float]]] = []
    index = 0
    while index < len(members):
        end = index + 1
        while members[index].member and end < len(members) and \
                members[end].key == members[index].key:
            end += 1
        block = list(zip(members[index:end], extents[index:end]))
        base = max(_own_level(state, s, side.normal, extent, settled) - _tier_offset(s)
                   for s, extent in block)
        for s, _ in block:
            state.levels[s.owner] = base + _tier_offset(s)
        settled += block
        index = end


def _tier_offset(slider: Slider) -> float:
    return slider.member.tier_offset if slider.member else 0.0


def _own_level(state: _State, slider: Slider, normal: Vector, extent,
               inside: list[tuple[Slider, tuple[float, float]]]) -> float:
    """Its level alone: clear of the Edges in its strip, moved out as far as it had to
    be, and outside each slider ``inside`` it that it overlaps."""
    level = _blocking_level(state.edges, slider, normal, extent) + \
        state.raised.get(slider.key, 0.0)
    for inner, inner_extent in inside:
        if _overlap(extent, inner_extent):
            level = max(level, state.levels[inner.owner] + inner.depth + LINE_SPACING_MM)
    return level


def _external_side(state: _State, slider: Slider, field_now: Field) -> _Side:
    """The side it goes to: one where, come to rest against the Edges, it is clear of
    what the sheet holds (a letter, a title, another view's dimensions); of those the
    nearest its attractors, the usual one by a little, the one with fewer parallel
    sliders when they pull alike (10.4.5.1)."""
    def judged(index_normal):
        index, normal = index_normal
        side = state.sides.setdefault(normal, _Side(normal))
        text_at = state.text_at[slider.owner]
        level = _blocking_level(state.edges, slider, normal, slider.extent(text_at))
        faults = assess(strokes_of(slider.drawn(normal, level, text_at)), field_now).faults
        return (len(faults), PULL * slider.pull(normal, level) + OTHER_SIDE_MM * index,
                len(side.members))
    return state.sides[min(enumerate(slider.sides), key=judged)[1]]


def _internal(slider: Slider, field_now: Field, external_pull: float) -> Dimension | None:
    """The best internal position (S1-S5, S8: at either attractor's level, or between
    them), when it crosses nothing, its text is clear and it saves enough projection
    line over the external one; else None."""
    normal = (-slider.along[1], slider.along[0])
    levels = sorted({_dot(p, normal) for p in slider.attractors})
    candidates = levels + ([(levels[0] + levels[1]) / 2] if len(levels) == 2 else [])
    text_at, _ = slider.text_slots()[0]
    best: tuple[float, Dimension] | None = None
    for level in candidates:
        dim = slider.drawn(normal, level, text_at)
        verdict = assess(strokes_of(dim), field_now)
        if verdict.faults or verdict.intersections:
            continue
        if verdict.cost + INTERNAL_EVIDENCE_MM <= external_pull and \
                (best is None or verdict.cost < best[0]):
            best = (verdict.cost, dim)
    return best[1] if best else None


def _best_text(state: _State, slider: Slider, normal: Vector, field_now: Field
               ) -> tuple[float, Assessment]:
    """Of its text slots at its level, the clearest (faults first, then cost): the usual
    few, or when none of them is clear, the wide set."""
    level = state.levels[slider.owner]
    chosen = None
    for wide in (False, True) if state.thorough else (False,):
        found = clearest([(strokes_of(slider.drawn(normal, level, at)), penalty, at)
                          for at, penalty in slider.text_slots(wide)], field_now)
        assert found is not None  # every slider has slots beyond its ends
        if chosen is None or found[1].key() < chosen[1].key():
            chosen = found
        if not chosen[1].faults:
            break
    return chosen


def _settle_round(state: _State, field_now: Field) -> bool:
    """Every external slider drawn at its level, then its text put where it is clearest,
    inner ones first, then each checked against all the others as they now are: a
    slider still at fault moves out one spacing. True when none had to move."""
    for side in state.sides.values():
        _settle_levels(state, side)
        for s in side.members:
            _redraw(state, s, side.normal, field_now)
    for side in state.sides.values():
        for s in sorted(side.members, key=lambda m: state.levels[m.owner]):
            field_now.remove(s.owner)
            state.text_at[s.owner] = _best_text(state, s, side.normal, field_now)[0]
            _redraw(state, s, side.normal, field_now)
    settled, moved = True, set()
    for side in list(state.sides.values()):
        for s in list(side.members):
            field_now.remove(s.owner)
            dim = s.drawn(side.normal, state.levels[s.owner], state.text_at[s.owner])
            faulted = bool(assess(strokes_of(dim), field_now).faults)
            field_now.add(strokes_of(dim), s.owner)
            if faulted and s.key not in moved:
                moved.add(s.key)
                settled = _move_out(state, s, side) and settled
    return settled


def _move_out(state: _State, slider: Slider, side: _Side) -> bool:
    """A slider still at fault moves out one spacing (a running dimension with all its
    members); once it has moved out as far as it may, it goes over to its other side
    once, from the start (a running dimension stays). False when it moved."""
    raised = state.raised.get(slider.key, 0.0)
    if raised < MOVES_OUT * LINE_SPACING_MM:
        state.raised[slider.key] = raised + LINE_SPACING_MM
        return False
    others = [n for n in slider.sides if n != side.normal]
    if slider.member or slider.owner in state.crossed_over or not others:
        return True
    state.crossed_over.add(slider.owner)
    state.raised[slider.owner] = 0.0
    side.members.remove(slider)
    _arrive(state, slider, state.sides.setdefault(others[0], _Side(others[0])))
    return False


def _redraw(state: _State, slider: Slider, normal: Vector, field_now: Field) -> None:
    field_now.remove(slider.owner)
    field_now.add(strokes_of(slider.drawn(normal, state.levels[slider.owner],
                                          state.text_at[slider.owner])), slider.owner)


def settle_sliders(sliders: Sequence[Slider], edges: np.ndarray, field_now: Field,
                   thorough: bool = True) -> dict[int, tuple[Dimension, str]]:
    """Each slider's dimension where it settles, with its strategy (Fig. 10.4's S1-S8),
    by owner. ``edges`` are the view's own segments; ``field_now`` holds everything on
    the sheet so far and ends holding the sliders too. Not ``thorough`` (planning room),
    a text no usual slot clears is left where the best of them puts it."""
    state = _State(_Edges(edges), {}, {s.owner: s.text_slots()[0][0] for s in sliders}, {},
                   thorough=thorough)
    runs = _runs(sliders)
    running = {s.owner for run in runs.values() for s in run}
    for slider in (s for s in sliders if s.owner not in running):
        side = _external_side(state, slider, field_now)
        pull = slider.pull(side.normal, _blocking_level(
            state.edges, slider, side.normal, slider.extent(state.text_at[slider.owner])))
        internal = _internal(slider, field_now, pull)
        if internal is None:
            _arrive(state, slider, side)
        else:
            state.inner[slider.owner] = internal
            field_now.add(strokes_of(internal), slider.owner)
    for name, run in runs.items():
        side = _external_side(state, max(run, key=lambda s: s.space), field_now)
        members = running_members(run, side.normal, name)
        if _run_depth(members) <= RUN_ROOM_SHARE * len(members) * LINE_SPACING_MM:
            state.text_at.update((m.owner, m.text_slots()[0][0]) for m in members)
            _arrive_run(state, members, side)
            continue
        for slider in run:  # so crowded that its tiers would take nearly what parallels do
            _arrive(state, slider, _external_side(state, slider, field_now))
    _settle(state, field_now)
    if _evict_struck_internal(state, sliders, field_now):
        _settle(state, field_now)
    placed = {owner: (dim, strategy_of(dim, internal=True)) for owner, dim in state.inner.items()}
    for side in state.sides.values():
        for s in side.members:
            dim = s.drawn(side.normal, state.levels[s.owner], state.text_at[s.owner])
            placed[s.owner] = (dim, strategy_of(dim, internal=False))
    return placed


def _runs(sliders: Sequence[Slider]) -> dict[str, list[Slider]]:
    """The locations that become running dimensions: :data:`RUNNING_FROM` or more from
    one datum along one direction, by the run's name."""
    by_datum: dict[tuple, list[Slider]] = {}
    for slider in sliders:
        if slider.datum:
            by_datum.setdefault((slider.datum, slider.along), []).append(slider)
    return {f"{run[0].proto.view} {datum} running": run
            for (datum, _), run in by_datum.items() if len(run) >= RUNNING_FROM}


def _run_depth(members: Sequence[Slider]) -> float:
    """How far a running dimension reaches out from its first line: its outer tier's
    offset and that tier's values."""
    outer = max(m.member.tier_offset for m in members if m.member)
    return outer + max(m.depth for m in members if m.member and m.member.tier_offset == outer)


def running_members(run: Sequence[Slider], normal: Vector, name: str) -> list[Slider]:
    """The sliders of a running dimension on the side ``normal`` as its members, in
    tiers. The origin's projection line is drawn from the datum point nearest the line.

    Each value stands beside its projection line on the side away from the origin, so
    none stands on the origin's projection line, and a value can only stand on the
    projection lines of members farther out on its side: each such member goes to a
    tier inside the value's (its projection line then ends short of it). Taken from
    the far ends in, each member goes to the first tier beyond all of those whose
    projection lines its value would stand on (:data:`RUN_LINE_CLEARANCE_MM`), where its
    value is clear of the tier's values (:data:`RUN_TEXT_CLEARANCE_MM`). A tier lies beyond the values of the one
    inside it by half a spacing."""
    origin = max((s.attractors[0] for s in run), key=lambda p: _dot(p, normal))
    along = run[0].along
    at_origin = _dot(origin, along)
    at = {s.owner: _dot(s.attractors[1], along) for s in run}
    side = {s.owner: 1.0 if at[s.owner] > at_origin else -1.0 for s in run}
    spans = {s.owner: run_text_span(s, side[s.owner]) for s in run}

    def apart(one: tuple[float, float], other: tuple[float, float], clearance: float) -> bool:
        return one[1] + clearance <= other[0] or other[1] + clearance <= one[0]

    tier_of: dict[int, int] = {}
    tiers: list[list[Slider]] = []
    for slider in sorted(run, key=lambda s: (-abs(at[s.owner] - at_origin), s.owner)):
        span = spans[slider.owner]
        tier = 1 + max((tier_of[o] for o in tier_of
                        if not apart(span, (at[o], at[o]), RUN_LINE_CLEARANCE_MM)), default=-1)
        while tier < len(tiers) and not all(apart(span, spans[o.owner], RUN_TEXT_CLEARANCE_MM)
                                            for o in tiers[tier]):
            tier += 1
        if tier == len(tiers):
            tiers.append([])
        tiers[tier].append(slider)
        tier_of[slider.owner] = tier
    members, offset = [], 0.0
    for placed in tiers:
        last = {1.0: at_origin, -1.0: at_origin}
        for index, slider in enumerate(sorted(placed,
                                              key=lambda s: abs(at[s.owner] - at_origin))):
            members.append(replace(slider, member=Membership(
                name, origin, offset, last[side[slider.owner]], index == 0,
                side[slider.owner])))
            last[side[slider.owner]] = at[slider.owner]
        offset += RUN_TEXT_START_MM + max(s.proto.text_width() for s in placed) + \
            LINE_SPACING_MM / 2
    return members


def _settle(state: _State, field_now: Field) -> None:
    """Settling rounds until no slider moves, or the rounds run out."""
    for _ in range(SETTLING_ROUNDS):
        if _settle_round(state, field_now):
            return
    for side in state.sides.values():  # where the last moves took them
        _settle_levels(state, side)
        for s in side.members:
            _redraw(state, s, side.normal, field_now)


def _evict_struck_internal(state: _State, sliders: Sequence[Slider], field_now: Field) -> bool:
    """An internal dimension was clear when it was placed; the external sliders' projection
    lines, settled after it, may cross it or its text. Such a one goes outside after all.
    True when one did."""
    evicted = False
    for slider in sliders:
        dim = state.inner.get(slider.owner)
        if dim is None:
            continue
        field_now.remove(slider.owner)
        if assess(strokes_of(dim), field_now).faults:
            del state.inner[slider.owner]
            _arrive(state, slider, _external_side(state, slider, field_now))
            evicted = True
        else:
            field_now.add(strokes_of(dim), slider.owner)
    return evicted


def strategy_of(dim: Dimension, internal: bool) -> str:
    """Fig. 10.4's name for how a linear dimension's projection lines run: S1 none; one
    (S2 positive, S3 negative); two of one sign, internal (S4, S5) or external (S6, S7);
    two of opposite signs (S8). A projection line is positive when it heads away from
    its feature at an angle in [0, 180) degrees (10.2). A running dimension's member is
    "running"."""
    if dim.run is not None:
        return "running"
    signs = []
    for start, end in dim.extension_lines:
        angle = math.degrees(math.atan2(end[1] - start[1], end[0] - start[0])) % 360.0
        signs.append(angle < 180.0 - 1e-9)
    if not signs:
        return "S1"
    if len(signs) == 1:
        return "S2" if signs[0] else "S3"
    if signs[0] != signs[1]:
        return "S8"
    return ("S4" if signs[0] else "S5") if internal else ("S6" if signs[0] else "S7")
