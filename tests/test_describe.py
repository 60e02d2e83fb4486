"""The plan in words (navplan.translate.describe): what a person reads to check a plan."""
from __future__ import annotations

import pytest

from conftest import EXAMPLES
from navplan.translate.describe import describe_plan, plan_in_words


@pytest.fixture(scope="module")
def floor():
    from navplan.maps.mapfile import load_map
    return load_map(EXAMPLES / "floor.json")


def test_the_example_five_reads_as_its_instruction(floor):
    # "Leave office 12, turn left and go straight through the hall. Office 9 is the first door
    # on your right." and its gold plan
    assert plan_in_words(floor, "O-12", "ool cf cf cf chs cf cf ior".split()) == (
        "Leave office 12 and turn left; pass three doors; cross the hall and go straight on; "
        "pass one door; office 9 is the first door on the right.")


def test_doors_are_counted_on_their_side_since_the_last_turn(floor):
    # from O-12 north: O-11 (right), then O-10 (right) and K-1 (left)
    assert describe_plan(floor, "O-12", "ool cf cf ior".split())[-1] == \
        "office 10 is the second door on the right"
    assert describe_plan(floor, "O-12", "ool cf cf iol".split())[-1] == \
        "kitchen 1 is the first door on the left"
    assert describe_plan(floor, "O-12", "ool cf cf iol".split())[1] == "pass one door"


def test_a_plan_that_cannot_go_on_says_where(floor):
    words = describe_plan(floor, "O-12", "ool ool".split())
    assert words == ["leave office 12 and turn left",
                     "then 'ool' cannot be done from here: the map has no such way"]
    assert plan_in_words(floor, "O-12", []) == ""


def test_a_graph_map_without_geometry_says_less():
    from navplan.maps.mapfile import map_from_obj
    m = map_from_obj({"nodes": ["O-0", "O-1", "C-0"], "edges": [
        {"from": "O-0", "behavior": "oor", "to": "C-0"},
        {"from": "C-0", "behavior": "cf", "to": "C-0"},
        {"from": "C-0", "behavior": "ior", "to": "O-1"}]})
    assert plan_in_words(m, "O-0", "oor cf ior".split()) == \
        "Leave office 0 and turn right; follow the corridor; enter office 1 on the right."


def test_every_answer_carries_the_words(floor, tmp_path):
    from conftest import tiny_checkpoint
    from navplan.api import Navigator, plan_json
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))
    r = nav.translate("go out of the office and turn left", floor, "O-3")
    assert r.in_words == plan_in_words(floor, "O-3", r.behaviors) != ""
    assert plan_json("floor", r)["in_words"] == r.in_words


@pytest.mark.parametrize("start, plan, words", [
    # a run that stops where corridors meet, no door passed: not "go on to the next door"
    ("O-3", "ool cf", "go on to the intersection"),
    ("B-1", "oor cf", "go on to the hall"),
    # an intersection crossed on the way is said
    ("O-3", "ool cf cf", "cross one intersection"),
    ("O-2", "ool cf cf cf cf", "pass three doors and cross one intersection"),
    # where the run stops at a door, as before
    ("O-12", "ool cf", "go on to the next door"),
])
def test_a_run_says_the_intersections_it_crosses_and_where_it_stops(floor, start, plan, words):
    assert floor.walk(start, plan.split()).executable
    assert describe_plan(floor, start, plan.split())[-1] == words


def _kitchen_map(extra_rooms=None, places=None):
    """A corridor east: O-1 left at slot 0, Q-7 (a kitchen whose id prefix says no kind) right
    at slot 2, and ``extra_rooms`` left at the slots after."""
    from navplan.maps.mapfile import map_from_obj
    rooms = {"O-1": "office", "Q-7": "kitchen", **(extra_rooms or {})}
    slots = [{"left": "O-1"}, {}, {"right": "Q-7"}] + [{"left": r} for r in extra_rooms or {}]
    doc = {"name": "q7", "rooms": rooms, "corridors": {"C-1": {"direction": "E",
                                                                "slots": slots}}}
    if places:
        doc["places"] = places
    return map_from_obj(doc)


def test_a_room_whose_id_says_no_kind_is_named_as_the_user_named_it():
    # "Q-7: kitchen": Q is no kind's prefix; the words said "unknown 7"
    m = _kitchen_map()
    assert plan_in_words(m, "O-1", "ool cf cf ior".split()) == (
        "Leave office 1 and turn left; go on to the next door; the kitchen is the first door "
        "on the right.")
    # a place the map names it by comes first
    m = _kitchen_map(places={"canteen": "Q-7"})
    assert describe_plan(m, "O-1", "ool cf cf ior".split())[-1] == \
        "canteen is the first door on the right"
    # two kitchens: "the kitchen" would not say which, so the id
    m = _kitchen_map({"Q-8": "kitchen"})
    assert describe_plan(m, "O-1", "ool cf cf ior".split())[-1] == \
        "Q-7 is the first door on the right"
    assert "unknown" not in plan_in_words(m, "O-1", "ool cf cf cf iol".split())


def test_a_graph_documents_kinds_name_its_rooms_too():
    from navplan.maps.mapfile import map_from_obj
    from navplan.maps.route import route_to
    m = map_from_obj({"nodes": ["O-0", {"id": "Q-7", "kind": "kitchen"}, "C-0"], "edges": [
        {"from": "O-0", "behavior": "oor", "to": "C-0"},
        {"from": "C-0", "behavior": "cf", "to": "C-0"},
        {"from": "C-0", "behavior": "ior", "to": "Q-7"}]})
    assert plan_in_words(m, "O-0", "oor cf ior".split()) == \
        "Leave office 0 and turn right; follow the corridor; enter the kitchen on the right."
    # and a route to "the kitchen" finds it (its kind was the file's, not its prefix's)
    assert route_to(m, "O-0", "the kitchen")[:2] == (["oor", "ior"], "the nearest kitchen")
