"""Each network backend over real HTTP against a local server that speaks its API."""

import importlib.util
import json

import pytest

from lingua_pddl.errors import (
    BackendError,
    BackendTimeoutError,
    BackendUnavailableError,
    ModelNotFoundError,
)
from lingua_pddl.goals.backend import RetryPolicy, get_backend, interpret_with_model
from lingua_pddl.goals.spec import GoalStatus
from lingua_pddl.loading import load_domain

from .servers import FakeServer, Reply

FAST = RetryPolicy(attempts=3, base=0.01, cap=0.02)
GOOD = {"status": "planned", "stages": [[{"predicate": "robot_at", "args": ["table"]}]],
        "bindings": [{"mention": "the table", "object": "table"}]}
WRONG = {"status": "planned", "stages": [[{"predicate": "robot_at", "args": ["tabel"]}]]}


def needs(module):
    return pytest.mark.skipif(importlib.util.find_spec(module) is None,
                              reason=f"{module} not installed")


BACKENDS = [pytest.param("ollama", marks=needs("ollama")),
            pytest.param("openai", marks=needs("openai")),
            pytest.param("anthropic", marks=needs("anthropic"))]


def backend_for(name, server, timeout=5.0):
    if name == "ollama":
        return get_backend("ollama", model="llama3.1", host=server.url, timeout=timeout)
    return get_backend(name, model="m", base_url=server.url + ("/v1" if name == "openai" else ""),
                       api_key="test", timeout=timeout)


@pytest.fixture(scope="module")
def humanoid_bundle():
    return load_domain("humanoid")


def run(name, replies, bundle, timeout=5.0, repairs=2):
    with FakeServer(name, replies) as server:
        backend = backend_for(name, server, timeout)
        spec = interpret_with_model(backend, "go to the table", bundle.domain, bundle.world,
                                    repairs=repairs, policy=FAST)
        return spec, server.requests


@pytest.mark.parametrize("name", BACKENDS)
def test_good_reply(name, humanoid_bundle):
    spec, requests = run(name, [Reply(GOOD)], humanoid_bundle)
    assert spec.status is GoalStatus.PLANNED
    assert [[str(lit) for lit in st] for st in spec.stages] == [["robot_at(table)"]]
    assert spec.bindings == {"the table": "table"}
    body = requests[0]["body"]
    if name == "ollama":
        assert body["format"]["properties"]["status"]["enum"][0] == "planned"
    elif name == "openai":
        assert body["response_format"]["type"] == "json_schema"
    else:
        assert body["tools"][0]["input_schema"]["type"] == "object"
        assert body["tool_choice"] == {"type": "tool", "name": "set_goal"}


@pytest.mark.parametrize("name", BACKENDS)
def test_a_reply_that_needs_one_repair(name, humanoid_bundle):
    spec, requests = run(name, [Reply(WRONG), Reply(GOOD)], humanoid_bundle)
    assert spec.status is GoalStatus.PLANNED and len(requests) == 2
    repair = json.dumps(requests[1]["body"]["messages"])
    assert "unknown object 'tabel'" in repair


@pytest.mark.parametrize("name", BACKENDS)
@pytest.mark.parametrize("wrapped", [
    "Here is the goal:\n```json\n" + json.dumps(GOOD) + "\n```\nHope this helps!",
    "Sure. " + json.dumps(GOOD) + " That is all."])
def test_json_wrapped_in_prose_or_fences(name, wrapped, humanoid_bundle):
    spec, _ = run(name, [Reply(wrapped)], humanoid_bundle)
    assert spec.status is GoalStatus.PLANNED


@pytest.mark.parametrize("name", BACKENDS)
def test_malformed_json_ends_not_understood_listing_the_problems(name, humanoid_bundle):
    spec, requests = run(name, [Reply("{not json"), Reply("{not json"), Reply(WRONG)],
                         humanoid_bundle)
    assert spec.status is GoalStatus.NOT_UNDERSTOOD and len(requests) == 3
    assert "unknown object 'tabel'" in spec.reason and "2 repair" in spec.reason


@pytest.mark.parametrize("name", BACKENDS)
def test_a_slow_reply_times_out_and_is_retried(name, humanoid_bundle):
    spec, requests = run(name, [Reply(GOOD, delay=1.5), Reply(GOOD)], humanoid_bundle,
                         timeout=0.5)
    assert spec.status is GoalStatus.PLANNED and len(requests) == 2
    with pytest.raises(BackendTimeoutError):
        run(name, [Reply(GOOD, delay=1.5)] * 3, humanoid_bundle, timeout=0.5)


@pytest.mark.parametrize("name", BACKENDS)
def test_model_not_found_is_not_retried_and_gives_the_fix(name, humanoid_bundle):
    with pytest.raises(ModelNotFoundError) as err:
        run(name, [Reply(status=404, error="model not found"), Reply(GOOD)], humanoid_bundle)
    if name == "ollama":
        assert "ollama pull llama3.1" in str(err.value)


@pytest.mark.parametrize("name", BACKENDS)
@pytest.mark.parametrize("status", [429, 500])
def test_rate_limits_and_server_errors_are_retried(name, status, humanoid_bundle):
    spec, requests = run(name, [Reply(status=status), Reply(GOOD)], humanoid_bundle)
    assert spec.status is GoalStatus.PLANNED and len(requests) == 2
    with pytest.raises(BackendError):
        run(name, [Reply(status=500)] * 3, humanoid_bundle)


@pytest.mark.parametrize("name", BACKENDS)
def test_an_unreachable_server_says_how_to_start_it(name, humanoid_bundle):
    import socket

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()  # nothing listens there now

    class Nowhere:
        url = f"http://127.0.0.1:{port}"

    backend = backend_for(name, Nowhere, timeout=1.0)
    with pytest.raises(BackendUnavailableError) as err:
        interpret_with_model(backend, "go to the table", humanoid_bundle.domain,
                             humanoid_bundle.world, policy=FAST)
    if name == "ollama":
        assert "ollama serve" in str(err.value)


def test_scripted_backend_replays_in_order(tmp_path, humanoid_bundle):
    file = tmp_path / "replies.json"
    file.write_text(json.dumps([WRONG, GOOD]))
    backend = get_backend("scripted", replies=str(file))
    spec = interpret_with_model(backend, "go to the table", humanoid_bundle.domain,
                                humanoid_bundle.world, policy=FAST)
    assert spec.status is GoalStatus.PLANNED
    assert len(backend.requests) == 2


@needs("ollama")
def test_auto_uses_ollama_only_when_it_has_the_model(humanoid_bundle):
    from lingua_pddl.goals.ollama import has_model
    from lingua_pddl.pipeline import plan_from_text

    assert has_model("http://127.0.0.1:9", "llama3.1") is False
    with FakeServer("ollama", [Reply(GOOD)]) as server:
        assert has_model(server.url, "llama3.1") and not has_model(server.url, "mistral")
        result = plan_from_text("go to the table", humanoid_bundle.domain,
                                humanoid_bundle.world, backend="auto",
                                backend_options={"host": server.url})
    assert result.backend == "ollama" and result.plan.planned
    result = plan_from_text("go to the table", humanoid_bundle.domain, humanoid_bundle.world,
                            backend="auto", backend_options={"host": "http://127.0.0.1:9"})
    assert result.backend == "rules" and result.plan.planned


def test_rules_first_then_the_model(tmp_path, humanoid_bundle):
    from lingua_pddl.pipeline import plan_from_text

    file = tmp_path / "replies.json"
    file.write_text(json.dumps([GOOD]))
    options = {"replies": str(file)}
    understood = plan_from_text("go to the door", humanoid_bundle.domain, humanoid_bundle.world,
                                backend="rules+scripted", backend_options=options)
    assert understood.backend == "rules"
    asked = plan_from_text("proceed yonder to the tablet", humanoid_bundle.domain,
                           humanoid_bundle.world, backend="rules+scripted",
                           backend_options=options)
    assert asked.backend == "scripted" and asked.plan.planned


def test_missing_client_names_the_extra(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "anthropic", None)  # import anthropic now fails
    with pytest.raises(BackendUnavailableError, match=r"lingua-pddl\[anthropic\]"):
        get_backend("anthropic", model="m")


@pytest.mark.parametrize("name", BACKENDS)
def test_the_model_gets_the_dialogue_context(name, humanoid_bundle, monkeypatch):
    """ "put it there" needs what the rules know: the robot's place, what it holds, what "it"
    and "there" refer to. They go into the model's user message."""
    from lingua_pddl.facts import Atom
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.pipeline import plan_from_text

    world = humanoid_bundle.world
    facts = [f for f in world.facts if f.predicate not in ("robot_at", "arm_is_free")
             and f.args != ("cup", "table")]
    context = DialogueContext(world=world.with_facts(
        [*facts, Atom("robot_at", ("shelf",)), Atom("holding", ("cup",)),
         Atom("robot_is_balanced")]), previous_location="table")
    context.mention("shelf")
    context.mention("cup")
    reply = {"status": "planned", "stages": [[
        {"predicate": "item_at", "args": ["cup", "shelf"]}]]}
    with FakeServer(name, [Reply(reply)]) as server:
        options = {"model": "m", "timeout": 5.0}
        options["host" if name == "ollama" else "base_url"] = server.url + (
            "/v1" if name == "openai" else "")
        monkeypatch.setenv("OPENAI_API_KEY", "test")
        monkeypatch.setenv("ANTHROPIC_API_KEY", "test")
        outcome = plan_from_text("put it there", humanoid_bundle.domain, context.world,
                                 context=context, backend=name, backend_options=options)
        body = server.requests[0]["body"]
    messages = body.get("messages", [])
    user = next(m for m in reversed(messages) if m["role"] == "user")
    text = user["content"] if isinstance(user["content"], str) else " ".join(
        part.get("text", "") for part in user["content"])
    assert "the robot is at shelf" in text
    assert "the robot holds cup" in text
    assert '"it" is cup' in text and '"there" is shelf' in text and '"back" is table' in text
    assert outcome.status == "planned"
    # what the model's goal names is what the session records for the next turn
    assert outcome.spec.mentioned and outcome.spec.mentioned[-1] in ("cup", "shelf")


# A 200 whose body is not the protocol's reply is the server's fault: a BackendError with the
# body's start (retried like any transient failure), never a Python exception from our code.
@pytest.mark.parametrize("name", BACKENDS)
@pytest.mark.parametrize("body", ["this is not json", '{"choices": []}', "[]", '{"content": 5}',
                                  '{"message": null}', "null"])
def test_a_reply_that_is_not_the_protocol_is_a_backend_error(name, body, humanoid_bundle):
    with pytest.raises((BackendError, BackendUnavailableError)):
        run(name, [Reply(raw=body)] * 3, humanoid_bundle)


@pytest.mark.parametrize("name", BACKENDS)
def test_the_timeout_bounds_every_model_call_and_retry(name, humanoid_bundle, monkeypatch):
    import time

    from lingua_pddl.pipeline import plan_from_text

    monkeypatch.setenv("OPENAI_API_KEY", "test")
    monkeypatch.setenv("ANTHROPIC_API_KEY", "test")
    with FakeServer(name, [Reply(GOOD, delay=20.0)] * 3) as server:
        options = {"model": "m", "timeout": 30.0}
        options["host" if name == "ollama" else "base_url"] = server.url + (
            "/v1" if name == "openai" else "")
        started = time.monotonic()
        with pytest.raises(BackendTimeoutError):
            plan_from_text("go to the table", humanoid_bundle.domain, humanoid_bundle.world,
                           backend=name, backend_options=options, timeout=2.0)
        elapsed = time.monotonic() - started
    assert elapsed < 10  # not 3 attempts x 30 s: one call cut at 2 s, and no retry after it
