"""The lines of one view: our hidden-line core, checked against the kernel's projection.

Every view is projected twice, by our core (``algorithms.hidden_lines.core``, thesis 8.2) and
by the kernel (TechDraw's ``projectEx`` in FreeCAD: :meth:`algorithms.kernel.Kernel.project`),
and the lines a drawing would show compared length for length
(within 0.05 mm at 1:1): both sets first go through the merge of superposed lines (8.3.1),
because the two projections differ most in which hidden duplicates they keep under visible
outlines, and no drawing shows those. Which one is drawn is decided by
:mod:`algorithms.decisions.line_policy` (where they disagree, the independent oracle
judges both); this module holds what it compares them with.
"""
from __future__ import annotations

from ..drawing.primitives import LineKind
from .agreement import agreement
from .clarification import merge_superposed, remove_covered

__all__ = ["as_drawn", "agreement_shares", "off_other_lines", "TOLERANCE_MM"]

TOLERANCE_MM = 0.05


def as_drawn(ours: list, tangent: list, *others: list | None) -> tuple[list, ...]:
    """Our curves and other projections', as a drawing compares them: superposed lines
    merged (8.3.1) in all, and the others' lines left out where they lie only on our
    tangent edges. OCCT calls a tangent edge sharp unless the shape records its continuity
    (booleans of tangent faces do not), but a drawing leaves tangent edges out. An other
    that is None stays None."""
    tangent_only = off_other_lines(tangent, ours)
    drawn = [None if other is None else merge_superposed(
        remove_covered(other, tangent_only, TOLERANCE_MM), TOLERANCE_MM)[0] for other in others]
    return (merge_superposed(ours, TOLERANCE_MM)[0], *drawn)


def off_other_lines(tangent: list, others: list) -> list:
    """The parts of tangent edges' spans that lie on none of ``others``: where a line on
    a tangent edge is one a drawing leaves out."""
    return remove_covered(tangent, others, TOLERANCE_MM, same_kind=False)


def agreement_shares(ours, theirs, kind: LineKind) -> dict:
    """The share of ours within the tolerance of theirs and the other way, of ``kind``."""
    result = agreement(ours, theirs, kind, TOLERANCE_MM)
    return {"ours_in_theirs": _share(result.a_in_b), "theirs_in_ours": _share(result.b_in_a)}


def _share(coverage) -> float | None:
    """The share, or None when there is too little length (ten tolerances) to judge by:
    a 0.02 mm remnant must not decide a view."""
    return None if coverage.total_length < 10 * TOLERANCE_MM else round(coverage.share, 6)
