"""At least 100 broken or hostile flow files: each rejected with file:line:col by our own error
type, none runs code. Plus hypothesis fuzzing of the real thesis flow's text."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from itr_engine import FlowError, ItrError
from itr_engine.flow.load import load_flow, load_flow_text

from .conftest import DIALOGS

THESIS = (DIALOGS / "thesis.yaml").read_text("utf-8")
LOC = re.compile(r"^[^:\n]+:\d+:\d+: \S")
CANARY = "itr_canary_file"


def _canary_payloads(canary: Path) -> list[str]:
    c = str(canary)
    return [
        f'x: !!python/object/apply:os.system ["touch {c}"]',
        f'x: !!python/object/apply:subprocess.call [["touch", "{c}"]]',
        "x: !!python/name:os.system",
        "x: !!python/module:os",
        f'x: !!python/object/new:os.system ["touch {c}"]',
        'x: !!python/object:__main__.Evil {a: 1}',
        "x: !!binary aGVsbG8=",
        "x: !!set {a, b}",
        "x: !!omap [a: 1]",
        "x: !custom 1",
        f'x: !!python/object/apply:builtins.exec ["open(\\"{c}\\", \\"w\\")"]',
    ]


def _mutations() -> list[tuple[str, str]]:
    t = THESIS
    out = [
        ("empty", ""),
        ("only comment", "# nothing\n"),
        ("a list", "- a\n- b\n"),
        ("a scalar", "hello\n"),
        ("two documents", t + "\n---\nflow: x\n"),
        ("tab indent", t.replace("  ask_shape:", "\task_shape:")),
        ("unclosed quote", t.replace('"Sorry', '"Sorry\'', 1).replace('I know: {known}."', "I know", 1)),
        ("unclosed bracket", t.replace("split: [x, y]", "split: [x, y")),
        ("duplicate state", t + "\n  confirm:\n    final: identified\n    prompt: x\n"),
        ("duplicate key", t.replace("    inquiry: shape\n", "    inquiry: shape\n    inquiry: color\n")),
        ("no states", re.sub(r"states:.*", "", t, flags=re.S)),
        ("no start", t.replace("start: ask_shape\n", "")),
        ("bad start", t.replace("start: ask_shape", "start: ask_shap")),
        ("no version", t.replace("version: 1\n", "")),
        ("version 2", t.replace("version: 1", "version: 2")),
        ("no retries", re.sub(r"retries:\n(  .*\n)+", "", t)),
        ("no exits", re.sub(r"exits:\n(  .*\n)+", "", t)),
        ("bad exit", t.replace("quit: abandoned", "quit: nowhere")),
        ("max_questions text", t.replace("max_questions: 50", "max_questions: lots")),
        ("max_questions zero", t.replace("max_questions: 50", "max_questions: 0")),
        ("unknown policy", t.replace("policy: fixed", "policy: os.system")),
        ("unknown inquiry", t.replace("inquiry: confirm", "inquiry: exec")),
        ("two kinds", t.replace("    final: identified\n", "    final: identified\n    inquiry: say\n")),
        ("no kind", t.replace("    inquiry: confirm\n", "")),
        ("bad outcome", t.replace("final: identified", "final: victory")),
        ("bad scope", t.replace("scope: scene", "scope: world")),
        ("bad split", t.replace("split: [x, y]", "split: [x, z]")),
        ("split on shape", t.replace("    scope: candidates\n", "    split: x\n")),
        ("unknown target", t.replace("unique: confirm", "unique: os.system", 1)),
        ("dotted target", t.replace("no: occluded", "no: builtins.exec")),
        ("guard import", t.replace("yes: identified", "__import__('os').system('touch x'): identified")),
        ("guard call", t.replace("yes: identified", "exec(): identified")),
        ("guard attribute", t.replace("yes: identified", "yes.__class__: identified")),
        ("guard lambda", t.replace("yes: identified", "lambda: identified")),
        ("guard dunder", t.replace("yes: identified", "__builtins__: identified")),
        ("guard number", t.replace("yes: identified", "count: identified")),
        ("guard compare bool", t.replace("yes: identified", "yes > 1: identified")),
        ("guard unbalanced", t.replace("yes: identified", "(yes: identified")),
        ("guard empty", t.replace("yes: identified", "'': identified")),
        ("guard long", t.replace("yes: identified", "'" + " or ".join(["yes"] * 60) + "': identified")),
        ("guard string literal", t.replace("yes: identified", "'yes == \"x\"': identified")),
        ("guard wrong kind", t.replace("yes: identified", "unique: identified")),
        ("uncovered case", t.replace("      no: occluded\n", "")),
        ("always first", t.replace("      yes: identified\n", "      always: identified\n      yes: identified\n")),
        ("placeholder unknown", t.replace("{object}?", "{target}?")),
        ("placeholder attr", t.replace("{object}?", "{object.__class__.__init__.__globals__}?")),
        ("placeholder index", t.replace("{object}?", "{object[0]}?")),
        ("placeholder format", t.replace("{object}?", "{object:>99999999}?")),
        ("placeholder conversion", t.replace("{object}?", "{object!r}?")),
        ("placeholder unbalanced", t.replace("{object}?", "{object?")),
        ("placeholder stray brace", t.replace("{object}?", "object}?")),
        ("placeholder side on confirm", t.replace("{object}?", "{side}?")),
        ("empty prompt", t.replace("prompt: What shape is the object?", "prompt: ''")),
        ("prompt list", t.replace("prompt: What shape is the object?", "prompt: [a, b]")),
        ("prompt number", t.replace("prompt: What shape is the object?", "prompt: 42")),
        ("no prompt", t.replace("    prompt: What shape is the object?\n", "")),
        ("unknown state key", t.replace("    inquiry: shape\n", "    inquiry: shape\n    python: os.system\n")),
        ("unknown top key", t + "\nimport: os\n"),
        ("state is list", t.replace("  confirm:\n    inquiry: confirm\n",
                                    "  confirm:\n    - inquiry\n    - confirm\n")),
        ("states is list", t.replace("states:\n", "states:\n  - x\nignored:\n")),
        ("bad state name", t.replace("  abandoned:\n", "  'aban doned!':\n")),
        ("unreachable", t + "\n  island:\n    final: abandoned\n    prompt: alone\n"),
        ("trap", t.replace("      no: occluded\n", "      no: limbo\n") + "\n  limbo:\n    inquiry: say\n"
                 "    prompt: hmm\n    next: limbo\n"),
        ("dead end", t.replace("    next:\n      yes: identified\n      no: occluded\n", "")),
        ("next on final", t.replace("    final: abandoned\n    prompt: Stopped. Ask me again any time.\n",
                                    "    final: abandoned\n    prompt: Stopped.\n    next: ask_shape\n")),
        ("next number", t.replace("    next:\n      yes: identified\n      no: occluded\n", "    next: 5\n")),
        ("next list without goto", t.replace("    next:\n      yes: identified\n      no: occluded\n",
                                             "    next:\n      - when: yes\n")),
        ("retries negative", t.replace("max: 2", "max: -1")),
        ("retries huge", t.replace("max: 2", "max: 100000")),
        ("retries empty list", t.replace("  nomatch:\n    - \"Sorry", "  nomatch: []\n  ignored:\n    - \"Sorry")),
        ("retries placeholder", t.replace("I know: {known}", "I know: {secret}")),
        ("counted text", t.replace("    inquiry: shape\n", "    inquiry: shape\n    counted: maybe\n")),
        ("locale missing default", t.replace("prompt: What shape is the object?", "prompt:\n      fr: Quelle forme")),
        ("locale not text", t.replace("prompt: What shape is the object?", "prompt:\n      en: [1]")),
        ("menu no options", t.replace("inquiry: confirm", "inquiry: menu")),
        ("subflow unknown", t.replace("    inquiry: confirm\n", "    subflow: nowhere\n")),
        ("subflow bad file", t.replace("start: ask_shape\n", "start: ask_shape\nsubflows: {s: /etc/passwd}\n")),
        ("subflow missing", t.replace("start: ask_shape\n", "start: ask_shape\nsubflows: {s: missing.yaml}\n")),
        ("subflow not text", t.replace("start: ask_shape\n", "start: ask_shape\nsubflows: {s: [1]}\n")),
        ("merge key", t.replace("exits:\n", "base: &b {quit: abandoned}\nexits:\n  <<: *b\n")),
        ("complex key", t.replace("  ask_shape:\n", "  ? [a, b]\n  : 1\n  ask_shape:\n")),
        ("recursive alias", t + "\nloop: &l [*l]\n"),
        ("undefined alias", t + "\nx: *nothing\n"),
        ("alias bomb", "a: &a [x,x,x,x,x,x,x,x,x,x]\n" + "".join(
            f"{chr(98 + i)}: &{chr(98 + i)} [{','.join(['*' + chr(97 + i)] * 10)}]\n" for i in range(9))),
        ("deep nesting", "a: " + "[" * 3000 + "]" * 3000 + "\n"),
        ("deep mapping", "".join("  " * i + f"k{i}:\n" for i in range(60)) + "  " * 60 + "v\n"),
        ("too big", "# " + "x" * (300 * 1024) + "\n" + t),
        ("binary junk", "\x00\x01\x02flow: t\n"),
        ("control chars", t.replace("What shape", "What\x07shape")),
        ("null byte", t.replace("What shape", "What\x00shape")),
        ("bom only", "\ufeff"),
        ("flow null", t.replace("flow: thesis", "flow: ~")),
        ("flow bool", t.replace("flow: thesis", "flow: true")),
        ("description dict", t.replace("description: The", "description:\n  x: The")),
        ("option bad key", "flow: m\nversion: 1\nstart: m\nretries: {max: 1, nomatch: [x], noinput: [x]}\n"
                           "exits: {nomatch: e, quit: e, max_questions: e}\nstates:\n"
                           "  m: {inquiry: menu, prompt: M, options: [{key: '12', label: a, goto: e}]}\n"
                           "  e: {final: abandoned, prompt: bye}\n"),
        ("option no goto", "flow: m\nversion: 1\nstart: m\nretries: {max: 1, nomatch: [x], noinput: [x]}\n"
                           "exits: {nomatch: e, quit: e, max_questions: e}\nstates:\n"
                           "  m: {inquiry: menu, prompt: M, options: [{key: '1', label: a}]}\n"
                           "  e: {final: abandoned, prompt: bye}\n"),
        ("option back unknown", "flow: m\nversion: 1\nstart: m\nretries: {max: 1, nomatch: [x], noinput: [x]}\n"
                                "exits: {nomatch: e, quit: e, max_questions: e}\nstates:\n"
                                "  m: {inquiry: menu, prompt: M, back: q, options: [{key: '1', label: a, goto: e}]}\n"
                                "  e: {final: abandoned, prompt: bye}\n"),
        ("no finals", "flow: m\nversion: 1\nstart: m\nretries: {max: 1, nomatch: [x], noinput: [x]}\n"
                      "exits: {nomatch: m, quit: m, max_questions: m}\nstates:\n"
                      "  m: {inquiry: confirm, prompt: M, next: m}\n"),
    ]
    return out


MUTATIONS = _mutations()


def test_there_are_at_least_100_cases() -> None:
    assert len(MUTATIONS) + len(_canary_payloads(Path("c"))) >= 100


@pytest.mark.parametrize(("name", "text"), MUTATIONS, ids=[m[0] for m in MUTATIONS])
def test_broken_flow_is_rejected_with_position(name: str, text: str) -> None:
    with pytest.raises(FlowError) as info:
        load_flow_text(text, "hostile.yaml")
    lines = str(info.value).splitlines()
    assert lines and all(LOC.match(line) for line in lines), str(info.value)
    assert all(p.file in ("hostile.yaml",) or p.file.endswith(".yaml") or p.file.startswith("/")
               for p in info.value.problems)


@pytest.mark.parametrize("index", range(11))
def test_tags_never_run_code(index: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    canary = tmp_path / CANARY
    payload = _canary_payloads(canary)[index]
    for where in (THESIS + "\n" + payload + "\n", payload + "\n" + THESIS,
                  THESIS.replace("prompt: What shape is the object?", "prompt: " + payload.split(": ", 1)[1])):
        f = tmp_path / "evil.yaml"
        f.write_text(where)
        with pytest.raises(FlowError) as info:
            load_flow(f)
        assert "not allowed" in str(info.value) or "unknown key" in str(info.value)
        assert re.match(r"^.*evil\.yaml:\d+:\d+: ", str(info.value))
    assert not canary.exists()


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(THESIS) - 1), st.integers(0, 40), st.text(max_size=12))
def test_fuzzed_thesis_never_crashes(start: int, length: int, insert: str) -> None:
    text = THESIS[:start] + insert + THESIS[start + length:]
    try:
        load_flow_text(text, "fuzz.yaml")
    except FlowError as exc:
        assert all(LOC.match(line) for line in str(exc).splitlines())
    except ItrError as exc:  # pragma: no cover - would be a wrong error type
        pytest.fail(f"not a FlowError: {exc!r}")
