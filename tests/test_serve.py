"""The real server: uvicorn in a subprocess on 127.0.0.1, a free port, httpx over HTTP."""
from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from conftest import EXAMPLES, live_server, tiny_checkpoint


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    ckpt = tiny_checkpoint(tmp_path_factory.mktemp("srv") / "tiny.pt")
    yield from live_server(["--model", str(ckpt), "--map", f"floor={EXAMPLES / 'floor.json'}",
                            "--max-body", "100000"], start_timeout=240)


def test_healthz_and_openapi(server):
    h = httpx.get(server + "/healthz").json()
    assert h["status"] == "ok" and h["maps"] == ["floor"] and h["model"]["model"] == "multihead"
    spec = httpx.get(server + "/openapi.json").json()
    assert "/translate" in spec["paths"]
    assert httpx.get(server + "/docs").status_code == 200


def test_translate_registered_and_inline(server):
    body = {"instruction": "go out of the office and turn left", "map": "floor", "start": "O-0"}
    r = httpx.post(server + "/translate", json=body)
    assert r.status_code == 200, r.text
    a = r.json()
    assert a["executable"] and a["nodes"][0] == "O-0" and a["map"] == "example-floor"
    body["map"] = json.loads((EXAMPLES / "floor.json").read_text())
    b = httpx.post(server + "/translate", json=body).json()
    assert b["behaviors"] == a["behaviors"]
    body["attention"] = True
    c = httpx.post(server + "/translate", json=body).json()
    assert len(c["attention"]["heads"]) == 2


def test_concurrent_requests_are_batched(server):
    import asyncio

    async def go():
        async with httpx.AsyncClient() as client:
            bodies = [{"instruction": f"walk down the corridor {'then turn left ' * (i % 3)}",
                       "map": "floor", "start": "O-1"} for i in range(30)]
            return await asyncio.gather(*(client.post(server + "/translate", json=b)
                                          for b in bodies))
    rs = asyncio.run(go())
    assert all(r.status_code == 200 for r in rs)
    h = httpx.get(server + "/healthz").json()
    assert h["translated"] >= 30


@pytest.mark.parametrize("body,status,msg", [
    ({"instruction": "go", "map": "floor", "start": "Z-1"}, 422, "start node is not in map"),
    ({"instruction": "", "map": "floor", "start": "O-0"}, 422, "empty"),
    ({"instruction": "go " * 400, "map": "floor", "start": "O-0"}, 422, "too long"),
    ({"map": "floor", "start": "O-0"}, 422, "body.instruction: Field required"),
    ({"instruction": "go", "map": "floor", "start": "O-0", "decoder": "x"}, 422, "decoder"),
    ({"instruction": "go", "map": "floor", "start": "O-0", "color": 1}, 422, "color"),
    ({"instruction": "go", "map": "nowhere", "start": "O-0"}, 404, "no map named"),
    ({"instruction": "go", "map": {"nodes": ["O-0", "C-0"], "edges": [
        {"from": "O-0", "behavior": "fly", "to": "C-0"}]}, "start": "O-0"}, 422,
     "edges[0].behavior: unknown behavior"),
    ({"instruction": "go", "map": {"nodes": [], "edges": []}, "start": "O-0"}, 422, "no edges"),
])
def test_errors(server, body, status, msg):
    r = httpx.post(server + "/translate", json=body)
    assert r.status_code == status, r.text
    assert msg in r.json()["detail"]


@pytest.mark.parametrize("body,detail", [
    (b"{not json", "the body is not valid JSON (at character 1)"),
    (b'{"instruction": "go", "map": "floor", "start": "O-0"', "the body is not valid JSON"),
    (b"\xff\xfe", "the body is not valid JSON (at character 0)"),
    (b"", "the body is empty"),
])
def test_a_body_that_is_no_json_is_400(server, body, detail):
    r = httpx.post(server + "/translate", content=body,
                   headers={"content-type": "application/json"})
    assert r.status_code == 400 and r.json() == {"detail": r.json()["detail"]}, r.text
    assert r.json()["detail"].startswith(detail)


@pytest.mark.parametrize("field,value", [
    ("attention", "yes"), ("attention", 1), ("attention", "true"), ("attention", 0),
    ("attention", None), ("start", 0), ("start", ["O-0"]), ("instruction", 1),
    ("instruction", None), ("decoder", 1),
])
def test_wrong_types_are_422_not_coerced(server, field, value):
    """Strict types: only JSON true/false is a boolean, only a JSON string is text."""
    body = {"instruction": "go", "map": "floor", "start": "O-0", field: value}
    r = httpx.post(server + "/translate", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["loc"] == f"body.{field}"


def test_wrong_types_in_a_map_check_are_422(server):
    r = httpx.post(server + "/maps/check", json={"filename": "x.yaml", "text": 5})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == "body.text"


def test_docs_are_served_from_the_package(server):
    """/docs and /redoc load their scripts and styles from this server, none from a CDN."""
    for page in ("/docs", "/redoc"):
        html = httpx.get(server + page).text
        assert not re.search(r"https?://", html), page
        assets = re.findall(r'(?:href|src)="([^"]+)"', html)
        assert any(a.endswith(".js") for a in assets), html
        for a in assets:
            r = httpx.get(server + a)
            assert r.status_code == 200 and len(r.content) > 1000, a


def test_malformed_json_and_body_limit(server):
    big = {"instruction": "go " * 60000, "map": "floor", "start": "O-0"}
    r = httpx.post(server + "/translate", json=big)
    assert r.status_code == 413 and "too large" in r.json()["detail"]

    def chunks():   # no Content-Length: the limit is counted as the body arrives
        for _ in range(30):
            yield b"x" * 10000
    r = httpx.post(server + "/translate", content=chunks(),
                   headers={"content-type": "application/json"})
    assert r.status_code == 413
    # the server is still fine afterwards
    assert httpx.get(server + "/healthz").status_code == 200


def test_openapi_documents_the_answers(server):
    """The schema says what the service answers: error bodies with a string detail for 400, 404,
    413 and 422 (not FastAPI's default array), an inline map that needs nodes and edges."""
    spec = httpx.get(server + "/openapi.json").json()
    op = spec["paths"]["/translate"]["post"]
    assert {"200", "400", "404", "413", "422"} <= set(op["responses"])
    schemas = spec["components"]["schemas"]
    for code in ("400", "404", "413", "422"):
        ref = op["responses"][code]["content"]["application/json"]["schema"]["$ref"]
        assert ref.endswith("/ErrorResponse")
    assert schemas["ErrorResponse"]["properties"]["detail"]["type"] == "string"
    assert "HTTPValidationError" not in schemas
    inline = [s for s in schemas["TranslateRequest"]["properties"]["map"]["anyOf"]
              if s.get("type") == "object"][0]
    assert inline["required"] == ["nodes", "edges"]
    # what the schema calls invalid, the service refuses, with the documented body
    r = httpx.post(server + "/translate", json={"instruction": "go", "map": {}, "start": "O-0"})
    assert r.status_code == 422 and isinstance(r.json()["detail"], str)
    r = httpx.post(server + "/translate", json={"map": "floor", "start": "O-0"})
    assert r.status_code == 422 and isinstance(r.json()["detail"], str)
    assert r.json()["errors"][0]["loc"] == "body.instruction"


def test_deep_body_is_400_with_a_detail(server):
    deep = '{"instruction": "go", "start": "O-0", "map": ' + "[" * 100_000 + "]" * 100_000 + "}"
    r = httpx.post(server + "/translate", content=deep.encode(),
                   headers={"content-type": "application/json"})
    assert r.status_code in (400, 413, 422) and isinstance(r.json()["detail"], str)


def test_no_known_word_is_refused(server):
    r = httpx.post(server + "/translate", json={"instruction": "\U0001f600 \U0001f680",
                                                "map": "floor", "start": "O-0"})
    assert r.status_code == 422 and "no word of the instruction is known" in r.json()["detail"]


def test_schemathesis_over_live_server(server, tmp_path):
    """Every check schemathesis has (schema conformance of each answer, status codes, content
    types, negative data refused, ...), bounded to ~25 s of generated requests."""
    pytest.importorskip("schemathesis")
    code = "import sys; from schemathesis.cli import schemathesis; sys.exit(schemathesis())"
    proc = subprocess.run(
        [sys.executable, "-c", code, "--config-file", str(Path(__file__).with_name(
            "schemathesis.toml")), "--no-color", "run", server + "/openapi.json", "--checks",
         "all", "--max-time", "25", "--workers", "2", "--seed", "1"],
        cwd=tmp_path, capture_output=True, text=True, timeout=600)  # generous: CI may be loaded
    # failing requests can be huge: show each line of the report cut to 300 characters
    report = "\n".join(line[:300] for line in (proc.stdout + proc.stderr).splitlines())
    assert proc.returncode == 0, report[-8000:]


def test_cli_json_and_http_answers_have_the_same_keys(tmp_path):
    """What a Result holds reaches every interface: the HTTP answer's model is built from it
    (it once dropped end_room). tests/test_ros.py compares the ROS ~/plan with these too."""
    from conftest import cli_and_http_answers

    from navplan.api import answer_types
    from navplan.apps.http.serve import TranslateResponse
    ckpt = tiny_checkpoint(tmp_path / "tiny.pt")
    got = cli_and_http_answers(ckpt, "go out of the office and turn left", "O-0")
    keys = list(answer_types())
    assert list(got["cli"]) == list(got["http"]) == keys
    assert "end_room" in keys and got["http"] == got["cli"]
    assert list(TranslateResponse.model_fields) == keys
    assert TranslateResponse.model_json_schema()["required"] == keys
    with_att = cli_and_http_answers(ckpt, "go out of the office", "O-0", attention=True)["http"]
    assert list(with_att) == keys and with_att["attention"]["heads"]


# ------------------------------------------------------------------------- never stalled

def _post_check(url, filename, text, out):
    r = httpx.post(url + "/maps/check", json={"filename": filename, "text": text}, timeout=300)
    out[filename] = (r.status_code, r.json(), len(r.content))


def test_healthz_answers_while_a_bomb_and_a_big_map_are_checked(server):
    """Map checks run in a worker process: /healthz answers within 1 s while a billion-laughs
    upload and a 5,000-room floor are checked (tests/test_check_worker.py: repeated warnings
    come back as the first 20 and a count)."""
    import threading

    from conftest import alias_bomb, big_layout_yaml
    answers: dict = {}
    jobs = [threading.Thread(target=_post_check, args=(server, name, text, answers))
            for name, text in (("big.yaml", big_layout_yaml()), ("bomb.yaml", alias_bomb()))]
    for j in jobs:
        j.start()
    polls = []
    with httpx.Client() as client:   # one connection: a new one costs the client ~0.3 s here
        while jobs[0].is_alive() or not polls:
            t0 = time.monotonic()
            assert client.get(server + "/healthz", timeout=5).status_code == 200
            polls.append(time.monotonic() - t0)
            time.sleep(0.2)
    for j in jobs:
        j.join(300)
    assert len(polls) > 3 and max(polls) < 1.0, polls
    status, bomb, _ = answers["bomb.yaml"]
    assert status == 200 and bomb["errors"] == 1
    assert "YAML aliases expand the map" in bomb["problems"][0]["message"]
    assert bomb["problems"][0]["line"] == 2
    status, big, size = answers["big.yaml"]
    assert status == 200 and big["errors"] == 0, big["problems"][:3]
    listed = [p for p in big["problems"] if p["path"] != "..."]
    assert len(listed) + big["omitted"] == big["warnings"]
    assert len(big["problems"]) < 100 and len(big["map"]["nodes"]) > 5000


def _serve_process(args):
    from conftest import free_port
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "navplan.apps.cli", "serve", *args, "--port",
                             str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return proc, f"http://127.0.0.1:{port}"


def _children(pid: int) -> list[int]:
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


@pytest.mark.parametrize("state", ["starting", "idle", "busy"])
def test_serve_stops_on_sigterm_within_2_s(tmp_path, state):
    """SIGTERM ends `navplan serve` within 2 s whatever it is doing: loading, waiting, or
    checking a 5,000-room upload while decoding on a 5,000-room map (~15 s of work each); the
    map-check worker goes with it."""
    import signal
    import threading

    from conftest import big_layout_yaml
    ckpt = tiny_checkpoint(tmp_path / "tiny.pt")
    big = tmp_path / "big.yaml"
    big.write_text(big_layout_yaml())
    proc, url = _serve_process(["--model", str(ckpt), "--map", f"big={big}"])
    try:
        if state == "starting":
            time.sleep(0.5)
        else:
            deadline = time.time() + 240
            while True:
                assert proc.poll() is None, proc.stderr.read().decode()[-2000:]
                try:
                    if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                        break
                except httpx.HTTPError:
                    pass
                assert time.time() < deadline, "server did not start"
                time.sleep(0.2)
        if state == "busy":
            def ask(path, body):
                try:
                    httpx.post(url + path, json=body, timeout=60)
                except httpx.HTTPError:
                    pass   # the server went away mid-answer: what this test does
            for path, body in (("/maps/check", {"filename": "big.yaml", "text": big.read_text()}),
                               ("/translate", {"instruction": "go out and turn left",
                                               "map": "big", "start": "O-1"})):
                threading.Thread(target=ask, args=(path, body), daemon=True).start()
            time.sleep(2.0)
            assert proc.poll() is None
        workers = _children(proc.pid)
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        rc = proc.wait(30)
        took = time.monotonic() - t0
        err = proc.stderr.read().decode()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert took < 2.0, (took, err[-2000:])
    assert rc in (0, -signal.SIGTERM) and "Traceback" not in err, err[-2000:]
    time.sleep(0.5)
    assert not [w for w in workers if Path(f"/proc/{w}").exists()
                and "zombie" not in Path(f"/proc/{w}/status").read_text().lower()], workers


def test_the_service_socket_sends_without_nagles_delay():
    """TCP_NODELAY on the listening socket, inherited by each accepted connection: a small
    answer on a kept-open connection does not wait for the client's delayed ACK (~40 ms)."""
    import socket
    from conftest import free_port
    from navplan.apps.cli.cmd_serve import bind
    sock = bind("127.0.0.1", free_port())
    try:
        assert sock.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY)
        sock.listen(1)
        client = socket.create_connection(sock.getsockname()[:2])
        conn, _ = sock.accept()
        assert conn.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY)
        conn.close()
        client.close()
    finally:
        sock.close()


def test_each_read_of_a_connection_is_acknowledged_at_once(monkeypatch):
    """TCP_QUICKACK asked at every read and after every answer: a client that writes a POST's
    head and body apart with Nagle on (http.client, requests) waits for the head's ACK before
    it sends the body, and the kernel's delayed ACK made that ~40 ms of every request on a
    kept-open connection."""
    import socket
    from navplan.apps.http import guard
    if not hasattr(socket, "TCP_QUICKACK"):
        pytest.skip("TCP_QUICKACK is Linux's")
    asked = []

    class Sock:
        def setsockopt(self, level, option, value):
            asked.append((level, option, value))

    class Transport:
        def get_extra_info(self, name):
            return Sock() if name == "socket" else None

    guard.quick_ack(Transport())
    assert asked == [(socket.IPPROTO_TCP, socket.TCP_QUICKACK, 1)]
    # the protocol asks at each read and after each answer
    called = []
    monkeypatch.setattr(guard, "quick_ack", called.append)
    monkeypatch.setattr(guard.H11Protocol, "data_received", lambda self, data: None)
    monkeypatch.setattr(guard.H11Protocol, "on_response_complete", lambda self: None)
    proto = guard.GuardedH11Protocol.__new__(guard.GuardedH11Protocol)
    proto.transport, proto.cycle = Transport(), None
    proto._in_request = lambda: True
    proto.data_received(b"POST / HTTP/1.1\r\n")
    assert called == [proto.transport]
    proto.transport.is_closing = lambda: True
    proto.on_response_complete()
    assert called == [proto.transport] * 2
    # a socket that refuses (a Unix socket, or one just closed) is no error
    class Refusing(Sock):
        def setsockopt(self, *a):
            raise OSError("not a TCP socket")
    monkeypatch.undo()
    guard.quick_ack(type("T", (), {"get_extra_info": lambda self, n: Refusing()})())


@pytest.mark.parametrize("content_type", ["text/plain", "application/x-www-form-urlencoded",
                                          "multipart/form-data; boundary=x"])
def test_a_body_said_to_be_no_json_is_415(server, content_type):
    r = httpx.post(server + "/translate", content=b'{"instruction": "go", "map": "floor", '
                   b'"start": "O-0"}', headers={"content-type": content_type})
    assert r.status_code == 415, r.text
    assert r.json()["detail"].startswith("unsupported media type")
    assert content_type.split(";")[0] in r.json()["detail"]


def test_json_media_types_are_read_as_json(server):
    body = b'{"instruction": "Go out and turn left.", "map": "floor", "start": "O-0"}'
    for ct in ("application/json", "application/json; charset=utf-8", "application/ld+json"):
        r = httpx.post(server + "/translate", content=body, headers={"content-type": ct})
        assert r.status_code == 200, (ct, r.text)
