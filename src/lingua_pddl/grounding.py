# SPDX-License-Identifier: MIT
"""Grounding: instantiate capabilities over objects, keeping only what relaxed reachability allows.

Starting from the initial facts, actions are instantiated by joining their positive preconditions
with the facts reachable so far (ignoring delete effects), until no new fact appears. This never
enumerates every possible grounding. The result is a STRIPS task over fact strings `(pred a b)`:
static facts are dropped from preconditions, inequalities are checked here, and negative
preconditions and goals on fluents become complement facts `(not (pred a b))` that the actions
keep up to date, so that planners without negation (pyperplan) can solve it.
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict, defaultdict
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from lingua_pddl.domain import ROOT_TYPE, Capability, Domain
from lingua_pddl.errors import PlanningError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.task import EncodedTask


class GroundingTimeout(PlanningError):
    """Grounding ran past the deadline (internal; planners report it as a timeout)."""


def fact_text(atom: Atom) -> str:
    """The STRIPS fact string of a ground atom: `(pred a b)`."""
    return f"({' '.join((atom.predicate, *atom.args))})"


def negation_text(fact: str) -> str:
    """The complement fact that stands for `not fact`."""
    return f"(not {fact})"


@dataclass(frozen=True, slots=True)
class GroundAction:
    """One ground capability: its name in plans `(cap a b)`, its STRIPS sets and its cost."""

    name: str
    capability: str
    args: tuple[str, ...]  # symbols, in the order of Capability.pddl_parameters()
    pre: frozenset[str]
    add: frozenset[str]
    delete: frozenset[str]
    cost: float


@dataclass(frozen=True, slots=True, kw_only=True)
class GroundTask:
    """A STRIPS task; `unreachable` lists goal literals that no relaxed plan reaches."""

    facts: frozenset[str]
    init: frozenset[str]
    goal: frozenset[str]
    actions: tuple[GroundAction, ...]
    reachable: frozenset[Atom]
    unreachable: tuple[Literal, ...]


def objects_by_type(domain: Domain, objects: Mapping[str, str]) -> dict[str, list[str]]:
    """Map each type to the sorted objects of that type or a subtype."""
    out: dict[str, list[str]] = defaultdict(list)
    for name, type_name in sorted(objects.items()):
        for t in domain.ancestors(type_name):
            out[t].append(name)
        if ROOT_TYPE not in domain.ancestors(type_name):
            out[ROOT_TYPE].append(name)
    return out


def all_objects(task: EncodedTask) -> dict[str, str]:
    """Every symbol of an encoded task (problem objects and domain constants) with its type."""
    objs = {c.name: c.type for c in task.domain.constants}
    objs.update(dict(task.objects))
    return objs


class FactIndex:
    """Reachable facts, indexed by predicate and by the values at some argument positions."""

    def __init__(self, atoms: set[Atom]) -> None:
        self.by_pred: dict[str, list[tuple[str, ...]]] = defaultdict(list)
        for atom in atoms:
            self.by_pred[atom.predicate].append(atom.args)
        # (predicate, bound positions) -> values at those positions -> matching argument tuples.
        self._keyed: dict[tuple[str, tuple[int, ...]],
                          dict[tuple[str, ...], list[tuple[str, ...]]]] = {}

    def matching(self, pred: str, positions: tuple[int, ...],
                 key: tuple[str, ...]) -> list[tuple[str, ...]]:
        """The argument tuples of `pred` whose values at `positions` are `key`."""
        if not positions:
            return self.by_pred.get(pred, [])
        table = self._keyed.get((pred, positions))
        if table is None:
            table = defaultdict(list)
            for args in self.by_pred.get(pred, []):
                table[tuple(args[i] for i in positions)].append(args)
            self._keyed[(pred, positions)] = table
        return table.get(key, [])


def _bindings(cap: Capability, index: FactIndex, typed: Mapping[str, set[str]],
              typed_lists: Mapping[str, list[str]],
              static: frozenset[str]) -> Iterator[dict[str, str]]:
    params = {p.name: p.type for p in cap.pddl_parameters()}
    # Join order: static preconditions first (they prune most), then by arity, widest first.
    pres = sorted(cap.preconditions, key=lambda a: (a.predicate not in static, -len(a.args)))

    def join(i: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(pres):
            yield from free(binding)
            return
        atom = pres[i]
        positions = tuple(j for j, a in enumerate(atom.args) if a in binding or a not in params)
        key = tuple(binding.get(atom.args[j], atom.args[j]) for j in positions)
        for args in index.matching(atom.predicate, positions, key):
            new = dict(binding)
            ok = True
            for var, value in zip(atom.args, args):
                if var not in params:
                    continue  # a constant, matched by the key
                bound = new.get(var)
                if bound is None:
                    if value not in typed.get(params[var], ()):
                        ok = False
                        break
                    new[var] = value
                elif bound != value:
                    ok = False
                    break
            if ok:
                yield from join(i + 1, new)

    def free(binding: dict[str, str]) -> Iterator[dict[str, str]]:
        missing = [p for p in params if p not in binding]
        if not missing:
            yield binding
            return
        first, rest = missing[0], missing[1:]
        for value in typed_lists.get(params[first], []):
            new = dict(binding)
            new[first] = value
            if rest:
                yield from free(new)
            else:
                yield new

    yield from join(0, {})


def ground_task(task: EncodedTask, deadline: float | None = None,
                prune: bool = True) -> GroundTask:
    """Ground an encoded task into a STRIPS task.

    Args:
        task: the encoded task.
        deadline: a `time.monotonic()` value after which grounding stops.
        prune: drop the actions that cannot contribute to the goal (backward relevance);
            off for questions about the whole domain (lint).

    Raises:
        GroundingTimeout: when the deadline passes.
    """
    domain = task.domain
    objects = all_objects(task)
    typed_lists = objects_by_type(domain, objects)
    typed = {t: set(v) for t, v in typed_lists.items()}
    changing = frozenset(a.predicate for c in domain.capabilities
                         for a in (*c.add_effects, *c.delete_effects))
    static = frozenset(p.name for p in domain.predicates if p.name not in changing)
    init_atoms = set(task.init)
    reachable = set(init_atoms)
    made: dict[tuple[str, tuple[str, ...]], GroundAction] = {}
    while True:
        index = FactIndex(reachable)
        new_atoms: set[Atom] = set()
        for cap in domain.capabilities:
            if deadline is not None and time.monotonic() > deadline:
                raise GroundingTimeout("grounding ran past the time limit")
            order = [p.name for p in cap.pddl_parameters()]
            memo = _memo(cap, static)
            for count, binding in enumerate(_bindings(cap, index, typed, typed_lists, static)):
                if count % 4096 == 4095 and deadline is not None and time.monotonic() > deadline:
                    raise GroundingTimeout("grounding ran past the time limit")
                args = tuple(binding[p] for p in order)
                key = (cap.name, args)
                if key in made:
                    continue
                action = memo.get(args, _UNKNOWN) if memo is not None else _UNKNOWN
                if action is _UNKNOWN:
                    action = _instantiate(cap, binding, args, init_atoms, static)
                    if memo is not None:
                        _remember(memo, args, action)
                if action is None:
                    continue
                made[key] = action
                for atom in _subst_all(cap.add_effects, binding):
                    if atom not in reachable:
                        new_atoms.add(atom)
        if not new_atoms:
            break
        reachable |= new_atoms
    return _strips(task, list(made.values()), init_atoms, frozenset(reachable), static, prune)


# Ground actions already made, per capability object (a session plans many tasks over the same
# domain: its capabilities are the same objects from task to task, and so are their actions).
# An action depends on its capability, its arguments and which predicates are static, and on
# nothing else for the capabilities cached here: none with a cost expression or with a negative
# precondition on a static predicate (those also depend on the start state).
# The capabilities a task adds for itself (stage variants) come and go: least recently used out.
_Memo = dict[tuple[str, ...], "GroundAction | None"]
_MEMOS: OrderedDict[int, tuple[Capability, frozenset[str], _Memo]] = OrderedDict()
_MEMO_CAPABILITIES = 256
_MEMO_LIMIT = 50_000  # actions kept in all (a large task's grounding is not kept whole)
_memo_size = 0
_MEMO_LOCK = threading.Lock()  # a plan request and a run's replanning ground at once
_UNKNOWN: Any = object()


def _memo(cap: Capability, static: frozenset[str]) -> _Memo | None:
    """The cache of `cap`'s ground actions under `static`, or None where it must not cache."""
    global _memo_size
    if cap.cost_expr is not None or any(a.predicate in static
                                        for a in cap.negative_preconditions):
        return None
    with _MEMO_LOCK:
        entry = _MEMOS.get(id(cap))
        if entry is not None and entry[0] is cap and entry[1] == static:
            _MEMOS.move_to_end(id(cap))
            return entry[2]
        if entry is not None:  # another capability's id, or other static predicates
            _memo_size -= len(_MEMOS.pop(id(cap))[2])
        while len(_MEMOS) >= _MEMO_CAPABILITIES:
            _memo_size -= len(_MEMOS.popitem(last=False)[1][2])
        memo: _Memo = {}
        _MEMOS[id(cap)] = (cap, static, memo)  # the object is held, so its id is not reused
        return memo


def _remember(memo: _Memo, args: tuple[str, ...], action: GroundAction | None) -> None:
    global _memo_size
    with _MEMO_LOCK:
        if _memo_size < _MEMO_LIMIT and args not in memo:
            memo[args] = action
            _memo_size += 1


def _subst(atom: Atom, binding: Mapping[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def _subst_all(atoms: tuple[Atom, ...], binding: Mapping[str, str]) -> list[Atom]:
    return [_subst(a, binding) for a in atoms]


def _instantiate(cap: Capability, binding: Mapping[str, str], args: tuple[str, ...],
                 init: set[Atom], static: frozenset[str]) -> GroundAction | None:
    for eq in cap.equalities:
        same = binding.get(eq.left, eq.left) == binding.get(eq.right, eq.right)
        if same != eq.equal:
            return None
    pre = set()
    for atom in cap.preconditions:
        if atom.predicate not in static:
            pre.add(fact_text(_subst(atom, binding)))
    for atom in cap.negative_preconditions:
        ground = _subst(atom, binding)
        if atom.predicate in static:
            if ground in init:
                return None
        else:
            pre.add(negation_text(fact_text(ground)))
    add = frozenset(fact_text(a) for a in _subst_all(cap.add_effects, binding))
    delete = frozenset(fact_text(a) for a in _subst_all(cap.delete_effects, binding)) - add
    name = f"({' '.join((cap.name, *args))})"
    return GroundAction(name=name, capability=cap.name, args=args, pre=frozenset(pre), add=add,
                        delete=delete, cost=cap.step_cost(binding))


def _strips(task: EncodedTask, actions: list[GroundAction], init_atoms: set[Atom],
            reachable: frozenset[Atom], static: frozenset[str], prune: bool) -> GroundTask:
    goal: set[str] = set()
    unreachable: list[Literal] = []
    for lit in task.goal:
        fact = fact_text(lit.atom)
        if lit.positive:
            if lit.atom not in reachable:
                unreachable.append(lit)
            if lit.atom.predicate not in static:
                goal.add(fact)
        elif lit.atom.predicate in static:
            if lit.atom in init_atoms:
                unreachable.append(lit)
        elif lit.atom in reachable:
            goal.add(negation_text(fact))
    # Complement facts: for every negated fact some precondition or the goal mentions.
    negated = {f[5:-1] for a in actions for f in a.pre if f.startswith("(not ")}
    negated |= {f[5:-1] for f in goal if f.startswith("(not ")}
    init = {fact_text(a) for a in init_atoms if a.predicate not in static}
    if negated:
        init |= {negation_text(f) for f in negated if f not in init}
        actions = [_with_complements(a, negated) for a in actions]
    if prune:
        actions = _relevant(actions, goal)
    facts = set(init) | goal
    for a in actions:
        facts |= a.pre | a.add | a.delete
    return GroundTask(facts=frozenset(facts), init=frozenset(init), goal=frozenset(goal),
                      actions=tuple(actions), reachable=reachable, unreachable=tuple(unreachable))


def _relevant(actions: list[GroundAction], goal: set[str]) -> list[GroundAction]:
    """Keep the actions that can contribute to the goal (backward relevance).

    An action is relevant when it adds a relevant fact; the preconditions of a relevant action
    are relevant facts. pyperplan's grounder prunes the same way.
    """
    relevant = set(goal)
    kept: set[int] = set()
    changed = True
    while changed:
        changed = False
        for i, action in enumerate(actions):
            if i not in kept and action.add & relevant:
                kept.add(i)
                new = action.pre - relevant
                if new:
                    relevant |= new
                    changed = True
    return [a for i, a in enumerate(actions) if i in kept]


def _with_complements(action: GroundAction, negated: set[str]) -> GroundAction:
    add = set(action.add)
    delete = set(action.delete)
    for fact in action.add & negated:
        delete.add(negation_text(fact))
    for fact in action.delete & negated:
        add.add(negation_text(fact))
    if add == action.add and delete == action.delete:
        return action
    return GroundAction(name=action.name, capability=action.capability, args=action.args,
                        pre=action.pre, add=frozenset(add), delete=frozenset(delete) - add,
                        cost=action.cost)
