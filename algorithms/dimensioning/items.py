"""The records of a dimensioning scheme: each annotation a reader will see, what it
measures in model terms, why it is there, and the scheme's account of itself."""
from __future__ import annotations

from dataclasses import dataclass

from ..annotation.callouts import Callout
from ..decisions.records import DecisionRecord
from ..features.measures import AngleMeasure, LinearMeasure, Measure

__all__ = ["Source", "DimensionItem", "DimensionScheme", "measure_ends"]


def measure_ends(measure) -> tuple:
    """The model points a measure's dimension ends at: a length's two, an angle's apex
    (where its two lines start), none for a circle (its centre is drawn with it)."""
    if isinstance(measure, LinearMeasure):
        return measure.points
    if isinstance(measure, AngleMeasure):
        return (measure.lines[0][0],)
    return ()


@dataclass(frozen=True)
class Source:
    """Where an item's value comes from: ``kind`` "history" (the value the designer
    typed, 10.1.1), "feature" (recognised on the neutral model) or "geometry" (a level,
    an overall size); ``detail`` a code: "Pad.Length", "hole.through.counterbore",
    "overall_size", "location"."""

    kind: str
    detail: str

    def as_report(self) -> dict:
        return {"from": self.kind, "detail": self.detail}


@dataclass(frozen=True)
class DimensionItem:
    """One annotation of the scheme: its callout (text, values, count, tolerance), the
    view it is drawn on, the model faces it measures (every occurrence for a pattern),
    what it measures (``measure``: the first value's geometry), its source, the function
    class of the surface it serves, the datum it is measured from (None for a size), and
    the decision record of why it is stated (``reason``). ``direction`` is the model
    direction (a principal direction's name) a linear location or size runs along, or
    None; ``leader`` an item drawn as a note on a leader (a hole callout, a chamfer)."""

    name: str
    callout: Callout
    view: str
    references: tuple[str, ...]
    measure: Measure
    source: Source
    reason: DecisionRecord
    function_class: str | None = None
    datum: str | None = None
    direction: str | None = None
    leader: bool = False

    @property
    def kind(self) -> str:
        return self.callout.kind


@dataclass(frozen=True)
class DimensionScheme:
    """Algorithm J's scheme for the whole model: the items in class order, the datum
    records per principal direction, what is left undetermined and what is stated twice
    (both empty when the scheme is complete and not redundant), Hillyard's W per
    direction, and the planes of symmetry the scheme relies on, (direction, position): their centre lines
    must be drawn; ``omitted`` the sizes a feature has that the chain already holds (a
    second slot's width between Levels already joined), not stated again."""

    items: tuple[DimensionItem, ...]
    datums: tuple = ()
    undetermined: tuple[str, ...] = ()
    redundant: tuple[str, ...] = ()
    hillyard: tuple[dict, ...] = ()
    symmetry: tuple[tuple[tuple[float, float, float], float], ...] = ()
    omitted: tuple[str, ...] = ()

    @property
    def complete(self) -> bool:
        return not self.undetermined

    def on_view(self, view: str) -> tuple[DimensionItem, ...]:
        return tuple(i for i in self.items if i.view == view)
