"""Metrics: how hard each object is to single out, and how cluttered the scene is.

Built-ins (``itr_engine.metrics`` entry points): ``workload`` (thesis Equations 1-5,
:mod:`.workload`) and ``feature_congestion`` (Rosenholtz et al., :mod:`.congestion`).
"""

from .base import Metric, measure
from .congestion import feature_congestion
from .predict import expected_questions, mean_expected, predict_questions
from .reproduce import reproduce
from .tables import Category, category, noq_category, workload_category
from .workload import scene_workload

__all__ = ["Category", "Metric", "category", "expected_questions", "feature_congestion", "mean_expected", "measure",
           "noq_category", "predict_questions", "reproduce", "scene_workload", "workload_category"]
