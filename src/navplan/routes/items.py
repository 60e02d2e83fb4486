"""The items the route reader scans for, and the phrases that make the longer ones: an ordinal
(``the #2 door on the left``), a count of doors (``pass three doors``), a hall crossed
(``cross the lobby``), a turn with its side (``make a right``) and whether a side word enters a
door rather than turning at a junction (``turn left into the next doorway``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .map_words import Mentions
from .sketch import Anchor
from .vocabulary import (BREAKS, CORRIDOR_NOUNS, DOOR_NOUNS, LAST_WORDS, OPEN_AREAS,
                         SIDE_CORRIDOR_NOUNS, SKIPPABLE, USE_AREAS, count_value, fold,
                         is_number_word, noun_after)
from .words import SIDES
from ..core.domain import KIND_WORDS


@dataclass
class Item:
    """One thing the words say, at words[start:end]."""
    kind: str
    start: int
    end: int
    side: int | None = None
    n: int | None = None
    noun: str | None = None          # "door", "corridor" or None
    anchor: Anchor | None = None
    relation: str | None = None
    negated: bool = False
    extra: dict = field(default_factory=dict)



def ordinal_at(texts: list[str], i: int) -> Item:
    """``#2 door on the left``, ``#3 left``, ``#2 on the right door``, ``#1 corridor``,
    ``#2 to last``."""
    n = int(texts[i][1:])
    j = i + 1
    if j + 1 < len(texts) and texts[j] in ("to", "from") and texts[j + 1] in LAST_WORDS:
        noun, end = noun_after(texts, j + 2)
        return Item("last", i, end, noun=noun, n=n - 1)
    if j < len(texts) and texts[j] in LAST_WORDS:
        noun, end = noun_after(texts, j + 1)
        return Item("last", i, end, noun=noun, n=n - 1)
    side = None
    if j < len(texts) and texts[j] in ("left", "right", "l", "r"):
        side = SIDES[texts[j]]
        j += 1
        if j < len(texts) and texts[j] in ("hand", "side", "handside"):
            j += 1
    noun, end = noun_after(texts, j)
    if noun is None and side is not None:
        noun = None          # "the second left": a turn or a door, by what surrounds it
    return Item("nth", i, end if noun else j, n=n, side=side, noun=noun)


def count_at(texts: list[str], i: int, room_nouns: frozenset[str]) -> Item | None:
    """``three doors [on your left]``, ``the first two (doors)``, ``2 rooms``."""
    j = i
    if j < len(texts) and texts[j] in ("the", "by", "over"):
        j += 1
    if j < len(texts) and texts[j] in ("#1",) and j + 1 < len(texts) and \
            is_number_word(texts[j + 1]):
        j += 1                    # "the first two"
    if j >= len(texts) or not is_number_word(texts[j]):
        return None
    value = count_value(texts[j])
    noun, end = noun_after(texts, j + 1)
    if noun is None and j + 1 < len(texts) and fold(texts[j + 1]) in room_nouns:
        noun, end = "door", j + 2
    if noun is None and j + 1 < len(texts) and texts[j + 1] in ("l", "r"):
        # terse: "pass 4 L, next one", "skip 1 R, then in": doors on that side
        return Item("count", i, j + 2, n=value, noun="door", side=SIDES[texts[j + 1]])
    if noun is None and texts[j + 1:j + 2] == ["on"]:
        k = j + 2
        while k < len(texts) and texts[k] in ("your", "the", "my"):
            k += 1
        if k < len(texts) and texts[k] in SIDES:
            # "pass 2 on L", "pass two on your left": doors on that side
            return Item("count", i, k + 1, n=value, noun="door", side=SIDES[texts[k]])
    if noun is None:
        if texts[j - 1] in ("#1",):      # "skip the first two"
            return Item("count", i, j + 1, n=value, noun="door")
        return None
    return Item("count", i, end, n=value, noun=noun)


def hall_after(texts: list[str], i: int, names: Mentions, weak: bool = False) -> Item | None:
    """``cross the lobby``, ``through hall 1``, ``into the open area``, ``straight
    through it`` (a hall said just before). ``weak``: the word before is one that also
    leads to a corridor or an end (``at``, ``in``, ``reach``, ``past``), so only a hall by
    name or an open area said as one counts (``at the open area``, ``past hall 0``)."""
    j = i + 1
    while j < len(texts) and texts[j] in ("the", "a", "an", "this", "that", "big",
                                          "large", "open", "main", "central", "small",
                                          "plan", "-", "over"):
        j += 1
    opened = "open" in texts[i + 1:j] or "large" in texts[i + 1:j] or \
        "big" in texts[i + 1:j]
    if j in names and names[j][2] in ("hall", "lab") and texts[j] in ("hall", "lobby", "h",
                                                                      "l", "atrium"):
        return Item("hall", i, names[j][0], extra={"named": True})
    if j == i + 1 and not weak and i > 0 and texts[i - 1] == "straight" and \
            texts[i] in ("across", "through", "thru") and \
            (j == len(texts) or texts[j] in (",", ".", ";", "and", "then")) and \
            any(t in OPEN_AREAS - {"area", "space"} for t in texts[max(0, i - 8):i]):
        # "walk to the hall, go straight across, and ...": the hall said in the clause
        # before is the one crossed
        return Item("hall", i, j, extra={"straight": True})
    if j >= len(texts):
        return None
    # a hall's own word may follow a word or two that say which ("the lift lobby", "the
    # waiting area", "the entrance hall")
    k = j
    while k < min(j + 2, len(texts) - 1) and texts[k] not in OPEN_AREAS and \
            texts[k] not in BREAKS and (texts[k] not in DOOR_NOUNS
                                        or texts[k] in ("entrance", "entry")) and \
            texts[k] not in SIDES and texts[k] not in CORRIDOR_NOUNS and \
            not texts[k].startswith("#") and texts[k + 1] in OPEN_AREAS - {"area", "space"}:
        k += 1
    if k > j and texts[k] in OPEN_AREAS and (not weak or texts[k] != "hall"):
        return Item("hall", i, k + 1)
    if texts[j] in USE_AREAS and j + 1 < len(texts) and texts[j + 1] in ("area", "space"):
        return Item("hall", i, j + 2)
    if texts[j - 1] == "plan" and "open" in texts[i + 1:j] and not weak:
        return Item("hall", i, j)          # "straight over the open plan"
    if texts[j] in ("it", "that", "there") and not weak and \
            any(t in OPEN_AREAS - {"area", "space", "way"} or t in ("area",)
                for t in texts[max(0, i - 8):i]):
        return Item("hall", i, j + 1)       # "walk to the lobby; go straight through it"
    if texts[j] not in OPEN_AREAS:
        return None
    if texts[j] in ("area", "space") and not opened and \
            not (j > 0 and texts[j - 1] in USE_AREAS | {"open"}):
        return None
    if texts[j] == "hall" and not opened and (weak or texts[i] in ("into", "enter", "via")):
        return None                # "into the hall" is a corridor as often as a hall
    # "cross the hall to the bathroom": in a building of corridors, the corridor
    return Item("hall", i, j + 1, extra={"plain": texts[j] == "hall" and not opened and
                                         texts[i] in ("cross", "across")})


def turn_at(texts: list[str], i: int) -> Item | None:
    """A turn verb with its side (``turn left``, ``make a right``, ``hang a l``), a side
    with a turn noun (``left turn``), or a bare side in terse writing (``L, 3rd R``)."""
    t = texts[i]
    if t in ("left", "right", "l", "r", "lt", "rt"):
        side = SIDES[t]
        # "left turn"; a bare side word: what it is decides the assembly
        end = i + 1
        if end < len(texts) and texts[end] in ("turn", "turning", "onto", "into"):
            end += 1
        return Item("side", i, end, side=side)
    j = i + 1
    stop = min(len(texts), i + 6)
    # "take the corridor on the left", "turn into the hallway to your right"
    skip = SKIPPABLE | {"immediately", "first", "around", "back"}
    if t in ("take", "turn", "go", "head", "enter", "bear"):
        skip = skip | SIDE_CORRIDOR_NOUNS | {"into", "down", "short", "side", "small",
                                             "other", "next"}
    while j < stop and texts[j] in skip:
        j += 1
    if j < len(texts) and texts[j] in ("left", "right", "l", "r"):
        side = SIDES[texts[j]]
        nth = None
        if "immediately" in texts[i:j] or "immediate" in texts[i:j] or "first" in texts[i:j]:
            nth = 1
        end = j + 1
        if end < len(texts) and texts[end] in ("turn", "turning", "hand", "side"):
            end += 1
        if into_door(texts, end) or enters_soon(texts, end):
            # "turn left into the next doorway", "make a right to enter office 4": the
            # side of the door entered, not a turn at a junction
            return Item("side", i, end, side=side, extra={"role": "goal"})
        return Item("turn", i, end, side=side, n=nth)
    if j < len(texts) and texts[j].startswith("#") and t in ("take", "make", "turn",
                                                              "go", "hang"):
        it = ordinal_at(texts, j)
        if it.noun in (None, "corridor"):
            it.kind = "turn_nth"
            it.start = i
            return it
    return None


def enters_soon(texts: list[str], j: int) -> bool:
    """``turn right just past the table to enter office 12``: the turn is the entry, said
    a few words on in the same clause."""
    for k in range(j, min(len(texts), j + 7)):
        if texts[k] in BREAKS or texts[k] in ("and", "then"):
            return False
        if texts[k] == "to" and k + 1 < len(texts) and texts[k + 1] == "enter":
            return True
        if texts[k] == "into" and into_door(texts, k):
            return True
    return False


def into_door(texts: list[str], j: int) -> bool:
    """Whether ``texts[j:]`` enters a door: ``into the (next) door``, ``into office 4``,
    ``to enter``, ``in the next room``, ``into the kitchen``."""
    if j >= len(texts):
        return False
    if texts[j] == "to" and j + 1 < len(texts) and texts[j + 1] in ("enter", "go"):
        return True
    if texts[j] not in ("into", "in", "inside", "through"):
        return False
    k = j + 1
    while k < min(len(texts), j + 4) and texts[k] in ("the", "a", "an", "next", "first",
                                                      "#1", "that", "this", "open"):
        k += 1
    return k < len(texts) and (texts[k] in DOOR_NOUNS or texts[k] in KIND_WORDS) and \
        texts[k] not in ("one", "ones")

