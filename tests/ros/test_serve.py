"""`lingua-plan serve --executor ros` against real nodes: the API drives the planning node, and
follows every execution on the status topic (its own and those `ros send` started)."""

from __future__ import annotations

import time

import pytest

pytest.importorskip("fastapi", reason="the web extra is not installed")

from tests.server.process import EventStream, Server, serve

from .conftest import wait_for
from .test_nodes import registered, start_all


def finished(server: Server, execution_id: str, timeout: float = 40.0) -> dict:
    def check():
        status, obj = server.request("GET", f"/api/executions/{execution_id}")
        return obj if status == 200 and obj["status"] != "running" else None
    return wait_for(check, timeout, f"the end of execution {execution_id}")


def test_the_dashboard_follows_a_real_ros_execution(nodes, client):
    start_all(nodes, "--fail", "pick_up_object:1", step_duration="0.2")
    wait_for(registered(client), what="the mock robot's registration")
    with serve("--domain", "humanoid", "--executor", "ros", "--namespace",
               nodes.namespace) as server:
        def capabilities():
            status, obj = server.request("GET", "/api/domain")
            return {c["name"] for c in obj["capabilities"]} if status == 200 else set()
        wait_for(lambda: "pick_up_object" in capabilities(), what="the registered capabilities")
        stream = EventStream(server)
        try:
            status, plan = server.request("POST", "/api/plan",
                                          {"text": "bring the cup to the shelf"})
            assert status == 200 and plan["status"] == "planned", plan
            assert plan["links"] and plan["steps"][0]["capability"] == "stabilize_robot"
            status, execution = server.request("POST", "/api/executions",
                                               {"plan_id": plan["id"]})
            assert status == 200, execution
            done = finished(server, execution["id"])
            assert done["status"] == "completed", done
            kinds = [e["event"] for e in done["events"]]
            assert "step_failed" in kinds and "retrying" in kinds  # the robot's first pick
            assert kinds.index("step_failed") < kinds.index("retrying") < len(kinds) - 1
            assert kinds[-1] == "completed"
            assert "item_at(cup,shelf)" in done["final_state"]
            streamed = [e["event"] for e in stream.events() if e["execution"] == execution["id"]]
            assert streamed == kinds
            wait_for(lambda: "item_at(cup,shelf)" in server.request("GET", "/api/world")[1][
                "facts"], what="the planning node's world after the run")
            # A second execution while one runs is refused by the planning node: 409.
            status, plan = server.request("POST", "/api/plan", {"goals": ["robot_at(door)"]})
            status, first = server.request("POST", "/api/executions", {"plan_id": plan["id"]})
            assert status == 200, first
            status, refused = server.request("POST", "/api/executions", {"plan_id": plan["id"]})
            assert status == 409, refused
            stream.wait_for(lambda ms: any(d.get("execution") == first["id"]
                                           and d.get("event") == "step_started" for _, d in ms))
            status, cancelled = server.request("POST",
                                               f"/api/executions/{first['id']}/cancel")
            assert status == 200 and cancelled["status"] == "cancelled", cancelled
            # Another client's execution (`ros send`) shows too, from the status topic.
            sent = nodes.send("--goal", "waved")
            assert sent.returncode == 0, sent.stderr
            messages = stream.wait_for(lambda ms: any(
                n == "execution" and d["plan_id"] is None and d["status"] == "completed"
                for n, d in ms))
            other = next(d for n, d in messages if n == "execution" and d["plan_id"] is None
                         and d["status"] == "completed")
            assert any(e["capability"] == "wave_hand" for e in other["events"]
                       if e.get("capability"))
        finally:
            stream.close()


def test_without_a_planning_node_serve_says_so():
    started = time.monotonic()
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "serve", "--domain",
                           "humanoid", "--executor", "ros", "--namespace", "nobody_here",
                           "--connect-timeout", "1", "--port", "0"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 3, done.stderr
    assert "planning node" in done.stderr and "lingua-plan ros demo" in done.stderr
    assert done.stderr.count("\n") == 1
    assert time.monotonic() - started < 30


def test_the_demo_with_its_dashboard(nodes, tmp_path):
    import signal
    import socket
    import subprocess
    import sys

    with socket.socket() as probe:  # a free port for the dashboard
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    log = open(tmp_path / "demo.log", "w")  # noqa: SIM115
    demo = subprocess.Popen([sys.executable, "-m", "lingua_pddl.cli", "ros", "demo",
                             "--namespace", nodes.namespace, "--step-duration", "0.1",
                             "--dashboard", "--port", str(port)],
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                            text=True)
    server = Server(url=f"http://127.0.0.1:{port}", process=demo)
    try:
        def ready():
            try:
                status, obj = server.request("GET", "/api/domain")
            except OSError:
                return False
            return status == 200 and any(c["name"] == "pick_up_object"
                                         for c in obj["capabilities"])
        wait_for(ready, 60, "the demo's dashboard with the robot's capabilities")
        stream = EventStream(server)
        try:
            done = nodes.send("go to the table and pick up the bottle")
            assert done.returncode == 0, done.stderr + (tmp_path / "demo.log").read_text()
            stream.wait_for(lambda ms: any(n == "execution" and d["status"] == "completed"
                                           for n, d in ms))
            kinds = [e["event"] for e in stream.events()]
            assert kinds[0] == "plan_started" and kinds[-1] == "completed"
        finally:
            stream.close()
    finally:
        demo.send_signal(signal.SIGTERM)
        assert demo.wait(timeout=20) == 0
        log.close()
    text = (tmp_path / "demo.log").read_text()
    assert f"Dashboard: http://127.0.0.1:{port}/" in text
    group = subprocess.run(["pgrep", "-g", str(demo.pid)], capture_output=True, text=True)
    assert group.stdout.strip() == "", group.stdout
