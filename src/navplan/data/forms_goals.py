"""The goal door of users' instructions (:mod:`navplan.data.forms`): each form the walk's last
door can be said in, with its words and what they mean: the next door, the Nth, N doors passed
and the next, the last, the one at the end, counted from a landmark or at one, counted from a
named room on the same side, and the room named.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

from .counting import LayoutWalk, Stretch, doors_on, goal_count
from .floorplan import Floor
from .forms_clauses import SIDES, Say, cardinal_word, ordinal_word
from .forms_floors import USER_LANDMARKS, RoomNames, at_end
from .landmarks import landmark_key
from ..core.domain import DOOR_SIDES

# form -> (its words, what they mean: Meant's fields)
Options = dict[str, tuple[Say, dict]]


@dataclass
class GoalDoor:
    """The walk's last door as its words see it: on side ``side`` (``s``, ``S``: its word and
    letter) of the last stretch, at slot ``g``, the ``n``th counted there."""
    w: LayoutWalk
    st: Stretch
    side: int
    cs: int                # the corridor's side the door is on (LayoutWalk.travel_side)
    goal: str
    g: int
    n: int
    digits: bool

    @property
    def s(self) -> str:
        return SIDES[self.side]

    @property
    def S(self) -> str:
        return self.s[0].upper()


def goal_options(w: LayoutWalk, floor: Floor, names: RoomNames, rng: random.Random,
                 digits: bool) -> Options:
    """Each goal form the walk's last door can be said in: its words and what they mean."""
    st = w.stretches()[-1]
    side = DOOR_SIDES[w.behaviors[-1]]
    counted = goal_count(w)
    out: Options = {}
    if counted is None or counted[0] < 1:
        return out
    d = GoalDoor(w, st, side, w.travel_side(st, side), w.states[-1], st.slots[-1], counted[0],
                 digits)
    _counted_options(d, out)
    _last_and_end_options(d, floor, out)
    _landmark_options(d, floor, rng, out)
    _room_anchor_options(d, floor, names, rng, out)
    _named_goal_option(d, names, rng, out)
    return out


def _counted_options(d: GoalDoor, out: Options) -> None:
    """The next door, the Nth (to the tenth), N doors passed and the next."""
    n, s, S, side, digits = d.n, d.s, d.S, d.side, d.digits
    dig = ("digits",) if digits else ()
    o, od = ordinal_word(n, digits), ordinal_word(n, True)
    if n == 1:
        out["next"] = (Say(("next",), [
            f"go into the next door on your {s}", f"the next door on the {s}",
            f"enter the first door on your {s}", f"it's the first door on the {s}",
            f"take the first door on your {s}", f"the first room on your {s}"],
            [f"next door {S}", f"1st {S}", f"first door {s}"],
            [f"enter in the next door of {s} side", f"the first door in {s} is the room"]),
            dict(side=side, nth=1))
    elif n <= 10:
        form = "ordinal" if n <= 3 else "ordinal-high"
        out[form] = (Say((form,) + dig, [
            f"the {o} door on your {s}", f"go into the {o} door on the {s}",
            f"enter the {o} room on your {s}", f"it's the {o} door on your {s}",
            f"take the {o} door on the {s}", f"your room is the {o} on the {s}"],
            [f"{od} {S}", f"{od} door {S}", f"{o} {s}"],
            [f"enter to the {o} door of {s} side", f"the room is the {o} door in {s}",
             f"you go in the {o} door of {s} hand"]),
            dict(side=side, nth=n))
        c = cardinal_word(n - 1, digits)
        doors = "door" if n == 2 else "doors"
        out["door-count"] = (Say(("door-count",) + dig, [
            f"pass {c} {doors} on your {s} and go into the next one",
            f"go past {c} {doors} on the {s}, it's the {o}",
            f"walk past {c} {doors} on your {s} and enter the next",
            f"skip {c} {doors} on the {s} and take the next one",
            f"count {c} {doors} on your {s} and go into the next one"],
            [f"pass {cardinal_word(n - 1, True)} {S}, next one", f"skip {c} {S}, then in"],
            [f"you pass {c} {doors} in {s} side and you enter in the next",
             f"after {c} {doors} of {s} is the room"]),
            dict(side=side, nth=n))


def _last_and_end_options(d: GoalDoor, floor: Floor, out: Options) -> None:
    """The last door on its side (where it is not the first), the door at the corridor's end."""
    st, g, cs, n, s, S, side = d.st, d.g, d.cs, d.n, d.s, d.S, d.side
    cor = floor.layout.corridors[st.corridor]
    up = cor.direction == st.heading
    ahead = range(g + 1, cor.length + 1) if up else range(g - 1, -1, -1)
    last = not any(doors_on(floor.layout, st.corridor, x, cs) for x in ahead)
    if last and n >= 2:
        out["last"] = (Say(("last",), [
            f"the last door on your {s}", f"go into the last room on the {s}",
            f"all the way down, the last door on your {s}", f"take the very last door on the {s}",
            f"it's the last one on your {s}"],
            [f"last {S}", f"last door {S}"],
            [f"the last door in the {s} side", f"enter to the last room of {s}"]),
            dict(side=side, last=True))
    if at_end(floor, st, g) and len(st.slots) > 1:
        out["end"] = (Say(("end",), [
            f"at the end of the corridor, the door on your {s}", f"go to the end, it's on your {s}",
            f"the room at the end on the {s}", f"walk to the end and go in on the {s}",
            f"at the end, enter the door on the {s}"],
            [f"end, {S}", f"end of hall {S}"],
            [f"go until the end, the door is in {s}", f"in the end of corridor enter in {s}"]),
            dict(side=side, at_end=True))


def _landmark_options(d: GoalDoor, floor: Floor, rng: random.Random, out: Options) -> None:
    """Counted from a landmark, or at one (each landmark is on the floor once)."""
    st, g, cs, s, S, side, digits = d.st, d.g, d.cs, d.s, d.S, d.side, d.digits
    dig = ("digits",) if digits else ()
    for i, x in enumerate(st.slots):
        lm = floor.landmarks.get((st.corridor, x))
        if not lm:
            continue
        word = rng.choice(USER_LANDMARKS.get(lm[0], (lm[0],)))
        key = landmark_key(lm[0])
        if x == g:
            out["landmark-by"] = (Say(("landmark-by",), [
                f"the door on your {s} by the {word}", f"the room on your {s} next to the {word}",
                f"go into the door by the {word}, on your {s}",
                f"it's on the {s}, right at the {word}"],
                [f"door by {word} {S}", f"{word}, {S}"],
                [f"the door near of the {word} in {s} side", f"enter in {s} where is the {word}"]),
                dict(side=side, relation="at", landmark=key))
            continue
        k = sum(len(doors_on(floor.layout, st.corridor, y, cs)) for y in st.slots[i + 1:])
        if 1 <= k <= 3:
            ok = ordinal_word(k, digits)
            plain = [f"the {ok} door on your {s} after the {word}",
                     f"the {ok} door past the {word} on the {s}",
                     f"after the {word}, take the {ok} door on your {s}"]
            if k == 1:
                plain += [f"the first door after the {word} on your {s}",
                          f"right after the {word}, the door on your {s}"]
            out["landmark-after"] = (Say(("landmark-after",) + (dig if k > 1 else ()), plain,
                                         [f"past {word}, {ordinal_word(k, True)} {S}",
                                          f"{word} then {ordinal_word(k, True)} {S}"],
                                         [f"after the {word} is the {ok} door of {s}",
                                          f"you pass the {word} and enter the {ok} in {s}"]),
                                     dict(side=side, nth=k, relation="after", landmark=key))


def _room_anchor_options(d: GoalDoor, floor: Floor, names: RoomNames, rng: random.Random,
                         out: Options) -> None:
    """Counted from a named room on the same side."""
    w, st, cs, goal, s, S, side, digits = d.w, d.st, d.cs, d.goal, d.s, d.S, d.side, d.digits
    dig = ("digits",) if digits else ()
    for i, x in enumerate(st.slots[:-1]):
        for room in doors_on(floor.layout, st.corridor, x, cs):
            if room in (w.states[0], goal) or (i == 0 and st.after_room):
                continue
            k = sum(len(doors_on(floor.layout, st.corridor, y, cs)) for y in st.slots[i + 1:])
            if not 1 <= k <= 3:
                continue
            said, _ = names.say(room, rng)
            ok = ordinal_word(k, digits)
            c = cardinal_word(k, digits)
            # the side is always said: "the next door after the kitchen" could be either
            plain = [f"the {ok} door on your {s} after {said}",
                     f"the {ok} door after {said}, on the same side",
                     f"after {said}, the {ok} door on the {s}"]
            plain += [f"the door right after {said} on your {s}",
                      f"the next door on the {s} after {said}"] if k == 1 \
                else [f"{c} doors past {said} on your {s}", f"{c} doors down from {said} on the {s}"]
            out["room-anchor"] = (Say(("room-anchor",) + (dig if k > 1 else ()), plain,
                                      [f"{ordinal_word(k, True)} {S} after {said}",
                                       f"{said} +{k} {S}"],
                                      [f"the {ok} door after of {said} in {s} side",
                                       f"after {said} you count {c} door in {s} and enter"]),
                                  dict(side=side, nth=k, relation="after", anchor_room=room))


def _named_goal_option(d: GoalDoor, names: RoomNames, rng: random.Random, out: Options) -> None:
    """The room named (its id or name); the side is said in most wordings."""
    goal, s, S = d.goal, d.s, d.S
    said, place = names.say(goal, rng)
    forms = ("named-goal",) + (("place-name",) if place else ())
    out["named-goal"] = (Say(forms, [
        f"go into {said}", f"{said} is on your {s}", f"enter {said} on the {s}",
        f"you'll find {said} on your {s}", f"it's {said}, on your {s}",
        f"{said} will be on the {s}"],
        [f"{said} {S}", f"{said}"],
        [f"you enter to {said} in {s} side", f"{said} is there in the {s}"]),
        dict(rooms=frozenset({goal})))       # the side is not always said
