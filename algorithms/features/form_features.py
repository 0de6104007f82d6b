"""Form features other than holes, recognised on the neutral model: what a draughtsman
sizes on a part with no draughting history (issue 13 item 2).

Each feature states its sizes as measures (:mod:`.measures`); the dimensioning scheme
decides which are drawn, and turns a linear size between two levels of a principal
direction into a strut of that direction's chain (4.4), so it is never stated twice.
"""
from __future__ import annotations

from ..model.brep import BRepModel
from .blends import blend_features
from .measures import FormFeature
from .slots import slot_features
from .turned import turned_features

__all__ = ["form_features"]


def form_features(model: BRepModel) -> tuple[FormFeature, ...]:
    """Every form feature of ``model`` other than its holes: blends and chamfers
    (:mod:`.blends`), turned diameters and bosses (:mod:`.turned`), slots, keyways and
    pockets (:mod:`.slots`)."""
    return blend_features(model) + turned_features(model) + slot_features(model)
