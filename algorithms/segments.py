"""Plane segment geometry shared by the hidden-line core and the comparisons."""
from __future__ import annotations

import numpy as np

__all__ = ["point_segment_distance"]


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact distance from each point p to the segment a-b (row-wise, n x 2 each)."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(denom > 0.0, denom, 1.0), 0.0, 1.0)
    return np.hypot(*(p - (a + t[:, None] * ab)).T)
