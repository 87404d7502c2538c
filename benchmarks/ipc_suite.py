"""`lingua-plan solve` on the whole IPC suite, beside Fast Downward's own driver.

`data/ipc_suite/` holds the smallest problem of each of the 147 sequential domain folders of
aibasel/downward-benchmarks (STRIPS, ADL, derived predicates, numeric action costs). For every
problem, in one run: Fast Downward's driver (`--alias lama-first`) and `lingua-plan solve` (its
default planner) under the same time limit, each in a fresh process; every plan lingua-plan prints
is checked by an independent validator, unified-planning's sequential plan validator, on the
original files (unified-planning cannot read `:derived` predicates: those plans are checked by
Fast Downward's own validation of its plan only, and the table says so).

Usage: `ipc_suite.py [--timeout S] [--only TEXT[,TEXT...]] [--limit N] [--merge]`; writes
`results/ipc_suite.md` and the rows to `results/ipc_suite.json`; `--merge` re-runs only the
chosen folders and keeps the other rows of the last run (the table says which were re-run).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from common import RESULTS, ROOT, machine, measure, python

SUITE = ROOT / "benchmarks" / "data" / "ipc_suite"

# Run in a fresh process per plan: reading some domains takes unified-planning seconds, and a
# crash in it must not end the benchmark.
UP_VALIDATE = r"""
import sys
import unified_planning.shortcuts as up
from unified_planning.engines import ValidationResultStatus
from unified_planning.io import PDDLReader

env = up.get_environment()
env.credits_stream = None
env.error_used_name = False  # PDDL allows a type and an object of the same name (floortile)
domain, problem, plan_file = sys.argv[1:4]
try:
    task = PDDLReader().parse_problem(domain, problem)
except Exception as e:  # noqa: BLE001 - the benchmark reports what unified-planning cannot read
    print("UNREADABLE", type(e).__name__, str(e).splitlines()[0][:120] if str(e) else "")
    sys.exit(0)
# An IPC problem may leave (total-cost) out of :init; it starts at 0 (IPC rules, Fast Downward).
for fluent in task.fluents:
    if fluent.name == "total-cost" and fluent.arity == 0:
        value = up.FluentExp(fluent)
        if value not in task.explicit_initial_values:
            task.set_initial_value(value, 0)
text = "\n".join(line for line in open(plan_file) if line.strip().startswith("("))
plan = PDDLReader().parse_plan_string(task, text)
# The sequential validator by name, without the kind check: IPC problems leave the values of
# cost functions a plan never uses undefined (elevators), which the check refuses; a value
# the plan does use and that is undefined still makes the plan invalid.
from unified_planning.engines.plan_validator import SequentialPlanValidator

validator = SequentialPlanValidator()
validator.skip_checks = True
try:
    result = validator.validate(task, plan)
except Exception as e:  # noqa: BLE001 - reported as the verdict
    print("INVALID", type(e).__name__, str(e).splitlines()[0][:120] if str(e) else "")
    sys.exit(0)
print("VALID" if result.status is ValidationResultStatus.VALID else "INVALID",
      getattr(result, "reason", ""))
"""


@dataclass
class Row:
    """One problem: the driver's and lingua-plan's outcome, and the independent verdict."""

    folder: str
    problem: str
    driver: float | None  # seconds, None when unsolved in the limit
    ours: float | None
    ours_code: int
    verdict: str
    note: str = ""


def plan_steps(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith("(")]


def run_row(entry: dict[str, str], timeout: float, work: Path) -> Row:
    folder = SUITE / entry["domain_folder"]
    domain, problem = folder / entry["domain_file"], folder / entry["problem"]
    from lingua_pddl.planners.fast_downward import driver_path

    scratch = work / entry["domain_folder"]
    scratch.mkdir(parents=True, exist_ok=True)
    driver = measure([python(), str(driver_path()), "--plan-file", str(scratch / "fd_plan"),
                      "--alias", "lama-first", str(domain), str(problem)], timeout, cwd=scratch)
    driver_solved = not driver.timed_out and driver.code in (0, 1, 2, 3)
    lingua = str(Path(sys.executable).with_name("lingua-plan"))
    plan_file = scratch / "lingua_plan"
    plan_file.unlink(missing_ok=True)
    ours = measure([lingua, "solve", str(domain), str(problem), "--plan-file", str(plan_file)],
                   timeout, cwd=scratch)
    solved = not ours.timed_out and ours.code == 0 and plan_file.is_file()
    verdict, note = "", ""
    if solved:
        check = subprocess.run([python(), "-c", UP_VALIDATE, str(domain), str(problem),
                                str(plan_file)], capture_output=True, text=True, timeout=300)
        words = (check.stdout.strip() or f"ERROR {check.stderr.strip()[-200:]}").split(" ", 1)
        verdict, note = words[0], words[1] if len(words) > 1 else ""
    elif not ours.timed_out:
        lines = [x for x in ours.out.splitlines() if x.strip() and not x.startswith(
            ("@@peak", "Command exited", "planner: "))]
        note = lines[-1][:160] if lines else f"exit {ours.code}"
    return Row(entry["domain_folder"], entry["problem"],
               driver.wall if driver_solved else None, ours.wall if solved else None,
               -1 if ours.timed_out else ours.code, verdict, note)


def summary(rows: list[Row], timeout: float) -> list[str]:
    read = sum(r.ours_code != 2 for r in rows)
    driver = [r for r in rows if r.driver is not None]
    ours = [r for r in rows if r.ours is not None]
    missed = [r for r in driver if r.ours is None]
    both = [r for r in rows if r.driver is not None and r.ours is not None]
    ratios = [r.ours / r.driver for r in both if r.ours and r.driver]
    slow = [r.ours / r.driver for r in both if r.driver and r.driver >= 1 and r.ours]
    lines = [f"- read: {read}/{len(rows)} (exit code 2 is a reading error)",
             f"- solved within {timeout:g} s: Fast Downward's driver {len(driver)}, "
             f"lingua-plan solve {len(ours)}; of the driver's, lingua-plan solved "
             f"{len(driver) - len(missed)}"
             + (f" (missed: {', '.join(r.folder for r in missed)})" if missed else ""),
             f"- independent validation (unified-planning) of lingua-plan's plans: "
             f"{sum(r.verdict == 'VALID' for r in ours)} valid, "
             f"{sum(r.verdict == 'INVALID' for r in ours)} invalid, "
             f"{sum(r.verdict not in ('VALID', 'INVALID') for r in ours)} not checkable "
             "(unified-planning cannot read the domain)"]
    if ratios:
        lines.append(f"- time, lingua-plan / driver where both solve: median "
                     f"{statistics.median(ratios):.2f}x over {len(ratios)} (target 1.1x)")
    if slow:
        lines.append(f"- where the driver takes >= 1 s: median {statistics.median(slow):.2f}x "
                     f"over {len(slow)} (target 1.05x)")
    return lines


def write(rows: list[Row], timeout: float, header: str, rerun: list[str]) -> None:
    again = (f" Re-run later with `--merge`: {', '.join(rerun)}." if rerun else "")
    lines = ["# The IPC suite: `lingua-plan solve` beside Fast Downward's driver", "",
             f"{header}; limit {timeout:g} s per run; each cell a fresh process; "
             "the driver runs `--alias lama-first`, `lingua-plan solve` its default planner; "
             f"lingua-pddl's bytecode compiled first, as `pip install` leaves it.{again}",
             "", *summary(rows, timeout), "",
             "| domain folder | problem | driver (s) | lingua-plan (s) | ratio | "
             "unified-planning | note |", "|---|---|---:|---:|---:|---|---|"]
    for r in rows:
        ratio = f"{r.ours / r.driver:.2f}x" if r.ours and r.driver else ""
        shown = "" if r.driver is None else f"{r.driver:.2f}"
        mine = "" if r.ours is None else f"{r.ours:.2f}"
        note = r.note.replace("|", "/")
        lines.append(f"| {r.folder} | {r.problem} | {shown} | {mine} | {ratio} | {r.verdict} | "
                     f"{note} |")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "ipc_suite.md").write_text("\n".join(lines) + "\n")
    kept = {"header": header, "timeout": timeout, "rerun": rerun,
            "rows": [dataclasses.asdict(r) for r in rows]}
    (RESULTS / "ipc_suite.json").write_text(json.dumps(kept, indent=0) + "\n")


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per run")
    parser.add_argument("--only", default="",
                        help="domain folders containing this text (or any of a comma list)")
    parser.add_argument("--limit", type=int, default=0, help="at most this many problems")
    parser.add_argument("--merge", action="store_true",
                        help="keep the other rows of results/ipc_suite.json")
    args = parser.parse_args()
    wanted = [w for w in args.only.split(",") if w] or [""]
    with (SUITE / "index.csv").open() as f:
        entries = [e for e in csv.DictReader(f)
                   if any(w in e["domain_folder"] for w in wanted)]
    if args.limit:
        entries = entries[:args.limit]
    # Our modules' bytecode, as `pip install` leaves it (this checkout may run with
    # PYTHONDONTWRITEBYTECODE, which would recompile them in every process).
    subprocess.run([python(), "-m", "compileall", "-q", str(ROOT / "src" / "lingua_pddl")],
                   check=False, capture_output=True)
    rows: list[Row] = []
    with tempfile.TemporaryDirectory(prefix="lingua-ipc-") as tmp:
        for entry in entries:
            row = run_row(entry, args.timeout, Path(tmp))
            rows.append(row)
            print(f"{row.folder:34} driver={row.driver} ours={row.ours} code={row.ours_code} "
                  f"{row.verdict} {row.note[:80]}", flush=True)
    header, rerun = f"Machine: {machine()}", []
    if args.merge:
        kept = json.loads((RESULTS / "ipc_suite.json").read_text())
        if kept["timeout"] != args.timeout:
            sys.exit(f"--merge: the kept rows ran with --timeout {kept['timeout']:g}")
        fresh = {r.folder: r for r in rows}
        header, rerun = kept["header"], sorted({*kept["rerun"], *fresh})
        rows = [fresh.get(r["folder"]) or Row(**r) for r in kept["rows"]]
    write(rows, args.timeout, header, rerun)
    return 0


if __name__ == "__main__":
    sys.exit(main())
