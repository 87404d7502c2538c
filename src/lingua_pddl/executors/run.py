# SPDX-License-Identifier: MIT
"""Running a validated plan: re-check each step on the observed world, then recover.

Before each step its preconditions are checked against the observed state; a step whose
preconditions no longer hold is never started. A failed step is retried (per-capability count
and backoff), then the planner replans from the observed state to the goal stages not reached
yet (within a replan budget for the whole run), then a fallback capability runs, then the run
aborts. Every decision is an event.
"""

from __future__ import annotations

import itertools
import logging
import threading
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from lingua_pddl.errors import CapabilityError
from lingua_pddl.executors.base import (
    EventKind,
    ExecutionEvent,
    ExecutionReport,
    ExecutionStatus,
    Executor,
    StepOutcome,
)
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.plan import Step
from lingua_pddl.settings import OPTIMAL_FIRST
from lingua_pddl.task import PlanningTask
from lingua_pddl.validation import (
    StageTracker,
    apply_step,
    bind_step,
    broken_constraint,
    ground_atom,
    never_deleted,
    violated_precondition,
)
from lingua_pddl.world import resolve_atom, world_objects

logger = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True, kw_only=True)
class StepPolicy:
    """How one capability is run: its timeout, and how often and how slowly it is retried."""

    timeout: float = 30.0
    retries: int = 1
    backoff: float = 0.0  # seconds before the first retry; doubled for each next one


@dataclass(frozen=True, slots=True, kw_only=True)
class RecoveryPolicy:
    """Recovery for a whole run: step policies, the replan budget and the fallback."""

    default: StepPolicy = StepPolicy()
    capabilities: Mapping[str, StepPolicy] = field(default_factory=dict)
    replan_budget: int = 3
    fallback: str | None = None  # a capability to run when replanning cannot help

    def for_capability(self, name: str) -> StepPolicy:
        """The policy of one capability (its own, else the default)."""
        return self.capabilities.get(name, self.default)


Subscriber = Callable[[ExecutionEvent], None]
Confirm = Callable[[Step], bool]
Replanner = Callable[[PlanningTask], "tuple[Step, ...] | str"]


def apply_observed(state: frozenset[Atom], observed: Iterable[Literal]) -> frozenset[Atom]:
    """Facts a robot reported override what the state says about them (and nothing else)."""
    out = set(state)
    for lit in observed:
        if lit.positive:
            out.add(lit.atom)
        else:
            out.discard(lit.atom)
    return frozenset(out)


def _planner_replan(planner: str, timeout: float | None) -> Replanner:
    def replan(task: PlanningTask) -> tuple[Step, ...] | str:
        from lingua_pddl.pipeline import find_plan

        result = find_plan(task, planner=planner, timeout=timeout, optimal_first=OPTIMAL_FIRST)
        return result.steps if result.planned else (result.reason or result.status.value)

    return replan


class _Run:
    """The state of one run; `execute_plan` drives it."""

    def __init__(self, task: PlanningTask, executor: Executor, policy: RecoveryPolicy,
                 subscribers: Iterable[Subscriber], cancel: threading.Event,
                 confirm: Confirm | None, replan: Replanner,
                 sleep: Callable[[float], bool]) -> None:
        self.task = task
        self.domain = task.domain
        self.executor = executor
        self.policy = policy
        self.subscribers = list(subscribers)
        self.cancel = cancel
        self.confirm = confirm
        self.replan = replan
        self.sleep = sleep
        self.objects = world_objects(task.domain, task.world)
        self.state = frozenset(task.world.facts)
        self.tracker = StageTracker(task.stages, self.state, task.repeated,
                                    never_deleted(task.domain) if task.repeated else frozenset())
        self.events: list[ExecutionEvent] = []
        self.replans = 0
        self.ids = (f"p{n}" for n in itertools.count(1))
        self.plan_id = next(self.ids)
        self.applied = 0  # steps applied so far, over all plans (the tracker's clock)

    def emit(self, kind: EventKind, **fields: object) -> None:
        event = ExecutionEvent(kind=kind, plan_id=self.plan_id, **fields)  # type: ignore[arg-type]
        self.events.append(event)
        for subscriber in self.subscribers:
            subscriber(event)

    def report(self, status: ExecutionStatus, reason: str = "",
               stopped_at: int | None = None) -> ExecutionReport:
        kind = {ExecutionStatus.COMPLETED: EventKind.COMPLETED,
                ExecutionStatus.FAILED: EventKind.FAILED,
                ExecutionStatus.CANCELLED: EventKind.CANCELLED}[status]
        self.emit(kind, error=reason, step_index=stopped_at)
        return ExecutionReport(status=status, events=tuple(self.events), replans=self.replans,
                               final_facts=frozenset(self.state), reason=reason,
                               stopped_at=stopped_at)

    def observe(self, outcome: StepOutcome) -> None:
        checked = []
        for lit in outcome.observed:
            try:
                atom = resolve_atom(self.domain, self.task.world, lit.atom, where="observed fact",
                                    objects=self.objects)
            except CapabilityError as e:
                logger.warning("ignoring an observed fact: %s", e)
                continue
            checked.append(Literal(atom, lit.positive))
        self.state = apply_observed(self.state, checked)

    def new_plan(self, why: str) -> tuple[Step, ...] | None:
        """Replan to the stages not reached yet; None when the budget or the planner says no."""
        if self.replans >= self.policy.replan_budget:
            return None
        self.replans += 1
        world = self.task.world.with_facts(self.state)
        left = self.tracker.remaining()
        constraints = self.task.constraints.after(len(self.tracker.reached)).lasting(len(left))
        task = PlanningTask(domain=self.domain, world=world, stages=left,
                            full_domain=self.task.full_domain, constraints=constraints,
                            repeated=self.tracker.remaining_repeated())
        steps = self.replan(task)
        self.plan_id = next(self.ids)
        if isinstance(steps, str):
            self.emit(EventKind.REPLANNING, error=f"{why}; no new plan: {steps}")
            return None
        self.emit(EventKind.REPLANNING, error=why, plan=steps)
        return steps

    def run(self, steps: tuple[Step, ...]) -> ExecutionReport:
        self.emit(EventKind.PLAN_STARTED, plan=steps)
        fallback_used = False
        in_fallback = False
        i = 0
        attempts = 0
        while True:
            if self.cancel.is_set():
                return self.report(ExecutionStatus.CANCELLED, "cancelled", i + 1)
            if i >= len(steps):
                if in_fallback:
                    return self.report(ExecutionStatus.FAILED, "goal not reached; the fallback "
                                       f"{self.policy.fallback} ran")
                if self.tracker.done:
                    return self.report(ExecutionStatus.COMPLETED)
                _, why = self.tracker.missing(self.state)
                new = self.new_plan(f"the plan ended but {why}")
                if new is None:
                    return self.report(ExecutionStatus.FAILED, f"the plan ended but {why}")
                steps, i, attempts = new, 0, 0
                continue
            step = steps[i]
            cap = self.domain.capability(step.capability)
            error = ""
            binding: dict[str, str] = {}
            try:
                binding = bind_step(self.domain, self.objects, self.state, step)
            except CapabilityError as e:
                error = e.detail
            if cap is not None and not error:
                violated = violated_precondition(cap, binding, self.state)
                if violated is not None:
                    error = f"precondition {violated} does not hold in the observed state"
                else:
                    # A prohibition holds for every step, a fallback's and a replan's too.
                    broken = broken_constraint(self.task.constraints, cap, binding, step.args,
                                               self.state, reached=len(self.tracker.reached))
                    if broken is not None:
                        error = f"not started: {broken}"
            if error or cap is None:
                self.emit(EventKind.STEP_FAILED, step_index=i + 1, capability=step.capability,
                          args=step.args, error=error or "unknown capability")
                outcome: StepOutcome | None = None
            else:
                if cap.requires_confirmation and self.confirm is not None and \
                        not self.confirm(step):
                    return self.report(ExecutionStatus.CANCELLED,
                                       f"{step.capability} was not confirmed", i + 1)
                step_policy = self.policy.for_capability(cap.name)
                self.emit(EventKind.STEP_STARTED, step_index=i + 1, capability=cap.name,
                          args=step.args, attempt=attempts + 1)
                index = i + 1

                def progress(text: str, index: int = index, name: str = cap.name) -> None:
                    self.emit(EventKind.STEP_PROGRESS, step_index=index, capability=name,
                              error=text)

                outcome = self.executor.run_step(step, timeout=step_policy.timeout,
                                                 cancel=self.cancel, progress=progress)
                if outcome.cancelled or self.cancel.is_set():
                    self.observe(outcome)
                    return self.report(ExecutionStatus.CANCELLED,
                                       f"cancelled during {cap.name}", i + 1)
                if outcome.success:
                    before = self.state
                    self.state = apply_step(cap, binding, self.state)
                    self.observe(outcome)
                    self.applied += 1
                    self.tracker.step(before, self.state, self.applied, added={
                        ground_atom(a, binding) for a in cap.add_effects})
                    self.emit(EventKind.STEP_SUCCEEDED, step_index=i + 1, capability=cap.name,
                              args=step.args)
                    i, attempts = i + 1, 0
                    continue
                self.observe(outcome)
                kind = EventKind.STEP_TIMED_OUT if outcome.timed_out else EventKind.STEP_FAILED
                self.emit(kind, step_index=i + 1, capability=cap.name, args=step.args,
                          error=outcome.error)
                attempts += 1
                if attempts <= step_policy.retries:
                    wait = step_policy.backoff * 2 ** (attempts - 1)
                    self.emit(EventKind.RETRYING, step_index=i + 1, capability=cap.name,
                              args=step.args, attempt=attempts + 1,
                              error=f"retry {attempts} of {step_policy.retries}"
                              + (f" in {wait:g} s" if wait else ""))
                    if wait and self.sleep(wait):
                        return self.report(ExecutionStatus.CANCELLED, "cancelled", i + 1)
                    continue
            why = (outcome.error if outcome is not None else error) or "the step failed"
            if in_fallback:
                return self.report(ExecutionStatus.FAILED, f"the fallback failed: {why}", i + 1)
            new = self.new_plan(f"{step.capability} failed: {why}")
            if new is not None:
                steps, i, attempts = new, 0, 0
                continue
            if self.policy.fallback and not fallback_used:
                fallback_used = True
                fallback = self._fallback_steps()
                if fallback:
                    self.plan_id = next(self.ids)
                    self.emit(EventKind.FALLBACK, capability=self.policy.fallback, plan=fallback,
                              error=f"after: {why}")
                    steps, i, attempts, in_fallback = fallback, 0, 0, True
                    continue
            budget = f" (replan budget {self.policy.replan_budget} used)" \
                if self.replans >= self.policy.replan_budget else ""
            return self.report(ExecutionStatus.FAILED, f"{step.capability} failed: {why}"
                               f"{budget}", i + 1)

    def _fallback_steps(self) -> tuple[Step, ...]:
        from lingua_pddl.pipeline import chain

        assert self.policy.fallback is not None
        result = chain(self.domain, self.task.world.with_facts(self.state), self.policy.fallback)
        return result.steps if result.planned else ()


def check_executable(task: PlanningTask) -> None:
    """Refuse to run a plan whose domain the executors cannot re-check step by step.

    Raises:
        CapabilityError: when the domain uses precondition formulas, conditional effects or
            derived predicates (PDDL beyond the conjunctive fragment; cost functions are fine).
    """
    domain = task.full_domain or task.domain
    if domain.derived or any(c.condition is not None or c.conditional_effects
                             for c in domain.capabilities):
        raise CapabilityError(f"domain {domain.name!r} uses PDDL beyond conjunctive "
                              "preconditions and effects (formulas, conditional effects or "
                              "derived predicates), which execution does not re-check step "
                              "by step", item=domain.name,
                              fix="plan without --execute, or validate the plan with "
                              "lingua-plan validate")


def execute_plan(task: PlanningTask, steps: tuple[Step, ...], executor: Executor, *,
                 policy: RecoveryPolicy | None = None,
                 subscribers: Iterable[Subscriber] = (), cancel: threading.Event | None = None,
                 confirm: Confirm | None = None, planner: str = "auto",
                 planner_timeout: float | None = 30.0,
                 replan: Replanner | None = None) -> ExecutionReport:
    """Run a validated plan with an executor, re-checking and recovering as the policy says.

    Args:
        task: what the plan is for (domain, the world it starts in, goal stages).
        steps: the plan.
        executor: runs each step.
        policy: retries, timeouts, replan budget, fallback.
        subscribers: called with every event as it happens.
        cancel: set it (from any thread) to cancel the run, also in the middle of a step.
        confirm: asked before capabilities that require confirmation; False cancels the run.
        planner: the planner for replanning.
        planner_timeout: seconds for each replan.
        replan: replaces the planner (tests).

    Returns:
        ExecutionReport: completed, failed (with the reason and what was tried) or cancelled.

    Raises:
        CapabilityError: for a domain beyond the conjunctive fragment (quantified or
            disjunctive conditions, conditional effects, derived predicates), which the
            step-by-step re-checking does not simulate.
    """
    check_executable(task)
    cancel = cancel or threading.Event()
    run = _Run(task, executor, policy or RecoveryPolicy(), subscribers, cancel, confirm,
               replan or _planner_replan(planner, planner_timeout), cancel.wait)
    return run.run(tuple(steps))


def dry_run(task: PlanningTask, steps: tuple[Step, ...]) -> ExecutionReport:
    """Validate and simulate a plan without touching the robot."""
    from lingua_pddl.executors.simulated import SimulatedExecutor

    return execute_plan(task, steps, SimulatedExecutor(),
                        policy=RecoveryPolicy(replan_budget=0, default=StepPolicy(retries=0)))

