# SPDX-License-Identifier: MIT
"""Relevant-object subsets: plan on the part of a large world an instruction is about.

Grounding instantiates every capability over every object, so a world of thousands of objects
costs far more to ground than one instruction needs: "bring me cup 17" is about the cup, where it
is, where the robot is and the user. This module ranks the world's objects by their relational
distance from what the task names, and cuts the world down to the nearest ones:

- *seeds*: the objects the goal stages (or the chain target) name, the domain's constants, and
  the objects of facts about the robot. The robot is no object, so "about the robot" is read
  from the facts' shape: a fact of a predicate that holds for exactly one argument tuple now
  (`robot_at(kitchen)`, `battery(low)`), the state of one thing;
- *distance*: breadth-first search over the graph whose nodes are objects and whose edges join
  the objects of one fact (`item_at(cup, table)` joins cup and table). Objects no fact connects
  to the seeds come last, in the world's order;
- a *sub-world* keeps the first k objects in that order, the domain's constants, and exactly the
  facts among them (a fact is kept when every object it names is kept; value arguments, such as
  a message, are no objects and never drop a fact).

`pipeline.find_plan` plans on growing sub-worlds (k grows fourfold each round) until a plan is
found; the last round is always the whole world, so the loop is complete: a task is reported
unsolvable only when the whole world is, and its explanation is computed on the whole world.

Where this is sound: in the conjunctive fragment (no quantifiers, no conditional effects, no
derived predicates), every plan of a sub-world is a plan of the whole world. Its steps mention
only sub-world objects; their preconditions and effects are facts among those objects; and each
such fact is true in the sub-world exactly when it is true in the whole world, negated
preconditions included, because the sub-world keeps every fact among its objects. By induction
over the steps, the plan goes through the same states restricted to the sub-world's objects,
and reaches the same goal facts. A universally quantified condition or a conditional effect
ranges over objects outside the sub-world, so for domains that are not conjunctive
(`Domain.is_conjunctive` False) planning uses the whole world. Every plan is validated on the
whole world anyway. Optimality does not carry over: a cheapest plan of a sub-world may cost
more than one that uses an object left out (a nearer cup of the same kind), so a result says
whether its plan is optimal for the world or only for the subset.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator

from lingua_pddl.domain import VALUE_TYPES, Domain
from lingua_pddl.facts import Atom
from lingua_pddl.task import PlanningTask
from lingua_pddl.world import World

# Below this many world objects the whole world is planned on at once, so that the bundled
# worlds (a dozen objects) and others of a few dozen keep plans that are the cheapest of the
# world. Measured with the scaled worlds of benchmarks/scaled_worlds.py (median of three
# instructions, `plan_from_text` with the CLI's 1 s optimal-first): the whole world takes 60-110
# ms at 13-20 objects, 180-300 ms at 30-60 and 380-470 ms at 80; subsets take 10-35 ms at every
# size from 13 on. From 40 objects the whole world costs a quarter of a second or more.
SUBSET_MIN_OBJECTS = 40
# Objects of the first subset beyond the seeds. Small enough that the first round grounds in
# milliseconds (and `auto` keeps pyperplan in-process).
FIRST_SUBSET = 8
# Each later subset is this many times larger. A task with no plan pays for every round before
# the whole world's: with 4 they cost a third of the last one, with 2 as much again (an
# unsolvable instruction in the household world of 100 objects: 0.76 s on the whole world
# alone, 1.8 s after doubling rounds).
GROWTH = 4


def is_subset_sound(domain: Domain) -> bool:
    """True when a plan on a sub-world is a plan of the whole world (the conjunctive fragment)."""
    return bool(getattr(domain, "is_conjunctive", True))


def _object_positions(domain: Domain) -> dict[str, tuple[int, ...]]:
    """Predicate -> the argument positions that hold objects (not values)."""
    return {p.name: tuple(i for i, t in enumerate(p.args) if t not in VALUE_TYPES)
            for p in domain.predicates}


def _fact_objects(atom: Atom, positions: dict[str, tuple[int, ...]]) -> tuple[str, ...]:
    where = positions.get(atom.predicate)
    if where is None:  # a predicate the encoding adds: every argument is an object
        return atom.args
    return tuple(atom.args[i] for i in where)


def seed_objects(task: PlanningTask) -> list[str]:
    """The objects planning starts from.

    They are the goal's, the chain target's, the constants, and the objects of facts about the
    robot (of a predicate true of exactly one argument tuple now).
    The list is in a fixed order (goal objects first); an object appears once.
    """
    domain = task.domain
    positions = _object_positions(domain)
    names = {o.name for o in task.world.objects}
    out: dict[str, None] = {}
    for stage in task.stages:
        for lit in stage:
            out.update(dict.fromkeys(_fact_objects(lit.atom, positions)))
    if task.chain is not None:
        cap = domain.capability(task.chain.capability)
        for key, value in task.chain.args.items():
            param = cap.param(key) if cap is not None else None
            if param is not None and not param.is_value:
                out[str(value).lower()] = None
    out.update(dict.fromkeys(c.name for c in domain.constants))
    single: dict[str, Atom | None] = {}
    for atom in task.world.facts:
        if atom.args:
            single[atom.predicate] = None if atom.predicate in single else atom
    for only in single.values():
        if only is not None:
            out.update(dict.fromkeys(_fact_objects(only, positions)))
    constants = {c.name for c in domain.constants}
    return [name for name in out if name in names or name in constants]


def relevance_order(task: PlanningTask) -> list[str]:
    """Every world object, nearest to the seeds first (breadth-first over shared facts).

    Within one distance, the objects reached from different objects take turns (the first
    neighbour of each, then the second of each...): a place with a hundred items does not push
    the neighbours of the robot's battery level out of a small subset. The order is the same on
    every run (facts in the world's order); objects no fact connects to a seed follow in the
    world's order. Domain constants that are not world objects are left out (sub-worlds always
    keep them).
    """
    positions = _object_positions(task.domain)
    # Object -> the indices of the facts that name it.
    facts_of: dict[str, list[int]] = {}
    fact_objects = [_fact_objects(atom, positions) for atom in task.world.facts]
    for i, objs in enumerate(fact_objects):
        for name in objs:
            facts_of.setdefault(name, []).append(i)
    world_names = [o.name for o in task.world.objects]
    known = set(world_names)
    # Every object met so far; `layer` holds those at the distance being expanded.
    seen: set[str] = set()
    layer = []
    for name in seed_objects(task):
        if name not in seen:
            seen.add(name)
            layer.append(name)
    order: list[str] = []
    used_facts: set[int] = set()
    while layer:
        order.extend(name for name in layer if name in known)
        # For each object of the layer, its neighbours met for the first time, in fact order.
        reached: list[list[str]] = []
        for name in layer:
            new: list[str] = []
            for i in facts_of.get(name, ()):
                if i in used_facts:
                    continue
                used_facts.add(i)
                for other in fact_objects[i]:
                    if other not in seen:
                        seen.add(other)
                        new.append(other)
            if new:
                reached.append(new)
        layer = [name for group in itertools.zip_longest(*reached) for name in group
                 if name is not None]
    order.extend(name for name in world_names if name not in seen)
    return order


def subset_sizes(total: int, seeds: int) -> Iterator[int]:
    """Sizes of the successive subsets: seeds plus FIRST_SUBSET, times GROWTH, then `total`."""
    size = seeds + max(1, FIRST_SUBSET)
    while size < total:
        yield size
        size *= max(2, GROWTH)
    yield total


def sub_world(world: World, domain: Domain, keep: Iterable[str]) -> World:
    """The world with only the objects in `keep` (and the constants) and the facts among them.

    Facts keep their order; a fact whose value arguments are the only ones outside `keep`
    stays (values are no objects).
    """
    kept = set(keep) | {c.name for c in domain.constants}
    positions = _object_positions(domain)
    objects = tuple(o for o in world.objects if o.name in kept)
    facts = tuple(a for a in world.facts
                  if all(name in kept for name in _fact_objects(a, positions)))
    return world.model_copy(update={"objects": objects, "facts": facts})


def sub_task(task: PlanningTask, keep: Iterable[str]) -> PlanningTask:
    """The task on the sub-world of the objects in `keep` (see `sub_world`)."""
    return PlanningTask(domain=task.domain, world=sub_world(task.world, task.domain, keep),
                        stages=task.stages, full_domain=task.full_domain, chain=task.chain,
                        constraints=task.constraints, repeated=task.repeated)
