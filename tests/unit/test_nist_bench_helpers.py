"""The NIST benchmark's pure helpers: PMI stripping of STEP text and value matching."""
from __future__ import annotations

from tests.bench.dimension_match import (
    DimensionValue,
    distinct_values,
    human_values,
    match,
    report_kind,
    report_values,
)
from tests.bench.step_pmi import (
    answer_entities,
    dangling_references,
    parse_instance,
    split_statements,
    strip_pmi,
)

# A tiny AP242-like file: a face in a shell, a dimension on a shape aspect of that face,
# its value, a tolerance, a unit with DIMENSIONAL_EXPONENTS (a unit's, to be kept).
STEP = """ISO-10303-21;
HEADER;
FILE_NAME('a;b.stp','',(''),(''),'','','');
ENDSEC;
DATA;
#1=CLOSED_SHELL('',(#2));
#2=ADVANCED_FACE('#9 ; not a reference',(),#3,.T.);
#3=PLANE('',#4);
#4=AXIS2_PLACEMENT_3D('',#5,$,$);
#5=CARTESIAN_POINT('',(0.,0.,0.));
#6=MANIFOLD_SOLID_BREP('',#1);
#10=SHAPE_ASPECT('','DIMENSION',#20,.T.);
#11=GEOMETRIC_ITEM_SPECIFIC_USAGE('','',#10,#21,#2);
#12=DIMENSIONAL_SIZE(#10,'diameter');
#13=DIMENSIONAL_CHARACTERISTIC_REPRESENTATION(#12,#14);
#14=SHAPE_DIMENSION_REPRESENTATION('',(#15),#22);
#15=(LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(35.),#30) MEASURE_REPRESENTATION_ITEM()
 REPRESENTATION_ITEM('nominal value'));
#16=PLUS_MINUS_TOLERANCE(#17,#12);
#17=TOLERANCE_VALUE(#15,#15);
#20=PRODUCT_DEFINITION_SHAPE('','',$);
#21=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#6),#22);
#22=GEOMETRIC_REPRESENTATION_CONTEXT(3);
#23=SHAPE_DEFINITION_REPRESENTATION(#20,#21);
#30=(LENGTH_UNIT() NAMED_UNIT(#31) SI_UNIT(.MILLI.,.METRE.));
#31=DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.);
#32=UNIT_HOLDER(#30);
ENDSEC;
END-ISO-10303-21;
"""


def test_statements_split_on_semicolons_outside_strings_only():
    statements = split_statements("#1=A('x;y');#2=B(#1);")
    assert statements == ["#1=A('x;y');", "#2=B(#1);"]


def test_an_instance_knows_its_types_and_references_but_not_those_in_strings():
    simple = parse_instance("#2=ADVANCED_FACE('#9',(#7),#3,.T.);")
    assert simple.types == ("ADVANCED_FACE",) and simple.references == {7, 3}
    complex_ = parse_instance("#15=(LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(35.),#30) "
                              "MEASURE_REPRESENTATION_ITEM());")
    assert complex_.types == ("LENGTH_MEASURE_WITH_UNIT", "MEASURE_REPRESENTATION_ITEM")


def test_stripping_removes_the_pmi_and_what_only_it_used_and_keeps_the_solid():
    assert answer_entities(STEP)["DIMENSIONAL_SIZE"] == 1
    result = strip_pmi(STEP)
    kept = {n for n in (parse_instance(s) for s in split_statements(
        result.text.split("DATA;")[1].split("ENDSEC;")[0])) if n}
    numbers = {i.number for i in kept}
    assert {1, 2, 3, 4, 5, 6, 20, 21, 22, 23, 30, 31, 32} <= numbers
    assert not numbers & {10, 11, 12, 13, 14, 15, 16, 17}
    assert answer_entities(result.text) == {}
    assert dangling_references(result.text) == set()
    assert result.text.startswith("ISO-10303-21;") and "a;b.stp" in result.text
    assert result.text.rstrip().endswith("END-ISO-10303-21;")


def test_a_dangling_reference_is_found():
    assert dangling_references("DATA;\n#1=A(#2,#3);\n#2=B();\nENDSEC;\n") == {3}


def test_human_kinds_read_as_report_kinds():
    assert [report_kind(k) for k in ("diameter", "radius", "angle", "linear distance",
                                     "curve length", "thickness")] == [
        "diameter", "radius", "angle", "linear", "linear", "linear"]


def test_distinct_values_merge_repeats_within_a_hundredth():
    values = [DimensionValue("diameter", 35.0), DimensionValue("diameter", 35.004),
              DimensionValue("linear", 35.0), DimensionValue("diameter", 35.02)]
    assert distinct_values(values) == [DimensionValue("diameter", 35.0),
                                       DimensionValue("diameter", 35.02),
                                       DimensionValue("linear", 35.0)]


def test_human_values_skip_the_dimensions_without_a_value():
    dims = {"dimensions": [{"kind": "diameter", "value": 35.0},
                           {"kind": "diameter", "value": 35.0},
                           {"kind": "linear distance", "value": None},
                           {"kind": "angle", "value": 60.0}]}
    assert human_values(dims) == [DimensionValue("angle", 60.0),
                                  DimensionValue("diameter", 35.0)]


def test_matching_wants_the_same_kind_and_value():
    human = [DimensionValue("diameter", 20.0), DimensionValue("linear", 20.0),
             DimensionValue("angle", 60.0)]
    found = match(human, [DimensionValue("diameter", 20.005), DimensionValue("linear", 21.0)])
    assert found.found == (DimensionValue("diameter", 20.0),)
    assert found.missing == (DimensionValue("linear", 20.0), DimensionValue("angle", 60.0))
    assert round(found.share, 3) == 0.333
    assert match([], []).share == 1.0


def test_report_values_read_the_report_dimensions():
    report = {"dimensions": [{"kind": "radius", "value": 5.0, "unit": "mm"}]}
    assert report_values(report) == [DimensionValue("radius", 5.0)]
    assert report_values({"dimensions": []}) == []
    assert str(DimensionValue("diameter", 35.0)) == "Ø35"
