"""What keeps `navplan serve` reachable under slow, idle or hostile clients.

20,000 half-open connections (connect, then nothing or half a request head) from one local
process made /healthz unreachable and wrote 806 MB of accept-error tracebacks in 40 s:
uvicorn times out nothing before a connection's first answer, its keep-alive timer stops at
the first byte of the next request, and it accepts until the process runs out of file
descriptors. Here:

- :class:`ConnectionGuard` and its protocol (a subclass of uvicorn's h11 one, passed as
  ``uvicorn.Config(http=...)``: uvicorn has no hook for either rule): a connection must deliver
  a complete request head within ``header_timeout_s`` of opening and of each answer, else it
  is closed (408 where half a head came); at most ``max_connections`` are open, and one more
  closes the longest idle one (no request in progress) instead of waiting in the kernel's
  backlog behind them. A request in progress is never cut.
- :class:`RepeatedLogLimit`: a few identical log records a second, then one line saying how
  many more were dropped.
- :class:`HostCheck`: only the Host names the service answers to (a browser page that
  rebinds its own name to 127.0.0.1 must not reach a local service).
"""
from __future__ import annotations

import asyncio
import ipaddress
import json
import logging
import socket
import threading
import time
from collections import OrderedDict

from uvicorn.protocols.http.h11_impl import H11Protocol

LOCAL_HOST_NAMES = ("localhost", "127.0.0.1", "::1")


def _raw_response(status: int, reason: str, detail: str) -> bytes:
    """A whole HTTP/1.1 answer that closes the connection, for where h11 cannot write one
    (no request head has arrived, so h11 has no request to answer)."""
    body = json.dumps({"detail": detail}).encode()
    return (f"HTTP/1.1 {status} {reason}\r\ncontent-type: application/json\r\n"
            f"content-length: {len(body)}\r\nconnection: close\r\n\r\n").encode() + body


class ConnectionGuard:
    """The open connections of one server, the idle ones oldest first, and their budgets.
    The event loop is the only caller: no locks."""

    def __init__(self, max_connections: int, header_timeout_s: float):
        self.max_connections = max_connections
        self.header_timeout_s = header_timeout_s
        self.open: set = set()
        self.idle: OrderedDict = OrderedDict()   # connection -> None, longest idle first
        self.evicted = 0        # idle connections closed to make room
        self.refused = 0        # new connections answered 503: every open one was busy
        self.timed_out = 0      # connections closed for not sending a request head in time

    def protocol(self) -> type:
        """The uvicorn protocol class bound to this guard (``uvicorn.Config(http=...)``)."""
        return type("GuardedH11Protocol", (GuardedH11Protocol,), {"guard": self})

    def admit(self, conn) -> bool:
        """Make room for ``conn`` by closing the longest idle connections; False (and ``conn``
        answered 503 and closed) where every open connection has a request in progress."""
        while len(self.open) >= self.max_connections and self.idle:
            oldest, _ = self.idle.popitem(last=False)
            self.forget(oldest)
            self.evicted += 1
            oldest.transport.abort()    # idle: nothing of an answer is lost
        if len(self.open) >= self.max_connections:
            self.refused += 1
            conn.transport.write(_raw_response(
                503, "Service Unavailable",
                f"the server has {self.max_connections} connections with requests in "
                "progress (its --max-connections); try again shortly"))
            conn.transport.close()
            return False
        self.open.add(conn)
        self.idle[conn] = None
        return True

    def busy(self, conn) -> None:
        self.idle.pop(conn, None)

    def rest(self, conn) -> None:
        if conn in self.open:
            self.idle[conn] = None
            self.idle.move_to_end(conn)

    def forget(self, conn) -> None:
        self.open.discard(conn)
        self.idle.pop(conn, None)


# Linux only: acknowledge what came at once (the kernel leaves quick-ack mode by itself, so it
# is asked again at each read)
_QUICKACK = getattr(socket, "TCP_QUICKACK", None)


def quick_ack(transport) -> None:
    """Acknowledge the bytes just read now, not after the kernel's delayed-ACK wait: a client
    that sends a request's head and its body in two writes with Nagle on (Python's
    http.client, and so requests, do) holds the body back until the head is acknowledged,
    and on a kept-open connection that wait was ~40 ms of every POST."""
    sock = transport.get_extra_info("socket") if _QUICKACK is not None else None
    if sock is not None:
        try:
            sock.setsockopt(socket.IPPROTO_TCP, _QUICKACK, 1)
        except OSError:      # not a TCP socket (a Unix one), or already closed
            pass


class GuardedH11Protocol(H11Protocol):
    """uvicorn's h11 protocol with a request-head deadline and :class:`ConnectionGuard`'s
    limit. The deadline is armed when the connection opens and after each answer, and only a
    complete request head disarms it; uvicorn's own keep-alive timer starts only after a first
    answer and stops at the next byte, so half a head held a connection forever."""

    guard: ConnectionGuard   # set by ConnectionGuard.protocol()
    _head_deadline: asyncio.TimerHandle | None

    def connection_made(self, transport) -> None:
        self._head_deadline = None
        self._head_begun = False      # some bytes of the next request head have arrived
        super().connection_made(transport)
        if self.guard.admit(self):
            self._arm_head_deadline()

    def connection_lost(self, exc) -> None:
        self._disarm_head_deadline()
        self.guard.forget(self)
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        if data and not self._in_request():
            self._head_begun = True
        quick_ack(self.transport)
        super().data_received(data)

    def handle_events(self) -> None:
        super().handle_events()
        if self._in_request():    # a whole head came: the app has the request now
            self._disarm_head_deadline()
            self._head_begun = False
            self.guard.busy(self)

    def on_response_complete(self) -> None:
        quick_ack(self.transport)   # before the next request's head: acknowledged on arrival
        super().on_response_complete()   # may start a pipelined request (handle_events)
        if not self.transport.is_closing() and not self._in_request():
            self._arm_head_deadline()
            self.guard.rest(self)

    def _in_request(self) -> bool:
        return self.cycle is not None and not self.cycle.response_complete

    def _arm_head_deadline(self) -> None:
        self._disarm_head_deadline()
        self._head_deadline = self.loop.call_later(self.guard.header_timeout_s,
                                                   self._head_too_late)

    def _disarm_head_deadline(self) -> None:
        if self._head_deadline is not None:
            self._head_deadline.cancel()
            self._head_deadline = None

    def _head_too_late(self) -> None:
        self._head_deadline = None
        if self.transport.is_closing() or self._in_request():
            return
        self.guard.forget(self)
        self.guard.timed_out += 1
        if self._head_begun:   # a client that is sending deserves to hear why
            self.transport.write(_raw_response(
                408, "Request Timeout",
                f"the request head did not arrive within {self.guard.header_timeout_s:g} s"))
            self.transport.close()
        else:                  # an idle connection: closing it is the keep-alive's end
            self.transport.abort()


class RepeatedLogLimit(logging.Filter):
    """At most ``per_window`` records of one message (logger, level and text before its
    arguments) per ``window_s``; the rest are dropped and counted, and when the window ends
    one line says how many ("... (N more like this suppressed in the last 1 s)"). A flood of
    half-open connections made uvicorn and asyncio log the same lines thousands of times a
    second, a traceback each."""

    def __init__(self, per_window: int = 5, window_s: float = 1.0, max_messages: int = 1000):
        super().__init__()
        self.per_window, self.window_s, self.max_messages = per_window, window_s, max_messages
        self.windows: dict = {}
        self.lock = threading.Lock()   # the summary is written from a timer thread

    def filter(self, record: logging.LogRecord) -> bool:
        if getattr(record, "navplan_summary", False):
            return True
        key = (record.name, record.levelno, str(record.msg))
        now = time.monotonic()
        with self.lock:
            window = self.windows.get(key)
            if window is None or now - window["start"] >= self.window_s:
                if len(self.windows) >= self.max_messages:   # many distinct messages: forget
                    self.windows = {k: w for k, w in self.windows.items()
                                    if now - w["start"] < self.window_s or w["suppressed"]}
                window = {"start": now, "passed": 0, "suppressed": 0, "record": record}
                self.windows[key] = window
            if window["passed"] < self.per_window:
                window["passed"] += 1
                return True
            window["suppressed"] += 1
            first = window["suppressed"] == 1
        if first:
            timer = threading.Timer(max(0.0, window["start"] + self.window_s - now),
                                    self._summarise, (window,))
            timer.daemon = True
            timer.start()
        return False

    def _summarise(self, window: dict) -> None:
        with self.lock:
            n, window["suppressed"] = window["suppressed"], 0
        if not n:
            return
        like = window["record"]
        text = like.getMessage().splitlines()[0] if like.getMessage() else str(like.msg)
        logging.getLogger(like.name).log(
            like.levelno, "%s (%d more like this suppressed in the last %g s)", text, n,
            self.window_s, extra={"navplan_summary": True})


LIMITED_LOGGERS = ("uvicorn.error", "asyncio")


def install_log_limits(per_window: int = 5, window_s: float = 1.0,
                       loggers=LIMITED_LOGGERS) -> RepeatedLogLimit:
    """One :class:`RepeatedLogLimit` on each of ``loggers`` (after uvicorn configured its
    logging: uvicorn.Config does that). A logger's filters see only its own records, and the
    flood's come straight from these two."""
    limit = RepeatedLogLimit(per_window, window_s)
    for name in loggers:
        logging.getLogger(name).addFilter(limit)
    return limit


def host_name(header: str) -> str:
    """The host of a Host header, lower case, without its port or IPv6 brackets."""
    h = header.strip().lower()
    if h.startswith("["):
        return h[1:h.find("]")] if "]" in h else h[1:]
    return h.rsplit(":", 1)[0] if h.count(":") == 1 else h


def default_allowed_hosts(bound_address: str) -> list[str] | None:
    """The Host names a server bound to ``bound_address`` answers by default: on a loopback
    address only this machine's own names (no other page can then reach it by rebinding a
    name of its own to 127.0.0.1); on any other, every name (None): the clients reach it by
    addresses and names this process cannot know."""
    if not is_loopback(bound_address):
        return None
    return sorted({*LOCAL_HOST_NAMES, bound_address.lower()})


def is_loopback(bound_address: str) -> bool:
    try:
        return ipaddress.ip_address(bound_address).is_loopback
    except ValueError:
        return False


class HostCheck:
    """ASGI middleware: a request whose Host header is none of ``allowed`` is a 400 with the
    API's one-line detail. An entry "*.example.org" allows its subdomains, "*" every name."""

    def __init__(self, app, allowed):
        self.app = app
        self.any = "*" in allowed
        self.exact = {host_name(a) for a in allowed if not a.startswith("*")}
        self.suffixes = tuple(a[1:].lower() for a in allowed if a.startswith("*."))

    def allows(self, host: str) -> bool:
        return self.any or host in self.exact or (bool(self.suffixes) and
                                                  host.endswith(self.suffixes))

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or self.any:
            return await self.app(scope, receive, send)
        header = next((v for k, v in scope.get("headers", ()) if k == b"host"), None)
        host = host_name(header.decode("latin-1")) if header is not None else ""
        if self.allows(host):
            return await self.app(scope, receive, send)
        said = f"the Host {host[:80]!r}" if header is not None else "a request without Host"
        body = json.dumps({"detail": f"{said} is not one this server answers to (its "
                                     "--allowed-hosts)"}).encode()
        await send({"type": "http.response.start", "status": 400,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})
