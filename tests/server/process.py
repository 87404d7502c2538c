# SPDX-License-Identifier: MIT
"""A real `lingua-plan serve` process on 127.0.0.1 for the API and browser tests."""

from __future__ import annotations

import contextlib
import json
import os
import re
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

_LISTENING = re.compile(r"serving .* on (http://\S+?)/? ")


@dataclass
class Server:
    """A running server: its URL, its process, and what it wrote on stderr."""

    url: str
    process: subprocess.Popen[str]
    token: str | None = None
    stderr: list[str] = field(default_factory=list)

    def request(self, method: str, path: str, body: Any = None, *, raw: bytes | None = None,
                headers: dict[str, str] | None = None, token: str | None = None
                ) -> tuple[int, Any]:
        """(status, decoded JSON or text) of one request."""
        data = raw if raw is not None else (json.dumps(body).encode() if body is not None
                                            else None)
        head = {"Content-Type": "application/json"} if data is not None else {}
        bearer = token if token is not None else self.token
        if bearer:
            head["Authorization"] = f"Bearer {bearer}"
        head.update(headers or {})
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=head)
        try:
            with urllib.request.urlopen(req, timeout=30) as answer:
                status, text, kind = answer.status, answer.read().decode(), answer.headers.get(
                    "Content-Type", "")
        except urllib.error.HTTPError as e:
            status, text, kind = e.code, e.read().decode(), e.headers.get("Content-Type", "")
        return status, json.loads(text) if "json" in kind else text


@contextmanager
def serve(*args: str, token: str | None = None, timeout: float = 60.0) -> Iterator[Server]:
    """Start `lingua-plan serve ARGS --port 0` and yield it once it listens; stop it after."""
    command = [sys.executable, "-m", "lingua_pddl.cli", "serve", *args, "--port", "0"]
    if token:
        command += ["--token", token]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env=env)
    lines: list[str] = []
    found: list[str] = []
    ready = threading.Event()

    def read() -> None:
        assert process.stderr is not None
        for line in process.stderr:
            lines.append(line)
            match = _LISTENING.search(line)
            if match and not found:
                found.append(match.group(1))
                ready.set()
        ready.set()

    threading.Thread(target=read, daemon=True).start()
    deadline = time.monotonic() + timeout
    while not ready.wait(0.1) and time.monotonic() < deadline:
        pass
    if not found:
        process.kill()
        process.wait()
        _close(process)
        raise RuntimeError("lingua-plan serve did not start:\n" + "".join(lines))
    server = Server(url=found[0].rstrip("/"), process=process, token=token, stderr=lines)
    try:
        yield server
    finally:
        process.terminate()
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        _close(process)


def _close(process: subprocess.Popen[str]) -> None:
    for pipe in (process.stdout, process.stderr):
        if pipe is not None:
            pipe.close()


class EventStream:
    """`GET /api/events` read on a thread: the messages as (event name or None, data)."""

    def __init__(self, server: Server, token: str | None = None) -> None:
        import http.client
        from urllib.parse import urlsplit

        where = urlsplit(server.url)
        self.connection = http.client.HTTPConnection(where.hostname, where.port, timeout=60)
        bearer = token if token is not None else server.token
        headers = {"Authorization": f"Bearer {bearer}"} if bearer else {}
        self.connection.request("GET", "/api/events", headers=headers)
        self.response = self.connection.getresponse()
        self.messages: list[tuple[str | None, dict[str, Any]]] = []
        self.arrived: list[float] = []  # time.time() at each message's arrival
        self._changed = threading.Condition()
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        name: str | None = None
        data: list[str] = []
        try:
            for raw in self.response:
                line = raw.decode().rstrip("\r\n")
                if line.startswith("event:"):
                    name = line[6:].strip()
                elif line.startswith("data:"):
                    data.append(line[5:].strip())
                elif not line and data:
                    with self._changed:
                        self.messages.append((name, json.loads("\n".join(data))))
                        self.arrived.append(time.time())
                        self._changed.notify_all()
                    name, data = None, []
                elif not line:
                    name = None
        except (OSError, ValueError, AttributeError):  # closed by `close`
            pass

    def wait_for(self, test: Any, timeout: float = 30.0) -> list[tuple[str | None, Any]]:
        """Wait until `test(messages)` is true; return the messages."""
        deadline = time.monotonic() + timeout
        with self._changed:
            while not test(self.messages):
                left = deadline - time.monotonic()
                if left <= 0:
                    raise AssertionError(f"timed out; messages so far: {self.messages}")
                self._changed.wait(left)
            return list(self.messages)

    def events(self) -> list[dict[str, Any]]:
        """The executor events received so far."""
        return [data for name, data in self.messages if name is None]

    def close(self) -> None:
        import socket

        # Shut the socket first: the reading thread holds the response's lock in a read that
        # would otherwise last until the server's next keep-alive.
        if self.connection.sock is not None:
            with contextlib.suppress(OSError):
                self.connection.sock.shutdown(socket.SHUT_RDWR)
        self.connection.close()
