"""The standards' tables, against values printed in the standards (ISO 286-1/-2, ISO 261,
ISO 2306, ISO 273, ISO 128-20, ISO 2768-1) and, where the standard derives them, its
formulas."""
from __future__ import annotations

import math

import pytest

from algorithms.standards import (
    CLEARANCE_HOLES,
    COARSE_PITCH,
    IT_GRADES,
    LINE_TYPE_ELEMENTS,
    TAPPING_DRILLS,
    fit_limits,
    general_tolerance,
    general_tolerance_note,
    parse_thread,
    standard_tolerance,
)

# --- ISO 286-1 standard tolerances ---------------------------------------------------------

#: The size ranges' upper bounds, as ISO 286-1 Table 1 prints them.
BOUNDS = (3, 6, 10, 18, 30, 50, 80, 120, 180, 250, 315, 400, 500, 630, 800, 1000, 1250,
          1600, 2000, 2500, 3150)
#: ISO 286-1 5.2: IT = k i, i = 0.45 D^(1/3) + 0.001 D up to 500 mm (IT5 and coarser),
#: I = 0.004 D + 2.1 above (IT1 and coarser), D the geometric mean of the range (µm, mm).
MULTIPLIERS = {1: 2, 2: 2.7, 3: 3.7, 4: 5, 5: 7, 6: 10, 7: 16, 8: 25, 9: 40, 10: 64, 11: 100,
               12: 160, 13: 250, 14: 400, 15: 640, 16: 1000, 17: 1600, 18: 2500}


@pytest.mark.parametrize("grade, size, micrometres", [
    ("IT7", 25.0, 21), ("IT6", 40.0, 16), ("IT7", 18.0, 18), ("IT7", 30.0, 21),
    ("IT7", 30.001, 25), ("IT11", 25.0, 130), ("IT01", 2.0, 0.3), ("IT0", 500.0, 6),
    ("IT1", 2.0, 0.8), ("IT5", 3150.0, 96), ("IT18", 3000.0, 33000), ("IT8", 1000.0, 140),
])
def test_standard_tolerances_as_printed(grade, size, micrometres):
    assert standard_tolerance(grade, size) == pytest.approx(micrometres / 1000)


def geometric_mean(bound: int) -> float:
    below = BOUNDS[BOUNDS.index(bound) - 1] if bound > 3 else 1
    return math.sqrt(below * bound)


@pytest.mark.parametrize("bound", BOUNDS)
def test_standard_tolerances_follow_the_standards_formula(bound):
    """The table against 5.2's formula, rounded as the standard rounds (within 10 %; the
    smallest range, which the standard rounds to whole µm, within 16 %)."""
    d = geometric_mean(bound)
    unit = 0.45 * d ** (1 / 3) + 0.001 * d if bound <= 500 else 0.004 * d + 2.1
    for n, k in MULTIPLIERS.items():
        if bound <= 500 and n < 5:
            continue
        value = standard_tolerance(f"IT{n}", bound) * 1000
        assert value == pytest.approx(k * unit, rel=0.16 if bound == 3 else 0.10), (n, bound)


def test_standard_tolerances_grow_with_grade_and_size():
    for bound in BOUNDS:
        grades = IT_GRADES if bound <= 500 else IT_GRADES[2:]
        values = [standard_tolerance(g, bound) for g in grades]
        assert values == sorted(values)
    for grade in IT_GRADES[2:]:
        values = [standard_tolerance(grade, b) for b in BOUNDS]
        assert values == sorted(values)


@pytest.mark.parametrize("grade, size, match", [
    ("IT01", 600.0, "500"), ("IT14", 1.0, "1 mm"), ("IT7", 3200.0, "3150"),
    ("IT7", 0.0, "positive"), ("IT19", 10.0, "IT01"),
])
def test_standard_tolerances_the_standard_does_not_give(grade, size, match):
    with pytest.raises(ValueError, match=match):
        standard_tolerance(grade, size)


# --- ISO 286 fits ----------------------------------------------------------------------

@pytest.mark.parametrize("tolerance_class, size, limits_um", [
    # ISO 286-2's limit deviations of the preferred hole-basis fits, 25 and 50 mm.
    ("H7", 25.0, (0, 21)), ("g6", 25.0, (-20, -7)), ("h6", 25.0, (-13, 0)),
    ("k6", 25.0, (2, 15)), ("p6", 25.0, (22, 35)), ("H8", 25.0, (0, 33)),
    ("f7", 25.0, (-41, -20)), ("H11", 25.0, (0, 130)), ("c11", 25.0, (-240, -110)),
    ("d9", 25.0, (-117, -65)), ("n6", 25.0, (15, 28)),
    ("H7", 50.0, (0, 25)), ("g6", 50.0, (-25, -9)), ("k6", 50.0, (2, 18)),
    ("p6", 50.0, (26, 42)), ("f7", 50.0, (-50, -25)), ("c11", 50.0, (-290, -130)),
    ("c11", 45.0, (-290, -130)), ("c11", 35.0, (-280, -120)),
    # ... the shaft-basis ones, their holes by Table 3's rules (Δ for K, N and P).
    ("C11", 25.0, (110, 240)), ("D9", 25.0, (65, 117)), ("F8", 25.0, (20, 53)),
    ("G7", 25.0, (7, 28)), ("K7", 25.0, (-15, 6)), ("N7", 25.0, (-28, -7)),
    ("P7", 25.0, (-35, -14)), ("N9", 25.0, (-52, 0)), ("P9", 25.0, (-74, -22)),
    # ... and at the ends of the table.
    ("k6", 2.0, (0, 6)), ("K7", 2.0, (-10, 0)), ("k8", 25.0, (0, 33)),
    ("H7", 1000.0, (0, 90)), ("g6", 1000.0, (-82, -26)), ("p6", 3000.0, (240, 375)),
])
def test_fit_limits_as_iso_286_2_prints_them(tolerance_class, size, limits_um):
    lower, upper = fit_limits(tolerance_class, size)
    assert (lower * 1000, upper * 1000) == pytest.approx(limits_um)


@pytest.mark.parametrize("tolerance_class, size", [
    ("c11", 600.0), ("X7", 25.0), ("H19", 25.0), ("H7/g6", 25.0), ("K9", 25.0),
    ("N9", 600.0),
])
def test_fit_limits_the_standard_does_not_give(tolerance_class, size):
    with pytest.raises(ValueError):
        fit_limits(tolerance_class, size)


# --- Threads, drills and clearance holes -----------------------------------------------

def test_thread_designations_parse_with_iso_coarse_pitches():
    assert parse_thread("M10").pitch == 1.5 and parse_thread("M10").coarse
    assert parse_thread("M6x1").minor == pytest.approx(6 - 1.0825 * 1.0, abs=1e-4)
    fine = parse_thread("M10x1.25-6g")
    assert (fine.nominal, fine.pitch, fine.coarse) == (10.0, 1.25, False)
    for bad in ("G1/2", "M11", "M6x4"):
        with pytest.raises(ValueError):
            parse_thread(bad)


def test_drills_and_clearance_holes_suit_their_threads():
    assert set(TAPPING_DRILLS) == set(CLEARANCE_HOLES) <= set(COARSE_PITCH)
    for nominal, drill in TAPPING_DRILLS.items():
        # A tapping drill is about the thread's minor diameter, a clearance hole larger.
        assert drill == pytest.approx(parse_thread(f"M{nominal:g}").minor, abs=0.4)
        assert CLEARANCE_HOLES[nominal] > nominal


def test_iso_128_line_types():
    assert LINE_TYPE_ELEMENTS["02"] == (12.0, 3.0)
    assert LINE_TYPE_ELEMENTS["04"] == (24.0, 3.0, 0.5, 3.0)


# --- ISO 2768-1 general tolerances -----------------------------------------------------

#: ISO 2768-1 Table 1 as printed, class -> ± mm for 0.5-3, 3-6, 6-30, 30-120, 120-400,
#: 400-1000, 1000-2000, 2000-4000 mm (None: the standard's dash).
LINEAR_TABLE = {
    "f": (0.05, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, None),
    "m": (0.1, 0.1, 0.2, 0.3, 0.5, 0.8, 1.2, 2),
    "c": (0.2, 0.3, 0.5, 0.8, 1.2, 2, 3, 4),
    "v": (None, 0.5, 1, 1.5, 2.5, 4, 6, 8),
}
#: A size inside each range, and each range's upper bound (which belongs to it).
INSIDE = (1, 4, 10, 50, 200, 500, 1500, 3000)
UPPER = (3, 6, 30, 120, 400, 1000, 2000, 4000)


@pytest.mark.parametrize("tolerance_class", LINEAR_TABLE)
def test_iso_2768_linear_table_as_printed(tolerance_class):
    for inside, upper, printed in zip(INSIDE, UPPER, LINEAR_TABLE[tolerance_class]):
        for size in (inside, upper):
            if printed is None:
                with pytest.raises(ValueError, match="empty"):
                    general_tolerance(size, tolerance_class)
            else:
                assert general_tolerance(size, tolerance_class) == pytest.approx(printed)


def test_iso_2768_linear_examples_and_range_ends():
    assert general_tolerance(50.0, "m") == 0.3
    assert general_tolerance(20.0, "m") == 0.2
    assert general_tolerance(0.5, "m") == 0.1  # the first range starts at 0.5 mm, included
    assert general_tolerance(30.0, "m") == 0.2 and general_tolerance(30.01, "m") == 0.3
    assert general_tolerance(4000.0, "v") == 8


@pytest.mark.parametrize("tolerance_class, printed", [
    # ISO 2768-1 Table 2, external radii and chamfer heights: 0.5-3, 3-6, over 6 mm.
    ("f", (0.2, 0.5, 1)), ("m", (0.2, 0.5, 1)), ("c", (0.4, 1, 2)), ("v", (0.4, 1, 2)),
])
def test_iso_2768_radius_and_chamfer_table_as_printed(tolerance_class, printed):
    for size, value in zip((3, 6, 100), printed):
        assert general_tolerance(size, tolerance_class, kind="radius") == pytest.approx(value)
    assert general_tolerance(4.0, "m", kind="radius") == 0.5


@pytest.mark.parametrize("tolerance_class, printed", [
    # ISO 2768-1 Table 3 by the shorter leg: up to 10, 10-50, 50-120, 120-400, over 400 mm,
    # printed in degrees and minutes.
    ("f", ("1°", "0°30'", "0°20'", "0°10'", "0°5'")),
    ("m", ("1°", "0°30'", "0°20'", "0°10'", "0°5'")),
    ("c", ("1°30'", "1°", "0°30'", "0°15'", "0°10'")),
    ("v", ("3°", "2°", "1°", "0°30'", "0°20'")),
])
def test_iso_2768_angular_table_as_printed(tolerance_class, printed):
    for leg, text in zip((10, 50, 120, 400, 1000), printed):
        degrees, _, minutes = text.partition("°")
        expected = int(degrees) + int(minutes.rstrip("'") or 0) / 60
        assert general_tolerance(30.0, tolerance_class, "angle", leg_mm=leg) == pytest.approx(
            expected)
    assert general_tolerance(90.0, "m", kind="angle", leg_mm=5.0) == 1.0


@pytest.mark.parametrize("value, tolerance_class, kind, leg, match", [
    (0.4, "m", "linear", None, "beside"), (4001.0, "m", "linear", None, "4000"),
    (2500.0, "f", "linear", None, "empty"), (2.0, "v", "linear", None, "empty"),
    (0.3, "m", "radius", None, "beside"), (10.0, "x", "linear", None, "class"),
    (10.0, "m", "square", None, "table"), (30.0, "m", "angle", None, "leg"),
    (30.0, "m", "angle", 0.0, "beside"),
])
def test_iso_2768_cells_the_standard_leaves_empty(value, tolerance_class, kind, leg, match):
    with pytest.raises(ValueError, match=match):
        general_tolerance(value, tolerance_class, kind, leg_mm=leg)


def test_iso_2768_title_block_note():
    assert general_tolerance_note("m") == "ISO 2768-m"
    with pytest.raises(ValueError):
        general_tolerance_note("K")
