# SPDX-License-Identifier: MIT
"""`lingua-plan ros ...`: run the nodes, the one-command demo, and send instructions.

  lingua-plan ros demo                      # planning node + executor + mock robot (3 processes)
  lingua-plan ros send "go to the table and pick up the bottle" [--json]
  lingua-plan ros planner --domain humanoid # each node on its own (any machine on the network)
  lingua-plan ros executor
  lingua-plan ros mock-robot --domain humanoid [--fail pick_up_object:1] [--down wave_hand]

This module only builds arguments at import; rclpy is imported when a command runs.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

from lingua_pddl import options
from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.exit_codes import ExitCode

# Seconds `send` waits to discover the planning node. Discovery of a running node takes well
# under a second on one host and a few at most across a network; a node that is still starting
# (`ros demo` takes about 3 s to bring it up) is covered too. The plan and its execution have
# their own `--timeout`.
DISCOVERY_S = 5.0


def add_arguments(ros: argparse.ArgumentParser, parser_class: type[argparse.ArgumentParser],
                  backend_args: Callable[[argparse.ArgumentParser], None],
                  recovery_args: Callable[[argparse.ArgumentParser], None]) -> None:
    """The `ros` sub-commands and their options (the backend's and the recovery's given)."""
    sub = ros.add_subparsers(dest="ros_command", parser_class=parser_class, required=True)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--namespace", default="", help="the robot namespace (default: none); "
                       "every node of one robot uses the same")

    def planner(p: argparse.ArgumentParser) -> None:
        p.add_argument("--domain", default="humanoid", help="the vocabulary: a bundled domain "
                       "or a file (default humanoid); capabilities come from the robots")
        p.add_argument("--problem", help="a world file (default: the domain's own)")
        p.add_argument("--planner", default="auto", help="planner for plans and replans")
        p.add_argument("--timeout", type=options.seconds, default=60.0,
                       help="planner seconds (60)")

    def executor(p: argparse.ArgumentParser) -> None:
        recovery_args(p)
        p.add_argument("--step-timeout", type=options.seconds, default=30.0,
                       help="seconds per step (30)")
        p.add_argument("--connect-timeout", type=options.seconds, default=2.0,
                       help="seconds to wait for an action or service server (2)")

    def robot(p: argparse.ArgumentParser) -> None:
        p.add_argument("--fail", action="append", default=[], metavar="CAPABILITY[:N]",
                       help="the first N goals (default 1) of this capability fail")
        p.add_argument("--down", action="append", default=[], metavar="CAPABILITY",
                       help="declare this capability but serve no action for it")
        p.add_argument("--step-duration", type=options.seconds_or_zero, default=0.5,
                       help="seconds each mock action takes (0.5)")

    p = sub.add_parser("demo", help="planning node, executor and mock humanoid robot, as three "
                       "processes over DDS")
    common(p)
    planner(p)
    executor(p)
    robot(p)
    p.add_argument("--backend", default="rules", help="interpreter of the planning node")
    p.add_argument("--dashboard", action="store_true", help="also serve the web dashboard on "
                   "the planning node (lingua-plan serve --executor ros; needs the web extra)")
    p.add_argument("--port", type=options.port, default=8765,
                   help="with --dashboard: its port (8765)")

    p = sub.add_parser("send", help="plan an instruction through the planning node and follow "
                       "its execution to the end")
    p.add_argument("text", nargs="?", help="the instruction (or give --goal facts)")
    p.add_argument("--goal", action="append", default=[], metavar="FACT",
                   help="a goal stage, facts separated by commas; repeatable")
    common(p)
    p.add_argument("--json", action="store_true", help="print the plan and execution as JSON")
    p.add_argument("--no-execute", action="store_true", help="plan only")
    p.add_argument("--tags", help="only capabilities with any of these tags (comma list)")
    p.add_argument("--timeout", type=options.seconds, default=120.0,
                   help="seconds for the plan and its execution (120)")
    p.add_argument("--connect-timeout", type=options.seconds, default=DISCOVERY_S,
                   help=f"seconds to wait for the planning node to be found ({DISCOVERY_S:g})")

    p = sub.add_parser("planner", help="run the planning node")
    common(p)
    planner(p)
    backend_args(p)

    p = sub.add_parser("executor", help="run the executor node")
    common(p)
    executor(p)
    p.add_argument("--planner", default="auto", help="planner for replans")

    p = sub.add_parser("mock-robot", help="run the mock robot (a domain's capabilities as "
                       "action and service servers)")
    common(p)
    p.add_argument("--domain", default="humanoid")
    p.add_argument("--problem")
    robot(p)


def run_command(args: argparse.Namespace) -> int:
    """Run one `ros` sub-command."""
    from lingua_pddl.ros import require_rclpy

    if args.ros_command == "demo":
        return _demo(args)
    require_rclpy()
    return {"send": _send, "planner": _planner, "executor": _executor,
            "mock-robot": _mock_robot}[args.ros_command](args)


def _spin(nodes: Sequence[Any]) -> int:
    """Spin nodes with a multi-threaded executor until Ctrl-C or SIGTERM.

    rclpy's own signal handlers (SIGINT and SIGTERM) shut the context down, which wakes the
    executor even while it waits inside rcl.
    """
    import rclpy
    from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor

    executor = MultiThreadedExecutor(num_threads=4)
    for node in nodes:
        executor.add_node(node)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        for node in nodes:
            node.destroy_node()
        executor.shutdown(timeout_sec=1)
        rclpy.try_shutdown()
    return ExitCode.OK


def _world(args: argparse.Namespace) -> tuple[Any, Any]:
    from lingua_pddl.loading import load_domain, load_world

    bundle = load_domain(args.domain)
    world = load_world(args.problem, bundle.domain) if args.problem else bundle.world
    if world is None:
        raise CapabilityError(f"domain {bundle.domain.name!r} has no world", source=bundle.source,
                              fix="give --problem FILE")
    return bundle.domain, world


def _planner(args: argparse.Namespace) -> int:
    import rclpy

    from lingua_pddl.ros.planner_node import make_planning_node

    domain, world = _world(args)
    from lingua_pddl.settings import backend_options

    checked = backend_options(args.backend, model=args.model, timeout=args.llm_timeout,
                              base_url=args.base_url, host=args.host, replies=args.replies)
    rclpy.init()
    node = make_planning_node(domain, world, namespace=args.namespace, backend=args.backend,
                              planner=args.planner, timeout=args.timeout,
                              backend_options=checked, repairs=args.repairs)
    return _spin([node])


def _executor(args: argparse.Namespace) -> int:
    import rclpy

    from lingua_pddl.executors.run import RecoveryPolicy, StepPolicy
    from lingua_pddl.ros.executor_node import make_executor_node

    policy = RecoveryPolicy(default=StepPolicy(timeout=args.step_timeout, retries=args.retries),
                            replan_budget=args.replans)
    rclpy.init()
    node = make_executor_node(namespace=args.namespace, policy=policy, planner=args.planner,
                              connect_timeout=args.connect_timeout)
    return _spin([node])


def _mock_robot(args: argparse.Namespace) -> int:
    import rclpy

    from lingua_pddl.ros.mock_robot import make_mock_robot

    domain, world = _world(args)
    fails = options.capability_counts(args.fail, domain, "--fail")
    down = frozenset(options.capability_counts(args.down, domain, "--down"))
    rclpy.init()
    node = make_mock_robot(domain, world, namespace=args.namespace,
                           duration=args.step_duration, fail_first=fails, down=down)
    return _spin([node])


def _demo(args: argparse.Namespace) -> int:
    """Start the three nodes as child processes and wait; Ctrl-C stops them all."""
    from lingua_pddl.ros import require_rclpy

    require_rclpy()
    domain, _ = _world(args)  # a bad domain fails here, once, before anything starts
    options.capability_counts(args.fail, domain, "--fail")
    options.capability_counts(args.down, domain, "--down")
    base = [sys.executable, "-m", "lingua_pddl.cli", "ros"]
    ns = ["--namespace", args.namespace] if args.namespace else []
    where = ["--domain", args.domain] + (["--problem", args.problem] if args.problem else [])
    commands = {
        "planning node": [*base, "planner", *ns, *where, "--planner", args.planner,
                          "--timeout", str(args.timeout), "--backend", args.backend],
        "executor": [*base, "executor", *ns, "--planner", args.planner,
                     "--retries", str(args.retries), "--replans", str(args.replans),
                     "--step-timeout", str(args.step_timeout),
                     "--connect-timeout", str(args.connect_timeout)],
        "mock robot": [*base, "mock-robot", *ns, *where,
                       "--step-duration", str(args.step_duration),
                       *[x for f in args.fail for x in ("--fail", f)],
                       *[x for d in args.down for x in ("--down", d)]],
    }
    if args.dashboard:
        commands["dashboard"] = [sys.executable, "-m", "lingua_pddl.cli", "serve", *where,
                                 "--executor", "ros", *ns, "--port", str(args.port)]
    children = {name: subprocess.Popen(cmd) for name, cmd in commands.items()}
    domain_id = os.environ.get("ROS_DOMAIN_ID", "0")
    shown = f" Dashboard: http://127.0.0.1:{args.port}/." if args.dashboard else ""
    print(f"lingua-plan ros demo: {', '.join(children)} running (ROS_DOMAIN_ID={domain_id}"
          f"{', namespace ' + args.namespace if args.namespace else ''}).{shown} In another "
          f"terminal:\n  lingua-plan ros send \"go to the table and pick up the bottle\""
          f"{' --namespace ' + args.namespace if args.namespace else ''}\n"
          "Ctrl-C stops the demo.", file=sys.stderr, flush=True)

    def stop(*_: Any) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, stop)
    code = ExitCode.OK
    try:
        while True:
            for name, child in children.items():
                if child.poll() is not None:
                    print(f"error: the {name} exited with code {child.returncode}; stopping "
                          "the demo", file=sys.stderr)
                    code = ExitCode.ENVIRONMENT
                    raise KeyboardInterrupt
            time.sleep(0.2)
    except KeyboardInterrupt:
        pass
    finally:
        for child in children.values():
            if child.poll() is None:
                child.terminate()
        deadline = time.monotonic() + 5
        for child in children.values():
            try:
                child.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
    return code


def _print_event(event: dict[str, Any]) -> None:
    from lingua_pddl.plan import format_step

    kind = str(event.get("event", "?"))
    if kind in ("plan_started", "step_progress"):  # progress stays in the events (--json)
        return
    what = kind.replace("_", " ")
    if event.get("capability"):
        step = format_step(str(event["capability"]), dict(event.get("args") or {}))
        what = f"{event.get('step', '')}. {step}: {what}"
    if event.get("error"):
        what += f" ({event['error']})"
    print(f"  {what}", flush=True)


def _send(args: argparse.Namespace) -> int:
    from lingua_pddl.ros.client import PlannerClient
    from lingua_pddl.ros.protocol import GET_WORLD, PLAN, PlanRequest

    if bool(args.text) == bool(args.goal):
        raise CapabilityError("give an instruction or --goal facts (one of them)",
                              fix='e.g. lingua-plan ros send "go to the table"')
    from lingua_pddl.facts import parse_goal

    goals = [[str(lit) for lit in parse_goal(g)] for g in args.goal]
    tags = [t.strip() for t in (args.tags or "").split(",") if t.strip()]
    request = PlanRequest(text=args.text or None, goals=goals, execute=not args.no_execute,
                          tags=tags)
    client = PlannerClient(args.namespace)
    try:
        if not client.wait_for_service(GET_WORLD, args.connect_timeout):
            raise _no_planning_node(client, GET_WORLD, args.connect_timeout)
        deadline = time.monotonic() + args.timeout
        world = client.call(GET_WORLD, None, args.timeout)
        while world.ok and not world.data.get("capabilities") and time.monotonic() < deadline:
            time.sleep(0.2)  # a robot that is starting has not registered yet
            world = client.call(GET_WORLD, None, args.timeout)
        reply = client.call(PLAN, request, max(1.0, deadline - time.monotonic()))
        if not reply.ok:
            print(f"error: {reply.error}", file=sys.stderr)
            return ExitCode.BAD_INPUT if reply.kind == "bad_input" else ExitCode.ENVIRONMENT
        obj = dict(reply.data["result"])
        obj["plan_id"] = reply.data.get("plan_id")
        if not args.json:
            _print_plan(obj)
        if obj["status"] != "planned":
            if args.json:
                print(json.dumps(obj))
            return ExitCode.NOT_PLANNED
        if args.no_execute:
            if args.json:
                print(json.dumps(obj))
            return ExitCode.OK
        final = _follow(client, obj["plan_id"], None if args.json else _print_event,
                        max(1.0, deadline - time.monotonic()))
        if final is None:
            print(f"error: no end of plan {obj['plan_id']} within {args.timeout:g} s",
                  file=sys.stderr)
            return ExitCode.EXECUTION_FAILED
        report = final.report or {}
        obj["execution"] = report
        if args.json:
            print(json.dumps(obj))
        else:
            reason = f" ({report.get('reason')})" if report.get("reason") else ""
            print(f"execution: {report.get('status')}{reason}, {report.get('replans', 0)} "
                  "replans")
        return ExitCode.OK if report.get("status") == "completed" else ExitCode.EXECUTION_FAILED
    finally:
        client.close()


def _no_planning_node(client: Any, service: str, waited: float) -> BackendUnavailableError:
    """The one-line error of a send that finds no planning node: where, and what to start."""
    namespace = client.node.get_namespace()
    option = f" --namespace {namespace.strip('/')}" if namespace.strip("/") else ""
    name = client.node.resolve_service_name(service)
    domain_id = os.environ.get("ROS_DOMAIN_ID", "0")
    return BackendUnavailableError(
        f"no planning node answers in namespace {namespace}: no node offers {name} within "
        f"{waited:g} s", install=f"start one with `lingua-plan ros demo{option}` or "
        f"`lingua-plan ros planner{option}`, with the same ROS_DOMAIN_ID ({domain_id})")


def _follow(client: Any, plan_id: str, show: Callable[[dict[str, Any]], None] | None,
            timeout: float) -> Any:
    """Follow a plan to its end; Ctrl-C cancels it and waits for the cancelled end."""
    def on_event(event: dict[str, Any]) -> None:
        if show is not None:
            show(event)

    try:
        return client.follow(plan_id, on_event, timeout)
    except KeyboardInterrupt:
        print("cancelling...", file=sys.stderr, flush=True)
        client.cancel(plan_id)
        return client.follow(plan_id, on_event, 10.0)


def _print_plan(obj: dict[str, Any]) -> None:
    from lingua_pddl.plan import format_step

    if obj["status"] != "planned":
        print(f"{obj['status']}: {obj.get('reason')}")
        return
    goals = " then ".join(", ".join(stage) for stage in obj["goals"])
    print(f"goal: {goals}")
    print(f"plan {obj.get('plan_id') or ''}: {len(obj['steps'])} steps, cost {obj['cost']}")
    for i, step in enumerate(obj["steps"], 1):
        line = format_step(step["capability"], step["args"],
                           prerequisite=bool(step.get("prerequisite")))
        print(f"  {i}. {line}")
    print("running:", flush=True)
