# SPDX-License-Identifier: MIT
"""The callbacks executor: capability names mapped to Python callables."""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from lingua_pddl.executors.base import StepOutcome
from lingua_pddl.facts import Literal, parse_literal
from lingua_pddl.plan import Step

# A callback gets the step's arguments; it returns success, or (success, observed facts).
Callback = Callable[..., Any]


@dataclass(slots=True, kw_only=True)
class CallbackExecutor:
    """Runs each step by calling the callable registered for its capability.

    A callable returns a bool, or `(bool, facts)` where facts are `Literal`s or fact strings
    ("holding(cup)", "not arm_is_free"). A capability without a callable fails: an executor
    that cannot reach the robot never counts as success. Callables run in a worker thread, so
    a timeout or a cancellation is noticed even when a callable blocks (it is then abandoned).
    """

    callbacks: Mapping[str, Callback]
    name: str = "callbacks"
    _threads: list[threading.Thread] = field(default_factory=list)

    def run_step(self, step: Step, *, timeout: float, cancel: threading.Event,
                 progress: Callable[[str], None]) -> StepOutcome:
        """Call the step's callable; see Executor."""
        func = self.callbacks.get(step.capability)
        if func is None:
            return StepOutcome(success=False, error=f"no callable for {step.capability}")
        box: dict[str, Any] = {}

        def call() -> None:
            try:
                box["value"] = func(**dict(step.args))
            except Exception as e:  # the robot's code failed: a failed step, with its error
                box["error"] = f"{type(e).__name__}: {e}"

        worker = threading.Thread(target=call, daemon=True)
        worker.start()
        deadline = timeout
        while worker.is_alive() and deadline > 0:
            worker.join(min(0.05, deadline))
            deadline -= 0.05
            if cancel.is_set():
                return StepOutcome(success=False, cancelled=True, error="cancelled")
        if worker.is_alive():
            return StepOutcome(success=False, timed_out=True,
                               error=f"{step.capability} did not finish in {timeout:g} s")
        if "error" in box:
            return StepOutcome(success=False, error=box["error"])
        value = box.get("value")
        success, facts = (value if isinstance(value, tuple) else (value, ()))
        observed = tuple(f if isinstance(f, Literal) else parse_literal(str(f)) for f in facts)
        return StepOutcome(success=bool(success), observed=observed,
                           error="" if success else f"{step.capability} reported failure")
