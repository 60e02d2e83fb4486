"""The goal door of a route sketch, from the items that say a door: its side, its count (the
Nth, the last, the one after a door taken back, N doors passed and the next), the anchor it is
counted from or stands by ("after the printer", "opposite room 712"), "on the same side", and
"at the end".
"""
from __future__ import annotations

from .clauses import clause_numbers, says_same_side, says_the_one_after
from .items import Item
from .sketch import Anchor, DoorSpec


def goal_door(goal_items: list[Item], items: list[Item], goal: DoorSpec, texts: list[str],
              turns: list, start: str | None = None) -> None:
    """Which door: the last count or door item after the last turn, with its side, its
    count and the anchor it is counted from (filled into ``goal``), on a walk from
    ``start``."""
    _goal_side(goal_items, items, goal)
    counted = [g for g in goal_items if g.kind in ("nth", "next", "last", "count")]
    taken_back = [g for g in items if g.negated and g.kind in ("nth", "next")]
    if taken_back and not [g for g in counted if g.kind != "next"] and \
            says_the_one_after(texts, taken_back[-1].end):
        _after_the_one_taken_back(taken_back[-1], items, goal, texts)
    elif counted:
        confirmed = _ordinal_the_last_confirms(counted, texts)
        _counted_door(confirmed or counted[-1], items, goal, texts)
        if confirmed is not None:
            goal.last = True
    else:
        _door_by_its_anchor(goal_items, items, goal, texts, start)
    _side_from_the_anchor(goal, texts)
    ends = [g for g in goal_items if g.kind in ("end", "corner")
            and g.extra.get("pos") == len(turns)]
    if ends and not goal.last and goal.nth is None and ends[-1].kind == "end":
        goal.at_end = True


def _goal_side(goal_items: list[Item], items: list[Item], goal: DoorSpec) -> None:
    """The side of the goal door: the last side word said with a door item, or a bare side
    said after the last turn."""
    for g in reversed(goal_items):
        if g.kind in ("nth", "next", "last", "count", "door", "enter", "side", "name") and \
                g.side is not None:
            goal.side = g.side
            return
    # "not the 1st door on R - the 2nd": the side of a door taken back still holds
    for g in reversed(items):
        if g.negated and g.kind in ("nth", "next", "door") and g.side is not None:
            goal.side = g.side
            return


def _ordinal_the_last_confirms(counted: list[Item], texts: list[str]) -> Item | None:
    """"the second door on the right after the lab, the last one at the end": a "last" said
    in a clause after an ordinal describes that door; the ordinal (returned) still counts."""
    last = counted[-1]
    if last.kind != "last" or last.n or len(counted) < 2:
        return None
    nth = counted[-2]
    clause = clause_numbers(texts)
    if nth.kind != "nth" or not nth.n or nth.n < 1 or clause[nth.start] == clause[last.start]:
        return None
    return nth


def _after_the_one_taken_back(g: Item, items: list[Item], goal: DoorSpec,
                              texts: list[str]) -> None:
    """"don't take the first door on your left, take the one after (that)"."""
    goal.nth = (g.n if g.kind == "nth" and g.n else 1) + 1
    if goal.side is None:
        goal.side = g.side
    anchor = anchor_near(items, items.index(g), texts)
    if anchor is not None:
        goal.relation, goal.anchor = "after", anchor


def _counted_door(g: Item, items: list[Item], goal: DoorSpec, texts: list[str]) -> None:
    """The door the last count says: the Nth, the last (or the one N before it), the one after
    N doors passed, the next one; counted from the anchor said with the count."""
    idx = items.index(g)
    anchor = anchor_near(items, idx, texts)
    if g.kind == "last":
        goal.last = True
        if g.n:
            goal.nth = -g.n          # from the last: -1 the one before it
    elif g.kind == "count":
        goal.nth = (g.n or 0) + 1
        nxt = [h for h in items[idx + 1:] if h.kind in ("nth", "next")]
        if nxt and nxt[0].kind == "nth" and not nxt[0].extra.get("counted"):
            goal.nth = nxt[0].n
        if g.side is not None and goal.side is None:
            goal.side = g.side
    elif g.kind == "next":
        anchor = _next_door(items, idx, goal, texts, anchor)
    else:
        goal.nth = g.n
    if anchor is not None and not goal.last:
        goal.relation, goal.anchor = "after", anchor
    elif anchor is not None and goal.last:
        goal.relation, goal.anchor = "before", anchor


def _next_door(items: list[Item], idx: int, goal: DoorSpec, texts: list[str],
               anchor: Anchor | None) -> Anchor | None:
    """"the next door" (item ``idx``): one past the doors counted before it, or the first;
    returns the anchor it is counted from."""
    prev_count = [h for h in items[:idx] if h.kind == "count" or (
        h.kind == "nth" and h.extra.get("counted"))]
    if prev_count:
        # "pass the kitchen, then two more doors, and take the next one": counted from what
        # the count is counted from
        goal.nth = (prev_count[-1].n or 0) + 1
        c = items.index(prev_count[-1])
        anchor = anchor_near(items, c, texts) or last_anchor_before(items, c, texts)
        if goal.side is None and prev_count[-1].side is not None:
            goal.side = prev_count[-1].side
    else:
        goal.nth = 1
        if anchor is None:
            anchor = last_anchor_before(items, idx, texts, goal.rooms)
    return anchor


def _door_by_its_anchor(goal_items: list[Item], items: list[Item], goal: DoorSpec,
                        texts: list[str], start: str | None = None) -> None:
    """No count: "the door by the plant", "just before the fire extinguisher", "across from
    X", the relation said last before the last turn."""
    for g in reversed(items):
        if g.kind == "relation" and g.anchor is not None and g.relation in (
                "at", "before") and not g.negated:
            goal.relation, goal.anchor = g.relation, g.anchor
            if goal.side is None and g.side is not None:
                goal.side = g.side        # "the one right before reception on your right"
            break
        if g.kind == "relation" and g.anchor is not None and g.relation == "after" \
                and not g.negated and goal_items and any(
                    d.kind in ("door", "enter", "name") and d.start < g.start
                    and g.start - d.end <= 5 for d in goal_items):
            # "the office right after it", "the door on your right after the kitchen":
            # the first door past it
            goal.nth, goal.relation, goal.anchor = 1, "after", g.anchor
            break
        if g.kind == "across" and not g.negated:
            a = g.anchor or anchor_after(items, items.index(g), texts)
            if a is not None and (start in a.rooms or texts[g.end:g.end + 1] in (
                    ["to"], ["into"], [","])):
                # across from where the walk starts, or across *to* a place ("go straight
                # across to the toilets", "straight across, 401"): the room across is the
                # goal, named where the words name it
                if start not in a.rooms and not goal.rooms:
                    goal.rooms = a.rooms
            elif a is not None:
                goal.relation, goal.anchor = "across", a
            break
        if g.kind in ("turn", "turn_nth", "hall"):
            break


def _side_from_the_anchor(goal: DoorSpec, texts: list[str]) -> None:
    if goal.anchor is not None and says_same_side(texts):
        goal.same_side = True                 # "the next door after it on the same side"
        if goal.anchor.side is not None:
            goal.side = goal.anchor.side
    elif goal.side is None and goal.anchor is not None and goal.anchor.side is not None \
            and not goal.anchor.corridor and goal.relation in ("before", "at"):
        # "the one right before reception on your right": the side said with the place
        # the door is beside is the door's (a side corridor's side is not)
        goal.side = goal.anchor.side


# ------------------------------------------------------------------ the anchor of a count

def anchor_near(items, idx, texts) -> Anchor | None:
    """The anchor a count is counted from: ``the first door after the printer``, ``after
    the fridge, the next door``, ``two doors past the lifts``."""
    clause = clause_numbers(texts)
    for it in items[idx + 1:idx + 3]:
        if clause[it.start] != clause[items[idx].start] and items[idx].kind == "nth":
            break      # "the 4th door on your left, just past the tank": where it is
        if it.kind == "relation" and it.relation == "after" and it.anchor is not None:
            return it.anchor
        if it.kind == "relation" and it.relation == "before" and it.anchor is not None:
            return it.anchor
        if it.kind in ("turn", "nth", "hall", "exit"):
            break
    # "after the plant, count the doors on your left: the second one": the words that say
    # what to count stand between the anchor and the count, and are no part of the route
    before = [it for it in items[:idx] if not (it.kind in ("door", "side") and any(
        w in ("count", "counting") for w in texts[max(0, it.start - 5):it.start]))]
    for it in reversed(before[-3:]):
        if it.kind == "relation" and it.relation == "after" and it.anchor is not None:
            return it.anchor
        if it.kind in ("turn", "turn_nth", "hall", "side", "nth", "count"):
            break
    return None


def last_anchor_before(items, idx, texts, goal_rooms=frozenset()) -> Anchor | None:
    """"pass the kitchen and take the next door": the anchor passed just before (not the
    goal itself: "past the hallway; office 624 is the next door")."""
    for it in reversed(items[:idx]):
        if it.kind == "name" and goal_rooms and it.extra["rooms"] == goal_rooms:
            continue
        if it.kind in ("turn", "turn_nth", "hall", "exit", "side"):
            return None
        if it.kind == "relation" and it.relation == "after" and it.anchor is not None:
            return it.anchor
        if it.kind in ("landmark",):
            return it.anchor
        if it.kind == "name" and it.extra["rooms"]:
            return Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"])
    return None


def anchor_after(items, idx, texts) -> Anchor | None:
    for it in items[idx + 1:idx + 3]:
        if it.kind == "landmark":
            return it.anchor
        if it.kind == "name":
            return Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"],
                          kind=it.extra["kind"] if not it.extra["rooms"] else None)
    return None

