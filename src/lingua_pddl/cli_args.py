# SPDX-License-Identifier: MIT
"""The command line's arguments: the `lingua-plan` parser, and the values its options mean.

`build_parser` is all of argparse for `lingua-plan`. `plan_settings` turns the planner and
backend options of `plan`, `chat` and `serve` into the `PlanSettings` a `Session` plans with;
`check_execution_options`, `recovery_policy` and `simulated_executor` do the same for the
options of a plan that is run (`plan --execute sim`, `serve`). This module is as light to import
as the command line's start: argparse and the option checks at the top, anything that loads a
domain, a planner or an executor inside the function that needs it.
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, NoReturn

from lingua_pddl import options
from lingua_pddl.constraints import parse_constraints
from lingua_pddl.errors import CapabilityError
from lingua_pddl.settings import DEFAULT_TIMEOUT, OPTIMAL_FIRST, PlanSettings, backend_options

if TYPE_CHECKING:
    from lingua_pddl.domain import Domain
    from lingua_pddl.executors import RecoveryPolicy, SimulatedExecutor


class Parser(argparse.ArgumentParser):
    """argparse that reports usage errors as one line and exit code 2."""

    def error(self, message: str) -> NoReturn:
        """Raise the usage error instead of printing it and exiting.

        Raises:
            CapabilityError: always, naming the program and where its help is.
        """
        raise CapabilityError(f"{self.prog}: {message}", fix=f"see '{self.prog} --help'")


def build_parser(command: str | None = None, *, epilog: str = "") -> argparse.ArgumentParser:
    """The command line; `ros`'s arguments (a module to import) only for `command` ros or None.

    `epilog` ends `--help` (the command line's examples).
    """
    parser = Parser(prog="lingua-plan", description="Plans a robot can run, proven against "
                    "what it declared it can do.", epilog=epilog,
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="log progress to stderr (-vv for debug)")
    sub = parser.add_subparsers(dest="command", parser_class=Parser)

    plan = sub.add_parser("plan", help="plan for an instruction or for goal facts")
    plan.add_argument("text", nargs="?", help="an instruction, e.g. 'go to the table and pick "
                      "up the bottle' (or give --goal facts)")
    _task_args(plan)
    _planner_args(plan)
    _backend_args(plan)
    plan.add_argument("--json", action="store_true", help="print one JSON object")
    plan.add_argument("--explain", action="store_true",
                      help="say how each word was read: mention -> object, words -> capability "
                      "or condition, clause -> stage (with --json: an 'explanation' list)")
    plan.add_argument("--execute", choices=["sim"], help="run the plan (sim: simulated robot)")
    plan.add_argument("--fail", action="append", default=[], metavar="CAPABILITY[:N]",
                      help="with --execute sim: the first N attempts (default 1) of this "
                      "capability fail; repeatable")
    _recovery_args(plan)
    plan.add_argument("--fallback", help="a capability to run when replanning cannot help")
    plan.add_argument("--step-timeout", type=options.seconds, default=30.0,
                      help="seconds per step (30)")
    plan.add_argument("--step-duration", type=options.seconds_or_zero, default=0.0,
                      help="with --execute sim: seconds each simulated step takes (0)")
    plan.add_argument("--events", choices=["jsonl"],
                      help="stream one JSON event per line on stdout as they happen")

    export = sub.add_parser("export", help="write domain.pddl, problem.pddl and names.json")
    _task_args(export)
    export.add_argument("--out", required=True, help="output folder")
    export.add_argument("--force", action="store_true",
                        help="replace existing files with other contents")
    export.add_argument("--strips", action="store_true",
                        help="compile away negative preconditions, equality and action costs "
                        "(for planners such as pyperplan's own command line)")

    solve = sub.add_parser("solve", help="solve any PDDL task; IPC plan format on stdout")
    solve.add_argument("domain_file")
    solve.add_argument("problem_file")
    _planner_args(solve)
    solve.add_argument("--plan-file", help="also write the plan to this file")

    validate = sub.add_parser("validate", help="check a plan by simulation")
    _task_args(validate)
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
    chat.add_argument("--tags", help="only capabilities with any of these tags (comma list)")
    chat.add_argument("--all-tags", action="store_true",
                      help="with --tags: require every tag, not any")
    _constraint_args(chat)
    _planner_args(chat)
    _backend_args(chat)
    chat.add_argument("--json", action="store_true", help="one JSON object per input line")
    chat.add_argument("--explain", action="store_true", help="say how each word was read")

    sub.add_parser("domains", help="list the bundled domains")

    ros = sub.add_parser("ros", help="ROS 2: planning node, executor, mock robot, demo, send "
                         "(needs lingua-pddl[ros])")
    if command in (None, "ros"):
        from lingua_pddl.ros.commands import add_arguments

        add_arguments(ros, Parser, _backend_args, _recovery_args)

    _serve_args(sub.add_parser("serve", help="the HTTP API and the dashboard for one robot "
                               "(needs lingua-pddl[web])"))
    return parser


def plan_settings(args: argparse.Namespace, domain: Domain) -> PlanSettings:
    """The `PlanSettings` of `plan TEXT`, `chat` or `serve` for their parsed options.

    Raises:
        CapabilityError: for bad tags, or backend options the backend cannot use.
    """
    # `serve`'s own --host is where it listens; its Ollama server is --ollama-host.
    host = getattr(args, "ollama_host", args.host)
    return PlanSettings(
        planner=args.planner, optimal=args.optimal, timeout=args.timeout,
        optimal_first=OPTIMAL_FIRST, backend=args.backend, repairs=args.repairs,
        backend_options=backend_options(args.backend, model=args.model,
                                        timeout=args.llm_timeout, base_url=args.base_url,
                                        host=host, replies=args.replies),
        tags=options.parse_tags(args.tags, domain), match_all=args.all_tags,
        constraints=parse_constraints(getattr(args, "avoid", ()) or (),
                                      getattr(args, "never", ()) or ()))


def check_execution_options(args: argparse.Namespace, domain: Domain) -> None:
    """Refuse bad `--fail` and `--fallback` values, and a domain no run can re-check.

    Called before any planning is done, so that a plan is not made only to be refused.

    Raises:
        CapabilityError: naming the option and the capabilities there are, or why the domain's
            plans cannot be executed step by step.
    """
    if not domain.is_conjunctive:  # refused before planning, not after
        from lingua_pddl.executors.run import check_executable
        from lingua_pddl.task import PlanningTask
        from lingua_pddl.world import World

        check_executable(PlanningTask(domain=domain, world=World()))
    options.capability_counts(args.fail, domain)
    fallback = getattr(args, "fallback", None)  # `serve` has none
    if fallback and domain.capability(fallback) is None:
        names = ", ".join(c.name for c in domain.capabilities)
        raise CapabilityError(f"--fallback: no capability {fallback!r}",
                              fix=f"use one of: {names}")


def recovery_policy(args: argparse.Namespace) -> RecoveryPolicy:
    """The recovery of `--retries`, `--replans`, `--step-timeout` (and `--fallback`)."""
    from lingua_pddl.executors import RecoveryPolicy, StepPolicy

    return RecoveryPolicy(default=StepPolicy(timeout=args.step_timeout, retries=args.retries),
                          replan_budget=args.replans, fallback=getattr(args, "fallback", None))


def simulated_executor(args: argparse.Namespace, domain: Domain,
                       fail: dict[str, int] | None = None) -> SimulatedExecutor:
    """The simulated robot of `--step-duration`, failing as `fail` (default: `--fail`) says.

    Raises:
        CapabilityError: for a `--fail` value `check_execution_options` refuses.
    """
    from lingua_pddl.executors import SimulatedExecutor

    durations = {c.name: args.step_duration for c in domain.capabilities}
    if fail is None:
        fail = options.capability_counts(args.fail, domain)
    return SimulatedExecutor(fail_first=fail, durations=durations)


def _task_args(p: argparse.ArgumentParser) -> None:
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
    _constraint_args(p)


def _constraint_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--avoid", action="append", default=[], metavar="CAPABILITY(ARGS)",
                   help="no step of this capability with these arguments, e.g. "
                   "'pick_up_object(object_name=cup)' or a bare capability; repeatable")
    p.add_argument("--never", action="append", default=[], metavar="FACT",
                   help="this fact never becomes true along the plan ('not FACT': it is "
                   "never made false), e.g. 'holding(cup)'; repeatable")


def _planner_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--planner", default="auto", help="auto (Fast Downward when installed, "
                   "pyperplan for small tasks or without it), pyperplan, fast-downward, or "
                   "any installed unified-planning engine name")
    p.add_argument("--optimal", action="store_true", help="return a cheapest plan")
    p.add_argument("--timeout", type=options.seconds, default=DEFAULT_TIMEOUT,
                   help="seconds for the whole answer: the model's reply (if any) and the "
                   f"planner (default {DEFAULT_TIMEOUT:g})")


def _backend_args(p: argparse.ArgumentParser, *, host_option: str = "--host") -> None:
    """The interpreter backend's options; the Ollama server's is `host_option`."""
    p.add_argument("--backend", default="rules",
                   help="rules (default), auto (Ollama when it has the model, else rules), "
                   "ollama, openai, anthropic, llamacpp, scripted, or rules+NAME")
    p.add_argument("--model", help="the model name (llamacpp: a GGUF path)")
    p.add_argument("--base-url", help="OpenAI-compatible or Anthropic server URL")
    p.add_argument(host_option, help="Ollama server (default $OLLAMA_HOST)")
    p.add_argument("--replies", help="scripted backend: a JSON list of recorded replies")
    p.add_argument("--repairs", type=options.count, default=2,
                   help="repair turns for an invalid model reply (default 2)")
    p.add_argument("--llm-timeout", type=options.seconds, default=30.0,
                   help="seconds per model call (default 30)")


def _recovery_args(p: argparse.ArgumentParser) -> None:
    """How an executed plan recovers from a failed step: retries, then replanning."""
    p.add_argument("--retries", type=options.count, default=1,
                   help="retries per failed step (1)")
    p.add_argument("--replans", type=options.count, default=3,
                   help="replan budget of the run (3)")


def _serve_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--domain", required=True, help="a bundled domain name or a YAML, JSON "
                   "or PDDL file")
    p.add_argument("--problem", help="a world file (YAML/JSON) or PDDL problem; default: "
                   "the domain's own world")
    p.add_argument("--host", default="127.0.0.1",
                   help="the address to listen on (127.0.0.1; any other needs --token)")
    p.add_argument("--port", type=options.port, default=8765,
                   help="the port (8765; 0: any free port)")
    p.add_argument("--token", help="every /api request must send 'Authorization: Bearer TOKEN'")
    p.add_argument("--tags", help="only capabilities with any of these tags (comma list)")
    p.add_argument("--all-tags", action="store_true",
                   help="with --tags: require every tag, not any")
    _planner_args(p)
    _backend_args(p, host_option="--ollama-host")
    p.add_argument("--executor", choices=["sim", "ros"], default="sim",
                   help="sim: a simulated robot in this process; ros: a ROS 2 robot's planning "
                   "node (its session, its executor node, its status topic)")
    p.add_argument("--namespace", default="", help="with --executor ros: the robot namespace")
    p.add_argument("--connect-timeout", type=options.seconds, default=10.0,
                   help="with --executor ros: seconds to wait for the planning node (10)")
    p.add_argument("--fail", action="append", default=[], metavar="CAPABILITY[:N]",
                   help="with --executor sim: the first N attempts (default 1) of this "
                   "capability fail; repeatable")
    p.add_argument("--step-duration", type=options.seconds_or_zero, default=0.5,
                   help="with --executor sim: seconds each simulated step takes (0.5)")
    _recovery_args(p)
    p.add_argument("--step-timeout", type=options.seconds, default=30.0,
                   help="seconds per step (30)")
