"""Locations along one principal direction: Hillyard's chain made complete and not
redundant (4.4; issue 13 items 3-4).

The Levels along the direction (:mod:`.levels`) are the chain's Nodes. Struts join them:
first the sizes the scheme already states (the values typed in the history, features'
widths and depths, a pattern's pitch, which also fixes every other member of the
pattern), then the overall size, then one dimension from the datum to each piece of the
chain not yet joined to it (datum dimensioning: W = t, the least, :mod:`..decisions.
hillyard`). A union-find over the Levels keeps the chain free of loops: a strut between
two Levels already joined would state a size twice; it is dropped and recorded as
redundant, except the overall size, which a draughtsman still shows as a reference
dimension in parentheses (ISO 129-1). What no strut reaches is recorded as undetermined.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..decisions.hillyard import analyse_scheme
from .levels import Level

__all__ = ["Strut", "Chain", "close_chain", "level_index"]


@dataclass(frozen=True)
class Strut:
    """A proposed linear dimension between the Levels at positions ``low`` and ``high``
    along the direction, with ``unites`` further positions it fixes (a pattern's other
    members); ``what`` is its role, ``payload`` what the scheme needs to state it."""

    low: float
    high: float
    what: str
    payload: object = None
    unites: tuple[float, ...] = ()


@dataclass(frozen=True)
class Chain:
    """The outcome along one direction: the struts kept (each as a (strut, level index,
    level index) with ``reference`` for an overall size that closes a loop), the dropped
    ones, the Levels left undetermined, Hillyard's W of the kept scheme, and whether a
    feature is centred on the mirror plane (then its centre line must be drawn)."""

    kept: tuple[tuple[Strut, int, int, bool], ...]
    dropped: tuple[Strut, ...]
    undetermined: tuple[int, ...]
    worst_case: float | None
    mirror_used: bool = False


class _Pieces:
    def __init__(self, count: int) -> None:
        self.parent = list(range(count))

    def root(self, k: int) -> int:
        while self.parent[k] != k:
            self.parent[k] = self.parent[self.parent[k]]
            k = self.parent[k]
        return k

    def join(self, a: int, b: int) -> bool:
        ra, rb = self.root(a), self.root(b)
        if ra == rb:
            return False
        self.parent[rb] = ra
        return True


def level_index(levels: list[Level], position: float, slack: float) -> int:
    """The index of the Level at ``position``, a bare Level inserted there if none is
    (a pitch circle's centre with nothing on its axis)."""
    for i, level in enumerate(levels):
        if abs(level.position - position) <= slack:
            return i
    levels.append(Level(round(position, 9)))
    levels.sort(key=lambda lv: lv.position)
    return next(i for i, lv in enumerate(levels) if lv.position == round(position, 9))


def close_chain(levels: list[Level], datum: int, sizes: list[Strut], overall: Strut | None,
                locate: Callable[[list[Level]], Strut | None], slack: float,
                mirror: float | None = None) -> Chain:
    """Keep ``sizes`` that add no loop, the ``overall`` size unless a size already
    spans it (as a reference when it closes a loop), then ``locate(piece_levels)`` -> a
    Strut from the datum for each piece still apart. Positions index ``levels`` (which
    may grow by bare Levels).

    ``mirror``: the part is symmetric about the plane there, shown by its centre line
    (ISO 129-1: a symmetric feature is not located from the centre plane as well). A
    size between two Levels mirrored about it (the overall size, a rib's thickness, a
    pattern's pitch across it) then fixes them from that plane, which the overall size
    fixes in turn; mirrored Levels still apart are sized across the plane ("symmetric")
    instead of each being located."""
    positions = [p for strut in sizes + ([overall] if overall else [])
                 for p in (strut.low, strut.high, *strut.unites)]
    for position in positions + ([mirror] if mirror is not None else []):
        level_index(levels, position, slack)
    datum_position = levels[datum].position
    pieces = _Pieces(len(levels))
    kept: list[tuple[Strut, int, int, bool]] = []
    dropped: list[Strut] = []
    implied: list[tuple[int, int]] = []
    for strut in sizes:
        i, j = (level_index(levels, p, slack) for p in (strut.low, strut.high))
        if pieces.join(i, j):
            kept.append((strut, i, j, False))
        else:
            dropped.append(strut)
        for position in strut.unites:
            k = level_index(levels, position, slack)
            if pieces.join(i, k):
                implied.append((i, k))
    if overall is not None:
        i, j = (level_index(levels, p, slack) for p in (overall.low, overall.high))
        if not any({a, b} == {i, j} for _, a, b, _ in kept):
            kept.append((overall, i, j, not pieces.join(i, j)))
    middle = level_index(levels, mirror, slack) if mirror is not None else None
    mirror_used = middle is not None and _centre_on_mirror(levels, pieces, kept, implied,
                                                           middle, slack)
    datum = level_index(levels, datum_position, slack)
    for group in _apart(pieces, len(levels), datum):
        strut = locate([levels[k] for k in group])
        if strut is None:
            continue
        i, j = (level_index(levels, p, slack) for p in (strut.low, strut.high))
        if pieces.join(i, j):
            kept.append((strut, i, j, False))
    # A mirror plane nothing is centred on is no Node to fix (a plate's mid-thickness).
    undetermined = tuple(k for k in range(len(levels)) if pieces.root(k) != pieces.root(datum)
                         and not (k == middle and not mirror_used and not levels[k].faces))
    return Chain(tuple(kept), tuple(dropped), undetermined,
                 _worst_case(len(levels), kept, implied, datum, undetermined), mirror_used)


def _centre_on_mirror(levels: list[Level], pieces: _Pieces, kept: list, implied: list,
                      middle: int, slack: float) -> bool:
    """Join to the mirror plane's Level every kept strut's mirrored pair, then size the
    mirrored pairs still apart across the plane, each joined to it likewise; whether
    anything but the overall size is centred on it (its centre line is then needed)."""
    centre = levels[middle].position
    used = bool(levels[middle].faces)

    def mirrored(i: int, j: int) -> bool:
        return i != j and abs(levels[i].position + levels[j].position - 2 * centre) <= slack

    for strut, i, j, _ in list(kept):
        if mirrored(i, j) and pieces.join(middle, i):
            implied.append((middle, i))
            used = used or strut.what != "overall"
    for i in range(len(levels)):
        j = next((k for k in range(len(levels)) if k > i and mirrored(i, k)), None)
        if j is None or pieces.root(i) == pieces.root(middle) or \
                pieces.root(j) == pieces.root(middle) or pieces.root(i) == pieces.root(j):
            continue
        pieces.join(i, j)
        kept.append((Strut(levels[i].position, levels[j].position, "symmetric"), i, j, False))
        pieces.join(middle, i)
        implied.append((middle, i))
        used = True
    return used


def _apart(pieces: _Pieces, count: int, datum: int) -> list[list[int]]:
    """The pieces not joined to the datum, each as its Level indices, nearest first."""
    groups: dict[int, list[int]] = {}
    for k in range(count):
        root = pieces.root(k)
        if root != pieces.root(datum):
            groups.setdefault(root, []).append(k)
    return sorted(groups.values(), key=lambda g: min(abs(k - datum) for k in g))


def _worst_case(count: int, kept, implied, datum: int, undetermined) -> float | None:
    """W of the kept struts in units of t (4.4), a pattern's members fixed through it
    counted as struts (each pitch varies by t too), None when some Level is undetermined;
    a reference dimension is no strut (it is not toleranced)."""
    if undetermined or count < 2:
        return None
    struts = [(i, j) for _, i, j, reference in kept if not reference and i != j] + implied
    analysis = analyse_scheme(count, struts, datum, 1.0)
    return None if analysis.worst_case is None else float(np.round(analysis.worst_case, 9))
