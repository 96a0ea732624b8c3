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
    from .base import Metric as Metric
    from .base import measure as measure
    from .calibration import Calibration as Calibration
    from .calibration import WorkloadCalibration as WorkloadCalibration
    from .calibration import calibrate as calibrate
    from .calibration import read_fc as read_fc
    from .calibration import read_survey as read_survey
    from .categories import Categories as Categories
    from .categories import load_categories as load_categories
    from .categories import read_categories as read_categories
    from .categories import thesis_categories as thesis_categories
    from .congestion import FeatureCongestion as FeatureCongestion
    from .congestion import feature_congestion as feature_congestion
    from .predict import expected_questions as expected_questions
    from .predict import flow_attributes as flow_attributes
    from .predict import flow_workload as flow_workload
    from .predict import mean_expected as mean_expected
    from .predict import predict_questions as predict_questions
    from .report import THESIS_ATTRIBUTES as THESIS_ATTRIBUTES
    from .report import Clutter as Clutter
    from .report import ObjectWorkload as ObjectWorkload
    from .report import WorkloadReport as WorkloadReport
    from .report import format_w as format_w
    from .reproduction import reproduce as reproduce
    from .scale import clutter_scale as clutter_scale
    from .survey_file import SurveyFile as SurveyFile
    from .tables import Category as Category
    from .tables import category as category
    from .tables import fc_category as fc_category
    from .tables import noq_category as noq_category
    from .tables import workload_category as workload_category
    from .workload import scene_workload as scene_workload
    from .workload import workload_report as workload_report

__getattr__, __dir__ = exports(__name__, globals())
