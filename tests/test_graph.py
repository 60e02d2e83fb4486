"""The .graph line format, Map walks over ambiguous rebuilt graphs, and rebuild_maps."""
import random

import pytest

from navplan.core.domain import BEHAVIORS
from navplan.core.errors import NavplanError
from navplan.maps.graph import (Map, Triplet, format_graph_line, natural_key, parse_graph_line,
                                rebuild_maps)


def test_parse_simple_line_with_trailing_semicolon():
    m = parse_graph_line("O-3 ool C-2 ; C-2 cf C-3 ; C-3 ior R-0 ;", name="map1")
    assert [(t.src, t.behavior, t.dst) for t in m.triplets] == [
        ("O-3", "ool", "C-2"), ("C-2", "cf", "C-3"), ("C-3", "ior", "R-0")]
    assert all(t.attributes == () for t in m.triplets)
    assert m.name == "map1"
    assert m.nodes == ["O-3", "C-2", "C-3", "R-0"]


def test_attribute_lists_and_multi_token_nodes():
    m = parse_graph_line("O-3 ool C-2 ( window bike ) ; C-2 door cf C-3 wide ( plant )")
    t0, t1 = m.triplets
    assert (t0.src, t0.behavior, t0.dst, t0.attributes) == ("O-3", "ool", "C-2", ("window", "bike"))
    # a node is its whole string (compound nodes are corridor positions); only ( ... ) holds
    # attributes, a landmark and its side fused as Zang et al. read them
    assert (t1.src, t1.behavior, t1.dst) == ("C-2 door", "cf", "C-3 wide")
    assert t1.attributes == ("plant",)
    assert m.outgoing("C-2 door") == {"cf": ["C-3 wide"]} and m.outgoing("C-2") == {}
    assert parse_graph_line("O-1 ool C-1 ( 1shelf l 2plant r lamp )").triplets[0].attributes == (
        "1shelf-l", "2plant-r", "lamp")


def test_format_roundtrip():
    line = "O-3 ool C-2 ( window bike ) ; C-2 cf C-3"
    m = parse_graph_line(line)
    assert format_graph_line(m.triplets) == line
    assert parse_graph_line(m.to_line()).triplets == m.triplets


@pytest.mark.parametrize("line, token", [
    ("O-3 xyz C-2", "xyz"),                       # unknown behavior
    ("O-3 ool C-2 ; C-2 walk C-3", "walk"),        # unknown behavior in a later triplet
    ("O-3 ool", "O-3 ool"),                       # missing node after the behavior
    ("ool C-2", "ool C-2"),                       # missing node before it
    ("O-3 ool C-2 ( window bike", "O-3 ool C-2 ( window bike"),  # '(' not closed
    ("O-3 ool C-2 window )", ")"),                # ')' without '('
    ("O-3 ool C-2 ( ( a ) )", "("),               # nested
    ("O-3 ool cf C-2", "cf"),                     # two behaviors
    ("", "<empty>"),                              # empty line
    (" ; ; ", ";"),                               # only separators
])
def test_parse_errors_carry_location(line, token):
    with pytest.raises(NavplanError) as ei:
        parse_graph_line(line, file="x.graph", lineno=7)
    e = ei.value
    assert (e.file, e.line) == ("x.graph", 7)
    assert e.token is not None and token in e.token or e.token == token
    assert str(e).startswith("x.graph:7: ")


def test_map_rejects_unknown_behavior_triplet():
    with pytest.raises(NavplanError):
        Map([Triplet("O-3", "fly", "C-2")], name="m")


def _ambiguous_map():
    # As in rebuilt graphs: a corridor is one node, so "cf" from C-2 may stay or move on.
    return parse_graph_line("O-3 ool C-2 ; C-2 cf C-2 ; C-2 cf C-3 ; C-3 rt R-0 ; C-2 lt K-1")


def test_walk_tracks_frontier_sets():
    m = _ambiguous_map()
    w = m.walk("O-3", ["ool", "cf", "rt"])
    assert w.frontiers == [{"O-3"}, {"C-2"}, {"C-2", "C-3"}, {"R-0"}]
    assert w.executable and w.ambiguous
    assert w.end_nodes == {"R-0"}
    # both frontier nodes contribute allowed behaviors
    assert m.allowed_behaviors({"C-2", "C-3"}) == {"cf", "rt", "lt"}
    assert m.step({"C-2", "C-3"}, "cf") == {"C-2", "C-3"}
    assert m.ambiguous_steps() == [("C-2", "cf", ["C-2", "C-3"])]


def test_walk_unambiguous_and_empty():
    m = _ambiguous_map()
    w = m.walk("O-3", ["ool", "lt"])
    assert w.executable and not w.ambiguous and w.end_nodes == {"K-1"}
    w0 = m.walk("O-3", [])
    assert w0.executable and w0.end_nodes == {"O-3"}


def test_walk_not_executable():
    m = _ambiguous_map()
    w = m.walk("O-3", ["ool", "cf", "rt", "cf"])   # nothing leaves R-0
    assert not w.executable and w.failed_at == 3
    assert w.end_nodes == frozenset()
    assert len(w.frontiers) == 4                     # the frontiers reached before failing
    assert m.walk("O-3", ["iol"]).failed_at == 0
    assert m.walk("Z-9", ["cf"]).failed_at == 0      # unknown start node


def test_natural_key_orders_numbers():
    assert sorted(["C-10", "C-2", "C-1"], key=natural_key) == ["C-1", "C-2", "C-10"]


PLANS = [
    ("map2", "O-3 ool C-2 cf C-10 rt R-0".split()),
    ("map10", "R-0 oor C-1 cf C-2 iol O-1".split()),
    ("map2", "O-3 ool C-2 cf C-10 lt K-1".split()),
    ("map2", "O-3 ool C-2 cf C-10 rt R-0".split()),   # duplicate plan: same triplets
    ("map2", ["R-0"]),                                  # zero behaviors: no triplets
]


def test_rebuild_maps_union_and_order():
    maps = rebuild_maps(PLANS)
    assert list(maps) == ["map2", "map10"]
    m2 = maps["map2"]
    assert [(t.src, t.behavior, t.dst) for t in m2.triplets] == [
        ("C-2", "cf", "C-10"), ("C-10", "lt", "K-1"), ("C-10", "rt", "R-0"), ("O-3", "ool", "C-2")]
    assert m2.name == "map2"
    assert m2.walk("O-3", ["ool", "cf", "rt"]).end_nodes == {"R-0"}


def test_rebuild_maps_is_deterministic():
    ref = {k: m.to_line() for k, m in rebuild_maps(PLANS).items()}
    rng = random.Random(0)
    for _ in range(5):
        shuffled = PLANS[:]
        rng.shuffle(shuffled)
        got = rebuild_maps(shuffled)
        assert list(got) == list(ref)
        assert {k: m.to_line() for k, m in got.items()} == ref


def test_behaviors_are_the_twelve():
    assert len(BEHAVIORS) == 12 == len(set(BEHAVIORS))


def test_a_frontiers_steps_are_kept_and_the_same():
    """Map.step keeps a frozenset frontier's steps (a decode takes the same few again and
    again): the same set a second time, without walking the adjacency again."""
    from navplan.maps.graph import Map, Triplet
    m = Map([Triplet("O-0", "ool", "C-1"), Triplet("C-1", "cf", "C-2"),
             Triplet("C-1", "cf", "C-3")])
    here = frozenset({"C-1"})
    assert m.step(here, "cf") == {"C-2", "C-3"} and m.step(["C-1"], "cf") == {"C-2", "C-3"}
    m._out.clear()            # what is kept answers without the adjacency
    assert m.step(here, "cf") == {"C-2", "C-3"} and m.step(here, "lt") == frozenset()
