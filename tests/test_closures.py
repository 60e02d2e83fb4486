"""Closures (navplan.maps.closures): closed doors, corridor slots and halls that every plan and
route avoids, on the API, the CLI, the HTTP service and the MCP tool (the ROS node's
parameter: tests/test_ros.py). The plans around a closure are the bundled model's on
data/floors/east-ring (a ring of four corridors: every stretch of it has a way round)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from navplan.api import BUNDLED_MODEL, Navigator, plan_json, route
from navplan.core.errors import NavplanError
from navplan.maps.closures import parse_closures
from navplan.maps.graph import parse_graph_line
from navplan.maps.mapfile import load_map
from navplan.routes.search import search_routes

from conftest import EXAMPLES, run_cli, tiny_checkpoint

ROOT = Path(__file__).resolve().parents[1]
RING = ROOT / "data" / "floors" / "east-ring.map.yaml"
FLOOR = EXAMPLES / "floor.json"
# er-01 of data/floors/east-ring.instructions.yaml: O-602 -> B-60 round the south-east corner
TEXT = ("Exit office 602 and turn right. At the corner turn left and enter the second door on "
        "your left.")
WORDS_PLAN = "oor cf cf cf cf lt cf cf iol".split()


@pytest.fixture(scope="module")
def ring():
    return load_map(RING)


@pytest.fixture(scope="module")
def bundled():
    return Navigator.load(BUNDLED_MODEL)


# ------------------------------------------------------------------------------ the parser

@pytest.mark.parametrize("token, says", [
    ("C-9@1", "no corridor C-9 on map east-ring"),
    ("C-1@7", "slot 7 is outside corridor C-1 (its slots: 0-5)"),
    ("C-1@2-9", "slot 9 is outside corridor C-1"),
    ("C-1@4-2", "the slot range runs backwards (4 to 2)"),
    ("C-1@x", "a corridor's slots are CORRIDOR@SLOT"),
    ("O-999", "no room, corridor or place of that name on map east-ring"),
    ("hall:C-1@2", "no hall at C-1@2 on map east-ring"),
    ("", "a closure is empty"),
])
def test_a_bad_token_is_an_error_naming_it(ring, token, says):
    with pytest.raises(NavplanError) as e:
        parse_closures([token], ring)
    assert says in e.value.message and e.value.token == token


def test_tokens_name_rooms_slots_corridors_places_and_halls():
    floor = load_map(FLOOR)
    c = parse_closures(["O-3", "C-2@1-2", "C-1", "printer,hall:C-2@end"], floor)
    assert [x.what for x in c.items] == ["the door of O-3", "C-2, slots 1 to 2",
                                        "corridor C-1", "C-1, slot 2 (place printer)",
                                        "the hall at C-2@4"]
    closed = c.closed_map()
    assert not closed.step({"O-3"}, "ool") and not closed.step({"O-3"}, "oor")
    assert all(t.behavior not in ("chl", "chr", "chs") for t in closed.triplets)
    # a slot place is the slot: the same steps as C-1@2
    assert c.items[3].steps == parse_closures(["C-1@2"], floor).items[0].steps
    assert parse_closures(None, floor) is None and parse_closures([], floor) is None


def test_a_closed_start_is_an_error(ring):
    with pytest.raises(NavplanError, match="the start O-602 is closed"):
        parse_closures(["O-602"], ring, start="O-602")
    with pytest.raises(NavplanError, match="the start .* is closed"):
        parse_closures(["C-1@1"], ring, start="C-1 nt O-601 O-602 E")


def test_graph_maps_close_nodes_and_refuse_slots():
    m = parse_graph_line("O-0 ool C-0 ; C-0 cf C-1 ; C-1 ior O-1 ; C-0 iol O-2", name="g")
    c = parse_closures(["C-1"], m)
    assert c.items[0].what == "node C-1"
    assert c.closed_map().walk("O-0", ["ool", "iol"]).executable
    assert not c.closed_map().walk("O-0", ["ool", "cf", "ior"]).executable
    with pytest.raises(NavplanError, match="graph map") as e:
        parse_closures(["C-1@2"], m)
    assert e.value.token == "C-1@2"
    with pytest.raises(NavplanError, match="no node of that name"):
        parse_closures(["C-7"], m)


# ------------------------------------------------------------------- the search and routes

def test_the_route_search_drops_walks_through_a_closure(ring):
    c = parse_closures(["C-1@4-5"], ring)
    open_search = search_routes(TEXT, ring, "O-602")
    assert any(c.crossed("O-602", w.behaviors) for w in open_search.candidates)
    closed_search = search_routes(TEXT, c.closed_map(), "O-602")
    assert closed_search.candidates
    assert not any(c.crossed("O-602", w.behaviors) for w in closed_search.candidates)
    assert not any(c.crossed("O-602", b) for b in closed_search.fits)


def test_a_route_goes_around_a_closed_stretch_and_says_so(ring):
    plain = route(ring, "B-60", "O-602")
    assert plain.behaviors == WORDS_PLAN
    r = route(ring, "B-60", "O-602", closed=["C-1@4-5"])
    assert r.end_room == "B-60" and r.executable
    assert not parse_closures(["C-1@4-5"], ring).crossed("O-602", r.behaviors)
    assert any("C-1@4-5" in w and "goes around" in w for w in r.warnings)
    with pytest.raises(NavplanError, match="no executable plan from O-602 reaches node B-60 "
                                           "on map east-ring with the closures"):
        route(ring, "B-60", "O-602", closed=["B-60"])


# ------------------------------------------------------------------------------ translation

@pytest.mark.parametrize("decoder", ["routes", "masked", "beam"])
def test_a_closed_stretch_forces_the_plan_around_the_ring(bundled, ring, decoder):
    words = bundled.translate(TEXT, ring, "O-602", decoder)
    c = parse_closures(["C-1@4-5"], ring)
    assert c.crossed("O-602", words.behaviors)           # the words lead through C-1@4-5
    r = bundled.translate(TEXT, ring, "O-602", decoder, closed=["C-1@4-5"])
    assert r.executable and r.end_room == words.end_room
    assert not c.crossed("O-602", r.behaviors)
    assert not any(c.crossed("O-602", a["behaviors"]) for a in r.alternatives)
    assert any("C-1, slots 4 to 5 (C-1@4-5), which is closed: the plan goes around it"
               in w for w in r.warnings)


def test_a_closed_goal_door_is_said_and_not_entered(bundled, ring):
    r = bundled.translate(TEXT, ring, "O-602", closed=["B-60"])
    assert not r.executable and r.end_nodes == [] and r.end_room is None
    assert r.failed_at == len(WORDS_PLAN) - 1 and r.nodes[-1] != "B-60"
    assert r.confidence == 0.0 and r.alternatives == []
    assert any("the door of B-60 (B-60), which is closed, and no way around it reaches "
               "B-60: there is no plan" in w for w in r.warnings)


def test_without_closures_the_answer_is_unchanged(bundled, ring):
    plain = bundled.translate(TEXT, ring, "O-602").to_dict()
    assert bundled.translate(TEXT, ring, "O-602", closed=None).to_dict() == plain
    assert bundled.translate(TEXT, ring, "O-602", closed=[]).to_dict() == plain
    # a closure off the plan's way changes nothing of the plan
    off = bundled.translate(TEXT, ring, "O-602", closed=["C-5"]).to_dict()
    assert {k: v for k, v in off.items() if k != "alternatives"} == \
        {k: v for k, v in plain.items() if k != "alternatives"}


def test_translate_many_reads_the_closures_on_each_item(bundled, ring):
    good, bad = bundled.translate_many([(TEXT, ring, "O-602"), (TEXT, ring, "O-602")],
                                       closed=["C-1@4-5"])
    assert good.to_dict() == bad.to_dict() and good.end_room == "B-60"
    out = bundled.translate_many([(TEXT, ring, "O-602")], closed=["C-1@9"], errors="return")
    assert isinstance(out[0], NavplanError) and "item 1: slot 9" in out[0].message


# ------------------------------------------------------------------------------ interfaces

def test_cli_refuses_a_bad_token_naming_it():
    code, err = run_cli(["translate", "--map", str(RING), "--start", "O-602", "--closed",
                         "C-1@4-9", TEXT])
    assert code == 2 and "slot 9 is outside corridor C-1" in err and "'C-1@4-9'" in err
    code, err = run_cli(["route", "--map", str(RING), "--start", "O-602", "--to", "B-60",
                         "--closed", "C-1@4-5,nowhere"])
    assert code == 2 and "(token 'nowhere')" in err


def test_cli_route_goes_around(capsys):
    from navplan.apps.cli import main
    assert main(["route", "--map", str(RING), "--start", "O-602", "--to", "B-60",
                 "--closed", "C-1@4-5", "--json"]) == 0
    answer = json.loads(capsys.readouterr().out)
    assert answer["end_room"] == "B-60" and answer["behaviors"] != WORDS_PLAN
    assert answer == plan_json("east-ring", route(load_map(RING), "B-60", "O-602",
                                                  closed=["C-1@4-5"]))


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    from fastapi.testclient import TestClient

    from navplan.apps.http.serve import create_app
    nav = Navigator.load(tiny_checkpoint(tmp_path_factory.mktemp("m") / "tiny.pt"))
    with TestClient(create_app(nav, {"floor": FLOOR, "ring": RING})) as c:
        yield c


def test_http_refuses_a_bad_token_with_422_naming_it(client):
    r = client.post("/translate", json={"instruction": "go out and turn left", "map": "floor",
                                        "start": "O-0", "closed": ["C-2@1", "C-2@9"]})
    assert r.status_code == 422
    assert "slot 9 is outside corridor C-2" in r.json()["detail"]
    assert "'C-2@9'" in r.json()["detail"]
    r = client.post("/route", json={"map": "floor", "to": "kitchen", "start": "O-0",
                                    "closed": ["K-7"]})
    assert r.status_code == 422 and "(token 'K-7')" in r.json()["detail"]
    r = client.post("/translate", json={"instruction": "go", "map": "floor", "start": "O-0",
                                        "closed": "C-2"})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == "body.closed"


def test_http_plans_avoid_the_closures(client):
    ring = load_map(RING)
    c = parse_closures(["C-1@4-5"], ring)
    r = client.post("/route", json={"map": "ring", "to": "B-60", "start": "O-602",
                                    "closed": ["C-1@4-5"]})
    assert r.status_code == 200 and r.json()["end_room"] == "B-60"
    assert not c.crossed("O-602", r.json()["behaviors"])
    for decoder in ("masked", "beam"):
        r = client.post("/translate", json={"instruction": TEXT, "map": "ring",
                                            "start": "O-602", "decoder": decoder,
                                            "closed": ["C-1@4-5"]})
        assert r.status_code == 200
        assert not c.crossed("O-602", r.json()["behaviors"])
    schema = client.get("/openapi.json").json()["components"]["schemas"]
    assert "closed" in schema["TranslateRequest"]["properties"]
    assert "closed" in schema["RouteRequest"]["properties"]


def test_mcp_tools_take_closures(tmp_path):
    pytest.importorskip("mcp")
    import anyio
    from mcp import Client

    from navplan.apps.mcp.server import build_server
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    server = build_server(nav, {"ring": RING})

    async def go():
        async with Client(server) as c:
            ok = await c.call_tool("route", {"map": "ring", "to": "B-60", "start": "O-602",
                                             "closed": ["C-1@4-5"]})
            bad = await c.call_tool("translate", {"instruction": TEXT, "map": "ring",
                                                  "start": "O-602", "closed": ["C-1@9"]})
            return ok, bad
    ok, bad = anyio.run(go)
    assert not ok.is_error and ok.structured_content["end_room"] == "B-60"
    assert bad.is_error and "slot 9 is outside corridor C-1" in bad.content[0].text


def test_the_worked_example_prints_what_docs_translating_shows(capsys, monkeypatch):
    """docs/translating.md's Closures section: each command and the output block after it."""
    from conftest import doc_commands
    from navplan.apps.cli import main
    pairs = doc_commands("translating.md", "Closures")
    assert len(pairs) == 2
    monkeypatch.chdir(ROOT)
    for argv, shown in pairs:
        assert main(argv) == 0
        assert capsys.readouterr().out == shown


def test_a_closed_node_of_a_graph_map_is_never_passed(tmp_path):
    """On a graph map (no slots) a closure is a node: the masked and beam plans never step on
    it, whatever a random model would say."""
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    m = parse_graph_line("O-0 ool C-0 ; O-0 oor C-1 ; C-0 cf C-1 ; C-1 cf C-0 ; C-0 iol O-2 ; "
                         "C-1 ior O-1 ; C-0 rt C-2 ; C-2 iol O-3", name="g")
    c = parse_closures(["C-0"], m)
    for decoder in ("masked", "beam"):
        for text in ("go out of the office and turn left", "turn right then enter the room"):
            r = nav.translate(text, m, "O-0", decoder, closed=["C-0"])
            assert "C-0" not in r.nodes and not c.crossed("O-0", r.behaviors)


def test_where_the_plan_around_ends_elsewhere_the_shortest_way_there_is_the_answer(bundled,
                                                                                   ring):
    """A decode on the closed map that ends in another room than the words' is not the
    answer: the shortest plan to the words' room around the closures is, read back by the
    model, with the words' answer's confidence."""
    import dataclasses
    import math

    from navplan.maps.route import shortest_plan
    p = bundled.prepare(TEXT, ring, "O-602", closed=["C-1@4-5"])
    words = bundled.translate(TEXT, ring, "O-602")
    elsewhere = dataclasses.replace(words, end_nodes=["O-611"], warnings=[])
    r = bundled._closed_answer(p, words, elsewhere)
    assert r.behaviors == shortest_plan(p.closures.closed_map(), "O-602", ["B-60"])
    assert r.executable and r.end_room == "B-60" and r.confidence == words.confidence
    assert math.isfinite(r.log_prob) and r.log_prob < 0 and r.alternatives[0]["behaviors"] == \
        r.behaviors
    assert "goes around it to B-60" in r.warnings[-1]
