"""A whole description given at a question ("the red mug on the left" when asked the colour):
mixed initiative, in flows that accept descriptions (``descriptions: true``).

When the answer says only what was asked ("red"), or says nothing the reference parser
knows, the question's own reading stands, exactly as in a one-attribute flow. When it says
more (another attribute, a side, a landmark, an ordinal, a negation), the whole reference
is applied to the candidates at once, and every attribute it named counts as asked.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

from ..reference.parse import Reference
from ..reference.resolution import resolve

if TYPE_CHECKING:
    from .base import Context
    from .narrowing import Guards

__all__ = ["MARK", "absent_kind", "apply_description", "correct", "corrects_to", "is_description", "read_description"]

#: How an understood description travels as an answer's value (the kinds' values are text).
MARK = "description:"


def read_description(ctx: Context, text: str, asked: str, plain: str | None) -> str | None:
    """The answer's value: ``plain`` (the question's own reading) unless the answer is a
    description that says more than the question asked (then the encoded reference)."""
    ref = ctx.understand(text)
    if ref is None or ref.empty:
        return plain
    if absent_kind(ctx, ref):
        return None  # "the black cup" where there is no cup: said so, and asked again
    says_more = set(ref.attributes) - {asked} or ref.negated or ref.landmark or ref.ordinal or ref.extreme \
        or ref.size or ref.other or (ref.side and asked)  # a side answers a location question itself
    if plain is not None and not says_more:
        return plain
    return MARK + json.dumps(ref.to_dict(), sort_keys=True)


def absent_kind(ctx: Context, ref: Reference) -> str | None:
    """The kind of thing ``ref`` names that no object of the scene is ("cup"), if any."""
    kind = ref.attributes.get("category")
    return kind if kind is not None and not any(o.category == kind for o in ctx.scene.objects) else None


def is_description(value: str) -> bool:
    return value.startswith(MARK)


def _decode(value: str) -> Reference:
    return Reference.from_dict(json.loads(value[len(MARK):]))


def apply_description(ctx: Context, pool: list[int], value: str) -> Guards:
    """Narrow ``pool`` to what the encoded reference ``value`` fits; remember its values.

    An answer that changes what was said before ("no, I meant a plate" after "a mug", "not
    red, blue") corrects it: what was said, with the corrected values replaced and the rest
    kept, over every object not rejected (a location halving answered before is asked again)."""
    ref = _decode(value)
    n = ctx.narrowing
    changed = {a for a, v in ref.attributes.items() if n.slots.get(a, v) != v} | \
        {a for a, vs in ref.negated.items() if n.slots.get(a) in vs}
    if changed:
        before, n.slots = n.slots, {a: v for a, v in n.slots.items() if a not in changed}
        merged, found = _corrected(ctx, value)
        if found:
            n.slots, n.asked = dict(merged.attributes), list(merged.attributes)
            n.region, n.split_step = (0.0, 0.0, float(ctx.scene.width), float(ctx.scene.height)), 0
        else:
            n.slots = before
        return n.filter_to(found)
    n.slots.update(ref.attributes)
    n.asked.extend(a for a in ref.attributes if a not in n.asked)
    return n.filter_to(resolve(ref, ctx.scene, pool, shown=n.candidates if ref.other else ()))


def _corrected(ctx: Context, value: str) -> tuple[Reference, list[int]]:
    ref = _decode(value)
    n = ctx.narrowing
    # "the other mug": any other mug; "the other one": another of what was said
    said = ref.attributes if ref.other and ref.attributes else {**n.slots, **ref.attributes}
    merged = Reference(said, ref.negated, ref.side, ref.extreme, ref.ordinal, ref.size,
                       ref.other, ref.relation, ref.landmark, ref.second)
    pool = [i for i in ctx.scene.ids if i not in n.rejected]
    return merged, resolve(merged, ctx.scene, pool)


def corrects_to(ctx: Context, value: str) -> list[int]:
    """The objects a correction at "is this it?" would leave (before the shown one is rejected)."""
    return _corrected(ctx, value)[1]


def correct(ctx: Context, value: str) -> None:
    """A correction at "is this it?": what was said before, with the corrected values replaced
    (the others kept; "the other mug" keeps only what it says, "the other one" all that was
    said before), over every object not
    rejected; the next reset starts from what fits. A correction that fits nothing is a plain
    "no"."""
    merged, found = _corrected(ctx, value)
    n = ctx.narrowing
    if found:
        n.corrected, n.slots = found, dict(merged.attributes)
