"""SuperModel's FreeCAD side: the adapter, document objects, page builder and commands.

``supermodel_wb.make_drawing(doc, obj, **options)`` is the headless entry point; the GUI
command calls the same function. The names below load on first use, so that
``supermodel_wb.freecad_env`` can put FreeCAD on ``sys.path`` before FreeCAD is imported.
"""

from .drawing_hook import provide as _provide_drawing_path

__all__ = ["make_drawing", "build_drawing", "SuperModelError"]


def __getattr__(name):
    if name in ("make_drawing", "build_drawing"):
        from . import api

        return getattr(api, name)
    if name == "SuperModelError":
        from .errors import SuperModelError

        return SuperModelError
    raise AttributeError(f"module 'supermodel_wb' has no attribute {name!r}")


def _build_drawing(doc, obj, **options):
    return __getattr__("build_drawing")(doc, obj, **options)


# The document object redraws its page through the drawing path, which lies above it.
_provide_drawing_path(_build_drawing)
