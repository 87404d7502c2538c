"""The wire protocol and the planning node's state, without ROS 2 running."""

from __future__ import annotations

import json

import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.loading import load_domain
from lingua_pddl.ros.executor_node import check_plan
from lingua_pddl.ros.protocol import (
    SCHEMA,
    PlanMessage,
    PlanRequest,
    RegisterRequest,
    UnregisterRequest,
    decode,
    encode,
)
from lingua_pddl.ros.state import PlannerState


@pytest.fixture
def humanoid():
    return load_domain("humanoid")


def entries(domain):
    return [c.model_dump(mode="json") for c in domain.capabilities]


def test_messages_round_trip_and_carry_the_schema():
    text = encode(PlanRequest(text="go to the table"))
    assert json.loads(text)["schema"] == SCHEMA
    assert decode(text, PlanRequest, "plan").text == "go to the table"


@pytest.mark.parametrize("text, words", [
    ("not json", "not JSON"),
    ("[1]", "expected a JSON object"),
    ('{"text": "hi"}', "schema None"),
    (f'{{"schema": "{SCHEMA}", "txt": "hi"}}', "txt: Extra inputs"),
    (f'{{"schema": "{SCHEMA}", "goals": "robot_at(table)"}}', "goals"),
])
def test_bad_messages_are_refused_in_one_line(text, words):
    with pytest.raises(CapabilityError) as e:
        decode(text, PlanRequest, "/lingua/plan")
    message = str(e.value)
    assert words in message and "/lingua/plan" in message and "\n" not in message


def test_registration_replaces_owned_facts(humanoid):
    state = PlannerState(humanoid.domain, humanoid.world)
    names = state.register(RegisterRequest(owner="/robot", capabilities=entries(humanoid.domain),
                                           owns=["robot_at"], facts=["robot_at(door)"]))
    assert names[0] == "stabilize_robot" and len(names) == 7
    domain, world = state.snapshot()
    assert [str(a) for a in world.facts if a.predicate == "robot_at"] == ["robot_at(door)"]
    assert "item_at(cup,table)" in {str(a) for a in world.facts}  # not owned: kept
    assert len(domain.capabilities) == 7


def test_another_node_cannot_repoint_a_capability_without_update(humanoid):
    state = PlannerState(humanoid.domain, humanoid.world)
    state.register(RegisterRequest(owner="/robot", capabilities=entries(humanoid.domain)))
    forged = dict(entries(humanoid.domain)[0])
    forged["invoke"] = {"ros_action": "/evil/stabilize",
                        "interface": "test_msgs/action/NestedMessage"}
    with pytest.raises(CapabilityError, match=r"registered by /robot .* cannot point it at "
                       r"/evil/stabilize .*update: true"):
        state.register(RegisterRequest(owner="/intruder", capabilities=[forged]))
    assert state.owners()["stabilize_robot"] == "/robot"
    assert state.snapshot()[0].capability("stabilize_robot").invoke.ros_action == \
        "humanoid/stabilize"
    # The same target from another node is harmless; an explicit update takes over.
    state.register(RegisterRequest(owner="/twin", capabilities=[entries(humanoid.domain)[0]]))
    state.register(RegisterRequest(owner="/intruder", capabilities=[forged], update=True))
    assert state.owners()["stabilize_robot"] == "/intruder"


def test_a_registration_is_all_or_nothing(humanoid):
    state = PlannerState(humanoid.domain, humanoid.world)
    bad = {"name": "fly", "effects": ["airborne"]}
    with pytest.raises(CapabilityError, match=r"registration from /robot.*undeclared predicate "
                       r"'airborne'"):
        state.register(RegisterRequest(owner="/robot",
                                       capabilities=[entries(humanoid.domain)[0], bad]))
    assert state.owners() == {}
    with pytest.raises(CapabilityError, match="not of a predicate it owns"):
        state.register(RegisterRequest(owner="/robot", capabilities=entries(humanoid.domain),
                                       owns=["robot_at"], facts=["holding(cup)"]))
    assert state.owners() == {}


def test_only_the_owner_unregisters(humanoid):
    state = PlannerState(humanoid.domain, humanoid.world)
    state.register(RegisterRequest(owner="/robot", capabilities=entries(humanoid.domain)))
    with pytest.raises(CapabilityError, match="owned by /robot"):
        state.unregister(UnregisterRequest(owner="/other", names=["say"]))
    assert state.unregister(UnregisterRequest(owner="/robot", names=["say"])) == ["say"]
    assert "say" not in state.owners()
    assert len(state.unregister(UnregisterRequest(owner="/robot"))) == 6


def test_facts_are_checked_before_any_is_applied(humanoid):
    state = PlannerState(humanoid.domain, humanoid.world)
    with pytest.raises(CapabilityError, match="teapot"):
        state.set_facts(["robot_at(door)"], ["robot_at(teapot)"])
    assert "robot_at(door)" not in {str(a) for a in state.snapshot()[1].facts}
    state.set_facts(["robot_at(door)"], ["robot_at(charging_dock)"])
    assert "robot_at(door)" in {str(a) for a in state.snapshot()[1].facts}


def plan_message(world, steps, stages=(("robot_at(table)",),)):
    return PlanMessage(plan_id="x-1", session="s", steps=steps,
                       stages=[list(s) for s in stages], world=world.model_dump(mode="json"))


GOOD = [{"capability": "stabilize_robot", "args": {}},
        {"capability": "navigate_to_location", "args": {"location_name": "table", "speed": 0.5}}]


def test_a_valid_plan_passes_the_executor_check(humanoid):
    task, steps = check_plan(humanoid.domain, plan_message(humanoid.world, GOOD))
    assert [s.capability for s in steps] == ["stabilize_robot", "navigate_to_location"]
    assert task.stages[0][0].atom.predicate == "robot_at"


@pytest.mark.parametrize("steps, words", [
    ([{"capability": "self_destruct", "args": {}}], "'self_destruct' is not declared"),
    ([GOOD[0], {"capability": "navigate_to_location",
                "args": {"location_name": "table", "speed": 9}}], "must be in [0.1, 1]"),
    ([GOOD[0], {"capability": "navigate_to_location",
                "args": {"location_name": "table", "speed": 0.5, "turbo": True}}],
     "takes no argument 'turbo'"),
    ([GOOD[1]], "is not valid"),  # not balanced: the precondition fails in simulation
    ([GOOD[0], {"capability": "navigate_to_location",
                "args": {"location_name": "moon", "speed": 0.5}}], "moon"),
])
def test_forged_or_invalid_plans_are_refused(humanoid, steps, words):
    with pytest.raises(CapabilityError) as e:
        check_plan(humanoid.domain, plan_message(humanoid.world, steps))
    assert words in str(e.value)


def test_no_plan_runs_before_capabilities_are_known(humanoid):
    with pytest.raises(CapabilityError, match="no capabilities are known"):
        check_plan(None, plan_message(humanoid.world, GOOD))
