"""Text to validated plan in robot worlds of 100, 1,000 and 10,000 objects.

The worlds are those of scaled_worlds.py (household, humanoid, warehouse), each with three
instructions that name specific objects. For each instruction, in fresh processes:

- lingua-plan through the library (`load_world` + `plan_from_text` with the command line's
  1 s optimal-first search, the default planner): the wall time from reading the world file
  to the validated plan (the interpreter's own start-up is left out: see startup.py), the
  process's peak memory, the plan's cost, the subset rounds and objects;
- the command line, `lingua-plan plan TEXT --domain D --problem P --json` (start-up included);
- the same task on the whole world, exported by `lingua-plan export --goal ...` (the goal the
  instruction was read as), given to Fast Downward's driver (lama-first) and to
  unified-planning's OneshotPlanner with the fast-downward and pyperplan engines
  (PYTHONHASHSEED=0); a baseline that passes `--timeout` at one size is not run at the larger
  sizes of that domain;
- the cheapest plan of the whole world (`find_plan(..., optimal=True)`: no subsets), at the
  sizes of `--optimum-sizes`, to compare costs with.

With `--baseline SRC` the library runs a second time with SRC first on PYTHONPATH (a source
tree, e.g. `git archive HEAD src | tar -x -C /tmp/before`), for a before/after table.

Usage: python benchmarks/large_worlds.py [--sizes 100,1000,10000] [--runs 3] [--timeout 60]
           [--optimum-sizes 100] [--baseline SRC] [--no-baselines]
Writes benchmarks/results/large_worlds.md.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import sys
import tempfile
from pathlib import Path

from common import RESULTS, ROOT, machine, measure, python
from scaled_worlds import DOMAINS, OUT, write

# Instructions on each domain's bundled world: a warm-up, so that the timed run pays for no
# module imported on first use (start-up is startup.py's measure).
WARM_UP = {"household": "bring me the red cup", "humanoid": "pick up the bottle",
           "warehouse": "bring tote 1 to station 1"}

CHILD = """
import json, sys, time, resource
t0 = time.perf_counter()
from lingua_pddl.loading import load_domain, load_world
from lingua_pddl.pipeline import plan_from_text
domain, problem, text, optimum = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
bundle = load_domain(domain)
plan_from_text(sys.argv[6], bundle.domain, bundle.world, timeout=10, optimal_first=1.0)
t1 = time.perf_counter()
world = load_world(problem, bundle.domain)
out = plan_from_text(text, bundle.domain, world, timeout=float(sys.argv[5]), optimal_first=1.0)
t2 = time.perf_counter()
plan = out.plan
row = {"status": out.status, "wall": t2 - t1, "imports": t1 - t0,
       "goals": [[str(lit) for lit in stage] for stage in out.spec.stages],
       "steps": len(plan.steps) if plan else None, "cost": plan.cost if plan else None,
       "stats": dict(plan.stats) if plan else {},
       "scope": getattr(plan, "optimal_scope", None) if plan else None,
       "rss_before_optimum": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}
if optimum and out.task is not None:
    from lingua_pddl.pipeline import find_plan
    best = find_plan(out.task, optimal=True, timeout=float(sys.argv[5]))
    exact = best.planned and getattr(best, "optimal_scope", "world") == "world"
    row["optimum"] = best.cost if exact else None
    row["optimum_status"] = best.status.value
print("@@ROW " + json.dumps(row))
"""

UP = """
import sys, warnings
warnings.simplefilter("ignore")
from unified_planning.shortcuts import OneshotPlanner, get_environment
from unified_planning.io import PDDLReader
get_environment().credits_stream = None
get_environment().error_used_name = False  # household's type `place` is also an action name
problem = PDDLReader().parse_problem(sys.argv[1], sys.argv[2])
params = {"search": "gbf", "heuristic": "hff"} if sys.argv[3] == "pyperplan" else {}
with OneshotPlanner(name=sys.argv[3], params=params) as planner:
    result = planner.solve(problem)
plan = result.plan
print("LENGTH", len(plan.actions) if plan is not None else "none")
"""


def lingua(python_path: str | None, domain: str, problem: Path, text: str, optimum: bool,
           timeout: float) -> tuple[dict[str, object] | None, float]:
    """One library run in a fresh process: its row (None when it failed) and peak MB."""
    env_path = f"{python_path}:{os.environ.get('PYTHONPATH', '')}" if python_path else None
    cmd = [python(), "-c", CHILD, domain, str(problem), text, "1" if optimum else "0",
           str(timeout), WARM_UP[domain]]
    old = os.environ.get("PYTHONPATH")
    if env_path:
        os.environ["PYTHONPATH"] = env_path
    try:
        m = measure(cmd, timeout * (3 if optimum else 1.5))
    finally:
        if env_path:
            if old is None:
                os.environ.pop("PYTHONPATH")
            else:
                os.environ["PYTHONPATH"] = old
    found = re.search(r"@@ROW (.*)", m.out)
    if m.timed_out or not found:
        return None, m.peak_mb
    return json.loads(found.group(1)), m.peak_mb


def baselines(domain: str, problem: Path, goals: list[list[str]], timeout: float,
              skip: set[str], work: Path) -> dict[str, tuple[float | None, str]]:
    """name -> (wall, "") with a plan, (None, "timeout") or (None, why it failed)."""
    lingua_cli = str(Path(sys.executable).with_name("lingua-plan"))
    out_dir = work / "export"
    cmd = [lingua_cli, "export", "--domain", domain, "--problem", str(problem), "--out",
           str(out_dir), "--force"]
    for stage in goals:
        cmd += ["--goal", ", ".join(stage)]
    m = measure(cmd, timeout)
    if m.code != 0:
        return {}
    d, p = out_dir / "domain.pddl", out_dir / "problem.pddl"
    (work / "up.py").write_text(UP, encoding="utf-8")
    runs: dict[str, list[str]] = {
        "UP + pyperplan": [python(), str(work / "up.py"), str(d), str(p), "pyperplan"]}
    try:
        from lingua_pddl.planners.fast_downward import driver_path

        driver = driver_path()
        runs["Fast Downward driver"] = [python(), str(driver), "--plan-file",
                                        str(work / "sas_plan"), "--alias", "lama-first",
                                        str(d), str(p)]
        runs["UP + fast-downward"] = [python(), str(work / "up.py"), str(d), str(p),
                                      "fast-downward"]
    except Exception:  # not installed: those columns stay empty
        pass
    results = {}
    os.environ["PYTHONHASHSEED"] = "0"
    try:
        for name, run in runs.items():
            if name in skip:
                continue
            m = measure(run, timeout, cwd=work)
            found = re.search(r"LENGTH (\d+)|Plan length: (\d+) step", m.out)
            if m.timed_out:
                results[name] = (None, "timeout")
            elif found:
                results[name] = (m.wall, "")
            else:  # an error: its last line says which
                tail = [line.strip() for line in m.out.splitlines() if line.strip()
                        and not line.startswith(("@@peak", "Command exited"))]
                errors = [line for line in tail if "Error" in line] or tail
                results[name] = (None, errors[-1][:100] if errors else f"exit code {m.code}")
    finally:
        os.environ.pop("PYTHONHASHSEED", None)
    return results


def cli_wall(domain: str, problem: Path, text: str, timeout: float) -> tuple[float, float]:
    lingua_cli = str(Path(sys.executable).with_name("lingua-plan"))
    m = measure([lingua_cli, "plan", text, "--domain", domain, "--problem", str(problem),
                 "--json", "--timeout", str(timeout)], timeout * 1.5)
    return (float("nan") if m.timed_out else m.wall), m.peak_mb


def fmt(x: float | None, digits: int = 2) -> str:
    if x is None or x != x:
        return "timeout"
    return f"{x:.{digits}f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100,1000,10000")
    parser.add_argument("--domains", default=",".join(DOMAINS))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--optimum-sizes", default="100")
    parser.add_argument("--baseline", help="a source tree to measure too (before/after)")
    parser.add_argument("--no-baselines", action="store_true",
                        help="skip Fast Downward and unified-planning")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    optimum_sizes = {int(s) for s in args.optimum_sizes.split(",") if s}
    lines = ["# Large worlds: text to validated plan", "", f"Machine: {machine()}.", "",
             "Worlds from `scaled_worlds.py` (three instructions each). *lingua p50*: median "
             f"over instructions x {args.runs} runs of `load_world` + `plan_from_text` in a "
             "fresh process, after one instruction on the bundled world (start-up and first "
             "imports excluded); *peak*: the largest peak RSS of "
             "those processes; *CLI*: `lingua-plan plan TEXT --json`, start-up included, "
             "median over the instructions; *subset*: objects of the last subset planned on "
             "(rounds); the baselines plan on the exported whole-world task (median wall, "
             f"`timeout` after {args.timeout:g} s; a baseline that timed out is not run at "
             "larger sizes). *cost / optimum*: the plans' total cost beside the cheapest plan "
             "of the whole world (`--optimal`, no subsets), where computed.", ""]
    header = ("| domain | objects | lingua p50 (s) | max (s) | peak (MB) | CLI (s) | subset "
              "(rounds) | scope | cost / optimum |")
    rule = "|---|---:|---:|---:|---:|---:|---:|---|---|"
    if args.baseline:
        header += " before p50 (s) | before peak (MB) |"
        rule += "---:|---:|"
    base_names = ["Fast Downward driver", "UP + fast-downward", "UP + pyperplan"]
    if not args.no_baselines:
        header += "".join(f" {n} (s) |" for n in base_names)
        rule += "---:|" * len(base_names)
    lines += [header, rule]
    optimum_notes = []
    failures: set[str] = set()
    for domain in args.domains.split(","):
        skip: set[str] = set()
        before_timed_out = False
        for n in sizes:
            problem, texts = write(domain, n, OUT)
            walls, peaks, clis, scopes = [], [], [], set()
            costs, optima, subsets = [], [], []
            goals_of: dict[str, list[list[str]]] = {}
            for text in texts:
                for r in range(args.runs):
                    row, peak = lingua(None, domain, problem, text,
                                       optimum=(r == 0 and n in optimum_sizes),
                                       timeout=args.timeout)
                    peaks.append(row["rss_before_optimum"] if row else peak)  # type: ignore[arg-type]
                    if row is None or row["status"] != "planned":
                        walls.append(float("nan"))
                        print(f"{domain} {n} {text!r}: {row and row['status']}", file=sys.stderr)
                        continue
                    walls.append(float(row["wall"]))  # type: ignore[arg-type]
                    if r == 0:
                        goals_of[text] = row["goals"]  # type: ignore[assignment]
                        stats = row["stats"]
                        assert isinstance(stats, dict)
                        subsets.append(f"{int(stats.get('subset_objects', 0))}"
                                       f" ({int(stats.get('subset_rounds', 0))})")
                        scopes.add(str(row["scope"]))
                        costs.append(row["cost"])
                        if "optimum" in row:
                            optima.append(row["optimum"])
                clis.append(cli_wall(domain, problem, text, args.timeout)[0])
            ok = [w for w in walls if w == w]
            p50 = statistics.median(walls) if len(ok) * 2 > len(walls) else float("nan")
            cost = ", ".join(f"{c:g}" for c in costs)  # type: ignore[str-format]
            if optima:
                cost += " / " + ", ".join("?" if o is None else f"{o:g}"  # type: ignore[str-format]
                                          for o in optima)
                same = sum(1 for c, o in zip(costs, optima) if o is not None and c == o)
                optimum_notes.append(f"{domain} at {n}: {same} of {len(optima)} plans cost the "
                                     "whole world's optimum")
            cells = [domain, str(n), fmt(p50, 3), fmt(max(ok) if ok else None, 3),
                     f"{max(peaks):.0f}", fmt(statistics.median(clis)), "; ".join(subsets),
                     "/".join(sorted(scopes)), cost]
            if args.baseline:
                if before_timed_out:
                    cells += ["not run", ""]
                else:
                    bw, bp = [], []
                    for text in texts:
                        row, peak = lingua(args.baseline, domain, problem, text, False,
                                           args.timeout)
                        bw.append(float(row["wall"]) if row and row["status"] == "planned"
                                  else float("nan"))  # type: ignore[arg-type]
                        bp.append(peak)
                    ok_b = [w for w in bw if w == w]
                    before_timed_out = len(ok_b) * 2 <= len(bw)
                    cells += [fmt(statistics.median(bw) if not before_timed_out else None, 3),
                              f"{max(bp):.0f}"]
            if not args.no_baselines:
                per: dict[str, list[tuple[float | None, str]]] = {n: [] for n in base_names}
                with tempfile.TemporaryDirectory(prefix="lingua-large-") as tmp:
                    for goals in goals_of.values():
                        for name, outcome in baselines(domain, problem, goals, args.timeout,
                                                       skip, Path(tmp)).items():
                            per[name].append(outcome)
                for name in base_names:
                    outcomes = per[name]
                    walls_ok = [w for w, _ in outcomes if w is not None]
                    failed = [why for w, why in outcomes if w is None and why != "timeout"]
                    if name in skip:
                        cells.append("not run")
                    elif not outcomes:
                        cells.append("")
                    elif failed:
                        skip.add(name)
                        failures.add(f"{name} on {domain}: {failed[0]}")
                        cells.append("failed")
                    elif len(walls_ok) < len(outcomes):
                        skip.add(name)
                        cells.append(f"timeout ({len(walls_ok)}/{len(outcomes)} done)")
                    else:
                        cells.append(fmt(statistics.median(walls_ok)))
            lines.append("| " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
    lines += ["", *(f"- {note}" for note in optimum_notes)]
    lines += [f"- failed: {failure}" for failure in sorted(failures)]
    lines += [
        "- *before*: the same library call with the source tree given by `--baseline` (the "
        "whole world grounded for every instruction); a size where most of its runs passed "
        "the timeout is `timeout`, and larger sizes of that domain are not run.",
        "- *scope* `subset`: the 1 s optimal-first search found the plan on a sub-world, so it "
        "is the cheapest over those objects; *cost / optimum* says whether the whole world has "
        "a cheaper one.",
        "- The worlds are JSON files: the same world as YAML takes about 0.5 s more to read at "
        "10,000 objects (PyYAML's constructor).",
        "- An instruction with no plan is decided on the whole world (every round before it "
        "fails first): household at 100 objects, two items to hold at once, 1.1 s with "
        "subsets against 0.8 s on the whole world alone; at 1,000 objects it runs to the "
        "timeout either way.", ""]
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "large_worlds.md").write_text("\n".join(lines), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "benchmarks"))
    raise SystemExit(main())
