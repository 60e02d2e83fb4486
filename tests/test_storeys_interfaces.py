"""A building of several storeys on every interface: POST /translate and /route, the MCP
tools and the ROS node answer across storeys as the Python API does, each pose with its
storey's level, and a map of one storey answers as it always did."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from navplan.api import Navigator, plan_json, route
from navplan.core.paths import BUNDLED_MODEL
from navplan.maps.mapfile import load_building

ROOT = Path(__file__).resolve().parent.parent
CLINIC = ROOT / "data" / "buildings" / "clinic.map.yaml"
FLOOR = ROOT / "src" / "navplan" / "examples" / "floor.json"
ACROSS = ("Leave the office and turn left. Take the lift on your left up to the first floor, "
          "turn right out of it and go into the bathroom, the first door on your left.")


@pytest.fixture(scope="module")
def nav():
    return Navigator.load(BUNDLED_MODEL, threads=1)


@pytest.fixture(scope="module")
def client(nav):
    from navplan.apps.http.serve import create_app
    with TestClient(create_app(nav, {"clinic": CLINIC, "floor": FLOOR})) as c:
        yield c


def clinic_doc() -> dict:
    import yaml
    return yaml.safe_load(CLINIC.read_text())


def test_http_translates_across_storeys_as_the_api_does(nav, client):
    want = plan_json("clinic", nav.translate(ACROSS, CLINIC, "O-2"))
    for m in ("clinic", clinic_doc()):
        r = client.post("/translate", json={"instruction": ACROSS, "map": m, "start": "O-2"})
        assert r.status_code == 200, r.text
        got = r.json()
        assert got == json.loads(json.dumps(want))
    assert got["behaviors"] == ["ool", "cf", "cf", "iol", "lift:1", "oor", "cf", "iol"]
    assert [p["level"] for p in got["poses"]] == [0] * 5 + [1] * 4
    assert got["end_room"] == "B-2"


def test_http_routes_across_storeys_around_a_closed_link(client):
    body = {"map": "clinic", "to": "O-14", "start": "O-1", "closed": ["lift-A"]}
    r = client.post("/route", json=body)
    assert r.status_code == 200, r.text
    a = r.json()
    assert "stairs:1" in a["behaviors"] and a["poses"][-1]["level"] == 1
    assert a == json.loads(json.dumps(plan_json("clinic", route(CLINIC, "O-14", "O-1",
                                                                 closed=["lift-A"]))))


def test_http_start_pose_on_a_building_says_its_storey(client):
    b = load_building(CLINIC)
    at = next(p for p in route(b, "O-14", "O-1").poses
              if p["node"] == "lift-A" and p["level"] == 1)
    pose = {"x": at["x"], "y": at["y"], "yaw": at["yaw"], "level": 1}
    r = client.post("/route", json={"map": "clinic", "to": "O-14", "start_pose": pose})
    assert r.status_code == 200, r.text
    assert r.json()["start_pose"]["level"] == 1 and r.json()["start"] == "lift-A"
    assert r.json()["behaviors"] == ["ool", "cf", "cf", "iol"]
    del pose["level"]
    r = client.post("/route", json={"map": "clinic", "to": "O-14", "start_pose": pose})
    assert r.status_code == 422 and "level" in r.json()["detail"]


def test_the_openapi_schema_says_the_storey(client):
    spec = client.get("/openapi.json").json()
    schemas = spec["components"]["schemas"]
    assert "level" in schemas["NodePoseOnStorey"]["properties"]
    assert "level" in schemas["StartPose"]["properties"]
    assert "lift:1" in schemas["TranslateResponse"]["properties"]["behaviors"]["description"]
    listed = {m["name"]: m for m in client.get("/maps").json()["maps"]}
    assert listed["clinic"]["levels"] == [0, 1] and "levels" not in listed["floor"]


def test_a_map_of_one_storey_answers_without_levels(nav, client):
    body = {"instruction": "Exit the office and turn left.", "map": "floor", "start": "O-0"}
    a = client.post("/translate", json=body).json()
    assert all("level" not in p for p in a["poses"])


def mcp_calls(nav, *calls):
    import anyio
    from mcp import Client

    from navplan.apps.mcp.server import build_server

    async def go():
        async with Client(build_server(nav, {"clinic": CLINIC, "floor": FLOOR})) as c:
            return [await c.call_tool(name, args) for name, args in calls]
    return anyio.run(go)


def test_mcp_tools_answer_across_storeys(nav):
    pytest.importorskip("mcp")
    t, r, d, p, no_level = mcp_calls(
        nav, ("translate", {"instruction": ACROSS, "map": "clinic", "start": "O-2"}),
        ("route", {"map": "clinic", "to": "O-14", "start": "O-1"}),
        ("describe_plan", {"map": "clinic", "start": "O-2",
                           "behaviors": "ool cf cf iol lift:1 oor cf iol".split()}),
        ("list_places", {"map": "clinic", "level": 1}),
        ("list_places", {"map": "clinic"}))
    assert t.structured_content == json.loads(json.dumps(
        plan_json("clinic", nav.translate(ACROSS, CLINIC, "O-2"))))
    assert r.structured_content == json.loads(json.dumps(
        plan_json("clinic", route(CLINIC, "O-14", "O-1"))))
    assert "lift:1" in r.structured_content["behaviors"]
    assert d.structured_content["end_room"] == "B-2" and d.structured_content["executable"]
    assert "Take the lift to the first floor." in d.structured_content["in_words"]
    assert {"O-14", "lift-A"} <= {room["id"] for room in p.structured_content["rooms"]}
    assert no_level.is_error and "give level" in no_level.content[0].text


@pytest.mark.parametrize("page,section", [("http.md", "### Buildings of several storeys"),
                                          ("agents.md", "## Buildings of several storeys"),
                                          ("ros.md", "## Buildings of several storeys")])
def test_the_worked_examples_print_what_the_docs_show(page, section, capsys, monkeypatch):
    """Each page's worked example on the clinic: its Python block, run, prints the block after
    it."""
    import re
    if page == "agents.md":
        pytest.importorskip("mcp")
    if page == "ros.md":
        pytest.importorskip("rclpy")
    text = (ROOT / "docs" / page).read_text(encoding="utf-8")
    body = text.split(f"\n{section}\n", 1)[1].split("\n## ", 1)[0]
    (code, shown), = re.findall(r"```python\n(.*?)```\n\n```\n(.*?)```", body, re.S)
    monkeypatch.chdir(ROOT)
    exec(compile(code, f"docs/{page}", "exec"), {"__name__": "__doc_example__"})
    assert capsys.readouterr().out == shown
