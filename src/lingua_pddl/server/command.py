# SPDX-License-Identifier: MIT
"""`lingua-plan serve`: check the options, build the session and its executor, run uvicorn."""

from __future__ import annotations

import argparse
import socket
import sys
from typing import TYPE_CHECKING

from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.exit_codes import ExitCode

if TYPE_CHECKING:
    from types import FrameType

    from lingua_pddl.server.hub import Hub

WEB_INSTALL = "pip install 'lingua-pddl[web]'"


def serve(args: argparse.Namespace) -> int:
    """Serve the dashboard and the API until Ctrl-C (or SIGTERM)."""
    from lingua_pddl import options
    from lingua_pddl.server.addresses import is_loopback

    loopback = is_loopback(args.host)
    if args.token is not None and not (args.token.isascii() and args.token.isprintable()
                                       and args.token.strip() == args.token and args.token):
        raise CapabilityError("--token: use printable ASCII without spaces at its ends",
                              fix="e.g. --token $(python3 -c 'import secrets; "
                              "print(secrets.token_urlsafe())')")
    if not loopback and not args.token:
        raise CapabilityError(f"--host {args.host}: other machines could reach the robot "
                              "without a token", fix="add --token SECRET (clients send "
                              "'Authorization: Bearer SECRET'), or serve on 127.0.0.1")
    try:
        import uvicorn

        from lingua_pddl.server.app import create_app
    except ImportError as e:
        raise BackendUnavailableError(f"the web server needs FastAPI and uvicorn ({e.name} "
                                      "is not installed)", install=WEB_INSTALL) from None
    from lingua_pddl.cli_args import plan_settings, recovery_policy, simulated_executor
    from lingua_pddl.loading import load_robot

    domain, world = load_robot(args.domain, args.problem)
    fail = options.capability_counts(args.fail, domain)
    if fail and args.executor != "sim":
        raise CapabilityError("--fail injects failures in simulation only",
                              fix="leave --fail out with --executor ros (give it to the mock "
                              "robot: lingua-plan ros mock-robot --fail ...)")
    sock = _listen(args.host, args.port)  # a port in use is refused before anything starts
    hub: Hub
    if args.executor == "ros":
        from lingua_pddl.ros import require_rclpy
        from lingua_pddl.server.ros_hub import RosHub

        require_rclpy()
        try:
            hub = RosHub(args.namespace, domain, timeout=args.timeout,
                         connect_timeout=args.connect_timeout)
        except BaseException:
            sock.close()
            raise
    else:
        from lingua_pddl.server.hub import SessionHub
        from lingua_pddl.session import Session

        session = Session(domain, world, plan_settings(args, domain), dialogue=True)
        hub = SessionHub(session, lambda run_fail: simulated_executor(args, domain, run_fail),
                         policy=recovery_policy(args), fail=fail)
    port = sock.getsockname()[1]
    shown = f"[{args.host}]" if ":" in args.host else args.host
    config = uvicorn.Config(create_app(hub, token=args.token, loopback=loopback),
                            log_level="warning", access_log=False, timeout_graceful_shutdown=2,
                            lifespan="off")
    class Server(uvicorn.Server):
        def handle_exit(self, sig: int, frame: FrameType | None) -> None:
            hub.close()  # open event streams end now: the graceful stop has none to wait for
            super().handle_exit(sig, frame)

    server = Server(config)
    print(f"lingua-plan: serving {domain.name} on http://{shown}:{port}/ (API docs at /docs; "
          "Ctrl-C stops)", file=sys.stderr, flush=True)
    try:
        server.run(sockets=[sock])
    finally:
        hub.close()
        sock.close()
    return ExitCode.OK


def _listen(host: str, port: int) -> socket.socket:
    """A listening socket on host:port (port 0: any free port, printed at start)."""
    try:
        infos = socket.getaddrinfo(host.strip("[]"), port, type=socket.SOCK_STREAM)
    except socket.gaierror as e:
        raise CapabilityError(f"--host {host}: {e.strerror}", fix="give an address or a "
                              "name this machine resolves, e.g. 127.0.0.1") from None
    family, kind, proto, _, address = infos[0]
    sock = socket.socket(family, kind, proto)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(address)
        sock.listen(128)
    except OSError as e:
        sock.close()
        raise CapabilityError(f"--port {port}: cannot listen on {host}:{port} ({e.strerror})",
                              fix="choose another --port, or stop what uses it") from None
    sock.set_inheritable(True)
    return sock
