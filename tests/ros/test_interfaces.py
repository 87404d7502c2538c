"""Interface types by name and the declared argument/field mappings, on real ROS 2 messages."""

from __future__ import annotations

import json

import pytest

from lingua_pddl.domain import Capability, build_domain
from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.facts import parse_literal
from lingua_pddl.loading import load_domain
from lingua_pddl.plan import Step
from lingua_pddl.ros.executor import check_arguments
from lingua_pddl.ros.interfaces import (
    check_mapping,
    fill_goal,
    import_interface,
    read_goal,
    read_result,
)


@pytest.fixture(scope="module")
def humanoid():
    return load_domain("humanoid").domain


def test_types_import_by_name():
    cls = import_interface("test_msgs/action/NestedMessage")
    assert hasattr(cls, "Goal") and hasattr(cls, "Feedback")
    assert import_interface("test_msgs/srv/BasicTypes").Request().string_value == ""


@pytest.mark.parametrize("name, error, words", [
    ("test_msgs/NestedMessage", CapabilityError, "not a ROS 2 type name"),
    ("test_msgs/action/Nope", CapabilityError, "has no type 'Nope'"),
    ("nav2_msgs/action/NavigateToPose", BackendUnavailableError, "pip install ros-nav2-msgs"),
])
def test_bad_type_names_say_what_to_do(name, error, words):
    with pytest.raises(error, match=words.replace("(", r"\(")):
        import_interface(name)


def test_goal_fields_carry_arguments_as_declared(humanoid):
    cap = humanoid.capability("navigate_to_location")
    cls = import_interface(cap.invoke.interface)
    check_mapping(cap, cls.Goal, cls.Result, cls.Feedback)
    goal = fill_goal(cap, {"location_name": "shelf", "speed": 0.8}, cls.Goal())
    assert goal.nested_field.uint8_value == 3  # shelf's code
    assert goal.nested_field.float64_value == pytest.approx(0.8)
    assert read_goal(cap, goal) == {"location_name": "shelf", "speed": pytest.approx(0.8)}


def test_a_value_without_a_code_is_not_sent(humanoid):
    cap = humanoid.capability("navigate_to_location")
    cls = import_interface(cap.invoke.interface)
    with pytest.raises(CapabilityError, match="location_name=garage has no code"):
        fill_goal(cap, {"location_name": "garage", "speed": 0.5}, cls.Goal())


def test_service_results_map_back_to_observed_facts(humanoid):
    cap = humanoid.capability("say")
    cls = import_interface(cap.invoke.interface)
    request = fill_goal(cap, {"message": "hello there"}, cls.Request())
    assert request.string_value == "hello there"
    response = cls.Response(bool_value=True, string_value=json.dumps(["said(hello there)"]))
    ok, facts, error = read_result(cap, response)
    assert ok is True and facts == (parse_literal("said(hello there)"),) and error == ""
    with pytest.raises(CapabilityError, match="not a JSON list of facts"):
        read_result(cap, cls.Response(bool_value=True, string_value="{oops"))
    ok, facts, error = read_result(cap, cls.Response(bool_value=False, string_value="no voice"))
    assert (ok, facts, error) == (False, (), "no voice")


def _cap(invoke, **extra):
    domain = build_domain(name="d", types={"place": "object"},
                          predicates={"at": ["place"]},
                          capabilities=[{"name": "go", "parameters": {
                              "to": "place", "speed": {"type": "float", "default": 1.0},
                              "mode": {"type": "text", "choices": ["slow", "fast"],
                                       "default": "slow"}},
                              "effects": ["at(to)"], "invoke": invoke, **extra}])
    return domain.capability("go")


def test_a_json_field_carries_every_robot_argument():
    cap = _cap({"ros_service": "go", "interface": "test_msgs/srv/BasicTypes",
                "request": {"*": "string_value"}, "response": {"success": "bool_value"}})
    cls = import_interface("test_msgs/srv/BasicTypes")
    request = fill_goal(cap, {"to": "kitchen", "speed": 2.0, "mode": "fast"}, cls.Request())
    assert json.loads(request.string_value) == {"mode": "fast", "speed": 2.0, "to": "kitchen"}
    assert read_goal(cap, request) == {"mode": "fast", "speed": 2.0, "to": "kitchen"}


@pytest.mark.parametrize("invoke, words", [
    ({"ros_action": "go", "ros_service": "go"}, "both ros_action and ros_service"),
    ({"ros_action": "go", "interface": "test_msgs/srv/BasicTypes"}, "is not an action type"),
    ({"ros_action": "go", "interface": "NestedMessage"}, "not a ROS 2 type name"),
    ({"ros_action": "go", "goal": {"to": "x"}}, "without an interface"),
    ({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
      "goal": {"destination": "x"}}, "'destination' is not a parameter sent to the robot"),
    ({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
      "result": {"done": "x"}}, "unknown key 'done'"),
    ({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
      "goal": {"mode": {"field": "nested_field.int8_value", "codes": {"slow": 0}}}},
     "no code for fast"),
    ({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
      "goal": {"to": "nested field"}}, "is not a field path"),
])
def test_bad_invocations_are_refused_when_the_domain_is_built(invoke, words):
    with pytest.raises(CapabilityError, match=words):
        _cap(invoke)


@pytest.mark.parametrize("goal, result, words", [
    ({"to": "nested_field.string_value"}, {}, "BasicTypes has no field 'string_value'"),
    ({"to": {"field": "nested_field.float64_value", "codes": {"a": 1}}}, {},
     "codes need an integer field"),
    ({"*": "nested_field.int8_value"}, {}, "'\\*' needs a string field"),
    ({}, {"facts": "nested_field.int32_value"}, "facts needs a string or sequence<string>"),
    ({}, {"success": "nope"}, "has no field 'nope'"),
])
def test_mappings_are_checked_against_the_real_type(goal, result, words):
    cap = _cap({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
                "goal": goal, "result": result})
    cls = import_interface("test_msgs/action/NestedMessage")
    with pytest.raises(CapabilityError, match=words):
        check_mapping(cap, cls.Goal, cls.Result, cls.Feedback)


def test_field_types_and_ranges_are_enforced():
    cap = _cap({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
                "goal": {"speed": "nested_field.int8_value"}})
    cls = import_interface("test_msgs/action/NestedMessage")
    with pytest.raises(CapabilityError, match=r"int8.*cannot hold 2.5: not an integer"):
        fill_goal(cap, {"speed": 2.5}, cls.Goal())
    cap = _cap({"ros_action": "go", "interface": "test_msgs/action/NestedMessage",
                "goal": {"mode": {"field": "nested_field.uint8_value",
                                  "codes": {"slow": 1, "fast": 300}}}})
    with pytest.raises(CapabilityError, match=r"cannot hold 300: out of range \[0, 255\]"):
        fill_goal(cap, {"mode": "fast"}, cls.Goal())
    fill_goal(cap, {"mode": "slow"}, goal := cls.Goal())
    assert goal.nested_field.uint8_value == 1


@pytest.mark.parametrize("args, words", [
    ({"location_name": "table", "speed": 3.0}, "must be in [0.1, 1]"),
    ({"location_name": "table", "speed": "fast"}, "needs a float"),
    ({"location_name": 7}, "must be an object name"),
    ({"location_name": "table", "from": "door"}, "takes no argument 'from'"),
])
def test_dispatched_arguments_are_type_and_range_checked(humanoid, args, words):
    cap: Capability = humanoid.capability("navigate_to_location")
    with pytest.raises(CapabilityError) as e:
        check_arguments(cap, Step(capability=cap.name, args=args))
    assert words in str(e.value)


def test_defaults_are_filled_in(humanoid):
    cap = humanoid.capability("navigate_to_location")
    assert check_arguments(cap, Step(capability=cap.name, args={"location_name": "door"})) == \
        {"location_name": "door", "speed": 0.5}
