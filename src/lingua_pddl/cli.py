# SPDX-License-Identifier: MIT
"""lingua-plan: the commands, what they print, and exceptions mapped to exit codes.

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
import gc
import json
import logging
import os
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_pddl import cli_args, cli_text, contract, options
from lingua_pddl.constraints import check_constraints, parse_constraints
from lingua_pddl.errors import CapabilityError, LinguaPddlError
from lingua_pddl.exit_codes import ExitCode
from lingua_pddl.files import write_files
from lingua_pddl.planners.base import check_planner_name
from lingua_pddl.settings import OPTIMAL_FIRST, PlanSettings

if TYPE_CHECKING:
    from lingua_pddl.executors import ExecutionEvent, ExecutionReport
    from lingua_pddl.pipeline import InstructionResult
    from lingua_pddl.session import Session
    from lingua_pddl.task import PlanningTask

logger = logging.getLogger("lingua_pddl")


def main(argv: Sequence[str] | None = None) -> int:
    """Run lingua-plan; return the exit code (see ExitCode)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    lead = 0
    while lead < len(argv) and argv[lead] in ("-v", "-vv", "--verbose"):
        lead += 1
    if lead < len(argv) and not argv[lead].startswith("-") and argv[lead] not in _COMMANDS:
        argv.insert(lead, "plan")  # lingua-plan "go to the table" --domain humanoid
    command = argv[lead] if lead < len(argv) and argv[lead] in _COMMANDS else None
    parser = cli_args.build_parser(command, epilog=__doc__.split("\n", 2)[2])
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
    except LinguaPddlError as e:  # the environment: a backend not installed, a planner failed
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


def _load_task(args: argparse.Namespace) -> PlanningTask:
    from lingua_pddl.loading import load_robot
    from lingua_pddl.task import make_task, parse_goal_stages

    domain, world = load_robot(args.domain, args.problem)
    stages, world = parse_goal_stages(args.goal, world)
    return make_task(domain, world, stages, tags=options.parse_tags(args.tags, domain),
                     match_all=args.all_tags,
                     constraints=parse_constraints(args.avoid, args.never))


def _cmd_plan(args: argparse.Namespace) -> int:
    from lingua_pddl.pipeline import InstructionResult, find_plan
    from lingua_pddl.session import Session, time_left

    if args.text and args.goal:
        raise CapabilityError("give an instruction or --goal facts, not both",
                              fix="drop one of them")
    if (args.fail or args.events) and not args.execute:
        raise CapabilityError("--fail and --events need --execute sim", fix="add --execute sim")
    started = time.monotonic()  # --timeout counts loading and interpreting too
    if args.text:
        from lingua_pddl.loading import load_robot

        domain, world = load_robot(args.domain, args.problem)
        if args.execute:
            cli_args.check_execution_options(args, domain)
        settings = cli_args.plan_settings(args, domain)
        check_constraints(domain, world, settings.constraints)  # bad input before any work
        session = Session(domain, world, settings, dialogue=False)
        outcome = _instruct(args, session, args.text, started)
    else:
        from lingua_pddl.goals.spec import GoalSpec, GoalStatus

        task = _load_task(args)
        if args.execute:
            cli_args.check_execution_options(args, task.full_domain or task.domain)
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
            print(cli_text.outcome_text(outcome))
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
            print(cli_text.explanation_text(outcome))
        print(cli_text.outcome_text(outcome))
    code = _exit_code(outcome, quiet=args.json)
    if report is not None and report.status.value != "completed":
        return ExitCode.EXECUTION_FAILED
    return code


def _execute(args: argparse.Namespace, session: Session,
             outcome: InstructionResult) -> ExecutionReport:
    """Run the plan on the simulated robot with live progress; Ctrl-C cancels cleanly."""
    assert outcome.task is not None  # only a planned outcome is executed
    domain = outcome.task.full_domain or outcome.task.domain
    subscribers: list[Callable[[ExecutionEvent], None]] = []
    if args.events:
        def stream(event: ExecutionEvent) -> None:
            print(json.dumps(event.to_json()), flush=True)

        subscribers.append(stream)
    elif not args.json:
        subscribers.append(cli_text.progress_printer())
    run = session.start(outcome, cli_args.simulated_executor(args, domain),  # --fail checked before
                        policy=cli_args.recovery_policy(args), subscribers=subscribers,
                        confirm=cli_text.ask_confirmation)
    try:
        report = run.wait()
    except KeyboardInterrupt:
        run.cancel()
        report = run.wait(10)
    if report is None:  # still running 10 s after the cancel: give up on it
        raise KeyboardInterrupt
    if not args.json and not args.events:
        print(cli_text.execution_text(report))
    return report


def _exit_code(outcome: InstructionResult, quiet: bool) -> int:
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


def _instruct(args: argparse.Namespace, session: Session, text: str,
              started: float | None = None) -> InstructionResult:
    """One instruction through the session, its time counted from `started` (or now)."""
    from lingua_pddl.session import time_left

    with cli_text.spinner(args.backend not in ("rules",) and not args.json):
        return session.instruct(text, timeout=time_left(args.timeout,
                                                        started or time.monotonic()))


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
    else:
        print(cli_text.validation_text(report, len(steps), cost))
    return ExitCode.OK if report.valid else ExitCode.NOT_PLANNED


def _cmd_check(args: argparse.Namespace) -> int:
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
        print(cli_text.findings_text(bundle.source, findings))
    errors = [f for f in findings if f.severity != "warning"]
    return ExitCode.OK if not errors else ExitCode.NOT_PLANNED


def _cmd_domains(args: argparse.Namespace) -> int:
    from lingua_pddl.loading import bundled_domains, load_domain

    for name in bundled_domains():
        print(cli_text.domain_text(name, load_domain(name)))
    return ExitCode.OK


def _cmd_chat(args: argparse.Namespace) -> int:
    from lingua_pddl.loading import load_robot
    from lingua_pddl.session import Session

    domain, world = load_robot(args.domain, args.problem)
    settings = cli_args.plan_settings(args, domain)
    check_constraints(domain, world, settings.constraints)  # bad input before the first line
    session = Session(domain, world, settings, dialogue=True)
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
                print(cli_text.explanation_text(outcome))
            print(cli_text.outcome_text(outcome))
        code = _exit_code(outcome, quiet=args.json)
        if code != ExitCode.OK:
            worst = max(worst, code)
    return worst


def _cmd_ros(args: argparse.Namespace) -> int:
    from lingua_pddl.ros.commands import run_command

    return run_command(args)


def _cmd_serve(args: argparse.Namespace) -> int:
    from lingua_pddl.server.command import serve

    return serve(args)


_COMMANDS = {
    "plan": _cmd_plan,
    "chat": _cmd_chat,
    "export": _cmd_export,
    "solve": _cmd_solve,
    "validate": _cmd_validate,
    "check": _cmd_check,
    "domains": _cmd_domains,
    "ros": _cmd_ros,
    "serve": _cmd_serve,
}


# Commands that may run for long (a dialogue, ROS nodes, a server, a plan executed): they collect
# cyclic garbage as usual. The others run start to end in a fraction of a second.
_LONG_RUNNING = ("chat", "ros", "serve")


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
