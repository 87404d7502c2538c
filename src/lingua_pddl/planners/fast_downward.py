# SPDX-License-Identifier: MIT
"""Fast Downward, run through its own driver on the PDDL text we write.

The driver ships in the up-fast-downward wheel: `lama-first` for satisficing plans,
`astar(lmcut())` for optimal ones. It runs as a separate process, so a timeout kills it for real.
"""

from __future__ import annotations

import importlib.util
import logging
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.planners.base import PlanStatus, SearchResult, planner_preexec

if TYPE_CHECKING:  # `lingua-plan solve` starts the driver before the domain model is loaded
    from lingua_pddl.task import EncodedTask

logger = logging.getLogger(__name__)

INSTALL = "pip install 'lingua-pddl[fast-downward]'"

# Fast Downward's driver exit codes (driver/returncodes.py) grouped by what they mean to us.
_PLANNED = {0, 1, 2, 3}
_UNSOLVABLE = {10, 11}
_UNSOLVED = {12, 13}
_TIMEOUT = {21, 23, 24}


def driver_path() -> Path:
    """The fast-downward.py driver inside the installed up-fast-downward package.

    Raises:
        BackendUnavailableError: when up-fast-downward is not installed.
    """
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise BackendUnavailableError("Fast Downward is not installed", install=INSTALL)
    driver = Path(next(iter(spec.submodule_search_locations))) / "downward" / "fast-downward.py"
    if not driver.is_file():
        raise BackendUnavailableError(f"Fast Downward's driver is missing at {driver}",
                                      install=INSTALL)
    return driver


def driver_command(driver: Path, optimal: bool, domain: str = "domain.pddl",
                   problem: str = "problem.pddl") -> list[str]:
    """The driver call (run in a scratch folder: it writes plan.txt and output.sas there).

    An alias is a driver option and goes before the input files; a search configuration is a
    component option and goes after them.
    """
    head = [sys.executable, str(driver), "--plan-file", "plan.txt"]
    if optimal:
        return [*head, domain, problem, "--search", "astar(lmcut())"]
    return [*head, "--alias", "lama-first", domain, problem]


def start_driver(folder: Path, optimal: bool, domain: str = "domain.pddl",
                 problem: str = "problem.pddl",
                 timeout: float | None = None) -> subprocess.Popen[str]:
    """Start Fast Downward's driver in `folder` (its own process group, so it can be killed).

    With a `timeout`, the driver and everything it starts also get a CPU-time limit just past
    it (see `planner_preexec`).

    Raises:
        BackendUnavailableError: when up-fast-downward is not installed.
    """
    cmd = driver_command(driver_path(), optimal, domain, problem)
    logger.info("running %s", " ".join(cmd))
    return subprocess.Popen(cmd, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, preexec_fn=planner_preexec(timeout))


def finish_driver(proc: subprocess.Popen[str], folder: Path, timeout: float | None,
                  optimal: bool, start: float) -> SearchResult:
    """Wait for a driver started by `start_driver` and read its outcome and plan."""
    name = FastDownwardPlanner.name
    try:
        output, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return SearchResult(status=PlanStatus.TIMEOUT, planner=name,
                            reason=f"Fast Downward did not finish in {timeout:g} s")
    stats = {"total_s": time.monotonic() - start}
    code = proc.returncode
    if code in _PLANNED:
        plans = sorted(folder.glob("plan.txt*"))
        if not plans:
            return SearchResult(status=PlanStatus.ERROR, planner=name, stats=stats,
                                reason="Fast Downward reported success but wrote no plan")
        text = plans[-1].read_text(encoding="utf-8")
        return SearchResult(status=PlanStatus.PLANNED, planner=name, stats=stats,
                            actions=tuple(read_plan(text)), optimal=optimal)
    if code in _UNSOLVABLE:
        return SearchResult(status=PlanStatus.UNSOLVABLE, planner=name, stats=stats,
                            reason="Fast Downward proved the task unsolvable", optimal=optimal)
    if code in _UNSOLVED:
        return SearchResult(status=PlanStatus.UNSOLVED, planner=name, stats=stats,
                            reason="Fast Downward's search gave up without a proof")
    if code in _TIMEOUT:
        return SearchResult(status=PlanStatus.TIMEOUT, planner=name, stats=stats,
                            reason="Fast Downward ran out of time")
    tail = " | ".join(output.strip().splitlines()[-3:])
    return SearchResult(status=PlanStatus.ERROR, planner=name, stats=stats,
                        reason=f"Fast Downward failed with exit code {code}: {tail}")


def read_plan(text: str) -> list[tuple[str, tuple[str, ...]]]:
    """Parse IPC plan text `(action a b)` lines; comments after ';' are skipped."""
    actions = []
    for line in text.splitlines():
        line = line.split(";", 1)[0].strip()
        if line.startswith("(") and line.endswith(")"):
            parts = line[1:-1].split()
            if parts:
                actions.append((parts[0].lower(), tuple(p.lower() for p in parts[1:])))
    return actions


class FastDownwardPlanner:
    """Fast Downward as a subprocess."""

    name = "fast-downward"

    def solve(self, task: EncodedTask, *, optimal: bool = False,
              timeout: float | None = None) -> SearchResult:
        """Search with Fast Downward; see the Planner protocol.

        Raises:
            BackendUnavailableError: when up-fast-downward is not installed.
        """
        from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl

        start = time.monotonic()
        with tempfile.TemporaryDirectory(prefix="lingua-fd-") as tmp:
            folder = Path(tmp)
            (folder / "domain.pddl").write_text(write_domain_pddl(task), encoding="utf-8")
            (folder / "problem.pddl").write_text(write_problem_pddl(task), encoding="utf-8")
            proc = start_driver(folder, optimal, timeout=timeout)
            return finish_driver(proc, folder, timeout, optimal, start)
