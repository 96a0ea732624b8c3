"""Workload in words: ``announce: workload`` and "how hard is it?", by the engine's categories."""

from __future__ import annotations

from pathlib import Path

import pytest

from itr_engine import Engine, FlowError, Scene
from itr_engine.metrics import thesis_categories

from .helpers import ROOT

FLOW = ROOT / "tests" / "conversations" / "flows" / "announce.yaml"
KITCHEN = ROOT / "examples" / "scenes" / "kitchen_table.json"


def test_an_unknown_announcement_is_refused_with_its_position() -> None:
    text = FLOW.read_text("utf-8").replace("announce: workload", "announce: weather")
    with pytest.raises(FlowError, match=r":8:\d+: 'announce' must be one of workload, got 'weather'"):
        Engine.from_text(text, "x.yaml")


def test_a_flow_without_the_option_says_nothing_first_but_answers_how_hard() -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(KITCHEN))
    assert session.prompt.messages == []
    prompt = session.answer("how hard is it?")
    assert prompt.messages == ["10 things could still be it; among them it is moderately cluttered, and most take "
                               "about 2 more questions."]
    assert session.questions == 0 and prompt.text.startswith("10 objects could be it")


def test_the_engine_takes_a_categories_file(tmp_path: Path) -> None:
    mine = ROOT / "tests" / "conversations" / "flows" / "strict_categories.yaml"
    engine = Engine.from_yaml(FLOW, categories=mine)
    assert engine.categories.source == str(mine)
    assert engine.start(Scene.load(KITCHEN)).prompt.messages[0].startswith("The table is very, very cluttered")
    engine.categories = None
    assert engine.categories is thesis_categories()
    assert engine.start(Scene.load(KITCHEN)).prompt.messages[0].startswith("The table is moderately cluttered")
