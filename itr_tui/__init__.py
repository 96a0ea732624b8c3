"""The Textual terminal app of itr_engine: ``itr tui [IMAGE|SCENE.json] [--dialog FLOW] [--camera N|VIDEO]``.

It uses only itr_engine's public API (``itr_engine``, ``itr_engine.perception``,
``itr_engine.metrics``, ``itr_engine.inquiry``). It needs Textual, the ``tui`` extra
(``pip install 'itr_engine[tui]'``); the engine itself does not. Textual is imported when
the app is (``itr_tui.ItrApp``, ``itr_tui.main``), so ``itr_tui.prefetch`` can start reading
the scene first.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .app import ItrApp
    from .launch import main

__all__ = ["ItrApp", "main"]


def __getattr__(name: str) -> Any:
    if name == "ItrApp":
        from .app import ItrApp

        return ItrApp
    if name == "main":
        from .launch import main

        return main
    raise AttributeError(f"module 'itr_tui' has no attribute {name!r}")
