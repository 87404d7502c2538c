import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.task import parse_goal_stages


def test_given_goal_stages_replace_the_worlds_goal(humanoid):
    world = humanoid.world.model_copy(update={"goals": ((Literal(Atom("arm_is_free")),),)})
    stages, planned_on = parse_goal_stages(["robot_at(door)", "said(hello), arm_is_free"],
                                           world)
    assert [[str(lit) for lit in stage] for stage in stages] == [
        ["robot_at(door)"], ["said(hello)", "arm_is_free"]]
    assert planned_on.goal_formula is None


def test_without_goal_stages_the_worlds_goal_is_planned_for(humanoid):
    goal = ((Literal(Atom("arm_is_free")),),)
    world = humanoid.world.model_copy(update={"goals": goal})
    assert parse_goal_stages([], world) == (goal, world)


def test_no_goal_at_all_is_refused(humanoid):
    with pytest.raises(CapabilityError, match="no goal given"):
        parse_goal_stages([], humanoid.world.model_copy(update={"goals": ()}))
