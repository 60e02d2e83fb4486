"""How well a walk fits a route sketch: a cost, low where the walk does what the words say.

Every constraint is soft: a broken one costs, it does not forbid, because writers make
mistakes (a left for a right, a turn they forgot to mention) and the learnt model may know
better. :func:`walk_cost` returns the total and the cost of each part, so the answer can say
which constraints its plan meets and the reranker (:mod:`navplan.routes.rerank`) can weigh the
parts against the model's own score.

The turns are aligned with the walk's turns by a small edit distance: a walk's turn the
words do not mention costs little where the corridor leaves no other way (a corner) and more
where it does; a turn the words say that the walk lacks costs as much as a wrong one.

Counting follows the writers' rules (data/floors/README.md): only doors on the said side
count; after leaving a room the door across is not counted; after a turn or a hall crossing
the door at the corridor's first slot is; "the first door after X" is the first door on that
side at a slot past X's.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

from .sketch import ACROSS_EXIT, Anchor, Sketch, TurnSpec
from .walks import CorridorView, Run, Walk
from ..core.domain import DOOR_ENTRIES, DOOR_EXITS, HALL_BEHAVIORS, TURNS

# a turn's quarter turns (domain.TURNS) as the words say its way
TURN_DIRECTION = {1: "left", -1: "right", 0: "straight"}

PARTS = ("exit", "turns", "side", "count", "name", "anchor", "passes", "length")

# what each broken constraint costs (chosen on the dev floors and dataset dev)
COST = {
    "exit_side": 3.0, "exit_across": 4.0, "not_across": 2.0,
    "turn_wrong": 3.0, "turn_hall_as_turn": 1.0, "turn_missing": 2.5,
    "skip_turn": 2.5, "skip_forced": 0.3, "skip_straight": 0.8, "skip_hall": 1.5,
    "hall_not_hall": 1.0, "straight_as_hall": 0.5, "hall_turn_unsaid": 0.3,
    "turn_nth": 1.5, "turn_end": 1.5, "turn_after": 1.0,
    "side": 3.0, "count": 1.5, "last": 1.5, "end": 1.5, "end_last": 0.5,
    "name": 3.0, "kind": 2.0, "anchor_missing": 1.0, "relation": 2.0,
    "pass": 1.0, "per_behavior": 0.02,
}


@dataclass
class Fit:
    """A walk's cost under a sketch, by part."""
    total: float
    parts: dict[str, float] = field(default_factory=dict)

    @property
    def met(self) -> list[str]:
        return [p for p in PARTS if self.parts.get(p, 0.0) == 0.0 and p != "length"]


def _turn_events(walk: Walk) -> list[tuple[int, str]]:
    """(run index, behavior) of each turn or hall crossing of the walk, in order."""
    return [(i, r.exit) for i, r in enumerate(walk.runs[:-1])]


def _counting_start(run: Run) -> int:
    """The first stop whose doors a count of ``run`` counts: after a room, not the start's slot
    (the door across is not counted); after a turn or a hall crossing, the first slot."""
    return 1 if run.entry in DOOR_EXITS else 0


def anchor_slots(view: CorridorView, anchor: Anchor) -> set[str]:
    """The slots an anchor stands at on the map (empty where the map lacks it)."""
    if anchor.landmark is not None:
        return {s.slot for s in view.stops.values() if anchor.landmark in s.landmarks}
    if anchor.rooms:
        return {slot for r in anchor.rooms for slot in view.door_slots.get(r, ())}
    if anchor.kind is not None:
        return {slot for r, k in view.kinds.items() if k == anchor.kind
                for slot in view.door_slots.get(r, ())}
    if anchor.corridor:
        return {s.slot for s in view.stops.values()
                if (s.opens(anchor.side) if anchor.side is not None else s.turns)}
    return set()


def _turn_match(spec: TurnSpec, run: Run, behavior: str, view, anchors) -> float:
    c = 0.0
    hall = behavior in HALL_BEHAVIORS
    direction = TURN_DIRECTION[TURNS[behavior]]
    if spec.hall:
        if not hall:
            c += COST["hall_not_hall"]
        if spec.direction is not None and spec.direction != direction:
            c += COST["turn_wrong"]
        elif spec.direction is None and hall and direction != "straight":
            # "through the lobby, to the end of the corridor": a way out nobody said is the
            # way ahead (a turn out of a hall is said)
            c += COST["hall_turn_unsaid"]
    else:
        if spec.direction is not None and spec.direction != direction:
            if spec.direction == "straight" and behavior == "chs":
                c += COST["straight_as_hall"]
            else:
                c += COST["turn_wrong"]
        elif hall:
            c += COST["turn_hall_as_turn"] if spec.direction != "straight" else \
                COST["straight_as_hall"]
    at = len(run.stops) - 1
    if spec.nth is not None and spec.direction in ("left", "right"):
        side = 0 if spec.direction == "left" else 1
        start = _counting_start(run)
        k = sum(1 for s in run.stops[start:at + 1] if s.opens(side))
        c += COST["turn_nth"] * min(abs(k - spec.nth), 2)
    if spec.at_end and not run.stops[at].at_end:
        c += COST["turn_end"]
    if spec.after is not None:
        slots = anchors(spec.after)
        if slots and not any(s.slot in slots for s in run.stops[:at]):
            c += COST["turn_after"]
    return c


def _skip_cost(run: Run, behavior: str) -> float:
    """A turn of the walk the words do not mention."""
    stop = run.stops[-1]
    if behavior in HALL_BEHAVIORS:
        return COST["skip_hall"]
    if behavior == "sp":
        return COST["skip_straight"]
    forced = stop.ahead is None and len(stop.turns) == 1
    return COST["skip_forced"] if forced else COST["skip_turn"]


def _align(turns: list[TurnSpec], walk: Walk, view, anchors) -> float:
    events = _turn_events(walk)
    n, m = len(turns), len(events)
    inf = float("inf")
    d = [[inf] * (m + 1) for _ in range(n + 1)]
    d[0][0] = 0.0
    for i in range(n + 1):
        for j in range(m + 1):
            here = d[i][j]
            if here == inf:
                continue
            if i < n and j < m:
                r, b = events[j]
                c = here + _turn_match(turns[i], walk.runs[r], b, view, anchors)
                if c < d[i + 1][j + 1]:
                    d[i + 1][j + 1] = c
            if j < m:
                r, b = events[j]
                c = here + _skip_cost(walk.runs[r], b)
                if c < d[i][j + 1]:
                    d[i][j + 1] = c
            if i < n:
                spec = turns[i]
                # "go straight through the crossing" on a corridor that runs through: cf
                c = here + (0.0 if spec.direction == "straight" and not spec.hall
                            and _passes_junction(walk) else COST["turn_missing"])
                if c < d[i + 1][j]:
                    d[i + 1][j] = c
    return d[n][m]


def _passes_junction(walk: Walk) -> bool:
    return any(s.turns for r in walk.runs for s in r.stops[:-1])


def walk_cost(sketch: Sketch, walk: Walk, view: CorridorView, cache: dict | None = None
              ) -> Fit:
    """The cost of ``walk`` under ``sketch`` on ``view``, by part (see the module)."""
    cache = {} if cache is None else cache

    def anchors(a: Anchor) -> set[str]:
        key = id(a)
        if key not in cache:
            cache[key] = anchor_slots(view, a)
        return cache[key]

    parts = dict.fromkeys(PARTS, 0.0)
    goal = sketch.goal
    across = walk.behaviors == ("oio",)
    # the exit
    if sketch.exit == ACROSS_EXIT:
        parts["exit"] = 0.0 if across else COST["exit_across"]
    elif isinstance(sketch.exit, int):
        want = ("ool", "oor")[sketch.exit]
        parts["exit"] = 0.0 if walk.exit == want else (COST["exit_across"] if across
                                                         else COST["exit_side"])
    elif across and (sketch.turns or goal.nth is not None or goal.last):
        parts["exit"] = COST["not_across"]
    # the turns
    if not across:
        parts["turns"] = _align(sketch.turns, walk, view, anchors)
    elif sketch.turns:
        parts["turns"] = COST["turn_missing"] * len(sketch.turns)
    # the name
    if goal.rooms:
        parts["name"] = 0.0 if walk.end in goal.rooms else COST["name"]
    elif goal.kind is not None and view.kinds:
        parts["name"] = 0.0 if view.kinds.get(walk.end) == goal.kind else COST["kind"]
    elif goal.kind is not None:
        parts["name"] = 0.0 if walk.end.startswith(goal.kind[0].upper() + "-") else COST["kind"]
    # the goal door in the last run
    if not across and walk.runs:
        run = walk.runs[-1]
        side = DOOR_ENTRIES[run.exit]
        if goal.side is not None and goal.side != side:
            parts["side"] = COST["side"]
        parts["count"], parts["anchor"] = _goal_cost(goal, run, side, anchors, view)
    elif across and (goal.nth is not None or goal.last or goal.at_end):
        parts["count"] = COST["count"]
    if across and goal.anchor is not None and goal.relation is not None and anchors(goal.anchor):
        # the room across the start meets "the office across from the kitchen" only where the
        # start is the kitchen: the anchor's door at the same slot, on the other side
        ok = goal.relation == "across" and bool(
            anchors(goal.anchor) & view.door_slots.get(walk.end, set())) and \
            walk.end not in goal.anchor.rooms
        parts["anchor"] = 0.0 if ok else COST["relation"]
    # anchors passed
    if sketch.passes and not across:
        passed = {s.slot for r in walk.runs for s in r.stops}
        for _, a in sketch.passes:
            slots = anchors(a)
            if slots and not slots & passed:
                parts["passes"] += COST["pass"]
    parts["length"] = COST["per_behavior"] * len(walk.behaviors)
    return Fit(sum(parts.values()), parts)


def _goal_cost(goal, run: Run, side: int, anchors, view) -> tuple[float, float]:
    """(count cost, anchor cost) of entering the door on ``side`` at the run's last stop."""
    stops = run.stops
    g = len(stops) - 1
    count_cost = anchor_cost = 0.0
    start: int | None = _counting_start(run)
    if goal.anchor is not None and goal.relation is not None:
        slots = anchors(goal.anchor)
        if not slots:
            anchor_cost = 0.0                      # the map lacks it: nothing to check
            if goal.relation == "after":
                start = None                       # nor where its count begins
        elif goal.relation == "after":
            hits = [i for i, s in enumerate(stops[:g + 1]) if s.slot in slots]
            if hits and hits[-1] < g or (hits and goal.nth is None):
                start = hits[-1] + 1
            elif hits and hits[-1] == g and goal.nth is not None:
                # the goal at the anchor's own slot: not after it
                anchor_cost = COST["relation"]
                start = g + 1
            else:
                anchor_cost = COST["anchor_missing"]
        elif goal.relation == "at":
            here = {stops[g].slot}
            if goal.anchor.rooms:
                # "the door next to the kitchen": a room's neighbour, the slot before or after
                # its door (or across it), never the room itself
                if g > 0:
                    here.add(stops[g - 1].slot)
                if stops[g].ahead is not None:
                    here.add(view.stops[stops[g].ahead].slot)
            if not here & slots or stops[g].doors[side] in goal.anchor.rooms:
                anchor_cost = COST["relation"]
        elif goal.relation == "before":
            ahead = _ahead(stops[g], view)
            anchored = [i for i, s in enumerate(ahead) if s.slot in slots]
            if not anchored:
                anchor_cost = COST["relation"]
            else:
                between = ahead[:anchored[0]]
                if any(s.doors[side] for s in between):
                    anchor_cost = COST["relation"]
        elif goal.relation == "across":
            other = stops[g].doors[1 - side]
            if not (stops[g].slot in slots and other is not None) or (
                    goal.anchor.rooms and other not in goal.anchor.rooms):
                anchor_cost = COST["relation"]     # the door across is the anchor's own
    if goal.same_side and goal.anchor is not None and goal.anchor.rooms:
        # "the second door after it on the same side": the side the anchor's door is on
        sides = {i for s in stops[:g + 1] for i in (0, 1) if s.doors[i] in goal.anchor.rooms}
        if sides and side not in sides:
            count_cost += COST["side"]
    if goal.nth is not None and goal.nth > 0 and start is not None:
        k = sum(1 for s in stops[start:g + 1] if s.doors[side] is not None)
        count_cost += COST["count"] * min(abs(k - goal.nth), 3)
    if goal.last:
        ahead = _ahead(stops[g], view)
        if goal.anchor is not None and goal.relation == "before":
            ahead = []                            # checked above
        later = sum(1 for s in ahead if s.doors[side] is not None)
        want = -goal.nth if goal.nth is not None and goal.nth < 0 else 0
        count_cost += COST["last"] * min(abs(later - want), 3)
    if goal.at_end and not goal.last:
        ahead = _ahead(stops[g], view)
        if ahead:
            later = sum(1 for s in ahead if s.doors[side] is not None)
            count_cost += COST["end_last"] if later == 0 else COST["end"]
    return count_cost, anchor_cost


def _ahead(stop, view) -> list:
    """The stops ahead of ``stop`` along its corridor, to its end."""
    out = []
    seen = {stop.slot}
    while stop.ahead is not None:
        stop = view.stops[stop.ahead]
        if stop.slot in seen:
            break
        seen.add(stop.slot)
        out.append(stop)
    return out


def ranked_walks(sketch: Sketch, walks: Sequence[Walk], view: CorridorView
                 ) -> list[tuple[Walk, Fit]]:
    """``walks`` with their fits, cheapest first (ties: fewer behaviors, then map order)."""
    cache: dict = {}
    fits = [(w, walk_cost(sketch, w, view, cache)) for w in walks]
    order = sorted(range(len(fits)), key=lambda i: (round(fits[i][1].total, 6),
                                                    len(fits[i][0].behaviors), i))
    return [fits[i] for i in order]
