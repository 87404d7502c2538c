# SPDX-License-Identifier: MIT
"""Plan validation by simulation against the declared domain, independent of any planner.

The same state semantics serve executors: `bind_step` checks a step's arguments and fills in its
planning-only objects, `violated_precondition` says which fact blocks it, and `apply_step`
applies its effects (deletes first, then adds, as in PDDL).
"""

from __future__ import annotations

import enum
import gc
from collections.abc import Iterable, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field
from itertools import product
from typing import TYPE_CHECKING, Any

from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints
from lingua_pddl.domain import Capability, Domain, value_label
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.plan import Step

if TYPE_CHECKING:  # formulas.py is imported where a domain has formulas (see domain.py)
    from lingua_pddl.formulas import Derivation, Universe


class ValidationReason(enum.Enum):
    """Why a plan is not valid."""

    UNKNOWN_CAPABILITY = "unknown_capability"
    BAD_ARGUMENT = "bad_argument"
    INAPPLICABLE_STEP = "inapplicable_step"
    GOAL_NOT_REACHED = "goal_not_reached"
    CONSTRAINT_VIOLATED = "constraint_violated"  # a step the prohibitions rule out


@dataclass(frozen=True, slots=True, kw_only=True)
class ValidationReport:
    """The verdict on a plan.

    `failed_step` is 1-based and None when every step applied; `fact` is the violated fact (a
    precondition, or the first goal fact missing); `states[i]` is the state after i steps;
    `stage_steps[k]` is how many steps it took to reach stage k+1. From the second stage on, a
    goal fact counts only when it became true after the previous stage was reached, or was true
    from the start.
    """

    valid: bool
    reason: ValidationReason | None = None
    failed_step: int | None = None
    fact: str | None = None
    message: str = "valid"
    states: tuple[frozenset[Atom], ...] = ()
    stage_steps: tuple[int, ...] = ()
    bindings: tuple[Mapping[str, str], ...] = field(default_factory=tuple)


def _holds(lit: Literal, state: frozenset[Atom]) -> bool:
    return (lit.atom in state) == lit.positive


def bind_step(domain: Domain, objects: Mapping[str, str], state: frozenset[Atom],
              step: Step) -> dict[str, str]:
    """Check a step's arguments; return every parameter bound to an object name or value label.

    Planning-only parameters the step does not give are chosen so that the preconditions hold
    (the first such choice in name order); when none works, the first candidate is kept so that
    `violated_precondition` can name the blocking fact.

    Raises:
        CapabilityError: for an unknown capability, a missing, unknown or ill-typed argument.
    """
    cap = domain.capability(step.capability)
    if cap is None:
        raise CapabilityError(f"unknown capability {step.capability!r}", item=step.capability,
                              fix=f"use one of: {', '.join(c.name for c in domain.capabilities)}")
    given: dict[str, object] = {**step.planning_args, **step.args}
    binding: dict[str, str] = {}
    for key in given:
        if cap.param(key) is None:
            raise CapabilityError(f"{cap.name} has no parameter {key!r}", item=cap.name,
                                  fix=f"parameters: {', '.join(p.name for p in cap.parameters)}")
    missing_planning = []
    for p in cap.parameters:
        if p.name not in given:
            if p.planning_only:
                missing_planning.append(p)
                continue
            if p.is_value and p.default is not None:
                binding[p.name] = value_label(p.check_value(p.default), p.type)
                continue
            raise CapabilityError(f"{cap.name} lacks argument {p.name!r}", item=cap.name,
                                  fix=f"give {p.name}: {p.type}")
        value = given[p.name]
        if p.is_value:
            binding[p.name] = value_label(p.check_value(value), p.type)
        else:
            name = str(value).lower()
            if name not in objects:
                raise CapabilityError(f"{cap.name}: unknown object {value!r} for {p.name!r}",
                                      item=cap.name, fix=f"give an object of type {p.type}")
            if not domain.is_subtype(objects[name], p.type):
                raise CapabilityError(f"{cap.name}: {name!r} is a {objects[name]}, {p.name!r} "
                                      f"needs a {p.type}", item=cap.name, fix="use another object")
            binding[p.name] = name
    if missing_planning:
        pools = [sorted(o for o, t in objects.items() if domain.is_subtype(t, p.type))
                 for p in missing_planning]
        first: dict[str, str] | None = None
        for choice in product(*pools):
            trial = {**binding, **{p.name: c for p, c in zip(missing_planning, choice)}}
            if first is None:
                first = trial
            if violated_precondition(cap, trial, state) is None:
                return trial
        if first is None:
            raise CapabilityError(f"{cap.name}: no object can fill "
                                  f"{', '.join(p.name for p in missing_planning)}", item=cap.name)
        return first
    return binding


def ground_atom(atom: Atom, binding: Mapping[str, str]) -> Atom:
    """`atom` with its parameters replaced by their values in `binding`."""
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def violated_precondition(cap: Capability, binding: Mapping[str, str],
                          state: AbstractSet[Atom], universe: Universe | None = None
                          ) -> str | None:
    """Return the first precondition of `cap` that is false under `binding`, or None.

    A precondition formula with quantifiers needs the `universe` of objects (derived facts, if
    the domain has any, must be in `state` already).

    Raises:
        CapabilityError: for a quantified precondition without a `universe`.
    """
    for atom in cap.preconditions:
        ground = ground_atom(atom, binding)
        if ground not in state:
            return str(ground)
    for atom in cap.negative_preconditions:
        ground = ground_atom(atom, binding)
        if ground in state:
            return f"not {ground}"
    for eq in cap.equalities:
        left, right = binding.get(eq.left, eq.left), binding.get(eq.right, eq.right)
        if (left == right) != eq.equal:
            return f"{left} {'==' if eq.equal else '!='} {right}"
    if cap.condition is None:
        return None
    from lingua_pddl.formulas import Exists, Forall, holds, subformulas, substitute

    if not holds(cap.condition, state, binding, universe):
        bound = {v for node in subformulas(cap.condition) if isinstance(node, Exists | Forall)
                 for v, _ in node.variables}
        if bound & set(binding.values()):  # an object named like a quantified variable
            return f"{cap.condition} (with {_binding_text(binding)})"
        return str(substitute(cap.condition, binding))
    return None


def _binding_text(binding: Mapping[str, str]) -> str:
    return ", ".join(f"{k}={v}" for k, v in binding.items())


def apply_step(cap: Capability, binding: Mapping[str, str],
               state: frozenset[Atom], universe: Universe | None = None) -> frozenset[Atom]:
    """Apply `cap`'s effects: delete effects first, then add effects.

    Conditional effects are checked in `state` (before the step); universal ones need the
    `universe` of objects.

    Raises:
        CapabilityError: for a universal effect without a `universe`.
    """
    return apply_effects(cap, binding, state, universe)[0]


def _effects(cap: Capability, binding: Mapping[str, str], state: AbstractSet[Atom],
             universe: Universe | None = None
             ) -> tuple[set[Atom], set[Atom], frozenset[Atom]]:
    """(deleted, added, newly true) facts of `cap`'s effects in `state`."""
    deleted = {ground_atom(a, binding) for a in cap.delete_effects}
    added = {ground_atom(a, binding) for a in cap.add_effects}
    if cap.conditional_effects:
        from lingua_pddl.formulas import effect_changes

        more_deleted, more_added = effect_changes(cap.conditional_effects, binding, state,
                                                  universe)
        deleted |= more_deleted
        added |= more_added
    return deleted, added, frozenset(a for a in added if a not in state)


def apply_effects(cap: Capability, binding: Mapping[str, str], state: frozenset[Atom],
                  universe: Universe | None = None
                  ) -> tuple[frozenset[Atom], frozenset[Atom]]:
    """The state after `cap`'s effects, and the facts that became true (were false before).

    Raises:
        CapabilityError: for a universal effect without a `universe`.
    """
    deleted, added, newly = _effects(cap, binding, state, universe)
    if not newly and not (deleted - added) & state:
        return state, newly
    return frozenset((state - deleted) | added), newly


def never_deleted(domain: Domain) -> frozenset[str]:
    """Predicates no capability makes false: records of acts (`waved`, `said(text)`).

    Such a fact of a repeated stage ("wave, and wave again") counts when a step makes it true
    again; any other must become true again (a light switched on again was off between).
    """
    deleted = {a.predicate for c in domain.capabilities for a in c.delete_effects}
    deleted |= {a.predicate for c in domain.capabilities for e in c.conditional_effects
                for a in e.delete}
    deleted |= {r.head.predicate for r in domain.derived}
    return frozenset(p.name for p in domain.predicates if p.name not in deleted)


class StageTracker:
    """Which goal stages a sequence of states has reached, in order.

    From the second stage on, a fact counts only when it became true after the previous stage
    was reached, or was true from the start: saying hello before walking to the door does not
    satisfy "go to the door and say hello". Executors use the same tracker on observed states.
    """

    def __init__(self, stages: Sequence[Sequence[Literal]], initial: frozenset[Atom],
                 repeated: frozenset[int] = frozenset(),
                 acts: frozenset[str] = frozenset()) -> None:
        self.stages = stages
        self.initial = initial
        # Step index at which each stage was reached (0: before any step).
        self.reached: list[int] = []
        # Step at which each fact last became true (was false before it, true after).
        self.last_added: dict[Atom, int] = {}
        # Stages that do an act again, the predicates of acts (see never_deleted), and the
        # step that last made each fact true, whether it held before or not.
        self.repeated = repeated
        self.acts = acts
        self.last_made: dict[Atom, int] = {}
        # The literal of the next stage that failed last time: checked first, since it usually
        # still fails (a long stage is then one look per step, not one per literal).
        self._watch = 0
        self._advance(initial, 0)

    @property
    def done(self) -> bool:
        """True when every stage has been reached."""
        return len(self.reached) == len(self.stages)

    def remaining(self) -> tuple[tuple[Literal, ...], ...]:
        """The stages not reached yet."""
        return tuple(tuple(stage) for stage in self.stages[len(self.reached):])

    def remaining_repeated(self) -> frozenset[int]:
        """The repeated stages among `remaining()`, numbered as they are there."""
        done = len(self.reached)
        return frozenset(k - done for k in self.repeated if k > done)

    def step(self, before: frozenset[Atom], after: frozenset[Atom], index: int,
             newly: frozenset[Atom] | None = None,
             added: AbstractSet[Atom] | None = None) -> None:
        """Record step `index` (1-based) that turned `before` into `after`.

        `newly` (the facts that became true) saves computing `after - before`; `added` (what
        the step's effects add, true before or not) is what a repeated stage counts.
        """
        for atom in (after - before) if newly is None else newly:
            self.last_added[atom] = index
            self.last_made[atom] = index
        for atom in added or ():
            self.last_made[atom] = index
        self._advance(after, index)

    def _counts(self, k: int, lit: Literal, state: frozenset[Atom]) -> bool:
        if not _holds(lit, state):
            return False
        made = self._made(k, lit)
        return not (k > 0 and lit.positive and lit.atom not in self.initial
                    and made.get(lit.atom, -1) <= self.reached[k - 1])

    def _made(self, k: int, lit: Literal) -> dict[Atom, int]:
        """When each fact last counted as made for stage k's literal.

        Done again (an act of a repeated stage), else became true.
        """
        if k in self.repeated and lit.atom.predicate in self.acts:
            return self.last_made
        return self.last_added

    def _holds(self, k: int, state: frozenset[Atom]) -> bool:
        stage = self.stages[k]
        if self._watch < len(stage) and not self._counts(k, stage[self._watch], state):
            return False
        for j, lit in enumerate(stage):
            if not self._counts(k, lit, state):
                self._watch = j
                return False
        return True

    def _advance(self, state: frozenset[Atom], index: int) -> None:
        while not self.done and self._holds(len(self.reached), state):
            self.reached.append(index)
            self._watch = 0

    def missing(self, state: frozenset[Atom]) -> tuple[Literal, str]:
        """The first fact that keeps the next stage from being reached, and why."""
        k = len(self.reached)
        for lit in self.stages[k]:
            if not _holds(lit, state):
                return lit, f"{lit} does not hold"
        lit = next(lit for lit in self.stages[k] if lit.positive and lit.atom not in
                   self.initial and self._made(k, lit).get(lit.atom, -1) <= self.reached[k - 1])
        return lit, f"{lit} did not become true after goal stage {k} was reached"


def validate_plan(domain: Domain, objects: Mapping[str, str], init: Iterable[Atom],
                  steps: Sequence[Step], stages: Sequence[Sequence[Literal]] = (), *,
                  keep_states: bool = True,
                  constraints: Constraints | None = None,
                  repeated: frozenset[int] = frozenset()) -> ValidationReport:
    """Simulate `steps` from `init` and check that the goal stages are reached in order.

    Args:
        domain: the domain the plan must use (restricted by tags when they apply).
        objects: object name -> type (world objects and domain constants).
        init: the facts true before the first step.
        steps: the plan.
        stages: goal stages; stage k counts once every literal holds after stage k-1.
        keep_states: keep the state after every step in the report; without them (when only
            the verdict is needed) a long plan is checked in time linear in its effects.
        constraints: prohibitions no step may break (a step that does is CONSTRAINT_VIOLATED).
        repeated: stages that do an act again (see StageTracker).

    Returns:
        A ValidationReport naming the first failing step and the violated fact, if any.
    """
    # The simulation allocates a state per step and makes no reference cycles: the cyclic
    # collector would only re-scan the growing list of states (a third of the time on plans
    # of a thousand steps).
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _simulate(domain, objects, init, steps, stages, keep_states,
                         constraints or NO_CONSTRAINTS, repeated)
    finally:
        if collecting:
            gc.enable()


def broken_constraint(constraints: Constraints, cap: Capability, binding: Mapping[str, str],
                      args: Mapping[str, object], state: AbstractSet[Atom],
                      universe: Universe | None = None, reached: int = 0) -> str | None:
    """Why a step breaks the prohibitions, or None when it keeps them.

    The step is `cap` under `binding`, with the robot's `args`, in `state`, after `reached`
    goal stages were reached.
    """
    if not constraints:
        return None
    deleted, added, _ = _effects(cap, binding, state, universe)
    return constraints.violation(cap.name, {**binding, **args}, state, added, deleted,
                                 reached)


def _broken(constraints: Constraints, i: int, step: Step, cap: Capability,
            binding: Mapping[str, str], state: AbstractSet[Atom],
            universe: Universe | None = None, reached: int = 0) -> ValidationReport | None:
    """The report of a step that breaks the prohibitions, or None when it keeps them."""
    why = broken_constraint(constraints, cap, binding, step.args, state, universe, reached)
    if why is None:
        return None
    return ValidationReport(valid=False, reason=ValidationReason.CONSTRAINT_VIOLATED,
                            failed_step=i, message=f"step {i} {_describe(cap, binding)}: {why}")


def _simulate(domain: Domain, objects: Mapping[str, str], init: Iterable[Atom],
              steps: Sequence[Step], stages: Sequence[Sequence[Literal]],
              keep_states: bool, constraints: Constraints,
              repeated: frozenset[int] = frozenset()) -> ValidationReport:
    if not domain.is_conjunctive:
        return _simulate_general(domain, objects, init, steps, stages, keep_states,
                                 constraints, repeated)
    # Kept states are immutable snapshots; without them one mutable set is updated in place.
    start = frozenset(init)
    state: Any = start if keep_states else set(start)
    states = [start] if keep_states else []
    bindings: list[Mapping[str, str]] = []
    tracker = StageTracker(stages, start, repeated, never_deleted(domain) if repeated
                           else frozenset())

    def report(**fields: Any) -> ValidationReport:
        return ValidationReport(states=tuple(states), stage_steps=tuple(tracker.reached),
                                bindings=tuple(bindings), **fields)

    for i, step in enumerate(steps, start=1):
        cap = domain.capability(step.capability)
        try:
            binding = bind_step(domain, objects, state, step)
        except CapabilityError as e:
            reason = (ValidationReason.UNKNOWN_CAPABILITY if cap is None
                      else ValidationReason.BAD_ARGUMENT)
            return report(valid=False, reason=reason, failed_step=i,
                          message=f"step {i} {step.capability}: {e.detail}")
        assert cap is not None
        violated = violated_precondition(cap, binding, state)
        if violated is not None:
            return report(valid=False, reason=ValidationReason.INAPPLICABLE_STEP, failed_step=i,
                          fact=violated, message=f"step {i} {_describe(cap, binding)}: "
                          f"precondition {violated} does not hold")
        broken = _broken(constraints, i, step, cap, binding, state,
                         reached=len(tracker.reached))
        if broken is not None:
            return report(valid=False, reason=broken.reason, failed_step=i,
                          message=broken.message)
        before = state
        made: set[Atom] | None = None
        if keep_states:
            state, newly = apply_effects(cap, binding, state)
            states.append(state)
            if repeated:
                made = {ground_atom(a, binding) for a in cap.add_effects}
        else:
            deleted, made, newly = _effects(cap, binding, state)
            state -= deleted
            state |= made
        tracker.step(before, state, i, newly, made if repeated else None)
        bindings.append(binding)
    if not tracker.done:
        missing, why = tracker.missing(state)
        return report(valid=False, reason=ValidationReason.GOAL_NOT_REACHED, fact=str(missing),
                      message=f"goal stage {len(tracker.reached) + 1} is not reached: {why}")
    return report(valid=True)


def _simulate_general(domain: Domain, objects: Mapping[str, str], init: Iterable[Atom],
                      steps: Sequence[Step], stages: Sequence[Sequence[Literal]],
                      keep_states: bool, constraints: Constraints,
                      repeated: frozenset[int] = frozenset()) -> ValidationReport:
    """`_simulate` for ADL domains.

    Formulas are evaluated over typed objects, conditional effects in the state before the
    step, derived facts by a stratified fixpoint; a step's cost must be defined.

    States (kept, and seen by goal stages) include the derived facts; effects change only the
    basic facts.
    """
    from lingua_pddl.formulas import Universe

    universe = Universe(objects, domain.is_subtype)
    derived = frozenset(r.head.predicate for r in domain.derived)
    init = frozenset(init)
    derivation = prepare_derivation(domain, objects, init)

    def closure(basic: frozenset[Atom]) -> frozenset[Atom]:
        return basic if derivation is None else derivation.closure(basic)

    basic = frozenset(a for a in init if a.predicate not in derived)
    # A frozenset, or (without derived facts or kept states) a set updated in place.
    state: Any = closure(basic)
    states = [state] if keep_states else []
    bindings: list[Mapping[str, str]] = []
    tracker = StageTracker(stages, state, repeated, never_deleted(domain) if repeated
                           else frozenset())

    def report(**fields: Any) -> ValidationReport:
        return ValidationReport(states=tuple(states), stage_steps=tuple(tracker.reached),
                                bindings=tuple(bindings), **fields)

    for i, step in enumerate(steps, start=1):
        cap = domain.capability(step.capability)
        try:
            binding = bind_step(domain, objects, state, step)
        except CapabilityError as e:
            reason = (ValidationReason.UNKNOWN_CAPABILITY if cap is None
                      else ValidationReason.BAD_ARGUMENT)
            return report(valid=False, reason=reason, failed_step=i,
                          message=f"step {i} {step.capability}: {e.detail}")
        assert cap is not None
        violated = violated_precondition(cap, binding, state, universe)
        if violated is None and cap.cost_expr is not None and \
                cap.cost_expr.value(binding) is None:
            violated = f"a value for the cost of {_describe(cap, binding)}"
        if violated is not None:
            return report(valid=False, reason=ValidationReason.INAPPLICABLE_STEP, failed_step=i,
                          fact=violated, message=f"step {i} {_describe(cap, binding)}: "
                          f"precondition {violated} does not hold")
        broken = _broken(constraints, i, step, cap, binding, state, universe,
                         reached=len(tracker.reached))
        if broken is not None:
            return report(valid=False, reason=broken.reason, failed_step=i,
                          message=broken.message)
        deleted, added, newly = _effects(cap, binding, state, universe)
        before = state
        if derivation is None and not keep_states:
            # No derived facts and no snapshots: one mutable state updated in place keeps a
            # long plan linear in its effects, as in `_simulate`.
            if before is basic:
                state = set(basic)
            state -= deleted
            state |= added
            tracker.step(before, state, i, newly, added)
            bindings.append(binding)
            continue
        basic = frozenset((basic - deleted) | added)
        state = closure(basic)
        if keep_states:
            states.append(state)
        tracker.step(before, state, i, added=added)
        bindings.append(binding)
    if not tracker.done:
        missing, why = tracker.missing(state)
        return report(valid=False, reason=ValidationReason.GOAL_NOT_REACHED, fact=str(missing),
                      message=f"goal stage {len(tracker.reached) + 1} is not reached: {why}")
    return report(valid=True)


# The derivation last prepared: (domain, objects, its static facts, derivation). Planning a
# task and validating its plan prepare the same one; `solve` prepares it while the planner runs.
_prepared: list[tuple[Domain, frozenset[tuple[str, str]], frozenset[Atom], Derivation]] = []


def prepare_derivation(domain: Domain, objects: Mapping[str, str], init: Iterable[Atom]
                       ) -> Derivation | None:
    """The derived rules of `domain` ground over `objects` and the static facts of `init`.

    Grounding takes a moment on large tasks: the last one is kept, and given again for the same
    domain (the same object), objects and static facts. None when the domain has no derived
    predicates.

    Raises:
        CapabilityError: when the rules are not stratified.
    """
    if not domain.derived:
        return None
    changing = changed_predicates(domain)
    derived = {r.head.predicate for r in domain.derived}
    static = frozenset(a for a in init if a.predicate not in changing and
                       a.predicate not in derived)
    items = frozenset(objects.items())
    for got_domain, got_items, got_static, derivation in _prepared:
        if got_domain is domain and got_items == items and got_static == static:
            return derivation
    from lingua_pddl.formulas import Derivation, Universe

    derivation = Derivation(domain.derived, Universe(objects, domain.is_subtype),
                            changing=changing, init=static)
    _prepared[:] = [(domain, items, static, derivation)]
    return derivation


def changed_predicates(domain: Domain) -> frozenset[str]:
    """The predicates some capability's effects (plain, conditional or universal) change."""
    out: set[str] = set()
    for cap in domain.capabilities:
        out.update(a.predicate for a in (*cap.add_effects, *cap.delete_effects))
        for effect in cap.conditional_effects:
            out.update(a.predicate for a in (*effect.add, *effect.delete))
    return frozenset(out)


def _describe(cap: Capability, binding: Mapping[str, str]) -> str:
    args = ", ".join(binding[p.name] for p in cap.pddl_parameters() if p.name in binding)
    return f"{cap.name}({args})"
