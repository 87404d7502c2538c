# SPDX-License-Identifier: MIT
"""Formulas, conditional effects, cost expressions and derived-predicate rules read from PDDL.

The capability model keeps the conjunctive fragment (positive and negative atoms, equalities,
a constant cost) in its own fields; what PDDL says beyond it lives here, as frozen values:

- a `Formula` (`Fact`, `Equals`, `Not`, `And`, `Or`, `Imply`, `Exists`, `Forall`) over
  variables and object names, with quantified variables typed;
- an `Effect`: `forall` variables, a `when` condition and the atoms it adds and deletes (nested
  `forall`/`when` are flattened into one, which means the same);
- a `Cost`: a number plus static function terms `(road-length ?a ?b)`, whose values a problem
  gives in `:init`;
- a `DerivedRule`: a head atom over typed variables and the formula that makes it true.

Arguments are names: a capability parameter or quantified variable (written without '?', as in
the rest of the model) or an object. Readers rename a variable that would clash with a constant,
so that a name is never both.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field
from typing import Any

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom

# (variable, type) pairs of a quantifier, an effect or a rule head.
TypedVariables = tuple[tuple[str, str], ...]


class _Value:
    """Base of the values here: pydantic fields of these types check the class only."""

    __slots__ = ()

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: Any) -> Any:
        from pydantic_core import core_schema

        return core_schema.is_instance_schema(cls)


class Formula(_Value):
    """A condition: evaluated in a state under a binding of its free names to objects."""

    __slots__ = ()

    def __str__(self) -> str:
        return formula_text(self)


@dataclass(frozen=True, slots=True)
class Fact(Formula):
    """An atom that must hold."""

    atom: Atom


@dataclass(frozen=True, slots=True)
class Equals(Formula):
    """Two names denote the same object."""

    left: str
    right: str


@dataclass(frozen=True, slots=True)
class Not(Formula):
    """The negation of a formula."""

    body: Formula


@dataclass(frozen=True, slots=True)
class And(Formula):
    """All parts hold (the empty conjunction is true)."""

    parts: tuple[Formula, ...] = ()


@dataclass(frozen=True, slots=True)
class Or(Formula):
    """Some part holds (the empty disjunction is false)."""

    parts: tuple[Formula, ...] = ()


@dataclass(frozen=True, slots=True)
class Imply(Formula):
    """`left` implies `right`."""

    left: Formula
    right: Formula


@dataclass(frozen=True, slots=True)
class Exists(Formula):
    """Some objects of the variables' types make the body hold."""

    variables: TypedVariables
    body: Formula


@dataclass(frozen=True, slots=True)
class Forall(Formula):
    """Every object of the variables' types makes the body hold."""

    variables: TypedVariables
    body: Formula


@dataclass(frozen=True, slots=True)
class Effect(_Value):
    """`(forall (variables) (when condition (and add... (not delete)...)))`.

    Without variables and condition it is a plain effect; `condition` None means always.
    """

    variables: TypedVariables = ()
    condition: Formula | None = None
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()


@dataclass(frozen=True, slots=True)
class Cost(_Value):
    """`constant` plus the sum of static function terms (atoms over parameters and objects).

    `values` holds the problem's values of the functions once a task is built (see
    `bind_costs`); it takes no part in equality, as it belongs to the problem, not the domain.
    """

    constant: float = 0.0
    terms: tuple[Atom, ...] = ()
    values: Mapping[Atom, float] | None = field(default=None, compare=False, hash=False)

    def value(self, binding: Mapping[str, str]) -> float | None:
        """The cost under `binding`; None when a term has no value in the problem."""
        total = self.constant
        for term in self.terms:
            ground = ground_atom(term, binding)
            got = None if self.values is None else self.values.get(ground)
            if got is None:
                return None
            total += got
        return total


@dataclass(frozen=True, slots=True)
class DerivedRule(_Value):
    """`(:derived (head ?v - t ...) body)`: the head holds wherever the body does."""

    head: Atom
    variables: TypedVariables
    body: Formula


@dataclass(frozen=True, slots=True)
class FunctionDef(_Value):
    """A declared numeric function with its argument types (never `total-cost`)."""

    name: str
    args: tuple[str, ...] = ()


# ---------------------------------------------------------------------------------------------
# structure


def ground_atom(atom: Atom, binding: Mapping[str, str]) -> Atom:
    """`atom` with bound names replaced by their objects."""
    if not atom.args:
        return atom
    return Atom(atom.predicate, tuple(map(binding.get, atom.args, atom.args)))


def conjuncts(formula: Formula) -> Iterator[Formula]:
    """The parts of nested conjunctions, flattened."""
    if isinstance(formula, And):
        for part in formula.parts:
            yield from conjuncts(part)
    else:
        yield formula


def subformulas(formula: Formula) -> Iterator[Formula]:
    """Every node of the formula, the formula first."""
    yield formula
    if isinstance(formula, Not):
        yield from subformulas(formula.body)
    elif isinstance(formula, And | Or):
        for part in formula.parts:
            yield from subformulas(part)
    elif isinstance(formula, Imply):
        yield from subformulas(formula.left)
        yield from subformulas(formula.right)
    elif isinstance(formula, Exists | Forall):
        yield from subformulas(formula.body)


def formula_atoms(formula: Formula) -> Iterator[Atom]:
    """Every atom the formula mentions."""
    for node in subformulas(formula):
        if isinstance(node, Fact):
            yield node.atom


def substitute(formula: Formula, mapping: Mapping[str, str]) -> Formula:
    """The formula with free names replaced by `mapping` (bound variables are left alone)."""
    if not mapping:
        return formula
    if isinstance(formula, Fact):
        return Fact(ground_atom(formula.atom, mapping))
    if isinstance(formula, Equals):
        return Equals(mapping.get(formula.left, formula.left),
                      mapping.get(formula.right, formula.right))
    if isinstance(formula, Not):
        return Not(substitute(formula.body, mapping))
    if isinstance(formula, And):
        return And(tuple(substitute(p, mapping) for p in formula.parts))
    if isinstance(formula, Or):
        return Or(tuple(substitute(p, mapping) for p in formula.parts))
    if isinstance(formula, Imply):
        return Imply(substitute(formula.left, mapping), substitute(formula.right, mapping))
    if isinstance(formula, Exists | Forall):
        inner = {k: v for k, v in mapping.items() if k not in {n for n, _ in formula.variables}}
        return type(formula)(formula.variables, substitute(formula.body, inner))
    raise TypeError(f"not a formula: {formula!r}")


def free_names(formula: Formula) -> set[str]:
    """Names (variables or objects) that occur free in the formula."""
    if isinstance(formula, Fact):
        return set(formula.atom.args)
    if isinstance(formula, Equals):
        return {formula.left, formula.right}
    if isinstance(formula, Exists | Forall):
        return free_names(formula.body) - {n for n, _ in formula.variables}
    out: set[str] = set()
    for node in _children(formula):
        out |= free_names(node)
    return out


def _children(formula: Formula) -> tuple[Formula, ...]:
    if isinstance(formula, Not):
        return (formula.body,)
    if isinstance(formula, And | Or):
        return formula.parts
    if isinstance(formula, Imply):
        return (formula.left, formula.right)
    if isinstance(formula, Exists | Forall):
        return (formula.body,)
    return ()


def literal_parts(formula: Formula) -> tuple[list[Atom], list[Atom], list[tuple[str, str, bool]],
                                             list[Formula]]:
    """Split a formula's top conjunction into literals and the rest.

    Returns (positive atoms, negative atoms, (left, right, equal) for (in)equalities, the
    remaining parts).
    """
    pos: list[Atom] = []
    neg: list[Atom] = []
    eqs: list[tuple[str, str, bool]] = []
    rest: list[Formula] = []
    for part in conjuncts(formula):
        if isinstance(part, Fact):
            pos.append(part.atom)
        elif isinstance(part, Equals):
            eqs.append((part.left, part.right, True))
        elif isinstance(part, Not) and isinstance(part.body, Fact):
            neg.append(part.body.atom)
        elif isinstance(part, Not) and isinstance(part.body, Equals):
            eqs.append((part.body.left, part.body.right, False))
        else:
            rest.append(part)
    return pos, neg, eqs, rest


# ---------------------------------------------------------------------------------------------
# text


def formula_text(formula: Formula, variables: AbstractSet[str] = frozenset()) -> str:
    """PDDL text of a formula; names in `variables` (and quantified ones) get their '?'."""
    def name(n: str, bound: AbstractSet[str]) -> str:
        return f"?{n}" if n in bound else n

    def text(f: Formula, bound: AbstractSet[str]) -> str:
        if isinstance(f, Fact):
            return atom_text(f.atom, bound)
        if isinstance(f, Equals):
            return f"(= {name(f.left, bound)} {name(f.right, bound)})"
        if isinstance(f, Not):
            return f"(not {text(f.body, bound)})"
        if isinstance(f, And | Or):
            head = "and" if isinstance(f, And) else "or"
            return f"({head}{''.join(' ' + text(p, bound) for p in f.parts)})"
        if isinstance(f, Imply):
            return f"(imply {text(f.left, bound)} {text(f.right, bound)})"
        if isinstance(f, Exists | Forall):
            head = "exists" if isinstance(f, Exists) else "forall"
            inner = bound | {n for n, _ in f.variables}
            return f"({head} ({typed_text(f.variables)}) {text(f.body, inner)})"
        raise TypeError(f"not a formula: {f!r}")

    return text(formula, variables)


def atom_text(atom: Atom, variables: AbstractSet[str] = frozenset()) -> str:
    """`(pred a ?x)`: names in `variables` get their '?'."""
    args = "".join(f" ?{a}" if a in variables else f" {a}" for a in atom.args)
    return f"({atom.predicate}{args})"


def typed_text(variables: TypedVariables) -> str:
    """`?a ?b - t ?c - u`."""
    out: list[str] = []
    for type_name, group in itertools.groupby(variables, key=lambda v: v[1]):
        names = " ".join("?" + n for n, _ in group)
        # An untyped variable is an object: omitting the type reads the same, typed or not.
        out.append(names if type_name == "object" else f"{names} - {type_name}")
    return " ".join(out)


def effect_text(effect: Effect, variables: AbstractSet[str]) -> str:
    """PDDL text of an effect under a capability's `variables`."""
    inner = variables | {n for n, _ in effect.variables}
    parts = [atom_text(a, inner) for a in effect.add]
    parts += [f"(not {atom_text(a, inner)})" for a in effect.delete]
    text = parts[0] if len(parts) == 1 else f"(and {' '.join(parts)})"
    if effect.condition is not None:
        text = f"(when {formula_text(effect.condition, inner)} {text})"
    if effect.variables:
        text = f"(forall ({typed_text(effect.variables)}) {text})"
    return text


def cost_text(cost: Cost, variables: AbstractSet[str]) -> str:
    """The increase of `(total-cost)` by the cost expression."""
    parts = [atom_text(t, variables) for t in cost.terms]
    if cost.constant or not parts:
        parts.append(_number(cost.constant))
    value = parts[0] if len(parts) == 1 else f"(+ {' '.join(parts)})"
    return f"(increase (total-cost) {value})"


def _number(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else repr(float(x))


# ---------------------------------------------------------------------------------------------
# evaluation


class Universe:
    """The objects a quantifier ranges over, by type (subtypes included), computed once each."""

    def __init__(self, objects: Mapping[str, str], is_subtype: Callable[[str, str], bool]) -> None:
        self.objects = objects
        self.is_subtype = is_subtype
        # type -> the sorted objects of that type or a subtype.
        self._pools: dict[str, tuple[str, ...]] = {}
        self._sets: dict[str, frozenset[str]] = {}
        # id of an `exists` (alive as long as its domain) -> the atom its candidates match.
        self._first: dict[int, Atom | None] = {}

    def pool(self, type_name: str) -> tuple[str, ...]:
        """The objects of `type_name` or a subtype, sorted."""
        got = self._pools.get(type_name)
        if got is None:
            got = tuple(sorted(o for o, t in self.objects.items()
                               if self.is_subtype(t, type_name)))
            self._pools[type_name] = got
        return got

    def typed(self, type_name: str) -> frozenset[str]:
        """The objects of `type_name` or a subtype, as a set."""
        got = self._sets.get(type_name)
        if got is None:
            got = frozenset(self.pool(type_name))
            self._sets[type_name] = got
        return got

    def candidates(self, formula: Exists, binding: Mapping[str, str],
                   index: StateIndex) -> Iterator[dict[str, str]]:
        """Assignments of an `exists`'s variables that can make its body hold.

        Those that match its first positive atom in the state (all of them when it has none).
        """
        key = id(formula)
        if key not in self._first:
            names = {v for v, _ in formula.variables}
            self._first[key] = next((p.atom for p in conjuncts(formula.body) if isinstance(
                p, Fact) and names & set(p.atom.args)), None)
        first = self._first[key]
        if first is None:
            yield from self.assignments(formula.variables)
            return
        types = dict(formula.variables)
        positions = tuple(i for i, a in enumerate(first.args) if a not in types)
        values = tuple(binding.get(first.args[i], first.args[i]) for i in positions)
        for args in index.matching(first.predicate, positions, values):
            assignment: dict[str, str] = {}
            for name, value in zip(first.args, args):
                if name in types:
                    bound = assignment.get(name)
                    if bound is None:
                        if value not in self.typed(types[name]):
                            break
                        assignment[name] = value
                    elif bound != value:
                        break
                elif binding.get(name, name) != value:
                    break
            else:
                missing = tuple((v, t) for v, t in formula.variables if v not in assignment)
                for rest in self.assignments(missing):
                    yield {**assignment, **rest}

    def assignments(self, variables: TypedVariables) -> Iterator[dict[str, str]]:
        """Every assignment of objects to the typed variables."""
        names = [n for n, _ in variables]
        for combo in itertools.product(*(self.pool(t) for _, t in variables)):
            yield dict(zip(names, combo))


class StateIndex:
    """The facts of a state by predicate, and by the values at some argument positions."""

    def __init__(self, state: Iterable[Atom]) -> None:
        self.by_pred: dict[str, list[tuple[str, ...]]] = defaultdict(list)
        for atom in state:
            self.by_pred[atom.predicate].append(atom.args)
        # predicate -> the argument tuples of its facts, for membership without an Atom.
        self.sets = {pred: set(args) for pred, args in self.by_pred.items()}
        # (predicate, positions) -> values at those positions -> argument tuples.
        self._keyed: dict[tuple[str, tuple[int, ...]],
                          dict[tuple[str, ...], list[tuple[str, ...]]]] = {}

    def matching(self, pred: str, positions: tuple[int, ...],
                 key: tuple[str, ...]) -> Sequence[tuple[str, ...]]:
        """The argument tuples of `pred` whose values at `positions` are `key`."""
        if not positions:
            return self.by_pred.get(pred, ())
        table = self._keyed.get((pred, positions))
        if table is None:
            table = defaultdict(list)
            for args in self.by_pred.get(pred, ()):
                table[tuple(args[i] for i in positions)].append(args)
            self._keyed[(pred, positions)] = table
        return table.get(key, ())


def holds(formula: Formula, state: AbstractSet[Atom], binding: Mapping[str, str],
          universe: Universe | None, index: StateIndex | None = None) -> bool:
    """True when the formula holds in `state` with its free names bound by `binding`.

    `index` (the facts of `state`) lets `exists` bind its variables from the facts of its
    first positive atom instead of trying every object.

    Raises:
        CapabilityError: for a quantifier when no `universe` says what it ranges over.
    """
    if isinstance(formula, Fact):
        atom = formula.atom
        if index is not None:
            return tuple(map(binding.get, atom.args, atom.args)) in index.sets.get(
                atom.predicate, ())
        return ground_atom(atom, binding) in state
    if isinstance(formula, Equals):
        return binding.get(formula.left, formula.left) == binding.get(formula.right,
                                                                      formula.right)
    if isinstance(formula, Not):
        return not holds(formula.body, state, binding, universe, index)
    if isinstance(formula, And):
        return all(holds(p, state, binding, universe, index) for p in formula.parts)
    if isinstance(formula, Or):
        return any(holds(p, state, binding, universe, index) for p in formula.parts)
    if isinstance(formula, Imply):
        return (not holds(formula.left, state, binding, universe, index)
                or holds(formula.right, state, binding, universe, index))
    if isinstance(formula, Exists | Forall):
        if universe is None:
            raise CapabilityError("a quantified condition needs the objects it ranges over",
                                  fix="validate the plan with its world's objects")
        want = isinstance(formula, Exists)
        if isinstance(formula, Exists) and index is not None:
            candidates = universe.candidates(formula, binding, index)
        else:
            candidates = universe.assignments(formula.variables)
        for assignment in candidates:
            if holds(formula.body, state, {**binding, **assignment}, universe, index) == want:
                return want
        return not want
    raise TypeError(f"not a formula: {formula!r}")


def effect_changes(effects: Iterable[Effect], binding: Mapping[str, str],
                   state: AbstractSet[Atom], universe: Universe | None
                   ) -> tuple[set[Atom], set[Atom]]:
    """(deleted, added) facts of conditional effects, their conditions checked in `state`.

    Raises:
        CapabilityError: for a universal effect when no `universe` is given.
    """
    deleted: set[Atom] = set()
    added: set[Atom] = set()
    for effect in effects:
        if effect.variables:
            if universe is None:
                raise CapabilityError("a universal effect needs the objects it ranges over",
                                      fix="simulate the plan with its world's objects")
            assignments: Iterable[Mapping[str, str]] = (
                {**binding, **a} for a in universe.assignments(effect.variables))
        else:
            assignments = (binding,)
        for full in assignments:
            if effect.condition is not None and not holds(effect.condition, state, full,
                                                          universe):
                continue
            deleted.update(ground_atom(a, full) for a in effect.delete)
            added.update(ground_atom(a, full) for a in effect.add)
    return deleted, added


def strata(rules: Sequence[DerivedRule]) -> list[list[DerivedRule]]:
    """Derived rules in strata: a rule's negative uses of derived predicates are lower.

    Raises:
        CapabilityError: when a derived predicate depends negatively on itself (not
            stratifiable).
    """
    derived = {r.head.predicate for r in rules}
    level = dict.fromkeys(derived, 0)
    # (head, used, negatively) for every derived predicate a rule's body uses.
    uses = [(r.head.predicate, u, neg) for r in rules for u, neg in _uses(r.body, False)
            if u in derived]
    for _ in range(len(derived) + 1):
        changed = False
        for head, used, negative in uses:
            need = level[used] + (1 if negative else 0)
            if level[head] < need:
                level[head] = need
                changed = True
        if not changed:
            break
    else:
        raise CapabilityError("derived predicates depend negatively on themselves",
                              fix="the rules must be stratified")
    if any(v > len(derived) for v in level.values()):
        raise CapabilityError("derived predicates depend negatively on themselves",
                              fix="the rules must be stratified")
    out: dict[int, list[DerivedRule]] = defaultdict(list)
    for rule in rules:
        out[level[rule.head.predicate]].append(rule)
    return [out[k] for k in sorted(out)]


def _uses(formula: Formula, negative: bool) -> Iterator[tuple[str, bool]]:
    if isinstance(formula, Fact):
        yield formula.atom.predicate, negative
    elif isinstance(formula, Not):
        yield from _uses(formula.body, not negative)
    elif isinstance(formula, Imply):
        yield from _uses(formula.left, not negative)
        yield from _uses(formula.right, negative)
    elif isinstance(formula, Forall):
        # forall is not-exists-not; its body keeps the polarity it is read with.
        yield from _uses(formula.body, negative)
    else:
        for child in _children(formula):
            yield from _uses(child, negative)


class Derivation:
    """Computes the facts derived predicates add to a state, stratum by stratum, to a fixpoint.

    Given the predicates that actions change (`changing`) and the initial facts, the rules are
    ground once: each rule's variables range over the typed objects that the static facts (of
    predicates no action changes) allow, static atoms and equalities are evaluated away, and
    what is left is an and/or circuit per stratum over the changing atoms. A state's derived
    facts are then the circuit's least fixpoint, found by counting the true children of each
    gate (each gate is visited once per state). A state whose static facts differ from the
    initial ones, or that already holds derived facts, is evaluated by `lifted_closure`, as is
    every state when the ground circuit would be too large.
    """

    def __init__(self, rules: Sequence[DerivedRule], universe: Universe, *,
                 changing: AbstractSet[str] | None = None, init: Iterable[Atom] = ()) -> None:
        """Prepare the rules over `universe`.

        Args:
            rules: the derived-predicate rules.
            universe: the objects their variables range over.
            changing: the basic predicates actions may change; None grounds no static facts
                away (every basic predicate may change).
            init: the facts of the first state; with `changing`, those of the other
                predicates hold in every state `closure` is given.

        Raises:
            CapabilityError: when the rules are not stratified.
        """
        self.strata = strata(rules)
        self.universe = universe
        self.derived = frozenset(r.head.predicate for r in rules)
        # rule -> the positive top-level atoms its candidates are joined on.
        self._joins = {id(rule): [p.atom for p in conjuncts(rule.body) if isinstance(p, Fact)]
                       for rule in rules}
        # rule -> the predicates its body reads.
        self._uses = {id(rule): {a.predicate for a in formula_atoms(rule.body)}
                      for rule in rules}
        if changing is None:
            static: frozenset[Atom] = frozenset()
            self._static_predicates: frozenset[str] = frozenset()
        else:
            used = {a.predicate for r in rules for a in formula_atoms(r.body)}
            self._static_predicates = frozenset(used - self.derived - set(changing))
            static = frozenset(a for a in init if a.predicate in self._static_predicates)
        # The facts of the static predicates every state must hold (exactly these).
        self._static = static
        # One circuit per stratum, or None when grounding gave up (too large).
        self._circuits = _Grounder(self.strata, universe, self._static_predicates,
                                   static).circuits()

    @property
    def is_ground(self) -> bool:
        """True when the rules were ground (False: too large, every state is lifted)."""
        return self._circuits is not None

    def closure(self, state: AbstractSet[Atom]) -> frozenset[Atom]:
        """`state` plus every derived fact it implies."""
        if self._circuits is None or not self._fits(state):
            return self.lifted_closure(state)
        full = set(state)
        for circuit in self._circuits:
            full.update(circuit.derive(full))
        return frozenset(full)

    def _fits(self, state: AbstractSet[Atom]) -> bool:
        """True when `state` holds no derived fact and exactly the static facts."""
        derived, static, preds = self.derived, self._static, self._static_predicates
        count = 0
        for atom in state:
            pred = atom.predicate
            if pred in preds:
                if atom not in static:
                    return False
                count += 1
            elif pred in derived:
                return False
        return count == len(static)

    def lifted_closure(self, state: AbstractSet[Atom]) -> frozenset[Atom]:
        """`closure` by evaluating the rules' bodies on the state, round after round.

        A rule's head variables are first bound by joining the positive atoms at the top of
        its body with the state, then the rest range over their types; the whole body is
        checked for each candidate. The reference for the ground evaluation, and its fallback.
        """
        full = set(state)
        for layer in self.strata:
            changed: set[str] | None = None  # predicates that got facts in the last round
            while True:
                index = StateIndex(full)
                new = set()
                for rule in layer:
                    if changed is not None and not changed & self._uses[id(rule)]:
                        continue  # the state it reads is as it was: nothing new follows
                    for assignment in self._candidates(rule, index):
                        head = ground_atom(rule.head, assignment)
                        if head not in full and head not in new and holds(
                                rule.body, full, assignment, self.universe, index):
                            new.add(head)
                if not new:
                    break
                full |= new
                changed = {a.predicate for a in new}
        return frozenset(full)

    def _candidates(self, rule: DerivedRule, index: StateIndex) -> Iterator[dict[str, str]]:
        variables = dict(rule.variables)
        atoms = self._joins[id(rule)]

        def join(i: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
            if i == len(atoms):
                missing = tuple((v, t) for v, t in rule.variables if v not in binding)
                for rest in self.universe.assignments(missing):
                    yield {**binding, **rest}
                return
            atom = atoms[i]
            positions = tuple(j for j, a in enumerate(atom.args)
                              if a not in variables or a in binding)
            key = tuple(binding.get(atom.args[j], atom.args[j]) for j in positions)
            for args in index.matching(atom.predicate, positions, key):
                new = dict(binding)
                for name, value in zip(atom.args, args):
                    if name in variables:
                        bound = new.get(name)
                        if bound is None:
                            if value not in self.universe.typed(variables[name]):
                                break
                            new[name] = value
                        elif bound != value:
                            break
                    elif name != value:
                        break
                else:
                    yield from join(i + 1, new)

        yield from join(0, {})


# Ground formulas that are the same in every state (no gate stands for them).
_TRUE = -1
_FALSE = -2
# The most formula nodes grounding visits before it leaves the rules lifted.
GROUNDING_LIMIT = 400_000


class _TooLarge(Exception):
    """Grounding passed `GROUNDING_LIMIT`: the rules stay lifted."""


class _Circuit:
    """One stratum's ground rules: and/or gates over the atoms a state gives.

    A gate is true once `need` of its children are (an `and` needs all, an `or` one); an input
    gate is set from the state. A derived atom of the stratum is an `or` gate over its ground
    rule bodies, so recursion is a cycle of gates, and counting gives the least fixpoint.
    """

    __slots__ = ("heads", "inputs", "need", "parents", "seeds")

    def __init__(self) -> None:
        # gate -> how many more true children make it true (input gates: never counted).
        self.need: list[int] = []
        # gate -> the gates it is a child of (once each).
        self.parents: list[list[int]] = []
        # (atom, positive, gate): the gate is true when the atom's truth in the state is
        # `positive` (basic atoms and derived atoms of lower strata).
        self.inputs: list[tuple[Atom, bool, int]] = []
        # (gate, atom) of each derived atom of the stratum.
        self.heads: list[tuple[int, Atom]] = []
        # Gates true in every state (derived atoms with a body that always holds).
        self.seeds: list[int] = []

    def gate(self, need: int) -> int:
        self.need.append(need)
        self.parents.append([])
        return len(self.need) - 1

    def derive(self, state: AbstractSet[Atom]) -> list[Atom]:
        """The stratum's derived atoms in `state` (which holds those of lower strata)."""
        need = self.need.copy()
        parents = self.parents
        stack = [g for atom, positive, g in self.inputs if (atom in state) is positive]
        stack += self.seeds
        while stack:
            for parent in parents[stack.pop()]:
                left = need[parent] - 1
                need[parent] = left
                if left == 0:
                    stack.append(parent)
        return [atom for g, atom in self.heads if need[g] <= 0]


class _Grounder:
    """Grounds stratified rules into one `_Circuit` per stratum, static facts evaluated away."""

    def __init__(self, layers: Sequence[Sequence[DerivedRule]], universe: Universe,
                 static_predicates: AbstractSet[str], static: AbstractSet[Atom]) -> None:
        self.layers = layers
        self.universe = universe
        self.static_predicates = static_predicates
        self.static = static
        self.index = StateIndex(static)
        # derived predicate -> its stratum.
        self.level = {r.head.predicate: k for k, layer in enumerate(layers) for r in layer}
        self.visits = 0
        self.stratum = 0
        self.circuit = _Circuit()
        # Per stratum: (atom, positive) -> input gate; atom -> head gate; (and?, children)
        # -> gate (equal subformulas share one).
        self._inputs: dict[tuple[Atom, bool], int] = {}
        self._heads: dict[Atom, int] = {}
        self._gates: dict[tuple[bool, tuple[int, ...]], int] = {}
        # id of a formula node -> `_restricting` of it; `_kept` holds the nodes alive.
        self._restricts: dict[tuple[int, bool], frozenset[str]] = {}
        self._kept: list[Formula] = []
        # id of a formula node -> `_static_names` of it.
        self._statics: dict[int, tuple[str, ...]] = {}
        # `_values` of a quantifier's body, by what it depends on (see `_assignments`).
        self._memo: dict[tuple[int, str, bool, tuple[str | None, ...]], set[str] | None] = {}

    def circuits(self) -> list[_Circuit] | None:
        """The circuits in stratum order; None when they would be too large."""
        out = []
        try:
            for k, layer in enumerate(self.layers):
                self.stratum, self.circuit = k, _Circuit()
                self._inputs, self._heads, self._gates = {}, {}, {}
                for rule in layer:
                    self._rule(rule)
                out.append(self.circuit)
        except _TooLarge:
            return None
        return out

    def _rule(self, rule: DerivedRule) -> None:
        body = self._nnf(rule.body, True)
        circuit = self.circuit
        for binding in self._assignments(rule.variables, body, {}):
            got = self._ground(body, binding)
            if got == _FALSE:
                continue
            head = self._head(ground_atom(rule.head, binding))
            if got == _TRUE:
                if circuit.need[head]:
                    circuit.need[head] = 0
                    circuit.seeds.append(head)
            else:
                circuit.parents[got].append(head)

    def _nnf(self, f: Formula, positive: bool) -> Formula:
        """Negation normal form, each conjunction's and disjunction's cheap parts first."""
        if isinstance(f, Fact | Equals):
            return f if positive else Not(f)
        if isinstance(f, Not):
            return self._nnf(f.body, not positive)
        if isinstance(f, Imply):
            return self._nnf(Or((Not(f.left), f.right)), positive)
        if isinstance(f, And | Or):
            parts = sorted((self._nnf(p, positive) for p in f.parts), key=self._cost)
            return (And if isinstance(f, And) == positive else Or)(tuple(parts))
        if isinstance(f, Exists | Forall):
            kind = Exists if isinstance(f, Exists) == positive else Forall
            return kind(f.variables, self._nnf(f.body, positive))
        raise TypeError(f"not a formula: {f!r}")

    def _cost(self, f: Formula) -> int:
        literal = f.body if isinstance(f, Not) else f
        if isinstance(literal, Equals):
            return 0
        if isinstance(literal, Fact):
            return 1 if literal.atom.predicate in self.static_predicates else 2
        return 3

    def _ground(self, f: Formula, binding: Mapping[str, str]) -> int:
        """The gate for `f` (in negation normal form) under `binding`, or `_TRUE`/`_FALSE`."""
        self.visits += 1
        if self.visits > GROUNDING_LIMIT:
            raise _TooLarge
        if isinstance(f, Fact):
            atom = f.atom
            return self._atom(Atom(atom.predicate, tuple(map(binding.get, atom.args,
                                                             atom.args))), True)
        if isinstance(f, And | Or):
            conjunction = isinstance(f, And)
            absorbing, neutral = (_FALSE, _TRUE) if conjunction else (_TRUE, _FALSE)
            kids: list[int] = []
            for part in f.parts:
                got = self._ground(part, binding)
                if got == absorbing:
                    return absorbing
                if got != neutral:
                    kids.append(got)
            return self._gate(conjunction, kids)
        if isinstance(f, Not):
            body = f.body
            if isinstance(body, Fact):
                return self._atom(ground_atom(body.atom, binding), False)
            assert isinstance(body, Equals)
            return _FALSE if self._equal(body, binding) else _TRUE
        if isinstance(f, Equals):
            return _TRUE if self._equal(f, binding) else _FALSE
        if isinstance(f, Exists | Forall):
            conjunction = isinstance(f, Forall)
            absorbing, neutral = (_FALSE, _TRUE) if conjunction else (_TRUE, _FALSE)
            kids = []
            for inner in self._assignments(f.variables, f.body, binding, conjunction):
                got = self._ground(f.body, inner)
                if got == absorbing:
                    return absorbing
                if got != neutral:
                    kids.append(got)
            return self._gate(conjunction, kids)
        raise TypeError(f"not a formula: {f!r}")

    @staticmethod
    def _equal(f: Equals, binding: Mapping[str, str]) -> bool:
        return binding.get(f.left, f.left) == binding.get(f.right, f.right)

    def _atom(self, atom: Atom, positive: bool) -> int:
        pred = atom.predicate
        if pred in self.static_predicates:
            return _TRUE if (atom in self.static) is positive else _FALSE
        if self.level.get(pred) == self.stratum:
            assert positive, "stratification puts negated derived predicates lower"
            return self._head(atom)
        key = (atom, positive)
        got = self._inputs.get(key)
        if got is None:
            got = self._inputs[key] = self.circuit.gate(1)
            self.circuit.inputs.append((atom, positive, got))
        return got

    def _head(self, atom: Atom) -> int:
        got = self._heads.get(atom)
        if got is None:
            got = self._heads[atom] = self.circuit.gate(1)
            self.circuit.heads.append((got, atom))
        return got

    def _gate(self, conjunction: bool, kids: list[int]) -> int:
        if not kids:
            return _TRUE if conjunction else _FALSE
        unique = tuple(sorted(set(kids)))
        if len(unique) == 1:
            return unique[0]
        key = (conjunction, unique)
        got = self._gates.get(key)
        if got is None:
            got = self._gates[key] = self.circuit.gate(len(unique) if conjunction else 1)
            for kid in unique:
                self.circuit.parents[kid].append(got)
        return got

    def _assignments(self, variables: TypedVariables, body: Formula,
                     binding: Mapping[str, str], every: bool = False
                     ) -> Iterator[dict[str, str]]:
        """`binding` extended by the variables' objects with which `body` can hold.

        With `every` (a `forall`), those with which `body` can fail: with the others it holds.
        """
        free = {v for v, _ in variables}

        def extend(i: int, bound: dict[str, str]) -> Iterator[dict[str, str]]:
            if i == len(variables):
                yield bound
                return
            name, type_name = variables[i]
            free.discard(name)
            # What the static facts allow depends only on the names they mention.
            names = self._static_names(body)
            key = (id(body), name, every, tuple(None if n in free or n == name else
                                                bound.get(n, n) for n in names))
            if key in self._memo:
                values = self._memo[key]
            else:
                values = self._memo[key] = self._values(body, name, not every, bound,
                                                        free | {name})
            pool: Iterable[str] = self.universe.pool(type_name)
            if values is not None:
                pool = sorted(values & self.universe.typed(type_name))
            for value in pool:
                yield from extend(i + 1, {**bound, name: value})
            free.add(name)

        yield from extend(0, dict(binding))

    def _values(self, f: Formula, name: str, positive: bool, binding: Mapping[str, str],
                free: AbstractSet[str]) -> set[str] | None:
        """A superset of the objects for `name` with which static facts let `f` hold.

        Without `positive`, those with which they let `f` fail. Names in `free` are unbound
        (any object); None means every object.
        """
        if name not in self._restricting(f, positive):
            return None
        if isinstance(f, Not):  # of an atom or an equality, in negation normal form
            return self._values(f.body, name, not positive, binding, free)
        if isinstance(f, Fact):  # static, as it restricts
            atom = f.atom
            positions = tuple(i for i, a in enumerate(atom.args) if a not in free)
            key = tuple(binding.get(atom.args[i], atom.args[i]) for i in positions)
            at = atom.args.index(name)
            return {args[at] for args in self.index.matching(atom.predicate, positions, key)}
        if isinstance(f, Equals):
            other = f.right if f.left == name else f.left
            return None if other in free else {binding.get(other, other)}
        if isinstance(f, And | Or):
            meet = isinstance(f, And) == positive  # all parts must (not) hold: intersect
            out: set[str] | None = None
            for part in f.parts:
                if meet and name not in self._restricting(part, positive):
                    continue
                got = self._values(part, name, positive, binding, free)
                if got is None:
                    if not meet:
                        return None
                elif out is None:
                    out = got
                elif meet:
                    out &= got
                    if not out:
                        return out
                else:
                    out |= got
            return out
        if isinstance(f, Exists | Forall):
            names = {v for v, _ in f.variables}
            return self._values(f.body, name, positive, binding, free | names)
        return None

    def _static_names(self, f: Formula) -> tuple[str, ...]:
        """The names in the static atoms and the equalities of `f`."""
        got = self._statics.get(id(f))
        if got is None:
            names: set[str] = set()
            for node in subformulas(f):
                if isinstance(node, Fact) and node.atom.predicate in self.static_predicates:
                    names.update(node.atom.args)
                elif isinstance(node, Equals):
                    names.update((node.left, node.right))
            got = self._statics[id(f)] = tuple(sorted(names))
            self._kept.append(f)
        return got

    def _restricting(self, f: Formula, positive: bool) -> frozenset[str]:
        """The names for which `_values` of `f` can be other than None."""
        key = (id(f), positive)
        got = self._restricts.get(key)
        if got is not None:
            return got
        if isinstance(f, Not):
            got = self._restricting(f.body, not positive)
        elif isinstance(f, Fact):
            got = frozenset(f.atom.args if positive and f.atom.predicate in
                            self.static_predicates else ())
        elif isinstance(f, Equals):
            got = frozenset((f.left, f.right) if positive else ())
        elif isinstance(f, And | Or):
            parts = [self._restricting(p, positive) for p in f.parts]
            if isinstance(f, And) == positive:
                got = frozenset().union(*parts)
            else:
                got = frozenset.intersection(*parts) if parts else frozenset()
        elif isinstance(f, Exists | Forall):
            names = {v for v, _ in f.variables}
            # A quantifier over no objects is constant: its body says nothing.
            empty = not all(self.universe.pool(t) for _, t in f.variables)
            got = frozenset() if empty else self._restricting(f.body, positive) - names
        else:
            got = frozenset()
        self._restricts[key] = got
        self._kept.append(f)
        return got
