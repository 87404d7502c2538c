"""Cold start: `lingua-plan "go to the table and pick up the bottle" --domain humanoid` in a
fresh process: wall time and peak memory (best and median of N runs), and what imports cost.

Usage: python benchmarks/startup.py [--runs 10]
Writes benchmarks/results/startup.md.
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
from pathlib import Path

from common import RESULTS, machine, measure, python

COMMAND = ["go to the table and pick up the bottle", "--domain", "humanoid"]


def import_costs(top: int = 12) -> list[tuple[str, float]]:
    """The most expensive imports of the same command (cumulative microseconds -> ms)."""
    code = ("import sys; from lingua_pddl.cli import main; "
            f"sys.exit(main({COMMAND!r}))")
    proc = subprocess.run([python(), "-X", "importtime", "-c", code], capture_output=True,
                          text=True)
    rows = []
    for line in proc.stderr.splitlines():
        m = re.match(r"import time:\s+\d+ \|\s+(\d+) \|(\s*)(\S+)", line)
        if m and len(m.group(2)) <= 4:  # top-level imports and their direct children
            rows.append((m.group(3), int(m.group(1)) / 1000))
    return sorted(rows, key=lambda r: -r[1])[:top]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    lingua = str(Path(sys.executable).with_name("lingua-plan"))
    runs = [measure([lingua, *COMMAND], timeout=60) for _ in range(args.runs)]
    ok = [r for r in runs if r.code == 0]
    walls = sorted(r.wall for r in ok)
    peaks = sorted(r.peak_mb for r in ok)
    lines = ["# Cold start", "", f"Machine: {machine()}.", "",
             f"`lingua-plan \"{COMMAND[0]}\" --domain humanoid`, {len(ok)}/{len(runs)} runs "
             "succeeded.", "",
             "| | best | median | target |", "|---|---:|---:|---:|",
             f"| wall (s) | {walls[0]:.3f} | {statistics.median(walls):.3f} | 0.5 |",
             f"| peak memory (MB) | {peaks[0]:.1f} | {statistics.median(peaks):.1f} | 80 |",
             "", "Most expensive top-level imports (cumulative ms, one run):", "",
             "| module | ms |", "|---|---:|"]
    lines += [f"| {name} | {ms:.1f} |" for name, ms in import_costs()]
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "startup.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
