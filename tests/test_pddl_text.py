import re

import pytest

from lingua_pddl.errors import CapabilityError, PddlSyntaxError
from lingua_pddl.loading import bundled_domains, load_domain
from lingua_pddl.pddl_text import (
    load_pddl_domain,
    load_pddl_problem,
    read_domain_pddl,
    read_problem_pddl,
    write_domain_pddl,
    write_problem_pddl,
)
from lingua_pddl.task import encode_task

from .conftest import IPC, ROOT, task_for
from .pddl_tools import pddl_package_parse, up_reader_parse

GOALS = {
    "humanoid": ["item_at(cup,shelf)"],
    "household": ["item_at(red_cup,user)"],
    "warehouse": ["tote_at(tote_1,station_1)"],
    "drone": ["inspected(tower), landed"],
    "blocksworld": ["on(a,b), on(b,c)"],
}
GOLDEN = ROOT / "tests" / "golden"


def requirements(text):
    return set(re.search(r"\(:requirements ([^)]*)\)", text).group(1).split())


@pytest.mark.parametrize("name", sorted(GOALS))
def test_golden_pddl(name, update_goldens):
    encoded = encode_task(task_for(name, *GOALS[name]))
    texts = {"domain.pddl": write_domain_pddl(encoded), "problem.pddl": write_problem_pddl(encoded)}
    folder = GOLDEN / name
    if update_goldens:
        folder.mkdir(parents=True, exist_ok=True)
        for file, text in texts.items():
            (folder / file).write_text(text)
    for file, text in texts.items():
        golden = (folder / file).read_text()
        strip = lambda t: [line.rstrip() for line in t.splitlines()]  # noqa: E731
        assert strip(text) == strip(golden), f"{name}/{file} differs; review --update-goldens"
    ours = pddl_package_parse(*texts.values())
    theirs = pddl_package_parse((folder / "domain.pddl").read_text(),
                                (folder / "problem.pddl").read_text())
    assert ours == theirs


@pytest.mark.parametrize("name", sorted(GOALS))
def test_written_pddl_parses_with_both_independent_readers(name, tmp_path):
    encoded = encode_task(task_for(name, *GOALS[name]))
    domain_text, problem_text = write_domain_pddl(encoded), write_problem_pddl(encoded)
    problem = up_reader_parse(domain_text, problem_text, tmp_path)
    assert {a.name for a in problem.actions} == {c.name for c in encoded.domain.capabilities}
    assert {f.name for f in problem.fluents} == {p.name for p in encoded.domain.predicates}
    dom, prob = pddl_package_parse(domain_text, problem_text)
    assert {a.name for a in dom.actions} == {c.name for c in encoded.domain.capabilities}
    assert {p.name for p in dom.predicates} == {p.name for p in encoded.domain.predicates}
    assert len(prob.init) == len(encoded.init) + (0 if encoded.unit_cost else 1)  # total-cost


def test_requirements_are_exact_and_minimal():
    plain = write_domain_pddl(encode_task(task_for("household", "item_at(red_cup,user)")))
    assert requirements(plain) == {":strips", ":typing"}
    negated = write_domain_pddl(encode_task(
        task_for("household", "not item_at(red_cup,coffee_table)")))
    assert requirements(negated) == {":strips", ":typing", ":negative-preconditions"}
    costs = write_domain_pddl(encode_task(task_for("warehouse", "tote_at(tote_1,station_1)")))
    assert requirements(costs) == {":strips", ":typing", ":equality", ":action-costs"}
    assert "(increase (total-cost) 2)" in costs
    staged = write_domain_pddl(encode_task(task_for("humanoid", "robot_at(door)", "said(hello)")))
    assert requirements(staged) == {":strips", ":typing", ":negative-preconditions", ":equality"}


def test_every_type_has_an_explicit_parent():
    text = write_domain_pddl(encode_task(task_for("warehouse", "tote_at(tote_1,station_1)")))
    types = text.split("(:types", 1)[1].split(")", 1)[0].strip().splitlines()
    assert types and all(re.fullmatch(r"\s*[a-z_-]+ - [a-z_-]+", t) for t in types)
    assert "shelf - location" in text


def test_writer_is_deterministic_and_never_enumerates_facts():
    a = write_problem_pddl(encode_task(task_for("humanoid", "item_at(cup,shelf)")))
    b = write_problem_pddl(encode_task(task_for("humanoid", "item_at(cup,shelf)")))
    assert a == b
    init = a.split("(:init", 1)[1].split("(:goal", 1)[0]
    assert init.count("(") == 8  # exactly the world's true facts


def test_value_objects_are_named_and_typed():
    encoded = encode_task(task_for("household", "spoken(hello there)", "waited(10)"))
    assert ("v10", "float") in encoded.objects or any(
        c.name == "v10" and c.type == "float" for c in encoded.domain.constants)
    assert encoded.names.label("hello_there") == "hello there"
    assert "hello_there - text" in write_domain_pddl(encoded)  # a constant of stage 1


@pytest.mark.parametrize("domain_dir", sorted(p.name for p in IPC.iterdir() if p.is_dir()
                                              and p.name != "elevators-sat08-strips"))
def test_ipc_domains_and_problems_read_and_write_back(domain_dir, tmp_path):
    from lingua_pddl.task import make_task

    folder = IPC / domain_dir
    domain = load_pddl_domain(folder / "domain.pddl")
    problem_file = sorted(p for p in folder.glob("*.pddl") if p.name != "domain.pddl")[0]
    world = load_pddl_problem(problem_file, domain)
    assert world.goals
    encoded = encode_task(make_task(domain, world.model_copy(update={"goals": ()}), world.goals))
    up_problem = up_reader_parse(write_domain_pddl(encoded), write_problem_pddl(encoded), tmp_path)
    assert len(up_problem.actions) == len(domain.capabilities)
    assert len(up_problem.goals) in (1, len(world.goals[0]))


def test_action_costs_given_by_static_functions_are_read():
    domain = load_pddl_domain(IPC / "elevators-sat08-strips" / "domain.pddl")
    assert {f.name for f in domain.functions} >= {"travel-slow", "travel-fast"}
    move = domain.capability("move-up-slow")
    assert move is not None and move.cost_expr is not None
    assert [t.predicate for t in move.cost_expr.terms] == ["travel-slow"]
    assert not domain.is_conjunctive


def test_numeric_fluents_beyond_static_costs_are_refused_clearly():
    with pytest.raises(PddlSyntaxError) as err:
        read_domain_pddl("(define (domain d) (:functions (fuel) - number) (:predicates (p))\n"
                         "(:action a :parameters () :precondition (> (fuel) 1)\n"
                         ":effect (decrease (fuel) 1)))", "d.pddl")
    assert "line 2" in str(err.value) and "numeric comparison" in str(err.value)


@pytest.mark.parametrize(("text", "words"), [
    ("(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) "
     ":precondition (or (p ?x) (p ?y)) :effect (p ?x)))", ["line 1", "?y", "not declared"]),
    ("(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) "
     ":effect (increase (total-cost) (p ?x))))", ["line 1", "cost (p ...) is not supported"]),
    ("(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x) :effect (p ?x))",
     ["unclosed '('"]),
    ("(define (domain d) (:types a - (either b c)))", ["either"]),
    ("(define (domain d) (:predicates (p ?x - thing)))", ["undeclared type 'thing'"]),
    ("(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :effect (q ?x)))",
     ["undeclared predicate 'q'"]),
    ("(define (domain d) (:predicates (q)) (:derived (p) (q)))", ["undeclared predicate 'p'"]),
    ("(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) "
     ":effect (when (p ?x) (increase (total-cost) 1))))", ["cost inside forall or when"]),
])
def test_bad_pddl_gives_one_line_errors(text, words):
    with pytest.raises(CapabilityError) as err:
        read_domain_pddl(text, "bad.pddl")
    message = str(err.value)
    assert message.startswith("bad.pddl") and "\n" not in message
    for word in words:
        assert word in message, message


def test_problem_for_another_domain_is_refused():
    domain = load_domain("blocksworld").domain
    with pytest.raises(CapabilityError, match="not 'blocks'"):
        read_problem_pddl("(define (problem p) (:domain gripper) (:objects a) (:init) "
                          "(:goal (and)))", domain)


def test_comments_case_and_negative_init_are_read():
    domain = read_domain_pddl("""; a comment
    (define (domain D) (:requirements :strips :negative-preconditions)
      (:predicates (P ?x) (Q))
      (:action A :parameters (?x) :precondition (and (not (P ?x)) (Q)) :effect (P ?x)))""")
    world = read_problem_pddl("(define (problem X) (:domain d) (:objects O1) "
                              "(:init (Q) (not (P o1))) (:goal (P O1)))", domain)
    assert domain.capability("a").negative_preconditions[0].predicate == "p"
    assert [str(f) for f in world.facts] == ["q"]
    assert str(world.goals[0][0]) == "p(o1)"


def test_all_bundled_domains_have_goldens():
    assert sorted(GOALS) == bundled_domains()


ROUND_TRIP = [("humanoid", ["item_at(cup,shelf)"]), ("household", ["item_at(red_cup,user)"]),
              ("warehouse", ["tote_at(tote_1,station_1), tote_at(tote_2,station_2)"]),
              ("drone", ["inspected(tower), landed"]), ("humanoid", ["said(hi)"]),
              ("humanoid", ["holding(phone)"])]


@pytest.mark.parametrize(("name", "goals"), ROUND_TRIP)
def test_round_trip_keeps_solvability_and_optimal_length(name, goals):
    from lingua_pddl.pipeline import find_plan
    from lingua_pddl.task import make_task

    task = task_for(name, *goals)
    encoded = encode_task(task)
    domain = read_domain_pddl(write_domain_pddl(encoded))
    world = read_problem_pddl(write_problem_pddl(encoded), domain)
    again = make_task(domain, world.model_copy(update={"goals": ()}), world.goals)
    first = find_plan(task, optimal=True)
    second = find_plan(again, optimal=True)
    assert first.status == second.status
    assert len(first.steps) == len(second.steps)
    assert first.cost == second.cost


@pytest.mark.parametrize(("name", "goals"), ROUND_TRIP[:4])
def test_round_trip_through_unified_planning_keeps_the_optimal_length(name, goals, tmp_path):
    import warnings

    from unified_planning.shortcuts import OneshotPlanner

    from lingua_pddl.pipeline import find_plan

    task = task_for(name, *goals)
    encoded = encode_task(task)
    problem = up_reader_parse(write_domain_pddl(encoded), write_problem_pddl(encoded), tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with OneshotPlanner(name="fast-downward-opt") as planner:
            up_plan = planner.solve(problem).plan
    assert len(up_plan.actions) == len(find_plan(task, optimal=True).steps)


from hypothesis import HealthCheck, given, settings  # noqa: E402

from .strategies import small_tasks  # noqa: E402


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_tasks())
def test_random_domains_write_pddl_both_readers_accept(case):
    from hypothesis import assume

    from lingua_pddl.errors import CapabilityError
    from lingua_pddl.task import make_task

    domain, world, stages = case
    try:
        task = make_task(domain, world, stages)
    except CapabilityError:
        assume(False)
    encoded = encode_task(task)
    domain_text, problem_text = write_domain_pddl(encoded), write_problem_pddl(encoded)
    dom, _ = pddl_package_parse(domain_text, problem_text)
    assert {a.name for a in dom.actions} == {c.name for c in encoded.domain.capabilities}
    assert {p.name for p in dom.predicates} == {p.name for p in encoded.domain.predicates}
    if len(stages) == 1:  # stage checkpoints use the reserved lingua- prefix, refused on input
        ours = read_domain_pddl(domain_text)
        assert [c.name for c in ours.capabilities] == [c.name for c in domain.capabilities]
