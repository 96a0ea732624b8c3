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


def test_the_candidates_take_level_colour_and_words_from_the_engines_categories(tmp_path: Path) -> None:
    """Each row's level, colour and words are the engine's categories' (not the thesis' colours
    beside a calibrated level), in the app's locale."""
    from itr_engine import Engine
    from itr_engine.metrics import load_categories
    from itr_tui.model import load_source, rows_for

    coloured = tmp_path / "coloured.yaml"
    coloured.write_text(STRICT.read_text("utf-8") + "levels:\n" + "".join(
        f"  {k}: {{words: level {k}, short: l{k}, color: '#00000{k}'}}\n" for k in range(1, 6)), "utf-8")
    cats = load_categories(coloured)
    engine = Engine.from_yaml("adaptive", categories=coloured)
    loaded = load_source(str(SCENES / "kitchen_table.json"), engine)
    rows = rows_for(loaded, [o.id for o in loaded.scene.objects], "es")
    assert rows[0].level == 3  # W 1.35: the file's level 3 (Table 10's 1)
    for row in rows:
        assert row.color == cats.category(row.level).color == f"#00000{row.level}"
        assert row.words == cats.category(row.level, "es").object
