"""Flows that pass validation but cannot run are refused by validation (issue 27, item 14): a
number too long to be text, and a loop of states that never wait for an answer."""

from __future__ import annotations

import subprocess
import sys

import pytest

from itr_engine import FlowError
from itr_engine.flow.load import load_flow_text

from .helpers import DIALOGS

ADAPTIVE = (DIALOGS / "adaptive.yaml").read_text("utf-8")

LOOP = """\
flow: loopy
version: 1
locale: en
start: a
retries: {max: 1, nomatch: ["Sorry."], noinput: ["Sorry."]}
exits: {nomatch: gone, quit: gone, max_questions: gone}
states:
  a:
    inquiry: say
    prompt: "A"
    next:
      - {when: "count > 0", goto: b}
      - {goto: gone}
  b:
    inquiry: say
    prompt: "B"
    next:
      - {when: "count > 0", goto: a}
      - {goto: gone}
  gone:
    final: not_identified
    prompt: "Bye"
"""


def test_a_number_of_5000_digits_is_a_flow_error_with_its_place() -> None:
    text = ADAPTIVE.replace("max_questions: 20", "max_questions: 1" + "0" * 5000)
    with pytest.raises(FlowError, match=r":\d+:\d+: a number of 5001 characters"):
        load_flow_text(text, "big.yaml")  # before: ValueError (int to text), a traceback


def test_itr_validate_reports_a_5000_digit_number_without_a_traceback(tmp_path: object) -> None:
    from pathlib import Path

    path = Path(str(tmp_path)) / "big.yaml"
    path.write_text(ADAPTIVE.replace("max_questions: 20", "max_questions: 1" + "0" * 5000))
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "validate", str(path)], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode != 0 and "Traceback" not in done.stderr and "5001 characters" in done.stderr + done.stdout


def test_two_say_states_looping_on_count_are_refused_by_validation() -> None:
    with pytest.raises(FlowError, match=r"states a -> b -> a never wait for an answer"):
        load_flow_text(LOOP, "loopy.yaml")  # before: valid, then every scene failed with "too many moves"


def test_the_packaged_flows_have_no_such_loop() -> None:
    for path in DIALOGS.glob("*.yaml"):
        load_flow_text(path.read_text("utf-8"), str(path))
