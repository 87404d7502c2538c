# SPDX-License-Identifier: MIT
"""lingua-plan: argument parsing, logging set-up, and exceptions mapped to exit codes.

Examples (executed by the tests):
  lingua-plan "go to the table and pick up the bottle" --domain humanoid
  lingua-plan "bring me the red cup" --domain household --json
  lingua-plan "bring the cup to the shelf" --domain humanoid --execute sim --fail pick_up_object:1
  lingua-plan plan --domain humanoid --goal "item_at(cup,shelf)" --optimal
  lingua-plan plan --domain household --goal "item_at(red_cup,user)" --json
  lingua-plan plan --domain humanoid --goal "robot_at(door)" --goal "said(hello)"
  lingua-plan export --domain humanoid --goal "holding(bottle)" --out /tmp/humanoid-pddl
  lingua-plan check --domain humanoid
  lingua-plan domains

ROS 2 (with lingua-pddl[ros]): 'ros demo' in one terminal, then in another
  ros send "go to the table and pick up the bottle" --json
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import itertools
import json
import logging
import os
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from lingua_pddl import contract, options
from lingua_pddl.errors import BackendUnavailableError, CapabilityError, LinguaPddlError
from lingua_pddl.exit_codes import ExitCode
from lingua_pddl.files import write_files
from lingua_pddl.planners.base import check_planner_name
from lingua_pddl.settings import DEFAULT_TIMEOUT, OPTIMAL_FIRST

logger = logging.getLogger("lingua_pddl")



class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors as one line and exit code 2."""

    def error(self, message: str) -> Any:
        raise CapabilityError(f"{self.prog}: {message}", fix=f"see '{self.prog} --help'")


def _build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line; `ros`'s arguments (a module to import) only for `command` ros or None."""
    parser = _Parser(prog="lingua-plan", description="Plans a robot can run, proven against "
                     "what it declared it can do.", epilog=__doc__.split("\n", 2)[2],
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="log progress to stderr (-vv for debug)")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)

    def task_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--domain", required=True, help="a bundled domain name or a YAML, JSON "
                       "or PDDL file")
        p.add_argument("--problem", help="a world file (YAML/JSON) or PDDL problem; default: "
                       "the domain's own world")
        p.add_argument("--goal", action="append", default=[], metavar="FACT",
                       help="a goal stage: facts separated by commas, e.g. 'holding(cup)' or "
                       "'not item_at(cup,table)'; repeat for ordered stages")
        p.add_argument("--tags", help="only capabilities with any of these tags (comma list)")
        p.add_argument("--all-tags", action="store_true",
                       help="with --tags: require every tag, not any")

    def planner_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--planner", default="auto", help="auto (Fast Downward when installed, "
                       "pyperplan for small tasks or without it), pyperplan, fast-downward, or "
                       "any installed unified-planning engine name")
        p.add_argument("--optimal", action="store_true", help="return a cheapest plan")
        p.add_argument("--timeout", type=options.seconds, default=DEFAULT_TIMEOUT,
                       help="seconds for the whole answer: the model's reply (if any) and the "
                       f"planner (default {DEFAULT_TIMEOUT:g})")

    def backend_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--backend", default="rules",
                       help="rules (default), auto (Ollama when it has the model, else rules), "
                       "ollama, openai, anthropic, llamacpp, scripted, or rules+NAME")
        p.add_argument("--model", help="the model name (llamacpp: a GGUF path)")
        p.add_argument("--base-url", help="OpenAI-compatible or Anthropic server URL")
        p.add_argument("--host", help="Ollama server (default $OLLAMA_HOST)")
        p.add_argument("--replies", help="scripted backend: a JSON list of recorded replies")
        p.add_argument("--repairs", type=options.count, default=2,
                       help="repair turns for an invalid model reply (default 2)")
        p.add_argument("--llm-timeout", type=options.seconds, default=30.0,
                       help="seconds per model call (default 30)")

    plan = sub.add_parser("plan", help="plan for an instruction or for goal facts")
    plan.add_argument("text", nargs="?", help="an instruction, e.g. 'go to the table and pick "
                      "up the bottle' (or give --goal facts)")
    task_args(plan)
    planner_args(plan)
    backend_args(plan)
    plan.add_argument("--json", action="store_true", help="print one JSON object")
    plan.add_argument("--explain", action="store_true",
                      help="say how each word was read: mention -> object, words -> capability "
                      "or condition, clause -> stage (with --json: an 'explanation' list)")
    plan.add_argument("--execute", choices=["sim"], help="run the plan (sim: simulated robot)")
    plan.add_argument("--fail", action="append", default=[], metavar="CAPABILITY[:N]",
                      help="with --execute sim: the first N attempts (default 1) of this "
                      "capability fail; repeatable")
    plan.add_argument("--retries", type=options.count, default=1,
                      help="retries per failed step (1)")
    plan.add_argument("--replans", type=options.count, default=3,
                      help="replan budget of the run (3)")
    plan.add_argument("--fallback", help="a capability to run when replanning cannot help")
    plan.add_argument("--step-timeout", type=options.seconds, default=30.0,
                      help="seconds per step (30)")
    plan.add_argument("--step-duration", type=options.seconds_or_zero, default=0.0,
                      help="with --execute sim: seconds each simulated step takes (0)")
    plan.add_argument("--events", choices=["jsonl"],
                      help="stream one JSON event per line on stdout as they happen")

    export = sub.add_parser("export", help="write domain.pddl, problem.pddl and names.json")
    task_args(export)
    export.add_argument("--out", required=True, help="output folder")
    export.add_argument("--force", action="store_true",
                        help="replace existing files with other contents")
    export.add_argument("--strips", action="store_true",
                        help="compile away negative preconditions, equality and action costs "
                        "(for planners such as pyperplan's own command line)")

    solve = sub.add_parser("solve", help="solve any PDDL task; IPC plan format on stdout")
    solve.add_argument("domain_file")
    solve.add_argument("problem_file")
    planner_args(solve)
    solve.add_argument("--plan-file", help="also write the plan to this file")

    validate = sub.add_parser("validate", help="check a plan by simulation")
    task_args(validate)
    validate.add_argument("plan_file", metavar="PLAN", help="an IPC plan file, or JSON (the "
                          "output of plan --json, or a list of steps)")
    validate.add_argument("--json", action="store_true")

    check = sub.add_parser("check", help="lint a domain: unreachable predicates, capabilities "
                           "that can never apply, unused types")
    check.add_argument("--domain", required=True)
    check.add_argument("--problem")
    check.add_argument("--json", action="store_true")
    check.add_argument("--timeout", type=options.seconds, default=DEFAULT_TIMEOUT,
                       help="seconds for reading the phrases back; past it the rest is left "
                       f"out with a warning (errors are always complete; default "
                       f"{DEFAULT_TIMEOUT:g})")

    chat = sub.add_parser("chat", help="one instruction per line; the world carries over")
    chat.add_argument("--domain", required=True)
    chat.add_argument("--problem")
    chat.add_argument("--tags")
    chat.add_argument("--all-tags", action="store_true")
    planner_args(chat)
    backend_args(chat)
    chat.add_argument("--json", action="store_true", help="one JSON object per input line")
    chat.add_argument("--explain", action="store_true", help="say how each word was read")

    sub.add_parser("domains", help="list the bundled domains")

    ros = sub.add_parser("ros", help="ROS 2: planning node, executor, mock robot, demo, send "
                         "(needs lingua-pddl[ros])")
    if command in (None, "ros"):
        from lingua_pddl.ros.commands import add_arguments

        add_arguments(ros, _Parser, backend_args)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run lingua-plan; return the exit code (see ExitCode)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    lead = 0
    while lead < len(argv) and argv[lead] in ("-v", "-vv", "--verbose"):
        lead += 1
    if lead < len(argv) and not argv[lead].startswith("-") and argv[lead] not in _COMMANDS:
        argv.insert(lead, "plan")  # lingua-plan "go to the table" --domain humanoid
    parser = _build_parser(argv[lead] if lead < len(argv) and argv[lead] in _COMMANDS else None)
    try:
        args = parser.parse_args(argv)
    except CapabilityError as e:
        print(f"error: {e}", file=sys.stderr)
        return ExitCode.BAD_INPUT
    _configure_logging(args.verbose)
    if args.command in _LONG_RUNNING or getattr(args, "execute", None):
        gc.freeze()  # what start-up made lives on: later passes need not walk it
        gc.enable()
    if args.command is None:
        parser.print_help()
        return ExitCode.BAD_INPUT
    try:
        if getattr(args, "planner", None) is not None:
            check_planner_name(args.planner)
        return int(_COMMANDS[args.command](args))
    except CapabilityError as e:
        print(f"error: {e}", file=sys.stderr)
        return ExitCode.BAD_INPUT
    except BackendUnavailableError as e:
        print(f"error: {e}", file=sys.stderr)
        return ExitCode.ENVIRONMENT
    except LinguaPddlError as e:
        print(f"error: {e}", file=sys.stderr)
        return ExitCode.ENVIRONMENT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `lingua-plan ... | head`: the reader left; say nothing more
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except Exception as e:  # a bug: one line, the traceback only when asked for
        logging.getLogger(__name__).debug("internal error", exc_info=True)
        print(f"error: internal error: {type(e).__name__}: {e} (a bug in lingua-plan: please "
              "report it with the command; -vv prints the traceback)", file=sys.stderr)
        return ExitCode.INTERNAL_ERROR


def _configure_logging(verbosity: int) -> None:
    level = logging.WARNING if verbosity == 0 else logging.INFO if verbosity == 1 else logging.DEBUG
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)


# ---------------------------------------------------------------------------------------------


def _load_task(args: argparse.Namespace, *, need_goal: bool = True) -> Any:
    from lingua_pddl.facts import parse_goal
    from lingua_pddl.task import make_task

    domain, world = _load_world_for(args)
    stages = tuple(parse_goal(g) for g in args.goal) or world.goals
    if args.goal:  # --goal replaces the problem's goal, a goal formula too
        world = world.model_copy(update={"goal_formula": None})
    if not stages and need_goal and world.goal_formula is None:
        raise CapabilityError("no goal given", fix='give --goal "FACT", e.g. --goal '
                              '"holding(bottle)" (or a goal: in the world file)')
    return make_task(domain, world, stages, tags=_tags(args, domain), match_all=args.all_tags)


def _cmd_plan(args: argparse.Namespace) -> int:
    from lingua_pddl.pipeline import InstructionResult, find_plan
    from lingua_pddl.session import time_left

    if args.text and args.goal:
        raise CapabilityError("give an instruction or --goal facts, not both",
                              fix="drop one of them")
    if (args.fail or args.events) and not args.execute:
        raise CapabilityError("--fail and --events need --execute sim", fix="add --execute sim")
    started = time.monotonic()  # --timeout counts loading and interpreting too
    if args.text:
        loaded = _load_world_for(args)
        _check_execution_options(args, loaded[0])
        session = _session(args, loaded, dialogue=False)
        outcome = _instruct(args, session, args.text, started)
    else:
        from lingua_pddl.goals.spec import GoalSpec, GoalStatus
        from lingua_pddl.session import Session
        from lingua_pddl.settings import PlanSettings

        task = _load_task(args)
        _check_execution_options(args, task.full_domain or task.domain)
        session = Session(task.full_domain or task.domain, task.world,
                          PlanSettings(planner=args.planner, timeout=args.timeout),
                          dialogue=False)
        result = find_plan(task, planner=args.planner, optimal=args.optimal,
                           timeout=time_left(args.timeout, started), optimal_first=OPTIMAL_FIRST)
        outcome = InstructionResult(spec=GoalSpec(status=GoalStatus.PLANNED, stages=task.stages),
                                    task=task, plan=result)
    report = None
    if args.execute and outcome.plan is not None and outcome.plan.planned:
        if not args.json and not args.events:
            _print_outcome(outcome)
        report = _execute(args, session, outcome)
    if args.json:
        obj = contract.instruction_json(outcome, args.text or None)
        if args.explain:
            obj["explanation"] = list(outcome.spec.explanation)
        if report is not None:
            obj["execution"] = report.to_json()
        print(json.dumps(obj))
    elif report is None:
        if args.explain:
            _print_explanation(outcome)
        _print_outcome(outcome)
    code = _exit_code(outcome, quiet=args.json)
    if report is not None and report.status.value != "completed":
        return ExitCode.EXECUTION_FAILED
    return code


def _check_execution_options(args: argparse.Namespace, domain: Any) -> None:
    """Refuse bad --fail and --fallback values before any planning is done."""
    if not args.execute:
        return
    if not domain.is_conjunctive:  # refused before planning, not after
        from lingua_pddl.executors.run import check_executable
        from lingua_pddl.task import PlanningTask
        from lingua_pddl.world import World

        check_executable(PlanningTask(domain=domain, world=World()))
    options.capability_counts(args.fail, domain)
    if args.fallback and domain.capability(args.fallback) is None:
        names = ", ".join(c.name for c in domain.capabilities)
        raise CapabilityError(f"--fallback: no capability {args.fallback!r}",
                              fix=f"use one of: {names}")


def _execute(args: argparse.Namespace, session: Any, outcome: Any) -> Any:
    """Run the plan on the simulated robot with live progress; Ctrl-C cancels cleanly."""
    from lingua_pddl.executors import RecoveryPolicy, SimulatedExecutor, StepPolicy

    task = outcome.task
    domain = task.full_domain or task.domain
    fails = options.capability_counts(args.fail, domain)  # checked before planning
    policy = RecoveryPolicy(default=StepPolicy(timeout=args.step_timeout, retries=args.retries),
                            replan_budget=args.replans, fallback=args.fallback)
    subscribers = []
    if args.events:
        def stream(event: Any) -> None:
            print(json.dumps(event.to_json()), flush=True)

        subscribers.append(stream)
    elif not args.json:
        subscribers.append(_progress_printer())
    cancel = threading.Event()
    finished = threading.Event()
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            durations = {c.name: args.step_duration for c in domain.capabilities}
            executor = SimulatedExecutor(fail_first=fails, durations=durations)
            box["report"] = session.execute(outcome, executor, policy=policy,
                                            subscribers=subscribers, cancel=cancel,
                                            confirm=_ask)
        finally:
            finished.set()

    threading.Thread(target=work, daemon=True).start()
    # Wait on an event, not Thread.join: a join interrupted by Ctrl-C can return early later.
    try:
        while not finished.wait(0.1):
            pass
    except KeyboardInterrupt:
        cancel.set()
        finished.wait(10)
    report = box["report"]
    if not args.json and not args.events:
        print(f"execution: {report.status.value}" + (f" ({report.reason})" if report.reason
                                                      else "") + f", {report.replans} replans")
    return report


def _ask(step: Any) -> bool:
    """Confirmation in the CLI: a yes/no prompt on a terminal; without one, the answer is no."""
    if not sys.stdin.isatty():
        print(f"{step} needs confirmation and there is no terminal to ask: not run",
              file=sys.stderr)
        return False
    answer = input(f"run {step}? [y/N] ").strip().lower()
    return answer in ("y", "yes")


def _progress_printer() -> Any:
    """Live progress on stderr: the current step, elapsed time, retries and replans."""
    start = time.monotonic()
    counts = {"retries": 0, "replans": 0}

    def show(event: Any) -> None:
        kind = event.kind.value
        if kind == "retrying":
            counts["retries"] += 1
        if kind == "replanning":
            counts["replans"] += 1
        what = f"{kind.replace('_', ' ')}"
        if event.capability:
            what += f" {event.step_index or ''} {event.capability}"
        if event.error and kind != "step_progress":
            what += f": {event.error}"
        print(f"  [{time.monotonic() - start:6.2f} s | retries {counts['retries']} | replans "
              f"{counts['replans']}] {what}", file=sys.stderr, flush=True)

    return show


def _exit_code(outcome: Any, quiet: bool) -> int:
    from lingua_pddl.planners.base import PlanStatus

    if outcome.plan is None:
        return ExitCode.NOT_PLANNED
    if outcome.plan.status is PlanStatus.PLANNED:
        return ExitCode.OK
    if outcome.plan.status is PlanStatus.ERROR:
        if not quiet:
            print(f"error: {outcome.plan.reason}", file=sys.stderr)
        return ExitCode.ENVIRONMENT
    return ExitCode.NOT_PLANNED


def _load_world_for(args: argparse.Namespace) -> tuple[Any, Any]:
    from lingua_pddl.cache import default_cache_dir
    from lingua_pddl.loading import load_domain, load_world

    bundle = load_domain(args.domain, cache_dir=default_cache_dir())
    world = load_world(args.problem, bundle.domain) if args.problem else bundle.world
    if world is None:
        raise CapabilityError(f"domain {bundle.domain.name!r} has no world",
                              source=bundle.source, fix="give --problem FILE")
    return bundle.domain, world


def _tags(args: argparse.Namespace, domain: Any) -> tuple[str, ...]:
    tags = tuple(t.strip() for t in (args.tags or "").split(",") if t.strip())
    if args.tags is not None and not tags:
        raise CapabilityError("--tags is empty", fix="give tags such as --tags locomotion")
    known = {t for c in domain.capabilities for t in c.tags}
    for tag in tags:
        if tag not in known:
            raise CapabilityError(f"unknown tag {tag!r}",
                                  fix=f"tags of {domain.name}: {', '.join(sorted(known))}")
    return tags


def _session(args: argparse.Namespace, loaded: tuple[Any, Any], *, dialogue: bool) -> Any:
    """The Session of `plan TEXT` (one instruction) or `chat` (a dialogue) for these options."""
    from lingua_pddl.session import Session
    from lingua_pddl.settings import PlanSettings, backend_options

    domain, world = loaded
    settings = PlanSettings(
        planner=args.planner, optimal=args.optimal, timeout=args.timeout,
        optimal_first=OPTIMAL_FIRST, backend=args.backend, repairs=args.repairs,
        backend_options=backend_options(args.backend, model=args.model,
                                        timeout=args.llm_timeout, base_url=args.base_url,
                                        host=args.host, replies=args.replies),
        tags=_tags(args, domain), match_all=args.all_tags)
    return Session(domain, world, settings, dialogue=dialogue)


def _instruct(args: argparse.Namespace, session: Any, text: str,
              started: float | None = None) -> Any:
    """One instruction through the session, its time counted from `started` (or now)."""
    from lingua_pddl.session import time_left

    with _spinner(args.backend not in ("rules",) and not args.json):
        return session.instruct(text, timeout=time_left(args.timeout,
                                                        started or time.monotonic()))


@contextlib.contextmanager
def _spinner(show: bool) -> Iterator[None]:
    """A spinner on stderr while a model answers (only on a terminal)."""
    if not show or not sys.stderr.isatty():
        yield
        return
    done = threading.Event()

    def spin() -> None:
        for frame in itertools.cycle("|/-\\"):
            if done.wait(0.1):
                break
            sys.stderr.write(f"\r{frame} interpreting...")
            sys.stderr.flush()
        sys.stderr.write("\r" + " " * 20 + "\r")

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()


def _print_explanation(outcome: Any) -> None:
    lines = outcome.spec.explanation or ("(no interpretation: the goal was given as facts)",)
    print("reading:")
    for line in lines:
        print(f"  {line}")


def _print_outcome(outcome: Any) -> None:
    if outcome.plan is None:
        print(f"{outcome.spec.status.value}: {outcome.spec.reason}")
        return
    if outcome.spec.bindings:
        shown = ", ".join(f"{k} → {v}" for k, v in outcome.spec.bindings.items())
        print(f"bindings: {shown}")
    _print_plan(outcome.task, outcome.plan)


def _print_plan(task: Any, result: Any) -> None:
    from lingua_pddl.plan import format_step
    from lingua_pddl.planners.base import PlanStatus

    goals = " then ".join(", ".join(contract.goal_text(task, lit) for lit in stage)
                          for stage in task.stages)
    print(f"goal: {goals}")
    if result.status is not PlanStatus.PLANNED:
        print(f"{result.status.value}: {result.reason}")
        return
    if not result.steps:
        print("the goal already holds: nothing to do")
        return
    n = len(result.steps)
    print(f"plan: {n} step{'s' if n != 1 else ''}, cost {contract.json_number(result.cost)}, "
          f"{result.planner}{' (optimal)' if result.optimal else ''}")
    for i, step in enumerate(result.steps, start=1):
        print(f"  {i}. {format_step(step.capability, step.args, prerequisite=step.prerequisite)}")


def _cmd_export(args: argparse.Namespace) -> int:
    from lingua_pddl.pddl_text import write_domain_pddl, write_problem_pddl
    from lingua_pddl.task import encode_task

    if getattr(args, "text", None):
        raise CapabilityError("export from an instruction needs the language front end",
                              fix="give --goal facts")
    task = _load_task(args)
    encoded = encode_task(task)
    if args.strips:
        from lingua_pddl.strips import compile_to_strips

        encoded = compile_to_strips(encoded)
    out = Path(args.out)
    files = {
        "domain.pddl": write_domain_pddl(encoded),
        "problem.pddl": write_problem_pddl(encoded),
        "names.json": json.dumps(contract.name_map_json(encoded), indent=2) + "\n",
    }
    if out.exists() and not out.is_dir():
        raise CapabilityError("is a file, not a folder", source=str(out),
                              fix="give --out a folder")
    write_files(out, files, force=args.force)
    for name in files:
        print(out / name)
    return ExitCode.OK


def _cmd_solve(args: argparse.Namespace) -> int:
    from lingua_pddl.planners.base import PlanStatus
    from lingua_pddl.solving import solve_files

    solved = solve_files(Path(args.domain_file), Path(args.problem_file), planner=args.planner,
                         optimal=args.optimal, timeout=args.timeout)
    domain, result = solved.domain, solved.result
    if solved.auto_reason is not None:  # which planner `auto` meant, and why
        print(f"planner: {result.planner or 'none'} (auto: {solved.auto_reason})",
              file=sys.stderr)
    if result.status is PlanStatus.PLANNED:
        from lingua_pddl.plan_files import write_ipc_plan

        text = write_ipc_plan(domain, result.steps, result.cost)
        sys.stdout.write(text)
        if args.plan_file:
            plan_file = Path(args.plan_file)
            write_files(plan_file.parent, {plan_file.name: text}, force=True)
        return ExitCode.OK
    print(f"{result.status.value}: {result.reason}", file=sys.stderr)
    return {
        PlanStatus.UNSOLVABLE: ExitCode.NOT_PLANNED,
        PlanStatus.UNSOLVED: ExitCode.UNSOLVED_INCOMPLETE,
        PlanStatus.TIMEOUT: ExitCode.OUT_OF_TIME,
    }.get(result.status, ExitCode.ENVIRONMENT)


def _cmd_validate(args: argparse.Namespace) -> int:
    from lingua_pddl.pipeline import plan_cost, validate_task_plan
    from lingua_pddl.plan_files import load_plan_steps

    task = _load_task(args)
    steps = load_plan_steps(Path(args.plan_file), task)
    report = validate_task_plan(task, steps)
    cost = contract.json_number(plan_cost(task.domain, list(steps)))
    if args.json:
        print(json.dumps({"valid": report.valid, "reason": report.reason and report.reason.value,
                          "failed_step": report.failed_step, "fact": report.fact,
                          "message": report.message, "steps": len(steps), "cost": cost}))
    elif report.valid:
        print(f"valid: {len(steps)} steps, cost {cost}")
    else:
        print(f"invalid: {report.message}")
    return ExitCode.OK if report.valid else ExitCode.NOT_PLANNED


def _cmd_check(args: argparse.Namespace) -> int:
    import gc

    from lingua_pddl.lint import lint_domain
    from lingua_pddl.loading import load_domain, load_world

    deadline = time.monotonic() + args.timeout
    bundle = load_domain(args.domain)
    world = load_world(args.problem, bundle.domain) if args.problem else bundle.world
    # The loaded domain lives to the end: the collector need not walk it again and again while
    # the vocabulary of a large domain is built (a collector paused for the whole run would let
    # the garbage of reading thousands of phrases back pile up).
    gc.freeze()
    findings = lint_domain(bundle.domain, world, deadline=deadline)
    if args.json:
        print(json.dumps({"domain": bundle.domain.name,
                          "findings": [f.to_json() for f in findings]}))
    else:
        for f in findings:
            mark = "warning: " if f.severity == "warning" else ""
            print(f"{bundle.source}: {mark}{f.kind}: {f.message}")
        if not findings:
            print(f"{bundle.source}: no findings")
    errors = [f for f in findings if f.severity != "warning"]
    return ExitCode.OK if not errors else ExitCode.NOT_PLANNED


def _cmd_domains(args: argparse.Namespace) -> int:
    from lingua_pddl.loading import bundled_domains, load_domain

    for name in bundled_domains():
        bundle = load_domain(name)
        d = bundle.domain
        world = f", {len(bundle.world.objects)} objects" if bundle.world else ""
        print(f"{name:12} {len(d.capabilities)} capabilities{world}  {d.description}")
    return ExitCode.OK


def _cmd_chat(args: argparse.Namespace) -> int:
    session = _session(args, _load_world_for(args), dialogue=True)
    worst = int(ExitCode.OK)
    for line in sys.stdin:
        text = line.strip()
        if not text:
            continue
        outcome = _instruct(args, session, text)
        if args.json:
            obj = contract.instruction_json(outcome, text)
            if args.explain:
                obj["explanation"] = list(outcome.spec.explanation)
            print(json.dumps(obj), flush=True)
        else:
            print(f"> {text}")
            if args.explain:
                _print_explanation(outcome)
            _print_outcome(outcome)
        code = _exit_code(outcome, quiet=args.json)
        if code != ExitCode.OK:
            worst = max(worst, code)
    return worst


def _cmd_ros(args: argparse.Namespace) -> int:
    from lingua_pddl.ros.commands import run_command

    return run_command(args)


_COMMANDS = {
    "plan": _cmd_plan,
    "chat": _cmd_chat,
    "export": _cmd_export,
    "solve": _cmd_solve,
    "validate": _cmd_validate,
    "check": _cmd_check,
    "domains": _cmd_domains,
    "ros": _cmd_ros,
}


# Commands that may run for long (a dialogue, ROS nodes, a plan executed): they collect cyclic
# garbage as usual. The others run start to end in a fraction of a second.
_LONG_RUNNING = ("chat", "ros")


def run() -> None:
    """Console-script entry point."""
    # A run is mostly start-up: importing modules and unpickling the domain make hundreds of
    # thousands of objects and no garbage cycles worth a pass of the collector (its passes were
    # a twentieth of a cold `plan TEXT`). Commands that run for long turn it back on.
    gc.disable()
    code = main()
    # The process ends here. Tearing the interpreter down, the collector went over every object
    # the run made (a tenth of a cold start's CPU) and found nothing that needs collecting before
    # the memory goes back; frozen, they are skipped. atexit handlers still run.
    gc.freeze()
    sys.exit(code)


if __name__ == "__main__":
    run()
