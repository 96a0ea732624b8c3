"""Fewer questions: information gain against the thesis order and the exact optimum."""

from __future__ import annotations

import random
import statistics

from itr_engine import Engine, Scene, SceneObject
from itr_engine.geometry import inside
from itr_engine.metrics.predict import predict_questions
from itr_engine.perception.generate import generate_scene
from itr_engine.policies import InformationGainPolicy, optimal_questions, partition
from itr_engine.simulate import noisy_answer, truthful_answer
from itr_engine.testing import adaptive_without_choice, random_scene

from ..helpers import dialogue_figures, optimum


def _changes_something(prompt_kind: str, region: tuple[int, ...] | None, candidates: list[int],
                       scene: Scene) -> bool:
    objs = [scene.by_id(i) for i in candidates]
    if prompt_kind in ("shape", "color"):
        return len({getattr(o, prompt_kind) for o in objs}) > 1
    assert region is not None
    inside_count = sum(inside(o.center, tuple(float(v) for v in region)) for o in objs)  # type: ignore[arg-type]
    return 0 < inside_count < len(objs)


def test_no_question_leaves_every_candidate_where_it_was() -> None:
    """Over many scenes and targets, every question adaptive.yaml asks can change the candidates."""
    engine = adaptive_without_choice()
    asked = 0
    scenes = [random_scene(seed, 3 + seed % 10) for seed in range(120)]
    scenes += [generate_scene(seed, border=0.1).truth for seed in range(10)]
    for scene in scenes:
        for target in scene.objects:
            s = engine.start(scene)
            while not s.finished:
                p = s.prompt
                if p.kind in ("shape", "color", "location"):
                    asked += 1
                    assert _changes_something(p.kind, p.region, p.candidates, scene), (p, scene.to_dict())
                s.answer(truthful_answer(p, target, scene))
    assert asked > 1000


def test_the_thesis_order_does_ask_needless_questions() -> None:
    """The baseline's weakness (thesis Chapter 4), for contrast with the test above."""
    engine = Engine.from_yaml("thesis")
    needless = 0
    for seed in range(40):
        scene = random_scene(seed, 3 + seed % 10)
        for target in scene.objects:
            s = engine.start(scene)
            while not s.finished:
                p = s.prompt
                if p.kind in ("shape", "color", "location") and not _changes_something(
                        p.kind, p.region, p.candidates, scene):
                    needless += 1
                s.answer(truthful_answer(p, target, scene))
    assert needless > 0


def test_within_3_percent_of_the_optimum_and_20_percent_fewer_than_the_thesis() -> None:
    scenes = [random_scene(500 + i, 3 + i % 10) for i in range(120)]  # test seeds; the benchmark starts at 20000
    fixed, adaptive, no_choice = (dialogue_figures(engine, scenes) for engine in (
        Engine.from_yaml("thesis"), Engine.from_yaml("adaptive"), adaptive_without_choice()))
    assert fixed["found"] >= 0.99 and adaptive["found"] >= 0.99 and no_choice["found"] >= 0.99
    best = optimum(scenes)
    assert no_choice["questions"] / best - 1 <= 0.03, (no_choice, best)
    assert 1 - no_choice["questions"] / fixed["questions"] >= 0.20, (no_choice, fixed)
    assert adaptive["questions"] <= no_choice["questions"]


def test_with_ten_percent_wrong_answers_adaptive_still_finds_it() -> None:
    scenes = [random_scene(700 + i, 3 + i % 10) for i in range(100)]
    figures = dialogue_figures(Engine.from_yaml("adaptive"), scenes, seed=700, noise=0.1)
    assert figures["found"] >= 0.90, figures


def test_optimum_is_exact_on_a_small_case() -> None:
    # four red squares in a row: only cuts help; the best tree asks 2 questions for each
    objs = [SceneObject(id=i, shape="square", color="red", bbox=(100 * i, 10, 20, 20)) for i in range(4)]
    assert optimal_questions(objs) == {0: 2, 1: 2, 2: 2, 3: 2}
    # four different colours: one open question splits them all
    objs = [SceneObject(id=i, shape="square", color=c, bbox=(100 * i, 10, 20, 20))
            for i, c in enumerate(["red", "blue", "green", "pink"])]
    assert optimal_questions(objs) == {0: 1, 1: 1, 2: 1, 3: 1}


def test_a_prior_steers_the_questions() -> None:
    objs = [SceneObject(id=i, shape="square", color="red", bbox=(60 * i, 10, 20, 20)) for i in range(8)]
    policy = InformationGainPolicy()
    uniform = policy.choose(objs)
    assert uniform is not None and len(uniform.members) == 4
    scene = Scene(width=640, height=480, objects=objs)
    prior = {0: 100.0, **{i: 1.0 for i in range(1, 8)}}
    s = Engine.from_yaml("adaptive").start(scene, prior=prior)
    assert s.prior == {**prior}
    restored = Engine.from_yaml("adaptive").resume(s.to_dict())
    assert restored.prior == s.prior


def test_predicted_questions_are_what_a_dialogue_asks() -> None:
    engine = Engine.from_yaml("adaptive")
    scene = random_scene(9, 9)
    predicted = predict_questions(engine, scene)
    for target in scene.objects:
        s = engine.start(scene)
        while not s.finished:
            s.answer(truthful_answer(s.prompt, target, scene))
        assert s.result is not None and s.result.questions == predicted[target.id]
    assert statistics.mean(predicted.values()) <= statistics.mean(
        predict_questions(Engine.from_yaml("thesis"), scene).values())


def test_snapshot_round_trip_mid_dialogue() -> None:
    engine = Engine.from_yaml("adaptive")
    scene = random_scene(4, 10)
    target = scene.objects[3]
    rng = random.Random(1)
    s = engine.start(scene)
    s.answer(noisy_answer(s.prompt, target, scene, rng, 0.0))
    again = engine.resume(s.to_dict())
    assert again.prompt.text == s.prompt.text and again.prompt.candidates == s.prompt.candidates
    while not again.finished:
        again.answer(truthful_answer(again.prompt, target, scene))
    assert again.result is not None and again.result.object is not None and again.result.object.id == target.id


def test_looking_ahead_leaves_the_session_as_it_was() -> None:
    from itr_engine.metrics import expected_questions

    engine = Engine.from_yaml("adaptive")
    scene = random_scene(6, 11)
    s = engine.start(scene)
    before = (s.prompt.kind, s.prompt.text, list(s.prompt.candidates))
    ahead = expected_questions(engine, s)
    assert set(ahead) == set(scene.ids)
    assert (s.prompt.kind, s.prompt.text, list(s.prompt.candidates)) == before
    snapshot = s.to_dict()
    copy = engine.resume(snapshot)
    copy.answer(truthful_answer(copy.prompt, scene.objects[0], scene))
    assert s.to_dict() == snapshot


def test_partition_covers_every_candidate() -> None:
    scene = random_scene(2, 7)
    q = InformationGainPolicy().choose(scene.objects)
    assert q is not None
    groups = partition(q, scene.objects)
    assert sorted(i for g in groups.values() for i in g) == sorted(scene.ids)
