# SPDX-License-Identifier: MIT
"""Pairs of facts that can never hold together (h^2 reachability), to prove goals unsolvable.

A fact pair {a, q} is reachable when both hold initially, or some action whose preconditions are
pairwise reachable adds both, or adds a and leaves a fact q untouched that is reachable together
with each of its preconditions. A goal with an unreachable pair has no plan: "holding(red_cup)
and holding(white_cup) can never hold at the same time". The analysis is polynomial but grows
with actions x facts, so it only runs on tasks below a size bound.
"""

from __future__ import annotations

from collections import defaultdict
from itertools import combinations

from lingua_pddl.grounding import GroundTask

# Above this many (action x fact) pairs the analysis is skipped: it would cost more than it saves.
MAX_WORK = 250_000


def is_small_enough(ground: GroundTask) -> bool:
    """True when h^2 reachability is cheap enough to run on this task."""
    return len(ground.actions) * max(1, len(ground.facts)) <= MAX_WORK


def unreachable_goal_pair(ground: GroundTask) -> tuple[str, str] | None:
    """Return two goal facts that can never hold together, or None when there is none.

    A goal fact that is unreachable on its own is returned paired with itself.
    """
    reached: set[str] = set(ground.init)
    # fact -> the facts it can hold together with (symmetric).
    together: dict[str, set[str]] = defaultdict(set)
    for a, b in combinations(ground.init, 2):
        together[a].add(b)
        together[b].add(a)
    changed = True
    while changed:
        changed = False
        for action in ground.actions:
            pre = action.pre
            if not pre <= reached:
                continue
            if any(q not in together[p] for p, q in combinations(pre, 2)):
                continue
            for a in action.add:
                if a not in reached:
                    reached.add(a)
                    changed = True
            for a, b in combinations(action.add, 2):
                if b not in together[a]:
                    together[a].add(b)
                    together[b].add(a)
                    changed = True
            candidates = reached - action.delete - action.add
            for p in pre:
                candidates &= together[p] | {p}
            for a in action.add:
                new = candidates - together[a] - {a}
                if new:
                    together[a] |= new
                    for q in new:
                        together[q].add(a)
                    changed = True
    goal = sorted(ground.goal)
    for fact in goal:
        if fact not in reached:
            return fact, fact
    for a, b in combinations(goal, 2):
        if b not in together[a]:
            return a, b
    return None
