"""How a candidate position of a dimension is judged (thesis 10.3.3 against 10.3.7; the
weights and why they are what they are: docs/adr/0012-dimension-placement.md).

A candidate is worth its cost, in sheet mm of projection line: the pull towards its
attractors (10.3.3, the length of its projection lines or leader) plus the aversions
(10.3.7) to what its dimension line crosses, plus what its strategy costs (an internal
position needs evidence, a staggered text or a slider on its less usual side costs a
little). What a reader cannot read through is not weighed but forbidden, as a fault:
a text struck or on another text, two dimension lines crossing, a dimension line
superposed on a centre, projection or visible line (10.3.6), more than four lines
crossed (10.4.5.4). Candidates compare by their faults first, then by their cost.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from .field import Field, Role, Strokes

__all__ = ["Assessment", "assess", "clearest", "pulled_length", "INTERSECTION_LIMIT", "PULL", "AVERSION",
           "INTERNAL_EVIDENCE_MM", "OTHER_SIDE_MM", "STAGGER_MM", "TEXT_BEYOND_MM"]

#: Cost of one mm of projection line or leader (10.3.3).
PULL = 1.0
#: Cost of the dimension line crossing one line of each role (10.3.7), in mm of pull:
#: crossing an Edge is worth a 12 mm longer projection line, a projection line 6 mm, a
#: centre line 3 mm (a dimension across a symmetric part must cross its centre line),
#: hatching 25 mm (a line through hatching is lost in it, 10.3.7's own example).
AVERSION = {Role.EDGE: 12.0, Role.PROJECTION: 6.0, Role.CENTRE: 3.0, Role.HATCH: 25.0}
#: 10.4.5.4: a position where the slider crosses more than four lines is not taken.
INTERSECTION_LIMIT = 4
#: 10.2: an internal strategy is taken only on evidence that the space inside is put to
#: better use: it must save at least this much projection line over the external one.
INTERNAL_EVIDENCE_MM = 20.0
#: The usual side (horizontal dimensions below, vertical ones right) is preferred by this.
OTHER_SIDE_MM = 8.0
#: A text moved off the middle of its line, per step; one put beyond the line's end.
STAGGER_MM = 3.0
TEXT_BEYOND_MM = 6.0


@dataclass(frozen=True)
class Assessment:
    """A candidate's faults (what makes it illegible, by name) and its cost."""

    faults: tuple[str, ...]
    cost: float
    intersections: int

    def key(self) -> tuple[int, float]:
        return (len(self.faults), self.cost)


def assess(strokes: Strokes, field: Field, penalty: float = 0.0) -> Assessment:
    """``strokes`` (a candidate) against what ``field`` holds."""
    faults: list[str] = []
    if len(field.lines_through(strokes.text_box)):
        faults.append("text struck")
    if field.texts_meeting(strokes.text_box):
        faults.append("text on text")
    if field.outside_area(strokes.text_box):
        faults.append("text off the frame")
    roles = np.array([int(r) for r, _, _ in strokes.segments], dtype=int)
    segments = np.array([(*a, *b) for _, a, b in strokes.segments], dtype=float).reshape(-1, 4)
    if field.texts_struck_by(segments):
        faults.append("strikes a text")
    hit, hit_roles = field.crossings(segments, strokes.run)
    lines = (roles == int(Role.SLIDER)) | (roles == int(Role.LEADER))
    crossing_lines = np.isin(hit_roles, (int(Role.SLIDER), int(Role.LEADER)))
    if np.any(hit[lines][:, crossing_lines]):
        faults.append("crosses a dimension line")
    if field.superposes(segments[lines], (Role.CENTRE, Role.PROJECTION, Role.EDGE,
                                          Role.SLIDER), strokes.run):
        faults.append("superposed on a line")
    projection = roles == int(Role.PROJECTION)
    cost = penalty + PULL * pulled_length(strokes)
    cost += AVERSION[Role.PROJECTION] * int(np.count_nonzero(hit[projection][:, crossing_lines]))
    intersections = 0
    for kind, weight in AVERSION.items():
        of_kind = hit_roles == int(kind)
        cost += weight * int(np.count_nonzero(hit[lines][:, of_kind]))
        intersections += int(np.count_nonzero(hit[roles == int(Role.SLIDER)][:, of_kind]))
    if intersections > INTERSECTION_LIMIT:
        faults.append("over the intersection limit")
    return Assessment(tuple(faults), cost, intersections)


def pulled_length(strokes: Strokes) -> float:
    """10.3.3's pull: the length of a candidate's projection lines and leader."""
    return sum(math.dist(a, b) for role, a, b in strokes.segments
               if role in (Role.PROJECTION, Role.LEADER))


Chosen = TypeVar("Chosen")


def clearest(candidates: Sequence[tuple[Strokes, float, Chosen]], field: Field
             ) -> tuple[Chosen, Assessment] | None:
    """Of the candidates (their strokes, their strategy's penalty, what each stands for)
    the one with the fewest faults, then the least cost; None when there are none. A
    candidate's penalty and pull bound its cost from below, so they are judged cheapest
    first, and once a clear one costs no more than the next bound the rest are not."""
    bounded = sorted(((penalty + PULL * pulled_length(strokes), index, strokes, penalty)
                      for index, (strokes, penalty, _) in enumerate(candidates)),
                     key=lambda entry: entry[:2])
    best: tuple[int, Assessment] | None = None
    for bound, index, strokes, penalty in bounded:
        if best is not None and not best[1].faults and best[1].cost <= bound:
            break
        verdict = assess(strokes, field, penalty)
        if best is None or verdict.key() < best[1].key():
            best = (index, verdict)
    return None if best is None else (candidates[best[0]][2], best[1])
