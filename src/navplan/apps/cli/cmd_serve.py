"""`navplan serve`: the HTTP service (navplan.apps.http.serve) with a model loaded once."""
from __future__ import annotations

import socket
import sys

from ...api import Navigator
from ...core.errors import NavplanError
from ...maps.mapfile import load_building, load_map
from ...core.paths import EXAMPLE_FLOOR, EXAMPLE_MAP_NAME
from ..http.lane_worker import LARGE_TIMEOUT_S   # no fastapi nor uvicorn there: cheap

from .common import (add_bundled_model_arg, add_device_arg, body_bytes_int, host_names_arg,
                     port_int, positive_int, threads_int, timeout_seconds)

SHUTDOWN_GRACE_S = 1.0   # what requests in flight get after SIGTERM before they are cancelled
# Defaults of the guards against slow clients (navplan.apps.http.guard), kept here so that
# `navplan serve --help` does not import uvicorn.
HEADER_TIMEOUT_S = 10.0
BODY_TIMEOUT_S = 30.0
# A robot's planner has tens of clients; the limit is for hostile ones. Past it every new
# connection closes an idle one, so a slow client holding more than the limit makes the
# server churn: 2,000 held against 1,000, /healthz took up to 1.3-2.2 s on a loaded 2-core
# machine, against 4,096 at most 0.4-0.7 s (scripts/slow_clients.py). 4,096 connections are
# ~20% of the fd limit there.
MAX_CONNECTIONS = 4096
FD_HEADROOM = 100   # files the process holds besides connections: model, worker pipes, logs


def register(sub) -> None:
    p = sub.add_parser("serve", help="serve POST /translate over HTTP",
                       description="Serve the translator over HTTP (FastAPI + uvicorn): POST "
                                   "/translate, GET /healthz, docs at /docs.")
    add_bundled_model_arg(p)
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=port_int, default=8000)
    p.add_argument("--map", action="append", default=[], metavar="NAME=FILE",
                   help="register a map file under a name (repeatable; default: the "
                        "bundled example floor as example-floor)")
    p.add_argument("--threads", type=threads_int, default=1, help="torch threads (default 1)")
    add_device_arg(p)
    p.add_argument("--max-batch", type=positive_int, default=32, help="most requests decoded together")
    p.add_argument("--max-body", type=body_bytes_int, default=1_000_000,
                   help="body size limit in bytes (at least 1024)")
    p.add_argument("--max-attention", type=positive_int, default=50_000, metavar="N",
                   help="most attention weights in one answer; bigger maps show the triplets "
                        "attended to most (default 50000)")
    p.add_argument("--max-connections", type=positive_int, default=None, metavar="N",
                   help=f"most open connections; one more closes the longest idle one "
                        f"(default {MAX_CONNECTIONS}, or half the open-file limit where that "
                        f"is lower)")
    p.add_argument("--header-timeout", type=timeout_seconds, default=HEADER_TIMEOUT_S,
                   metavar="S", help="a connection that has not sent a whole request head "
                                     "within S seconds of opening or of its last answer is "
                                     f"closed (default {HEADER_TIMEOUT_S:g})")
    p.add_argument("--body-timeout", type=timeout_seconds, default=BODY_TIMEOUT_S,
                   metavar="S", help="a request whose body has not all arrived S seconds "
                                     f"after its head is a 408 (default {BODY_TIMEOUT_S:g})")
    p.add_argument("--large-timeout", type=timeout_seconds, default=LARGE_TIMEOUT_S,
                   metavar="S", help="a request on a big inline map (decoded in the large "
                                     "lane's process) still running S seconds after the lane "
                                     "took it up is stopped and answered 504, and the lane "
                                     f"starts afresh (default {LARGE_TIMEOUT_S:g})")
    p.add_argument("--allowed-hosts", type=host_names_arg, default=None, metavar="H,H",
                   help="the Host header names answered, comma-separated ('*.example.org', "
                        "'*': any); others are a 400 (default: on a loopback --host "
                        "localhost, 127.0.0.1 and ::1; on any other address any name)")
    p.add_argument("--log-level", default="warning",
                   choices=("critical", "error", "warning", "info", "debug", "trace"))
    p.set_defaults(func=run)


def parse_map_args(specs):
    maps = {}
    for spec in specs:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            raise NavplanError("--map wants NAME=FILE", token=spec)
        if name in maps:
            raise NavplanError("map name given twice", token=name)
        from ..http.serve import check_map_name   # before the map and the model load
        maps[check_map_name(name)] = load_building(path)    # a map, or a building
    return maps


def bind(host: str, port: int):
    """A listening-ready socket on host:port, or a NavplanError saying why not (port in use,
    unknown host). Binding ourselves, before "serving on" is printed, is what lets a taken port
    be a one-line error with exit 2 instead of uvicorn's log line and exit 3 after the banner."""

    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    except (socket.gaierror, UnicodeError) as e:
        raise NavplanError(f"cannot listen on {host}:{port}: unknown host ({e})",
                           token=host) from None
    family, _, _, _, addr = infos[0]
    sock = socket.socket(family, socket.SOCK_STREAM)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        # no Nagle: a small answer goes out at once instead of waiting up to 40 ms for the
        # client's delayed ACK on a kept-open connection (accepted sockets inherit it)
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        sock.bind(addr)
    except OSError as e:
        sock.close()
        raise NavplanError(f"cannot listen on {host}:{port}: {e.strerror or e}") from None
    sock.set_inheritable(True)
    return sock


def connection_limit(asked: int | None) -> int:
    """--max-connections, checked against the open-file limit: each connection is a file, and
    a process out of them cannot accept even /healthz (asyncio then logs a traceback per
    try). Left out: MAX_CONNECTIONS, or half the limit where that is lower."""
    import resource   # POSIX only: where the server runs, not where --help is read
    soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    room = soft - FD_HEADROOM if soft != resource.RLIM_INFINITY else None
    if asked is None:
        return MAX_CONNECTIONS if room is None else max(1, min(MAX_CONNECTIONS, soft // 2))
    if room is not None and asked > room:
        raise NavplanError(f"--max-connections {asked} is more than this process can open "
                           f"(its open-file limit is {soft}, ulimit -n; at most {max(room, 1)} "
                           f"leaves room for its other files)")
    return asked


def exposure_warning(bound_address: str) -> str | None:
    """The line `navplan serve` prints where it listens beyond this machine, else None."""
    from ..http.guard import is_loopback   # no uvicorn there: cheap
    if is_loopback(bound_address):
        return None
    return (f"navplan: warning: listening on {bound_address}, not only this machine, and the "
            "service has no authentication: anyone who can reach the port can use it (put "
            "it behind a reverse proxy that authenticates: docs/http.md#security)")


def run(args) -> int:

    import uvicorn    # fastapi and uvicorn (heavy): imported when the server starts

    from ..http.serve import create_app
    maps = parse_map_args(args.map)
    if not args.map:   # so that plain `navplan serve` has something to show on its page
        maps = {EXAMPLE_MAP_NAME: load_map(EXAMPLE_FLOOR)}
    from ..http.guard import (ConnectionGuard, default_allowed_hosts,   # uvicorn: as above
                              install_log_limits)
    max_connections = connection_limit(args.max_connections)
    sock = bind(args.host, args.port)
    bound = sock.getsockname()[0]
    allowed_hosts = args.allowed_hosts
    if allowed_hosts is None:
        allowed_hosts = default_allowed_hosts(bound)
    nav = Navigator.load(args.model, threads=args.threads, device=args.device)
    app = create_app(nav, maps, max_body=args.max_body, max_batch=args.max_batch,
                     max_attention=args.max_attention, warm_lane=True,
                     body_timeout_s=args.body_timeout, allowed_hosts=allowed_hosts,
                     large_timeout_s=args.large_timeout)
    guard = ConnectionGuard(max_connections, args.header_timeout)
    # On SIGTERM/SIGINT uvicorn waits for requests in flight; a decode on a big map can take
    # minutes, so they get SHUTDOWN_GRACE_S and are then cancelled (their threads die with the
    # process: uvicorn ends it by re-raising the signal). The guard's protocol closes a kept-
    # open connection --header-timeout after its last answer, before uvicorn's keep-alive.
    config = uvicorn.Config(app, log_level=args.log_level, timeout_keep_alive=30,
                            # (uvicorn annotates int; it waits with asyncio, which takes a float)
                            timeout_graceful_shutdown=SHUTDOWN_GRACE_S,  # type: ignore[arg-type]
                            http=guard.protocol())
    install_log_limits()   # after uvicorn.Config: it sets up uvicorn's loggers
    print(f"navplan: serving {nav.path} on http://{args.host}:{args.port} "
          f"(maps: {', '.join(maps) or 'none'}; docs at /docs)", file=sys.stderr, flush=True)
    print(f"navplan: open http://{args.host}:{args.port}/ in a browser for the page",
          file=sys.stderr, flush=True)
    warning = exposure_warning(bound)
    if warning:
        print(warning, file=sys.stderr, flush=True)
    uvicorn.Server(config).run(sockets=[sock])
    return 0
