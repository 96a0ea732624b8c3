"""What a front end shows of a prompt beyond its text: its options as buttons, or not.

A ``choose`` or ``menu`` prompt's options are meant to be pressed (the TUI shows them as
buttons, a web page as links); an attribute question's known words are not. The inquiry kind
of the prompt decides (:attr:`~itr_engine.inquiry.InquiryKind.shows_options`); a prompt of a
kind not known here (a plug-in kind on a server) shows none.
"""

from __future__ import annotations

from .inquiry.registry import find
from .prompts import Prompt

__all__ = ["more_options", "shows_options"]


def shows_options(prompt: Prompt) -> bool:
    """Whether a front end shows ``prompt.options`` as buttons (a ``choose`` or ``menu`` prompt)."""
    kind = find(prompt.kind)
    return kind is not None and kind.shows_options


def more_options(prompt: Prompt) -> tuple[tuple[str, str], ...]:
    """The (key, label) buttons to show after the prompt's options ("none of these" of a
    ``choose``); none for a prompt that shows no options."""
    kind = find(prompt.kind)
    return kind.more_options if kind is not None and kind.shows_options else ()
