"""Contract tests over every planner, timeouts, and IPC instances."""

import time

import pytest

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pddl_text import load_pddl_domain, load_pddl_problem
from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import PlanStatus, available_planners, get_planner
from lingua_pddl.task import make_task
from lingua_pddl.world import World

from .conftest import IPC, task_for

PLANNER_NAMES = [
    "pyperplan",
    pytest.param("fast-downward", marks=pytest.mark.planner("fast-downward")),
    "up:pyperplan",
    pytest.param("up:fast-downward", marks=pytest.mark.planner("fast-downward")),
]

CASES = [
    ("humanoid", ["item_at(cup,shelf)"], 5),
    ("humanoid", ["robot_at(table)", "holding(bottle)"], 3),
    ("humanoid", ["robot_at(door)", "said(hello)"], 3),
    ("humanoid", ["not item_at(cup,table)"], 3),
    ("household", ["item_at(red_cup,user)"], 5),
    ("household", ["robot_at(kitchen)", "spoken(hello there)", "waited(10)"], 3),
    ("warehouse", ["tote_at(tote_1,station_1), tote_at(tote_2,station_2)"], 8),
    ("drone", ["inspected(tower), landed"], 4),
    ("blocksworld", ["on(d,c), on(c,b), on(b,a)"], 6),
]


@pytest.fixture(params=PLANNER_NAMES)
def planner(request):
    return request.param


@pytest.mark.parametrize(("domain", "goals", "length"), CASES)
def test_every_planner_returns_valid_plans_of_optimal_length(planner, domain, goals, length):
    task = task_for(domain, *goals)
    result = find_plan(task, planner=planner, optimal=True, timeout=60)
    if planner == "up:pyperplan" and not all(c.cost == 1 for c in task.domain.capabilities):
        assert result.status is PlanStatus.ERROR and "action costs" in result.reason
        return
    assert result.status is PlanStatus.PLANNED, result.reason
    assert result.validation.valid
    assert len(result.steps) == length


@pytest.mark.parametrize(("domain", "goals", "length"), CASES)
def test_satisficing_plans_validate(planner, domain, goals, length):
    result = find_plan(task_for(domain, *goals), planner=planner, timeout=60)
    assert result.status is PlanStatus.PLANNED and result.validation.valid
    assert len(result.steps) >= length


def test_a_goal_that_holds_is_a_plan_of_zero_steps(planner):
    result = find_plan(task_for("humanoid", "robot_at(charging_dock)"), planner=planner)
    assert result.status is PlanStatus.PLANNED and result.steps == ()


def test_unsolvable_is_proven_not_confused(planner):
    result = find_plan(task_for("humanoid", "holding(phone)", tags=("manipulation",)),
                       planner=planner, timeout=60)
    assert result.status is PlanStatus.UNSOLVABLE
    assert "holding(phone)" in result.reason


def test_optimal_with_action_costs_is_cheapest():
    for name in ["pyperplan"] + (["fast-downward"] if "fast-downward" in available_planners()
                                 else []):
        result = find_plan(task_for("warehouse", "tote_at(tote_1,station_1)"), planner=name,
                           optimal=True)
        assert result.cost == 2 + 1 + 2 + 1  # drive, pick, drive, drop


def big_fetch_task(rooms):
    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(rooms)}
    objects.update({f"thing{i}": "item" for i in range(rooms)})
    world = World(objects=objects, facts=["robot_at(room0)", "arm_is_free"]
                  + [f"item_at(thing{i}, room{(i * 7) % rooms})" for i in range(rooms)])
    goals = tuple((Literal(Atom("item_at", (f"thing{i}", f"room{(i * 3 + 1) % rooms}"))),)
                  for i in range(0, 20, 2))
    return make_task(domain, world, goals)


@pytest.mark.parametrize("name", ["pyperplan", pytest.param(
    "fast-downward", marks=pytest.mark.planner("fast-downward"))])
def test_timeouts_really_stop_the_planner(name):
    task = big_fetch_task(60)
    start = time.monotonic()
    result = find_plan(task, planner=name, optimal=True, timeout=1.0)
    elapsed = time.monotonic() - start
    assert result.status is PlanStatus.TIMEOUT
    assert elapsed < 8


def test_unknown_engine_names_the_install_command():
    with pytest.raises(BackendUnavailableError, match="pip install up-nosuch"):
        get_planner("up:nosuch")


def test_available_planners_lists_pyperplan_first():
    assert available_planners()[0] == "pyperplan"


IPC_CASES = [("blocks", "probBLOCKS-4-0"), ("blocks", "probBLOCKS-6-0"), ("gripper", "prob01"),
             ("gripper", "prob03"), ("logistics00", "probLOGISTICS-4-0"), ("miconic", "s5-0")]


@pytest.mark.parametrize(("folder", "problem"), IPC_CASES)
def test_ipc_instances_are_solved_with_valid_plans(planner, folder, problem):
    domain = load_pddl_domain(IPC / folder / "domain.pddl")
    world = load_pddl_problem(IPC / folder / f"{problem}.pddl", domain)
    task = make_task(domain, world.model_copy(update={"goals": ()}), world.goals)
    result = find_plan(task, planner=planner, timeout=120)
    assert result.status is PlanStatus.PLANNED and result.validation.valid


def _scaled_humanoid(n):
    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(n)}
    objects.update({f"thing{i}": "item" for i in range(n)})
    facts = ["robot_at(room0)", "arm_is_free"] + [f"item_at(thing{i}, room{i})"
                                                  for i in range(n)]
    goal = (Literal(Atom("item_at", ("thing1", f"room{n - 1}"))),)
    return make_task(domain, World(objects=objects, facts=facts), (goal,))


@pytest.mark.planner("fast-downward")
def test_auto_keeps_small_tasks_in_process_and_gives_large_ones_to_fast_downward():
    from lingua_pddl.planners.base import AUTO_CROSSOVER, auto_planner, task_size
    from lingua_pddl.task import encode_task

    small, large = encode_task(_scaled_humanoid(4)), encode_task(_scaled_humanoid(60))
    assert task_size(small) <= AUTO_CROSSOVER < task_size(large)
    assert auto_planner(small)[0] == "pyperplan"
    assert auto_planner(large)[0] == "fast-downward"
    assert auto_planner(None)[0] == "fast-downward"  # `solve` on files: the driver starts first
    assert get_planner("auto", large).name == "fast-downward"
    assert find_plan(_scaled_humanoid(4), timeout=60).planner == "pyperplan"


def test_auto_is_pyperplan_without_fast_downward(monkeypatch):
    from lingua_pddl.planners import base
    from lingua_pddl.task import encode_task

    monkeypatch.setattr(base, "fast_downward_installed", lambda: False)
    large = encode_task(_scaled_humanoid(60))
    assert base.auto_planner(large) == ("pyperplan", "Fast Downward is not installed")
    assert base.get_planner("auto", large).name == "pyperplan"


def test_task_size_counts_groundings_of_every_capability():
    from lingua_pddl.planners.base import task_size
    from lingua_pddl.task import encode_task

    a, b = encode_task(_scaled_humanoid(5)), encode_task(_scaled_humanoid(10))
    assert 0 < task_size(a) < task_size(b)



def test_a_planners_processes_inherit_a_cpu_limit_past_the_timeout():
    """SIGKILL on lingua-plan reaches the driver only: the search it started must stop by
    itself, which the CPU-time limit every descendant inherits makes sure of."""
    import subprocess
    import sys

    from lingua_pddl.planners.base import planner_preexec

    grandchild = ("import resource, subprocess, sys; subprocess.run([sys.executable, '-c', "
                  "'import resource; print(resource.getrlimit(resource.RLIMIT_CPU))'])")
    out = subprocess.run([sys.executable, "-c", grandchild], capture_output=True, text=True,
                         preexec_fn=planner_preexec(5), check=True).stdout
    assert out.strip() == "(7, 10)"
    out = subprocess.run([sys.executable, "-c", grandchild], capture_output=True, text=True,
                         preexec_fn=planner_preexec(None), check=True).stdout
    assert out.strip() == "(-1, -1)"  # no timeout: no limit


def test_a_greedy_plan_as_short_as_the_lm_cut_bound_needs_no_a_star(humanoid, monkeypatch):
    from lingua_pddl.planners import pyperplan as pp

    task = make_task(humanoid.domain, humanoid.world,
                     [[Literal(Atom("holding", ("bottle",)))]])
    quick = find_plan(task, planner="pyperplan", optimal=True)
    monkeypatch.setattr(pp, "QUICK_MAX_S", 0.0)  # no time for the greedy search: A* only
    full = find_plan(task, planner="pyperplan", optimal=True)
    assert quick.optimal and full.optimal
    assert len(quick.steps) == len(full.steps) == 3
    assert quick.stats["evaluations"] < full.stats["evaluations"]


def test_lazy_greedy_walks_the_relaxed_plan_and_proves_dead_ends():
    from lingua_pddl.grounding import ground_task
    from lingua_pddl.planners.pyperplan import _helpful_ff, _lazy_greedy, pyperplan_task
    from lingua_pddl.task import encode_task

    task = encode_task(task_for("humanoid", "item_at(cup,shelf)"))
    ptask = pyperplan_task(ground_task(task))
    ff = _helpful_ff()(ptask)
    calls = []

    def h(node):
        calls.append(node)
        return ff(node)

    plan = _lazy_greedy(ptask, h, ff)
    state = ptask.initial_state
    for op in plan:
        assert op.applicable(state)
        state = op.apply(state)
    assert ptask.goal_reached(state) and len(plan) == 5
    assert len(calls) <= 2 * len(plan)  # about one evaluation a step (eager: every successor)
    # A goal no action adds: a dead end at the start (h_FF infinite), so no plan: None.
    stuck = ptask.__class__("stuck", ptask.facts | {"(never)"}, ptask.initial_state,
                            ptask.goals | {"(never)"}, ptask.operators)
    stuck_ff = _helpful_ff()(stuck)
    assert _lazy_greedy(stuck, stuck_ff, stuck_ff) is None
