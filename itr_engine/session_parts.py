"""The two seams of a :class:`~itr_engine.session.Session`, kept off its public surface.

:class:`KindContext` is what the session's inquiry kinds see of it (the
:class:`~itr_engine.inquiry.base.Context` protocol): the scene, the narrowing, the locale, the
counters the guards read, the flow's texts and words, the policy's pending question.
:class:`MachineModel` is what the flow's ``transitions`` machine drives for it: the state name
the machine sets, the guard environment its transitions read, the menu key, and the call after
each move. Neither is exported; a session builds one of each.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, Protocol

from .descriptions import prompt_values
from .flow.words import synonyms
from .inquiry.best import BestOptions
from .inquiry.narrowing import Narrowing
from .inquiry.understand import understand
from .plugins import POLICIES, guarded
from .policies.base import LOCATION, Inquiry, Policy, asked_attributes

if TYPE_CHECKING:
    from .flow.spec import FlowSpec, StateSpec, Text
    from .inquiry.base import Question
    from .reference.parse import Reference, ReferenceParser
    from .scene import Scene

__all__ = ["KindContext", "MachineModel"]


class _Asks(Protocol):
    """What the context needs of the session's host (a :class:`~itr_engine.session.Host`)."""

    def policy(self) -> Policy: ...

    def parser(self) -> ReferenceParser: ...


class MachineModel:
    """The model the flow's machine holds for one session. The machine sets ``state`` and adds
    ``trigger``; transitions read ``guard_env`` and ``menu_choice``; ``entered`` runs after
    every move (the session arrives at its new state)."""

    # set on the instance by the transitions machine
    state: str
    trigger: Callable[..., bool]

    def __init__(self, entered: Callable[[], None], menu_choice: Callable[[], str | None]) -> None:
        self.guard_env: dict[str, Any] = {}
        self._entered, self._menu_choice = entered, menu_choice

    @property
    def menu_choice(self) -> str | None:
        """The key last chosen at a menu (a menu option's transition holds for it)."""
        return self._menu_choice()

    def entered(self) -> None:
        """Called by the machine after every transition."""
        self._entered()


class KindContext:
    """What a session's inquiry kinds see of it (:class:`~itr_engine.inquiry.base.Context`), and
    the dialogue's data they read: ``narrowing`` (replaced when the person starts over), the
    ``questions`` and ``retries`` counters (the session counts them)."""

    def __init__(self, host: _Asks, spec: FlowSpec, model: MachineModel, scene: Scene, locale: str,
                 prior: dict[int, float] | None) -> None:
        self._host, self._spec, self._model = host, spec, model
        self.scene, self.locale, self.prior = scene, locale, prior
        self.narrowing = Narrowing.of(scene)
        self.questions = self.retries = 0
        self._pending: tuple[tuple[Any, ...], Inquiry | None] | None = None

    @property
    def state(self) -> StateSpec:
        """The flow state the session is in."""
        return self._spec.states[self._model.state]

    def text(self, text: Text) -> str:
        return text.get(self.locale, self._spec.locale)

    def synonyms(self, attribute: str) -> Mapping[str, Sequence[str]]:
        return synonyms(self._spec.vocabulary, self.locale, attribute)

    def understand(self, text: str, asked: str = "") -> Reference | None:
        return understand(self, text, self._host.parser(), asked) if self._spec.descriptions else None

    def numbers(self) -> dict[str, Any]:
        """The numbers guard expressions read, ``always`` included."""
        return {"count": len(self.narrowing.candidates), "questions": self.questions, "retries": self.retries,
                "max_questions": self._spec.max_questions, "objects": len(self.scene.objects),
                "matched": 0, "always": True}

    def values(self, q: Question) -> dict[str, str]:
        """Placeholder values: the numbers, the slots, descriptions of the scene, the question's own."""
        n = self.narrowing
        return {**prompt_values(self.scene, n.candidates, n.slots, self.numbers(), self.questions, self.locale),
                **q.placeholders}

    def take_choice(self, other: KindContext | None) -> None:
        """Take the policy's choice ``other`` (an older copy of this dialogue's context, of the same
        host, scene and prior) made, for :meth:`pending_inquiry` to use where its key (state,
        candidates, asked) still holds: a host reviving a session it held need not choose again."""
        if other is not None and other._host is self._host and other.scene is self.scene and other.prior == self.prior:
            self._pending = other._pending

    def pending_inquiry(self) -> Inquiry | None:
        """The question a ``best`` state asks now, as its policy chooses it among the state's
        ``order`` (cached per candidates)."""
        state, n = self.state, self.narrowing
        key = (state.name, tuple(n.candidates), tuple(n.asked))
        if self._pending is None or self._pending[0] != key:
            policy = self._host.policy()
            objects = [self.scene.by_id(i) for i in n.candidates]
            wanted = state.own(BestOptions).order
            order = (*asked_attributes(objects, wanted), *(o for o in wanted if o == LOCATION))
            choice = guarded(lambda: policy.choose(objects, prior=self.prior, asked=tuple(n.asked), order=order),
                             group=POLICIES, plugin=self._spec.policy)
            self._pending = (key, choice)
        return self._pending[1]
