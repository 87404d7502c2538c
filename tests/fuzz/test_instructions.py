"""Instructions through the rules interpreter and the pipeline: a documented status, never a crash.

`lingua-plan plan TEXT --domain D` runs plan_from_text with the rules backend; `chat` does the
same turn after turn through a Session, which carries the world and the mentions over.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.goals.rules import RulesReader
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.loading import bundled_domains, load_domain
from lingua_pddl.pipeline import InstructionResult, plan_from_text
from lingua_pddl.session import Session
from lingua_pddl.settings import PlanSettings

from ..strategies import SALAD_WORDS, phrase_instructions
from .contract import FUZZ, answer
from .strategies import GLUE_WORDS

BUNDLES = {name: load_domain(name) for name in bundled_domains()}
# What `plan TEXT` may answer (DESIGN.md: 0 planned; 10 ambiguous, not understood, unsolvable,
# stop). "error" (an invalid plan) and "timeout" are not answers to an instruction.
STATUSES = {"planned", "ambiguous", "not_understood", "unsolvable", "stop"}


def domain_words(bundle) -> list[str]:
    """Words of a domain's objects, aliases, attributes, capabilities and phrases."""
    words: set[str] = set()
    for obj in bundle.world.objects:
        words |= {obj.name, *obj.name.split("_"), *obj.aliases, *obj.attributes.values()}
    for cap in bundle.domain.capabilities:
        words |= set(cap.name.split("_"))
        for phrase in cap.phrases:
            words |= set(re.sub(r"\{\w+\}", " ", phrase).split())
    return sorted(w for w in words if w)


WORDS = {name: domain_words(b) for name, b in BUNDLES.items()}


@st.composite
def instructions(draw, name):
    """Word salad over the domain's own words, glue words and words no domain knows."""
    pool = WORDS[name] + GLUE_WORDS + SALAD_WORDS
    return " ".join(draw(st.lists(st.sampled_from(pool), min_size=1, max_size=12)))


def _phrases(bundle):
    """(capability, phrase) pairs whose every object slot has an object to fill it."""
    objects = {o.name: o.type for o in bundle.world.objects}
    out = []
    for cap in bundle.domain.capabilities:
        for phrase in cap.phrases:
            slots = [cap.param(n) for n in re.findall(r"\{(\w+)\}", phrase)]
            if all(p is not None and (p.is_value or any(
                    bundle.domain.is_subtype(t, p.type) for t in objects.values()))
                   for p in slots):
                out.append((cap, phrase))
    return out


PHRASES = {name: _phrases(b) for name, b in BUNDLES.items()}


@st.composite
def requests(draw, name):
    """Clauses from the domain's own phrases (slots filled), joined, with odd words put in."""
    bundle = BUNDLES[name]
    clauses = []
    for _ in range(draw(st.integers(1, 3))):
        if PHRASES[name] and draw(st.integers(0, 3)):
            cap, phrase = draw(st.sampled_from(PHRASES[name]))
            clauses.append(draw(phrase_instructions(bundle.domain, bundle.world, cap, phrase)))
        else:
            clauses.append(draw(instructions(name)))
    words = draw(st.sampled_from([" and ", " then ", ", ", " and then ", ". ", " or "])).join(
        clauses).split(" ")
    for _ in range(draw(st.integers(0, 2))):
        words.insert(draw(st.integers(0, len(words))), draw(st.sampled_from(GLUE_WORDS)))
    return " ".join(words)


domain_and_text = st.sampled_from(sorted(BUNDLES)).flatmap(
    lambda name: st.tuples(st.just(name), st.one_of(
        requests(name), requests(name), instructions(name), st.text(max_size=60))))


def interpret(name, text, context=None):
    bundle = BUNDLES[name]
    spec = answer(lambda: RulesReader(bundle.domain, bundle.world).read(text, context))
    assert isinstance(spec, (GoalSpec, CapabilityError))
    if isinstance(spec, GoalSpec):
        assert spec.status in GoalStatus
        # planned: stages to reach, or only what not to do ("don't stop": no step waits)
        constrained = bool(spec.constraints.avoid or spec.constraints.never)
        assert (spec.status is GoalStatus.PLANNED) == bool(spec.stages or constrained), spec
    return spec


def plan(name, text, context=None, world=None):
    bundle = BUNDLES[name]
    outcome = answer(lambda: plan_from_text(text, bundle.domain, world or bundle.world,
                                            context=context, timeout=10.0))
    assert isinstance(outcome, (InstructionResult, CapabilityError))
    if isinstance(outcome, InstructionResult):
        assert outcome.status in STATUSES, (outcome.status, outcome.plan and outcome.plan.reason)
    return outcome


@settings(FUZZ, max_examples=400)
@given(domain_and_text)
def test_rules_interpreter(case):
    interpret(*case)


@settings(FUZZ, max_examples=150)
@given(domain_and_text)
def test_plan_from_text(case):
    plan(*case)


@settings(FUZZ, max_examples=60)
@given(st.sampled_from(sorted(BUNDLES)).flatmap(
    lambda name: st.tuples(st.just(name), st.lists(requests(name), min_size=2,
                                                   max_size=4))))
def test_dialogue(case):
    """`chat`: each turn sees the world and the mentions the turns before it left."""
    name, turns = case
    bundle = BUNDLES[name]
    session = Session(bundle.domain, bundle.world, PlanSettings(timeout=10.0))
    for text in turns:
        outcome = answer(lambda: session.instruct(text))  # noqa: B023
        assert isinstance(outcome, (InstructionResult, CapabilityError))
        if isinstance(outcome, InstructionResult):
            assert outcome.status in STATUSES, outcome.status


@pytest.mark.parametrize("text", [
    "", " ", ".", ",,,", "and", "and then and", "it", "stop", "don't stop", "wait ² seconds",
    "wait 1e400 seconds", "wait -1 seconds", "wait nan seconds", "wait ① minutes",
    "say ''", 'say "', "say", "go to the", "go to the the the", "pick up both",
    "pick up all of them", "bring me the red cup twice", "go back", "put it there", "\x00",
    "\u200b go", "GO TO THE KITCHEN",
    "go to the kitchen " * 40, "if the cup is on the table pick it up", "unless",
])
def test_odd_instructions(text):
    for name in ("household", "humanoid"):
        interpret(name, text)
