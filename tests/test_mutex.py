from lingua_pddl.grounding import ground_task
from lingua_pddl.mutex import is_small_enough, unreachable_goal_pair
from lingua_pddl.task import encode_task

from .conftest import task_for


def pair(*goals, domain="humanoid"):
    ground = ground_task(encode_task(task_for(domain, *goals)))
    assert is_small_enough(ground)
    return unreachable_goal_pair(ground)


def test_one_arm_holds_one_item():
    assert pair("holding(phone), holding(cup)") == ("(holding cup)", "(holding phone)")


def test_an_item_is_in_one_place():
    assert pair("item_at(cup,shelf), item_at(cup,door)") is not None


def test_compatible_goals_are_not_mutex():
    assert pair("item_at(cup,shelf), robot_at(shelf)") is None
    assert pair("holding(red_cup), robot_at(kitchen)", domain="household") is None


def test_the_robot_is_in_one_place():
    assert pair("robot_at(door), robot_at(table)") is not None
