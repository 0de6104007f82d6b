"""Geometry the stages share.

Vectorised ranges: the one numpy idiom behind every grid query of the hidden-line core.

A grid lookup gives, for each query, a run ``[start, start + count)`` of a sorted array;
``expand_ranges`` lists every (query, slot) pair of those runs without a Python loop.
"""
from __future__ import annotations

import numpy as np

__all__ = ["expand_ranges", "point_segment_distance", "box_pairs"]


def expand_ranges(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, slot) for every slot of the ranges ``[starts[row], starts[row] + counts[row])``."""
    counts = np.asarray(counts, dtype=np.int64)
    rows = np.repeat(np.arange(len(counts)), counts)
    within = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    return rows, np.repeat(np.asarray(starts, dtype=np.int64), counts) + within


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact distance from each point p to the segment a-b (row-wise, n x 2 each)."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(denom > 0.0, denom, 1.0), 0.0, 1.0)
    return np.hypot(*(p - (a + t[:, None] * ab)).T)


def box_pairs(low_a, high_a, low_b, high_b) -> tuple[np.ndarray, np.ndarray]:
    """(i, j): every box i of a that overlaps box j of b, through a grid over b."""
    if len(low_a) == 0 or len(low_b) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    origin = low_b.min(axis=0)
    size = int(np.clip(np.sqrt(len(low_b)) * 2, 1, 1024))
    cell = max(float((high_b.max(axis=0) - origin).max()), 1e-9) / size * (1 + 1e-9)

    def cells(low, high):
        c0 = np.clip(np.floor((low - origin) / cell).astype(np.int64), 0, size - 1)
        c1 = np.clip(np.floor((high - origin) / cell).astype(np.int64), 0, size - 1)
        nx = c1[:, 0] - c0[:, 0] + 1
        box, local = expand_ranges(np.zeros(len(low)), nx * (c1[:, 1] - c0[:, 1] + 1))
        return box, (c0[box, 1] + local // nx[box]) * size + c0[box, 0] + local % nx[box]

    b_box, b_key = cells(low_b, high_b)
    order = np.argsort(b_key, kind="stable")
    b_box, b_key = b_box[order], b_key[order]
    a_box, a_key = cells(low_a, high_a)
    start = np.searchsorted(b_key, a_key, side="left")
    row, slot = expand_ranges(start, np.searchsorted(b_key, a_key, side="right") - start)
    i, j = a_box[row], b_box[slot]
    pair = np.unique(i * len(low_b) + j)
    i, j = pair // len(low_b), pair % len(low_b)
    overlap = np.all((low_a[i] <= high_b[j]) & (low_b[j] <= high_a[i]), axis=1)
    return i[overlap], j[overlap]
