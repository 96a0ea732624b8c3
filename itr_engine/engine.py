"""``Engine``: a loaded flow, ready to start sessions on scenes."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any, cast

from .defaults import DEFAULT_PERCEPTION
from .flow.compile import CompiledFlow
from .flow.load import load_flow, load_flow_text, packaged_flow
from .plugins import guarded, load_plugin
from .policies.base import Policy
from .reference.parse import GROUP as PARSERS
from .reference.parse import ReferenceParser
from .scene import Scene
from .session import Session

__all__ = ["Engine"]

DEFAULT_FLOW = "thesis"  # Engine.default(): the thesis method (a public contract)
POLICIES = "itr_engine.policies"


class Engine:
    """One flow compiled into one state machine; every session of the engine shares it.

    The engine is the :class:`~itr_engine.session.Host` of its sessions: it gives each the
    compiled flow, the flow's policy and the lock they take turns on the machine with.
    """

    def __init__(self, flow: CompiledFlow) -> None:
        self.flow = flow
        self._policy: Policy | None = None
        self._parser: ReferenceParser | None = None
        # sessions of one engine share one transitions machine: one thread moves it at a time
        self.lock = threading.RLock()

    @classmethod
    def from_yaml(cls, path: str | Path) -> Engine:
        """Load a flow file; a packaged flow's name ("thesis", "menu") works too."""
        return cls(CompiledFlow(load_flow(path)))

    @classmethod
    def from_text(cls, text: str, name: str = "<flow>") -> Engine:
        return cls(CompiledFlow(load_flow_text(text, name)))

    @classmethod
    def default(cls) -> Engine:
        """The packaged thesis flow."""
        return cls.from_yaml(packaged_flow(DEFAULT_FLOW))

    @property
    def name(self) -> str:
        return self.flow.spec.name

    def start(self, scene: Scene, *, locale: str | None = None, prior: dict[int, float] | None = None) -> Session:
        """A new dialogue about ``scene``. ``prior`` weighs the objects (e.g. those this person
        fetched before) for policies that use one; uniform when not given. For asyncio, see
        :meth:`itr_engine.AsyncSession.start`."""
        with self.lock:
            return Session(self, scene, locale=locale, prior=prior)

    def policy(self) -> Policy:
        """The flow's question policy (a plug-in, made once per engine)."""
        if self._policy is None:
            name = self.flow.spec.policy
            factory = load_plugin(POLICIES, name)
            made = guarded(factory, group=POLICIES, plugin=name, doing="could not be created:")
            self._policy = cast(Policy, made)
        return self._policy

    def parser(self) -> ReferenceParser:
        """The flow's reference parser (a plug-in, made once per engine)."""
        if self._parser is None:
            name = self.flow.spec.parser
            factory = load_plugin(PARSERS, name)
            self._parser = cast(ReferenceParser, guarded(factory, group=PARSERS, plugin=name,
                                                         doing="could not be created:"))
        return self._parser

    def resume(self, data: dict[str, Any]) -> Session:
        """Continue a session from its ``to_dict()`` snapshot."""
        with self.lock:
            return Session.from_dict(self, data)

    def perceive(self, image: Any, *, backend: str = DEFAULT_PERCEPTION, frame: int | None = None) -> Scene:
        """:func:`itr_engine.perception.perceive`: the objects in an image (no flow needed;
        here for the embedding API's convenience)."""
        from .perception.backends import perceive

        return perceive(image, backend=backend, frame=frame)
