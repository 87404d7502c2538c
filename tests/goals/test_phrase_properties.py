"""Properties of the interpreter over every bundled and test domain: each capability's own
phrases, filled with random objects and values of the right types, ask for that capability;
random word salad never plans."""

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_pddl.goals import DialogueContext, GoalStatus, RulesReader
from lingua_pddl.goals.words import words_of
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import make_task
from lingua_pddl.world import world_objects

from ..conftest import ROOT
from ..strategies import phrase_instructions, word_salad

DOMAINS = {
    "humanoid": "humanoid", "household": "household", "warehouse": "warehouse",
    "drone": "drone",
    "workshop": Path(__file__).with_name("workshop.yaml"),
    "greenhouse": ROOT / "benchmarks" / "data" / "newdomains" / "greenhouse.yaml",
    "store": ROOT / "benchmarks" / "data" / "newdomains" / "store.yaml",
}
_BUNDLES: dict = {}


def bundle(name):
    if name not in _BUNDLES:
        _BUNDLES[name] = load_domain(DOMAINS[name])
    return _BUNDLES[name]


def phrases():
    for name in DOMAINS:
        b = bundle(name)
        for cap in b.domain.capabilities:
            for phrase in cap.phrases:
                yield pytest.param(name, cap.name, phrase, id=f"{name}:{phrase}")


def referent(b, cap, phrase):
    """An object "it" in a phrase can mean: one of a parameter no slot fills."""
    if not re.search(r"\b(it|them)\b", phrase):
        return None
    slotted = set(re.findall(r"\{(\w+)\}", phrase))
    objects = world_objects(b.domain, b.world)
    for p in cap.parameters:
        if not p.is_value and p.name not in slotted:
            pool = sorted(o for o, t in objects.items() if b.domain.is_subtype(t, p.type))
            if pool:
                return pool[0]
    return None


@pytest.mark.parametrize(("name", "capability", "phrase"), list(phrases()))
@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_a_capability_phrase_asks_for_that_capability(name, capability, phrase, data):
    b = bundle(name)
    cap = b.domain.capability(capability)
    text = data.draw(phrase_instructions(b.domain, b.world, cap, phrase))
    context = DialogueContext(world=b.world)
    it = referent(b, cap, phrase)
    if it:
        context.mention(it)
    spec = RulesReader(b.domain, b.world).read(text, context)
    assert spec.status is GoalStatus.PLANNED, (text, spec.reason)
    # It reads as that capability, and the goal is what the capability makes true or false...
    assert any(f"-> {capability}(" in line for line in spec.explanation), (text, spec.explanation)
    effects = {(a.predicate, True) for a in cap.add_effects} | {
        (a.predicate, False) for a in cap.delete_effects}
    for stage in spec.stages:
        for lit in stage:
            assert (lit.atom.predicate, lit.positive) in effects, (text, str(lit))
    # ... so a plan for it (validated by simulation) reaches those effects, or none exists.
    result = find_plan(make_task(b.domain, b.world, spec.stages), timeout=20)
    assert result.status in (PlanStatus.PLANNED, PlanStatus.UNSOLVABLE), (text, result.reason)


@pytest.mark.parametrize("name", list(DOMAINS))
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_word_salad_never_plans(name, data):
    b = bundle(name)
    object_words = sorted({w for o in b.world.objects for w in words_of(o.name)
                           if not w.isdigit()})
    text = data.draw(word_salad(object_words))
    spec = RulesReader(b.domain, b.world).read(text, DialogueContext(world=b.world))
    assert spec.status is not GoalStatus.PLANNED, (text, [[str(x) for x in s]
                                                         for s in spec.stages])
