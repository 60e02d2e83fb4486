"""Counterfactual complete maps: a training example's words and plan kept, its map
made complete around them.

A graph rebuilt from plans holds only the doors and corridors some plan used; a user's floor
has every door, side corridors, halls and dead ends. For a training example (instruction, gold
plan, layout graph) :func:`counterfactual` draws a map that has more of them while the gold plan
stays the one the words mean:

- ``across``: the door straight across, at slots that are not junctions and have one door;
- ``past_goal``: doors on both sides past the goal in the last corridor, and more slots with
  doors beyond that corridor's far end;
- ``extend``: more slots with doors at corridor ends the walk does not reach;
- ``side``: side corridors (with doors) leaving a slot partway along a corridor;
- ``hall``: a hall with corridors leaving it, at a corridor end the walk does not reach;
- ``dead_end``: a short corridor without doors leaving a slot.

What the words count is never changed (:mod:`navplan.data.counting`): no door on the goal's
side of the last corridor between its entry and the goal (where the writers count; after
leaving a room the door across is not counted, so it may be added), no door on a walked slot
when the words count doors elsewhere ("pass two doors"), nothing past the goal or beyond a
corridor's end when the words say "end" or "last", no side corridor on a walked slot when the
words count turns ("the second left", "the intersection"), and none before a turn on the turn's
side ("turn right" means the first right). Where the goal is counted, doors are added only as
the words say (``counted``): when the goal's ordinal counts k more doors than the rebuilt map
has, the k free counted sides across from a door (or of any slot) when there are exactly k;
without an ordinal, the doors across, the fill measured to agree with the writers' counts.

Every map is checked before it is used: the gold plan walks it to the same goal, no step is
ambiguous, and the goal's count is unchanged (or, where ``counted`` added doors, equals the
words').
"""
from __future__ import annotations

import dataclasses
import random
from collections import Counter
from dataclasses import dataclass, field
from typing import Sequence

from .counting import (LayoutWalk, goal_count, goal_ordinal, mentions_end, ordinals, relative,
                       walk_layout)
from .dataset import Example, example_graph
from .floorplan import Floor, Names
from ..core.domain import ENTER_RIGHT, TURN_LEFT
from ..core.errors import NavplanError
from ..maps.graph import Map, node_parts
from ..maps.layoutdoc import layout_doc_from_map

TRANSFORMS = ("across", "past_goal", "extend", "side", "hall", "dead_end")
_CARDINALS = {"one", "two", "three", "four", "five", "six", "2", "3", "4", "5", "6"}
_DOORISH = {"door", "doors", "doorway", "doorways", "rooms", "offices", "entrances"}
_TURN_NOUNS = {"left", "right", "turn", "corridor", "hallway", "hall", "intersection",
               "corner", "opening"}
_JUNCTION_WORDS = {"intersection", "intersections", "junction", "crossing", "fork", "t"}


@dataclass
class Words:
    """What an instruction's words tie down about the map (see the module's rules)."""
    goal_n: int | None          # the goal's ordinal from the corridor's entry ("next": 1)
    counts_elsewhere: bool      # door counts that are not the goal's ("pass two doors")
    counts_turns: bool          # "the second left", "the next corridor", "the intersection"
    ends: bool                  # "end", "last", "corner", ...
    numbers: set[str]           # numbers it says (a new room must not take one)

    @classmethod
    def of(cls, tokens: Sequence[str], behaviors: Sequence[str]) -> "Words":
        toks = [t.lower() for t in tokens]
        goal = goal_ordinal(toks, behaviors, next_is_first=True)
        every = ordinals(toks, next_is_first=True)
        elsewhere = len(every) > (1 if goal else 0) or (goal is not None and relative(toks, goal))
        elsewhere |= any(t in _CARDINALS and toks[i + 1] in _DOORISH
                         for i, t in enumerate(toks[:-1]))
        turns = bool(set(toks) & _JUNCTION_WORDS) or any(
            t in ("first", "second", "third", "next", "1st", "2nd", "3rd") and
            toks[i + 1] in _TURN_NOUNS for i, t in enumerate(toks[:-1]))
        n = goal.n if goal is not None and not relative(toks, goal) else None
        return cls(n, elsewhere, turns, mentions_end(toks), {t for t in toks if t.isdigit()})


@dataclass
class Result:
    """A counterfactual map, the edits made (transform -> how many), and whether it passed."""
    graph: Map
    edits: Counter = field(default_factory=Counter)


def known_ids(graphs) -> set[str]:
    """The room and corridor ids of ``graphs`` (those a model trained on them knows)."""
    return {p for g in graphs for n in g.nodes for p in node_parts(n)
            if "-" in p and p.split("-", 1)[1].isdigit()}


def counterfactual(ex: Example, graph: Map, rng: random.Random, known=(),
                   transforms: Sequence[str] = TRANSFORMS, fill_counted: bool = True,
                   doc=None, guard: bool = True) -> Result | None:
    """A complete map around ``ex``'s plan, or None where its graph is not a layout graph or
    its plan cannot be walked on it (then nothing is changed). ``known``: ids new rooms may
    take (:func:`known_ids`); ``doc``: the graph's LayoutDoc, where the caller has it.
    ``guard=False`` drops the rules that keep the words' count (and the check that it is
    kept): what scripts/complete_floors.py measures each transform's safety with."""
    try:
        doc = doc or layout_doc_from_map(graph)
    except NavplanError:
        return None
    walk = walk_layout(doc.layout, ex.start, ex.behaviors, graph)
    if walk is None or walk.end != ex.goal:
        return None
    words = Words.of(ex.tokens, ex.behaviors)
    if not guard:
        words = Words(words.goal_n, False, False, False, words.numbers)
    before = goal_count(walk)
    floor = Floor.from_doc(doc)
    names = floor.names(rng, known=known, avoid_numbers=words.numbers)
    plan = _Plan(floor, walk, words, rng, names, guard)
    edits: Counter[str] = Counter()
    if fill_counted:
        edits["counted"] = plan.counted_doors(before[0] if before else None,
                                              fill_across="across" in transforms)
    for t in transforms:
        edits[t] = getattr(plan, t)()
    edits = Counter({k: v for k, v in edits.items() if v})
    m = floor.to_map()
    after = walk_layout(floor.layout, ex.start, ex.behaviors, m)
    if after is None or after.end != ex.goal or m.ambiguous_steps():
        return None
    count = goal_count(after)
    if guard and not edits["counted"] and count != before:
        return None
    if guard and edits["counted"] and words.goal_n is not None and (
            count is None or count[0] != words.goal_n):
        return None
    return Result(Map(m.triplets, name=graph.name), edits)


class _Plan:
    """The edits of one counterfactual map, each keeping to the module's rules."""

    def __init__(self, floor: Floor, walk: LayoutWalk, words: Words, rng: random.Random,
                 names: Names, guard: bool = True):
        self.floor, self.walk, self.words, self.rng, self.names = floor, walk, words, rng, names
        self.stretches = walk.stretches()
        self.walked: set[tuple[str, int]] = {(st.corridor, s) for st in self.stretches
                                             for s in st.slots}
        self.no_door: set[tuple[str, int, int]] = set()      # (corridor, slot, side)
        self.no_branch: set[tuple[str, int, int]] = set()
        self.counted: set[tuple[str, int, int]] = set()      # where the goal's count counts
        if guard and self.stretches and walk.behaviors[-1] in ("iol", "ior"):
            last = self.stretches[-1]
            side = walk.travel_side(last, 1 if walk.behaviors[-1] == ENTER_RIGHT else 0)
            counted = last.slots[:-1] if not last.after_room else last.slots[1:-1]
            self.counted = {(last.corridor, s, side) for s in counted}
            self.no_door |= self.counted
        if words.counts_elsewhere:
            self.no_door |= {(c, s, side) for c, s in self.walked for side in (0, 1)}
        for st in self.stretches if guard else ():
            if words.counts_turns:
                self.no_branch |= {(st.corridor, s, side) for s in st.slots for side in (0, 1)}
            elif st.exit in ("lt", "rt"):
                side = walk.travel_side(st, 0 if st.exit == TURN_LEFT else 1)
                self.no_branch |= {(st.corridor, s, side) for s in st.slots}

    # ---------------------------------------------------------------------------- helpers

    def _door(self, c: str, s: int, side: int, force: bool = False) -> int:
        f = self.floor
        if (not force and (c, s, side) in self.no_door) or f.is_junction(c, s) or \
                not f.free_side(c, s, side):
            return 0
        room, kind = self.names.room()
        f.add_door(c, s, side, room, kind)
        return 1

    def _doors_along(self, c: str, slots, p: float = 0.85) -> int:
        return sum(self._door(c, s, side) for s in slots for side in (0, 1)
                   if self.rng.random() < p)

    def _free_ends(self, walked_ok: bool = False) -> list[tuple[str, bool]]:
        """(corridor, at its high end?) for corridor ends without a junction the walk does
        not reach."""
        out = []
        for c, cor in sorted(self.floor.layout.corridors.items()):
            ends = self.floor.junction_ends(c)
            for at_end, s in ((False, 0), (True, cor.length)):
                if s not in ends and (walked_ok or (c, s) not in self.walked):
                    out.append((c, at_end))
        return out

    def _branch_slots(self) -> list[tuple[str, int, int]]:
        f = self.floor
        out = []
        for c, cor in sorted(f.layout.corridors.items()):
            for s in range(1, cor.length):       # partway along: ends take halls, extensions
                if f.is_junction(c, s):
                    continue
                for side in (0, 1):
                    if (c, s, side) not in self.no_branch and f.free_side(c, s, side):
                        out.append((c, s, side))
        return out

    def _grow(self, c: str, at_end: bool, n: int) -> list[int]:
        cor = self.floor.layout.corridors[c]
        outward = cor.direction if at_end else (cor.direction + 2) % 4
        if not self.floor._clear(c, cor.length if at_end else 0, outward, n):
            return []
        new = self.floor.extend(c, at_end, n)
        if not at_end:      # the walk's slots moved up with the corridor's numbers
            self._shift(c, n)
        return new

    def _shift(self, c: str, n: int) -> None:
        def moved(keys):
            return {(k[0], k[1] + n) + tuple(k[2:]) if k[0] == c else k for k in keys}
        self.walked = moved(self.walked)
        self.no_door = moved(self.no_door)
        self.no_branch = moved(self.no_branch)
        for st in self.stretches:
            if st.corridor == c:
                st.slots = [s + n for s in st.slots]

    # ------------------------------------------------------------------------- transforms

    def counted_doors(self, have: int | None, fill_across: bool = True) -> int:
        """Doors where the goal's count counts, only where the words say they are there: with
        an ordinal that counts ``k`` more doors than the map has (``have``), the ``k`` free
        counted sides whose slot has a door across (where there are exactly ``k``), else the
        counted sides of every slot (where there are exactly ``k``: ``repair``); without an
        ordinal and without door counts elsewhere, the doors across (``fill_across``: the fill
        measured to agree with the writers' counts more often, 79% -> 87% on train)."""
        if self.words.counts_elsewhere or have is None:
            return 0
        f = self.floor
        free = [k for k in sorted(self.counted) if not f.is_junction(k[0], k[1])
                and f.free_side(*k)]
        across = [k for k in free if f.layout.doors_at(k[0], k[1])]
        if self.words.goal_n is None:
            pick = across if fill_across else []
        else:
            missing = self.words.goal_n - have
            pick = across if len(across) == missing else free if len(free) == missing else []
        return sum(self._door(*k, force=True) for k in pick)

    def across(self) -> int:
        f, added = self.floor, 0
        for c, cor in sorted(f.layout.corridors.items()):
            for s in range(cor.length + 1):
                doors = f.layout.doors_at(c, s)
                if len(doors) == 1:
                    added += self._door(c, s, 1 - doors[0].side)
        return added

    def past_goal(self) -> int:
        if not self.stretches or self.words.ends or self.walk.behaviors[-1] not in ("iol", "ior"):
            return 0
        last = self.stretches[-1]
        c, goal = last.corridor, last.slots[-1]
        up = self.walk.layout.corridors[c].direction == last.heading
        cor = self.floor.layout.corridors[c]
        beyond = range(goal + 1, cor.length + 1) if up else range(goal - 1, -1, -1)
        added = self._doors_along(c, beyond, p=0.9)
        far = cor.length if up else 0
        if far not in self.floor.junction_ends(c) and self.rng.random() < 0.7:
            new = self._grow(c, up, self.rng.randint(1, 3))
            added += self._doors_along(c, new)
        return added

    def extend(self) -> int:
        added = 0
        for c, at_end in self._free_ends():
            if self.rng.random() < 0.4:
                new = self._grow(c, at_end, self.rng.randint(1, 3))
                added += bool(new)
                self._doors_along(c, new, p=0.8)
        return added

    def _attach_side(self, length: int, doors: bool) -> int:
        slots = self._branch_slots()
        self.rng.shuffle(slots)
        f = self.floor
        for c, s, side in slots[:6]:
            name = self.names.fresh("C")
            if f.attach(c, s, f.side_direction(c, side), length, name):
                if doors:
                    self._doors_along(name, range(1, length + 1), p=0.7)
                return 1
        return 0

    def side(self) -> int:
        return sum(self._attach_side(self.rng.randint(1, 4), True)
                   for _ in range(self.rng.choice((0, 1, 1, 2))))

    def dead_end(self) -> int:
        return self._attach_side(self.rng.randint(1, 2), False) if self.rng.random() < 0.3 else 0

    def hall(self) -> int:
        ends = self._free_ends()
        if not ends or self.rng.random() >= 0.3:
            return 0
        c, at_end = self.rng.choice(ends)
        cor = self.floor.layout.corridors[c]
        outward = cor.direction if at_end else (cor.direction + 2) % 4
        turns = self.rng.sample((0, 1, 3), self.rng.randint(1, 3))
        exits = [((outward + t) % 4, self.rng.randint(1, 3), self.names.fresh("C")) for t in turns]
        placed = self.floor.attach_hall(c, cor.length if at_end else 0, exits)
        for name in placed:
            self._doors_along(name, range(1, self.floor.length(name) + 1), p=0.7)
        return int(bool(placed))


# ------------------------------------------------------------------------------ training

def counterfactual_examples(examples: Sequence[Example], maps: dict, seed: int, n: int,
                            known=None, transforms: Sequence[str] = TRANSFORMS) -> list[Example]:
    """``n`` counterfactual copies of examples drawn from ``examples`` (seeded; where a draw
    cannot be made complete the next one is tried), split name ``counterfactual``: what
    training mixes in (Config.complete_floors)."""
    rng = random.Random(seed)
    if not examples or n <= 0:
        return []
    if known is None:
        known = known_ids({id(g): g for g in (example_graph(e, maps) for e in examples)}.values())
    docs: dict[int, object] = {}
    out: list[Example] = []
    order = list(range(len(examples)))
    rng.shuffle(order)
    tries = 0
    while len(out) < n and tries < 3 * n + len(order):
        ex = examples[order[tries % len(order)]]
        tries += 1
        g = example_graph(ex, maps)
        if id(g) not in docs:
            try:
                docs[id(g)] = layout_doc_from_map(g)
            except NavplanError:
                docs[id(g)] = None
        if docs[id(g)] is None:
            continue
        r = counterfactual(ex, g, random.Random(rng.random()), known, transforms, doc=docs[id(g)])
        if r is not None:
            out.append(dataclasses.replace(ex, split="counterfactual", graph=r.graph))
    return out
