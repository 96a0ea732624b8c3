"""Answers understood in every locale of a flow (issue 15), and everything the engine fills in
said in the session's locale: descriptions with gender and number, sides, known words."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from itr_engine import Engine, Scene
from itr_engine.answers import hear, hear_command, words
from itr_engine.descriptions import describe, inventory, kinds_of, word
from itr_engine.errors import FlowError, LocaleError, SessionError
from itr_engine.locale_file import read_locale
from itr_engine.metrics import thesis_categories
from itr_engine.phrases import phrase
from itr_engine.vocabulary import locale_data, locales, vocabulary

from .helpers import DIALOGS, SCENES

TABLE = SCENES / "kitchen_table.json"


@pytest.fixture(scope="module")
def table() -> Scene:
    return Scene.load(TABLE)


def test_french_elision_splits_and_english_contractions_join() -> None:
    assert words("l'assiette, c'est ça") == ["l", "assiette", "c", "est", "ça"]
    assert words("it's the one, isn't it? I'd like") == ["its", "the", "one", "isnt", "it", "id", "like"]


@pytest.mark.parametrize(("locale", "text", "meaning"), [
    ("es", "la roja", "red"), ("es", "rojo", "red"), ("es", "AZULES", "blue"), ("fr", "bleue", "blue"),
    ("fr", "blanches", "white"), ("es", "red", "red"),  # English stays understood
])
def test_colours_in_every_form(locale: str, text: str, meaning: str) -> None:
    assert hear(text, vocabulary(locale).colors).value == meaning


@pytest.mark.parametrize(("locale", "text", "meaning"), [
    ("es", "sí", "yes"), ("es", "claro que sí", "yes"), ("es", "no", "no"), ("fr", "oui", "yes"),
    ("fr", "d'accord", "yes"), ("fr", "non", "no"),
])
def test_yes_and_no(locale: str, text: str, meaning: str) -> None:
    assert hear(text, vocabulary(locale).yes_no).value == meaning


@pytest.mark.parametrize(("locale", "text", "command"), [
    ("es", "ayuda", "help"), ("es", "empezar de nuevo", "start_over"), ("es", "salir", "quit"),
    ("fr", "recommencer", "start_over"), ("fr", "répète", "repeat"), ("fr", "quit", "quit"),
])
def test_commands(locale: str, text: str, command: str) -> None:
    assert hear_command(text, locale) == command


def test_a_locale_without_words_is_refused_never_english(table: Scene) -> None:
    """A locale with no ``<locale>.yaml`` is an error naming the locales there are and
    ``ITR_LOCALES``, at every entry point: never English in its place."""
    plate = table.by_id(0)
    for call in (lambda: describe(plate, table, "xx"), lambda: word("yes", "de"), lambda: vocabulary("de"),
                 lambda: inventory(table, None, "de"), lambda: locale_data("../../etc/passwd"),
                 lambda: phrase("de", "no_objects"), lambda: thesis_categories().category(3).localized("xx")):
        with pytest.raises(LocaleError, match=r"no words for locale .*\(locales with words: en, es, fr; .*ITR_LOCALES"):
            call()
    with pytest.raises(SessionError, match=r"flow 'kinds_de' has prompts in 'de' but the engine has no words for it "
                                           r"\(locales with words: en, es, fr; a host adds one with a de.yaml in a "
                                           r"folder named in ITR_LOCALES\)"):
        Engine.from_text(GERMAN_FLOW).start(table, locale="de")
    assert Engine.from_text(GERMAN_FLOW).check_locale("en") == "en"


def test_a_locale_the_cli_has_no_words_for_is_one_line_not_a_mixed_dialogue(tmp_path: Path) -> None:
    (tmp_path / "flow.yaml").write_text(GERMAN_FLOW, "utf-8")
    env = {k: v for k, v in os.environ.items() if k != "ITR_LOCALES"}
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "chat", str(SCENES / "figure6.json"), "--dialog",
                           str(tmp_path / "flow.yaml"), "--locale", "de"], input="yes\n", capture_output=True,
                          text=True, timeout=120, env=env)
    assert done.returncode == 1 and "Was ist es" not in done.stdout, done.stdout
    assert "no words for it" in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr


#: A locale file with every required section (English's `say`), to break one part of.
def _german(**say: Any) -> dict[str, Any]:
    out = dict(locale_data("en")["say"])
    out.update(say)
    return {"say": out}


@pytest.mark.parametrize(("text", "where"), [
    ("say: {article: [unclosed\n", r"de\.yaml:2: .*"),
    ("say:\n  article: {m: der}\n  - list\n", r"de\.yaml:\d+: .*"),
    ("- a list\n", r"de\.yaml:1: must be a mapping \(a locale file has the sections understand, say, phrases\)"),
    ("understand: {}\n", r"de\.yaml:1: missing 'say'"),
    ("sag: {}\nsay: {}\n", r"de\.yaml:1: sag: no such section"),
])
def test_a_locale_file_that_is_not_one_names_file_and_line(text: str, where: str) -> None:
    with pytest.raises(LocaleError, match=where):
        read_locale(text, "de.yaml")


@pytest.mark.parametrize(("drop", "change", "message"), [
    ("agree", {}, r"de\.yaml:2: say: missing 'agree'"),
    ("plural", {}, r"de\.yaml:2: say: missing 'plural'"),
    ("", {"words": {"yes": "ja"}}, r"de\.yaml:\d+: say\.words: missing 'no'"),
    ("", {"agree": {"this": "dies", "it": ["er", "sie"], "one": ["einer", "eine"], "which": ["W", "W"],
                    "none": ["k", "k"]}}, r"say\.agree\.this: must be a list of 2 words \(masculine, feminine\)"),
    ("", {"nouns": {"category": {"fork": ["Gabel", "Gabeln", "f"], "cup": ["Glas", "Gläser", "n"]}}},
     r"say\.article: missing 'n' \(a noun here has that gender\)"),
    ("", {"plural": [["e", "en"], "s"]}, r"say\.plural\.1: must be a list of 2 words"),
    ("", {"describe": ["the", "noun"]}, r"say\.describe: must be text"),
])
def test_a_locale_file_without_a_required_part_names_file_line_and_key(drop: str, change: dict[str, Any],
                                                                       message: str) -> None:
    import yaml

    data = _german(**change)
    data["say"].pop(drop, None)
    with pytest.raises(LocaleError, match=message):
        read_locale(yaml.safe_dump(data, allow_unicode=True, sort_keys=False), "de.yaml")


@pytest.mark.parametrize(("phrases", "message"), [
    ({"frage": ["Frage", "Fragen"]}, r"phrases\.frage: no such phrase \(the phrases: question, help"),
    ({"question": "Frage"}, r"phrases\.question: must be a list of 2 words"),
    ({"ask": {"color": "Welche Farbe?"}}, r"phrases\.ask: missing 'other'"),
])
def test_a_locale_files_phrases_are_checked(phrases: dict[str, Any], message: str) -> None:
    import yaml

    with pytest.raises(LocaleError, match=message):
        read_locale(yaml.safe_dump({**_german(), "phrases": phrases}, allow_unicode=True), "de.yaml")


def test_every_packaged_locale_file_passes_its_check() -> None:
    from importlib import resources

    for locale in ("en", "es", "fr"):
        file = resources.files("itr_engine").joinpath(f"data/locales/{locale}.yaml")
        assert read_locale(file.read_text("utf-8"), locale)["say"] == locale_data(locale)["say"]


def test_a_broken_locale_file_stops_only_its_own_locale(tmp_path: Path) -> None:
    """A broken ``de.yaml`` in ``ITR_LOCALES``: an English chat goes on; a German one is
    refused at its start with one line naming the file, the line and the key."""
    (tmp_path / "de.yaml").write_text("say:\n  article: {m: der, f: die}\n  describe: [\n", "utf-8")
    (tmp_path / "flow.yaml").write_text(GERMAN_FLOW, "utf-8")
    env = {**os.environ, "ITR_LOCALES": str(tmp_path)}
    chat = [sys.executable, "-m", "itr_engine.cli", "chat", str(SCENES / "figure6.json"), "--dialog",
            str(tmp_path / "flow.yaml")]
    english = subprocess.run(chat, input="square\n", capture_output=True, text=True, timeout=120, env=env)
    assert english.returncode == 0 and "What is it?" in english.stdout and not english.stderr, english.stderr
    german = subprocess.run([*chat, "--locale", "de"], input="Gabel\n", capture_output=True, text=True,
                            timeout=120, env=env)
    assert german.returncode == 1 and "Was ist es" not in german.stdout
    assert f"{tmp_path / 'de.yaml'}:4: " in german.stderr and len(german.stderr.strip().splitlines()) == 1, \
        german.stderr


def test_a_per_locale_mapping_of_reprompt_lists_says_the_shape_expected() -> None:
    text = GERMAN_FLOW.replace('nomatch: {en: "Say one of: {known}.", de: "Sag eins von: {known}."}',
                               'nomatch: {en: ["Say one of: {known}."], de: ["Sag eins von: {known}."]}')
    assert text != GERMAN_FLOW
    with pytest.raises(FlowError, match=r"'nomatch' must be a list of reprompts, each text or a mapping of locale "
                                        r"to text \(\[\{en: \.\.\., de: \.\.\.\}, \.\.\.\]\), not a mapping of "
                                        r"locale to lists") as caught:
        Engine.from_text(text)
    assert "got a mapping" not in str(caught.value)


def test_no_word_of_a_locale_means_two_things_in_one_lexicon() -> None:
    for locale in locales():
        vocab = vocabulary(locale)
        for name, lexicon in (("colors", vocab.colors), ("shapes", vocab.shapes), ("numbers", vocab.numbers),
                              ("commands", vocab.commands), ("sides", vocab.sides),
                              *((f"values.{a}", lex) for a, lex in vocab.values.items())):
            owners: dict[str, set[str]] = {}
            for meaning, ws in lexicon.items():
                for w in ws:
                    owners.setdefault(w, set()).add(meaning)
            clashes = {w: m for w, m in owners.items() if len(m) > 1}
            assert not clashes, f"{locale} {name}: {clashes}"


def test_every_locale_names_every_packaged_colour_shape_and_position() -> None:
    en = locale_data("en")["say"]
    for locale in locales():
        say = locale_data(locale)["say"]
        assert set(say) == set(en), locale
        assert set(say["positions"]) == set(en["positions"])
        if locale != "en":
            assert set(say["adjectives"]["color"]) == set(vocabulary().colors)
            assert set(say["nouns"]["shape"]) == set(vocabulary().shapes)


def test_descriptions_agree_in_gender_and_number(table: Scene) -> None:
    mug, plate = table.by_id(3), table.by_id(0)
    assert describe(mug, table, "es") == "la taza roja arriba a la izquierda"
    assert describe(plate, table, "es") == "el plato blanco abajo a la izquierda"
    assert describe(plate, table, "fr") == "l'assiette blanche en bas à gauche"
    assert describe(mug, table) == "the red mug at top left"
    assert inventory(table, [0, 1, 3, 5], "es") == "2 platos blancos, 2 tazas rojas"
    assert inventory(table, [0, 1, 3, 5], "fr") == "2 assiettes blanches, 2 tasses rouges"
    assert kinds_of(table, "es") == "platos, tazas, tenedores y servilletas"


def test_a_location_question_in_spanish_says_its_side_in_spanish(fig6: Scene) -> None:
    text = (DIALOGS / "adaptive.yaml").read_text("utf-8")
    session = Engine.from_text(text.replace("choose_when: count <= 4", "choose_when: count < 0")).start(
        fig6, locale="es")
    while session.prompt.kind != "location" and not session.finished:
        session.answer("morado" if session.prompt.kind == "color" else "cuadrado")
    assert session.prompt.kind == "location"
    assert "left" not in session.prompt.text and "top" not in session.prompt.text
    assert session.prompt.text.startswith("¿Es uno de los") and session.prompt.text.endswith(("izquierda?", "arriba?"))
    assert set(session.prompt.known) >= {"sí", "no"}
    before = list(session.prompt.candidates)
    session.answer("sí")
    assert session.prompt.candidates != before


def test_known_words_are_the_locales(table: Scene) -> None:
    session = Engine.from_yaml("kitchen").start(table, locale="fr")
    assert "assiette" in session.prompt.known and "plate" not in session.prompt.known
    session.answer("une théière")
    assert session.prompt.reprompt and "Je connais" not in session.prompt.text
    assert "théière" in " ".join(session.prompt.messages) and "assiettes" in " ".join(session.prompt.messages)


#: A flow asking in English or German: what the flows add for a new language.
GERMAN_FLOW = """
flow: kinds_de
version: 1
start: what
retries: {max: 2, nomatch: {en: "Say one of: {known}.", de: "Sag eins von: {known}."},
          noinput: {en: "Say one of: {known}.", de: "Sag eins von: {known}."}}
exits: {nomatch: lost, quit: lost, max_questions: lost}
states:
  what:
    inquiry: attribute
    attribute: category
    prompt: {en: "What is it? ({count} objects: {inventory})", de: "Was ist es? ({count} Dinge: {inventory})"}
    next: {unique: done, ambiguous: what, none_found: what}
  done: {final: identified, prompt: {en: "Found it after {asked}.", de: "Gefunden nach {asked}."}}
  lost: {final: not_identified, prompt: {en: "Sorry.", de: "Schade."}}
"""


def test_a_new_language_is_one_locale_file(tmp_path: Path) -> None:
    """A German file in a folder of ``ITR_LOCALES`` (English's `say` with its words and its
    plural rule, and its phrases: data, no code) is listed, understood, says the engine's own
    words in German ("nach 1 Frage"), and pluralises names no noun gives, in
    a process started with it (the folders are read once, as a host sets them)."""
    import json

    import yaml

    say = dict(locale_data("en")["say"])
    say.update(article={"m": "der", "f": "die", "mp": "die", "fp": "die"}, object=["Ding", "Dinge", "m"],
               plural=[["e", "en"], ["el", "el"], ["er", "er"], ["", "e"]],
               nouns={"category": {"fork": ["Gabel", "Gabeln", "f"]}})
    data = {"understand": {"yes": ["ja", "genau"], "no": ["nein"]}, "say": say,
            "phrases": {"question": ["Frage", "Fragen"]}}
    (tmp_path / "locales").mkdir()
    (tmp_path / "locales" / "de.yaml").write_text(yaml.safe_dump(data, allow_unicode=True), "utf-8")
    (tmp_path / "flow.yaml").write_text(GERMAN_FLOW, "utf-8")
    assert "de" not in locales()
    code = f"""if True:
        import json, sys
        from itr_engine import Engine, Scene, SceneObject
        from itr_engine.answers import hear
        from itr_engine.descriptions import inventory
        from itr_engine.vocabulary import locales, vocabulary
        scene = Scene(width=300, height=100, objects=[
            SceneObject(id=i, shape="circle", color="red", attributes={{"category": c}}, bbox=(i * 60 + 5, 5, 40, 40))
            for i, c in enumerate(["tasse", "tasse", "teller", "teller", "fork"])])
        session = Engine.from_yaml({str(tmp_path / "flow.yaml")!r}).start(scene, locale="de")
        asked = session.prompt.text
        said = session.answer("Gabel").text
        json.dump({{"locales": locales(), "genau": hear("genau", vocabulary("de").yes_no).value,
                   "de": inventory(scene, None, "de"), "en": inventory(scene, None, "en"), "asked": asked,
                   "said": said, "found": session.result.object.id}}, sys.stdout)
    """
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True,
                          env={**os.environ, "ITR_LOCALES": str(tmp_path / "locales")})
    out = json.loads(done.stdout)
    assert out["locales"] == ["de", "en", "es", "fr"] and out["genau"] == "yes"
    assert out["de"] == "2 red tassen, 2 red teller, 1 red Gabel"  # the rule, then the noun
    assert out["en"] == "2 red tasses, 2 red tellers, 1 red fork"
    assert out["asked"] == "Was ist es? (5 Dinge: 2 red tassen, 2 red teller, 1 red Gabel)"
    assert out["said"] == "Gefunden nach 1 Frage." and out["found"] == 4  # its phrases: the chat ends in German
