"""``Engine``: a loaded flow, ready to start sessions on scenes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .errors import PluginError
from .flow.compile import CompiledFlow
from .flow.load import load_flow, load_flow_text, packaged_flow, packaged_flows
from .plugins import load_plugins
from .scene import Scene
from .session import Session

__all__ = ["Engine"]

DEFAULT_FLOW = "thesis"


class Engine:
    """One flow compiled into one state machine; every session of the engine shares it."""

    def __init__(self, flow: CompiledFlow) -> None:
        self.flow = flow

    @classmethod
    def from_yaml(cls, path: str | Path) -> Engine:
        """Load a flow file; a packaged flow's name ("thesis", "menu") works too."""
        p = Path(path)
        if not p.exists() and p.suffix in ("", ".yaml") and p.stem in packaged_flows():
            p = packaged_flow(p.stem)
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

    def start(self, scene: Scene, *, locale: str | None = None) -> Session:
        """A new dialogue about ``scene``."""
        return Session(self, scene, locale=locale)

    def resume(self, data: dict[str, Any]) -> Session:
        """Continue a session from its ``to_dict()`` snapshot."""
        return Session.from_dict(self, data)

    def perceive(self, image: Any, *, backend: str = "blocks") -> Scene:
        """Find the objects in an image (a path or a BGR array) with a perception plug-in."""
        plugins = load_plugins("itr_engine.perception")
        if not plugins.loaded and not plugins.errors:
            raise PluginError("no perception backend is installed, so images cannot be read yet; "
                              "give a scene JSON file instead", group=plugins.group, plugin=backend)
        perceiver = plugins.get(backend)
        scene = perceiver().perceive(image)
        if not isinstance(scene, Scene):
            raise PluginError(f"returned {type(scene).__name__}, not a Scene", group=plugins.group, plugin=backend)
        return scene
