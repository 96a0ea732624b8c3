"""One contract, every registered policy."""

from __future__ import annotations

import pytest

from itr_engine import Engine, FlowError, PluginError, Scene, SceneObject
from itr_engine.plugins import POLICIES, load_plugins
from itr_engine.policies import Inquiry, Policy, partition
from itr_engine.testing import random_scene

NAMES = load_plugins(POLICIES).names


def test_builtins_are_registered() -> None:
    plugins = load_plugins(POLICIES)
    assert {"fixed", "information_gain"} <= set(plugins.names) and not plugins.errors


@pytest.fixture(params=NAMES)
def policy(request: pytest.FixtureRequest) -> Policy:
    p = load_plugins(POLICIES).get(request.param)()
    assert isinstance(p, Policy) and p.name == request.param
    return p


def test_nothing_to_ask_about_one_or_no_candidate(policy: Policy) -> None:
    scene = random_scene(1, 5)
    assert policy.choose([]) is None
    assert policy.choose(scene.objects[:1]) is None


def test_asks_from_the_repertoire_and_is_deterministic(policy: Policy) -> None:
    for seed in range(30):
        scene = random_scene(seed, 3 + seed % 10)
        q = policy.choose(scene.objects)
        assert isinstance(q, Inquiry) and q.kind in ("shape", "color", "location")
        assert q == policy.choose(scene.objects)
        if q.kind == "location":
            assert q.axis in ("x", "y") and q.side in ("left", "top")
            assert 0 < len(q.members) < len(scene.objects)
            assert set(q.members) <= set(scene.ids)
        assert sum(len(g) for g in partition(q, scene.objects).values()) == len(scene.objects)


def test_respects_the_flows_order_and_what_was_asked(policy: Policy) -> None:
    scene = random_scene(3, 8)
    q = policy.choose(scene.objects, order=("location",))
    assert q is not None and q.kind == "location"
    q = policy.choose(scene.objects, asked=("shape", "color"))
    assert q is None or q.kind == "location"


def test_takes_a_prior(policy: Policy) -> None:
    scene = random_scene(5, 8)
    prior = {o.id: (10.0 if o.id == 0 else 0.1) for o in scene.objects}
    assert isinstance(policy.choose(scene.objects, prior=prior), Inquiry)


def test_a_flow_naming_an_unknown_policy_is_refused(thesis_text: str) -> None:
    pattern = r"<flow>:\d+:\d+: unknown policy 'clever' \(known: .*fixed, information_gain"
    with pytest.raises(FlowError, match=pattern):
        Engine.from_text(thesis_text.replace("policy: fixed", "policy: clever"))


def test_a_raising_policy_is_reported_by_name(monkeypatch: pytest.MonkeyPatch) -> None:
    from itr_engine.policies import builtin

    def boom(self: object, *a: object, **k: object) -> None:
        raise RuntimeError("bad policy")

    monkeypatch.setattr(builtin.InformationGainPolicy, "choose", boom)
    scene = Scene(width=100, height=100, objects=[
        SceneObject(id=i, shape="square", color=c, bbox=(10 * i, 0, 5, 5)) for i, c in enumerate(
            ["red", "blue", "green", "white", "black", "pink"])])
    with pytest.raises(PluginError, match=r"plug-in 'information_gain'.*RuntimeError: bad policy"):
        Engine.from_yaml("adaptive").start(scene)
