"""Compile + PDDL writing time of the humanoid domain scaled up: ours vs unified-planning's writer.

Usage: python benchmarks/pddl_writing.py [--sizes 10,50,100,200] [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

from lingua_pddl.facts import Atom, Literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.world import World


def scaled_task(n: int):
    domain = load_domain("humanoid").domain
    objects = {f"room{i}": "location" for i in range(n)}
    objects["home"] = "location"
    objects.update({f"thing{i}": "item" for i in range(n)})
    facts = ["robot_at(room0)", "arm_is_free"] + [f"item_at(thing{i}, room{i})" for i in range(n)]
    world = World(objects=objects, facts=facts)
    goal = ((Literal(Atom("item_at", ("thing1", f"room{n - 1}"))),),)
    return make_task(domain, world, goal)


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
    print(f"# {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, {time.strftime('%Y-%m-%d')}")
    print("| objects | ours: encode + write (ms) | UP PDDLWriter (ms) | ratio |")
    print("|---:|---:|---:|---:|")
    for n in (int(s) for s in args.sizes.split(",")):
        task = scaled_task(n)

        def ours(task=task) -> None:  # type: ignore[no-untyped-def]
            encoded = encode_task(task)
            write_domain_pddl(encoded)
            write_problem_pddl(encoded)

        problem = to_up_problem(encode_task(task))

        def theirs(problem=problem) -> None:  # type: ignore[no-untyped-def]
            writer = PDDLWriter(problem)
            writer.get_domain()
            writer.get_problem()

        a = best_of(args.repeat, ours) * 1000
        b = best_of(max(1, args.repeat // 2), theirs) * 1000
        print(f"| {2 * n + 1} | {a:.1f} | {b:.1f} | {b / a:.0f}x |")


if __name__ == "__main__":
    main()
