"""Our written SVG read back as what a reader sees, independently of the writer.

The writer's elements (``line``, ``polyline``, ``path`` of M, L, A and Z commands) are
parsed afresh, arcs by the SVG specification's own endpoint-to-centre conversion (SVG 1.1,
F.6.5), and sampled into points in sheet mm, y up (the SVG's y runs down). From them:

- :func:`empty_elements`: the elements that render as nothing: a line or polyline of no
  length, a path none of whose segments goes anywhere (an arc whose ends coincide is
  omitted by the renderer, F.6.2);
- :func:`hidden_under_visible_mm`: the length of a view's hidden lines lying on its
  visible ones (ISO 128 draws the visible line alone);
- :func:`distance_to_drawn`: how far points are from a view's drawn lines.
"""
from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

__all__ = ["DrawnElement", "view_elements", "empty_elements", "hidden_under_visible_mm",
           "hidden_lying_under_visible", "length_in_runs", "densified", "distance_to_drawn", "sheet_height"]

SVG = "{http://www.w3.org/2000/svg}"
#: Samples along a drawn element at most this far apart, sheet mm.
SAMPLE_SPACING_MM = 0.02
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_COMMAND = re.compile(r"[MLAZmlaz]|" + _NUMBER.pattern)


@dataclass(frozen=True)
class DrawnElement:
    """One stroked element of a view: its first class (the line kind), its data-source,
    and the points along it, sheet mm, y up (n x 2), one polyline per subpath piece."""

    kind: str
    source: str | None
    pieces: tuple[np.ndarray, ...]

    def length(self) -> float:
        return float(sum(np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in self.pieces))


def sheet_height(root: ET.Element) -> float:
    return float(root.get("viewBox").split()[3])


def _arc_points(start, end, rx: float, ry: float, rotation_deg: float, large: bool,
                sweep: bool) -> np.ndarray:
    """Points along an SVG elliptical arc segment (page coordinates), F.6.5; empty when its
    ends coincide (F.6.2: the segment is omitted)."""
    (x1, y1), (x2, y2) = start, end
    if (x1, y1) == (x2, y2):
        return np.zeros((0, 2))
    if rx == 0 or ry == 0:
        return np.array([start, end], float)
    phi = math.radians(rotation_deg)
    c, s = math.cos(phi), math.sin(phi)
    dx, dy = (x1 - x2) / 2, (y1 - y2) / 2
    xp, yp = c * dx + s * dy, -s * dx + c * dy
    rx, ry = abs(rx), abs(ry)
    grow = xp ** 2 / rx ** 2 + yp ** 2 / ry ** 2
    if grow > 1:
        rx, ry = rx * math.sqrt(grow), ry * math.sqrt(grow)
    numerator = rx ** 2 * ry ** 2 - rx ** 2 * yp ** 2 - ry ** 2 * xp ** 2
    root = math.sqrt(max(0.0, numerator / (rx ** 2 * yp ** 2 + ry ** 2 * xp ** 2)))
    sign = -1.0 if large == sweep else 1.0
    cxp, cyp = sign * root * rx * yp / ry, -sign * root * ry * xp / rx
    cx, cy = c * cxp - s * cyp + (x1 + x2) / 2, s * cxp + c * cyp + (y1 + y2) / 2
    theta1 = math.atan2((yp - cyp) / ry, (xp - cxp) / rx)
    theta2 = math.atan2((-yp - cyp) / ry, (-xp - cxp) / rx)
    delta = theta2 - theta1
    if sweep and delta < 0:
        delta += 2 * math.pi
    elif not sweep and delta > 0:
        delta -= 2 * math.pi
    count = max(2, math.ceil(abs(delta) * max(rx, ry) / SAMPLE_SPACING_MM) + 1)
    t = theta1 + np.linspace(0.0, delta, count)
    return np.c_[cx + rx * c * np.cos(t) - ry * s * np.sin(t),
                 cy + rx * s * np.cos(t) + ry * c * np.sin(t)]


def _path_pieces(d: str) -> list[np.ndarray]:
    """Each segment of a path of absolute M, L, A and Z commands, as page points."""
    tokens = _COMMAND.findall(d)
    pieces: list[np.ndarray] = []
    position = start = (0.0, 0.0)
    command, k = "M", 0
    while k < len(tokens):
        if tokens[k] in "MLAZ" and not _NUMBER.fullmatch(tokens[k]):
            command = tokens[k]
            k += 1
            if command == "Z":
                pieces.append(np.array([position, start], float))
                position = start
            continue
        if command in "ML":
            point = (float(tokens[k]), float(tokens[k + 1]))
            k += 2
            if command == "M":
                position = start = point
                command = "L"  # further pairs after M are line-tos
                continue
            pieces.append(np.array([position, point], float))
            position = point
        elif command == "A":
            rx, ry, rotation, large, sweep, x, y = map(float, tokens[k:k + 7])
            k += 7
            pieces.append(_arc_points(position, (x, y), rx, ry, rotation, bool(large),
                                      bool(sweep)))
            position = (x, y)
        else:
            raise ValueError(f"path command {command!r} not read: {d[:80]}")
    return pieces


def _page_pieces(element: ET.Element) -> list[np.ndarray]:
    tag = element.tag.removeprefix(SVG)
    if tag == "line":
        return [np.array([[float(element.get("x1")), float(element.get("y1"))],
                          [float(element.get("x2")), float(element.get("y2"))]])]
    if tag == "polyline":
        numbers = [float(v) for v in _NUMBER.findall(element.get("points"))]
        return [np.array(numbers, float).reshape(-1, 2)]
    if tag == "path":
        return _path_pieces(element.get("d"))
    if tag == "circle":
        r = float(element.get("r"))
        t = np.linspace(0, 2 * math.pi, max(8, math.ceil(2 * math.pi * r / SAMPLE_SPACING_MM)))
        return [np.c_[float(element.get("cx")) + r * np.cos(t),
                      float(element.get("cy")) + r * np.sin(t)]]
    return []


def densified(points: np.ndarray) -> np.ndarray:
    """A polyline with points inserted so that none is more than the sample spacing apart."""
    if len(points) < 2:
        return points
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        count = max(1, math.ceil(float(np.linalg.norm(b - a)) / SAMPLE_SPACING_MM))
        out.append(a + (b - a) * np.linspace(0, 1, count + 1)[1:, None])
    return np.vstack(out)


def _stroked(root: ET.Element):
    """Every stroked element under the views and dimensions (not the sheet's frame)."""
    for group in ("views", "dimensions"):
        node = root.find(f".//{SVG}g[@id='{group}']")
        for element in node.iter() if node is not None else ():
            if element.tag.removeprefix(SVG) in ("line", "polyline", "path", "circle") \
                    and element.get("fill") in (None, "none"):
                yield element


def empty_elements(svg_text: str) -> list[str]:
    """The stroked elements of the views and dimensions that render as nothing."""
    root = ET.fromstring(svg_text)
    return [ET.tostring(e, encoding="unicode")[:200] for e in _stroked(root)
            if sum(float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
                   for p in _page_pieces(e) if len(p) > 1) == 0.0]


def view_elements(svg_text: str, view: str) -> list[DrawnElement]:
    """The stroked elements of one view, sampled, sheet mm y up."""
    root = ET.fromstring(svg_text)
    height = sheet_height(root)
    group = root.find(f".//{SVG}g[@id='view-{view}']")
    if group is None:
        raise KeyError(f"the SVG has no view {view!r}")
    found = []
    for element in group.iter():
        pieces = [densified(p) for p in _page_pieces(element) if len(p) > 1]
        if pieces:
            kind = (element.get("class") or "").split()[0]
            found.append(DrawnElement(kind, element.get("data-source"), tuple(
                np.c_[p[:, 0], height - p[:, 1]] for p in pieces)))
    return found


def distance_to_drawn(points: np.ndarray, elements: list[DrawnElement],
                      reach: float = 0.1) -> np.ndarray:
    """Distance from each point (n x 2, sheet mm) to the nearest sample of ``elements``
    (exact to within half the sample spacing), ``inf`` where none lies within ``reach``."""
    samples = np.vstack([p for e in elements for p in e.pieces]) if elements \
        else np.zeros((0, 2))
    points = np.asarray(points, float).reshape(-1, 2)
    result = np.full(len(points), np.inf)
    if not len(samples) or not len(points):
        return result
    low = np.minimum(samples.min(axis=0), points.min(axis=0)) - 2 * reach
    width = int(np.floor((max(samples[:, 0].max(), points[:, 0].max()) - low[0]) / reach)) + 3

    def cell_keys(xy: np.ndarray) -> np.ndarray:
        cells = np.floor((xy - low) / reach).astype(np.int64)
        return cells[:, 1] * width + cells[:, 0]

    order = np.argsort(cell_keys(samples), kind="stable")
    sorted_keys = cell_keys(samples)[order]
    own = cell_keys(points)
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            query = own + dj * width + di
            first = np.searchsorted(sorted_keys, query, "left")
            counts = np.searchsorted(sorted_keys, query, "right") - first
            rows = np.repeat(np.arange(len(points)), counts)
            if not len(rows):
                continue
            slots = np.arange(len(rows)) - np.repeat(np.cumsum(counts) - counts, counts) \
                + np.repeat(first, counts)
            gaps = np.linalg.norm(samples[order[slots]] - points[rows], axis=1)
            np.minimum.at(result, rows, gaps)
    result[result > reach] = np.inf
    return result


def hidden_under_visible_mm(svg_text: str, view: str, tolerance: float = 0.05,
                            min_run: float = 1.0) -> float:
    """Sheet length of the view's hidden lines lying on its visible ones (see
    :func:`hidden_lying_under_visible`)."""
    return hidden_lying_under_visible(view_elements(svg_text, view), tolerance, min_run)


def hidden_lying_under_visible(elements: list[DrawnElement], tolerance: float = 0.05,
                               min_run: float = 1.0) -> float:
    """Sheet length of the ``hidden`` elements lying within ``tolerance`` of the
    ``visible`` ones in runs at least ``min_run`` long (a hidden line crossing a visible
    one is not under it)."""
    visible = [e for e in elements if e.kind == "visible"]
    return sum(length_in_runs(
        element, lambda points: distance_to_drawn(points, visible) <= tolerance
        + SAMPLE_SPACING_MM / 2, min_run) for element in elements if element.kind == "hidden")


def length_in_runs(element: DrawnElement, passes, min_run: float) -> float:
    """Sheet length of the element's runs at least ``min_run`` long of steps whose two
    ends ``passes`` (points -> bool array)."""
    total = 0.0
    for piece in element.pieces:
        mask = passes(piece)
        steps = np.linalg.norm(np.diff(piece, axis=0), axis=1)
        covered = mask[:-1] & mask[1:]
        edges = np.flatnonzero(np.diff(np.r_[0, covered.astype(np.int8), 0]))
        runs = [float(steps[first:last].sum()) for first, last in zip(edges[::2], edges[1::2])]
        total += sum(run for run in runs if run >= min_run)
    return total
