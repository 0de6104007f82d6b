"""FreeCAD's implementation of the core's kernel interface (:class:`algorithms.kernel.Kernel`).

Bound to one solid, it cuts it for sections (``sections.cut_away``: OCCT booleans), builds
the neutral model of what is left (``adapter.model_for_hidden_lines``: tessellation) and
projects it with TechDraw's exact hidden-line removal (``projection.project_view``); the
hidden-line oracle's input is built once, the first time a view asks for it
(``oracle_input.OracleSolid``: its own mesh, exact edges and outlines).
"""
from __future__ import annotations

from collections.abc import Sequence

import Part

from algorithms.drawing.views import ViewSpec
from algorithms.hidden_lines.oracle import ViewOracle
from algorithms.kernel import CutPlane, CutSolid, KernelProjection, Removal

from .adapter import model_for_hidden_lines
from .oracle_input import OracleSolid
from .projection import project_view
from .sections import cut_away, cut_faces, view_loops

__all__ = ["FreeCADKernel"]

#: The smallest chord deviation (mm) of the cut faces' curves other than lines and arcs.
MIN_DEFLECTION_MM = 1e-3
#: A removed section's curves are sampled to this share of the solid's diagonal.
REMOVED_DEFLECTION_SHARE = 0.001


class FreeCADKernel:
    """The kernel of one FreeCAD solid (a ``Part.Shape``)."""

    def __init__(self, solid: Part.Shape) -> None:
        self.solid = solid
        self._oracle: OracleSolid | None = None

    def cut(self, spec: ViewSpec, removals: Sequence[Removal]) -> CutSolid:
        cut = cut_away(self.solid, spec, removals)
        model = model_for_hidden_lines(cut)
        deflection = max(model.mesh_deflection, MIN_DEFLECTION_MM)
        planes = []
        for depth in dict.fromkeys(r.depth for r in removals):
            faces = cut_faces(cut, spec, depth)
            loops = view_loops(faces, spec, deflection)
            planes.append(CutPlane(depth, tuple(map(tuple, loops)),
                                   float(sum(f.Area for f in faces))))
        return CutSolid(tuple(planes), model, cut)

    def cut_faces(self, spec: ViewSpec, removals: Sequence[Removal]) -> CutSolid:
        cut = cut_away(self.solid, spec, removals)
        deflection = max(REMOVED_DEFLECTION_SHARE * self.solid.BoundBox.DiagonalLength,
                         MIN_DEFLECTION_MM)
        planes, faces = [], []
        for removal in removals:
            on_plane = cut_faces(cut, spec, removal.depth)
            faces += on_plane
            planes.append(CutPlane(removal.depth,
                                   tuple(map(tuple, view_loops(on_plane, spec, deflection))),
                                   float(sum(f.Area for f in on_plane))))
        return CutSolid(tuple(planes), None, Part.Compound(faces))

    def project(self, spec: ViewSpec, hidden: bool) -> KernelProjection:
        projected = project_view(self.solid, spec, hidden)
        return KernelProjection(tuple(projected.curves), projected.warning)

    def oracle(self, spec: ViewSpec, deadline: float | None = None) -> ViewOracle:
        if self._oracle is None:
            self._oracle = OracleSolid(self.solid, deadline=deadline)
        return self._oracle.view(spec, deadline)
