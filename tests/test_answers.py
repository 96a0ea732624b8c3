from __future__ import annotations

import pytest

from itr_engine.answers import hear, hear_command
from itr_engine.vocabulary import vocabulary

V = vocabulary()


@pytest.mark.parametrize(("text", "meaning"), [
    ("square", "square"), ("sqaure", "square"), ("Square.", "square"), ("a cube", "square"),
    ("circel", "circle"), ("round one", "circle"), ("the rectangle", "rectangle"), ("rectange", "rectangle"),
    ("triangel", "triangle"),
])
def test_shapes(text: str, meaning: str) -> None:
    assert hear(text, V.shapes).value == meaning


@pytest.mark.parametrize(("text", "meaning"), [
    ("violet", "purple"), ("purpel", "purple"), ("grey", "grey"), ("gray", "grey"), ("the red one", "red"),
    ("It's BLUE!", "blue"), ("yelow", "yellow"), ("i think green", "green"),
])
def test_colors(text: str, meaning: str) -> None:
    assert hear(text, V.colors).value == meaning


@pytest.mark.parametrize(("text", "meaning"), [
    ("yes", "yes"), ("yep", "yes"), ("Yeah!", "yes"), ("correct", "yes"), ("that's it", "yes"), ("y", "yes"),
    ("no", "no"), ("nope", "no"), ("n", "no"), ("not it", "no"), ("wrong", "no"),
])
def test_yes_no(text: str, meaning: str) -> None:
    assert hear(text, V.yes_no).value == meaning


def test_sides_answer_a_side_question() -> None:
    left = V.side_lexicon("left")
    assert hear("left", left).value == "yes"
    assert hear("on the right", left).value == "no"
    assert hear("yes", left).value == "yes"
    top = V.side_lexicon("top")
    assert hear("bottom", top).value == "no"
    assert hear("upper", top).value == "yes"


@pytest.mark.parametrize("text", ["", "   ", "banana", "red or blue", "qwerty"])
def test_not_understood(text: str) -> None:
    assert hear(text, V.colors).value is None


def test_ambiguous_is_reported() -> None:
    h = hear("red or blue", V.colors)
    assert h.ambiguous == ("blue", "red")


def test_commands() -> None:
    assert hear_command("quit") == "quit"
    assert hear_command("please repeat") == "repeat"
    assert hear_command("go back") == "back"
    assert hear_command("red") is None
    assert hear_command("0") is None


def test_words_keep_accented_letters() -> None:
    from itr_engine.answers import words

    assert words("Sí, la taza ROJA à gauche!") == ["sí", "la", "taza", "roja", "à", "gauche"]
    assert words("it's the red_one") == ["its", "the", "red", "one"]
