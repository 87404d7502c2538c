# SPDX-License-Identifier: MIT
"""Compile an encoded task down to plain STRIPS with typing.

This serves planners that lack negative preconditions, equality or action costs (pyperplan's own
command line, for one):

- `x != y` becomes `(lingua-distinct ?x ?y)` and `x == c` becomes `(lingua-same ?x c)`, static
  predicates listed in the initial state for the objects of the types involved;
- `not p(x)` becomes `(lingua-not-p ?x)`, a complement every action keeps up to date; the
  initial state lists it for every grounding of p that is false. An action that adds and deletes
  p with different arguments gets `lingua-distinct` on them, so that its complement stays exact;
- action costs are dropped: plans stay valid, only their ranking changes.
"""

from __future__ import annotations

import dataclasses
from itertools import product

from lingua_pddl.domain import ROOT_TYPE, Capability, Domain, Predicate
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.grounding import all_objects, objects_by_type
from lingua_pddl.task import EncodedTask, check_added_names

DISTINCT = "lingua-distinct"
SAME = "lingua-same"
NOT = "lingua-not-{}"


def compile_to_strips(task: EncodedTask) -> EncodedTask:
    """Return an equivalent task without negative conditions, equality or costs.

    Raises:
        CapabilityError: for a domain beyond the conjunctive fragment (formulas, conditional
            effects, cost expressions, derived predicates).
    """
    domain = task.domain
    if not domain.is_conjunctive:
        raise CapabilityError(f"domain {domain.name!r} uses ADL (formulas, conditional effects, "
                              "cost functions or derived predicates): the STRIPS compilation "
                              "covers conjunctive domains only",
                              fix="export without --strips; Fast Downward reads ADL")
    negated = {a.predicate for c in domain.capabilities for a in c.negative_preconditions}
    negated |= {g.atom.predicate for g in task.goal if not g.positive}
    objects = all_objects(task)
    typed = objects_by_type(domain, objects)
    pred_args = {p.name: p.args for p in domain.predicates}
    caps = [_compile_capability(c, negated) for c in domain.capabilities]
    uses_distinct = any(a.predicate == DISTINCT for c in caps for a in c.preconditions)
    uses_same = any(a.predicate == SAME for c in caps for a in c.preconditions)
    predicates = list(domain.predicates)
    init = set(task.init)
    if uses_distinct or uses_same:
        pool = sorted(objects)
        if uses_distinct:
            predicates.append(Predicate.model_construct(name=DISTINCT, args=(ROOT_TYPE, ROOT_TYPE),
                                                        description=""))
            init |= {Atom(DISTINCT, (a, b)) for a in pool for b in pool if a != b}
        if uses_same:
            predicates.append(Predicate.model_construct(name=SAME, args=(ROOT_TYPE, ROOT_TYPE),
                                                        description=""))
            init |= {Atom(SAME, (a, a)) for a in pool}
    for pred in sorted(negated):
        predicates.append(Predicate.model_construct(name=NOT.format(pred), args=pred_args[pred],
                                                    description=""))
        for combo in product(*(typed.get(t, []) for t in pred_args[pred])):
            if Atom(pred, combo) not in task.init:
                init.add(Atom(NOT.format(pred), combo))
    check_added_names(domain, [p.name for p in predicates[len(domain.predicates):]], ())
    goal = tuple(g if g.positive else Literal(Atom(NOT.format(g.atom.predicate), g.atom.args))
                 for g in task.goal)
    new_domain = Domain.model_construct(
        name=domain.name, description=domain.description, types=domain.types,
        predicates=tuple(predicates), constants=domain.constants, capabilities=tuple(caps),
        from_pddl=domain.from_pddl)
    return dataclasses.replace(task, domain=new_domain, init=frozenset(init), goal=goal,
                               unit_cost=True)


def _compile_capability(cap: Capability, negated: set[str]) -> Capability:
    pre = list(cap.preconditions)
    params = {p.name for p in cap.parameters}
    for eq in cap.equalities:
        pre.append(Atom(SAME if eq.equal else DISTINCT, (eq.left, eq.right)))
    pre += [Atom(NOT.format(a.predicate), a.args) for a in cap.negative_preconditions]
    adds = list(cap.add_effects)
    dels = list(cap.delete_effects)
    for a in cap.add_effects:
        if a.predicate in negated:
            dels.append(Atom(NOT.format(a.predicate), a.args))
    for d in cap.delete_effects:
        if d.predicate not in negated:
            continue
        for a in cap.add_effects:
            if a.predicate == d.predicate and a.args != d.args:
                pairs = [(x, y) for x, y in zip(a.args, d.args) if x != y]
                if len(pairs) == 1 and (pairs[0][0] in params or pairs[0][1] in params):
                    pre.append(Atom(DISTINCT, pairs[0]))
        adds.append(Atom(NOT.format(d.predicate), d.args))
    return Capability.model_construct(
        name=cap.name, description=cap.description, parameters=cap.parameters,
        preconditions=tuple(dict.fromkeys(pre)), negative_preconditions=(),
        add_effects=tuple(dict.fromkeys(adds)), delete_effects=tuple(dict.fromkeys(dels)),
        equalities=(), cost=1, tags=cap.tags, invoke=cap.invoke, phrases=cap.phrases,
        requires_confirmation=cap.requires_confirmation)

