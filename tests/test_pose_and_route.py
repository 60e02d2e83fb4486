"""A start from a pose (navplan.maps.poses.locate) and a route to a named place
(navplan.maps.route), from the API, the CLI and the HTTP service, on the example floor (the ROS
node's side is in tests/test_ros.py, the MCP server's in tests/test_mcp.py)."""
from __future__ import annotations

import contextlib
import io
import json
import math

import pytest
from fastapi.testclient import TestClient

from navplan.api import Navigator, route
from navplan.apps.cli import main
from navplan.apps.http.serve import create_app
from navplan.core.errors import NavplanError
from navplan.maps.mapfile import load_map, map_from_obj
from navplan.maps.poses import geometry_of, locate

from conftest import EXAMPLES, tiny_checkpoint

FLOOR = EXAMPLES / "floor.json"


@pytest.fixture(scope="module")
def floor():
    return load_map(FLOOR)


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt")


@pytest.fixture(scope="module")
def nav(model):
    return Navigator.load(model)


def pose_of(floor, node, dx=0.0, dy=0.0, dyaw=0.0) -> dict:
    p = geometry_of(floor).pose(node)
    return {"x": p.x + dx, "y": p.y + dy, "yaw": p.yaw + dyaw}


# ------------------------------------------------------------------------------ locate

def test_a_pose_in_a_room_starts_in_that_room(floor):
    got = locate(floor, pose_of(floor, "O-3", dy=0.4, dyaw=1.0))
    assert (got["node"], got["how"]) == ("O-3", "in room")
    assert got["distance_m"] == pytest.approx(0.4)


def test_a_pose_on_a_slot_takes_the_heading_it_faces(floor):
    # C-0 runs east; slot 1 (O-2's door) is at x 2 m
    east = locate(floor, {"x": 2.1, "y": 0.05, "yaw": 0.2})
    west = locate(floor, {"x": 2.1, "y": 0.05, "yaw": math.pi - 0.2})
    assert east["node"] == "C-0 nt O-2 E" and west["node"] == "C-0 nt O-2 W"
    assert east["how"] == west["how"] == "at slot"


def test_a_pose_between_two_slots_starts_at_the_one_it_faces(floor):
    # 0.8 m past slot 1 towards slot 2 (K-0's door, x 4 m): facing east it has passed slot 1
    east = locate(floor, {"x": 2.8, "y": 0.0, "yaw": 0.0})
    assert (east["node"], east["how"]) == ("C-0 nt K-0 E", "facing slot")
    assert east["distance_m"] == pytest.approx(1.2)
    # facing west, slot 1 is still ahead of it
    west = locate(floor, {"x": 2.8, "y": 0.0, "yaw": math.pi})
    assert (west["node"], west["how"]) == ("C-0 nt O-2 W", "facing slot")


def test_a_pose_at_a_junction_chooses_among_both_corridors(floor):
    # C-0@4 meets C-1@0, which runs north
    got = locate(floor, {**pose_of(floor, "C-0 nt C-1 E"), "yaw": math.pi / 2})
    assert got["node"].startswith("C-1 ") and got["node"].endswith(" N")


def test_a_pose_off_the_map_is_an_error_that_says_how_far(floor):
    with pytest.raises(NavplanError, match=r"off the map: \d+\.\d m from the nearest node"):
        locate(floor, {"x": 200.0, "y": 3.0, "yaw": 0.0})


@pytest.mark.parametrize("pose, reason", [
    ({"x": 1.0, "y": 2.0}, "missing yaw"),
    ({"x": 1.0, "y": 2.0, "yaw": 0.0, "z": 1}, "unknown z"),
    ({"x": "1", "y": 2.0, "yaw": 0.0}, "x must be a finite number"),
    ({"x": float("nan"), "y": 2.0, "yaw": 0.0}, "x must be a finite number"),
    ([1, 2, 3], "is an object"),
])
def test_a_bad_pose_says_what_is_wrong(floor, pose, reason):
    with pytest.raises(NavplanError, match=reason):
        locate(floor, pose)


def test_a_graph_map_has_no_poses_to_start_from():
    m = map_from_obj({"nodes": ["O-1", "C-1"], "edges": [
        {"from": "O-1", "behavior": "ool", "to": "C-1"}]})
    with pytest.raises(NavplanError, match="needs a map with geometry"):
        locate(m, {"x": 0, "y": 0, "yaw": 0})


# ------------------------------------------------------------------------------ the API

def test_translate_from_a_pose_is_translate_from_its_node(nav, floor):
    text = "go out of the office and turn left"
    pose = pose_of(floor, "O-3", dy=0.3)
    a = nav.translate(text, floor, start_pose=pose)
    b = nav.translate(text, floor, "O-3")
    assert a.start == "O-3" and a.behaviors == b.behaviors and a.confidence == b.confidence
    assert a.start_pose == {**pose, "node": "O-3", "distance_m": pytest.approx(0.3),
                            "how": "in room"}
    assert b.start_pose is None
    corridor = nav.translate(text, floor, start_pose={"x": 2.8, "y": 0.0, "yaw": 0.0})
    assert corridor.start == "C-0 nt K-0 E"
    assert any("corridor position" in w for w in corridor.warnings)
    with pytest.raises(NavplanError, match="not both"):
        nav.translate(text, floor, "O-3", start_pose=pose)
    many = nav.translate_many([(text, floor, pose), (text, floor, "O-3")])
    assert [r.start for r in many] == ["O-3", "O-3"]


def test_route_is_the_shortest_plan_to_a_named_place(floor):
    r = route(floor, "kitchen", "O-0")
    assert r.end_nodes == ["K-0"] and r.executable and r.decoder == "route"
    assert r.destination == "the nearest kitchen (K-0)"
    assert any("K-1" in w for w in r.warnings)            # the other kitchen is said
    assert r.confidence == 1.0 and r.alternatives[0]["behaviors"] == r.behaviors
    assert r.poses[-1]["node"] == "K-0" and r.in_words.endswith(".")
    # no shorter plan exists: breadth first over the map
    assert len(r.behaviors) == 4
    assert route(floor, "reception", "O-0").end_nodes == ["O-3"]
    printer = route(floor, "printer", "O-0")        # a slot: either heading
    assert printer.end_nodes[0].startswith("C-1 nt R-3")
    assert route(floor, "Office 12", "O-0").end_nodes == ["O-12"]
    assert route(floor, "O-9", start_pose=pose_of(floor, "O-0")).start == "O-0"
    with pytest.raises(NavplanError, match="no place 'the moon' on map example-floor"):
        route(floor, "the moon", "O-0")


# ------------------------------------------------------------------------------ the CLI

def run_cli(args) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(args)
        except SystemExit as e:          # argparse's own errors
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


def test_cli_start_pose_and_route(model, floor):
    import torch
    threads = torch.get_num_threads()
    try:
        rc, out, _ = run_cli(["translate", "--model", str(model), "--map", str(FLOOR),
                              "--start-pose", "2.8,0,0", "--json", "go out and turn left"])
    finally:
        torch.set_num_threads(threads)
    assert rc == 0
    a = json.loads(out)
    assert a["start"] == "C-0 nt K-0 E" and a["start_pose"]["how"] == "facing slot"
    rc, _, err = run_cli(["translate", "--model", str(model), "--map", str(FLOOR),
                          "--start-pose", "1,2", "go"])
    assert rc == 2 and "is not X,Y,YAW" in err
    rc, _, err = run_cli(["translate", "--model", str(model), "--map", str(FLOOR),
                          "--start-pose=-500,0,0", "go out"])
    assert rc == 2 and "off the map" in err
    rc, out, _ = run_cli(["route", "--map", str(FLOOR), "--start", "O-0", "--to", "kitchen",
                          "--json"])
    assert rc == 0 and json.loads(out) == json.loads(json.dumps(
        {"map": floor.name, **route(floor, "kitchen", "O-0").to_dict()}))
    rc, out, _ = run_cli(["route", "--map", str(FLOOR), "--start", "O-0", "--to", "kitchen"])
    assert rc == 0 and "ends at K-0" in out and "to:         the nearest kitchen" in out
    rc, _, err = run_cli(["route", "--map", str(FLOOR), "--start", "O-0", "--to", "attic"])
    assert rc == 2 and "no place 'attic'" in err


# ------------------------------------------------------------------------------ HTTP

@pytest.fixture(scope="module")
def http(nav):
    with TestClient(create_app(nav, {"floor": FLOOR})) as c:
        yield c


def test_http_start_pose(http, nav, floor):
    pose = pose_of(floor, "O-3", dy=0.3)
    r = http.post("/translate", json={"instruction": "go out and turn left", "map": "floor",
                                      "start_pose": pose, "alternatives": 2})
    assert r.status_code == 200, r.text
    a = r.json()
    want = nav.translate("go out and turn left", floor, start_pose=pose, alternatives=2)
    assert a["start"] == "O-3" and a["start_pose"]["node"] == "O-3"
    assert a["behaviors"] == want.behaviors and len(a["alternatives"]) == 2
    for body, status, says in [
        ({"start_pose": {"x": 500.0, "y": 0.0, "yaw": 0.0}}, 422, "off the map"),
        ({"start_pose": {"x": 1.0, "y": 0.0}}, 422, "start_pose.yaw"),
        ({"start_pose": pose, "start": "O-3"}, 422, "not both"),
        ({}, 422, "the start node is missing"),
        ({"start": "O-3", "alternatives": 0}, 422, "alternatives"),
    ]:
        r = http.post("/translate", json={"instruction": "go out", "map": "floor", **body})
        assert r.status_code == status and says in r.json()["detail"], (body, r.text)


def test_http_route(http, floor):
    r = http.post("/route", json={"map": "floor", "to": "kitchen", "start": "O-0"})
    assert r.status_code == 200, r.text
    assert r.json() == json.loads(json.dumps(
        {"map": floor.name, **route(floor, "kitchen", "O-0").to_dict()}))
    r = http.post("/route", json={"map": "floor", "to": "kitchen",
                                  "start_pose": pose_of(floor, "O-0")})
    assert r.status_code == 200 and r.json()["start_pose"]["node"] == "O-0"
    assert http.post("/route", json={"map": "nope", "to": "kitchen",
                                     "start": "O-0"}).status_code == 404
    r = http.post("/route", json={"map": "floor", "to": "attic", "start": "O-0"})
    assert r.status_code == 422 and "no place 'attic'" in r.json()["detail"]
