"""How the writers count doors, as code: a plan walked on a layout slot by slot, the doors a
"the Nth door on the right" counts, and the ordinals read from an instruction.

Both ways of making complete floors for training rest on this: the counterfactual
maps (:mod:`navplan.data.complete`) must not add a door the words count, and the generated
instructions (:mod:`navplan.data.generate`) must count as the writers do. The writers' rule,
measured on train (``scripts/complete_floors.py`` prints the figures; see
/work/shared/NAMES-AND-FLOORS.md): "the Nth door on the X" counts the doors on side X of the
walk's last corridor run, up to and including the goal's; after leaving a room the door straight
across is not counted, after a turn or a hall crossing the first slot's door is.
"""
from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass
from typing import Sequence

from .dataset import example_graph
from .tokenize import ORDINAL_SUFFIXES
from ..core.domain import ACROSS, DOOR_EXITS, DOOR_SIDES, FOLLOW, ROOM_KINDS
from ..maps.layout import Layout, position_graph, position_names
from ..maps.layoutdoc import layout_doc_from_map

SIDE_WORDS = ("left", "right")      # index = a side of the walk's heading, as in DOOR_SIDES
ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
                 "ninth", "tenth")
_ORDINAL_VALUE = {w: i + 1 for i, w in enumerate(ORDINAL_WORDS)}   # and "3rd": see ordinals()
# what a counted thing is called ("the second door", "the third room", "the first office")
_COUNTED = {"door", "doors", "rooms", "offices", "doorway", "opening", "entrance", "one",
            "entry", *ROOM_KINDS}


@dataclass(frozen=True)
class Position:
    corridor: str
    slot: int
    heading: int          # 0..3, quarter turns counter-clockwise from north (domain.HEADINGS)


@dataclass
class Stretch:
    """One stay of a walk in one corridor: entered by ``entry`` (a behavior), along ``slots``
    (in walking order), left by ``exit`` (None where the plan ends in the corridor)."""
    corridor: str
    entry: str
    exit: str | None
    slots: list[int]
    heading: int
    start: int            # index into the walk's states of the stretch's first position

    @property
    def after_room(self) -> bool:
        return self.entry in DOOR_EXITS or self.entry == ACROSS


@dataclass
class LayoutWalk:
    """A plan walked on a layout: ``states[i]`` is where the robot is after ``i`` behaviors (a
    room's name or a :class:`Position`)."""
    layout: Layout
    behaviors: list[str]
    states: list

    @property
    def end(self):
        return self.states[-1]

    def stretches(self) -> list[Stretch]:
        out: list[Stretch] = []
        for i, s in enumerate(self.states):
            if not isinstance(s, Position):
                continue
            b_in = self.behaviors[i - 1]
            if out and b_in == FOLLOW and out[-1].corridor == s.corridor and \
                    out[-1].start + len(out[-1].slots) == i:
                out[-1].slots.append(s.slot)
            else:
                out.append(Stretch(s.corridor, b_in, None, [s.slot], s.heading, i))
        for st in out:
            j = st.start + len(st.slots) - 1
            st.exit = self.behaviors[j] if j < len(self.behaviors) else None
        return out

    def travel_side(self, st: Stretch, side: int) -> int:
        """The corridor side (0: left of its + direction) on ``side`` (0 left, 1 right) of the
        walk's heading along ``st``."""
        plus = self.layout.corridors[st.corridor].direction == st.heading
        return side if plus else 1 - side


def walk_layout(layout: Layout, start: str, behaviors: Sequence[str], graph=None
                ) -> LayoutWalk | None:
    """The plan walked on ``layout`` (its position graph, or ``graph`` where the caller has
    it); None where it cannot be walked or a step may reach two places."""
    names = position_names(layout)
    where = {name: Position(c, s, h) for (c, s, h), name in names.items()}
    g = graph if graph is not None else position_graph(layout)
    walk = g.walk(start, list(behaviors))
    if not walk.executable or walk.ambiguous:
        return None
    states = [where.get(n, n) for f in walk.frontiers for n in f]
    return LayoutWalk(layout, list(behaviors), states)


def doors_on(layout: Layout, corridor: str, slot: int, corridor_side: int) -> list[str]:
    return [d.room for d in layout.doors_at(corridor, slot) if d.side == corridor_side]


def goal_count(walk: LayoutWalk, entry_counts: bool | None = None) -> tuple[int, int] | None:
    """(N, side) of the goal as "the Nth door on the side" of the walk's last stretch, counted
    by the writers' rule (``entry_counts`` None: the first slot counts after a turn or hall,
    not after leaving a room; True / False force it); None unless the plan ends entering a
    room from a corridor."""
    if not walk.behaviors or walk.behaviors[-1] not in ("iol", "ior"):
        return None
    stretches = walk.stretches()
    if not stretches:
        return None
    st = stretches[-1]
    side = DOOR_SIDES[walk.behaviors[-1]]
    cs = walk.travel_side(st, side)
    counts = (not st.after_room) if entry_counts is None else entry_counts
    slots = st.slots if counts or len(st.slots) == 1 else st.slots[1:]
    n = sum(len(doors_on(walk.layout, st.corridor, s, cs)) for s in slots)
    return n, side


# ------------------------------------------------------------------------------ the words

@dataclass(frozen=True)
class Ordinal:
    n: int
    side: int             # 0 left, 1 right
    start: int            # token index of the ordinal word
    noun: str


_SIDE_TAIL = re.compile(r"^(on|to) (the|your) (left|right)")


def ordinals(tokens: Sequence[str], next_is_first: bool = False) -> list[Ordinal]:
    """Every "ORDINAL <thing> on/to the/your SIDE" and "ORDINAL SIDE <thing>" in the tokens,
    in order ("the second door on the right", "the 3rd room to your left", "the first left
    door"). Turns ("the second right") are not doors and are left out. ``next_is_first``:
    "the next door on the left" counts as "the first" (it does for what a map may add; the
    writers' rates are of the plain ordinals)."""
    toks, where = _joined_ordinals([t.lower() for t in tokens])
    out = []
    for i, t in enumerate(toks):
        n = _ORDINAL_VALUE.get(t)
        if n is None and t[:-2].isdigit() and t[-2:] in ORDINAL_SUFFIXES:
            n = int(t[:-2])
        if n is None and next_is_first and t in ("next", "immediate"):
            n = 1
        if n is None or i + 1 >= len(toks):
            continue
        nxt = toks[i + 1]
        if nxt in SIDE_WORDS and i + 2 < len(toks) and toks[i + 2] in _COUNTED:
            out.append(Ordinal(n, SIDE_WORDS.index(nxt), where[i], toks[i + 2]))
            continue
        if nxt in _COUNTED:
            m = _SIDE_TAIL.match(" ".join(toks[i + 2:i + 5]))
            if m:
                out.append(Ordinal(n, SIDE_WORDS.index(m.group(3)), where[i], nxt))
    return out


def _joined_ordinals(toks: list[str]) -> tuple[list[str], list[int]]:
    """The tokenizer splits "3rd" into ``3``, ``rd``: each such pair joined back into one
    token, with every token's index in the original list (an ordinal's ``start``)."""
    out, where = [], []
    i = 0
    while i < len(toks):
        if toks[i].isdigit() and len(toks[i]) <= 3 and i + 1 < len(toks) \
                and toks[i + 1] in ORDINAL_SUFFIXES:
            out.append(toks[i] + toks[i + 1])
            where.append(i)
            i += 2
            continue
        out.append(toks[i])
        where.append(i)
        i += 1
    return out, where


def relative(tokens: Sequence[str], o: Ordinal) -> bool:
    """Is the ordinal counted from a landmark ("the first door on the left after the photo")
    rather than from where the corridor was entered?"""
    tail = [t.lower() for t in tokens[o.start + 2:o.start + 8]]
    return bool(set(tail) & {"after", "past", "beyond", "once", "from"})


def goal_ordinal(tokens: Sequence[str], behaviors: Sequence[str],
                 next_is_first: bool = False) -> Ordinal | None:
    """The last ordinal of the instruction, where it is on the side the plan enters its goal
    (then it names the goal); else None."""
    if not behaviors or behaviors[-1] not in ("iol", "ior"):
        return None
    found = ordinals(tokens, next_is_first)
    if not found or found[-1].side != DOOR_SIDES[behaviors[-1]]:
        return None
    return found[-1]


def mentions_end(tokens: Sequence[str]) -> bool:
    """Words that tie the walk to where a corridor stops or to the last door: a map that
    lengthens a corridor or adds doors past the goal would change what they mean."""
    toks = {t.lower() for t in tokens}
    return bool(toks & {"end", "last", "dead", "corner", "final", "anymore", "until", "till"})


# -------------------------------------------------------------------- the writers' rates

def writer_rates(examples, maps=None) -> dict:
    """How the writers of ``examples`` (train) count, on their layout graphs: among the goal
    ordinals ("the Nth door on the X", not counted from a landmark) of walks whose counted
    slots all have a door on side X (where the rebuilt map misses none the writer saw):

    - ``agree``: N equals the rule's count;
    - ``after_room_counts_across``: where the stretch starts by leaving a room and the door
      across is there, the share of writers who count it (the rule: not);
    - ``after_turn_skips_first``: where it starts after a turn or hall with a door at the first
      slot, the share who do not count it (the rule: do);
    - ``off_by``: among the others (no door at the entry slot), N minus the count, as shares.

    The generated instructions (navplan.data.generate) count with these rates."""
    docs: dict = {}
    n = agree = 0
    room: Counter[int] = Counter()
    turn: Counter[int] = Counter()
    off: Counter[int] = Counter()
    for ex in examples:
        g = example_graph(ex, maps)
        if id(g) not in docs:
            try:
                docs[id(g)] = layout_doc_from_map(g).layout
            except Exception:
                docs[id(g)] = None
        lay = docs[id(g)]
        o = goal_ordinal(ex.tokens, ex.behaviors)
        if lay is None or o is None or relative(ex.tokens, o):
            continue
        w = walk_layout(lay, ex.start, ex.behaviors, g)
        if w is None:
            continue
        st = w.stretches()[-1]
        side = w.travel_side(st, o.side)
        counted = st.slots[1:] if st.after_room else st.slots
        if not all(doors_on(lay, st.corridor, s, side) for s in counted):
            continue
        goal = goal_count(w)
        if goal is None:
            continue
        count = goal[0]
        n += 1
        agree += count == o.n
        at_entry = bool(doors_on(lay, st.corridor, st.slots[0], side)) and len(st.slots) > 1
        if at_entry and st.after_room:
            room[o.n == count + 1] += 1
        elif at_entry:
            turn[o.n == count - 1] += 1
        else:
            off[o.n - count] += 1
    total_off = sum(off.values()) or 1
    return {"ordinals": n, "agree": agree / max(1, n),
            "after_room_counts_across": room[True] / max(1, sum(room.values())),
            "after_room_n": sum(room.values()),
            "after_turn_skips_first": turn[True] / max(1, sum(turn.values())),
            "after_turn_n": sum(turn.values()),
            "off_by": {k: v / total_off for k, v in sorted(off.items())}}
