"""How hard the task is, in words: the sentence a flow with ``announce: workload`` begins with, and
the answer to "how hard is it?" at any question.

The level is the median of the workload levels (Table 10, or a calibrated categories file's) of the
candidates, their workload computed among the candidates over the attributes the flow asks about;
the questions are the median of those each candidate would still take, found by playing the
dialogue on a copy of the session with truthful answers (as the TUI's "asks")."""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..options import render
from ..phrases import phrase, phrases
from ..scene import Scene
from ..session import Session
from ..simulate import play
from .asked import flow_attributes
from .calibration import half_up
from .categories import Categories
from .workload import workload_report

if TYPE_CHECKING:
    from ..session import Host, Session

__all__ = ["Outlook", "expected_for", "outlook", "workload_words"]


def expected_for(host: Host, session: Session) -> dict[int, int]:
    """For each candidate still possible, the questions still to come if it is the one meant (played
    on copies of the session; the caller holds ``host.lock``)."""
    if session.finished:
        return {}
    snapshot = session.to_dict()
    out = {}
    for cid in session.candidates:
        copy = Session.from_dict(host, snapshot)
        asked_before = copy.questions
        try:
            out[cid] = play(copy, copy.scene.by_id(cid)).questions - asked_before
        finally:
            copy.close()
    return out


@dataclass(frozen=True)
class Outlook:
    """How hard it is now: the candidates, their median workload level, the median questions to come."""

    count: int
    level: int
    questions: int


def outlook(host: Host, session: Session, categories: Categories) -> Outlook:
    ids = list(session.candidates)
    scene = session.scene
    among = Scene(scene.width, scene.height, [scene.by_id(i) for i in ids])
    report = workload_report(among, flow_attributes(host.flow.spec, among), categories=categories) if ids else None
    levels = sorted(o.category.level for o in report.objects) if report is not None else []
    expected = expected_for(host, session)
    questions = half_up(statistics.median(expected.values())) if expected else 0
    return Outlook(len(ids), statistics.median_low(levels) if levels else 1, questions)


def workload_words(host: Host, session: Session, categories: Categories, *, first: bool = False) -> str:
    """The sentence in the session's locale: "The table is moderately cluttered; most things here take
    about 2 questions." (``first``), or how it stands for the candidates now."""
    locale = session.locale
    o = outlook(host, session, categories)
    if o.count <= 1:
        return phrase(locale, "workload_one")
    noun = phrases(locale, "question")[0 if o.questions == 1 else 1]
    clutter = phrases(locale, "clutter_levels")[o.level - 1]
    template = phrase(locale, "workload_first" if first else "workload_now")
    return render(template, {"clutter": clutter, "n": str(o.questions), "questions": noun, "count": str(o.count)})
