"""Question policies (``itr_engine.policies`` entry points): which inquiry to make next.

Built-ins: ``fixed`` (the flow's order, as the thesis) and ``information_gain``.
:func:`optimal_questions` gives the exact optimum of the same repertoire, for benchmarks.
Names are imported on first use (:mod:`itr_engine.lazy`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .base import Inquiry, Policy, partition
    from .builtin import FixedPolicy, InformationGainPolicy
    from .optimum import optimal_questions

_HOMES = {"Inquiry": "base", "Policy": "base", "partition": "base", "FixedPolicy": "builtin",
          "InformationGainPolicy": "builtin", "optimal_questions": "optimum"}

__all__ = ["FixedPolicy", "InformationGainPolicy", "Inquiry", "Policy", "optimal_questions", "partition"]

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
