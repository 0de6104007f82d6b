"""A section of the solid as drawn: what is left behind the cutting planes, its cut faces,
hatched (7.3.5, 7.4, 8.3.3, 8.5).

Algorithms D and E (``algorithms.decisions.sectioning``, ``.section_strategies``) say what
to cut away, as removals; the kernel cuts (:class:`algorithms.kernel.Kernel`) and returns
the faces left on the cutting planes as loops of lines and arcs in the view, which
``algorithms.decisions.hatching`` hatches at the decided angle and pitch, leaving out the
ribs cut lengthwise (``algorithms.features.ribs``). The lines of the cut solid come from
our hidden-line core; ISO 128-44 does not draw the step of an offset section, and ISO
128-20 draws the edge of a break as a thin line.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from ..decisions.hatching import (HatchDecision, hatch_angle, hatch_extent, hatch_lines,
                                  hatch_pitch)
from ..drawing.primitives import Line, LineKind
from ..drawing.views import ViewSpec
from ..features.ribs import find_ribs
from ..hidden_lines.core import HiddenLineCore
from ..kernel import Kernel, KernelError
from ..model.brep import BRepModel

__all__ = ["SectionView", "section_view", "removed_section", "rehatched"]

#: How close (view mm) a line must lie to a regional removal's boundary to be its wall.
WALL_TOLERANCE_MM = 1e-6


@dataclass(frozen=True)
class SectionView:
    """The lines of a sectional view (view coordinates), its hatching, and the evidence.

    ``ribs`` holds the evidence of the putative ribs of 8.3.3 as plain records, the ribs
    cut lengthwise (left unhatched, ``"rib": True``) first; ``loops`` are the closed loops
    the hatching fills (the cut faces'), ``clear`` the ribs' outlines it leaves clear and
    ``junctions`` the lines parting ribs from hatched material (drawn even where they lie
    on tangent edges, which Algorithm F leaves out of ``curves``: the hatching needs them);
    ``model`` the cut solid's neutral model and ``tangent_curves`` its tangent edges, for
    Algorithm F; ``shape`` the kernel's cut solid (a removed section's: its cut faces), for
    the page builder where TechDraw cannot cut the part itself; ``core`` our hidden-line
    core on the cut solid, for Algorithm E."""

    curves: tuple
    hatching: tuple
    angle: HatchDecision
    pitch: float
    cut_area: float
    ribs: tuple = ()
    loops: tuple = ()
    clear: tuple = ()
    junctions: tuple = ()
    model: BRepModel | None = None
    tangent_curves: tuple = ()
    shape: object = None
    core: HiddenLineCore | None = None


def _on_a_wall(curve, removals) -> bool:
    """Whether ``curve`` is an edge of a removal's own walls: a line on the boundary of
    the removal's region."""
    if not isinstance(curve, Line):
        return False
    for removal in (r for r in removals if r.region is not None):
        u0, v0, u1, v1 = removal.region
        for fixed, along in ((0, (u0, u1)), (1, (v0, v1))):
            for value in along:
                if abs(curve.start[fixed] - value) < WALL_TOLERANCE_MM \
                        and abs(curve.end[fixed] - value) < WALL_TOLERANCE_MM:
                    return True
    return False


def _no_material() -> KernelError:
    return KernelError("the section plane cuts no material: choose a plane through the part")


def section_view(kernel: Kernel, spec: ViewSpec, removals, scale: float,
                 walls: str = "step") -> SectionView:
    """The sectional view of the solid seen along ``spec`` with ``removals`` taken away:
    the cut solid's visible lines (ISO 128-50 leaves hidden lines out of sections) and the
    cut faces hatched by 8.5 at the drawing's ``scale``. Ribs cut lengthwise (8.3.3) are
    left out of the hatching, and the lines where they meet the hatched material, hidden
    behind the cut face, are drawn continuous. The edges of regional removals' walls are
    an offset section's steps (``walls="step"``: not drawn, ISO 128-44) or a broken-out
    section's break (``"break"``: a thin line, ISO 128-20)."""
    cut = kernel.cut(spec, removals)
    loops, clear, junctions, ribs = [], [], [], []
    for plane in cut.planes:
        found = find_ribs(cut.model, spec, plane.depth, [list(loop) for loop in plane.loops]) \
            if plane.loops else None
        if found is not None:
            loops += [list(loop) for loop in plane.loops]
            clear += found.outline_loops()
            junctions += found.junction_lines()
            ribs += found.records()
    if not loops:
        raise _no_material()
    core = HiddenLineCore(cut.model)
    projected = core.project(spec, hidden=False)
    curves = []
    for curve in projected.curves:
        if _on_a_wall(curve, removals):
            if walls == "step":
                continue
            curve = replace(curve, kind=LineKind.THIN)
        curves.append(curve)
    angle = hatch_angle([c for c in curves if isinstance(c, Line)])
    section = SectionView(tuple(curves), (), angle, 0.0,
                          float(sum(p.area for p in cut.planes)), tuple(ribs),
                          tuple(map(tuple, loops)), tuple(map(tuple, clear)), tuple(junctions),
                          cut.model, tuple(projected.tangent_curves), cut.handle, core)
    return rehatched(section, scale)


def removed_section(kernel: Kernel, spec: ViewSpec, removals, scale: float) -> SectionView:
    """7.4's S5: the cut faces alone, outlined and hatched, with nothing behind them."""
    cut = kernel.cut_faces(spec, removals)
    loops = [loop for plane in cut.planes for loop in plane.loops]
    if not loops:
        raise _no_material()
    curves = tuple(c for loop in loops for c in loop)
    angle = hatch_angle([c for c in curves if isinstance(c, Line)])
    section = SectionView(curves, (), angle, 0.0, float(sum(p.area for p in cut.planes)), (),
                          tuple(map(tuple, loops)), shape=cut.handle)
    return rehatched(section, scale)


def rehatched(section: SectionView, scale: float, angle: HatchDecision | None = None,
              pitch: float | None = None) -> SectionView:
    """``section`` hatched for ``scale`` (8.5: the pitch is 5 % of the distance covered,
    rounded on the sheet), or at a given ``angle`` and ``pitch`` (model mm) so that every
    section of one part is hatched alike."""
    angle = angle or section.angle
    loops = [list(loop) for loop in section.loops]
    if pitch is None:
        pitch = hatch_pitch(hatch_extent(loops, angle.angle_deg), scale)
    hatching = hatch_lines(loops, angle.angle_deg, pitch, source="section",
                           clear=[list(loop) for loop in section.clear])
    return replace(section, hatching=tuple(hatching), angle=angle, pitch=pitch)
