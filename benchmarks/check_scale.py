"""How `lingua-plan check` scales with the number of capabilities, and what `plan --timeout T`
costs on a large domain.

For each size N, big_domain.py writes a facility domain of N capabilities with its world
(benchmarks/out/big_N.yaml); then, each in a fresh process: `lingua-plan -v check --domain
big_N.yaml --json` (wall time, peak memory, findings by kind, and the stages lint logs), and at
one size `lingua-plan -v plan TEXT --domain big_N.yaml --timeout T` (wall time beside T). With
`--baseline SRC` every command runs a second time with SRC (a source tree, e.g. `git archive
HEAD src | tar -x -C /tmp/before`) first on PYTHONPATH, for a before/after table. A run that
passes `--timeout` seconds is stopped and reported as such.

Usage: python benchmarks/check_scale.py [--sizes 500,2000,5000,20000] [--timeout 300]
           [--plan-size 2000] [--plan-timeout 10] [--baseline SRC]
Writes benchmarks/results/check.md.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field

from big_domain import write
from common import RESULTS, ROOT, TIME, machine, python

OUT = ROOT / "benchmarks" / "out"
PLAN_TEXT = "go to the lab 2 bench"  # the robot must undock first: a two-step plan
# What lint logs at -v: (stage, its pattern); the seconds are the pattern's last group.
STAGES = (("never-applies", r"capabilities never apply \(([\d.]+) s\)"),
          ("vocabulary + samples", r"phrase samples \(([\d.]+) s\)"),
          ("reading samples back", r"read phrase samples back \(([\d.]+) s\)"))
CLI = "import sys; from lingua_pddl.cli import main; sys.exit(main(sys.argv[1:]))"


@dataclass
class Run:
    """One command: wall seconds (None when stopped at the limit), peak MB, exit code, output."""

    wall: float | None
    peak_mb: float
    code: int
    out: str
    err: str
    stages: dict[str, float] = field(default_factory=dict)


def run(args: list[str], timeout: float, src: str | None) -> Run:
    """Run the CLI with `args` in a fresh process (its whole group is killed at `timeout`);
    stdout and stderr go to files, so what a stopped run logged is kept."""
    env = dict(os.environ)
    if src:
        env["PYTHONPATH"] = src
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        start = time.perf_counter()
        proc = subprocess.Popen([TIME, "-f", "@@peak %M", python(), "-c", CLI, *args],
                                stdout=out, stderr=err, env=env, start_new_session=True)
        try:
            proc.wait(timeout=timeout)
            wall: float | None = time.perf_counter() - start
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            wall = None
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    peak = re.search(r"@@peak (\d+)", stderr)
    stages = {}
    for name, pattern in STAGES:
        m = re.search(pattern, stderr)
        if m:
            stages[name] = float(m.group(1))
    return Run(wall=wall, peak_mb=int(peak.group(1)) / 1024 if peak else float("nan"),
               code=proc.returncode, out=stdout, err=stderr, stages=stages)


def seconds(value: float | None, limit: float) -> str:
    return f"> {limit:g}" if value is None else f"{value:.1f}"


def findings_of(result: Run) -> str:
    try:
        found = json.loads(result.out)["findings"]
    except (ValueError, KeyError):
        return ""
    kinds = Counter(f["kind"] for f in found)
    return ", ".join(f"{k} {n}" for k, n in sorted(kinds.items()))


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", default="500,2000,5000,20000")
    parser.add_argument("--timeout", type=float, default=300)
    parser.add_argument("--plan-size", type=int, default=2000)
    parser.add_argument("--plan-timeout", type=float, default=10)
    parser.add_argument("--baseline", help="a source tree to measure first (before)")
    parser.add_argument("--check-timeout", type=float,
                        help="pass --timeout to check (trees that have it)")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    OUT.mkdir(parents=True, exist_ok=True)
    paths = {n: write(n, OUT / f"big_{n}.yaml") for n in sorted({*sizes, args.plan_size})}
    versions = [("before", args.baseline), ("after", None)] if args.baseline else [
        ("this tree", None)]
    lines = ["# check at scale", "", f"Machine: {machine()}.", "",
             "`lingua-plan -v check --domain big_N.yaml --json` on the facility domains of "
             "`benchmarks/big_domain.py` (N capabilities, about 0.8 N objects and 0.7 N facts), "
             f"one fresh process each, stopped after {args.timeout:g} s"
             + (f"; this tree's check runs with `--timeout {args.check_timeout:g}`"
                if args.check_timeout else "") + ". The stage columns are "
             "the seconds lint logs.", "",
             "| version | N | wall (s) | peak MB | " + " | ".join(n for n, _ in STAGES)
             + " | findings |", "|---|---:|---:|---:|" + "---:|" * len(STAGES) + "---|"]
    for label, src in versions:
        stopped = None  # a size at which this version was stopped before logging any stage
        for n in sizes:
            if stopped is not None:
                lines.append(f"| {label} | {n} | not run ({stopped} was stopped) | | "
                             + " | ".join("" for _ in STAGES) + " | |")
                print(lines[-1], flush=True)
                continue
            limit = ["--timeout", f"{args.check_timeout:g}"] if args.check_timeout and \
                src is None else []
            result = run(["-v", "check", "--domain", str(paths[n]), "--json", *limit],
                         args.timeout, src)
            if result.wall is None and not result.stages:
                stopped = n
            stages = " | ".join(f"{result.stages[s]:.1f}" if s in result.stages else "-"
                                for s, _ in STAGES)
            lines.append(f"| {label} | {n} | {seconds(result.wall, args.timeout)} | "
                         f"{result.peak_mb:.0f} | {stages} | {findings_of(result)} |")
            print(lines[-1], flush=True)
    lines += ["", f"`lingua-plan -v plan \"{PLAN_TEXT}\" --domain big_{args.plan_size}.yaml "
              f"--timeout {args.plan_timeout:g} --json` (the timeout is what the user asked "
              "for; the wall time counts loading, interpretation and grounding too):", "",
              "| version | wall (s) | status | reason |", "|---|---:|---|---|"]
    for label, src in versions:
        result = run(["-v", "plan", PLAN_TEXT, "--domain", str(paths[args.plan_size]),
                      "--timeout", f"{args.plan_timeout:g}", "--json"],
                     max(args.timeout, 6 * args.plan_timeout), src)
        try:
            outcome = json.loads(result.out)
        except ValueError:
            outcome = {}
        reason = str(outcome.get("reason") or "").replace("|", "/")
        lines.append(f"| {label} | {seconds(result.wall, args.timeout)} | "
                     f"{outcome.get('status', result.code)} | {reason} |")
        print(lines[-1], flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "check.md").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
