"""``Engine``: a loaded flow, ready to start sessions on scenes."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from .defaults import DEFAULT_PERCEPTION
from .errors import FlowValidationError, ItrError, PluginError, Problem
from .flow.compile import CompiledFlow
from .flow.load import load_flow, load_flow_text, packaged_flow, packaged_flows
from .plugins import load_plugins
from .scene import Scene
from .session import Session

__all__ = ["Engine"]

DEFAULT_FLOW = "thesis"  # Engine.default(): the thesis method (a public contract)
PERCEPTION = "itr_engine.perception"


class Engine:
    """One flow compiled into one state machine; every session of the engine shares it."""

    def __init__(self, flow: CompiledFlow) -> None:
        self.flow = flow
        self._perceivers: dict[str, Any] = {}
        self._policy: Any = None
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
        fetched before) for policies that use one; uniform when not given."""
        with self.lock:
            return Session(self, scene, locale=locale, prior=prior)

    async def astart(self, scene: Scene, **options: Any) -> Any:
        """The asyncio variant of :meth:`start`: an :class:`~itr_engine.aio.AsyncSession`."""
        from .aio import astart

        return await astart(self, scene, **options)

    def policy(self) -> Any:
        """The flow's question policy (a plug-in, made once per engine)."""
        if self._policy is None:
            name = self.flow.spec.policy
            factory = load_plugins("itr_engine.policies").get(name)
            try:
                self._policy = factory()
            except Exception as exc:  # a plug-in's constructor may raise anything
                raise PluginError(f"could not be created: {type(exc).__name__}: {exc}",
                                  group="itr_engine.policies", plugin=name) from exc
        return self._policy

    def resume(self, data: dict[str, Any]) -> Session:
        """Continue a session from its ``to_dict()`` snapshot."""
        with self.lock:
            return Session.from_dict(self, data)

    def perceive(self, image: Any, *, backend: str = DEFAULT_PERCEPTION, frame: int | None = None) -> Scene:
        """Find the objects in an image with a perception plug-in.

        ``image`` is a path, a BGR numpy array, a camera index or a video file (its first
        frame); see :func:`itr_engine.perception.load_frame`. A bad image raises
        :class:`ImageError`; a plug-in that is missing, fails to load or raises gives a
        :class:`PluginError` naming it.
        """
        from .perception.image import load_frame  # OpenCV is imported only when an image is read

        perceiver = self.perceiver(backend)
        picture = load_frame(image, frame=frame)
        try:
            scene = perceiver.perceive(picture)
        except ItrError:
            raise
        except Exception as exc:  # a plug-in may raise anything; report it by name
            raise PluginError(f"raised {type(exc).__name__}: {exc}", group=PERCEPTION, plugin=backend) from exc
        if not isinstance(scene, Scene):
            raise PluginError(f"returned {type(scene).__name__}, not a Scene", group=PERCEPTION, plugin=backend)
        if isinstance(image, (str, Path)):
            scene = Scene(width=scene.width, height=scene.height, objects=scene.objects, source=str(image))
        return scene

    def perceiver(self, backend: str = DEFAULT_PERCEPTION) -> Any:
        """The perception backend named ``backend`` (an instance, made once per engine)."""
        if backend not in self._perceivers:
            plugins = load_plugins(PERCEPTION)
            if not plugins.loaded and not plugins.errors:
                raise PluginError("no perception backend is installed, so images cannot be read; "
                                  "give a scene JSON file instead", group=PERCEPTION, plugin=backend)
            factory = plugins.get(backend)
            try:
                self._perceivers[backend] = factory()
            except Exception as exc:  # a plug-in's constructor may raise anything
                raise PluginError(f"could not be created: {type(exc).__name__}: {exc}", group=PERCEPTION,
                                  plugin=backend) from exc
        return self._perceivers[backend]
