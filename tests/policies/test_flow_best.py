"""The flow format's `best` states and `reset`: valid use, and every misuse reported with file:line:col."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from itr_engine import Engine, FlowError

from ..conftest import DIALOGS, SCENES, run

ADAPTIVE = (DIALOGS / "adaptive.yaml").read_text("utf-8")


@pytest.mark.parametrize(("old", "new", "message"), [
    ("    choose_when: count <= 4\n", "    choose_when: count <= \n", "choose_when"),
    ("    choose_when: count <= 4\n", "    choose_when: colour > 2\n", "colour"),
    ("      location: \"Is it one of the {n} on the {side}?\"\n", "", "'prompts' has no 'location'"),
    ("      shape: \"{count} objects could be it. What shape is it?\"\n",
     "      shape: \"What shape, {side}?\"\n", "side"),
    ("      choose: pick\n", "", "no transition for the case 'a numbered choice is due"),
    ("    reset: everything\n", "    reset: sometimes\n", "'reset' must be one of all, last, everything"),
    ("  pick:\n    inquiry: choose\n", "  pick:\n    inquiry: choose\n    reset: all\n",
     "'reset' has no meaning for a choose state"),
    ("    choose_when: count <= 4\n", "    choose_when: count <= 4\n    order: [shape, final]\n", "'order' must list"),
    ("    prompts:\n", "    scope: scene\n    prompts:\n", "'scope' has no meaning for a best state"),
])
def test_misuse_is_reported_with_a_position(old: str, new: str, message: str) -> None:
    assert old in ADAPTIVE
    with pytest.raises(FlowError) as info:
        Engine.from_text(ADAPTIVE.replace(old, new), "adaptive.yaml")
    text = str(info.value)
    assert message in text, text
    assert all(p.line > 0 for p in info.value.problems)


def test_a_best_state_without_prompts() -> None:
    broken = ADAPTIVE.replace('''    prompts:
      shape: "{count} objects could be it. What shape is it?"
      color: "{count} objects could be it. What colour is it?"
      attribute: "{count} objects could be it. {question}"
      location: "Is it one of the {n} on the {side}?"
''', "")
    assert broken != ADAPTIVE
    with pytest.raises(FlowError, match="a best state needs 'prompts'"):
        Engine.from_text(broken, "adaptive.yaml")


def test_reset_last_undoes_the_last_answer(tmp_path: Path) -> None:
    flow = ADAPTIVE.replace(
        "  confirm:\n    inquiry: confirm\n    prompt: \"Is this it: {object}?\"\n    next:\n      yes: identified\n"
        "      no: start_over\n",
        "  confirm:\n    inquiry: confirm\n    prompt: \"Is this it: {object}?\"\n    next:\n      yes: identified\n"
        "      no: undo\n  undo:\n    inquiry: say\n    reset: last\n"
        "    prompt: \"Then my last question went wrong.\"\n    next: ask\n")
    engine = Engine.from_text(flow.replace("    choose_when: count <= 4\n", "    choose_when: count < 0\n"))
    from itr_engine import Scene

    scene = Scene.load(SCENES / "figure6.json")
    s = engine.start(scene)
    assert s.prompt.kind == "color"
    s.answer("purple")
    first = list(s.prompt.candidates)
    assert first == [0, 1] and s.prompt.kind == "location"
    s.answer("no")  # the purple square at bottom right
    assert s.prompt.kind == "confirm" and s.prompt.candidates == [1]
    s.answer("no")  # not that one: undo the location answer, back to the two purple squares less the rejected
    assert "went wrong" in " ".join(s.prompt.messages)
    assert s.prompt.candidates == [0]


def test_bench_dialogue_and_predicted_workload(tmp_path: Path) -> None:
    picture = tmp_path / "q.png"
    code, out, _ = run("bench", "dialogue", "--scenes", "10", "--plot", str(picture))
    assert code == 0 and "optimum" in out and "fewer questions than thesis.yaml" in out
    assert picture.stat().st_size > 1000
    code, out, _ = run("bench", "dialogue", "--scenes", "5", "--noise", "0.1", "--json")
    assert json.loads(out)["noise"] == 0.1
    code, out, _ = run("workload", str(SCENES / "figure6.json"), "--json", "--dialog", "thesis")
    data = json.loads(out)
    assert data["predicted_with"] == "thesis"
    assert [o["predicted_questions"] for o in data["objects"]] == [3, 3, 2, 2, 1, 1]
