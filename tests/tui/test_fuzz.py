"""The TUI under random answer sequences, as careless people type them: valid words,
misspellings, junk, digits, commands, empty lines, restart and open keys, resizes.

The app must never raise, and after every step the dialogue either goes on (a prompt is
shown and the answer box takes text) or has ended cleanly (a result, the box saying what it
takes now).
Sequences are seeded: a failure names the flow, the scene and the seed.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from textual.widgets import Input, RichLog

from itr_tui import ItrApp
from itr_tui.app import OptionButton

from ..helpers import ROOT, SCENES

SEQUENCES_PER_APP = 40  # x 8 apps = 320 sequences
JUNK = ("banana", "asdf qwer", "!!!", "   ", "", "12345", "the thing", "ñandú", "\x1b[31mred", "yes no", "red or blue",
        "<b>x</b>", "x" * 300, "0.5", "-1", "#", "**", "q", "r", "o")
COMMANDS = ("repeat", "back", "quit", "0", "*", "")
CASES = [
    ("thesis", SCENES / "figure6.json"),
    ("thesis", SCENES / "figure23.jpg"),
    ("adaptive", None),  # the bundled scene: thesis Figure 26, 11 blocks
    ("adaptive", SCENES / "figure7.json"),
    ("adaptive", ROOT / "tests" / "data" / "empty_table.json"),
    ("menu", SCENES / "figure6.json"),
    ("menu", SCENES / "figure26.jpg"),
    ("menu", SCENES / "figure8.json"),
]


def _misspell(rng: random.Random, word: str) -> str:
    if len(word) < 3:
        return word
    i = rng.randrange(len(word) - 1)
    return word[:i] + word[i + 1] + word[i] + word[i + 2:]


def _answer(rng: random.Random, app: ItrApp) -> str:
    assert app.session is not None
    prompt = app.session.prompt
    valid = [*prompt.known, *(o.key for o in prompt.options)] or ["yes"]
    roll = rng.random()
    if roll < 0.45:
        return rng.choice(valid)
    if roll < 0.6:
        return _misspell(rng, rng.choice(valid))
    if roll < 0.8:
        return rng.choice(JUNK)
    if roll < 0.9:
        return rng.choice(COMMANDS)
    return str(rng.randrange(0, 12))


def _check(app: ItrApp, where: str) -> None:
    assert app.failure is None, where
    answer = app.query_one("#answer", Input)
    if app.session is None:  # nothing loaded yet (or the file could not be read)
        return
    if app.session.finished:
        assert app.session.result is not None and "start again" in answer.placeholder, where
    else:
        assert not answer.disabled, where
        text = app.session.prompt.text
        logged = "\n".join(str(line.text) for line in app.query_one("#dialogue", RichLog).lines)
        assert text[:20].strip() in logged.replace("\n", " ") or len(text) > 200, where
        shown = [b.key for b in app.query(OptionButton).results(OptionButton) if b.display]
        if app.session.prompt.kind == "menu":
            assert shown == [o.key for o in app.session.prompt.options], where


async def _settle(app: ItrApp, pilot) -> None:  # type: ignore[no-untyped-def]
    # the app's own workers (a DirectoryTree's loader in an open picker never completes), started
    # by a paint
    await pilot.pause()
    await app.workers.wait_for_complete([w for w in app.workers if w.group in ("load", "clutter")])
    await pilot.pause()


@pytest.mark.parametrize(("flow", "scene"), CASES, ids=[f"{f}-{s.stem if s else 'bundled'}" for f, s in CASES])
async def test_random_sequences_never_crash_the_app(flow: str, scene: object, tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # the t key saves transcripts here
    rng = random.Random(f"{flow}/{scene}")
    app = ItrApp(str(scene) if scene else None, dialog=flow, measure=False)
    async with app.run_test(size=(120, 36)) as pilot:
        await _settle(app, pilot)
        for seq in range(SEQUENCES_PER_APP):
            if seq % 5 == 0:  # a key press costs a wait for idle (~0.1 s): most restarts call the action
                await pilot.press("ctrl+r")
            else:
                app.action_restart()
            await pilot.pause(0)
            for step in range(rng.randrange(1, 9)):
                where = f"{flow} on {scene}, sequence {seq}, step {step}"
                if len(app.screen_stack) > 1:  # a picker left open (Enter on an empty path): close it
                    await pilot.press("escape")
                roll = rng.random()
                if roll < 0.04:
                    await pilot.resize_terminal(rng.choice((40, 69, 70, 120, 160)), rng.choice((12, 17, 18, 36)))
                elif roll < 0.07:
                    await pilot.press("ctrl+o")  # open the picker, give a wrong path, give up or open it
                    await pilot.pause()
                    app.screen.query_one("#path", Input).value = rng.choice(("no/such.png", "", "README.md", "/"))
                    await pilot.press(rng.choice(("escape", "enter")))
                elif roll < 0.08:
                    await pilot.press("escape", rng.choice(("r", "question_mark", "c", "t")), "escape")
                elif roll < 0.13 and app.session is not None and not app.session.finished \
                        and app.session.prompt.options:
                    await pilot.click(app.option_button(rng.choice(app.session.prompt.options).key))
                elif roll < 0.18:  # typed into the box, as a person does
                    answer = app.query_one("#answer", Input)
                    answer.focus()
                    answer.value = _answer(rng, app) if app.session is not None else "x"
                    await pilot.press("enter")
                elif app.session is not None:  # submitted as the box does, without the key presses (faster)
                    app.answer(_answer(rng, app))
                await pilot.pause(0)
                if not app.is_running:  # "quit" typed after a dialogue ended closes the app, cleanly
                    assert app.failure is None and app.return_code in (None, 0), where
                    return
                _check(app, where)
                if app.session is not None and app.session.finished:
                    break
        await pilot.resize_terminal(120, 36)
        await _settle(app, pilot)
        _check(app, f"{flow} on {scene}, at the end")
