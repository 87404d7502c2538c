# SPDX-License-Identifier: MIT
"""Executors: interchangeable ways to run a plan, registered by their CLI names."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from lingua_pddl.executors.base import (
    EventKind,
    ExecutionEvent,
    ExecutionReport,
    ExecutionStatus,
    Executor,
    StepOutcome,
)
from lingua_pddl.executors.callbacks import CallbackExecutor
from lingua_pddl.executors.run import RecoveryPolicy, StepPolicy, dry_run, execute_plan
from lingua_pddl.executors.simulated import SimulatedExecutor

# CLI name -> factory(**options). The ROS 2 executor registers itself when rclpy is installed.
EXECUTORS: dict[str, Callable[..., Executor]] = {
    "sim": SimulatedExecutor,
    "callbacks": CallbackExecutor,
}


def get_executor(name: str, **options: Any) -> Executor:
    """Build the executor called `name`.

    Raises:
        KeyError: for an unknown name.
    """
    return EXECUTORS[name](**options)


__all__ = ["EXECUTORS", "CallbackExecutor", "EventKind", "ExecutionEvent", "ExecutionReport",
           "ExecutionStatus", "Executor", "RecoveryPolicy", "SimulatedExecutor", "StepOutcome",
           "StepPolicy", "dry_run", "execute_plan", "get_executor"]
