"""Instructions in the forms and registers people use, on generated complete floors.

The dataset's writers almost never count doors ("pass three doors and take the next one"),
rarely go past the third ordinal, seldom count from a landmark or a named room, seldom count
side corridors, and never only name a place ("take me to the library"). A user says all of
these. This module makes walks with exact gold plans on generated buildings
(:func:`navplan.data.generate.building`, with longer corridors, landmarks of users' floors and
rooms named by words) and says each in one of these *forms*, in one of these *registers*.

Forms (an example records every form its words use, :data:`FORMS`):

- the goal door: ``ordinal`` ("the second door on your left"), ``ordinal-high`` (the fourth to
  the tenth), ``door-count`` ("pass three doors on your left and go into the next one"),
  ``next`` ("the next door on the right"), ``last`` ("the last door on the left"), ``end``
  ("at the end, the door on your right"), ``landmark-after`` ("the first door after the
  copier"), ``landmark-by`` ("the door by the water cooler"), ``room-anchor`` ("two doors
  past the kitchen"), ``named-goal`` (the room's id or name: "office 12", "the library");
- the way there: ``exit``, ``across`` (the room straight across), ``turn``, ``counted-turn``
  ("take the second corridor on your right"), ``pass-corridor`` ("walk past the corridor on
  your left"), ``straight`` (straight through a junction), ``hall`` (crossing a hall);
- ``goal-only`` ("take me to the library", "where is room 12?", "kitchen please"): the gold is
  the one shortest plan there (walks with two shortest plans are not said so);
- ``place-name`` (a room named by a word), ``digits`` (numbers written as digits: "3rd",
  "pass 2 doors").

Registers (:data:`REGISTERS`), one per example, on top of any form: ``plain``, ``terse``
("out L, 3rd R"), ``polite``, ``lowercase``, ``typos`` (a letter dropped, swapped or doubled
in a few words), ``long`` (several sentences), ``spoken`` (fillers, restarts, no
punctuation) and ``non-native`` ("you go out from the office and turn to right side").

The gold plans follow data/floors/README.md's conventions: one ``cf`` per slot moved; only
doors on the said side count; after leaving a room the door straight across is not counted,
after a turn or a hall crossing the door at the new corridor's first slot is
(:func:`navplan.data.counting.goal_count`); "the first door after the copier" is the first door
on that side past the landmark's slot, "the door by the copier" the door at its slot. A turn
is located only where the words single it out: "take the second left" counts the corridors
leaving that side after the run's first slot, and is said only where none leaves that side at
the first slot (where "the first" would be read two ways).

:func:`form_examples` is the seeded stream; each :class:`FormExample` holds the
:class:`navplan.data.dataset.Example`, its forms, its register and what its words mean
(:class:`Meant`, what a reader of the words should get back: ``scripts/generator_readback.py``
compares the route reader's sketch with it).
"""
from __future__ import annotations

import random
import re
from collections import deque
from dataclasses import dataclass, field
from typing import Iterator

from ..domain import (ACROSS, BARE_KINDS, DOOR_EXITS, DOOR_SIDES, HALL_BEHAVIORS, STRAIGHT,
                      KIND_WORDS, TURN_LEFT, TURNS, node_kind)
from ..maps.graph import Map
from ..maps.layoutdoc import LayoutDoc, layout_map
from .counting import ORDINAL_WORDS, LayoutWalk, Stretch, doors_on, goal_count, walk_layout
from .dataset import Example
from .floorplan import Floor
from .generate import MAX_BEHAVIORS, Settings, building, shortest_plans
from .landmarks import landmark_key
from .tokenize import tokenize

GOAL_FORMS = ("ordinal", "ordinal-high", "door-count", "next", "last", "end", "landmark-after",
              "landmark-by", "room-anchor", "named-goal", "goal-only")
ROUTE_FORMS = ("exit", "across", "turn", "counted-turn", "pass-corridor", "straight", "hall")
FORMS = GOAL_FORMS + ROUTE_FORMS + ("place-name", "digits")
REGISTERS = ("plain", "terse", "polite", "lowercase", "typos", "long", "spoken", "non-native")
# how often each form is aimed at (the rarer a form on the floors, the more it is tried
# for); where a few walks cannot say the aimed form, one says the forms it can
AIM_WEIGHTS = {"ordinal": 2, "ordinal-high": 2, "door-count": 2, "next": 1, "last": 1.5,
               "end": 1, "landmark-after": 1.5, "landmark-by": 1, "room-anchor": 1.5,
               "named-goal": 1.5, "goal-only": 1.5, "across": 0.4, "counted-turn": 1.5,
               "pass-corridor": 1, "straight": 0.7, "hall": 0.7}
TRIES = 24            # walks tried for an aimed form

# Corridors long enough for a tenth door; more landmarks, some rooms named by words.
FORM_SETTINGS = Settings(corridors=(2, 6), length=(3, 11), landmark=0.2)
PLACE_SHARE = 0.3
# landmark a map holds -> what people call it (every phrase holds the map's word, so a reader
# matches it by its own words)
USER_LANDMARKS = {
    "copier": ("copier", "copier"), "cooler": ("water cooler", "cooler"),
    "fountain": ("water fountain", "drinking fountain"), "elevator": ("elevator", "elevators"),
    "stairs": ("stairs", "stairs"), "vending": ("vending machine", "vending area"),
    "extinguisher": ("fire extinguisher", "extinguisher"), "printer": ("printer", "printers"),
    "window": ("window", "big window"), "sofa": ("sofa", "couch"), "clock": ("clock", "clock"),
    "plant": ("plant", "big plant"), "bench": ("bench", "bench"), "piano": ("piano", "piano"),
    "statue": ("statue", "statue"), "aquarium": ("aquarium", "big aquarium"),
    "tv": ("tv", "television"), "fridge": ("fridge", "fridge"), "lockers": ("lockers", "lockers"),
    "noticeboard": ("noticeboard", "noticeboard"),
}
PLACE_NAMES = ("library", "reception", "mail room", "copy room", "server room",
               "conference room", "lounge", "break room", "storage room", "archive",
               "meeting room", "staff room", "cafeteria", "gym", "studio", "workshop",
               "nurse's office", "print shop", "front desk", "music room")
SIDES = ("left", "right")
# words of domain.KIND_WORDS that a person asking the way seldom names a room by
ODD_NAMES = frozenset({"lobby", "lavatory", "wc", "kitchens", "bathrooms", "labs", "restrooms"})
WAYS = {1: "left", -1: "right", 0: "straight"}     # a turn's quarter turns (domain.TURNS)
CARDINALS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
             "ten")


@dataclass
class Meant:
    """What the words of an instruction mean, as a reader should get it back: the exit's
    side (0 left, 1 right, "across", None unsaid); each turn said, in order, as
    (direction, hall, nth opening or None, at the end); the goal door."""
    exit: int | str | None = None
    turns: list[tuple[str, bool, int | None, bool]] = field(default_factory=list)
    # the turns that are a junction passed straight (cf): read as "straight" or as nothing
    optional_turns: set[int] = field(default_factory=set)
    side: int | None = None
    nth: int | None = None
    last: bool = False
    at_end: bool = False
    relation: str | None = None          # "after" / "at" an anchor
    landmark: str | None = None          # the anchor landmark's key (landmark_key)
    anchor_room: str | None = None
    rooms: frozenset[str] = frozenset()  # the goal named
    destination: bool = False            # a goal-only request


@dataclass
class FormExample:
    example: Example
    forms: tuple[str, ...]
    register: str
    meant: Meant


# ------------------------------------------------------------------------------- floors

def form_floor(rng: random.Random, known=(), settings: Settings = FORM_SETTINGS,
               name: str = "forms") -> tuple[Floor, Map]:
    """A generated building with users' landmarks (each at most once, so it singles a slot
    out) and some rooms named by words; its Map carries its layout document (the names)."""
    floor = building(rng, known, settings, name=name)
    slots = sorted(floor.landmarks)
    keys = rng.sample(sorted(USER_LANDMARKS), min(len(slots), len(USER_LANDMARKS)))
    floor.landmarks = {slot: (key,) for slot, key in zip(slots, keys)}
    rooms = sorted(floor.layout.rooms)
    named = rng.sample(rooms, min(len(PLACE_NAMES), round(PLACE_SHARE * len(rooms))))
    places = {pname: (room, None) for pname, room in
              zip(rng.sample(PLACE_NAMES, len(named)), named)}
    doc = LayoutDoc(floor.layout, dict(floor.kinds), dict(floor.landmarks), places=places)
    m = layout_map(doc)
    m.layout = doc
    return floor, m


class RoomNames:
    """The words that single each room of a floor out: its place name, its kind where no other
    room has it ("the kitchen"), its kind and number ("office 12")."""

    def __init__(self, floor: Floor, m: Map):
        self.place = {room: pname for pname, (room, _) in m.layout.places.items()}
        kinds: dict[str, list[str]] = {}
        for room, kind in floor.kinds.items():
            kinds.setdefault(kind, []).append(room)
        self.only_of_kind = {rooms[0]: kind for kind, rooms in kinds.items()
                             if len(rooms) == 1 and kind in BARE_KINDS}
        self.kind = dict(floor.kinds)

    def say(self, room: str, rng: random.Random) -> tuple[str, bool]:
        """(words naming the room, whether they are a place name)."""
        options = []
        if room in self.place:
            options += [(f"the {self.place[room]}", True)] * 3
        if room in self.only_of_kind:
            kind = self.only_of_kind[room]
            words = sorted(w for w, k in KIND_WORDS.items() if k == kind and w not in ODD_NAMES)
            options += [(f"the {rng.choice(words)}", False)] * 2
        kind = self.kind.get(room) or node_kind(room)
        number = room.split("-", 1)[1]
        form = rng.choice(("{k} {n}", "{k} {n}", "{K} {n}", "{k}-{n}", "{k} #{n}",
                           "{k} number {n}"))
        options.append((form.format(k=kind, K=kind.capitalize(), n=number), False))
        return rng.choice(options)


# -------------------------------------------------------------------------------- words

def _ordinal(n: int, digits: bool) -> str:
    if digits or n > len(ORDINAL_WORDS):
        suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
        return f"{n}{suffix}"
    return ORDINAL_WORDS[n - 1]


def _cardinal(n: int, digits: bool) -> str:
    return str(n) if digits or n >= len(CARDINALS) else CARDINALS[n]


class Say:
    """One clause's wordings, by register: ``plain`` (what the polite, lowercase, typos, long
    and spoken registers are made from), ``terse`` and ``non-native``."""

    def __init__(self, forms=(), plain=(), terse=(), nonnative=()):
        self.forms = tuple(forms)
        self.plain, self.terse, self.nonnative = list(plain), list(terse), list(nonnative)

    def pick(self, register: str, rng: random.Random) -> str:
        pool = self.terse if register == "terse" else \
            self.nonnative if register == "non-native" else self.plain
        return rng.choice(pool or self.plain)


# -------------------------------------------------------------------------- what is where

def _left_of(heading: int, side: int) -> int:
    """The heading that points to ``side`` (0 left, 1 right) of ``heading``."""
    return (heading + (1 if side == 0 else 3)) % 4


def _opens(floor: Floor, st: Stretch, slot: int, side: int) -> bool:
    return _left_of(st.heading, side) in floor.ways_out(st.corridor, slot)


def _at_end(floor: Floor, st: Stretch, slot: int) -> bool:
    """The slot is the corridor's end ahead, and nothing goes on straight from it."""
    cor = floor.layout.corridors[st.corridor]
    end = cor.length if cor.direction == st.heading else 0
    return slot == end and st.heading not in floor.ways_out(st.corridor, slot)


def _junction(floor: Floor, st: Stretch, slot: int) -> bool:
    return _opens(floor, st, slot, 0) or _opens(floor, st, slot, 1)


# --------------------------------------------------------------------------- the clauses

def _exit_clause(w: LayoutWalk, names: RoomNames, rng: random.Random, meant: Meant) -> Say:
    b = w.behaviors[0]
    start = w.states[0]
    said, _ = names.say(start, rng)
    kind = names.kind.get(start, "room")
    if b == ACROSS:
        meant.exit = "across"
        return Say(("across",), [
            "go into the room straight across", "enter the room opposite",
            f"cross the corridor from {said} into the room in front of you",
            "the room right across the hall", f"leave {said} and go into the room across"],
            ["across", "straight across", "room opposite"],
            ["you go in the room of in front", "enter to the room in the other side",
             f"from the {kind} go to the room in front"])
    side = DOOR_EXITS[b]
    meant.exit = side
    s = SIDES[side]
    return Say(("exit",), [
        f"exit and turn {s}", f"go out and turn {s}", f"leave {said} and go {s}",
        f"step out of {said}, turn {s}", f"come out of the room and head {s}",
        f"turn {s} out of the door", f"go out the door and make a {s}",
        f"get out of {said}, turn {s}", f"exit {said} to the {s}"],
        [f"out {s[0].upper()}", f"exit {s}", f"{s[0].upper()} out of {said}", f"out, {s}"],
        [f"you go out from the {kind} and turn to {s} side", f"go outside of room and go to {s}",
         f"exit from {said} and take {s} direction", f"when you go out you turn in {s}"])


def _turn_clause(floor: Floor, st: Stretch, b: str, rng: random.Random, digits: bool,
                 meant: Meant) -> list[Say] | None:
    """The words for the turn or hall crossing that ends ``st`` (and for the junctions passed
    on the way to it), or None where no words single it out."""
    at = st.slots[-1]
    out: list[Say] = []
    if b in HALL_BEHAVIORS:
        way = WAYS[TURNS[b]]
        meant.turns.append((way, True, None, False))
        if way == "straight":
            return out + [Say(("hall",), [
                "cross the hall and go straight on", "go straight across the lobby",
                "go through the hall and keep straight", "walk straight through the hall",
                "cross the lobby and carry on straight"],
                ["hall, straight", "straight thru hall", "across the hall"],
                ["cross the hall and go in straight", "pass the hall in straight line"])]
        return out + [Say(("hall",), [
            f"cross the hall and take the exit on your {way}", f"go through the lobby and turn {way}",
            f"at the hall, go {way}", f"cross the hall and leave it to the {way}",
            f"go into the hall and take the corridor on the {way}"],
            [f"hall, {way[0].upper()}", f"hall then {way}", f"thru hall {way}"],
            [f"cross the hall and go out to {way}", f"in the hall you take the {way} side"])]
    first_junction = [s for s in st.slots[1:-1] if _junction(floor, st, s)]
    if b == STRAIGHT:
        if first_junction:
            return None               # "the intersection" would be read at the first one
        meant.turns.append(("straight", False, None, False))
        return [Say(("straight",), [
            "go straight through the intersection", "keep straight at the crossing",
            "continue straight across the junction", "go straight on at the intersection",
            "cross the intersection and keep going"],
            # ("straight" alone would read as "go on", not as through a junction)
            ["straight at the crossing", "straight thru junction", "straight at intersection"],
            ["go straight in the crossing", "in the intersection you continue straight"])]
    side = 0 if b == TURN_LEFT else 1
    s = SIDES[side]
    S = s[0].upper()
    passed = [x for x in st.slots[1:-1] if _opens(floor, st, x, side)]
    k = len(passed) + 1
    end = _at_end(floor, st, at)
    immediate = len(st.slots) == 1
    entry_opens = _opens(floor, st, st.slots[0], side) and not immediate and \
        st.entry in DOOR_EXITS
    if entry_opens and not end:
        return None                   # "the first left" would be read two ways
    other = [x for x in st.slots[1:-1] if _opens(floor, st, x, 1 - side)]
    if len(other) == 1 and not passed and rng.random() < 0.5:
        o = SIDES[1 - side]
        meant.optional_turns.add(len(meant.turns))
        meant.turns.append(("straight", False, None, False))
        out.append(Say(("pass-corridor", "straight"), [
            f"walk past the corridor on your {o}", f"go past the hallway on your {o}",
            f"ignore the corridor on your {o}", f"keep straight past the corridor on the {o}",
            "go straight through the junction"],
            [f"past the {o} corridor", "straight at the junction", f"skip the {o} corridor"],
            [f"you pass the corridor of {o} side", f"don't turn in the {o} corridor, go straight"]))
    if immediate:
        meant.turns.append((s, False, None, False))
        return out + [Say(("turn",), [
            f"turn {s} right away", f"make an immediate {s}", f"turn {s} straight away",
            f"immediately turn {s}"], [f"{S} right away", f"immediate {S}"],
            [f"turn to {s} immediately", f"directly you turn {s}"])]
    if end and (entry_opens or k > 1 and rng.random() < 0.5):
        meant.turns.append((s, False, None, True))
        return out + [Say(("turn",), [
            f"at the end turn {s}", f"turn {s} at the end of the corridor",
            f"go to the end and turn {s}", f"walk all the way down and make a {s}",
            f"at the end of the hallway go {s}"],
            [f"end, {S}", f"{S} at end", f"to the end then {s}"],
            [f"you walk until the end and turn to {s}", f"in the end of corridor go to {s} side"])]
    if k == 1:
        said_end = end and rng.random() < 0.5
        meant.turns.append((s, False, None, said_end))
        plain = [f"at the end turn {s}", f"turn {s} at the end"] if said_end else \
            [f"turn {s}", f"take a {s}", f"make a {s}", f"take the first {s}",
             f"take the next {s}", f"turn {s} at the first corridor", f"hang a {s}"]
        return out + [Say(("turn",), plain,
                          [f"{S} at end", f"end, {S}"] if said_end else [S, f"1st {S}", s],
                          [f"in the end you turn to {s}"] if said_end else
                          [f"turn to {s}", f"you turn in {s} side", f"go to the {s}"])]
    meant.turns.append((s, False, k, False))
    o = _ordinal(k, digits)
    forms = ("counted-turn",) + (("digits",) if digits else ())
    if k == 2 and rng.random() < 0.3:
        return out + [Say(("counted-turn", "pass-corridor"), [
            f"walk past the corridor on your {s} and take the next one",
            f"go past the first corridor on your {s}, then turn {s} at the next",
            f"skip the first {s} and take the second"],
            [f"skip 1st {S}, 2nd {S}", f"2nd {S}"],
            [f"you pass one corridor of {s} and you turn in the next"])]
    c = _cardinal(k - 1, digits)
    return out + [Say(forms, [
        f"take the {o} {s}", f"take the {o} corridor on your {s}",
        f"turn {s} at the {o} corridor", f"turn {s} into the {o} hallway",
        f"go past {c} corridors on your {s} and take the next one" if k > 2 else
        f"take the {o} turn on the {s}",
        f"make the {o} {s}"],
        [f"{_ordinal(k, True)} {S}", f"{o} {s}", f"{_ordinal(k, True)} {s}"],
        [f"take the {o} corridor of {s} side", f"turn to {s} in the {o} corridor",
         f"you go until the {o} corridor in {s} and turn"])]


def _goal_options(w: LayoutWalk, floor: Floor, names: RoomNames, rng: random.Random,
                  digits: bool) -> dict[str, tuple[Say, dict]]:
    """Each goal form the walk's last door can be said in: its words and what they mean."""
    st = w.stretches()[-1]
    side = DOOR_SIDES[w.behaviors[-1]]
    cs = w.travel_side(st, side)
    goal = w.states[-1]
    g = st.slots[-1]
    s = SIDES[side]
    S = s[0].upper()
    counted = goal_count(w)
    out: dict[str, tuple[Say, dict]] = {}
    if counted is None:
        return out
    n = counted[0]
    dig = ("digits",) if digits else ()
    if n < 1:
        return out
    o, od = _ordinal(n, digits), _ordinal(n, True)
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
        c = _cardinal(n - 1, digits)
        doors = "door" if n == 2 else "doors"
        out["door-count"] = (Say(("door-count",) + dig, [
            f"pass {c} {doors} on your {s} and go into the next one",
            f"go past {c} {doors} on the {s}, it's the {o}",
            f"walk past {c} {doors} on your {s} and enter the next",
            f"skip {c} {doors} on the {s} and take the next one",
            f"count {c} {doors} on your {s} and go into the next one"],
            [f"pass {_cardinal(n - 1, True)} {S}, next one", f"skip {c} {S}, then in"],
            [f"you pass {c} {doors} in {s} side and you enter in the next",
             f"after {c} {doors} of {s} is the room"]),
            dict(side=side, nth=n))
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
    if _at_end(floor, st, g) and len(st.slots) > 1:
        out["end"] = (Say(("end",), [
            f"at the end of the corridor, the door on your {s}", f"go to the end, it's on your {s}",
            f"the room at the end on the {s}", f"walk to the end and go in on the {s}",
            f"at the end, enter the door on the {s}"],
            [f"end, {S}", f"end of hall {S}"],
            [f"go until the end, the door is in {s}", f"in the end of corridor enter in {s}"]),
            dict(side=side, at_end=True))
    # counted from a landmark, or at one (each landmark is on the floor once)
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
            ok = _ordinal(k, digits)
            plain = [f"the {ok} door on your {s} after the {word}",
                     f"the {ok} door past the {word} on the {s}",
                     f"after the {word}, take the {ok} door on your {s}"]
            if k == 1:
                plain += [f"the first door after the {word} on your {s}",
                          f"right after the {word}, the door on your {s}"]
            out["landmark-after"] = (Say(("landmark-after",) + (dig if k > 1 else ()), plain,
                                         [f"past {word}, {_ordinal(k, True)} {S}",
                                          f"{word} then {_ordinal(k, True)} {S}"],
                                         [f"after the {word} is the {ok} door of {s}",
                                          f"you pass the {word} and enter the {ok} in {s}"]),
                                     dict(side=side, nth=k, relation="after", landmark=key))
    # counted from a named room on the same side
    for i, x in enumerate(st.slots[:-1]):
        for room in doors_on(floor.layout, st.corridor, x, cs):
            if room in (w.states[0], goal) or (i == 0 and st.after_room):
                continue
            k = sum(len(doors_on(floor.layout, st.corridor, y, cs)) for y in st.slots[i + 1:])
            if not 1 <= k <= 3:
                continue
            said, _ = names.say(room, rng)
            ok = _ordinal(k, digits)
            c = _cardinal(k, digits)
            # the side is always said: "the next door after the kitchen" could be either
            plain = [f"the {ok} door on your {s} after {said}",
                     f"the {ok} door after {said}, on the same side",
                     f"after {said}, the {ok} door on the {s}"]
            plain += [f"the door right after {said} on your {s}",
                      f"the next door on the {s} after {said}"] if k == 1 \
                else [f"{c} doors past {said} on your {s}", f"{c} doors down from {said} on the {s}"]
            out["room-anchor"] = (Say(("room-anchor",) + (dig if k > 1 else ()), plain,
                                      [f"{_ordinal(k, True)} {S} after {said}",
                                       f"{said} +{k} {S}"],
                                      [f"the {ok} door after of {said} in {s} side",
                                       f"after {said} you count {c} door in {s} and enter"]),
                                  dict(side=side, nth=k, relation="after", anchor_room=room))
    said, place = names.say(goal, rng)
    forms = ("named-goal",) + (("place-name",) if place else ())
    out["named-goal"] = (Say(forms, [
        f"go into {said}", f"{said} is on your {s}", f"enter {said} on the {s}",
        f"you'll find {said} on your {s}", f"it's {said}, on your {s}",
        f"{said} will be on the {s}"],
        [f"{said} {S}", f"{said}"],
        [f"you enter to {said} in {s} side", f"{said} is there in the {s}"]),
        dict(rooms=frozenset({goal})))       # the side is not always said
    return out


def _shortest_count(m: Map, start: str, goal: str) -> tuple[int, int]:
    """(length, number) of the shortest plans from ``start`` to ``goal``."""
    dist = {start: 0}
    ways = {start: 1}
    queue = deque([start])
    while queue:
        n = queue.popleft()
        for _, dsts in m.outgoing(n).items():
            for d in dsts:
                if d not in dist:
                    dist[d] = dist[n] + 1
                    ways[d] = ways[n]
                    queue.append(d)
                elif dist[d] == dist[n] + 1:
                    ways[d] += ways[n]
    return dist.get(goal, -1), ways.get(goal, 0)


def _request(goal: str, names: RoomNames, rng: random.Random) -> tuple[Say, Meant]:
    said, place = names.say(goal, rng)
    bare = said[4:] if said.startswith("the ") else said
    forms = ("goal-only",) + (("place-name",) if place else ())
    say = Say(forms, [
        f"take me to {said}", f"where is {said}?", f"{bare} please", f"I'm looking for {said}",
        f"how do I get to {said}?", f"bring me to {said}", f"can you show me the way to {said}",
        f"I need to go to {said}", f"{said}?", f"go to {said}", f"guide me to {said}"],
        [f"{bare}", f"{bare} pls", f"to {bare}", f"{bare}?"],
        [f"please I want go to {said}", f"where is the {bare}?", f"you bring me in {said}",
         f"I search {said}, where it is?"])
    return say, Meant(rooms=frozenset({goal}), destination=True)


# ----------------------------------------------------------------------------- registers

POLITE_PREFIX = ("could you please ", "please ", "would you mind helping me: ",
                 "hi! could you ", "excuse me, could you ", "if you don't mind, ")
POLITE_SUFFIX = (" please", ", thank you", ". thanks!", ", thanks a lot", "")
ASKING = ("can ", "could ", "where ", "how ", "i'm ", "i need", "would ")
LONG_ASIDES = ("It's not far from here.", "It only takes a minute.", "You can't miss it.",
               "Thanks a lot for your help.", "I hope that makes sense.")
FILLERS = ("uh", "um", "like", "you know", "so", "okay so", "er")


def _sentence(text: str) -> str:
    text = text.strip()
    return text[:1].upper() + text[1:]


def _join_plain(parts: list[str], rng: random.Random) -> str:
    text = ""
    for k, p in enumerate(parts):
        if not k:
            text = _sentence(p)
            continue
        sep = rng.choices((". ", ", ", ", then ", " and ", " then "), (4, 3, 2, 2, 1))[0]
        text += sep + (_sentence(p) if sep == ". " else p)
    return text if text.endswith(("?", "!", ".")) else text + "."


def _typos(text: str, rng: random.Random) -> str:
    words = text.split(" ")
    spots = [i for i, w in enumerate(words) if re.fullmatch(r"[A-Za-z]{4,}[.,?]?", w)]
    for i in rng.sample(spots, min(len(spots), rng.randint(1, 3))):
        w = words[i]
        tail = w[-1] if w[-1] in ".,?" else ""
        core = w[:-1] if tail else w
        j = rng.randrange(1, len(core) - 1)
        how = rng.choice(("drop", "swap", "double"))
        if how == "drop":
            core = core[:j] + core[j + 1:]
        elif how == "swap":
            core = core[:j] + core[j + 1] + core[j] + core[j + 2:]
        else:
            core = core[:j] + core[j] + core[j:]
        words[i] = core + tail
    return " ".join(words)


def _spoken(parts: list[str], rng: random.Random) -> str:
    out = []
    for k, p in enumerate(parts):
        words = re.sub(r"[.,?!:]", "", p.lower()).split()
        if rng.random() < 0.4:
            words.insert(rng.randrange(len(words) + 1), rng.choice(FILLERS))
        if rng.random() < 0.25 and len(words) > 2:       # a restart: "go go out"
            words = words[:rng.randint(1, 2)] + words
        out.append(" ".join(words))
    glue = (" and ", " and then ", " then ", " ")
    text = rng.choice(FILLERS) + " " + out[0] if rng.random() < 0.4 else out[0]
    for p in out[1:]:
        text += rng.choice(glue) + p
    return text


def render(parts: list[str], register: str, rng: random.Random) -> str:
    """The clauses' words (each already worded for ``register``) as one instruction."""
    if register == "terse":
        return rng.choice((", ", ", ", " - ", " then ", "; ")).join(parts)
    if register == "spoken":
        return _spoken(parts, rng)
    if register == "long":
        sents = [_sentence(p) + ("" if p.endswith(("?", ".")) else ".") for p in parts]
        if len(sents) > 1:
            sents[1] = "After that, " + sents[1][:1].lower() + sents[1][1:]
        if rng.random() < 0.7:
            sents.insert(rng.randint(1, len(sents)), rng.choice(LONG_ASIDES))
        return " ".join(sents)
    text = _join_plain(parts, rng)
    if register == "polite":
        body = text[:1].lower() + text[1:]
        # a request that is already a question ("can you show me ...") takes no "could you"
        asked = body.startswith(ASKING)
        text = _sentence(rng.choice(("excuse me, ", "sorry, ", "hi, ") if asked else POLITE_PREFIX)
                         + body)
        tail = rng.choice(POLITE_SUFFIX)
        if tail:
            text = text.rstrip(".?") + tail
    elif register == "lowercase":
        text = text.lower()
    elif register == "typos":
        text = _typos(text, rng)
    return text


# ------------------------------------------------------------------------------ examples

def _said_walk(w: LayoutWalk, floor: Floor, names: RoomNames, aim: str, register: str,
               rng: random.Random) -> tuple[list[Say], Meant, str] | None:
    """The clauses of a walk and their meaning, the goal said in form ``aim`` where it can be
    (else in another form the walk allows); None where no words single the walk out."""
    meant = Meant()
    digits = rng.random() < 0.3
    says = [_exit_clause(w, names, rng, meant)]
    if w.behaviors == [ACROSS]:
        return says, meant, "across"
    stretches = w.stretches()
    if any(kind == "hall" for st in stretches for x in st.slots[1:-1]
           for kind, _, _ in floor.layout.junctions_at(st.corridor, x)):
        return None        # a hall passed on the way: "cross the hall" would be read there
    for st in stretches[:-1]:
        clause = _turn_clause(floor, st, st.exit, rng, digits, meant)
        if clause is None:
            return None
        says += clause
    options = _goal_options(w, floor, names, rng, digits)
    if not options:
        return None
    form = aim if aim in options else rng.choice(sorted(options))
    say, goal = options[form]
    # the run to the goal passes a junction straight: sometimes said ("straight on")
    last = stretches[-1]
    through = [x for x in last.slots[1:-1] if _junction(floor, last, x)]
    # (not before a count from the run's entry: "go straight on, the third door" counts after)
    if len(through) == 1 and goal.get("nth") is None and rng.random() < 0.5:
        meant.optional_turns.add(len(meant.turns))
        meant.turns.append(("straight", False, None, False))
        says.append(Say(("straight",), [
            "go straight through the junction", "keep going straight at the crossing",
            "continue straight past the intersection"],
            ["straight at junction", "straight thru crossing"],
            ["continue straight in the crossing"]))
    if form != "named-goal" and rng.random() < 0.2:
        said, place = names.say(w.states[-1], rng)
        say = Say(say.forms + ("named-goal",) + (("place-name",) if place else ()),
                  [f"{p}, {said}" for p in say.plain], [f"{p} ({said})" for p in say.terse],
                  [f"{p}, is {said}" for p in say.nonnative])
        goal = dict(goal, rooms=frozenset({w.states[-1]}))
    says.append(say)
    for key, value in goal.items():
        setattr(meant, key, value)
    return says, meant, form


def _plan(w: LayoutWalk) -> list[str]:
    plan = [w.states[0]]
    for b, state in zip(w.behaviors, w.states[1:]):
        plan += [b, state if isinstance(state, str) else state.corridor]
    return plan


def form_examples(seed: int, known=(), settings: Settings = FORM_SETTINGS,
                  walks_per_floor: int = 8, split: str = "forms") -> Iterator[FormExample]:
    """An endless, seeded stream of examples in users' forms and registers (see the module)."""
    rng = random.Random(seed)
    index = floors = 0
    aims, aim_weights = list(AIM_WEIGHTS), list(AIM_WEIGHTS.values())
    while True:
        floors += 1
        floor, m = form_floor(rng, known, settings, name=f"forms{seed}-{floors}")
        if m.ambiguous_steps():
            continue
        names = RoomNames(floor, m)
        rooms = sorted(floor.layout.rooms)
        if len(rooms) < 2:
            continue
        plans_from: dict[str, dict[str, list[str]]] = {}
        for _ in range(walks_per_floor):
            aim = rng.choices(aims, aim_weights)[0]
            register = rng.choice(REGISTERS)
            made = _one(floor, m, names, rooms, plans_from, aim, register, rng)
            if made is None:
                continue
            says, meant, start, behaviors, plan = made
            parts = [s.pick(register, rng) for s in says]
            text = render(parts, register, rng)
            forms = sorted({f for s in says for f in s.forms})
            ex = Example(split, index, text, tokenize(text), m.name, start, plan[-1], plan, m)
            yield FormExample(ex, tuple(forms), register, meant)
            index += 1


def _one(floor, m, names, rooms, plans_from, aim, register, rng):
    """One walk said with form ``aim`` where a few tries find one: (clauses, meaning, start,
    behaviors, plan), or None."""
    fallback = None
    for _ in range(TRIES):
        start = rng.choice(rooms)
        if start not in plans_from:
            plans_from[start] = {r: p for r, p in shortest_plans(m, start).items()
                                 if 1 <= len(p) <= MAX_BEHAVIORS}
        plans = plans_from[start]
        goals = sorted(g for g, p in plans.items() if (p == [ACROSS]) == (aim == "across"))
        if not goals:
            continue
        goal = rng.choice(goals)
        w = walk_layout(floor.layout, start, plans[goal], m)
        if w is None:
            continue
        if aim == "goal-only":
            if _shortest_count(m, start, goal)[1] != 1:
                continue          # two shortest plans: the words cannot choose
            say, meant = _request(goal, names, rng)
            return [say], meant, start, plans[goal], _plan(w)
        said = _said_walk(w, floor, names, aim, register, rng)
        if said is None:
            continue
        says, meant, _ = said
        made = (says, meant, start, plans[goal], _plan(w))
        if any(aim in s.forms for s in says):
            return made
        fallback = fallback or made
    return fallback


def take_forms(stream: Iterator[FormExample], n: int) -> list[FormExample]:
    return [next(stream) for _ in range(n)]

