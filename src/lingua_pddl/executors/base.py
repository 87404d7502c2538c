# SPDX-License-Identifier: MIT
"""The executor protocol, step outcomes, execution events and the execution report."""

from __future__ import annotations

import enum
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

from lingua_pddl.domain import ArgValue
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.plan import Step


@dataclass(frozen=True, slots=True, kw_only=True)
class StepOutcome:
    """What running one step gave.

    `observed` are facts the robot reported (`not p(x)` for a fact it saw false); they override
    the declared effects, and after a failure they are the only change applied.
    """

    success: bool
    observed: tuple[Literal, ...] = ()
    error: str = ""
    timed_out: bool = False
    cancelled: bool = False


class Executor(Protocol):
    """Runs one step on something (a simulation, Python callables, ROS 2)."""

    name: str

    def run_step(self, step: Step, *, timeout: float, cancel: threading.Event,
                 progress: Callable[[str], None]) -> StepOutcome:
        """Run `step` and wait for it, at most `timeout` seconds.

        Args:
            step: the step, with the arguments the robot receives.
            timeout: seconds after which the step must stop and report `timed_out`.
            cancel: set when the run is cancelled; the running step must stop and report
                `cancelled`.
            progress: call with a short text to report progress (feedback).

        Returns:
            A StepOutcome. A robot that cannot be reached is a failure, never a success.
        """
        ...


class EventKind(enum.Enum):
    """Everything a run reports, in the order it can happen."""

    PLAN_STARTED = "plan_started"
    STEP_STARTED = "step_started"
    STEP_PROGRESS = "step_progress"
    STEP_SUCCEEDED = "step_succeeded"
    STEP_FAILED = "step_failed"
    STEP_TIMED_OUT = "step_timed_out"
    RETRYING = "retrying"
    REPLANNING = "replanning"
    FALLBACK = "fallback"
    COMPLETED = "completed"
    FAILED = "failed"
    CANCELLED = "cancelled"


@dataclass(frozen=True, slots=True, kw_only=True)
class ExecutionEvent:
    """One event: what happened, to which plan and step, when, and why."""

    kind: EventKind
    plan_id: str
    time: float = field(default_factory=time.time)
    step_index: int | None = None  # 1-based within the current plan
    capability: str | None = None
    args: Mapping[str, ArgValue] = field(default_factory=dict)
    error: str = ""
    plan: tuple[Step, ...] = ()  # the new plan, for REPLANNING and PLAN_STARTED
    attempt: int | None = None

    def to_json(self) -> dict[str, object]:
        """The event as one JSON object (for `--events jsonl` and the report)."""
        out: dict[str, object] = {"event": self.kind.value, "plan_id": self.plan_id,
                                  "time": round(self.time, 3)}
        if self.step_index is not None:
            out["step"] = self.step_index
        if self.capability:
            out["capability"] = self.capability
            out["args"] = dict(self.args)
        if self.error:
            out["error"] = self.error
        if self.attempt is not None:
            out["attempt"] = self.attempt
        if self.plan:
            out["plan"] = [s.to_json() for s in self.plan]
        return out


class ExecutionStatus(enum.Enum):
    """How a run ended."""

    COMPLETED = "completed"
    FAILED = "failed"
    CANCELLED = "cancelled"


@dataclass(frozen=True, slots=True, kw_only=True)
class ExecutionReport:
    """The end of a run: status, every event, the number of replans and the observed world."""

    status: ExecutionStatus
    events: tuple[ExecutionEvent, ...]
    replans: int
    final_facts: frozenset[Atom]  # the facts observed true at the end
    reason: str = ""
    stopped_at: int | None = None  # the step that was running when the run stopped

    @property
    def final_state(self) -> frozenset[str]:
        """The final facts as text (the contract's `final_state`)."""
        return frozenset(str(a) for a in self.final_facts)

    def to_json(self) -> dict[str, object]:
        """As in DESIGN.md: status, events, replans, final_state (and reason)."""
        return {"status": self.status.value, "reason": self.reason or None,
                "events": [e.to_json() for e in self.events], "replans": self.replans,
                "final_state": sorted(self.final_state)}
