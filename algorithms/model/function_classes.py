"""The functions of surfaces (thesis 4.5), in their order of precedence.

The thesis ranks a surface by what it does: a Hard Interface mates with another part and is
dimensioned first, then Soft Interfaces, Guides, Dams, Boundaries and Signals. A surface
nobody classed is a Boundary. Algorithms C (6.6.1-6.6.2), D (7.3, its weights) and J (the
order of dimensioning) read them.
"""
from __future__ import annotations

__all__ = ["FUNCTION_CLASSES", "DEFAULT_CLASS", "precedence"]

FUNCTION_CLASSES = ("HardInterface", "SoftInterface", "Guide", "Dam", "Boundary", "Signal")
DEFAULT_CLASS = "Boundary"


def precedence(class_name: str | None) -> int:
    """0 for a Hard Interface, ... 5 for a Signal; an unclassed face ranks as a Boundary."""
    return FUNCTION_CLASSES.index(class_name or DEFAULT_CLASS)
