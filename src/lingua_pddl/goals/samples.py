# SPDX-License-Identifier: MIT
"""Sample instructions made from a domain's phrases, with objects and values of the right types.

Few-shot examples for models, and what `lingua-plan check` reads back to find phrases the
interpreter cannot reach or that another capability shadows.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from lingua_pddl.domain import Capability, Domain, Param
from lingua_pddl.world import World, world_objects

_SLOT = re.compile(r"\{(\w+)\}")
_PRONOUN = re.compile(r"\b(it|them)\b", re.I)


@dataclass(frozen=True, slots=True)
class Sample:
    """A phrase of a capability filled in: the text, and the object "it" refers to (if any)."""

    capability: str
    phrase: str
    text: str
    referent: str | None = None


def spoken_name(name: str) -> str:
    """How a user says an object's name: "bench_2" -> "bench 2"."""
    return name.replace("_", " ").replace("-", " ")


def sample_value(param: Param) -> str:
    """A valid value of a value parameter, as words: its default, a choice, or a middle."""
    if param.default is not None:
        return str(param.default).lower() if param.type == "bool" else str(param.default)
    if param.choices:
        return str(param.choices[0])
    if param.type == "text":
        return "hello"
    if param.type == "bool":
        return "true"
    low = param.min if param.min is not None else 1
    high = param.max if param.max is not None else low + 10
    value = (low + high) / 2 if param.type == "float" else round((low + high) / 2)
    return str(int(value)) if float(value).is_integer() else str(value)


def fill_phrase(domain: Domain, cap: Capability, phrase: str,
                choose: Callable[[Param, Sequence[str]], str]) -> Sample | None:
    """Fill a phrase's slots: `choose(param, objects_of_its_type)` names an object.

    Returns None when a slot names no parameter or no object has its type.
    """
    del domain
    text = phrase
    for name in _SLOT.findall(phrase):
        param = cap.param(name)
        if param is None:
            return None
        if param.is_value:
            value = sample_value(param)
        else:
            value = choose(param, ())
            if not value:
                return None
        text = text.replace("{" + name + "}", value, 1)
    return Sample(capability=cap.name, phrase=phrase, text=text)


def phrase_samples(domain: Domain, world: World) -> list[Sample]:
    """One sample per phrase of every capability, with the first object of each type.

    A phrase that says "it" gets, as its referent, an object of the type of a parameter that
    no slot fills.
    """
    from lingua_pddl.grounding import objects_by_type

    pools = objects_by_type(domain, world_objects(domain, world))  # sorted, once
    out: list[Sample] = []
    for cap in domain.capabilities:
        for phrase in cap.phrases:
            def choose(param: Param, _: Sequence[str]) -> str:
                pool = pools.get(param.type, [])
                return spoken_name(pool[0]) if pool else ""

            sample = fill_phrase(domain, cap, phrase, choose)
            if sample is None:
                continue
            referent = None
            if _PRONOUN.search(phrase):
                slotted = set(_SLOT.findall(phrase))
                for p in cap.parameters:
                    if p.is_value or p.name in slotted:
                        continue
                    pool = pools.get(p.type, [])
                    if pool:
                        referent = pool[0]
                        break
            out.append(Sample(capability=cap.name, phrase=phrase, text=sample.text,
                              referent=referent))
    return out
