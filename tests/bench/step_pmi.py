"""Strip the semantic and graphic PMI from a STEP AP242 file, so a benchmark cannot read
the human's dimensions from the part it draws.

Plain Python, no FreeCAD. The DATA section is split into entity instances; the PMI
entities (dimensions, tolerances, datums, the shape aspects they point at, the
annotations and their presentation) are the seeds. Removed too: every instance that
refers to a removed one (else the copy would hold dangling references), and every
instance that only removed ones referred to (the PMI's own values, placements and
tessellated graphics). What stays is what the product and its solid need.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

#: Entity types that carry PMI, matched against every type name of an instance (a
#: complex instance ``(A() B())`` has several); DIMENSIONAL_EXPONENTS is a unit's, not
#: PMI. SHAPE_ASPECT is among them: in these
#: files a shape aspect exists only to be what a dimension, tolerance or datum applies to.
PMI_TYPES = re.compile(
    r"^(DIMENSIONAL_(?!EXPONENTS)\w+|ANGULAR_LOCATION|ANGULAR_SIZE|SHAPE_DIMENSION_REPRESENTATION"
    r"|\w+_TOLERANCE|TOLERANCE_\w+|LIMITS_AND_FITS|DATUM\w*|\w*DATUM_TARGET\w*"
    r"|\w*SHAPE_ASPECT\w*|ALL_AROUND_SHAPE_ASPECT|DRAUGHTING_\w+|ANNOTATION_\w+"
    r"|\w+_ANNOTATION_OCCURRENCE|TESSELLATED_\w+|MODEL_GEOMETRIC_VIEW|CAMERA_MODEL\w*"
    r"|VIEW_VOLUME|MECHANICAL_DESIGN_AND_DRAUGHTING_RELATIONSHIP"
    r"|CHARACTERIZED_ITEM_WITHIN_REPRESENTATION|FEATURE_FOR_DATUM_TARGET_RELATIONSHIP"
    r"|GEOMETRIC_ITEM_SPECIFIC_USAGE)$")
#: The types a stripped copy must not hold (the check that the answers are gone).
ANSWER_TYPES = re.compile(r"^(DIMENSIONAL_(?!EXPONENTS)\w+|\w+_TOLERANCE|DATUM\w*|PLUS_MINUS_TOLERANCE"
                          r"|\w*SHAPE_ASPECT\w*|DRAUGHTING_CALLOUT\w*|ANNOTATION_\w+"
                          r"|\w+_ANNOTATION_OCCURRENCE)$")

_INSTANCE_START = re.compile(r"#(\d+)\s*=\s*")
_REFERENCE = re.compile(r"#(\d+)")
_TYPE_NAME = re.compile(r"([A-Z][A-Z0-9_]*)\s*\(")


@dataclass(frozen=True)
class StepInstance:
    number: int
    text: str                      # "#12=PLANE(...);" as written (strings kept)
    types: tuple[str, ...]         # every type name of the instance
    references: frozenset[int]     # the instances it refers to


@dataclass(frozen=True)
class StripResult:
    text: str
    removed_by_type: dict[str, int]
    kept: int


def _without_strings(text: str) -> str:
    """``text`` with every quoted string blanked ('' is a quote inside a string), so a
    '#12' or ';' or '(' inside a name is not read as syntax."""
    return re.sub(r"'(?:[^']|'')*'", "''", text)


def split_statements(data: str) -> list[str]:
    """The statements of a DATA section, each ending with its ';' (none inside strings)."""
    statements, start, in_string = [], 0, False
    for index, char in enumerate(data):
        if char == "'":
            in_string = not in_string   # '' toggles twice: stays in the string
        elif char == ";" and not in_string:
            statements.append(data[start:index + 1].strip())
            start = index + 1
    return [s for s in statements if s]


def parse_instance(statement: str) -> StepInstance | None:
    """The instance a statement defines, or None for anything else (e.g. "ENDSEC;")."""
    match = _INSTANCE_START.match(statement)
    if not match:
        return None
    body = _without_strings(statement[match.end():])
    if body.startswith("("):
        # A complex instance: only the names at depth 1 are types, not nested typed values.
        types = tuple(name for name, depth in _names_with_depth(body) if depth == 1)
    else:
        types = tuple(_TYPE_NAME.findall(body)[:1])
    return StepInstance(int(match.group(1)), statement, types,
                        frozenset(int(n) for n in _REFERENCE.findall(body)))


def _names_with_depth(body: str):
    depth = 0
    for token in re.finditer(r"[A-Z][A-Z0-9_]*|\(|\)", body):
        if token.group() == "(":
            depth += 1
        elif token.group() == ")":
            depth -= 1
        else:
            yield token.group(), depth


def _split_file(text: str) -> tuple[str, str, str]:
    """Header up to and including "DATA;", the DATA body, the rest from its "ENDSEC;"."""
    start = re.search(r"^\s*DATA\s*;", text, re.MULTILINE)
    if not start:
        raise ValueError("no DATA section")
    end = re.search(r"^\s*ENDSEC\s*;", text[start.end():], re.MULTILINE)
    if not end:
        raise ValueError("DATA section without ENDSEC")
    stop = start.end() + end.start()
    return text[:start.end()], text[start.end():stop], text[stop:]


def instances_of(text: str) -> dict[int, StepInstance]:
    _, data, _ = _split_file(text)
    found = (parse_instance(s) for s in split_statements(data))
    return {i.number: i for i in found if i is not None}


def _removed_numbers(instances: dict[int, StepInstance]) -> set[int]:
    removed = {n for n, i in instances.items() if any(PMI_TYPES.match(t) for t in i.types)}
    referrers: dict[int, set[int]] = {}
    for number, instance in instances.items():
        for target in instance.references:
            referrers.setdefault(target, set()).add(number)
    # Upwards: whatever refers to a removed instance goes too (no dangling references).
    stack = list(removed)
    while stack:
        for referrer in referrers.get(stack.pop(), ()):
            if referrer not in removed:
                removed.add(referrer)
                stack.append(referrer)
    # Downwards: keep only what a kept root (an instance nobody refers to) reaches.
    roots = [n for n in instances if n not in removed and not referrers.get(n)]
    reached, stack = set(roots), list(roots)
    while stack:
        for target in instances[stack.pop()].references:
            if target in instances and target not in reached and target not in removed:
                reached.add(target)
                stack.append(target)
    return set(instances) - reached


def strip_pmi(text: str) -> StripResult:
    """The STEP file ``text`` without its PMI (see the module's docstring)."""
    head, data, tail = _split_file(text)
    instances = {i.number: i for i in (parse_instance(s) for s in split_statements(data))
                 if i is not None}
    removed = _removed_numbers(instances)
    by_type: dict[str, int] = {}
    for number in removed:
        name = " ".join(instances[number].types) or "?"
        by_type[name] = by_type.get(name, 0) + 1
    kept = [i.text for n, i in sorted(instances.items()) if n not in removed]
    return StripResult(head + "\n" + "\n".join(kept) + "\n" + tail.lstrip("\n"),
                       dict(sorted(by_type.items())), len(kept))


def answer_entities(text: str) -> dict[str, int]:
    """How many instances of each PMI answer type ``text`` holds (empty when stripped)."""
    counts: dict[str, int] = {}
    for instance in instances_of(text).values():
        for name in instance.types:
            if ANSWER_TYPES.match(name):
                counts[name] = counts.get(name, 0) + 1
    return counts


def dangling_references(text: str) -> set[int]:
    """Instance numbers referred to but not defined (must be empty for a sound copy)."""
    instances = instances_of(text)
    return {r for i in instances.values() for r in i.references} - set(instances)
