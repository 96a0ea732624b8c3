"""Inquiry kinds: what a flow state asks, one object per kind, registered in one table.

Each kind (:class:`InquiryKind`) holds everything about one way of asking: the guards
its answers set, the cases a flow must cover, the state keys it takes, its prompt's
parts, how it reads an answer, what the answer does to the candidates
(:class:`Narrowing`), how a simulated person answers it and whether a front end shows
its options, the state keys only it takes (read into its own ``KindOptions``) and its own slot
of the narrowing (stored in a snapshot under its name). The table is each registry's
(:class:`itr_engine.plugins.Registry`; ``KINDS`` shows the current one's, read-only);
``register(kind, registry=...)`` adds a kind.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from ..flow.keys import StateKeys as StateKeys
    from ..flow.spec import KindOptions as KindOptions
    from ..flow.spec import StateSpec as StateSpec
    from .attribute import FILTER_CASES as FILTER_CASES
    from .attribute import FILTER_GUARDS as FILTER_GUARDS
    from .base import Case as Case
    from .base import Context as Context
    from .base import Description as Description
    from .base import InquiryKind as InquiryKind
    from .base import KindName as KindName
    from .base import Meaning as Meaning
    from .base import Question as Question
    from .base import cases as cases
    from .narrowing import Guards as Guards
    from .narrowing import Narrowing as Narrowing
    from .registry import KINDS as KINDS
    from .registry import find as find
    from .registry import is_attribute as is_attribute
    from .registry import kind_of as kind_of
    from .registry import kinds as kinds
    from .registry import register as register
    from .slots import KindState as KindState

__getattr__, __dir__ = exports(__name__, globals())
