"""Inquiry kinds: what a flow state asks, one object per kind, registered in one table.

Each kind (:class:`InquiryKind`) holds everything about one way of asking: the guards
its answers set, the cases a flow must cover, the state keys it takes, its prompt's
parts, how it reads an answer, what the answer does to the candidates
(:class:`Narrowing`), how a simulated person answers it and whether a front end shows
its options. The table is each registry's (:class:`itr_engine.plugins.Registry`; ``KINDS``
shows the current one's, read-only); ``register(kind, registry=...)`` adds a kind.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .base import Context, InquiryKind, KindName, Question
    from .narrowing import Narrowing
    from .registry import KINDS, kind_of, register

__all__ = ["KINDS", "Context", "InquiryKind", "KindName", "Narrowing", "Question", "kind_of", "register"]

_HOMES = {"KINDS": "registry", "kind_of": "registry", "register": "registry", "Context": "base",
          "InquiryKind": "base", "KindName": "base", "Question": "base", "Narrowing": "narrowing"}

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
