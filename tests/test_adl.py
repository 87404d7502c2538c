"""ADL, derived predicates and numeric costs: reading the IPC suite, round trips, simulation
against unified-planning's validator, pyperplan's expansion and refusal, `solve` end to end."""

from __future__ import annotations

import csv
import itertools
import random
import warnings
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_pddl import cli
from lingua_pddl.domain import Capability, Domain, Param
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal, parse_atom
from lingua_pddl.formulas import (
    And,
    Effect,
    Equals,
    Exists,
    Fact,
    Forall,
    Formula,
    Imply,
    Not,
    Or,
    Universe,
    effect_changes,
    holds,
)
from lingua_pddl.pddl_text import (
    load_pddl_domain,
    load_pddl_problem,
    read_domain_pddl,
    read_problem_pddl,
    write_domain_pddl,
    write_problem_pddl,
)
from lingua_pddl.pipeline import find_plan, plan_cost, validate_task_plan
from lingua_pddl.plan import Step
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.validation import apply_effects, violated_precondition
from lingua_pddl.world import World, world_objects

SUITE = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "ipc_suite"
with open(SUITE / "index.csv", encoding="utf-8") as index:
    ROWS = {row["domain_folder"]: row for row in csv.DictReader(index)}


def suite_files(folder: str) -> tuple[Path, Path]:
    row = ROWS[folder]
    return SUITE / folder / row["domain_file"], SUITE / folder / row["problem"]


def suite_task(folder: str):
    domain_file, problem_file = suite_files(folder)
    domain = load_pddl_domain(domain_file)
    world = load_pddl_problem(problem_file, domain)
    return domain, world, make_task(domain, world.model_copy(update={"goals": ()}), world.goals)


def sorted_constants(domain: Domain) -> Domain:
    # The writer sorts constants by type; their order means nothing.
    return domain.model_copy(update={"constants": tuple(sorted(domain.constants,
                                                               key=lambda c: c.name))})


def test_every_problem_of_the_ipc_suite_reads():
    failures = []
    for folder in ROWS:
        try:
            domain_file, problem_file = suite_files(folder)
            load_pddl_problem(problem_file, load_pddl_domain(domain_file))
        except CapabilityError as e:
            failures.append(f"{folder}: {e}")
    assert len(ROWS) == 147
    assert failures == []


@pytest.mark.parametrize("folder", sorted(ROWS))
def test_suite_round_trip_read_write_read_is_equal(folder):
    domain, world, task = suite_task(folder)
    encoded = encode_task(task)
    domain2 = read_domain_pddl(write_domain_pddl(encoded))
    world2 = read_problem_pddl(write_problem_pddl(encoded), domain2)
    assert sorted_constants(domain2) == sorted_constants(domain)
    assert sorted(world2.facts) == sorted(world.facts)
    assert world2.goals == world.goals and world2.goal_formula == world.goal_formula
    assert sorted(world2.values) == sorted(world.values)
    assert sorted(world2.objects, key=lambda o: o.name) == sorted(world.objects,
                                                                   key=lambda o: o.name)


@pytest.mark.parametrize(("folder", "conjunctive"), [
    ("blocks", True), ("gripper", True), ("transport-opt08-strips", False),
    ("psr-middle", False), ("schedule", False), ("trucks", False)])
def test_is_conjunctive(folder, conjunctive):
    domain, _, task = suite_task(folder)
    assert domain.is_conjunctive is conjunctive
    assert task.domain.is_conjunctive is conjunctive
    assert encode_task(task).domain.is_conjunctive is conjunctive


def test_read_constructs():
    domain, world, _ = suite_task("zenotravel")  # `(aircraft?a)` is two tokens
    assert any(a.predicate == "aircraft" for c in domain.capabilities for a in c.preconditions)
    domain, _, _ = suite_task("quantum-layout-opt23-strips")  # ?l1 beside the constant l1
    swap = domain.capability("swap")
    assert swap is not None and "l1" not in {p.name for p in swap.parameters}
    assert "l1" in {c.name for c in domain.constants}
    domain, _, _ = suite_task("storage")  # (either storearea crate) in a predicate
    assert domain.predicate("in") is not None
    domain, world, _ = suite_task("caldera-opt18-adl")  # a PDDL type named `boolean`
    assert "boolean-type" in {t.name for t in domain.types}
    domain, world, _ = suite_task("miconic-fulladl")
    assert isinstance(world.goal_formula, Forall) and world.goals == ()
    domain, world, _ = suite_task("transport-opt08-strips")
    assert world.values and all(term.predicate == "road-length" for term, _ in world.values)
    domain, _, _ = suite_task("psr-middle")
    assert {r.head.predicate for r in domain.derived} >= {"upstream", "unsafe", "fed"}


def test_cost_expressions_give_plan_cost_from_the_problem():
    _, world, task = suite_task("transport-opt08-strips")
    drive = task.domain.capability("drive")
    assert drive is not None and drive.cost_expr is not None
    term, value = world.values[0]
    args = dict(zip([p.name for p in drive.parameters][1:], term.args))
    step = Step(capability="drive", args={"v": "truck-1", **args})
    assert plan_cost(task.domain, [step]) == value
    assert plan_cost(task.domain, [step, step]) == 2 * value


# ---------------------------------------------------------------------------------------------
# generated formulas: round trip and meaning

OBJECTS = {"o1": "t", "o2": "t", "c1": "t"}
NAMES = ["x", "y", "c1"]


@st.composite
def formulas(draw, depth=0, bound=()):
    names = [*NAMES, *bound]
    leaf = st.one_of(
        st.builds(lambda a: Fact(Atom("p", (a,))), st.sampled_from(names)),
        st.builds(lambda a, b: Fact(Atom("q", (a, b))), st.sampled_from(names),
                  st.sampled_from(names)),
        st.just(Fact(Atom("r"))),
        st.builds(Equals, st.sampled_from(names), st.sampled_from(names)))
    if depth >= 3:
        return draw(leaf)
    kind = draw(st.sampled_from(["leaf", "not", "and", "or", "imply", "exists", "forall"]))
    if kind == "leaf":
        return draw(leaf)
    if kind == "not":
        return Not(draw(formulas(depth + 1, bound)))
    if kind in ("and", "or"):
        parts = tuple(draw(st.lists(formulas(depth + 1, bound), min_size=1, max_size=3)))
        return And(parts) if kind == "and" else Or(parts)
    if kind == "imply":
        return Imply(draw(formulas(depth + 1, bound)), draw(formulas(depth + 1, bound)))
    var = f"v{depth}"
    body = draw(formulas(depth + 1, (*bound, var)))
    return (Exists if kind == "exists" else Forall)(((var, "t"),), body)


def small_domain(condition: Formula, effect: Effect) -> Domain:
    return Domain(name="d", from_pddl=True, types=({"name": "t"},),
                  constants=({"name": "c1", "type": "t"},),
                  predicates=({"name": "p", "args": ("t",)}, {"name": "q", "args": ("t", "t")},
                              {"name": "r", "args": ()}),
                  capabilities=(Capability(
                      name="a", parameters=(Param(name="x", type="t"), Param(name="y", type="t")),
                      condition=condition, conditional_effects=(effect,)),))


ALL_ATOMS = [Atom("r")] + [Atom("p", (a,)) for a in OBJECTS] + [
    Atom("q", (a, b)) for a in OBJECTS for b in OBJECTS]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(condition=formulas(), when=formulas(bound=("z",)), seed=st.integers(0, 10**6))
def test_generated_formulas_round_trip_and_keep_their_meaning(condition, when, seed):
    effect = Effect((("z", "t"),), when, (Atom("q", ("x", "z")),), (Atom("p", ("z",)),))
    domain = small_domain(condition, effect)
    world = World(objects=({"name": "o1", "type": "t"}, {"name": "o2", "type": "t"}))

    def written(d: Domain) -> Domain:
        return read_domain_pddl(write_domain_pddl(encode_task(make_task(d, world))))

    once = written(domain)
    assert written(once) == once  # the reader's normal form is a fixpoint
    rng = random.Random(seed)
    universe = Universe(OBJECTS, domain.is_subtype)
    for _ in range(8):
        state = frozenset(a for a in ALL_ATOMS if rng.random() < 0.5)
        binding = {"x": rng.choice(list(OBJECTS)), "y": rng.choice(list(OBJECTS))}
        old, new = domain.capability("a"), once.capability("a")
        assert old is not None and new is not None
        assert (violated_precondition(old, binding, state, universe) is None) == (
            violated_precondition(new, binding, state, universe) is None)
        assert apply_effects(old, binding, state, universe) == apply_effects(
            new, binding, state, universe)


def test_conditional_effects_read_the_state_before_the_step():
    effect_a = Effect((), Fact(Atom("r")), (), (Atom("r"),))
    effect_b = Effect((), Fact(Atom("r")), (Atom("p", ("x",)),), ())
    state = frozenset({Atom("r")})
    deleted, added = effect_changes((effect_a, effect_b), {"x": "o1"}, state, None)
    assert deleted == {Atom("r")} and added == {Atom("p", ("o1",))}
    assert not holds(Exists((("v", "t"),), Fact(Atom("p", ("v",)))), state, {},
                     Universe(OBJECTS, lambda a, b: a == b))


# ---------------------------------------------------------------------------------------------
# our validator against unified-planning's, on random plans of ADL domains of the suite

# UP cannot read :derived, so those domains are not compared here.
UP_DOMAINS = ["miconic-fulladl", "miconic-simpleadl", "assembly", "schedule", "trucks",
              "openstacks-opt08-adl", "maintenance-opt14-adl", "citycar-opt14-adl",
              "nurikabe-opt18-adl", "pathways", "cavediving-14-adl", "transport-opt08-strips",
              "airport-adl"]


def up_problem(folder: str):
    from unified_planning.io import PDDLReader

    from lingua_pddl.compiler import up_environment

    up_environment()
    domain_file, problem_file = suite_files(folder)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return PDDLReader().parse_problem(str(domain_file), str(problem_file))


def up_verdict(problem, steps: list[Step], order: dict[str, list[str]]):
    """(valid, index of the first inapplicable step or None, cost) by UP's validator."""
    from unified_planning.engines.plan_validator import SequentialPlanValidator
    from unified_planning.engines.results import FailedValidationReason
    from unified_planning.plans import ActionInstance, SequentialPlan

    instances = [ActionInstance(problem.action(s.capability),
                                tuple(problem.object(s.args[n]) for n in order[s.capability]))
                 for s in steps]
    plan = SequentialPlan(instances)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        validator = SequentialPlanValidator()
        # Cost functions some pairs leave undefined (UNDEFINED_INITIAL_NUMERIC): a step that
        # uses one is inapplicable, in both validators.
        validator.skip_checks = True
        result = validator.validate(problem, plan)
    failed = None
    if result.reason is FailedValidationReason.INAPPLICABLE_ACTION:
        failed = next(i for i, a in enumerate(instances, start=1)
                      if a is result.inapplicable_action)
    cost = next(iter(result.metric_evaluations.values()), None) if \
        result.metric_evaluations else None
    return result.status.name == "VALID", failed, cost


def random_plans(task, rng: random.Random, count: int, length: int) -> list[list[Step]]:
    """Random step sequences: mostly steps applicable so far, some not, some random ends."""
    domain = task.domain
    objects = world_objects(domain, task.world)
    universe = Universe(objects, domain.is_subtype)
    caps = list(domain.capabilities)
    plans = []
    for _ in range(count):
        state = frozenset(task.world.facts)
        steps: list[Step] = []
        for _ in range(length):
            chosen = None
            for cap in rng.sample(caps, len(caps)):
                pools = [universe.pool(p.type) for p in cap.parameters]
                size = 1
                for pool in pools:
                    size *= len(pool)
                if size <= 4000:  # every grounding, in random order
                    combos = list(itertools.product(*pools))
                    rng.shuffle(combos)
                else:
                    combos = [tuple(rng.choice(pool) for pool in pools) for _ in range(300)]
                for combo in combos:
                    binding = {p.name: c for p, c in zip(cap.parameters, combo)}
                    if violated_precondition(cap, binding, state, universe) is None:
                        chosen = (cap, binding)
                        break
                if chosen is not None:
                    break
            if chosen is None or rng.random() < 0.1:  # a step that is likely inapplicable
                cap = rng.choice(caps)
                pools = [universe.pool(p.type) for p in cap.parameters]
                if any(not pool for pool in pools):
                    break
                chosen = (cap, {p.name: rng.choice(pool)
                                for p, pool in zip(cap.parameters, pools)})
            cap, binding = chosen
            steps.append(Step(capability=cap.name, args=binding))
            state = apply_effects(cap, binding, state, universe)[0]
        plans.append(steps)
    return plans


@pytest.mark.parametrize("folder", UP_DOMAINS)
def test_validator_agrees_with_unified_planning_on_random_plans(folder):
    _, _, task = suite_task(folder)
    problem = up_problem(folder)
    order = {c.name: [p.name for p in c.parameters] for c in task.domain.capabilities}
    rng = random.Random(folder)
    inapplicable = 0
    for steps in random_plans(task, rng, count=6, length=12):
        report = validate_task_plan(task, steps, keep_states=False)
        valid, failed, _ = up_verdict(problem, steps, order)
        assert report.valid == valid, report.message
        ours = report.failed_step if report.reason and report.reason.name == \
            "INAPPLICABLE_STEP" else None
        assert ours == failed, report.message
        inapplicable += ours is not None
    assert inapplicable > 0  # the comparison saw inapplicable steps too


@pytest.mark.parametrize("folder", ["miconic-fulladl", "assembly", "maintenance-opt14-adl",
                                    "citycar-opt14-adl", "psr-middle", "philosophers"])
def test_the_stateless_check_gives_the_same_verdict_on_adl(folder):
    # Without kept states the ADL simulation updates one state in place (no derived
    # predicates) or keeps frozen ones (derived): the verdict must not change.
    _, _, task = suite_task(folder)
    rng = random.Random(folder)
    for steps in random_plans(task, rng, count=4, length=10):
        kept = validate_task_plan(task, steps)
        stateless = validate_task_plan(task, steps, keep_states=False)
        assert (stateless.valid, stateless.reason, stateless.failed_step, stateless.fact,
                stateless.stage_steps) == (kept.valid, kept.reason, kept.failed_step,
                                           kept.fact, kept.stage_steps)


@pytest.mark.planner("fast-downward")
@pytest.mark.parametrize("folder", ["transport-opt08-strips", "miconic-fulladl", "schedule",
                                    "trucks", "elevators-opt08-strips"])
def test_fast_downward_plans_validate_like_unified_planning_with_the_same_cost(folder):
    _, _, task = suite_task(folder)
    result = find_plan(task, planner="fast-downward", timeout=60)
    assert result.planned
    problem = up_problem(folder)
    order = {c.name: [p.name for p in c.parameters] for c in task.domain.capabilities}
    valid, failed, cost = up_verdict(problem, list(result.steps), order)
    assert valid and failed is None
    if cost is not None:
        assert float(str(cost)) == result.cost
    broken = list(result.steps[1:])  # without its first step a plan fails in both validators
    report = validate_task_plan(task, broken)
    assert report.valid is False and report.valid == up_verdict(problem, broken, order)[0]


# ---------------------------------------------------------------------------------------------
# pyperplan: expanded preconditions, refused effects


@pytest.mark.parametrize("folder", ["trucks", "openstacks-opt08-adl", "pathways",
                                    "transport-opt08-strips", "miconic-fulladl-goal-only"])
def test_pyperplan_plans_with_quantified_and_disjunctive_preconditions(folder):
    if folder == "miconic-fulladl-goal-only":
        # The goal formula of miconic-fulladl over a domain without conditional effects.
        domain = read_domain_pddl("""(define (domain m) (:requirements :adl)
          (:types p)
          (:predicates (served ?p - p) (waiting ?p - p))
          (:action serve :parameters (?x - p) :precondition (waiting ?x)
            :effect (and (served ?x) (not (waiting ?x)))))""")
        world = read_problem_pddl("""(define (problem q) (:domain m) (:objects a b - p)
          (:init (waiting a) (waiting b))
          (:goal (forall (?x - p) (or (served ?x) (not (waiting ?x))))))""", domain)
        task = make_task(domain, world)
    else:
        _, _, task = suite_task(folder)
    result = find_plan(task, planner="pyperplan", timeout=60)
    assert result.planned, result.reason  # find_plan validates it with our validator
    assert validate_task_plan(task, list(result.steps)).valid


@pytest.mark.planner("fast-downward")
def test_pyperplan_optimal_cost_with_cost_functions_matches_fast_downward():
    _, _, task = suite_task("transport-opt08-strips")
    ours = find_plan(task, planner="pyperplan", optimal=True, timeout=60)
    assert ours.planned
    theirs = find_plan(task, planner="fast-downward", optimal=True, timeout=60)
    assert theirs.planned and ours.cost == theirs.cost


@pytest.mark.parametrize("folder", ["schedule", "psr-middle"])
def test_pyperplan_refuses_conditional_effects_and_recursive_derived_predicates(folder):
    _, _, task = suite_task(folder)
    with pytest.raises(CapabilityError) as err:
        find_plan(task, planner="pyperplan", timeout=30)
    message = str(err.value)
    assert "use --planner fast-downward" in message and "\n" not in message


def test_unified_planning_compilation_refuses_adl():
    from lingua_pddl.compiler import to_up_problem

    _, _, task = suite_task("trucks")
    with pytest.raises(CapabilityError, match="fast-downward"):
        to_up_problem(encode_task(task))


# ---------------------------------------------------------------------------------------------
# `solve` end to end


@pytest.mark.planner("fast-downward")
@pytest.mark.parametrize("folder", ["miconic-fulladl", "transport-opt08-strips", "psr-middle",
                                    "schedule", "philosophers", "storage"])
def test_solve_adl_cost_and_derived_problems_with_fast_downward(folder, tmp_path, capsys):
    domain_file, problem_file = suite_files(folder)
    plan_file = tmp_path / "plan.txt"
    code = cli.main(["solve", str(domain_file), str(problem_file), "--planner",
                     "fast-downward", "--plan-file", str(plan_file), "--timeout", "120"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert out.strip().splitlines()[-1].startswith("; cost = ")
    # The plan file, read back and checked by our validator (and by `validate`).
    assert cli.main(["validate", "--domain", str(domain_file), "--problem", str(problem_file),
                     str(plan_file)]) == 0
    _, _, task = suite_task(folder)
    from lingua_pddl.plan_files import load_plan_steps

    steps = load_plan_steps(plan_file, task)
    assert validate_task_plan(task, steps).valid
    assert not validate_task_plan(task, steps[:-1]).valid  # a test that can fail


def touched_atoms(cap: Capability, binding: dict[str, str], universe: Universe) -> set[Atom]:
    """Every fact a step could change, whatever its conditions say."""
    from lingua_pddl.formulas import ground_atom

    out = {ground_atom(a, binding) for a in (*cap.add_effects, *cap.delete_effects)}
    for effect in cap.conditional_effects:
        for assignment in universe.assignments(effect.variables):
            full = {**binding, **assignment}
            out |= {ground_atom(a, full) for a in (*effect.add, *effect.delete)}
    return out


@pytest.mark.parametrize("folder", UP_DOMAINS)
def test_states_agree_with_unified_planning_simulator_on_random_plans(folder):
    """After every applicable step, each fact the step could change (and each fact we hold
    true) has the value unified-planning's simulator gives it."""
    from unified_planning.engines.sequential_simulator import UPSequentialSimulator

    _, _, task = suite_task(folder)
    problem = up_problem(folder)
    domain = task.domain
    universe = Universe(world_objects(domain, task.world), domain.is_subtype)
    rng = random.Random(f"states-{folder}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # Undefined cost values make UP unsure it can simulate transport: it can.
        simulator = UPSequentialSimulator(problem, error_on_failed_checks=False)
        checked = 0
        for steps in random_plans(task, rng, count=4, length=10):
            ours = frozenset(task.world.facts)
            theirs = simulator.get_initial_state()
            for step in steps:
                cap = domain.capability(step.capability)
                assert cap is not None
                binding = dict(step.args)
                action = problem.action(cap.name)
                params = tuple(problem.object(binding[p.name]) for p in cap.parameters)
                applicable = violated_precondition(cap, binding, ours, universe) is None
                assert applicable == simulator.is_applicable(theirs, action, params), step
                if not applicable:
                    break
                probe = touched_atoms(cap, binding, universe)
                ours = apply_effects(cap, binding, ours, universe)[0]
                theirs = simulator.apply(theirs, action, params)
                for atom in probe | set(ours):
                    fluent = problem.fluent(atom.predicate)
                    value = theirs.get_value(fluent(*(problem.object(a) for a in atom.args)))
                    assert value.bool_constant_value() == (atom in ours), (step, atom)
                    checked += 1
    assert checked > 0


# -- review fixes: a caller's goal replaces a goal formula; what cannot be encoded is refused --

OR_DOMAIN = """(define (domain t) (:requirements :adl)
 (:predicates (p ?x) (q ?x) (r ?x))
 (:derived (r ?x) (q ?x))
 (:action mp :parameters (?x) :precondition (not (p ?x)) :effect (p ?x))
 (:action mq :parameters (?x) :precondition (p ?x) :effect (q ?x))
 (:action mw :parameters (?x ?y) :precondition (p ?x) :effect (when (q ?y) (p ?y))))"""
OR_PROBLEM = """(define (problem a) (:domain t) (:objects a b) (:init)
 (:goal (or (q a) (q b))))"""


def _or_task(stages=()):
    domain = read_domain_pddl(OR_DOMAIN)
    world = read_problem_pddl(OR_PROBLEM, domain)
    return domain, world, make_task(domain, world, stages)


def test_a_goal_formula_is_the_goal_only_when_no_other_is_given():
    _, _, own = _or_task()
    result = find_plan(own, planner="fast-downward", timeout=60)
    assert result.planned and [s.capability for s in result.steps] in (["mp", "mq"],)
    _, _, other = _or_task(((Literal(Atom("p", ("b",))),),))
    assert other.world.goal_formula is None and len(other.stages) == 1
    result = find_plan(other, planner="fast-downward", timeout=60)
    assert result.planned and [(s.capability, s.args) for s in result.steps] == [
        ("mp", {"x": "b"})]


@pytest.mark.parametrize("fact", ["r(a)", "p(b)"])
def test_a_later_stage_that_only_a_derived_rule_or_conditional_effect_adds_is_refused(fact):
    domain, world, _ = _or_task()
    atom = parse_atom(fact)
    # p(b) is added by mp too: only the derived r(a) is refused.
    stages = ((Literal(Atom("p", ("a",))),), (Literal(atom),))
    if fact == "r(a)":
        with pytest.raises(CapabilityError, match="only be asked for in the first goal stage"):
            encode_task(make_task(domain, world, stages))
    else:
        with pytest.raises(CapabilityError, match="conditional effect"):
            encode_task(make_task(domain, world, stages))


def test_negative_or_infinite_function_values_are_refused_as_costs():
    domain = read_domain_pddl("""(define (domain c) (:requirements :action-costs)
     (:predicates (at ?x)) (:functions (d ?x ?y) (total-cost))
     (:action go :parameters (?x ?y) :precondition (at ?x)
      :effect (and (not (at ?x)) (at ?y) (increase (total-cost) (d ?x ?y)))))""")
    for value in ("-5", "inf", "nan"):
        with pytest.raises(CapabilityError, match="finite and not negative"):
            read_problem_pddl(f"""(define (problem p) (:domain c) (:objects a b)
             (:init (at a) (= (d a b) {value}) (= (total-cost) 0)) (:goal (at b)))""", domain)


def test_execution_refuses_domains_it_cannot_recheck():
    from lingua_pddl.executors.run import check_executable

    _, _, task = _or_task()
    with pytest.raises(CapabilityError, match="execution does not re-check"):
        check_executable(task)


def test_pyperplans_refusal_names_the_install_command_without_fast_downward(monkeypatch):
    from lingua_pddl import adl
    from lingua_pddl.errors import BackendUnavailableError
    from lingua_pddl.planners import base

    monkeypatch.setattr(base, "fast_downward_installed", lambda: False)
    error = adl.refusal("conditional effects")
    assert isinstance(error, BackendUnavailableError) and "fast-downward" in str(error)
    monkeypatch.setattr(base, "fast_downward_installed", lambda: True)
    error = adl.refusal("conditional effects")
    assert isinstance(error, CapabilityError) and "use --planner fast-downward" in str(error)
