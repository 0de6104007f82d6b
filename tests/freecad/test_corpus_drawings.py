"""Every single-solid corpus part is drawn end to end, with every output.

Marked ``slow``: these drawings are most of the FreeCAD suite's time (the largest parts
take over a minute each); ``./supermodel test -m "not slow"`` leaves them out.
"""
from __future__ import annotations

import os

import pytest

from supermodel_wb.cli import draw_file
from tests.legibility_recheck import assert_agrees, assert_clear

from .conftest import corpus_ids, corpus_parts
from .test_cli import assert_all_outputs, assert_report_schema

#: ``corpus``: without the corpus, the test fails saying how to get it.
pytestmark = [pytest.mark.slow, pytest.mark.usefixtures("corpus")]

#: Parts whose drawing is known not to be clear yet, and why. Each must still fail the
#: check (a strict expected failure), so that a fix shows and the entry is removed.
NOT_YET_CLEAR = {
    "nist_ctc_02_asme1_ap242-e2.stp":
        "radius.10's text is struck by two projection lines (Y.location.9's, radius.4's): "
        "every place its candidates find on the bottom view lies across the locations' "
        "projection lines",
    "Bearing_Housing_with_Mounting_Base__Bearing_Housing_with_Mounting_Base.STEP":
        "since the hidden-line merge changed the top view's lines, polar_angle.1's text is "
        "struck by the Z run's projection lines at A3 1:2, and laid out again on A1 at 1:1 "
        "the polar 94 crosses the overall 116",
}


@pytest.mark.parametrize("path", corpus_parts(), ids=corpus_ids)
def test_corpus_part_is_drawn(path, tmp_path):
    report = draw_file(path, str(tmp_path))
    names = [n for n in os.listdir(tmp_path) if n.endswith(".report.json")]
    assert len(names) == 1
    assert_report_schema(assert_all_outputs(str(tmp_path), names[0][: -len(".report.json")]))
    orthographic = [v for v in report["views"] if v["kind"] in ("exterior", "section")
                    and v["decision"]["algorithm"] != "E"]
    # Algorithm B draws two views (axiom a of 6.2), some in section (Algorithm D);
    # Algorithm C a third or auxiliary ones, Algorithm E extra sections.
    assert len(orthographic) >= 2
    assert all(v["decision"]["algorithm"] and v["decision"]["sentence"] for v in report["views"])
    assert report["view_selection"]["parallel_sets"]
    assert all(v["curves"] > 0 for v in report["views"])
    assert report["solid"]["validation"]["valid"]
    assert_agrees(report)
    assert_enlargement_kept_only_when_clearer(report)
    reason = NOT_YET_CLEAR.get(os.path.basename(path))
    if reason is None:
        assert_clear(report)
    else:
        with pytest.raises(AssertionError):
            assert_clear(report)
        pytest.xfail(reason)


def assert_enlargement_kept_only_when_clearer(report: dict) -> None:
    """A drawing laid out again at a larger scale keeps it only with fewer faults, and
    then the sheet is drawn at that scale."""
    enlarged = report["sheet"].get("enlarged")
    if enlarged is None:
        return
    evidence = enlarged["evidence"]
    if enlarged["code"] == "SpacePlanning.ENLARGED":
        assert report["sheet"]["scale_text"] == enlarged["parameters"]["to_scale"]
        assert evidence["faults_after"] < evidence["faults_before"]
    else:
        assert evidence["faults_after"] >= evidence["faults_before"]
