"""The drawing path as the document object sees it, provided by the package.

``supermodel_wb.objects.SuperModel`` redraws its page with ``build_drawing``, and
``build_drawing`` makes SuperModel objects: an import either way round would be a cycle.
So the object calls :func:`build_drawing` here, which forwards to the function that
``supermodel_wb/__init__.py`` provides; the package always runs first, since FreeCAD
imports it to restore a SuperModel proxy. Nothing here imports FreeCAD, so the package
can provide it before FreeCAD is on the path.
"""
from __future__ import annotations

from typing import Callable

__all__ = ["provide", "build_drawing"]

_provided: dict[str, Callable[..., object]] = {}


def provide(drawing_path: Callable[..., object]) -> None:
    """Set the function :func:`build_drawing` forwards to."""
    _provided["build_drawing"] = drawing_path


def build_drawing(doc, obj, **options):
    """``supermodel_wb.api.build_drawing(doc, obj, **options)``, as provided."""
    return _provided["build_drawing"](doc, obj, **options)
