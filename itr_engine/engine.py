"""``Engine``: a loaded flow, ready to start sessions on scenes."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any, cast

from .defaults import DEFAULT_PERCEPTION
from .errors import FlowValidationError, Problem
from .flow.compile import CompiledFlow
from .flow.load import load_flow, load_flow_text, packaged_flow, packaged_flows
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
        p = Path(path)
        if not p.exists():
            if p.suffix in ("", ".yaml") and p.stem in packaged_flows():
                p = packaged_flow(p.stem)
            else:
                raise FlowValidationError([Problem(str(path), 1, 1, f"no flow file {str(path)!r}, and no packaged "
                                                   f"flow of that name (packaged: {', '.join(packaged_flows())})")])
        return cls(CompiledFlow(load_flow(p)))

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
        """The flow's question policy (a plug-in, made once per engine), or the one :meth:`use_policy` chose."""
        if self._policy is None:
            self.use_policy(self.flow.spec.policy)
        assert self._policy is not None
        return self._policy

    def use_policy(self, name: str) -> None:
        """Ask by the policy plug-in ``name`` (``fixed``, ``information_gain``, ...) instead of the
        flow's own, in every session of this engine (a host's setting, as ``itr ros``'s ``policy``)."""
        factory = load_plugin(POLICIES, name)
        self._policy = cast(Policy, guarded(factory, group=POLICIES, plugin=name, doing="could not be created:"))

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
