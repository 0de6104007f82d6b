"""Vectorised ranges: the one numpy idiom behind every grid query of the hidden-line core.

A grid lookup gives, for each query, a run ``[start, start + count)`` of a sorted array;
``expand_ranges`` lists every (query, slot) pair of those runs without a Python loop.
"""
from __future__ import annotations

import numpy as np

__all__ = ["expand_ranges"]


def expand_ranges(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, slot) for every slot of the ranges ``[starts[row], starts[row] + counts[row])``."""
    counts = np.asarray(counts, dtype=np.int64)
    rows = np.repeat(np.arange(len(counts)), counts)
    within = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    return rows, np.repeat(np.asarray(starts, dtype=np.int64), counts) + within
