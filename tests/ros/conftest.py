"""ROS 2 test set-up: loopback-only discovery and one ROS_DOMAIN_ID for this test run.

Each test also uses its own namespace, so nodes of different tests never talk to each other.
Nodes under test run as separate processes (`python -m lingua_pddl.cli ros ...`), as they would
on a robot; the test process talks to them over DDS with PlannerClient or its own node.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")


class Nodes:
    """Starts `lingua-plan ros ...` processes in one namespace and stops them at the end."""

    def __init__(self, tmp: Path) -> None:
        self.namespace = "t" + uuid.uuid4().hex[:10]
        self.tmp = tmp
        self.procs: dict[str, subprocess.Popen] = {}

    def start(self, name: str, *args: str) -> subprocess.Popen:
        log = open(self.tmp / f"{name}.log", "w")  # noqa: SIM115 - closed with the process
        proc = subprocess.Popen([sys.executable, "-m", "lingua_pddl.cli", "ros", *args,
                                 "--namespace", self.namespace],
                                stdout=log, stderr=subprocess.STDOUT, env=os.environ.copy())
        proc.log_file = log  # type: ignore[attr-defined]
        self.procs[name] = proc
        return proc

    def log(self, name: str) -> str:
        return (self.tmp / f"{name}.log").read_text()

    def stop(self, name: str) -> None:
        proc = self.procs.pop(name)
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        proc.log_file.close()  # type: ignore[attr-defined]

    def stop_all(self) -> None:
        for name in list(self.procs):
            self.stop(name)

    def send(self, *args: str, timeout: float = 60) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "ros", "send", *args,
                               "--namespace", self.namespace, "--timeout", "40"],
                              capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def nodes(tmp_path):
    n = Nodes(tmp_path)
    yield n
    n.stop_all()


@pytest.fixture
def client(nodes):
    from lingua_pddl.ros.client import PlannerClient

    c = PlannerClient(nodes.namespace)
    yield c
    c.close()


def wait_for(predicate, timeout: float = 20.0, what: str = "condition"):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}")
