"""Nav2 Route Server graphs: a plain one written by hand (no navplan fields) loads as the
layout its geometry gives, translates with the file's poses and ids, and exports again
unchanged; navplan's own export keeps ids within uint16 and gives a slot's two headings two
points (navplan.maps.format_route_server, format_route_server_plain)."""
from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import pytest

from navplan.api import Navigator, route
from navplan.core.errors import NavplanError
from navplan.maps import format_route_server as route_server
from navplan.maps.format_route_server_plain import doc_from_plain_route_graph
from navplan.maps.mapfile import check_map, load_doc, load_map, save_map
from navplan.maps.poses import geometry_of

from conftest import EXAMPLES, tiny_checkpoint

PLAIN = Path(__file__).parent / "data" / "plain-route-graph.geojson"


def plain_obj() -> dict:
    return json.loads(PLAIN.read_text())


def test_the_hand_written_file_has_no_navplan_field():
    obj = plain_obj()
    assert "navplan" not in obj
    for f in obj["features"]:
        assert set(f["properties"]) <= {"id", "startid", "endid", "metadata"}
        assert set(f["properties"].get("metadata", {})) <= {"name", "kind"}


def test_a_plain_graph_loads_as_its_layout_with_the_files_poses_and_ids():
    assert [p for p in check_map(PLAIN) if p.severity == "error"] == []
    m = load_map(PLAIN)
    geo = geometry_of(m)
    assert geo is not None and set(geo.doors) == {"O-1", "O-2", "K-0", "R-1"}
    pts = {f["properties"]["id"]: f["geometry"]["coordinates"] for f in plain_obj()["features"]
           if f["geometry"]["type"] == "Point"}
    for n in m.nodes:                        # every node at its file node, with its id
        p = geo.pose(n)
        assert [p.x, p.y] == pytest.approx(pts[geo.ids[n]])
    # the corridor east of O-1, then south at the junction: a right turn
    r = route(m, "R-1", "O-1")
    assert r.behaviors == ["ool", "cf", "cf", "rt", "cf", "iol"]
    assert r.route == [10, 1, 2, 3, 3, 4, 13]    # the file's ids (the turn stays at 3)
    assert r.poses[0]["yaw"] == pytest.approx(math.pi / 2, abs=1e-4)   # O-1 faces in, north
    assert r.poses[1]["yaw"] == pytest.approx(0.0)             # heading east along C-0


def test_a_plain_graph_translates(tmp_path):
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    r = nav.translate("go out of the office and turn left", PLAIN, "O-1")
    assert r.executable and r.route is not None and r.route[0] == 10


def test_a_plain_graph_exports_again_unchanged_and_reads_the_same(tmp_path):
    out, again = tmp_path / "out.geojson", tmp_path / "again.geojson"
    save_map(load_doc(PLAIN), out)
    assert json.loads(out.read_text()) == plain_obj()           # exact: the file itself
    save_map(load_doc(out), again)
    assert again.read_text() == out.read_text()
    assert load_map(out).triplets == load_map(PLAIN).triplets
    # as a layout map file: the same corridors and doors (slots spaced evenly)
    as_json = tmp_path / "plain.json"
    save_map(load_doc(PLAIN), as_json)
    assert load_map(as_json).triplets == load_map(PLAIN).triplets


def test_a_turned_graph_reads_the_same():
    """The compass is the graph's own: the whole graph turned 30 degrees in the map frame."""
    obj = plain_obj()
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))

    def turn(p):
        return [c * p[0] - s * p[1], s * p[0] + c * p[1]]
    for f in obj["features"]:
        g = f["geometry"]
        g["coordinates"] = (turn(g["coordinates"]) if g["type"] == "Point"
                            else [turn(p) for p in g["coordinates"]])
    doc, notes = doc_from_plain_route_graph(obj)
    assert doc.to_map().triplets == load_map(PLAIN).triplets and notes == []
    assert doc.frame.rotation_deg == pytest.approx(30.0)


def test_what_cannot_be_inferred_is_said():
    obj = plain_obj()
    # a diagonal corridor edge, and a room straight ahead at a corridor's end
    obj["features"].append({"type": "Feature", "geometry": {"type": "Point",
                            "coordinates": [9.0, 3.0]}, "properties": {"id": 5}})
    obj["features"].append({"type": "Feature", "geometry": {"type": "LineString",
                            "coordinates": [[6, 0], [9, 3]]},
                            "properties": {"id": 120, "startid": 3, "endid": 5}})
    obj["features"].append({"type": "Feature", "geometry": {"type": "Point",
                            "coordinates": [-1.5, 0.0]},
                            "properties": {"id": 14, "metadata": {"name": "O-9"}}})
    obj["features"].append({"type": "Feature", "geometry": {"type": "LineString",
                            "coordinates": [[0, 0], [-1.5, 0]]},
                            "properties": {"id": 121, "startid": 1, "endid": 14}})
    _, notes = doc_from_plain_route_graph(obj)
    said = " ".join(notes)
    assert "1 edge(s) between corridor points run more than 20 degrees off" in said
    assert "3-5" in said and "room O-9 (node 14) has no door on a side" in said
    assert "1 corridor point(s) lie on no corridor" in said


def test_no_room_or_corridor_is_an_error():
    bare = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]},
         "properties": {"id": 0, "metadata": {"kind": "office"}}},
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 0]},
         "properties": {"id": 1, "metadata": {"kind": "office"}}},
        {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 0]]},
         "properties": {"id": 2, "startid": 0, "endid": 1}}]}
    with pytest.raises(NavplanError, match="no edge joins two corridor points"):
        doc_from_plain_route_graph(bare)


def test_ids_past_uint16_are_refused_with_a_clear_message(tmp_path):
    obj = plain_obj()
    obj["features"][0]["properties"]["id"] = 70_000
    path = tmp_path / "big-ids.geojson"
    path.write_text(json.dumps(obj))
    with pytest.raises(NavplanError, match="id 70000 is over 65,535: the Route Server reads"):
        load_map(path)
    with pytest.raises(NavplanError, match="needs 70,000 Route Server ids .* uint16, at most "
                                           "65,535"):
        route_server.check_ids(60_000, 10_000)
    route_server.check_ids(60_000, 5_536)                          # 0..65535: fits


def test_navplans_export_checks_ids_before_writing(monkeypatch):
    doc = load_doc(EXAMPLES / "floor.json").layout
    monkeypatch.setattr(route_server, "MAX_ID", 100)
    with pytest.raises(NavplanError, match="Route Server ids .* at most 100"):
        route_server.route_graph(doc)


def test_a_slots_two_headings_are_two_points_and_read_back_exactly():
    doc = load_doc(EXAMPLES / "floor.json").layout
    obj = route_server.route_graph(doc)
    assert route_server.check_route_graph(obj) == []
    geo = geometry_of(doc.to_map())
    nodes = {f["properties"]["metadata"]["name"]: f for f in obj["features"]
             if f["geometry"]["type"] == "Point"}
    e, w = nodes["C-0 nt O-2 E"], nodes["C-0 nt O-2 W"]
    (ex, ey), (wx, wy) = e["geometry"]["coordinates"], w["geometry"]["coordinates"]
    assert math.dist((ex, ey), (wx, wy)) == pytest.approx(2 * route_server.HEADING_OFFSET_M)
    centre = geo.pose("C-0 nt O-2 E")
    assert e["properties"]["metadata"]["centre"] == pytest.approx([centre.x, centre.y])
    # east-bound is right of the centre line: south of it (y -0.25), west-bound north
    assert (ey, wy) == pytest.approx((centre.y - 0.25, centre.y + 0.25))
    # a room stands where the answers put it
    room = nodes["O-2"]["geometry"]["coordinates"]
    assert room == pytest.approx([geo.pose("O-2").x, geo.pose("O-2").y])
    again = route_server.doc_from_route_graph(copy.deepcopy(obj))
    assert again.to_map().triplets == doc.to_map().triplets
    assert route_server.route_graph(again) == obj
