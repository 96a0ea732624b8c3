"""Flow files: every problem reported as file:line:col, all at once."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from itr_engine import Engine, FlowSyntaxError, FlowValidationError
from itr_engine.flow.load import load_flow, load_flow_text

from .helpers import DIALOGS

LOC = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<msg>.+)$")


def problems(text: str, name: str = "f.yaml") -> list[tuple[int, str]]:
    with pytest.raises(FlowValidationError) as info:
        load_flow_text(text, name)
    out = []
    for line in str(info.value).splitlines():
        m = LOC.match(line)
        assert m, line
        assert m["file"] == name
        out.append((int(m["line"]), m["msg"]))
    return out


@pytest.mark.parametrize("path", sorted(DIALOGS.glob("*.yaml")), ids=lambda p: p.name)
def test_shipped_flows_are_valid(path: Path) -> None:
    spec = load_flow(path)
    assert spec.start in spec.states
    engine = Engine.from_yaml(path)
    assert engine.flow.machine.models == []


def test_one_machine_shared_by_sessions(fig6) -> None:  # type: ignore[no-untyped-def]
    engine = Engine.default()
    machine = engine.flow.machine
    assert machine.has_queue and not machine.auto_transitions
    sessions = [engine.start(fig6) for _ in range(5)]
    assert len(machine.models) == 5 and [m.state for m in machine.models] == [s.state for s in sessions]
    assert not any(hasattr(s, name) for s in sessions for name in ("trigger", "itr_advance", "is_ask_shape"))
    assert all(s.state == "ask_shape" for s in sessions)
    sessions[0].answer("square")
    assert sessions[0].state == "ask_color"
    assert [s.state for s in sessions[1:]] == ["ask_shape"] * 4
    for s in sessions:
        s.close()
    assert machine.models == []


def test_all_problems_at_once(thesis_text: str) -> None:
    broken = (thesis_text
              .replace("unique: confirm\n      ambiguous: ask_color", "unique: confrim\n      ambiguous: ask_color")
              .replace("inquiry: location", "inquiry: locaton")
              .replace("{object}?", "{objetc}?")
              .replace("      yes: identified", "      yess: identified"))
    found = problems(broken)
    text = "\n".join(m for _, m in found)
    assert "'confrim', which does not exist; did you mean 'confirm'?" in text
    assert "'inquiry' must be one of" in text and "did you mean 'location'" in text
    assert "unknown placeholder {objetc}" in text
    assert "unknown guard 'yess'" in text
    lines = thesis_text.splitlines()
    for line, _ in found:
        assert 1 <= line <= len(lines)
    confrim_line = next(i + 1 for i, t in enumerate(broken.splitlines()) if "confrim" in t)
    assert (confrim_line, next(m for _, m in found if "confrim" in m)) in found


HEADER = """flow: t
version: 1
start: a
retries: {max: 1, nomatch: ["again: {known}"], noinput: ["{prompt}"]}
exits: {nomatch: end, quit: end, max_questions: end}
states:
"""


@pytest.mark.parametrize(("states", "expected"), [
    ("  a: {inquiry: shape, prompt: Shape, next: {found: end}}\n  end: {final: identified, prompt: ok}\n",
     "no transition for the case 'nothing matched'"),
    ("  a: {inquiry: confirm, prompt: Conf, next: {yes: end, no: end}}\n  end: {final: identified, prompt: ok}\n"
     "  lonely: {final: abandoned, prompt: bye}\n", "'lonely' cannot be reached"),
    ("  a: {inquiry: confirm, prompt: Conf}\n  end: {final: identified, prompt: ok}\n", "dead end"),
    ("  a: {inquiry: confirm, next: {yes: end, no: end}}\n  end: {final: identified, prompt: ok}\n", "no 'prompt'"),
    ("  a: {inquiry: confirm, prompt: 'C {side}?', next: {yes: end, no: end}}\n"
     "  end: {final: identified, prompt: ok}\n",
     "unknown placeholder {side}"),
    ("  a: {inquiry: menu, prompt: M, options: [{key: '1', label: x, goto: end}, {key: '1', label: y, goto: end}]}\n"
     "  end: {final: identified, prompt: ok}\n", "duplicate menu key '1'"),
    ("  a: {inquiry: menu, prompt: M, options: [{key: '0', label: x, goto: end}]}\n"
     "  end: {final: identified, prompt: ok}\n", "reserved"),
    ("  a: {inquiry: confirm, prompt: C, next: {yes: b, no: end}}\n  b: {inquiry: say, prompt: hi, next: b}\n"
     "  end: {final: identified, prompt: ok}\n", "can never lead to a final state"),
    ("  a: {inquiry: confirm, prompt: C, next: [{when: 'count >', goto: end}]}\n"
     "  end: {final: identified, prompt: ok}\n", "expected a guard name"),
    ("  a: {inquiry: confirm, prompt: C, next: {unique: end, else: end}}\n  end: {final: identified, prompt: ok}\n",
     "unknown guard 'unique'"),
    ("  a: {inquiry: confirm, prompt: '{object.__class__}', next: {yes: end, no: end}}\n"
     "  end: {final: identified, prompt: ok}\n", "must be a plain name"),
    ("  a: {inquiry: confirm, prompt: C, next: {yes: end, no: end}, colour: red}\n"
     "  end: {final: identified, prompt: ok}\n", "unknown key 'colour'"),
])
def test_each_problem_named(states: str, expected: str) -> None:
    text = "\n".join(m for _, m in problems(HEADER + states))
    assert expected in text


def test_positions_point_at_the_problem() -> None:
    text = (HEADER + "  a: {inquiry: confirm, prompt: C, next: {yes: nowhere, no: end}}\n"
            "  end: {final: identified, prompt: ok}\n")
    with pytest.raises(FlowValidationError) as info:
        load_flow_text(text, "p.yaml")
    p = info.value.problems[0]
    assert (p.line, p.column) == (7, 48)
    assert text.splitlines()[p.line - 1][p.column - 1:].startswith("nowhere")


def test_syntax_error_has_position() -> None:
    with pytest.raises(FlowSyntaxError) as info:
        load_flow_text("flow: t\nstates: [\n  a: 1\n", "s.yaml")
    assert str(info.value).startswith("s.yaml:")
    assert info.value.line >= 2


def test_missing_file_is_flow_error(tmp_path: Path) -> None:
    with pytest.raises(FlowValidationError, match="cannot read flow"):
        load_flow(tmp_path / "nope.yaml")


def test_subflow_cycle_is_reported(tmp_path: Path) -> None:
    (tmp_path / "a.yaml").write_text(HEADER.replace("start: a", "start: s")
                                     + "  s: {subflow: me, next: {identified: end}}\n"
                                     "  end: {final: identified, prompt: ok}\nsubflows: {me: a.yaml}\n")
    with pytest.raises(FlowValidationError, match="includes itself"):
        load_flow(tmp_path / "a.yaml")


def test_locales_need_the_default(thesis_text: str) -> None:
    text = thesis_text.replace("prompt: What shape is the object?", "prompt: {fr: Quelle forme}")
    assert any("no 'en' text" in m for _, m in problems(text))
