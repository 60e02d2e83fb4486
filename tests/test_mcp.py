"""`navplan mcp`: the MCP server's tools through the official SDK's own client, in-process
(navplan.apps.mcp.server.build_server), and once over stdio as an agent starts it. Every answer
is compared with the API's; bad arguments get a tool error, never a traceback. Without the mcp
SDK the module is skipped."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import anyio
import pytest

pytest.importorskip("mcp", reason="the MCP tests need the mcp SDK: pip install -e '.[test,mcp]' "
                                  "(or make test EXTRAS=test,mcp)")

from mcp import Client, StdioServerParameters  # noqa: E402

from navplan.api import Navigator, as_map, plan_json, route  # noqa: E402
from navplan.apps.mcp.server import build_server  # noqa: E402

from conftest import EXAMPLES, tiny_checkpoint  # noqa: E402

FLOOR = EXAMPLES / "floor.json"
ROOT = Path(__file__).resolve().parents[1]
TOOLS = {"translate", "route", "describe_plan", "list_places", "check_map"}


@pytest.fixture(scope="module")
def nav(tmp_path_factory):
    return Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt"))


def call(server, *calls):
    """Open the SDK's in-process client on ``server`` and make ``calls`` ((tool, arguments) or
    "list"); their results, in order."""
    async def go():
        async with Client(server) as c:
            out = []
            for name, args in calls:
                out.append(await c.list_tools() if name == "list" else
                           await c.call_tool(name, args))
            return out
    return anyio.run(go)


def the_api(nav, instruction, start, **kw) -> dict:
    m = as_map(FLOOR)
    return json.loads(json.dumps(plan_json("floor", nav.translate(instruction, m, start, **kw))))


def test_tools_list_has_the_narrow_typed_tools(nav):
    (listed,) = call(build_server(nav, {"floor": FLOOR}), ("list", None))
    tools = {t.name: t for t in listed.tools}
    assert set(tools) == TOOLS
    schema = tools["translate"].input_schema
    assert schema["required"] == ["instruction", "map"]
    assert {"start", "start_pose", "decoder", "alternatives"} <= set(schema["properties"])
    assert tools["translate"].output_schema is not None
    assert "confidence" in json.dumps(tools["translate"].output_schema)
    assert all(t.description for t in listed.tools)


def test_translate_is_the_apis_answer(nav):
    text = "go out of the office and turn left"
    r, = call(build_server(nav, {"floor": FLOOR}),
              ("translate", {"instruction": text, "map": "floor", "start": "O-0"}))
    assert not r.is_error
    assert r.structured_content == the_api(nav, text, "O-0")
    pose = {"x": 0.0, "y": 1.2, "yaw": 1.57}
    r, = call(build_server(nav, {"floor": FLOOR}),
              ("translate", {"instruction": text, "map": "floor", "start_pose": pose,
                             "alternatives": 2}))
    assert r.structured_content == the_api(nav, text, None, start_pose=pose, alternatives=2)


def test_route_list_places_describe_and_check(nav):
    floor = as_map(FLOOR)
    got = call(build_server(nav, {"floor": FLOOR}),
               ("route", {"map": "floor", "to": "kitchen", "start": "O-0"}),
               ("list_places", {"map": "floor"}),
               ("describe_plan", {"map": "floor", "start": "O-0",
                                  "behaviors": ["ool", "cf", "iol"]}),
               ("check_map", {"text": FLOOR.read_text(), "format": "json"}))
    assert not any(r.is_error for r in got)
    assert got[0].structured_content == json.loads(json.dumps(plan_json(
        "floor", route(floor, "kitchen", "O-0"))))
    places = got[1].structured_content
    assert places["geometry"] and {"reception", "printer"} == {p["name"] for p in
                                                               places["places"]}
    assert {r["id"] for r in places["rooms"]} >= {"O-0", "K-0", "R-3"}
    assert got[2].structured_content["end_room"] == "O-2"
    assert got[2].structured_content["in_words"].startswith("Leave office 0")
    assert got[3].structured_content["errors"] == 0


@pytest.mark.parametrize("tool, args, says", [
    ("translate", {"instruction": "go out", "map": "floor", "start": "Q-9"},
     "start node is not in map example-floor"),
    ("translate", {"instruction": "go out", "map": "attic", "start": "O-0"},
     "no map named 'attic'"),
    ("translate", {"instruction": "go out", "map": "floor"}, "the start node is missing"),
    ("translate", {"instruction": "go out", "map": "floor",
                   "start_pose": {"x": 900.0, "y": 0.0, "yaw": 0.0}}, "off the map"),
    ("translate", {"instruction": 7, "map": "floor", "start": "O-0"}, "instruction"),
    ("translate", {"instruction": "go", "map": "floor", "start": "O-0", "alternatives": 99},
     "alternatives"),
    ("translate", {"instruction": "go", "map": "floor", "start": "O-0", "decoder": "magic"},
     "decoder"),
    ("translate", {"instruction": "", "map": "floor", "start": "O-0"},
     "the instruction is empty"),
    ("route", {"map": "floor", "to": "the moon", "start": "O-0"}, "no place 'the moon'"),
    ("describe_plan", {"map": "floor", "start": "O-0", "behaviors": ["fly"]}, "behaviors"),
    ("check_map", {"text": "{", "format": "json"}, None),
    ("list_places", {}, "map"),
])
def test_bad_arguments_get_a_tool_error_never_a_traceback(nav, tool, args, says):
    r, = call(build_server(nav, {"floor": FLOOR}), (tool, args))
    text = " ".join(getattr(c, "text", "") for c in r.content)
    assert "Traceback" not in text
    if says is None:                 # a broken map text is an answer: its problems
        assert not r.is_error and r.structured_content["errors"] == 1
        return
    assert r.is_error and says in text, text


def test_navplan_mcp_over_stdio_answers_tools_list_and_translate(tmp_path):
    """The real command, started as an agent host starts it: a subprocess on stdio."""
    model = tiny_checkpoint(tmp_path / "tiny.pt")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                         os.environ.get("PYTHONPATH", "")])}
    params = StdioServerParameters(command=sys.executable, env=env, cwd=str(ROOT), args=[
        "-m", "navplan.apps.cli", "mcp", "--model", str(model), "--map", f"floor={FLOOR}"])

    async def go():
        async with Client(params, read_timeout_seconds=300) as c:
            listed = await c.list_tools()
            r = await c.call_tool("translate", {"instruction": "go out and turn left",
                                                "map": "floor", "start": "O-0"})
            bad = await c.call_tool("translate", {"instruction": "go", "map": "floor",
                                                  "start": "nowhere"})
            return listed, r, bad
    listed, r, bad = anyio.run(go)
    assert {t.name for t in listed.tools} == TOOLS
    assert not r.is_error and r.structured_content["start"] == "O-0"
    assert r.structured_content["behaviors"] == Navigator.load(model).translate(
        "go out and turn left", FLOOR, "O-0").behaviors
    assert bad.is_error and "start node is not in map" in bad.content[0].text


def test_navplan_mcp_answers_lines_that_are_not_json_rpc_requests(tmp_path):
    """Truncated JSON, garbage, binary and batch lines got no answer at all (a client waited
    forever): each gets JSON-RPC's parse error or invalid request, with id null, and the
    server goes on to answer the next good line."""
    import json
    import subprocess
    model = tiny_checkpoint(tmp_path / "tiny.pt")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                         os.environ.get("PYTHONPATH", "")])}
    import threading
    ping = json.dumps({"jsonrpc": "2.0", "id": 7, "method": "ping"})
    lines = b'{"jsonrpc": "2.0", "id": 1, "meth\n' + b"garbage\n" + b"\xff\xfe\x00\x01\n" + \
        b'[{"jsonrpc": "2.0", "id": 2, "method": "ping"}]\n' + b"42\n" + ping.encode() + b"\n"
    proc = subprocess.Popen([sys.executable, "-m", "navplan.apps.cli", "mcp", "--model",
                             str(model), "--map", f"floor={FLOOR}"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            cwd=str(ROOT))
    watchdog = threading.Timer(300, proc.kill)
    watchdog.start()
    try:
        proc.stdin.write(lines)
        proc.stdin.flush()
        replies = []
        # stdin stays open until the good line's answer is back: at EOF the server stops
        while not any(r.get("id") == 7 for r in replies):
            line = proc.stdout.readline()
            assert line, proc.stderr.read().decode()[-2000:]
            replies.append(json.loads(line))
        proc.stdin.close()
        err = proc.stderr.read()
        proc.wait()
    finally:
        watchdog.cancel()
        proc.kill()
    errors = [r for r in replies if "error" in r]
    assert [r["error"]["code"] for r in errors] == [-32700, -32700, -32700, -32600, -32600]
    assert all(r["id"] is None for r in errors)
    assert "result" in replies[-1] and replies[-1]["id"] == 7
    assert b"Traceback" not in err
