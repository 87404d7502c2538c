"""Requests that are never answered (sent to a node that went away, or whose reply was lost
while a restarted node was being discovered) are sent again where that is safe.

A stand-in node in this process answers its first request of each service only after the
caller has given up on it, so a caller that never resends times out."""

from __future__ import annotations

import threading
import time
import uuid

import pytest

from lingua_pddl.loading import load_domain
from lingua_pddl.ros import client as client_module
from lingua_pddl.ros import mixin as mixin_module
from lingua_pddl.ros.protocol import GET_WORLD, PLAN, REGISTER, Reply, encode

from .conftest import wait_for

LATE_S = 6.0  # how late the stand-in answers its first request


class SlowFirstAnswers:
    """A node offering `services` that answers the first request of each one `LATE_S` late."""

    def __init__(self, namespace: str, services: list[str]) -> None:
        import rclpy
        from rclpy.callback_groups import ReentrantCallbackGroup
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.node import Node
        from test_msgs.srv import BasicTypes

        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = Node("stand_in", namespace=namespace, context=self.context)
        self.requests: dict[str, int] = dict.fromkeys(services, 0)
        group = ReentrantCallbackGroup()
        for name in services:
            self.node.create_service(BasicTypes, name, self._handler(name), callback_group=group)
        self.executor = MultiThreadedExecutor(num_threads=4, context=self.context)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def _handler(self, name: str):
        def serve(request, response):
            self.requests[name] += 1
            if self.requests[name] == 1:
                time.sleep(LATE_S)
            response.bool_value = True
            response.string_value = encode(Reply(ok=True, data={
                "session": "s1", "facts": [], "owners": {}, "registered": []}))
            return response
        return serve

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=LATE_S + 2)
        self.node.destroy_node()
        self.context.try_shutdown()


@pytest.fixture
def namespace():
    return "t" + uuid.uuid4().hex[:10]


def test_a_world_query_whose_reply_is_lost_is_sent_again(namespace, monkeypatch):
    monkeypatch.setattr(client_module, "RESEND_S", 1.0)
    server = SlowFirstAnswers(namespace, [GET_WORLD, PLAN])
    client = client_module.PlannerClient(namespace)
    try:
        started = time.monotonic()
        reply = client.call(GET_WORLD, None, LATE_S - 2)
        assert reply.ok and reply.data["session"] == "s1"
        assert time.monotonic() - started < LATE_S - 2
        assert server.requests[GET_WORLD] == 2
    finally:
        client.close()
        server.close()


def test_a_plan_request_is_sent_once(namespace, monkeypatch):
    # Planning twice could run the plan twice: a lost plan request times out instead.
    monkeypatch.setattr(client_module, "RESEND_S", 1.0)
    server = SlowFirstAnswers(namespace, [PLAN])
    client = client_module.PlannerClient(namespace)
    from lingua_pddl.errors import BackendUnavailableError
    try:
        with pytest.raises(BackendUnavailableError, match="did not answer in 3 s"):
            client.call(PLAN, None, 3)
        assert server.requests[PLAN] == 1
    finally:
        client.close()
        server.close()


def test_a_registration_whose_reply_is_lost_is_sent_again(namespace, monkeypatch):
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    monkeypatch.setattr(mixin_module, "REGISTER_RETRY_S", 1.0)
    server = SlowFirstAnswers(namespace, [REGISTER])
    domain = load_domain("humanoid").domain

    class Robot(mixin_module.CapabilityMixin, Node):
        pass

    context = rclpy.Context()
    rclpy.init(context=context)
    robot = Robot("robot", namespace=namespace, context=context)
    robot.declare_capabilities(domain.capabilities[:1], period=0.1)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(robot)
    thread = threading.Thread(target=executor.spin, daemon=True)
    thread.start()
    try:
        started = time.monotonic()
        wait_for(lambda: robot.registered_session == "s1", timeout=LATE_S - 2, what="registration")
        assert time.monotonic() - started < LATE_S - 2
        assert server.requests[REGISTER] == 2
    finally:
        executor.shutdown()
        robot.destroy_node()
        context.try_shutdown()
        server.close()
