"""Real HTTP servers on 127.0.0.1 that speak the Ollama, OpenAI and Anthropic APIs, with
scripted replies: each request takes the next (status, body, delay) from the script."""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


@dataclass
class Reply:
    """A scripted reply: model text (or a tool input object), or an HTTP error."""

    text: str | dict | None = None
    status: int = 200
    delay: float = 0.0
    error: str = "scripted failure"
    as_text_block: bool = False  # Anthropic: answer in prose instead of a tool call
    raw: str | None = None  # the HTTP body as it is (200), instead of a protocol reply


@dataclass
class Script:
    replies: list[Reply]
    requests: list[dict] = field(default_factory=list)


def _ollama(reply: Reply) -> tuple[int, dict]:
    if reply.status != 200:
        return reply.status, {"error": reply.error}
    text = reply.text if isinstance(reply.text, str) else json.dumps(reply.text)
    return 200, {"model": "m", "created_at": "2026-01-01T00:00:00Z",
                 "message": {"role": "assistant", "content": text}, "done": True}


def _openai(reply: Reply) -> tuple[int, dict]:
    if reply.status != 200:
        return reply.status, {"error": {"message": reply.error, "type": "error", "code": None}}
    text = reply.text if isinstance(reply.text, str) else json.dumps(reply.text)
    return 200, {"id": "c1", "object": "chat.completion", "created": 0, "model": "m",
                 "choices": [{"index": 0, "finish_reason": "stop",
                              "message": {"role": "assistant", "content": text}}]}


def _anthropic(reply: Reply) -> tuple[int, dict]:
    if reply.status != 200:
        kind = {404: "not_found_error", 429: "rate_limit_error"}.get(reply.status, "api_error")
        return reply.status, {"type": "error", "error": {"type": kind, "message": reply.error}}
    if reply.as_text_block or isinstance(reply.text, str):
        text = reply.text if isinstance(reply.text, str) else json.dumps(reply.text)
        content = [{"type": "text", "text": text}]
    else:
        content = [{"type": "tool_use", "id": "t1", "name": "set_goal", "input": reply.text}]
    return 200, {"id": "msg_1", "type": "message", "role": "assistant", "model": "m",
                 "content": content, "stop_reason": "tool_use", "stop_sequence": None,
                 "usage": {"input_tokens": 1, "output_tokens": 1}}


PROTOCOLS = {"ollama": ("/api/chat", _ollama), "openai": ("/v1/chat/completions", _openai),
             "anthropic": ("/v1/messages", _anthropic)}


class FakeServer:
    """A threaded HTTP server for one protocol; use as a context manager."""

    def __init__(self, protocol: str, replies: list[Reply]) -> None:
        self.path, self.render = PROTOCOLS[protocol]
        self.script = Script(replies=list(replies))
        script, path, render = self.script, self.path, self.render

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: object) -> None:  # keep test output clean
                pass

            def do_GET(self) -> None:
                if self.path == "/api/tags":  # Ollama's model list, for --backend auto
                    self._send(200, {"models": [{"name": "llama3.1:latest"}]})
                else:
                    self._send(404, {"error": "not found"})

            def do_POST(self) -> None:
                length = int(self.headers.get("Content-Length", 0))
                body = json.loads(self.rfile.read(length) or b"{}")
                script.requests.append({"path": self.path, "body": body})
                if self.path != path or not script.replies:
                    self._send(500, {"error": f"unexpected request to {self.path}"})
                    return
                reply = script.replies.pop(0)
                if reply.delay:
                    time.sleep(reply.delay)
                if reply.raw is not None:
                    self._send(200, reply.raw)
                    return
                self._send(*render(reply))

            def _send(self, status: int, payload: dict | str) -> None:
                data = (payload if isinstance(payload, str) else json.dumps(payload)).encode()
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}"
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    def __enter__(self) -> FakeServer:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join()

    @property
    def requests(self) -> list[dict]:
        return self.script.requests
