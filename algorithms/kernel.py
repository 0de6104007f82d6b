"""The one interface through which the core asks a CAD kernel for what it cannot do itself.

The drawing pipeline (:mod:`algorithms.pipeline`) is pure Python; four things need the
kernel the part lives in: cutting the solid for a section (a boolean), projecting a view
with the kernel's own exact hidden-line removal (the projection our core is checked
against), building the neutral model of a cut solid (tessellation), and the independent
hidden-line oracle's input (exact edges and outlines, a mesh of its own) that judges the
two projections where they disagree. ``supermodel_wb.kernel``
implements :class:`Kernel` for FreeCAD; a test or another CAD system can implement it too.
The kernel's shapes stay opaque here (``handle``): the core never looks inside them, it
only hands them back to the page builder.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from .drawing.views import ViewSpec
from .hidden_lines.oracle import ViewOracle
from .model.brep import BRepModel

__all__ = ["Removal", "CutPlane", "CutSolid", "KernelProjection", "Kernel", "KernelError"]


class KernelError(Exception):
    """The kernel could not do what was asked; the message says what and what to do."""


@dataclass(frozen=True)
class Removal:
    """Material taken away for a section (7.3.5's half-space, 7.4's S2 and S6): all that
    lies in front of ``depth`` (along the section view's direction, towards its viewer)
    and, when ``region`` is given, inside it ((u0, v0, u1, v1) in the view's coordinates).
    One removal without a region is a single-plane section."""

    depth: float
    region: tuple[float, float, float, float] | None = None

    def as_dict(self) -> dict:
        return {"depth": round(self.depth, 6),
                "region": None if self.region is None else [round(c, 4) for c in self.region]}


@dataclass(frozen=True)
class CutPlane:
    """The faces a cut leaves on one cutting plane: their boundary loops in the view's
    coordinates (lines and arcs, closed) and their area (model mm²)."""

    depth: float
    loops: tuple[tuple, ...]
    area: float


@dataclass(frozen=True)
class CutSolid:
    """What a cut leaves: per cutting plane its faces (in the order of the removals'
    depths), the neutral model of the solid left behind (None when only the cut faces were
    asked for), and the kernel's own shape for the page builder."""

    planes: tuple[CutPlane, ...]
    model: BRepModel | None
    handle: object


@dataclass(frozen=True)
class KernelProjection:
    """A view as the kernel's hidden-line removal draws it, and a warning when the exact
    direction had to be nudged."""

    curves: tuple
    warning: str | None = None


class Kernel(Protocol):
    """The part's kernel, bound to its solid."""

    def cut(self, spec: ViewSpec, removals: Sequence[Removal]) -> CutSolid:
        """The solid with ``removals`` taken away, seen along ``spec``; the model of what is
        left is built. Raises :class:`KernelError` when nothing or everything is left."""

    def cut_faces(self, spec: ViewSpec, removals: Sequence[Removal]) -> CutSolid:
        """Only the faces the cut leaves on the planes (a removed section, 7.4's S5); the
        handle is those faces. Raises :class:`KernelError` as :meth:`cut`."""

    def project(self, spec: ViewSpec, hidden: bool) -> KernelProjection:
        """The kernel's projection of the whole solid along ``spec``."""

    def oracle(self, spec: ViewSpec, deadline: float | None = None) -> ViewOracle:
        """The independent hidden-line oracle of the whole solid along ``spec``
        (:mod:`algorithms.hidden_lines.oracle`). Raises :class:`KernelError` when the
        kernel has none, :class:`~algorithms.hidden_lines.oracle.OracleOutOfTime` past
        ``deadline`` (``time.monotonic()``; None: no limit)."""
