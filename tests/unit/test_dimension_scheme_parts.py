"""The scheme's pure parts: a chain closed from its datum without loops (4.4), the
tolerances by function class (4.5, ISO 286), the view a measure is drawn on."""
from __future__ import annotations

import pytest

from algorithms.dimensioning.levels import Level
from algorithms.dimensioning.locations import Strut, close_chain
from algorithms.dimensioning.tolerancing import tolerance_for
from algorithms.dimensioning.view_choice import view_along, view_square_to
from algorithms.drawing.primitives import ViewKind
from algorithms.drawing.views import ViewSpec

# A view's direction points towards the viewer.
FRONT = ViewSpec("Front", ViewKind.EXTERIOR, (0, -1, 0), (1, 0, 0), (0, 0, 1), (0, 0))
TOP = ViewSpec("Top", ViewKind.EXTERIOR, (0, 0, 1), (1, 0, 0), (0, 1, 0), (0, 1))
BOTTOM = ViewSpec("Bottom", ViewKind.EXTERIOR, (0, 0, -1), (1, 0, 0), (0, -1, 0), (0, -1))


def _levels(*positions, axial=()):
    return [Level(p, (f"P{p:g}",) if p not in axial else (), (f"A{p:g}",) if p in axial else ())
            for p in positions]


def _to_nearest(group, datum):
    target = min(group, key=lambda lv: abs(lv.position - datum))
    return Strut(datum, target.position, "location", target)


def test_every_level_is_reached_from_the_datum_once():
    levels = _levels(0, 10, 25, 40)
    chain = close_chain(levels, 0, [], Strut(0, 40, "overall"),
                        lambda g: _to_nearest(g, 0.0), 1e-6)
    assert chain.undetermined == ()
    assert sorted((levels[i].position, levels[j].position) for _, i, j, _ in chain.kept) == \
        [(0, 10), (0, 25), (0, 40)]
    assert chain.worst_case == 1.0          # datum dimensioning: W = t


def test_a_size_that_would_close_a_loop_is_dropped_and_an_overall_one_is_a_reference():
    levels = _levels(0, 10, 40)
    sizes = [Strut(0, 10, "feature"), Strut(10, 40, "feature"), Strut(0, 40, "feature")]
    chain = close_chain(levels, 0, sizes, Strut(0, 40, "overall"),
                        lambda g: _to_nearest(g, 0.0), 1e-6)
    assert [(s.low, s.high) for s in chain.dropped] == [(0, 40)]
    overall = [reference for s, _, _, reference in chain.kept if s.what == "overall"]
    assert overall == [True]
    assert chain.worst_case == 2.0          # the chain 0-10-40: W = 2 t at its end
    spanned = close_chain(_levels(0, 40), 0, [Strut(0, 40, "history")],
                          Strut(0, 40, "overall"), lambda g: _to_nearest(g, 0.0), 1e-6)
    assert [s.what for s, *_ in spanned.kept] == ["history"]   # stated once, not twice


def test_a_pattern_pitch_fixes_its_other_members_without_a_dimension_each():
    levels = _levels(0, 15, 45, 75, 90, axial=(15, 45, 75))
    pitch = Strut(15, 45, "pitch", None, (75,))
    chain = close_chain(levels, 0, [pitch], Strut(0, 90, "overall"),
                        lambda g: _to_nearest(g, 0.0), 1e-6)
    assert chain.undetermined == ()
    located = [levels[j].position for s, _, j, _ in chain.kept if s.what == "location"]
    assert located == [15]


def test_hard_interfaces_get_fits_soft_ones_plus_minus_the_rest_general():
    bore = tolerance_for("diameter", 20.0, "HardInterface", internal=True)
    assert (bore.fit, bore.upper, bore.lower) == ("H7", 0.021, 0.0)
    shaft = tolerance_for("diameter", 20.0, "HardInterface", internal=False)
    assert (shaft.fit, shaft.upper, shaft.lower) == ("h6", 0.0, -0.013)
    soft = tolerance_for("linear", 50.0, "SoftInterface")
    assert soft.upper == pytest.approx(0.08) and soft.lower == pytest.approx(-0.08)
    assert tolerance_for("linear", 50.0, "Boundary") is None
    assert tolerance_for("linear", 50.0, None) is None


def test_a_length_goes_on_a_view_square_to_it_and_a_hole_on_the_view_along_it():
    assert view_square_to([FRONT, TOP], (0, 0, 1)).name == "Front"
    assert view_square_to([FRONT, TOP], (1, 0, 0), [(0, 0, -1)]).name == "Top"
    assert view_square_to([FRONT, TOP], (0, 1, 0), [(0, 0, -1)]).name == "Top"
    view, how = view_along([FRONT, BOTTOM, TOP], (0, 0, -1))    # a hole drilled down
    assert (view.name, how) == ("Top", "along")                  # seen from its entry
    view, how = view_along([FRONT, TOP], (0, 0, 1), ("across", "along"))
    assert (view.name, how) == ("Front", "across")
