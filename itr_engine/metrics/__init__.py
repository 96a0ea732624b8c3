"""Metrics: how hard each object is to single out, and how cluttered the scene is.

Built-ins (``itr_engine.metrics`` entry points): ``workload`` (thesis Equations 1-5,
:mod:`.workload`) and ``feature_congestion`` (Rosenholtz et al., :mod:`.congestion`).
A flow's own figures (over the attributes it asks about: what ``itr tui`` shows):
``flow_workload(scene, engine_or_flow) -> WorkloadReport`` (:mod:`.report`; ``to_dict()`` for
JSON); ``scene_workload(scene)`` is the thesis' shape and colour, as a dict.
Names are imported on first use (:mod:`itr_engine.lazy`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .base import Metric, measure
    from .calibration import Calibration, WorkloadCalibration, calibrate, read_fc, read_survey
    from .categories import Categories, load_categories, read_categories, thesis_categories
    from .congestion import FeatureCongestion, feature_congestion
    from .predict import expected_questions, flow_attributes, flow_workload, mean_expected, predict_questions
    from .report import THESIS_ATTRIBUTES, Clutter, ObjectWorkload, WorkloadReport, format_w
    from .reproduction import reproduce
    from .scale import clutter_scale
    from .survey_file import SurveyFile
    from .tables import Category, category, fc_category, noq_category, workload_category
    from .workload import scene_workload, workload_report

_HOMES = {"Metric": "base", "measure": "base", "Categories": "categories", "load_categories": "categories",
          "read_categories": "categories", "thesis_categories": "categories", "fc_category": "tables",
          "feature_congestion": "congestion", "expected_questions": "predict",
          "flow_attributes": "predict", "flow_workload": "predict", "mean_expected": "predict",
          "predict_questions": "predict", "Clutter": "report", "ObjectWorkload": "report", "WorkloadReport": "report",
          "format_w": "report", "reproduce": "reproduction",
          "Category": "tables", "category": "tables", "noq_category": "tables", "workload_category": "tables",
          "scene_workload": "workload", "workload_report": "workload",
          # for front ends (docs/api.md)
          "FeatureCongestion": "congestion", "THESIS_ATTRIBUTES": "report", "clutter_scale": "scale",
          "SurveyFile": "survey_file", "Calibration": "calibration", "WorkloadCalibration": "calibration",
          "calibrate": "calibration", "read_fc": "calibration", "read_survey": "calibration"}

__all__ = ["THESIS_ATTRIBUTES", "Calibration", "Categories", "Category", "Clutter", "FeatureCongestion", "Metric",
           "ObjectWorkload", "SurveyFile", "WorkloadCalibration", "WorkloadReport", "calibrate", "category",
           "clutter_scale", "expected_questions", "fc_category", "feature_congestion", "flow_attributes",
           "flow_workload", "format_w", "load_categories", "mean_expected", "measure", "noq_category",
           "predict_questions", "read_categories", "read_fc", "read_survey", "reproduce", "scene_workload",
           "thesis_categories", "workload_category", "workload_report"]

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
