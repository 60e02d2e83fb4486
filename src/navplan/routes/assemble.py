"""The assembly of a route sketch from the scanned items: what each named place is to the route
(the start, an anchor, the goal), which anchor each relation word names ("past the vase",
"after it"), the exit's side, the turns in order (halls crossed and their way out, junctions
passed straight, counted openings, "at the end"), and the goal door (:mod:`.goal`).
"""
from __future__ import annotations

import dataclasses

from .clauses import (attach_sides, clause_numbers, describes_corridor, is_subject, mark_negations,
                      refers_back, walked_to)
from .goal import goal_door
from .items import Item
from .sketch import ACROSS_EXIT, Anchor, DoorSpec, Sketch, TurnSpec
from .vocabulary import START_CUES
from ..core.domain import ROOM_KINDS

# the items that say the walk moves: without one, a named room is a request to go there
MOVEMENT = ("turn", "turn_nth", "side", "nth", "next", "last", "count", "end", "corner", "hall",
            "exit", "relation", "around", "across", "junction")


def assemble(items: list[Item], texts: list[str], start: str | None) -> Sketch:
    """The sketch the items of ``texts`` say, walked from ``start``."""
    clause = clause_numbers(texts)
    mark_negations(items, clause)
    attach_sides(items, texts, clause)
    roles = place_roles(items, texts, start)
    _name_anchors(items, texts, clause, roles)
    return _Assembly(items, texts, roles, start).sketch()


# ------------------------------------------------------------------ places and anchors

def place_roles(items: list[Item], texts: list[str], start: str | None) -> dict[int, str]:
    """item index -> "start", "anchor" or "goal", for each named place."""
    roles = {k: _role(items, k, texts, start) for k, it in enumerate(items) if it.kind == "name"}
    # a room is not both: "walk until the kitchen; the room opposite the kitchen" names
    # the kitchen twice, and the second says it is where the goal is counted from
    anchored = {items[k].extra["rooms"] for k, r in roles.items() if r == "anchor"}
    for k, r in roles.items():
        if r == "goal" and items[k].extra["rooms"] and items[k].extra["rooms"] in anchored:
            roles[k] = "anchor"
    return roles


def _role(items: list[Item], k: int, texts: list[str], start: str | None) -> str:
    """start, anchor or goal: what a named place is to the route."""
    it = items[k]
    rooms = it.extra["rooms"]
    before = texts[max(0, it.start - 3):it.start]
    if start is not None and (rooms == frozenset([start]) or
                              (start in rooms and it.start == 0)):
        return "start"      # "104 -> out R": a number said first that the start bears
    # "leave the office", "head out of the toilets": a cue word, then at most articles
    lead = [w for w in texts[max(0, it.start - 4):it.start]
            if w not in ("of", "the", "your", "my", "this")]
    if (any(w in START_CUES for w in before[-2:]) or (lead and lead[-1] in START_CUES)) \
            and k <= 2 and not any(
            items[j].kind in ("turn", "turn_nth", "nth", "hall") for j in range(k)) and \
            not any(w in ("bring", "take", "lead", "guide", "show", "get")
                    for w in texts[max(0, it.start - 4):it.start]):
        return "start"          # "you bring me in the kitchen" is where to go
    prev = items[k - 1] if k > 0 else None
    if prev is not None and prev.kind == "relation" and prev.end >= it.start - 2:
        return "anchor"
    if before and before[-1] in ("counting", "including"):
        return "anchor"         # "the third door on the right, counting duty free"
    said = next((o for o in reversed(items[:k]) if o.kind != "taken-side"), None)
    if said is not None and said.kind == "count" and "," in texts[said.end:it.start] and \
            it.start - said.end <= 6:
        return "anchor"         # "pass one door on your left, the Elm room, and ...": that door
    if overshoots(texts, it.start, it.end):
        return "anchor"         # "if you see registration you've overshot it"
    if prev is not None and prev.kind == "across" and prev.end >= it.start - 3:
        return "anchor"
    if before and before[-1] in ("past", "passing", "pass"):
        return "anchor"
    nxt = items[k + 1] if k + 1 < len(items) else None
    if nxt is not None and nxt.kind == "corridor" and nxt.start == it.end:
        return "anchor"        # "into the pool corridor": where the corridor leads
    return "goal"


def _name_anchors(items: list[Item], texts: list[str], clause: list[int],
                  roles: dict[int, str]) -> None:
    """Give each relation word (and "opposite it") the anchor it names, in one pass in order,
    so "after it" is the anchor said last before it: a room (not the start), a landmark, a
    side corridor or a crossing. A place so named is an anchor, not the goal."""
    said_last: tuple[int, Anchor] | None = None
    for k, it in enumerate(items):
        if it.kind == "relation":
            # "...; at the waiting area go left. The second door after that": a turn or a
            # hall since the place said last is what "that" means, so no place is
            turned = said_last is not None and any(
                items[j].kind in ("turn", "turn_nth", "hall") and not items[j].negated
                for j in range(said_last[0] + 1, k))
            last_anchor = said_last[1] if said_last and not turned else None
            it.anchor = _anchor_of(items, k, texts, clause, last_anchor)
            if it.anchor is not None and said_last is not None and \
                    it.anchor is said_last[1] and items[said_last[0]].kind == "name":
                roles[said_last[0]] = "anchor"      # "office 433 ...; the next door after it"
        elif it.kind == "across" and said_last is not None and \
                refers_back(texts, it.end) and items[said_last[0]].kind == "name":
            roles[said_last[0]] = "anchor"          # "room 712 ...; the one opposite it"
            it.anchor = said_last[1]
        elif it.kind == "name" and roles[k] not in ("start", "anchor") and \
                is_subject(texts, it.end):
            # "office 624 is the next door": the goal, no anchor ("the room opposite the
            # kitchen is the one" keeps the kitchen an anchor)
            roles[k] = "goal"
        elif it.kind in ("name", "landmark") and describes_corridor(items, k, texts):
            continue                 # "the corridor to the lifts; ... after it": the corridor
        elif it.kind == "name" and roles[k] != "start":
            said_last = (k, Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"],
                                   kind=it.extra["kind"] if not it.extra["rooms"] else None,
                                   side=it.side))
        elif it.kind == "landmark":
            assert it.anchor is not None        # (a landmark item carries its anchor)
            if it.side is not None:
                it.anchor = dataclasses.replace(it.anchor, side=it.side)
            said_last = (k, it.anchor)
        elif it.kind in ("corridor", "junction"):
            said_last = (k, Anchor(" ".join(texts[it.start:it.end]), corridor=True,
                                   side=it.side))


def _anchor_of(items: list[Item], k: int, texts: list[str], clause: list[int],
               last_anchor: Anchor | None) -> Anchor | None:
    """The anchor that item ``k`` (a relation word) names: the next landmark, room or
    side corridor, or "it"/"that" for the last anchor."""
    for it in items[k + 1:k + 3]:
        # the anchor is said right after the word ("past the vase", "after office
        # 4"), not in the next sentence
        if it.start - items[k].end > 3 or clause[it.start] != clause[items[k].start]:
            break
        if it.kind == "landmark":
            return it.anchor
        if it.kind == "name":
            return Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"],
                          kind=it.extra["kind"] if not it.extra["rooms"] else None,
                          side=it.side)
        if it.kind in ("corridor", "junction"):
            # "past the short hallway on your right", "after the crossroads"
            return Anchor(" ".join(texts[it.start:it.end]), corridor=True,
                          side=it.side)
        if it.kind in ("hall",):
            return None
    w = items[k].end
    if w < len(texts) and texts[w] in ("it", "that", "this", "there"):
        return last_anchor
    return None


# ------------------------------------------------------------------ the walk, item by item

class _Assembly:
    """One pass over the items in order, with what the words said so far: the turns, the
    items that may say the goal door, and the few things still open (an end or an anchor the
    next turn is at, a hall whose way out is not said yet)."""

    def __init__(self, items: list[Item], texts: list[str], roles: dict[int, str],
                 start: str | None = None):
        self.items, self.texts, self.roles, self.start = items, texts, roles, start
        self.sk = Sketch()
        self.goal = DoorSpec()
        self.turns: list[TurnSpec] = []
        self.goal_items: list[Item] = []
        self.pending_end = False            # "go to the end (and) turn left"
        self.pending_after: Anchor | None = None
        self.seen_move = False              # a movement after the exit
        self.first_move_done = False
        self.hall_open = False              # a hall entered whose way out is not said yet

    def sketch(self) -> Sketch:
        for k, it in enumerate(self.items):
            if it.negated and it.kind in ("turn", "turn_nth", "side", "nth", "next"):
                it.extra["dropped"] = True
            elif it.kind == "name":
                self._name(k, it)
            elif it.kind == "relation":
                if it.anchor is not None and not it.negated and it.relation == "after":
                    self.pending_after = it.anchor
                    self.sk.passes.append((len(self.turns), it.anchor))
            elif it.kind == "corner" and self._rounds_unsaid_corner(k):
                self.turns.append(TurnSpec(None, at_end=True))
                self.pending_end = False
                self.seen_move = True
            elif it.kind in ("end", "corner"):
                self.pending_end = True
                it.extra["pos"] = len(self.turns)
                self.goal_items.append(it)
            elif it.kind == "across":
                self.goal_items.append(it)
            elif it.kind == "hall":
                self._hall(it)
            elif it.kind == "junction" and it.extra.get("straight"):
                self.turns.append(TurnSpec("straight"))
                self.seen_move = True
            elif it.kind in ("turn", "side", "turn_nth", "around"):
                self._turn(k, it)
            elif it.kind in ("nth", "next", "last", "count", "door", "enter"):
                self._door(k, it)
            elif it.kind == "straight" and self.hall_open and self.turns:
                self.turns[-1].direction = "straight"   # "into the lobby, straight on"
                self.hall_open = False
        goal_door(self.goal_items, self.items, self.goal, self.texts, self.turns, self.start)
        return self._finish()

    def _name(self, k: int, it: Item) -> None:
        role = self.roles[k]
        if role == "start":
            self.sk.start_named |= it.extra["rooms"]
        elif role == "goal" and not it.negated:
            self.goal.rooms = it.extra["rooms"]
            self.goal.kind = it.extra["kind"] if it.extra["kind"] in ROOM_KINDS else None
            self.goal_items.append(it)

    def _rounds_unsaid_corner(self, k: int) -> bool:
        """"walk until the corner; after the corner, the first door on the left": the walk
        goes round a corner whose turn no word says (the corridor leaves no other way). Not
        where a turn is said at it ("left at the corner ... after the corner")."""
        before = self.items[k - 1] if k > 0 else None
        if before is None or before.kind != "relation" or before.relation != "after" or \
                before.negated or it_gap(before, self.items[k]) > 1:
            return False
        reached = max((j for j in range(k - 1) if self.items[j].kind == "corner"), default=-1)
        turns = [o for o in self.items[:k] if o.kind in ("turn", "turn_nth", "around")
                 and not o.negated]
        if reached < 0:
            return not turns or turns[-1].end < self.items[k - 1].start - 3
        corner = self.items[reached]
        return not any(o.start > corner.start or all(
            w in ("at", "the", "a", "round", "around", "by") for w in
            self.texts[o.end:corner.start]) for o in turns)

    def _hall(self, it: Item) -> None:
        spec = TurnSpec(None, hall=True)
        spec.plain = it.extra.get("plain", False)
        if it.side is not None:
            spec.direction = ("left", "right")[it.side]
        elif it.extra.get("straight"):
            spec.direction = "straight"
        self.turns.append(spec)
        # "enter hall 0 and take the corridor to your right": the next turn said is the way
        # out of the hall
        self.hall_open = spec.direction is None
        self.pending_end = False
        self.pending_after = None
        self.seen_move = True

    def _turn(self, k: int, it: Item) -> None:
        if it.kind == "side" and it.extra.get("role") == "goal":
            self.goal_items.append(it)
            return
        side = it.side
        if it.kind == "around" and side is None:
            self.turns.append(TurnSpec(None, at_end=True))
            self.seen_move = True
            return
        if side is None:
            return
        if self.hall_open and self.turns and it.kind != "turn_nth" and not it.n:
            self.turns[-1].direction = ("left", "right")[side]
            self.hall_open = False
            return
        if self.sk.exit is None and it.kind != "turn_nth" and self._out_of_start(k):
            self.sk.exit = side      # "..., please? Go right out of the print room."
            return
        # the first side word before any movement is the exit's
        if not self.first_move_done and self.sk.exit is None and not self.seen_move and \
                it.kind != "turn_nth" and _is_exit_side(self.items, k, self.texts):
            self.sk.exit = side
            self.first_move_done = True
            return
        spec = TurnSpec(("left", "right")[side], nth=it.n if it.kind != "side" or it.n else None)
        if it.kind == "turn_nth":
            spec.nth = it.n
        if it.extra.get("at_end") or self.pending_end:
            spec.at_end = True
        if self.pending_after is not None and spec.nth is None:
            spec.after = self.pending_after
        self.turns.append(spec)
        self.pending_end = False
        self.pending_after = None
        self.seen_move = True
        self.first_move_done = True

    def _out_of_start(self, k: int) -> bool:
        """Whether side item ``k`` is said with "out of" the start, wherever it stands ("the
        first door after the canteen; go right out of the print room")."""
        items = self.items
        if k + 2 >= len(items) or items[k + 1].kind != "exit" or \
                items[k + 1].start - items[k].end > 0 or items[k + 2].kind != "name":
            return False
        return self.roles.get(k + 2) == "start" and items[k + 2].start - items[k + 1].end <= 2

    def _door(self, k: int, it: Item) -> None:
        self.hall_open = False
        if it.kind == "nth" and it.noun is None and it.side is not None and any(
                o.kind in ("nth", "next", "last", "count") and not o.negated
                for o in self.items[k + 1:]):
            it.noun = "corridor"      # "then the first right, and the third door"
        if it.kind == "nth" and it.noun == "corridor":
            self.turns.append(TurnSpec(("left", "right")[it.side] if it.side is not None
                                       else None, nth=it.n))
            self.seen_move = True
            return
        if it.kind == "next" and it.noun == "corridor" and k + 1 < len(self.items) and \
                self.items[k + 1].kind == "turn" and self.items[k + 1].start - it.end <= 1:
            return          # "at the next junction turn right": where the turn is
        self.goal_items.append(it)

    def _finish(self) -> Sketch:
        sk, goal, turns = self.sk, self.goal, self.turns
        if sk.exit is None:
            across = [g for g in self.goal_items if g.kind == "across"]
            if across and not turns and goal.nth is None and not goal.last and \
                    goal.anchor is None:
                sk.exit = ACROSS_EXIT
            elif len(turns) == 1 and turns[0].plain and \
                    turns[0].direction in (None, "straight") and \
                    goal.nth is None and not goal.last and goal.side is None:
                # "leave office 3 and cross the hall to the bathroom": the room across
                sk.exit = ACROSS_EXIT
                turns = []
        sk.turns = turns
        sk.goal = goal
        movement = any(it.kind in MOVEMENT and not it.extra.get("dropped") for it in self.items)
        if goal.rooms and not movement:
            sk.destination = True
        sk.unread = [self.texts[it.start] for it in self.items if it.kind in ("side",)
                     and it.extra.get("unplaced")]
        return sk


def overshoots(texts: list[str], start: int, end: int) -> bool:
    """Whether the place at ``texts[start:end]`` is said as where the walk has gone too far:
    "if you get to the toilet at the end you've gone a bit too far", "if you see registration
    you've overshot it"."""
    clause_start = start
    while clause_start > 0 and texts[clause_start - 1] not in (",", ".", ";", "!", "?"):
        clause_start -= 1
    if "if" not in texts[clause_start:start]:
        return False
    rest = texts[end:end + 12]
    return "overshot" in rest or "far" in rest and "too" in rest or \
        any(rest[j:j + 2] == ["gone", "past"] for j in range(len(rest)))


def it_gap(a: Item, b: Item) -> int:
    """How many words stand between item ``a`` and the later item ``b``."""
    return b.start - a.end


def _is_exit_side(items: list[Item], k: int, texts: list[str]) -> bool:
    """Whether side item ``k`` is the exit's: the first turn of the walk, said before any
    run, count or landmark (``exit and turn left``, ``take a right out of the door``,
    ``left out of office 3``)."""
    for it in items[:k]:
        if it.kind in ("end", "corner", "landmark", "relation", "count", "nth", "hall",
                       "next", "junction", "around") and not it.extra.get("dropped"):
            return False
        if it.kind == "corridor" and walked_to(texts, it.start):
            return False     # "go up to the main corridor and turn right": a run first
    return True
