"""Where `--planner auto` should switch from in-process pyperplan to Fast Downward's driver.

The humanoid scaled to n rooms and n items (goal: two items swapped), planned by the library's
`find_plan` with each planner in this process, median of three; the task size is
`planners.base.task_size` (groundings before reachability). `AUTO_CROSSOVER` in
`planners/base.py` is taken from this table. Writes `results/planner_choice.md`.
Run with PYTHONHASHSEED fixed: pyperplan's search time varies between processes otherwise.
"""

from __future__ import annotations

import statistics
import sys
import time

from common import RESULTS, machine

from lingua_pddl.facts import Atom, Literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import AUTO_CROSSOVER, auto_planner, task_size
from lingua_pddl.task import PlanningTask, encode_task, make_task
from lingua_pddl.world import World

SIZES = [4, 8, 12, 16, 20, 24, 32, 48]


def scaled(n: int) -> PlanningTask:
    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(n)}
    objects.update({f"thing{i}": "item" for i in range(n)})
    facts = ["robot_at(room0)", "arm_is_free"] + [f"item_at(thing{i}, room{i})"
                                                  for i in range(n)]
    goal = (Literal(Atom("item_at", ("thing1", f"room{n - 1}"))),
            Literal(Atom("item_at", (f"thing{n - 1}", "room1"))))
    return make_task(domain, World(objects=objects, facts=facts), (goal,))


def seconds(task: PlanningTask, planner: str) -> float:
    runs = []
    for _ in range(3):
        start = time.perf_counter()
        result = find_plan(task, planner=planner, timeout=60)
        runs.append(time.perf_counter() - start)
        if not result.planned:
            return float("nan")
    return statistics.median(runs)


def main() -> int:
    lines = ["# `--planner auto`: pyperplan in-process or Fast Downward's driver", "",
             f"Machine: {machine()}. The humanoid with n rooms and n items, `find_plan` "
             "median of 3 runs per planner.", "",
             f"`AUTO_CROSSOVER` = {AUTO_CROSSOVER} groundings.", "",
             "| n | groundings | pyperplan (s) | fast-downward (s) | faster | auto picks |",
             "|---:|---:|---:|---:|---|---|"]
    for n in SIZES:
        task = scaled(n)
        encoded = encode_task(task)
        py, fd = seconds(task, "pyperplan"), seconds(task, "fast-downward")
        faster = "pyperplan" if py < fd else "fast-downward"
        lines.append(f"| {n} | {task_size(encoded)} | {py:.3f} | {fd:.3f} | {faster} | "
                     f"{auto_planner(encoded)[0]} |")
        print(lines[-1], flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "planner_choice.md").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
