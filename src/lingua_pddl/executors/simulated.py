# SPDX-License-Identifier: MIT
"""The simulated executor: the reference executor, with durations and failure injection."""

from __future__ import annotations

import random
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from lingua_pddl.executors.base import StepOutcome
from lingua_pddl.facts import Literal
from lingua_pddl.plan import Step


@dataclass(slots=True, kw_only=True)
class SimulatedExecutor:
    """Succeeds (the run applies the declared effects) unless told to fail.

    Attributes:
        durations: seconds each capability takes (default 0).
        fail_first: capability -> how many of its first attempts fail.
        fail_probability: each attempt fails with this probability...
        seed: ...under this seed, so that runs repeat.
        hang: capabilities that never finish (they time out, or stop when cancelled).
        observe: capability -> facts to report instead of nothing (e.g. `not holding(cup)`,
            a slip the declared effects do not show).
    """

    name: str = "sim"
    durations: Mapping[str, float] = field(default_factory=dict)
    fail_first: Mapping[str, int] = field(default_factory=dict)
    fail_probability: float = 0.0
    seed: int = 0
    hang: frozenset[str] = frozenset()
    observe: Mapping[str, tuple[Literal, ...]] = field(default_factory=dict)
    attempts: dict[str, int] = field(default_factory=dict)  # capability -> attempts so far
    _random: random.Random = field(init=False)

    def __post_init__(self) -> None:
        self._random = random.Random(self.seed)

    def run_step(self, step: Step, *, timeout: float, cancel: threading.Event,
                 progress: Callable[[str], None]) -> StepOutcome:
        """Simulate one step; see Executor."""
        cap = step.capability
        self.attempts[cap] = self.attempts.get(cap, 0) + 1
        duration = float("inf") if cap in self.hang else self.durations.get(cap, 0.0)
        if duration > 0:
            progress(f"running for {min(duration, timeout):g} s")
            waited = min(duration, timeout)
            if cancel.wait(waited):
                return StepOutcome(success=False, cancelled=True, error="cancelled")
            if duration > timeout:
                return StepOutcome(success=False, timed_out=True,
                                   error=f"{cap} did not finish in {timeout:g} s")
        if self.attempts[cap] <= self.fail_first.get(cap, 0):
            return StepOutcome(success=False, error=f"simulated failure of {cap} (attempt "
                               f"{self.attempts[cap]})")
        if self.fail_probability and self._random.random() < self.fail_probability:
            return StepOutcome(success=False, error=f"simulated random failure of {cap}")
        return StepOutcome(success=True, observed=self.observe.get(cap, ()))
