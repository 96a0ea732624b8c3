"""``itr bench references``: the reference corpus through whole dialogues.

For each expression of the corpus (:mod:`itr_engine.bench.corpus`), a simulated person
starts a session of the flow (``adaptive.yaml`` by default) in the expression's locale,
says the expression at the first question, then what the case says next (a correction),
then answers every question truthfully in that locale ("rojo", "sí", an option's number).
Reported per locale and construction: success (the object meant was identified) and the
mean answers to identification, the final "yes" included (a description that singles
the object out takes 2: itself and "yes"; one corrected once, 3), and how many took no
more than that ("at best").
"""

from __future__ import annotations

import statistics
from typing import Any

from ..descriptions import name_of, word
from ..engine import Engine
from ..inquiry.attribute import AttributeKind
from ..inquiry.registry import find
from ..progress import progress
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..simulate import truthful_answer
from .corpus import CONSTRUCTIONS, Case, generated_cases, hand_cases

__all__ = ["bench_references", "play_case"]

MAX_ANSWERS = 30


def _truth(prompt: Prompt, target: SceneObject, scene: Scene, locale: str) -> str:
    """A truthful answer in ``locale``'s words."""
    answer = truthful_answer(prompt, target, scene)
    if isinstance(find(prompt.kind), AttributeKind):
        return name_of(str(prompt.kind), answer, locale)
    return word(answer, locale) if answer in ("yes", "no", "none") else answer


def play_case(engine: Engine, case: Case) -> tuple[bool, int, list[str]]:
    """(identified the object meant, the person's answers, the transcript's lines) of one case."""
    session = engine.start(case.scene, locale=case.locale)
    target = case.scene.by_id(case.target)
    said = [case.text, *case.then]
    answers = 0
    while not session.finished:
        text = said[answers] if answers < len(said) else \
            "quit" if answers >= MAX_ANSWERS else _truth(session.prompt, target, case.scene, case.locale)
        answers += 1
        session.answer(text)
    result = session.result
    assert result is not None
    found = result.outcome == "identified" and result.object is not None and result.object.id == case.target
    return found, answers, [f"{t['role']}: {t['text']}" for t in session.transcript]


def _summary(rows: list[tuple[Case, bool, int]]) -> dict[str, Any]:
    return {"n": len(rows), "success": sum(ok for _, ok, _ in rows) / len(rows) if rows else 0.0,
            "answers": statistics.fmean(n for _, ok, n in rows if ok) if any(ok for _, ok, _ in rows) else 0.0,
            "at_best": sum(ok and n == 2 + len(c.then) for c, ok, n in rows) / len(rows) if rows else 0.0}


def bench_references(scenes: int = 30, seed: int = 40_000, flow: str = "adaptive",
                     locales: tuple[str, ...] | None = None, show: int = 0) -> dict[str, Any]:
    """Every case of the corpus (the hand-written ones and templates over ``scenes`` tables per
    locale; ``locales``: every locale by default) through a dialogue of ``flow``; the report by
    locale, construction and source, and (``show``) the first cases that took more answers than
    they should, with their dialogues."""
    from ..vocabulary import locales as every_locale

    locales = locales or every_locale()
    engine = Engine.from_yaml(flow)
    cases = [c for c in hand_cases() if c.locale in locales]
    for locale in locales:
        cases += generated_cases(locale, scenes, seed)
    rows: list[tuple[Case, bool, int]] = []
    slow: list[dict[str, Any]] = []
    for case in progress(cases, len(cases), "dialogues"):
        ok, n, transcript = play_case(engine, case)
        rows.append((case, ok, n))
        if (not ok or n > 2 + len(case.then)) and len(slow) < show:
            slow.append({"locale": case.locale, "source": case.source, "construction": case.construction,
                         "scene": case.scene_name, "text": case.text, "target": case.target, "answers": n,
                         "found": ok, "transcript": transcript})
    report: dict[str, Any] = {"flow": flow, "scenes": scenes, "seed": seed, "cases": len(rows), "by_locale": {}}
    for locale in locales:
        mine = [r for r in rows if r[0].locale == locale]
        report["by_locale"][locale] = {
            "all": _summary(mine),
            "hand": _summary([r for r in mine if r[0].source == "hand"]),
            "template": _summary([r for r in mine if r[0].source == "template"]),
            "constructions": {c: _summary([r for r in mine if r[0].construction == c]) for c in CONSTRUCTIONS},
        }
    report["slow"] = slow
    return report
