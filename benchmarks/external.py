"""NL→PDDL sets (Planetarium, PlanBench, EAI) through an interpretation backend and our planner.

Goal-only mode, the project's native one: the ground-truth initial state (the PDDL problem) is
given and only the goal text is interpreted. Each row: interpret the text with the backend
(schema, repairs and all), plan for the goal with lingua-plan's planner, validate, and score it
with the set's own metric, reported beside the published figure:

- Planetarium: parseable (a goal that fits the domain), solvable (a plan was found), correct
  (our goal has exactly the ground-truth goal's facts; stricter than Planetarium's equivalence,
  which also accepts goals that differ only in facts the rest implies).
- PlanBench (Blocksworld): the plan is correct when it reaches the ground-truth goal from the
  ground-truth initial state (checked by our validator).
- EAI (VirtualHome, BEHAVIOR): goal-interpretation F1 of our goal facts against the ground truth.
  Their domains use forall/conditional effects that our planner does not read, so only their
  vocabulary (types, predicates, objects) is loaded and the planning half is not run: the metric
  does not need it. Tasks whose ground truth is action-only have no state goal and are skipped.

Without a model here, `--backend scripted` replays each row's ground-truth goal as the model's
reply: the score must then be (close to) 100%, which checks the harness and the planning half end
to end. With a model: `--backend ollama --model llama3.1` (or openai/anthropic/llamacpp with
--model/--base-url/--host), the comparison a user can reproduce.

Usage: python benchmarks/external.py [--backend B] [--model M] [--limit N] [--sets a,b]
Writes benchmarks/results/external.md.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from common import RESULTS, ROOT, machine

from lingua_pddl.domain import Domain
from lingua_pddl.errors import LinguaPddlError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.backend import get_backend, interpret_with_model
from lingua_pddl.goals.schema import spec_to_json
from lingua_pddl.goals.scripted import ScriptedGoalBackend
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.pddl_text import load_pddl_domain, load_pddl_problem
from lingua_pddl.pipeline import find_plan
from lingua_pddl.task import make_task
from lingua_pddl.validation import validate_plan
from lingua_pddl.world import World, world_objects

DATA = ROOT / "benchmarks" / "data" / "external"
PUBLISHED = {
    "planetarium": "GPT-4o (full translation): 96.1% parseable, 94.4% solvable, 24.8% correct",
    "planbench": "LLM as planner: GPT-4o 35.5%, Claude-3.5-Sonnet 54.8%, Claude-3-Opus 59.3%",
    "eai/virtualhome": "goal interpretation F1: Claude-3.5 Sonnet 33.0",
    "eai/behavior": "goal interpretation F1: Claude-3.5 Sonnet 82.7",
}


@dataclass
class Row:
    set: str
    id: str
    domain: Path
    problem: Path | str  # a file, or PDDL text
    text: str
    goal: list[tuple[str, ...]] | None = None  # None: the problem's own goal
    plan: bool = True  # run the planning half


@dataclass
class Score:
    rows: int = 0
    parseable: int = 0
    solvable: int = 0
    correct: int = 0
    f1: list[float] = field(default_factory=list)
    seconds: float = 0.0
    dropped: int = 0  # ill-typed initial facts left out


def planetarium(limit: int | None) -> Iterator[Row]:
    folder = DATA / "planetarium"
    with open(folder / "heldout_test_sample_200.jsonl") as f:
        rows = [json.loads(line) for line in f]
    for r in rows[:limit] if limit else rows:
        text = r["natural_language"]
        goal_text = text.split("Your goal is", 1)[1] if "Your goal is" in text else text
        yield Row(set="planetarium", id=str(r["id"]), domain=folder / f"domain_{r['domain']}.pddl",
                  problem=r["problem_pddl"], text="Your goal is" + goal_text)


def planbench(limit: int | None) -> Iterator[Row]:
    folder = DATA / "planbench"
    with open(folder / "planbench_bw600_goals.jsonl") as f:
        rows = [json.loads(line) for line in f]
    domain = folder / "llm_planning_analysis" / "instances" / "blocksworld" / \
        "generated_domain.pddl"
    for r in rows[:limit] if limit else rows:
        yield Row(set="planbench", id=f"{r['set']}/{r['instance_id']}", domain=domain,
                  problem=folder / r["problem_pddl_file"], text=f"My goal is to have that "
                  f"{r['nl_goal']}.", goal=[tuple(g) for g in r["gt_goal"]])


def eai(limit: int | None) -> Iterator[Row]:
    folder = DATA / "eai"
    with open(folder / "eai_goals.jsonl") as f:
        rows = [json.loads(line) for line in f]
    for env in ("virtualhome", "behavior"):
        chosen = [r for r in rows if r["env"] == env and r["gt_goal"]]
        for r in chosen[:limit] if limit else chosen:
            text = r["instruction"]
            if r.get("nl_goal_conditions"):
                text += " " + " ".join(r["nl_goal_conditions"])
            yield Row(set=f"eai/{env}", id=r["id"], domain=folder / r["domain_pddl_file"],
                      problem=folder / r["problem_pddl_file"], text=text,
                      goal=[tuple(g) for g in r["gt_goal"]], plan=False)


def vocabulary_only(path: Path, work: Path) -> Path:
    """The domain without its actions (for domains whose effects our reader refuses)."""
    text = path.read_text()
    out, i = [], 0
    for m in re.finditer(r"\(:action\b", text, re.I):
        if m.start() < i:
            continue
        depth, j = 0, m.start()
        while j < len(text):
            depth += {"(": 1, ")": -1}.get(text[j], 0)
            j += 1
            if depth == 0:
                break
        out.append(text[i:m.start()])
        i = j
    out.append(text[i:])
    copy = work / f"vocabulary-{path.name}"
    copy.write_text("".join(out))
    return copy


def lenient_world(problem: Path, domain: Domain, work: Path, score: Score) -> World:
    """The problem's world; facts our checker refuses (EAI's VirtualHome problems name objects of
    the wrong type, e.g. facing(floor, computer)) are dropped and counted. EAI's ground truth
    comes from its own file, so a dropped goal fact of the problem does not change the score."""
    text = problem.read_text()
    for _ in range(1000):
        copy = work / "lenient.pddl"
        copy.write_text(text)
        try:
            return load_pddl_problem(copy, domain)
        except LinguaPddlError as e:
            m = re.search(r"(?:world fact|goal) (\w[\w-]*)\(([^)]*)\)", str(e))
            if m is None:
                raise
            args = r"\s+".join(re.escape(a.strip()) for a in m.group(2).split(",") if a.strip())
            pattern = rf"\(\s*{re.escape(m.group(1))}\s+{args}\s*\)"
            text, n = re.subn(pattern, "", text, flags=re.I)
            if n == 0:
                raise
            score.dropped += n
    raise RuntimeError(f"{problem}: too many ill-typed facts")


def reply_for(goal: list[Literal]) -> str:
    """The ground-truth goal as a model's reply (for the scripted backend)."""
    return json.dumps(spec_to_json(GoalSpec(status=GoalStatus.PLANNED, stages=(tuple(goal),))))


def f1(predicted: set[Atom], truth: set[Atom]) -> float:
    if not predicted and not truth:
        return 1.0
    hits = len(predicted & truth)
    if hits == 0:
        return 0.0
    precision, recall = hits / len(predicted), hits / len(truth)
    return 2 * precision * recall / (precision + recall)


def run_row(row: Row, args: argparse.Namespace, work: Path,
            domains: dict[Path, Domain]) -> tuple[Score, str]:
    score = Score(rows=1)
    start = time.monotonic()
    if row.domain not in domains:
        source = row.domain if row.plan else vocabulary_only(row.domain, work)
        domains[row.domain] = load_pddl_domain(source)
    domain = domains[row.domain]
    problem = row.problem
    if isinstance(problem, str):
        (work / "problem.pddl").write_text(problem)
        problem = work / "problem.pddl"
    world = lenient_world(problem, domain, work, score)
    truth = [Literal(Atom(g[0], tuple(g[1:]))) for g in row.goal] if row.goal is not None \
        else [lit for stage in world.goals for lit in stage]
    world = World(objects=world.objects, facts=world.facts)
    if args.backend == "scripted":
        engine = ScriptedGoalBackend([reply_for(truth)])
    else:
        engine = get_backend(args.backend, model=args.model, host=args.host,
                             base_url=args.base_url, timeout=args.llm_timeout)
    spec = interpret_with_model(engine, row.text, domain, world, repairs=args.repairs)
    if spec.status is not GoalStatus.PLANNED or not spec.stages:
        score.seconds = time.monotonic() - start
        return score, f"not parseable: {spec.reason}"
    score.parseable = 1
    predicted = {lit.atom for stage in spec.stages for lit in stage if lit.positive}
    wanted = {lit.atom for lit in truth}
    score.f1.append(f1(predicted, wanted))
    same = {(lit.atom, lit.positive) for stage in spec.stages for lit in stage} == \
        {(lit.atom, lit.positive) for lit in truth}
    if row.set != "planbench":  # a goal metric: the plan does not enter it
        score.correct = int(same)
    if not row.plan:
        score.seconds = time.monotonic() - start
        return score, ""
    task = make_task(domain, world, spec.stages)
    result = find_plan(task, planner=args.planner, timeout=args.timeout)
    score.seconds = time.monotonic() - start
    if not result.planned:
        return score, f"not solved: {result.status.value} {result.reason or ''}"
    score.solvable = 1
    if row.set == "planbench":
        report = validate_plan(domain, world_objects(domain, world), world.facts, result.steps,
                               (tuple(truth),))
        score.correct = int(report.valid)
    return score, ""


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--backend", default="scripted",
                        help="scripted (replays the ground truth), ollama, openai, anthropic, "
                        "llamacpp")
    parser.add_argument("--model")
    parser.add_argument("--host")
    parser.add_argument("--base-url")
    parser.add_argument("--llm-timeout", type=float, default=60.0)
    parser.add_argument("--repairs", type=int, default=2)
    parser.add_argument("--planner", default="auto")
    parser.add_argument("--timeout", type=float, default=30.0, help="planner seconds per row")
    parser.add_argument("--limit", type=int, help="rows per set (default: all)")
    parser.add_argument("--sets", default="planetarium,planbench,eai")
    args = parser.parse_args()
    loaders = {"planetarium": planetarium, "planbench": planbench, "eai": eai}
    scores: dict[str, Score] = {}
    misses: list[str] = []
    domains: dict[Path, Domain] = {}
    with tempfile.TemporaryDirectory(prefix="lingua-external-") as tmp:
        for name in args.sets.split(","):
            for row in loaders[name](args.limit):
                total = scores.setdefault(row.set, Score())
                try:
                    score, why = run_row(row, args, Path(tmp), domains)
                except LinguaPddlError as e:
                    score, why = Score(rows=1), f"error: {e}"
                total.rows += 1
                total.parseable += score.parseable
                total.solvable += score.solvable
                total.correct += score.correct
                total.f1 += score.f1 or [0.0]
                total.seconds += score.seconds
                total.dropped += score.dropped
                if why:
                    misses.append(f"{row.set} {row.id}: {why}")
                print(f"{row.set:16} {row.id:50} {why or 'ok'}"[:160], flush=True)
    write_results(scores, misses, args)
    return 0


def write_results(scores: dict[str, Score], misses: list[str], args: argparse.Namespace) -> None:
    def pct(n: int, d: int) -> str:
        return f"{100 * n / d:.1f}%" if d else ""

    lines = ["# External NL→PDDL sets (goal-only mode)", "",
             f"Machine: {machine()}; backend `{args.backend}`"
             + (f" model `{args.model}`" if args.model else "")
             + f"; planner {args.planner}, {args.timeout:g} s per row"
             + (f"; first {args.limit} rows per set" if args.limit else "; all rows") + ".", ""]
    if args.backend == "scripted":
        lines += ["The scripted backend replays each row's ground-truth goal: this run checks the "
                  "harness and the planning half, it does not measure a model.", ""]
    lines += ["| set | rows | parseable | solvable | correct | goal F1 | s/row | published |",
              "|---|---:|---:|---:|---:|---:|---:|---|"]
    for name, s in scores.items():
        solvable = "n/a (no planning)" if name.startswith("eai") else pct(s.solvable, s.rows)
        lines.append(f"| {name} | {s.rows} | {pct(s.parseable, s.rows)} | {solvable} | "
                     f"{pct(s.correct, s.rows)} | {100 * sum(s.f1) / max(1, len(s.f1)):.1f} | "
                     f"{s.seconds / max(1, s.rows):.2f} | {PUBLISHED.get(name, '')} |")
    dropped = {n: s.dropped for n, s in scores.items() if s.dropped}
    if dropped:
        lines += ["", "Initial facts that name objects of the wrong type (left out of the world): "
                  + ", ".join(f"{n} {d}" for n, d in dropped.items()) + "."]
    if misses:
        lines += ["", f"Misses ({len(misses)}):", ""] + [f"- {m}" for m in misses[:40]]
        if len(misses) > 40:
            lines.append(f"- ... and {len(misses) - 40} more")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "external.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
