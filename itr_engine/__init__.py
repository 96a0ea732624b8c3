"""itr_engine: Interactive Text Response for a robot that must find "that thing".

The public API is what ``__all__`` lists; everything else is private and may change.
Names are imported on first use (PEP 562), so ``import itr_engine`` and the ``itr``
command start without loading the engine, asyncio or rapidfuzz until they are needed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .lazy import exports

if TYPE_CHECKING:
    from .aio import AsyncSession
    from .descriptions import describe, position
    from .engine import Engine
    from .errors import (
        AnswerError,
        FlowError,
        FlowRuntimeError,
        FlowSyntaxError,
        FlowValidationError,
        ImageError,
        ItrError,
        PluginError,
        Problem,
        ProtocolError,
        RequestError,
        SceneError,
        ScriptError,
        SessionError,
        StoreError,
    )
    from .prompts import Option, Prompt, Result
    from .scene import Scene, SceneObject
    from .session import Session

#: Where each public name lives.
_HOMES = {
    "AsyncSession": "aio", "describe": "descriptions", "position": "descriptions", "Engine": "engine",
    "AnswerError": "errors", "FlowError": "errors", "FlowRuntimeError": "errors", "FlowSyntaxError": "errors",
    "FlowValidationError": "errors", "ImageError": "errors", "ItrError": "errors", "PluginError": "errors",
    "Problem": "errors", "ProtocolError": "errors", "RequestError": "errors", "SceneError": "errors",
    "ScriptError": "errors", "SessionError": "errors", "StoreError": "errors",
    "Option": "prompts", "Prompt": "prompts", "Result": "prompts", "Scene": "scene", "SceneObject": "scene",
    "Session": "session",
}

__all__ = [
    "AnswerError",
    "AsyncSession",
    "Engine",
    "FlowError",
    "FlowRuntimeError",
    "FlowSyntaxError",
    "FlowValidationError",
    "ImageError",
    "ItrError",
    "Option",
    "PluginError",
    "Problem",
    "Prompt",
    "ProtocolError",
    "RequestError",
    "Result",
    "Scene",
    "SceneError",
    "SceneObject",
    "ScriptError",
    "Session",
    "SessionError",
    "StoreError",
    "describe",
    "position",
]

__version__ = "0.1.0"


__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
