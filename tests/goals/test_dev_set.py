"""The dev instructions and dialogues, judged in process the way the benchmark judges them."""

import json

import pytest

from lingua_pddl.facts import parse_literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan, plan_from_text
from lingua_pddl.task import make_task
from lingua_pddl.validation import validate_plan
from lingua_pddl.world import world_objects

from ..conftest import ROOT

DATA = ROOT / "benchmarks" / "data"
CASES = [json.loads(line) for line in (DATA / "dev_instructions.jsonl").read_text().splitlines()
         if line.strip()]
DIALOGUES = [json.loads(line) for line in
             (DATA / "dev_dialogues.jsonl").read_text().splitlines() if line.strip()]


def lower_text(steps):
    from lingua_pddl.plan import Step

    return [Step(capability=s.capability, args={k: v.lower() if k in ("message", "text") else v
                                                for k, v in s.args.items()}) for s in steps]


def judge(domain, world, outcome, case):
    assert outcome.status == "planned", outcome.spec.reason or outcome.plan.reason
    goals = tuple(tuple(parse_literal(f) for f in st) for st in case["stages"])
    steps = lower_text(outcome.plan.steps)
    report = validate_plan(domain, world_objects(domain, world), world.facts, steps, goals)
    assert report.valid, report.message
    best = find_plan(make_task(domain, world, goals), optimal=True)
    assert len(steps) == len(best.steps)
    for cap, want in case.get("args", []):
        assert any(s.capability == cap and all(
            str(s.args.get(k)) == str(v) or s.args.get(k) == v for k, v in want.items())
            for s in steps)


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_dev_instruction(case):
    bundle = load_domain(case["domain"])
    outcome = plan_from_text(case["text"], bundle.domain, bundle.world, optimal_first=1.0)
    if case["status"] == "planned":
        judge(bundle.domain, bundle.world, outcome, case)
    elif case["status"] == "infeasible":
        assert outcome.status in ("not_understood", "unsolvable")
    elif case["status"] == "ambiguous":
        candidates = {c for a in outcome.spec.ambiguous for c in a.candidates}
        assert outcome.status == "ambiguous" and set(case["candidates"]) <= candidates
    else:
        assert outcome.status == case["status"]


@pytest.mark.parametrize("case", DIALOGUES, ids=[c["id"] for c in DIALOGUES])
def test_dev_dialogue(case, capsys, monkeypatch):
    import io

    from lingua_pddl import cli

    monkeypatch.setattr("sys.stdin", io.StringIO("\n".join(case["turns"]) + "\n"))
    assert cli.main(["chat", "--domain", case["domain"], "--json"]) == 0
    objs = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(objs) == len(case["turns"])
    bundle = load_domain(case["domain"])
    world = bundle.world
    from lingua_pddl.plan import Step

    for obj in objs[:-1]:
        steps = [Step(capability=s["capability"], args=s["args"]) for s in obj["steps"]]
        report = validate_plan(bundle.domain, world_objects(bundle.domain, world), world.facts,
                               steps)
        assert report.valid
        world = world.with_facts(report.states[-1])
    from lingua_pddl.pipeline import InstructionResult, PlanResult
    from lingua_pddl.planners.base import PlanStatus

    last = objs[-1]
    steps = tuple(Step(capability=s["capability"], args=s["args"]) for s in last["steps"])
    outcome = InstructionResult(spec=None, plan=PlanResult(status=PlanStatus.PLANNED,
                                                           steps=steps))
    judge(bundle.domain, world, outcome, case)
