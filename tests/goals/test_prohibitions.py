"""Prohibitions read from the words: never planned as the request, kept as constraints the
planner obeys, through the library, `plan`, `chat` and the HTTP API (the ROS planning node in
tests/ros/test_nodes.py). Sentences written for the bundled domains and the workshop robot."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from lingua_pddl import cli
from lingua_pddl.goals import DialogueContext, GoalStatus, RulesReader
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import plan_from_text

WORKSHOP = Path(__file__).with_name("workshop.yaml")


@pytest.fixture(scope="module")
def bundles():
    out = {name: load_domain(name) for name in ("humanoid", "household")}
    out["workshop"] = load_domain(WORKSHOP)
    return out


def read(bundles, domain, text):
    b = bundles[domain]
    return RulesReader(b.domain, b.world).read(text, DialogueContext(world=b.world))


def never(spec):
    return sorted(str(lit) for lit in spec.constraints.never)


def stages(spec):
    return [[str(lit) for lit in stage] for stage in spec.stages]


@pytest.mark.parametrize(("domain", "text", "forbidden"), [
    ("humanoid", "don't pick up the bottle", ["holding(bottle)"]),
    ("humanoid", "do not go to the kitchen", ["robot_at(kitchen)"]),
    ("humanoid", "please do not say hello", ["said(hello)"]),
    ("humanoid", "never wave", ["waved"]),
    ("humanoid", "Don't you ever touch the phone!", ["holding(phone)"]),
    ("humanoid", "stay away from the window", ["robot_at(window)"]),
    ("workshop", "don't switch off the saw", ["not running(saw)"]),
    ("workshop", "do not unlock the cabinet", ["not locked(steel_cabinet)"]),
    ("workshop", "never leave the cabinet unlocked", ["not locked(steel_cabinet)"]),
])
def test_a_prohibition_alone_is_nothing_to_do(bundles, domain, text, forbidden):
    spec = read(bundles, domain, text)
    assert spec.status is GoalStatus.PLANNED and spec.stages == ()
    assert never(spec) == forbidden
    assert spec.reason.startswith("nothing to do: never")


@pytest.mark.parametrize(("domain", "text", "goal", "forbidden"), [
    ("humanoid", "go to the kitchen but don't touch the cup", [["robot_at(kitchen)"]],
     ["holding(cup)"]),
    ("humanoid", "bring the cup to the shelf without going to the door",
     [["item_at(cup,shelf)"]], ["robot_at(door)"]),
    ("workshop", "fetch the hammer, and don't go near bench 1", [["holding(hammer)"]],
     ["robot_at(bench_1)"]),
    ("workshop", "vacuum the benches except bench 2", [["not dusty(bench_1)"]],
     ["not dusty(bench_2)"]),
    ("workshop", "give both wrenches to Sam but not the red one", [["given(wrench_2,sam)"]],
     ["given(wrench_1,sam)"]),
    ("workshop", "keep the saw running while you fetch the hammer", [["holding(hammer)"]],
     ["not running(saw)"]),
])
def test_a_prohibition_with_requests_is_a_constraint(bundles, domain, text, goal, forbidden):
    spec = read(bundles, domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == goal and never(spec) == forbidden


def test_an_ambiguous_prohibition_forbids_every_candidate(bundles):
    spec = read(bundles, "household", "don't touch the cup")
    assert never(spec) == ["holding(red_cup)", "holding(white_cup)"]


def test_a_prohibition_that_is_not_understood_is_never_dropped(bundles):
    for text in ("go to the kitchen but don't florp the cup", "don't wibble"):
        spec = read(bundles, "humanoid", text)
        assert spec.status is GoalStatus.NOT_UNDERSTOOD, stages(spec)


def test_unread_negations_are_words_to_account_for(bundles):
    # "not" is no filler: a reading that cannot place it is a question, not the request
    spec = read(bundles, "humanoid", "pick up the cup not the bottle")
    assert spec.status is not GoalStatus.PLANNED or "bottle" not in str(stages(spec))


@pytest.mark.parametrize(("domain", "text"), [
    ("humanoid", "don't pick up the bottle"),
    ("humanoid", "go to the table but do not pick up the bottle"),
    ("humanoid", "bring the cup to the shelf without going to the table"),
    ("household", "bring me the red cup, but don't look at the white cup"),
])
def test_the_plan_never_does_what_was_forbidden(bundles, domain, text):
    b = bundles[domain]
    outcome = plan_from_text(text, b.domain, b.world, planner="pyperplan", timeout=30)
    forbidden = {lit.atom for lit in outcome.task.constraints.never if lit.positive}
    assert forbidden
    if outcome.plan.planned:
        for state in outcome.plan.validation.states[1:]:
            assert not forbidden & state - set(b.world.facts)
    else:
        assert outcome.status == "unsolvable" and "no plan keeps to" in outcome.plan.reason


def test_a_goal_that_needs_what_is_forbidden_is_unsolvable_with_the_reason(bundles):
    b = bundles["humanoid"]
    outcome = plan_from_text("pick up the bottle without going to the table", b.domain,
                             b.world, timeout=30)
    assert outcome.status == "unsolvable"
    assert outcome.plan.reason.startswith("no plan keeps to never robot_at(table)")


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_json_shows_the_constraints_and_no_steps(capsys):
    code, out, _ = run(capsys, "plan", "don't pick up the bottle", "--domain", "humanoid",
                       "--json")
    obj = json.loads(out)
    assert code == 0 and obj["status"] == "planned" and obj["steps"] == []
    assert obj["constraints"] == {"avoid": [], "never": ["holding(bottle)"]}
    assert obj["reason"] == "nothing to do: never holding(bottle)"
    code, out, _ = run(capsys, "plan", "don't pick up the bottle", "--domain", "humanoid")
    assert code == 0 and "keeping to: never holding(bottle)" in out and "nothing to do" in out


def test_chat_keeps_the_prohibition_to_its_own_line():
    lines = "don't go to the kitchen\ngo to the kitchen\n"
    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "chat", "--domain",
                           "humanoid", "--json"], input=lines, capture_output=True, text=True,
                          timeout=120)
    first, second = (json.loads(line) for line in done.stdout.splitlines())
    assert first["status"] == "planned" and first["steps"] == []
    assert second["status"] == "planned" and second["constraints"]["never"] == []
    assert [s["capability"] for s in second["steps"]][-1] == "navigate_to_location"


def test_the_http_api_never_plans_the_negated_act():
    pytest.importorskip("fastapi", reason="the web extra is not installed")
    from tests.server.process import serve

    with serve("--domain", "humanoid", "--planner", "pyperplan") as server:
        status, obj = server.request("POST", "/api/plan", {"text": "do not wave"})
        assert status == 200 and obj["status"] == "planned" and obj["steps"] == []
        assert obj["constraints"]["never"] == ["waved"]
        status, obj = server.request("POST", "/api/plan",
                                     {"text": "go to the door, but don't wave"})
        assert "wave_hand" not in [s["capability"] for s in obj["steps"]]
        assert obj["constraints"]["never"] == ["waved"]
