# SPDX-License-Identifier: MIT
"""Planning pipeline: the only place the stages are wired together.

Glossary (one word per concept):

| word       | meaning                                                               |
|------------|-----------------------------------------------------------------------|
| capability | what a robot declares; compiles to one PDDL action schema             |
| action     | the PDDL schema a capability compiles to                              |
| step       | one ground capability in a plan: capability name + arguments          |
| fact       | a ground atom, `pred(a,b)`; zero-arity facts are bare names           |
| goal stage | facts that must all hold at some point; stages are reached in order   |
| binding    | a mention in the text resolved to a world object                      |
| world      | objects plus the facts true now                                       |
| grounding  | instantiating action schemas over objects (the planning sense)        |

Flow: PlanningTask -> encode_task -> Planner.solve -> decode -> validate_plan -> PlanResult.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from lingua_pddl import relevance
from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints
from lingua_pddl.domain import ArgValue, Capability, Domain
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Literal
from lingua_pddl.grounding import GroundingTimeout, ground_task
from lingua_pddl.plan import Step
from lingua_pddl.planners.base import PlanStatus, SearchResult, get_planner, task_size
from lingua_pddl.task import CHAIN_ACTION, ChainTarget, EncodedTask, PlanningTask, encode_task
from lingua_pddl.validation import ValidationReport, validate_plan
from lingua_pddl.world import World, world_objects

if TYPE_CHECKING:
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.goals.interpreter import Interpreter
    from lingua_pddl.goals.spec import GoalSpec

logger = logging.getLogger(__name__)

# With `optimal` and a time limit, a large world whose ground actions may number more than this
# (`task_size`, an upper bound) keeps the cheapest plan of a sub-world instead of searching the
# whole world: at the household's 1,000 objects (up to 520,000) Fast Downward's A* needs 3 GB
# and runs past 60 s; at 100 objects (up to 5,000) it takes a second.
OPTIMAL_MAX_GROUNDINGS = 200_000
# Seconds an explanation of "no plan" may always take, even past the time limit: enough for
# the whole grounding of a world of a few dozen objects.
EXPLAIN_GRACE = 2.0


@dataclass(frozen=True, slots=True, kw_only=True)
class PlanResult:
    """The outcome of planning: a validated plan, or the status and a reason in domain terms."""

    status: PlanStatus
    steps: tuple[Step, ...] = ()
    planner: str = ""
    reason: str | None = None
    cost: float = 0
    optimal: bool = False
    validation: ValidationReport | None = None
    seconds: float = 0.0
    stats: Mapping[str, float] = field(default_factory=dict)
    # Where the plan is cheapest: "world" (no plan of the whole world costs less), "subset"
    # (no plan over the sub-world's objects costs less; see relevance.py), None (not known).
    optimal_scope: str | None = None

    @property
    def planned(self) -> bool:
        """True when a plan (possibly of zero steps) was found and validated."""
        return self.status is PlanStatus.PLANNED


def decode_actions(encoded: EncodedTask, result: SearchResult) -> list[Step]:
    """Turn a planner's actions into Steps, dropping checkpoints and naming the chain target.

    An unknown action name becomes a step without arguments, which the validator rejects.
    """
    domain = encoded.task.domain
    steps: list[Step] = []
    for name, args in result.actions:
        if name in encoded.checkpoints:
            continue
        cap_name = encoded.task.chain.capability if (
            name == CHAIN_ACTION and encoded.task.chain) else encoded.variants.get(name, name)
        cap = domain.capability(cap_name)
        if cap is None:
            steps.append(Step(capability=name))
            continue
        steps.append(_decode_step(encoded, cap, args, encoded.task.chain
                                  if name == CHAIN_ACTION else None))
    return steps


def _decode_step(encoded: EncodedTask, cap: Capability, args: tuple[str, ...],
                 chain: ChainTarget | None) -> Step:
    symbols = dict(zip((p.name for p in cap.pddl_parameters()), args))
    robot: dict[str, ArgValue] = {}
    planning: dict[str, str] = {}
    for p in cap.parameters:
        if p.name in symbols:
            symbol = symbols[p.name]
            if p.is_value:
                robot[p.name] = p.check_value(encoded.names.label(symbol) or symbol)
            elif p.planning_only:
                planning[p.name] = symbol
            else:
                robot[p.name] = symbol
        elif chain is not None and p.name in chain.args:
            robot[p.name] = p.check_value(chain.args[p.name])
        elif p.default is not None:
            robot[p.name] = p.check_value(p.default)
    return Step(capability=cap.name, args=robot, planning_args=planning)


def mark_prerequisites(steps: list[Step], report: ValidationReport,
                       stages: tuple[tuple[Literal, ...], ...], chain: bool,
                       domain: Domain | None = None,
                       repeated: frozenset[int] = frozenset()) -> list[Step]:
    """Mark steps that do not directly make a goal fact true (at its stage) as prerequisites.

    In a `repeated` stage the step that makes its fact true again counts, also when the fact
    held before it (the second wave of "wave, and wave again").
    """
    from lingua_pddl.validation import ground_atom

    main: set[int] = set()
    for k, stage in enumerate(stages):
        if k >= len(report.stage_steps):
            break
        end = report.stage_steps[k]
        for lit in stage:
            for j in range(end, 0, -1):
                before, after = report.states[j - 1], report.states[j]
                if (lit.positive and lit.atom in after and lit.atom not in before) or (
                        not lit.positive and lit.atom in before and lit.atom not in after):
                    main.add(j)
                    break
                cap = domain.capability(steps[j - 1].capability) if domain else None
                if k in repeated and lit.positive and cap is not None and any(
                        ground_atom(a, report.bindings[j - 1]) == lit.atom
                        for a in cap.add_effects):
                    main.add(j)
                    break
    if chain and steps:
        main.add(len(steps))
    return [Step(capability=s.capability, args=s.args, planning_args=s.planning_args,
                 prerequisite=(i not in main)) for i, s in enumerate(steps, start=1)]


def plan_cost(domain: Domain, steps: list[Step]) -> float:
    """The sum of the steps' capability costs.

    Cost expressions are evaluated on the steps' arguments; a step whose cost the problem
    leaves undefined costs inf.
    """
    total = 0.0
    for s in steps:
        cap = domain.capability(s.capability)
        if cap is None:
            continue
        if cap.cost_expr is None:
            total += cap.cost
        else:
            binding = {k: str(v) for k, v in {**s.planning_args, **s.args}.items()}
            total += cap.step_cost(binding)
    return total


def find_plan(task: PlanningTask, *, planner: str = "auto", optimal: bool = False,
              timeout: float | None = None, optimal_first: float = 0.0) -> PlanResult:
    """Plan for a task and validate the plan by simulation.

    Args:
        task: domain (maybe restricted by tags), world and goal stages (or a chain target).
        planner: a planner name (see PLANNERS) or a unified-planning engine name.
        optimal: return a cheapest plan.
        timeout: seconds for the planner; it is stopped when they run out.
        optimal_first: without `optimal`, first try an optimal search for this many seconds
            (robot instructions are small: users expect the shortest plan), then fall back to
            the fast satisficing search for the time left.

    A world of SUBSET_MIN_OBJECTS objects or more is planned on growing sub-worlds of the
    objects nearest to the goal (see relevance.py), the last being the whole world; `stats`
    says how many rounds it took (`subset_rounds`, 0 when the whole world was planned on at
    once) and how many objects the last one kept (`subset_objects` of `world_objects`). With
    `optimal` the plan is the cheapest of the whole world: a large world gets the cheapest plan
    of a sub-world first (in at most half of `timeout`), then the whole world's search; when
    that one runs out of time, or the world has more than OPTIMAL_MAX_GROUNDINGS possible ground
    actions and `timeout` is given, the sub-world's plan is returned with `optimal_scope`
    "subset" and `reason` saying so.

    Returns:
        PlanResult. UNSOLVABLE carries an explanation in domain terms (computed on the whole
        world); a plan the validator rejects is reported as ERROR, never returned as planned.
        `optimal` is True when no plan of the whole world is cheaper; `optimal_scope` says
        "subset" when the plan is only the cheapest over a sub-world's objects.

    A task with prohibitions (`task.constraints`) and no goal is a plan of zero steps: doing
    nothing keeps them. One that has no plan keeping them, but one without them, is UNSOLVABLE
    with a reason that names what the plan would have had to do.

    Raises:
        CapabilityError: when the task has no goal (and no prohibitions).
        BackendUnavailableError: when the planner is not installed.
    """
    if not task.stages and task.chain is None:
        if task.constraints:
            return PlanResult(status=PlanStatus.PLANNED, optimal=True,
                              reason="nothing to do: "
                                     f"{task.constraints.describe()}",
                              validation=validate_task_plan(task, []))
        raise CapabilityError("no goal given", fix='give a goal such as --goal "holding(cup)"')
    start = time.monotonic()
    result = _find_plan(task, planner=planner, optimal=optimal, timeout=timeout,
                        optimal_first=optimal_first, start=start)
    if result.status is PlanStatus.UNSOLVABLE and task.constraints:
        return _explain_constraints(task, result, planner, timeout, start)
    return result


def _explain_constraints(task: PlanningTask, result: PlanResult, planner: str,
                         timeout: float | None, start: float) -> PlanResult:
    """An unsolvable task with prohibitions: say what a plan without them would have done."""
    left = None if timeout is None else timeout - (time.monotonic() - start)
    if left is not None and left <= 0.2:
        return result
    free = dataclasses.replace(task, constraints=NO_CONSTRAINTS)
    other = _find_plan(free, planner=planner, optimal=False, timeout=left, optimal_first=0.0,
                       start=time.monotonic())
    if not other.planned or other.validation is None:
        return result  # no plan even without them: the goal's own explanation stands
    report = validate_task_plan(task, list(other.steps))
    why = report.message if not report.valid else "the plan breaks them"
    reason = f"no plan keeps to {task.constraints.describe()}; without that, {why}"
    return dataclasses.replace(result, reason=reason)


def _find_plan(task: PlanningTask, *, planner: str, optimal: bool, timeout: float | None,
               optimal_first: float, start: float) -> PlanResult:
    """`find_plan` for a task with a goal."""
    total = len(task.world.objects)
    if total < relevance.SUBSET_MIN_OBJECTS or not relevance.is_subset_sound(task.domain):
        # Small worlds ground in milliseconds; outside the conjunctive fragment a sub-world's
        # plan may not be a plan of the world.
        return _plan_in_rounds(task, [], [total], planner=planner, optimal=optimal,
                               timeout=timeout, optimal_first=optimal_first, start=start)
    order = relevance.relevance_order(task)
    seeds = len(set(relevance.seed_objects(task)) & set(order))
    sizes = list(relevance.subset_sizes(total, seeds))
    if not optimal:
        return _plan_in_rounds(task, order, sizes, planner=planner, optimal=False,
                               timeout=timeout, optimal_first=optimal_first, start=start)
    # Optimal: the answer stays exact for the whole world, which is searched in the end; the
    # cheapest plan of a sub-world is what is left when that search runs out of time.
    subset = None
    if len(sizes) > 1:
        subset = _plan_in_rounds(task, order, sizes[:-1], planner=planner, optimal=True,
                                 timeout=None if timeout is None else timeout / 2,
                                 optimal_first=0.0, start=start)
    if subset is not None and subset.planned and subset.cost == 0:  # nothing is cheaper
        return dataclasses.replace(subset, optimal=True, optimal_scope="world")
    if subset is not None and subset.planned and timeout is not None:
        size = task_size(encode_task(task))
        if size > OPTIMAL_MAX_GROUNDINGS:
            return _subset_answer(subset, total, start, f"the whole world has up to {size:,} "
                                  "ground actions, too many to search for the cheapest plan")
    left = None if timeout is None else max(0.1, timeout - (time.monotonic() - start))
    whole = _plan_in_rounds(task, [], [total], planner=planner, optimal=True, timeout=left,
                            optimal_first=0.0, start=time.monotonic())
    if whole.status is PlanStatus.TIMEOUT and subset is not None and subset.planned:
        return _subset_answer(subset, total, start, "the search over all of them ran out of "
                              "time")
    return dataclasses.replace(whole, seconds=time.monotonic() - start)


def _subset_answer(subset: PlanResult, total: int, start: float, why: str) -> PlanResult:
    """A sub-world's cheapest plan, standing in for the whole world's, and why."""
    kept = int(subset.stats.get("subset_objects", 0))
    return dataclasses.replace(
        subset, seconds=time.monotonic() - start,
        reason=f"the cheapest plan over the {kept} of {total} objects nearest to the goal; {why}")


def _plan_in_rounds(task: PlanningTask, order: list[str], sizes: list[int], *, planner: str,
                    optimal: bool, timeout: float | None, optimal_first: float,
                    start: float) -> PlanResult:
    """Plan on sub-worlds until one has a plan; validate it on the whole world.

    Round k keeps the first `sizes[k]` objects of `order`; a size of the whole world plans on
    `task` itself, and only its "no plan" is a verdict (explained in domain terms).
    """
    optimal_left = optimal_first if timeout is None else min(optimal_first, timeout)
    world_size = len(task.world.objects)
    encoded: EncodedTask | None = None
    result: SearchResult | None = None
    for n, size in enumerate(sizes, start=1):
        last = size >= world_size
        sub = task if last else relevance.sub_task(task, order[:size])
        encoded = encode_task(sub)
        engine = get_planner(planner, encoded)  # `auto` is chosen by the task's size
        logger.info("planning with %s (optimal=%s, timeout=%s): %d capabilities, %d objects "
                    "(round %d of at most %d, %d of %d world objects)", engine.name, optimal,
                    timeout, len(encoded.domain.capabilities), len(encoded.objects), n,
                    len(sizes), len(sub.world.objects), world_size)
        result = None
        if not optimal and optimal_left > 0:
            began = time.monotonic()
            first = engine.solve(encoded, optimal=True, timeout=optimal_left)
            optimal_left -= time.monotonic() - began
            if first.status in (PlanStatus.PLANNED, PlanStatus.UNSOLVABLE):
                result = first
        if result is None:
            left = None if timeout is None else max(0.1, timeout - (time.monotonic() - start))
            result = engine.solve(encoded, optimal=optimal, timeout=left)
        if result.status is PlanStatus.PLANNED or last or result.status not in (
                PlanStatus.UNSOLVABLE, PlanStatus.UNSOLVED):
            break
        left = None if timeout is None else timeout - (time.monotonic() - start)
        if left is not None and left <= 0:
            result = SearchResult(status=PlanStatus.TIMEOUT, planner=result.planner,
                                  stats=result.stats, reason=f"no plan in {timeout:g} s")
            break
    assert encoded is not None and result is not None
    # 0 rounds: the whole world planned on at once.
    stats = {**result.stats, "subset_rounds": float(0 if last and len(sizes) == 1 else n),
             "subset_objects": float(len(sub.world.objects)),
             "world_objects": float(world_size)}
    scope = None if not result.optimal else "world" if last else "subset"
    elapsed = time.monotonic() - start
    if result.status is not PlanStatus.PLANNED:
        status, reason = result.status, result.reason
        if not last:  # no verdict: the caller plans on the whole world next
            if status is PlanStatus.UNSOLVABLE:
                status = PlanStatus.UNSOLVED
        elif status in (PlanStatus.UNSOLVABLE, PlanStatus.UNSOLVED) and \
                encoded.domain.is_conjunctive:
            # Our grounding knows no conditional effects or derived predicates, so its
            # unreachability proves nothing outside the conjunctive fragment: there, the
            # planner's word stands. `encoded` is the whole world's. Its grounding may take
            # long in a large world: past the time limit (and a grace for small ones), the
            # planner's word stands.
            deadline = None if timeout is None else max(start + timeout,
                                                        time.monotonic() + EXPLAIN_GRACE)
            try:
                ground = ground_task(encoded, deadline)
            except GroundingTimeout:
                reason = (f"{reason} (grounding the whole world to explain it ran past the "
                          "time limit)")
            else:
                if ground.unreachable:  # relaxed unreachability is a proof
                    status = PlanStatus.UNSOLVABLE
                if status is PlanStatus.UNSOLVABLE:
                    from lingua_pddl.explanation import explain_unsolvable

                    reason = explain_unsolvable(encoded, ground, ground.unreachable)
        return PlanResult(status=status, planner=result.planner, reason=reason,
                          seconds=elapsed, stats=stats, optimal=scope == "world",
                          optimal_scope=scope)
    result = dataclasses.replace(result, stats=stats)
    checked = checked_plan(task, decode_actions(encoded, result), result, start)
    if not checked.planned:
        return checked
    return dataclasses.replace(checked, optimal=scope == "world", optimal_scope=scope)


def checked_plan(task: PlanningTask, steps: list[Step], result: SearchResult, start: float, *,
                 keep_states: bool = True) -> PlanResult:
    """A planner's decoded plan after our validator: ERROR when invalid, never planned.

    With `keep_states` (the default) the report keeps every state and steps that only make
    later ones applicable are marked as prerequisites; without, only the verdict is computed.
    """
    report = validate_task_plan(task, steps, keep_states=keep_states)
    if not report.valid:
        logger.error("planner %s returned an invalid plan: %s", result.planner, report.message)
        return PlanResult(status=PlanStatus.ERROR, planner=result.planner, validation=report,
                          reason=f"the planner returned an invalid plan: {report.message}",
                          seconds=time.monotonic() - start, stats=result.stats)
    if keep_states:
        steps = mark_prerequisites(steps, report, task.stages, chain=task.chain is not None,
                                   domain=task.domain, repeated=task.repeated)
    return PlanResult(status=PlanStatus.PLANNED, steps=tuple(steps), planner=result.planner,
                      cost=plan_cost(task.domain, steps), optimal=result.optimal,
                      validation=report, seconds=time.monotonic() - start, stats=result.stats)


def validate_task_plan(task: PlanningTask, steps: list[Step] | tuple[Step, ...], *,
                       keep_states: bool = True) -> ValidationReport:
    """Validate steps against a task's domain, world and goal stages (and chain target)."""
    report = validate_plan(task.domain, world_objects(task.domain, task.world), task.world.facts,
                           steps, task.stages, keep_states=keep_states,
                           constraints=task.constraints, repeated=task.repeated)
    if report.valid and task.chain is not None and (
            not steps or steps[-1].capability != task.chain.capability):
        from lingua_pddl.validation import ValidationReason

        return ValidationReport(valid=False, reason=ValidationReason.GOAL_NOT_REACHED,
                                message=f"the plan does not end with {task.chain.capability}",
                                states=report.states)
    return report


def chain(domain: Domain, world: World, capability: str,
          args: Mapping[str, ArgValue] | None = None, *, planner: str = "auto",
          optimal: bool = True, timeout: float | None = None) -> PlanResult:
    """The steps that make `capability` applicable, then the capability itself.

    What the predecessor's `resolve_chain` gave, computed by the planner: it handles several
    producers, cycles and delete effects. Arguments not given are chosen by the planner.

    Raises:
        CapabilityError: for an unknown capability or bad arguments.
        BackendUnavailableError: when the planner is not installed.
    """
    from lingua_pddl.task import make_task

    task = make_task(domain, world, (), chain=ChainTarget(capability=capability,
                                                          args=dict(args or {})))
    return find_plan(task, planner=planner, optimal=optimal, timeout=timeout)


@dataclass(frozen=True, slots=True, kw_only=True)
class InstructionResult:
    """What one instruction gave: its interpretation and, when it asked for goals, the plan."""

    spec: GoalSpec
    task: PlanningTask | None = None
    plan: PlanResult | None = None
    backend: str = "rules"  # the interpreter that read the words

    @property
    def status(self) -> str:
        """The contract's status: the plan's when there is one, else the interpretation's."""
        if self.plan is not None:
            return self.plan.status.value
        return self.spec.status.value


def apply_values(domain: Domain, steps: tuple[Step, ...],
                 values: Mapping[str, Mapping[str, ArgValue]]) -> tuple[Step, ...]:
    """Set the parameter values the words fixed ("with your left hand") on matching steps.

    Raises:
        CapabilityError: when a value does not fit its parameter.
    """
    out = []
    for step in steps:
        fixed = values.get(step.capability)
        cap = domain.capability(step.capability)
        if fixed and cap is not None:
            args = dict(step.args)
            for name, value in fixed.items():
                param = cap.param(name)
                if param is not None and param.is_value and name not in {
                        p.name for p in cap.pddl_parameters()}:
                    args[name] = param.check_value(value)
            step = Step(capability=step.capability, args=args, planning_args=step.planning_args,
                        prerequisite=step.prerequisite)
        out.append(step)
    return tuple(out)


def plan_from_text(text: str, domain: Domain, world: World, *,
                   context: DialogueContext | None = None, tags: tuple[str, ...] = (),
                   match_all: bool = False, planner: str = "auto", optimal: bool = False,
                   timeout: float | None = None, optimal_first: float = 0.0,
                   backend: str = "rules", backend_options: Mapping[str, object] | None = None,
                   repairs: int = 2, constraints: Constraints | None = None,
                   interpreter: Interpreter | None = None) -> InstructionResult:
    """Interpret an instruction and plan for it.

    Args:
        text: the instruction.
        domain: the full domain (a tag filter restricts the interpreter and the planner).
        world: the world now (the context's world, in a dialogue).
        context: dialogue context, read (the spec's `mentioned` says what to record in it:
            a Session does).
        tags: restrict the capabilities the interpreter and the planner may use.
        match_all: require every tag rather than any.
        planner: a planner name.
        optimal: return a cheapest plan.
        timeout: seconds for the whole instruction: the model's answer and the planner.
        optimal_first: see find_plan.
        backend: `rules`, `auto`, a model backend or `rules+NAME` (see make_interpreter),
            when no `interpreter` is given.
        backend_options: model, base_url, host, timeout, replies (scripted).
        repairs: repair turns for an invalid model reply.
        interpreter: the interpreter to read the words with (a Session keeps one).
        constraints: prohibitions given besides the words' own (`--avoid`, `--never`).

    Returns:
        InstructionResult; `plan` is None unless the interpretation has goals (or only
        prohibitions: then a plan of zero steps).

    Raises:
        BackendUnavailableError: when the planner or backend is not installed or reachable.
        BackendError: when a model backend keeps failing.
    """
    from lingua_pddl.goals.spec import GoalStatus
    from lingua_pddl.task import make_task

    deadline = None if timeout is None else time.monotonic() + timeout
    allowed = domain.restricted(tags, match_all) if tags else domain
    if interpreter is None:
        from lingua_pddl.goals.interpreter import make_interpreter

        interpreter = make_interpreter(backend, backend_options, repairs=repairs)
    spec = interpreter.interpret(text, allowed, world, context, deadline=deadline)
    used = spec.interpreter or interpreter.name
    if spec.status is not GoalStatus.PLANNED:
        return InstructionResult(spec=spec, backend=used)
    forbidden = spec.constraints.merged(constraints) if constraints else spec.constraints
    task = make_task(domain, world, spec.stages, tags=tags, match_all=match_all,
                     constraints=forbidden, repeated=spec.repeated)
    left = None if deadline is None else max(0.1, deadline - time.monotonic())
    result = find_plan(task, planner=planner, optimal=optimal, timeout=left,
                       optimal_first=optimal_first)
    if result.planned:
        result = dataclasses.replace(result, steps=apply_values(domain, result.steps, spec.values))
        if task.constraints and result.steps:
            # A value the words fixed ("with the left hand") is set after planning.
            report = validate_task_plan(task, result.steps, keep_states=False)
            if not report.valid:
                result = PlanResult(status=PlanStatus.UNSOLVABLE, planner=result.planner,
                                    reason=f"the words break their own prohibitions: "
                                           f"{report.message}")
    return InstructionResult(spec=spec, task=task, plan=result, backend=used)
