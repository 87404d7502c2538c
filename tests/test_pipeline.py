import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom
from lingua_pddl.pipeline import chain, find_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import make_task

from .conftest import task_for


def names(result):
    return [(s.capability, dict(s.args), s.prerequisite) for s in result.steps]


def test_prerequisites_are_marked():
    result = find_plan(task_for("humanoid", "robot_at(table)", "holding(bottle)"))
    assert names(result) == [
        ("stabilize_robot", {}, True),
        ("navigate_to_location", {"location_name": "table", "speed": 0.5}, False),
        ("pick_up_object", {"object_name": "bottle", "arm": "auto"}, False)]


def test_planning_only_arguments_are_not_sent():
    result = find_plan(task_for("humanoid", "item_at(cup,shelf)"), optimal=True)
    place = result.steps[-1]
    assert dict(place.args) == {"surface_name": "shelf"}
    assert dict(place.planning_args) == {"object": "cup"}
    assert result.cost == 5


def test_stages_keep_the_users_order():
    result = find_plan(task_for("humanoid", "robot_at(door)", "said(hello)"), optimal=True)
    assert [s.capability for s in result.steps] == ["stabilize_robot", "navigate_to_location",
                                                   "say"]
    result = find_plan(task_for("humanoid", "said(hello)", "robot_at(door)"), optimal=True)
    caps = [s.capability for s in result.steps]
    assert len(caps) == 3 and caps.index("say") < caps.index("navigate_to_location")


def test_go_to_the_window_then_come_back_home():
    result = find_plan(task_for("humanoid", "robot_at(window)", "robot_at(home)"), optimal=True)
    caps = [s.capability for s in result.steps]
    assert caps[:2] == ["stabilize_robot", "navigate_to_location"] and len(caps) == 3
    assert caps[2] == "return_to_home" or result.steps[2].args["location_name"] == "home"
    assert [s.prerequisite for s in result.steps] == [True, False, False]


def test_values_reach_the_robot_typed():
    result = find_plan(task_for("household", "waited(10)"))
    assert dict(result.steps[0].args) == {"duration": 10.0}


def test_bring_me_the_red_cup_is_five_steps():
    result = find_plan(task_for("household", "item_at(red_cup,user)"), optimal=True)
    assert [s.capability for s in result.steps] == ["navigate_to", "look_at", "pick_up",
                                                   "navigate_to", "place"]


def test_a_tag_filter_restricts_the_planner():
    result = find_plan(task_for("humanoid", "waved", tags=("social",)))
    assert result.status is PlanStatus.UNSOLVABLE  # wave_hand needs stabilize_robot (balance)
    result = find_plan(task_for("humanoid", "waved", tags=("social", "balance")))
    assert [s.capability for s in result.steps] == ["stabilize_robot", "wave_hand"]


def test_no_goal_is_an_error(humanoid):
    with pytest.raises(CapabilityError, match="no goal"):
        find_plan(make_task(humanoid.domain, humanoid.world, ()))


def test_contradictory_goal_is_an_error():
    with pytest.raises(CapabilityError, match="at once"):
        task_for("humanoid", "holding(cup), not holding(cup)")


def test_unknown_goal_object_is_an_error():
    with pytest.raises(CapabilityError, match="did you mean 'bottle'"):
        task_for("humanoid", "holding(botle)")


def test_chain_gives_prerequisites_then_the_capability(humanoid):
    result = chain(humanoid.domain, humanoid.world, "pick_up_object", {"object_name": "phone"})
    assert [(s.capability, s.prerequisite) for s in result.steps] == [
        ("stabilize_robot", True), ("navigate_to_location", True), ("pick_up_object", False)]
    assert result.steps[1].args["location_name"] == "window"


def test_chain_handles_delete_effects_and_several_producers(humanoid):
    # Placing needs something held: the planner picks the nearest way there.
    result = chain(humanoid.domain, humanoid.world, "place_object", {"surface_name": "kitchen"})
    caps = [s.capability for s in result.steps]
    assert caps[-1] == "place_object" and "pick_up_object" in caps
    world = humanoid.world.with_facts([*humanoid.world.facts, Atom("robot_is_balanced")])
    result = chain(humanoid.domain, world, "wave_hand", {"hand": "left"})
    assert [(s.capability, dict(s.args)) for s in result.steps] == [("wave_hand",
                                                                      {"hand": "left"})]


def test_chain_of_an_unknown_capability_is_an_error(humanoid):
    with pytest.raises(CapabilityError, match="not a capability"):
        chain(humanoid.domain, humanoid.world, "fly")


def test_one_step_can_reach_two_facts_of_a_later_stage():
    from lingua_pddl.domain import Domain
    from lingua_pddl.facts import parse_goal
    from lingua_pddl.world import World

    domain = Domain.model_validate({
        "name": "pair", "types": [{"name": "t"}],
        "predicates": [{"name": "p0"}, {"name": "p1", "args": ["t", "t"]}],
        "capabilities": [{"name": "a0", "effects": ["not p0"]},
                         {"name": "a3", "parameters": {"x0": "t", "x1": "t"},
                          "effects": ["p1(x0,x1)", "p1(x1,x1)"]}]})
    world = World.model_validate({"objects": {"o1": "t", "o2": "t"}, "facts": []})
    task = make_task(domain, world, (parse_goal("not p0"), parse_goal("p1(o1,o1), p1(o2,o1)")))
    for planner in ("pyperplan", "fast-downward"):
        result = find_plan(task, planner=planner, optimal=True, timeout=30)
        # a3(o2,o1) makes both goal facts true at once, after the first stage: one step.
        assert result.planned and len(result.steps) == 1, (planner, result.steps)
        assert dict(result.steps[0].args) == {"x0": "o2", "x1": "o1"}
