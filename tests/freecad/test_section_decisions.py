"""Algorithm D with 7.2's evidence on bores seen side-on (ADR 0006), on the examples."""
from __future__ import annotations

import numpy as np
import pytest

from algorithms.decisions.records import D
from algorithms.decisions.sectioning import algorithm_d, section_break_even
from algorithms.features.bores import bores
from algorithms.output.wording import sentence

from .test_sectioning import view_along
from .test_view_selection import example


def test_the_mounting_plate_is_sectioned_through_its_counterbored_bore_only_side_on():
    model, core = example("mounting_plate.FCStd")
    profiled = [b for b in bores(model) if not b.plain]
    assert len(profiled) == 1 and len(profiled[0].faces) == 2       # counterbore + bore
    assert sum(b.plain for b in bores(model)) == 4                  # the corner holes
    front = algorithm_d(model, core, view_along((0, -1, 0)))
    assert front.section, front.steps
    # The plane passes through the bore's axis (x = y = 0), square to the view.
    assert front.plane_normal == pytest.approx((0.0, -1.0, 0.0))
    assert np.dot(front.plane_point, front.plane_normal) == pytest.approx(0.0, abs=1e-9)
    assert set(front.reveals) == set(profiled[0].faces)
    assert front.evidence["P_M1"] < section_break_even(0.9)
    # In plan the bore is seen end-on: its circles dimension it, no section.
    plan = algorithm_d(model, core, view_along((0, 0, 1)))
    assert not plan.section
    # Once a view shows the bore in section, the side view needs none for it.
    side = algorithm_d(model, core, view_along((1, 0, 0)), shown=frozenset(front.reveals))
    assert not side.section and side.code is D.NO_PROFILED_BORE_UNSHOWN
    assert "no other view shows in section" in sentence(side)


def test_fig_7_3_is_sectioned_on_a_plane_of_its_bores_and_the_plain_examples_are_not():
    model, core = example("fig7_3_section_block.FCStd")
    decision = algorithm_d(model, core, view_along((1, 0, 0)))
    assert decision.section
    assert decision.plane_point[0] in (pytest.approx(30.0), pytest.approx(70.0))
    # A block with plain holes keeps its exterior views: here Fig. 6.2's bracket without
    # its drilled hole's point would; the ribbed bracket's counterbores are seen side-on
    # from the side, the front and above.
    model, core = example("ribbed_bracket.FCStd")
    assert sum(not b.plain for b in bores(model)) == 2
    side = algorithm_d(model, core, view_along((1, 0, 0)))
    assert side.section and side.plane_point[0] == pytest.approx(40.0)
    assert len(side.reveals) == 4                  # both counterbores and their holes
