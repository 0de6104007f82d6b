"""Contours wholly behind one plane face (algorithms.hidden_lines.occluders)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from algorithms.drawing.primitives import Projection
from algorithms.drawing.views import standard_views
from algorithms.hidden_lines.occluders import PlaneOccluders, chord_sagitta, chord_sagittas
from algorithms.model.brep import BRepModel
from algorithms.model.surfaces import FaceDomain

from .polyhedra import polyhedron

#: An L profile in (y, z), counter-clockwise seen from +x.
PROFILE = [(0, 0), (60, 0), (60, 10), (10, 10), (10, 60), (0, 60)]
LENGTH = 80


def l_prism() -> BRepModel:
    """The L profile extruded along x from 0 to 80; its end faces carry their true area."""
    n = len(PROFILE)
    points = [(0, y, z) for y, z in PROFILE] + [(LENGTH, y, z) for y, z in PROFILE]
    faces = [[list(range(n))[::-1]], [list(range(n, 2 * n))]]
    faces += [[[i, (i + 1) % n, n + (i + 1) % n, n + i]] for i in range(n)]
    model = polyhedron(points, faces)
    ends = {"Face1", "Face2"}
    area = 60 * 10 + 10 * 50
    return dataclasses.replace(model, faces=tuple(
        dataclasses.replace(f, area=area) if f.id in ends else f for f in model.faces))


def left_view():
    return next(s for s in standard_views(Projection.FIRST_ANGLE) if s.name == "Left")


def hidden_flags(model, lines):
    spec = left_view()
    assert spec.direction == (-1.0, 0.0, 0.0)  # the face at x = 0 is the near one
    contours = [np.array(line, dtype=float) for line in lines]
    domains = {f.id: FaceDomain(f, model) for f in model.faces}
    projected = [spec.project(c) for c in contours]
    occluders = PlaneOccluders(model, domains)
    return occluders.wholly_hidden(contours, projected, spec, depth_tolerance=1e-6, margin=1e-3,
                                   sagittas=chord_sagittas(projected)).tolist()


def test_lines_behind_the_l_face_are_wholly_hidden_those_across_its_notch_are_not():
    model = l_prism()
    along_the_base = [(40, 20, 5), (40, 50, 5)]
    up_the_flange = [(40, 5, 5), (40, 5, 55)]
    # A rib's edge from the flange's inner face to the base's: both ends on the L's
    # outline, the whole chord outside it (the ribbed bracket's side view).
    across_the_notch = [(40, 10, 40), (40, 40, 10)]
    in_front = [(-10, 20, 5), (-10, 50, 5)]
    out_and_back = [(40, 5, 30), (40, 30, 30), (40, 30, 5)]
    flags = hidden_flags(model, [along_the_base, up_the_flange, across_the_notch, in_front,
                                 out_and_back])
    assert flags == [True, True, False, False, False]


def test_a_line_running_along_the_outline_behind_the_face_is_hidden():
    model = l_prism()
    under_the_outline = [(40, 0, 0), (40, 60, 0)]
    assert hidden_flags(model, [under_the_outline]) == [True]


def test_chord_sagitta_of_a_sampled_circle():
    radius, samples = 10.0, 48
    t = np.linspace(0, 2 * np.pi, samples + 1)
    circle = np.c_[radius * np.cos(t), radius * np.sin(t)]
    exact = radius * (1 - np.cos(np.pi / samples))
    assert chord_sagitta(circle) == pytest.approx(exact, rel=0.01)
    assert chord_sagitta(np.array([[0.0, 0.0], [5.0, 0.0], [9.0, 0.0]])) == 0.0


def test_a_circle_seen_edge_on_just_beside_the_face_is_not_behind_it():
    """Its samples lie on the true curve, 0.02 mm below the L's base: only its chords'
    middles may stray from the curve by their sagitta (the edge-on circle folds back at
    its ends, a large sagitta), so the samples are held to the touching margin alone."""
    t = np.linspace(0, 2 * np.pi, 49)
    below_the_base = np.c_[40 + 10 * np.cos(t), 35 + 10 * np.sin(t), np.full(49, -0.02)]
    assert chord_sagitta(left_view().project(below_the_base)) > 0.02
    assert hidden_flags(l_prism(), [below_the_base]) == [False]


def test_a_repeated_sample_is_no_turn():
    """An outline's end refined onto its first sample repeats it: the chord of no length
    between them has no direction, and the curve does not turn there."""
    t = np.linspace(0, np.pi / 6, 13)
    arc = np.c_[100 * np.cos(t), 100 * np.sin(t)]
    repeated = np.vstack([arc[:1], arc])
    assert chord_sagitta(repeated) == pytest.approx(chord_sagitta(arc))
    assert chord_sagitta(np.array([[0.0, 0.0], [0.0, 0.0], [5.0, 0.0], [9.0, 0.0]])) == 0.0
