"""The interface of an inquiry kind, and what it sees of a session (a small protocol).

A kind never reaches into a session: it reads the scene, the session's
:class:`~.narrowing.Narrowing` and its flow state, and changes only the narrowing.
So Session is events, input, commands and snapshots, and a kind is one object: it reads
its own state keys into its own options (``read_options``), and keeps its own slot of the
narrowing (``fresh_state``/``load_state``), which a snapshot stores under the kind's name.
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, cast

from ..errors import PluginError
from ..geometry import Region
from ..prompts import KindName, Option, Prompt
from ..scene import Scene, SceneObject

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import KindOptions, StateSpec, Text
    from ..policies.base import Inquiry
    from ..reference.parse import Reference
    from .narrowing import Guards, Narrowing
    from .slots import KindState

__all__ = ["GROUP", "Case", "Context", "Description", "InquiryKind", "KindName", "Meaning", "Question", "cases",
           "checked_state"]

#: The registry's table of inquiry kinds (and the group a PluginError about a kind names).
GROUP = "inquiry kinds"

#: What a kind's own slot of the narrowing must have (:class:`~.slots.KindState`).
_SLOT_METHODS = ("to_dict", "reset")


#: An outcome class of an answer, with the guards true in it.
Case = tuple[str, frozenset[str]]


def cases(*pairs: tuple[str, str]) -> tuple[Case, ...]:
    """``("found, one left", "found unique")`` pairs as cases (``always`` holds in each)."""
    return tuple((c, frozenset(g.split()) | {"always"}) for c, g in pairs)


@dataclass(frozen=True)
class Question:
    """The parts of a prompt that depend on the session, not on the flow's text."""

    placeholders: dict[str, str] = field(default_factory=dict)
    options: list[Option] = field(default_factory=list)
    region: Region | None = None
    other: Region | None = None
    highlight: int | None = None
    known: str = ""
    words: tuple[str, ...] | None = None  # Prompt.known, when not the words of ``known``
    side: str = ""  # the side a location question asks about ("left"), whatever the locale's word

    @property
    def known_words(self) -> tuple[str, ...]:
        """``Prompt.known``: ``words``, else the single words of ``known`` ("1, 2 (0, *)")."""
        if self.words is not None:
            return self.words
        return tuple(w.strip() for w in self.known.replace("(", ",").replace(")", "").split(",")
                     if w.strip() and " " not in w.strip())


@dataclass(frozen=True)
class Description:
    """An answer that is a whole description ("the red mug on the left"), as ``read`` gives it:
    the reference it makes, applied to the candidates as one (:mod:`.description`)."""

    reference: Reference


#: What ``read`` makes of an answer: its canonical word ("yes", "red", a menu key), or a whole
#: description (in a flow that takes them).
Meaning = str | Description


class Context(Protocol):
    """What a kind sees of the session asking it."""

    @property
    def scene(self) -> Scene: ...

    @property
    def narrowing(self) -> Narrowing: ...

    @property
    def locale(self) -> str:
        """The locale the session speaks."""
        ...

    def synonyms(self, attribute: str) -> Mapping[str, Sequence[str]]:
        """The flow's own words for ``attribute``'s values (its ``vocabulary:``)."""
        ...

    def understand(self, text: str, asked: str = "") -> Reference | None:
        """The reference a whole description makes at a question about attribute ``asked``
        (a word with two meanings is read as that one where the scene holds both), or ``None``
        when the flow takes one attribute at a time (``descriptions: false``)."""
        ...

    def text(self, text: Text) -> str:
        """A flow text in the session's locale."""
        ...

    def numbers(self) -> dict[str, Any]:
        """The numbers guard expressions read (``count``, ``questions``, ...)."""
        ...

    def pending_inquiry(self) -> Inquiry | None:
        """The question the flow's policy chooses now (for a ``best`` state, among its ``order``)."""
        ...


@dataclass(frozen=True)
class InquiryKind:
    """One way of asking. Subclasses override the methods their kind needs.

    ``guards`` are the names its answers set; ``cases`` the outcome classes a state's
    transitions must cover; ``keys`` the state keys only this kind takes;
    ``placeholders`` what its prompts may use beyond the common ones; ``counted``
    whether its answers count as questions (the thesis' NOQ); ``needs_answer`` whether
    a state of it waits for the person; ``needs_objects`` whether it asks about the
    scene's objects (a scene with none then takes the flow's ``empty`` exit);
    ``repeat_key``/``back_key`` single keys that mean "repeat"/"back" at it (a menu's
    0 and *); ``shows_options`` whether a front end shows its options as buttons, and
    ``more_options`` (key, label) buttons beyond the prompt's options ("none of these");
    ``takes_descriptions`` whether, in a flow with ``descriptions: true``, an answer may be a
    whole description ("the red mug on the left").

    A kind with keys of its own reads them in :meth:`read_options` (into a frozen
    :class:`~itr_engine.flow.spec.KindOptions` of its own, ``state.kind_options``); one that
    remembers something across answers keeps it in its own slot of the narrowing
    (:meth:`fresh_state`, :meth:`load_state`, :meth:`own_state`).
    """

    name: KindName
    guards: frozenset[str] = frozenset({"always"})
    cases: tuple[Case, ...] = ()
    keys: frozenset[str] = frozenset()
    placeholders: frozenset[str] = frozenset()
    counted: bool = True
    needs_answer: bool = True
    needs_objects: bool = True
    repeat_key: str | None = None
    back_key: str | None = None
    shows_options: bool = False
    more_options: tuple[tuple[str, str], ...] = ()
    takes_descriptions: bool = False

    # -- its own keys and its own state -----------------------------------------------------------
    def read_options(self, keys: StateKeys) -> KindOptions | None:
        """The state keys only this kind takes (those of :attr:`keys` the state has, ``back``
        aside), read into its options; a problem goes to ``keys`` with its position, never
        raised. ``None``: it reads none."""
        return None

    def fresh_state(self, scene: Scene) -> KindState | None:
        """Its own slot of a session's narrowing, as a new inquiry over ``scene`` starts
        (``None``: it keeps nothing across answers)."""
        return None

    def load_state(self, data: Any, scene: Scene) -> KindState:
        """Its slot read back from a snapshot (its ``to_dict()``), checked in full: a field it
        does not know (:func:`.slots.fields`), a value of the wrong type or out of range (a
        region outside the scene: :func:`.slots.region`) is a SessionError naming the field."""
        from .slots import no_state

        raise no_state(self.name)

    def own_state(self, ctx: Context) -> Any:
        """Its slot of ``ctx``'s narrowing (made fresh the first time it is needed, and checked
        then: :func:`checked_state`)."""
        slot = ctx.narrowing.kinds.get(self.name)
        if slot is None:
            fresh = self.fresh_state(ctx.scene)
            if fresh is None:
                raise PluginError("asks for its own state, but its fresh_state() returned None", group=GROUP,
                                  plugin=self.name)
            slot = ctx.narrowing.kinds[self.name] = checked_state(self, fresh, "fresh_state()")
        return slot

    def chosen(self, ctx: Context) -> str | None:
        """The key last chosen at a state of this kind: its keyed targets' transition for that key
        holds (``KindOptions.branches``: a menu's options). ``None``: none chosen."""
        return None

    def arrive(self, ctx: Context, state: StateSpec) -> None:
        """What arriving at a state of this kind does to the narrowing, before anything is
        said or asked (a ``say`` state's ``reset``)."""

    # -- asking ----------------------------------------------------------------------------------
    def asked(self, ctx: Context, state: StateSpec) -> KindName:
        """What the state asks now (a ``best`` state: the kind its policy chose)."""
        return self.name

    def prompt_text(self, ctx: Context, state: StateSpec) -> Text | None:
        """The flow text to show for the state now."""
        return state.prompt

    def question(self, ctx: Context, state: StateSpec) -> Question:
        """The prompt's parts that depend on the session (a pure function of its data)."""
        return Question()

    def moves_on(self, ctx: Context, state: StateSpec) -> Guards | None:
        """Guards to move on with at once, without asking (``None``: ask)."""
        return None

    # -- answering -------------------------------------------------------------------------------
    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        """The meaning of ``text`` for this question (its canonical word, or a whole
        :class:`Description`), or ``None``."""
        return None

    def not_understood(self, ctx: Context, text: str) -> str | None:
        """What the engine says about an answer ``read`` did not understand, before the
        reprompt (the kinds that ask about the scene: "I know no 'teapot' here; ...")."""
        return None

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        """Change the narrowing for the understood answer ``value``; the guards that hold."""
        return {}

    # -- a simulated person ----------------------------------------------------------------------
    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        """What a person wanting ``target`` answers at ``prompt``."""
        return ""

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        """A wrong answer instead of ``truth`` (for noisy simulations)."""
        return truth


def checked_state(kind: InquiryKind, slot: object, made_by: str) -> KindState:
    """``slot``, the state ``kind``'s ``made_by`` (``fresh_state()``, ``load_state()``) returned,
    if it is a state slot (``to_dict()`` and ``reset(scene)``, :class:`~.slots.KindState`); else a
    PluginError naming the kind, as the engine first gets the slot (not an AttributeError at the
    first reset, in the middle of a dialogue)."""
    missing = [m for m in _SLOT_METHODS if not callable(getattr(slot, m, None))]
    if missing:
        raise PluginError(f"{made_by} returned a {type(slot).__name__}, which has no "
                          f"{' and no '.join(m + '()' for m in missing)} (a kind's state slot needs to_dict() and "
                          "reset(scene): itr_engine.inquiry.KindState)", group=GROUP, plugin=kind.name)
    return cast("KindState", slot)


def yes_no_mistake(truth: str) -> str:
    """The opposite of a yes/no answer."""
    return "no" if truth == "yes" else "yes"
