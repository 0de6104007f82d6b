"""The drawing options a user or a company sets (thesis 11.5.1), checked once, here."""
from __future__ import annotations

from dataclasses import dataclass

from .drawing.primitives import Projection
from .standards import SHEET_SIZES, STANDARD_SCALES, format_scale

__all__ = ["DrawingOptions", "parse_scale"]


def parse_scale(text: str | float | None) -> float | None:
    """``"1:2" -> 0.5``, ``"2:1" -> 2.0``, ``0.5 -> 0.5``, ``None`` or ``"auto"`` -> None.

    Only ISO 5455 standard scales are accepted; the error lists them.
    """
    if text is None or text == "auto":
        return None
    if isinstance(text, str):
        try:
            sheet_part, model_part = (float(p) for p in text.split(":"))
            value = sheet_part / model_part
        except (ValueError, ZeroDivisionError):
            raise ValueError(f"scale {text!r} is not of the form 1:2 or 2:1") from None
    else:
        value = float(text)
    for standard in STANDARD_SCALES:
        if abs(standard - value) <= 1e-9 * standard:
            return standard
    allowed = ", ".join(format_scale(s) for s in STANDARD_SCALES)
    raise ValueError(f"scale {text!r} is not an ISO 5455 scale: use one of {allowed}")


@dataclass(frozen=True)
class DrawingOptions:
    """What the user may choose; every other decision is the algorithms'.

    ``projection`` "first" (ISO/BS 8888 default) or "third" (ASME); ``sheet`` None for
    automatic or "A4".."A0"; ``scale`` None for automatic or an ISO 5455 factor;
    ``hidden_lines`` shows hidden detail in orthographic views; ``pictorial`` adds an
    isometric view; ``title`` goes into the title block (the part's name by default);
    ``view_selection`` "B" (thesis Algorithm B) or "A" (Algorithm A, exact and costly);
    ``auxiliary_views`` lets Algorithm C add auxiliary views (thesis 11.5.1 turns them off);
    ``face_classes`` maps face names to function classes (thesis 4.5: "HardInterface",
    "Boundary", ...) for the rules that read them; ``sections`` lets Algorithm D draw
    sections (11.5.1's company option); ``section_mode`` is 7.3's "on-line" user (fast
    evidence, the default) or "off-line" (a full hidden-line run first);
    ``section_strategy`` asks Algorithm E for one of 7.4's strategies "S1".."S6" where it
    can be carried out; ``dimensions`` dimensions the drawing (Algorithm J), written to
    ``standard`` "iso" (ISO 129-1) or "asme" (ASME Y14.5) in ``units`` "mm" or "inch"
    (the report's values stay in mm).
    """

    projection: str = "first"
    sheet: str | None = None
    scale: float | None = None
    hidden_lines: bool = True
    pictorial: bool = True
    title: str | None = None
    view_selection: str = "B"
    auxiliary_views: bool = True
    face_classes: dict | None = None
    sections: bool = True
    section_mode: str = "on-line"
    section_strategy: str | None = None
    dimensions: bool = True
    standard: str = "iso"
    units: str = "mm"

    def __post_init__(self) -> None:
        if self.projection not in ("first", "third"):
            raise ValueError(
                f"projection {self.projection!r} is unknown: use 'first' (ISO) or 'third' (ASME)"
            )
        if self.sheet is not None and self.sheet not in SHEET_SIZES:
            raise ValueError(
                f"sheet {self.sheet!r} is unknown: use one of {', '.join(SHEET_SIZES)} or auto"
            )
        if self.view_selection not in ("A", "B"):
            raise ValueError(f"view selection {self.view_selection!r} is unknown: use 'B' "
                             "(Algorithm B, the default) or 'A' (exact, slower)")
        if self.section_mode not in ("on-line", "off-line"):
            raise ValueError(f"section mode {self.section_mode!r} is unknown: use 'on-line' "
                             "(the default) or 'off-line' (7.3)")
        if self.section_strategy not in (None, "S1", "S2", "S3", "S4", "S5", "S6"):
            raise ValueError(f"section strategy {self.section_strategy!r} is unknown: use "
                             "S1 to S6 (thesis 7.4)")
        if self.standard not in ("iso", "asme"):
            raise ValueError(f"dimensioning standard {self.standard!r} is unknown: use 'iso' "
                             "(ISO 129-1, the default) or 'asme' (ASME Y14.5)")
        if self.units not in ("mm", "inch"):
            raise ValueError(f"units {self.units!r} are unknown: use 'mm' (the default) or "
                             "'inch'")
        object.__setattr__(self, "scale", parse_scale(self.scale))

    @property
    def projection_method(self) -> Projection:
        return Projection.FIRST_ANGLE if self.projection == "first" else Projection.THIRD_ANGLE
