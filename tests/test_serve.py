"""The real server: uvicorn in a subprocess on 127.0.0.1, a free port, httpx over HTTP."""
from __future__ import annotations

import json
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


def test_malformed_json_and_body_limit(server):
    r = httpx.post(server + "/translate", content=b"{not json",
                   headers={"content-type": "application/json"})
    assert r.status_code == 422 and "invalid request" in r.json()["detail"]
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
    from navplan.apps.serve import TranslateResponse
    ckpt = tiny_checkpoint(tmp_path / "tiny.pt")
    got = cli_and_http_answers(ckpt, "go out of the office and turn left", "O-0")
    keys = list(answer_types())
    assert list(got["cli"]) == list(got["http"]) == keys
    assert "end_room" in keys and got["http"] == got["cli"]
    assert list(TranslateResponse.model_fields) == keys
    assert TranslateResponse.model_json_schema()["required"] == keys
    with_att = cli_and_http_answers(ckpt, "go out of the office", "O-0", attention=True)["http"]
    assert list(with_att) == keys and with_att["attention"]["heads"]
