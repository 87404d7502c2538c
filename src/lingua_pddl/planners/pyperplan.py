# SPDX-License-Identifier: MIT
"""pyperplan, reached through its public search and heuristic modules on our own grounding.

Satisficing: greedy best-first search with h_FF. Optimal: A* with LM-cut (admissible) for unit
costs, unless a quick greedy plan is as short as LM-cut's bound at the start, which proves it
optimal; for general costs, our A* over the same task with LM-cut scaled by the cheapest action
cost (pyperplan's own searches count steps, not costs). The deadline is checked at every
heuristic call, so a timeout really stops the search.
"""

from __future__ import annotations

import functools
import heapq
import itertools
import threading
import time
from collections.abc import Callable
from typing import Any

from lingua_pddl.grounding import GroundAction, GroundingTimeout, GroundTask, ground_task
from lingua_pddl.mutex import is_small_enough, unreachable_goal_pair
from lingua_pddl.planners.base import PlanStatus, SearchResult, require_module
from lingua_pddl.task import STAGE_FACT, EncodedTask

INSTALL = "pip install 'pyperplan==2.1'"


class _Deadline(Exception):
    """Raised inside the search when the time limit has passed."""


class _TimedHeuristic:
    """Wraps a pyperplan heuristic; raises _Deadline once the deadline has passed."""

    def __init__(self, heuristic: Callable[[Any], float], deadline: float | None,
                 cancel: threading.Event | None = None) -> None:
        self.heuristic = heuristic
        self.deadline = deadline
        self.cancel = cancel
        self.calls = 0

    def __call__(self, node: Any) -> float:
        self.calls += 1
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise _Deadline
        if self.cancel is not None and self.cancel.is_set():
            raise _Deadline
        return self.heuristic(node)


def pyperplan_task(ground: GroundTask) -> Any:
    """Build a pyperplan Task (with Operators named like the ground actions)."""
    from pyperplan.task import Operator, Task

    operators = [Operator(a.name, a.pre, a.add, a.delete) for a in ground.actions]
    return Task("lingua", ground.facts, ground.init, ground.goal, operators)


class PyperplanPlanner:
    """The default planner: pure Python, no subprocess."""

    name = "pyperplan"

    def solve(self, task: EncodedTask, *, optimal: bool = False,
              timeout: float | None = None,
              cancel: threading.Event | None = None) -> SearchResult:
        """Search with pyperplan; see the Planner protocol (`cancel` stops it like a timeout).

        Raises:
            BackendUnavailableError: when pyperplan is not installed.
            CapabilityError: for conditional effects or recursive derived predicates (the
                message says to use Fast Downward); quantified and disjunctive preconditions
                are expanded into conjunctive copies (see `lingua_pddl.adl`).
        """
        require_module("pyperplan", INSTALL)
        start = time.monotonic()
        deadline = None if timeout is None else start + timeout
        original = _same_step
        if not task.domain.is_conjunctive:  # formulas.py and adl.py only where needed
            from lingua_pddl.adl import expand_task

            expanded = expand_task(task)
            task, original = expanded.task, expanded.original
        try:
            ground = ground_task(task, deadline)
        except GroundingTimeout:
            return SearchResult(status=PlanStatus.TIMEOUT, planner=self.name,
                                reason=f"grounding did not finish in {timeout:g} s")
        stats: dict[str, float] = {"actions": len(ground.actions), "facts": len(ground.facts),
                                   "ground_s": time.monotonic() - start}
        if ground.unreachable:
            return SearchResult(status=PlanStatus.UNSOLVABLE, planner=self.name, stats=stats,
                                optimal=optimal, reason="goal not reachable even ignoring "
                                "delete effects")
        if ground.goal <= ground.init:
            return SearchResult(status=PlanStatus.PLANNED, planner=self.name, stats=stats,
                                optimal=True)
        never = SearchResult(status=PlanStatus.UNSOLVABLE, planner=self.name, stats=stats,
                             optimal=optimal, reason="goal facts that can never hold together")
        quick = optimal and task.unit_cost
        # Goal facts that are mutually exclusive make the search exhaust every state: a check
        # of a few milliseconds first, except where a quick plan comes first (see below).
        if not quick and is_small_enough(ground) and unreachable_goal_pair(ground) is not None:
            return never
        by_name = {a.name: a for a in ground.actions}
        ptask = pyperplan_task(ground)
        try:
            if optimal and not task.unit_cost:
                plan_names = _cost_astar(ptask, ground, deadline)
            else:
                from pyperplan.heuristics.lm_cut import LmCutHeuristic
                from pyperplan.heuristics.relaxation import hFFHeuristic
                from pyperplan.search import astar_search, greedy_best_first_search

                if optimal:
                    lmcut = LmCutHeuristic(ptask)
                    ops, calls = _certified_quick_plan(ptask, lmcut, deadline, cancel)
                    # No plan, or no proof that it is the shortest: the check, as above.
                    if (ops is _NOT_CERTIFIED or ops is None) and is_small_enough(ground) and \
                            unreachable_goal_pair(ground) is not None:
                        return never
                    if ops is _NOT_CERTIFIED:
                        h = _TimedHeuristic(lmcut, deadline, cancel)
                        ops = astar_search(ptask, h)
                        calls += h.calls
                else:
                    h = _TimedHeuristic(hFFHeuristic(ptask), deadline, cancel)
                    ops = greedy_best_first_search(ptask, h)
                    calls = h.calls
                stats["evaluations"] = calls
                plan_names = None if ops is None else [op.name for op in ops]
        except _Deadline:
            return SearchResult(status=PlanStatus.TIMEOUT, planner=self.name, stats=stats,
                                reason=f"search did not finish in {timeout:g} s")
        except RecursionError as e:  # pragma: no cover - engine failure, reported as a value
            return SearchResult(status=PlanStatus.ERROR, planner=self.name, reason=str(e))
        stats["total_s"] = time.monotonic() - start
        if plan_names is None:
            # Both searches expand every reachable state before giving up: a proof.
            return SearchResult(status=PlanStatus.UNSOLVABLE, planner=self.name, stats=stats,
                                optimal=optimal, reason="the search space is exhausted")
        actions = tuple(step for step in (original(by_name[n].capability, by_name[n].args)
                                          for n in plan_names) if step is not None)
        return SearchResult(status=PlanStatus.PLANNED, planner=self.name, actions=actions,
                            optimal=optimal, stats=stats)


def _same_step(name: str, args: tuple[str, ...]) -> tuple[str, tuple[str, ...]] | None:
    """A step of a conjunctive task is a step of the task itself."""
    return name, args


# `_certified_quick_plan` found no plan it can prove cheapest.
_NOT_CERTIFIED: Any = object()
# The greedy search of `_certified_quick_plan` gets this share of the time left (and at most
# QUICK_MAX_S): A*'s search is what the rest is for.
QUICK_SHARE = 0.1
QUICK_MAX_S = 0.25


def _certified_quick_plan(ptask: Any, lmcut: Any, deadline: float | None,
                          cancel: threading.Event | None) -> tuple[Any, int]:
    """A greedy plan with a proof that no plan is shorter (or _NOT_CERTIFIED), and the calls.

    The calls are the heuristic evaluations spent.

    LM-cut is admissible: no plan from the initial state has fewer steps than its value
    there. A greedy plan (h_FF, usually a handful of evaluations) of exactly that many steps
    is therefore optimal, and A* (dozens of LM-cut evaluations on a robot task) is not
    needed. The greedy search exhausting the state space is a proof of unsolvability like
    A*'s (returned as None).
    """
    from pyperplan.search.searchspace import make_root_node

    bound = lmcut(make_root_node(ptask.initial_state))
    if bound == float("inf"):
        return None, 1
    now = time.monotonic()
    budget = QUICK_MAX_S if deadline is None else min(QUICK_MAX_S,
                                                       QUICK_SHARE * (deadline - now))
    ff = _helpful_ff()(ptask)
    h = _TimedHeuristic(ff, now + budget, cancel)
    try:
        ops = _lazy_greedy(ptask, h, ff)
    except _Deadline:
        if cancel is not None and cancel.is_set():
            raise
        return _NOT_CERTIFIED, h.calls + 1
    if ops is None or len(ops) == bound:
        return ops, h.calls + 1
    return _NOT_CERTIFIED, h.calls + 1


@functools.cache
def _helpful_ff() -> type:
    """The h_FF class that keeps its relaxed plan (defined once pyperplan is imported)."""
    from pyperplan.heuristics.relaxation import hFFHeuristic

    class HelpfulFF(hFFHeuristic):  # type: ignore[misc]
        """h_FF that keeps its relaxed plan: the names of the actions in it."""

        relaxed_plan: set[str] | None = None

        def calc_goal_h(self, return_relaxed_plan: bool = False) -> Any:
            value, plan = super().calc_goal_h(True)
            self.relaxed_plan = plan
            return (value, plan) if return_relaxed_plan else value

    return HelpfulFF


def _lazy_greedy(ptask: Any, h: Callable[[Any], float], ff: Any) -> list[Any] | None:
    """Lazy greedy best-first search with helpful actions, as Fast Downward's lazy_greedy.

    A state is evaluated when it is taken from the queue, not when it is generated: its
    successors wait with their parent's value, those by an action of the parent's relaxed plan
    (helpful) first. On a robot task the search mostly walks the relaxed plan, one evaluation
    a step, where an eager search evaluates every successor. Returns the operators, or None
    when every reachable state was expanded without reaching the goal.
    """
    from pyperplan.search.searchspace import make_root_node

    init = ptask.initial_state
    if ptask.goal_reached(init):
        return []
    came: dict[Any, tuple[Any, Any] | None] = {init: None}  # each state is queued once
    tie = itertools.count()
    queue: list[tuple[float, int, int, Any]] = [(0.0, 0, next(tie), init)]
    while queue:
        state = heapq.heappop(queue)[3]
        value = h(make_root_node(state))
        if value == float("inf"):
            continue
        helpful = ff.relaxed_plan or ()
        for op, successor in ptask.get_successor_states(state):
            if successor in came:
                continue
            came[successor] = (state, op)
            if ptask.goal_reached(successor):
                plan = []
                at: Any = successor
                while (step := came[at]) is not None:
                    at, action = step
                    plan.append(action)
                return plan[::-1]
            heapq.heappush(queue, (value, 0 if op.name in helpful else 1, next(tie), successor))
    return None


def _cost_astar(ptask: Any, ground: GroundTask, deadline: float | None) -> list[str] | None:
    """A* on action costs. h = max(0, LM-cut(unit) - checkpoints left) * cheapest real cost.

    LM-cut on unit costs bounds the number of steps from below; every plan still needs each
    checkpoint left (cost 0), so the remaining real steps are at least h_unit - checkpoints,
    and each costs at least the cheapest real action: the product never overestimates.
    """
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.search.searchspace import make_root_node

    checkpoint_facts = {f for f in ground.facts if f.startswith(f"({STAGE_FACT.format('')}")}
    real_costs = [a.cost for a in ground.actions if not a.capability.startswith("lingua-stage")]
    cheapest = min(real_costs) if real_costs else 0.0
    lmcut = LmCutHeuristic(ptask)
    action_of: dict[str, GroundAction] = {a.name: a for a in ground.actions}

    def h(state: frozenset[str]) -> float:
        if deadline is not None and time.monotonic() > deadline:
            raise _Deadline
        if cheapest == 0:
            return 0.0
        unit = float(lmcut(make_root_node(state)))
        if unit == float("inf"):
            return unit
        left = sum(1 for f in checkpoint_facts if f not in state)
        return max(0.0, unit - left) * cheapest

    tie = itertools.count()
    init = ground.init
    best_g: dict[frozenset[str], float] = {init: 0.0}
    parent: dict[frozenset[str], tuple[frozenset[str], str]] = {}
    h0 = h(init)
    if h0 == float("inf"):
        return None
    heap: list[tuple[float, float, int, frozenset[str]]] = [(h0, h0, next(tie), init)]
    while heap:
        _, _, _, state = heapq.heappop(heap)
        g = best_g[state]
        if ground.goal <= state:
            names: list[str] = []
            while state in parent:
                state, name = parent[state]
                names.append(name)
            return names[::-1]
        for op, succ in ptask.get_successor_states(state):
            g2 = g + action_of[op.name].cost
            if g2 < best_g.get(succ, float("inf")):
                hs = h(succ)
                if hs == float("inf"):
                    continue
                best_g[succ] = g2
                parent[succ] = (state, op.name)
                heapq.heappush(heap, (g2 + hs, hs, next(tie), succ))
    return None
