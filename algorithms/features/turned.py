"""(being written)"""
from __future__ import annotations

from ..model.brep import BRepModel
from .measures import FormFeature


def turned_features(model: BRepModel) -> tuple[FormFeature, ...]:
    return ()
