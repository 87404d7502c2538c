# SPDX-License-Identifier: MIT
"""Prompts: jinja2 templates from the packaged prompts/ folder, rendered with StrictUndefined.

The domain is rendered compactly (one line per capability); the few-shot examples are the
domain's own phrases filled with objects of the right type, each with the reply the rules
interpreter gives for it, so a new domain brings its own examples.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from lingua_pddl.domain import Domain
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.registry import render_capabilities
from lingua_pddl.world import World, world_objects

MAX_EXAMPLES = 8


def prompts_dir() -> Path:
    """The folder of prompt templates: inside the installed package, or the checkout's."""
    packaged = Path(str(resources.files("lingua_pddl"))) / "prompts"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parents[3] / "prompts"


@lru_cache(maxsize=1)
def _environment() -> Any:
    import jinja2

    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(prompts_dir())),
                              undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                              autoescape=False)


def render(template: str, **values: Any) -> str:
    """Render one template of prompts/ (e.g. "system.j2")."""
    return str(_environment().get_template(template).render(**values))


def few_shot_examples(domain: Domain, world: World) -> list[tuple[str, str]]:
    """(instruction, reply JSON) pairs made from the first phrase of each capability."""
    from lingua_pddl.goals.rules import RulesReader
    from lingua_pddl.goals.samples import phrase_samples
    from lingua_pddl.goals.schema import spec_to_json
    from lingua_pddl.goals.spec import GoalStatus

    reader = RulesReader(domain, world)
    out: list[tuple[str, str]] = []
    seen: set[str] = set()
    for sample in phrase_samples(domain, world):
        if sample.capability in seen or sample.referent:
            continue  # a phrase saying "it" needs a context the example does not show
        seen.add(sample.capability)
        spec = reader.read(sample.text, DialogueContext(world=world))
        if spec.status is GoalStatus.PLANNED:
            out.append((sample.text, json.dumps(spec_to_json(spec), separators=(",", ":"))))
    return out[:MAX_EXAMPLES]


def system_prompt(domain: Domain, world: World, examples: bool = True) -> str:
    """The system prompt for a domain (already restricted by any tag filter) and world."""
    objects = world_objects(domain, world)
    by_type: dict[str, list[str]] = {}
    for name, type_name in sorted(objects.items()):
        by_type.setdefault(type_name, []).append(name)
    return render("system.j2", domain=domain, capabilities=render_capabilities(domain),
                  objects=sorted(by_type.items()), facts=[str(f) for f in world.facts],
                  examples=few_shot_examples(domain, world) if examples else [])


def repair_prompt(issues: tuple[str, ...] | list[str]) -> str:
    """The message that sends every problem of a reply back to the model."""
    return render("repair.j2", issues=list(issues))


def user_prompt(text: str, context: list[str] | None = None) -> str:
    """The message carrying the instruction, with the dialogue context lines when given."""
    return render("user.j2", text=text, context=context or [])


def context_lines(domain: Domain, context: DialogueContext | None) -> list[str]:
    """What earlier turns left behind, in words a model reads.

    The robot's place, what it holds, the objects mentioned last, what "there" and "back" mean.
    """
    if context is None:
        return []
    from lingua_pddl.goals.scene import vocabulary_of
    from lingua_pddl.goals.vocabulary import robot_location

    vocab = vocabulary_of(domain)
    types = world_objects(domain, context.world)
    lines = []
    here = robot_location(vocab, context.world.facts)
    if here:
        lines.append(f"the robot is at {here} (\"here\")")
    held = sorted(f.args[0] for f in context.world.facts
                  if f.predicate in vocab.holding and len(f.args) == 1)
    if held:
        lines.append(f"the robot holds {', '.join(held)}")
    if context.mentioned:
        recent = list(reversed(context.mentioned[-5:]))
        lines.append(f"mentioned last (newest first): {', '.join(recent)}; \"it\" is "
                     f"{recent[0]} unless the words say otherwise")
        at = domain.predicate(vocab.robot_at) if vocab.robot_at else None
        place_type = at.args[0] if at is not None and at.args else None
        places = [m for m in recent if place_type and m in types
                  and domain.is_subtype(types[m], place_type)]
        if places:
            lines.append(f"\"there\" is {places[0]}")
    if context.previous_location:
        lines.append(f"\"back\" is {context.previous_location}")
    return lines


def estimate_tokens(text: str) -> int:
    """A tokenizer-free estimate: about four characters per token for English text."""
    return max(1, round(len(text) / 4))
