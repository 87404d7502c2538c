"""A brute-force reference planner, written independently of lingua_pddl's grounding and search.

Ground actions are every type-correct assignment of objects to parameters; states are frozensets
of (predicate, args) tuples; stages are reached in order, and from the second stage on a positive
goal fact must become true after the previous stage was reached unless it held from the start.
A stage that asks again for a positive fact of an earlier stage does an act again: there a fact
of a predicate no action makes false also counts when a step makes it true while it holds.
"""

from __future__ import annotations

import heapq
import itertools


def objects_of(domain, world):
    objs = {c.name: c.type for c in domain.constants}
    objs.update({o.name: o.type for o in world.objects})
    return objs


def ground_actions(domain, world):
    objs = objects_of(domain, world)
    out = []
    for cap in domain.capabilities:
        params = cap.pddl_parameters()
        pools = [[o for o, t in sorted(objs.items()) if domain.is_subtype(t, p.type)]
                 for p in params]
        for combo in itertools.product(*pools):
            b = dict(zip((p.name for p in params), combo))
            if any((b.get(e.left, e.left) == b.get(e.right, e.right)) != e.equal
                   for e in cap.equalities):
                continue

            def g(atom, b=b):
                return (atom.predicate, tuple(b.get(a, a) for a in atom.args))

            out.append((cap.name, combo, cap.cost,
                        frozenset(g(a) for a in cap.preconditions),
                        frozenset(g(a) for a in cap.negative_preconditions),
                        frozenset(g(a) for a in cap.add_effects),
                        frozenset(g(a) for a in cap.delete_effects)))
    return out


def _lits(stages):
    return [[((lit.atom.predicate, lit.atom.args), lit.positive) for lit in st] for st in stages]


def acts_of(domain):
    """Predicates no action makes false (records of acts)."""
    deleted = {a.predicate for c in domain.capabilities for a in c.delete_effects}
    deleted |= {a.predicate for c in domain.capabilities for e in c.conditional_effects
                for a in e.delete}
    deleted |= {r.head.predicate for r in domain.derived}
    return {p.name for p in domain.predicates} - deleted


class Progress:
    def __init__(self, stages, init, domain):
        self.stages = _lits(stages)
        self.init = init
        self.acts = acts_of(domain)
        seen = set()
        self.again = set()
        for k, stage in enumerate(self.stages):
            if k and any(pos and f in seen for f, pos in stage):
                self.again.add(k)
            seen |= {f for f, pos in stage if pos}

    def start(self, state):
        return self.advance(state, 0, frozenset(), frozenset())

    def advance(self, state, k, fresh, newly, added=frozenset()):
        while k < len(self.stages):
            stage = self.stages[k]
            redone = added if k in self.again else frozenset()
            fresh = fresh | {f for f, pos in stage if pos and (
                f in newly or (f in redone and f[0] in self.acts))}
            ok = all((f in state) == pos for f, pos in stage) and all(
                k == 0 or not pos or f in self.init or f in fresh for f, pos in stage)
            if not ok:
                break
            k += 1
            fresh = frozenset()
            newly = added = frozenset()  # the step that reached stage k does not count for k+1
        return k, fresh


def successors(actions, state):
    for name, args, cost, pre, neg, add, dele in actions:
        if pre <= state and not (neg & state):
            yield name, args, cost, add, (state - dele) | add


def shortest(domain, world, stages, max_states=50000, by_cost=False):
    """Return (cost or length, plan) of a best plan, None if none exists, or "too big"."""
    actions = ground_actions(domain, world)
    init = frozenset((a.predicate, a.args) for a in world.facts)
    prog = Progress(stages, init, domain)
    k0, f0 = prog.start(init)
    if k0 == len(prog.stages):
        return 0, []
    start = (init, k0, f0)
    best = {start: 0}
    parent = {}
    tie = itertools.count()
    queue = [(0, next(tie), start)]
    while queue:
        g, _, node = heapq.heappop(queue)
        if g > best[node]:
            continue
        state, k, fresh = node
        if k == len(prog.stages):
            plan = []
            while node in parent:
                node, step = parent[node]
                plan.append(step)
            return g, plan[::-1]
        for name, args, cost, add, succ in successors(actions, state):
            k2, fresh2 = prog.advance(succ, k, fresh, succ - state, add)
            nxt = (succ, k2, fresh2)
            g2 = g + (cost if by_cost else 1)
            if g2 < best.get(nxt, float("inf")):
                best[nxt] = g2
                parent[nxt] = (node, (name, args))
                heapq.heappush(queue, (g2, next(tie), nxt))
                if len(best) > max_states:
                    return "too big"
    return None


def check(domain, world, stages, steps):
    """Simulate lingua_pddl steps with the oracle's semantics; True when they reach the stages."""
    actions = {(a[0], a[1]): a for a in ground_actions(domain, world)}
    init = frozenset((a.predicate, a.args) for a in world.facts)
    prog = Progress(stages, init, domain)
    state = init
    k, fresh = prog.start(state)
    for step in steps:
        cap = domain.capability(step.capability)
        values = {**step.planning_args, **{key: str(v) for key, v in step.args.items()}}
        args = tuple(values[p.name] for p in cap.pddl_parameters())
        _, _, _, pre, neg, add, dele = actions[(step.capability, args)]
        if not pre <= state or neg & state:
            return False
        succ = (state - dele) | add
        k, fresh = prog.advance(succ, k, fresh, succ - state, add)
        state = succ
    return k == len(prog.stages)
