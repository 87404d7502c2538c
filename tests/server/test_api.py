# SPDX-License-Identifier: MIT
"""The HTTP API over a real uvicorn server on 127.0.0.1 (`lingua-plan serve` in a process)."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pytest

pytest.importorskip("fastapi", reason="the web extra is not installed")

from lingua_pddl.loading import load_domain
from tests.server.process import EventStream, Server, serve

TEXT = "go to the table and pick up the bottle"


@pytest.fixture(scope="module")
def server():
    with serve("--domain", "humanoid", "--planner", "pyperplan", "--step-duration", "0") as s:
        yield s


@pytest.fixture
def slow_server():
    """Steps of 1.5 s: an execution is still running when the next request arrives."""
    with serve("--domain", "humanoid", "--planner", "pyperplan", "--step-duration", "1.5") as s:
        yield s


def plan(server: Server, **body):
    status, obj = server.request("POST", "/api/plan", body)
    assert status == 200, obj
    return obj


def wait_execution(server: Server, execution_id: str, timeout: float = 30.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        status, obj = server.request("GET", f"/api/executions/{execution_id}")
        assert status == 200, obj
        if obj["status"] != "running":
            return obj
        time.sleep(0.05)
    raise AssertionError(f"execution {execution_id} still running after {timeout} s")


# -- reading ------------------------------------------------------------------------------------


def test_domain_lists_every_capability_with_its_conditions(server):
    status, obj = server.request("GET", "/api/domain")
    assert status == 200
    domain = load_domain("humanoid").domain
    assert obj["name"] == "humanoid"
    assert [c["name"] for c in obj["capabilities"]] == [c.name for c in domain.capabilities]
    nav = next(c for c in obj["capabilities"] if c["name"] == "navigate_to_location")
    assert {p["name"] for p in nav["parameters"]} >= {"location_name", "speed"}
    assert "robot_is_balanced" in nav["preconditions"]
    assert any(e.startswith("not robot_at(") for e in nav["effects"])
    assert nav["tags"]
    assert {p["name"] for p in obj["predicates"]} == {p.name for p in domain.predicates}


def test_world_is_the_domains_world(server):
    status, obj = server.request("GET", "/api/world")
    assert status == 200
    world = load_domain("humanoid").world
    assert obj["objects"] == {o.name: o.type for o in world.objects}
    assert set(obj["facts"]) >= {"robot_at(charging_dock)", "item_at(bottle,table)"}


def test_page_and_docs_are_served(server):
    status, text = server.request("GET", "/")
    assert status == 200 and "<html" in text.lower()
    status, schema = server.request("GET", "/openapi.json")
    assert status == 200
    assert {"/api/plan", "/api/executions", "/api/events", "/api/domain"} <= set(schema["paths"])


# -- planning -----------------------------------------------------------------------------------


def test_plan_from_text_is_the_cli_json_object():
    with serve("--domain", "humanoid", "--planner", "pyperplan") as server:
        obj = plan(server, text=TEXT)
    cli = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", TEXT, "--domain", "humanoid",
                          "--planner", "pyperplan", "--json"], capture_output=True, text=True,
                         check=True)
    expected = json.loads(cli.stdout)
    assert {k: obj[k] for k in expected} == expected
    assert len(obj["id"]) >= 8
    steps = [s["capability"] for s in obj["steps"]]
    assert steps == ["stabilize_robot", "navigate_to_location", "pick_up_object"]
    assert obj["steps"][0]["prerequisite"] is True


def test_links_say_why_each_step_is_there(server):
    obj = plan(server, goals=["robot_at(table)", "holding(bottle)"])
    links = obj["links"]
    # stabilize (1) enables navigate (2), navigate enables pick up (3), pick up reaches the goal
    assert {"from": 1, "to": 2, "fact": "robot_is_balanced"} in links
    assert {"from": 2, "to": 3, "fact": "robot_at(table)"} in links
    assert {"from": 3, "to": "goal", "fact": "holding(bottle)"} in links
    assert {"from": 0, "to": 3, "fact": "item_at(bottle,table)"} in links  # true at the start


def test_plan_from_goal_stages(server):
    obj = plan(server, goals=["robot_at(door)", "said(hello)"])
    assert obj["status"] == "planned"
    assert obj["goals"] == [["robot_at(door)"], ["said(hello)"]]
    assert obj["instruction"] is None


def test_plan_with_prohibitions(server):
    obj = plan(server, goals=["item_at(cup,shelf)"], never=["robot_at(door)"],
               avoid=["pick_up_object(object_name=bottle)"])
    assert obj["status"] == "planned"
    assert obj["constraints"] == {"avoid": ["pick_up_object(object_name=bottle)"],
                                  "never": ["robot_at(door)"]}
    obj = plan(server, goals=["holding(cup)"], avoid=["pick_up_object(object_name=cup)"])
    assert obj["status"] == "unsolvable" and "avoid pick_up_object" in obj["reason"]
    obj = plan(server, goals=[], never=["holding(cup)"])  # prohibitions alone: do nothing
    assert obj["status"] == "planned" and obj["steps"] == []
    status, err = server.request("POST", "/api/plan", {"goals": ["holding(cup)"],
                                                       "avoid": ["pick_up(cup)"]})
    assert status == 400 and "did you mean 'pick_up_object'" in err["error"]


def test_ambiguous_answer_lists_the_candidates():
    with serve("--domain", "household") as server:
        obj = plan(server, text="bring me the cup")
    assert obj["status"] == "ambiguous"
    assert obj["ambiguous"][0]["mention"] == "the cup"
    assert len(obj["ambiguous"][0]["candidates"]) >= 2
    assert obj["reason"]


def test_not_understood_says_which_words(server):
    obj = plan(server, text="florp the wibble")
    assert obj["status"] == "not_understood"
    assert "florp" in obj["reason"] or "wibble" in obj["reason"]


def test_two_clients_share_one_conversation(server):
    stream = EventStream(server)
    try:
        first = plan(server, text="go to the kitchen and pick up the tool")
        assert first["status"] == "planned"
        # Another client: the same dialogue ("it" is the tool) and the same history.
        second = plan(server, text="put it on the shelf")
        assert second["status"] == "planned", second
        assert ["item_at(tool,shelf)"] in second["goals"]
        status, history = server.request("GET", "/api/plans")
        ids = [p["id"] for p in history["plans"]]
        assert ids.index(first["id"]) < ids.index(second["id"])
        stream.wait_for(lambda ms: {first["id"], second["id"]} <= {
            d.get("id") for n, d in ms if n == "plan"})
        status, one = server.request("GET", f"/api/plans/{first['id']}")
        assert status == 200 and one["steps"] == first["steps"]
    finally:
        stream.close()


def test_pddl_export_of_a_plan(server):
    obj = plan(server, goals=["holding(cup)"])
    status, files = server.request("GET", f"/api/plans/{obj['id']}/pddl")
    assert status == 200
    assert files["domain"].startswith("(define (domain humanoid")
    assert "(:goal" in files["problem"] and "holding cup" in files["problem"]


def test_observed_facts_replace_the_world(server):
    status, world = server.request("GET", "/api/world")
    facts = [f for f in world["facts"] if not f.startswith("robot_at(")] + ["robot_at(door)"]
    status, after = server.request("POST", "/api/world", {"facts": facts})
    assert status == 200, after
    assert "robot_at(door)" in after["facts"] and after["version"] > world["version"]
    obj = plan(server, goals=["robot_at(window)"])  # planned from the door now
    nav = [s for s in obj["steps"] if s["capability"] == "navigate_to_location"]
    assert nav and obj["links"]
    assert {"from": 0, "to": len(obj["steps"]), "fact": "robot_at(door)"} in obj["links"] or any(
        link["fact"] == "robot_at(door)" and link["from"] == 0 for link in obj["links"])


# -- executing ----------------------------------------------------------------------------------


def test_execution_with_failures_retries_and_replans_in_order():
    with serve("--domain", "humanoid", "--planner", "pyperplan", "--step-duration", "0") as s:
        check_retries_and_replans(s)


def check_retries_and_replans(server: Server):
    stream = EventStream(server)
    try:
        obj = plan(server, goals=["holding(bottle)"])
        status, execution = server.request("POST", "/api/executions",
                                           {"plan_id": obj["id"], "fail": {"pick_up_object": 2}})
        assert status == 200, execution
        assert execution["status"] == "running" and execution["plan_id"] == obj["id"]
        done = wait_execution(server, execution["id"])
        assert done["status"] == "completed" and done["replans"] == 1
        assert "holding(bottle)" in done["final_state"]
        kinds = [e["event"] for e in done["events"]]
        order = ["plan_started", "step_failed", "retrying", "step_failed", "replanning",
                 "step_succeeded", "completed"]
        positions = [kinds.index(k, kinds.index(order[i - 1]) + 1 if i else 0)
                     for i, k in enumerate(order)]
        assert positions == sorted(positions)
        # The stream carried the same events, with the execution id, in the same order.
        stream.wait_for(lambda ms: any(n == "execution" and d["status"] == "completed"
                                       for n, d in ms))
        streamed = [e for e in stream.events() if e["execution"] == execution["id"]]
        assert [e["event"] for e in streamed] == kinds
        about = [(n, d) for n, d in stream.messages
                 if d.get("execution") == execution["id"] or (n == "execution"
                                                              and d["id"] == execution["id"])]
        assert about[0][0] == "execution" and about[0][1]["status"] == "running"  # start first
        status, world = server.request("GET", "/api/world")
        assert "holding(bottle)" in world["facts"]
        assert any(n == "world" and "holding(bottle)" in d["facts"] for n, d in stream.messages)
    finally:
        stream.close()


def test_second_execution_while_one_runs_is_refused(slow_server):
    obj = plan(slow_server, goals=["robot_at(table)"])
    status, first = slow_server.request("POST", "/api/executions", {"plan_id": obj["id"]})
    assert status == 200
    status, refused = slow_server.request("POST", "/api/executions", {"plan_id": obj["id"]})
    assert status == 409
    assert first["id"] in refused["error"] and "running" in refused["error"]
    assert wait_execution(slow_server, first["id"])["status"] == "completed"


def test_cancel_mid_step(slow_server):
    stream = EventStream(slow_server)
    try:
        obj = plan(slow_server, goals=["robot_at(table)"])
        status, execution = slow_server.request("POST", "/api/executions",
                                                {"plan_id": obj["id"]})
        stream.wait_for(lambda ms: any(n is None and d["event"] == "step_started"
                                       for n, d in ms))
        started = time.monotonic()
        status, cancelled = slow_server.request("POST",
                                                f"/api/executions/{execution['id']}/cancel")
        assert status == 200
        assert cancelled["status"] == "cancelled"
        assert time.monotonic() - started < 1.4  # the 1.5 s step was stopped, not waited for
        assert cancelled["events"][-1]["event"] == "cancelled"
        assert not any(e["event"] == "completed" for e in cancelled["events"])
    finally:
        stream.close()


def test_event_delay_is_small(server):
    stream = EventStream(server)
    try:
        obj = plan(server, goals=["robot_at(shelf)"])
        server.request("POST", "/api/executions", {"plan_id": obj["id"]})
        stream.wait_for(lambda ms: any(n is None and d["event"] == "completed" for n, d in ms))
        delays = [arrived - data["time"] for (name, data), arrived
                  in zip(stream.messages, stream.arrived) if name is None]
        assert delays and max(delays) < 5.0  # a sanity bound; benchmarks/api.py measures it
    finally:
        stream.close()


# -- bad input ----------------------------------------------------------------------------------


@pytest.mark.parametrize(("method", "path", "body", "status", "words"), [
    ("POST", "/api/plan", b"{not json", 400, "not valid JSON"),
    ("POST", "/api/plan", b'{"text": "hi", "goals": ["holding(cup)"]}', 400, "not both"),
    ("POST", "/api/plan", b'{"text": 5}', 400, "text"),
    ("POST", "/api/plan", b'{"goals": ["flying(cup)"]}', 400, "unknown predicate 'flying'"),
    ("POST", "/api/plan", b'{"goals": ["holding(unicorn)"]}', 400, "unicorn"),
    ("POST", "/api/plan", json.dumps({"text": "go " * 1000}).encode(), 400, "characters"),
    ("POST", "/api/plan", b'{"wat": 1}', 400, "wat"),
    ("POST", "/api/executions", b'{"plan_id": "nope"}', 404, "no plan 'nope'"),
    ("GET", "/api/executions/nope", None, 404, "no execution"),
    ("POST", "/api/executions/nope/cancel", None, 404, "no execution"),
    ("GET", "/api/plans/nope", None, 404, "no plan"),
    ("GET", "/api/no/such/path", None, 404, "no such path"),
    ("POST", "/api/world", b'{"facts": ["not robot_at(door)"]}', 400, "negated"),
    ("POST", "/api/world", b'{"facts": ["robot_at(moon)"]}', 400, "moon"),
])
def test_bad_input_gets_one_json_line(server, method, path, body, status, words):
    got, obj = server.request(method, path, raw=body)
    assert got == status, obj
    assert set(obj) == {"error"} and words in obj["error"] and "\n" not in obj["error"]


def test_unknown_capability_to_fail_is_refused(server):
    obj = plan(server, goals=["robot_at(table)"])
    status, answer = server.request("POST", "/api/executions",
                                    {"plan_id": obj["id"], "fail": {"fly_away": 1}})
    assert status == 400 and "fly_away" in answer["error"]


def test_executing_a_plan_that_was_not_planned_is_refused(server):
    obj = plan(server, text="florp the wibble")
    status, answer = server.request("POST", "/api/executions", {"plan_id": obj["id"]})
    assert status == 400 and "not_understood" in answer["error"]


def test_oversized_body_is_413(server):
    status, obj = server.request("POST", "/api/plan", raw=b'{"text": "' + b"a" * 70_000 + b'"}')
    assert status == 413 and "KiB" in obj["error"]


def test_body_that_is_not_json_is_refused(server):
    status, obj = server.request("POST", "/api/plan", raw=b"text=hello",
                                 headers={"Content-Type": "application/x-www-form-urlencoded"})
    assert status == 400 and "JSON" in obj["error"]


def test_other_host_names_are_refused(server):
    status, obj = server.request("GET", "/api/world", headers={"Host": "attacker.example"})
    assert status == 400 and "127.0.0.1" in obj["error"]


def test_no_traceback_reaches_the_client_or_the_log(server):
    server.request("POST", "/api/plan", raw=b"[1, 2")
    server.request("POST", "/api/plan", raw=b'{"goals": ["holding("]}')
    status, _ = server.request("GET", "/api/world")
    assert status == 200
    assert not any("Traceback" in line for line in server.stderr)


# -- the token and the host ---------------------------------------------------------------------


def test_token_is_required_on_the_api():
    with serve("--domain", "humanoid", token="s3cret") as server:
        status, obj = server.request("GET", "/api/domain", token="")
        assert status == 401 and "token" in obj["error"]
        status, obj = server.request("GET", "/api/domain", token="wrong")
        assert status == 401
        status, obj = server.request("GET", "/api/domain")
        assert status == 200 and obj["name"] == "humanoid"
        status, _ = server.request("GET", "/", token="")
        assert status == 200  # the page holds no data; it asks for the token
        status, obj = server.request("GET", "/api/events", token="")  # the stream needs it too
        assert status == 401


def test_other_hosts_need_a_token():
    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "serve", "--domain",
                           "humanoid", "--host", "0.0.0.0", "--port", "0"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "--token" in done.stderr
    assert "Traceback" not in done.stderr


def test_bad_fail_option_exits_2():
    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "serve", "--domain",
                           "humanoid", "--fail", "fly_away", "--port", "0"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "fly_away" in done.stderr
    assert done.stderr.count("\n") == 1


def test_a_plan_of_a_later_turn_runs_from_the_observed_world():
    with serve("--domain", "humanoid", "--planner", "pyperplan") as server:
        plan(server, text="go to the door")  # planned, never run
        second = plan(server, text="pick up the box")
        _, world = server.request("GET", "/api/world")
        assert "robot_at(charging_dock)" in world["facts"]  # observed: nothing ran
        assert "robot_at(door)" in world["planned_facts"]  # what the next plan starts from
        _, execution = server.request("POST", "/api/executions", {"plan_id": second["id"]})
        done = wait_execution(server, execution["id"])
        assert done["status"] == "completed"  # planned again on the observed world first
        assert "step_failed" not in [e["event"] for e in done["events"]]
        assert {"robot_at(door)", "holding(box)"} <= set(done["final_state"])


def test_stop_cancels_the_running_execution(slow_server):
    obj = plan(slow_server, goals=["robot_at(table)"])
    _, execution = slow_server.request("POST", "/api/executions", {"plan_id": obj["id"]})
    stop = plan(slow_server, text="stop")
    assert stop["status"] == "stop"
    _, after = slow_server.request("GET", f"/api/executions/{execution['id']}")
    assert after["status"] == "cancelled"


def test_loopback_names_tokens_and_slashes():
    with serve("--domain", "humanoid", "--host", "127.0.0.2", token="s3cret") as server:
        assert server.url.startswith("http://127.0.0.2:")
        status, _ = server.request("GET", "/api/world")  # Host 127.0.0.2: a loopback name
        assert status == 200
        status, _ = server.request("GET", "/api/world", token="",
                                   headers={"Authorization": "bearer s3cret"})
        assert status == 200  # the scheme is case-insensitive
        status, schema = server.request("GET", "/openapi.json", token="")
        assert status == 200 and "/api/plan" in schema["paths"]  # no robot data in it
        status, obj = server.request("GET", "/api/world/")
        assert status == 404 and set(obj) == {"error"}  # no redirect to follow


def test_observed_facts_wait_for_a_run_to_end(slow_server):
    obj = plan(slow_server, goals=["robot_at(table)"])
    _, execution = slow_server.request("POST", "/api/executions", {"plan_id": obj["id"]})
    status, answer = slow_server.request("POST", "/api/world", {"facts": ["robot_at(door)"]})
    assert status == 409 and "running" in answer["error"]
    slow_server.request("POST", f"/api/executions/{execution['id']}/cancel")


def test_stopping_the_server_ends_open_streams_at_once(server):
    with serve("--domain", "humanoid") as own:
        stream = EventStream(own)
        stream.wait_for(lambda ms: True, timeout=5)
        started = time.monotonic()
        own.process.terminate()
        # uvicorn stops gracefully, then lets SIGTERM end the process as it would have.
        assert own.process.wait(10) in (0, -signal.SIGTERM)
        assert time.monotonic() - started < 1.5  # not the 2 s graceful-shutdown timeout
        stream.close()
    assert not any("Traceback" in line or "Exception" in line for line in own.stderr)


@pytest.mark.parametrize(("option", "words"), [
    (["--port", "70000"], "not a port"),
    (["--host", "nosuchhost.invalid", "--token", "t"], "nosuchhost.invalid"),
    (["--token", "sécret"], "printable ASCII"),
])
def test_bad_listening_options_exit_2(option, words):
    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "serve", "--domain",
                           "humanoid", *option], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and words in done.stderr
    assert done.stderr.count("\n") == 1
