"""A flow as a Mermaid state diagram (``itr graph``)."""

from __future__ import annotations

import re

from .spec import FlowSpec

__all__ = ["mermaid"]


def _id(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]", "_", name)


def _label(text: str) -> str:
    """``text`` fit for a Mermaid label: no colon (it ends a label) or double quote, one space between words."""
    return " ".join(text.replace(":", " ").replace('"', "'").split())


def mermaid(flow: FlowSpec, *, exits: bool = False) -> str:
    """Mermaid ``stateDiagram-v2`` text; ``exits`` adds the nomatch/quit/max_questions edges."""
    lines = ["stateDiagram-v2", f"    %% flow {flow.name} ({flow.file})"]
    for state in flow.states.values():
        kind = f"final, {state.outcome}" if state.final else state.kind
        lines.append(f'    state "{state.name} ({_label(kind)})" as {_id(state.name)}')
    lines.append(f"    [*] --> {_id(flow.start)}")
    for state in flow.states.values():
        src = _id(state.name)
        for t in state.transitions:
            lines.append(f"    {src} --> {_id(t.target)} : {_label(t.guard.text)}")
        for o in state.options:
            lines.append(f"    {src} --> {_id(o.target)} : key {o.key}")
        if state.back:
            lines.append(f"    {src} --> {_id(state.back)} : key *")
        if exits and state.waits:
            for name, target in state.exits.items():
                lines.append(f"    {src} --> {_id(target)} : {name}")
        if state.final:
            lines.append(f"    {src} --> [*]")
    return "\n".join(lines) + "\n"
