"""The drawing pipeline's stages run alone and together on a hand-built part, with a
kernel that is no CAD system: the core needs nothing but the Kernel interface."""
from __future__ import annotations

from dataclasses import replace
from functools import partial

from algorithms.drawing.primitives import TitleBlock, ViewKind
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.kernel import KernelError, KernelProjection
from algorithms.options import DrawingOptions
from algorithms.pipeline import (DRAWING_STAGES, PartToDraw, annotation_room, check_model,
                                 choose_views, dimension, draw, enlarged_layout, lay_out,
                                 plan_view_sections, project_lines, view_boxes)
from algorithms.standards import SHEET_SIZES, STANDARD_SCALES


from .polyhedra import BOX_FACES, box_points, polyhedron, with_meshes


class CoreAsKernel:
    """A kernel whose projection is our own core's, which cannot cut and has no oracle."""

    def __init__(self, model):
        self.core = HiddenLineCore(model)
        self.projected: list[str] = []

    def cut(self, spec, removals):
        raise KernelError("this kernel cannot cut")

    cut_faces = cut

    def project(self, spec, hidden):
        self.projected.append(spec.name)
        return KernelProjection(tuple(self.core.project(spec, hidden).curves))

    def oracle(self, spec, deadline=None):
        raise KernelError("this kernel has no oracle")


def block_part() -> PartToDraw:
    model = with_meshes(polyhedron(box_points(0, 0, 0, 100, 60, 20), BOX_FACES))
    return PartToDraw(model, CoreAsKernel(model), "Block", "Block001")


def title(layout) -> TitleBlock:
    return TitleBlock(title="Block", drawing_number="Block001", scale=layout.scale)


def test_the_pipeline_draws_a_block_through_the_kernel_interface():
    part = block_part()
    plan = draw(part, DrawingOptions(), title)
    names = [v.name for v in plan.drawing.views]
    assert len([v for v in plan.drawing.views if v.kind != ViewKind.PICTORIAL]) >= 2
    assert any(v.kind == ViewKind.PICTORIAL for v in plan.drawing.views)
    # Every view was checked against the kernel's projection, and our lines were drawn.
    assert sorted(part.kernel.projected) == sorted(names)
    assert {plan.sheet.lines[n].record["drawn"] for n in names} == {"ours"}
    assert plan.drawing.title_block.scale == plan.layout.scale
    # The drawing's stages and, inside "layout", the placement's own.
    assert set(plan.timings) == set(DRAWING_STAGES) | {
        "view_lines", "sheet_layout", "dimension_room", "annotate", "compose", "placement",
        "legibility"}
    assert plan.timings["layout"] >= plan.timings["sheet_layout"] + plan.timings["annotate"] \
        + plan.timings["compose"] + plan.timings["legibility"]
    assert plan.timings["sheet_layout"] >= plan.timings["dimension_room"]
    assert plan.timings["compose"] >= plan.timings["placement"]


class Heard:
    """What a drawing reported of its progress, in order."""

    def __init__(self):
        self.steps: list[tuple[str, int, int]] = []

    def step(self, stage, done, total):
        self.steps.append((stage, done, total))

    def of(self, stage):
        return [(done, total) for name, done, total in self.steps if name == stage]


def test_the_drawing_reports_each_stage_and_each_view_dimensioned_and_placed():
    heard = Heard()
    plan = draw(block_part(), DrawingOptions(), title, heard)
    stages = len(DRAWING_STAGES)
    assert heard.of("drawing") == [(done, stages) for done in range(stages + 1)]
    started = [name for name, done, _ in heard.steps if done == 0 and name in DRAWING_STAGES]
    assert started == list(DRAWING_STAGES)
    views = len(plan.sheet.placed)
    assert heard.of("view_lines") == [(done, views) for done in range(views + 1)]
    assert heard.of("placement") == [(done, views) for done in range(views + 1)]
    # The room is planned once per tried scale, every view each time.
    room = heard.of("dimension_room")
    assert room[:views + 1] == [(done, views) for done in range(views + 1)]
    assert len(room) % (views + 1) == 0
    # Inside the layout stage, which is itself inside "drawing" step 5 of 6.
    layout = heard.steps.index(("layout", 0, 1))
    assert heard.steps.index(("placement", 0, views)) > layout
    assert heard.steps.index(("placement", views, views)) < heard.steps.index(("layout", 1, 1))


def test_progress_is_a_side_channel_the_drawing_does_not_depend_on():
    quiet = draw(block_part(), DrawingOptions(), title)
    heard = draw(block_part(), DrawingOptions(), title, Heard())
    assert heard.drawing == quiet.drawing and heard.scheme == quiet.scheme


def test_the_stages_run_alone_give_what_the_pipeline_gives():
    part = block_part()
    options = DrawingOptions(pictorial=False)
    model = check_model(part)
    views = plan_view_sections(model, choose_views(model, options), options)
    lines = project_lines(model, views, options)
    scheme = dimension(model, views, lines, options)
    layout = lay_out(views, view_boxes(views, lines), options,
                     partial(annotation_room, scheme=scheme, lines=lines))
    whole = draw(block_part(), options, title)
    assert scheme.items and scheme == whole.scheme
    assert [s.name for s in views.specs] == [v.name for v in whole.drawing.views]
    assert layout.scale == whole.layout.scale and layout.sheet == whole.layout.sheet
    assert layout.origins == whole.layout.origins


def test_the_layout_keeps_the_room_the_annotations_ask_for():
    """Replace the annotation stage's room: a wide one forces a smaller scale."""
    part = block_part()
    options = DrawingOptions(pictorial=False, sheet="A4")
    model = check_model(part)
    views = plan_view_sections(model, choose_views(model, options), options)
    boxes = view_boxes(views, project_lines(model, views, options))

    def wide_room(views, boxes, scale):
        return [replace(b, bounds=(b.bounds[0] - 100 / scale, b.bounds[1],
                                   b.bounds[2] + 100 / scale, b.bounds[3]))
                for b in annotation_room(views, boxes, scale)]

    plain = lay_out(views, boxes, options)
    roomy = lay_out(views, boxes, options, room=wide_room)
    assert roomy.scale < plain.scale


def test_a_small_part_is_drawn_enlarged_with_room_for_its_dimensions():
    """A 12 x 7.2 x 2.4 block: its dimensions' 3.5 mm texts take less of it the larger it
    is drawn, so the layout tries the enlargements the views alone would take (a room
    planned at 1:1 alone would keep it at 2:1), and the dimensions still fit in the room
    kept for them."""
    model = with_meshes(polyhedron(box_points(0, 0, 0, 12, 7.2, 2.4), BOX_FACES))
    plan = draw(PartToDraw(model, CoreAsKernel(model), "Pin", "Pin001"),
                DrawingOptions(pictorial=False), title)
    assert plan.layout.scale >= 5.0
    assert plan.legibility.legible, plan.legibility.as_report()["details"]


def _block_views(options: DrawingOptions):
    model = check_model(block_part())
    views = plan_view_sections(model, choose_views(model, options), options)
    return views, view_boxes(views, project_lines(model, views, options))


def test_an_illegible_sheet_is_laid_out_again_at_the_next_standard_scale_up():
    options = DrawingOptions(pictorial=False)
    views, boxes = _block_views(options)
    layout = lay_out(views, boxes, options)
    larger = enlarged_layout(views, boxes, options, annotation_room, layout)
    assert larger is not None
    assert larger.scale == min(s for s in STANDARD_SCALES if s > layout.scale)
    sizes = list(SHEET_SIZES)
    assert sizes.index(larger.sheet.size) >= sizes.index(layout.sheet.size)


def test_no_enlargement_past_the_users_scale_or_off_the_users_sheet():
    views, boxes = _block_views(DrawingOptions(pictorial=False))
    fixed = DrawingOptions(pictorial=False, scale=1.0)
    assert enlarged_layout(views, boxes, fixed, annotation_room,
                           lay_out(views, boxes, fixed)) is None
    on_a4 = DrawingOptions(pictorial=False, sheet="A4")
    larger = enlarged_layout(views, boxes, on_a4, annotation_room,
                             lay_out(views, boxes, on_a4))
    assert larger is None or larger.sheet.size == "A4"
