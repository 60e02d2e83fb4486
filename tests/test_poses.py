"""Poses on layout maps (navplan.maps.poses), named places, and the Nav2 Route Server export
(navplan.maps.format_route_server): frames, errors, round trips and the Route Server's schema."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from navplan.maps.mapfile import check_obj, load_map, map_from_obj
from navplan.maps.frame import ROOM_DEPTH_M, SLOT_M
from navplan.maps.poses import geometry_of, plan_poses
from navplan.maps.format_route_server import check_route_graph, doc_from_route_graph, route_graph

ROOT = Path(__file__).resolve().parents[1]
FLOOR = ROOT / "src" / "navplan" / "examples" / "floor.json"

SMALL = {"name": "small", "rooms": {"O-1": "office", "O-2": "office", "K-1": "kitchen"},
         "corridors": {"C-1": {"direction": "E",
                               "slots": [{"left": "O-1"}, {}, {"right": "O-2", "left": "K-1"}]}}}


def small(**extra):
    return map_from_obj({**SMALL, **extra})


def test_default_frame_poses_in_metres_rooms_at_their_door_inside():
    g = geometry_of(small())
    names = {g.where[n]: n for n in g.where}
    east0 = g.pose(names[("C-1", 0, 3)])
    assert (east0.x, east0.y, east0.yaw) == (0.0, 0.0, 0.0)
    west2 = g.pose(names[("C-1", 2, 1)])
    assert (west2.x, west2.y) == (2 * SLOT_M, 0.0) and west2.yaw == pytest.approx(math.pi)
    o1 = g.pose("O-1")             # left of an eastward corridor: north of slot 0, facing north
    assert (o1.x, o1.y, o1.yaw) == pytest.approx((0.0, ROOM_DEPTH_M, math.pi / 2))
    o2 = g.pose("O-2")             # right: south of slot 2, facing south
    assert (o2.x, o2.y, o2.yaw) == pytest.approx((2 * SLOT_M, -ROOM_DEPTH_M, -math.pi / 2))


def test_frame_scales_turns_and_moves_the_layout():
    g = geometry_of(small(frame={"slot_m": 3, "origin": [10, -5], "rotation_deg": 90,
                                 "room_depth_m": 0.5}))
    names = {g.where[n]: n for n in g.where}
    p = g.pose(names[("C-1", 2, 3)])      # 6 m east in the layout = 6 m north in the map
    assert (p.x, p.y, p.yaw) == pytest.approx((10.0, 1.0, math.pi / 2))
    o1 = g.pose("O-1")                     # 0.5 m north in the layout = 0.5 m west
    assert (o1.x, o1.y, o1.yaw) == pytest.approx((9.5, -5.0, math.pi))
    assert g.bounds() == pytest.approx((9.5, 10.5, -5.0, 1.0))


@pytest.mark.parametrize("frame, path, what", [
    ({"slot_m": 0}, "frame.slot_m", "more than 0"),
    ({"slot_m": "2"}, "frame.slot_m", "finite number"),
    ({"room_depth_m": -1}, "frame.room_depth_m", "more than 0"),
    ({"origin": [1]}, "frame.origin", "[x, y]"),
    ({"origin": [1, float("nan")]}, "frame.origin", "[x, y]"),
    ({"rotation_deg": float("inf")}, "frame.rotation_deg", "finite"),
    ({"scale": 2}, "frame.scale", "unknown frame setting"),
    ([1, 2], "frame", "must be an object"),
])
def test_bad_frame_settings_are_errors_with_their_path(frame, path, what):
    doc, problems = check_obj({**SMALL, "frame": frame}, file="f.yaml")
    errs = [p for p in problems if p.severity == "error"]
    assert doc is None and errs and errs[0].path == path and what in errs[0].message


@pytest.mark.parametrize("places, token, what", [
    ({"desk": "X-9"}, "X-9", "a room of the map or a slot"),
    ({"desk": "C-1@7"}, "C-1@7", "outside corridor C-1"),
    ({"desk": "C-9@0"}, "C-9@0", "a room of the map or a slot"),
    ({"O-1": "O-2"}, "O-1", "a name of its own"),
    (["desk"], None, "must map each name"),
])
def test_bad_places_are_errors(places, token, what):
    doc, problems = check_obj({**SMALL, "places": places})
    errs = [p for p in problems if p.severity == "error"]
    assert doc is None and errs and what in errs[0].message and errs[0].token == token


def test_places_have_poses_and_plans_say_which_they_pass():
    m = small(places={"reception": "O-2", "printer": "C-1@1", "end": "C-1@end"})
    g = geometry_of(m)
    assert g.places()["reception"] == {"target": "O-2", **g.pose("O-2").to_dict()}
    assert g.places()["printer"] == {"target": "C-1@1", "x": SLOT_M, "y": 0.0, "yaw": 0.0}
    assert g.places()["end"]["target"] == "C-1@2"
    walk = m.walk("O-1", ["ool", "cf", "cf", "ior"])
    assert walk.executable
    nodes = [next(iter(f)) for f in walk.frontiers]
    poses, route, places = plan_poses(m, nodes)
    assert [p["node"] for p in poses] == nodes and route == [g.ids[n] for n in nodes]
    assert [(p["name"], p["step"]) for p in places] == [("printer", 2), ("end", 3),
                                                        ("reception", 4)]


def test_graph_maps_have_no_poses_and_say_so():
    from navplan.api import Navigator
    bare = {"nodes": ["O-1", "C-1", "O-2"], "edges": [
        {"from": "O-1", "behavior": "ool", "to": "C-1"},
        {"from": "C-1", "behavior": "iol", "to": "O-2"}]}
    m = map_from_obj(bare)
    assert geometry_of(m) is None and plan_poses(m, ["O-1", "C-1"]) == (None, None, [])
    r = Navigator.load().translate("go out and turn left", m, "O-1").to_dict()
    assert r["poses"] is None and r["route"] is None and "no geometry" in r["poses_note"]


def test_frame_and_places_survive_yaml_json_conversion(tmp_path):
    from navplan.maps.mapfile import load_doc, save_map
    obj = {**SMALL, "frame": {"slot_m": 1.5, "rotation_deg": -30}, "places": {
        "front desk": "O-1", "printer": "C-1@1"}}
    src = tmp_path / "a.json"
    src.write_text(json.dumps(obj))
    for ext in ("yaml", "json"):
        save_map(load_doc(src), tmp_path / f"b.{ext}")
        doc = load_doc(tmp_path / f"b.{ext}")
        assert doc.layout.frame == load_doc(src).layout.frame
        assert doc.layout.places == {"front desk": ("O-1", None), "printer": ("C-1", 1)}


# ------------------------------------------------------------------------------ Route Server

def test_route_graph_follows_the_route_servers_schema_and_reads_back():
    m = load_map(FLOOR)
    doc = m.layout
    doc_places = {"reception": ("O-3", None), "printer": ("C-1", 2)}
    doc.places = dict(doc_places)
    obj = json.loads(json.dumps(route_graph(doc)))
    assert check_route_graph(obj) == []
    nodes = [f for f in obj["features"] if f["geometry"]["type"] == "Point"]
    edges = [f for f in obj["features"] if f["geometry"]["type"] == "LineString"]
    g = geometry_of(m)
    assert len(nodes) == len(m.nodes) and len(edges) == len(m.triplets)
    ids = {f["properties"]["metadata"]["name"]: f["properties"]["id"] for f in nodes}
    assert ids == g.ids                     # the ids of the answers' route
    for f in nodes:
        meta = f["properties"]["metadata"]
        p = g.pose(meta["name"])
        # a room at its pose; a slot's heading right of the centre line, which it keeps
        at = meta.get("centre", f["geometry"]["coordinates"])
        assert at == pytest.approx([p.x, p.y], abs=1e-6)
    by_id = {v: k for k, v in ids.items()}
    assert sorted((by_id[e["properties"]["startid"]], e["properties"]["metadata"]["behavior"],
                   by_id[e["properties"]["endid"]]) for e in edges) == \
        sorted((t.src, t.behavior, t.dst) for t in m.triplets)
    assert {f["properties"]["id"] for f in obj["features"]} == set(range(len(obj["features"])))
    places = {n: f["properties"]["metadata"].get("places") for f in nodes
              for n in [f["properties"]["metadata"]["name"]]}
    assert places["O-3"] == ["reception"]
    back = doc_from_route_graph(obj)
    from navplan.maps.format_layout_write import layout_obj
    assert layout_obj(back) == layout_obj(doc) and back.places == doc_places


@pytest.mark.parametrize("breakage, where", [
    (lambda o: o.update(type="Feature"), "type"),
    (lambda o: o["features"][0]["properties"].update(id=-1), "features[0].properties.id"),
    (lambda o: o["features"][1]["properties"].update(id=0), "features[1].properties.id"),
    (lambda o: o["features"][0]["geometry"].update(coordinates=[1]),
     "features[0].geometry.coordinates"),
    (lambda o: o["features"][-1]["properties"].update(endid=10 ** 6),
     "features[-1].properties.endid"),
    (lambda o: o["features"][-1]["properties"].pop("startid"), "features[-1].properties.startid"),
    (lambda o: o["features"][0]["properties"]["metadata"].update(x=None),
     "features[0].properties.metadata"),
    (lambda o: o["features"][0]["geometry"].update(type="Polygon"), "features[0].geometry.type"),
])
def test_check_route_graph_names_what_breaks_the_schema(breakage, where):
    obj = json.loads(json.dumps(route_graph(load_map(FLOOR).layout)))
    breakage(obj)
    n = len(obj["features"])
    where = where.replace("[-1]", f"[{n - 1}]")
    assert where in [p for p, _ in check_route_graph(obj)]


def test_map_export_nav2_route_round_trips_through_the_cli(tmp_path):
    env_py = [sys.executable, "-m", "navplan.apps.cli"]
    out = tmp_path / "floor.geojson"
    r = subprocess.run(env_py + ["map", "export", str(FLOOR), str(out), "--format", "nav2-route"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and "Route Server graph: 61 nodes, 142 edges" in r.stdout, r.stderr
    assert check_route_graph(json.loads(out.read_text())) == []
    r = subprocess.run(env_py + ["map", "convert", str(out), str(tmp_path / "back.json")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert [t for t in load_map(tmp_path / "back.json").triplets] == load_map(FLOOR).triplets
    bad = tmp_path / "bad.geojson"
    bad.write_text(json.dumps({"type": "FeatureCollection", "features": []}))
    r = subprocess.run(env_py + ["map", "check", str(bad)], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 1 and "without nodes or edges" in r.stdout and "Traceback" not in \
        r.stdout + r.stderr
    graph_map = tmp_path / "g.json"
    graph_map.write_text(json.dumps({"nodes": ["O-1", "C-1"], "edges": [
        {"from": "O-1", "behavior": "ool", "to": "C-1"}]}))
    r = subprocess.run(env_py + ["map", "export", str(graph_map), "--format", "nav2-route"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "needs coordinates" in r.stderr and "Traceback" not in r.stderr


def test_translate_json_prints_poses_and_route_ids():
    r = subprocess.run([sys.executable, "-m", "navplan.apps.cli", "translate", "--map",
                        str(FLOOR), "--start", "O-3", "--json", "Leave the office and turn left."],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    a = json.loads(r.stdout)
    g = geometry_of(load_map(FLOOR))
    assert [p["node"] for p in a["poses"]] == a["nodes"] and a["poses_note"] is None
    assert a["route"] == [g.ids[n] for n in a["nodes"]]
    assert a["poses"][-1] == {"node": a["nodes"][-1], "id": a["route"][-1],
                              **g.pose(a["end_room"]).to_dict()}


def test_docs_nav2_bridge_example_is_python_that_uses_the_path_topic():
    """Not run (nav2_msgs is no wheel), but it must stay valid Python on the topic we publish."""
    import ast
    readme = (ROOT / "docs" / "ros.md").read_text(encoding="utf-8")
    block = readme.split("from nav2_msgs.action import NavigateThroughPoses", 1)
    code = readme[:len(block[0])].rsplit("```python\n", 1)[1] + \
        "from nav2_msgs.action import NavigateThroughPoses" + block[1].split("\n```", 1)[0]
    ast.parse(code)
    assert '"/navplan/path"' in code and "NavigateThroughPoses.Goal()" in code
