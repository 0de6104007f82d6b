"""The drawing report: what was drawn, what was decided and on what evidence.

``report.json`` keeps its keys stable from issue to issue (later algorithms add keys,
never rename them): ``input``, ``solid``, ``sheet``, ``views``, ``dimensions``,
``timings_s``, ``warnings``. ``report.md`` says the same in words a draughtsman reads.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..drawing.primitives import Drawing, View
from ..standards import format_scale

__all__ = ["ViewDecision", "drawing_report", "report_markdown"]


@dataclass(frozen=True)
class ViewDecision:
    """Why a view is on the sheet, in words (``wording.view_decision`` words a view's
    record): the algorithm, its evidence, the choice, the rivals, and the record's code
    and parameters to word it again."""

    algorithm: str
    chosen: str
    sentence: str
    evidence: dict = field(default_factory=dict)
    alternatives: tuple[str, ...] = ()
    criterion: str = ""
    runner_up: str | None = None
    code: str | None = None
    parameters: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {
            "algorithm": self.algorithm,
            "criterion": self.criterion,
            "evidence": self.evidence,
            "chosen": self.chosen,
            "runner_up": self.runner_up,
            "alternatives": list(self.alternatives),
            "sentence": self.sentence,
            "code": self.code,
            "parameters": self.parameters,
        }


def _rounded(values, digits: int = 4) -> list[float]:
    return [round(float(v), digits) for v in values]


def _view_entry(view: View, decision: ViewDecision) -> dict:
    x0, y0, x1, y1 = view.sheet_bounds()
    return {
        "name": view.name,
        "kind": view.kind.value,
        "direction": _rounded(view.direction, 6),
        "up": _rounded(view.up, 6),
        "scale": view.scale,
        "sheet_position": _rounded(((x0 + x1) / 2, (y0 + y1) / 2), 3),
        "sheet_bounds": _rounded((x0, y0, x1, y1), 3),
        "origin_on_sheet": _rounded(view.position, 6),
        "curves": len(view.curves),
        "decision": decision.as_dict(),
    }


def drawing_report(input_name: str, solid: dict, drawing: Drawing,
                   decisions: dict[str, ViewDecision], timings_s: dict[str, float],
                   warnings: list[str], dimensions: list[dict] | None = None) -> dict:
    """The report.json record of one drawing.

    ``solid`` holds ``faces``, ``edges``, ``volume``, ``bbox`` and may add more (the
    validation); ``decisions`` maps each view name to its :class:`ViewDecision`;
    ``dimensions`` are the entries of :func:`.dimension_report.dimension_entries`.

    A view's ``sheet_bounds`` is the box of everything drawn in it (its lines, centre
    lines, cutting planes, viewing arrows and hatching; not its dimensions or title) and
    ``sheet_position`` that box's centre, so a centre line running further past one side
    of the part than the other, or a cutting plane's arrow, moves it off the part's own
    centre. ``origin_on_sheet`` is exact: where the model origin projects to, so that a
    model point P lies at ``origin_on_sheet + scale * (P·x, P·up)`` with ``x = up ×
    direction``. All in sheet mm from the sheet's bottom-left corner, y up.
    """
    return {
        "input": input_name,
        "solid": solid,
        "sheet": {
            "size": drawing.sheet.size,
            "scale": drawing.title_block.scale,
            "scale_text": format_scale(drawing.title_block.scale),
            "projection": drawing.title_block.projection.value,
            "frame": _rounded(drawing.sheet.frame(), 3),
            "title_block": _rounded(drawing.sheet.title_block(), 3),
        },
        "views": [_view_entry(v, decisions[v.name]) for v in drawing.views],
        "dimensions": list(dimensions or ()),
        "timings_s": {k: round(v, 4) for k, v in timings_s.items()},
        "warnings": list(warnings),
    }


def report_markdown(report: dict) -> str:
    """The report in words: the part, the sheet, each view and why, the warnings."""
    solid, sheet = report["solid"], report["sheet"]
    method = "first-angle" if sheet["projection"] == "first" else "third-angle"
    lines = [
        f"# Drawing of {report['input']}",
        "",
        f"Solid: {solid['faces']} faces, {solid['edges']} edges, volume "
        f"{solid['volume']:.1f} mm³, size "
        + " x ".join(f"{hi - lo:.1f}" for lo, hi in zip(solid["bbox"][:3], solid["bbox"][3:]))
        + " mm.",
        "",
        f"Sheet {sheet['size']} at {sheet['scale_text']}, {method} projection."
        + (f" {sheet['enlarged']['sentence'][0].upper()}{sheet['enlarged']['sentence'][1:]}."
           if sheet.get("enlarged") else ""),
        "",
        "## Views",
        "",
    ]
    for view in report["views"]:
        decision = view["decision"]
        lines.append(
            f"- **{view['name']}** ({view['kind']}, {format_scale(view['scale'])}), seen from "
            f"({', '.join(f'{c:g}' for c in view['direction'])}): {decision['sentence']}"
        )
        if "hlr" in view:
            lines.append(f"  Lines: {_hlr_sentence(view['hlr'])}")
        if "section" in view:
            verdict = "a section is called for" if view["section"]["section"] else "no section"
            lines.append(f"  Algorithm D ({view['section']['mode']}): {verdict}; "
                         f"{view['section']['steps'][-1]}.")
        if "sectional_view" in view:
            lines += _section_lines(view["sectional_view"])
        if decision.get("criterion"):
            runner_up = f"; runner-up {decision['runner_up']}" if decision.get("runner_up") else ""
            lines.append(f"  Decided by {decision['algorithm']}: {decision['criterion']}"
                         f"{runner_up}.")
    selection = report.get("view_selection") or {}
    for rejected in selection.get("rejected", []):
        lines.append(f"- Not drawn: a view along {rejected['arrow']} ({rejected['rule']}).")
    if selection.get("parallel_sets"):
        lines += ["", "Sets of parallel surfaces (Table 6.4), most first:", ""]
        lines += [f"- {s['count']} normal to ({', '.join(f'{c:g}' for c in s['direction'])})"
                  f": {', '.join(s['faces'])}" for s in selection["parallel_sets"]]
    lines += ["", "## Dimensions", ""] + _dimension_lines(report)
    if report.get("legibility"):
        lines += ["", "## Legibility", "", _legibility_line(report["legibility"])]
        lines += _placement_lines(report.get("dimensions") or [])
    lines += ["", "## Warnings", ""]
    lines += [f"- {w}" for w in report["warnings"]] or ["None."]
    lines += ["", "## Timings", ""]
    lines += [f"- {name}: {seconds:.3f} s" for name, seconds in report["timings_s"].items()]
    return "\n".join(lines) + "\n"


def _section_lines(section: dict) -> list[str]:
    """A sectional view in words: its title and plane, Algorithm E, hatching, ribs."""
    hatching = section["hatching"]
    depths = ", ".join(f"{d:g}" for d in dict.fromkeys(r["depth"] for r in section["removals"]))
    lines = [f"  {section['label']} ({section['role']}), cutting plane on the "
             f"{section['parent']} view at depth {depths}; hatched at "
             f"{hatching['angle_deg']:g} degrees ({hatching['view_class']}), pitch "
             f"{hatching.get('pitch_on_sheet_mm', hatching['pitch_mm']):g} mm on the sheet "
             f"({hatching['lines']} lines)."]
    if section.get("algorithm_e"):
        lines.append(f"  Algorithm E: {section['algorithm_e']['sentence']}.")
    ribs = [r for r in section.get("ribs", []) if r.get("rib")]
    if ribs:
        lines.append(f"  Ribs cut lengthwise, left unhatched (8.3.3): "
                     f"{', '.join(r['face'] for r in ribs)}.")
    return lines


def _hlr_sentence(hlr: dict) -> str:
    """Where a view's lines came from and how well our core agreed with TechDraw's."""
    source = "SuperModel's hidden-line core" if hlr.get("drawn") == "ours" \
        else "TechDraw's projection"
    if hlr.get("skipped"):
        return f"{source} ({hlr['skipped']})."
    parts = []
    for kind in ("visible", "hidden"):
        shares = hlr.get(kind) or {}
        known = [v for v in shares.values() if v is not None]
        if known:
            parts.append(f"{kind} {100 * min(known):.1f}%")
    agreement = f"; our core and TechDraw agree on {', '.join(parts)} of the length" \
        if parts else ""
    why = hlr.get("drawn_because")
    because = f" Why: {why['sentence']}." if why else ""
    return f"{source}{agreement} (within {hlr.get('tolerance_mm', 0.05)} mm).{because}"


def _dimension_lines(report: dict) -> list[str]:
    """report.md's Dimensions section: every dimension and its reason, then the datums
    and the scheme's completeness."""
    entries = report.get("dimensions") or []
    if not entries:
        return ["None on this drawing."]
    lines = [f"- `{d['text']}` on {d['view']}: {d['reason']}"
             + (f" (from {d['source']['detail']})" if d["source"]["from"] == "history" else "")
             for d in entries]
    record = report.get("dimensioning") or {}
    if record:
        lines += ["", "Datums:", ""] + [f"- {d['why']}" for d in record["datums"]]
        lines.append("")
        lines.append("Every size and location is stated once." if record["complete"]
                     and not record["redundant"] else
                     "Undetermined: " + ("; ".join(record["undetermined"]) or "nothing")
                     + ". Stated twice: " + ("; ".join(record["redundant"]) or "nothing") + ".")
    return lines


#: How each placement strategy reads (thesis Figs. 10.4 and 4.10, ADR 0012).
_PLACEMENT_WORDS = {
    "S1": "inside the view without projection lines (S1)",
    "S2": "inside on one positive projection line (S2)",
    "S3": "inside on one negative projection line (S3)",
    "S4": "inside on two positive projection lines (S4)",
    "S5": "inside on two negative projection lines (S5)",
    "S6": "outside on two positive projection lines (S6)",
    "S7": "outside on two negative projection lines (S7)",
    "S8": "inside between projection lines of opposite signs (S8)",
    "diameter inside": "a diameter across its circle, text inside",
    "diameter outside": "a diameter across its circle, text outside",
    "radius inside": "a radius from its centre, text inside",
    "radius outside": "a radius from its centre, text outside",
    "leader": "a note on a leader",
    "arc": "an angle's arc on projection lines",
    "arc inside": "an angle's arc between its lines",
}


def _placement_lines(entries: list[dict]) -> list[str]:
    """How many dimensions each placement strategy placed."""
    counts: dict[str, int] = {}
    for entry in entries:
        if entry.get("placement"):
            counts[entry["placement"]] = counts.get(entry["placement"], 0) + 1
    if not counts:
        return []
    return ["", "Placed:", ""] + [f"- {n}: {_PLACEMENT_WORDS.get(k, k)}"
                                  for k, n in sorted(counts.items(), key=lambda kv: -kv[1])]


def _legibility_line(legibility: dict) -> str:
    """The sheet's legibility in one sentence."""
    gap = legibility.get("min_gap_mm")
    gap_text = f"; the closest parallel dimension lines are {gap:g} mm apart" if gap else ""
    if legibility["legible"]:
        return f"No text lies on another or under a line, no dimension line crosses another " \
               f"or the outline, every text is inside the frame{gap_text}."
    return (f"{legibility['text_overlaps']} text(s) overlap another, "
            f"{legibility['text_struck']} are crossed by a line, "
            f"{legibility['line_crossings']} dimension line(s) cross another, "
            f"{legibility['crossing_outlines']} cross the outline, "
            f"{legibility['off_frame']} text(s) are off the frame{gap_text}.")
