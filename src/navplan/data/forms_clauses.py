"""The clauses of users' instructions (:mod:`navplan.data.forms`): the words for a walk's
exit, for each turn or hall crossing (counted, at the end, right away, past a corridor on the
other side), and for a request that only names the goal, each in the plain, terse and
non-native registers (:class:`Say`), with what they mean (:class:`Meant`). The goal door's
wordings are :mod:`navplan.data.forms_goals`'.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

from .counting import ORDINAL_WORDS, LayoutWalk, Stretch
from .floorplan import Floor
from .forms_floors import RoomNames, at_end, is_junction, opens
from ..core.domain import ACROSS, DOOR_EXITS, HALL_BEHAVIORS, STRAIGHT, TURN_LEFT, TURNS

SIDES = ("left", "right")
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


def ordinal_word(n: int, digits: bool) -> str:
    if digits or n > len(ORDINAL_WORDS):
        suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
        return f"{n}{suffix}"
    return ORDINAL_WORDS[n - 1]


def cardinal_word(n: int, digits: bool) -> str:
    return str(n) if digits or n >= len(CARDINALS) else CARDINALS[n]


# --------------------------------------------------------------------------- the clauses

def exit_clause(w: LayoutWalk, names: RoomNames, rng: random.Random, meant: Meant) -> Say:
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


def turn_clause(floor: Floor, st: Stretch, b: str, rng: random.Random, digits: bool,
                meant: Meant) -> list[Say] | None:
    """The words for the turn or hall crossing that ends ``st`` (and for the junctions passed
    on the way to it), or None where no words single it out."""
    if b in HALL_BEHAVIORS:
        return [_hall_clause(b, meant)]
    if b == STRAIGHT:
        return _straight_clause(floor, st, meant)
    return _side_turn_clauses(floor, st, b, rng, digits, meant)


def _hall_clause(b: str, meant: Meant) -> Say:
    way = WAYS[TURNS[b]]
    meant.turns.append((way, True, None, False))
    if way == "straight":
        return Say(("hall",), [
            "cross the hall and go straight on", "go straight across the lobby",
            "go through the hall and keep straight", "walk straight through the hall",
            "cross the lobby and carry on straight"],
            ["hall, straight", "straight thru hall", "across the hall"],
            ["cross the hall and go in straight", "pass the hall in straight line"])
    return Say(("hall",), [
        f"cross the hall and take the exit on your {way}", f"go through the lobby and turn {way}",
        f"at the hall, go {way}", f"cross the hall and leave it to the {way}",
        f"go into the hall and take the corridor on the {way}"],
        [f"hall, {way[0].upper()}", f"hall then {way}", f"thru hall {way}"],
        [f"cross the hall and go out to {way}", f"in the hall you take the {way} side"])


def _straight_clause(floor: Floor, st: Stretch, meant: Meant) -> list[Say] | None:
    if any(is_junction(floor, st, s) for s in st.slots[1:-1]):
        return None               # "the intersection" would be read at the first one
    meant.turns.append(("straight", False, None, False))
    return [Say(("straight",), [
        "go straight through the intersection", "keep straight at the crossing",
        "continue straight across the junction", "go straight on at the intersection",
        "cross the intersection and keep going"],
        # ("straight" alone would read as "go on", not as through a junction)
        ["straight at the crossing", "straight thru junction", "straight at intersection"],
        ["go straight in the crossing", "in the intersection you continue straight"])]


def _side_turn_clauses(floor: Floor, st: Stretch, b: str, rng: random.Random, digits: bool,
                       meant: Meant) -> list[Say] | None:
    """A turn left or right: right away, at the end, the first or the Nth opening on that
    side (a corridor passed on the other side may be said first)."""
    side = 0 if b == TURN_LEFT else 1
    s = SIDES[side]
    S = s[0].upper()
    passed = [x for x in st.slots[1:-1] if opens(floor, st, x, side)]
    k = len(passed) + 1
    end = at_end(floor, st, st.slots[-1])
    immediate = len(st.slots) == 1
    entry_opens = opens(floor, st, st.slots[0], side) and not immediate and \
        st.entry in DOOR_EXITS
    if entry_opens and not end:
        return None                   # "the first left" would be read two ways
    out = _passed_corridor(floor, st, side, passed, rng, meant)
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
    return out + [_counted_turn_clause(k, s, rng, digits, meant)]


def _passed_corridor(floor: Floor, st: Stretch, side: int, passed: list[int],
                     rng: random.Random, meant: Meant) -> list[Say]:
    """Sometimes, where one corridor leaves the other side on the way and none this side: the
    junction passed straight ("walk past the corridor on your right")."""
    other = [x for x in st.slots[1:-1] if opens(floor, st, x, 1 - side)]
    if len(other) == 1 and not passed and rng.random() < 0.5:
        o = SIDES[1 - side]
        meant.optional_turns.add(len(meant.turns))
        meant.turns.append(("straight", False, None, False))
        return [Say(("pass-corridor", "straight"), [
            f"walk past the corridor on your {o}", f"go past the hallway on your {o}",
            f"ignore the corridor on your {o}", f"keep straight past the corridor on the {o}",
            "go straight through the junction"],
            [f"past the {o} corridor", "straight at the junction", f"skip the {o} corridor"],
            [f"you pass the corridor of {o} side", f"don't turn in the {o} corridor, go straight"])]
    return []


def _counted_turn_clause(k: int, s: str, rng: random.Random, digits: bool, meant: Meant) -> Say:
    """The Nth opening on side ``s`` (k >= 2): "take the second left"."""
    S = s[0].upper()
    meant.turns.append((s, False, k, False))
    o = ordinal_word(k, digits)
    forms = ("counted-turn",) + (("digits",) if digits else ())
    if k == 2 and rng.random() < 0.3:
        return Say(("counted-turn", "pass-corridor"), [
            f"walk past the corridor on your {s} and take the next one",
            f"go past the first corridor on your {s}, then turn {s} at the next",
            f"skip the first {s} and take the second"],
            [f"skip 1st {S}, 2nd {S}", f"2nd {S}"],
            [f"you pass one corridor of {s} and you turn in the next"])
    c = cardinal_word(k - 1, digits)
    return Say(forms, [
        f"take the {o} {s}", f"take the {o} corridor on your {s}",
        f"turn {s} at the {o} corridor", f"turn {s} into the {o} hallway",
        f"go past {c} corridors on your {s} and take the next one" if k > 2 else
        f"take the {o} turn on the {s}",
        f"make the {o} {s}"],
        [f"{ordinal_word(k, True)} {S}", f"{o} {s}", f"{ordinal_word(k, True)} {s}"],
        [f"take the {o} corridor of {s} side", f"turn to {s} in the {o} corridor",
         f"you go until the {o} corridor in {s} and turn"])


def request_clause(goal: str, names: RoomNames, rng: random.Random) -> tuple[Say, Meant]:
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
