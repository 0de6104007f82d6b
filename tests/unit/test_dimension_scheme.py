"""Algorithm J's scheme on hand-built prisms (no CAD kernel): every Level fixed once from
the datum, what is centred on a plane of symmetry not located from it, the corners of a
sloping face located, nothing stated twice."""
from __future__ import annotations

import math

from algorithms.dimensioning.scheme import dimension_scheme
from algorithms.drawing.primitives import ViewKind
from algorithms.drawing.views import ViewSpec

from .polyhedra import polyhedron

DEPTH = 60.0
# A view's direction points towards the viewer.
VIEWS = (ViewSpec("Front", ViewKind.EXTERIOR, (0, -1, 0), (1, 0, 0), (0, 0, 1), (0, 0)),
         ViewSpec("Top", ViewKind.EXTERIOR, (0, 0, 1), (1, 0, 0), (0, 1, 0), (0, 1)),
         ViewSpec("Right", ViewKind.EXTERIOR, (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 0)))


def prism(outline):
    """The outline (x, z), counter-clockwise seen from the front, extruded along y."""
    n = len(outline)
    points = [(x, 0.0, z) for x, z in outline] + [(x, DEPTH, z) for x, z in outline]
    faces = [[list(range(n))], [list(range(2 * n - 1, n - 1, -1))]]
    faces += [[[i, n + i, n + (i + 1) % n, (i + 1) % n]] for i in range(n)]
    return polyhedron(points, faces)


def linear(scheme, direction):
    return sorted(round(i.callout.value, 3) for i in scheme.items
                  if i.direction == direction and i.kind == "linear")


def test_a_stepped_block_is_located_once_from_its_datums():
    scheme = dimension_scheme(prism([(0, 0), (100, 0), (100, 15), (40, 15), (40, 50),
                                     (0, 50)]), VIEWS)
    assert (linear(scheme, "X"), linear(scheme, "Z"), linear(scheme, "Y")) == \
        ([40, 100], [15, 50], [60])
    assert scheme.complete and scheme.redundant == ()
    assert {i.view for i in scheme.items if i.direction in ("X", "Z")} == {"Front"}


def test_a_channel_symmetric_about_its_middle_is_sized_not_located():
    scheme = dimension_scheme(prism([(0, 0), (100, 0), (100, 40), (90, 40), (90, 10),
                                     (10, 10), (10, 40), (0, 40)]), VIEWS)
    # The channel's width 80 and the part's 100 are both centred on x = 50: neither the
    # channel nor the walls are located from the side (ISO 129-1, the centre line).
    assert linear(scheme, "X") == [80, 100]
    assert linear(scheme, "Z") == [30, 40]       # the channel's depth, a size of it
    assert scheme.symmetry and scheme.symmetry[0][1] == 50
    assert scheme.complete and scheme.redundant == ()


def test_the_corners_of_a_sloping_face_are_located():
    scheme = dimension_scheme(prism([(0, 0), (100, 0), (100, 20), (60, 50), (0, 50)]), VIEWS)
    assert linear(scheme, "X") == [60, 100]      # the slope's top corner
    assert linear(scheme, "Z") == [20, 50]       # its lower corner
    assert scheme.complete and scheme.redundant == ()


def test_a_v_groove_is_stated_by_its_widths_and_included_angle():
    depth = 5.0 / math.tan(math.radians(30.0))           # 8.660: no round length
    scheme = dimension_scheme(prism([(0, 0), (100, 0), (100, 40), (60, 40), (55, 40 - depth),
                                     (45, 40 - depth), (40, 40), (0, 40)]), VIEWS)
    angles = [round(i.callout.value, 6) for i in scheme.items if i.kind == "angle"]
    assert angles == [60.0]
    # Its widths at the top and the bottom, centred on x = 50; its depth follows from
    # them and the angle, so the floor is not located.
    assert linear(scheme, "X") == [10, 20, 100]
    assert linear(scheme, "Z") == [40]
    assert scheme.complete and scheme.redundant == ()


def test_stated_twice_tells_two_diagonals_apart_and_finds_a_repeat():
    from algorithms.annotation.callouts import dimension_callout
    from algorithms.decisions.records import DecisionRecord, Dimensioned
    from algorithms.dimensioning.items import DimensionItem, Source
    from algorithms.dimensioning.scheme import stated_twice
    from algorithms.features.measures import LinearMeasure

    def length(name, axis, a, b):
        return DimensionItem(name, dimension_callout("linear", 94.0), "Top", (),
                             LinearMeasure(axis, (a, b)), Source("geometry", "test"),
                             DecisionRecord(Dimensioned.LOCATION))

    r = 47.0 / math.sqrt(2.0)
    up = length("up", (0.7071067811865476, 0.7071067811865476, 0.0), (-r, -r, 0), (r, r, 0))
    down = length("down", (0.7071067811865476, -0.7071067811865476, 0.0), (-r, r, 0), (r, -r, 0))
    again = length("again", (-0.7071067811865476, -0.7071067811865476, 0.0), (r, r, 0),
                   (-r, -r, 0))
    assert stated_twice([up, down]) == ()
    assert stated_twice([up, down, again]) == ("again repeats up",)
