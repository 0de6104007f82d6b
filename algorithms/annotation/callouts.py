"""The text of a dimension or a hole note as a draughtsman writes it: ISO 129-1:2022 by
default, ASME Y14.5-2018 as an option (thesis 11.5: a repeated feature is one callout).

Everything is made from numbers (sizes in mm, angles in degrees) and thread designations,
never from recognised features, so that the history, feature recognition and the tests
all write their callouts the same way. Each function returns a :class:`Callout`: the text
as printed, the values it states in order and how many features it stands for (the
``text``, ``values`` and ``count`` of REPORT-SCHEMA's ``dimensions``), and, for a
toleranced size, the text without its deviations and the two deviations apart, as
TechDraw's DrawViewDimension takes them (``FormatSpec``, ``OverTolerance``,
``UnderTolerance``).

Where the standards leave a choice (each an option of :class:`CalloutStyle`):

- numbers (ISO 129-1): no trailing zeros (``8``, ``8.5``, ``0.5``), a decimal point or
  comma; ASME Y14.5 writes millimetres the same way and inches with a fixed number of
  decimals and no zero before the point (``.315``, ``.500``); inches on an ISO sheet keep
  the zero and drop trailing zeros (``0.315``). Angles are never converted.
- a metric thread's coarse pitch is omitted, as ISO 965-1 and ISO 261 designate coarse
  threads (``M10-6H``); ``show_coarse_pitch`` writes it (``M10×1.5-6H``). A fine pitch is
  always written.
- deviations (ISO 129-1, ISO 286-1): both with the same number of decimals, a zero
  deviation as ``0`` without a sign (ASME Y14.5 in inches: ``+.000`` / ``-.000``);
  a fit as ``Ø20 H7``, ``show_fit_limits`` adds its limit deviations in parentheses.
- ISO writes the count and "by" as ``×`` (``4× Ø8``, ``2×45°``), ASME as ``X`` (``4X``,
  ``2 X 45°``, ``M10 X 1.25``); ISO's equal spacing is ``EQS``, ASME's ``EQSP``. The
  diameter sign is ``Ø`` (U+00D8, which every sheet font has) for ISO, ``∅`` (U+2205) for
  ASME; a note is one line, its parts separated by spaces (ASME stacks them on a drawing:
  the adapter may break the line at the spaces before a symbol).
- an angle's deviations are written in decimal degrees (``30° ±0.5°``), which ISO 129-1
  allows beside degrees and minutes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ..standards import fit_limits, general_tolerance, parse_thread

__all__ = [
    "MM_PER_INCH", "COUNTERBORE", "COUNTERSINK", "DEPTH", "THROUGH",
    "CalloutStyle", "DEFAULT_STYLE", "Tolerance", "Callout", "HoleNote",
    "format_number", "dimension_callout", "hole_callout", "thread_callout",
    "chamfer_callout",
]

MM_PER_INCH = 25.4
#: ISO 129-1:2022's hole symbols, which ASME Y14.5 shares (counterbore or spotface,
#: countersink, depth), and the word for a through hole.
COUNTERBORE, COUNTERSINK, DEPTH, THROUGH = "\u2334", "\u2335", "\u21a7", "THRU"


@dataclass(frozen=True)
class _Symbols:
    diameter: str
    times: str  # after a count: "4×"
    by: str  # between two values of one feature: "2×45°", "M10×1.25"
    equally_spaced: str


_SYMBOLS = {
    "iso": _Symbols("\u00d8", "\u00d7", "\u00d7", "EQS"),
    "asme": _Symbols("\u2205", "X", " X ", "EQSP"),
}
_KINDS = ("linear", "diameter", "radius", "angle")


@dataclass(frozen=True)
class CalloutStyle:
    """How callouts are written: ``standard`` "iso" (ISO 129-1:2022) or "asme" (ASME
    Y14.5-2018); ``units`` "mm" or "inch" (the sheet's; values are given in mm);
    ``decimal_sign`` "." or "," (ISO 129-1 allows both, ASME only the point); at most
    ``decimals`` decimals in mm, trailing zeros dropped; ``inch_decimals`` in inches (ASME
    writes exactly that many); ``show_coarse_pitch`` writes a coarse thread's pitch;
    ``show_fit_limits`` writes a fit's limit deviations after it.
    """

    standard: str = "iso"
    units: str = "mm"
    decimal_sign: str = "."
    decimals: int = 3
    inch_decimals: int = 3
    show_coarse_pitch: bool = False
    show_fit_limits: bool = False

    def __post_init__(self) -> None:
        if self.standard not in _SYMBOLS:
            raise ValueError(f"standard {self.standard!r}: use iso or asme")
        if self.units not in ("mm", "inch"):
            raise ValueError(f"units {self.units!r}: use mm or inch")
        if self.decimal_sign not in (".", ","):
            raise ValueError(f"decimal sign {self.decimal_sign!r}: use '.' or ','")
        if self.standard == "asme" and self.decimal_sign != ".":
            raise ValueError("ASME Y14.5 writes a decimal point, not a comma")
        for decimals in (self.decimals, self.inch_decimals):
            if not 0 <= decimals <= 6:
                raise ValueError(f"{decimals} decimals: use 0 to 6")

    @property
    def symbols(self) -> _Symbols:
        return _SYMBOLS[self.standard]


@dataclass(frozen=True)
class Tolerance:
    """The limit deviations of a size from its nominal value, mm (degrees for an angle),
    and the ISO 286 tolerance class they come from, or None: REPORT-SCHEMA's
    ``tolerance`` {upper, lower, fit}."""

    upper: float
    lower: float
    fit: str | None = None

    def __post_init__(self) -> None:
        if not self.upper >= self.lower:
            raise ValueError(f"upper deviation {self.upper!r} is below lower {self.lower!r}")

    @classmethod
    def plus_minus(cls, deviation: float) -> Tolerance:
        """A symmetric tolerance ±``deviation``."""
        return cls(abs(deviation), -abs(deviation))

    @classmethod
    def of_fit(cls, tolerance_class: str, nominal: float) -> Tolerance:
        """An ISO 286 tolerance class at a nominal size: ``of_fit("H7", 20)`` is
        +0.021/0."""
        lower, upper = fit_limits(tolerance_class, nominal)
        return cls(upper, lower, tolerance_class.strip())

    @classmethod
    def general(cls, value: float, tolerance_class: str = "m", table: str = "linear",
                leg_mm: float | None = None) -> Tolerance:
        """The ISO 2768-1 general tolerance of a size (``table`` "linear", "radius" for
        external radii and chamfer heights, "angle" by its shorter leg)."""
        return cls.plus_minus(general_tolerance(value, tolerance_class, table, leg_mm))

    @property
    def symmetric(self) -> bool:
        return self.fit is None and self.upper > 0.0 and math.isclose(self.upper, -self.lower)

    def as_report(self) -> dict:
        return {"upper": self.upper, "lower": self.lower, "fit": self.fit}


@dataclass(frozen=True)
class Callout:
    """One annotation as a reader sees it: ``text`` as printed, tolerance included;
    ``values`` every (kind, value) it states, in order, mm or degrees whatever the sheet
    prints; ``count`` the features it stands for; ``unit`` "mm", "inch" or "deg" (what the
    sheet prints for the first value); ``main`` the text without its deviations and
    ``upper_text`` / ``lower_text`` the deviations (TechDraw's FormatSpec, OverTolerance,
    UnderTolerance), None without a tolerance (``main`` is then the text itself);
    ``reference`` for an auxiliary dimension."""

    text: str
    values: tuple[tuple[str, float], ...]
    count: int = 1
    unit: str = "mm"
    main: str = ""
    upper_text: str | None = None
    lower_text: str | None = None
    tolerance: Tolerance | None = None
    reference: bool = False

    def __post_init__(self) -> None:
        if not self.main:
            object.__setattr__(self, "main", self.text)

    @property
    def kind(self) -> str:
        return self.values[0][0]

    @property
    def value(self) -> float:
        return self.values[0][1]

    def as_report(self) -> dict:
        """The keys of REPORT-SCHEMA's ``dimensions`` entry this callout fills."""
        return {"kind": self.kind, "value": self.value,
                "values": [{"kind": kind, "value": value} for kind, value in self.values],
                "count": self.count, "text": self.text, "unit": self.unit,
                "tolerance": self.tolerance.as_report() if self.tolerance else None,
                "reference": self.reference}


@dataclass(frozen=True)
class HoleNote:
    """A hole (or ``count`` equal ones) as its note states it, mm and degrees: diameter;
    ``through`` or a ``depth`` (neither: the depth is shown elsewhere); a counterbore
    (diameter and depth) or a countersink (diameter and included angle); ``equally_spaced``
    for holes equally spaced on a pitch circle."""

    diameter: float
    count: int = 1
    through: bool = False
    depth: float | None = None
    counterbore_diameter: float | None = None
    counterbore_depth: float | None = None
    countersink_diameter: float | None = None
    countersink_angle: float | None = None
    equally_spaced: bool = False

    def __post_init__(self) -> None:
        if self.through and self.depth is not None:
            raise ValueError("a hole is either through or of a depth, not both")
        if (self.counterbore_diameter is None) != (self.counterbore_depth is None):
            raise ValueError("a counterbore needs its diameter and its depth")
        if (self.countersink_diameter is None) != (self.countersink_angle is None):
            raise ValueError("a countersink needs its diameter and its angle")
        if self.counterbore_diameter is not None and self.countersink_diameter is not None:
            raise ValueError("a hole has a counterbore or a countersink, not both")
        if self.count < 1:
            raise ValueError(f"a hole note stands for at least one hole, not {self.count}")


#: ISO 129-1:2022 in millimetres, decimal point.
DEFAULT_STYLE = CalloutStyle()


def _trimmed(value: float, decimals: int) -> str:
    """``value`` rounded to ``decimals`` without trailing zeros (ISO 129-1)."""
    text = f"{round(value, decimals):.{decimals}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def format_number(value: float, style: CalloutStyle = DEFAULT_STYLE, kind: str = "linear") -> str:
    """A size (``value`` in mm) or an angle (``kind`` "angle", degrees) as the sheet
    prints it, without sign or symbol: ISO 129-1 ``8``, ``8.5``, ``0.5``; inches
    ASME Y14.5 ``.315``, on an ISO sheet ``0.315``.

    >>> format_number(8.0), format_number(8.0, CalloutStyle("asme", "inch"))
    ('8', '.315')
    """
    if kind == "angle" or style.units == "mm":
        text = _trimmed(value, style.decimals)
    elif style.standard == "asme":
        text = f"{value / MM_PER_INCH:.{style.inch_decimals}f}"
        text = text.replace("0.", ".", 1) if text.lstrip("-").startswith("0.") else text
    else:
        text = _trimmed(value / MM_PER_INCH, style.inch_decimals)
    return text.replace(".", style.decimal_sign)


def _decimals_of(text: str, style: CalloutStyle) -> int:
    return len(text.partition(style.decimal_sign)[2])


def _deviation_texts(tolerance: Tolerance, style: CalloutStyle,
                     kind: str) -> tuple[str, str]:
    """The upper and lower deviations with their signs, both with the same number of
    decimals, a zero as ``0`` (ISO 129-1; ASME Y14.5 in mm) or, in ASME inches, with
    the other's decimals and the sign of its side (ASME Y14.5 in inches: ``+.005/-.000``)."""
    deviations = (tolerance.upper, tolerance.lower)
    magnitudes = [format_number(abs(d), style, kind) for d in deviations]
    decimals = max(_decimals_of(text, style) for text in magnitudes)
    signed_zero = style.standard == "asme" and style.units == "inch" and kind != "angle"
    unit = "°" if kind == "angle" else ""
    texts = []
    for deviation, magnitude, side in zip(deviations, magnitudes, "+-"):
        zero = not magnitude.strip("0" + style.decimal_sign)
        if zero and not signed_zero:
            texts.append("0")
            continue
        sign = side if zero else ("+" if deviation > 0 else "-")
        if _decimals_of(magnitude, style) < decimals:
            whole, _, fraction = magnitude.partition(style.decimal_sign)
            magnitude = whole + style.decimal_sign + fraction.ljust(decimals, "0")
        texts.append(sign + magnitude + unit)
    return texts[0], texts[1]


def _with_tolerance(main: str, tolerance: Tolerance | None,
                    style: CalloutStyle, kind: str) -> tuple[str, str, str | None, str | None]:
    """(text, main, upper, lower): ``main`` with its tolerance as ISO 129-1 / ISO 286-1
    write it, ``20 +0.1/-0.2``, ``20 ±0.1``, ``Ø20 H7`` or ``Ø20 H7 (+0.021/0)``."""
    if tolerance is None:
        return main, main, None, None
    upper, lower = _deviation_texts(tolerance, style, kind)
    if tolerance.fit is not None:
        main = f"{main} {tolerance.fit}"
        text = f"{main} ({upper}/{lower})" if style.show_fit_limits else main
    elif tolerance.symmetric:
        text = f"{main} \u00b1{upper[1:]}"
    else:
        text = f"{main} {upper}/{lower}"
    return text, main, upper, lower


def _count_prefix(count: int, style: CalloutStyle) -> str:
    """``4× `` (ISO 129-1) or ``4X `` (ASME Y14.5) before a repeated feature."""
    if count < 1:
        raise ValueError(f"a callout stands for at least one feature, not {count}")
    return f"{count}{style.symbols.times} " if count > 1 else ""


def _size_text(kind: str, value: float, style: CalloutStyle) -> str:
    number = format_number(value, style, kind)
    if kind == "diameter":
        return style.symbols.diameter + number
    if kind == "radius":
        return "R" + number
    if kind == "angle":
        return number + "°"
    return number


def dimension_callout(kind: str, value: float, style: CalloutStyle = DEFAULT_STYLE, *, count: int = 1,
                      tolerance: Tolerance | None = None,
                      reference: bool = False) -> Callout:
    """A size as ISO 129-1:2022 writes it: ``20``, ``Ø20``, ``R5``, ``30°`` (``kind``
    "linear", "diameter", "radius", "angle"; mm or degrees), repeated ``4× R3``, a
    reference (auxiliary) dimension in parentheses ``(120)``, which takes no tolerance
    (ISO 129-1), or toleranced ``20 ±0.1``, ``Ø20 H7``.

    >>> dimension_callout("radius", 3.0, count=4).text
    '4× R3'
    """
    if kind not in _KINDS:
        raise ValueError(f"dimension kind {kind!r}: use one of {', '.join(_KINDS)}")
    if reference and tolerance is not None:
        raise ValueError("a reference dimension is not toleranced (ISO 129-1)")
    main = _count_prefix(count, style) + _size_text(kind, value, style)
    if reference:
        main = f"({main})"
    text, main, upper, lower = _with_tolerance(main, tolerance, style, kind)
    unit = "deg" if kind == "angle" else style.units
    return Callout(text, ((kind, value),), count, unit, main, upper, lower, tolerance,
                   reference)


def hole_callout(note: HoleNote, style: CalloutStyle = DEFAULT_STYLE) -> Callout:
    """A hole note as ISO 129-1:2022 (with its hole symbols) writes it: ``4× Ø8 THRU``,
    ``Ø8 ↧12`` (blind), ``Ø18 THRU ⌴Ø30 ↧16`` (counterbore), ``Ø6 ⌵Ø12×90°``
    (countersink), ``6× Ø6 EQS`` (equally spaced on a pitch circle); ASME Y14.5
    ``4X ∅8 THRU``, ``⌵∅12 X 90°``, ``EQSP``.

    >>> hole_callout(HoleNote(18.0, through=True, counterbore_diameter=30.0,
    ...                       counterbore_depth=16.0)).text
    'Ø18 THRU ⌴Ø30 ↧16'
    """
    symbols = style.symbols
    words = [_count_prefix(note.count, style) + _size_text("diameter", note.diameter, style)]
    values: list[tuple[str, float]] = [("diameter", note.diameter)]
    if note.through:
        words.append(THROUGH)
    elif note.depth is not None:
        words.append(DEPTH + format_number(note.depth, style))
        values.append(("linear", note.depth))
    if note.counterbore_diameter is not None:
        words.append(COUNTERBORE + _size_text("diameter", note.counterbore_diameter, style)
                     + f" {DEPTH}" + format_number(note.counterbore_depth, style))
        values += [("diameter", note.counterbore_diameter),
                   ("linear", note.counterbore_depth)]
    if note.countersink_diameter is not None:
        words.append(COUNTERSINK + _size_text("diameter", note.countersink_diameter, style)
                     + symbols.by + _size_text("angle", note.countersink_angle, style))
        values += [("diameter", note.countersink_diameter),
                   ("angle", note.countersink_angle)]
    if note.equally_spaced:
        words.append(symbols.equally_spaced)
    text = " ".join(words)
    return Callout(text, tuple(values), note.count, style.units)


def thread_callout(designation: str, style: CalloutStyle = DEFAULT_STYLE, *, depth: float | None = None,
                   count: int = 1) -> Callout:
    """A metric thread as ISO 6410-1 and ISO 965-1 designate it, with its depth by ISO
    129-1's depth symbol: ``thread_callout("M10x1.5-6H", depth=15)`` is ``M10-6H ↧15``,
    or ``M10×1.5-6H ↧15`` with ``show_coarse_pitch``; a fine pitch is always written,
    ``M10×1.25``. The designation is metric whatever the sheet's units; the depth is not.

    >>> thread_callout("M10x1.25", count=2).text
    '2× M10×1.25'
    """
    thread_part, _, tolerance_class = designation.strip().partition("-")
    thread = parse_thread(thread_part)
    metric = replace(style, units="mm")
    text = _count_prefix(count, style) + "M" + format_number(thread.nominal, metric)
    values: list[tuple[str, float]] = [("diameter", thread.nominal)]
    if style.show_coarse_pitch or not thread.coarse:
        text += style.symbols.by + format_number(thread.pitch, metric)
        values.append(("linear", thread.pitch))
    if tolerance_class.strip():
        text += "-" + tolerance_class.strip()
    if depth is not None:
        text += f" {DEPTH}" + format_number(depth, style)
        values.append(("linear", depth))
    return Callout(text, tuple(values), count, style.units)


def chamfer_callout(length: float, angle: float = 45.0, style: CalloutStyle = DEFAULT_STYLE, *,
                    count: int = 1) -> Callout:
    """A chamfer by its length and angle, ISO 129-1:2022 ``2×45°`` (ASME Y14.5
    ``2 X 45°``), repeated ``4× 2×45°``.

    >>> chamfer_callout(2.0).text
    '2×45°'
    """
    text = (_count_prefix(count, style) + format_number(length, style) + style.symbols.by
            + _size_text("angle", angle, style))
    return Callout(text, (("linear", length), ("angle", angle)), count, style.units)
