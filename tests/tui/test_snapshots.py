"""SVG snapshots of the main screen (pytest-textual-snapshot)."""

from __future__ import annotations

import pytest

from itr_tui import ItrApp

from ..helpers import SCENES


async def _settle(pilot) -> None:  # type: ignore[no-untyped-def]
    from textual.widgets import Input

    for box in pilot.app.query(Input):  # a blinking cursor is drawn or not by the clock: hold it on
        box.cursor_blink = False
    await pilot.pause()  # the look-ahead and the clutter worker start once the prompt is painted
    await pilot.app.workers.wait_for_complete()
    pilot.app.query_one("#answer").cursor_blink = False  # the box has the focus: a blinking cursor is a coin toss
    await pilot.pause()


@pytest.mark.parametrize("size", [(80, 24), (160, 50)])
def test_main_screen(snap_compare, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    app = ItrApp(str(SCENES / "figure23.jpg"), dialog="adaptive", measure=True)
    assert snap_compare(app, terminal_size=size, run_before=_settle)
