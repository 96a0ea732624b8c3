"""Question policies (``itr_engine.policies`` entry points): which inquiry to make next.

Built-ins: ``fixed`` (the flow's order, as the thesis) and ``information_gain``.
:func:`optimal_questions` gives the exact optimum of the same repertoire, for benchmarks.
"""

from .base import Inquiry, Policy, partition
from .builtin import FixedPolicy, InformationGainPolicy
from .optimum import optimal_questions

__all__ = ["FixedPolicy", "InformationGainPolicy", "Inquiry", "Policy", "optimal_questions", "partition"]
