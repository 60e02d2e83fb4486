"""A route to a named place without an instruction: where "the kitchen" is on a map, and the
shortest executable plan there (``navplan route``, ``Navigator.route`` and every interface's
route request).

A destination is, in this order: a node of the map (``O-3``); a named place of a layout map
(``reception``, ``printer``: its room, or either heading of its slot); a kind and a number
(``office 3``, ``kitchen 1``); a kind alone (``kitchen``, ``bathroom``, ``lab``: every room of
that kind, and the nearest is taken). Names and words match without regard to case.

The plan is a breadth-first search over the walk's frontiers (the nodes the robot may be at),
so it is executable by construction, has the fewest behaviors of any plan that ends at the
destination for certain (a graph map's ambiguous steps are taken only where every node they
may reach leads on), and ties go to the first behavior in Zang et al.'s order.
"""
from __future__ import annotations

from collections import deque

from .graph import Map, natural_key, place_kind
from .poses import geometry_of
from ..core.domain import BEHAVIORS, KIND_WORDS, ROOM_KINDS
from ..core.errors import NavplanError

ARTICLES = frozenset({"the", "a", "an"})
MAX_STATES = 200_000     # frontiers searched before giving up (a graph map's may multiply)


def room_kinds(m: Map) -> dict[str, str]:
    """Every room of ``m`` (a place one enters) and its kind: a layout map's declared kinds,
    else the kind its id says."""
    doc = getattr(m, "layout", None)
    if doc is not None:
        return {r: k for r, k in doc.kinds.items() if k in ROOM_KINDS}
    kinds = {n: place_kind(m, n) for n in m.nodes}    # a graph document's kinds, else prefixes
    return {n: k for n, k in kinds.items() if k in ROOM_KINDS}


def named_places(m: Map) -> dict[str, str]:
    """A layout map's named places: name -> its room or ``CORRIDOR@SLOT``."""
    doc = getattr(m, "layout", None)
    if doc is None:
        return {}
    return {name: c if s is None else f"{c}@{s}" for name, (c, s) in doc.places.items()}


def destinations(m: Map, to: str) -> tuple[list[str], str]:
    """The nodes that count as arriving at ``to`` and how ``to`` was read; NavplanError where
    the map has no such place (naming its rooms and places)."""
    if not isinstance(to, str) or not to.strip():
        raise NavplanError("the destination is missing: a room (O-3), a named place, or a "
                           "kind of room (kitchen)")
    want = " ".join(to.split())
    low = want.lower()
    rooms = room_kinds(m)
    if want in m.nodes:
        return [want], f"node {want}"
    doc = getattr(m, "layout", None)
    if doc is not None:
        for name, (c, s) in doc.places.items():
            if name.lower() == low:
                if s is None:
                    return [c], f"place {name} ({c})"
                geo = geometry_of(m)
                where = {} if geo is None else geo.where     # (a layout map has geometry)
                at = sorted((n for n, w in where.items() if w[:2] == (c, s)), key=natural_key)
                return at, f"place {name} ({c}@{s})"
    words = low.split()
    if len(words) > 1 and words[0] in ARTICLES:    # "the kitchen", as a person asks for it
        words = words[1:]
    if words and words[0] in KIND_WORDS:
        kind = KIND_WORDS[words[0]]
        if len(words) == 2 and words[1].isdigit():
            hits = [r for r, k in rooms.items()
                    if (k == kind or kind == "room") and r.split("-", 1)[-1] == words[1]]
            exact = [r for r in hits if rooms[r] == kind]    # "room 3": R-3 before K-3
            if len(hits) > 1 and len(exact) == 1:
                hits = exact
            if len(hits) == 1:
                return hits, f"{kind} {words[1]} ({hits[0]})"
            if hits:     # O-1 and a Cyrillic О-1, or K-3 and B-3 for "room 3": say which
                # ids are checked to print as they are (maps.confusables: no invisible ones)
                shown = ", ".join(sorted(hits, key=natural_key))
                raise NavplanError(f"{want!r} names {len(hits)} rooms of map {m.name or '?'}: "
                                   f"{shown}; ask for one by its id (ids that look alike: "
                                   "`navplan map check` says how they differ)", token=want)
        elif len(words) == 1:
            hits = sorted((r for r, k in rooms.items() if k == kind or kind == "room"),
                          key=natural_key)
            if hits:
                return hits, f"the nearest {kind}"
    shown = ", ".join(sorted(rooms, key=natural_key)[:16]) + (" ..." if len(rooms) > 16 else "")
    places = ", ".join(named_places(m))
    raise NavplanError(f"no place {want!r} on map {m.name or '?'} (its rooms: {shown or 'none'}"
                       f"{'; its places: ' + places if places else ''}; or a kind of room such "
                       "as kitchen)", token=want)


def shortest_plan(m: Map, start: str, targets) -> list[str] | None:
    """The fewest behaviors from ``start`` after which the robot is at one of ``targets`` for
    certain (every node of the frontier a target), or None where no plan gets there."""
    goal = set(targets)
    first = frozenset([start])
    if first <= goal:
        return []
    seen: dict[frozenset[str], tuple[frozenset[str], str] | None] = {first: None}
    queue = deque([first])
    while queue and len(seen) < MAX_STATES:
        here = queue.popleft()
        for b in BEHAVIORS:
            nxt = m.step(here, b)
            if not nxt or nxt in seen:
                continue
            seen[nxt] = (here, b)
            if nxt <= goal:
                plan = []
                step = seen[nxt]
                while step is not None:
                    nxt, b = step
                    plan.append(b)
                    step = seen[nxt]
                return plan[::-1]
            queue.append(nxt)
    return None


def route_to(m: Map, start: str, to: str, walk_on: Map | None = None
             ) -> tuple[list[str], str, list[str]]:
    """(behaviors, how ``to`` was read, notes) of the shortest plan from ``start`` to ``to``;
    with a kind of room, the nearest of them (the notes say which others there are).
    ``walk_on``: the map the plan walks where not ``m`` (``m`` without its closed steps,
    navplan.maps.closures: the places are read on ``m``)."""
    targets, how = destinations(m, to)
    if start not in m.nodes:
        raise NavplanError(f"start node is not in map {m.name or '?'}", token=start)
    walked = m if walk_on is None else walk_on
    plans = {t: shortest_plan(walked, start, [t]) for t in targets}
    if how.startswith("place") and len(targets) > 1:      # a slot: either heading will do
        plans = {"|".join(targets): shortest_plan(walked, start, targets)}
    reachable = {t: p for t, p in plans.items() if p is not None}
    if not reachable:
        raise NavplanError(f"no executable plan from {start} reaches {how} on map "
                           f"{m.name or '?'}")
    best = min(reachable, key=lambda t: (len(reachable[t]), natural_key(t)))
    notes = []
    if len(targets) > 1 and not how.startswith("place"):
        others = ", ".join(f"{t} ({len(p)} steps)" for t, p in sorted(
            reachable.items(), key=lambda kv: (len(kv[1]), natural_key(kv[0]))) if t != best)
        if others:
            notes.append(f"{how}: {best} ({len(reachable[best])} steps) of {len(targets)}; "
                         f"the others: {others}")
        how = f"{how} ({best})"
    return reachable[best], how, notes
