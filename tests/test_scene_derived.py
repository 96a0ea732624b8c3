"""What is derived from a scene once (``Scene.derived``) or made linear for 10,000 objects says
the same as the plain ways it replaced: the median cut (one cut made, not every cut), the
inventory of some of the objects (linear in them), the size words (a set, not a list), the
scene's ids, values and positions."""

from __future__ import annotations

import random
from collections import Counter

from itr_engine.descriptions import _adjective, _kind_key, _noun, _say, _words, inventory, word
from itr_engine.policies.base import cuts, median_cut
from itr_engine.scene import Scene, SceneObject
from itr_engine.sizes import size_words

SHAPES, COLORS, KINDS = ("square", "circle", "triangle"), ("red", "blue", "green"), ("mug", "plate", "unknown")


def _scene(rng: random.Random, n: int) -> Scene:
    objects = [SceneObject(id=rng.randint(0, 50) * 100 + i, shape=rng.choice(SHAPES), color=rng.choice(COLORS),
                           attributes={"category": k} if (k := rng.choice(KINDS)) != "unknown" else {},
                           bbox=(rng.randint(0, 6), rng.randint(0, 6), rng.randint(1, 5), rng.randint(1, 5)))
               for i in range(n)]
    return Scene(width=20, height=20, objects=objects)


def _every_cut_median(candidates: list[SceneObject], axis: str) -> object:
    options = cuts(candidates, axis)
    n = len(candidates)
    return min(options, key=lambda q: (abs(2 * len(q.members) - n), q.threshold)) if options else None


def _plain_inventory(scene: Scene, ids: list[int], locale: str) -> str:
    wanted = set(ids)
    objects = [o for o in scene.objects if o.id in wanted]
    if not objects:
        return word("nothing", locale)
    first: dict[tuple[str, str], SceneObject] = {}
    for o in objects:
        first.setdefault(_kind_key(o, with_color=True), o)
    out = []
    for group, n in Counter(_kind_key(o, with_color=True) for o in objects).most_common():
        noun, gender = _noun(first[group], locale, n)
        out.append(_words(_say(locale)["counted"], n=str(n), noun=noun,
                          adjective=_adjective(first[group], locale, gender, n)))
    return ", ".join(out)


def test_the_median_cut_is_the_one_of_every_cut_nearest_the_median() -> None:
    rng = random.Random(7)
    for _ in range(400):
        scene = _scene(rng, rng.randint(1, 14))
        for axis in ("x", "y"):
            assert median_cut(scene.objects, axis) == _every_cut_median(scene.objects, axis)


def test_the_inventory_of_some_objects_reads_as_it_did() -> None:
    rng = random.Random(11)
    for _ in range(300):
        scene = _scene(rng, rng.randint(0, 12))
        ids = [o.id for o in scene.objects if rng.random() < 0.6] + [999_999]  # (an id not in the scene: left out)
        rng.shuffle(ids)
        for locale in ("en", "es"):
            assert inventory(scene, ids, locale) == _plain_inventory(scene, ids, locale)
            assert inventory(scene, locale=locale) == _plain_inventory(scene, scene.ids, locale)


def test_size_words_within_a_category_and_alone() -> None:
    objects = [("mug", 1.0), ("mug", 10.0), ("plate", 5.0), ("fork", 100.0), ("mug", 3.0)]
    assert size_words(objects) == ["small", "large", "medium", "large", "medium"]


def test_what_a_scene_keeps_is_what_its_objects_say() -> None:
    scene = _scene(random.Random(3), 40)
    ids = scene.ids
    ids.append(-5)  # the caller's own list
    assert scene.ids == [o.id for o in scene.objects] and scene.id_set == frozenset(scene.ids)
    assert all(scene.objects[scene.position(o.id) or 0] is o for o in scene.objects) and scene.position(-5) is None
    assert scene.values_of("color") == {o.color for o in scene.objects}
    assert scene.values_of("category") == {o.category for o in scene.objects}
    assert scene.derived("n", lambda: len(scene.objects)) == 40 and scene.derived("n", lambda: 0) == 40
