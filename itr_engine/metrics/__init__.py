"""Metrics: how hard each object is to single out, and how cluttered the scene is.

Built-ins (``itr_engine.metrics`` entry points): ``workload`` (thesis Equations 1-5,
:mod:`.workload`) and ``feature_congestion`` (Rosenholtz et al., :mod:`.congestion`).
"""

from .base import Metric, measure
from .congestion import feature_congestion
from .reproduce import reproduce
from .tables import Category, category
from .workload import scene_workload

__all__ = ["Category", "Metric", "category", "feature_congestion", "measure", "reproduce", "scene_workload"]
