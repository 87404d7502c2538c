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

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
from lingua_pddl.planners.base import PlanStatus, SearchResult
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


def driver_command(driver: Path, optimal: bool) -> list[str]:
    """The driver call (run in the folder of domain.pddl and problem.pddl).

    An alias is a driver option and goes before the input files; a search configuration is a
    component option and goes after them.
    """
    head = [sys.executable, str(driver), "--plan-file", "plan.txt"]
    if optimal:
        return [*head, "domain.pddl", "problem.pddl", "--search", "astar(lmcut())"]
    return [*head, "--alias", "lama-first", "domain.pddl", "problem.pddl"]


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
        driver = driver_path()
        start = time.monotonic()
        with tempfile.TemporaryDirectory(prefix="lingua-fd-") as tmp:
            folder = Path(tmp)
            (folder / "domain.pddl").write_text(write_domain_pddl(task), encoding="utf-8")
            (folder / "problem.pddl").write_text(write_problem_pddl(task), encoding="utf-8")
            cmd = driver_command(driver, optimal)
            logger.info("running %s", " ".join(cmd))
            proc = subprocess.Popen(cmd, cwd=folder, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, start_new_session=True)
            try:
                output, _ = proc.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.communicate()
                return SearchResult(status=PlanStatus.TIMEOUT, planner=self.name,
                                    reason=f"Fast Downward did not finish in {timeout:g} s")
            stats = {"total_s": time.monotonic() - start}
            code = proc.returncode
            if code in _PLANNED:
                plans = sorted(folder.glob("plan.txt*"))
                if not plans:
                    return SearchResult(status=PlanStatus.ERROR, planner=self.name, stats=stats,
                                        reason="Fast Downward reported success but wrote no plan")
                text = plans[-1].read_text(encoding="utf-8")
                return SearchResult(status=PlanStatus.PLANNED, planner=self.name, stats=stats,
                                    actions=tuple(read_plan(text)), optimal=optimal)
        if code in _UNSOLVABLE:
            return SearchResult(status=PlanStatus.UNSOLVABLE, planner=self.name, stats=stats,
                                reason="Fast Downward proved the task unsolvable",
                                optimal=optimal)
        if code in _UNSOLVED:
            return SearchResult(status=PlanStatus.UNSOLVED, planner=self.name, stats=stats,
                                reason="Fast Downward's search gave up without a proof")
        if code in _TIMEOUT:
            return SearchResult(status=PlanStatus.TIMEOUT, planner=self.name, stats=stats,
                                reason="Fast Downward ran out of time")
        tail = " | ".join(output.strip().splitlines()[-3:])
        return SearchResult(status=PlanStatus.ERROR, planner=self.name, stats=stats,
                            reason=f"Fast Downward failed with exit code {code}: {tail}")
