"""`--goal` strings, read as the CLI reads them, then checked and planned; or a one-line error."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Equality, Literal, parse_atom, parse_condition, parse_goal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import PlanResult, find_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import PlanningTask, make_task

from .contract import FUZZ, answer
from .strategies import fact_texts

BUNDLES = [load_domain(name) for name in ("household", "humanoid", "drone", "blocksworld")]
PREDICATES = sorted({p.name for b in BUNDLES for p in b.domain.predicates})
OBJECTS = sorted({o.name for b in BUNDLES for o in b.world.objects})
facts = fact_texts(PREDICATES, OBJECTS)


def goal_task(bundle, goals):
    """What `plan --goal G1 --goal G2` does before planning: a task, or a one-line error."""
    stages = answer(lambda: tuple(parse_goal(g) for g in goals))
    if isinstance(stages, CapabilityError):
        return None
    task = answer(lambda: make_task(bundle.domain, bundle.world, stages))
    assert isinstance(task, (PlanningTask, CapabilityError))
    return task if isinstance(task, PlanningTask) else None


@st.composite
def real_goals(draw, bundle):
    """Goals over the domain's own predicates and objects, with odd values for value args."""
    objects = [o.name for o in bundle.world.objects] + [c.name for c in bundle.domain.constants]
    odd_values = ["0", "-1", "1e400", "nan", "inf", "3601", "0.0001", "true", "x", "'a b'",
                  '"(,)"', "10"]
    stage = []
    for _ in range(draw(st.integers(1, 3))):
        pred = draw(st.sampled_from(bundle.domain.predicates))
        args = [draw(st.sampled_from(odd_values if t in ("int", "float", "bool", "text")
                                     else objects or ["x"])) for t in pred.args]
        text = pred.name + (f"({','.join(args)})" if args else "")
        stage.append(draw(st.sampled_from(["", "not "])) + text)
    return ", ".join(stage)


# Statuses `plan --goal` may end with; ERROR means the planner returned an invalid plan.
PLAN_STATUSES = {PlanStatus.PLANNED, PlanStatus.UNSOLVABLE, PlanStatus.UNSOLVED,
                 PlanStatus.TIMEOUT}


@settings(FUZZ, max_examples=100)
@given(st.sampled_from(BUNDLES).flatmap(lambda b: st.tuples(
    st.just(b), st.lists(real_goals(b), min_size=1, max_size=2))))
def test_goal_plans(case):
    """`plan --goal ...`: goals the task accepts are planned for, or reported unsolvable."""
    bundle, goals = case
    task = goal_task(bundle, goals)
    if task is None:
        return
    result = answer(lambda: find_plan(task, timeout=5.0, optimal_first=1.0))
    assert isinstance(result, (PlanResult, CapabilityError))
    if isinstance(result, PlanResult):
        assert result.status in PLAN_STATUSES, (goals, result.status, result.reason)


@settings(FUZZ, max_examples=300)
@given(st.sampled_from(BUNDLES), st.lists(
    st.lists(facts, min_size=1, max_size=3).map(", ".join), min_size=1, max_size=3))
def test_goal_stages(bundle, goals):
    goal_task(bundle, goals)


@settings(FUZZ, max_examples=200)
@given(facts)
def test_fact_parsers(text):
    for parse, kinds in ((parse_atom, Atom), (parse_condition, (Literal, Equality))):
        result = answer(lambda: parse(text))  # noqa: B023 (called at once)
        assert isinstance(result, (kinds, CapabilityError))


@pytest.mark.parametrize("goal", [
    "", ",", " , ", "()", "not", "not ()", "!", "¬", "item_at(", "item_at)", "item_at((red_cup)",
    'item_at("red_cup,user)', "item_at(red_cup,user", "waited(abc)", "waited(nan)",
    "waited(1e400)", "waited(²)", "waited()", "spoken()", "spoken('')", 'spoken("")',
    "hand_empty(x)", "not not hand_empty", "not(not(hand_empty))", "item_at(RED_CUP,USER)",
    "item_at(red_cup,user), not item_at(red_cup,user)", "robot_at(\x00)", "robot_at(kitchen)\n",
])
def test_odd_goals(goal):
    goal_task(BUNDLES[0], [goal])
