"""The Textual terminal app of itr_engine: ``itr tui [IMAGE|SCENE.json] [--dialog FLOW] [--camera N|VIDEO]``.

It uses only itr_engine's public API (``itr_engine``, ``itr_engine.perception``,
``itr_engine.metrics``, ``itr_engine.inquiry``). It needs Textual, the ``tui`` extra
(``pip install 'itr_engine[tui]'``); the engine itself does not.
"""

from .app import ItrApp, main

__all__ = ["ItrApp", "main"]
