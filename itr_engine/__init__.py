"""itr_engine: Interactive Text Response for a robot that must find "that thing".

The public API is what ``__all__`` lists: the names re-exported (``X as X``) under
``TYPE_CHECKING`` below, each written once there; everything else is private and may change.
Names are imported on first use (PEP 562, :mod:`itr_engine.lazy`), so ``import itr_engine``
and the ``itr`` command start without loading the engine, asyncio or rapidfuzz until they
are needed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .lazy import exports

if TYPE_CHECKING:
    from .aio import AsyncSession as AsyncSession
    from .descriptions import describe as describe
    from .descriptions import position as position
    from .engine import Engine as Engine
    from .errors import AnswerError as AnswerError
    from .errors import FlowError as FlowError
    from .errors import FlowRuntimeError as FlowRuntimeError
    from .errors import FlowSyntaxError as FlowSyntaxError
    from .errors import FlowValidationError as FlowValidationError
    from .errors import ImageError as ImageError
    from .errors import ItrError as ItrError
    from .errors import PluginError as PluginError
    from .errors import Problem as Problem
    from .errors import ProtocolError as ProtocolError
    from .errors import RequestError as RequestError
    from .errors import SceneError as SceneError
    from .errors import ScriptError as ScriptError
    from .errors import SessionError as SessionError
    from .errors import StoreError as StoreError
    from .prompts import Option as Option
    from .prompts import Prompt as Prompt
    from .prompts import Result as Result
    from .scene import Scene as Scene
    from .scene import SceneObject as SceneObject
    from .session import Session as Session

__version__ = "0.1.0"


__getattr__, __dir__ = exports(__name__, globals())
