"""Model replies: parse_goal_json, the repair loop and the scripted backend's replies file.

A reply is a GoalSpec or an InterpretationError (HallucinationError included); the repair loop
always ends in a GoalSpec; a replies file loads or is a one-line CapabilityError; and a planned
reply goes on to a task (or a one-line CapabilityError), as plan_from_text does.
"""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.errors import BackendUnavailableError, CapabilityError, InterpretationError
from lingua_pddl.goals.backend import interpret_with_model
from lingua_pddl.goals.rules import RulesReader
from lingua_pddl.goals.schema import parse_goal_json, spec_to_json
from lingua_pddl.goals.scripted import ScriptedGoalBackend
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import InstructionResult, plan_from_text
from lingua_pddl.task import PlanningTask, make_task

from .contract import FUZZ, answer, scratch, write
from .strategies import dump_json, file_bytes, mutated, scalars, values

SAMPLES = {"household": ["bring me the red cup", "pick up the cup",
                         "wait 10 seconds and say hello"],
           "humanoid": ["wave with your left hand", "go to the table and pick up the bottle"]}
BUNDLES = {name: load_domain(name) for name in SAMPLES}
# Replies a model could give: what the rules read for the samples, as reply JSON.
REPLIES = [(name, spec_to_json(RulesReader(b.domain, b.world).read(text)))
           for name, b in BUNDLES.items() for text in SAMPLES[name]]


@st.composite
def reply_texts(draw, name):
    bundle = BUNDLES[name]
    predicates = [p.name for p in bundle.domain.predicates]
    objects = [o.name for o in bundle.world.objects]
    fact = st.fixed_dictionaries(
        {"predicate": st.sampled_from(predicates) | scalars},
        optional={"args": st.lists(st.sampled_from(objects) | scalars, max_size=3) | values,
                  "negated": scalars})
    data = draw(st.one_of(
        st.sampled_from([r for n, r in REPLIES if n == name]).flatmap(mutated),
        st.fixed_dictionaries({"status": st.sampled_from(["planned", "ambiguous",
                                                          "not_understood", "stop"]) | scalars},
                              optional={"stages": st.lists(st.lists(fact | values, max_size=3),
                                                           max_size=3) | values,
                                        "bindings": values, "ambiguous": values,
                                        "values": values, "reason": values}),
        values))
    text = dump_json(data)
    wrap = draw(st.sampled_from(["{}", "{}", "```json\n{}\n```", "Sure! {} Hope it helps.",
                                 "```{}", "{}}}", "{{{}", "prose only", ""]))
    if draw(st.integers(0, 5)) == 0:
        text = text[:draw(st.integers(0, len(text)))]
    return wrap.replace("{}", text, 1) if "{}" in wrap else wrap


names_and_replies = st.sampled_from(sorted(BUNDLES)).flatmap(
    lambda name: st.tuples(st.just(name), reply_texts(name) | st.text(max_size=40)))


def parse(name, text):
    bundle = BUNDLES[name]
    spec = answer(lambda: parse_goal_json(text, bundle.domain, bundle.world),
                  allowed=(InterpretationError,))
    assert isinstance(spec, (GoalSpec, InterpretationError))
    if isinstance(spec, InterpretationError):
        assert spec.issues and all(isinstance(i, str) for i in spec.issues)
    return spec


@settings(FUZZ, max_examples=400)
@given(names_and_replies)
def test_parse_goal_json(case):
    name, text = case
    spec = parse(name, text)
    if isinstance(spec, GoalSpec) and spec.status is GoalStatus.PLANNED:
        bundle = BUNDLES[name]  # plan_from_text builds the task from the reply's stages
        task = answer(lambda: make_task(bundle.domain, bundle.world, spec.stages))
        assert isinstance(task, (PlanningTask, CapabilityError))


@settings(FUZZ, max_examples=60)
@given(st.sampled_from(sorted(BUNDLES)).flatmap(lambda name: st.tuples(
    st.just(name), st.lists(reply_texts(name), min_size=1, max_size=3))))
def test_repair_loop(case):
    name, replies = case
    bundle = BUNDLES[name]
    backend = ScriptedGoalBackend(replies)
    spec = answer(lambda: interpret_with_model(backend, "do it", bundle.domain, bundle.world,
                                               repairs=len(replies) - 1), allowed=())
    assert isinstance(spec, GoalSpec)


@settings(FUZZ, max_examples=60)
@given(st.one_of(
    st.lists(st.sampled_from([r for _, r in REPLIES]) | values, max_size=3).map(dump_json),
    values.map(dump_json),
    file_bytes([dump_json([r for _, r in REPLIES]).encode()])))
def test_replies_file(content):
    """`--backend scripted --replies FILE`, through the whole pipeline."""
    bundle = BUNDLES["household"]
    with scratch() as folder:
        path = write(folder, "replies.json", content)
        backend = answer(lambda: ScriptedGoalBackend.from_file(path))
        assert isinstance(backend, (ScriptedGoalBackend, CapabilityError))
        if isinstance(backend, CapabilityError):
            return
        # Each reply is used once; the backend says so when they run out (exit 3).
        outcome = answer(lambda: plan_from_text(
            "bring me the red cup", bundle.domain, bundle.world, backend="scripted",
            backend_options={"replies": str(path)}, repairs=1, timeout=10.0),
            allowed=(CapabilityError, BackendUnavailableError))
        assert isinstance(outcome, (InstructionResult, CapabilityError, BackendUnavailableError))


@pytest.mark.parametrize("reply", [
    "", "null", "[]", "5", '"planned"', "{}", '{"status": "planned"}',
    '{"status": "planned", "stages": 5}', '{"status": "planned", "stages": [5]}',
    '{"status": "planned", "stages": [[{"predicate": "waited", "args": [[1]]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "waited", "args": [NaN]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "waited", "args": [Infinity]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "waited", "args": [1e400]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "waited", "args": ["abc"]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "spoken", "args": [true]}]]}',
    '{"status": "planned", "stages": [[{"predicate": "item_at", "args": ["RED_CUP", "user"]}]]}',
    '{"status": "ambiguous", "ambiguous": [{"mention": "", "candidates": []}]}',
    '{"status": "planned", "stages": [[{"predicate": "hand_empty"}]], '
    '"values": [{"capability": "wait", "parameter": "duration", "value": NaN}]}',
    '{"status": "planned", "stages": [[{"predicate": "hand_empty"}]], '
    '"values": [{"capability": "wait", "parameter": "duration", "value": 1e400}]}',
    '```json\n{"status": "stop"}\n```', '{"status": "stop"', "{" * 2000 + "}" * 2000,
    "[" * 5000 + "]" * 5000, '{"status": "stop", "status": "planned"}',
])
def test_odd_replies(reply):
    spec = parse("household", reply)
    if isinstance(spec, GoalSpec) and spec.status is GoalStatus.PLANNED:
        bundle = BUNDLES["household"]
        answer(lambda: make_task(bundle.domain, bundle.world, spec.stages))


@pytest.mark.parametrize("content", ["[" * 5000 + "]" * 5000, "", "[]", "[null]", "[[]]",
                                     '"a"', b"\xef\xbb\xbf[]", b"[\"\xff\"]"])
def test_odd_replies_files(content):
    with scratch() as folder:
        path = write(folder, "replies.json", content)
        backend = answer(lambda: ScriptedGoalBackend.from_file(path))
        assert isinstance(backend, (ScriptedGoalBackend, CapabilityError))


def test_samples_are_valid_replies():
    for name, reply in REPLIES:
        assert isinstance(parse(name, json.dumps(reply)), GoalSpec)

