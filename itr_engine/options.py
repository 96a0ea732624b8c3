"""What a host gives when it starts a session (a locale, a prior), checked; and prompt filling."""

from __future__ import annotations

import string

from .errors import SessionError
from .flow.spec import FlowSpec
from .scene import Scene
from .vocabulary import LOCALE_PATH, check_locale_words, locales

__all__ = ["MAX_WEIGHT", "check_locale", "check_prior", "render"]

#: A prior weight at most (weights are relative; a larger one says nothing more).
MAX_WEIGHT = 1e12


def render(template: str, values: dict[str, str]) -> str:
    """Fill ``{name}`` placeholders (validated when the flow loaded); no attribute access, no eval."""
    out = []
    for literal, name, _, _ in string.Formatter().parse(template):
        out.append(literal)
        if name is not None:
            out.append(values.get(name, ""))
    return "".join(out)


def check_prior(prior: dict[int, float] | None, scene: Scene) -> dict[int, float] | None:
    """A host's prior over the scene's objects: non-negative weights by object id."""
    if prior is None:
        return None
    if not isinstance(prior, dict):
        raise SessionError(f"a prior is a mapping of object id to weight, got {type(prior).__name__}")
    out = {}
    for key, weight in prior.items():
        try:
            scene.by_id(int(key))  # JSON gives ids as strings
        except (TypeError, ValueError) as exc:
            raise SessionError(f"prior keys are object ids, got {key!r}") from exc
        if not isinstance(weight, (int, float)) or isinstance(weight, bool) or not 0 <= weight <= MAX_WEIGHT:
            shown = f"an integer of {weight.bit_length()} bits" if isinstance(weight, int) and weight > 10**18 \
                else repr(weight)[:40]
            raise SessionError(f"prior weight of object {key} must be a number from 0 to {MAX_WEIGHT:g}, got {shown}")
        out[int(key)] = float(weight)
    return out


def check_locale(locale: str | None, spec: FlowSpec) -> str:
    """The session's locale: one the flow has prompts in and the engine has words for (its
    locale file read and checked now, not mid-dialogue); never a silent fallback to English."""
    if locale is None:
        locale = spec.locale
    elif not isinstance(locale, str) or locale not in spec.locales:
        raise SessionError(f"flow {spec.name!r} has no locale {locale!r} (it has: {', '.join(spec.locales)})")
    if locale not in locales():
        raise SessionError(f"flow {spec.name!r} has prompts in {locale!r} but the engine has no words for it "
                           f"(locales with words: {', '.join(locales())}; a host adds one with a {locale}.yaml "
                           f"in a folder named in {LOCALE_PATH})")
    check_locale_words(locale)
    return locale
