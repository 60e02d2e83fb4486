"""The walks a route search weighs: a map seen as corridor runs, and every executable walk from
a start room that ends by entering a room.

A walk on a position graph (a layout map's, or a dataset graph rebuilt with its layout) is an
exit from the start room, then *runs*: a stay in one corridor entered by a behavior (the exit,
a turn, a hall crossing), ``k`` x ``cf`` along it, and left by a turn, a hall crossing or the
door of the goal. What the words of an instruction constrain are runs: which way each turn goes
and where, which door of the last run is entered and how it is counted. :class:`CorridorView`
reads each corridor position once (its doors on either side, its turns, what lies ahead, the
landmarks and rooms at its slot), and :func:`enumerate_walks` lists the walks, each with its
runs, for :mod:`navplan.routes.score` to weigh.

Maps without positions (a graph map's corridors are single nodes: ``C-0 cf C-0``) say nothing
a count could be checked against: :func:`corridor_view` returns None for them and the answer
is the model's alone.
"""
from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass, field

from ..core.domain import ACROSS, DOOR_ENTRIES, DOOR_EXITS, FOLLOW, TURN_BEHAVIORS
from ..data.landmarks import landmark_key
from ..maps.graph import Map
from ..maps.position import CorridorPosition

ENTER_BY_SIDE = {side: b for b, side in DOOR_ENTRIES.items()}     # 0 -> iol, 1 -> ior
MAX_BEHAVIORS = 40          # longest walk weighed (the dataset's longest plan: 22)
MAX_WALKS = 20_000          # walks listed before the search stops widening
FROM_CORRIDOR = "start"     # the entry of a walk's first run where it starts in a corridor


@dataclass(frozen=True)
class Stop:
    """A corridor position as a walk passes it."""
    node: str
    slot: str                              # both headings of a slot share it
    doors: tuple[str | None, str | None]   # the room entered on the left / right, if any
    turns: tuple[tuple[str, str], ...]     # (behavior, next node) of each turn or hall crossing
    ahead: str | None                      # where cf leads
    landmarks: frozenset[str]              # landmark keys at the slot (landmark_key)

    @property
    def at_end(self) -> bool:
        """Nothing ahead: the corridor ends (or turns) here."""
        return self.ahead is None

    def opens(self, side: int) -> bool:
        """Whether a corridor leaves to ``side`` (0 left, 1 right) here."""
        b = ("lt", "rt")[side]
        return any(t == b for t, _ in self.turns)


@dataclass
class CorridorView:
    """A position graph read once: each position's :class:`Stop`, each room's exits, and where
    each room's door is (the slots it opens on)."""
    stops: dict[str, Stop]
    exits: dict[str, tuple[tuple[str, str], ...]]       # room -> (behavior, position or room)
    door_slots: dict[str, set[str]] = field(default_factory=dict)   # room -> its slots
    kinds: dict[str, str] = field(default_factory=dict)  # room -> kind (layout maps)

    def slot_rooms(self, slot: str) -> set[str]:
        return {r for r, slots in self.door_slots.items() if slot in slots}


def corridor_view(m: Map) -> CorridorView | None:
    """The map's :class:`CorridorView`, made once per map; None where the map has no corridor
    positions (a graph map: nothing to count)."""
    cached: CorridorView | None | bool = getattr(m, "_corridor_view", False)
    if not isinstance(cached, bool):
        return cached
    view = _build(m)
    object.__setattr__(m, "_corridor_view", view)
    return view


def _build(m: Map) -> CorridorView | None:
    parsed = {n: CorridorPosition.parse(n) for n in m.nodes}
    positions = {n: p for n, p in parsed.items() if p is not None}
    if not positions:
        return None
    slot_landmarks: dict[str, set[str]] = {}
    for t in m.triplets:
        if t.attributes and t.dst in positions:
            keys = {landmark_key(w) for a in t.attributes for w in a.replace("-", " ").split()}
            slot_landmarks.setdefault(positions[t.dst].slot, set()).update(keys)
    doc = getattr(m, "layout", None)
    stops: dict[str, Stop] = {}
    exits: dict = {}
    door_slots: dict[str, set[str]] = {}
    for n, p in positions.items():
        out = m.outgoing(n)
        doors: list[str | None] = [None, None]
        for b, side in DOOR_ENTRIES.items():
            if out.get(b):
                doors[side] = out[b][0]
                door_slots.setdefault(out[b][0], set()).add(p.slot)
        turns = tuple((b, out[b][0]) for b in out if b in TURN_BEHAVIORS and out[b]
                      and out[b][0] in positions)
        ahead = out.get(FOLLOW, [None])[0]
        if ahead is not None and ahead not in positions:
            ahead = None
        stops[n] = Stop(n, p.slot, (doors[0], doors[1]), turns, ahead,
                        frozenset(slot_landmarks.get(p.slot, ())))
    for n in m.nodes:
        if n in positions:
            continue
        out = m.outgoing(n)
        exits[n] = tuple((b, dsts[0]) for b, dsts in out.items()
                         if (b in DOOR_EXITS and dsts[0] in positions) or b == ACROSS)
    kinds = dict(getattr(doc, "kinds", {}) or {}) if doc is not None else {}
    return CorridorView(stops, exits, door_slots, kinds)


@dataclass
class Run:
    """One stay in a corridor: entered by ``entry`` (an exit, a turn or a hall crossing) at
    ``stops[0]``, left at ``stops[-1]`` by ``exit`` (a turn, a hall crossing or a door)."""
    entry: str
    stops: list[Stop]
    exit: str

    @property
    def after_room(self) -> bool:
        return self.entry in DOOR_EXITS


@dataclass
class Walk:
    """An executable walk from the start room into another room."""
    behaviors: tuple[str, ...]
    runs: list[Run]
    end: str                                 # the room entered

    @property
    def exit(self) -> str:
        return self.behaviors[0]

    @property
    def turns(self) -> list[tuple[int, str]]:
        """(run index, behavior) of each turn or hall crossing, in order."""
        return [(i, r.exit) for i, r in enumerate(self.runs) if r.exit in TURN_BEHAVIORS]


# walks kept per map (with its view), over its starts: at most this many in all, so a big
# map's thousands of walks from each of many starts are not all kept (a floor's start has
# tens; a start with more than this is listed again at each request)
KEPT_WALKS = 5_000
_KEEPING = threading.Lock()


def walks_from(view: CorridorView, start: str, max_turns: int = 3) -> tuple[Walk, ...]:
    """:func:`enumerate_walks` from ``start``, kept with ``view`` (a map's, made once per map):
    a map's requests from one start share its walks, and only the words' fit differs. Shared:
    the caller must not change them."""
    kept = view.__dict__.setdefault("_walks", OrderedDict())
    key = (start, max_turns)
    walks = kept.get(key)
    if walks is None:
        walks = tuple(enumerate_walks(view, start, max_turns))
        if len(walks) <= KEPT_WALKS:
            with _KEEPING:     # a lookup is one atomic get; storing walks the entries
                kept[key] = walks      # the least recently listed start goes first
                while sum(map(len, kept.values())) > KEPT_WALKS:
                    kept.popitem(last=False)
    return walks


def enumerate_walks(view: CorridorView, start: str, max_turns: int = 3,
                    max_behaviors: int = MAX_BEHAVIORS) -> list[Walk]:
    """Every walk from ``start`` (a room, or a corridor position) that enters a room other than
    ``start``, with at most
    ``max_turns`` turns and hall crossings, ``max_behaviors`` behaviors, and no slot visited
    twice (a walk never needs to come back). In a fixed order (the map's)."""
    out: list[Walk] = []
    if start in view.stops:
        # a robot in a corridor (a start from its pose): the first run begins where it stands,
        # facing the way its position heads, and counts from its own slot
        _runs(view, start, start, FROM_CORRIDOR, [], [], {view.stops[start].slot}, max_turns,
              max_behaviors, out)
        return out
    for b, to in view.exits.get(start, ()):
        if b == ACROSS:
            if to != start:
                out.append(Walk((b,), [], to))
            continue
        _runs(view, start, to, b, [b], [], {view.stops[to].slot}, max_turns, max_behaviors,
              out)
    return out


def _runs(view, start, node, entry, behaviors, runs, seen, turns_left, budget, out):
    stops: list[Stop] = []
    here = view.stops[node]
    added = [here.slot] if here.slot not in seen else []
    seen.update(added)
    walked = list(behaviors)
    while True:
        stops.append(here)
        if len(out) >= MAX_WALKS or len(walked) >= budget:
            break
        for side in (0, 1):
            room = here.doors[side]
            if room is not None and room != start:
                run = Run(entry, list(stops), ENTER_BY_SIDE[side])
                out.append(Walk(tuple(walked) + (ENTER_BY_SIDE[side],), runs + [run], room))
        if turns_left > 0:
            for b, to in here.turns:
                nxt = view.stops[to]
                if nxt.slot in seen and nxt.slot != here.slot:
                    continue
                run = Run(entry, list(stops), b)
                _runs(view, start, to, b, walked + [b], runs + [run], seen, turns_left - 1,
                      budget, out)
        if here.ahead is None:
            break
        nxt = view.stops[here.ahead]
        if nxt.slot in seen:
            break
        seen.add(nxt.slot)
        added.append(nxt.slot)
        walked.append(FOLLOW)
        here = nxt
    for s in added:
        seen.discard(s)
