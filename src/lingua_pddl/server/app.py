# SPDX-License-Identifier: MIT
"""The FastAPI application of `lingua-plan serve`: the routes, the limits, the token, errors.

`create_app(hub)` serves the dashboard at `/`, the API under `/api` (see README.md in this
folder) and OpenAPI docs at `/docs`. Every error is JSON `{"error": "one line"}`; no traceback
leaves the server.
"""

from __future__ import annotations

import asyncio
import hmac
import json
import logging
from collections.abc import AsyncIterator, Awaitable, Callable, MutableMapping
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field
from starlette.exceptions import HTTPException

from lingua_pddl.constraints import parse_constraints
from lingua_pddl.errors import BackendUnavailableError, CapabilityError, LinguaPddlError
from lingua_pddl.server.addresses import is_loopback
from lingua_pddl.server.hub import Busy, Hub, NotFound

logger = logging.getLogger(__name__)

STATIC = Path(__file__).parent / "static"
MAX_BODY = 64 * 1024  # bytes of a request body
MAX_TEXT = 2000  # characters of an instruction
MAX_GOALS = 100  # goal stages of one request
MAX_CONSTRAINTS = 100  # steps to avoid, and facts never to change, of one request
KEEP_ALIVE = 15.0  # seconds between comments on a quiet event stream
# The dashboard's pages: scripts and styles from this server only, nothing inline, no frames.
PAGE_POLICY = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
               "connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'self'")

Scope = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[MutableMapping[str, Any]]]
Send = Callable[[MutableMapping[str, Any]], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]


class PlanRequest(BaseModel):
    """An instruction, or goal stages (one string a stage: facts separated by commas)."""

    model_config = ConfigDict(extra="forbid")
    text: str | None = Field(default=None, examples=["go to the table and pick up the bottle"])
    goals: list[str] | None = Field(default=None, examples=[["robot_at(table)",
                                                             "holding(bottle)"]])
    avoid: list[str] = Field(default_factory=list, max_length=MAX_CONSTRAINTS,
                             examples=[["pick_up_object(object_name=cup)"]])
    never: list[str] = Field(default_factory=list, max_length=MAX_CONSTRAINTS,
                             examples=[["robot_at(kitchen)"]])


class ExecutionRequest(BaseModel):
    """A plan to run; `fail` makes the first N attempts of a capability fail (simulation)."""

    model_config = ConfigDict(extra="forbid")
    plan_id: str
    fail: dict[str, int] | None = Field(default=None, examples=[{"pick_up_object": 1}])


class Observation(BaseModel):
    """The facts true now, as the robot observed them."""

    model_config = ConfigDict(extra="forbid")
    facts: list[str] = Field(examples=[["robot_at(table)", "item_at(bottle,table)"]])


def create_app(hub: Hub, *, token: str | None = None, loopback: bool = True) -> FastAPI:
    """The application over `hub`; with `token`, `/api` needs `Authorization: Bearer TOKEN`.

    `loopback`: the server listens on a loopback address, so only requests that name a
    loopback host are answered (a page elsewhere cannot reach it through DNS rebinding).
    """
    app = FastAPI(title="lingua-pddl", summary="Plans a robot can run, proven against what it "
                  "declared it can do.", version=_version(), default_response_class=_Json,
                  redirect_slashes=False)
    _errors(app)
    _routes(app, hub)
    app.mount("/static", StaticFiles(directory=STATIC), name="static")
    app.add_middleware(_Guard, token=token, loopback=loopback)
    return app


def _routes(app: FastAPI, hub: Hub) -> None:
    @app.get("/", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(STATIC / "index.html", media_type="text/html")

    @app.get("/api/domain", summary="The capabilities, predicates and types")
    def domain() -> Response:
        return _json(hub.domain_json())

    @app.get("/api/world", summary="The objects and the facts true now")
    def world() -> Response:
        return _json(hub.world_json())

    @app.post("/api/world", summary="Observed facts: they replace the world's facts")
    def observe(body: Observation) -> Response:
        return _json(hub.observe(body.facts))

    @app.post("/api/plan", summary="An instruction or goal stages in, the plan object out")
    def plan(body: PlanRequest) -> Response:
        if (body.text is None) == (body.goals is None):
            raise CapabilityError("give 'text' or 'goals', not both or neither",
                                  fix='send {"text": "go to the table"}')
        constraints = parse_constraints(body.avoid, body.never)  # checked by the session
        if body.text is not None:
            text = body.text.strip()
            if not text:
                raise CapabilityError("'text' is empty", fix="send an instruction")
            if len(text) > MAX_TEXT:
                raise CapabilityError(f"the instruction has {len(text)} characters, more than "
                                      f"{MAX_TEXT}", fix="send a shorter instruction")
            obj = hub.plan_text(text, constraints)
        else:
            assert body.goals is not None
            if (not body.goals and not constraints) or len(body.goals) > MAX_GOALS:
                raise CapabilityError(f"'goals' must have 1 to {MAX_GOALS} stages",
                                      fix='send {"goals": ["holding(bottle)"]}')
            obj = hub.plan_goals(body.goals, constraints)
        if obj["status"] == "error":
            raise BackendUnavailableError(obj["reason"] or "the planner failed")
        return _json(obj)

    @app.get("/api/plans", summary="Every plan of the conversation, oldest first")
    def plans() -> Response:
        return _json({"plans": hub.plans_json()})

    @app.get("/api/plans/{plan_id}", summary="One plan object")
    def one_plan(plan_id: str) -> Response:
        return _json(hub.plan_json(plan_id))

    @app.get("/api/plans/{plan_id}/pddl", summary="The plan's task as PDDL")
    def plan_pddl(plan_id: str) -> Response:
        return _json(hub.plan_pddl(plan_id))

    @app.post("/api/executions", summary="Run a plan (one run at a time: 409 while one runs)")
    def execute(body: ExecutionRequest) -> Response:
        fail = hub.check_fail(body.fail) if body.fail else None
        return _json(hub.execute(body.plan_id, fail))

    @app.get("/api/executions", summary="Every run kept, oldest first")
    def executions() -> Response:
        return _json({"executions": hub.executions_json()})

    @app.get("/api/executions/{execution_id}", summary="A run: status, events, final state")
    def execution(execution_id: str) -> Response:
        return _json(hub.execution_json(execution_id))

    @app.post("/api/executions/{execution_id}/cancel", summary="Stop a run")
    def cancel(execution_id: str) -> Response:
        return _json(hub.cancel(execution_id))

    @app.get("/api/events", summary="Executor events, plans and world changes (SSE)",
             response_class=StreamingResponse)
    async def events() -> StreamingResponse:
        stream = hub.subscribe(asyncio.get_running_loop())

        async def body() -> AsyncIterator[str]:
            # One pending get, kept across keep-alives: a get cancelled by a timeout can lose
            # the message it had just taken (asyncio.wait_for before Python 3.12).
            getter: asyncio.Future[Any] | None = None
            try:
                yield ": connected\n\n"
                while True:
                    if getter is None:
                        getter = asyncio.ensure_future(stream.queue.get())
                    done, _ = await asyncio.wait({getter}, timeout=KEEP_ALIVE)
                    if not done:
                        yield ": keep-alive\n\n"
                        continue
                    message, getter = getter.result(), None
                    if message is None:  # the server stops
                        return
                    name, obj = message
                    head = f"event: {name}\n" if name else ""
                    yield f"{head}data: {json.dumps(obj)}\n\n"
            finally:
                if getter is not None:
                    getter.cancel()
                hub.unsubscribe(stream)

        return StreamingResponse(body(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache"})


class _Json(JSONResponse):
    """JSON written by `json.dumps` at once: the objects are plain already (no encoder pass)."""

    def render(self, content: Any) -> bytes:
        return json.dumps(content, separators=(",", ":")).encode()


def _json(obj: Any) -> Response:
    return _Json(obj)


def _errors(app: FastAPI) -> None:
    def error(status: int, message: str) -> JSONResponse:
        return JSONResponse({"error": message}, status_code=status)

    @app.exception_handler(RequestValidationError)
    async def invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
        return error(400, _validation_line(exc))

    @app.exception_handler(HTTPException)
    async def http(request: Request, exc: HTTPException) -> JSONResponse:
        message = exc.detail if exc.status_code != 404 else f"no such path: {request.url.path}"
        return error(exc.status_code, str(message))

    @app.exception_handler(CapabilityError)
    async def bad(request: Request, exc: CapabilityError) -> JSONResponse:
        return error(400, str(exc))

    @app.exception_handler(NotFound)
    async def missing(request: Request, exc: NotFound) -> JSONResponse:
        return error(404, str(exc.args[0]))

    @app.exception_handler(Busy)
    async def busy(request: Request, exc: Busy) -> JSONResponse:
        return error(409, str(exc))

    @app.exception_handler(LinguaPddlError)
    async def unavailable(request: Request, exc: LinguaPddlError) -> JSONResponse:
        return error(503, str(exc))

    @app.exception_handler(Exception)
    async def internal(request: Request, exc: Exception) -> JSONResponse:
        logger.error("internal error on %s %s", request.method, request.url.path, exc_info=exc)
        return error(500, f"internal error: {type(exc).__name__} (a bug in lingua-plan: please "
                     "report it with the request)")


def _validation_line(exc: RequestValidationError) -> str:
    """The first problem of a request body, in one line."""
    errors = exc.errors()
    if not errors:
        return "invalid request"
    first = errors[0]
    if first.get("type") == "json_invalid":
        return "the body is not valid JSON"
    where = ".".join(str(p) for p in first.get("loc", ()) if p != "body")
    message = str(first.get("msg", "invalid"))
    return f"{where}: {message}" if where else message


class _Guard:
    """Before any route: the Host, the token, the body's type and size; page headers after."""

    def __init__(self, app: ASGIApp, *, token: str | None, loopback: bool) -> None:
        self.app = app
        self.token = token
        self.loopback = loopback

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1")
                   for k, v in scope.get("headers", ())}
        path: str = scope.get("path", "")
        refusal = self._refusal(scope["method"], path, headers)
        if refusal is not None:
            status, message = refusal
            await JSONResponse({"error": message}, status_code=status)(scope, receive, send)
            return
        page = path == "/" or path.startswith("/static/")  # the dashboard's own files

        async def send_with_headers(message: MutableMapping[str, Any]) -> None:
            if message["type"] == "http.response.start":
                extra = [(b"x-content-type-options", b"nosniff"),
                         (b"referrer-policy", b"no-referrer")]
                if page:
                    extra += [(b"content-security-policy", PAGE_POLICY.encode()),
                              (b"x-frame-options", b"DENY")]
                message["headers"] = list(message.get("headers", [])) + extra
            await send(message)

        await self.app(scope, _limited(receive), send_with_headers)

    def _refusal(self, method: str, path: str, headers: dict[str, str]) -> tuple[int, str] | None:
        if self.loopback and not is_loopback(_host_name(headers.get("host", ""))):
            return 400, "this server answers requests to 127.0.0.1 or localhost only"
        if self.token is not None and not _public(path):
            scheme, _, given = headers.get("authorization", "").partition(" ")
            if scheme.lower() != "bearer" or not hmac.compare_digest(
                    given.strip().encode("latin-1"), self.token.encode("latin-1")):
                return 401, "a token is needed: send 'Authorization: Bearer TOKEN'"
        if method in ("POST", "PUT", "PATCH"):
            length = headers.get("content-length")
            if length is not None and (not length.isdigit() or int(length) > MAX_BODY):
                return 413, f"the body is over {MAX_BODY // 1024} KiB"
            kind = headers.get("content-type", "").split(";")[0].strip().lower()
            has_body = length not in (None, "0") or "transfer-encoding" in headers
            if has_body and kind != "application/json":
                return 400, "send the body as JSON (Content-Type: application/json)"
        return None


def _limited(receive: Receive) -> Receive:
    """`receive` that stops a body without Content-Length once it passes MAX_BODY."""
    seen = 0

    async def limited() -> MutableMapping[str, Any]:
        nonlocal seen
        message = await receive()
        if message["type"] == "http.request":
            seen += len(message.get("body", b""))
            if seen > MAX_BODY:
                raise _TooLarge
        return message

    return limited


class _TooLarge(HTTPException):
    def __init__(self) -> None:
        super().__init__(413, f"the body is over {MAX_BODY // 1024} KiB")


def _public(path: str) -> bool:
    """The page and the API's description: no robot data; a browser fetches them tokenless.

    The page then asks for the token and sends it with every API request.
    """
    return path in ("/", "/docs", "/redoc", "/openapi.json") or path.startswith("/static/")


def _host_name(host: str) -> str:
    """The name in a Host header, without its port."""
    if host.startswith("["):
        return host.split("]", 1)[0] + "]"
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("lingua-pddl")
    except PackageNotFoundError:
        return "0"
