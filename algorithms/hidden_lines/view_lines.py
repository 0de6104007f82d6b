"""The lines of one view: our hidden-line core, checked against the kernel's projection.

Every view is projected twice, by our core (``algorithms.hidden_lines.core``, thesis 8.2) and
by the kernel (TechDraw's ``projectEx`` in FreeCAD: :meth:`algorithms.kernel.Kernel.project`),
and the lines a drawing would show compared length for length
(within 0.05 mm at 1:1): both sets first go through the merge of superposed lines (8.3.1),
because the two projections differ most in which hidden duplicates they keep under visible
outlines, and no drawing shows those. Our lines are drawn when they agree to 99.5% both
ways for visible and for hidden lines; otherwise TechDraw's are, and the record says why. Either way
the agreement and both times go into the report. Algorithm F (8.3) runs on the lines drawn,
ours or TechDraw's, once the scale is known (:func:`clarified`).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, replace

from ..drawing.primitives import LineKind
from ..drawing.views import ViewSpec
from ..kernel import Kernel
from ..model.brep import BRepModel
from .agreement import agreement
from .clarification import Continuity, clarify, edge_continuity, merge_superposed, remove_covered
from .core import HiddenLineCore

__all__ = ["ViewLines", "TimeBudget", "own_or_techdraw", "clarified", "as_drawn",
           "AGREEMENT_NEEDED",
           "TOLERANCE_MM", "TIME_BUDGET_S"]

AGREEMENT_NEEDED = 0.995
TOLERANCE_MM = 0.05
#: Seconds our core may spend on one drawing (its set-up and every view). On the corpus it
#: needs well under a second per view (tests/bench/hlr.py), but a model of thousands of
#: B-spline faces could take longer: beyond this budget the remaining views are drawn
#: from TechDraw's projection and say so.
TIME_BUDGET_S = 8.0


class TimeBudget:
    """Seconds left for our core in one drawing."""

    def __init__(self, seconds: float = TIME_BUDGET_S):
        self.seconds = seconds
        self.left = seconds

    def spend(self, seconds: float) -> None:
        self.left -= seconds


@dataclass(frozen=True)
class ViewLines:
    """The curves chosen for a view, where they came from, and the record for the report
    (why the kernel's lines were drawn is read from it: ``error``, ``skipped``, the shares);
    ``warnings`` are the kernel's own. ``tangent_curves`` are our core's spans of tangent
    edges and, where the kernel's curves are drawn, ``ours`` our core's other curves: they
    tell which of the kernel's lines lie on tangent edges (:func:`clarified`)."""

    curves: tuple
    source: str
    record: dict
    warnings: tuple[str, ...] = ()
    tangent_curves: tuple = ()
    ours: tuple = ()


def as_drawn(ours: list, tangent: list, *others: list | None) -> tuple[list, ...]:
    """Our curves and other projections', as a drawing compares them: superposed lines
    merged (8.3.1) in all, and the others' lines left out where they lie only on our
    tangent edges. OCCT calls a tangent edge sharp unless the shape records its continuity
    (booleans of tangent faces do not), but a drawing leaves tangent edges out. An other
    that is None stays None."""
    tangent_only = _off_other_lines(tangent, ours)
    drawn = [None if other is None else merge_superposed(
        remove_covered(other, tangent_only, TOLERANCE_MM), TOLERANCE_MM)[0] for other in others]
    return (merge_superposed(ours, TOLERANCE_MM)[0], *drawn)


def _off_other_lines(tangent: list, others: list) -> list:
    """The parts of tangent edges' spans that lie on none of ``others``: where a line on
    a tangent edge is one a drawing leaves out."""
    return remove_covered(tangent, others, TOLERANCE_MM, same_kind=False)


def _shares(ours, theirs, kind: LineKind) -> dict:
    result = agreement(ours, theirs, kind, TOLERANCE_MM)
    return {"ours_in_theirs": _share(result.a_in_b), "theirs_in_ours": _share(result.b_in_a)}


def _share(coverage) -> float | None:
    """The share, or None when there is too little length (ten tolerances) to judge by:
    a 0.02 mm remnant must not decide a view."""
    return None if coverage.total_length < 10 * TOLERANCE_MM else round(coverage.share, 6)


def own_or_techdraw(kernel: Kernel, core: HiddenLineCore, spec: ViewSpec, hidden: bool,
                    budget: TimeBudget) -> ViewLines:
    """Project ``spec`` both ways and choose (see the module docstring)."""
    started = time.perf_counter()
    theirs = kernel.project(spec, hidden)
    time_theirs = time.perf_counter() - started
    warnings = [theirs.warning] if theirs.warning else []
    if budget.left <= 0:
        record = {"time_ours_s": None, "time_projectex_s": round(time_theirs, 4),
                  "tolerance_mm": TOLERANCE_MM, "drawn": "techdraw",
                  "skipped": f"our core used up its {budget.seconds:.0f} s for this drawing"}
        return ViewLines(tuple(theirs.curves), "techdraw", record, tuple(warnings))
    started = time.perf_counter()
    try:
        result = core.project(spec, hidden)
        ours, tangent, error = list(result.curves), list(result.tangent_curves), None
    except Exception as failure:  # noqa: BLE001  (fall back to TechDraw, say why)
        ours, tangent, error = None, [], f"{type(failure).__name__}: {failure}"
    time_ours = time.perf_counter() - started
    budget.spend(time_ours)
    record = {"time_ours_s": round(time_ours, 4), "time_projectex_s": round(time_theirs, 4),
              "tolerance_mm": TOLERANCE_MM}
    if ours is None:
        record.update(drawn="techdraw", error=error)
        return ViewLines(tuple(theirs.curves), "techdraw", record, tuple(warnings))
    kinds = [("visible", LineKind.VISIBLE)] + ([("hidden", LineKind.HIDDEN)] if hidden else [])
    drawn_ours, drawn_theirs = as_drawn(ours, tangent, theirs.curves)
    for name, kind in kinds:
        record[name] = _shares(drawn_ours, drawn_theirs, kind)
    shares = [v for name, _ in kinds for v in record[name].values() if v is not None]
    agreed = all(v >= AGREEMENT_NEEDED for v in shares)
    record["drawn"] = "ours" if agreed else "techdraw"
    if not agreed:
        return ViewLines(tuple(theirs.curves), "techdraw", record, tuple(warnings),
                         tuple(tangent), tuple(ours))
    return ViewLines(tuple(ours), "ours", record, tuple(warnings), tuple(tangent))


def clarified(lines: ViewLines, model: BRepModel, spec: ViewSpec, scale: float) -> ViewLines:
    """Algorithm F at the view's scale on the lines drawn, whichever projection they come
    from, its counts in the record. The kernel's lines carry no edge names: those lying
    on a tangent edge (8.3: left out, whatever their visibility) are known by where they
    lie, on our core's spans of tangent edges off its other lines (their length left out
    in the record), and then merged as ours are (8.3.1: no hidden line under a visible
    one). A removed section's cut faces are drawn as they are."""
    if lines.source == "ours":
        result = clarify(list(lines.curves), model, spec, scale,
                         tangent_curves=list(lines.tangent_curves))
        return replace(lines, curves=tuple(result.curves),
                       record={**lines.record, "clarification": result.counts()})
    if lines.source != "techdraw":
        return lines
    continuity = edge_continuity(model)
    tangent, others = list(lines.tangent_curves), []
    for curve in lines.ours:
        is_tangent = continuity.get(curve.source or "") is Continuity.TANGENT
        (tangent if is_tangent else others).append(curve)
    kept = remove_covered(list(lines.curves),
                          _off_other_lines(tangent, others),
                          TOLERANCE_MM, same_kind=False)
    result = clarify(kept, model, spec, scale)
    left_out = sum(c.length() for c in lines.curves) - sum(c.length() for c in kept)
    return replace(lines, curves=tuple(result.curves),
                   record={**lines.record, "clarification": result.counts(),
                           "tangent_left_out_mm": round(left_out, 3)})
