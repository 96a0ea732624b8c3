"""Helpers for tests and benchmarks: deterministic random scenes (no image needed): the
thesis' blocks (:func:`random_scene`) and kitchen tables (:func:`kitchen_scene`); one simulated
dialogue (:func:`play_one`) and ``adaptive.yaml`` without its numbered choice
(:func:`adaptive_without_choice`), the repertoire of the exact optimum; a plug-in distribution
written into a folder for one test (:func:`plugin_distribution`)."""

from __future__ import annotations

import random
from collections.abc import Mapping
from dataclasses import replace
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, cast

from .engine import Engine
from .flow.compile import CompiledFlow
from .flow.load import load_flow, packaged_flow
from .inquiry.best import BestOptions
from .scene import Scene, SceneObject
from .simulate import play
from .vocabulary import vocabulary
from .yaml12 import load_yaml12

__all__ = ["adaptive_without_choice", "kitchen_categories", "kitchen_scene", "kitchen_values", "play_one",
           "plugin_distribution", "random_scene"]


def plugin_distribution(folder: Path, module: str, source: str, entry_points: Mapping[str, Mapping[str, str]]) -> Path:
    """Write into ``folder`` the module ``module`` (``source``) and the metadata of a
    distribution declaring ``entry_points`` (group -> plug-in name -> ``"module:attr"``), as pip
    would install it. With ``folder`` on ``sys.path`` (``PYTHONPATH`` for another process), a
    new :class:`~itr_engine.plugins.Registry` finds its plug-ins. Returns ``folder``."""
    (folder / f"{module}.py").write_text(source, "utf-8")
    info = folder / f"{module}-0.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {module.replace('_', '-')}\nVersion: 0.0\n")
    (info / "entry_points.txt").write_text("".join(
        f"[{group}]\n" + "".join(f"{name} = {value}\n" for name, value in names.items())
        for group, names in entry_points.items()))
    return folder


def random_scene(seed: int, n: int, width: int = 640, height: int = 480) -> Scene:
    """A deterministic scene of ``n`` blocks on a grid (no overlaps), for dialogue benchmarks."""
    rng = random.Random(seed)
    vocab = vocabulary()
    cols, rows = 6, 4
    cells = rng.sample(range(cols * rows), n)
    cw, ch = width // cols, height // rows
    objects = []
    for i, cell in enumerate(cells):
        x, y = (cell % cols) * cw, (cell // cols) * ch
        w, h = rng.randint(cw // 3, cw - 8), rng.randint(ch // 3, ch - 8)
        objects.append(SceneObject(id=i, shape=rng.choice(list(vocab.shapes)[:3]),
                                   color=rng.choice(list(vocab.colors)[:6]),
                                   bbox=(x + rng.randint(0, cw - w), y + rng.randint(0, ch - h), w, h)))
    return Scene(width=width, height=height, objects=objects)


@lru_cache(maxsize=1)
def kitchen_categories() -> dict[str, Any]:
    """The kitchen objects of ``data/kitchen.yaml``: category -> weight, colours, materials, size."""
    text = resources.files("itr_engine").joinpath("data/kitchen.yaml").read_text("utf-8")
    data: dict[str, Any] = cast(dict[str, Any], load_yaml12(text))["categories"]
    return data


def kitchen_values() -> list[tuple[str, str]]:
    """Every (attribute, value) a kitchen scene may hold: each colour and each category of
    ``data/kitchen.yaml``, in the file's order (what :func:`kitchen_scene`'s ``force`` takes)."""
    kinds = kitchen_categories()
    colors = dict.fromkeys(c for kind in kinds.values() for c in kind["colors"])
    return [("color", c) for c in colors] + [("category", k) for k in kinds]


def kitchen_scene(seed: int, n: int, width: int = 640, height: int = 480, *,
                  force: tuple[str, str] | None = None) -> Scene:
    """A deterministic kitchen table of ``n`` objects (at most 20) seen from above: categories as
    often as in the thesis' Appendix B, each with a colour and a material it comes in, sized
    as it would be (``data/kitchen.yaml``), on a 5 x 4 grid so none overlap. The objects carry
    ``category``, ``color`` and ``material``, not ``shape``: what a detector and a colour
    measurement give. ``force`` (``("color", "orange")``, ``("category", "lid")``) makes the
    first object hold that value (a category that comes in that colour, for a colour)."""
    rng = random.Random(seed)
    kinds = kitchen_categories()
    names = list(kinds)
    weights = [kinds[k]["weight"] for k in names]
    cols, rows = 5, 4
    cw, ch = width // cols, height // rows
    objects = []
    for i, cell in enumerate(rng.sample(range(cols * rows), n)):
        name = rng.choices(names, weights)[0]
        if i == 0 and force is not None:
            name = _forced(force, rng)
        kind = kinds[name]
        (w0, w1), (h0, h1) = kind["size"]
        w = rng.randint(w0, w1)
        h = rng.randint(h0, h1) if kind.get("long") else round(w * rng.uniform(0.92, 1.08))  # round things
        if kind.get("long") and rng.random() < 0.5:
            w, h = h, w
        w, h = w * width // 640, h * height // 480
        w, h = min(w, cw - 4), min(h, ch - 4)
        colors = kind["colors"]
        color = rng.choices(colors, [2.0] + [1.0] * (len(colors) - 1))[0]
        if i == 0 and force is not None and force[0] == "color":
            color = force[1]
        x, y = (cell % cols) * cw, (cell // cols) * ch
        objects.append(SceneObject(id=i, bbox=(x + rng.randint(0, cw - w), y + rng.randint(0, ch - h), w, h),
                                   attributes={"category": name, "color": color,
                                               "material": rng.choice(kind["material"])}))
    return Scene(width=width, height=height, objects=objects)


def _forced(force: tuple[str, str], rng: random.Random) -> str:
    """The category of an object that must hold ``force``'s value."""
    kinds = kitchen_categories()
    attribute, value = force
    if attribute == "category" and value in kinds:
        return value
    if attribute == "color":
        names = [k for k, kind in kinds.items() if value in kind["colors"]]
        if names:
            return rng.choices(names, [kinds[k]["weight"] for k in names])[0]
    raise ValueError(f"no kitchen object holds {attribute} {value!r} (data/kitchen.yaml)")


def adaptive_without_choice() -> Engine:
    """adaptive.yaml with its numbered choice switched off (no ``choose_when``), so it asks only
    shape, colour and location questions, the repertoire of the optimum. Built from the loaded
    flow, not by editing its text."""
    spec = load_flow(packaged_flow("adaptive"))
    states = {name: replace(state, kind_options=replace(state.own(BestOptions), choose_when=None))
              if state.own(BestOptions).choose_when is not None else state
              for name, state in spec.states.items()}
    if states == spec.states:
        raise ValueError("adaptive.yaml no longer has a choose_when to switch off")
    return Engine(CompiledFlow(replace(spec, name="adaptive_no_choice", states=states)))


def play_one(engine: Engine, scene: Scene, target: int, rng: random.Random, noise: float = 0.0, *,
             describes: bool = False) -> tuple[bool, int, int]:
    """(found, questions, the person's answers) of one dialogue with a simulated person looking for
    ``target`` (:func:`itr_engine.simulate.play`)."""
    session = engine.start(scene)
    result = play(session, scene.by_id(target), rng=rng, noise=noise, describes=describes)
    found = result.outcome == "identified" and result.object is not None and result.object.id == target
    return found, result.questions, sum(1 for t in session.transcript if t["role"] == "person")
