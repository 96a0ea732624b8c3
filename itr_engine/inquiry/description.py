"""A whole description given at a question ("the red mug on the left" when asked the colour):
mixed initiative, in flows that accept descriptions (``descriptions: true``).

When the answer says only what was asked ("red"), or says nothing the reference parser
knows, the question's own reading stands, exactly as in a one-attribute flow. When it says
more (another attribute, a side, a landmark, an ordinal, a negation), the whole reference
is applied to the candidates at once, and every attribute it named counts as asked.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

from ..descriptions import not_there
from ..phrases import phrase
from ..policies.base import LOCATION
from ..reference.parse import Reference
from ..reference.resolution import Fit, fit
from .base import Description

if TYPE_CHECKING:
    from .base import Context, Meaning
    from .narrowing import Guards

__all__ = ["absent_kind", "apply_description", "correct", "corrects_to", "read_description",
           "with_side"]


def read_description(ctx: Context, text: str, asked: str, plain: str | None, *, axis: tuple[str, ...] = ()
                     ) -> Meaning | None:
    """The answer's value: ``plain`` (the question's own reading) unless the answer is a
    description that says more than the question ``asked`` (an attribute, ``location`` for a
    location question, "" for "is this it?" and a choice): then the reference. So
    "no, the one at the front" at "is this it?" narrows as "the one at the front" does, and at
    "Is it one of the 2 on the left?" (``axis``: the sides it asks between) a side of the other
    way says more too (a :class:`~.base.Description` of the reference, in its plain form)."""
    ref = ctx.understand(text, asked)
    if ref is None or ref.empty:
        return plain
    if absent_kind(ctx, ref):
        return None  # "the black cup" where there is no cup: said so, and asked again
    says_more = set(ref.attributes) - {asked} or ref.negated or ref.landmark or ref.ordinal or ref.extreme \
        or ref.size or ref.other or (ref.side and (asked != LOCATION or set(ref.side.split()) - set(axis)))
    if plain is not None and not says_more:
        return plain
    return Description(_plain(ref))


def _plain(ref: Reference) -> Reference:
    """``ref`` in its plain form: its values as text, every mapping in the order of its keys (so
    the attributes a description names are remembered and counted as asked in one order,
    whatever order a parser gave them in)."""
    return Reference.from_dict(_sorted(ref.to_dict()))


def _sorted(value: Any) -> Any:
    return {k: _sorted(value[k]) for k in sorted(value)} if isinstance(value, dict) else value


def with_side(value: Description, side: str) -> Description:
    """The description ``value`` with ``side`` among its sides (the yes or no to "Is it
    one of the 2 on the left?" said with it: "no, the one at the front" is at the front right)."""
    ref = value.reference
    return Description(replace(ref, side=" ".join(dict.fromkeys([side, *ref.side.split()]))))


def absent_kind(ctx: Context, ref: Reference) -> str | None:
    """The kind of thing ``ref`` names that no object of the scene is ("cup"), if any."""
    kind = ref.attributes.get("category")
    return kind if kind is not None and not any(o.category == kind for o in ctx.scene.objects) else None


def apply_description(ctx: Context, pool: list[int], value: Description) -> Guards:
    """Narrow ``pool`` to what the description ``value`` fits; remember its values.

    An answer that changes what was said before ("no, I meant a plate" after "a mug", "not
    red, blue") corrects it: what was said, with the corrected values replaced and the rest
    kept, over every object not rejected (a location halving answered before is asked again)."""
    ref = value.reference
    n = ctx.narrowing
    changed = {a for a, v in ref.attributes.items() if n.slots.get(a, v) != v} | \
        {a for a, vs in ref.negated.items() if n.slots.get(a) in vs}
    if changed:
        before, n.slots = n.slots, {a: v for a, v in n.slots.items() if a not in changed}
        merged, found = _corrected(ctx, value)
        if found.ids:
            n.slots, n.asked = dict(merged.attributes), list(merged.attributes)
            n.reset_kinds(ctx.scene)  # a location halving asks from the whole scene again
            _say_unmet(ctx, merged.attributes, found)
            _say_counted(ctx, merged, found)
        else:
            n.slots = before
        return n.filter_to(found.ids)
    n.slots.update(ref.attributes)
    n.asked.extend(a for a in ref.attributes if a not in n.asked)
    found = fit(ref, ctx.scene, pool, shown=n.candidates if ref.other else ())
    _say_unmet(ctx, n.slots, found)
    _say_counted(ctx, ref, found)
    return n.filter_to(found.ids)


def _say_unmet(ctx: Context, said: dict[str, str], found: Fit) -> None:
    """A note for the person when the side said fitted none of the objects described: what did
    not fit, and where the nearest is (the dialogue then goes on with it)."""
    if found.unmet and found.ids:
        objects = [ctx.scene.by_id(i) for i in found.ids]
        ctx.narrowing.notes.append(not_there(said, found.unmet, objects, ctx.scene, ctx.locale))


def _say_counted(ctx: Context, ref: Reference, found: Fit) -> None:
    """A note for the person when an ordinal named no side ("the second one", "la segunda"): it
    was counted from the left, which is not the only order a person may mean (the on-screen
    list, a numbered choice), so the next question ("Is this it: ...?") comes after saying so."""
    if ref.ordinal is not None and not ref.ordinal[1] and found.ids:
        n = ref.ordinal[0]
        said = phrase(ctx.locale, "counted_last") if n < 0 else phrase(ctx.locale, "counted_from_left").format(n=n)
        ctx.narrowing.notes.append(said)


def _corrected(ctx: Context, value: Description) -> tuple[Reference, Fit]:
    ref = value.reference
    n = ctx.narrowing
    # "the other mug": any other mug; "the other one": another of what was said
    said = ref.attributes if ref.other and ref.attributes else {**n.slots, **ref.attributes}
    merged = Reference(said, ref.negated, ref.side, ref.extreme, ref.ordinal, ref.size,
                       ref.other, ref.relation, ref.landmark, ref.second)
    pool = [i for i in ctx.scene.ids if i not in n.rejected]
    return merged, fit(merged, ctx.scene, pool)


def corrects_to(ctx: Context, value: Description, *, exactly: bool = False) -> list[int]:
    """The objects a correction at "is this it?" would leave (before the shown one is rejected);
    ``exactly``: none when they fit only once a side said is let go (no object is there)."""
    found = _corrected(ctx, value)[1]
    return [] if exactly and found.unmet else found.ids


def correct(ctx: Context, value: Description) -> None:
    """A correction at "is this it?": what was said before, with the corrected values replaced
    (the others kept; "the other mug" keeps only what it says, "the other one" all that was
    said before), over every object not
    rejected; the next reset starts from what fits. A correction that fits nothing is a plain
    "no"."""
    merged, found = _corrected(ctx, value)
    n = ctx.narrowing
    if found.ids:
        n.corrected, n.slots = found.ids, dict(merged.attributes)
        _say_unmet(ctx, merged.attributes, found)
