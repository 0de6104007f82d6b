"""The progress side channel: stages counted, timed and shown as they nest."""
from __future__ import annotations

import pytest

from algorithms.progress import (
    NO_PROGRESS,
    OpenStages,
    ProgressCallback,
    StageTimes,
    counted,
    one_step,
)


def test_counted_reports_the_start_and_each_item_done():
    heard = []
    progress = ProgressCallback(lambda *step: heard.append(step))
    assert list(counted(progress, "views", "abc")) == ["a", "b", "c"]
    assert heard == [("views", 0, 3), ("views", 1, 3), ("views", 2, 3), ("views", 3, 3)]
    assert list(counted(progress, "none", [])) == [] and len(heard) == 4


def test_stage_times_add_up_every_run_of_a_stage_and_pass_the_steps_on():
    heard = []
    times = StageTimes(ProgressCallback(lambda *step: heard.append(step)))
    for _ in range(2):
        with one_step(times, "room"):
            list(counted(times, "view", range(3)))
    assert set(times.seconds) == {"room", "view"}
    assert times.seconds["room"] >= times.seconds["view"] >= 0
    assert heard[:2] == [("room", 0, 1), ("view", 0, 3)] and len(heard) == 2 * (2 + 4)


def test_open_stages_show_the_nesting_and_the_share_done():
    stages = OpenStages()
    assert stages.line() == "" and stages.fraction() == 0.0
    stages.step("drawing", 5, 7)
    stages.step("layout", 0, 1)
    stages.step("placement", 2, 4)
    assert stages.line() == "drawing 5/7 > layout > placement 2/4"
    assert stages.fraction() == pytest.approx((5 + 0.5) / 7)
    stages.step("placement", 4, 4)
    stages.step("layout", 1, 1)
    stages.step("drawing", 6, 7)
    assert stages.line() == "drawing 6/7"
    stages.step("drawing", 7, 7)
    assert stages.open == []


def test_nobody_listens_by_default():
    assert NO_PROGRESS.step("drawing", 0, 7) is None
