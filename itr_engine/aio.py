"""An asyncio-friendly face of a session: answers run in a worker thread, the loop stays free."""

from __future__ import annotations

import asyncio
from typing import TYPE_CHECKING, Any

from .prompts import Prompt, Result

if TYPE_CHECKING:
    from .engine import Engine
    from .scene import Scene
    from .session import Session

__all__ = ["AsyncSession"]


class AsyncSession:
    """Wraps a :class:`Session`; ``await answer(text)``. Events (``on``) work as on the session.

    ``s = await AsyncSession.start(engine, scene)`` starts one without blocking the loop.
    """

    def __init__(self, session: Session) -> None:
        self.session = session

    @classmethod
    async def start(cls, engine: Engine, scene: Scene, **options: Any) -> AsyncSession:
        """``engine.start(scene, **options)`` in a worker thread."""
        return cls(await asyncio.to_thread(engine.start, scene, **options))

    @property
    def prompt(self) -> Prompt:
        return self.session.prompt

    @property
    def finished(self) -> bool:
        return self.session.finished

    @property
    def result(self) -> Result | None:
        return self.session.result

    def on(self, event: str, callback: Any) -> None:
        self.session.on(event, callback)

    async def answer(self, text: str) -> Prompt:
        return await asyncio.to_thread(self.session.answer, text)

    def to_dict(self) -> dict[str, Any]:
        return self.session.to_dict()
