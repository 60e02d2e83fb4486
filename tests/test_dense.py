"""Dense maps: phantom doors where a rebuilt layout graph has none."""
from __future__ import annotations

import pytest

from navplan.core.domain import node_kind
from navplan.data.dense import densify
from navplan.maps.graph import Map, Triplet
from navplan.maps.layout import Corridor, Door, Layout, position_graph


def corridor_map() -> Map:
    """C-1 runs east, slots 0..2: O-1 on the left at slot 0, nothing at slot 1, K-1 on the right
    and R-1 on the left at slot 2."""
    layout = Layout("m", {"C-1": Corridor("C-1", 2, 3)},
                    [Door("O-1", "C-1", 0, 0), Door("K-1", "C-1", 2, 1), Door("R-1", "C-1", 2, 0)],
                    [], ["O-1", "K-1", "R-1"])
    return position_graph(layout)


def doors(m: Map) -> set:
    return {(t.src, t.behavior) for t in m.triplets if t.behavior in ("iol", "ior")}


def test_sides_fill_every_empty_side_and_keep_the_real_doors():
    m = corridor_map()
    dense = densify(m, "sides")
    assert set(m.triplets) <= set(dense.triplets)
    new = [t for t in dense.triplets if t not in set(m.triplets)]
    rooms = {t.dst for t in new if t.behavior in ("iol", "ior")}
    # slot 0's right side, both sides of slot 1; slot 2 is full
    assert len(rooms) == 3 and all(node_kind(r) == "room" for r in rooms)
    for r in rooms:   # each phantom is entered from both headings (left of one, right of other)
        into = sorted(t.behavior for t in new if t.dst == r)
        out = sorted(t.behavior for t in new if t.src == r)
        assert into == ["iol", "ior"] and out == ["ool", "oor"]
    # every position now has a door on each side
    positions = [n for n in dense.nodes if " nt " in n]
    assert all({"iol", "ior"} <= set(dense.outgoing(p)) for p in positions)


def test_slots_add_one_door_only_where_a_slot_has_none():
    m = corridor_map()
    dense = densify(m, "slots")
    new = {t.dst for t in dense.triplets if t not in set(m.triplets) and t.behavior == "iol"}
    assert len(new) == 1
    (room,) = new
    assert all(" @1 " in t.src or "@1" in t.src for t in dense.triplets if t.dst == room)


def test_rename_lists_the_phantoms_among_the_places_and_coarse_maps_are_unchanged():
    m = corridor_map()
    dense = densify(m, "sides", rename=True)
    assert any(n.startswith("C-1 nt O-1 R-x") for n in dense.nodes)
    assert len(dense.triplets) == len(densify(m, "sides").triplets)
    coarse = Map([Triplet("O-1", "ool", "C-1"), Triplet("C-1", "cf", "C-1")])
    assert densify(coarse) is coarse
    with pytest.raises(ValueError):
        densify(m, "everywhere")


def test_dense_training_graphs_name_phantoms_after_rooms_of_other_maps():
    from navplan.data.dataset import Example
    from navplan.data.dense import densify_examples
    m = corridor_map()
    other = Map([Triplet("O-7", "oio", "O-8"), Triplet("O-1", "oio", "O-7")], name="other")
    exs = [Example("train", 0, "go", ["go"], "m", "O-1", "K-1", ["O-1"], m),
           Example("train", 1, "go", ["go"], "other", "O-7", "O-8", ["O-7"], other)]
    dense = densify_examples(exs, {}, "sides")
    assert exs[0].graph is m                                  # the originals are untouched
    new_rooms = set(dense[0].graph.nodes) - set(m.nodes)
    assert {"O-7", "O-8"} <= new_rooms                        # names taken from the other map
    assert dense[1].graph is other                            # no corridor: nothing to add
