"""The new-domain development set (two robots a new user wrote from the README, 40
instructions each), judged in process the way its own judge does: the status, and for planned
cases a plan that is valid, reaches every expected stage in order and ends with the last
stage true. It must never be tuned case by case (benchmarks/data/newdomains/README.md)."""

import json
import re

import pytest

from lingua_pddl.facts import Atom, Literal, parse_literal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import plan_from_text
from lingua_pddl.plan import Step
from lingua_pddl.validation import validate_plan
from lingua_pddl.world import world_objects

from ..conftest import ROOT

DATA = ROOT / "benchmarks" / "data" / "newdomains"
CASES = [json.loads(line) for name in ("greenhouse", "store")
         for line in (DATA / f"{name}_cases.jsonl").read_text().splitlines() if line.strip()]
_BUNDLES: dict = {}


def bundle(name):
    if name not in _BUNDLES:
        _BUNDLES[name] = load_domain(DATA / f"{name}.yaml")
    return _BUNDLES[name]


def norm(text):
    """Text values compare without case, quotes and final punctuation."""
    return re.sub(r"[\"'.!?]+$", "", str(text).strip().strip("\"'")).lower()


def text_args(domain, lit):
    pred = domain.predicate(lit.atom.predicate)
    args = tuple(norm(a) if t == "text" else a for a, t in zip(lit.atom.args, pred.args))
    return Literal(Atom(lit.atom.predicate, args), lit.positive)


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_new_domain_case(case):
    b = bundle(case["domain"])
    outcome = plan_from_text(case["text"], b.domain, b.world, timeout=60)
    assert outcome.status == case["status"], (outcome.spec.reason,
                                              outcome.plan.reason if outcome.plan else None)
    if case["status"] != "planned":
        return
    domain = b.domain
    steps = []
    for s in outcome.plan.steps:
        cap = domain.capability(s.capability)
        args = {k: norm(v) if cap.param(k).type == "text" and not cap.param(k).choices else v
                for k, v in s.args.items()}
        steps.append(Step(capability=s.capability, args=args))
    stages = tuple(tuple(text_args(domain, parse_literal(f)) for f in stage)
                   for stage in case["stages"])
    report = validate_plan(domain, world_objects(domain, b.world), b.world.facts, steps, stages)
    assert report.valid, report.message
    final = report.states[-1]
    for lit in stages[-1]:
        assert (lit.atom in final) == lit.positive, f"{lit} does not hold at the end"


MORE = ROOT / "benchmarks" / "data" / "moredomains"


@pytest.mark.parametrize("name", sorted(p.stem for p in MORE.glob("*.yaml")))
def test_more_domains_stay_understood(name):
    """The 13 domains written by other sessions and used in development: a floor on each
    one's accuracy, so that a change that helps one robot cannot quietly break another."""
    b = load_domain(MORE / f"{name}.yaml")
    cases = [json.loads(line) for line in (MORE / f"{name}_cases.jsonl").read_text()
             .splitlines() if line.strip()]
    good = 0
    for case in cases:
        outcome = plan_from_text(case["text"], b.domain, b.world, timeout=60)
        if outcome.status != case["status"]:
            continue
        if case["status"] == "planned":
            stages = tuple(tuple(text_args(b.domain, parse_literal(f)) for f in stage)
                           for stage in case["stages"])
            steps = [Step(capability=s.capability, args={
                k: norm(v) if b.domain.capability(s.capability).param(k).type == "text"
                and not b.domain.capability(s.capability).param(k).choices else v
                for k, v in s.args.items()}) for s in outcome.plan.steps]
            report = validate_plan(b.domain, world_objects(b.domain, b.world), b.world.facts,
                                   steps, stages)
            if not report.valid or any((lit.atom in report.states[-1]) != lit.positive
                                       for lit in stages[-1]):
                continue
        good += 1
    assert good / len(cases) >= 0.8, f"{name}: {good}/{len(cases)}"
