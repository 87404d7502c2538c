# SPDX-License-Identifier: MIT
"""One robot's conversation: instructions or goals in, validated plans out, the context kept.

A `Session` is what every front end drives (the command line's `plan` and `chat`, the ROS
planning node): it interprets an instruction with the settings' backend, plans, validates, and
carries the dialogue over from one turn to the next (the world after the last plan, what was
mentioned, where the robot stood before it moved: "put it down", "go back"). Observed facts
replace the simulated ones; a robot that registers capabilities changes the domain. A plan runs
through an executor with the recovery policy, one run at a time; the world it leaves is the
session's world.

    session = Session(domain, world, PlanSettings(planner="pyperplan"))
    first = session.instruct("go to the kitchen and pick up the cup")
    second = session.instruct("go back")   # knows where the robot was
"""

from __future__ import annotations

import dataclasses
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING

from lingua_pddl.errors import CapabilityError, RunningError
from lingua_pddl.settings import PlanSettings

if TYPE_CHECKING:
    from lingua_pddl.constraints import Constraints
    from lingua_pddl.domain import Domain
    from lingua_pddl.executors import ExecutionEvent, ExecutionReport, Executor, RecoveryPolicy
    from lingua_pddl.facts import Atom, Literal
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.goals.interpreter import Interpreter
    from lingua_pddl.pipeline import InstructionResult
    from lingua_pddl.plan import Step
    from lingua_pddl.task import PlanningTask
    from lingua_pddl.world import World


class Session:
    """A conversation with one robot over a domain and its world.

    With `dialogue=False` every instruction stands alone on the world given (a one-shot
    command): nothing is carried over, which also saves the work of doing so.
    """

    def __init__(self, domain: Domain, world: World, settings: PlanSettings | None = None,
                 *, dialogue: bool = True) -> None:
        self.domain = domain
        self.settings = settings or PlanSettings()
        self._world = world
        self._context: DialogueContext | None = None
        if dialogue:
            from lingua_pddl.goals.context import DialogueContext

            self._context = DialogueContext(world=world)
        self._lock = threading.Lock()
        self._running = False
        self._observed = 0  # observations so far: a plan made before the last one is stale
        # The interpreters of this conversation by backend name, built on first use and kept:
        # what they build per domain and world (the rules' object index, a loaded model) is
        # built once, not per instruction.
        self._interpreters: dict[str, Interpreter] = {}

    def interpreter(self, backend: str | None = None) -> Interpreter:
        """The interpreter of the settings' backend (or of `backend`), kept by the session.

        Raises:
            BackendUnavailableError: for an unknown backend name.
        """
        from lingua_pddl.goals.interpreter import make_interpreter

        name = backend or self.settings.backend
        found = self._interpreters.get(name)
        if found is None:
            s = self.settings
            found = self._interpreters[name] = make_interpreter(name, s.backend_options,
                                                                repairs=s.repairs)
        return found

    @property
    def world(self) -> World:
        """The world the next instruction is planned on (after the last plan, in a dialogue)."""
        return self._context.world if self._context is not None else self._world

    @property
    def observed_world(self) -> World:
        """The world as last observed (or given): where a run starts, whatever was planned."""
        return self._world

    @property
    def context(self) -> DialogueContext | None:
        """The dialogue context (None without a dialogue); read it, the session writes it."""
        return self._context

    def observe(self, world: World | None = None, *, facts: Iterable[Atom] | None = None,
                domain: Domain | None = None) -> None:
        """Take what the robot reports now; it replaces what the last plan predicted.

        A new world, or the facts true now, or a new domain (capabilities registered).
        """
        if domain is not None:
            self.domain = domain
        if world is None and facts is not None:
            world = self.world.with_facts(facts)
        if world is not None:
            with self._lock:
                self._observed += 1
                self._world = world
                if self._context is not None:
                    self._context.world = world

    def instruct(self, text: str, *, timeout: float | None = None,
                 optimal: bool | None = None, tags: Sequence[str] | None = None,
                 backend: str | None = None,
                 constraints: Constraints | None = None) -> InstructionResult:
        """Interpret `text`, plan for it and validate the plan; carry the dialogue over.

        `timeout`, `optimal`, `tags` and `backend` override the settings for this instruction;
        `constraints` are prohibitions for it besides the settings' and the words' own.

        Raises:
            CapabilityError: for bad options (a tag filter that leaves nothing, ...).
            BackendUnavailableError: when the planner or backend is not installed or reachable.
            BackendError: when a model backend keeps failing.
        """
        from lingua_pddl.pipeline import plan_from_text

        s = self.settings
        observed = self._observed
        outcome = plan_from_text(
            text, self.domain, self.world, context=self._context,
            tags=tuple(s.tags if tags is None else tags), match_all=s.match_all,
            planner=s.planner, optimal=s.optimal if optimal is None else optimal,
            timeout=s.timeout if timeout is None else timeout, optimal_first=s.optimal_first,
            constraints=s.constraints.merged(constraints) if constraints else s.constraints,
            interpreter=self.interpreter(backend))
        if self._context is not None:
            for name in outcome.spec.mentioned:
                self._context.mention(name)
        self._carry_over(outcome, observed)
        return outcome

    def plan_goals(self, stages: Sequence[Sequence[Literal]], *, timeout: float | None = None,
                   optimal: bool | None = None, tags: Sequence[str] | None = None,
                   constraints: Constraints | None = None) -> InstructionResult:
        """Plan for goal stages (facts, in order) and validate the plan; carry the world over.

        `constraints` are prohibitions besides the settings' (no stages and some prohibitions:
        a plan of zero steps).

        Raises:
            CapabilityError: for a goal the domain cannot state, or bad options.
            BackendUnavailableError: when the planner is not installed.
        """
        from lingua_pddl.goals.spec import GoalSpec, GoalStatus
        from lingua_pddl.pipeline import InstructionResult, find_plan
        from lingua_pddl.task import make_task

        s = self.settings
        observed = self._observed
        task = make_task(self.domain, self.world, tuple(tuple(stage) for stage in stages),
                         tags=tuple(s.tags if tags is None else tags), match_all=s.match_all,
                         constraints=s.constraints.merged(constraints) if constraints
                         else s.constraints)
        result = find_plan(task, planner=s.planner,
                           optimal=s.optimal if optimal is None else optimal,
                           timeout=s.timeout if timeout is None else timeout,
                           optimal_first=s.optimal_first)
        outcome = InstructionResult(spec=GoalSpec(status=GoalStatus.PLANNED, stages=task.stages,
                                                  constraints=task.constraints),
                                    task=task, plan=result)
        self._carry_over(outcome, observed)
        return outcome

    @property
    def running(self) -> bool:
        """True while a plan of this session is being executed."""
        return self._running

    def execute(self, outcome: InstructionResult, executor: Executor, *,
                policy: RecoveryPolicy | None = None,
                subscribers: Iterable[Callable[[ExecutionEvent], None]] = (),
                cancel: threading.Event | None = None,
                confirm: Callable[[Step], bool] | None = None) -> ExecutionReport:
        """Run the outcome's plan; the world it ends in becomes the session's world.

        Each step is re-checked against the observed state, retried and replanned as `policy`
        says. Set `cancel` (from any thread) to stop the run, also in the middle of a step.

        Raises:
            CapabilityError: when the outcome has no plan, when a run of this session is still
                going, or for a domain the step-by-step re-checking cannot simulate.
        """
        self._claim(outcome)
        try:
            return self._run(outcome, executor, policy=policy, subscribers=subscribers,
                             cancel=cancel, confirm=confirm)
        finally:
            self._release()

    def start(self, outcome: InstructionResult, executor: Executor, *,
              policy: RecoveryPolicy | None = None,
              subscribers: Iterable[Callable[[ExecutionEvent], None]] = (),
              confirm: Callable[[Step], bool] | None = None) -> Run:
        """Run the outcome's plan in a thread of its own (see `execute`); returns its handle.

        Raises:
            CapabilityError: as `execute` does, before the thread starts.
        """
        self._claim(outcome)  # before the thread: a second start is refused at once
        run = Run()

        def work() -> None:
            try:
                run.report = self._run(outcome, executor, policy=policy,
                                       subscribers=subscribers, cancel=run.cancel_event,
                                       confirm=confirm)
            except Exception as e:  # reported on the handle; the thread must not die silently
                run.error = e
            finally:
                self._release()
                run.finished.set()

        threading.Thread(target=work, name="lingua-pddl-run", daemon=True).start()
        return run

    def _claim(self, outcome: InstructionResult) -> None:
        plan, task = outcome.plan, outcome.task
        if plan is None or not plan.planned or task is None:
            raise CapabilityError("there is no plan to execute",
                                  fix="execute an instruction or goal that was planned")
        with self._lock:
            if self._running:
                raise RunningError("a plan is still running",
                                   fix="wait for it to end, or cancel it")
            self._running = True

    def _release(self) -> None:
        with self._lock:
            self._running = False

    def _run(self, outcome: InstructionResult, executor: Executor, *,
             policy: RecoveryPolicy | None,
             subscribers: Iterable[Callable[[ExecutionEvent], None]],
             cancel: threading.Event | None,
             confirm: Callable[[Step], bool] | None) -> ExecutionReport:
        from lingua_pddl.executors import execute_plan

        assert outcome.task is not None and outcome.plan is not None  # checked by _claim
        task, steps = outcome.task, outcome.plan.steps
        observed = self._world.facts
        if set(task.world.facts) != set(observed):
            task, steps = self._rebased(task, steps, observed)
        report = execute_plan(task, steps, executor, policy=policy,
                              subscribers=subscribers, cancel=cancel, confirm=confirm,
                              planner=self.settings.planner,
                              planner_timeout=self.settings.timeout)
        self.observe(facts=report.final_facts)
        return report

    def _rebased(self, task: PlanningTask, steps: tuple[Step, ...], observed: Iterable[Atom]
                 ) -> tuple[PlanningTask, tuple[Step, ...]]:
        """A plan made on a world the robot is not in, for the world it was observed in.

        A later turn of a dialogue is planned on the world the last plan predicted; run before
        (or without) that plan, it starts from what was observed. The whole plan is checked
        there first; one that does not hold is planned again, before anything moves.
        """
        from lingua_pddl.pipeline import find_plan, validate_task_plan

        task = dataclasses.replace(task, world=task.world.with_facts(observed))
        if validate_task_plan(task, steps).valid:
            return task, steps
        s = self.settings
        result = find_plan(task, planner=s.planner, timeout=s.timeout,
                           optimal=s.optimal, optimal_first=s.optimal_first)
        # No plan from here: the old one runs, refused at its first step that cannot start.
        return task, result.steps if result.planned else steps

    def _carry_over(self, outcome: InstructionResult, observed: int) -> None:
        """After a planned turn: the simulated world, and where the robot stood before.

        `observed` is the count of observations when planning began: when the robot reported
        its world meanwhile (a run ended), the plan's prediction from before is not kept.
        """
        context = self._context
        plan = outcome.plan
        if context is None or plan is None or not plan.planned or plan.validation is None:
            return
        from lingua_pddl.goals.scene import vocabulary_of
        from lingua_pddl.goals.vocabulary import robot_location

        vocab = vocabulary_of(self.domain)
        with self._lock:
            if observed != self._observed:
                return
            before = robot_location(vocab, context.world.facts)
            context.world = context.world.with_facts(plan.validation.states[-1])
            after = robot_location(vocab, context.world.facts)
            if before is not None and after != before:
                context.previous_location = before


class Run:
    """A plan running in its own thread (`Session.start`): cancel it, wait for its report."""

    def __init__(self) -> None:
        self.cancel_event = threading.Event()
        self.finished = threading.Event()
        self.report: ExecutionReport | None = None
        self.error: Exception | None = None

    def cancel(self) -> None:
        """Ask the run to stop (also in the middle of a step); it ends as cancelled."""
        self.cancel_event.set()

    def wait(self, timeout: float | None = None) -> ExecutionReport | None:
        """The report once the run has ended (None if `timeout` passed first).

        Raises:
            Exception: what the run raised, if it failed with an error instead of a report.
        """
        # Wait on an event in short slices, not Thread.join: Ctrl-C reaches the caller at once.
        deadline = None if timeout is None else time.monotonic() + timeout
        while not self.finished.wait(0.1):
            if deadline is not None and time.monotonic() >= deadline:
                return None
        if self.error is not None:
            raise self.error
        return self.report


def time_left(timeout: float, started: float) -> float:
    """What is left of `timeout` seconds counted from `started` (at least 0.1 s)."""
    return max(0.1, timeout - (time.monotonic() - started))
