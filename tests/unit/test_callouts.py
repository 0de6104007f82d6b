"""Callout texts as ISO 129-1:2022 and ASME Y14.5 write them (issue 13 item 5), the
values and counts REPORT-SCHEMA's ``dimensions`` takes from them, and their tolerances
(ISO 286 fits, deviations, ISO 2768-1 general tolerances)."""
from __future__ import annotations

import pytest

from algorithms.annotation.callouts import (
    CalloutStyle,
    HoleNote,
    Tolerance,
    chamfer_callout,
    dimension_callout,
    format_number,
    hole_callout,
    thread_callout,
)

ASME = CalloutStyle(standard="asme")
ASME_INCH = CalloutStyle(standard="asme", units="inch")
ISO_INCH = CalloutStyle(units="inch")
COMMA = CalloutStyle(decimal_sign=",")


# --- numbers ---------------------------------------------------------------------------

@pytest.mark.parametrize("value, style, text", [
    (8.0, None, "8"), (8.5, None, "8.5"), (0.5, None, "0.5"), (8.50001, None, "8.5"),
    (0.0, None, "0"), (-0.0001, None, "0"), (120.0, None, "120"), (8.5, COMMA, "8,5"),
    (8.0, ASME, "8"), (8.0, ASME_INCH, ".315"), (8.0, ISO_INCH, "0.315"),
    (12.7, ASME_INCH, ".500"), (12.7, ISO_INCH, "0.5"), (31.75, ASME_INCH, "1.250"),
])
def test_numbers_as_the_standards_write_them(value, style, text):
    assert format_number(value, style or CalloutStyle()) == text


def test_angles_are_never_converted_to_inches():
    assert format_number(30.0, ASME_INCH, kind="angle") == "30"


@pytest.mark.parametrize("options", [
    {"standard": "din"}, {"units": "cm"}, {"decimal_sign": ";"},
    {"standard": "asme", "decimal_sign": ","}, {"decimals": 9},
])
def test_bad_styles_are_refused(options):
    with pytest.raises(ValueError):
        CalloutStyle(**options)


# --- plain sizes -----------------------------------------------------------------------

@pytest.mark.parametrize("kind, value, options, text", [
    ("diameter", 20.0, {}, "Ø20"), ("radius", 5.0, {}, "R5"), ("angle", 30.0, {}, "30°"),
    ("linear", 120.0, {"reference": True}, "(120)"), ("radius", 3.0, {"count": 4}, "4× R3"),
    ("linear", 8.5, {}, "8.5"),
])
def test_sizes_as_iso_129_1_writes_them(kind, value, options, text):
    callout = dimension_callout(kind, value, **options)
    assert callout.text == callout.main == text
    assert callout.values == ((kind, value),)
    assert callout.count == options.get("count", 1)
    assert callout.reference == options.get("reference", False)
    assert callout.upper_text is None and callout.lower_text is None


def test_asme_writes_its_own_diameter_and_count():
    assert dimension_callout("diameter", 8.0, ASME, count=4).text == "4X ∅8"
    assert dimension_callout("diameter", 12.7, ASME_INCH).text == "∅.500"


def test_the_unit_is_what_the_sheet_prints():
    assert dimension_callout("diameter", 20.0).unit == "mm"
    assert dimension_callout("diameter", 20.0, ISO_INCH).unit == "inch"
    assert dimension_callout("angle", 30.0, ISO_INCH).unit == "deg"
    # ... while the values stay in mm (REPORT-SCHEMA).
    assert dimension_callout("diameter", 20.0, ISO_INCH).values == (("diameter", 20.0),)


def test_bad_sizes_are_refused():
    with pytest.raises(ValueError, match="kind"):
        dimension_callout("square", 10.0)
    with pytest.raises(ValueError, match="reference"):
        dimension_callout("linear", 120.0, reference=True, tolerance=Tolerance.plus_minus(1))
    with pytest.raises(ValueError, match="at least one"):
        dimension_callout("radius", 3.0, count=0)


# --- hole notes, threads, chamfers -----------------------------------------------------

@pytest.mark.parametrize("note, text, values", [
    (HoleNote(8.0, count=4, through=True), "4× Ø8 THRU", (("diameter", 8.0),)),
    (HoleNote(18.0, through=True, counterbore_diameter=30.0, counterbore_depth=16.0),
     "Ø18 THRU ⌴Ø30 ↧16", (("diameter", 18.0), ("diameter", 30.0), ("linear", 16.0))),
    (HoleNote(6.0, countersink_diameter=12.0, countersink_angle=90.0), "Ø6 ⌵Ø12×90°",
     (("diameter", 6.0), ("diameter", 12.0), ("angle", 90.0))),
    (HoleNote(8.0, depth=12.0), "Ø8 ↧12", (("diameter", 8.0), ("linear", 12.0))),
    (HoleNote(6.0, count=6, equally_spaced=True), "6× Ø6 EQS", (("diameter", 6.0),)),
])
def test_hole_notes_as_iso_129_1_writes_them(note, text, values):
    callout = hole_callout(note)
    assert (callout.text, callout.values, callout.count) == (text, values, note.count)


def test_report_schemas_example_hole_callout():
    callout = hole_callout(HoleNote(8.0, count=4, through=True, counterbore_diameter=14.0,
                                    counterbore_depth=5.0))
    assert callout.as_report() == {
        "kind": "diameter", "value": 8.0, "count": 4, "text": "4× Ø8 THRU ⌴Ø14 ↧5",
        "values": [{"kind": "diameter", "value": 8.0}, {"kind": "diameter", "value": 14.0},
                   {"kind": "linear", "value": 5.0}],
        "unit": "mm", "tolerance": None, "reference": False}


def test_asme_hole_notes():
    assert hole_callout(HoleNote(8.0, count=4, through=True), ASME).text == "4X ∅8 THRU"
    counterbored = HoleNote(18.0, through=True, counterbore_diameter=30.0,
                            counterbore_depth=16.0)
    assert hole_callout(counterbored, ASME).text == "∅18 THRU ⌴∅30 ↧16"
    countersunk = HoleNote(6.0, countersink_diameter=12.0, countersink_angle=90.0)
    assert hole_callout(countersunk, ASME).text == "∅6 ⌵∅12 X 90°"
    assert hole_callout(HoleNote(6.0, count=6, equally_spaced=True), ASME).text == (
        "6X ∅6 EQSP")
    assert hole_callout(HoleNote(12.7, depth=25.4), ASME_INCH).text == "∅.500 ↧1.000"


@pytest.mark.parametrize("fields", [
    {"through": True, "depth": 5.0}, {"counterbore_diameter": 30.0},
    {"countersink_angle": 90.0},
    {"counterbore_diameter": 30.0, "counterbore_depth": 5.0, "countersink_diameter": 12.0,
     "countersink_angle": 90.0},
    {"count": 0},
])
def test_hole_notes_that_cannot_be_are_refused(fields):
    with pytest.raises(ValueError):
        HoleNote(8.0, **fields)


def test_threads_omit_the_coarse_pitch_unless_asked():
    assert thread_callout("M10-6H", depth=15.0).text == "M10-6H ↧15"
    shown = thread_callout("M10x1.5-6H", CalloutStyle(show_coarse_pitch=True), depth=15.0)
    assert shown.text == "M10×1.5-6H ↧15"
    assert shown.values == (("diameter", 10.0), ("linear", 1.5), ("linear", 15.0))
    assert thread_callout("M10x1.25").text == "M10×1.25"
    assert thread_callout("M10×1.25-6g", count=3).text == "3× M10×1.25-6g"
    assert thread_callout("M10").values == (("diameter", 10.0),)


def test_threads_stay_metric_on_an_inch_sheet_and_asme_writes_x():
    assert thread_callout("M10x1.25", ASME_INCH, depth=25.4).text == "M10 X 1.25 ↧1.000"
    assert thread_callout("M8x1", COMMA).text == "M8×1"
    assert thread_callout("M10x1.25", COMMA).text == "M10×1,25"
    with pytest.raises(ValueError):
        thread_callout("G1/2")


def test_chamfers():
    callout = chamfer_callout(2.0)
    assert (callout.text, callout.values) == ("2×45°", (("linear", 2.0), ("angle", 45.0)))
    assert chamfer_callout(1.5, 30.0, count=4).text == "4× 1.5×30°"
    assert chamfer_callout(2.0, style=ASME).text == "2 X 45°"


# --- tolerances ------------------------------------------------------------------------

def test_a_fit_as_iso_286_writes_it():
    fit = Tolerance.of_fit("H7", 20.0)
    callout = dimension_callout("diameter", 20.0, tolerance=fit)
    assert callout.text == callout.main == "Ø20 H7"
    assert (callout.upper_text, callout.lower_text) == ("+0.021", "0")
    assert callout.as_report()["tolerance"] == {"upper": 0.021, "lower": 0.0, "fit": "H7"}
    limits = dimension_callout("diameter", 20.0, CalloutStyle(show_fit_limits=True),
                               tolerance=fit)
    assert (limits.text, limits.main) == ("Ø20 H7 (+0.021/0)", "Ø20 H7")


def test_a_shaft_fit_both_deviations_negative():
    callout = dimension_callout("diameter", 25.0, CalloutStyle(show_fit_limits=True),
                                tolerance=Tolerance.of_fit("g6", 25.0))
    assert callout.text == "Ø25 g6 (-0.007/-0.020)"


@pytest.mark.parametrize("tolerance, style, text, upper, lower", [
    (Tolerance(0.1, -0.2), None, "20 +0.1/-0.2", "+0.1", "-0.2"),
    (Tolerance.plus_minus(0.1), None, "20 ±0.1", "+0.1", "-0.1"),
    (Tolerance(0.0, -0.1), None, "20 0/-0.1", "0", "-0.1"),
    (Tolerance(0.25, 0.1), None, "20 +0.25/+0.10", "+0.25", "+0.10"),
    (Tolerance(0.25, -0.1), COMMA, "20 +0,25/-0,10", "+0,25", "-0,10"),
    (Tolerance(0.127, 0.0), ASME_INCH, ".787 +.005/-.000", "+.005", "-.000"),
    (Tolerance.plus_minus(0.127), ASME_INCH, ".787 ±.005", "+.005", "-.005"),
])
def test_deviations_as_iso_129_1_and_asme_write_them(tolerance, style, text, upper, lower):
    callout = dimension_callout("linear", 20.0, style or CalloutStyle(), tolerance=tolerance)
    assert (callout.text, callout.upper_text, callout.lower_text) == (text, upper, lower)
    assert callout.main == text.split(" ")[0]


def test_general_tolerances_from_iso_2768():
    assert Tolerance.general(50.0) == Tolerance(0.3, -0.3)
    assert dimension_callout("linear", 50.0, tolerance=Tolerance.general(50.0)).text == (
        "50 ±0.3")
    radius = Tolerance.general(4.0, "m", "radius")
    assert dimension_callout("radius", 4.0, tolerance=radius).text == "R4 ±0.5"
    angle = Tolerance.general(30.0, "m", "angle", leg_mm=8.0)
    assert dimension_callout("angle", 30.0, tolerance=angle).text == "30° ±1°"
    with pytest.raises(ValueError):
        Tolerance.general(3000.0, "f")


def test_a_tolerance_upside_down_is_refused():
    with pytest.raises(ValueError):
        Tolerance(-0.1, 0.1)
