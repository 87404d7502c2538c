from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import PlanStatus

from .conftest import task_for


def test_excluded_prerequisite_is_named_in_domain_terms():
    task = task_for("humanoid", "holding(phone)", tags=("locomotion", "manipulation"))
    result = find_plan(task)
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.reason == (
        "holding(phone) needs pick_up_object, which needs robot_at(window); nothing makes "
        "robot_at(window) true because navigate_to_location needs robot_is_balanced, and "
        "stabilize_robot, which makes robot_is_balanced true, is not in the allowed tags")


def test_missing_capability_is_named():
    result = find_plan(task_for("humanoid", "waved", tags=("speech",)))
    assert result.reason == "waved needs wave_hand, which is not in the allowed tags"


def test_nothing_produces_the_fact():
    result = find_plan(task_for("warehouse", "next_level(low, full)"))
    assert result.status is PlanStatus.UNSOLVABLE
    assert "nothing makes next_level(low,full) true" in result.reason


def test_reachable_facts_that_cannot_hold_together():
    # One arm: each item can be held, never both. pyperplan's search proves it.
    result = find_plan(task_for("household", "holding(red_cup), holding(white_cup)"),
                       timeout=120)
    assert result.status is PlanStatus.UNSOLVABLE
    assert "can be reached on its own" in result.reason and "at the same time" in result.reason


def test_later_stage_is_explained():
    result = find_plan(task_for("humanoid", "robot_at(door)", "holding(phone)",
                                tags=("balance", "locomotion")))
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.reason.startswith("holding(phone) needs pick_up_object, which is not in the "
                                    "allowed tags")
