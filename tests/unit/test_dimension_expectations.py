"""The completeness and repeat checker of tests/dimension_expectations.py, on made-up
report entries (no FreeCAD)."""
import json

import pytest

from tests.dimension_expectations import (EXPECTED_PATH, expected_dimensions, missing,
                                          same_value, stated_twice)

PARTS = ("counterbored_plate", "stepped_block", "turned_shaft", "ribbed_bracket",
         "fig10_1_pear_plate")


def entry(name, kind, value, values=None, count=1, references=(), axis=None):
    return {"name": name, "kind": kind, "value": value, "count": count,
            "values": values if values is not None else [{"kind": kind, "value": value}],
            "references": list(references),
            "measures": {"axis": axis, "from": 0.0, "to": value} if axis else None}


def want(kind, value, count=1, alternatives=()):
    return {"kind": kind, "value": value, "count": count, "what": "", "direction": None,
            "alternatives": [{"kind": kind, "value": v} for v in alternatives]}


def callout(name, count, hole, cbore, depth, references=()):
    return entry(name, "diameter", hole, count=count, references=references,
                 values=[{"kind": "diameter", "value": hole},
                         {"kind": "diameter", "value": cbore},
                         {"kind": "linear", "value": depth}])


def test_a_callout_states_its_three_values():
    report = [callout("h", 4, 9.0, 15.0, 9.0)]
    assert missing([want("diameter", 9, 4), want("diameter", 15, 4), want("linear", 9, 4)],
                   report) == []


def test_kind_and_tolerance_decide_a_match():
    assert same_value({"kind": "linear", "value": 20.0}, {"kind": "linear", "value": 20.009})
    assert not same_value({"kind": "linear", "value": 20.0}, {"kind": "linear", "value": 20.02})
    assert not same_value({"kind": "linear", "value": 20.0}, {"kind": "diameter", "value": 20.0})
    assert missing([want("diameter", 20)], [entry("a", "linear", 20.0)]) == [want("diameter", 20)]


def test_an_entry_without_values_states_its_first_value():
    bare = {"name": "a", "kind": "radius", "value": 10.0, "count": 1}
    assert missing([want("radius", 10)], [bare]) == []


def test_two_equal_sizes_need_two_statements_or_a_multiplied_one():
    expected = [want("linear", 10), want("linear", 10)]
    assert missing(expected, [entry("a", "linear", 10.0)]) == [expected[1]]
    assert missing(expected, [entry("a", "linear", 10.0), entry("b", "linear", 10.0)]) == []
    assert missing(expected, [entry("a", "linear", 10.0, count=2)]) == []


def test_an_alternative_datum_counts_and_the_pairing_does_not_starve_an_item():
    # The first item could take 15 or 55; only 55 is left for the second if it takes 15.
    first = want("linear", 15, alternatives=[55])
    second = want("linear", 55)
    report = [entry("a", "linear", 55.0), entry("b", "linear", 15.0)]
    assert missing([first, second], report) == []
    assert missing([first, second], report[:1]) == [second]


def test_a_value_on_two_annotations_of_one_feature_is_stated_twice():
    report = [callout("pattern", 4, 9.0, 15.0, 9.0, references=["Face3", "Face7"]),
              entry("single", "diameter", 9.0, references=["Face7"])]
    assert stated_twice(report) == [{"kind": "diameter", "value": 9.0,
                                     "names": ["pattern", "single"]}]


def test_equal_values_of_different_features_or_directions_are_not_repeats():
    by_reference = [entry("a", "diameter", 10.0, references=["Face1"]),
                    entry("b", "diameter", 10.0, references=["Face9"])]
    by_axis = [entry("depth", "linear", 70.0, axis=[0, 1, 0]),
               entry("height", "linear", 70.0, axis=[0, 0, 1])]
    assert stated_twice(by_reference) == []
    assert stated_twice(by_axis) == []
    assert stated_twice([entry("a", "linear", 70.0, axis=[0, 0, 1]),
                         entry("b", "linear", 70.0, axis=[0, 0, -1])]) != []


def test_without_references_or_axes_equal_values_count_as_repeats():
    assert len(stated_twice([entry("a", "radius", 5.0), entry("b", "radius", 5.0)])) == 1


@pytest.mark.parametrize("part", PARTS)
def test_each_test_part_has_a_well_formed_expected_list(part):
    items = expected_dimensions(part)
    assert items
    for item in items:
        assert item["kind"] in ("linear", "diameter", "radius", "angle")
        assert item["value"] > 0 and item["count"] >= 1 and item["what"]
        assert item["direction"] in ("x", "y", "z", None)
        if item["kind"] != "linear":
            assert item["direction"] is None
    # The expected list, stated as one annotation per item, is complete by construction.
    report = [entry(str(i), item["kind"], item["value"]) for i, item in enumerate(items)]
    assert missing(items, report) == []


def test_the_expected_file_covers_the_five_test_parts():
    with open(EXPECTED_PATH, encoding="utf-8") as handle:
        assert sorted(json.load(handle)["parts"]) == sorted(PARTS)
