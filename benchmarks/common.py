"""Shared helpers: run a command in a fresh process and measure wall time and peak memory."""

from __future__ import annotations

import os
import platform
import re
import shutil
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
    """Run `cmd` under /usr/bin/time in its own process; kill it after `timeout` seconds."""
    start = time.perf_counter()
    try:
        proc = subprocess.run([TIME, "-f", "@@peak %M", *cmd], capture_output=True, text=True,
                              timeout=timeout, cwd=cwd)
    except subprocess.TimeoutExpired:
        return Measure(wall=timeout, peak_mb=float("nan"), code=-1, out="", timed_out=True)
    wall = time.perf_counter() - start
    peak = re.search(r"@@peak (\d+)", proc.stderr)
    return Measure(wall=wall, peak_mb=int(peak.group(1)) / 1024 if peak else float("nan"),
                   code=proc.returncode, out=proc.stdout + proc.stderr)


def machine() -> str:
    """One line about this machine and the date, for the results."""
    return (f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")


def python() -> str:
    return sys.executable
