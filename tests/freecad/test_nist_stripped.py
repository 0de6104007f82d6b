"""The NIST benchmark draws from a PMI-stripped copy: it must be the same solid and hold
no dimension, tolerance or datum, so that the benchmark cannot read the human's answers."""
from __future__ import annotations

import os

import pytest

from tests.bench.nist_dimensions import assert_same_solid, nist_parts, solid_of, write_stripped_copy
from tests.bench.step_pmi import answer_entities
from tests.freecad.conftest import CORPUS, CORPUS_MISSING, corpus_ids

NIST_PARTS = nist_parts(CORPUS) if CORPUS else [CORPUS_MISSING]


def test_the_corpus_has_the_nist_parts(corpus):
    assert len(nist_parts(corpus)) == 2


@pytest.mark.parametrize("part", NIST_PARTS, ids=lambda p: corpus_ids(p[0]) if p else "none")
def test_the_stripped_copy_is_the_same_solid_without_pmi(corpus, part, tmp_path):
    step, _ = part
    with open(step, encoding="utf-8", errors="surrogateescape") as handle:
        original_text = handle.read()
    assert "DIMENSIONAL_SIZE" in answer_entities(original_text)
    copy, removed = write_stripped_copy(step, str(tmp_path))   # asserts no answer is left
    assert removed["DIMENSIONAL_SIZE"] >= 1
    with open(copy, encoding="utf-8", errors="surrogateescape") as handle:
        stripped_text = handle.read()
    assert answer_entities(stripped_text) == {}
    for word in ("DIMENSIONAL_SIZE", "DIMENSIONAL_LOCATION", "PLUS_MINUS_TOLERANCE",
                 "DATUM", "SHAPE_ASPECT", "DRAUGHTING_CALLOUT"):
        assert word not in stripped_text
    assert os.path.getsize(copy) < os.path.getsize(step)
    assert_same_solid(solid_of(step), solid_of(copy), os.path.basename(step))
