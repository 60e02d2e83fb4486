"""Layout maps for users: the schema (good and bad documents, with locations), conversion to the
position graph and back (lossless), exported dataset maps (every gold plan executes and ends at
its goal), the floor-plan drawing, and plans that report the one room they reach."""
from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pytest

from navplan.core.errors import NavplanError
from navplan.maps.mapfile import check_map, dump_doc, load_doc, load_map, map_from_obj, save_map

EXAMPLES = Path(__file__).resolve().parent.parent / "src" / "navplan" / "examples"
DATA = Path("/work/shared/zang2018")

# C-1 runs east (its left is north). C-2 leaves it to the north at C-1's slot 2 (a left turn for
# someone going east), so its direction follows from the junction; its doors are given by wall.
# C-3 goes on past a hall at the end of C-2.
GOOD = """\
name: small
rooms: {O-1: office, O-2: office, K-1: kitchen, R-1: room, B-1: bathroom}
corridors:
  C-1:
    direction: E
    slots:
      - {left: O-1, right: O-2, landmarks: [window]}
      - {}
      - {left: K-1}
  C-2:
    slots:
      - {}
      - {E: R-1}
      - {}
  C-3:
    direction: N
    slots: [{}, {W: B-1}]
junctions:
  - [C-1@2, C-2@0, left]
halls:
  - [C-2@end, C-3@0]
"""


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def errors(problems):
    return [p for p in problems if p.severity == "error"]


def test_a_good_document_becomes_a_layout_and_walks_end_at_one_room(tmp_path):
    doc = load_doc(write(tmp_path, "small.yaml", GOOD))
    lay = doc.layout.layout
    assert {c: x.direction for c, x in lay.corridors.items()} == {"C-1": 3, "C-2": 0, "C-3": 0}
    doors = {d.room: (d.corridor, d.slot, d.side) for d in lay.doors}
    # C-2 runs north: its east wall is its right; C-3 runs north: west is its left
    assert doors["R-1"] == ("C-2", 1, 1) and doors["B-1"] == ("C-3", 1, 0)
    assert [(j.kind, j.a, j.a_slot, j.b, j.b_slot) for j in lay.junctions] == [
        ("hall", "C-2", 2, "C-3", 0), ("junction", "C-1", 2, "C-2", 0)]
    m = doc.to_map()
    assert not m.ambiguous_steps()
    cases = {("O-1", "ool cf cf iol"): "K-1",            # east along C-1, K-1 on the left
             ("O-1", "ool cf cf lt cf ior"): "R-1",      # left into C-2, R-1 on the right
             ("O-2", "oor cf cf lt cf cf chs cf iol"): "B-1",
             ("O-1", "oio"): "O-2"}
    for (start, plan), goal in cases.items():
        w = m.walk(start, plan.split())
        assert w.executable and w.end_nodes == {goal}, (start, plan)
    # the position names carry the places at the slot and the heading
    assert "C-1 nt O-1 O-2 E" in m.nodes and "C-2 nt R-1 N" in m.nodes
    # a slot's landmarks ride on the cf steps into it
    assert {t.attributes for t in m.triplets if t.dst.startswith("C-1 nt O-1 O-2")
            and t.behavior == "cf"} == {("window",)}
    assert check_map(tmp_path / "small.yaml") == []


BAD = """\
name: bad
rooms: {O-1: office, O-2: office, O-3: office, X-9: office, R-7: room}
corridors:
  C-1:
    direction: E
    slots:
      - {left: [O-1, O-2]}
      - {right: O-3}
      - {left: O-3}
  C-2:
    direction: N
    slots:
      - {right: R-7}
junctions:
  - [C-1@1, C-2@4]
  - [C-1@0, C-9@0]
"""


def test_bad_document_names_every_problem_with_its_line(tmp_path):
    p = write(tmp_path, "bad.yaml", BAD)
    probs = check_map(p)
    by = {}
    for q in errors(probs):
        by.setdefault(q.line, []).append(q)
    assert "two doors on one side" in by[7][0].message and by[7][0].token == "O-2"
    assert "on C-1 slot 1 and C-1 slot 2" in by[9][0].message and by[9][0].token == "O-3"
    assert "outside corridor C-2" in by[15][0].message and by[15][0].token == "C-2@4"
    assert "not under 'corridors'" in by[16][0].message and by[16][0].token == "C-9"
    assert any("no door" in q.message and q.token == "X-9" for q in by[2])
    assert all(q.file == str(p) for q in probs)
    with pytest.raises(NavplanError) as e:
        load_map(p)
    assert str(e.value).startswith(f"{p}:") and "more error" in e.value.message


def test_a_key_given_twice_is_an_error_not_a_silent_overwrite(tmp_path):
    text = GOOD.replace("{left: K-1}", "{left: K-1, left: R-9}")
    probs = check_map(write(tmp_path, "dup.yaml", text))
    (e,) = [q for q in errors(probs) if "given twice" in q.message]
    assert e.line == 9 and e.token == "left"


def test_room_on_two_corridors(tmp_path):
    text = GOOD.replace("{E: R-1}", "{E: O-1}")
    (e,) = [q for q in errors(check_map(write(tmp_path, "two.yaml", text)))
            if "two corridors" in q.message]
    assert "O-1 has a door on two corridors: C-1 slot 0 and C-2 slot 1" in e.message
    assert e.token == "O-1" and e.line == 13


def test_corridors_that_cannot_share_one_compass(tmp_path):
    # C-2 is a left turn from C-1 (north) but its own direction says west
    text = GOOD.replace("  C-2:\n    slots:", "  C-2:\n    direction: W\n    slots:")
    es = errors(check_map(write(tmp_path, "compass.yaml", text)))
    assert any("cannot all be straight on one compass" in e.message and e.line == 20 for e in es)
    # and a corridor whose direction nothing gives
    text = GOOD.replace("[C-1@2, C-2@0, left]", "[C-1@2, C-2@0]")
    es = errors(check_map(write(tmp_path, "nodir.yaml", text)))
    assert any("needs a direction" in e.message and e.token == "C-2" for e in es)


def test_unreachable_room_and_corridors_that_do_not_fit_are_warnings(tmp_path):
    text = GOOD.replace("halls:\n  - [C-2@end, C-3@0]\n", "")
    probs = check_map(write(tmp_path, "apart.yaml", text))
    assert not errors(probs)
    (w,) = [q for q in probs if "unreachable" in q.message]
    assert w.token == "B-1" and w.line == 2


def test_names_the_model_has_never_seen_are_warnings(tmp_path):
    from navplan.maps.mapfile import check_obj
    import yaml
    vocabs = SimpleNamespace(nodes={"O-1", "O-2", "K-1", "R-1", "C-1", "C-2", "E", "W", "N", "S"},
                             attributes=set())
    _, probs = check_obj(yaml.safe_load(GOOD), vocabs=vocabs)
    (summary,) = [q for q in probs if "place name" in q.message]     # one line for all
    assert summary.token == "B-1" and "2 of 8 place name(s)" in summary.message
    assert "(B-1, C-3)" in summary.message and "it knows C-1..C-2, K-1, O-1..O-2, R-1" in \
        summary.message
    assert all(q.severity == "warning" for q in probs)


def test_landmark_words_the_model_has_never_seen_are_a_warning_at_their_slot(tmp_path):
    from navplan.maps.mapfile import check_map as check_file
    known = {"O-1", "O-2", "K-1", "R-1", "B-1", "C-1", "C-2", "C-3"}
    path = write(tmp_path, "small.yaml", GOOD)
    probs = check_file(path, vocabs=SimpleNamespace(nodes=known, attributes=set()))
    (w,) = [q for q in probs if "landmark" in q.message]
    assert w.severity == "warning" and w.token == "window" and w.line == 7
    assert "1 landmark(s) not in the model's vocabulary" in w.message
    probs = check_file(path, vocabs=SimpleNamespace(nodes=known, attributes={"window"}))
    assert not [q for q in probs if "landmark" in q.message]


def test_names_that_cannot_be_node_parts_are_errors():
    for bad in ("O 1", "N", "cf", "nt", "C-1@2"):
        obj = {"corridors": {"C-1": {"direction": "E", "slots": [{"left": bad}]}}}
        with pytest.raises(NavplanError, match="room name must"):
            map_from_obj(obj)


@pytest.mark.parametrize("a,b", [(".yaml", ".json"), (".json", ".yaml")])
def test_round_trip_through_the_graph_is_lossless(tmp_path, a, b):
    src = write(tmp_path, "small.yaml", GOOD)
    doc = load_doc(src)
    first = tmp_path / f"first{a}"
    save_map(doc, first)
    graph = tmp_path / "g.graph"
    save_map(load_doc(first), graph)
    back = load_doc(graph)
    assert back.layout is not None                 # a position graph reads back as a layout
    again = tmp_path / f"again{b}"
    back.layout.layout.name = doc.name            # a .graph line carries no name (its file does)
    save_map(back, again)
    assert load_doc(again).layout.to_obj() == doc.layout.to_obj()
    assert dump_doc(load_doc(again), "yaml") == dump_doc(doc, "yaml")
    g2 = tmp_path / "g2.graph"
    save_map(load_doc(again), g2)
    assert g2.read_text() == graph.read_text()     # the same triplets, in the same order
    assert load_map(graph).triplets == doc.to_map().triplets


def test_example_floor_round_trips_and_reads_like_a_building():
    doc = load_doc(EXAMPLES / "floor.json")
    assert 15 <= len(doc.layout.layout.rooms) <= 40
    text = (EXAMPLES / "floor.json").read_text()
    assert dump_doc(doc, "json") == text          # the file is in its canonical form
    from navplan.maps.layoutdoc import layout_doc_from_map
    back = layout_doc_from_map(doc.to_map()).to_obj()
    want = doc.layout.to_obj()
    # A .graph line keeps the geometry; notes, places, and kinds the ids do not say (R-3 is a
    # lab), live only in the JSON/YAML document.
    assert want["rooms"].pop("R-3") == "lab" and back["rooms"].pop("R-3") == "room"
    assert back == {k: v for k, v in want.items() if k not in ("notes", "places")}


def test_graph_without_geometry_still_loads_as_before():
    m = load_map(Path(__file__).parent / "data" / "graph-floor.json")
    assert m.walk("O-6", "ool cf cf cf chs cf iol".split()).end_nodes == {"B-1", "O-7"}


# ------------------------------------------------------------------------- dataset maps

@pytest.fixture(scope="module")
def dataset_plans():
    if not (DATA / "train.answer").is_file():
        pytest.skip(f"the dataset is not at {DATA}")
    from collections import defaultdict
    from navplan.data.dataset import SPLITS, load_split
    plans = defaultdict(list)
    for split in SPLITS:
        if (DATA / f"{split}.answer").is_file():
            for ex in load_split(DATA, split)[0]:
                plans[ex.map_id].append(ex.plan)
    return plans


# map83: a clean map of 26 rooms; map101 and map104: maps whose plans walk turns the geometry
# alone does not give (exported as 'turns'); map101 also has choices its plans left open.
@pytest.mark.parametrize("map_id", ["map83", "map101", "map104"])
def test_exported_dataset_map_runs_every_gold_plan(tmp_path, dataset_plans, map_id):
    from navplan.apps.cli.cmd_map import export_layout
    from navplan.maps.layout import position_graph, reconstruct
    from navplan.maps.mapfile import MapDoc
    doc = MapDoc.from_layout(export_layout(DATA, map_id))
    out = tmp_path / f"{map_id}.yaml"
    save_map(doc, out)
    assert not errors(check_map(out))
    m = load_map(out)
    plans = dataset_plans[map_id]
    for p in plans:
        w = m.walk(p[0], p[1::2])
        assert w.executable and w.end_nodes == {p[-1]}, " ".join(p)
    # the exported-then-converted graph is exactly the one the model is trained on
    rebuilt = position_graph(reconstruct([(i, p) for i, p in enumerate(plans)], map_id))
    assert m.triplets == rebuilt.triplets
    if map_id != "map83":
        assert "turns:" in out.read_text()


def test_export_names_an_unknown_map(tmp_path):
    if not (DATA / "train.answer").is_file():
        pytest.skip(f"the dataset is not at {DATA}")
    from navplan.apps.cli.cmd_map import export_layout
    with pytest.raises(NavplanError, match="no plans of map"):
        export_layout(DATA, "map99999")


# ------------------------------------------------------------------------------ drawing

def _png(path):
    import matplotlib.image as mpimg
    return mpimg.imread(path)[..., :3]


def _red(img):
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return int(((r > 0.75) & (g < 0.3) & (b < 0.3)).sum())


def test_floor_plan_is_drawn_to_scale_with_the_path(tmp_path):
    from navplan.apps.draw.show import draw_map
    m = load_map(EXAMPLES / "floor.json")
    plain = draw_map(m, tmp_path / "plain.png", start="O-3")
    path = draw_map(m, tmp_path / "path.png", start="O-3",
                    predicted="ool cf lt cf cf cf ior".split(), title="to O-7")
    a, b = _png(plain), _png(path)
    assert a.shape == b.shape and a.shape[0] >= 500 and a.shape[1] >= 500
    assert a.std() > 0.05                              # not blank
    assert _red(b) > _red(a) + 500                     # the red path (and end ring) is drawn
    # taller than wide: the floor has more slots north-south than east-west
    assert a.shape[0] > a.shape[1]


def test_forty_room_floor_stays_legible(tmp_path):
    from navplan.apps.draw.floorplan import BOX, Plan
    from navplan.maps.format_layout import parse_layout_obj
    from navplan.maps.problems import Problems
    # four parallel corridors of five slots with doors on both sides, joined by a fifth
    corridors = {f"C-{k}": {"direction": "N", "slots": [{}] + [
        {"left": f"O-{10 * k + 2 * s}", "right": f"O-{10 * k + 2 * s + 1}"} for s in range(5)]}
        for k in range(4)}
    corridors["C-9"] = {"direction": "E", "slots": [{} for _ in range(16)]}
    junctions = [[f"C-9@{5 * k}", f"C-{k}@0"] for k in range(4)]
    ck = Problems(None)
    doc = parse_layout_obj({"corridors": corridors, "junctions": junctions}, ck)
    assert not errors(ck.problems) and len(doc.layout.rooms) == 40
    plan = Plan(doc)
    boxes = [plan.room(r) for r in doc.layout.rooms]
    for i, (x, y) in enumerate(boxes):            # no two room boxes overlap
        for (u, v) in boxes[i + 1:]:
            assert abs(x - u) >= BOX[0] or abs(y - v) >= BOX[1]
    from navplan.apps.draw.floorplan import draw_floorplan
    out = draw_floorplan(doc, doc.to_map(), tmp_path / "forty.png", start="O-0",
                         predicted=["ool", "cf"])
    img = _png(out)
    assert 500 <= img.shape[1] <= 2200 and img.std() > 0.05


# -------------------------------------------------------------------------- translations

def test_results_report_the_one_room_reached():
    from navplan.api import Result
    from navplan.apps.cli.cmd_translate import format_result
    m = load_map(EXAMPLES / "floor.json")
    beh = "ool cf lt cf cf cf ior".split()
    w = m.walk("O-3", beh)
    nodes = [next(iter(f)) for f in w.frontiers]
    r = Result("go", "O-3", beh, nodes, True, None, sorted(w.end_nodes), 0.5, -0.7, "masked")
    assert r.end_room == "O-7" and r.to_dict()["end_room"] == "O-7" and not r.ambiguous
    text = format_result(r)
    assert "ends at O-7\n" in text and "ambiguous" not in text
    assert "[C-0 nt O-3 B-0 E]" in r.plan_line()
    # a plan that stops in a corridor reports the corridor and the position
    r2 = Result("go", "O-3", ["ool"], nodes[:2], True, None, [nodes[1]], 0.5, -0.7, "masked")
    assert r2.end_room == "C-0" and "ends at C-0 (at [C-0 nt O-3 B-0 E])" in format_result(r2)
    # a map without geometry may leave a plan between nodes: then it says so
    r3 = Result("go", "O-6", ["iol"], ["O-6", ["B-1", "O-7"]], True, None, ["B-1", "O-7"], 0.5,
                -0.7, "masked")
    assert r3.end_room is None and "ambiguous" in format_result(r3)


def test_cli_check_and_convert(tmp_path, capsys):
    from navplan.apps.cli import main
    src = write(tmp_path, "small.yaml", GOOD)
    assert main(["map", "check", str(src)]) == 0
    assert main(["map", "convert", str(src), str(tmp_path / "s.graph")]) == 0
    assert main(["map", "convert", str(tmp_path / "s.graph"), str(tmp_path / "s.json")]) == 0
    assert json.loads((tmp_path / "s.json").read_text())["corridors"]["C-2"]["direction"] == "N"
    bad = write(tmp_path, "bad.yaml", BAD)
    capsys.readouterr()
    assert main(["map", "check", str(bad), "--json"]) == 1
    rep = json.loads(capsys.readouterr().out)
    assert rep["errors"] >= 5 and all(p["line"] for p in rep["problems"] if p["severity"] == "error")


@pytest.mark.parametrize("slot", ["9" * 5000, "12345678901", "١"])
def test_a_slot_number_no_corridor_has_is_an_error_not_a_traceback(tmp_path, slot):
    """A junction or place slot of 5,000 digits overflowed int() (a traceback, HTTP 500);
    a digit of another script ('@١') was read as slot 1."""
    def the_slot_error(problems):
        (e,) = [p for p in errors(problems) if "outside corridor C-1" in p.message
                or "CORRIDOR@SLOT" in p.message]
        assert len(e.message) < 300 and len(e.token) < 50
        return e

    text = GOOD.replace("[C-1@2, C-2@0, left]", f"[C-1@{slot}, C-2@0, left]")
    assert the_slot_error(check_map(write(tmp_path, "slot.yaml", text))).line == 19
    text = GOOD + f"places:\n  printer: C-1@{slot}\n"
    the_slot_error(check_map(write(tmp_path, "place.yaml", text)))


def test_a_junction_that_joins_no_walk_is_said(tmp_path):
    """Two corridors of one slot joined end to end give no step between them: map check says
    so at the junction's line instead of only calling the far room unreachable."""
    from navplan.maps.mapfile import check_map
    p = tmp_path / "two-stubs.yaml"
    p.write_text("name: stubs\nrooms:\n  O-901: office\n  O-902: office\ncorridors:\n"
                 "  C-1:\n    direction: E\n    slots:\n      - {left: O-901}\n"
                 "  C-2:\n    direction: N\n    slots:\n      - {left: O-902}\n"
                 "junctions:\n  - [C-1@0, C-2@0]\n")
    found = [pr for pr in check_map(p) if "gives no step" in pr.message]
    assert len(found) == 1 and found[0].line == 15 and found[0].severity == "warning", found
    # with a second slot the junction joins the two, and nothing is said
    p.write_text(p.read_text().replace("      - {left: O-902}\n",
                                       "      - {left: O-902}\n      - {}\n"))
    assert not [pr for pr in check_map(p) if "gives no step" in pr.message]
