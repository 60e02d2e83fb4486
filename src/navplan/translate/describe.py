"""A plan in words, step by step, for a person to check without reading behaviors:

    ool cf cf cf chs cf cf ior  ->  "Leave office 12 and turn left; pass two doors; cross the
    hall and go straight on; pass one door; office 9 is the first door on the right."

The one place the wording lives: the answers of every interface carry it (``Result.in_words``),
`navplan translate` and `show` print it, the page shows it.

On a layout map each corridor position is a slot with at most one door a side (its ``iol`` /
``ior`` edges), so the doors a run of ``cf`` passes can be counted, and a door entered is named
by its place among the doors on its side since the last turn ("the second door on the left").
On a graph map without geometry a corridor is one node, and the words say less.
"""
from __future__ import annotations

from ..core.domain import (ACROSS, DOOR_SIDES, ENTER_LEFT, ENTER_RIGHT, FOLLOW, HALL_BEHAVIORS,
                           NODE_KINDS, ROOM_KINDS, STRAIGHT, TURN_BEHAVIORS, TURNS, node_kind)
from ..maps.graph import place_kind
from ..maps.position import CorridorPosition, is_position

NUMBERS = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"]
ORDINALS = ["", "first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
            "ninth", "tenth"]
# The side each door or turn behavior goes to, in words, read from navplan.core.domain (doors: side
# 0 left, 1 right; turns: +1 a quarter turn to the left, -1 to the right, 0 straight on).
SIDE = {**{b: ("left", "right")[s] for b, s in DOOR_SIDES.items()},
        **{b: {1: "left", -1: "right"}[t] for b, t in TURNS.items() if t}}
HALL_EXIT = {b: f"leave it to the {SIDE[b]}" if b in SIDE else "go straight on"
             for b in HALL_BEHAVIORS}


def _number(n: int) -> str:
    return NUMBERS[n] if n < len(NUMBERS) else str(n)


def place_words(m, place: str) -> str:
    """How the words name one place: 'office 12' for O-12 (its kind and number; ``R-3: lab``
    is 'lab 3', as data/names.py reads it). An id whose prefix says no kind (``Q-7: kitchen``,
    ``lab-3b``) has no number a person would say, so it is named as the user named it: by a
    place of the map naming it (``places: {reception: Q-7}``), else 'the kitchen' where it is
    the map's only one of its kind, else by its id. Never 'unknown 7'."""
    prefix, dash, number = place.partition("-")
    kind = place_kind(m, place)
    if prefix in NODE_KINDS and number.isdigit():
        return f"{kind} {number}"
    words = _user_names(m).get(place)
    if words:
        return words
    if kind in ROOM_KINDS and _kind_counts(m).get(kind) == 1:
        return f"the {kind}"
    return place


def _user_names(m) -> dict[str, str]:
    """room -> the first place name of a layout map naming it (``places: {reception: Q-7}``)."""
    doc = getattr(m, "layout", None)
    out: dict[str, str] = {}
    for name, (target, slot) in (getattr(doc, "places", None) or {}).items():
        if slot is None:
            out.setdefault(target, name)
    return out


def _kind_counts(m) -> dict[str, int]:
    """kind -> how many rooms of the map are of it; kept with the map (maps do not change)."""
    counts = m.__dict__.get("_kind_counts")
    if counts is None:
        counts = {}
        for n in m.nodes:
            if not is_position(n):
                k = place_kind(m, n)
                counts[k] = counts.get(k, 0) + 1
        m.__dict__["_kind_counts"] = counts
    return counts


def _place(m, nodes) -> str:
    """'office 12' for O-12; 'office 3 or office 4' where a step may reach either."""
    return " or ".join(place_words(m, n) for n in sorted(nodes))


def _doors(m, frontier, side: str) -> int:
    """Doors on ``side`` at the corridor position ``frontier`` holds (0 unless it is one)."""
    if len(frontier) != 1:
        return 0
    node = next(iter(frontier))
    if not is_position(node):
        return 0
    return len(m.outgoing(node).get(ENTER_LEFT if side == "left" else ENTER_RIGHT, ()))


def _meeting(m, frontier) -> str | None:
    """"hall" or "intersection" where the corridor position ``frontier`` holds is a slot
    another corridor meets (its places name a corridor, or it has a turn or a hall's way
    out), else None."""
    if len(frontier) != 1:
        return None
    node = next(iter(frontier))
    position = CorridorPosition.parse(node)
    if position is None:
        return None
    ways = m.outgoing(node)
    if any(b in HALL_BEHAVIORS for b in ways):
        return "hall"
    if any(b in TURN_BEHAVIORS for b in ways) or \
            any(node_kind(p) == "corridor" for p in position.places):
        return "intersection"
    return None


def _run_in_words(m, reached) -> str:
    """A run of ``cf`` along a layout's corridor positions: the doors and intersections it
    passes (those at its last slot are where it stops), else where it stops."""
    doors = sum(_doors(m, f, s) for f in reached[:-1] for s in ("left", "right"))
    crossed = sum(_meeting(m, f) is not None for f in reached[:-1])
    said = []
    if doors:
        said.append(f"pass {_number(doors)} door{'s' if doors != 1 else ''}")
    if crossed:
        said.append(f"cross {_number(crossed)} intersection{'s' if crossed != 1 else ''}")
    if said:
        return " and ".join(said)
    end = _meeting(m, reached[-1])
    if end == "hall":
        return "go on to the hall"
    if end == "intersection":
        return "go on to the intersection"
    if any(_doors(m, reached[-1], s) for s in ("left", "right")):
        return "go on to the next door"
    return "go on along the corridor"


def describe_plan(m, start: str, behaviors) -> list[str]:
    """The plan's steps in words, one clause per move a person would name (a run of ``cf`` is
    one clause); where the plan cannot go on, the last clause says so."""
    walk = m.walk(start, list(behaviors))
    frontiers = walk.frontiers
    clauses: list[str] = []
    passed = {"left": 0, "right": 0}    # doors on each side since the last turn
    i = 0
    while i < len(behaviors):
        b = behaviors[i]
        if i + 1 >= len(frontiers):
            clauses.append(f"then '{b}' cannot be done from here: the map has no such way")
            break
        here, there = frontiers[i], frontiers[i + 1]
        if b in ("ool", "oor"):
            clauses.append(f"leave {_place(m, here)} and turn {SIDE[b]}")
            passed = {"left": 0, "right": 0}
        elif b == ACROSS:
            clauses.append(f"leave {_place(m, here)} and enter {_place(m, there)} across the corridor")
        elif b == FOLLOW:
            j = i
            while j < len(behaviors) and behaviors[j] == FOLLOW and j + 1 < len(frontiers):
                j += 1
            reached = frontiers[i + 1:j + 1]
            if all(len(f) == 1 and is_position(next(iter(f))) for f in reached):
                for f in reached:
                    for side in passed:
                        passed[side] += _doors(m, f, side)
                clauses.append(_run_in_words(m, reached))
            else:
                clauses.append("follow the corridor")
            i = j
            continue
        elif b in ("lt", "rt"):
            clauses.append(f"turn {SIDE[b]} into the next corridor")
            passed = {"left": 0, "right": 0}
        elif b == STRAIGHT:
            clauses.append("go straight through the intersection")
            passed = {"left": 0, "right": 0}
        elif b in HALL_EXIT:
            clauses.append(f"cross the hall and {HALL_EXIT[b]}")
            passed = {"left": 0, "right": 0}
        elif b in (ENTER_LEFT, ENTER_RIGHT):
            side = SIDE[b]
            k = passed[side]
            if 0 < k < len(ORDINALS):
                clauses.append(f"{_place(m, there)} is the {ORDINALS[k]} door on the {side}")
            else:
                clauses.append(f"enter {_place(m, there)} on the {side}")
        else:
            clauses.append(b)
        i += 1
    return clauses


def plan_in_words(m, start: str, behaviors) -> str:
    """:func:`describe_plan` as one sentence ('' for an empty plan)."""
    clauses = describe_plan(m, start, behaviors)
    if not clauses:
        return ""
    text = "; ".join(clauses)
    return text[0].upper() + text[1:] + "."


def clarify_question(m, start: str, plan, other) -> str:
    """The question to ask where two plans are close: which room, where they end in different
    places ("Do you mean office 6 or office 7?"), else which way, in words."""
    ends = []
    for behaviors in (plan, other):
        walk = m.walk(start, list(behaviors))
        ends.append({n.split(" ", 1)[0] for n in walk.end_nodes})   # a position: its corridor
    if all(len(e) == 1 for e in ends) and ends[0] != ends[1]:
        return f"Do you mean {_place(m, ends[0])} or {_place(m, ends[1])}?"
    first, second = plan_in_words(m, start, plan), plan_in_words(m, start, other)
    return f"Do you mean: {first[:-1]}? Or: {second[0].lower() + second[1:-1]}?"
