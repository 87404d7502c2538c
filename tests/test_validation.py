import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.facts import parse_goal
from lingua_pddl.plan import Step
from lingua_pddl.validation import ValidationReason, validate_plan
from lingua_pddl.world import world_objects

from .pddl_tools import up_validate


def run(bundle, steps, *goals):
    domain, world = bundle.domain, bundle.world
    return validate_plan(domain, world_objects(domain, world), world.facts, steps,
                         tuple(parse_goal(g) for g in goals))


def S(cap, **args):
    return Step(capability=cap, args=args)


def test_a_valid_plan(humanoid):
    report = run(humanoid, [S("stabilize_robot"), S("navigate_to_location", location_name="table"),
                            S("pick_up_object", object_name="bottle")],
                 "robot_at(table)", "holding(bottle)")
    assert report.valid and report.stage_steps == (2, 3)
    assert report.bindings[1]["from"] == "charging_dock"  # planning-only, inferred


@pytest.mark.parametrize(("steps", "reason", "step", "words"), [
    ([S("fly", to="moon")], ValidationReason.UNKNOWN_CAPABILITY, 1, ["unknown capability 'fly'"]),
    ([S("navigate_to_location")], ValidationReason.BAD_ARGUMENT, 1, ["lacks argument"]),
    ([S("stabilize_robot"), S("navigate_to_location", location_name="moon")],
     ValidationReason.BAD_ARGUMENT, 2, ["unknown object 'moon'"]),
    ([S("stabilize_robot"), S("navigate_to_location", location_name="table", speed=3)],
     ValidationReason.BAD_ARGUMENT, 2, ["must be in [0.1, 1]"]),
    ([S("pick_up_object", object_name="table")], ValidationReason.BAD_ARGUMENT, 1,
     ["'table' is a location"]),
    ([S("navigate_to_location", location_name="table")], ValidationReason.INAPPLICABLE_STEP, 1,
     ["precondition robot_is_balanced does not hold"]),
    ([S("stabilize_robot"), S("pick_up_object", object_name="bottle")],
     ValidationReason.INAPPLICABLE_STEP, 2, ["does not hold"]),
    ([S("wave_hand", hand="up")], ValidationReason.BAD_ARGUMENT, 1, ["one of left|right"]),
    ([S("say", message="hi", volume=3)], ValidationReason.BAD_ARGUMENT, 1,
     ["no parameter 'volume'"]),
])
def test_each_failure_names_the_step_and_fact(humanoid, steps, reason, step, words):
    report = run(humanoid, steps, "holding(bottle)")
    assert not report.valid and report.reason is reason and report.failed_step == step
    for word in words:
        assert word in report.message, report.message


def test_goal_not_reached_names_the_missing_fact(humanoid):
    report = run(humanoid, [S("stabilize_robot")], "holding(bottle)")
    assert report.reason is ValidationReason.GOAL_NOT_REACHED and report.fact == "holding(bottle)"


def test_stages_must_be_reached_in_order_with_fresh_facts(humanoid):
    # Saying hello before walking to the door does not satisfy "go to the door and say hello".
    early = [S("stabilize_robot"), S("say", message="hello"),
             S("navigate_to_location", location_name="door")]
    report = run(humanoid, early, "robot_at(door)", "said(hello)")
    assert not report.valid and "did not become true after goal stage 1" in report.message
    late = [early[0], early[2], early[1]]
    assert run(humanoid, late, "robot_at(door)", "said(hello)").valid


def test_a_fact_true_from_the_start_counts_for_later_stages(humanoid):
    steps = [S("stabilize_robot"), S("navigate_to_location", location_name="door")]
    assert run(humanoid, steps, "robot_at(door)", "arm_is_free").valid


def test_negative_goals(humanoid):
    steps = [S("stabilize_robot"), S("navigate_to_location", location_name="table"),
             S("pick_up_object", object_name="cup")]
    assert run(humanoid, steps, "not item_at(cup,table)").valid
    assert not run(humanoid, steps[:2], "not item_at(cup,table)").valid


def random_steps(bundle, rng, n):
    domain, world = bundle.domain, bundle.world
    objects = world_objects(domain, world)
    steps = []
    # Capabilities whose values appear in facts (say, speak, wait) need value objects that
    # only a goal brings into the problem; the cross-check leaves them out.
    caps = [c for c in domain.capabilities if not any(p.is_value for p in c.pddl_parameters())]
    for _ in range(n):
        cap = rng.choice(caps)
        args = {}
        for p in cap.robot_parameters():
            if p.is_value:
                args[p.name] = p.default if p.default is not None else rng.choice(["hi", "bye"])
            else:
                args[p.name] = rng.choice(sorted(o for o, t in objects.items()
                                                 if domain.is_subtype(t, p.type)))
        steps.append(Step(capability=cap.name, args=args))
    return steps


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10**6), st.integers(0, 6), st.sampled_from(["humanoid", "household"]))
def test_agrees_with_unified_planning_validator(seed, n, name):
    from lingua_pddl.loading import load_domain

    bundle = load_domain(name)
    rng = random.Random(seed)
    steps = random_steps(bundle, rng, n)
    goal = "robot_at(table)" if name == "humanoid" else "robot_at(kitchen)"
    ours = run(bundle, steps, goal)
    if ours.valid:
        # A stage must hold at some point (DESIGN.md); UP checks the end: cut where it held.
        steps = steps[:ours.stage_steps[-1]]
    assert up_validate(bundle, steps, goal, ours) == ours.valid


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**6), st.integers(0, 8), st.sampled_from(["humanoid", "household"]),
       st.sampled_from([("robot_at(table)",), ("robot_at(door)", "said(hi)")]))
def test_the_stateless_check_gives_the_same_verdict(seed, n, name, goals):
    from lingua_pddl.loading import load_domain

    bundle = load_domain(name)
    if name == "household":
        goals = tuple(g.replace("table", "kitchen").replace("door", "shelf").replace(
            "said", "spoken") for g in goals)
    steps = random_steps(bundle, random.Random(seed), n)
    domain, world = bundle.domain, bundle.world
    stages = tuple(parse_goal(g) for g in goals)
    full = validate_plan(domain, world_objects(domain, world), world.facts, steps, stages)
    lean = validate_plan(domain, world_objects(domain, world), world.facts, steps, stages,
                         keep_states=False)
    assert (lean.valid, lean.reason, lean.failed_step, lean.fact, lean.message,
            lean.stage_steps) == (full.valid, full.reason, full.failed_step, full.fact,
                                  full.message, full.stage_steps)
    assert lean.states == () and len(full.states) >= 1
