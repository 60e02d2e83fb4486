"""Slow, idle and hostile clients cannot starve `navplan serve` (navplan.apps.http.guard):
a request head must arrive within --header-timeout of a connection's opening and of each
answer, a body within --body-timeout of its head; past --max-connections the longest idle
connection makes room and a request in progress is never cut; only the allowed Host names
are answered; repeated log lines are counted, not written. `scripts/slow_clients.py` holds
2,000 half-open connections and times /healthz (results/slow-clients.json)."""
from __future__ import annotations

import json
import logging
import socket
import time

import httpx
import pytest

from conftest import EXAMPLES, live_server, run_cli, tiny_checkpoint

TEXT = "go out of the office and turn left"
TRANSLATE = json.dumps({"instruction": TEXT, "map": "floor", "start": "O-0"}).encode()


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("slow") / "tiny.pt")


@pytest.fixture(scope="module")
def quick(ckpt):
    """Short budgets: a head within 1 s, a body within 1 s."""
    yield from live_server(["--model", str(ckpt), "--map", f"floor={EXAMPLES / 'floor.json'}",
                            "--max-connections", "20", "--header-timeout", "1",
                            "--body-timeout", "1"], start_timeout=240)


@pytest.fixture(scope="module")
def roomy(ckpt):
    """Budgets no test waits out: what closes a connection here is the connection limit."""
    yield from live_server(["--model", str(ckpt), "--map", f"floor={EXAMPLES / 'floor.json'}",
                            "--max-connections", "20", "--header-timeout", "120",
                            "--body-timeout", "120"], start_timeout=240)


def address(url: str) -> tuple[str, int]:
    host, port = url.removeprefix("http://").split(":")
    return host, int(port)


def read_answer(sock: socket.socket, timeout: float = 10.0):
    """(status, headers, body) of the one answer on ``sock``, or "closed" where the server
    closed it without a byte, or "open" where nothing came within ``timeout``."""
    sock.settimeout(timeout)
    data = b""
    try:
        while b"\r\n\r\n" not in data:
            chunk = sock.recv(65536)
            if not chunk:
                break
            data += chunk
        if not data:
            return "closed"
        head, _, body = data.partition(b"\r\n\r\n")
        lines = head.decode("latin-1").split("\r\n")
        headers = dict(line.lower().split(": ", 1) for line in lines[1:])
        while len(body) < int(headers.get("content-length", 0)):
            chunk = sock.recv(65536)
            if not chunk:
                break
            body += chunk
    except socket.timeout:
        return "open" if not data else "partial"
    except ConnectionResetError:
        return "closed" if not data else "partial"
    return int(lines[0].split()[1]), headers, body


def closed_within(sock: socket.socket, timeout: float) -> bool:
    return read_answer(sock, timeout) == "closed"


def request(path: str = "/healthz", host: str = "localhost") -> bytes:
    return f"GET {path} HTTP/1.1\r\nHost: {host}\r\n\r\n".encode()


def post_head(length: int) -> bytes:
    return (f"POST /translate HTTP/1.1\r\nHost: localhost\r\ncontent-type: application/json\r\n"
            f"content-length: {length}\r\n\r\n").encode()


# ------------------------------------------------------------------ budgets

def test_a_silent_connection_is_closed_after_the_header_timeout(quick):
    with socket.create_connection(address(quick)) as s:
        t0 = time.monotonic()
        assert closed_within(s, 15)
        assert time.monotonic() - t0 > 0.5     # by the budget, not at once


def test_half_a_request_head_is_a_408(quick):
    with socket.create_connection(address(quick)) as s:
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: localhost\r\n")
        status, headers, body = read_answer(s, 15)
        assert status == 408 and headers["connection"] == "close"
        assert json.loads(body) == {"detail": "the request head did not arrive within 1 s"}
        assert closed_within(s, 5)


def test_a_kept_open_connection_has_the_same_budget_after_each_answer(quick):
    """uvicorn's keep-alive timer stops at the next request's first byte: half a second head
    held the connection for good."""
    with socket.create_connection(address(quick)) as s:
        for _ in range(2):     # the budget starts again after each answer
            s.sendall(request())
            status, _, _ = read_answer(s)
            assert status == 200
            time.sleep(0.6)    # more than half the budget: a budget from the opening runs out
        s.sendall(b"GET /healthz HTTP/1.1\r\n")
        answer = read_answer(s, 15)
        assert answer != "open", "a half-sent head held the kept-open connection"
        assert answer[0] == 408


def test_a_body_that_does_not_arrive_is_a_408_and_the_connection_closes(quick):
    with socket.create_connection(address(quick)) as s:
        s.sendall(post_head(len(TRANSLATE)) + TRANSLATE[:10])
        status, headers, body = read_answer(s, 15)
        assert status == 408 and headers["connection"] == "close"
        assert json.loads(body) == {"detail": "the request body did not arrive within 1 s"}
        assert closed_within(s, 5)
    # a body that comes in time is answered as ever
    with socket.create_connection(address(quick)) as s:
        s.sendall(post_head(len(TRANSLATE)) + TRANSLATE)
        assert read_answer(s, 60)[0] == 200


# ------------------------------------------------------------------ the connection limit

def test_past_max_connections_the_longest_idle_make_room(roomy):
    """20 connections at most: 40 half-open ones leave /healthz answering, the oldest 20 of
    them closed, and a request whose body is still coming (in progress) untouched."""
    busy = socket.create_connection(address(roomy))
    busy.sendall(post_head(len(TRANSLATE)) + TRANSLATE[:10])
    time.sleep(0.3)              # its head is in: it is a request in progress now
    held = []
    try:
        for i in range(40):
            held.append(socket.create_connection(address(roomy)))
            if i % 2:
                held[-1].sendall(b"GET /healthz HTTP/1.1\r\n")    # half a head
        r = httpx.get(roomy + "/healthz", timeout=10)
        assert r.status_code == 200
        time.sleep(0.5)
        closed = [i for i, s in enumerate(held) if closed_within(s, 0.05)]
        assert len(closed) >= 20 and closed[:20] == list(range(20)), closed
        # the request in progress was never cut: its answer comes when its body does
        busy.sendall(TRANSLATE[10:])
        status, _, body = read_answer(busy, 60)
        assert status == 200 and json.loads(body)["executable"] is True
    finally:
        busy.close()
        for s in held:
            s.close()


def test_with_every_connection_busy_a_new_one_is_a_503(roomy):
    """Requests in progress are never cut: where all 20 are, the 21st hears why it is
    refused, and the server answers again as soon as they are done."""
    busy = []
    try:
        for _ in range(20):
            busy.append(socket.create_connection(address(roomy)))
            busy[-1].sendall(post_head(len(TRANSLATE)) + TRANSLATE[:10])
        time.sleep(0.5)
        with socket.create_connection(address(roomy)) as s:
            s.sendall(request())
            status, headers, body = read_answer(s, 10)
        assert status == 503 and headers["connection"] == "close"
        assert "20 connections with requests in progress" in json.loads(body)["detail"]
        for s in busy:
            s.sendall(TRANSLATE[10:])
        assert all(read_answer(s, 60)[0] == 200 for s in busy)
    finally:
        for s in busy:
            s.close()
    assert httpx.get(roomy + "/healthz", timeout=10).status_code == 200


# ------------------------------------------------------------------ Host names

@pytest.mark.parametrize("host,status", [
    ("localhost", 200), ("127.0.0.1", 200), ("LOCALHOST", 200), ("[::1]", 200),
    ("evil.example", 400), ("localhost.evil.example", 400), ("", 400)])
def test_a_loopback_server_answers_only_its_own_names(quick, host, status):
    """A page on evil.example that rebinds its name to 127.0.0.1 must not reach the service."""
    port = address(quick)[1]
    with socket.create_connection(address(quick)) as s:
        s.sendall(request(host=f"{host}:{port}" if host else ""))
        got, _, body = read_answer(s)
    assert got == status, body
    if status == 400:
        assert "is not one this server answers to (its --allowed-hosts)" in \
            json.loads(body)["detail"]


def test_host_check():
    from navplan.apps.http.guard import HostCheck, default_allowed_hosts, host_name
    assert host_name("LocalHost:8000") == "localhost" and host_name("[::1]:80") == "::1"
    assert host_name("::1") == "::1" and host_name("example.org") == "example.org"
    check = HostCheck(None, ["robot.example.org", "*.lab.example", "::1"])
    assert check.allows("robot.example.org") and check.allows("a.lab.example")
    assert not check.allows("lab.example") and not check.allows("other.org")
    assert HostCheck(None, ["*"]).allows("anything")
    assert default_allowed_hosts("127.0.0.1") == ["127.0.0.1", "::1", "localhost"]
    assert "127.0.0.2" in default_allowed_hosts("127.0.0.2")
    assert default_allowed_hosts("0.0.0.0") is None and default_allowed_hosts("10.1.2.3") is None


# ------------------------------------------------------------------ repeated log lines

class Collect(logging.Handler):
    def __init__(self):
        super().__init__()
        self.lines: list[str] = []

    def emit(self, record):
        self.lines.append(record.getMessage())


def test_repeated_log_records_are_counted_not_written():
    from navplan.apps.http.guard import RepeatedLogLimit
    log = logging.getLogger("navplan.test.flood")
    log.propagate = False
    out = Collect()
    log.addHandler(out)
    limit = RepeatedLogLimit(per_window=3, window_s=0.5)
    log.addFilter(limit)
    try:
        for i in range(1000):
            log.warning("Invalid HTTP request received.")
            log.error("socket.accept() out of system resource\nsocket: <%s>", i)
        log.warning("another message")
        assert out.lines.count("Invalid HTTP request received.") == 3
        assert sum(line.startswith("socket.accept()") for line in out.lines) == 3
        assert "another message" in out.lines
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and len(out.lines) < 9:
            time.sleep(0.05)
        assert ("Invalid HTTP request received. (997 more like this suppressed in the last "
                "0.5 s)") in out.lines, out.lines
        assert ("socket.accept() out of system resource (997 more like this suppressed in the "
                "last 0.5 s)") in out.lines, out.lines
        time.sleep(0.6)     # a new window: the message is written again
        log.warning("Invalid HTTP request received.")
        assert out.lines[-1] == "Invalid HTTP request received."
    finally:
        log.removeFilter(limit)
        log.removeHandler(out)


# ------------------------------------------------------------------ the command line

@pytest.fixture()
def serve_without_serving(monkeypatch):
    """Run `navplan serve ARGS` in this process up to uvicorn's serving: (exit code, stderr,
    the uvicorn.Config it was to serve with); the log filters it installs are taken off."""
    import uvicorn
    seen = {}

    def record(self, sockets=None):
        seen["config"] = self.config
        for sock in sockets or ():
            sock.close()
    monkeypatch.setattr(uvicorn.Server, "run", record)
    before = {name: list(logging.getLogger(name).filters) for name in ("uvicorn.error",
                                                                       "asyncio")}

    def run(argv):
        code, err = run_cli(argv)
        return code, err, seen.pop("config", None)
    yield run
    for name, filters in before.items():
        logging.getLogger(name).filters[:] = filters


def test_serve_wires_the_guards_and_warns_beyond_loopback(serve_without_serving, ckpt):
    from conftest import free_port
    from navplan.apps.http.guard import GuardedH11Protocol, HostCheck, RepeatedLogLimit
    code, err, config = serve_without_serving([
        "serve", "--model", str(ckpt), "--port", str(free_port()), "--max-connections", "7",
        "--header-timeout", "2.5"])
    assert code == 0, err
    assert "warning" not in err and "no authentication" not in err
    assert issubclass(config.http, GuardedH11Protocol)
    assert (config.http.guard.max_connections, config.http.guard.header_timeout_s) == (7, 2.5)
    assert isinstance(config.app, HostCheck) and config.app.exact == {"localhost", "127.0.0.1",
                                                                      "::1"}
    for name in ("uvicorn.error", "asyncio"):
        assert any(isinstance(f, RepeatedLogLimit) for f in logging.getLogger(name).filters)
    code, err, config = serve_without_serving([
        "serve", "--model", str(ckpt), "--host", "0.0.0.0", "--port", str(free_port())])
    assert code == 0, err
    warnings = [line for line in err.splitlines() if "warning" in line]
    assert len(warnings) == 1 and "no authentication" in warnings[0], err
    assert not isinstance(config.app, HostCheck)        # any name: clients' names are unknown
    assert config.http.guard.max_connections <= 4096
    code, err, config = serve_without_serving([
        "serve", "--model", str(ckpt), "--port", str(free_port()), "--allowed-hosts",
        "robot.example.org,*.lab.example"])
    assert code == 0 and config.app.exact == {"robot.example.org"}
    assert config.app.suffixes == (".lab.example",)


@pytest.mark.parametrize("argv,msg", [
    (["--header-timeout", "0"], "argument --header-timeout: 0 is out of range"),
    (["--body-timeout", "nan"], "argument --body-timeout: nan is out of range"),
    (["--header-timeout", "soon"], "'soon' is not a number of seconds"),
    (["--max-connections", "0"], "argument --max-connections: 0 is out of range"),
    (["--max-connections", "100000000"], "--max-connections 100000000 is more than this "
                                          "process can open"),
    (["--allowed-hosts", "http://robot:8000"], "is not a host name"),
    (["--allowed-hosts", "a,,b"], "is not a host name"),
])
def test_bad_guard_options_are_one_line(serve_without_serving, ckpt, argv, msg):
    code, err, config = serve_without_serving(["serve", "--model", str(ckpt), *argv])
    assert code == 2 and config is None, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert msg in err and "Traceback" not in err
    assert all(line.startswith("navplan") or line.startswith("usage") or line.startswith(" ")
               for line in lines), err
