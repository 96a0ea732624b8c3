"""The reference corpus (issue 15): at least 500 expressions with their truths, 100 of them
hand-written, in en, es and fr; every construction in every locale; through whole dialogues
with ``itr bench references``; and the parser fuzzed in every locale."""

from __future__ import annotations

import itertools
from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from itr_engine import Engine, Scene
from itr_engine.bench.corpus import CONSTRUCTIONS, generated_cases, hand_cases
from itr_engine.bench.references import bench_references, play_case
from itr_engine.inquiry.attribute import lexicon
from itr_engine.reference import Reference, parse_reference
from itr_engine.vocabulary import locales, vocabulary

from .helpers import SCENES, run


def test_the_corpus_is_large_enough_and_every_case_has_a_truth() -> None:
    hand = hand_cases()
    by_locale = Counter(c.locale for c in hand)
    assert by_locale["en"] >= 100 and by_locale["es"] >= 20 and by_locale["fr"] >= 20
    generated = generated_cases("en", 30, 40_000)
    assert len(hand) + len(generated) >= 500
    for case in [*hand, *generated]:
        assert case.scene.by_id(case.target) is not None and case.construction in CONSTRUCTIONS
    for locale in locales():
        mine = [c for c in hand if c.locale == locale] + generated_cases(locale, 30, 40_000)
        assert {c.construction for c in mine} == set(CONSTRUCTIONS), locale


def test_generated_truths_follow_their_plain_definitions() -> None:
    """An ordinal case's object is the n-th of its kind counted from the side it names; a size
    case's the biggest or smallest of its kind (written out here again, not resolved)."""
    nth = {w: i + 1 for i, w in enumerate(("first", "second", "third", "fourth", "fifth"))}
    for case in generated_cases("en", 30, 40_000):
        target = case.scene.by_id(case.target)
        kin = [o for o in case.scene.objects if o.category == target.category]
        if case.construction == "ordinal":
            n = next(v for w, v in nth.items() if f" {w} " in f" {case.text} ")
            ordered = sorted(kin, key=lambda o: o.center[0], reverse="from the right" in case.text)
            assert ordered[n - 1].id == target.id, case.text
        if case.construction == "size":
            areas = sorted(o.area or 0 for o in kin)
            assert (target.area or 0) in (areas[0], areas[-1]), case.text


def test_hand_written_expressions_are_understood_in_every_locale() -> None:
    engine = Engine.from_yaml("adaptive")
    found = Counter()
    at_best = Counter()
    for case in hand_cases():
        ok, answers, transcript = play_case(engine, case)
        assert ok, transcript
        found[case.locale] += 1
        at_best[case.locale] += answers == 2 + len(case.then)
    for locale in locales():  # the few left are ambiguous as written ("the spoon next to the fork")
        assert at_best[locale] >= 0.85 * found[locale], (locale, at_best[locale], found[locale])


def test_the_benchmark_reports_every_locale_and_construction() -> None:
    report = bench_references(scenes=2, seed=40_000, show=2)
    for locale in locales():
        data = report["by_locale"][locale]
        assert data["all"]["n"] > 0 and data["all"]["success"] >= 0.95
        assert set(data["constructions"]) == set(CONSTRUCTIONS)
    assert len(report["slow"]) <= 2
    code, out, _ = run("bench", "references", "--scenes", "1", "--locale", "es")
    assert code == 0 and "[es]" in out and "[en]" not in out and "correction" in out


TABLE = Scene.load(SCENES / "kitchen_table.json")
_WORDS = sorted({w for locale in locales() for lex in (vocabulary(locale).colors, vocabulary(locale).sides)
                 for ws in lex.values() for w in ws} | {w for locale in locales() for ws in
                 vocabulary(locale).references["relations"].values() for w in ws} |
                {"the", "la", "el", "l'", "mug", "taza", "tasse", "plate", "not", "no", "pas", "second", "segunda",
                 "and", "y", "et", "between", "entre", "other", "otra", "biggest", "más", "grande", "nor", "ni"})


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(locale=st.sampled_from(locales()),
       text=st.one_of(st.text(max_size=80), st.lists(st.sampled_from(_WORDS), max_size=14).map(" ".join)))
def test_the_parser_never_raises_and_always_returns_a_reference(locale: str, text: str) -> None:
    lexicons = {"category": lexicon("category", ["mug", "plate", "fork"], {}, locale),
                "color": lexicon("color", [], {}, locale)}
    ref = parse_reference(text, lexicons, locale)
    assert isinstance(ref, Reference)
    assert Reference.from_dict(ref.to_dict()) == ref


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(locale=st.sampled_from(locales()), answers=st.lists(st.lists(st.sampled_from(_WORDS), max_size=8).map(" ".join),
                                                        max_size=6))
def test_sessions_take_any_description_in_any_locale(locale: str, answers: list[str]) -> None:
    session = Engine.from_yaml("adaptive").start(TABLE, locale=locale)
    for text in itertools.islice(answers, 6):
        if session.finished:
            break
        prompt = session.answer(text)  # never an exception: a question, a reprompt or the end
        assert prompt.text
