"""The route reader's vocabulary: the words that say a door, a corridor, a hall, a turn, an
exit, an end, a count, a relation to a landmark, and the few word-level readings every part of
the reader shares (a counted noun, a number word, a plural folded, apostrophes joined).

What the words mean to a route is in docs/routes.md; the spelling fixes and fillers applied
before any of this are :mod:`navplan.routes.words`'.
"""
from __future__ import annotations

from .words import COUNT_WORDS, Word
from ..core.domain import ROOM_KINDS

BREAKS = frozenset(".,;:!?()-")              # clause boundaries
# what a door is called: the room kinds (and their plurals) and these
DOOR_NOUNS = frozenset({"door", "doors", "doorway", "doorways", "entrance", "entrances",
                        "entry", "one", "ones", "opening", "openings", "suite", "suites",
                        "ward", "wards", "classroom", "classrooms", "shop", "shops", "unit",
                        "units", "destination"}
                       | set(ROOM_KINDS) | {k + "s" for k in ROOM_KINDS})
CORRIDOR_NOUNS = frozenset({"corridor", "corridors", "hallway", "hallways", "hall", "halls",
                            "passage", "passages", "passageway", "turning", "turnings",
                            "turn", "turns", "junction", "branch", "aisle", "wing", "way",
                            "hallway's", "opening", "openings", "exit", "street"})
SIDE_CORRIDOR_NOUNS = frozenset({"corridor", "corridors", "hallway", "hallways", "passage",
                                 "passageway", "branch", "turning"})
JUNCTION_NOUNS = frozenset({"intersection", "intersections", "junction", "crossing",
                            "crossroads", "crossroad", "cross", "four-way", "t"})
OPEN_AREAS = frozenset({"lobby", "atrium", "foyer", "plaza", "concourse", "area", "space",
                        "commons", "hall", "lounge", "rotunda", "vestibule", "bay"})
# what an open area is named by its use: "the day area", "the waiting area"
USE_AREAS = frozenset({"waiting", "seating", "reception", "day", "common", "dining", "play",
                       "social", "study"})
TURN_VERBS = frozenset({"turn", "turning", "turns", "make", "making", "take", "taking",
                        "hang", "go", "going", "head", "heading", "bear", "bearing", "veer",
                        "swing", "hook", "walk", "move", "hang", "cut", "keep", "stay",
                        "continue", "proceed", "get"})
EXIT_WORDS = frozenset({"exit", "exits", "exiting", "leave", "leaving", "leaves", "outside"})
OUT_VERBS = frozenset({"go", "get", "come", "coming", "step", "stepping", "walk", "walking",
                       "head", "heading", "move", "going", "turn", "once", "when", "as"})
END_WORDS = frozenset({"end", "ends", "bottom"})
CORNER_WORDS = frozenset({"corner", "bend", "curve"})
LAST_WORDS = frozenset({"last", "final", "furthest", "farthest", "far"})
NEXT_WORDS = frozenset({"next", "following"})
AFTER_WORDS = frozenset({"after", "past", "beyond", "behind", "passed"})
BEFORE_WORDS = frozenset({"before"})
AT_WORDS = frozenset({"by", "beside", "near", "at", "alongside", "with", "nearest", "under",
                      "beneath", "below"})
SKIPPABLE = frozenset({"on", "to", "your", "the", "my", "a", "an", "hand", "side", "of",
                       "in", "it", "its", "is", "will", "be", "there", "towards", "toward",
                       "you", "should", "see", "find", "wall", "handside", "sides", "that",
                       "which", "has", "have", "would", "and", "at", "just", "very",
                       "slight", "sharp", "hard", "quick", "immediate", "immediately",
                       "then", "up"})
START_CUES = frozenset({"exit", "leave", "leaving", "exiting", "from", "out", "starting",
                        "start", "in", "inside"})


def fold(word: str) -> str:
    """A plural's s dropped ("offices" -> "office", not "glass"): names match either way."""
    return word[:-1] if len(word) > 3 and word.endswith("s") and not word.endswith("ss") \
        else word


def is_number_word(t: str) -> bool:
    """Whether ``t`` counts something: digits or a count word ("two", "a couple")."""
    return t.isdigit() or t in COUNT_WORDS


def count_value(t: str) -> int:
    """The number a count word or digits say."""
    return int(t) if t.isdigit() else COUNT_WORDS[t]


def noun_after(texts: list[str], j: int) -> tuple[str | None, int]:
    """("door" / "corridor" / None, end) of the counted noun at ``texts[j]`` (an adjective or
    two may stand before it: "the second open door", "the next small corridor")."""
    k = j
    while k < len(texts) and k < j + 2 and texts[k] in ("open", "small", "big", "little",
                                                         "side", "wooden", "glass", "double",
                                                         "main", "other", "single", "more",
                                                         "further", "extra"):
        k += 1
    if k < len(texts):
        w = texts[k]
        if w in ("left", "right") and k + 1 < len(texts) and texts[k + 1] in CORRIDOR_NOUNS \
                and texts[k + 1] not in ("opening", "exit"):
            return "corridor", k + 2
        if w in DOOR_NOUNS or w in ("toilet", "restroom"):
            return "door", k + 1
        if w in CORRIDOR_NOUNS:
            return "corridor", k + 1
    return None, j


def join_apostrophes(words: list[Word]) -> list[Word]:
    """``don ' t`` -> ``dont``, ``it ' s`` -> ``its``, ``nurses '`` -> ``nurses``."""
    out: list[Word] = []
    i = 0
    while i < len(words):
        w = words[i]
        if w.text == "'" and out:
            nxt = words[i + 1].text if i + 1 < len(words) else ""
            if nxt in ("t", "s", "re", "ll", "d", "ve", "m"):
                prev = out.pop()
                joined = prev.text + ("" if nxt == "s" and prev.text not in ("it", "that",
                                                                             "there", "what",
                                                                             "he", "she")
                                      else nxt)
                out.append(Word(joined, prev.at))
                i += 2
                continue
            i += 1
            continue
        out.append(w)
        i += 1
    return out

