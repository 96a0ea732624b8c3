"""Numbered choices: ``choose`` (one of the candidates) and ``menu`` (an IVR menu: its
``options`` key read into :class:`MenuOptions`, the key last chosen in its slot, :class:`MenuState`)."""

from __future__ import annotations

import random
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from ..answers import hear, words
from ..descriptions import agreeing_words, labels, word
from ..flow.names import COMMON_PLACEHOLDERS
from ..flow.spec import KindOptions, MenuOption, Text
from ..prompts import Option, Prompt
from ..reference.resolution import resolve
from ..scene import Scene, SceneObject
from ..vocabulary import vocabulary
from . import slots
from .base import Context, Description, InquiryKind, KindName, Meaning, Question, cases
from .description import correct, corrects_to, read_description

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["CHOOSE", "MENU", "NONE", "ChooseKind", "MenuKind", "MenuOptions", "MenuState", "read_key"]

OPTION_KEYS = ("key", "label", "goto")

#: A choose answer meaning "none of these".
NONE = "none"


def read_key(text: str, options: list[Option], *, fuzzy_labels: bool, locale: str = "en") -> str | None:
    """The key of the option ``text`` names: the key itself, a number word (in ``locale``), or
    (with ``fuzzy_labels``) the label it resembles most."""
    from rapidfuzz import fuzz, process

    keys = {o.key for o in options}
    stripped = text.strip().rstrip(".#")
    if stripped in keys:
        return stripped
    vocab = vocabulary(locale)
    number = hear(text, vocab.numbers, vocab=vocab, fuzzy=False).value
    if number is None:  # "the second one", "la segunda una": a number word that is filler too counts only alone
        number = hear(" ".join(t for t in words(text) if t not in vocab.filler), vocab.numbers, vocab=vocab,
                      fuzzy=False).value
    if number in keys:
        return number
    if fuzzy_labels and text.strip():
        best = process.extractOne(text.lower(), {o.key: o.label.lower() for o in options},
                                  scorer=fuzz.token_set_ratio, score_cutoff=70)
        if best is not None:
            return str(best[2])
    return None


def _listing(options: list[Option]) -> str:
    return "; ".join(f"{o.key}: {o.label}" for o in options)


def _described(ctx: Context, text: str, options: list[Option]) -> str | bool | None:
    """The choice a description names ("the red one", "the one at the back", "the other
    one"): its key; ``None`` if it fits none or several; ``False`` if the flow reads no
    descriptions or the answer describes nothing (a bare number word is a number)."""
    ref = ctx.understand(text)
    if ref is None or ref.empty or (ref.ordinal is not None and ref.parts() == 1 and ref.ordinal[0] > 0):
        return False  # "the second": option 2, not the second from the left
    ids = [o.object_id for o in options if o.object_id is not None]
    found = resolve(ref, ctx.scene, ids, shown=ids if ref.other else ())
    keys = [o.key for o in options if o.object_id in found]
    return keys[0] if len(keys) == 1 and len(found) < len(ids) else None


def _read_description(ctx: Context, text: str, options: list[Option]) -> str | None:
    """A choice named by what it is or where ("the red one", "top left"), in a flow that
    reads no descriptions."""
    vocab = vocabulary(ctx.locale)
    color = hear(text, vocab.colors, vocab=vocab).value
    shape = hear(text, vocab.shapes, vocab=vocab).value
    tokens = set(words(text))
    place = tokens & set(vocab.rows + vocab.columns + (vocab.centre,))
    if not (color or shape or place):
        return None
    keep = []
    for o in options:
        assert o.object_id is not None
        obj = ctx.scene.by_id(o.object_id)
        if (color and obj.color != color) or (shape and obj.shape != shape):
            continue
        if place and not place <= set(words(o.label)):
            continue
        keep.append(o.key)
    return keep[0] if len(keep) == 1 else None


@dataclass(frozen=True)
class ChooseKind(InquiryKind):
    """The candidates as numbered options; the person picks one by number, by
    description ("the red one") or says none of these."""

    guards: frozenset[str] = frozenset({"always", "chosen", "no"})
    cases: tuple[tuple[str, frozenset[str]], ...] = cases(("a choice", "chosen"), ("none of these", "no"))
    placeholders: frozenset[str] = frozenset({"options"})
    shows_options: bool = True
    more_options: tuple[tuple[str, str], ...] = ((NONE, "none of these"),)
    takes_descriptions: bool = True  # "the red one", "the one at the back", "no, I meant a plate"

    def question(self, ctx: Context, state: StateSpec) -> Question:
        scene = ctx.scene
        objects = [scene.by_id(c) for c in ctx.narrowing.candidates]
        options = [Option(str(i + 1), label, o.id, o.detection_id)
                   for i, (o, label) in enumerate(zip(objects, labels(objects, scene, ctx.locale), strict=True))]

        none = agreeing_words(scene, ctx.narrowing.candidates, ctx.locale)["none"]  # "aucune" of the mugs
        return Question({"options": _listing(options)}, options=options,
                        known=", ".join(o.key for o in options) + f", {none}")

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        if text.strip() in {o.key for o in q.options}:
            return text.strip()
        described = _described(ctx, text, q.options)
        if isinstance(described, str):
            return described
        if described is None:  # fits none of these: a correction ("no, I meant a plate") if it fits others
            value = read_description(ctx, text, "", None)
            shown = {o.object_id for o in q.options}
            if not isinstance(value, Description):
                return None
            named = set(corrects_to(ctx, value))
            return value if named and not shown & named else None
        key = read_key(text, q.options, fuzzy_labels=False, locale=ctx.locale)
        if key is not None:
            return key
        nothing = (NONE, word("none", ctx.locale), "neither", "nothing", *vocabulary(ctx.locale).no)
        if hear(text, {NONE: nothing}, vocab=vocabulary(ctx.locale)).value == NONE:
            return NONE
        return _read_description(ctx, text, q.options)

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        n = ctx.narrowing
        if value == NONE or isinstance(value, Description):
            n.rejected.extend(o.object_id for o in q.options if o.object_id is not None)
            if isinstance(value, Description):
                correct(ctx, value)  # the next reset starts from what the correction names
            return {"chosen": False, "no": True}
        chosen = next(o.object_id for o in q.options if o.key == value)
        assert chosen is not None
        n.candidates = [chosen]
        return {"chosen": True, "no": False}

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        return next((o.key for o in prompt.options if o.object_id == target.id), NONE)

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        keys = [o.key for o in prompt.options if o.key != truth] + ([NONE] if truth != NONE else [])
        return rng.choice(keys) if keys else truth


@dataclass(frozen=True)
class MenuOptions(KindOptions):
    """A menu's ``options``: each a key, its label and the state it goes to."""

    options: tuple[MenuOption, ...] = ()

    def texts(self) -> tuple[Text, ...]:
        return tuple(o.label for o in self.options)

    def branches(self) -> tuple[MenuOption, ...]:
        return self.options

    def retarget(self, prefix: str) -> MenuOptions:
        return replace(self, options=tuple(MenuOption(o.key, o.label, prefix + o.target, o.path)
                                           for o in self.options))


@dataclass(slots=True)
class MenuState:
    """The key last chosen at a menu (the machine takes that option's transition)."""

    menu_choice: str | None = None

    def reset(self, scene: Scene) -> None:
        """A menu's key outlives a reset (it is read at once, by the transition it chooses)."""

    def to_dict(self) -> dict[str, Any]:
        return {"menu_choice": self.menu_choice}


def _menu_options(keys: StateKeys) -> tuple[MenuOption, ...]:
    raw, path = keys.data["options"], keys.at("options")
    if not isinstance(raw, list) or not raw:
        keys.fail(path, "'options' must be a list of {key, label, goto}")
        return ()
    out: list[MenuOption] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(raw):
        where = (*path, i)
        data = keys.r.mapping(item, where, "a menu option", OPTION_KEYS)
        key = keys.r.string(data, "key", where, required=True)
        goto = keys.r.string(data, "goto", where, required=True)
        label = keys.text(data["label"], (*where, "label"), COMMON_PLACEHOLDERS) if "label" in data else None
        if "label" not in data:
            keys.fail(where, "menu option has no 'label'")
        if key is None or goto is None or label is None:
            continue
        if len(key) != 1 or key not in "0123456789*#":
            keys.fail((*where, "key"), f"menu key must be one digit, '*' or '#' (like a phone keypad), got {key!r}")
        elif key in ("0", "*"):
            keys.fail((*where, "key"), f"menu key {key!r} is reserved: 0 repeats the menu, * goes back")
        if key in seen:
            keys.fail((*where, "key"), f"duplicate menu key {key!r} (also option {seen[key] + 1})")
        seen[key] = i
        out.append(MenuOption(key, label, goto, where))
    return tuple(out)


@dataclass(frozen=True)
class MenuKind(InquiryKind):
    """An IVR menu: numbered options, each with its own target; 0 repeats, * goes back."""

    keys: frozenset[str] = frozenset({"options", "back"})
    placeholders: frozenset[str] = frozenset({"options"})
    counted: bool = False
    needs_objects: bool = False
    repeat_key: str | None = "0"
    back_key: str | None = "*"
    shows_options: bool = True

    def read_options(self, keys: StateKeys) -> MenuOptions:
        if "options" not in keys.data:
            keys.fail(keys.path, f"{self.name} state {keys.name!r} has no 'options'", key=True)
            return MenuOptions()
        return MenuOptions(_menu_options(keys))

    def fresh_state(self, scene: Scene) -> MenuState:
        return MenuState()

    def load_state(self, data: Any, scene: Scene) -> MenuState:
        slot = slots.fields(data, "menu", ("menu_choice",))
        return MenuState(slots.text(slot.get("menu_choice"), "menu_choice", optional=True))

    def chosen(self, ctx: Context) -> str | None:
        slot = ctx.narrowing.kinds.get(self.name)
        return slot.menu_choice if isinstance(slot, MenuState) else None

    def question(self, ctx: Context, state: StateSpec) -> Question:
        options = [Option(o.key, ctx.text(o.label), None) for o in state.own(MenuOptions).options]

        extra = [word("menu_repeat", ctx.locale)] + ([word("menu_back", ctx.locale)] if state.back else [])
        return Question({"options": _listing(options)}, options=options,
                        known=", ".join(o.key for o in options) + " (" + ", ".join(extra) + ")")

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        return read_key(text, q.options, fuzzy_labels=True, locale=ctx.locale)  # "deuxième" in French

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        own: MenuState = self.own_state(ctx)
        own.menu_choice = str(value)  # a key (a menu reads no descriptions)
        return {}

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        return prompt.options[0].key if prompt.options else "0"


CHOOSE = ChooseKind(KindName("choose"))
MENU = MenuKind(KindName("menu"))
