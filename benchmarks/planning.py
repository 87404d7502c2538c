"""Planning speed: lingua-plan end to end beside the planners it drives, in separate processes.

For each instance (IPC domains from benchmarks/data/ipc and the humanoid robot scaled to n
locations and n items), in the same run: `lingua-plan solve` with pyperplan and with Fast
Downward, Fast Downward's own driver (lama-first), pyperplan's own command line (gbf + hff), and
unified-planning's OneshotPlanner with each engine as a user would call it. Wall time, peak
memory, plan length, and the ratio of lingua-plan to the direct planner.

Usage: python benchmarks/planning.py [--quick] [--timeout S]
Writes benchmarks/results/planning.md (and planning_scaling.png with matplotlib).
"""

from __future__ import annotations

import argparse
import math
import re
import shutil
import sys
import tempfile
from pathlib import Path

from common import RESULTS, ROOT, machine, measure, python

IPC = ROOT / "benchmarks" / "data" / "ipc"
QUICK = [("blocks", "probBLOCKS-4-0"), ("blocks", "probBLOCKS-8-0"), ("gripper", "prob01"),
         ("gripper", "prob05"), ("logistics00", "probLOGISTICS-4-0"), ("miconic", "s5-0"),
         ("visitall-opt11-strips", "problem03-full")]
FULL_SKIP = {"elevators-sat08-strips", "logistics00-fixed"}  # numeric costs; a UP-only variant
SIZES_QUICK = [10, 25]
SIZES_FULL = [10, 25, 50, 100, 200]

UP_SCRIPT = """
import sys, warnings
warnings.simplefilter("ignore")
from unified_planning.shortcuts import OneshotPlanner, get_environment
from unified_planning.io import PDDLReader
get_environment().credits_stream = None
problem = PDDLReader().parse_problem(sys.argv[1], sys.argv[2])
params = {"search": "gbf", "heuristic": "hff"} if sys.argv[3] == "pyperplan" else {}
with OneshotPlanner(name=sys.argv[3], params=params) as planner:
    result = planner.solve(problem)
plan = result.plan
print("LENGTH", len(plan.actions) if plan is not None else "none")
"""


def fd_driver() -> Path | None:
    try:
        from lingua_pddl.planners.fast_downward import driver_path

        return driver_path()
    except Exception:  # not installed: the FD columns stay empty
        return None


def methods(domain: Path, problem: Path, work: Path) -> dict[str, list[str]]:
    lingua = str(Path(sys.executable).with_name("lingua-plan"))
    out = {
        # Named: `auto` is Fast Downward when its extra is installed.
        "lingua-plan (pyperplan)": [lingua, "solve", str(domain), str(problem),
                                    "--planner", "pyperplan"],
        "pyperplan CLI": [python(), "-m", "pyperplan", "-s", "gbf", "-H", "hff", str(domain),
                          str(problem)],
        "UP + pyperplan": [python(), str(work / "up.py"), str(domain), str(problem),
                           "pyperplan"],
    }
    driver = fd_driver()
    if driver is not None:
        out["lingua-plan (fast-downward)"] = [lingua, "solve", str(domain), str(problem),
                                              "--planner", "fast-downward"]
        out["Fast Downward driver"] = [python(), str(driver), "--plan-file",
                                       str(work / "sas_plan"), "--alias", "lama-first",
                                       str(domain), str(problem)]
        out["UP + fast-downward"] = [python(), str(work / "up.py"), str(domain), str(problem),
                                     "fast-downward"]
    return out


def plan_length(name: str, text: str, work: Path) -> int | None:
    if name.startswith("lingua-plan"):
        steps = [line for line in text.splitlines() if line.startswith("(")]
        return len(steps) if steps else None
    if name == "pyperplan CLI":
        m = re.search(r"Plan length: (\d+)", text)
        return int(m.group(1)) if m else None
    if name == "Fast Downward driver":
        m = re.search(r"Plan length: (\d+) step", text)
        return int(m.group(1)) if m else None
    m = re.search(r"LENGTH (\d+)", text)
    return int(m.group(1)) if m else None


DIRECT = {"lingua-plan (pyperplan)": "pyperplan CLI",
          "lingua-plan (fast-downward)": "Fast Downward driver"}


def scaled_instance(n: int, folder: Path) -> tuple[Path, Path]:
    """The humanoid with n rooms and n items; two items to move."""
    from lingua_pddl.facts import Atom, Literal
    from lingua_pddl.loading import load_domain
    from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
    from lingua_pddl.task import encode_task, make_task
    from lingua_pddl.world import World

    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(n)}
    objects["home"] = "location"
    objects.update({f"thing{i}": "item" for i in range(n)})
    facts = ["robot_at(room0)", "arm_is_free"] + [f"item_at(thing{i}, room{i})"
                                                  for i in range(n)]
    goal = (Literal(Atom("item_at", ("thing1", f"room{n - 1}"))),
            Literal(Atom("item_at", (f"thing{n - 1}", "room1"))))
    encoded = encode_task(make_task(domain, World(objects=objects, facts=facts), (goal,)))
    d, p = folder / f"humanoid{n}-domain.pddl", folder / f"humanoid{n}.pddl"
    d.write_text(write_domain_pddl(encoded))
    p.write_text(write_problem_pddl(encoded))
    return d, p


# Instances where the direct planner takes 0.5 s or more here, for the interleaved ratio check.
RATIO_FD = [("logistics98", "prob10"), ("logistics98", "prob25"), ("miconic", "s30-0"),
            ("visitall-sat11-strips", "problem20"), ("visitall-sat11-strips", "problem30")]
RATIO_PYPERPLAN = [("blocks", "probBLOCKS-8-0"), ("gripper", "prob05"), ("gripper", "prob08"),
                   ("miconic", "s10-0"), ("logistics00", "probLOGISTICS-10-0"),
                   ("logistics00", "probLOGISTICS-15-0")]


def ratios(repeats: int, timeout: float) -> int:
    """lingua-plan / the direct planner, interleaved (A B A B ...) and compared by median.

    One-off cells of the full table move by up to 2x on this shared machine; alternating the two
    commands and taking medians removes the drift between them.
    """
    import statistics

    lines = ["# Planning: interleaved ratios", "", f"Machine: {machine()}; each pair run "
             f"{repeats} times alternately, medians compared.", "",
             "| instance | lingua-plan | direct planner | lingua (s) | direct (s) | ratio |",
             "|---|---|---|---:|---:|---:|"]
    with tempfile.TemporaryDirectory(prefix="lingua-ratio-") as tmp:
        work = Path(tmp)
        (work / "up.py").write_text(UP_SCRIPT)
        for pairs, ours_name, direct_name in (
                (RATIO_FD, "lingua-plan (fast-downward)", "Fast Downward driver"),
                (RATIO_PYPERPLAN, "lingua-plan (pyperplan)", "pyperplan CLI")):
            for folder, problem in pairs:
                copy = work / folder
                if not copy.exists():
                    shutil.copytree(IPC / folder, copy)
                cmds = methods(copy / "domain.pddl", copy / f"{problem}.pddl", work)
                a, b = [], []
                for _ in range(repeats):
                    a.append(measure(cmds[ours_name], timeout, cwd=work).wall)
                    b.append(measure(cmds[direct_name], timeout, cwd=work).wall)
                ma, mb = statistics.median(a), statistics.median(b)
                lines.append(f"| {folder}/{problem} | {ours_name} | {direct_name} | {ma:.2f} | "
                             f"{mb:.2f} | {ma / mb:.2f}x |")
                print(lines[-1], flush=True)
    (RESULTS / "planning_ratios.md").write_text("\n".join(lines) + "\n")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="a subset that runs in ~2 minutes")
    parser.add_argument("--timeout", type=float, default=None)
    parser.add_argument("--ratios", type=int, metavar="N",
                        help="only the interleaved ratio check, N runs per command")
    args = parser.parse_args()
    if args.ratios:
        RESULTS.mkdir(parents=True, exist_ok=True)
        return ratios(args.ratios, args.timeout or 60.0)
    timeout = args.timeout or (20.0 if args.quick else 60.0)
    RESULTS.mkdir(parents=True, exist_ok=True)
    rows: list[tuple[str, str, float, float, int | None, bool]] = []
    with tempfile.TemporaryDirectory(prefix="lingua-bench-") as tmp:
        work = Path(tmp)
        (work / "up.py").write_text(UP_SCRIPT)
        instances: list[tuple[str, Path, Path]] = []
        if args.quick:
            chosen = QUICK
        else:
            chosen = [(d.name, p.stem) for d in sorted(IPC.iterdir())
                      if d.is_dir() and d.name not in FULL_SKIP
                      for p in sorted(d.glob("*.pddl")) if p.name != "domain.pddl"]
        for folder, problem in chosen:
            copy = work / folder
            if not copy.exists():
                shutil.copytree(IPC / folder, copy)
            instances.append((f"{folder}/{problem}", copy / "domain.pddl",
                              copy / f"{problem}.pddl"))
        for n in SIZES_QUICK if args.quick else SIZES_FULL:
            d, p = scaled_instance(n, work)
            instances.append((f"humanoid n={n}", d, p))
        for label, domain, problem in instances:
            for name, cmd in methods(domain, problem, work).items():
                m = measure(cmd, timeout, cwd=work)
                length = None if m.timed_out or m.code not in (0,) else plan_length(
                    name, m.out, work)
                rows.append((label, name, m.wall, m.peak_mb, length, m.timed_out))
                status = "timeout" if m.timed_out else f"{m.wall:.2f}s {m.peak_mb:.0f}MB " \
                    f"len={length}"
                print(f"{label:38} {name:28} {status}", flush=True)
    write_results(rows, timeout, args.quick)
    return 0


def target_lines(rows, by) -> list[str]:
    """The speed targets: lingua-plan / the direct planner, where the direct one is not trivial."""
    out = ["Targets (ratios measured in this run):", ""]
    for name, direct, floor in (("lingua-plan (fast-downward)", "Fast Downward driver", 0.5),
                                ("lingua-plan (pyperplan)", "pyperplan CLI", 0.5)):
        pairs = [(r[0], r[2] / by[(r[0], direct)][2]) for r in rows
                 if r[1] == name and not r[5] and (r[0], direct) in by
                 and not by[(r[0], direct)][5]]
        big = [(label, x) for label, x in pairs if by[(label, direct)][2] >= floor]
        small = [x for label, x in pairs if by[(label, direct)][2] < floor]
        if big:
            worst = max(big, key=lambda p: p[1])
            met = sum(x <= 1.1 for _, x in big)
            out.append(f"- {name} / {direct}, where {direct} takes >= {floor:g} s: "
                       f"{met}/{len(big)} within 1.1x (median "
                       f"{sorted(x for _, x in big)[len(big) // 2]:.2f}x, worst {worst[1]:.2f}x "
                       f"on {worst[0]})")
        if small:
            out.append(f"- {name} / {direct}, where {direct} takes < {floor:g} s: median "
                       f"{sorted(small)[len(small) // 2]:.2f}x over {len(small)} instances "
                       "(a fixed start-up cost dominates, see below)")
    return out


def write_results(rows, timeout: float, quick: bool) -> None:
    by = {(r[0], r[1]): r for r in rows}
    lines = [f"# Planning ({'quick' if quick else 'full'} run)", "", f"Machine: {machine()}; "
             f"timeout {timeout:g} s per run; every cell is a separate process.", "",
             *target_lines(rows, by), "",
             "| instance | method | wall (s) | peak (MB) | plan length | ratio to direct |",
             "|---|---|---:|---:|---:|---:|"]
    for label, name, wall, peak, length, timed_out in rows:
        ratio = ""
        direct = DIRECT.get(name)
        if direct and (label, direct) in by and not timed_out and not by[(label, direct)][5]:
            ratio = f"{wall / by[(label, direct)][2]:.2f}x"
        shown = "timeout" if timed_out else f"{wall:.2f}"
        peak_text = "" if math.isnan(peak) else f"{peak:.0f}"
        lines.append(f"| {label} | {name} | {shown} | {peak_text} | "
                     f"{'' if length is None else length} | {ratio} |")
    (RESULTS / "planning.md").write_text("\n".join(lines) + "\n")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    scaled = [r for r in rows if r[0].startswith("humanoid n=")]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    for name in dict.fromkeys(r[1] for r in scaled):
        pts = [(int(r[0].split("=")[1]), r[2]) for r in scaled if r[1] == name and not r[5]]
        if pts:
            left.plot(*zip(*pts), marker="o", label=name)
    left.set(xlabel="n (locations = items)", ylabel="wall time (s)", yscale="log",
             title="humanoid scaled: time vs n")
    left.legend(fontsize=7)
    for name, direct in DIRECT.items():
        pts = [(int(r[0].split("=")[1]), r[2] / by[(r[0], direct)][2]) for r in scaled
               if r[1] == name and not r[5] and (r[0], direct) in by and not by[(r[0], direct)][5]]
        if pts:
            right.plot(*zip(*pts), marker="o", label=f"{name} / {direct}")
    right.axhline(1.1, color="grey", linestyle="--", linewidth=0.8)
    right.set(xlabel="n", ylabel="ratio", title="lingua-plan / direct planner")
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(RESULTS / "planning_scaling.png", dpi=90)


if __name__ == "__main__":
    sys.exit(main())
