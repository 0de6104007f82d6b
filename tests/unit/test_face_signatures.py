"""Finding faces again after an edit (algorithms.model.face_signatures)."""
from __future__ import annotations

from algorithms.model.face_signatures import MATCH_THRESHOLD, FaceSignature, match_faces, signatures

from .polyhedra import polyhedron

PROFILE = [(0, 0), (60, 0), (60, 10), (10, 10), (10, 60), (0, 60)]


def l_prism(length: float, shift: float = 0.0):
    n = len(PROFILE)
    points = [(shift, y, z) for y, z in PROFILE] + [(shift + length, y, z) for y, z in PROFILE]
    faces = [[list(range(n))[::-1]], [list(range(n, 2 * n))]]
    faces += [[[i, (i + 1) % n, n + (i + 1) % n, n + i]] for i in range(n)]
    return polyhedron(points, faces)


def test_a_lengthened_prism_keeps_every_face():
    before, after = signatures(l_prism(80)), signatures(l_prism(95))
    matched, unmatched = match_faces(before, after)
    assert unmatched == []
    assert {old: new for old, (new, _) in matched.items()} == {f: f for f in before}
    assert all(confidence >= MATCH_THRESHOLD for _, confidence in matched.values())


def test_faces_far_away_are_not_taken_for_the_old_ones():
    before, elsewhere = signatures(l_prism(80)), signatures(l_prism(80, shift=500))
    matched, unmatched = match_faces(before, elsewhere)
    # Every face keeps its kind, size and neighbours, but none is where it was.
    assert matched == {}
    assert unmatched == sorted(before, key=lambda f: int(f[4:]))


def test_signatures_round_trip_through_json_form():
    signature = signatures(l_prism(80))["Face3"]
    assert FaceSignature.from_dict(signature.as_dict()) == signature
