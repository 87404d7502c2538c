# SPDX-License-Identifier: MIT
"""The server's state: one robot's session, the plans made in it, its runs, the event fan-out.

Every client of a server sees the same hub: one robot's world and conversation. `Hub` holds
what every robot has (the plans kept for execution and history, the executions with their
events, the open event streams); `SessionHub` drives a `Session` in this process (the
simulated robot, Python executors), `ros_hub.RosHub` the planning node of a ROS 2 robot.
Requests arrive on worker threads and use the robot in turn; runs go on their own thread,
and their events reach every stream (`subscribe`) without waiting for slow readers.
"""

from __future__ import annotations

import abc
import asyncio
import contextlib
import itertools
import logging
import threading
import uuid
from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from typing_extensions import override

from lingua_pddl import contract, options
from lingua_pddl.errors import CapabilityError, RunningError
from lingua_pddl.server import views

if TYPE_CHECKING:
    from lingua_pddl.constraints import Constraints
    from lingua_pddl.executors import ExecutionEvent, Executor, RecoveryPolicy
    from lingua_pddl.pipeline import InstructionResult
    from lingua_pddl.session import Run, Session
    from lingua_pddl.world import World

logger = logging.getLogger(__name__)

MAX_PLANS = 200  # plans kept for execution and history (the oldest are forgotten)
MAX_EXECUTIONS = 50
QUEUE_LIMIT = 10_000  # events waiting for one slow stream before it drops the rest

# (name of the SSE event or None for an executor event, its JSON object)
Message = tuple[str | None, dict[str, Any]]
ExecutorFactory = Callable[[dict[str, int]], "Executor"]


class NotFound(LookupError):
    """No plan or execution with that id."""


class Busy(RuntimeError):
    """An execution is running: a robot runs one plan at a time."""


@dataclass
class Execution:
    """One run of a plan, as the API shows it (`plan_id` None: started by another client)."""

    id: str
    plan_id: str | None
    run: Run | None = None  # a run in this process, set as it starts
    events: list[dict[str, Any]] = field(default_factory=list)
    status: str = "running"
    reason: str | None = None
    replans: int = 0
    final_state: list[str] = field(default_factory=list)
    ended: threading.Event = field(default_factory=threading.Event)  # its end is written
    announced: bool = False  # its start was sent to the streams
    announce_lock: threading.Lock = field(default_factory=threading.Lock)

    def to_json(self) -> dict[str, Any]:
        """The execution object of the API."""
        return {"id": self.id, "plan_id": self.plan_id, "status": self.status,
                "reason": self.reason, "events": list(self.events), "replans": self.replans,
                "final_state": list(self.final_state)}


class _Stream:
    """One open event stream: its loop and queue (messages are put from any thread)."""

    def __init__(self, loop: asyncio.AbstractEventLoop) -> None:
        self.loop = loop
        self.queue: asyncio.Queue[Message | None] = asyncio.Queue()
        self.closed = False  # its end (None) is queued

    def put(self, message: Message | None) -> None:
        if self.closed:
            return
        if message is not None and self.queue.qsize() >= QUEUE_LIMIT:
            # A reader this far behind has lost the thread: end its stream (it reconnects and
            # reads the state afresh) rather than drop events it would never know it missed.
            while not self.queue.empty():
                self.queue.get_nowait()
            message = None
        if message is None:
            self.closed = True
        self.queue.put_nowait(message)


class Hub(abc.ABC):
    """What every robot behind the API has: plans, executions, streams. See the subclasses.

    `_lock` guards the plans and executions and is held only to read or change them, never
    across planning or I/O: a run's events, a cancel and the readers never wait for a plan.
    """

    def __init__(self) -> None:
        self._lock = threading.RLock()
        self._world_lock = threading.Lock()  # world versions go out in order
        self._plans: OrderedDict[str, tuple[dict[str, Any], InstructionResult | None]] = (
            OrderedDict())
        self._executions: OrderedDict[str, Execution] = OrderedDict()
        self._streams: set[_Stream] = set()
        self._streams_lock = threading.Lock()
        self._world_version = itertools.count(1)
        self.world_version = 0

    # -- what each robot answers (the subclasses) ------------------------------------------------

    @abc.abstractmethod
    def domain_json(self) -> dict[str, Any]:
        """`GET /api/domain`."""

    @abc.abstractmethod
    def world_json(self) -> dict[str, Any]:
        """`GET /api/world`: the objects, the observed facts, the planned ones."""

    @abc.abstractmethod
    def plan_text(self, text: str, constraints: Constraints | None = None) -> dict[str, Any]:
        """Interpret and plan an instruction in the robot's dialogue (with prohibitions)."""

    @abc.abstractmethod
    def plan_goals(self, goals: Sequence[str], constraints: Constraints | None = None
                   ) -> dict[str, Any]:
        """Plan for goal stages given as fact text (`"f1, f2"` a stage), with prohibitions.

        No stages and some prohibitions: a plan of zero steps.
        """

    @abc.abstractmethod
    def observe(self, facts: Sequence[str]) -> dict[str, Any]:
        """Facts the robot observed: they replace the world's facts; the world object."""

    @abc.abstractmethod
    def execute(self, plan_id: str, fail: dict[str, int] | None = None) -> dict[str, Any]:
        """Start running a plan; refused (Busy) while another run goes on."""

    @abc.abstractmethod
    def cancel(self, execution_id: str) -> dict[str, Any]:
        """Stop a run (in the middle of a step too); answers once it has stopped."""

    def plan_pddl(self, plan_id: str) -> dict[str, Any]:
        """The plan's task as PDDL: the domain, the problem and what the symbols stand for."""
        outcome = self._plan(plan_id)[1]
        if outcome is None or outcome.task is None:
            raise CapabilityError(f"plan {plan_id} has no task here to export",
                                  fix="export a plan made by this server whose status is "
                                  "planned or unsolvable, or use lingua-plan export")
        from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
        from lingua_pddl.task import encode_task

        encoded = encode_task(outcome.task)
        return {"domain": write_domain_pddl(encoded), "problem": write_problem_pddl(encoded),
                "names": contract.name_map_json(encoded)}

    @abc.abstractmethod
    def check_fail(self, fail: dict[str, int]) -> dict[str, int]:
        """Check failures to inject (`{"capability": N}`) against the domain's capabilities."""

    # -- plans and executions --------------------------------------------------------------------

    def plans_json(self) -> list[dict[str, Any]]:
        """Every plan kept, oldest first."""
        with self._lock:
            return [obj for obj, _ in self._plans.values()]

    def plan_json(self, plan_id: str) -> dict[str, Any]:
        """One plan object."""
        return self._plan(plan_id)[0]

    def executions_json(self) -> list[dict[str, Any]]:
        """Every run kept, oldest first (a page opened late shows the last)."""
        with self._lock:
            return [e.to_json() for e in self._executions.values()]

    def execution_json(self, execution_id: str) -> dict[str, Any]:
        """One execution object."""
        execution = self._find(execution_id)
        with self._lock:
            return execution.to_json()

    def _find(self, execution_id: str) -> Execution:
        with self._lock:
            execution = self._executions.get(execution_id)
        if execution is None:
            raise NotFound(f"no execution {execution_id!r}")
        return execution

    def _keep(self, obj: dict[str, Any], outcome: InstructionResult | None) -> dict[str, Any]:
        """Keep a plan object (with a fresh id) for execution and history; tell the streams."""
        obj["id"] = uuid.uuid4().hex[:12]
        with self._lock:
            self._plans[obj["id"]] = (obj, outcome)
            while len(self._plans) > MAX_PLANS:
                self._plans.popitem(last=False)
        self.publish(("plan", obj))
        return obj

    def _plan(self, plan_id: str) -> tuple[dict[str, Any], InstructionResult | None]:
        with self._lock:
            found = self._plans.get(plan_id)
        if found is None:
            raise NotFound(f"no plan {plan_id!r}")
        return found

    def _planned(self, plan_id: str) -> dict[str, Any]:
        obj = self._plan(plan_id)[0]
        if obj["status"] != "planned":
            raise CapabilityError(f"plan {plan_id} is {obj['status']}, not planned",
                                  fix="execute a plan whose status is planned")
        return obj

    def _stop_if_asked(self, obj: dict[str, Any]) -> None:
        """"stop", "halt", "cancel": the running plan stops."""
        if obj["status"] == "stop":
            for execution in self._running():
                self.cancel(execution.id)

    def _add_execution(self, execution: Execution) -> None:
        with self._lock:
            self._executions[execution.id] = execution
            while len(self._executions) > MAX_EXECUTIONS:
                oldest = next(iter(self._executions))
                if self._executions[oldest].status == "running":
                    break
                del self._executions[oldest]

    def _running(self) -> list[Execution]:
        with self._lock:
            return [e for e in self._executions.values() if e.status == "running"]

    def _announce(self, execution: Execution) -> None:
        """Send the execution's start to the streams once, before any of its events."""
        with execution.announce_lock:
            if not execution.announced:
                execution.announced = True
                self.publish(("execution", execution.to_json()))

    def _event(self, execution: Execution, obj: dict[str, Any]) -> None:
        """One executor event of a run: kept with it, and sent to the streams."""
        obj["execution"] = execution.id
        self._announce(execution)
        with self._lock:
            execution.events.append(obj)
        self.publish((None, obj))

    def _ended(self, execution: Execution, status: str, reason: str | None, replans: int,
               final_state: Sequence[str]) -> None:
        """A run's end: written, the world's change and the end sent to the streams."""
        with self._lock:
            execution.status, execution.reason = status, reason
            execution.replans, execution.final_state = replans, sorted(final_state)
        execution.ended.set()
        self.publish(("execution", execution.to_json()))
        self._world_changed()

    def _world_changed(self) -> None:
        """A new world version to every stream (a robot that does not answer: logged)."""
        from lingua_pddl.errors import LinguaPddlError

        with self._world_lock:
            self.world_version = next(self._world_version)
            try:
                world = self.world_json()
            except LinguaPddlError as e:
                logger.warning("the world could not be read after a change: %s", e)
                return
            self.publish(("world", world))

    # -- streams ---------------------------------------------------------------------------------

    def subscribe(self, loop: asyncio.AbstractEventLoop) -> _Stream:
        """Open a stream: messages arrive on `loop` from now on."""
        stream = _Stream(loop)
        with self._streams_lock:
            self._streams.add(stream)
        return stream

    def unsubscribe(self, stream: _Stream) -> None:
        """Close a stream."""
        with self._streams_lock:
            self._streams.discard(stream)

    def publish(self, message: Message) -> None:
        """Send a message to every open stream (from any thread; never blocks)."""
        with self._streams_lock:
            streams = list(self._streams)
        for stream in streams:
            try:
                stream.loop.call_soon_threadsafe(stream.put, message)
            except RuntimeError:  # its loop has closed: the stream is gone
                self.unsubscribe(stream)

    def close(self) -> None:
        """End every stream (the server stops)."""
        with self._streams_lock:
            streams = list(self._streams)
        for stream in streams:
            with contextlib.suppress(RuntimeError):  # its loop has closed already
                stream.loop.call_soon_threadsafe(stream.put, None)


class SessionHub(Hub):
    """A `Session` in this process behind the API, its runs on an executor built per run."""

    def __init__(self, session: Session, executor_factory: ExecutorFactory, *,
                 policy: RecoveryPolicy | None = None, fail: dict[str, int] | None = None
                 ) -> None:
        super().__init__()
        self.session = session
        self._executor_factory = executor_factory
        self._policy = policy
        self._fail = dict(fail or {})
        self._domain_json: dict[str, Any] | None = None
        self._turn = threading.Lock()  # one request at a time uses the session

    @override
    def domain_json(self) -> dict[str, Any]:
        if self._domain_json is None:
            self._domain_json = views.domain_json(self.session.domain)
        return self._domain_json

    @override
    def world_json(self) -> dict[str, Any]:
        return views.world_json(self.session.observed_world, self.session.world,
                                self.world_version)

    @override
    def check_fail(self, fail: dict[str, int]) -> dict[str, int]:
        return options.capability_counts([f"{k}:{v}" for k, v in fail.items()],
                                         self.session.domain, option="fail")

    @override
    def plan_text(self, text: str, constraints: Constraints | None = None) -> dict[str, Any]:
        with self._turn:
            before = self.session.world
            outcome = self.session.instruct(text, constraints=constraints)
            obj = self._record(outcome, text, before)
        self._stop_if_asked(obj)
        return obj

    @override
    def plan_goals(self, goals: Sequence[str], constraints: Constraints | None = None
                   ) -> dict[str, Any]:
        from lingua_pddl.facts import parse_goal

        stages = [parse_goal(g) for g in goals]
        with self._turn:  # the session checks the goals against the domain and the world
            world = self.session.world
            outcome = self.session.plan_goals(stages, constraints=constraints)
            return self._record(outcome, None, world)

    def _record(self, outcome: InstructionResult, text: str | None, before: World
                ) -> dict[str, Any]:
        obj = contract.instruction_json(outcome, text)
        obj["links"] = contract.plan_links(outcome)
        obj["explanation"] = list(outcome.spec.explanation)
        self._keep(obj, outcome)
        if self.session.world is not before:
            self._world_changed()
        return obj

    @override
    def observe(self, facts: Sequence[str]) -> dict[str, Any]:
        from lingua_pddl.world import resolve_atom

        with self._turn:
            if self.session.running:  # the run's end would replace them with its own
                raise Busy("an execution is running: the executor observes the robot now; "
                           "send facts once it has ended")
            world = self.session.world
            atoms = [resolve_atom(self.session.domain, world, lit.atom, where="observed fact")
                     for lit in views.observed_literals(facts)]
            self.session.observe(facts=atoms)
            self._world_changed()
            return self.world_json()

    @override
    def execute(self, plan_id: str, fail: dict[str, int] | None = None) -> dict[str, Any]:
        self._planned(plan_id)
        outcome = self._plan(plan_id)[1]
        assert outcome is not None  # every plan of this hub keeps its outcome
        with self._turn:
            if self.session.running:
                running = next((e.id for e in self._running()), "?")
                raise Busy(f"execution {running} is still running: cancel it or wait for it")
            execution = Execution(id=uuid.uuid4().hex[:12], plan_id=plan_id)
            # The answer is the run as it starts: a fast one may have ended by the time this
            # request answers (GET /api/executions/{id} and the stream tell the rest).
            started = execution.to_json()

            def on_event(event: ExecutionEvent) -> None:
                self._event(execution, event.to_json())

            executor = self._executor_factory({**self._fail, **(fail or {})})
            try:
                execution.run = self.session.start(outcome, executor, policy=self._policy,
                                                   subscribers=[on_event], confirm=_refuse)
            except RunningError as e:
                raise Busy(str(e)) from None
            self._add_execution(execution)
        threading.Thread(target=self._finish, args=(execution,), daemon=True,
                         name="lingua-pddl-finish").start()
        self._announce(execution)
        return started

    @override
    def cancel(self, execution_id: str) -> dict[str, Any]:
        execution = self._find(execution_id)
        if execution.run is not None:
            execution.run.cancel()
        execution.ended.wait(30)
        return self.execution_json(execution_id)

    def _finish(self, execution: Execution) -> None:
        run = execution.run
        assert run is not None
        try:
            report = run.wait()
        except Exception as e:  # the run raised instead of reporting: it failed, say why
            self._ended(execution, "failed", f"{type(e).__name__}: {e}", 0, [])
            return
        assert report is not None
        self._ended(execution, report.status.value, report.reason or None, report.replans,
                    sorted(report.final_state))

    @override
    def close(self) -> None:
        """Cancel a running execution and end every stream (the server stops)."""
        for execution in self._running():
            if execution.run is not None:
                execution.run.cancel()
        super().close()


def _refuse(step: Any) -> bool:
    """A capability that needs confirmation is not run from the API (nobody was asked)."""
    return False
