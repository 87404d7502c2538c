# SPDX-License-Identifier: MIT
"""`lingua-plan solve`: any PDDL task, the planner's own program started before our reader.

The planner (Fast Downward, or pyperplan's command line on plain STRIPS files) gets the files as
given and runs alone while we read, check and ground the task beside it, so `solve` costs little
more than the planner itself; its plan is decoded and validated by our validator like any
planner's. One search decides, so the same files always give the same plan; when it finds none
(or chokes on the file), our own search runs and explains the outcome in domain terms.
"""

from __future__ import annotations

import logging
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_pddl.errors import CapabilityError

if TYPE_CHECKING:
    from lingua_pddl.domain import Domain
    from lingua_pddl.pipeline import PlanResult
    from lingua_pddl.planners.base import SearchResult
    from lingua_pddl.planners.fast_downward import ForkedPlanner
    from lingua_pddl.task import PlanningTask

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class Solved:
    """What `solve_files` found: the domain read and the validated result.

    `auto_reason` says why `auto` chose the planner that ran (None when one was named).
    """

    domain: Domain
    result: PlanResult
    auto_reason: str | None = None


@dataclass(frozen=True)
class _Early:
    """A planner started on the files as given."""

    planner: str
    process: subprocess.Popen[str] | ForkedPlanner
    folder: Path
    started: float


def solve_files(domain_file: Path, problem_file: Path, *, planner: str = "auto",
                optimal: bool = False, timeout: float | None = None) -> Solved:
    """Read a PDDL domain and problem and plan for the problem's goal.

    Raises:
        CapabilityError: for a file that does not read, or a problem without a goal.
        BackendUnavailableError: when the planner is not installed.
    """
    from lingua_pddl.pddl_text import load_pddl_domain, load_pddl_problem
    from lingua_pddl.pipeline import find_plan
    from lingua_pddl.task import make_task

    chosen: tuple[str, str] | None = None
    if planner in ("auto", ""):
        from lingua_pddl.planners.base import auto_planner

        chosen = auto_planner()
    early = _start(domain_file, problem_file, chosen[0] if chosen else planner, optimal,
                   timeout)
    try:
        domain = load_pddl_domain(domain_file)
        world = load_pddl_problem(problem_file, domain)
        if not world.goals and world.goal_formula is None:
            raise CapabilityError("the problem has no goal", source=str(problem_file),
                                  fix="add (:goal ...)")
        task = make_task(domain, world.model_copy(update={"goals": ()}), world.goals)
        result = _finish(early, task, optimal, timeout) if early is not None else None
        early = None
    finally:
        if early is not None:  # bad input: the planner process is not needed any more
            _stop(early)
    if result is None:
        result = find_plan(task, planner=planner, optimal=optimal, timeout=timeout)
    reason = None
    if chosen is not None:
        reason = chosen[1] if chosen[0] == result.planner else "chosen by the task's size"
    return Solved(domain=domain, result=result, auto_reason=reason)


def _start(domain: Path, problem: Path, planner: str, optimal: bool,
           timeout: float | None) -> _Early | None:
    """Start the planner's own program on the files; None when they cannot be handed over."""
    domain, problem = domain.resolve(), problem.resolve()
    if not (domain.is_file() and problem.is_file()):
        return None
    if planner == "fast-downward":
        from lingua_pddl.planners.fast_downward import start_driver

        folder = Path(tempfile.mkdtemp(prefix="lingua-fd-"))
        proc = start_driver(folder, optimal, str(domain), str(problem), timeout=timeout)
        return _Early("fast-downward", proc, folder, time.monotonic())
    if planner == "pyperplan":
        import importlib.util

        from lingua_pddl.planners.pyperplan_cli import can_read, start_cli

        if importlib.util.find_spec("pyperplan") is None or not can_read(domain):
            return None
        folder = Path(tempfile.mkdtemp(prefix="lingua-pyperplan-"))
        return _Early("pyperplan", start_cli(folder, domain, problem, optimal), folder,
                      time.monotonic())
    return None


def _stop(early: _Early) -> None:
    import shutil

    from lingua_pddl.planners.base import kill_process_group

    if early.process.poll() is None:
        kill_process_group(early.process.pid)
    early.process.communicate()
    shutil.rmtree(early.folder, ignore_errors=True)


def _finish(early: _Early, task: PlanningTask, optimal: bool,
            timeout: float | None) -> PlanResult | None:
    """The early planner's plan, decoded and validated like any planner's; None to plan again."""
    from lingua_pddl.pipeline import PlanResult, checked_plan, decode_actions
    from lingua_pddl.planners.base import PlanStatus
    from lingua_pddl.task import encode_task
    from lingua_pddl.validation import prepare_derivation
    from lingua_pddl.world import world_objects

    left = None if timeout is None else max(0.1, timeout - (time.monotonic() - early.started))
    encoded = encode_task(task)
    # Ground the derived rules while the planner runs: validating its plan then waits for none.
    try:
        prepare_derivation(task.domain, world_objects(task.domain, task.world), task.world.facts)
    except CapabilityError as e:  # unstratified rules: validating a plan, if any, says so
        logger.debug("derived rules not ground: %s", e)
    try:
        if early.planner == "fast-downward":
            from lingua_pddl.planners.fast_downward import finish_driver

            found: SearchResult | None = finish_driver(early.process, early.folder, left,
                                                       optimal, early.started)
        else:
            found = _wait_pyperplan(early, left, optimal)
    finally:
        _stop(early)
    if found is None or found.status in (PlanStatus.UNSOLVABLE, PlanStatus.UNSOLVED,
                                         PlanStatus.ERROR):
        # Our own path explains a failure in domain terms, and gets a second chance with the
        # PDDL we write when the planner choked on the file as given.
        return None
    if found.status is not PlanStatus.PLANNED:
        return PlanResult(status=found.status, planner=found.planner, reason=found.reason,
                          seconds=time.monotonic() - early.started)
    try:
        steps = decode_actions(encoded, found)
    except (KeyError, ValueError, CapabilityError):
        logger.info("the plan of %s does not decode against our reading; planning again",
                    early.planner)
        return None
    return checked_plan(task, steps, found, early.started, keep_states=False)


def _wait_pyperplan(early: _Early, timeout: float | None, optimal: bool) -> SearchResult | None:
    """Pyperplan's command line on the files as given: its plan is the answer.

    None when it found no plan or failed: our own search then runs and explains the outcome.
    """
    from lingua_pddl.planners.base import PlanStatus, SearchResult
    from lingua_pddl.planners.pyperplan_cli import cli_result

    proc = early.process
    assert isinstance(proc, subprocess.Popen)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        return SearchResult(status=PlanStatus.TIMEOUT, planner="pyperplan",
                            reason=f"no plan within {timeout:g} s")
    result: SearchResult | None = cli_result(proc, early.folder, optimal, early.started)
    return result

