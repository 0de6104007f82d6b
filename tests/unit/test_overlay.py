"""The overlay picture: both layers drawn, hidden dashed, disagreements ringed, legend."""
from __future__ import annotations

import xml.etree.ElementTree as ET

from algorithms.drawing.primitives import Arc, Line, LineKind
from algorithms.hidden_lines.agreement import coverage
from algorithms.output.overlay import HIGHLIGHT_COLOUR, OverlayLayer, overlay_svg


def test_overlay_has_layers_dashes_rings_and_legend():
    ours = (Line((0, 0), (50, 0), LineKind.VISIBLE), Arc((25, 10), 5.0, 0, 360, LineKind.HIDDEN))
    theirs = (Line((0, 0), (30, 0), LineKind.VISIBLE),)
    runs = coverage(ours, theirs).disagreements
    svg = overlay_svg([OverlayLayer("ours", "#0000ff", ours),
                       OverlayLayer("theirs", "#ff8000", theirs)],
                      "Front: ours vs theirs", ["visible: 60%"], list(runs))
    root = ET.fromstring(svg)
    ns = "{http://www.w3.org/2000/svg}"
    lines = root.findall(f"{ns}polyline")
    strokes = [p.get("stroke") for p in lines]
    assert strokes.count("#0000ff") == 2 and strokes.count("#ff8000") == 1
    assert any(p.get("stroke-dasharray") for p in lines if p.get("stroke") == "#0000ff")
    assert len(root.findall(f"{ns}circle")) == len(runs) == 2
    assert all(c.get("stroke") == HIGHLIGHT_COLOUR for c in root.findall(f"{ns}circle"))
    texts = [t.text for t in root.findall(f"{ns}text")]
    assert "Front: ours vs theirs" in texts and "visible: 60%" in texts and "ours" in texts


def test_overlay_of_nothing_is_still_a_picture():
    root = ET.fromstring(overlay_svg([OverlayLayer("ours", "#00f", ())], "empty"))
    assert int(root.get("width")) == 1600
