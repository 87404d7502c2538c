"""Prohibitions: their syntax, their check against a domain, the planner obeying them, the
validator and the executor refusing what they forbid, and an unsolvable task that says why."""

import json
import textwrap

import pytest

from lingua_pddl import cli
from lingua_pddl.constraints import (
    NO_CONSTRAINTS,
    StepPattern,
    check_constraints,
    parse_constraints,
    parse_step_pattern,
)
from lingua_pddl.errors import CapabilityError
from lingua_pddl.executors import ExecutionStatus, SimulatedExecutor, execute_plan
from lingua_pddl.facts import Literal, parse_goal, parse_literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan, validate_task_plan
from lingua_pddl.plan import Step
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.validation import ValidationReason

# A courier with two ways from the depot to the shop: through the bridge or through the park.
COURIER = textwrap.dedent("""\
    name: courier
    types:
      spot: {parent: object}
      parcel: {parent: object}
    predicates:
      at: {args: [spot]}
      road: {args: [spot, spot]}
      parcel_at: {args: [parcel, spot]}
      carrying: {args: [parcel]}
      free_hands: {}
      horn_sounded: {}
    capabilities:
      - name: drive
        parameters: {to: spot, from: {type: spot, planning_only: true}}
        preconditions: [at(from), "road(from, to)"]
        effects: [at(to), not at(from)]
      - name: load
        parameters: {parcel: parcel, where: {type: spot, planning_only: true}}
        preconditions: [at(where), "parcel_at(parcel, where)", free_hands]
        effects: [carrying(parcel), not free_hands, "not parcel_at(parcel, where)"]
      - name: unload
        parameters: {parcel: parcel, where: {type: spot, planning_only: true}}
        preconditions: [at(where), carrying(parcel)]
        effects: ["parcel_at(parcel, where)", free_hands, not carrying(parcel)]
      - name: honk
        parameters: {volume: {type: int, min: 1, max: 10, default: 5}}
        effects: [horn_sounded]
    world:
      objects: {depot: spot, bridge: spot, park: spot, shop: spot, box: parcel, bag: parcel}
      facts: [at(depot), free_hands, "parcel_at(box, depot)", "parcel_at(bag, depot)",
              "road(depot, bridge)", "road(bridge, shop)", "road(depot, park)",
              "road(park, shop)", "road(bridge, depot)", "road(shop, bridge)",
              "road(park, depot)", "road(shop, park)"]
    """)


@pytest.fixture(scope="module")
def courier(tmp_path_factory):
    path = tmp_path_factory.mktemp("courier") / "courier.yaml"
    path.write_text(COURIER)
    return load_domain(path)


def task(bundle, *goals, avoid=(), never=()):
    return make_task(bundle.domain, bundle.world, tuple(parse_goal(g) for g in goals),
                     constraints=parse_constraints(avoid, never))


def places(steps):
    return [s.args["to"] for s in steps if s.capability == "drive"]


# -- the syntax ---------------------------------------------------------------------------------


@pytest.mark.parametrize(("text", "expected"), [
    ("drive", StepPattern("drive")),
    ("drive(to=bridge)", StepPattern("drive", (("to", "bridge"),))),
    (" load ( parcel = box , where = depot ) ", StepPattern(
        "load", (("parcel", "box"), ("where", "depot")))),
    ("say(message='hi, there')", StepPattern("say", (("message", "hi, there"),))),
])
def test_step_patterns_read(text, expected):
    assert parse_step_pattern(text) == expected


@pytest.mark.parametrize("text", ["", "drive(to=)", "drive(to=bridge, park)", "1drive"])
def test_bad_step_patterns_are_refused(text):
    with pytest.raises(CapabilityError):
        parse_step_pattern(text)


def test_positional_arguments_are_the_robots_parameters_in_order(courier):
    checked = check_constraints(courier.domain, courier.world,
                                parse_constraints(avoid=["drive(bridge)"]))
    assert checked.avoid == (StepPattern("drive", (("to", "bridge"),)),)
    assert str(checked.avoid[0]) == "drive(to=bridge)"


@pytest.mark.parametrize(("avoid", "never", "words"), [
    (["drve(to=bridge)"], [], "did you mean 'drive'"),
    (["drive(where=bridge)"], [], "no parameter 'where'"),
    (["drive(to=brige)"], [], "did you mean 'bridge'"),
    (["drive(to=box)"], [], "not an object of type spot"),
    (["honk(volume=11)"], [], "volume"),
    ([], ["carying(box)"], "did you mean 'carrying'"),
    ([], ["carrying(shop)"], "wants a parcel"),
])
def test_constraints_are_checked_against_the_domain(courier, avoid, never, words):
    with pytest.raises(CapabilityError, match=words):
        check_constraints(courier.domain, courier.world, parse_constraints(avoid, never))


def test_values_are_canonical_and_json_reads_back(courier):
    checked = check_constraints(courier.domain, courier.world, parse_constraints(
        avoid=["honk(volume=7.0)", "drive(to=Park)"], never=["not free_hands"]))
    assert checked.to_json() == {"avoid": ["honk(volume=7)", "drive(to=park)"],
                                 "never": ["not free_hands"]}
    again = parse_constraints(**checked.to_json())
    assert check_constraints(courier.domain, courier.world, again) == checked


# -- the planner obeys them ---------------------------------------------------------------------


@pytest.mark.parametrize("planner", ["pyperplan", pytest.param(
    "fast-downward", marks=pytest.mark.planner("fast-downward"))])
def test_a_fact_never_to_become_true_takes_the_other_way(courier, planner):
    free = find_plan(task(courier, "parcel_at(box, shop)"), planner=planner, optimal=True)
    assert free.planned
    for avoided in ("bridge", "park"):
        result = find_plan(task(courier, "parcel_at(box, shop)", never=[f"at({avoided})"]),
                           planner=planner, optimal=True)
        assert result.planned, result.reason
        assert avoided not in places(result.steps) and places(result.steps)[-1] == "shop"
        assert len(result.steps) == len(free.steps)  # still the shortest plan that keeps it


@pytest.mark.parametrize("planner", ["pyperplan", pytest.param(
    "fast-downward", marks=pytest.mark.planner("fast-downward"))])
def test_a_step_to_avoid_is_never_taken(courier, planner):
    result = find_plan(task(courier, "at(shop)", avoid=["drive(to=bridge)"]), planner=planner)
    assert result.planned and places(result.steps) == ["park", "shop"]
    # Only that binding: driving on is allowed, the load of the other parcel too.
    result = find_plan(task(courier, "carrying(bag)", avoid=["load(parcel=box)"]),
                       planner=planner)
    assert result.planned and [str(s) for s in result.steps] == ["load(parcel=bag)"]


def test_a_bare_capability_is_removed(courier):
    encoded = encode_task(task(courier, "at(shop)", avoid=["honk"]))
    assert encoded.domain.capability("honk") is None
    assert encoded.domain.capability("drive") is not None


def test_a_value_the_planner_does_not_choose_matches_by_its_default(courier):
    # honk's volume is sent to the robot, not planned: a planned honk carries the default 5.
    assert not find_plan(task(courier, "horn_sounded", avoid=["honk(volume=5)"])).planned
    assert find_plan(task(courier, "horn_sounded", avoid=["honk(volume=9)"])).planned


def test_a_fact_to_keep_forbids_what_makes_it_false(courier):
    result = find_plan(task(courier, "carrying(box)", never=["not free_hands"]))
    assert result.status is PlanStatus.UNSOLVABLE
    assert "never not free_hands" in result.reason and "load" in result.reason


def test_unsolvable_says_which_prohibition_and_what_the_plan_would_do(courier):
    result = find_plan(task(courier, "at(shop)", never=["at(bridge)", "at(park)"]))
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.reason.startswith("no plan keeps to never at(bridge); never at(park)")
    assert "drive" in result.reason and "must never happen" in result.reason


def test_a_goal_that_is_itself_forbidden_is_unsolvable(courier):
    result = find_plan(task(courier, "carrying(box)", never=["carrying(box)"]))
    assert result.status is PlanStatus.UNSOLVABLE


def test_prohibitions_alone_are_a_plan_of_zero_steps(courier):
    result = find_plan(task(courier, never=["carrying(box)"]))
    assert result.planned and result.steps == ()
    assert result.reason == "nothing to do: never carrying(box)"
    with pytest.raises(CapabilityError, match="no goal"):
        find_plan(task(courier))


def test_a_large_world_keeps_them_in_every_sub_world(courier):
    # 60 more spots and parcels: worlds of 40 objects or more are planned on growing
    # sub-worlds nearest to the goal (relevance.py); the bridge is nearest of all.
    from lingua_pddl.world import WorldObject

    extra = [WorldObject(name=f"lot_{i}", type="spot") for i in range(30)]
    extra += [WorldObject(name=f"crate_{i}", type="parcel") for i in range(30)]
    facts = [parse_literal(f"road(lot_{i}, depot)").atom for i in range(30)]
    facts += [parse_literal(f"parcel_at(crate_{i}, lot_{i})").atom for i in range(30)]
    world = courier.world.model_copy(update={
        "objects": (*courier.world.objects, *extra),
        "facts": (*courier.world.facts, *facts)})
    t = make_task(courier.domain, world, (parse_goal("parcel_at(box, shop)"),),
                  constraints=parse_constraints(never=["at(bridge)"]))
    result = find_plan(t, planner="pyperplan", timeout=60)
    assert result.planned and result.stats["world_objects"] >= 40
    assert "bridge" not in places(result.steps) and "park" in places(result.steps)


# -- the validator and the executor -------------------------------------------------------------


def test_the_validator_names_the_step_that_breaks_one(courier):
    planned = task(courier, "at(shop)")
    steps = [Step(capability="drive", args={"to": "bridge"}),
             Step(capability="drive", args={"to": "shop"})]
    assert validate_task_plan(planned, steps).valid
    forbidden = task(courier, "at(shop)", never=["at(bridge)"])
    report = validate_task_plan(forbidden, steps)
    assert not report.valid and report.reason is ValidationReason.CONSTRAINT_VIOLATED
    assert report.failed_step == 1 and "at(bridge) true" in report.message
    avoided = task(courier, "at(shop)", avoid=["drive(to=shop)"])
    report = validate_task_plan(avoided, steps)
    assert report.failed_step == 2 and "avoided (drive(to=shop))" in report.message


def test_a_replanned_run_keeps_them(courier):
    t = task(courier, "parcel_at(box, shop)", never=["at(bridge)"])
    result = find_plan(t, optimal=True)
    executor = SimulatedExecutor(fail_first={"drive": 1})
    report = execute_plan(t, result.steps, executor)
    assert report.status is ExecutionStatus.COMPLETED
    visited = [e.args.get("to") for e in report.events if e.capability == "drive"]
    assert "bridge" not in visited


def test_a_step_that_breaks_one_never_starts(courier):
    t = task(courier, "at(shop)", never=["at(bridge)"])
    steps = (Step(capability="drive", args={"to": "bridge"}),
             Step(capability="drive", args={"to": "shop"}))
    report = execute_plan(t, steps, SimulatedExecutor())
    started = [e for e in report.events if e.kind.value == "step_started"]
    assert all(e.args.get("to") != "bridge" for e in started)
    assert report.status is ExecutionStatus.COMPLETED  # replanned through the park
    failed = [e for e in report.events if e.kind.value == "step_failed"]
    assert failed and "not started" in failed[0].error


def test_export_writes_them_into_the_pddl(courier, tmp_path):
    from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl

    encoded = encode_task(task(courier, "at(shop)", never=["at(bridge)"]))
    domain, problem = write_domain_pddl(encoded), write_problem_pddl(encoded)
    assert "(not (lingua-avoid-1 ?to))" in domain
    assert "(lingua-avoid-1 bridge)" in problem


def test_no_constraints_encode_as_before(courier):
    plain = encode_task(make_task(courier.domain, courier.world, (parse_goal("at(shop)"),)))
    same = encode_task(task(courier, "at(shop)"))
    assert plain.domain == same.domain and plain.init == same.init
    assert task(courier, "at(shop)").constraints is NO_CONSTRAINTS or not task(
        courier, "at(shop)").constraints


# -- the command line ---------------------------------------------------------------------------


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_goal_with_never_and_avoid(capsys):
    code, out, _ = run(capsys, "plan", "--domain", "household", "--goal",
                       "item_at(red_cup,user)", "--never", "robot_at(kitchen)", "--avoid",
                       "look_at(object=white_cup)", "--json")
    obj = json.loads(out)
    assert code == 0 and obj["status"] == "planned"
    assert obj["constraints"] == {"avoid": ["look_at(object=white_cup)"],
                                  "never": ["robot_at(kitchen)"]}
    code, out, _ = run(capsys, "plan", "--domain", "household", "--goal",
                       "item_at(red_cup,user)", "--avoid", "pick_up", "--json")
    obj = json.loads(out)
    assert code == 10 and obj["status"] == "unsolvable" and "avoid pick_up" in obj["reason"]


def test_bad_constraints_are_one_line_and_exit_2(capsys):
    code, out, err = run(capsys, "plan", "--domain", "humanoid", "--goal", "holding(cup)",
                         "--avoid", "pick_up(cup)")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "did you mean 'pick_up_object'" in err
    code, _, err = run(capsys, "plan", "go to the table", "--domain", "humanoid", "--never",
                       "holding(cupp)")
    assert code == 2 and "did you mean 'cup'" in err


def test_validate_checks_them(capsys, tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([{"capability": "stabilize_robot", "args": {}},
                                {"capability": "navigate_to_location",
                                 "args": {"location_name": "table"}}]))
    code, out, _ = run(capsys, "validate", "--domain", "humanoid", "--goal", "robot_at(table)",
                       str(plan), "--json")
    assert code == 0 and json.loads(out)["valid"]
    code, out, _ = run(capsys, "validate", "--domain", "humanoid", "--goal", "robot_at(table)",
                       "--never", "robot_at(table)", str(plan), "--json")
    obj = json.loads(out)
    assert code == 10 and obj["reason"] == "constraint_violated" and obj["failed_step"] == 2


def test_a_literal_never_reads_as_the_output_prints_it():
    assert parse_literal("not hand_empty") == Literal(parse_literal("hand_empty").atom, False)


# -- prohibitions until a stage ("don't come back until ...") ----------------------------------


def test_until_stage_reads_prints_and_checks():
    c = parse_constraints(never=["carrying(box) until stage 1", "at(park)"])
    assert [str(lit) for lit in c.never] == ["at(park)"]
    assert [(str(lit), k) for lit, k in c.until] == [("carrying(box)", 1)]
    assert c.to_json()["never"] == ["at(park)", "carrying(box) until stage 1"]
    assert c.describe() == "never at(park); never carrying(box) until stage 1"
    assert parse_constraints(never=c.to_json()["never"]) == c
    with pytest.raises(CapabilityError, match="stages count from 1"):
        parse_constraints(never=["carrying(box) until stage 0"])


def test_one_until_the_last_stage_holds_along_the_whole_plan(courier):
    t = task(courier, "at(park)", "at(shop)", never=["at(bridge) until stage 2"])
    assert [str(lit) for lit in t.constraints.never] == ["at(bridge)"]
    assert t.constraints.until == ()


@pytest.mark.parametrize("planner", ["pyperplan", pytest.param(
    "fast-downward", marks=pytest.mark.planner("fast-downward"))])
def test_a_fact_forbidden_until_a_stage_waits_for_it(courier, planner):
    """Load the box only once at the shop: drive there empty, back, and there again."""
    goals = ("at(shop)", "parcel_at(box, shop)")
    free = find_plan(task(courier, *goals), planner=planner, optimal=True)
    assert free.planned and free.steps[0].capability == "load"
    result = find_plan(task(courier, *goals, never=["carrying(box) until stage 1"]),
                       planner=planner, optimal=True)
    assert result.planned, result.reason
    names = [s.capability for s in result.steps]
    first_load = names.index("load")
    assert "shop" in places(result.steps[:first_load])  # stage 1 reached before it
    assert len(result.steps) > len(free.steps)
    # Forbidden along the whole plan, the goal cannot be reached.
    assert not find_plan(task(courier, *goals, never=["carrying(box)"]), planner=planner).planned


def test_the_validator_and_the_executor_keep_it_until_the_stage(courier):
    t = task(courier, "at(shop)", "parcel_at(box, shop)", never=["carrying(box) until stage 1"])
    early = [Step(capability="load", args={"parcel": "box"}),
             Step(capability="drive", args={"to": "bridge"}),
             Step(capability="drive", args={"to": "shop"}),
             Step(capability="unload", args={"parcel": "box"})]
    report = validate_task_plan(t, early)
    assert not report.valid and report.reason is ValidationReason.CONSTRAINT_VIOLATED
    assert report.failed_step == 1 and "before goal stage 1 is reached" in report.message
    late = [Step(capability="drive", args={"to": "bridge"}),
            Step(capability="drive", args={"to": "shop"}),
            Step(capability="drive", args={"to": "bridge"}),
            Step(capability="drive", args={"to": "depot"}),
            Step(capability="load", args={"parcel": "box"}),
            Step(capability="drive", args={"to": "bridge"}),
            Step(capability="drive", args={"to": "shop"}),
            Step(capability="unload", args={"parcel": "box"})]
    assert validate_task_plan(t, late).valid
    # The executor refuses the early load, replans, and loads only after the shop.
    run = execute_plan(t, tuple(early), SimulatedExecutor())
    assert run.status is ExecutionStatus.COMPLETED
    started = [e for e in run.events if e.kind.value == "step_started"]
    loads = [k for k, e in enumerate(started) if e.capability == "load"]
    assert loads and any(e.args.get("to") == "shop" for e in started[:loads[0]])


def test_a_replan_after_the_stage_is_free_of_it(courier):
    t = task(courier, "at(shop)", "parcel_at(box, shop)", never=["carrying(box) until stage 1"])
    assert t.constraints.after(1).until == () and t.constraints.after(0) == t.constraints
    assert t.constraints.after(1).lasting(1) == NO_CONSTRAINTS


def test_the_words_say_not_until(courier):
    from lingua_pddl.pipeline import plan_from_text

    result = plan_from_text("don't pick up the box until you are at the shop",
                            courier.domain, courier.world)
    assert result.plan.planned, result.spec.reason
    assert [[str(lit) for lit in stage] for stage in result.spec.stages] == [
        ["at(shop)"], ["carrying(box)"]]
    assert result.task.constraints.to_json()["never"] == ["carrying(box) until stage 1"]
    names = [s.capability for s in result.plan.steps]
    assert names.index("load") > names.index("drive")
