"""itr_engine: Interactive Text Response for a robot that must find "that thing".

The public API is what ``__all__`` lists; everything else is private and may change.
"""

from .aio import AsyncSession
from .describe import describe, position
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
    SceneError,
    ScriptError,
    SessionError,
)
from .prompts import Option, Prompt, Result
from .scene import Scene, SceneObject
from .session import Session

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
    "Result",
    "Scene",
    "SceneError",
    "SceneObject",
    "ScriptError",
    "Session",
    "SessionError",
    "describe",
    "position",
]

__version__ = "0.1.0"
