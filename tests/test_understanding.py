"""Understanding answers, second round (issue 26): words with two meanings, corrections that
carry a place, "help", hints about what was asked, descriptions that fit nothing as said,
agreement in French and Spanish, "neither ... nor" (issue 27, item 13)."""

from __future__ import annotations

from itertools import combinations

import pytest

from itr_engine import Engine, Scene, SceneObject
from itr_engine.inquiry.attribute import lexicon
from itr_engine.reference import parse_reference
from itr_engine.testing import adaptive_without_choice, kitchen_categories, kitchen_scene, kitchen_values
from itr_engine.vocabulary import locales, vocabulary

from .helpers import DIALOGS, SCENES, dialogue_figures, run

ATTRIBUTES = ("category", "color", "material", "size")
#: A flow that asks one attribute (``{attribute}``), and takes descriptions.
PROBE = """
flow: probe
version: 1
locale: en
descriptions: true
start: q
retries: {max: 2, nomatch: ["{known}"], noinput: ["{known}"]}
exits: {nomatch: lost, quit: lost, max_questions: lost}
states:
  q:
    inquiry: attribute
    attribute: ATTRIBUTE
    prompt: {en: "{question}", fr: "{question}", es: "{question}"}
    next: {unique: lost, ambiguous: lost, none_found: lost}
  lost: {final: not_identified, prompt: {en: "Done.", fr: "Fini.", es: "Hecho."}}
"""
#: A value of each attribute that no shared word names, to fill the objects with.
PLAIN = {"category": ("fork", "knife"), "color": ("grey", "black"), "material": ("metal", "plastic"),
         "size": ("small", "large")}


def _every_value(locale: str) -> dict[str, dict[str, tuple[str, ...]]]:
    """Every value's words of each attribute a kitchen may hold, the vocabulary's and the locale's."""
    vocab = vocabulary(locale)
    values = {a: sorted(vocab.values.get(a, {})) for a in ATTRIBUTES}
    values["category"] = sorted({*values["category"], *kitchen_categories()})
    return {a: lexicon(a, values[a], {}, locale) for a in ATTRIBUTES}


def _shared(locale: str) -> list[tuple[str, tuple[str, str], tuple[str, str]]]:
    """(word, (attribute, value), (attribute, value)) of every word two attributes' lists share."""
    meanings: dict[str, list[tuple[str, str]]] = {}
    for attribute, lex in _every_value(locale).items():
        for value, ws in lex.items():
            for w in ws:
                if " " not in w:
                    meanings.setdefault(w, []).append((attribute, value))
    return [(w, p, q) for w, pairs in sorted(meanings.items()) for p, q in combinations(pairs, 2) if p[0] != q[0]]


SHARED = [(locale, *case) for locale in locales() for case in _shared(locale)]


def test_the_words_with_two_meanings_are_found_in_every_locale() -> None:
    words = {(locale, w) for locale, w, _, _ in SHARED}
    assert {("en", "orange"), ("en", "glass"), ("fr", "orange"), ("fr", "verre"), ("fr", "bois"),
            ("es", "madera"), ("es", "orange")} <= words, sorted(words)


def _object(i: int, **given: str) -> SceneObject:
    attributes = {a: PLAIN[a][i % 2] for a in ATTRIBUTES} | given
    return SceneObject(id=i, bbox=(40 + 150 * i, 200, 60, 60), attributes=attributes)


def _other(attribute: str, value: str) -> str:
    return next(v for v in PLAIN[attribute] if v != value)


@pytest.mark.parametrize(("locale", "word", "first", "second"), SHARED,
                         ids=[f"{loc}-{w}-{p[0]}-{q[0]}" for loc, w, p, q in SHARED])
def test_a_word_with_two_meanings_is_read_as_the_question_asks(locale: str, word: str, first: tuple[str, str],
                                                                  second: tuple[str, str]) -> None:
    (a, x), (b, y) = first, second
    scene = Scene(width=640, height=480, objects=[
        _object(0, **{a: x, b: _other(b, y)}), _object(1, **{b: y, a: _other(a, x)}),
        _object(2)])
    for attribute, meant in ((a, 0), (b, 1)):
        session = Engine.from_text(PROBE.replace("ATTRIBUTE", attribute)).start(scene, locale=locale)
        session.answer(word)
        assert session.candidates == [meant], (attribute, session.transcript)


@pytest.mark.parametrize(("locale", "word", "first", "second"), SHARED,
                         ids=[f"{loc}-{w}-{p[0]}-{q[0]}" for loc, w, p, q in SHARED])
def test_in_a_description_a_word_with_two_meanings_is_the_one_the_scene_holds(
        locale: str, word: str, first: tuple[str, str], second: tuple[str, str]) -> None:
    for (a, x), (b, _) in ((first, second), (second, first)):
        asked = next(c for c in ("size", "material", "color") if c not in (a, b))
        scene = Scene(width=640, height=480, objects=[_object(0, **{a: x}), _object(1), _object(2)])
        session = Engine.from_text(PROBE.replace("ATTRIBUTE", asked)).start(scene, locale=locale)
        session.answer(word)  # said alone, at a question about something else
        assert session.candidates == [0], (a, x, session.transcript)


def test_an_orange_spoon_is_found_at_the_colour_question() -> None:
    scene = Scene(width=640, height=480, objects=[
        _object(0, category="spoon", color="orange"), _object(1, category="spoon", color="grey"),
        _object(2, category="spoon", color="white"), _object(3, category="plate", color="white")])
    session = Engine.from_yaml("kitchen").start(scene)
    assert session.answer("spoon").kind == "color"
    assert session.answer("orange").kind == "confirm" and session.prompt.highlight == 0
    session = Engine.from_yaml("kitchen").start(scene)
    assert session.answer("the orange spoon").highlight == 0
    both = Scene(width=640, height=480, objects=[_object(0, category="orange", color="orange"),
                                                 _object(1, category="glass", color="orange", material="glass"),
                                                 _object(2, category="mug", color="white", material="glass")])
    session = Engine.from_yaml("kitchen").start(both)
    session.answer("a glass mug")
    assert session.candidates == [2]
    session = Engine.from_yaml("kitchen").start(both)
    session.answer("the orange glass")
    assert session.candidates == [1]


def test_kitchen_dialogues_succeed_with_every_colour_and_category_forced_to_appear() -> None:
    values = kitchen_values()
    assert ("color", "orange") in values and ("category", "half plate") in values
    scenes = [kitchen_scene(960 + i, 3 + i % 10, force=value) for i, value in enumerate(values)]
    for attribute, value in values:
        assert any(o.attribute(attribute) == value for scene in scenes for o in scene.objects), value
    for engine in (Engine.from_yaml("kitchen"), Engine.from_yaml("adaptive"), adaptive_without_choice()):
        figures = dialogue_figures(engine, scenes, describing=True)
        assert figures["found"] == figures["found_describing"] == 1.0, (engine.name, figures)


def test_every_value_is_refused_outside_the_kitchen() -> None:
    with pytest.raises(SystemExit) as info:
        run("bench", "dialogue", "--world", "blocks", "--every-value", "--scenes", "1")
    assert info.value.code == 2


# -- corrections that carry a place, an ordinal, a size, a relation --------------------------------

MUGS = Scene.from_dict({"width": 640, "height": 480, "objects": [
    {"id": 0, "category": "mug", "color": "red", "bbox": [100, 50, 40, 40]},
    {"id": 1, "category": "mug", "color": "red", "bbox": [300, 50, 40, 40]},
    {"id": 2, "category": "mug", "color": "red", "bbox": [200, 380, 60, 60]},
    {"id": 3, "category": "plate", "color": "white", "bbox": [500, 380, 100, 100]},
    {"id": 4, "category": "plate", "color": "white", "bbox": [40, 380, 100, 100]}]})


@pytest.mark.parametrize(("locale", "first", "correction", "meant"), [
    ("en", "the red mug at the back on the left", "no, the one at the front", 2),
    ("en", "the red mug at the back on the left", "no, the one on the right", 1),
    ("en", "the red mug at the back on the left", "the one at the front", 2),
    ("en", "the red mug at the back on the left", "no, the last one", 1),
    ("en", "the red mug at the back on the left", "no, the biggest", 2),
    ("en", "the red mug at the back on the left", "no, the one next to the plate", 2),
    ("fr", "la tasse rouge au fond à gauche", "non, celle de devant", 2),
    ("fr", "la tasse rouge au fond à gauche", "non, celle de droite", 1),
    ("es", "la taza roja del fondo a la izquierda", "no, la de delante", 2),
    ("es", "la taza roja del fondo a la izquierda", "no, la de la derecha", 1),
])
def test_a_correction_at_is_this_it_narrows_as_a_description_does(locale: str, first: str, correction: str,
                                                                     meant: int) -> None:
    session = Engine.from_yaml("kitchen").start(MUGS, locale=locale)
    assert session.answer(first).kind == "confirm" and session.prompt.highlight == 0
    prompt = session.answer(correction)
    assert prompt.kind == "confirm" and prompt.highlight == meant, session.transcript


# -- help, and hints about what was asked ------------------------------------------------------------

def test_help_answers_then_asks_the_question_again_not_the_last_error() -> None:
    session = Engine.from_yaml("thesis").start(Scene.load(SCENES / "figure6.json"))
    assert session.answer("yse").reprompt
    prompt = session.answer("help")
    assert not prompt.reprompt and prompt.text == "What shape is the object?"
    assert prompt.messages[0].startswith("You can answer: circle, square, rectangle.")


def test_help_in_itr_chat_is_followed_by_the_question() -> None:
    _, out, _ = run("chat", str(SCENES / "figure6.json"), "--dialog", "thesis", stdin="yse\nhelp\nsquare\n")
    after_help = out.split("You can answer:")[1]
    assert after_help.splitlines()[1] == "What shape is the object?" and "yse" not in after_help


@pytest.mark.parametrize(("locale", "hint"), [
    ("en", "I know no 'asdfgh' here; the colours I see are red, yellow, green, blue and purple."),
    ("fr", "Je ne connais pas de « asdfgh » ici ; les couleurs que je vois : rouge, jaune, vert, bleu et violet."),
    ("es", "No conozco ningún «asdfgh» aquí; los colores que veo son rojo, amarillo, verde, azul y morado."),
])
def test_nonsense_at_the_colour_question_gets_a_hint_about_colours(locale: str, hint: str) -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "figure6.json"), locale=locale)
    assert session.prompt.kind == "color"
    prompt = session.answer("asdfgh")
    assert prompt.reprompt and prompt.messages == [hint]


def test_a_thing_not_here_at_the_colour_question_is_answered_with_the_kinds() -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "kitchen_table.json"))
    assert session.prompt.kind == "color"
    assert session.answer("a teapot").messages == ["I know no 'teapot' here; I see plates, mugs, forks and napkins."]


# -- a description that fits nothing as said ---------------------------------------------------------

@pytest.mark.parametrize(("locale", "said", "note", "asked"), [
    ("en", "the green square on the right", "There is no green square on the right; the green square is at bottom.",
     "Is this it: the green square at bottom?"),
    ("fr", "le carré vert à droite", "Il n'y a pas de carré vert à droite ; le carré vert est en bas au centre.",
     "Est-ce celui-ci : le carré vert en bas au centre ?"),
    ("es", "el cuadrado verde a la derecha",
     "No hay ningún cuadrado verde a la derecha; el cuadrado verde está abajo en el centro.",
     "¿Es este: el cuadrado verde abajo en el centro?"),
])
def test_a_side_no_object_is_on_is_said_then_the_nearest_offered(locale: str, said: str, note: str,
                                                                  asked: str) -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "figure6.json"), locale=locale)
    prompt = session.answer(said)
    assert prompt.messages == [note] and prompt.text == asked and prompt.highlight == 3


@pytest.mark.parametrize(("locale", "said", "note"), [
    ("en", "the blue mug on the right", "There is no blue mug on the right; the blue mug is at bottom."),
    ("fr", "l'assiette bleue à gauche",
     "Il n'y a pas d'assiette bleue à gauche ; l'assiette bleue est en haut à droite."),
    ("es", "la taza azul a la derecha", "No hay ninguna taza azul a la derecha; la taza azul está abajo en el centro."),
])
def test_what_did_not_fit_is_said_with_its_gender_and_elision(locale: str, said: str, note: str) -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "kitchen_table.json"), locale=locale)
    assert session.answer(said).messages == [note]


def test_the_one_on_the_right_of_two_is_met_though_the_other_was_said_no_to() -> None:
    two = Scene.from_dict({"width": 640, "height": 480, "objects": [
        {"id": 0, "category": "mug", "color": "red", "bbox": [40, 50, 40, 40]},
        {"id": 1, "category": "mug", "color": "red", "bbox": [200, 50, 40, 40]},
        {"id": 2, "category": "plate", "color": "white", "bbox": [400, 300, 100, 100]}]})
    session = Engine.from_yaml("kitchen").start(two)
    assert session.answer("the red mug on the left").highlight == 0
    prompt = session.answer("no, the one on the right")
    assert prompt.highlight == 1 and not any("There is no" in m for m in prompt.messages)


# -- agreement ---------------------------------------------------------------------------------------

def test_french_and_spanish_words_agree_with_what_they_are_about() -> None:
    spoons = Scene(width=640, height=480, objects=[
        _object(0, category="spoon", color="orange"), _object(1, category="spoon", color="grey"),
        _object(2, category="plate", color="white")])
    fr = Engine.from_yaml("kitchen").start(spoons, locale="fr")
    assert fr.answer("cuillère").text.endswith("De quelle couleur est-elle ?")
    assert fr.answer("orange").text == "Est-ce celle-ci : la cuillère orange à gauche ?"
    es = Engine.from_yaml("kitchen").start(MUGS, locale="es")
    assert es.answer("la taza roja del fondo a la izquierda").text.startswith("¿Es esta: la taza roja")
    mugs = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "kitchen_table.json"), locale="fr")
    assert mugs.answer("les tasses").text.startswith("Laquelle est-ce ?")


# -- neither ... nor (issue 27, item 13) ---------------------------------------------------------------

@pytest.mark.parametrize(("locale", "text"), [
    ("en", "not the red one nor the blue one"), ("en", "neither the red nor the blue"),
    ("en", "not the red one or the blue one"), ("en", "not the red mug nor the blue one"),
    ("es", "ni la roja ni la azul"), ("es", "ni la taza roja ni la azul"), ("es", "la que no es roja ni azul"),
    ("fr", "ni la rouge ni la bleue"), ("fr", "pas la tasse rouge ni la bleue"),
])
def test_neither_nor_denies_both(locale: str, text: str) -> None:
    session = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "kitchen_table.json"), locale=locale)
    ref = session._ctx.understand(text)  # what the session's inquiry kinds see of it
    assert ref is not None and ref.negated == {"color": ("red", "blue")}, ref
    if ref.attributes:
        return  # this table's mugs are all red or blue
    session.answer(text)
    assert session.candidates and all(session.scene.by_id(i).color not in ("red", "blue")
                                      for i in session.candidates), session.transcript


def test_a_negation_before_a_noun_and_its_adjective_keeps_the_noun() -> None:
    lexicons = {"category": {"mug": ("taza", "tazas"), "plate": ("plato",)}, "color": {"red": ("roja",)}}
    assert parse_reference("no la taza roja", lexicons, "es").to_dict() == {
        "attributes": {"category": "mug"}, "negated": {"color": ["red"]}}
    assert parse_reference("no la taza", lexicons, "es").to_dict() == {"negated": {"category": ["mug"]}}


def test_the_engines_own_words_are_said_in_the_sessions_locale() -> None:
    menu = Engine.from_yaml("menu").start(Scene.load(SCENES / "figure6.json"), locale="fr")
    assert menu.answer("5").text == "Pardon, « 5 » n'est pas une option. Tapez 1, 2, 3, 9 (0 répète)."
    assert menu.answer("9").text == "Au revoir."
    es = Engine.from_yaml("kitchen").start(MUGS, locale="es")
    es.answer("taza")
    pick = es.answer("roja")
    assert pick.kind == "choose" and pick.text.endswith("(o ninguna)") and pick.known[-1] == "ninguna"
    assert es.answer("ninguna").candidates == [3, 4]


def _keys(data: object, at: str = "") -> set[str]:
    if not isinstance(data, dict):
        return {at}
    inner = {k for key, value in data.items() if key not in ("m", "f", "elided") for k in _keys(value, f"{at}.{key}")}
    return inner or {at}  # a sentence per gender is one sentence


def test_every_engine_sentence_and_word_is_in_every_locale() -> None:
    from itr_engine.locale_file import packaged_phrases as _phrases
    from itr_engine.vocabulary import locale_data

    table = _phrases()
    for locale in locales():
        assert _keys(table[locale]) == _keys(table["en"]), locale
        say, english = locale_data(locale)["say"], locale_data("en")["say"]
        for part in ("words", "where", "agree", "sides", "positions", "apart"):
            assert set(say[part]) == set(english[part]), (locale, part)


@pytest.mark.parametrize(("locale", "said", "left"), [
    ("en", "no, the one at the front", [5, 7]), ("en", "yes, at the back", [0, 2]), ("en", "no", [4, 5, 6, 7]),
    ("es", "no, la de delante", [5, 7]), ("fr", "oui, celle du fond", [0, 2]),
])
def test_a_location_cut_answered_with_a_side_of_the_other_way_narrows_both_ways(locale: str, said: str,
                                                                                  left: list[int]) -> None:
    eight = Scene.from_dict({"width": 640, "height": 480, "objects": [
        {"id": i, "category": "mug", "color": "red", "bbox": [x, y, 40, 40]}
        for i, (x, y) in enumerate([(40, 40), (40, 400), (200, 40), (200, 400), (450, 40), (450, 400), (560, 40),
                                    (560, 400)])]})
    text = (DIALOGS / "adaptive.yaml").read_text("utf-8").replace("choose_when: count <= 4", "choose_when: count < 0")
    session = Engine.from_text(text).start(eight, locale=locale)
    assert session.prompt.kind == "location" and session.prompt.text.endswith(("left?", "izquierda?", "gauche ?"))
    assert session.answer(said).candidates == left, session.transcript


def test_a_whole_description_is_read_as_a_value_not_as_text() -> None:
    """``read`` gives a description as a Description holding its Reference (no JSON inside one
    answer), in its plain form: its attributes in the order of their names, so they are
    remembered and counted as asked in one order whatever order the parser gave them in."""
    from itr_engine.inquiry import kind_of
    from itr_engine.inquiry.base import Description

    engine = Engine.from_yaml("kitchen")
    session = engine.start(Scene.load(SCENES / "kitchen_table.json"))
    state = engine.flow.spec.states[session.state]
    kind, ctx = kind_of(state.kind), session._ctx  # what the session's kinds see of it
    value = kind.read(ctx, state, kind.question(ctx, state), "the red mug on the left")
    assert isinstance(value, Description)
    assert (list(value.reference.attributes.items()), value.reference.side) == \
        ([("category", "mug"), ("color", "red")], "left")
    assert kind.read(ctx, state, kind.question(ctx, state), "mug") == "mug"  # what was asked only: its word


@pytest.mark.parametrize(("locale", "said", "note"), [
    ("en", "the second one", "Counting from the left: number 2."),
    ("es", "la segunda", "Contando desde la izquierda: el número 2."),
    ("fr", "la deuxième", "En comptant depuis la gauche : le numéro 2."),
    ("en", "the last one", "Counting from the left: the last one."),
])
def test_an_ordinal_with_no_side_says_how_it_was_counted(locale: str, said: str, note: str) -> None:
    """At an open question "the second one" is not the on-screen list's second: it is counted
    from the left, and the confirmation that follows says so (in the session's locale)."""
    scene = Scene.load(SCENES / "kitchen_table.json")
    prompt = Engine.from_yaml("kitchen").start(scene, locale=locale).answer(said)
    assert prompt.kind == "confirm"
    assert prompt.messages == [note]


def test_an_ordinal_with_its_side_said_is_confirmed_as_before() -> None:
    scene = Scene.load(SCENES / "kitchen_table.json")
    for said in ("the second from the left", "the second one from the right"):
        prompt = Engine.from_yaml("kitchen").start(scene).answer(said)
        assert (prompt.kind, prompt.messages) == ("confirm", [])
