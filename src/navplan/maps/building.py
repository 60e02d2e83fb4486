"""A building of several storeys: each storey a layout map of its own, joined by *links*
(lifts and stairs). The file format is :mod:`navplan.maps.format_building`; this module is
what a building is once read, how a plan across its storeys walks, and the shortest such plan
to a named place.

A link is entered through a door like a room, on every storey it serves, so it is a room node
of each of those storeys' maps (the same id on each: every other node id is unique across the
building). A plan across storeys is single-storey segments joined by *link steps*
(:func:`navplan.core.domain.link_step`, ``lift:1``): a segment ends by entering the link on its
storey, the link step rides it to another level, and the next segment starts inside the link on
that storey (its first step leaves it, as from a room).
"""
from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass, field
from typing import Sequence

from .closures import parse_closures
from .graph import Map, natural_key
from .mapdoc import MapDoc
from .route import destinations, shortest_plan
from ..core.domain import LINK_KINDS, link_step, parse_link_step
from ..core.errors import NavplanError


@dataclass(frozen=True)
class Link:
    """A lift or stairs: its id (the room node it is on every storey it serves), its kind and,
    per level it serves, its place there: (corridor, slot, side 'left' or 'right')."""
    id: str
    kind: str
    at: dict = field(compare=False)          # level -> (corridor, slot, side)
    name: str = ""                           # what people call it ("the main lift"), if given

    @property
    def levels(self) -> list[int]:
        return sorted(self.at)


@dataclass
class Storey:
    """One storey: its level (0 the ground floor, -1 a basement), its name and its map."""
    level: int
    name: str
    doc: MapDoc

    @property
    def map(self) -> Map:
        return self.doc.to_map()

    @property
    def rooms(self) -> list[str]:
        """The rooms of its layout (every storey of a building is a layout map)."""
        return [] if self.doc.layout is None else list(self.doc.layout.kinds)


@dataclass
class BuildingWalk:
    """A plan across storeys walked: per step the node and the storey's level it is on (the
    start first, as :class:`~navplan.maps.graph.Walk`'s frontiers), and where it failed."""
    nodes: list[str]
    levels: list[int]
    failed_at: int | None = None

    @property
    def executable(self) -> bool:
        return self.failed_at is None

    @property
    def end_nodes(self) -> list[str]:
        return [self.nodes[-1]] if self.executable else []

    @property
    def end_level(self) -> int | None:
        return self.levels[-1] if self.executable else None


@dataclass
class Building:
    """The storeys (by level, in the file's order) and the links between them."""
    name: str
    storeys: dict[int, Storey]
    links: dict[str, Link]

    def storey_named(self, level: int) -> str:
        return self.storeys[level].name

    def levels_of(self, node: str) -> list[int]:
        """The levels whose map has ``node`` (several for a link, one for any other node)."""
        return [lv for lv, s in self.storeys.items() if node in s.map.nodes]

    def level_of(self, node: str) -> int:
        """The storey a start node is on; NavplanError for a node no storey has, or a link
        (it is on several)."""
        levels = self.levels_of(node)
        if not levels:
            rooms = sorted((r for s in self.storeys.values() for r in s.rooms),
                           key=natural_key)
            shown = ", ".join(rooms[:16]) + (" ..." if len(rooms) > 16 else "")
            raise NavplanError(f"start node is not on any storey of building {self.name or '?'}"
                               f" (its rooms: {shown})", token=node)
        if len(levels) > 1:
            raise NavplanError(f"{node} is a {self.links[node].kind} on storeys "
                               f"{', '.join(self.storey_named(lv) for lv in levels)}: start in "
                               "a room or a corridor of one storey", token=node)
        return levels[0]

    def describe_storeys(self) -> str:
        """``ground floor (level 0), first floor (level 1)``: what a message lists."""
        return ", ".join(f"{s.name} (level {lv})" for lv, s in self.storeys.items())

    # ------------------------------------------------------------------------- walking

    def walk(self, start: str, steps: Sequence[str], level: int | None = None
             ) -> BuildingWalk:
        """Walk a plan across storeys from ``start``: each segment on its storey's map, each
        link step from inside a link that serves the level it names. ``level``: the start's
        storey, where the start is a link (it is on several)."""
        level = self.level_of(start) if level is None else level
        out = BuildingWalk([start], [level])
        here, begun = start, 0
        for i in range(len(steps) + 1):
            link = parse_link_step(steps[i]) if i < len(steps) else None
            if i < len(steps) and link is None:
                continue
            w = self.storeys[level].map.walk(here, list(steps[begun:i]))
            for f in w.frontiers[1:]:
                out.nodes.append(next(iter(f)))
                out.levels.append(level)
            if w.failed_at is not None:     # (not executable)
                out.failed_at = begun + w.failed_at
                return out
            if link is None:
                return out
            here = out.nodes[-1]
            kind, to = link
            served = self.links.get(here)
            if served is None or served.kind != kind or to not in served.at or to == level:
                out.failed_at = i
                return out
            level, begun = to, i + 1
            out.nodes.append(here)
            out.levels.append(level)
        return out

    def segments(self, start: str, steps: Sequence[str], level: int | None = None
                 ) -> list[tuple[int, str, list[str]]]:
        """The single-storey segments of a plan that walks: (level, start, behaviors) each."""
        w = self.walk(start, steps, level)
        if w.failed_at is not None:     # (not executable)
            raise NavplanError(f"the plan cannot be walked from {start}: step "
                               f"{w.failed_at + 1} ({steps[w.failed_at]})")
        out, begun = [], 0
        for i in range(len(steps) + 1):
            if i == len(steps) or parse_link_step(steps[i]) is not None:
                out.append((w.levels[begun], w.nodes[begun], list(steps[begun:i])))
                begun = i + 1
        return out


# --------------------------------------------------------------------- routes across storeys

def link_order(kind: str) -> int:
    """Which kind of link a tie goes to: lifts before stairs (a robot with a trolley)."""
    return LINK_KINDS.index(kind)


def route_across(b: Building, start: str, to: str, walk_on: dict | None = None,
                 closed_links: frozenset = frozenset(), by: str | None = None,
                 level: int | None = None) -> tuple[list[str], str, list[str]]:
    """(steps, how ``to`` was read, notes) of the plan with the fewest steps (behaviors and
    link steps) from ``start`` to ``to`` on any storey; a tie goes to the plan with fewer
    stairs (:func:`link_order`). ``walk_on``: per level the map its segments walk where not
    the storey's own (without its closed steps); ``closed_links``: links no plan takes;
    ``by``: only links of this kind; ``level``: the start's storey, where the start is a
    link."""
    level = b.level_of(start) if level is None else level
    walk_on = walk_on or {}
    found, misses = [], []
    for lv, s in b.storeys.items():
        try:
            targets, how = destinations(s.map, to)
        except NavplanError as e:
            misses.append(e)
            continue
        plan = _fewest_steps(b, start, level, lv, targets, walk_on, closed_links, by)
        if plan is not None:
            found.append((plan, lv, how))
    if not found:
        if not isinstance(to, str) or not to.strip():
            raise misses[0]                  # no destination at all: said as on one storey
        if len(misses) == len(b.storeys):
            rooms = ", ".join(sorted((r for s in b.storeys.values() for r in s.rooms
                                      if r not in b.links), key=natural_key)[:16])
            raise NavplanError(f"no place {' '.join(to.split())!r} on any storey of building "
                               f"{b.name or '?'} (its rooms: {rooms}; its storeys: "
                               f"{b.describe_storeys()})", token=to)
        raise NavplanError(f"no executable plan from {start} reaches {to!r} in building "
                           f"{b.name or '?'}" + (" with the closures" if walk_on or closed_links
                                                  else ""))
    (cost, steps), lv, how = min(found, key=lambda f: (f[0][0], f[1] != level))
    if how.startswith("the nearest"):        # a kind of room: say which one it is
        how = f"{how} ({b.walk(start, steps, level).nodes[-1]})"
    if lv != level:
        how = f"{how} on the {b.storey_named(lv)}"
    return steps, how, []


def _fewest_steps(b: Building, start: str, level: int, goal_level: int, targets,
                  walk_on: dict, closed_links, by) -> tuple[tuple, list[str]] | None:
    """Dijkstra over (level, node) where a node is the start or inside a link: ((steps,
    stairs taken), steps) of the best plan into ``targets`` on ``goal_level``, or None."""
    def walked(lv):
        return walk_on.get(lv, b.storeys[lv].map)

    links = [lk for lk in b.links.values() if lk.id not in closed_links
             and (by is None or lk.kind == by)]
    tie = itertools.count()
    queue: list[tuple[tuple[int, int], int, int, str, list[str]]] = [
        ((0, 0), next(tie), level, start, [])]
    done = set()
    while queue:
        cost, _, lv, node, steps = heapq.heappop(queue)
        if (lv, node) == (goal_level, "<goal>"):
            return cost, steps
        if (lv, node) in done:
            continue
        done.add((lv, node))
        m = walked(lv)
        if lv == goal_level:
            plan = shortest_plan(m, node, targets)
            if plan is not None:
                heapq.heappush(queue, ((cost[0] + len(plan), cost[1]), next(tie), lv, "<goal>",
                                       steps + plan))
        for lk in links:
            if lv not in lk.at:
                continue
            if lk.id == node:                       # inside it: ride to another level
                for other in lk.levels:
                    if other != lv:
                        heapq.heappush(queue, ((cost[0] + 1, cost[1] + link_order(lk.kind)),
                                               next(tie), other, lk.id,
                                               steps + [link_step(lk.kind, other)]))
                continue
            plan = shortest_plan(m, node, [lk.id])
            if plan is not None:
                heapq.heappush(queue, ((cost[0] + len(plan), cost[1]), next(tie), lv, lk.id,
                                       steps + plan))
    return None


# ------------------------------------------------------------------------------ closures

@dataclass
class BuildingClosures:
    """A request's closures on a building: per level the storey's
    :class:`~navplan.maps.closures.Closures`, and the links closed whole (by their id)."""
    per_level: dict
    links: frozenset

    def walk_on(self) -> dict:
        """Per level, the map a plan walks: the storey's without its closed steps."""
        return {lv: c.closed_map() for lv, c in self.per_level.items()}

    def describe(self) -> str:
        parts = [c.describe() for c in self.per_level.values()]
        parts += [f"link {lk}" for lk in sorted(self.links, key=natural_key)]
        return "; ".join(parts)


def building_closures(b: Building, tokens, start: str | None = None) -> BuildingClosures | None:
    """The closures ``tokens`` name in ``b``: a link by its id closes it on every storey; any
    other token is read on the storey that has what it names (maps.closures). NavplanError
    naming a token no storey has."""
    if tokens is None:
        return None
    flat = [p.strip() for t in ([tokens] if isinstance(tokens, str) else tokens)
            for p in (t.split(",") if isinstance(t, str) else [t])]
    if not flat:
        return None
    by_level: dict[int, list] = {}
    links = set()
    for t in flat:
        if isinstance(t, str) and t in b.links:
            links.add(t)
            continue
        first_error: NavplanError | None = None
        for lv, s in b.storeys.items():
            try:
                parse_closures([t], s.map)
            except NavplanError as e:
                first_error = first_error or e
                continue
            by_level.setdefault(lv, []).append(t)
            break
        else:
            assert first_error is not None      # every storey (there is one at least) refused it
            raise NavplanError(f"{first_error.message} (nor on any other storey of building "
                               f"{b.name or '?'})", token=first_error.token) from None
    start_level = b.level_of(start) if start is not None else None
    per_level = {lv: parse_closures(ts, b.storeys[lv].map, start if lv == start_level else None)
                 for lv, ts in by_level.items()}
    return BuildingClosures(per_level, frozenset(links))
