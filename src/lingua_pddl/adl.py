# SPDX-License-Identifier: MIT
"""ADL to conjunctive capabilities, for planners that ground conjunctive schemas (pyperplan).

`expand_task` rewrites an encoded task so that every capability is conjunctive again:

- derived predicates that do not depend on themselves are replaced by their definitions;
- a precondition formula is put in negation normal form, `forall` is expanded over the task's
  objects of its type, `exists` variables become extra parameters (appended after the
  capability's own), and the disjunctive normal form gives one copy of the capability per
  disjunct (`cap-lingua-v1`, ...), mapped back by `variants`;
- a goal formula (`lingua-goal`) becomes a checkpoint action whose precondition is the formula.

Cost expressions stay: grounding evaluates them per ground action. Conditional effects and
recursive derived predicates have no conjunctive equivalent of a reasonable size: they are
refused, naming the capability or predicate and Fast Downward, which reads them.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Mapping
from dataclasses import dataclass

from lingua_pddl.domain import Capability, Domain, Param, Predicate
from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.facts import Atom, Equality, Literal
from lingua_pddl.formulas import (
    And,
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
    formula_atoms,
    ground_atom,
    substitute,
)
from lingua_pddl.grounding import all_objects
from lingua_pddl.task import STAGE_ACTION, STAGE_FACT, EncodedTask

# The most conjunctive copies one capability may become (the normal form can be exponential).
MAX_VARIANTS = 512
VARIANT = "{}-lingua-v{}"
GOAL_ACTION = STAGE_ACTION.format("goal")
GOAL_REACHED = STAGE_FACT.format("goal")
FIX = "use --planner fast-downward"


def refusal(message: str, item: str | None = None) -> CapabilityError | BackendUnavailableError:
    """The error for a task pyperplan cannot plan.

    With Fast Downward installed, the wrong planner was chosen: a CapabilityError saying to use
    it; without, a planner is missing: an environment error with the install command.
    """
    from lingua_pddl.planners.base import fast_downward_installed

    if fast_downward_installed():
        return CapabilityError(message, item=item, fix=FIX)
    return BackendUnavailableError(f"{message}; Fast Downward can",
                                   install="pip install 'lingua-pddl[fast-downward]'")


@dataclass(frozen=True, slots=True, kw_only=True)
class ExpandedTask:
    """A conjunctive task, and how its actions map back to the original's.

    `variants` maps a copy's name to the capability it stands for; `arity` gives the number of
    arguments the original takes (copies append `exists` variables); `checkpoints` are actions
    to drop from plans.
    """

    task: EncodedTask
    variants: Mapping[str, str]
    arity: Mapping[str, int]
    checkpoints: frozenset[str]

    def original(self, name: str, args: tuple[str, ...]) -> tuple[str, tuple[str, ...]] | None:
        """The original capability and arguments of a step; None for a checkpoint."""
        if name in self.checkpoints:
            return None
        base = self.variants.get(name, name)
        return base, args[:self.arity.get(base, len(args))]


def expand_task(task: EncodedTask) -> ExpandedTask:
    """Rewrite an encoded task into conjunctive capabilities (see the module docstring).

    Raises:
        CapabilityError: for conditional effects, recursive derived predicates, or a normal
            form beyond MAX_VARIANTS copies; the message says to use Fast Downward.
    """
    domain = task.domain
    if domain.is_conjunctive:
        return ExpandedTask(task=task, variants={}, arity={}, checkpoints=frozenset())
    for cap in domain.capabilities:
        if cap.conditional_effects:
            raise refusal(f"capability {cap.name!r} has conditional or universal effects, which "
                          "pyperplan cannot plan with", item=cap.name)
    # A derived predicate holds where any of its rules' bodies does.
    rules: dict[str, list[DerivedRule]] = {}
    for rule in domain.derived:
        rules.setdefault(rule.head.predicate, []).append(rule)
    recursive = _recursive(rules)
    if recursive:
        raise refusal(f"derived predicate {recursive!r} depends on itself, which pyperplan "
                      "cannot plan with", item=recursive)
    universe = Universe(all_objects(task), domain.is_subtype)
    expander = _Expander(rules, universe)
    caps: list[Capability] = []
    variants: dict[str, str] = {}
    arity: dict[str, int] = {}
    checkpoints: set[str] = set()
    unit = task.unit_cost
    # Goal literals on derived predicates (the goal formula's `lingua-goal` among them) become
    # the precondition of a checkpoint action; the goal is then the checkpoint's fact.
    derived_goal = [g for g in task.goal if g.atom.predicate in rules]
    goal = [g for g in task.goal if g.atom.predicate not in rules]
    extra_preds: list[Predicate] = []
    caps_in = list(domain.capabilities)
    if derived_goal:
        caps_in.append(Capability.model_construct(
            name=GOAL_ACTION, description="the goal formula holds", parameters=(),
            preconditions=(), negative_preconditions=(), add_effects=(Atom(GOAL_REACHED),),
            delete_effects=(), equalities=(), cost=1 if unit else 0, tags=(), invoke=None,
            phrases=(), requires_confirmation=False,
            condition=And(tuple(Fact(g.atom) if g.positive else Not(Fact(g.atom))
                                for g in derived_goal)),
            conditional_effects=(), cost_expr=None))
        goal.append(Literal(Atom(GOAL_REACHED)))
        checkpoints.add(GOAL_ACTION)
        extra_preds.append(Predicate.model_construct(name=GOAL_REACHED, args=(), description=""))
    for cap in caps_in:
        copies = expander.capability(cap)
        arity[cap.name] = len(cap.pddl_parameters())
        if len(copies) == 1 and copies[0].name == cap.name:
            caps.append(copies[0])
            continue
        for copy in copies:
            variants[copy.name] = cap.name
            if cap.name in checkpoints:
                checkpoints.add(copy.name)
        caps.extend(copies)
    new_domain = Domain.model_construct(
        name=domain.name, description=domain.description, types=domain.types,
        predicates=(*[p for p in domain.predicates if p.name not in rules], *extra_preds),
        constants=domain.constants, capabilities=tuple(caps), from_pddl=domain.from_pddl,
        functions=domain.functions, derived=())
    expanded = EncodedTask(task=task.task, domain=new_domain, objects=task.objects,
                           init=frozenset(a for a in task.init if a.predicate not in rules),
                           goal=tuple(goal), names=task.names,
                           checkpoints=task.checkpoints | frozenset(checkpoints),
                           variants=task.variants, unit_cost=task.unit_cost)
    return ExpandedTask(task=expanded, variants=variants, arity=arity,
                        checkpoints=frozenset(checkpoints))


def _recursive(rules: Mapping[str, list[DerivedRule]]) -> str | None:
    """A derived predicate that depends on itself (through any chain of rules), or None."""
    uses = {name: {a.predicate for rule in group for a in _atoms(rule.body)
                   if a.predicate in rules}
            for name, group in rules.items()}
    for start in rules:
        seen: set[str] = set()
        frontier = set(uses[start])
        while frontier:
            name = frontier.pop()
            if name == start:
                return start
            if name not in seen:
                seen.add(name)
                frontier |= uses[name]
    return None


def _atoms(formula: Formula) -> list[Atom]:
    return list(formula_atoms(formula))


# A conjunctive clause: literals (atom, positive), (in)equalities, and lifted exists variables.
_Clause = tuple[tuple[tuple[Atom, bool], ...], tuple[Equality, ...], tuple[tuple[str, str], ...]]


class _Expander:
    """Negation normal form, forall expansion, exists lifting and DNF of preconditions."""

    def __init__(self, rules: Mapping[str, list[DerivedRule]], universe: Universe) -> None:
        self.rules = rules
        self.universe = universe
        self.counter = itertools.count(1)

    def capability(self, cap: Capability) -> list[Capability]:
        if cap.condition is None and not any(
                a.predicate in self.rules for a in (*cap.preconditions,
                                                    *cap.negative_preconditions)):
            return [cap]
        # Expansion writes objects into atoms, where grounding reads a parameter's name as
        # the parameter: a parameter named like an object is renamed first.
        cap = _rename_parameters(cap, set(self.universe.objects))
        parts: list[Formula] = [Fact(a) for a in cap.preconditions]
        parts += [Not(Fact(a)) for a in cap.negative_preconditions]
        if cap.condition is not None:
            parts.append(self.apart(cap.condition))
        clauses = self.dnf(self.nnf(And(tuple(parts)), True, 0), cap.name)
        params = {p.name for p in cap.parameters}
        copies = []
        for k, (literals, equalities, lifted) in enumerate(clauses, start=1):
            extra = []
            for var, type_name in lifted:
                if var in params:
                    continue
                extra.append(Param.model_construct(
                    name=var, type=type_name, planning_only=False, description="", default=None,
                    choices=None, min=None, max=None, exclusive_min=False, exclusive_max=False))
            copies.append(cap.model_copy(update={
                "name": cap.name if len(clauses) == 1 and not extra else VARIANT.format(cap.name,
                                                                                          k),
                "parameters": (*cap.parameters, *extra),
                "preconditions": tuple(dict.fromkeys(a for a, pos in literals if pos)),
                "negative_preconditions": tuple(dict.fromkeys(
                    a for a, pos in literals if not pos)),
                "equalities": (*cap.equalities, *equalities),
                "condition": None}))
        if not copies:  # the precondition is unsatisfiable: keep a copy that never applies
            copies.append(cap.model_copy(update={
                "name": VARIANT.format(cap.name, 0), "condition": None,
                "equalities": (*cap.equalities, Equality("lingua-a", "lingua-b"))}))
        return copies

    def nnf(self, f: Formula, positive: bool, depth: int) -> Formula:
        """Negation normal form with derived atoms inlined and forall expanded."""
        if depth > 64:
            raise refusal("derived predicates nest too deeply for pyperplan")
        if isinstance(f, Fact):
            group = self.rules.get(f.atom.predicate)
            if group is not None:
                return self.nnf(Or(tuple(self.inline(r, f.atom) for r in group)), positive,
                                depth + 1)
            return f if positive else Not(f)
        if isinstance(f, Equals):
            return f if positive else Not(f)
        if isinstance(f, Not):
            return self.nnf(f.body, not positive, depth)
        if isinstance(f, And | Or):
            parts = tuple(self.nnf(p, positive, depth) for p in f.parts)
            return (And if isinstance(f, And) == positive else Or)(parts)
        if isinstance(f, Imply):
            return self.nnf(Or((Not(f.left), f.right)), positive, depth)
        if isinstance(f, Exists | Forall):
            universal = isinstance(f, Forall) == positive
            if universal:  # a conjunction over the objects of the variables' types
                return And(tuple(self.nnf(substitute(f.body, a), positive, depth)
                                 for a in self.universe.assignments(f.variables)))
            renamed = {v: f"lingua-e{next(self.counter)}" for v, _ in f.variables}
            body = self.nnf(substitute(f.body, renamed), positive, depth)
            return Exists(tuple((renamed[v], t) for v, t in f.variables), body)
        raise TypeError(f"not a formula: {f!r}")

    def inline(self, rule: DerivedRule, atom: Atom) -> Formula:
        """The rule's body for `atom`, its quantified variables renamed apart."""
        return substitute(self.apart(rule.body), dict(zip(rule.head.args, atom.args)))

    def apart(self, f: Formula) -> Formula:
        """`f` with every quantified variable renamed to a fresh `lingua-eN`.

        Then no substitution of objects or arguments is captured by a quantifier.
        """
        if isinstance(f, Exists | Forall):
            renamed = {v: f"lingua-e{next(self.counter)}" for v, _ in f.variables}
            return type(f)(tuple((renamed[v], t) for v, t in f.variables),
                           self.apart(substitute(f.body, renamed)))
        if isinstance(f, Not):
            return Not(self.apart(f.body))
        if isinstance(f, And | Or):
            return type(f)(tuple(self.apart(p) for p in f.parts))
        if isinstance(f, Imply):
            return Imply(self.apart(f.left), self.apart(f.right))
        return f

    def dnf(self, f: Formula, where: str) -> list[_Clause]:
        """Clauses whose disjunction is `f` (in negation normal form)."""
        if isinstance(f, Fact):
            return [(((f.atom, True),), (), ())]
        if isinstance(f, Equals):
            return [((), (Equality(f.left, f.right),), ())]
        if isinstance(f, Not):
            body = f.body
            if isinstance(body, Fact):
                return [(((body.atom, False),), (), ())]
            assert isinstance(body, Equals)
            return [((), (Equality(body.left, body.right, equal=False),), ())]
        if isinstance(f, Or):
            out = [c for p in f.parts for c in self.dnf(p, where)]
            self.check(out, where)
            return out
        if isinstance(f, And):
            acc: list[_Clause] = [((), (), ())]
            for part in f.parts:
                options = self.dnf(part, where)
                acc = [(a[0] + b[0], a[1] + b[1], a[2] + b[2]) for a in acc for b in options]
                acc = [c for c in acc if not _contradicts(c)]
                self.check(acc, where)
            return acc
        if isinstance(f, Exists):
            return [(lits, eqs, (*f.variables, *lifted))
                    for lits, eqs, lifted in self.dnf(f.body, where)]
        raise TypeError(f"not in negation normal form: {f!r}")

    def check(self, clauses: list[_Clause], where: str) -> None:
        if len(clauses) > MAX_VARIANTS:
            raise refusal(f"the precondition of {where!r} has more than {MAX_VARIANTS} "
                          "disjuncts as conjunctions", item=where)


def _rename_parameters(cap: Capability, objects: set[str]) -> Capability:
    """`cap` with each parameter whose name is also an object's renamed apart."""
    clashing = [p.name for p in cap.parameters if p.name in objects]
    if not clashing:
        return cap
    taken = objects | {p.name for p in cap.parameters}
    renamed: dict[str, str] = {}
    for name in clashing:
        n = 1
        while f"{name}-p{n}" in taken:
            n += 1
        renamed[name] = f"{name}-p{n}"
        taken.add(renamed[name])

    def atoms(items: tuple[Atom, ...]) -> tuple[Atom, ...]:
        return tuple(ground_atom(a, renamed) for a in items)

    return cap.model_copy(update={
        "parameters": tuple(p.model_copy(update={"name": renamed.get(p.name, p.name)})
                            for p in cap.parameters),
        "preconditions": atoms(cap.preconditions),
        "negative_preconditions": atoms(cap.negative_preconditions),
        "add_effects": atoms(cap.add_effects), "delete_effects": atoms(cap.delete_effects),
        "equalities": tuple(Equality(renamed.get(e.left, e.left), renamed.get(e.right, e.right),
                                     e.equal) for e in cap.equalities),
        "condition": None if cap.condition is None else substitute(cap.condition, renamed),
        "cost_expr": None if cap.cost_expr is None else dataclasses.replace(
            cap.cost_expr, terms=atoms(cap.cost_expr.terms))})


def _contradicts(clause: _Clause) -> bool:
    literals = set(clause[0])
    if any((atom, not pos) in literals for atom, pos in literals):
        return True
    return any(eq.left == eq.right and not eq.equal for eq in clause[1])
