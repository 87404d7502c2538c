"""Shared helpers: run a command in a fresh process and measure wall time and peak memory."""

from __future__ import annotations

import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
TIME = shutil.which("time") or "/usr/bin/time"


@dataclass
class Measure:
    """One run: wall seconds, peak resident memory (MB), exit code, output."""

    wall: float
    peak_mb: float
    code: int
    out: str
    timed_out: bool = False


def measure(cmd: list[str], timeout: float, cwd: Path | None = None) -> Measure:
    """Run `cmd` under /usr/bin/time in its own process group; after `timeout` seconds kill
    the whole group (the planner too, not just `time`), so nothing keeps running into the
    next measurement."""
    start = time.perf_counter()
    proc = subprocess.Popen([TIME, "-f", "@@peak %M", *cmd], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=cwd, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return Measure(wall=timeout, peak_mb=float("nan"), code=-1, out="", timed_out=True)
    wall = time.perf_counter() - start
    peak = re.search(r"@@peak (\d+)", err)
    return Measure(wall=wall, peak_mb=int(peak.group(1)) / 1024 if peak else float("nan"),
                   code=proc.returncode, out=out + err)


def machine() -> str:
    """One line about this machine and the date, for the results."""
    return (f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")


def python() -> str:
    return sys.executable
