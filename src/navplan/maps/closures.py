"""Closures: parts of a building a plan may not use for now (a corridor closed for cleaning, a
locked door, a hall being set up), read against one map.

A closure token is one of (:data:`CLOSURE_HELP`, the text every interface shows):

- a room, by its id (``O-3``) or a named place that names it (``reception``): its door is
  closed, so a plan may neither leave nor enter through it (nor cross to it with ``oio``);
- a corridor of a layout map, whole (``C-2``), one slot (``C-2@3``, ``C-2@end``) or a range of
  its slots (``C-2@3-5``, ``C-2@3-end``), in the map's own slot numbers; a named place that names
  a slot closes that slot. A plan may not move along, into or across (``oio``) a closed slot;
  the rooms whose doors open onto it are out of reach;
- a hall of a layout map, by a corridor slot it joins (``hall:C-2@end``): a plan may not cross
  it (``chl``, ``chr``, ``chs``);
- on a graph map (no slots), a node (``C-1``, ``O-3``): a plan may not pass through it.

Every closure is the set of the map's steps ``(node, behavior, node)`` it closes;
:meth:`Closures.closed_map` is the map without them, which the decoders' mask and the shortest
route read (so every plan they make avoids the closures), and :meth:`Closures.crossed` says
which closures a plan runs into. A token that names nothing on the map, or a slot outside its
corridor, is a :class:`~navplan.core.errors.NavplanError` naming the token, never ignored.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from .graph import Map, natural_key
from .poses import Geometry, geometry_of
from ..core.domain import ACROSS, HALL_BEHAVIORS
from ..core.errors import NavplanError

MAX_CLOSURES = 200          # closures of one request (a floor's every corridor and door is fewer)
MAX_TOKEN_CHARS = 200       # characters of one token (names are as long at most)
HALL_PREFIX = "hall:"

CLOSURE_HELP = ("closed parts of the map that every plan avoids: a room's door (O-3, or a "
                "place that names a room), a corridor (C-2), a slot or a range of its slots "
                "(C-2@3, C-2@3-5, C-2@2-end), a hall by a slot it joins (hall:C-2@end); on a "
                "graph map, a node")

_SLOTS = re.compile(r"^(?P<c>[^\s@]+)@(?P<a>[0-9]+|end)(?:-(?P<b>[0-9]+|end))?$")


@dataclass(frozen=True)
class Closure:
    """One closure: the token as given, what it closes in words, and the map's steps it
    closes."""
    token: str
    what: str                                  # "the door of O-3", "C-2, slots 3 to 5"
    steps: frozenset = field(repr=False)       # (src, behavior, dst) triplets closed
    nodes: frozenset = field(default=frozenset(), repr=False)   # nodes no plan may be at


@dataclass(frozen=True)
class Closures:
    """The closures of one request on one map."""
    items: tuple[Closure, ...]
    map: Map = field(repr=False, compare=False)

    def __bool__(self) -> bool:
        return bool(self.items)

    def closed_map(self) -> Map:
        """The map without the closed steps, made once: what the decoders' mask walks."""
        cached = getattr(self, "_closed", None)
        if cached is None:
            shut = {s for c in self.items for s in c.steps}
            m = self.map
            cached = Map([t for t in m.triplets if (t.src, t.behavior, t.dst) not in shut],
                         name=m.name, layout=m.layout, kinds=m.kinds)
            # the map it was made from: the route search reads the words on it
            object.__setattr__(cached, "open_map", m)
            object.__setattr__(cached, "closures", self)
            object.__setattr__(self, "_closed", cached)
        return cached

    def crossed(self, start: str, behaviors: Sequence[str]) -> list[Closure]:
        """The closures a plan from ``start`` runs into, in the order it meets them (none for
        a plan that avoids them all; a plan that cannot be walked on the map meets what its
        walkable steps meet)."""
        hit: list[Closure] = []
        frontier = frozenset([start])
        m = self.map
        for b in behaviors:
            nxt = m.step(frontier, b)
            if not nxt:
                break
            used = {(s, b, d) for s in frontier for d in m.outgoing(s).get(b, ()) if d in nxt}
            for c in self.items:
                if c not in hit and used & c.steps:
                    hit.append(c)
            frontier = nxt
        return hit

    def describe(self, items: Iterable[Closure] | None = None) -> str:
        """``C-2, slots 3 to 5 (C-2@3-5)`` and so on, joined."""
        return "; ".join(f"{c.what} ({c.token})" for c in (self.items if items is None
                                                            else items))


def parse_closures(tokens, m: Map, start: str | None = None) -> Closures | None:
    """The closures ``tokens`` name on ``m`` (None for none given: an answer without closures
    is made exactly as before). ``tokens``: a list of tokens, or one text of them separated
    by commas. ``start``: the request's start, which may not be closed (the robot could not
    leave). NavplanError naming the token for one that names nothing on the map."""
    if tokens is None:
        return None
    if isinstance(tokens, str):
        tokens = [tokens]
    if not isinstance(tokens, (list, tuple)):
        raise NavplanError(f"closures must be a list of tokens such as C-2@3-5 or O-4, not "
                           f"a {type(tokens).__name__}")
    flat: list[str] = []
    for t in tokens:
        if not isinstance(t, str):
            raise NavplanError(f"a closure must be text such as C-2@3-5 or O-4, not the "
                               f"{type(t).__name__} {t!r}")
        flat += [p.strip() for p in t.split(",")]
    if len(flat) > MAX_CLOSURES:
        raise NavplanError(f"too many closures: {len(flat)} (at most {MAX_CLOSURES})")
    if not flat:
        return None
    reader = _Reader(m)
    items: list[Closure] = []
    for t in flat:
        c = reader.read(t)
        if c not in items:
            items.append(c)
        if start is not None and start in c.nodes:
            raise NavplanError(f"the start {start} is closed ({c.what}): a plan from it "
                               "cannot leave", token=t)
    return Closures(tuple(items), m)


class _Reader:
    """Reads tokens against one map: its geometry (layout maps) or its nodes (graph maps)."""

    def __init__(self, m: Map):
        self.m = m
        self.geo = geometry_of(m)
        self.name = m.name or "?"
        if self.geo is not None:
            lay = self.geo.doc.layout
            self.corridors = lay.corridors
            self.at: dict[tuple[str, int], list[str]] = {}     # (corridor, slot) -> positions
            for node, (c, s, _) in self.geo.where.items():
                self.at.setdefault((c, s), []).append(node)
            self.rooms = set(self.geo.doors)
            self.places = {n.lower(): (n, where) for n, where in self.geo.doc.places.items()}

    @property
    def layout_geo(self) -> Geometry:
        """The map's geometry, where the readers of slots and halls run (read() sends a
        map without one to _node)."""
        assert self.geo is not None
        return self.geo

    def read(self, token: str) -> Closure:
        if not token:
            raise NavplanError("a closure is empty (expected a room, corridor, slots or "
                               "hall such as O-3, C-2, C-2@3-5, hall:C-2@end)", token=token)
        if len(token) > MAX_TOKEN_CHARS:
            raise NavplanError(f"a closure is too long (at most {MAX_TOKEN_CHARS} "
                               "characters)", token=token)
        if self.geo is None:
            return self._node(token)
        if token.startswith(HALL_PREFIX):
            return self._hall(token)
        if "@" in token:
            return self._slots(token)
        if token in self.rooms:
            return self._room(token, token)
        if token in self.corridors:
            return self._corridor(token, 0, self.corridors[token].length, token)
        place = self.places.get(token.lower())
        if place is not None:
            name, (c, s) = place
            if s is None:
                return self._room(c, token, f"the door of {c} (place {name})")
            return self._corridor(c, s, s, token, f"{c}, slot {s} (place {name})")
        raise NavplanError(f"no room, corridor or place of that name on map {self.name} "
                           f"({self._listing()}; slots as C-2@3-5, halls as hall:C-2@end)",
                           token=token)

    def _listing(self) -> str:
        rooms = sorted(self.rooms, key=natural_key)
        shown = ", ".join(rooms[:12]) + (" ..." if len(rooms) > 12 else "")
        out = f"its rooms: {shown or 'none'}; its corridors: " + \
            ", ".join(f"{c} (slots 0-{k.length})" for c, k in sorted(
                self.corridors.items(), key=lambda kv: natural_key(kv[0])))
        if self.places:
            out += "; its places: " + ", ".join(n for n, _ in self.places.values())
        return out

    def _touching(self, nodes: set[str]) -> frozenset:
        return frozenset((t.src, t.behavior, t.dst) for t in self.m.triplets
                         if t.src in nodes or t.dst in nodes)

    def _node(self, token: str) -> Closure:
        if token.startswith(HALL_PREFIX) or "@" in token:
            raise NavplanError(f"map {self.name} is a graph map (no corridor slots or halls): "
                               "close one of its nodes instead", token=token)
        if token not in self.m.nodes:
            nodes = sorted(self.m.nodes, key=natural_key)
            shown = ", ".join(nodes[:16]) + (" ..." if len(nodes) > 16 else "")
            raise NavplanError(f"no node of that name on map {self.name} (its nodes: "
                               f"{shown})", token=token)
        return Closure(token, f"node {token}", self._touching({token}), frozenset([token]))

    def _room(self, room: str, token: str, what: str | None = None) -> Closure:
        return Closure(token, what or f"the door of {room}", self._touching({room}),
                       frozenset([room]))

    def _slot_of(self, corridor: str, s: str, token: str) -> int:
        last = self.corridors[corridor].length
        if s == "end":
            return last
        n = int(s) if len(s) <= 9 else last + 1
        if n > last:
            raise NavplanError(f"slot {s if len(s) <= 12 else s[:9] + '...'} is outside "
                               f"corridor {corridor} (its slots: 0-{last})", token=token)
        return n

    def _slots(self, token: str) -> Closure:
        match = _SLOTS.match(token)
        if match is None:
            raise NavplanError("a corridor's slots are CORRIDOR@SLOT or CORRIDOR@FIRST-LAST "
                               "(C-2@3, C-2@3-5, C-2@2-end)", token=token)
        c = match["c"]
        if c not in self.corridors:
            raise NavplanError(f"no corridor {c} on map {self.name} (its corridors: "
                               + ", ".join(sorted(self.corridors, key=natural_key)) + ")",
                               token=token)
        a = self._slot_of(c, match["a"], token)
        b = a if match["b"] is None else self._slot_of(c, match["b"], token)
        if b < a:
            raise NavplanError(f"the slot range runs backwards ({a} to {b}): write the lower "
                               f"slot first ({c}@{b}-{a})", token=token)
        return self._corridor(c, a, b, token)

    def _corridor(self, c: str, a: int, b: int, token: str, what: str | None = None
                  ) -> Closure:
        positions = {n for s in range(a, b + 1) for n in self.at.get((c, s), ())}
        steps = set(self._touching(positions))
        # crossing the corridor from door to door (oio) at a closed slot crosses it too
        shut_doors = {d.room for d in self.layout_geo.doors.values()
                      if d.corridor == c and a <= d.slot <= b}
        steps |= {(t.src, t.behavior, t.dst) for t in self.m.triplets
                  if t.behavior == ACROSS and (t.src in shut_doors or t.dst in shut_doors)}
        whole = a == 0 and b == self.corridors[c].length
        if what is None:
            what = (f"corridor {c}" if whole else f"{c}, slot {a}" if a == b
                    else f"{c}, slots {a} to {b}")
        return Closure(token, what, frozenset(steps), frozenset(positions))

    def _hall(self, token: str) -> Closure:
        spec = token[len(HALL_PREFIX):]
        match = _SLOTS.match(spec)
        if match is None or match["b"] is not None:
            raise NavplanError("a hall is hall:CORRIDOR@SLOT, a corridor slot the hall joins "
                               "(hall:C-2@end)", token=token)
        c = match["c"]
        if c not in self.corridors:
            raise NavplanError(f"no corridor {c} on map {self.name} (its corridors: "
                               + ", ".join(sorted(self.corridors, key=natural_key)) + ")",
                               token=token)
        s = self._slot_of(c, match["a"], token)
        points = self._hall_points(c, s)
        if not points:
            halls = sorted({f"hall:{j.a}@{j.a_slot}" for j in self.layout_geo.doc.layout.junctions
                            if j.kind == "hall"}, key=natural_key)
            raise NavplanError(f"no hall at {c}@{s} on map {self.name} (its halls: "
                               f"{', '.join(halls) or 'none'})", token=token)
        positions = {n for p in points for n in self.at.get(p, ())}
        steps = frozenset((t.src, t.behavior, t.dst) for t in self.m.triplets
                          if t.behavior in HALL_BEHAVIORS and t.src in positions
                          and t.dst in positions)
        return Closure(token, f"the hall at {c}@{s}", steps)

    def _hall_points(self, c: str, s: int) -> set[tuple[str, int]]:
        """Every corridor slot joined across the hall at (c, s): the hall's entries."""
        edges: dict[tuple[str, int], set[tuple[str, int]]] = {}
        for j in self.layout_geo.doc.layout.junctions:
            if j.kind == "hall":
                a, b = (j.a, j.a_slot), (j.b, j.b_slot)
                edges.setdefault(a, set()).add(b)
                edges.setdefault(b, set()).add(a)
        if (c, s) not in edges:
            return set()
        seen, todo = {(c, s)}, [(c, s)]
        while todo:
            for q in edges[todo.pop()]:
                if q not in seen:
                    seen.add(q)
                    todo.append(q)
        return seen
