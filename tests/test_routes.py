"""The route reader and search (navplan.routes) and the routes decoder (decode/rerank.py): the
words read into constraints (counts of any size, numbers in words, anchors, corrections,
goal-only requests), the walks that fit them found first, the answer's account of the reading,
the reranker's weights file checked, and the decoder end to end on a tiny model."""
from __future__ import annotations

import json

import pytest

from conftest import tiny_checkpoint
from navplan.api import Navigator
from navplan.core.errors import NavplanError
from navplan.core.paths import EXAMPLES
from navplan.decode.plan import Plan
from navplan.decode.rerank import (FEATURES, Candidate, RerankWeights, _most_probable_entering,
                                   choose)
from navplan.maps.mapfile import load_map
from navplan.maps.route import route_to
from navplan.routes.reader import read_route
from navplan.routes.search import search_routes
from navplan.routes.walks import corridor_view, enumerate_walks
from navplan.routes.words import correct, number_at, regularize

# A corridor of 10 slots running east (left is north), every door on the map, a side corridor
# to the north at slot 5, a printer at slot 3 and a named place.
WING = """\
name: test-wing
rooms:
  O-1: office
  O-2: office
  O-3: office
  O-4: office
  O-5: office
  O-6: office
  O-7: office
  O-8: office
  O-9: office
  O-10: office
  O-11: office
  O-12: office
  O-13: office
  O-14: office
  O-15: office
  O-16: office
  O-17: office
  O-18: office
  O-19: office
  K-1: kitchen
  L-1: lab
corridors:
  C-1:
    direction: E
    slots:
      - {left: O-1, right: O-2}
      - {left: O-3, right: O-4}
      - {left: O-5, right: O-6}
      - {left: O-7, right: O-8, landmarks: [printer]}
      - {left: O-9, right: O-10}
      - {right: O-11}
      - {left: O-12, right: O-13}
      - {left: O-14, right: O-15}
      - {left: O-16, right: K-1}
      - {left: O-17, right: O-18}
  C-2:
    direction: N
    slots:
      - {}
      - {left: O-19, right: L-1}
junctions:
  - [C-1@5, C-2@0, left]
places:
  microscopy: L-1
"""


@pytest.fixture(scope="module")
def wing(tmp_path_factory):
    p = tmp_path_factory.mktemp("wing") / "wing.map.yaml"
    p.write_text(WING)
    return load_map(p)


def best(wing, instruction, start="O-2"):
    s = search_routes(instruction, wing, start)
    return list(s.candidates[0].behaviors), s


def test_numbers_in_words_and_digits():
    assert number_at("three twelve".split(), 0) == (312, 2)
    assert number_at("two oh four".split(), 0) == (204, 3)
    assert number_at("four hundred and six".split(), 0) == (406, 4)
    words, _ = regularize("Take the 3 rd door, then the tenth")
    assert [w.text for w in words if w.text.startswith("#")] == ["#3", "#10"]


def test_a_correction_takes_the_old_word_back_and_keeps_what_was_said_with_it():
    words, notes = regularize("walk past two doors on the left, no, three doors, and go in")
    assert " ".join(w.text for w in words).startswith("walk past three doors on the left")
    assert notes == ["took 'two' back for 'three'"]
    words, _ = regularize("turn left... actually no, turn right")
    assert "left" not in [w.text for w in words]


def test_counts_of_any_size_are_read_and_found(wing):
    # "pass N doors and take the next one": the (N+1)th door on that side
    plan, s = best(wing, "Exit and turn left. Pass three doors on your right and go into "
                         "the next one.", start="O-1")
    assert s.sketch.goal.nth == 4 and s.sketch.goal.side == 1
    # O-1 is at slot 0 on the left; heading west is a dead end, so east: the 4th right door
    # after the start's slot is O-10 (slots 1..4: O-4 O-6 O-8 O-10)
    assert wing.walk("O-1", plan).end_nodes == {"O-10"}
    plan, s = best(wing, "out of office 2 turn right, it's the seventh door on your left",
                   start="O-2")
    assert s.sketch.goal.nth == 7
    # the left doors heading east: O-3 O-5 O-7 O-9 (slot 5 opens) O-12 O-14 O-16
    assert wing.walk("O-2", plan).end_nodes == {"O-16"}


def test_a_door_counted_from_a_landmark(wing):
    plan, s = best(wing, "Go out, turn right. Enter the first door on the left after the "
                         "printer.", start="O-2")
    assert s.sketch.goal.relation == "after" and s.sketch.goal.anchor.landmark == "printer"
    assert wing.walk("O-2", plan).end_nodes == {"O-9"}


def test_a_side_corridor_walked_past_is_not_a_turn(wing):
    plan, _ = best(wing, "Go out and turn right. Walk past the hallway on your left; the "
                         "office right after it on the left is yours.", start="O-2")
    assert "lt" not in plan and wing.walk("O-2", plan).end_nodes == {"O-12"}


def test_a_goal_only_request_is_navplan_routes_plan(wing):
    plan, s = best(wing, "could you take this to the microscopy lab please?", start="O-2")
    assert s.sketch.destination and s.destination
    assert plan == route_to(wing, "O-2", "L-1")[0]
    _, s = best(wing, "seventeen please", start="O-2")    # a short number alone: no room
    assert not s.sketch.destination
    plan, s = best(wing, "office 17 please", start="O-2")
    assert plan == route_to(wing, "O-2", "O-17")[0]


def test_every_walk_is_executable_and_ends_in_a_room(wing):
    view = corridor_view(wing)
    walks = enumerate_walks(view, "O-2")
    assert len(walks) > 20
    for w in walks:
        walk = wing.walk("O-2", list(w.behaviors))
        assert walk.executable and walk.end_nodes == {w.end}


def test_a_graph_map_has_no_route_search():
    m = load_map(EXAMPLES / "floor.json")
    assert corridor_view(m) is not None     # the example floor is a layout map
    graph = load_map_from_line()
    assert search_routes("turn left", graph, "O-0") is None


def load_map_from_line():
    from navplan.maps.graph import parse_graph_line
    return parse_graph_line("O-0 ool C-0 ; C-0 cf C-1 ; C-1 iol O-1 ;", name="g")


def test_the_reader_leaves_unread_words_in_the_sketch_not_a_guess(wing):
    sketch = read_route("left", wing, "O-2")
    assert sketch.describe() == ["exit to the left"]


def test_the_weights_file_is_checked(tmp_path):
    bad = tmp_path / "w.json"
    bad.write_text(json.dumps({"weights": {"no_such_feature": 1.0}}))
    with pytest.raises(NavplanError, match="no_such_feature"):
        RerankWeights.load(bad)
    bad.write_text("{not json")
    with pytest.raises(NavplanError) as e:
        RerankWeights.load(bad)
    assert str(bad) in str(e.value)
    shipped = RerankWeights.load()           # the bundled weights name known features only
    assert set(shipped.weights) <= set(FEATURES) and shipped.weights
    assert 0.5 < shipped.destination_confidence < 1.0 and 0 < shipped.clarify_margin < 1
    bad.write_text(json.dumps({"weights": {}, "destination_confidence": 1.5}))
    with pytest.raises(NavplanError, match="destination_confidence must be from 0 to 1"):
        RerankWeights.load(bad)


def test_a_request_that_names_a_place_is_as_sure_as_such_routes_were_on_dev():
    from navplan.decode.rerank import destination_probabilities
    probs = destination_probabilities([0.1, 0.6, 0.3], 0, 0.85)
    assert probs[0] == 0.85 and probs[1] == pytest.approx(0.15 * 2 / 3)
    assert sum(probs) == pytest.approx(1.0) and max(probs) == probs[0]
    assert destination_probabilities([1.0], 0, 0.85) == [0.85]


def test_the_confidence_model_moves_the_plans_probability_and_keeps_it_first(tmp_path):
    from navplan.decode.rerank import CONFIDENCE_FEATURES, calibrated, confidence_features
    feats = [[0.0] * len(FEATURES) for _ in range(3)]
    feats[0][FEATURES.index("greedy")] = 1.0             # the model's plan, not the rules' top
    feats[1][FEATURES.index("route_top")] = 1.0
    probs = [0.9, 0.08, 0.02]
    z = confidence_features(feats, probs, 0)
    assert len(z) == len(CONFIDENCE_FEATURES)
    assert z[2:5] == [1.0, 0.0, 0.0]                  # model agrees, rules do not, nor each other
    # a model that distrusts a plan the rules do not back
    doubt = {"bias": 0.0, "weights": [3.0 if f == "rules_agree" else 0.0
                                      for f in CONFIDENCE_FEATURES],
             "features": list(CONFIDENCE_FEATURES)}
    out = calibrated(probs, 0, feats, doubt)
    assert out[0] == pytest.approx(0.5) and sum(out) == pytest.approx(1.0)
    assert out[1] / out[2] == pytest.approx(0.08 / 0.02)
    # however low the model puts it, the plan is never below an alternative it lists
    out = calibrated(probs, 0, feats, {**doubt, "bias": -20.0})
    assert out[0] >= max(out[1:]) and sum(out) == pytest.approx(1.0)
    # a weights file's confidence model must name these features
    bad = tmp_path / "w.json"
    bad.write_text(json.dumps({"weights": {}, "confidence": {**doubt, "features": ["x"]}}))
    with pytest.raises(NavplanError, match="confidence model"):
        RerankWeights.load(bad)


def test_choose_follows_the_weights():
    a = Candidate(("ool", "iol"), greedy=True, features=[0.0] * len(FEATURES))
    b = Candidate(("oor", "ior"), route_rank=0, features=[0.0] * len(FEATURES))
    b.features[FEATURES.index("route_top")] = 1.0
    assert choose([a, b], RerankWeights({"route_top": 1.0})) is b
    assert choose([a, b], RerankWeights({"route_top": -1.0})) is a
    assert choose([a, b], RerankWeights({})) is a          # a tie: the greedy plan


def test_the_routes_decoder_end_to_end(tmp_path, wing):
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    r = nav.translate("go out, turn right, take me to office 17", wing, "O-2", decoder="routes")
    assert r.executable and r.reading is not None and r.decoder == "routes"
    r = nav.translate("take me to the microscopy lab", wing, "O-2", decoder="routes")
    assert r.behaviors == route_to(wing, "O-2", "L-1")[0]          # goal-only: the route
    assert r.reading["destination"] and r.reading["chosen_by"] == "route search"
    # a map without positions: the model's own candidates, no reading
    m = load_map(EXAMPLES / "floor.json")
    start = sorted(n for n in m.nodes if n.startswith("O-"))[0]
    routed = nav.translate("turn left", load_map_from_line(), "O-0", decoder="routes")
    assert routed.executable and routed.reading is None
    assert nav.translate("turn left", m, start, decoder="routes").executable
    # the plan is the most probable one the answer lists
    r = nav.translate("go out, turn right, take me to office 17", wing, "O-2", decoder="routes",
                      alternatives=4)
    assert r.alternatives[0]["behaviors"] == r.behaviors
    assert all(a["probability"] <= r.confidence for a in r.alternatives)


def test_on_a_graph_map_a_runaway_walk_is_not_the_plan():
    """A corridor that loops on itself (C-0 cf C-0, the dataset's graphs) lets a greedy walk run
    cf to the length limit: the plan is the most probable candidate that enters a room."""
    runaway = Candidate(("oor",) + ("cf",) * 30, greedy=True, lp=-3.0)
    door = Candidate(("oor", "cf", "cf", "ior"), beam_rank=1, lp=-5.0)
    plan = _most_probable_entering([runaway, door], Plan(list(runaway.behaviors), -3.0))
    assert plan.behaviors == list(door.behaviors)
    # none enters a room: the greedy plan stays (and the answer's checks say so)
    alone = _most_probable_entering([runaway], Plan(list(runaway.behaviors), -3.0))
    assert alone.behaviors == list(runaway.behaviors)


def test_a_plan_that_enters_no_room_is_flagged_not_to_act_on():
    from types import SimpleNamespace
    from navplan.translate.request import plan_warnings
    p = SimpleNamespace(known_words=frozenset({"go", "office", "enter", "door"}),
                        tokens=["go", "out", "and", "enter", "the", "door"], start="O-1")
    walk = SimpleNamespace(executable=True, end_nodes={"C-0"})
    runaway = plan_warnings(p, ["oor"] + ["cf"] * 30, walk)
    assert any("does not end by entering a room" in w for w in runaway)
    walk = SimpleNamespace(executable=True, end_nodes={"O-4"})
    for plan in (["oor", "cf", "ior"], ["oio"]):
        assert not any("entering a room" in w for w in plan_warnings(p, plan, walk))


def test_a_walk_can_start_in_a_corridor_and_counts_from_where_the_robot_stands(wing):
    """A start from a robot's pose is a corridor position: the walks begin there, facing its
    heading, and its own slot's doors are the first it passes."""
    view = corridor_view(wing)
    (here,) = [s for s in view.stops.values() if s.doors == ("O-3", "O-4")
               and s.ahead and view.stops[s.ahead].doors == ("O-5", "O-6")]   # slot 1, east
    walks = enumerate_walks(view, here.node)
    assert walks and all(wing.walk(here.node, list(w.behaviors)).end_nodes == {w.end}
                         for w in walks)
    assert {w.behaviors for w in walks if len(w.behaviors) == 1} == {("iol",), ("ior",)}
    plan, _ = best(wing, "Enter the office on your right.", start=here.node)
    assert wing.walk(here.node, plan).end_nodes == {"O-4"}
    plan, _ = best(wing, "Pass two doors on your right and go into the next one.",
                   start=here.node)
    assert wing.walk(here.node, plan).end_nodes == {"O-8"}      # O-4, O-6 passed


def test_a_request_the_model_cannot_read_still_gets_the_route_to_the_place_it_names(
        tmp_path, wing):
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    assert not nav.vocabs.knows("microscopy")
    r = nav.translate("microscopy?", wing, "O-2")           # the default: routes
    assert r.behaviors == route_to(wing, "O-2", "L-1")[0] and r.end_room == "L-1"
    assert not r.guess and any("route to the place it names" in w for w in r.warnings)
    assert r.confidence == r.alternatives[0]["probability"] < 1.0
    with pytest.raises(NavplanError, match="no word of the instruction is known"):
        nav.translate("microscopy?", wing, "O-2", decoder="masked")   # the model alone
    with pytest.raises(NavplanError, match="no word of the instruction is known"):
        nav.translate("xyzzy?", wing, "O-2")                  # names nothing on the map


@pytest.mark.parametrize("instruction, end", [
    # a room named as where the door is, not as the goal
    ("Go out and turn right; the office opposite office 8 is the one.", "O-7"),
    # the next door is counted from the corridor passed, not from the goal's own name
    ("Go out, turn right. Walk past the hallway on your left; office 12 is the next door on "
     "your left.", "O-12"),
    # "the corridor to X ... after it": the corridor
    ("Go out and turn right. Ignore the corridor to the microscopy lab on your left and take "
     "the second door on your left after it.", "O-14"),
    # "on your right after the printer": a side, not "right after" (immediately)
    ("Go out and turn right, and enter the door on your right after the printer.", "O-10"),
    # "at" before a landmark of the map says where the door is
    ("Go out and turn right, the door at the printer on the left side.", "O-7"),
])
def test_anchors_said_in_the_ways_people_say_them(wing, instruction, end):
    plan, s = best(wing, instruction, start="O-2")
    assert wing.walk("O-2", plan).end_nodes == {end}, s.sketch.describe()


def test_dont_is_a_negation_and_the_next_hall_is_no_door(wing):
    words, _ = regularize("Don't take the first door")
    assert [w.text for w in words][:2] == ["dont", "take"]       # not "down ' t"
    plan, s = best(wing, "Go out and turn right. Don't take the first door on your left, "
                         "take the one after.", start="O-2")
    assert s.sketch.goal.nth == 2 and wing.walk("O-2", plan).end_nodes == {"O-5"}


def test_a_hall_crossed_with_no_way_out_said_is_crossed_straight():
    """"through the lobby, to the end of the corridor. The last room on the right": nobody
    said a turn out of the hall, so going straight on costs least (but a turn is allowed)."""
    from types import SimpleNamespace
    from navplan.routes.score import COST, _turn_match
    from navplan.routes.sketch import TurnSpec
    run = SimpleNamespace(stops=[SimpleNamespace(at_end=False)])
    unsaid = TurnSpec(None, hall=True)
    costs = {b: _turn_match(unsaid, run, b, None, lambda a: set()) for b in ("chs", "chl", "chr")}
    assert costs["chs"] == 0 and costs["chl"] == costs["chr"] == COST["hall_turn_unsaid"] > 0
    assert COST["hall_turn_unsaid"] < COST["turn_wrong"]
    left = TurnSpec("left", hall=True)
    assert _turn_match(left, run, "chl", None, lambda a: set()) == 0




@pytest.fixture(scope="module")
def floor_maps():
    from navplan.experiments.floors.devset import DEFAULT_FLOORS
    return lambda name: load_map(DEFAULT_FLOORS / f"{name}.map.yaml")


def test_common_words_are_not_typos_and_the_maps_own_words_are_what_typos_stand_for(floor_maps):
    words, notes = regularize("walk all the way down to the west wing center, it takes a while")
    texts = [w.text for w in words]
    assert "all" in texts and "wing" in texts and "center" in texts, notes   # no hall/swing/enter
    assert "take" in texts                     # an inflection is still read as its stem
    # a word longer than any the reader looks for is left as it is
    assert correct("counterclockwise", targets=frozenset({"printer"})) is None
    m = floor_maps("maths-department")
    s = read_route("exit 601 turn left, then its the first door on the left after the notice "
                   "baord", m, "O-601")
    assert s.goal.anchor is not None and s.goal.anchor.landmark == "notice_board", s.notes


@pytest.mark.parametrize("name, start, instruction, want", [
    # the hall said in one clause, the crossing in the next
    ("twin-halls", "K-21", "Turn left out of the kitchen, walk to the hall, go straight "
     "across, and take the second door on your left.", [("hall", "straight")]),
    # an open area named by its use, crossed "straight over" / "thru"
    ("oakwood-care-home", "R-104", "out R, L at corner, L at next corner, straight thru "
     "the day area, then the first door on the left", [("turn", "left"), ("turn", "left"),
                                                       ("hall", "straight")]),
    ("startup-loft", "O-903", "out R, straight over the open plan, first door on the left",
     [("hall", "straight")]),
    # "the one straight ahead" takes back the side said before it
    ("startup-loft", "K-91", "turn left into the open area and take the corridor on your "
     "left, no sorry, the one straight ahead, the first door on the right",
     [("hall", "straight")]),
    # walking up to a corridor first: the side after it is a turn, not the exit's
    ("openplan-office", "O-510", "leave 510, go up to the main corridor and turn right, "
     "the second door on the left", [("turn", "right")]),
    # "round the corner to the left" is one turn
    ("startup-loft", "O-920", "come out and go left and then round the corner to the left, "
     "the second door on the right", [("turn", "left")]),
])
def test_turns_and_halls_said_in_the_ways_people_say_them(floor_maps, name, start,
                                                          instruction, want):
    s = read_route(instruction, floor_maps(name), start)
    got = [("hall" if t.hall else "turn", t.direction) for t in s.turns]
    assert got == want, s.describe()


def test_a_number_said_first_that_the_start_bears_is_the_start(floor_maps):
    # 104 names an office, a bathroom and a room; the robot stands in R-104
    s = read_route("104 -> out R, 2nd L", floor_maps("oakwood-care-home"), "R-104")
    assert not s.goal.rooms and "R-104" in s.start_named


@pytest.mark.parametrize("name, start, instruction, want", [
    # a door word that says which hall ("the entrance hall") and a hall's own word
    ("hartley-museum", "R-203", "leave and turn right, then go straight through the entrance "
     "hall and take the first door on the right", [("hall", "straight")]),
    ("hartley-museum", "R-208", "out to the right, across the rotunda straight on, second "
     "door on the left", [("hall", "straight")]),
    # a hall passed without a word of direction is crossed straight
    ("riverside-leisure", "R-82", "go out left and pass the foyer, then the second door on "
     "the right", [("hall", "straight")]),
    # the side said just before a hall is the way out of it
    ("riverside-leisure", "R-80", "exit reception, go left, then right at the foyer, the "
     "first door on the left", [("hall", "right")]),
])
def test_halls_named_and_left_the_ways_people_say_them(floor_maps, name, start, instruction,
                                                       want):
    s = read_route(instruction, floor_maps(name), start)
    got = [("hall" if t.hall else "turn", t.direction) for t in s.turns]
    assert got == want, s.describe()


def test_a_side_said_before_the_first_hall_is_still_the_exits(floor_maps):
    s = read_route("out of reception go right through the foyer and take the first door on "
                   "the left", floor_maps("riverside-leisure"), "R-80")
    assert s.exit == 1 and [t.direction for t in s.turns] == ["straight"] or \
        (s.exit == 1 and s.turns[0].hall), s.describe()


def test_a_place_whose_name_holds_an_ordinal_is_a_name(floor_maps):
    m = floor_maps("northgate-pier")
    s = read_route("where is first aid?", m, "O-32")
    assert s.goal.rooms == frozenset({"R-55"}) and s.destination, s.describe()
    s = read_route("turn left and go into first aid on your right", m, "B-51")
    assert s.goal.rooms == frozenset({"R-55"}) and not s.turns, s.describe()


def test_doors_counted_by_the_noun_of_the_maps_numbered_places(floor_maps):
    # the pier's rooms are "gate 31" ... "gate 50": "pass four gates" counts their doors
    s = read_route("out of gate 32 go right, pass three gates on your left and go in the "
                   "next one", floor_maps("northgate-pier"), "O-32")
    assert s.goal.nth == 4 and s.goal.side == 0, s.describe()


def test_a_short_room_number_after_into_is_the_goal(floor_maps):
    m = floor_maps("pemberton-law")
    s = read_route("exit office 77, turn right and go into 79", m, "O-77")
    assert s.goal.rooms == frozenset({"O-79"}), s.describe()
    # a small number before a door word is a count, never a room
    s = read_route("exit office 77, turn right and go into 2 doors down", m, "O-77")
    assert not s.goal.rooms, s.describe()


def test_a_landmark_said_in_two_words_the_map_writes_as_one(floor_maps):
    s = read_route("out of 119 turn left and take the first door on the left after the "
                   "notice board", floor_maps("ashcombe-hall"), "O-119")
    assert s.goal.anchor is not None and s.goal.anchor.landmark == "noticeboard", s.describe()


def test_a_place_said_before_corridor_names_the_corridor_not_the_goal(floor_maps):
    s = read_route("exit reception, turn left, cross the foyer into the pool corridor; the "
                   "men's changing room is the first door on the left",
                   floor_maps("riverside-leisure"), "R-80")
    assert s.goal.rooms == frozenset({"B-71"}), s.describe()


def test_the_next_junction_a_turn_is_at_is_not_the_goals_count(floor_maps):
    s = read_route("from the staff kitchen go left, take the first corridor on your left, at "
                   "the next junction turn right, and reception is at the end on the right",
                   floor_maps("ashcombe-hall"), "K-92")
    assert s.goal.nth is None and s.goal.rooms == frozenset({"R-91"}), s.describe()


def test_a_turn_at_a_counted_corridor_is_one_turn(floor_maps):
    s = read_route("leave and go left, turn right at the first corridor, then the fifth door on "
                   "the right", floor_maps("north-wing"), None)
    assert [(t.direction, t.nth) for t in s.turns] == [("right", 1)], s.describe()


def test_skip_the_first_left_and_take_the_second_is_the_second_left(floor_maps):
    s = read_route("out right, skip the first left and take the second, then the second door "
                   "on your right", floor_maps("north-wing"), None)
    assert [(t.direction, t.nth) for t in s.turns] == [("left", 2)], s.describe()
    assert s.goal.nth == 2 and s.goal.side == 1, s.describe()


def test_bring_me_in_a_place_is_where_to_go_not_where_the_robot_is(floor_maps):
    s = read_route("You bring me in the kitchen.", floor_maps("north-wing"), "O-1")
    assert s.destination and s.goal.rooms == frozenset({"K-12"}), s.describe()


def test_go_in_on_the_right_is_the_door_not_a_turn(floor_maps):
    s = read_route("leave and go left, then walk to the end and go in on the right",
                   floor_maps("north-wing"), None)
    assert not s.turns and s.goal.side == 1 and s.goal.at_end, s.describe()


def test_terse_counts_of_doors_by_side_letter(floor_maps):
    s = read_route("exit right - right - left - pass 4 L, next one", floor_maps("north-wing"),
                   None)
    assert s.goal.nth == 5 and s.goal.side == 0, s.describe()


def test_across_to_a_place_or_across_from_the_start_is_the_room_across(floor_maps):
    m = floor_maps("north-wing")
    s = read_route("go straight across to the kitchen", m, "O-101")
    assert s.exit == "across" and s.goal.rooms == frozenset({"K-12"}), s.describe()
    s = read_route("the one you want is right across from 101", m, "O-101")
    assert s.exit == "across" and s.goal.anchor is None, s.describe()


def test_out_of_a_named_place_is_the_start(floor_maps):
    s = read_route("head out of the kitchen to the left and take the second door on the right",
                   floor_maps("north-wing"), "K-12")
    assert "K-12" in s.start_named and not s.goal.rooms, s.describe()
    assert s.exit == 0 and s.goal.nth == 2 and s.goal.side == 1, s.describe()


def test_right_that_opens_or_tags_what_is_said_is_no_side(floor_maps):
    m = floor_maps("north-wing")
    for said in ("right so from 101 you go left, first door on the right",
                 "right, so, you come out and go left, first door on the right",
                 "ok you're in 101, right, go left and it's the first door on your right"):
        s = read_route(said, m, "O-101")
        assert s.exit == 0 and s.goal.nth == 1 and s.goal.side == 1, (said, s.describe())
    s = read_route("turn right across the hall", m, "O-101")
    assert s.turns or s.exit == 1, s.describe()        # a side after a turn verb stays one


def test_terse_counts_of_doors_on_a_side(floor_maps):
    s = read_route("out R, pass 2 on L, next L", floor_maps("north-wing"), "O-101")
    assert s.exit == 1 and s.goal.nth == 3 and s.goal.side == 0, s.describe()


def test_count_the_doors_after_an_anchor_counts_from_it(floor_maps):
    s = read_route("Go out and turn right. After the kitchen, count the doors on your left: "
                   "the second one.", floor_maps("north-wing"), "O-101")
    assert s.goal.nth == 2 and s.goal.side == 0 and s.goal.relation == "after", s.describe()


def test_a_hyphenated_place_name_typed_without_its_hyphen_is_the_place(floor_maps):
    m = floor_maps("mercy-hospital")
    for said in ("xray asap", "take me to x ray please"):
        s = read_route(said, m, "R-101")
        assert s.destination and s.goal.rooms == frozenset({"R-106"}), (said, s.describe())


def test_a_clause_opening_with_right_at_a_crossing_turns_there(floor_maps):
    m = floor_maps("north-wing")
    s = read_route("left out of 101, right at the junction, then the first door on the left",
                   m, "O-101")
    assert s.exit == 0 and [t.direction for t in s.turns] == ["right"], s.describe()
    s = read_route("it's right at the corner", m, "O-101")
    assert not s.turns, s.describe()                  # "right at" as "immediately"


def test_a_side_then_round_the_corner_is_one_turn_at_the_corner(floor_maps):
    s = read_route("go out to the right, then left round the corner and take the second door",
                   floor_maps("l-annex"), "O-301")
    assert [(t.direction, t.at_end) for t in s.turns] == [("left", True)], s.describe()


def test_after_a_corner_no_turn_is_said_at_the_walk_goes_round_it(floor_maps):
    m = floor_maps("l-annex")
    s = read_route("go out right and walk until the corner; after the corner it's the first "
                   "door on the left", m, "O-301")
    assert [(t.direction, t.at_end) for t in s.turns] == [(None, True)], s.describe()
    s = read_route("go out right, turn left at the corner; after the corner it's the first "
                   "door on the left", m, "O-301")
    assert [t.direction for t in s.turns] == ["left"], s.describe()


def test_a_side_out_of_the_start_said_last_is_the_exit(floor_maps):
    s = read_route("the second door on the right after the kitchen, please. Go left out of 101.",
                   floor_maps("north-wing"), "O-101")
    assert s.exit == 0 and not s.turns and s.goal.nth == 2, s.describe()


def test_a_lobby_is_an_open_area_on_a_map_whose_labs_are_rooms(floor_maps):
    s = read_route("walk down to the lobby and go straight through it, then the first door on "
                   "the left", floor_maps("mercy-hospital"), "O-833")
    assert not s.goal.rooms and s.turns and s.turns[0].hall, s.describe()


def test_the_last_said_after_an_ordinal_describes_the_counted_door(floor_maps):
    s = read_route("go left out of 101, it's the second door on the right after the kitchen, "
                   "the last one at the end", floor_maps("north-wing"), "O-101")
    assert s.goal.nth == 2 and s.goal.last and s.goal.relation == "after", s.describe()


def test_a_place_named_by_a_pronoun_is_that_word_in_capitals(floor_maps):
    m = floor_maps("wavelength-radio-house")
    s = read_route("go right, the first door on the right, it is the last one", m, "R-701")
    assert not s.goal.rooms, s.describe()
    s = read_route("take me to IT", m, "R-701")
    assert s.destination and s.goal.rooms == frozenset({"O-823"}), s.describe()


def test_walked_to_the_main_corridor_then_a_turn_is_no_exit_side(floor_maps):
    m = floor_maps("north-wing")
    for said in ("exit 101, walk to the main corridor, turn right, the second door",
                 "go out of your office towards the main corridor and turn right there"):
        s = read_route(said, m, "O-101")
        assert s.exit is None and [t.direction for t in s.turns] == ["right"], (said,
                                                                              s.describe())


def test_a_bay_is_an_open_area_crossed(floor_maps):
    s = read_route("out to the right, straight through the bay, then the second door on the right",
                   floor_maps("kingsmead-fire-station"), "O-514")
    assert s.turns and s.turns[0].hall and s.turns[0].direction == "straight", s.describe()


def test_shops_passed_are_doors_counted(floor_maps):
    s = read_route("go left, walk past 3 shops on your left and it's the next one",
                   floor_maps("north-wing"), "O-101")
    assert s.goal.nth == 4 and s.goal.side == 0, s.describe()


def test_the_door_under_a_landmark_is_at_it(floor_maps):
    s = read_route("go right, the door under the clock", floor_maps("north-wing"), "O-102")
    assert s.goal.relation == "at" and s.goal.anchor.landmark == "clock", s.describe()


def test_the_side_of_a_place_said_not_to_be_the_goal_is_not_the_goals(floor_maps):
    s = read_route("left out of 101, down to the end, and the kitchen is on the right, not the "
                   "bathroom on the left", floor_maps("north-wing"), "O-101")
    assert s.goal.side == 1 and s.goal.rooms == frozenset({"K-12"}), s.describe()


def test_a_place_counted_or_passed_in_apposition_or_overshot_is_not_the_goal(floor_maps):
    m = floor_maps("north-wing")
    for said in ("take me to the kitchen: go left, the third door on the right, counting 102",
                 "go left, pass one door on your right, office 102, and the kitchen is the next",
                 "go left and the kitchen is the second door on your right; if you get to the "
                 "toilet you've gone too far"):
        s = read_route(said, m, "O-101")
        assert s.goal.rooms == frozenset({"K-12"}), (said, s.describe())
