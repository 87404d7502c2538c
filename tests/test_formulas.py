"""Derived predicates: the ground circuit evaluation against the lifted reference."""

from __future__ import annotations

import csv
import functools
import itertools
import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import lingua_pddl.formulas as formula_module
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom
from lingua_pddl.formulas import (
    And,
    Derivation,
    DerivedRule,
    Equals,
    Exists,
    Fact,
    Forall,
    Formula,
    Imply,
    Not,
    Or,
    Universe,
)
from lingua_pddl.pddl_text import load_pddl_domain, load_pddl_problem
from lingua_pddl.task import make_task
from lingua_pddl.validation import changed_predicates, prepare_derivation
from lingua_pddl.world import world_objects

SUITE = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "ipc_suite"
with open(SUITE / "index.csv", encoding="utf-8") as index:
    ROWS = {row["domain_folder"]: row for row in csv.DictReader(index)}

DERIVED_FOLDERS = ["psr-middle", "psr-large", "optical-telegraphs", "philosophers"]


def suite_derivation(folder: str):
    row = ROWS[folder]
    domain = load_pddl_domain(SUITE / folder / row["domain_file"])
    world = load_pddl_problem(SUITE / folder / row["problem"], domain)
    task = make_task(domain, world.model_copy(update={"goals": ()}), world.goals)
    objects = world_objects(task.domain, task.world)
    derived = {r.head.predicate for r in task.domain.derived}
    init = frozenset(a for a in task.world.facts if a.predicate not in derived)
    changing = changed_predicates(task.domain)
    derivation = Derivation(task.domain.derived, Universe(objects, task.domain.is_subtype),
                            changing=changing, init=init)
    return task, objects, init, changing, derivation


def typed_atoms(task, objects, predicates):
    """Every atom of `predicates` over objects of their argument types."""
    out = []
    for pred in task.domain.predicates:
        if pred.name not in predicates:
            continue
        pools = [sorted(o for o, t in objects.items() if task.domain.is_subtype(t, a))
                 for a in pred.args]
        out += [Atom(pred.name, args) for args in itertools.product(*pools)]
    return out


@pytest.mark.parametrize("folder", DERIVED_FOLDERS)
def test_ground_closure_equals_lifted_on_random_states(folder):
    task, objects, init, changing, derivation = suite_derivation(folder)
    assert derivation.is_ground
    static = frozenset(a for a in init if a.predicate not in changing)
    pool = typed_atoms(task, objects, changing)
    rng = random.Random(folder)
    states = [init]
    for density in (0.05, 0.2, 0.5, 0.8):
        for _ in range(2):
            states.append(static | {a for a in pool if rng.random() < density})
    for state in states:
        assert derivation.closure(state) == derivation.lifted_closure(state)


def test_derived_facts_of_the_initial_state_are_found():
    _, _, init, _, derivation = suite_derivation("psr-large")
    closure = derivation.closure(init)
    assert {a.predicate for a in closure - init} >= {"upstream", "unsafe", "affected"}


def test_a_state_with_other_static_facts_is_still_right():
    _, _, init, changing, derivation = suite_derivation("psr-middle")
    static = [a for a in init if a.predicate not in changing]
    changed = init - {static[0]}
    assert derivation.closure(changed) == derivation.lifted_closure(changed)


def test_rules_too_large_to_ground_stay_lifted(monkeypatch):
    monkeypatch.setattr(formula_module, "GROUNDING_LIMIT", 10)
    _, _, init, _, derivation = suite_derivation("philosophers")
    assert not derivation.is_ground
    assert derivation.closure(init) == derivation.lifted_closure(init)


def test_prepared_derivation_is_kept_for_the_same_task():
    task, objects, _, _, _ = suite_derivation("philosophers")
    first = prepare_derivation(task.domain, objects, task.world.facts)
    assert first is not None
    assert prepare_derivation(task.domain, objects, task.world.facts) is first


# ---------------------------------------------------------------------------------------------
# random rule sets

OBJECTS = {"a": "t", "b": "t", "c": "u", "d": "u"}
TYPES = ("t", "u", "object")
VARIABLES = ("x", "y", "z")
# basic predicate -> arity; "s" and "r" are static in some examples.
BASIC = {"p": 1, "q": 2, "s": 2, "r": 1, "e": 0}
DERIVED = {"d0": 1, "d1": 2, "d2": 0, "d3": 1}


def is_subtype(sub: str, sup: str) -> bool:
    return sub == sup or sup == "object"


def atoms_over(names: tuple[str, ...], preds: dict[str, int]):
    return st.one_of([st.tuples(*[st.sampled_from(names)] * n).map(
        lambda args, p=p: Atom(p, args)) for p, n in sorted(preds.items())])


@functools.cache
def formulas(names: tuple[str, ...], derived: tuple[tuple[str, int], ...],
             lower: tuple[tuple[str, int], ...], depth: int) -> st.SearchStrategy[Formula]:
    """Formulas over `names`; `derived` predicates may occur positively, `lower` ones in any
    polarity (as negations need them from lower strata)."""
    leaf = st.one_of(
        atoms_over(names, {**BASIC, **dict(derived)}).map(Fact),
        atoms_over(names, {**BASIC, **dict(lower)}).map(lambda a: Not(Fact(a))),
        st.tuples(st.sampled_from(names), st.sampled_from(names)).map(lambda p: Equals(*p)),
    )
    if depth == 0:
        return leaf
    sub = formulas(names, derived, lower, depth - 1)
    negated = formulas(names, lower, lower, depth - 1)
    unbound = [v for v in VARIABLES if v not in names]
    options = []
    if unbound:
        v = unbound[0]
        inner = formulas((*names, v), derived, lower, depth - 1)
        typed = st.sampled_from(TYPES)
        options += [st.tuples(typed, inner).map(lambda p, v=v: Forall(((v, p[0]),), p[1])),
                    st.tuples(typed, inner).map(lambda p, v=v: Exists(((v, p[0]),), p[1]))]
    options += [
        st.lists(sub, max_size=3).map(lambda ps: And(tuple(ps))),
        st.lists(sub, max_size=3).map(lambda ps: Or(tuple(ps))),
        st.tuples(negated, sub).map(lambda p: Imply(*p)),
        negated.map(Not),
        leaf,
    ]
    return st.one_of(options)


@st.composite
def rule_sets(draw):
    rules = []
    for k, (pred, arity) in enumerate(DERIVED.items()):
        # Negated derived atoms (under `Not` and the left of `Imply`) are drawn only from the
        # predicates before this one; positive ones also from this one (recursion).
        lower = dict(list(DERIVED.items())[:k])
        for _ in range(draw(st.integers(1, 2))):
            variables = tuple((VARIABLES[i], draw(st.sampled_from(TYPES)))
                              for i in range(arity))
            names = (*(v for v, _ in variables), "a", "c")
            body = draw(formulas(names, (*lower.items(), (pred, arity)), tuple(lower.items()),
                                 3))
            rules.append(DerivedRule(Atom(pred, tuple(v for v, _ in variables)), variables,
                                     body))
    return rules


def all_basic_atoms():
    names = sorted(OBJECTS)
    return [Atom(p, args) for p, n in BASIC.items() for args in itertools.product(names,
                                                                                 repeat=n)]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rules=rule_sets(), static=st.sets(st.sampled_from(sorted(BASIC))),
       seed=st.integers(0, 2**16))
def test_ground_closure_equals_lifted_on_random_rules(rules, static, seed):
    universe = Universe(OBJECTS, is_subtype)
    rng = random.Random(seed)
    atoms = all_basic_atoms()
    init = frozenset(a for a in atoms if rng.random() < 0.4)
    try:
        derivation = Derivation(rules, universe, changing=set(BASIC) - static, init=init)
    except CapabilityError:
        assume(False)  # not stratified
        return
    fixed = frozenset(a for a in init if a.predicate in static)
    for _ in range(3):
        state = fixed | {a for a in atoms if a.predicate not in static and rng.random() < 0.4}
        assert derivation.closure(state) == derivation.lifted_closure(state)
