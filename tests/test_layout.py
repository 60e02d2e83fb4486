"""Corridor geometry from plans, position-aware graphs, the compound .graph format and the
leak-free protocol, on small hand-written floors."""
import torch

from navplan.data.dataset import Example
from navplan.maps.graph import node_name, node_parts, parse_graph_line
from navplan.maps.layout import plan_runs, position_graph, reconstruct, start_first
from navplan.maps.rebuild import rebuild_graphs

# One floor: corridor C-1 runs east over three slots. O-1 (north) and O-2 (south) face each
# other at its west end, O-3 is on the north side two slots on; at that slot corridor C-2 leaves
# to the north, with R-1 on its east side one slot up.
FLOOR = [
    "O-1 ool C-1 cf C-1 cf C-1 iol O-3",                 # east, O-3 on the left (north)
    "O-3 oor C-1 cf C-1 cf C-1 iol O-2",                 # west, O-2 on the left (south)
    "O-1 oio O-2",
    "O-1 ool C-1 cf C-1 cf C-1 lt C-2 cf C-2 ior R-1",   # east, left turn: north
]


def plans(lines):
    return [(i, line.split()) for i, line in enumerate(lines)]


def layout_of(lines, name="m"):
    return reconstruct(plans(lines), name)


def test_runs_of_a_plan():
    runs = plan_runs("O-1 ool C-1 cf C-1 cf C-1 lt C-2 cf C-2 ior R-1".split())
    assert [(r.corridor, r.entry.other, r.exit.other, r.k) for r in runs] == [
        ("C-1", "O-1", "C-2", 2), ("C-2", "C-1", "R-1", 1)]
    assert plan_runs("O-1 oio O-2".split()) == []


def test_reconstruct_a_floor():
    lay = layout_of(FLOOR)
    assert lay.conflicts == [] and lay.undecided == []
    assert lay.corridors["C-1"].length == 2 and lay.corridors["C-2"].length == 1
    doors = {d.room: d for d in lay.doors}
    # O-1 and O-2 face each other; O-3 is two slots from them, on O-1's side.
    assert doors["O-1"].slot == doors["O-2"].slot and doors["O-1"].side != doors["O-2"].side
    assert abs(doors["O-3"].slot - doors["O-1"].slot) == 2 and doors["O-3"].side == doors["O-1"].side
    (j,) = lay.junctions
    assert (j.a, j.a_slot, j.b) == ("C-1", doors["O-3"].slot, "C-2")
    # One compass: C-2 is at a right angle to C-1, and a left turn from C-1's eastward heading
    # (the heading O-1's ool gives) is the heading from C-2's junction slot towards R-1.
    east = lay.heading("C-1", 0 if doors["O-3"].slot > doors["O-1"].slot else 1)
    up = lay.heading("C-2", 0 if doors["R-1"].slot > j.b_slot else 1)
    assert (up - east) % 4 == 1


def test_position_graph_walks_every_plan_deterministically():
    g = position_graph(layout_of(FLOOR))
    for line in FLOOR:
        p = line.split()
        w = g.walk(p[0], p[1::2])
        assert w.executable and not w.ambiguous and w.end_nodes == {p[-1]}
    # cf is no self-loop: positions along C-1 are distinct nodes named by their places
    cf = [t for t in g.triplets if t.behavior == "cf"]
    assert all(t.src != t.dst for t in cf)
    assert any(n.startswith("C-1 nt O-1 O-2 ") for n in g.nodes)
    # a door is entered only from the side it is on: from the position beside O-1 facing the way
    # O-1's ool faces, O-2 (across) is on the right
    out = g.outgoing(next(t.dst for t in g.triplets if t.src == "O-1" and t.behavior == "ool"))
    assert out["iol"] == ["O-1"] and out["ior"] == ["O-2"]
    # and one cf too many walks off the corridor's end
    assert not g.walk("O-1", ["ool", "cf", "cf", "cf"]).executable


def test_conflicting_run_is_reported_with_its_plan():
    lay = layout_of(FLOOR + ["O-1 ool C-1 cf C-1 iol O-3"])   # one cf short
    assert len(lay.conflicts) == 1
    assert lay.conflicts[0].plans == [4] and "position" in lay.conflicts[0].what


def test_side_conflict_is_reported():
    # O-3 entered on the right while heading east: the plans disagree on its side
    lay = layout_of(FLOOR + ["O-1 ool C-1 cf C-1 cf C-1 ior O-3"])
    assert [c.plans for c in lay.conflicts] == [[4]]


def test_untied_pieces_are_reported():
    # Two groups of doors on C-1 that no plan connects: their relative place and reflection
    # are not decided by the plans, and the layout says so instead of guessing silently.
    lay = layout_of(["O-1 ool C-1 cf C-1 iol O-3", "O-5 ool C-1 cf C-1 iol O-6"])
    assert lay.conflicts == []
    assert any("reflection" in u for u in lay.undecided)
    assert any("place of" in u for u in lay.undecided)
    slots = {d.room: d.slot for d in lay.doors}
    assert len(set(slots.values())) == 4            # laid apart, never on top of each other


def test_oio_places_a_room_no_run_visits():
    lay = layout_of(FLOOR + ["O-3 oio K-1"])
    doors = {d.room: d for d in lay.doors}
    assert doors["K-1"].slot == doors["O-3"].slot and doors["K-1"].side != doors["O-3"].side
    g = position_graph(lay)
    assert g.walk("O-1", ["ool", "cf", "cf", "ior"]).end_nodes == {"K-1"}
    assert g.walk("O-3", ["oio"]).end_nodes == {"K-1"}


def test_compound_lines_in_the_original_format():
    line = ("O-4 ool C-1 nt O-4 K-0 H-2 N ; O-4 oor C-1 nt O-4 K-0 H-2 S ; "
            "C-1 nt O-4 K-0 H-2 N cf C-1 nt R-1 @1 N ( 1shelf l ) ; C-1 nt R-1 @1 N ior R-1 ;")
    m = parse_graph_line(line)
    assert m.triplets[0].dst == "C-1 nt O-4 K-0 H-2 N"
    assert m.triplets[1].dst == "C-1 nt O-4 K-0 H-2 S"
    assert m.triplets[2].attributes == ("1shelf-l",)
    assert node_parts("C-1 nt O-4 K-0 H-2 N") == ["C-1", "O-4", "K-0", "H-2", "N"]
    assert node_name("C-1 nt O-4 K-0 H-2 N") == "C-1"
    w = m.walk("O-4", ["ool", "cf", "ior"])
    assert w.executable and not w.ambiguous and w.end_nodes == {"R-1"}
    assert parse_graph_line(m.to_line()).triplets == m.triplets   # lossless round trip


def test_start_first_moves_start_triplets_to_the_front():
    g = position_graph(layout_of(FLOOR))
    r = start_first(g, "O-3")
    k = sum(1 for t in g.triplets if "O-3" in (t.src, t.dst))
    assert all("O-3" in (t.src, t.dst) for t in r.triplets[:k])
    assert sorted(map(repr, r.triplets)) == sorted(map(repr, g.triplets))


def _ex(split, i, plan, map_id="m"):
    p = plan.split()
    return Example(split, i, "go", ["go"], map_id, p[0], p[-1], p)


def test_leak_free_graphs_never_carry_the_examples_own_plan():
    lone = "O-1 ool C-1 cf C-1 cf C-1 lt C-2 cf C-2 ior R-1"     # the only plan that visits R-1
    examples = {"train": [_ex("train", i, p) for i, p in enumerate(FLOOR[:3])],
                "dev": [_ex("dev", 0, FLOOR[0])],
                "test": [_ex("test", 0, lone)]}
    for mode in ("layout", "coarse"):
        rebuild_graphs(examples, mode, "leak-free")
        test_ex, dev_ex = examples["test"][0], examples["dev"][0]
        assert "R-1" not in test_ex.graph.nodes                   # nobody else went there
        assert not test_ex.graph.walk(test_ex.start, test_ex.behaviors).executable
        # the dev plan repeats a training plan: its leave-one-out graph is the map's full one
        ends = dev_ex.graph.walk(dev_ex.start, dev_ex.behaviors).end_nodes
        assert ends == {"O-3"} if mode == "layout" else "O-3" in ends   # coarse: O-2 or O-3
        # training graphs come from train and dev plans only
        assert "R-1" not in examples["train"][0].graph.nodes
        maps, info = rebuild_graphs(examples, mode, "all-plans")
        assert "R-1" in test_ex.graph.nodes and test_ex.graph is maps["m"]


def test_encoder_reads_a_compound_node_as_the_sum_of_its_parts():
    from navplan.model.encoders import GraphEncoder
    torch.manual_seed(0)
    enc = GraphEncoder(10, 5, 1, 4, 0.0).eval()
    trip = torch.tensor([[[3, 1, 4]]])
    parts = torch.tensor([[[[5, 6], [7, 0]]]])                   # src +5+6, dst +7
    out, _ = enc(trip, torch.tensor([1]), torch.zeros(1, 1, 0, dtype=torch.long), parts)
    e = enc.node.weight
    x = torch.cat([e[3] + e[5] + e[6], enc.behavior.weight[1], e[4] + e[7]])[None, None]
    ref, _ = enc.gru(x, torch.tensor([1]))
    assert torch.allclose(out, ref, atol=1e-6)


def test_batches_of_graphs_with_different_part_counts_share_encodings():
    """A map's part tensor is cached with its own width, so a later batch whose widest node
    has fewer parts than an earlier batch's reuses it (it once failed there)."""
    from navplan.core.cache import IdentityCache
    from navplan.data.batch import BatchItem, Vocabs, make_batch
    wide = position_graph(layout_of(FLOOR))              # junction slots: 3 parts after the name
    narrow = parse_graph_line("O-1 ool C-1 nt O-1 N ; C-1 nt O-1 N iol O-1")
    vocabs = Vocabs.build([["go"]], [wide, narrow])
    cache = IdentityCache()
    both = make_batch([BatchItem(["go"], wide, "O-1"), BatchItem(["go"], narrow, "O-1")], vocabs,
                      cache)
    alone = make_batch([BatchItem(["go"], narrow, "O-1")], vocabs, cache)
    assert both.node_parts.shape[-1] > alone.node_parts.shape[-1] == 2
    assert torch.equal(alone.node_parts[0, :2, :, :2], both.node_parts[1, :2, :, :2])
    again = make_batch([BatchItem(["go"], narrow, "O-1"), BatchItem(["go"], wide, "O-1")], vocabs,
                       cache)
    assert torch.equal(again.node_parts[1], both.node_parts[0])


def test_a_corridor_position_is_made_and_read_in_one_place():
    from navplan.maps.layout import position_names, slot_of
    from navplan.maps.position import CorridorPosition, is_position
    pos = CorridorPosition.parse("C-1 nt O-4 K-0 N")
    assert pos == CorridorPosition("C-1", ("O-4", "K-0"), 0)
    assert (pos.name, pos.slot, str(pos)) == ("C-1 nt O-4 K-0 N", "C-1 nt O-4 K-0",
                                              "C-1 nt O-4 K-0 N")
    assert slot_of(pos.name) == pos.slot and slot_of("O-4") is None
    assert [CorridorPosition.parse(n) for n in ("O-4", "C-1", "C-1 nt O-4", "C-1 O-4 N")] == \
        [None] * 4
    assert is_position("C-2 nt @3 E") and not is_position("O-1")
    # every name a layout gives its positions reads back as the position it names
    names = position_names(layout_of(FLOOR))
    assert len(names) > 4
    for (c, _, h), name in names.items():
        back = CorridorPosition.parse(name)
        assert (back.corridor, back.heading, back.name) == (c, h, name)
