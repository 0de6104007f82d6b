"""The sections of one drawing: Algorithm D on each orthographic view, Algorithm E on each
section it calls for, and what they draw (thesis 7.3-7.4, 8.3.3, 8.5; ISO 128-40/-44/-50).

Of the views that call for a section, the one revealing most bores goes first; a bore
shown in section by one view no longer counts as hidden in the others (it is dimensioned
on the section), so a part is not sectioned twice for one feature. For each section,
Algorithm E looks at the cut model and picks a strategy from Table 7.1: S1 leaves the
section as it is; S2 steps the cutting plane back through the interface still hidden (an
offset section); S3 draws a second section on that interface's plane; S5 draws that
plane's cut faces alone, beside the view (a removed section); S6 breaks the material away
in front of the interface inside its extent (a broken-out section). Every section of the
part is hatched alike (ISO 128-50): at the angle and pitch decided for the first.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..decisions.records import D, DecisionRecord, E, record_dict
from ..decisions.section_strategies import (Interface, SectionStrategy, algorithm_e,
                                            faces_extent, interfaces, offset_step)
from ..decisions.sectioning import (SectionCut, SectionDecision, algorithm_d, cutting_profile,
                                    section_letters, section_parent)
from ..drawing.primitives import ViewKind
from ..drawing.views import ViewSpec, section_title
from ..kernel import Kernel, KernelError, Removal
from ..model.brep import BRepModel
from .views import SectionView, rehatched, removed_section, section_view

__all__ = ["DrawnSection", "SectionPlan", "plan_sections", "hatch_alike"]

#: A broken-out section's break stands this far (a share of the part's size in the view)
#: outside the hidden interface's extent.
BREAK_MARGIN_SHARE = 0.08


@dataclass(frozen=True)
class DrawnSection:
    """One sectional view to draw: its spec (kind SECTION), the view carrying its cutting
    plane, its letter, what is cut away, its lines and hatching, and the decisions."""

    spec: ViewSpec
    parent: str
    letter: str
    removals: tuple[Removal, ...]
    profile: tuple[tuple[float, float, float], ...]
    geometry: SectionView
    decision: SectionDecision
    strategy: SectionStrategy | None = None
    role: str = "section"   # or "offset", "broken-out", "additional", "removed"

    @property
    def label(self) -> str:
        return section_title(self.letter)

    def cut(self, scale: float) -> SectionCut:
        """The record the TechDraw page and our SVG share, hatching on the sheet."""
        n = tuple(map(float, self.spec.direction))
        planes = tuple((tuple(c * depth for c in n), n)
                       for depth in dict.fromkeys(r.depth for r in self.removals))
        return SectionCut(self.spec.name, self.parent, self.letter, planes, self.profile,
                          self.geometry.angle.angle_deg, self.geometry.pitch * scale,
                          self.role, any(r.get("rib") for r in self.geometry.ribs))

    def as_dict(self, scale: float | None = None) -> dict:
        """The record for report.json, decisions standing where their words go (the report
        words them); with the view's ``scale``, the pitch on the sheet."""
        sheet = {} if scale is None else {"pitch_on_sheet_mm": round(self.geometry.pitch * scale,
                                                                     4)}
        return {"view": self.spec.name, "role": self.role, "letter": self.letter,
                "label": self.label, "parent": self.parent,
                "removals": [r.as_dict() for r in self.removals],
                "hatching": {"angle_deg": self.geometry.angle.angle_deg,
                             "view_class": self.geometry.angle.view_class,
                             "sentence": self.geometry.angle,
                             **record_dict(self.geometry.angle),
                             "pitch_mm": round(self.geometry.pitch, 4), **sheet,
                             "lines": len(self.geometry.hatching)},
                "cut_area_mm2": round(self.geometry.cut_area, 3),
                "ribs": list(self.geometry.ribs),
                "algorithm_e": None if self.strategy is None else self.strategy.as_dict()}


@dataclass(frozen=True)
class SectionPlan:
    """The drawing's sections, the extra views they add (S3, S5), the decisions of
    Algorithm D by view, and what was not done."""

    sections: tuple[DrawnSection, ...] = ()
    decisions: dict[str, SectionDecision] = field(default_factory=dict)
    warnings: tuple[DecisionRecord, ...] = ()

    def by_view(self) -> dict[str, DrawnSection]:
        return {s.spec.name: s for s in self.sections}

    @property
    def extra_specs(self) -> list[ViewSpec]:
        return [s.spec for s in self.sections if s.spec.cell is None]


def plan_sections(kernel: Kernel, model: BRepModel, core, specs: list[ViewSpec],
                  face_classes: dict | None, taken_letters=(), online: bool = True,
                  asked: str | None = None) -> SectionPlan:
    """Algorithms D (``online`` or off-line, 7.3) and E (``asked``: a strategy the user
    wants where it can be carried out) for the drawing's orthographic ``specs`` (see the
    module doc)."""
    orthographic = [s for s in specs if s.cell is not None]
    decisions = _fewest_sections(model, core, orthographic, face_classes, online)
    sectioned = frozenset(n for n, d in decisions.items() if d.section)
    sections: list[DrawnSection] = []
    warnings: list[DecisionRecord] = []
    parents: dict[str, str] = {}
    for spec in orthographic:
        if spec.name not in sectioned:
            continue
        decision = decisions[spec.name]
        # A parent cut from this section itself is the last resort: TechDraw then draws
        # the section from our cut solid.
        allowed = [o for o in orthographic if not _carries(o.name, spec.name, parents)]
        parent = section_parent(spec, allowed, sectioned=sectioned) \
            or section_parent(spec, orthographic, sectioned=sectioned)
        if parent is None:
            warnings.append(DecisionRecord(D.NOT_DRAWN_NO_PARENT, {"view": spec.name}))
            continue
        try:
            sections += _sections_for(kernel, model, spec, parent, allowed, sectioned,
                                      decision, face_classes, asked)
        except KernelError as error:
            warnings.append(DecisionRecord(D.NOT_DRAWN_FAILED, {"view": spec.name,
                                                                "error": str(error)}))
            continue
        parents[spec.name] = parent.name
    letters = section_letters(len(sections), taken_letters)
    return SectionPlan(tuple(_lettered(s, letter) for s, letter in zip(sections, letters)),
                       decisions, tuple(warnings))


def _fewest_sections(model, core, orthographic, face_classes,
                     online: bool) -> dict[str, SectionDecision]:
    """Algorithm D on every view, the sections taken one at a time: the one that reveals
    most bores not yet shown first (ties in the drawing's order), then D again on the
    others without them, until none calls for a section: one bore, one section."""
    shown: frozenset = frozenset()
    decided: dict[str, SectionDecision] = {}
    while True:
        pending = {s.name: algorithm_d(model, core, s, face_classes, online, shown)
                   for s in orthographic if s.name not in decided}
        calling = [n for n, d in pending.items() if d.section]
        if not calling:
            decided.update(pending)
            return {s.name: decided[s.name] for s in orthographic}
        best = max(calling, key=lambda n: (len(set(pending[n].reveals) - shown),
                                           -list(pending).index(n)))
        decided[best] = pending[best]
        shown |= set(pending[best].reveals)


def _carries(view: str, section: str, parents: dict[str, str]) -> bool:
    """Whether ``view`` is ``section`` or, through the views carrying cutting planes,
    depends on it: TechDraw builds a section from its parent view, so none may be its own."""
    seen = set()
    while view not in seen:
        if view == section:
            return True
        seen.add(view)
        if view not in parents:
            return False
        view = parents[view]
    return False


def _lettered(section: DrawnSection, letter: str) -> DrawnSection:
    if section.spec.cell is not None:
        return replace(section, letter=letter)
    spec = replace(section.spec, name=f"Section {letter}-{letter}")
    return replace(section, letter=letter, spec=spec)


def _sections_for(kernel, model, spec, parent, orthographic, sectioned, decision,
                  face_classes, asked):
    """The section Algorithm D decided on, and what Algorithm E adds to it."""
    n = np.asarray(spec.direction, dtype=float)
    depth = float(np.dot(decision.plane_point, n))
    removals = (Removal(depth),)
    main_spec = replace(spec, kind=ViewKind.SECTION)
    geometry = section_view(kernel, main_spec, removals, scale=1.0)
    found = interfaces(model, geometry.model, geometry.core, main_spec, face_classes,
                       decision.reveals, depth)
    hidden = [i for i in found if not i.clear]
    revealed = [faces_extent(model, main_spec, [f]) for f in decision.reveals]
    second = max(hidden, key=lambda i: (i.nodes - i.visible, i.depth)) if hidden else None
    infeasible = _infeasible(model, main_spec, hidden, revealed, second, orthographic,
                             sectioned)
    strategy = algorithm_e(found, infeasible, asked)
    points = np.asarray([v.point for v in model.vertices], dtype=float)
    section = DrawnSection(main_spec, parent.name, "", removals,
                           cutting_profile(main_spec, parent, points, list(removals)),
                           geometry, decision, strategy)
    try:
        return _carry_out(kernel, model, section, parent, second, revealed, points,
                          orthographic, sectioned)
    except KernelError as error:
        failed = replace(strategy, failure=DecisionRecord(E.NOT_CARRIED_OUT,
                                                          {"error": str(error)}))
        return [replace(section, strategy=failed)]


def _carry_out(kernel, model, section, parent, second, revealed, points, orthographic,
               sectioned):
    """The views Algorithm E's strategy draws for ``section``."""
    strategy = section.strategy.strategy
    if strategy == "S1":
        return [section]
    if strategy == "S2":
        return [_offset(kernel, section, second, revealed, points, orthographic, sectioned)]
    if strategy == "S6":
        return [_broken_out(kernel, model, section, second)]
    main_spec = section.spec
    extra_removals = (Removal(second.depth),)
    extra_spec = replace(main_spec, name="Section 2", cell=None)
    role = "additional" if strategy == "S3" else "removed"
    make = section_view if role == "additional" else removed_section
    extra = DrawnSection(extra_spec, section.parent, "", extra_removals,
                         cutting_profile(main_spec, parent, points, list(extra_removals)),
                         make(kernel, extra_spec, extra_removals, scale=1.0), section.decision,
                         None, role)
    return [section, extra]


def _infeasible(model, spec, hidden: list[Interface], revealed, second, orthographic,
                sectioned):
    """Why S2, S3, S5, S6 cannot be carried out here (7.4), by strategy."""
    if not hidden:
        return {s: DecisionRecord(E.NO_INTERFACE_HIDDEN) for s in ("S2", "S3", "S5", "S6")}
    why = {}
    if not revealed:
        why["S2"] = DecisionRecord(E.NOTHING_TO_STEP_FROM)
    else:
        step = offset_step(revealed, [second.extent])
        if step is None:
            why["S2"] = DecisionRecord(E.INTERFACES_OVERLAP)
        else:
            along = spec.right if step[0] == 0 else spec.up
            if section_parent(spec, orthographic, along, sectioned) is None:
                why["S2"] = DecisionRecord(E.NO_VIEW_SEES_STEP)
    if any(_overlap(_widened(second.extent, model, spec), r) for r in revealed):
        why["S6"] = DecisionRecord(E.BREAK_TAKES_REVEALED)
    return why


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _widened(extent, model: BRepModel, spec: ViewSpec):
    seen = spec.project(np.asarray([v.point for v in model.vertices], dtype=float))
    margin = BREAK_MARGIN_SHARE * float(max(np.ptp(seen[:, 0]), np.ptp(seen[:, 1])))
    return (extent[0] - margin, extent[1] - margin, extent[2] + margin, extent[3] + margin)


def _offset(kernel, section: DrawnSection, second: Interface, revealed, points, orthographic,
            sectioned):
    """S2: the cutting plane steps back to ``second``'s plane beyond the line that parts
    it from the revealed interfaces."""
    spec = section.spec
    axis, position, revealed_low = offset_step(revealed, [second.extent])
    far = 1e6
    low = (-far, -far, position, far) if axis == 0 else (-far, -far, far, position)
    high = (position, -far, far, far) if axis == 0 else (-far, position, far, far)
    first, other = (low, high) if revealed_low else (high, low)
    removals = (Removal(section.removals[0].depth, first), Removal(second.depth, other))
    along = spec.right if axis == 0 else spec.up
    parent = section_parent(spec, orthographic, along, sectioned)
    profile = cutting_profile(spec, parent, points, list(removals), (axis, position))
    return replace(section, removals=removals, parent=parent.name, profile=profile,
                   geometry=section_view(kernel, spec, removals, scale=1.0), role="offset")


def _broken_out(kernel, model, section: DrawnSection, second: Interface) -> DrawnSection:
    """S6: inside a break a little wider than ``second``, the cut goes to ``second``'s
    plane: deeper where it lies behind the first plane (more is taken away there), less
    deep where it lies in front (the first plane's cut then stops at the break)."""
    u0, v0, u1, v1 = region = _widened(second.extent, model, section.spec)
    first = section.removals[0].depth
    if second.depth < first:
        removals = section.removals + (Removal(second.depth, region),)
    else:
        far = 1e6
        around = ((-far, -far, u0, far), (u1, -far, far, far), (u0, -far, u1, v0),
                  (u0, v1, u1, far))
        removals = tuple(Removal(first, r) for r in around) + (Removal(second.depth, region),)
    return replace(section, removals=removals, role="broken-out",
                   geometry=section_view(kernel, section.spec, removals, scale=1.0,
                                         walls="break"))


def hatch_alike(plan: SectionPlan, scale: float) -> SectionPlan:
    """Every section hatched at ``scale`` with the first section's angle and pitch
    (ISO 128-50: one part is hatched alike in every section)."""
    if not plan.sections:
        return plan
    first = rehatched(plan.sections[0].geometry, scale)
    return replace(plan, sections=tuple(
        replace(s, geometry=rehatched(s.geometry, scale, first.angle, first.pitch))
        for s in plan.sections))
