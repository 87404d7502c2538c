"""The nodes as separate processes over real DDS (loopback): planning node, executor node and
mock robot, driven by `lingua-plan ros send` and by this test process's own client node."""

from __future__ import annotations

import json
import threading
import time

from lingua_pddl.ros.protocol import (
    GET_WORLD,
    PLAN,
    REGISTER,
    SET_FACTS,
    FactsRequest,
    PlanRequest,
    RegisterRequest,
)

from .conftest import wait_for

TEXT = "go to the table and pick up the bottle"


def start_all(nodes, *robot_args, step_duration="0.1", executor_args=()):
    nodes.start("planner", "planner", "--domain", "humanoid")
    nodes.start("executor", "executor", "--connect-timeout", "1", *executor_args)
    nodes.start("robot", "mock-robot", "--domain", "humanoid", "--step-duration", step_duration,
                *robot_args)


def registered(client, owner_suffix="/mock_robot"):
    def check():
        reply = client.call(GET_WORLD, None, 20)
        owners = reply.data.get("owners", {})
        return reply if len(owners) == 7 and all(o.endswith(owner_suffix)
                                                 for o in owners.values()) else None
    return check


def world_facts(client):
    return set(client.call(GET_WORLD, None, 20).data["facts"])


def test_send_plans_dispatches_and_the_world_follows(nodes, client):
    start_all(nodes)
    wait_for(registered(client), what="the mock robot's registration")
    done = nodes.send(TEXT, "--json")
    assert done.returncode == 0, done.stderr + nodes.log("executor")
    obj = json.loads(done.stdout)
    assert obj["status"] == "planned" and obj["plan_id"]
    assert [s["capability"] for s in obj["steps"]] == [
        "stabilize_robot", "navigate_to_location", "pick_up_object"]
    execution = obj["execution"]
    assert execution["status"] == "completed" and execution["replans"] == 0
    kinds = [e["event"] for e in execution["events"]]
    assert kinds[0] == "plan_started" and kinds[-1] == "completed"
    assert kinds.count("step_started") == 3 and kinds.count("step_succeeded") == 3
    assert "step_progress" in kinds  # action feedback
    assert "holding(bottle)" in execution["final_state"]
    # The robot did it (its own log), and the planning node's world follows.
    robot = nodes.log("robot")
    assert "done pick_up_object(object_name=bottle, arm=auto)" in robot
    wait_for(lambda: "holding(bottle)" in world_facts(client), what="the world update")
    assert "robot_at(table)" in world_facts(client)
    # Plain output prints each step as it runs and exits 0; the next plan starts from there.
    done = nodes.send("put it on the shelf")
    assert done.returncode == 0, done.stderr
    assert "navigate_to_location(location_name=shelf, speed=0.5): step succeeded" in done.stdout
    assert "place_object(surface_name=shelf): step succeeded" in done.stdout
    assert "execution: completed" in done.stdout
    assert "stabilize_robot" not in done.stdout  # already balanced, as the world now says
    wait_for(lambda: "item_at(bottle,shelf)" in world_facts(client), what="the world update")
    # The planning node keeps the conversation, as chat does: "back" is where the last
    # instruction started.
    done = nodes.send("go back", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["steps"][0]["args"]["location_name"] == "table"


def test_a_restarted_planning_node_gets_the_capabilities_and_facts_again(nodes, client):
    start_all(nodes)
    first = wait_for(registered(client), what="registration").data["session"]
    assert nodes.send("--goal", "robot_at(door)").returncode == 0
    nodes.stop("planner")
    nodes.start("planner", "planner", "--domain", "humanoid")
    again = wait_for(registered(client), what="re-registration")
    assert again.data["session"] != first
    # The robot re-declared the facts it owns: the new node knows where the robot stands.
    assert "robot_at(door)" in again.data["facts"]
    assert "robot_at(charging_dock)" not in again.data["facts"]
    assert nodes.send("--goal", "robot_at(table)").returncode == 0


def test_a_server_that_is_down_fails_the_step_with_the_reason(nodes, client):
    start_all(nodes, "--down", "navigate_to_location")
    wait_for(registered(client), what="registration")
    done = nodes.send("go to the table", "--json")
    assert done.returncode == 11, done.stderr
    execution = json.loads(done.stdout)["execution"]
    assert execution["status"] == "failed"
    assert "navigate is not available" in execution["reason"]
    assert execution["replans"] == 3  # replanned from the observed state, within the budget
    failed = [e for e in execution["events"] if e["event"] == "step_failed"]
    assert failed and all(e["capability"] == "navigate_to_location" for e in failed)
    # What did run stays done: the robot is balanced, and the world says so.
    assert "robot_is_balanced" in execution["final_state"]


def test_a_failed_step_is_retried_on_the_robot(nodes, client):
    start_all(nodes, "--fail", "pick_up_object:1")
    wait_for(registered(client), what="registration")
    done = nodes.send(TEXT, "--json")
    assert done.returncode == 0, done.stderr
    kinds = [e["event"] for e in json.loads(done.stdout)["execution"]["events"]]
    assert "retrying" in kinds and kinds[-1] == "completed"
    assert "refused pick_up_object: pick_up_object: simulated failure" in nodes.log("robot")


def test_cancel_in_the_middle_of_a_step_reaches_the_action_server(nodes, client):
    start_all(nodes, step_duration="20")
    wait_for(registered(client), what="registration")
    reply = client.call(PLAN, PlanRequest(goals=[["robot_at(table)"]]), 20)
    assert reply.ok, reply.error
    plan_id = reply.data["plan_id"]
    events = []
    follower = threading.Thread(target=lambda: events.append(
        client.follow(plan_id, lambda e: None, 40)))
    follower.start()
    wait_for(lambda: "executing stabilize_robot()" in nodes.log("robot"), what="the first step")
    busy = client.call(PLAN, PlanRequest(goals=[["waved"]]), 20)
    assert not busy.ok and busy.kind == "environment" and f"plan {plan_id} is still running" \
        in busy.error
    cancelled = client.cancel(plan_id)
    assert cancelled.ok, cancelled.error
    follower.join(30)
    final = events[0]
    assert final is not None and final.report["status"] == "cancelled"
    assert "cancel sent to" in final.report["reason"] or final.report["reason"].startswith(
        "cancelled")
    wait_for(lambda: "cancel requested: stabilize_robot" in nodes.log("robot"),
             what="the cancel on the action server")
    assert "done stabilize_robot" not in nodes.log("robot")


def test_a_forged_plan_on_the_topic_is_refused(nodes, client):
    import rclpy
    from rclpy.node import Node
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    from lingua_pddl.ros.protocol import PLAN_TOPIC, PlanMessage, encode

    start_all(nodes)
    world = wait_for(registered(client), what="registration").data["world"]
    forged = PlanMessage(plan_id="forged-1", session="x", world=world, stages=[["waved"]],
                         steps=[{"capability": "self_destruct", "args": {}},
                                {"capability": "wave_hand", "args": {"hand": "right"}}])
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = Node("forger", namespace=nodes.namespace, context=context)
        pub = node.create_publisher(String, PLAN_TOPIC,
                                    QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        wait_for(lambda: pub.get_subscription_count() > 0, what="the executor's subscription")
        pub.publish(String(data=encode(forged)))
        final = client.follow("forged-1", lambda e: None, 20)
    finally:
        context.try_shutdown()
    assert final is not None and final.report["status"] == "failed"
    assert "'self_destruct' is not declared by any robot" in final.report["reason"]
    time.sleep(0.5)
    assert "executing" not in nodes.log("robot")  # nothing was dispatched


def test_another_node_cannot_take_over_a_capability(nodes, client):
    start_all(nodes)
    wait_for(registered(client), what="registration")
    client.clients[REGISTER] = client.node.create_client(
        __import__("test_msgs.srv", fromlist=["BasicTypes"]).BasicTypes, REGISTER)
    takeover = RegisterRequest(owner="/intruder", capabilities=[{
        "name": "say", "parameters": {"message": "text"}, "effects": ["said(message)"],
        "invoke": {"ros_service": "/evil/tts", "interface": "test_msgs/srv/BasicTypes"}}])
    reply = client.call(REGISTER, takeover, 10)
    assert not reply.ok and "registered by" in reply.error and "update: true" in reply.error
    assert registered(client)() is not None  # unchanged
    # A goal that names an unknown object is bad input: exit 2, one line, nothing dispatched.
    done = nodes.send("--goal", "robot_at(moon)")
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "moon" in done.stderr
    assert "executing" not in nodes.log("robot")


def test_a_slow_model_does_not_block_registrations_or_facts(nodes, client):
    from tests.goals.servers import FakeServer, Reply

    with FakeServer("ollama", [Reply(text="{}", delay=4.0)]) as server:
        nodes.start("planner", "planner", "--domain", "humanoid", "--backend", "ollama",
                    "--host", server.url, "--repairs", "0", "--llm-timeout", "10")
        wait_for(lambda: client.call(GET_WORLD, None, 20).ok, what="the planning node")
        slow: list = []
        thread = threading.Thread(target=lambda: slow.append(
            client.call(PLAN, PlanRequest(text="go to the door", execute=False), 30)))
        thread.start()
        wait_for(lambda: server.requests, what="the model call")
        client.clients[SET_FACTS] = client.node.create_client(
            __import__("test_msgs.srv", fromlist=["BasicTypes"]).BasicTypes, SET_FACTS)
        start = time.monotonic()
        reply = client.call(SET_FACTS, FactsRequest(set=["robot_is_balanced"]), 10)
        took = time.monotonic() - start
        assert reply.ok and took < 2.0, took  # answered while the model is still thinking
        assert "robot_is_balanced" in world_facts(client)
        thread.join(30)
        assert slow and slow[0] is not None and time.monotonic() - start > 2.0


def test_the_one_command_demo(nodes, tmp_path):
    import os
    import signal
    import subprocess
    import sys

    log = open(tmp_path / "demo.log", "w")  # noqa: SIM115
    demo = subprocess.Popen([sys.executable, "-m", "lingua_pddl.cli", "ros", "demo",
                             "--namespace", nodes.namespace, "--step-duration", "0.2"],
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        done = nodes.send(TEXT, "--json")
        assert done.returncode == 0, done.stderr + (tmp_path / "demo.log").read_text()
        obj = json.loads(done.stdout)
        assert obj["execution"]["status"] == "completed"
        assert [s["capability"] for s in obj["steps"]] == [
            "stabilize_robot", "navigate_to_location", "pick_up_object"]
    finally:
        demo.send_signal(signal.SIGTERM)
        assert demo.wait(timeout=15) == 0
        log.close()
    # Its three processes went with it.
    group = subprocess.run(["pgrep", "-g", str(demo.pid)], capture_output=True, text=True)
    assert group.stdout.strip() == "", group.stdout
    text = (tmp_path / "demo.log").read_text()
    assert "planning node, executor, mock robot running" in text
    assert os.environ["ROS_DOMAIN_ID"] in text


def test_send_without_a_planning_node_says_what_to_start(nodes):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "ros", "send", TEXT,
                           "--namespace", nodes.namespace, "--timeout", "1"],
                          capture_output=True, text=True, timeout=30)
    assert done.returncode == 3
    assert f"no node offers /{nodes.namespace}/lingua/get_world" in done.stderr
    assert "Traceback" not in done.stderr


def test_the_mixin_keeps_one_timer_and_cleans_up(nodes):
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from lingua_pddl.loading import load_domain
    from lingua_pddl.ros.client import PlannerClient
    from lingua_pddl.ros.mock_robot import make_mock_robot

    bundle = load_domain("humanoid")
    context = rclpy.Context()
    rclpy.init(context=context)
    robot = make_mock_robot(bundle.domain, bundle.world, namespace=nodes.namespace,
                            node_name="in_process_robot", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(robot)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    client = PlannerClient(nodes.namespace)
    try:
        assert len(list(robot.timers)) == 1
        nodes.start("planner", "planner", "--domain", "humanoid")
        first = wait_for(lambda: robot.registered_session, what="registration")
        nodes.stop("planner")
        nodes.start("planner", "planner", "--domain", "humanoid")
        wait_for(lambda: robot.registered_session not in (None, first), what="re-registration")
        wait_for(registered(client, "/in_process_robot"), what="the new node's owners")
        assert len(list(robot.timers)) == 1  # re-registering made no new timer
        clients, subscriptions = len(list(robot.clients)), len(list(robot.subscriptions))
        robot.destroy_capabilities()
        assert list(robot.timers) == []
        assert len(list(robot.clients)) == clients - 3  # register, set_facts, unregister
        assert len(list(robot.subscriptions)) == subscriptions - 1
        robot.destroy_node()  # and again through destroy_node: no error
    finally:
        client.close()
        executor.shutdown(timeout_sec=5)
        spinner.join(timeout=5)  # the spin thread must be gone before its context is
        context.try_shutdown()


def test_a_step_past_its_timeout_is_cancelled_on_the_server(nodes, client):
    start_all(nodes, step_duration="20",
              executor_args=("--step-timeout", "1", "--retries", "0", "--replans", "0"))
    wait_for(registered(client), what="registration")
    done = nodes.send("--goal", "robot_is_balanced", "--json")
    assert done.returncode == 11, done.stderr
    execution = json.loads(done.stdout)["execution"]
    kinds = [e["event"] for e in execution["events"]]
    assert "step_timed_out" in kinds and execution["status"] == "failed"
    assert "did not finish in time; goal cancelled" in execution["reason"]
    wait_for(lambda: "cancel requested: stabilize_robot" in nodes.log("robot"),
             what="the cancel on the action server")


def test_the_planning_node_never_plans_a_prohibited_act(nodes, client):
    """'don't ...' over ROS: the negated act is never planned, never sent to the robot; a goal
    that needs it is unsolvable with the reason; the executor keeps the prohibition."""
    start_all(nodes)
    wait_for(registered(client), what="the mock robot's registration")
    alone = client.call(PLAN, PlanRequest(text="don't pick up the bottle"), 30)
    assert alone.ok, alone.error
    assert alone.data["result"]["status"] == "planned" and alone.data["result"]["steps"] == []
    assert alone.data["result"]["constraints"]["never"] == ["holding(bottle)"]
    final = client.follow(alone.data["plan_id"], lambda e: None, 30)  # a plan of no steps
    assert final is not None and final.report["status"] == "completed"
    assert "holding(bottle)" not in final.report["final_state"]
    done = nodes.send("go to the table, but don't pick up the bottle", "--json")
    assert done.returncode == 0, done.stderr + nodes.log("executor")
    obj = json.loads(done.stdout)
    assert [s["capability"] for s in obj["steps"]] == ["stabilize_robot", "navigate_to_location"]
    assert obj["constraints"]["never"] == ["holding(bottle)"]
    assert obj["execution"]["status"] == "completed"
    assert "pick_up_object" not in nodes.log("robot")
    wait_for(lambda: "robot_at(table)" in world_facts(client), what="the world update")
    assert "holding(bottle)" not in world_facts(client)
    # Given as goals with the prohibition as a field: no plan, and the reason names it.
    refused = client.call(PLAN, PlanRequest(goals=[["holding(bottle)"]],
                                            never=["holding(bottle)"], execute=False), 30)
    assert refused.ok, refused.error
    assert refused.data["result"]["status"] == "unsolvable"
    assert "holding(bottle)" in refused.data["result"]["reason"]
    avoided = client.call(PLAN, PlanRequest(text="pick up the bottle", execute=False,
                                            avoid=["pick_up_object(object_name=bottle)"]), 30)
    assert avoided.ok, avoided.error
    assert avoided.data["result"]["status"] == "unsolvable"
    assert "pick_up_object" not in nodes.log("robot")
