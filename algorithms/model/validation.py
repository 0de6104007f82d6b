"""Validation of a neutral B-rep model, in the spirit of the thesis's 3.4.

SUPERMODEL refused a surface whose Graph did not bound an area (every active Node of even
degree), and directed every Circuit so that the material lies on its left seen from
outside, "Mobius' law" (3.4.1), with Euler's rules checked on the whole model. For a
solid from a CAD kernel the same ideas read:

- bounded (closed): every edge is used exactly twice by the faces' loops;
- orientable: the two uses of an edge run in opposite directions;
- circuits: every loop is a closed chain of edges;
- Euler-Poincare: ``V - E + F - (L - F) = 2 (S - G)`` with S shells and G the genus
  (the number of through holes), which must come out a whole number >= 0.

The Euler count assumes each face is a disk with ``L_f - 1`` holes. Kernels also make
faces whose inner loop touches another loop at a vertex (a hole tangent to an edge); the
open face is then one cell fewer holes, so each such touch adds one to the count. They are
reported as notes, not problems.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from .brep import BRepModel, Loop

__all__ = ["ValidationReport", "validate"]


@dataclass(frozen=True)
class ValidationReport:
    """What the checks found: ``problems`` name each defect and what it means."""

    problems: tuple[str, ...]
    notes: tuple[str, ...]
    vertices: int
    edges: int
    faces: int
    loops: int
    shells: int
    genus: float

    @property
    def is_valid(self) -> bool:
        return not self.problems

    def as_dict(self) -> dict:
        return {
            "valid": self.is_valid,
            "problems": list(self.problems),
            "notes": list(self.notes),
            "euler": {
                "V": self.vertices,
                "E": self.edges,
                "F": self.faces,
                "L": self.loops,
                "S": self.shells,
                "genus": self.genus,
            },
        }


def validate(model: BRepModel, tolerance: float = 1e-3) -> ValidationReport:
    """Check that ``model`` bounds a solid (thesis 3.4.1 bounding, orientation; Euler).

    ``tolerance`` (model units) is how far apart consecutive edges of a loop may end; the
    model's own kernel tolerance is used where it is larger.
    """
    tolerance = max(tolerance, 2 * model.tolerance)
    problems: list[str] = []
    problems += _edge_use_problems(model)
    for face in model.faces:
        for number, loop in enumerate(face.loops, start=1):
            if not _is_closed_circuit(model, loop, tolerance):
                problems.append(
                    f"{face.id} loop {number} is not a closed circuit: its edges do not "
                    "meet end to end"
                )
    edges = sum(1 for e in model.edges if not e.degenerate)
    loops = sum(len(f.loops) for f in model.faces)
    faces = len(model.faces)
    vertices = len(model.vertices)
    notes = _touching_loops(model)
    euler = vertices - edges + 2 * faces - loops + len(notes)
    genus = model.shells - euler / 2
    if euler % 2 or genus < 0:
        problems.append(
            f"Euler-Poincare fails: V-E+F-(L-F) = {euler} cannot equal 2(S-G) with "
            f"S={model.shells} shells and a whole genus G >= 0: the topology is inconsistent"
        )
    return ValidationReport(
        problems=tuple(problems),
        notes=tuple(notes),
        vertices=vertices,
        edges=edges,
        faces=faces,
        loops=loops,
        shells=model.shells,
        genus=float(genus),
    )


def _edge_use_problems(model: BRepModel) -> list[str]:
    """Bounding and orientation: each edge used twice, once in each direction."""
    uses: Counter[tuple[str, bool]] = Counter()
    for face in model.faces:
        for loop in face.loops:
            for use in loop.uses:
                uses[(use.edge, use.reversed)] += 1
    problems = []
    for edge in model.edges:
        if edge.degenerate:
            continue
        forward, backward = uses[(edge.id, False)], uses[(edge.id, True)]
        if forward + backward == 0:
            problems.append(f"{edge.id} bounds no face: a dangling edge")
        elif forward + backward != 2:
            problems.append(
                f"{edge.id} is used by {forward + backward} face loop(s), not 2: the shell "
                "is not closed there"
            )
        elif forward != 1:
            problems.append(
                f"{edge.id} runs the same way in both its faces: the faces on either side "
                "have opposite orientation (material on both sides)"
            )
    return problems


def _touching_loops(model: BRepModel) -> list[str]:
    """Vertices where two loops of one face meet: each makes the face one hole simpler."""
    notes = []
    for face in model.faces:
        if len(face.loops) < 2:
            continue
        loops_at: dict[str, set[int]] = {}
        for number, loop in enumerate(face.loops, start=1):
            for use in loop.uses:
                for vertex in model.edge(use.edge).vertices:
                    loops_at.setdefault(vertex, set()).add(number)
        for vertex, numbers in loops_at.items():
            for _ in range(len(numbers) - 1):
                listed = " and ".join(str(n) for n in sorted(numbers))
                notes.append(f"{face.id}: loops {listed} touch at {vertex}")
    return notes


def _is_closed_circuit(model: BRepModel, loop: Loop, tolerance: float) -> bool:
    """True when each edge use ends where the next begins, and the last meets the first."""
    ends = []
    for use in loop.uses:
        edge = model.edge(use.edge)
        start, end = (edge.end, edge.start) if use.reversed else (edge.start, edge.end)
        ends.append((start, end))
    for (_, end), (start, _) in zip(ends, ends[1:] + ends[:1]):
        if np.linalg.norm(np.asarray(end) - np.asarray(start)) > tolerance:
            return False
    return True
