"""``Engine.resume(..., previous=)``: a host reviving a dialogue it held takes the policy's choice
its older copy made where it still holds, and a resumed session makes its prompt when first read
(the same prompt as before), not inside ``resume`` only to have the next answer replace it."""

from __future__ import annotations

from typing import Any

import pytest

from itr_engine import Engine
from itr_engine.bench.serve import large_scene
from itr_engine.flow.load import packaged_flow
from itr_engine.policies.builtin import InformationGainPolicy


def test_resume_takes_the_older_copys_choice_only_where_it_holds(monkeypatch: pytest.MonkeyPatch) -> None:
    engine = Engine.from_yaml(packaged_flow("adaptive"))  # (the information-gain policy)
    scene = large_scene(4, 300)
    old = engine.start(scene)
    old.answer("help")
    snapshot = old.to_dict(scene=False)
    chosen: list[int] = []
    choose = InformationGainPolicy.choose

    def counting(self: InformationGainPolicy, candidates: Any, **kw: Any) -> Any:
        chosen.append(len(candidates))
        return choose(self, candidates, **kw)

    monkeypatch.setattr(InformationGainPolicy, "choose", counting)
    resumed = engine.resume(snapshot, scene=scene, previous=old)
    assert resumed.prompt.to_dict() == old.prompt.to_dict() and chosen == []
    resumed.answer("blah")
    assert chosen == []  # (before: resume chose the question again, for 10,000 objects tens of ms)
    lazy = engine.resume(snapshot, scene=scene)
    assert chosen == []  # nothing chosen until the prompt is read or an answer given
    assert lazy.prompt.to_dict() == old.prompt.to_dict() and chosen == [300]
    other = engine.resume({**snapshot, "prior": [[0, 5.0]]}, scene=scene, previous=old)
    assert other.prompt.text and len(chosen) == 2  # another prior: its own choice
    for session in (old, resumed, lazy, other):
        session.close()
