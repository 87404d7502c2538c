# SPDX-License-Identifier: MIT
"""The Planner protocol, search results as values, and the registry of planners by name."""

from __future__ import annotations

import difflib
import enum
import importlib.util
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

from lingua_pddl.errors import BackendUnavailableError, CapabilityError

if TYPE_CHECKING:  # annotations only: importing this module stays cheap
    from lingua_pddl.task import EncodedTask


class PlanStatus(enum.Enum):
    """How a search ended. Only PLANNED carries a plan; the others are never confused."""

    PLANNED = "planned"
    UNSOLVABLE = "unsolvable"  # proven: no plan exists
    UNSOLVED = "unsolved"  # an incomplete search gave up without a proof
    TIMEOUT = "timeout"
    ERROR = "error"  # the engine crashed or misbehaved


@dataclass(frozen=True, slots=True, kw_only=True)
class SearchResult:
    """What a planner returns: the status and, when planned, the actions in order.

    Each action is (PDDL action name, symbol arguments in the action's parameter order).
    """

    status: PlanStatus
    planner: str
    actions: tuple[tuple[str, tuple[str, ...]], ...] = ()
    reason: str = ""
    optimal: bool = False
    stats: dict[str, float] = field(default_factory=dict)


class Planner(Protocol):
    """Finds a plan for an encoded task: one conjunctive goal over PDDL symbols."""

    name: str

    def solve(self, task: EncodedTask, *, optimal: bool = False,
              timeout: float | None = None) -> SearchResult:
        """Search for a plan.

        Args:
            task: the encoded task.
            optimal: return a cheapest plan.
            timeout: seconds after which the search is stopped (TIMEOUT).

        Returns:
            A SearchResult; expected outcomes (unsolvable, timeout) are values, not exceptions.

        Raises:
            BackendUnavailableError: when the engine is not installed.
        """
        ...


def _pyperplan() -> Planner:
    from lingua_pddl.planners.pyperplan import PyperplanPlanner

    return PyperplanPlanner()


def _fast_downward() -> Planner:
    from lingua_pddl.planners.fast_downward import FastDownwardPlanner

    return FastDownwardPlanner()


# CLI name -> factory. Other names go to unified-planning's engine factory (UPPlanner).
PLANNERS: dict[str, Callable[[], Planner]] = {
    "pyperplan": _pyperplan,
    "fast-downward": _fast_downward,
}


def check_planner_name(name: str) -> None:
    """Refuse a planner name that is neither ours nor an installed unified-planning engine.

    `up:NAME` asks for a unified-planning engine on purpose: whether it is installed is found
    out when it is made (an environment error with the install command).

    Raises:
        CapabilityError: for an unknown name, with the valid choices.
    """
    if name in ("auto", "") or name in PLANNERS or name.startswith("up:"):
        return
    from lingua_pddl.compiler import up_environment

    factory = up_environment().factory
    if name in factory.engines:
        return
    engines = sorted(e for e in factory.engines if factory.engine(e).is_oneshot_planner())
    close = difflib.get_close_matches(name, [*PLANNERS, *engines], n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    raise CapabilityError(f"--planner: no planner named {name!r}",
                          fix=f"{hint}use auto, {', '.join(PLANNERS)}, an installed "
                          f"unified-planning engine ({', '.join(engines)}), or up:NAME for "
                          "another one")


# `auto` keeps pyperplan in-process up to this many schema groundings (the sum over capabilities
# of the product of their parameters' object counts): below it the search takes less than
# Fast Downward's driver needs to start (about 0.13 s here); above it the driver wins, 3-6x at
# a few thousand. Measured on the scaled humanoid by `benchmarks/planner_choice.py`.
AUTO_CROSSOVER = 1200


def fast_downward_installed() -> bool:
    """True when the `fast-downward` extra (up-fast-downward) is installed."""
    return importlib.util.find_spec("up_fast_downward") is not None


def task_size(task: EncodedTask) -> int:
    """An upper bound on the task's ground actions, without grounding anything.

    Per capability, the product of the numbers of objects its parameters can take.
    """
    from lingua_pddl.grounding import all_objects, objects_by_type

    by_type = objects_by_type(task.domain, all_objects(task))
    total = 0
    for cap in task.domain.capabilities:
        count = 1
        for p in cap.pddl_parameters():
            count *= len(by_type.get(p.type, ()))
        total += count
    return total


def auto_planner(task: EncodedTask | None = None) -> tuple[str, str]:
    """What `auto` means for a task, and why: (planner name, reason in a few words).

    Fast Downward when its extra is installed, except for tasks small enough that pyperplan's
    in-process search finishes before the driver has started (see AUTO_CROSSOVER); pyperplan
    when Fast Downward is not installed. Without a task (`solve` on files) the size is not known
    before the driver must start: Fast Downward.
    """
    if not fast_downward_installed():
        return "pyperplan", "Fast Downward is not installed"
    if task is None:
        return "fast-downward", "installed"
    size = task_size(task)
    if size <= AUTO_CROSSOVER and getattr(task.domain, "is_conjunctive", True):
        return "pyperplan", f"a small task ({size} groundings): in-process search starts sooner"
    return "fast-downward", f"{size} groundings"


def get_planner(name: str = "auto", task: EncodedTask | None = None) -> Planner:
    """Return the planner called `name` (an unknown name is a UP engine).

    `auto` is chosen by `auto_planner` for `task`.

    Raises:
        CapabilityError: for a name that is no planner (see `check_planner_name`).
        BackendUnavailableError: when the planner or engine is not installed.
    """
    if name in ("auto", ""):
        name = auto_planner(task)[0]
    factory = PLANNERS.get(name)
    if factory is not None:
        return factory()
    check_planner_name(name)
    from lingua_pddl.planners.unified import UPPlanner

    return UPPlanner(name)


def available_planners() -> list[str]:
    """Names of the planners that can run here (registry entries whose engine is installed)."""
    names = ["pyperplan"]
    if fast_downward_installed():
        names.append("fast-downward")
    return names


def require_module(module: str, install: str) -> None:
    """Raise BackendUnavailableError naming `install` when `module` cannot be imported."""
    if importlib.util.find_spec(module) is None:
        raise BackendUnavailableError(f"{module} is not installed", install=install)


def planner_preexec(cpu_seconds: float | None) -> Callable[[], None]:
    """A `preexec_fn` for a planner that starts processes of its own.

    Fast Downward's driver runs its translator and search as children. This is
    `planner_process_setup`, plus a CPU-time limit a little past `cpu_seconds` that every process
    the planner starts inherits: the kernel's SIGKILL on lingua-plan's death reaches only the
    driver, so a search left behind when lingua-plan is killed (a benchmark's or supervisor's
    timeout) still stops by itself. CPU time never runs ahead of wall time for these
    single-threaded programs, so the limit never ends a search before the timeout does.
    """
    def setup() -> None:
        planner_process_setup()
        if cpu_seconds is not None:
            import math
            import resource

            soft = math.ceil(cpu_seconds) + 2
            resource.setrlimit(resource.RLIMIT_CPU, (soft, soft + 3))

    return setup


def kill_process_group(pid: int) -> None:
    """Kill a planner process and every process it started.

    The planner was started with `planner_process_setup` (or `planner_preexec`). A forked
    planner makes its group first thing; killed before that, it has started nothing and dies
    alone.
    """
    import contextlib
    import os
    import signal

    try:
        os.killpg(pid, signal.SIGKILL)
    except ProcessLookupError:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)


def planner_process_setup() -> None:
    """`preexec_fn` of a planner subprocess: its own process group, killed with lingua-plan.

    The group lets a timeout kill the planner and whatever it started; on Linux the child also
    asks the kernel for SIGKILL when its parent dies, so a lingua-plan that is itself killed
    (a benchmark's timeout, a supervisor) never leaves a search running.
    """
    import os
    import signal
    import sys

    os.setsid()
    if sys.platform.startswith("linux"):
        import ctypes

        pr_set_pdeathsig = 1
        ctypes.CDLL(None).prctl(pr_set_pdeathsig, signal.SIGKILL)
