"""``leo serve [--host 127.0.0.1] [--port 8000] [--tasks FILE.json]``: teach Leo from a web page.

Every argument is checked before the server starts: the host must resolve, the port must be
free, and a task file that exists must load. A host other than the loopback is allowed, and
announced loudly: anyone who can reach it can teach and save into the task file.

Ctrl-C, SIGTERM and SIGHUP stop it alike: every open tab's session stops and merges what it
learned into the task file, for at most ``STOP_WAIT`` seconds in all; a session still running
after that is left unsaved (and named), and the process exits all the same.
"""

import argparse
import contextlib
import errno
import ipaddress
import os
import signal
import socket
import sys
import time

from leo.arguments import PERCEPTION, PERCEPTION_HELP, int_in, learner_spec
from leo.errors import UsageError
from leo.paths import plan_outputs

PORT = int_in(0, 65535)
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
"""The signals that stop the server, saving what the open tabs learned."""
POLL = 0.2
"""Seconds between the main thread's looks at whether a stop signal came."""
LEARNER = learner_spec(("default", "paper", "qlearning", "qlearning-seeded"))
"""leo.learners.BUILTIN's names, spelled out so that parsing arguments imports no learner."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register ``leo serve``."""
    serve = subparsers.add_parser("serve", help="a local web page to teach Leo live")
    serve.add_argument("--host", default="127.0.0.1",
                       help="address to listen on (default: 127.0.0.1, this machine only)")
    serve.add_argument("--port", type=PORT, default=8000,
                       help=f"port, {PORT} (0: any free port; default: 8000)")
    serve.add_argument("--tasks", help="learned tasks: every session starts from this JSON "
                       "(created for this --learner if missing) and merges what it learns back "
                       "into it (locked, atomically)")
    serve.add_argument("--perception", type=PERCEPTION, default="state",
                       help=f"{PERCEPTION_HELP}: {PERCEPTION} (default: state)")
    serve.add_argument("--learner", type=LEARNER, default="default",
                       help=f"the learner every session teaches, {LEARNER} (default: default)")
    serve.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Check the arguments, then serve until Ctrl-C, SIGTERM or SIGHUP."""
    from leo.interaction.agent import PRIMITIVES
    from leo.learners import build, start_from
    from leo.web.server import STOP_WAIT, LeoServer

    check_port(args.host, args.port)
    learner = build(args.learner)
    tasks = None
    if args.tasks is not None:
        tasks = plan_outputs({"--tasks": args.tasks}, inputs={"--tasks": args.tasks})["--tasks"]
        start_from(learner, tasks.target, set(PRIMITIVES.values()))
    if not is_loopback(args.host):
        print(f"\n  WARNING: leo serve listens on {args.host}, not only on this machine: anyone "
              "who can reach it\n  can teach Leo here and save into the task file. "
              "Use --host 127.0.0.1 to keep it local.\n", file=sys.stderr)
    with StopSignals() as stop:
        server = LeoServer(args.host, args.port, tasks.target if tasks is not None else None,
                           perception=args.perception, learner=args.learner)
        print(f"leo serve: http://{args.host}:{server.port}/ (Ctrl-C stops)", flush=True)
        stop.wait()
        print(f"leo serve: stopping (saving what the open tabs learned, at most {STOP_WAIT:g} s)",
              flush=True)
        late = server.stop(STOP_WAIT)
    if late:
        numbers = ", ".join(str(tab.number) for tab in late)
        print(f"leo serve: session {numbers} did not stop within {STOP_WAIT:g} s; "
              "what it learned is not saved", file=sys.stderr, flush=True)
        os._exit(1)  # its thread is still running, and Python would wait for it at exit
    return 0


class StopSignals:
    """While in use, Ctrl-C, SIGTERM and SIGHUP only set a flag that :meth:`wait` looks at: no
    KeyboardInterrupt lands in the middle of starting or stopping the server."""

    def __init__(self) -> None:
        self.received: list[int] = []
        self._previous: dict[int, object] = {}

    def __enter__(self) -> "StopSignals":
        for number in STOP_SIGNALS:
            self._previous[number] = signal.signal(number, self._handle)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, set(STOP_SIGNALS))  # a parent may block them
        return self

    def __exit__(self, *exc: object) -> None:
        for number, handler in self._previous.items():
            signal.signal(number, handler)

    def wait(self) -> int:
        """Block until a stop signal came; return it."""
        while not self.received:
            time.sleep(POLL)
        return self.received[0]

    def _handle(self, number: int, frame: object) -> None:
        self.received.append(number)
        if number == signal.SIGHUP:  # the terminal is gone: what is still printed goes nowhere
            nowhere = os.open(os.devnull, os.O_WRONLY)
            for stream in (sys.stdout, sys.stderr):
                with contextlib.suppress(OSError, ValueError):
                    stream.flush()
                os.dup2(nowhere, stream.fileno())
            os.close(nowhere)


def is_loopback(host: str) -> bool:
    """Whether every address the host name resolves to is this machine's loopback."""
    try:
        infos = socket.getaddrinfo(host, None)
    except socket.gaierror:
        return False
    return all(ipaddress.ip_address(info[4][0]).is_loopback for info in infos)


def check_port(host: str, port: int) -> None:
    """Refuse a host that does not resolve or a port that is taken, before anything starts."""
    try:
        family, kind, proto, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
    except socket.gaierror as error:
        raise UsageError(f"--host {host}: cannot listen there ({error.strerror})") from None
    with socket.socket(family, kind, proto) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(address)
        except OSError as error:
            reason = "the port is in use" if error.errno == errno.EADDRINUSE else error.strerror
            option = "--port" if error.errno == errno.EADDRINUSE else "--host"
            shown = port if option == "--port" else host
            raise UsageError(f"{option} {shown}: cannot listen there ({reason})") from None
