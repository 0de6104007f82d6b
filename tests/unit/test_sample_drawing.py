"""A sample A3 first-angle drawing, written to SVG, PDF and PNG through the whole chain.

Run as a script to keep the files for looking at:
``./supermodel run tests/unit/test_sample_drawing.py out/sample``.
"""
from __future__ import annotations

import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

if __name__ == "__main__":  # run as a script from anywhere: make the repo importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from algorithms.drawing.primitives import (
    Arc,
    Dimension,
    DimensionKind,
    Drawing,
    Ellipse,
    Line,
    LineKind,
    Polyline,
    Projection,
    Sheet,
    Text,
    TitleBlock,
    View,
    ViewKind,
    aligned_text_rotation,
)
from algorithms.output.svg_writer import write_svg
from supermodel_wb.rendering import svg_to_pdf, svg_to_png

V, H, C, T = LineKind.VISIBLE, LineKind.HIDDEN, LineKind.CENTRE, LineKind.THIN


def _rectangle(x0: float, y0: float, x1: float, y1: float, prefix: str) -> tuple[Line, ...]:
    corners = ((x0, y0), (x1, y0), (x1, y1), (x0, y1))
    return tuple(Line(corners[i], corners[(i + 1) % 4], V, f"{prefix}{i + 1}") for i in range(4))


def sample_drawing() -> Drawing:
    """A block 80 x 30 x 50 with a 20 mm through hole, a fillet and a boss, on A3 1:1."""
    front = View("Front", ViewKind.EXTERIOR, (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), 1.0,
                 (80.0, 190.0), (
                     Line((0, 0), (80, 0), V, "Edge1"), Line((80, 0), (80, 45), V, "Edge2"),
                     Line((80, 45), (75, 50), V, "Edge3"), Line((75, 50), (0, 50), V, "Edge4"),
                     Line((0, 50), (0, 0), V, "Edge5"),
                     Line((30, 0), (30, 50), H, "Edge20"), Line((50, 0), (50, 50), H, "Edge21"),
                     Line((40, -3), (40, 53), C),
                 ))
    plan = View("Top", ViewKind.EXTERIOR, (0.0, 0.0, -1.0), (0.0, 1.0, 0.0), 1.0,
                (80.0, 175.0), _rectangle(0, -30, 80, 0, "Edge") + (
                    Arc((40, -15), 10, 0, 360, V, "Edge30"),
                    Line((27, -15), (53, -15), C), Line((40, -28), (40, -2), C),
                    Line((-8, -15), (88, -15), LineKind.CUTTING_PLANE),
                ))
    side = View("Left", ViewKind.SECTION, (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 1.0,
                (200.0, 190.0), (
                    Line((0, 0), (30, 0), V), Line((30, 0), (30, 40), V),
                    Arc((20, 40), 10, 0, 90, V, "Edge40"), Line((20, 50), (0, 50), V),
                    Line((0, 50), (0, 0), V),
                    Line((10, 0), (10, 50), V), Line((20, 0), (20, 50), V),
                    *(Line((0, y), (10, y + 10), LineKind.HATCH) for y in range(0, 40, 3)),
                    Line((15, -3), (15, 53), C),
                ), label="SECTION A-A")
    boss = View("Iso", ViewKind.PICTORIAL, (-1.0, -1.0, -1.0), (0.0, 0.0, 1.0), 1.0,
                (320.0, 200.0), (
                    Ellipse((0, 30), 24.5, 14.1, 0, 0, 360, V, "Edge50"),
                    Ellipse((0, 0), 24.5, 14.1, 0, 180, 360, V, "Edge51"),
                    Ellipse((0, 0), 24.5, 14.1, 0, 0, 180, H, "Edge51"),
                    Line((-24.5, 0), (-24.5, 30), V), Line((24.5, 0), (24.5, 30), V),
                    Ellipse((0, 30), 12, 6, 20, 0, 360, V, "Edge52"),
                    Polyline(((-20, -25), (-10, -20), (0, -24), (10, -19), (20, -25)), V),
                ), label="ISOMETRIC")
    dims = (
        Dimension(DimensionKind.LINEAR, 80.0, "80", "Front", ((80, 252), (160, 252)),
                  (((80, 241), (80, 254)), ((160, 241), (160, 254))), references=("Edge3",)),
        Dimension(DimensionKind.LINEAR, 50.0, "50", "Front", ((68, 190), (68, 240)),
                  (((79, 190), (66, 190)), ((79, 240), (66, 240))),
                  text_rotation_deg=aligned_text_rotation((68, 190), (68, 240))),
        Dimension(DimensionKind.DIAMETER, 20.0, "20", "Top",
                  ((120 - 7.07, 160 - 7.07), (120 + 7.07, 160 + 7.07)),
                  text_position=(140.0, 170.0), references=("Edge30",), arrows_outside=True),
        Dimension(DimensionKind.RADIUS, 10.0, "10", "Left", ((220, 230), (227.07, 237.07)),
                  text_position=(238.0, 241.0), references=("Edge40",)),
        Dimension(DimensionKind.ANGLE, 45.0, "45", "Front",
                  ((155 + 14 * 0.7071, 240 - 14 * 0.7071), (169, 240)),
                  (((156, 240), (171, 240)), ((161.4, 233.6), (166.0, 229.0))),
                  arc_centre=(155, 240), references=("Edge3",)),
        Dimension(DimensionKind.LINEAR, 30.0, "30", "Left", ((200, 252), (230, 252)),
                  (((200, 241), (200, 254)), ((230, 241), (230, 254))), tolerance="±0.1"),
    )
    texts = (Text((55.0, 160.0), "A", 5.0), Text((185.0, 160.0), "A", 5.0))
    title = TitleBlock("BEARING BLOCK", "SM-0001", 1.0, Projection.FIRST_ANGLE,
                       "EN AW-6082 T6", date="2024-05-01")
    return Drawing(Sheet("A3"), title, (front, plan, side, boss), dims, texts)


def write_sample(directory: Path) -> dict[str, Path]:
    """Write the sample as SVG, PDF and PNG into ``directory``; returns the three paths."""
    directory.mkdir(parents=True, exist_ok=True)
    svg = directory / "sample_a3.svg"
    svg.write_text(write_svg(sample_drawing()), encoding="utf-8")
    return {"svg": svg, "pdf": svg_to_pdf(svg, directory / "sample_a3.pdf"),
            "png": svg_to_png(svg, directory / "sample_a3.png", width_px=2400)}


@pytest.mark.skipif(shutil.which("rsvg-convert") is None, reason="needs rsvg-convert")
def test_sample_drawing_renders_to_pdf_and_png(tmp_path: Path) -> None:
    paths = write_sample(tmp_path)
    root = ET.parse(paths["svg"]).getroot()
    assert root.get("width") == "420mm" and root.get("height") == "297mm"
    assert paths["pdf"].read_bytes()[:5] == b"%PDF-"
    png = paths["png"].read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert width == 2400 and abs(height - 2400 * 297 / 420) < 1.0


if __name__ == "__main__":
    for kind, path in write_sample(Path(sys.argv[1] if len(sys.argv) > 1 else "out")).items():
        print(kind, path)
