"""Compile + PDDL writing time of the humanoid domain scaled up: ours vs unified-planning's writer.

Compile = check the world and goal against the domain (make_task) and encode it (value objects,
stage checkpoints); then write domain.pddl and problem.pddl. Target: <= 50 ms at 200 objects.

Usage: python benchmarks/pddl_writing.py [--sizes 10,50,100,200] [--repeat 5]
Writes benchmarks/results/pddl_writing.md.
"""

from __future__ import annotations

import argparse
import sys
import time

from common import RESULTS, machine

from lingua_pddl.facts import Atom, Literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.world import World


def scaled_world(n: int):
    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(n)}
    objects["home"] = "location"
    objects.update({f"thing{i}": "item" for i in range(n)})
    facts = ["robot_at(room0)", "arm_is_free"] + [f"item_at(thing{i}, room{i})" for i in range(n)]
    world = World(objects=objects, facts=facts)
    goal = ((Literal(Atom("item_at", ("thing1", f"room{n - 1}"))),),)
    return domain, world, goal


def best_of(repeat: int, fn) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", default="10,50,100,200")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLWriter

    from lingua_pddl.compiler import to_up_problem

    get_environment().credits_stream = sys.stderr
    lines = ["# PDDL writing", "", f"Machine: {machine()}; best of {args.repeat} runs.", "",
             "Compile (make_task + encode) and write domain.pddl + problem.pddl of the humanoid "
             "scaled to n rooms and n items; target <= 50 ms at 200 objects.", "",
             "| objects | ours: compile + write (ms) | UP PDDLWriter (ms) | ratio |",
             "|---:|---:|---:|---:|"]
    for n in (int(s) for s in args.sizes.split(",")):
        domain, world, goal = scaled_world(n)

        def ours(domain=domain, world=world, goal=goal) -> None:  # type: ignore[no-untyped-def]
            encoded = encode_task(make_task(domain, world, goal))
            write_domain_pddl(encoded)
            write_problem_pddl(encoded)

        problem = to_up_problem(encode_task(make_task(domain, world, goal)))

        def theirs(problem=problem) -> None:  # type: ignore[no-untyped-def]
            writer = PDDLWriter(problem)
            writer.get_domain()
            writer.get_problem()

        a = best_of(args.repeat, ours) * 1000
        b = best_of(max(1, args.repeat // 2), theirs) * 1000
        lines.append(f"| {2 * n + 1} | {a:.1f} | {b:.1f} | {b / a:.0f}x |")
        print(lines[-1], flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "pddl_writing.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
