"""``itr tui --categories FILE``: the candidates' badges and the indicator by a calibrated file."""

from __future__ import annotations

from pathlib import Path

from itr_tui import ItrApp
from itr_tui.launch import main

from ..helpers import ROOT, SCENES

STRICT = ROOT / "tests" / "conversations" / "flows" / "strict_categories.yaml"


async def _levels(app: ItrApp) -> list[int]:
    async with app.run_test(size=(120, 36)) as pilot:
        await pilot.pause()
        await app.workers.wait_for_complete()
        await pilot.pause()
        assert app.loaded is not None
        return [o.category.level for o in app.loaded.workload.objects]


async def test_the_badges_follow_the_categories_file() -> None:
    thesis = await _levels(ItrApp(str(SCENES / "kitchen_table.json"), dialog="adaptive", measure=False))
    app = ItrApp(str(SCENES / "kitchen_table.json"), dialog="adaptive", measure=False)
    app.engine.categories = STRICT
    strict = await _levels(app)
    assert thesis[0] == 1 and strict[0] == 3  # W 1.35: Table 10's level 1, the file's level 3
    assert all(s >= t for s, t in zip(strict, thesis, strict=True))


def test_a_bad_categories_file_stops_before_the_app(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: itr-categories 1\nworkload: 3\n", encoding="utf-8")
    assert main([str(SCENES / "figure6.json"), "--categories", str(bad)]) == 1
    assert "bad.yaml:2: workload must be a mapping" in capsys.readouterr().err
