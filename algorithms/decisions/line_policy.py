"""Whose lines a view is drawn with (8.2): ours unless the oracle finds ours wrong where
the kernel's are right (issue 15, ADR 0013).

:func:`own_or_techdraw` projects each view twice, by our core and by the kernel
(TechDraw's ``projectEx``), and compares them as a drawing shows them
(:func:`algorithms.hidden_lines.view_lines.as_drawn`). Agreement between the two
(:mod:`algorithms.hidden_lines.agreement`) says whether they
differ, not which one is right. Where they agree to ``AGREEMENT_NEEDED`` both ways ours
are drawn and the oracle is not asked (``CORE_AGREES``: it costs time, and two methods
sharing no code rarely make the same mistake). Where they differ, the independent oracle
(:mod:`algorithms.hidden_lines.oracle`, from the kernel's
:meth:`~algorithms.kernel.Kernel.oracle`) judges both as drawn, and :func:`choose_lines` decides:

- ours *pass* when the oracle confirms at least ``CONFIRMED_NEEDED`` of their visible and
  of their hidden length and they miss no more than ``MISSING_ALLOWED`` of the length they
  draw (hidden lines count only in views drawn with them); the same for the kernel's;
- ours are drawn when they pass (``ORACLE_CONFIRMS_CORE``); the kernel's when they pass
  and ours do not (``ORACLE_PREFERS_KERNEL``); when neither passes, the less wrong, ours
  on a tie (``ORACLE_FAULTS_BOTH_OURS_LESS`` or ``ORACLE_FAULTS_BOTH_KERNEL_LESS``).
- Without an oracle's word (the kernel offers none, or it failed on the view) the kernel's
  are drawn wherever the two disagree (``CORE_DISAGREES``), as before the oracle.

"Wrong" is the length the oracle does not confirm plus the length it finds missing. The
view's record (report.json's ``views[].hlr``) keeps the agreement, the oracle's verdicts
and every time; the decision says which was drawn and why. Algorithm F (8.3) runs on our
lines once the scale is known (:func:`clarified`).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, replace

from ..drawing.primitives import LineKind
from ..drawing.views import ViewSpec
from ..hidden_lines.clarification import Continuity, clarify, edge_continuity, remove_covered
from ..hidden_lines.core import HiddenLineCore
from ..hidden_lines.oracle import ProjectionVerdict
from ..hidden_lines.view_lines import TOLERANCE_MM, agreement_shares, as_drawn, off_other_lines
from ..kernel import Kernel
from ..model.brep import BRepModel
from .records import DecisionRecord, Lines

__all__ = ["AGREEMENT_NEEDED", "CONFIRMED_NEEDED", "MISSING_ALLOWED", "MISSING_FLOOR_MM",
           "Judged", "choose_lines", "own_or_techdraw", "ViewLines", "TimeBudget",
           "clarified", "TIME_BUDGET_S", "ORACLE_BUDGET_S"]

#: Ours are drawn without asking the oracle where they and the kernel's agree this well.
AGREEMENT_NEEDED = 0.995
#: The share of a projection's visible and of its hidden length the oracle must confirm.
CONFIRMED_NEEDED = 0.995
#: The length a projection may miss, as a share of the length it draws ...
MISSING_ALLOWED = 0.005
#: ... and at least this (mm): ten tolerances, so that a corner within the tolerance of two
#: lines cannot fault a small view.
MISSING_FLOOR_MM = 0.5


#: Seconds our core may spend on one drawing (its set-up and every view). On the corpus it
#: needs well under a second per view (tests/bench/hlr.py), but a model of thousands of
#: B-spline faces could take longer: beyond this budget the remaining views are drawn
#: from TechDraw's projection and say so.
TIME_BUDGET_S = 8.0


#: Seconds the oracle may spend on one drawing (its mesh and every view it judges). Its
#: mesh is finer than the core's, so its first view costs most: 13 s on the caster
#: cover, 29 s of set-up on the 50-hole plate. Beyond it, views that disagree are drawn
#: from TechDraw's projection as before the oracle, and say so.
ORACLE_BUDGET_S = 30.0


class TimeBudget:
    """Seconds left for our core in one drawing."""

    def __init__(self, seconds: float = TIME_BUDGET_S):
        self.seconds = seconds
        self.left = seconds

    def spend(self, seconds: float) -> None:
        self.left -= seconds


@dataclass(frozen=True)
class ViewLines:
    """The curves chosen for a view, where they came from, and the record for the report;
    ``decision`` says whose lines are drawn and why (None for a section's);
    ``warnings`` are the kernel's own. ``tangent_curves`` are our core's spans of tangent
    edges and, where the kernel's curves are drawn, ``ours`` our core's other curves: they
    tell which of the kernel's lines lie on tangent edges (:func:`clarified`)."""

    curves: tuple
    source: str
    record: dict
    warnings: tuple[str, ...] = ()
    tangent_curves: tuple = ()
    decision: DecisionRecord | None = None
    ours: tuple = ()


@dataclass(frozen=True)
class Judged:
    """The oracle's verdict on one projection, read against the bars."""

    verdict: ProjectionVerdict
    with_hidden: bool

    @property
    def missing(self) -> float:
        """The length missed, hidden lines only where the view draws them."""
        v = self.verdict
        return v.missing if self.with_hidden else v.missing_visible

    @property
    def wrong(self) -> float:
        """Drawn length the oracle does not confirm, plus the length missed."""
        v = self.verdict
        unconfirmed = v.visible_length - v.visible_confirmed
        if self.with_hidden:
            unconfirmed += v.hidden_length - v.hidden_confirmed
        return max(0.0, unconfirmed) + self.missing

    @property
    def passes(self) -> bool:
        v = self.verdict
        shares = [v.visible_correct] + ([v.hidden_correct] if self.with_hidden else [])
        drawn = v.visible_length + (v.hidden_length if self.with_hidden else 0.0)
        return all(s is None or s >= CONFIRMED_NEEDED for s in shares) \
            and self.missing <= max(MISSING_ALLOWED * drawn, MISSING_FLOOR_MM)

    def parameters(self, prefix: str) -> dict:
        """The figures the sentence quotes: the least confirmed share in percent (100 with
        nothing drawn), and the missing and wrong lengths in mm."""
        v = self.verdict
        shares = [v.visible_correct] + ([v.hidden_correct] if self.with_hidden else [])
        known = [s for s in shares if s is not None]
        return {f"{prefix}_confirmed": round(100.0 * min(known, default=1.0), 2),
                f"{prefix}_missing": round(self.missing, 2),
                f"{prefix}_wrong": round(self.wrong, 2)}


def choose_lines(view: str, agreement: float, ours: ProjectionVerdict | None,
                 kernel: ProjectionVerdict | None, with_hidden: bool,
                 oracle_error: str | None = None) -> DecisionRecord:
    """Whose lines ``view`` is drawn with, ours and the kernel's agreeing on ``agreement``
    (the least of the shares both ways); the record's evidence ``drawn`` is ``"ours"`` or
    ``"techdraw"``. ``ours`` and ``kernel`` are the oracle's verdicts, asked for only
    where they disagree (None without one, ``oracle_error`` saying why)."""
    parameters: dict = {"view": view, "percent": round(100.0 * agreement, 2)}
    if agreement >= AGREEMENT_NEEDED:
        return DecisionRecord(Lines.CORE_AGREES, parameters, {"drawn": "ours"})
    if ours is None or kernel is None:
        return DecisionRecord(Lines.CORE_DISAGREES, parameters,
                              {"drawn": "techdraw", "oracle_error": oracle_error})
    judged_ours, judged_kernel = Judged(ours, with_hidden), Judged(kernel, with_hidden)
    parameters.update(judged_ours.parameters("ours"))
    parameters.update(judged_kernel.parameters("kernel"))
    if judged_ours.passes:
        code, drawn = Lines.ORACLE_CONFIRMS_CORE, "ours"
    elif judged_kernel.passes:
        code, drawn = Lines.ORACLE_PREFERS_KERNEL, "techdraw"
    elif judged_ours.wrong <= judged_kernel.wrong:
        code, drawn = Lines.ORACLE_FAULTS_BOTH_OURS_LESS, "ours"
    else:
        code, drawn = Lines.ORACLE_FAULTS_BOTH_KERNEL_LESS, "techdraw"
    return DecisionRecord(code, parameters, {"drawn": drawn, "ours_pass": judged_ours.passes,
                                             "kernel_pass": judged_kernel.passes})


def own_or_techdraw(kernel: Kernel, core: HiddenLineCore, spec: ViewSpec, hidden: bool,
                    budget: TimeBudget, oracle_budget: TimeBudget | None = None) -> ViewLines:
    """Project ``spec`` both ways and choose (see the module docstring); our core spends
    ``budget``, the oracle ``oracle_budget`` (None: as long as it takes)."""
    started = time.perf_counter()
    theirs = kernel.project(spec, hidden)
    time_theirs = time.perf_counter() - started
    warnings = tuple([theirs.warning] if theirs.warning else [])
    if budget.left <= 0:
        record = {"time_ours_s": None, "time_projectex_s": round(time_theirs, 4),
                  "tolerance_mm": TOLERANCE_MM, "drawn": "techdraw",
                  "skipped": f"our core used up its {budget.seconds:.0f} s for this drawing"}
        decision = DecisionRecord(Lines.CORE_OUT_OF_BUDGET,
                                  {"seconds": budget.seconds, "views": spec.name})
        return ViewLines(tuple(theirs.curves), "techdraw", record, warnings, decision=decision)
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
        decision = DecisionRecord(Lines.CORE_FAILED, {"view": spec.name, "error": error})
        return ViewLines(tuple(theirs.curves), "techdraw", record, warnings, decision=decision)
    kinds = [("visible", LineKind.VISIBLE)] + ([("hidden", LineKind.HIDDEN)] if hidden else [])
    drawn_ours, drawn_theirs = as_drawn(ours, tangent, theirs.curves)
    for name, kind in kinds:
        record[name] = agreement_shares(drawn_ours, drawn_theirs, kind)
    shares = [v for name, _ in kinds for v in record[name].values() if v is not None]
    agreement = min(shares, default=1.0)
    verdicts, oracle_error = {}, None
    if agreement < AGREEMENT_NEEDED and oracle_budget is not None and oracle_budget.left <= 0:
        oracle_error = f"the oracle used up its {oracle_budget.seconds:.0f} s for this drawing"
        record["oracle"] = {"skipped": oracle_error}
    elif agreement < AGREEMENT_NEEDED:
        started = time.perf_counter()
        deadline = None if oracle_budget is None else time.monotonic() + oracle_budget.left
        verdicts, oracle_error = _judged(kernel, spec, drawn_ours, drawn_theirs, record,
                                         deadline)
        if oracle_budget is not None:
            oracle_budget.spend(time.perf_counter() - started)
    decision = choose_lines(spec.name, agreement, verdicts.get("ours"),
                            verdicts.get("techdraw"), hidden, oracle_error)
    record["drawn"] = decision.evidence["drawn"]
    if record["drawn"] == "techdraw":
        return ViewLines(tuple(theirs.curves), "techdraw", record, warnings, tuple(tangent),
                         decision, tuple(ours))
    return ViewLines(tuple(ours), "ours", record, warnings, tuple(tangent), decision)


def _judged(kernel: Kernel, spec: ViewSpec, drawn_ours: list, drawn_theirs: list,
            record: dict, deadline: float | None) -> tuple[dict, str | None]:
    """The oracle's verdicts on both projections as drawn (``record["oracle"]`` gets them
    and its time), or none and why (it failed, or ran past ``deadline``)."""
    started = time.perf_counter()
    try:
        oracle = kernel.oracle(spec, deadline)
        verdicts = {"ours": oracle.judge(drawn_ours), "techdraw": oracle.judge(drawn_theirs)}
    except Exception as failure:  # noqa: BLE001  (no verdict: the kernel's lines, say why)
        record["oracle"] = {"error": f"{type(failure).__name__}: {failure}"}
        return {}, record["oracle"]["error"]
    record["oracle"] = {**{name: v.as_dict() for name, v in verdicts.items()},
                        **oracle.figures(), "time_s": round(time.perf_counter() - started, 4)}
    return verdicts, None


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
    kept = remove_covered(list(lines.curves), off_other_lines(tangent, others),
                          TOLERANCE_MM, same_kind=False)
    result = clarify(kept, model, spec, scale)
    left_out = sum(c.length() for c in lines.curves) - sum(c.length() for c in kept)
    return replace(lines, curves=tuple(result.curves),
                   record={**lines.record, "clarification": result.counts(),
                           "tangent_left_out_mm": round(left_out, 3)})
