# SPDX-License-Identifier: MIT
"""Fast Downward on the PDDL text we write (or the user's files, for `solve`).

The planner ships in the up-fast-downward wheel: `lama-first` for satisficing plans,
`astar(lmcut())` for optimal ones. Its driver would start a Python process for itself and one
for the translator before the search; on a small task those starts are most of the time. So a
forked child of lingua-plan translates in-process (the translator is the installed
fast-downward.translate package) and then becomes the search binary, with the options the
driver's own alias table gives and the driver's exit codes. It runs as a separate process group,
so a timeout kills it for real. Where there is no fork (Windows), the driver runs instead.
"""

from __future__ import annotations

import contextlib
import importlib.util
import logging
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.plan_files import read_ipc_plan
from lingua_pddl.planners.base import (
    PlanStatus,
    SearchResult,
    kill_process_group,
    planner_preexec,
)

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
                 timeout: float | None = None) -> subprocess.Popen[str] | ForkedPlanner:
    """Start Fast Downward in `folder` (its own process group, so it can be killed).

    It writes plan.txt there. With a `timeout`, it and everything it starts also get a CPU-time
    limit just past it (see `planner_preexec`).

    Raises:
        BackendUnavailableError: when up-fast-downward is not installed.
    """
    driver = driver_path()
    search = driver.parent / "builds" / "release" / "bin" / "downward"
    if hasattr(os, "fork") and search.is_file() and \
            importlib.util.find_spec("fast_downward.translate") is not None:
        return ForkedPlanner.start(folder, driver.parent, search, optimal, domain, problem,
                                   timeout)
    cmd = driver_command(driver, optimal, domain, problem)
    logger.info("running %s", " ".join(cmd))
    return subprocess.Popen(cmd, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, preexec_fn=planner_preexec(timeout))


# The driver's exit codes for translator failures (driver/returncodes.py).
_TRANSLATE_OUT_OF_MEMORY = 20
_TRANSLATE_OUT_OF_TIME = 21
_TRANSLATE_INPUT_ERROR = 31
_TRANSLATE_CRITICAL_ERROR = 32


class ForkedPlanner:
    """A forked child that runs the translator in-process, then execs the search binary.

    Waited for like a `subprocess.Popen` (`poll`, `communicate`, `returncode`, `pid`); its
    output (the translator's and the search's) is in `folder`/output.log.
    """

    def __init__(self, pid: int, log: Path) -> None:
        self.pid = pid
        self.log = log
        self.returncode: int | None = None

    @classmethod
    def start(cls, folder: Path, downward: Path, search: Path, optimal: bool, domain: str,
              problem: str, timeout: float | None) -> ForkedPlanner:
        """Fork the child that plans on `domain` and `problem` in `folder`."""
        log = folder / "output.log"
        setup = planner_preexec(timeout)
        for stream in (sys.stdout, sys.stderr):  # nothing buffered is written twice
            with contextlib.suppress(Exception):
                stream.flush()
        pid = os.fork()
        if pid == 0:  # the child: never returns
            _child(folder, downward, search, optimal, domain, problem, log, setup)
        logger.info("Fast Downward in process %d: translating %s %s in-process, then %s",
                    pid, domain, problem, search)
        return cls(pid, log)

    def poll(self) -> int | None:
        """The exit code, or None while the child runs."""
        if self.returncode is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid == self.pid:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def communicate(self, timeout: float | None = None) -> tuple[str, None]:
        """Wait for the end (subprocess.TimeoutExpired past `timeout`); the output."""
        if self.returncode is None:
            self._wait(timeout)
        text = self.log.read_text(encoding="utf-8", errors="replace") \
            if self.log.is_file() else ""
        return text, None

    def _wait(self, timeout: float | None) -> None:
        if timeout is not None:
            import select

            try:
                handle = os.pidfd_open(self.pid)
            except (AttributeError, OSError):  # no pidfd: poll
                end = time.monotonic() + timeout
                while self.poll() is None:
                    if time.monotonic() >= end:
                        raise subprocess.TimeoutExpired(str(self.pid), timeout) from None
                    time.sleep(0.002)
                return
            try:
                ready, _, _ = select.select([handle], [], [], max(0.0, timeout))
            finally:
                os.close(handle)
            if not ready:
                raise subprocess.TimeoutExpired(str(self.pid), timeout)
        _, status = os.waitpid(self.pid, 0)
        self.returncode = os.waitstatus_to_exitcode(status)


def _child(folder: Path, downward: Path, search: Path, optimal: bool, domain: str,
           problem: str, log: Path, setup: Callable[[], None]) -> NoReturn:
    """The forked child: translate, then become the search (or exit with the driver's code)."""
    code = _TRANSLATE_CRITICAL_ERROR
    try:
        out = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        os.dup2(out, 1)
        os.dup2(out, 2)
        os.close(out)
        # Fresh streams: a lock another thread of the parent held at the fork stays held.
        sys.stdout = sys.stderr = open(1, "w", encoding="utf-8", closefd=False)  # noqa: SIM115
        setup()  # its own session and group; the parent's death kills it; the CPU-time limit
        signal.signal(signal.SIGXCPU, lambda *_: os._exit(_TRANSLATE_OUT_OF_TIME))
        os.chdir(folder)
        code = _translate(domain, problem)
        sys.stdout.flush()
        if code == 0:
            sys.path.insert(0, str(downward))  # the driver's package, for its alias table
            from driver.aliases import ALIASES

            options = ["--search", "astar(lmcut())"] if optimal else list(ALIASES["lama-first"])
            sas = os.open("output.sas", os.O_RDONLY)
            os.dup2(sas, 0)
            os.close(sas)
            os.execv(search, [str(search), *options, "--internal-plan-file", "plan.txt"])
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else _TRANSLATE_CRITICAL_ERROR
    except BaseException:
        code = _TRANSLATE_CRITICAL_ERROR  # also when exec failed after a good translation
        import traceback

        with contextlib.suppress(Exception):
            traceback.print_exc()
            sys.stdout.flush()
    os._exit(code)


def _translate(domain: str, problem: str) -> int:
    """Fast Downward's translator, in this process: output.sas; the driver's exit code."""
    from fast_downward.translate import pddl_parser
    from fast_downward.translate.main import main
    from fast_downward.translate.options import set_options

    set_options([domain, problem, "--sas-file", "output.sas"])
    try:
        main()
    except MemoryError:
        return _TRANSLATE_OUT_OF_MEMORY
    except pddl_parser.ParseError as e:
        sys.stdout.write(f"{e}\n")  # to the child's log, as the translator's own main does
        return _TRANSLATE_INPUT_ERROR
    return 0


def finish_driver(proc: subprocess.Popen[str] | ForkedPlanner, folder: Path, timeout: float | None,
                  optimal: bool, start: float) -> SearchResult:
    """Wait for a driver started by `start_driver` and read its outcome and plan."""
    name = FastDownwardPlanner.name
    try:
        output, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        kill_process_group(proc.pid)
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
                            actions=tuple(read_ipc_plan(text)), optimal=optimal)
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
