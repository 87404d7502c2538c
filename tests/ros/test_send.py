"""`lingua-plan ros send` against real nodes: it finds the planning node or says so at once, and
it prints steps and reports events as `lingua-plan plan` (and its simulated run) does."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time

from lingua_pddl.cli import main
from lingua_pddl.ros.protocol import PLAN_TOPIC

from .conftest import wait_for
from .test_nodes import registered, start_all

GOAL = "holding(bottle)"  # stabilize_robot (no arguments) and navigate_to_location first


def send(nodes, *args: str) -> subprocess.CompletedProcess:
    """`ros send` with its own defaults (the `nodes.send` helper sets --timeout)."""
    return subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "ros", "send", *args,
                           "--namespace", nodes.namespace],
                          capture_output=True, text=True, timeout=60)


def step_lines(text: str) -> list[str]:
    return [line for line in text.splitlines() if re.match(r"  \d+\. ", line)]


def comparable(events: list[dict]) -> list[dict]:
    """Events without their time; action feedback (step_progress) is ROS-only."""
    return [{k: v for k, v in e.items() if k != "time"} for e in events
            if e["event"] != "step_progress"]


def test_send_without_a_planning_node_says_so_within_seconds(nodes):
    started = time.monotonic()
    done = send(nodes, "go to the table")  # the default --timeout (120 s) is not waited for
    took = time.monotonic() - started
    assert done.returncode == 3, done.stderr
    assert took < 20, took  # the 5 s discovery wait, plus starting Python and rclpy
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    line = lines[0]
    assert line.startswith("error: no planning node answers in namespace "
                           f"/{nodes.namespace}: "), line
    assert f"lingua-plan ros demo --namespace {nodes.namespace}" in line
    assert f"lingua-plan ros planner --namespace {nodes.namespace}" in line
    assert "within 5 s" in line and "ROS_DOMAIN_ID" in line


def test_the_discovery_wait_is_its_own_option(nodes):
    started = time.monotonic()
    done = send(nodes, "--goal", "waved", "--connect-timeout", "0.5", "--timeout", "300")
    assert done.returncode == 3 and "within 0.5 s" in done.stderr, done.stderr
    assert time.monotonic() - started < 15


def start_ready(nodes, client) -> None:
    """All three nodes, with the robot registered and the executor listening for plans."""
    start_all(nodes)
    wait_for(registered(client), what="the mock robot's registration")
    wait_for(lambda: client.node.count_subscribers(PLAN_TOPIC) > 0,
             what="the executor's plan subscription")


def simulated(capsys) -> tuple[list[str], list[dict]]:
    """The reference: `lingua-plan plan` for GOAL (its step lines), and its simulated run."""
    assert main(["plan", "--domain", "humanoid", "--goal", GOAL]) == 0
    lines = step_lines(capsys.readouterr().out)
    assert main(["plan", "--domain", "humanoid", "--goal", GOAL, "--execute", "sim",
                 "--json"]) == 0
    events = json.loads(capsys.readouterr().out)["execution"]["events"]
    assert lines[0] == "  1. stabilize_robot  ← prerequisite"
    assert events[0]["plan"][0] == {"capability": "stabilize_robot", "args": {},
                                    "prerequisite": True}
    return lines, events


def test_send_prints_steps_as_the_cli_and_the_status_topic_carries_its_events(
        nodes, client, capsys):
    cli_lines, sim_events = simulated(capsys)
    start_ready(nodes, client)
    done = nodes.send("--goal", GOAL)
    assert done.returncode == 0, done.stderr + nodes.log("executor")
    listing, _, running = done.stdout.partition("running:")
    assert step_lines(listing) == cli_lines, done.stdout
    assert "  1. stabilize_robot: step succeeded" in running.splitlines(), done.stdout
    assert "()" not in done.stdout
    # The events on the status topic (this client heard them all) are the simulated run's,
    # the prerequisite flags of the plan included; the final one carries the report.
    plan_id = re.search(r"^plan (\S+): 3 steps", listing, re.M)
    assert plan_id, listing
    live: list[dict] = []
    final = client.follow(plan_id.group(1), live.append, 20)
    assert final is not None and final.report is not None
    assert comparable(live) == comparable(sim_events)
    assert comparable(final.report["events"]) == comparable(sim_events)


def test_send_json_reports_the_events_of_the_simulated_run(nodes, client, capsys):
    _, sim_events = simulated(capsys)
    start_ready(nodes, client)
    done = nodes.send("--goal", GOAL, "--json")
    assert done.returncode == 0, done.stderr + nodes.log("executor")
    obj = json.loads(done.stdout)
    assert [s["prerequisite"] for s in obj["steps"]] == [True, True, False]
    events = obj["execution"]["events"]
    assert comparable(events) == comparable(sim_events)
    assert {e["plan_id"] for e in events} == {"p1"}  # the revision, as in the simulated run
