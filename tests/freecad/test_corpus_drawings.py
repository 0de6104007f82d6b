"""Every single-solid corpus part is drawn end to end, with every output.

Marked ``slow``: these drawings are most of the FreeCAD suite's time (the largest parts
take over a minute each); ``./supermodel test -m "not slow"`` leaves them out.
"""
from __future__ import annotations

import os

import pytest

from supermodel_wb.cli import draw_file
from tests.legibility_recheck import assert_agrees

from .conftest import corpus_ids, corpus_parts
from .test_cli import assert_all_outputs, assert_report_schema

#: ``corpus``: without the corpus, the test fails saying how to get it.
pytestmark = [pytest.mark.slow, pytest.mark.usefixtures("corpus")]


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
