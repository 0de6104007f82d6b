"""ISO 5455 scales: the series, formatting and choosing the largest that fits."""
from __future__ import annotations

import pytest

from algorithms.standards import STANDARD_SCALES, format_scale, largest_standard_scale_at_most


def test_series_is_the_iso_5455_list_largest_first() -> None:
    assert STANDARD_SCALES == (50, 20, 10, 5, 2, 1, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01)
    assert all(isinstance(s, float) for s in STANDARD_SCALES)


@pytest.mark.parametrize("scale, text", [
    (1.0, "1:1"), (2.0, "2:1"), (50.0, "50:1"), (0.5, "1:2"), (0.2, "1:5"),
    (0.1, "1:10"), (0.05, "1:20"), (0.01, "1:100"), (0.4, "1:2.5"), (1 / 3, "1:3"),
])
def test_format_scale(scale: float, text: str) -> None:
    assert format_scale(scale) == text


@pytest.mark.parametrize("bad", [0.0, -1.0, float("inf"), float("nan")])
def test_format_scale_rejects_non_positive(bad: float) -> None:
    with pytest.raises(ValueError):
        format_scale(bad)


@pytest.mark.parametrize("factor, scale", [
    (100.0, 50.0), (50.0, 50.0), (3.0, 2.0), (1.0, 1.0), (0.999, 0.5), (0.7, 0.5),
    (0.5 - 1e-12, 0.5), (0.19, 0.1), (0.011, 0.01), (0.01, 0.01),
])
def test_largest_standard_scale_at_most(factor: float, scale: float) -> None:
    assert largest_standard_scale_at_most(factor) == scale


def test_below_the_smallest_scale_is_an_error_naming_it() -> None:
    with pytest.raises(ValueError, match="1:100"):
        largest_standard_scale_at_most(0.009)
