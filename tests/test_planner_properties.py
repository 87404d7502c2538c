"""Planner soundness and completeness against the brute-force oracle, on random small domains."""

import pytest
from hypothesis import HealthCheck, assume, given, settings

from lingua_pddl.errors import CapabilityError
from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import make_task

from . import oracle
from .strategies import small_tasks

SETTINGS = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def task_or_skip(domain, world, stages):
    try:
        return make_task(domain, world, stages)
    except CapabilityError:  # a goal that contradicts itself
        assume(False)
        raise


def check_against_oracle(planner, optimal, domain, world, stages, by_cost=False):
    truth = oracle.shortest(domain, world, stages, by_cost=by_cost)
    assume(truth != "too big")
    task = task_or_skip(domain, world, stages)
    result = find_plan(task, planner=planner, optimal=optimal, timeout=30)
    if truth is None:
        assert result.status is PlanStatus.UNSOLVABLE, result.reason
        return
    assert result.status is PlanStatus.PLANNED, (result.status, result.reason)
    assert oracle.check(domain, world, stages, result.steps)
    best, _ = truth
    if optimal:
        measured = result.cost if by_cost else len(result.steps)
        assert measured == best
    else:
        assert (result.cost if by_cost else len(result.steps)) >= best


@SETTINGS
@given(small_tasks())
def test_pyperplan_satisficing_is_sound_and_complete(case):
    check_against_oracle("pyperplan", False, *case)


@SETTINGS
@given(small_tasks())
def test_pyperplan_optimal_is_as_short_as_the_oracle(case):
    check_against_oracle("pyperplan", True, *case)


@SETTINGS
@given(small_tasks(costs=True))
def test_pyperplan_optimal_is_as_cheap_as_the_oracle(case):
    check_against_oracle("pyperplan", True, *case, by_cost=True)


@pytest.mark.planner("fast-downward")
@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(small_tasks(costs=True))
def test_fast_downward_optimal_is_as_cheap_as_the_oracle(case):
    check_against_oracle("fast-downward", True, *case, by_cost=True)


@pytest.mark.planner("fast-downward")
@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(small_tasks())
def test_fast_downward_satisficing_is_sound_and_complete(case):
    check_against_oracle("fast-downward", False, *case)
