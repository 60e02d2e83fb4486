"""Dense maps: a layout graph with a door wherever the rebuild saw none.

A graph rebuilt from plans holds only the doors some plan used: 16.7% of corridor slots have
no door at all, and many slots a door on one side only. A user's map of their building has
every door, so a decoder that leans on the sparsity (masked decoding may stop only where a
door is) does worse there. :func:`densify` adds the missing doors to a layout graph, so that
evaluation can measure what the sparsity was worth:

- ``sides``: a door on every side of every slot that has none (the densest building);
- ``slots``: one door, on the left of the + heading, at every slot with no door at all;
- ``across``: the door across, at every slot with a door on one side only that is not a
  junction. Away from junctions corridors are symmetric, and this is the fill that keeps what
  the words count: the graph's door count equals the ordinal's in 88% of train's plain
  ordinals with it, 80% without, 53% with ``sides`` (scripts/counting_rule.py,
  results/counting-rule.json).

A slot is the pair of positions ``C-1 nt <places> N`` / ``... S`` (one name, two opposite
headings); a door on the left of one heading is on the right of the other, and is entered with
``iol`` / ``ior`` and left with ``ool`` / ``oor`` as :func:`navplan.maps.layout.position_graph`
writes real doors. The new rooms are named ``R-x1``, ``R-x2``, ... (kind "room", see
:data:`navplan.core.domain.NODE_KINDS`); with ``rename`` the positions also list them among
their places, as a map drawn with every door would.
"""
from __future__ import annotations

import dataclasses
from collections import defaultdict
from typing import Iterable, Sequence

from .dataset import example_graph
from ..core.domain import ENTER_LEFT, ENTER_RIGHT, HEADINGS, ROOM_KINDS, TURN_BEHAVIORS, node_kind
from ..maps.graph import Map, Triplet, natural_key
from ..maps.layout import slot_of

DENSE_MODES = ("sides", "slots", "across")
_OPPOSITE = {h: HEADINGS[(i + 2) % 4] for i, h in enumerate(HEADINGS)}
PHANTOM_PREFIX = "R-x"   # kind "room" (R-), a name no dataset map uses


def _slots(m: Map) -> dict[str, dict[str, str]]:
    """slot key (the position name without its heading) -> {heading: position name}."""
    slots: dict[str, dict[str, str]] = defaultdict(dict)
    for node in m.nodes:
        key = slot_of(node)
        if key is not None:
            slots[key][node.rsplit(" ", 1)[1]] = node
    return slots


def densify(m: Map, mode: str = "sides", rename: bool = False,
            names: Iterable[str] | None = None) -> Map:
    """``m`` with a phantom door on each empty slot side (``sides``) or at each slot without a
    door (``slots``); a graph with no corridor positions (coarse) comes back unchanged.
    ``names``: the phantoms' names, in order (default ``R-x1``, ``R-x2``, ...); when they run
    out the default names follow."""
    if mode not in DENSE_MODES:
        raise ValueError(f"unknown dense mode {mode!r} (one of {', '.join(DENSE_MODES)})")

    def has_door(left_of, right_of) -> bool:
        return (left_of is not None and ENTER_LEFT in m.outgoing(left_of)) or \
            (right_of is not None and ENTER_RIGHT in m.outgoing(right_of))

    doors: list[tuple[str, str | None, str | None]] = []  # (phantom, left of, right of)
    given = iter(names or ())
    slots = _slots(m)
    for key in sorted(slots):
        positions = slots[key]
        h = min(positions)
        here, there = positions[h], positions.get(_OPPOSITE[h])
        # a slot's two sides: left of ``here`` (= right of ``there``), and the other
        sides = [(here, there), (there, here)]
        empty = [s for s in sides if not has_door(*s)]
        if mode == "slots":
            empty = empty[:1] if len(empty) == 2 else []
        elif mode == "across" and (len(empty) != 1 or any(
                b in TURN_BEHAVIORS for p in positions.values() for b in m.outgoing(p))):
            empty = []
        for left_of, right_of in empty:
            name = next(given, None) or f"{PHANTOM_PREFIX}{len(doors) + 1}"
            doors.append((name, left_of, right_of))
    if not doors:
        return m
    phantom_names: dict[str, str] = {}
    if rename:
        extra: dict[str, list[str]] = defaultdict(list)
        for room, left_of, right_of in doors:
            for pos in (left_of, right_of):
                if pos is not None:
                    extra[pos].append(room)
        for pos, rooms in extra.items():
            parts = pos.split()
            phantom_names[pos] = " ".join(parts[:-1] + rooms + parts[-1:])

    def rn(node):
        return phantom_names.get(node, node)

    triplets = [Triplet(rn(t.src), t.behavior, rn(t.dst), t.attributes) for t in m.triplets]
    for room, left_of, right_of in doors:
        if left_of is not None:
            triplets += [Triplet(rn(left_of), "iol", room), Triplet(room, "ool", rn(left_of))]
        if right_of is not None:
            triplets += [Triplet(rn(right_of), "ior", room), Triplet(room, "oor", rn(right_of))]
    return Map(triplets, name=m.name)


def densify_examples(examples: Sequence, maps: dict, mode: str) -> list:
    """Copies of ``examples`` on densified graphs (Config.dense_train: distractor doors in the
    training graphs). The phantoms take the names of rooms of the other graphs that this one
    lacks, so the encoder cannot tell them from real doors by their names."""
    graphs = {id(g): g for g in (example_graph(ex, maps) for ex in examples)}
    rooms = sorted({n for g in graphs.values() for n in g.nodes if node_kind(n) in ROOM_KINDS},
                   key=natural_key)
    dense = {}
    for key, g in graphs.items():
        present = set(g.nodes)
        dense[key] = densify(g, mode, rename=True, names=(r for r in rooms if r not in present))
    return [dataclasses.replace(ex, graph=dense[id(example_graph(ex, maps))]) for ex in examples]
