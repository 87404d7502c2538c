# SPDX-License-Identifier: MIT
"""pyperplan's own command line as a subprocess, for `lingua-plan solve` on PDDL files.

`solve` starts it before our reader and domain model have loaded; its plan is the answer (one
search decides, so the same files give the same plan), decoded and validated by our validator.
When it finds none, our in-process search runs and explains why. It reads plain STRIPS
with typing only, so files that need more (negative preconditions, equality, action costs)
never start it. This module imports nothing heavy.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from lingua_pddl.planners.base import (
    PlanStatus,
    SearchResult,
    kill_process_group,
    planner_process_setup,
)

# Requirements pyperplan's own parser refuses.
_BEYOND = re.compile(r":(negative-preconditions|equality|action-costs|adl|conditional-effects|"
                     r"disjunctive-preconditions|existential-preconditions|universal-"
                     r"preconditions|quantified-preconditions|numeric-fluents|fluents|"
                     r"derived-predicates)\b", re.I)


def can_read(domain: Path) -> bool:
    """True when pyperplan's own parser accepts the domain's requirements."""
    try:
        return _BEYOND.search(domain.read_text(encoding="utf-8", errors="replace")) is None
    except OSError:
        return False


def start_cli(folder: Path, domain: Path, problem: Path, optimal: bool) -> subprocess.Popen[str]:
    """Start `python -m pyperplan` in its own process group on a copy of the problem.

    pyperplan writes PROBLEM.soln beside the problem, so it gets a copy in `folder`.
    """
    copy = folder / "problem.pddl"
    shutil.copyfile(problem, copy)
    search = ["-s", "astar", "-H", "lmcut"] if optimal else ["-s", "gbf", "-H", "hff"]
    cmd = [sys.executable, "-m", "pyperplan", *search, str(domain), str(copy)]
    # pyperplan iterates over sets of strings: a fixed hash seed gives the same plan every time.
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    return subprocess.Popen(cmd, cwd=folder, stdout=subprocess.DEVNULL, env=env,
                            stderr=subprocess.DEVNULL, text=True, preexec_fn=planner_process_setup)


def stop_cli(proc: subprocess.Popen[str]) -> None:
    """Kill it (and its group) if it still runs."""
    if proc.poll() is None:
        kill_process_group(proc.pid)
    proc.wait()


def cli_result(proc: subprocess.Popen[str], folder: Path, optimal: bool,
               start: float) -> SearchResult | None:
    """The finished command's plan; None when it found none (or failed: we search ourselves)."""
    from lingua_pddl.plan_files import read_ipc_plan

    solution = folder / "problem.pddl.soln"
    if proc.returncode != 0 or not solution.is_file():
        return None
    actions = tuple(read_ipc_plan(solution.read_text(encoding="utf-8")))
    return SearchResult(status=PlanStatus.PLANNED, planner="pyperplan", actions=actions,
                        optimal=optimal, stats={"total_s": time.monotonic() - start,
                                                "pyperplan_cli": 1.0})
