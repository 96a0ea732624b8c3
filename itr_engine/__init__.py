"""itr_engine: Interactive Text Response for a robot that must find "that thing".

The public API is what ``__all__`` lists (with the subpackages' own ``__all__``,
:mod:`itr_engine.errors` and :mod:`itr_engine.defaults`; docs/api.md); everything else is
private and may change.
Names are imported on first use (PEP 562), so ``import itr_engine`` and the ``itr``
command start without loading the engine, asyncio or rapidfuzz until they are needed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .lazy import exports

if TYPE_CHECKING:
    from .aio import AsyncSession
    from .answers import hear_command
    from .descriptions import describe, name_of, position, what_it_is, word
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
    from .files import IMAGE_SUFFIXES, image_files
    from .prompts import Option, Prompt, Result
    from .scene import Scene, SceneObject
    from .session import Session
    from .showing import more_options, shows_options
    from .sources import is_scene_file, read_scene, source_of

#: Where each public name lives.
_HOMES = {
    "AsyncSession": "aio", "describe": "descriptions", "position": "descriptions", "Engine": "engine",
    "AnswerError": "errors", "FlowError": "errors", "FlowRuntimeError": "errors", "FlowSyntaxError": "errors",
    "FlowValidationError": "errors", "ImageError": "errors", "ItrError": "errors", "PluginError": "errors",
    "Problem": "errors", "ProtocolError": "errors", "RequestError": "errors", "SceneError": "errors",
    "ScriptError": "errors", "SessionError": "errors", "StoreError": "errors",
    "Option": "prompts", "Prompt": "prompts", "Result": "prompts", "Scene": "scene", "SceneObject": "scene",
    "Session": "session",
    # for front ends (docs/api.md)
    "hear_command": "answers", "name_of": "descriptions", "what_it_is": "descriptions", "word": "descriptions",
    "IMAGE_SUFFIXES": "files", "image_files": "files", "more_options": "showing", "shows_options": "showing",
    "is_scene_file": "sources", "read_scene": "sources", "source_of": "sources",
}

__all__ = [
    "IMAGE_SUFFIXES",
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
    "hear_command",
    "image_files",
    "is_scene_file",
    "more_options",
    "name_of",
    "position",
    "read_scene",
    "shows_options",
    "source_of",
    "what_it_is",
    "word",
]

__version__ = "0.1.0"


__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
