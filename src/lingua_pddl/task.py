# SPDX-License-Identifier: MIT
"""A planning task (domain, world, goal stages) and its encoding into PDDL-ready symbols.

Encoding does three things every planner needs, so that planners only ever see one conjunctive
goal over legal symbols:

- values that facts mention (a message to say, a duration) become objects of their value type,
  with a `NameMap` from symbol back to label;
- ordered goal stages become checkpoint actions: `lingua-stage-k` needs stage k's facts (and the
  previous checkpoint) and makes `lingua-reached-k` true; the last stage is the goal itself, with
  `lingua-reached-(n-1)`. Every plan has exactly n-1 checkpoints, so the shortest plan stays
  shortest; with action costs they cost 0;
- a chain target (`chain`) becomes a copy of one capability with some arguments fixed, whose extra
  effect `lingua-chain-done` is the goal;
- prohibitions (`constraints`, see constraints.py) become preconditions: a capability with a step
  pattern to avoid (or an effect that would break a `never` fact) gets the negative precondition
  `(not (lingua-avoid-k ?p ...))`, with the forbidden arguments as `lingua-avoid-k` facts of the
  initial state; a pattern that names no argument removes the capability.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints, StepPattern, check_constraints
from lingua_pddl.domain import (
    VALUE_TYPES,
    ArgValue,
    Capability,
    Constant,
    Domain,
    Predicate,
    value_label,
)
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Equality, Literal, parse_goal
from lingua_pddl.names import NameMap
from lingua_pddl.validation import never_deleted
from lingua_pddl.world import World, check_world, resolve_atom, resolve_goals, world_objects

STAGE_ACTION = "lingua-stage-{}"
STAGE_FACT = "lingua-reached-{}"
FRESH_FACT = "lingua-fresh-{}-{}"
FRESH_SETS = 64  # copies per capability for sets of goal facts that one step makes true
FRESH_TRIES = 4096  # candidate sets looked at per capability
CHAIN_ACTION = "lingua-chain-target"
CHAIN_FACT = "lingua-chain-done"
AVOID_FACT = "lingua-avoid-{}"
# A problem goal that is a formula becomes this derived fact (see `bind_problem`).
GOAL_FACT = "lingua-goal"


@dataclass(frozen=True, slots=True, kw_only=True)
class ChainTarget:
    """The capability a chain must end with, with the arguments the caller fixed."""

    capability: str
    args: Mapping[str, ArgValue] = field(default_factory=dict)


@dataclass(frozen=True, slots=True, kw_only=True)
class PlanningTask:
    """What to plan: a domain (maybe restricted by tags), a world and ordered goal stages.

    `full_domain` is the domain before any tag filter; explanations use it to say which
    excluded capability would have helped. `constraints` are prohibitions every plan keeps.
    `repeated` holds the (0-based) stages that do an act again ("wave, and wave again"): a
    fact of such a stage counts when a step makes it true again after the stage before, even
    if it already held.
    """

    domain: Domain
    world: World
    stages: tuple[tuple[Literal, ...], ...] = ()
    full_domain: Domain | None = None
    chain: ChainTarget | None = None
    constraints: Constraints = NO_CONSTRAINTS
    repeated: frozenset[int] = frozenset()


def make_task(domain: Domain, world: World, stages: tuple[tuple[Literal, ...], ...] = (), *,
              tags: tuple[str, ...] = (), match_all: bool = False,
              chain: ChainTarget | None = None,
              constraints: Constraints | None = None,
              repeated: Iterable[int] = ()) -> PlanningTask:
    """Check the world and goals against the domain and build a PlanningTask.

    Args:
        domain: the full domain.
        world: objects and true facts.
        stages: goal stages, each a tuple of literals, reached in order.
        tags: when given, only capabilities with any (or all, with `match_all`) of these tags
            may be used.
        match_all: require every tag rather than any.
        chain: plan to make this capability applicable and end with it.
        constraints: steps to avoid and facts never to change (checked here).
        repeated: stages that do an act again (see PlanningTask); a stage that asks again
            for a fact of an earlier stage is one too.

    Raises:
        CapabilityError: for a bad world, goal, chain target or constraint.
    """
    check_world(domain, world)
    if world.goal_formula is not None:
        if stages or chain is not None:  # the caller's goal replaces the problem's
            world = world.model_copy(update={"goal_formula": None})
        else:
            stages = ((Literal(Atom(GOAL_FACT)),),)
    domain = bind_problem(domain, world)
    resolved = resolve_goals(domain, world, stages)
    objects = world_objects(domain, world)
    world = world.with_facts(resolve_atom(domain, world, a, where="world fact", objects=objects)
                             for a in world.facts)
    allowed = domain.restricted(tags, match_all) if tags else domain
    checked = check_constraints(domain, world, constraints or NO_CONSTRAINTS).lasting(
        len(resolved))
    # A fact asked for again in a later stage is an act done again ("say hello ... and say
    # hello again"): said by the words (`repeated`) or by the stages themselves.
    earlier: set[Atom] = set()
    again_asked = set(repeated)
    for k, stage in enumerate(resolved):
        if k and any(lit.positive and lit.atom in earlier for lit in stage):
            again_asked.add(k)
        earlier |= {lit.atom for lit in stage if lit.positive}
    again = frozenset(k for k in again_asked if 0 < k < len(resolved))
    return PlanningTask(domain=allowed, world=world, stages=resolved, full_domain=domain,
                        chain=chain, constraints=checked, repeated=again)


def parse_goal_stages(goals: Sequence[str], world: World
                      ) -> tuple[tuple[tuple[Literal, ...], ...], World]:
    """Goal stages given as text (one stage each, in order), else the world's own goal.

    Returns:
        The stages and the world to plan on: given stages replace the world's goal, a goal
        formula too. The stages are () when the world's goal is a formula (`make_task` plans
        for it).

    Raises:
        CapabilityError: for a stage that does not parse, or when there is no goal at all.
    """
    stages = tuple(parse_goal(g) for g in goals) or world.goals
    if goals:  # the given goal replaces the problem's, a goal formula too
        world = world.model_copy(update={"goal_formula": None})
    if not stages and world.goal_formula is None:
        raise CapabilityError("no goal given", fix='give --goal "FACT", e.g. --goal '
                              '"holding(bottle)" (or a goal: in the world file)')
    return stages, world


def bind_problem(domain: Domain, world: World) -> Domain:
    """The domain as a task over `world` needs it.

    Cost expressions know the problem's values, and a goal formula is the derived fact
    `lingua-goal`.

    The goal's rule names the world's objects; a writer puts the formula back in the problem
    (`pddl_text`). A domain without either is returned as it is.

    Raises:
        CapabilityError: when the domain already uses the name `lingua-goal`.
    """
    costed = any(c.cost_expr is not None for c in domain.capabilities)
    if not costed and world.goal_formula is None:
        return domain
    update: dict[str, object] = {}
    if costed:
        table = dict(world.values)  # one table, shared by every capability's expression
        update["capabilities"] = tuple(
            c if c.cost_expr is None else c.model_copy(update={
                "cost_expr": dataclasses.replace(c.cost_expr, values=table)})
            for c in domain.capabilities)
    if world.goal_formula is not None:
        from lingua_pddl.formulas import DerivedRule

        check_added_names(domain, [GOAL_FACT], [])
        update["predicates"] = (*domain.predicates, Predicate.model_construct(
            name=GOAL_FACT, args=(), description=""))
        update["derived"] = (*domain.derived, DerivedRule(Atom(GOAL_FACT), (),
                                                          world.goal_formula))
    return domain.model_copy(update=update)


@dataclass(frozen=True, slots=True, kw_only=True)
class EncodedTask:
    """A task over PDDL symbols with a single goal; what planners and the PDDL writer read."""

    task: PlanningTask
    domain: Domain  # the task's domain plus checkpoint actions and their constants
    objects: tuple[tuple[str, str], ...]  # (symbol, type), not counting domain constants
    init: frozenset[Atom]
    goal: tuple[Literal, ...]
    names: NameMap  # value objects: symbol <-> label
    checkpoints: frozenset[str]  # names of the checkpoint actions encoding added
    variants: Mapping[str, str]  # name of a freshness copy -> the capability it stands for
    unit_cost: bool


def _value_positions(domain: Domain) -> dict[str, tuple[int, ...]]:
    return {p.name: tuple(i for i, t in enumerate(p.args) if t in VALUE_TYPES)
            for p in domain.predicates}


def check_added_names(domain: Domain, predicates: Iterable[str],
                      capabilities: Iterable[str]) -> None:
    """Refuse a name the encoding adds that the domain already uses.

    A PDDL file may use the reserved prefix, as our own exports do.

    Raises:
        CapabilityError: naming the clash and the fix.
    """
    taken = {p.name for p in domain.predicates} | {c.name for c in domain.capabilities}
    for name in [*predicates, *capabilities]:
        if name in taken:
            raise CapabilityError(f"the domain already uses {name!r}, a name lingua-plan adds "
                                  "to encode this task", item=name,
                                  fix="rename it in the file, or plan for one goal stage")


def encode_task(task: PlanningTask) -> EncodedTask:
    """Encode a task into symbols, stages into checkpoints, a chain into its target action.

    Raises:
        CapabilityError: when the chain target is not a capability of the domain or its
            arguments are wrong.
    """
    world = task.world
    objects = world_objects(task.domain, world)
    domain, forbidden, lifted = _constrained(task.domain, task.constraints, objects)
    # A constant of a value type (read from PDDL, such as our own export) is that value.
    value_constants = [c.name for c in domain.constants if c.type in VALUE_TYPES]
    names = NameMap(taken=set(objects) - set(value_constants))
    for name in value_constants:
        names.symbol(name)
    positions = _value_positions(domain)
    pred_types = {p.name: p.args for p in domain.predicates}
    value_objects: dict[str, str] = {}

    def encode_atom(atom: Atom) -> Atom:
        where = positions.get(atom.predicate, ())
        if not where:
            return atom
        args = list(atom.args)
        for i in where:
            args[i] = names.symbol(args[i])
            value_objects[args[i]] = pred_types[atom.predicate][i]
        return Atom(atom.predicate, tuple(args))

    init = frozenset(encode_atom(a) for a in (*world.facts, *forbidden))
    # Values a step can take without a fact naming them: a parameter's default and choices
    # ("refuel the generator" fills 20 litres into refuelled(generator, litres)).
    for cap in domain.capabilities:
        for p in cap.pddl_parameters():
            if not p.is_value:
                continue
            for value in (p.default, *(p.choices or ())):
                if value is None:
                    continue
                try:
                    label = value_label(p.check_value(value), p.type)
                except CapabilityError:
                    continue
                value_objects[names.symbol(label)] = p.type
    stages = [tuple(Literal(encode_atom(lit.atom), lit.positive) for lit in stage)
              for stage in task.stages]
    extra_caps: list[Capability] = []
    extra_preds: list[Predicate] = []
    constants: dict[str, str] = {}
    unit_cost = all(c.cost == 1 and c.cost_expr is None for c in domain.capabilities)
    goal: tuple[Literal, ...] = ()
    # Copies of capabilities that record a goal fact becoming true after the previous stage.
    variants: dict[str, Capability] = {}
    variant_of: dict[str, str] = {}

    if task.chain is not None:
        target, target_consts = _chain_target(domain, task.chain, objects, names, value_objects)
        constants.update(target_consts)
        extra_caps.append(target)
        extra_preds.append(Predicate.model_construct(name=CHAIN_FACT, args=(), description=""))
        stages.append((Literal(Atom(CHAIN_FACT)),))

    domain, allowed_preds, allowed_facts = _value_domains(domain, value_objects, names)
    extra_preds += allowed_preds
    init = init | allowed_facts

    for k, stage in enumerate(stages, start=1):
        fresh = []
        if k > 1:
            previous = Atom(STAGE_FACT.format(k - 1))
            goals: list[tuple[Atom, Atom]] = []
            for i, lit in enumerate(stage, start=1):
                if lit.positive and lit.atom not in init:
                    _check_fresh_goal(domain, lit.atom)
                    flag = Atom(FRESH_FACT.format(k, i))
                    extra_preds.append(Predicate.model_construct(name=flag.predicate, args=(),
                                                                 description=""))
                    goals.append((lit.atom, flag))
                    fresh.append(flag)
            acts = never_deleted(domain) if k - 1 in task.repeated else frozenset()
            for variant in _fresh_variants(domain, goals, previous, acts):
                variants[variant.name] = variant
                variant_of[variant.name] = variant.description
        if k == len(stages):
            goal = (*stage, *(Literal(f) for f in fresh))
            if k > 1:
                goal = (*goal, Literal(Atom(STAGE_FACT.format(k - 1))))
            break
        # Prohibitions that hold until this stage end with its checkpoint.
        ended = tuple(encode_atom(a) for a in lifted.get(k, ()))
        for atom in (*(lit.atom for lit in stage), *ended):
            # a checkpoint names the stage's objects: they become constants
            for arg in atom.args:
                constants[arg] = ""
        reached = STAGE_FACT.format(k)
        pre = [lit.atom for lit in stage if lit.positive] + fresh
        neg = [lit.atom for lit in stage if not lit.positive]
        if k > 1:
            pre.append(Atom(STAGE_FACT.format(k - 1)))
        extra_preds.append(Predicate.model_construct(name=reached, args=(), description=""))
        extra_caps.append(Capability.model_construct(
            name=STAGE_ACTION.format(k), description=f"goal stage {k} is reached",
            parameters=(), preconditions=tuple(pre), negative_preconditions=tuple(neg),
            add_effects=(Atom(reached),), delete_effects=ended, equalities=(),
            cost=1 if unit_cost else 0, tags=(), invoke=None, phrases=(),
            requires_confirmation=False))
    checkpoint_names = [c.name for c in extra_caps if c.name != CHAIN_ACTION]
    extra_caps.extend(variants.values())
    check_added_names(task.domain, [p.name for p in extra_preds], [c.name for c in extra_caps])

    all_objects = {**objects, **value_objects}
    for name in list(constants):
        constants[name] = all_objects[name]
    for variant in variants.values():
        for eq in variant.equalities:
            if eq.right in all_objects:
                constants[eq.right] = all_objects[eq.right]
    domain_constants = {c.name: c.type for c in domain.constants}
    new_constants = tuple(Constant.model_construct(name=n, type=t) for n, t in sorted(
        constants.items()) if n not in domain_constants)
    encoded_domain = domain
    if extra_caps or new_constants or extra_preds:
        encoded_domain = Domain.model_construct(
            name=domain.name, description=domain.description, types=domain.types,
            predicates=(*domain.predicates, *extra_preds),
            constants=(*domain.constants, *new_constants),
            capabilities=(*domain.capabilities, *extra_caps), from_pddl=domain.from_pddl,
            functions=domain.functions, derived=domain.derived)
    fixed = set(domain_constants) | set(constants)
    problem_objects = tuple(sorted(
        ((n, t) for n, t in all_objects.items() if n not in fixed),
        key=lambda nt: (nt[1], nt[0])))
    return EncodedTask(task=task, domain=encoded_domain, objects=problem_objects, init=init,
                       goal=goal, names=names, checkpoints=frozenset(checkpoint_names),
                       variants=variant_of,
                       unit_cost=unit_cost)


def _value_domains(domain: Domain, value_objects: Mapping[str, str], names: NameMap
                   ) -> tuple[Domain, list[Predicate], frozenset[Atom]]:
    """The domain whose value parameters take only their own values, and the facts that say so.

    All values of a type are objects of that type in PDDL: without this, `trim(width)` could
    be planned with the 1 that is another parameter's default, outside width's [20, 450]. A
    parameter whose range or choices leave out some of the task's values gets a precondition
    `lingua-value-k(?param)` and a fact for each value it may take.
    """
    by_type: dict[str, list[str]] = {}
    for symbol, type_name in value_objects.items():
        by_type.setdefault(type_name, []).append(symbol)
    preds: list[Predicate] = []
    facts: set[Atom] = set()
    caps: list[Capability] = []
    for cap in domain.capabilities:
        added: list[Atom] = []
        for p in cap.pddl_parameters():
            if not p.is_value or p.type not in by_type:
                continue
            allowed = []
            for symbol in by_type[p.type]:
                try:
                    p.check_value(names.label(symbol) or symbol)
                except CapabilityError:
                    continue
                allowed.append(symbol)
            if len(allowed) == len(by_type[p.type]):
                continue
            name = f"lingua-value-{len(preds) + 1}"
            preds.append(Predicate.model_construct(name=name, args=(p.type,), description=""))
            facts.update(Atom(name, (symbol,)) for symbol in allowed)
            added.append(Atom(name, (p.name,)))
        if added:
            cap = cap.model_copy(update={"preconditions": (*cap.preconditions, *added)})
        caps.append(cap)
    if not preds:
        return domain, [], frozenset()
    return domain.model_copy(update={"capabilities": tuple(caps)}), preds, frozenset(facts)


def _constrained(domain: Domain, constraints: Constraints, objects: Mapping[str, str]
                 ) -> tuple[Domain, list[Atom], dict[int, list[Atom]]]:
    """The domain with its prohibitions compiled into preconditions, and the facts they need.

    Every `never` literal becomes the step patterns of the capabilities whose effects could
    break it (with the arguments under which they would); patterns of one capability over the
    same parameters share one `lingua-avoid-k` predicate, whose facts list the forbidden
    arguments. A parameter sent to the robot but unknown to the planner matches by its
    default (the value a planned step carries). Facts naming objects outside `objects` (a
    sub-world) are left out: such steps cannot be planned there anyway.

    A literal that holds until goal stage k has predicates of its own; their facts are
    returned by k too: the checkpoint of stage k deletes them, and the steps are allowed.
    """
    if not constraints:
        return domain, [], {}
    # (pattern, the stage that lifts it or 0)
    patterns: list[tuple[StepPattern, int]] = [(p, 0) for p in constraints.avoid]
    for lit in constraints.never:
        patterns += [(p, 0) for p in _breaking_steps(domain, lit, objects)]
    for lit, stage in constraints.until:
        patterns += [(p, stage) for p in _breaking_steps(domain, lit, objects)]
    removed: set[str] = set()
    groups: dict[tuple[str, tuple[str, ...], int], list[tuple[str, ...]]] = {}
    for pattern, stage in patterns:
        cap = domain.capability(pattern.capability)
        if cap is None:
            continue
        used = {p.name for p in cap.pddl_parameters()}
        args: list[tuple[str, str]] = []
        applies = True
        for name, value in pattern.args:
            param = cap.param(name)
            if param is None:
                applies = False
            elif name in used:
                args.append((name, value))
            elif param.default is None or value_label(param.check_value(param.default),
                                                      param.type) != value:
                applies = False  # a planned step carries the default, never this value
        if not applies:
            continue
        names = tuple(name for name, _ in args)
        if not args and not stage:
            removed.add(cap.name)
            continue
        groups.setdefault((cap.name, names, stage), []).append(tuple(v for _, v in args))
    predicates: list[Predicate] = []
    facts: list[Atom] = []
    lifted: dict[int, list[Atom]] = {}
    guards: dict[str, list[Atom]] = {}
    for k, ((cap_name, names, stage), rows) in enumerate(sorted(groups.items()), start=1):
        if cap_name in removed:
            continue
        cap = domain.capability(cap_name)
        assert cap is not None
        types = tuple(p.type for n in names for p in cap.parameters if p.name == n)
        name = AVOID_FACT.format(k)
        predicates.append(Predicate.model_construct(name=name, args=types, description=""))
        guards.setdefault(cap_name, []).append(Atom(name, names))
        for row in dict.fromkeys(rows):
            if all(t in VALUE_TYPES or v in objects for v, t in zip(row, types)):
                facts.append(Atom(name, row))
                if stage:
                    lifted.setdefault(stage, []).append(Atom(name, row))
    check_added_names(domain, [p.name for p in predicates], [])
    capabilities = tuple(
        c.model_copy(update={"negative_preconditions": (*c.negative_preconditions,
                                                        *guards[c.name])})
        if c.name in guards else c
        for c in domain.capabilities if c.name not in removed)
    return domain.model_copy(update={"capabilities": capabilities,
                                     "predicates": (*domain.predicates, *predicates)}), facts, \
        lifted


def _breaking_steps(domain: Domain, lit: Literal, objects: Mapping[str, str]
                    ) -> list[StepPattern]:
    """Step patterns of the capabilities whose effects could break `never lit`.

    For a positive literal, the effects that could make the fact true; for `not FACT`, those
    that could make it false. A variable of a universal effect may be anything.
    """
    out = []
    for cap in domain.capabilities:
        params = {p.name for p in cap.parameters}
        plain = cap.add_effects if lit.positive else cap.delete_effects
        found: list[tuple[Atom, frozenset[str]]] = [(a, frozenset()) for a in plain]
        for effect in cap.conditional_effects:
            free = frozenset(v for v, _ in effect.variables)
            found += [(a, free) for a in (effect.add if lit.positive else effect.delete)]
        for atom, free in found:
            binding = _unify(atom, lit.atom, params, free, objects)
            if binding is not None:
                out.append(StepPattern(cap.name, tuple(sorted(binding.items()))))
    return out


def _unify(effect: Atom, fact: Atom, params: set[str], free: frozenset[str] = frozenset(),
           objects: Mapping[str, str] | None = None) -> dict[str, str] | None:
    """The parameter values under which `effect` may be `fact` (None: never).

    A variable of `free` (or, given `objects`, a `?variable` that names no object: one a
    quantified effect binds) matches any value; any other argument must be the value itself.
    """
    if effect.predicate != fact.predicate or len(effect.args) != len(fact.args):
        return None
    binding: dict[str, str] = {}
    for var, value in zip(effect.args, fact.args):
        if var in params:
            if binding.setdefault(var, value) != value:
                return None
        elif var in free or (objects is not None and var.startswith("?") and
                             var not in objects):
            continue
        elif var != value:
            return None
    return binding


def _check_fresh_goal(domain: Domain, goal: Atom) -> None:
    """Refuse a later-stage goal fact that the freshness copies cannot see become true.

    They copy the capabilities whose plain effects add the fact; a fact that a conditional or
    universal effect adds, or a derived one, would never count as reached.

    Raises:
        CapabilityError: naming the fact and the fix.
    """
    derived = any(r.head.predicate == goal.predicate for r in domain.derived)
    conditional = any(a.predicate == goal.predicate for c in domain.capabilities
                      for e in c.conditional_effects for a in e.add)
    if derived or conditional:
        how = "derived" if derived else "made true by a conditional effect"
        raise CapabilityError(f"goal {goal}: a fact that is {how} can only be asked for in "
                              "the first goal stage", item=str(goal),
                              fix="give the goal as one stage (one --goal with every fact)")


def _fresh_variants(domain: Domain, goals: Sequence[tuple[Atom, Atom]],
                    previous: Atom, acts: frozenset[str] = frozenset()) -> list[Capability]:
    """Copies of each capability that can add goal facts of a stage, recording which it made true.

    `goals` are the stage's (goal fact, flag) pairs. Each copy adds one or more of the goal
    facts while they are false (a fact of `acts`, predicates no capability makes false, also
    while it is true: an act done again), after the previous stage was reached, and then also
    makes their flags true; one step that makes several goal facts true at once has a copy for
    that set, so it counts for all of them (at most FRESH_SETS sets of two or more per
    capability).
    """
    out = []
    for cap in domain.capabilities:
        params = {p.name for p in cap.parameters}
        matches: list[tuple[int, int, dict[str, str]]] = []  # (goal, effect, its binding)
        for g, (goal, _) in enumerate(goals):
            for n, effect in enumerate(cap.add_effects):
                binding = _unify(effect, goal, params)
                if binding is not None:
                    matches.append((g, n, binding))
        sets = tried = 0
        for size in range(1, min(len(goals), len(cap.add_effects)) + 1):
            for chosen in itertools.combinations(matches, size):
                tried += size > 1
                if size > 1 and (sets >= FRESH_SETS or tried > FRESH_TRIES):
                    break
                merged = _merged(chosen, size)
                if merged is None:
                    continue
                sets += size > 1
                effects = [cap.add_effects[n] for _, n, _ in chosen]
                flags = [goals[g][1] for g, _, _ in chosen]
                out.append(cap.model_copy(update={
                    "name": "-".join([*(f.predicate for f in flags), cap.name,
                                      *(str(n) for _, n, _ in chosen)]),
                    "description": cap.name,  # the capability this copy stands for
                    "preconditions": (*cap.preconditions, previous),
                    "negative_preconditions": (*cap.negative_preconditions, *(
                        e for e in effects if e.predicate not in acts)),
                    "equalities": (*cap.equalities,
                                   *(Equality(var, value) for var, value in merged.items())),
                    "add_effects": (*cap.add_effects, *flags)}))
    return out



def _merged(chosen: Sequence[tuple[int, int, dict[str, str]]], size: int
            ) -> dict[str, str] | None:
    """One binding for goals matched by distinct effects (None: they conflict or repeat)."""
    if len({g for g, _, _ in chosen}) < size or len({n for _, n, _ in chosen}) < size:
        return None
    merged: dict[str, str] = {}
    for _, _, binding in chosen:
        for var, value in binding.items():
            if merged.setdefault(var, value) != value:
                return None
    return merged


def _chain_target(domain: Domain, chain: ChainTarget, objects: Mapping[str, str], names: NameMap,
                  value_objects: dict[str, str]) -> tuple[Capability, dict[str, str]]:
    cap = domain.capability(chain.capability)
    if cap is None:
        known = ", ".join(c.name for c in domain.capabilities)
        raise CapabilityError(f"chain target {chain.capability!r} is not a capability here",
                              fix=f"use one of: {known}")
    used = cap.used_names()
    equalities = list(cap.equalities)
    constants: dict[str, str] = {}
    for key, value in chain.args.items():
        param = cap.param(key)
        if param is None:
            raise CapabilityError(f"chain target {cap.name!r} has no parameter {key!r}",
                                  fix=f"use: {', '.join(p.name for p in cap.parameters)}")
        if param.is_value:
            checked = param.check_value(value)
            if param.name not in used:
                continue
            symbol = names.symbol(value_label(checked, param.type))
            value_objects[symbol] = param.type
        else:
            symbol = str(value).lower()
            if symbol not in objects or not domain.is_subtype(objects[symbol], param.type):
                raise CapabilityError(f"chain target {cap.name!r}: {value!r} is not an object "
                                      f"of type {param.type}", fix="name a world object")
        constants[symbol] = ""
        equalities.append(Equality(param.name, symbol))
    target = cap.model_copy(update={
        "name": CHAIN_ACTION, "equalities": tuple(equalities),
        "add_effects": (*cap.add_effects, Atom(CHAIN_FACT))})
    return target, constants
