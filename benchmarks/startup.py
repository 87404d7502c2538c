"""Cold start: `lingua-plan "go to the table and pick up the bottle" --domain humanoid` in a
fresh process beside `python -c "import pydantic, yaml"`, measured in the same run.

Each round runs every command once, one after the other, so that the machine's load falls on
all of them alike: `lingua-plan` with its domain cached, with an empty cache (a first run) and
with no cache, the two references (`import pydantic, yaml`; `from pydantic import BaseModel,
Field`, what defining any pydantic model costs) and each --baseline tree's `lingua-plan`.
Reported: wall median and best, CPU median (user + system: less sensitive to the other load of
the machine), the ratio of the medians, peak memory, the most expensive imports (`-X
importtime`, median of 5 runs) and what the ROS wheels' start-up hook costs every Python
process of this environment.

Two conditions, because this environment sets PYTHONDONTWRITEBYTECODE=1 and the project is an
editable install, so every run compiles our sources again:
- `bytecode`: compiled modules cached (in a scratch PYTHONPYCACHEPREFIX, warmed first), as after
  `pip install lingua-pddl`, which compiles the package;
- `source`: no bytecode for our modules, as this checkout runs here.

Usage: python benchmarks/startup.py [--runs 20] [--baseline SRC ...] [--src SRC]
                                   [--condition bytecode|source|both]
Writes benchmarks/results/startup.md.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from common import RESULTS, Measure, machine, measure, python

COMMAND = ["go to the table and pick up the bottle", "--domain", "humanoid"]
IMPORTS = ["-c", "import pydantic, yaml"]
# What any pydantic model costs to define (BaseModel and Field: pydantic.main, pydantic.fields,
# annotated_types): a floor under a start-up that loads our models, which `import pydantic`
# alone does not pay.
MODELS = ["-c", "from pydantic import BaseModel, Field"]
TARGET_WALL = 0.25  # seconds, median
TARGET_RATIO = 1.5  # median wall / median of `python -c "import pydantic, yaml"`
TARGET_PEAK = 80  # MB
ROS_HOOK = "_ROS_WHEELS_BOOTSTRAP_COMPLETE"  # set by ros_wheels_bootstrapper when it re-execs


def lingua() -> str:
    return str(Path(python()).with_name("lingua-plan"))


def environment(condition: str, scratch: Path, src: str | None = None) -> dict[str, str]:
    """The environment of one measured command: as the user's shell has it, plus the condition."""
    env = dict(os.environ)
    env.pop(ROS_HOOK, None)  # a user's shell does not have it: every start pays the hook
    env.pop("PYTHONPYCACHEPREFIX", None)
    env["LINGUA_PDDL_CACHE_DIR"] = str(scratch / "domain-cache")
    if condition == "bytecode":
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = str(scratch / "pycache")
    else:
        env["PYTHONDONTWRITEBYTECODE"] = "1"
    if src is not None:  # a source tree other than the installed one (the console script's
        env["PYTHONPATH"] = src  # import resolves on PYTHONPATH first)
    return env


# CPU seconds (user + system) of each measured command, by the Measure it gave.
CPU: dict[int, float] = {}


def run(cmd: list[str], env: dict[str, str]) -> Measure:
    """`measure` in `env`; the command's CPU time (less sensitive than wall time to what else
    runs on the machine) goes to CPU."""
    old = dict(os.environ)
    os.environ.clear()
    os.environ.update(env)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        result = measure(cmd, timeout=60)
    finally:
        os.environ.clear()
        os.environ.update(old)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    CPU[id(result)] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return result


def summary(runs: list[Measure]) -> dict[str, float]:
    ok = [r for r in runs if r.code == 0]
    if not ok:
        return {"n": 0, "best": float("nan"), "median": float("nan"), "peak": float("nan"),
                "cpu": float("nan")}
    walls = [r.wall for r in ok]
    return {"n": len(ok), "best": min(walls), "median": statistics.median(walls),
            "peak": statistics.median(r.peak_mb for r in ok),
            "cpu": statistics.median(CPU.get(id(r), float("nan")) for r in ok)}


def import_costs(env: dict[str, str], repeats: int = 5) -> dict[str, tuple[float, float, int]]:
    """module -> (median self ms, median cumulative ms, depth) over `repeats` importtime runs."""
    seen: dict[str, list[tuple[int, int, int]]] = {}
    for _ in range(repeats):
        proc = subprocess.run([python(), "-X", "importtime", lingua(), *COMMAND],
                              capture_output=True, text=True, env={**env, ROS_HOOK: "1"})
        for line in proc.stderr.splitlines():
            m = re.match(r"import time:\s+(\d+) \|\s+(\d+) \|( *)(\S+)", line)
            if m:
                depth = (len(m.group(3)) - 1) // 2
                seen.setdefault(m.group(4), []).append((int(m.group(1)), int(m.group(2)),
                                                        depth))
    return {name: (statistics.median(s for s, _, _ in rows) / 1000,
                   statistics.median(c for _, c, _ in rows) / 1000, rows[0][2])
            for name, rows in seen.items()}


def ros_hook_cost(runs: int) -> tuple[float, float]:
    """Median wall of `python -c pass` with the ROS wheels' start-up hook and without it."""
    env = {k: v for k, v in os.environ.items() if k != ROS_HOOK}
    with_hook = [run([python(), "-c", "pass"], env).wall for _ in range(runs)]
    without = [run([python(), "-c", "pass"], {**env, ROS_HOOK: "1"}).wall for _ in range(runs)]
    return statistics.median(with_hook), statistics.median(without)


def measure_condition(condition: str, runs: int, baselines: list[str],
                      src: str | None = None) -> list[str]:
    with tempfile.TemporaryDirectory(prefix="lingua-startup-") as tmp:
        scratch = Path(tmp)
        env = environment(condition, scratch, src)
        base_envs = [environment(condition, scratch / f"baseline-{i}", src)
                     for i, src in enumerate(baselines)]
        # Warm-up: bytecode (in the bytecode condition) and the domain cache.
        for _ in range(2):
            run([lingua(), *COMMAND], env)
            run([python(), *IMPORTS], env)
            for base_env in base_envs:
                run([lingua(), *COMMAND], base_env)
        plan: list[Measure] = []
        imports: list[Measure] = []
        models: list[Measure] = []
        uncached: list[Measure] = []
        before: list[list[Measure]] = [[] for _ in baselines]
        first: list[Measure] = []  # the first run of a domain: an empty domain cache each time
        for n in range(runs):
            plan.append(run([lingua(), *COMMAND], env))
            imports.append(run([python(), *IMPORTS], env))
            models.append(run([python(), *MODELS], env))
            uncached.append(run([lingua(), *COMMAND], {**env, "LINGUA_PDDL_CACHE_DIR": ""}))
            first.append(run([lingua(), *COMMAND],
                             {**env, "LINGUA_PDDL_CACHE_DIR": str(scratch / f"empty-{n}")}))
            for base_env, measured in zip(base_envs, before):
                measured.append(run([lingua(), *COMMAND], base_env))
        costs = import_costs(env)
        base_costs = import_costs(base_envs[0]) if base_envs else None

    p, i, f, m = summary(plan), summary(imports), summary(first), summary(models)
    ratio = p["median"] / i["median"]

    def row(what: str, s: dict[str, float]) -> str:
        return (f"| {what} | {s['best']:.3f} | {s['median']:.3f} | {s['cpu']:.3f} | "
                f"{s['peak']:.1f} |")

    ok = "yes" if p["median"] <= TARGET_WALL and ratio <= TARGET_RATIO else "no"
    lines = [f"## Condition: {condition}", "",
             f"{p['n']}/{len(plan)} runs of the command succeeded; rounds interleave the "
             "commands.", "",
             "| | wall best (s) | wall median (s) | CPU median (s) | peak memory (MB) |",
             "|---|---:|---:|---:|---:|",
             row("`lingua-plan` (domain cached)", p),
             row("`lingua-plan`, first run (empty domain cache)", f),
             row("`lingua-plan`, no domain cache (`LINGUA_PDDL_CACHE_DIR=`)", summary(uncached)),
             row("`python -c \"import pydantic, yaml\"`", i),
             row("`python -c \"from pydantic import BaseModel, Field\"`", m)]
    for src, measured in zip(baselines, before):
        lines.append(row(f"baseline `lingua-plan` ({src})", summary(measured)))
    lines += ["", f"Ratio of wall medians: **{ratio:.2f}x** `import pydantic, yaml` "
              f"(target <= {TARGET_RATIO}x; of CPU medians {p['cpu'] / i['cpu']:.2f}x); "
              f"median **{p['median']:.3f} s** (target <= "
              f"{TARGET_WALL} s); peak memory target {TARGET_PEAK} MB. Both targets met: {ok}.",
              "", f"Defining a pydantic model at all (`BaseModel`, `Field`) is already "
              f"{m['median'] / i['median']:.2f}x the reference (CPU {m['cpu'] / i['cpu']:.2f}x) "
              "before any of our code runs: `import pydantic` alone is lazy and loads neither.",
              ""]
    for src, measured in zip(baselines, before):
        b = summary(measured)
        lines += [f"Baseline {src}: ratio {b['median'] / i['median']:.2f}x; wall median "
                  f"{b['median']:.3f} s (CPU {b['cpu']:.3f} s) against this tree's "
                  f"{p['median']:.3f} s (CPU {p['cpu']:.3f} s).", ""]
    if baselines:
        lines += [f"Imports: the baseline column is {baselines[0]}.", ""]
    lines += import_table(costs, base_costs)
    return lines


def import_table(costs: dict[str, tuple[float, float, int]],
                 base: dict[str, tuple[float, float, int]] | None, top: int = 15) -> list[str]:
    """The most expensive imports (top level and their children) and our own modules."""
    head = "| module | cumulative ms | self ms |" + (
        " baseline cumulative ms | baseline self ms |" if base else "")
    rule = "|---|---:|---:|" + ("---:|---:|" if base else "")

    def row(name: str) -> str:
        self_ms, cum, _ = costs[name]
        text = f"| {name} | {cum:.1f} | {self_ms:.1f} |"
        if base is not None:
            text += f" {base[name][1]:.1f} | {base[name][0]:.1f} |" if name in base else " - | - |"
        return text

    tops = sorted((n for n, (_, _, d) in costs.items() if d <= 1), key=lambda n: -costs[n][1])
    ours = sorted((n for n in costs if n.startswith("lingua_pddl")), key=lambda n: -costs[n][0])
    lines = ["Most expensive imports (top level and their direct children; `-X importtime`, "
             "median of 5 runs, which adds its own overhead):", "", head, rule]
    lines += [row(n) for n in tops[:top]]
    lines += ["", "Our modules by their own import time:", "", head, rule]
    lines += [row(n) for n in ours]
    if base is not None:
        gone = sorted((n for n in base if n.startswith("lingua_pddl") and n not in costs),
                      key=lambda n: -base[n][1])
        if gone:
            lines += ["", "Baseline modules no longer imported: "
                      + ", ".join(f"{n} ({base[n][1]:.1f} ms)" for n in gone) + "."]
    third = sorted({n.split(".")[0] for n in (base or {}) if n.split(".")[0] not in
                    {m.split(".")[0] for m in costs}})
    if third:
        lines += ["", "Packages the baseline imported and this tree does not: "
                  + ", ".join(third) + "."]
    return [*lines, ""]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--baseline", action="append", default=[],
                        help="a source tree (its src/) to measure beside; repeatable")
    parser.add_argument("--condition", choices=["bytecode", "source", "both"], default="both")
    parser.add_argument("--src", help="measure this source tree (its src/) instead of the "
                        "installed one, e.g. a copy that nobody edits during the run")
    args = parser.parse_args()
    conditions = ["bytecode", "source"] if args.condition == "both" else [args.condition]
    hook, bare = ros_hook_cost(max(10, args.runs))
    lines = ["# Cold start", "", f"Machine: {machine()}.", "",
             f"`lingua-plan \"{COMMAND[0]}\" --domain humanoid`"
             + (f" (the tree {args.src})" if args.src else "")
             + f", {args.runs} runs per command "
             f"and condition. Targets: median <= {TARGET_WALL} s and <= {TARGET_RATIO}x "
             "`python -c \"import pydantic, yaml\"` measured in the same run.", "",
             f"ROS wheels' start-up hook (`ros_wheels_bootstrapper`, a .pth of the `ros` extra "
             f"that re-executes the interpreter): `python -c pass` takes {hook:.3f} s with it, "
             f"{bare:.3f} s without; every command below pays it.", ""]
    for condition in conditions:
        lines += measure_condition(condition, args.runs, args.baseline, args.src)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "startup.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
