"""Question policies (``itr_engine.policies`` entry points): which inquiry to make next.

Built-ins: ``fixed`` (the flow's order, as the thesis) and ``information_gain``. A policy's
location cut is an :class:`Inquiry` ``("location", axis, threshold, side, members)``;
:func:`cuts` and :func:`median_cut` build them from the candidates (docs/plugins.md).
:func:`optimal_questions` gives the exact optimum of the same repertoire, for benchmarks.
Names are imported on first use (:mod:`itr_engine.lazy`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .base import Inquiry as Inquiry
    from .base import Policy as Policy
    from .base import cuts as cuts
    from .base import median_cut as median_cut
    from .base import partition as partition
    from .builtin import FixedPolicy as FixedPolicy
    from .builtin import InformationGainPolicy as InformationGainPolicy
    from .optimum import optimal_questions as optimal_questions

__getattr__, __dir__ = exports(__name__, globals())
