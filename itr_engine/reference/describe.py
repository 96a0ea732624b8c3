"""How a person describes the object they mean, in one breath: the words a simulated person
over-answers with, checked by the parser and the resolver before they are said.

Dale and Reiter's incremental algorithm, as corpora of table-top references suggest people
do it: the kind of thing first (people name it even when it is redundant), then the
attributes in the vocabulary's order, each kept if it rules out some of the others; then
a side ("on the left", "at the back") or an ordinal ("the second from the left") while
others are still left. A description that still fits several is said anyway: the dialogue
goes on from there, as with a person.
"""

from __future__ import annotations

from ..attributes import UNKNOWN
from ..scene import Scene, SceneObject
from ..vocabulary import vocabulary
from .parse import Reference
from .resolution import resolve

__all__ = ["describe_target", "words_for"]

_SIDE_WORDS = {"left": "on the left", "right": "on the right", "top": "at the back", "bottom": "at the front"}
_ORDINALS = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth", 6: "sixth"}


def _fits(scene: Scene, ref: Reference) -> list[int]:
    return resolve(ref, scene, scene.ids)


def describe_target(target: SceneObject, scene: Scene, *, order: tuple[str, ...] | None = None) -> Reference:
    """The reference a person would make to ``target`` (as few words as tell it apart)."""
    vocab = vocabulary()
    names = sorted({a for o in scene.objects for a, v in o.attributes.items() if v != UNKNOWN}, key=vocab.rank)
    chosen: dict[str, str] = {}
    head = "category" if target.category != UNKNOWN else "shape" if target.shape != UNKNOWN else ""
    if head:
        chosen[head] = target.attribute(head)
    for name in order or tuple(names):
        if name in chosen or target.attribute(name) == UNKNOWN:
            continue
        before = _fits(scene, Reference(dict(chosen)))
        if len(before) <= 1:
            break
        after = _fits(scene, Reference({**chosen, name: target.attribute(name)}))
        if len(after) < len(before):
            chosen[name] = target.attribute(name)
    ref = Reference(chosen)
    if len(_fits(scene, ref)) <= 1:
        return ref
    for side in ("left", "right", "top", "bottom", "top left", "top right", "bottom left", "bottom right"):
        trial = Reference(chosen, side=side)
        if _fits(scene, trial) == [target.id]:
            return trial
    for side in ("left", "right"):
        for n in _ORDINALS:
            trial = Reference(chosen, ordinal=(n, side))
            if _fits(scene, trial) == [target.id]:
                return trial
    return ref


def words_for(ref: Reference) -> str:
    """``ref`` in English words: "the red mug on the left", "the second plate from the left"."""
    head = ref.attributes.get("category") or ref.attributes.get("shape") or "one"
    adjectives = [v for a, v in ref.attributes.items() if a not in ("category", "shape")]
    size = [a for a in adjectives if a in ("small", "medium", "large")]
    rest = [a for a in adjectives if a not in size]
    noun = " ".join([*(("big" if s == "large" else s) for s in size if s != "medium"), *rest, head])
    if ref.ordinal is not None:
        n, side = ref.ordinal
        return f"the {_ORDINALS.get(n, str(n))} {noun} from the {side}"
    where = " ".join(_SIDE_WORDS[s] for s in ref.side.split()) if ref.side else ""
    return f"the {noun}{' ' + where if where else ''}"
