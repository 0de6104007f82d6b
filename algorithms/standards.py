"""The standards a drawing follows, each value written once: ISO 5455 scales, ISO 216 /
ISO 5457 sheets, ISO 128-20 lines, ISO 261 metric threads, ISO 286 limits and fits, ISO
2768-1 general tolerances.

The thesis lets the user reset the default scale (3.2); a draughtsman chooses it from the
ISO 5455 series, largest first, so that the views fit the sheet:
:func:`largest_standard_scale_at_most` turns a computed fit factor into a standard scale
and :func:`format_scale` writes it as the title block shows it. Lines are drawn in the
ISO 128-20 widths and types (8.3.2's thick and thin lines), threads by their ISO 261
designation (8.3.4), and hard interfaces get an ISO 286 fit (11.5's tolerance look-up):
:func:`standard_tolerance` and :func:`fit_limits`; every other size takes the ISO 2768-1
general tolerance of the class the title block states (:func:`general_tolerance`).

Nothing here imports the rest of the package.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

__all__ = [
    "STANDARD_SCALES", "format_scale", "largest_standard_scale_at_most",
    "SHEET_SIZES", "ISO_LINE_WIDTHS", "LINE_TYPE_ELEMENTS",
    "COARSE_PITCH", "THREAD_DEPTH_FACTOR", "TAPPING_DRILLS", "CLEARANCE_HOLES",
    "ThreadSpec", "parse_thread",
    "IT_GRADES", "FIT_LETTERS", "standard_tolerance", "fit_limits",
    "GENERAL_TOLERANCE_CLASSES", "general_tolerance", "general_tolerance_note",
]

#: ISO 5455 recommended scales, enlargement to reduction, as the factor sheet mm / model mm.
STANDARD_SCALES: tuple[float, ...] = (
    50.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01,
)

# Relative slack so that a fit factor computed as 0.49999999 still picks 1:2.
_TOLERANCE = 1e-9


def _format_ratio_number(value: float) -> str:
    """Write ``value`` without a trailing ``.0`` and with at most three decimals."""
    rounded = round(value, 3)
    if math.isclose(rounded, round(rounded)):
        return str(round(rounded))
    return f"{rounded:.3f}".rstrip("0").rstrip(".")


def format_scale(scale: float) -> str:
    """Write a scale factor the ISO 5455 way: ``2.0 -> "2:1"``, ``0.5 -> "1:2"``, ``1 -> "1:1"``.

    Non-standard factors are written with the same rule, e.g. ``0.4 -> "1:2.5"``.

    >>> format_scale(0.05)
    '1:20'
    """
    if not scale > 0.0 or math.isinf(scale):
        raise ValueError(f"a scale must be a positive finite factor, got {scale!r}")
    if scale >= 1.0 - _TOLERANCE:
        return f"{_format_ratio_number(scale)}:1"
    return f"1:{_format_ratio_number(1.0 / scale)}"


def largest_standard_scale_at_most(factor: float) -> float:
    """The largest ISO 5455 scale not above ``factor`` (a fit factor, sheet mm per model mm).

    Raises ValueError when ``factor`` is below the smallest standard scale (1:100), since
    then no standard scale lets the views fit.

    >>> largest_standard_scale_at_most(0.7)
    0.5
    """
    for scale in STANDARD_SCALES:
        if scale <= factor * (1.0 + _TOLERANCE):
            return scale
    raise ValueError(
        f"no ISO 5455 scale is at most {factor!r}; the smallest is "
        f"{format_scale(STANDARD_SCALES[-1])}"
    )


# ---------------------------------------------------------------------------------------
# Sheets and lines

#: ISO 216 A-series trimmed sheets (ISO 5457), landscape, (width, height) in mm, smallest
#: first.
SHEET_SIZES: dict[str, tuple[float, float]] = {
    "A4": (297.0, 210.0),
    "A3": (420.0, 297.0),
    "A2": (594.0, 420.0),
    "A1": (841.0, 594.0),
    "A0": (1189.0, 841.0),
}
#: ISO 128-20 line width series, mm, each sqrt 2 times the last as the A-series sheets
#: are (to 1 mm: the series' 1.4 and 2 mm suit no sheet drawn here).
ISO_LINE_WIDTHS: tuple[float, ...] = (0.13, 0.18, 0.25, 0.35, 0.5, 0.7, 1.0)
#: ISO 128-20 line types by number: their element lengths (dash, gap, ...) in multiples of
#: d, the width of the line (ISO 128-20, 5.1): 02 dashed, 04 long-dash dotted.
LINE_TYPE_ELEMENTS: dict[str, tuple[float, ...]] = {
    "02": (12.0, 3.0),
    "04": (24.0, 3.0, 0.5, 3.0),
}


# ---------------------------------------------------------------------------------------
# Metric screw threads

#: ISO 261 coarse pitches, nominal diameter -> pitch (mm).
COARSE_PITCH: dict[float, float] = {
    1.0: 0.25, 1.2: 0.25, 1.4: 0.3, 1.6: 0.35, 1.8: 0.35, 2.0: 0.4, 2.5: 0.45, 3.0: 0.5,
    3.5: 0.6, 4.0: 0.7, 5.0: 0.8, 6.0: 1.0, 7.0: 1.0, 8.0: 1.25, 10.0: 1.5, 12.0: 1.75,
    14.0: 2.0, 16.0: 2.0, 18.0: 2.5, 20.0: 2.5, 22.0: 2.5, 24.0: 3.0, 27.0: 3.0, 30.0: 3.5,
    33.0: 3.5, 36.0: 4.0, 39.0: 4.0, 42.0: 4.5, 45.0: 4.5, 48.0: 5.0, 52.0: 5.0, 56.0: 5.5,
    60.0: 5.5, 64.0: 6.0, 68.0: 6.0,
}
#: ISO 68-1 basic profile, H = (sqrt(3) / 2) P deep: the minor diameter is d - 2 x 5H/8,
#: that is d - (5 sqrt(3) / 8) P = d - 1.0825 P.
THREAD_DEPTH_FACTOR = 5.0 * math.sqrt(3.0) / 8.0
#: ISO 2306 tapping drills for the coarse threads of ISO 261's first-choice sizes M3 to
#: M20, nominal diameter -> drill diameter (mm).
TAPPING_DRILLS: dict[float, float] = {
    3.0: 2.5, 4.0: 3.3, 5.0: 4.2, 6.0: 5.0, 8.0: 6.8, 10.0: 8.5, 12.0: 10.2, 16.0: 14.0,
    20.0: 17.5,
}
#: ISO 273 medium clearance holes for the bolts of the same sizes, nominal -> hole (mm).
CLEARANCE_HOLES: dict[float, float] = {
    3.0: 3.4, 4.0: 4.5, 5.0: 5.5, 6.0: 6.6, 8.0: 9.0, 10.0: 11.0, 12.0: 13.5, 16.0: 17.5,
    20.0: 22.0,
}
_DESIGNATION = re.compile(r"^\s*M\s*(\d+(?:\.\d+)?)\s*(?:[xX\u00d7]\s*(\d+(?:\.\d+)?))?"
                          r"\s*(?:-\s*[0-9]+[A-Ha-h]+.*)?$")


@dataclass(frozen=True)
class ThreadSpec:
    """An ISO metric thread: nominal (major) diameter d and pitch P, both mm (ISO 261)."""

    designation: str
    nominal: float
    pitch: float
    coarse: bool

    @property
    def minor(self) -> float:
        """Basic minor diameter d1 = d - 1.0825 P (ISO 724)."""
        return self.nominal - THREAD_DEPTH_FACTOR * self.pitch


def parse_thread(designation: str) -> ThreadSpec:
    """An ISO metric designation: "M10" (coarse), "M10x1.25" (fine), "M10x1.5-6g".

    >>> round(parse_thread("M6").minor, 3)
    4.917
    """
    match = _DESIGNATION.match(designation)
    if not match:
        raise ValueError(f"thread designation {designation!r} is not ISO metric "
                         "(M<d> or M<d>x<P>, e.g. M6x1)")
    nominal = float(match.group(1))
    coarse_pitch = COARSE_PITCH.get(nominal)
    if match.group(2) is None:
        if coarse_pitch is None:
            known = ", ".join(f"M{d:g}" for d in COARSE_PITCH)
            raise ValueError(f"M{nominal:g} has no ISO 261 coarse pitch ({known}); "
                             f"give the pitch, e.g. M{nominal:g}x1.5")
        pitch = coarse_pitch
    else:
        pitch = float(match.group(2))
    if not 0.0 < pitch < nominal / 2:
        raise ValueError(f"thread {designation!r}: pitch {pitch:g} mm does not suit "
                         f"M{nominal:g}")
    coarse = coarse_pitch is not None and math.isclose(pitch, coarse_pitch)
    return ThreadSpec(designation.strip(), nominal, pitch, coarse)


# ---------------------------------------------------------------------------------------
# ISO 286 limits and fits

#: The standard tolerance grades of ISO 286-1, finest first.
IT_GRADES: tuple[str, ...] = ("IT01", "IT0") + tuple(f"IT{n}" for n in range(1, 19))
#: ISO 286-1 Table 1 (and Table A.1 for IT01 and IT0, which it gives up to 500 mm only):
#: the standard tolerances in µm, IT01 ... IT18, by nominal size range, each above the
#: previous bound up to and including its own (mm). Above IT11 the standard prints mm.
_STANDARD_TOLERANCES_UM: dict[int, tuple[float | None, ...]] = {
    3: (0.3, 0.5, 0.8, 1.2, 2, 3, 4, 6, 10, 14, 25, 40, 60, 100, 140, 250, 400, 600, 1000, 1400),
    6: (0.4, 0.6, 1, 1.5, 2.5, 4, 5, 8, 12, 18, 30, 48, 75, 120, 180, 300, 480, 750, 1200, 1800),
    10: (0.4, 0.6, 1, 1.5, 2.5, 4, 6, 9, 15, 22, 36, 58, 90, 150, 220, 360, 580, 900, 1500, 2200),
    18: (0.5, 0.8, 1.2, 2, 3, 5, 8, 11, 18, 27, 43, 70, 110, 180, 270, 430, 700, 1100, 1800,
         2700),
    30: (0.6, 1, 1.5, 2.5, 4, 6, 9, 13, 21, 33, 52, 84, 130, 210, 330, 520, 840, 1300, 2100,
         3300),
    50: (0.6, 1, 1.5, 2.5, 4, 7, 11, 16, 25, 39, 62, 100, 160, 250, 390, 620, 1000, 1600, 2500,
         3900),
    80: (0.8, 1.2, 2, 3, 5, 8, 13, 19, 30, 46, 74, 120, 190, 300, 460, 740, 1200, 1900, 3000,
         4600),
    120: (1, 1.5, 2.5, 4, 6, 10, 15, 22, 35, 54, 87, 140, 220, 350, 540, 870, 1400, 2200, 3500,
          5400),
    180: (1.2, 2, 3.5, 5, 8, 12, 18, 25, 40, 63, 100, 160, 250, 400, 630, 1000, 1600, 2500, 4000,
          6300),
    250: (2, 3, 4.5, 7, 10, 14, 20, 29, 46, 72, 115, 185, 290, 460, 720, 1150, 1850, 2900, 4600,
          7200),
    315: (2.5, 4, 6, 8, 12, 16, 23, 32, 52, 81, 130, 210, 320, 520, 810, 1300, 2100, 3200, 5200,
          8100),
    400: (3, 5, 7, 9, 13, 18, 25, 36, 57, 89, 140, 230, 360, 570, 890, 1400, 2300, 3600, 5700,
          8900),
    500: (4, 6, 8, 10, 15, 20, 27, 40, 63, 97, 155, 250, 400, 630, 970, 1550, 2500, 4000, 6300,
          9700),
    630: (None, None, 9, 11, 16, 22, 32, 44, 70, 110, 175, 280, 440, 700, 1100, 1750, 2800,
          4400, 7000, 11000),
    800: (None, None, 10, 13, 18, 25, 36, 50, 80, 125, 200, 320, 500, 800, 1250, 2000, 3200,
          5000, 8000, 12500),
    1000: (None, None, 11, 15, 21, 28, 40, 56, 90, 140, 230, 360, 560, 900, 1400, 2300, 3600,
           5600, 9000, 14000),
    1250: (None, None, 13, 18, 24, 33, 47, 66, 105, 165, 260, 420, 660, 1050, 1650, 2600, 4200,
           6600, 10500, 16500),
    1600: (None, None, 15, 21, 29, 39, 55, 78, 125, 195, 310, 500, 780, 1250, 1950, 3100, 5000,
           7800, 12500, 19500),
    2000: (None, None, 18, 25, 35, 46, 65, 92, 150, 230, 370, 600, 920, 1500, 2300, 3700, 6000,
           9200, 15000, 23000),
    2500: (None, None, 22, 30, 41, 55, 78, 110, 175, 280, 440, 700, 1100, 1750, 2800, 4400,
           7000, 11000, 17500, 28000),
    3150: (None, None, 26, 36, 50, 68, 96, 135, 210, 330, 540, 860, 1350, 2100, 3300, 5400,
           8600, 13500, 21000, 33000),
}
#: ISO 286-1 Table 2: the fundamental deviations of the shafts of the common fits in µm,
#: by nominal size range as above (c by the standard's finer ranges above 30 mm; c is
#: defined up to 500 mm only): the upper deviation es of c ... h, the lower ei of k ... p.
#: k's values hold for grades IT4 to IT7; for the other grades ei is 0.
_SHAFT_DEVIATIONS_UM: dict[str, dict[int, float]] = {
    "c": {3: -60, 6: -70, 10: -80, 18: -95, 30: -110, 40: -120, 50: -130, 65: -140, 80: -150,
          100: -170, 120: -180, 140: -200, 160: -210, 180: -230, 200: -240, 225: -260,
          250: -280, 280: -300, 315: -330, 355: -360, 400: -400, 450: -440, 500: -480},
    "d": {3: -20, 6: -30, 10: -40, 18: -50, 30: -65, 50: -80, 80: -100, 120: -120, 180: -145,
          250: -170, 315: -190, 400: -210, 500: -230, 630: -260, 800: -290, 1000: -320,
          1250: -350, 1600: -390, 2000: -430, 2500: -480, 3150: -520},
    "f": {3: -6, 6: -10, 10: -13, 18: -16, 30: -20, 50: -25, 80: -30, 120: -36, 180: -43,
          250: -50, 315: -56, 400: -62, 500: -68, 630: -76, 800: -80, 1000: -86, 1250: -98,
          1600: -110, 2000: -120, 2500: -130, 3150: -145},
    "g": {3: -2, 6: -4, 10: -5, 18: -6, 30: -7, 50: -9, 80: -10, 120: -12, 180: -14, 250: -15,
          315: -17, 400: -18, 500: -20, 630: -22, 800: -24, 1000: -26, 1250: -28, 1600: -30,
          2000: -32, 2500: -34, 3150: -38},
    "h": {3150: 0},
    "k": {3: 0, 6: 1, 10: 1, 18: 1, 30: 2, 50: 2, 80: 2, 120: 3, 180: 3, 250: 4, 315: 4,
          400: 4, 500: 5, 3150: 0},
    "n": {3: 4, 6: 8, 10: 10, 18: 12, 30: 15, 50: 17, 80: 20, 120: 23, 180: 27, 250: 31,
          315: 34, 400: 37, 500: 40, 630: 44, 800: 50, 1000: 56, 1250: 66, 1600: 78, 2000: 92,
          2500: 110, 3150: 135},
    "p": {3: 6, 6: 12, 10: 15, 18: 18, 30: 22, 50: 26, 80: 32, 120: 37, 180: 43, 250: 50,
          315: 56, 400: 62, 500: 68, 630: 78, 800: 88, 1000: 100, 1250: 120, 1600: 140,
          2000: 170, 2500: 195, 3150: 240},
}
#: The letters :func:`fit_limits` knows, shafts (lower case) and holes (upper case): those
#: of ISO 286-2's preferred fits, hole-basis (H11/c11, H9/d9, H8/f7, H7/g6, H7/h6, H7/k6,
#: H7/n6, H7/p6) and shaft-basis (C11/h11 ... P7/h6).
FIT_LETTERS: tuple[str, ...] = tuple(_SHAFT_DEVIATIONS_UM) + tuple(
    letter.upper() for letter in _SHAFT_DEVIATIONS_UM)
#: The hole letters whose upper deviation gains Δ = IT_n - IT_(n-1) up to this grade
#: (ISO 286-1 Table 3), between 3 and 500 mm.
_DELTA_UP_TO_GRADE = {"K": 8, "N": 8, "P": 7}
_TOLERANCE_CLASS = re.compile(r"^([A-Za-z])(01|0|1[0-8]|[1-9])$")


def _row(table: dict, size: float, what: str):
    """The value of ``table`` for the size range holding ``size`` (above the previous
    bound, up to and including its own)."""
    if not size > 0.0:
        raise ValueError(f"a nominal size must be positive, got {size!r} mm")
    for bound, value in table.items():
        if size <= bound:
            return value
    raise ValueError(f"ISO 286 gives {what} up to {max(table)} mm, not for {size:g} mm")


def _tolerance_um(grade: str, size: float) -> float:
    if grade not in IT_GRADES:
        raise ValueError(f"{grade!r} is no ISO 286 grade: use one of {', '.join(IT_GRADES)}")
    if size <= 1.0 and grade in IT_GRADES[-5:]:
        raise ValueError(f"ISO 286-1 does not use {grade} for sizes up to 1 mm")
    value = _row(_STANDARD_TOLERANCES_UM, size, "standard tolerances")[IT_GRADES.index(grade)]
    if value is None:
        raise ValueError(f"ISO 286-1 gives {grade} up to 500 mm only, not for {size:g} mm")
    return value


def standard_tolerance(grade: str, size: float) -> float:
    """The ISO 286-1 standard tolerance of ``grade`` ("IT7") at the nominal size ``size``,
    in mm (Table 1: IT7 over 18 up to 30 mm is 21 µm).

    >>> standard_tolerance("IT7", 25.0)
    0.021
    """
    return round(_tolerance_um(grade, size) / 1000.0, 7)


def fit_limits(tolerance_class: str, size: float) -> tuple[float, float]:
    """The (lower, upper) limit deviations in mm of a hole ("H7", upper case) or a shaft
    ("g6") at the nominal size ``size`` (ISO 286-1: the fundamental deviation fixes one
    limit, the standard tolerance of the grade the other).

    Shafts c ... h have their upper deviation es from Table 2, k ... p their lower one ei.
    Holes mirror them (Table 3): C ... H have EI = -es; K, N and P have ES = -ei, plus
    Δ = IT_n - IT_(n-1) over 3 up to 500 mm for the finer grades (K and N to IT8, P to
    IT7); N coarser than IT8 has ES = 0 over 3 up to 500 mm; K coarser than IT8 is used
    only up to 3 mm, where ES = 0.

    >>> fit_limits("H7", 25.0), fit_limits("g6", 25.0)
    ((0.0, 0.021), (-0.02, -0.007))
    """
    match = _TOLERANCE_CLASS.match(tolerance_class.strip())
    if not match or match.group(1) not in FIT_LETTERS:
        raise ValueError(f"{tolerance_class!r} is not a tolerance class known here: a letter "
                         f"of {', '.join(FIT_LETTERS)} and a grade, e.g. H7 or g6")
    letter, grade = match.groups()
    tolerance = _tolerance_um("IT" + grade, size)
    if letter.islower():
        lower, upper = _shaft_limits_um(letter, grade, size, tolerance)
    else:
        lower, upper = _hole_limits_um(letter, grade, size, tolerance)
    return round(lower / 1000.0, 7), round(upper / 1000.0, 7)


def _fundamental(letter: str, size: float) -> float:
    return _row(_SHAFT_DEVIATIONS_UM[letter.lower()], size, f"the deviations of {letter}")


def _shaft_limits_um(letter: str, grade: str, size: float,
                     tolerance: float) -> tuple[float, float]:
    deviation = _fundamental(letter, size)
    if letter <= "h":  # c ... h: the table gives the upper deviation
        return deviation - tolerance, deviation
    if letter == "k" and grade not in ("4", "5", "6", "7"):
        deviation = 0.0
    return deviation, deviation + tolerance


def _hole_limits_um(letter: str, grade: str, size: float,
                    tolerance: float) -> tuple[float, float]:
    deviation = _fundamental(letter, size)
    if letter <= "H":  # C ... H mirror c ... h
        return -deviation, -deviation + tolerance
    fine = IT_GRADES.index("IT" + grade) <= IT_GRADES.index(f"IT{_DELTA_UP_TO_GRADE[letter]}")
    if letter == "K" and not fine:
        if size > 3.0:
            raise ValueError(f"ISO 286-1 uses K coarser than IT8 only up to 3 mm, not for "
                             f"{size:g} mm")
        return -tolerance, 0.0
    if letter == "N" and not fine and size > 3.0:
        if size > 500.0:
            raise ValueError(f"ISO 286-1 gives N coarser than IT8 up to 500 mm only, not for "
                             f"{size:g} mm")
        return -tolerance, 0.0
    upper = -deviation
    if fine and 3.0 < size <= 500.0:
        previous = IT_GRADES[IT_GRADES.index("IT" + grade) - 1]
        upper += tolerance - _tolerance_um(previous, size)
    return upper - tolerance, upper


# ---------------------------------------------------------------------------------------
# ISO 2768-1 general tolerances

#: ISO 2768-1's tolerance classes: fine, medium, coarse, very coarse.
GENERAL_TOLERANCE_CLASSES: tuple[str, ...] = ("f", "m", "c", "v")
#: The permissible deviations (±) of each table by class, one per range of
#: :data:`_GENERAL_RANGES`; None where the standard leaves the cell empty.
_GENERAL_DEVIATIONS: dict[str, dict[str, tuple[float | None, ...]]] = {
    # Table 1, linear dimensions except broken edges, mm.
    "linear": {
        "f": (0.05, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, None),
        "m": (0.1, 0.1, 0.2, 0.3, 0.5, 0.8, 1.2, 2.0),
        "c": (0.2, 0.3, 0.5, 0.8, 1.2, 2.0, 3.0, 4.0),
        "v": (None, 0.5, 1.0, 1.5, 2.5, 4.0, 6.0, 8.0),
    },
    # Table 2, broken edges: external radii and chamfer heights, mm.
    "radius": {
        "f": (0.2, 0.5, 1.0), "m": (0.2, 0.5, 1.0),
        "c": (0.4, 1.0, 2.0), "v": (0.4, 1.0, 2.0),
    },
    # Table 3, angular dimensions, degrees (the standard prints 1°, 0°30', 0°20', ...).
    "angle": {
        "f": (1.0, 0.5, 1 / 3, 1 / 6, 1 / 12), "m": (1.0, 0.5, 1 / 3, 1 / 6, 1 / 12),
        "c": (1.5, 1.0, 0.5, 0.25, 1 / 6), "v": (3.0, 2.0, 1.0, 0.5, 1 / 3),
    },
}
#: Each table's ranges as upper bounds (mm), each above the previous bound up to and
#: including its own; the linear and radius tables start at 0.5 mm (smaller sizes get
#: their deviations beside the size, ISO 2768-1 Tables 1 and 2, note), the angular one,
#: ranged by the length of the angle's shorter leg, at 0.
_GENERAL_RANGES: dict[str, tuple[float, ...]] = {
    "linear": (3.0, 6.0, 30.0, 120.0, 400.0, 1000.0, 2000.0, 4000.0),
    "radius": (3.0, 6.0, math.inf),
    "angle": (10.0, 50.0, 120.0, 400.0, math.inf),
}
_GENERAL_SMALLEST = {"linear": 0.5, "radius": 0.5, "angle": 0.0}  # an angle's leg: > 0


def _check_general_class(tolerance_class: str) -> None:
    if tolerance_class not in GENERAL_TOLERANCE_CLASSES:
        raise ValueError(f"{tolerance_class!r} is no ISO 2768-1 class: use one of "
                         f"{', '.join(GENERAL_TOLERANCE_CLASSES)}")


def general_tolerance(value_mm: float, tolerance_class: str = "m", kind: str = "linear",
                      leg_mm: float | None = None) -> float:
    """The ISO 2768-1 general tolerance ± of a dimension without an individual tolerance:
    mm for a ``"linear"`` size (Table 1) or a ``"radius"`` / chamfer height (Table 2),
    degrees for an ``"angle"`` (Table 3), which ranges by ``leg_mm``, the length of the
    angle's shorter leg (``value_mm`` is then the angle itself and does not matter).

    Raises ValueError for a cell the standard leaves empty (class f over 2000 mm, class v
    up to 3 mm), below 0.5 mm, over 4000 mm and for an unknown class or kind.

    >>> general_tolerance(50.0, "m"), general_tolerance(30.0, "m", "angle", leg_mm=8.0)
    (0.3, 1.0)
    """
    _check_general_class(tolerance_class)
    if kind not in _GENERAL_RANGES:
        raise ValueError(f"ISO 2768-1 has no table for {kind!r}: use one of "
                         f"{', '.join(_GENERAL_RANGES)}")
    if kind == "angle":
        if leg_mm is None:
            raise ValueError("an angle's general tolerance depends on its shorter leg: "
                             "give leg_mm")
        size = leg_mm
    else:
        size = value_mm
    if not (size >= _GENERAL_SMALLEST[kind] and size > 0.0):
        raise ValueError(f"ISO 2768-1 gives no general tolerance for {size:g} mm ({kind}): "
                         f"state the deviations beside the size")
    for bound, deviation in zip(_GENERAL_RANGES[kind],
                                _GENERAL_DEVIATIONS[kind][tolerance_class]):
        if size <= bound:
            if deviation is None:
                raise ValueError(f"ISO 2768-1 leaves class {tolerance_class} empty for "
                                 f"{size:g} mm ({kind}): state the deviations beside the size")
            return deviation
    raise ValueError(f"ISO 2768-1 gives {kind} tolerances up to "
                     f"{_GENERAL_RANGES[kind][-1]:g} mm, not for {size:g} mm")


def general_tolerance_note(tolerance_class: str = "m") -> str:
    """The title block's general tolerance note, ISO 2768-1 clause 5: ``"ISO 2768-m"``."""
    _check_general_class(tolerance_class)
    return f"ISO 2768-{tolerance_class}"
