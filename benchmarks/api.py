"""The HTTP API on a warm server: instruction -> plan latency, and executor event -> stream delay.

Starts `lingua-plan serve --domain humanoid` (its defaults: the rules interpreter, `--planner
auto`) on 127.0.0.1, warms it up, then:
- plan: POST /api/plan with an instruction, over one kept-alive connection, `--requests` times
  (four instructions in turn). Before each request (untimed) the world is set back to the
  domain's start facts, so each instruction is planned on the same world a new user has, not
  on the world the previous one left (where "pick up the bottle" would already hold).
- events: executions of a five-step plan with simulated steps of 0.05 s, read from GET
  /api/events on another connection; the delay of an event is its arrival time minus the time
  the executor stamped on it (same clock, same machine; the stamp has millisecond resolution).

Usage: python benchmarks/api.py [--requests 200] [--executions 10] [--planner auto]
Writes benchmarks/results/api.md.
"""

from __future__ import annotations

import argparse
import http.client
import json
import re
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

from common import RESULTS, machine, python

INSTRUCTIONS = [
    "go to the table and pick up the bottle",
    "bring the cup to the shelf",
    "go to the kitchen and say hello",
    "pick up the book and put it on the table",
]
TARGET_PLAN_P50 = 15.0  # ms
TARGET_EVENT_DELAY = 50.0  # ms
WARMUP = 20


def start(planner: str) -> tuple[subprocess.Popen[str], str, int]:
    lingua = str(Path(python()).with_name("lingua-plan"))
    process = subprocess.Popen([lingua, "serve", "--domain", "humanoid", "--port", "0",
                                "--planner", planner, "--step-duration", "0.05"],
                               stderr=subprocess.PIPE, text=True)
    assert process.stderr is not None
    for line in process.stderr:
        match = re.search(r"on http://([\d.]+):(\d+)/", line)
        if match:
            threading.Thread(target=lambda: [None for _ in process.stderr or ()],
                             daemon=True).start()
            return process, match.group(1), int(match.group(2))
    raise SystemExit("lingua-plan serve did not start")


def call(conn: http.client.HTTPConnection, method: str, path: str, body: object = None
         ) -> dict[str, object]:
    data = json.dumps(body).encode() if body is not None else None
    conn.request(method, path, body=data,
                 headers={"Content-Type": "application/json"} if data else {})
    answer = conn.getresponse()
    obj: dict[str, object] = json.loads(answer.read())
    if answer.status != 200:
        raise SystemExit(f"{method} {path}: {answer.status} {obj}")
    return obj


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def plan_latency(host: str, port: int, requests: int) -> tuple[list[float], set[str]]:
    conn = http.client.HTTPConnection(host, port, timeout=60)
    start_facts = call(conn, "GET", "/api/world")["facts"]
    times: list[float] = []
    statuses: set[str] = set()
    for i in range(WARMUP + requests):
        call(conn, "POST", "/api/world", {"facts": start_facts})
        text = INSTRUCTIONS[i % len(INSTRUCTIONS)]
        began = time.perf_counter()
        obj = call(conn, "POST", "/api/plan", {"text": text})
        elapsed = (time.perf_counter() - began) * 1000
        if i >= WARMUP:
            times.append(elapsed)
            statuses.add(str(obj["status"]))
    conn.close()
    return times, statuses


def event_delays(host: str, port: int, executions: int) -> list[float]:
    stream = http.client.HTTPConnection(host, port, timeout=60)
    stream.request("GET", "/api/events")
    response = stream.getresponse()
    delays: list[float] = []
    ended = threading.Event()
    finished: list[str] = []

    def read() -> None:
        named = False  # the message being read has an `event:` name (not an executor event)
        for raw in response:
            line = raw.decode().strip()
            if line.startswith("event:"):
                named = True
            elif line.startswith("data:"):
                arrived = time.time()
                obj = json.loads(line[5:])
                if not named:
                    delays.append((arrived - obj["time"]) * 1000)
                elif obj.get("status") in ("completed", "failed", "cancelled"):
                    finished.append(obj["id"])
                    if len(finished) >= executions:
                        ended.set()
                        return
            elif not line:
                named = False

    threading.Thread(target=read, daemon=True).start()
    time.sleep(0.2)
    conn = http.client.HTTPConnection(host, port, timeout=60)
    start_facts = call(conn, "GET", "/api/world")["facts"]
    for _ in range(executions):
        call(conn, "POST", "/api/world", {"facts": start_facts})
        plan = call(conn, "POST", "/api/plan", {"goals": ["item_at(cup,shelf)", "said(done)"]})
        execution = call(conn, "POST", "/api/executions", {"plan_id": plan["id"]})
        while call(conn, "GET", f"/api/executions/{execution['id']}")["status"] == "running":
            time.sleep(0.05)
    if not ended.wait(30):
        raise SystemExit("the event stream did not report every execution's end")
    stream.close()
    conn.close()
    return delays


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--requests", type=int, default=200)
    parser.add_argument("--executions", type=int, default=10)
    parser.add_argument("--planner", default="auto")
    args = parser.parse_args()
    process, host, port = start(args.planner)
    try:
        times, statuses = plan_latency(host, port, args.requests)
        delays = event_delays(host, port, args.executions)
    finally:
        process.terminate()
        process.wait(10)
    p50, p95 = percentile(times, 0.5), percentile(times, 0.95)
    d50, d95, dmax = percentile(delays, 0.5), percentile(delays, 0.95), max(delays)
    lines = [
        "# The HTTP API (`lingua-plan serve --domain humanoid`)", "",
        f"Machine: {machine()}. `python benchmarks/api.py --requests {args.requests} "
        f"--executions {args.executions} --planner {args.planner}`; a warm server on 127.0.0.1, "
        "one kept-alive connection.", "",
        "| measure | p50 | p95 | max | target |", "|---|---|---|---|---|",
        f"| POST /api/plan, instruction -> plan ({len(times)} requests, ms) | {p50:.1f} | "
        f"{p95:.1f} | {max(times):.1f} | p50 <= {TARGET_PLAN_P50:g} ms: "
        f"{'met' if p50 <= TARGET_PLAN_P50 else 'NOT met'} |",
        f"| executor event -> GET /api/events ({len(delays)} events, ms) | {d50:.1f} | "
        f"{d95:.1f} | {dmax:.1f} | <= {TARGET_EVENT_DELAY:g} ms: "
        f"{'met' if dmax <= TARGET_EVENT_DELAY else 'NOT met'} (max) |", "",
        f"Plan statuses seen: {', '.join(sorted(statuses))}. Mean plan latency "
        f"{statistics.mean(times):.1f} ms.", "",
    ]
    (RESULTS / "api.md").write_text("\n".join(lines))
    sys.stdout.write("\n".join(lines))


if __name__ == "__main__":
    main()
