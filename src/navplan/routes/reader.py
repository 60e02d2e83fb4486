"""The route reader: an instruction's words into a :class:`~navplan.routes.sketch.Sketch`.

People do not write one grammar: the dataset's writers type careful sentences, a speech
recogniser returns one long clause without punctuation, a terse user types ``L, 3rd R``. So
the reader is a scanner, not a parser: it finds *items* wherever they stand (an exit, a turn,
a count of doors, a landmark a count starts from, the goal's name), attaches the side words
near them, and orders them into the sketch. What each item reads is listed in docs/routes.md;
what it cannot place is kept in :attr:`Sketch.unread` and said in the answer's warnings.

Why hand-written: a grammar (lark's Earley parser was tried on paper) needs every word of an
instruction to belong to a rule, and the registers people use (fillers, restarts, dropped
articles, telegraphic lists) break that on most inputs; the items below need only the few words
that carry the route, and everything else is skipped.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from ..domain import KIND_WORDS, ROOM_KINDS
from ..maps.graph import Map
from ..data.landmarks import LANDMARKS, landmark_key
from ..data.names import LETTER_KINDS, name_index
from .sketch import ACROSS_EXIT, Anchor, DoorSpec, Sketch, TurnSpec
from .walks import corridor_view
from .words import COUNT_WORDS, NUMBER_WORDS, ORDINALS, SIDES, Word, number_at, regularize

BREAKS = frozenset(".,;:!?()-")              # clause boundaries
SENTENCE = frozenset(".;!?")
# what a door is called: the room kinds (and their plurals) and these
DOOR_NOUNS = frozenset({"door", "doors", "doorway", "doorways", "entrance", "entrances",
                        "entry", "one", "ones", "opening", "openings", "suite", "suites",
                        "ward", "wards", "classroom", "classrooms", "destination"}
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
                        "commons", "hall", "lounge", "rotunda", "vestibule"})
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
AT_WORDS = frozenset({"by", "beside", "near", "at", "alongside", "with", "nearest"})
ACROSS_WORDS = frozenset({"opposite", "facing", "across"})
PASS_WORDS = frozenset({"pass", "passing", "past", "passed", "skip", "skipping", "ignore",
                        "ignoring", "count", "counting", "miss"})
NEGATIONS = frozenset({"dont", "not", "never", "avoid", "ignore", "ignoring", "skip",
                       "skipping", "instead", "miss", "shouldnt", "wont", "cant"})
IMMEDIATE = frozenset({"immediately", "immediate", "straightaway", "right away", "directly",
                       "quick", "soon"})
SKIPPABLE = frozenset({"on", "to", "your", "the", "my", "a", "an", "hand", "side", "of",
                       "in", "it", "its", "is", "will", "be", "there", "towards", "toward",
                       "you", "should", "see", "find", "wall", "handside", "sides", "that",
                       "which", "has", "have", "would", "and", "at", "just", "very",
                       "slight", "sharp", "hard", "quick", "immediate", "immediately",
                       "then", "up"})
START_CUES = frozenset({"exit", "leave", "leaving", "exiting", "from", "out", "starting",
                        "start", "in", "inside"})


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


class Reader:
    """Reads instructions on one map (its names and landmarks). :func:`read_route` is the
    way in."""

    def __init__(self, m: Map):
        self.map = m
        self.index = name_index(m)
        view = corridor_view(m)
        self.landmarks: set[str] = set()
        if view is not None:
            for stop in view.stops.values():
                self.landmarks.update(stop.landmarks)
        # a multi-word landmark by its words; its last word alone names it too
        # ("fire_extinguisher" is said "the fire extinguisher", or "the extinguisher" where
        # no other landmark ends in that word)
        self.landmark_phrases: dict[tuple[str, ...], str] = {}
        last_words: dict[tuple[str, ...], set[str]] = {}
        for lm in self.landmarks:
            parts = tuple(landmark_key(w) for w in lm.replace("_", " ").replace("-", " ").split())
            self.landmark_phrases[parts] = lm
            last_words.setdefault(parts[-1:], set()).add(lm)
        for last, lms in last_words.items():
            if len(lms) == 1:
                self.landmark_phrases.setdefault(last, next(iter(lms)))
        self.longest_landmark = max((len(p) for p in self.landmark_phrases), default=0)
        self.kinds = dict(getattr(getattr(m, "layout", None), "kinds", {}) or {})
        # places named by words, their words folded (plural s, apostrophes)
        self.places: dict[tuple[str, ...], frozenset[str]] = {}
        for key, rooms in self.index.keys.items():
            if key[0] == "place":
                # the name's words as the instruction's reach the reader: apostrophes joined
                # ("men's" -> "men"), an ordinal marked ("first aid" -> "#1 aid")
                said = [w.text for w in _join_apostrophes([Word(w, k)
                                                           for k, w in enumerate(key[1])])]
                self.places[tuple(_fold(w) for w in key[1] if w != "'")] = frozenset(rooms)
                self.places[tuple(f"#{ORDINALS[w]}" if w in ORDINALS else _fold(w)
                                  for w in said)] = frozenset(rooms)
        self.longest_place = max((len(k) for k in self.places), default=0)
        # the map's own words, never "corrected" into the reader's
        self.protected = frozenset(w for key in self.index.keys if key[0] == "place"
                                   for w in key[1]) | frozenset(
            w for lm in self.landmarks for w in lm.replace("_", " ").split())
        # ... and what a misspelt word may be besides the reader's own ("the notice baord")
        self.targets = frozenset(w for w in self.protected if len(w) >= 4 and w.isalpha())
        # room numbers of three digits or more, said bare ("735 please"): the one room of each
        self.bare_numbers: dict[str, frozenset[str]] = {}
        # ... and shorter ones, only right after a word of going in ("go into 79")
        self.short_numbers: dict[str, frozenset[str]] = {}
        for key, rooms in self.index.keys.items():
            if len(key) == 2 and key[0] in ROOM_KINDS and key[1].isdigit():
                bare = self.bare_numbers if len(key[1]) >= 3 else self.short_numbers
                bare[key[1]] = bare.get(key[1], frozenset()) | frozenset(rooms)
        # the noun of the map's numbered places ("gate 36"): its doors are counted by it
        # ("pass four gates on your left")
        self.room_nouns = frozenset(_fold(key[1][0]) for key in self.index.keys
                                    if key[0] == "place" and len(key[1]) == 2
                                    and key[1][1].isdigit() and key[1][0].isalpha())

    # ---------------------------------------------------------------- the words
    def read(self, instruction: str, start: str | None = None) -> Sketch:
        words, notes = regularize(instruction, self.protected, self.targets)
        words = _join_apostrophes(words)
        words = self._numbers_in_names(words)
        texts = [w.text for w in words]
        items = _counted_turns(self._scan(texts, start), texts)
        sketch = self._assemble(items, texts, start)
        sketch.notes = notes
        return sketch

    def _numbers_in_names(self, words: list[Word]) -> list[Word]:
        """``room three twelve`` -> ``room 312``: a number said in words after a room word."""
        out: list[Word] = []
        i = 0
        texts = [w.text for w in words]
        while i < len(words):
            out.append(words[i])
            t = texts[i]
            if (t in KIND_WORDS or t in LETTER_KINDS or t in ("number", "#", "suite", "ward",
                                                              "no")) \
                    and i + 1 < len(words) and texts[i + 1] in NUMBER_WORDS \
                    and (texts[i + 1] != "one" or (i + 2 < len(texts)
                                                   and texts[i + 2] in NUMBER_WORDS)):
                got = number_at(texts, i + 1)
                if got:
                    value, end = got
                    out.append(Word(str(value), words[i + 1].at))
                    i = end
                    continue
            i += 1
        return out

    # ---------------------------------------------------------------- mentions
    def _mentions(self, texts: list[str]) -> dict[int, tuple[int, frozenset[str], str]]:
        """start -> (end, rooms, kind) of each name of a place in ``texts``."""
        out: dict[int, tuple[int, frozenset[str], str]] = {}
        folded = [_fold(t) for t in texts]
        i = 0
        while i < len(texts):
            hit = None
            for size in range(min(self.longest_place, len(texts) - i), 0, -1):
                key = tuple(folded[i:i + size])
                if key in self.places:
                    hit = (i + size, self.places[key], "place")
                    break
            if hit:
                end = hit[0]
                # "the microscopy lab": the kind word after a place's name is part of it
                if end < len(texts) and KIND_WORDS.get(texts[end]) is not None and any(
                        self.kinds.get(r) == KIND_WORDS[texts[end]] for r in hit[1]):
                    end += 1
                out[i] = (end, hit[1], hit[2])
                i = end
                continue
            if texts[i] in self.bare_numbers and not (i > 0 and texts[i - 1] in KIND_WORDS) \
                    and _noun_after(texts, i + 1)[0] is None:
                out[i] = (i + 1, self.bare_numbers[texts[i]], "room")
            elif texts[i] in self.short_numbers and i > 0 and \
                    texts[i - 1] in ("into", "enter", "entering") and \
                    _noun_after(texts, i + 1)[0] is None:
                out[i] = (i + 1, self.short_numbers[texts[i]], "room")
            i += 1
        for mn in self.index.mentions(texts):
            if any(s <= mn.start < e[0] for s, e in out.items()):
                continue
            if mn.kind in ("hall", "corridor"):
                if mn.end - mn.start >= 2:    # "hall 2": a hall by name
                    out[mn.start] = (mn.end, mn.nodes, mn.kind)
                continue
            out[mn.start] = (mn.end, mn.nodes, mn.kind)
        return out

    def _landmark_at(self, texts: list[str], i: int) -> tuple[str, int] | None:
        if i + 1 < len(texts) and texts[i].isalpha() and texts[i + 1].isalpha():
            joined = (landmark_key(texts[i] + texts[i + 1]),)
            if joined in self.landmark_phrases:       # "notice board" where the map says
                return self.landmark_phrases[joined], i + 2      # "noticeboard"
        for size in range(min(self.longest_landmark, len(texts) - i), 0, -1):
            key = tuple(landmark_key(t) for t in texts[i:i + size])
            if key in self.landmark_phrases:
                return self.landmark_phrases[key], i + size
        return None

    # ---------------------------------------------------------------- scanning
    def _scan(self, texts: list[str], start: str | None) -> list[Item]:
        names = self._mentions(texts)
        items: list[Item] = []
        n = len(texts)
        i = 0

        def nxt(j, k=1):
            return texts[j + k] if j + k < n else ""

        while i < n:
            t = texts[i]
            if i in names:
                end, rooms, kind = names[i]
                items.append(Item("name", i, end, extra={"rooms": rooms, "kind": kind}))
                i = end
                continue
            lm = self._landmark_at(texts, i)
            if lm is None and landmark_key(t) in LANDMARKS and t not in DOOR_NOUNS and \
                    t not in OPEN_AREAS and t not in CORRIDOR_NOUNS:
                lm = (landmark_key(t), i + 1)     # a landmark this map does not have
            if lm is not None and t not in DOOR_NOUNS:
                key, end = lm
                items.append(Item("landmark", i, end, anchor=Anchor(" ".join(texts[i:end]),
                                                                    landmark=key)))
                i = end
                continue
            if t in ("dont", "not", "never", "avoid") or (t in ("ignore", "skip", "miss",
                                                                "skipping", "ignoring")
                                                          and not _number_word(nxt(i))
                                                          and nxt(i, 2) != "two"):
                items.append(Item("negate", i, i + 1))
            elif t in EXIT_WORDS or (t == "out" and (i == 0 or texts[i - 1] in OUT_VERBS
                                                     or nxt(i) == "of" or nxt(i) in SIDES)):
                items.append(Item("exit", i, i + 1))
            elif t.startswith("#"):
                it = self._ordinal(texts, i)
                items.append(it)
                i = max(it.end, i + 1)
                continue
            elif t in LAST_WORDS and not (t == "far" and nxt(i) != "end"):
                minus = 1 if i > 0 and texts[i - 1] in ("#2", "second", "next") else 0
                if nxt(i) in ("end",):
                    items.append(Item("end", i, i + 2))
                    i += 2
                    continue
                noun, end = _noun_after(texts, i + 1)
                items.append(Item("last", i, end, noun=noun, n=minus))
                i = end
                continue
            elif t == "penultimate":
                noun, end = _noun_after(texts, i + 1)
                items.append(Item("last", i, end, noun=noun, n=1))
                i = end
                continue
            elif t in NEXT_WORDS and nxt(i) != "to" and nxt(i) not in CORNER_WORDS | OPEN_AREAS:
                # "next to the kitchen" is a relation, "the next corner" a corner, "the next
                # hall" a hall
                noun, end = _noun_after(texts, i + 1)
                if noun is None and nxt(i) in ("left", "right"):
                    noun = "corridor"
                items.append(Item("next", i, end, noun=noun))
                i = end
                continue
            elif t in END_WORDS and (i == 0 or texts[i - 1] != "dead" or True):
                items.append(Item("end", i, i + 1))
            elif t in CORNER_WORDS:
                items.append(Item("corner", i, i + 1))
            elif t in JUNCTION_NOUNS and t != "cross" and t != "t" or \
                    (t == "t" and i > 0 and texts[i - 1] in ("the", "a")):
                items.append(Item("junction", i, i + 1))
            elif t in ("straight", "straightforward", "ahead", "forward", "forwards"):
                items.append(Item("straight", i, i + 1))
            elif t in ("cross", "crossing", "traverse", "through", "across", "thru", "into",
                       "enter", "via") or (t in ("in", "over") and i > 0 and texts[i - 1] in (
                           "straight", "ahead", "on")):
                hall = self._hall_after(texts, i, names)
                if hall is not None:
                    _side_before_hall(items, hall, texts)
                    items.append(hall)
                    i = hall.end
                    continue
                if t in ("across",) or (t == "cross" and nxt(i) in ("the", "over")):
                    items.append(Item("across", i, i + 1))
                elif t in ("into", "enter"):
                    items.append(Item("enter", i, i + 1))
            elif t in ("at", "in", "reach", "reaching", "reached", "arrive", "arriving",
                       "past", "passing", "pass") and self._hall_after(texts, i, names, weak=True):
                hall = self._hall_after(texts, i, names, weak=True)
                if t in ("past", "passing", "pass"):
                    hall.extra["straight"] = True        # "past hall 0": straight through
                else:
                    _side_before_hall(items, hall, texts)
                items.append(hall)
                i = hall.end
                continue
            elif t in ("opposite", "facing"):
                items.append(Item("across", i, i + 1))
            elif t in ("pass", "passing", "past", "passed", "skip", "skipping", "count",
                       "counting", "ignore", "miss", "let", "leave", "after", "by"
                       ) and self._count_at(texts, i + 1):
                it = self._count_at(texts, i + 1)
                it.start = i
                items.append(it)
                i = it.end
                continue
            elif _number_word(t) and t not in ("a", "an", "one") and \
                    _noun_after(texts, i + 1)[0] in ("door", "corridor") and \
                    nxt(i) not in ("turn", "way", "exit", "go", "make"):
                # "two doors down on the right", "three doors after the lifts"
                noun, end = _noun_after(texts, i + 1)
                items.append(Item("nth", i, end, n=_count_value(t), noun=noun,
                                  extra={"counted": True}))
                i = end
                continue
            elif t in AFTER_WORDS or t in BEFORE_WORDS or t in ("between",) or (
                    t in AT_WORDS and t not in ("at", "with")) or (
                    t == "at" and self._landmark_at(texts, i + 2 if nxt(i) == "the" else i + 1)
                    is not None):
                # "at" says where a door is only before a landmark of the map ("the door at
                # the water fountain"); "at the end", "at the T" are turns and ends
                items.append(Item("relation", i, i + 1,
                                  relation="after" if t in AFTER_WORDS else
                                  "before" if t in BEFORE_WORDS else "at"))
            elif t == "next" and nxt(i) == "to":
                items.append(Item("relation", i, i + 2, relation="at"))
            elif t == "right" and (i == 0 or texts[i - 1] not in TURN_VERBS | {
                    "a", "the", "hard", "sharp", "your", "my", "on", "to"}) \
                    and nxt(i) in AFTER_WORDS | BEFORE_WORDS | {"next", "by",
                                                                         "opposite", "at",
                                                                         "beside", "there",
                                                                         "here", "away"}:
                pass                      # "right after the kitchen": immediately, no side
            elif t in ("go", "walk", "head", "step", "get") and nxt(i) in ("in", "inside") and \
                    nxt(i, 2) in ("on", "at", "there", "here", "", ",", ".", "and", "then"):
                items.append(Item("enter", i, i + 2))     # "go in on the right": the door
                i += 2
                continue
            elif t in TURN_VERBS or t in ("left", "right") or t in ("l", "r", "lt", "rt"):
                it = self._turn(texts, i)
                if it is not None and any(i < s < it.end for s in names):
                    it = None            # "go into first aid": a place's name, not a turn
                if it is not None:
                    items.append(it)
                    i = max(it.end, i + 1)
                    continue
            elif t in ("around", "round") and nxt(i) in ("the", "a") and \
                    nxt(i, 2) in CORNER_WORDS:
                # "round the corner to the left": one turn, at the corner, that way
                side = next((SIDES[texts[j]] for j in range(i + 3, min(i + 6, len(texts)))
                             if texts[j] in ("left", "right")
                             and all(w in ("to", "the", "your") for w in texts[i + 3:j])), None)
                end = i + 3 if side is None else texts.index(("left", "right")[side], i + 3) + 1
                if side is None:
                    items.append(Item("around", i, end))
                else:
                    items.append(Item("turn", i, end, side=side, extra={"at_end": True}))
                i = end
                continue
            elif t in ("bends", "curves") or (t in ("turns",) and i > 0
                                              and texts[i - 1] in ("it", "corridor",
                                                                   "hallway", "hall")):
                items.append(Item("around", i, i + 1))
            elif t in DOOR_NOUNS and t not in ("one", "ones", "opening", "destination"):
                items.append(Item("door", i, i + 1))
            elif t in SIDE_CORRIDOR_NOUNS:
                # a corridor said by itself: an anchor where a relation names it ("past the
                # hallway on your right", "after that corridor")
                items.append(Item("corridor", i, i + 1))
            i += 1
        return items

    def _ordinal(self, texts: list[str], i: int) -> Item:
        """``#2 door on the left``, ``#3 left``, ``#2 on the right door``, ``#1 corridor``,
        ``#2 to last``."""
        n = int(texts[i][1:])
        j = i + 1
        if j + 1 < len(texts) and texts[j] in ("to", "from") and texts[j + 1] in LAST_WORDS:
            noun, end = _noun_after(texts, j + 2)
            return Item("last", i, end, noun=noun, n=n - 1)
        if j < len(texts) and texts[j] in LAST_WORDS:
            noun, end = _noun_after(texts, j + 1)
            return Item("last", i, end, noun=noun, n=n - 1)
        side = None
        if j < len(texts) and texts[j] in ("left", "right", "l", "r"):
            side = SIDES[texts[j]]
            j += 1
            if j < len(texts) and texts[j] in ("hand", "side", "handside"):
                j += 1
        noun, end = _noun_after(texts, j)
        if noun is None and side is not None:
            noun = None          # "the second left": a turn or a door, by what surrounds it
        return Item("nth", i, end if noun else j, n=n, side=side, noun=noun)

    def _count_at(self, texts: list[str], i: int) -> Item | None:
        """``three doors [on your left]``, ``the first two (doors)``, ``2 rooms``."""
        j = i
        if j < len(texts) and texts[j] in ("the", "by", "over"):
            j += 1
        if j < len(texts) and texts[j] in ("#1",) and j + 1 < len(texts) and \
                _number_word(texts[j + 1]):
            j += 1                    # "the first two"
        if j >= len(texts) or not _number_word(texts[j]):
            return None
        value = _count_value(texts[j])
        noun, end = _noun_after(texts, j + 1)
        if noun is None and j + 1 < len(texts) and _fold(texts[j + 1]) in self.room_nouns:
            noun, end = "door", j + 2
        if noun is None and j + 1 < len(texts) and texts[j + 1] in ("l", "r"):
            # terse: "pass 4 L, next one", "skip 1 R, then in": doors on that side
            return Item("count", i, j + 2, n=value, noun="door", side=SIDES[texts[j + 1]])
        if noun is None:
            if texts[j - 1] in ("#1",):      # "skip the first two"
                return Item("count", i, j + 1, n=value, noun="door")
            return None
        return Item("count", i, end, n=value, noun=noun)

    def _hall_after(self, texts, i, names, weak: bool = False) -> Item | None:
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

    def _turn(self, texts: list[str], i: int) -> Item | None:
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
            if self._into_door(texts, end) or self._enters_soon(texts, end):
                # "turn left into the next doorway", "make a right to enter office 4": the
                # side of the door entered, not a turn at a junction
                return Item("side", i, end, side=side, extra={"role": "goal"})
            return Item("turn", i, end, side=side, n=nth)
        if j < len(texts) and texts[j].startswith("#") and t in ("take", "make", "turn",
                                                                  "go", "hang"):
            it = self._ordinal(texts, j)
            if it.noun in (None, "corridor"):
                it.kind = "turn_nth"
                it.start = i
                return it
        return None

    def _enters_soon(self, texts: list[str], j: int) -> bool:
        """``turn right just past the table to enter office 12``: the turn is the entry, said
        a few words on in the same clause."""
        for k in range(j, min(len(texts), j + 7)):
            if texts[k] in BREAKS or texts[k] in ("and", "then"):
                return False
            if texts[k] == "to" and k + 1 < len(texts) and texts[k + 1] == "enter":
                return True
            if texts[k] == "into" and self._into_door(texts, k):
                return True
        return False

    def _into_door(self, texts: list[str], j: int) -> bool:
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

    # ---------------------------------------------------------------- assembly
    def _assemble(self, items: list[Item], texts: list[str], start: str | None) -> Sketch:
        sk = Sketch()
        clause = _clauses(texts)
        _mark_negations(items, clause)
        _attach_sides(items, texts, clause)
        goal = DoorSpec()
        last_anchor: Anchor | None = None
        pending_end = False            # "go to the end (and) turn left"
        pending_after: Anchor | None = None
        seen_move = False              # a movement after the exit
        turns: list[TurnSpec] = []
        goal_items: list[Item] = []

        def anchor_of(k: int) -> Anchor | None:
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

        roles = {}
        for k, it in enumerate(items):
            if it.kind == "name":
                roles[k] = self._role(items, k, texts, start)
        # a room is not both: "walk until the kitchen; the room opposite the kitchen" names
        # the kitchen twice, and the second says it is where the goal is counted from
        anchored = {items[k].extra["rooms"] for k, r in roles.items() if r == "anchor"}
        for k, r in roles.items():
            if r == "goal" and items[k].extra["rooms"] and items[k].extra["rooms"] in anchored:
                roles[k] = "anchor"
        # one pass in order, so "after it" is the anchor said last before it: a room (not
        # the start), a landmark, a side corridor or a crossing
        said_last: tuple[int, Anchor] | None = None
        for k, it in enumerate(items):
            if it.kind == "relation":
                # "...; at the waiting area go left. The second door after that": a turn or a
                # hall since the place said last is what "that" means, so no place is
                turned = said_last is not None and any(
                    items[j].kind in ("turn", "turn_nth", "hall") and not items[j].negated
                    for j in range(said_last[0] + 1, k))
                last_anchor = said_last[1] if said_last and not turned else None
                it.anchor = anchor_of(k)
                if it.anchor is not None and said_last is not None and \
                        it.anchor is said_last[1] and items[said_last[0]].kind == "name":
                    roles[said_last[0]] = "anchor"      # "office 433 ...; the next door after it"
            elif it.kind == "across" and said_last is not None and \
                    _refers_back(texts, it.end) and items[said_last[0]].kind == "name":
                roles[said_last[0]] = "anchor"          # "room 712 ...; the one opposite it"
                it.anchor = said_last[1]
            elif it.kind == "name" and roles[k] not in ("start", "anchor") and \
                    _is_subject(texts, it.end):
                # "office 624 is the next door": the goal, no anchor ("the room opposite the
                # kitchen is the one" keeps the kitchen an anchor)
                roles[k] = "goal"
            elif it.kind in ("name", "landmark") and _describes_corridor(items, k, texts):
                continue                 # "the corridor to the lifts; ... after it": the corridor
            elif it.kind == "name" and roles[k] != "start":
                said_last = (k, Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"],
                                       kind=it.extra["kind"] if not it.extra["rooms"] else None,
                                       side=it.side))
            elif it.kind == "landmark":
                if it.side is not None:
                    it.anchor = dataclasses.replace(it.anchor, side=it.side)
                said_last = (k, it.anchor)
            elif it.kind in ("corridor", "junction"):
                said_last = (k, Anchor(" ".join(texts[it.start:it.end]), corridor=True,
                                       side=it.side))
        last_anchor = None
        first_move_done = False
        hall_open = False               # a hall entered whose way out is not said yet
        for k, it in enumerate(items):
            if it.negated and it.kind in ("turn", "turn_nth", "side", "nth", "next"):
                it.extra["dropped"] = True
                continue
            if it.kind == "exit":
                continue
            if it.kind == "name":
                role = roles[k]
                if role == "start":
                    sk.start_named |= it.extra["rooms"]
                elif role == "goal" and not it.negated:
                    goal.rooms = it.extra["rooms"]
                    goal.kind = it.extra["kind"] if it.extra["kind"] in ROOM_KINDS else None
                    goal_items.append(it)
                if role != "start":
                    last_anchor = Anchor(" ".join(texts[it.start:it.end]),
                                         rooms=it.extra["rooms"],
                                         kind=it.extra["kind"] if not it.extra["rooms"]
                                         else None)
                    if role == "anchor":
                        pass
                continue
            if it.kind == "landmark":
                last_anchor = it.anchor
                continue
            if it.kind == "relation":
                if it.anchor is not None and not it.negated:
                    if it.relation == "after":
                        pending_after = it.anchor
                        sk.passes.append((len(turns), it.anchor))
                    it.extra["anchor"] = it.anchor
                continue
            if it.kind in ("end", "corner"):
                pending_end = True
                it.extra["pos"] = len(turns)
                goal_items.append(it)
                continue
            if it.kind == "across":
                goal_items.append(it)
                continue
            if it.kind == "hall":
                spec = TurnSpec(None, hall=True)
                spec.plain = it.extra.get("plain", False)
                if it.side is not None:
                    spec.direction = ("left", "right")[it.side]
                elif it.extra.get("straight"):
                    spec.direction = "straight"
                turns.append(spec)
                # "enter hall 0 and take the corridor to your right": the next turn said is
                # the way out of the hall
                hall_open = spec.direction is None
                pending_end = False
                pending_after = None
                seen_move = True
                continue
            if it.kind == "junction" and it.extra.get("straight"):
                turns.append(TurnSpec("straight"))
                seen_move = True
                continue
            if it.kind in ("turn", "side", "turn_nth", "around"):
                if it.kind == "side" and it.extra.get("role") == "goal":
                    goal_items.append(it)
                    continue
                side = it.side
                if it.kind == "around" and side is None:
                    turns.append(TurnSpec(None, at_end=True))
                    seen_move = True
                    continue
                if side is None:
                    continue
                if hall_open and turns and it.kind != "turn_nth" and not it.n:
                    turns[-1].direction = ("left", "right")[side]
                    hall_open = False
                    continue
                # the first side word before any movement is the exit's
                if not first_move_done and sk.exit is None and not seen_move and \
                        it.kind != "turn_nth" and self._is_exit_side(items, k, texts):
                    sk.exit = side
                    first_move_done = True
                    continue
                spec = TurnSpec(("left", "right")[side], nth=it.n if it.kind != "side" or
                                it.n else None)
                if it.kind == "turn_nth":
                    spec.nth = it.n
                if it.extra.get("at_end") or pending_end:
                    spec.at_end = True
                if pending_after is not None and spec.nth is None:
                    spec.after = pending_after
                turns.append(spec)
                pending_end = False
                pending_after = None
                seen_move = True
                first_move_done = True
                continue
            if it.kind in ("nth", "next", "last", "count", "door", "enter"):
                hall_open = False
                if it.kind == "nth" and it.noun is None and it.side is not None and any(
                        o.kind in ("nth", "next", "last", "count") and not o.negated
                        for o in items[k + 1:]):
                    it.noun = "corridor"      # "then the first right, and the third door"
                if it.kind == "nth" and it.noun == "corridor":
                    spec = TurnSpec(("left", "right")[it.side] if it.side is not None
                                    else None, nth=it.n)
                    turns.append(spec)
                    seen_move = True
                    continue
                if it.kind == "next" and it.noun == "corridor" and k + 1 < len(items) and \
                        items[k + 1].kind == "turn" and items[k + 1].start - it.end <= 1:
                    continue          # "at the next junction turn right": where the turn is
                goal_items.append(it)
                continue
            if it.kind == "straight":
                if hall_open and turns:
                    turns[-1].direction = "straight"   # "into the lobby, straight on"
                    hall_open = False
                continue
        # the goal door, from the last door items
        self._goal(goal_items, items, goal, texts, turns)
        if sk.exit is None:
            across = [g for g in goal_items if g.kind == "across"]
            if across and not turns and goal.nth is None and not goal.last and \
                    goal.anchor is None:
                sk.exit = ACROSS_EXIT
            elif len(turns) == 1 and turns[0].plain and turns[0].direction in (None,
                                                                              "straight") and \
                    goal.nth is None and not goal.last and goal.side is None:
                # "leave office 3 and cross the hall to the bathroom": the room across
                sk.exit = ACROSS_EXIT
                turns = []
        sk.turns = turns
        sk.goal = goal
        movement = any(it.kind in ("turn", "turn_nth", "side", "nth", "next", "last", "count",
                                   "end", "corner", "hall", "exit", "relation", "around",
                                   "across", "junction")
                       and not it.extra.get("dropped") for it in items)
        if goal.rooms and not movement:
            sk.destination = True
        sk.unread = [texts[it.start] for it in items if it.kind in ("side",)
                     and it.extra.get("unplaced")]
        return sk

    def _is_exit_side(self, items, k, texts) -> bool:
        """Whether side item ``k`` is the exit's: the first turn of the walk, said before any
        run, count or landmark (``exit and turn left``, ``take a right out of the door``,
        ``left out of office 3``)."""
        for it in items[:k]:
            if it.kind in ("end", "corner", "landmark", "relation", "count", "nth", "hall",
                           "next", "junction", "around") and not it.extra.get("dropped"):
                return False
            if it.kind == "corridor" and _walked_to(texts, it.start):
                return False     # "go up to the main corridor and turn right": a run first
        return True

    def _role(self, items, k, texts, start) -> str:
        """start, anchor or goal: what a named place is to the route."""
        it = items[k]
        rooms = it.extra["rooms"]
        before = texts[max(0, it.start - 3):it.start]
        if start is not None and (rooms == frozenset([start]) or
                                  (start in rooms and it.start == 0)):
            return "start"      # "104 -> out R": a number said first that the start bears
        if any(w in START_CUES for w in before[-2:]) and k <= 2 and not any(
                items[j].kind in ("turn", "turn_nth", "nth", "hall") for j in range(k)) and \
                not any(w in ("bring", "take", "lead", "guide", "show", "get")
                        for w in texts[max(0, it.start - 4):it.start]):
            return "start"          # "you bring me in the kitchen" is where to go
        prev = items[k - 1] if k > 0 else None
        if prev is not None and prev.kind == "relation" and prev.end >= it.start - 2:
            return "anchor"
        if prev is not None and prev.kind == "across" and prev.end >= it.start - 3:
            return "anchor"
        if before and before[-1] in ("past", "passing", "pass"):
            return "anchor"
        nxt = items[k + 1] if k + 1 < len(items) else None
        if nxt is not None and nxt.kind == "corridor" and nxt.start == it.end:
            return "anchor"        # "into the pool corridor": where the corridor leads
        return "goal"

    def _goal(self, goal_items, items, goal: DoorSpec, texts, turns) -> None:
        """Which door: the last count or door item after the last turn, with its side, its
        count and the anchor it is counted from."""
        tail = [g for g in goal_items]
        # the side of the goal door: the last side word said with a door item, or a bare side
        # said after the last turn
        for g in reversed(tail):
            if g.kind in ("nth", "next", "last", "count", "door", "enter", "side", "name") and \
                    g.side is not None:
                goal.side = g.side
                break
        if goal.side is None:
            # "not the 1st door on R - the 2nd": the side of a door taken back still holds
            for g in reversed(items):
                if g.negated and g.kind in ("nth", "next", "door") and g.side is not None:
                    goal.side = g.side
                    break
        counted = [g for g in tail if g.kind in ("nth", "next", "last", "count")]
        taken_back = [g for g in items if g.negated and g.kind in ("nth", "next")]
        if taken_back and not [g for g in counted if g.kind != "next"] and \
                _says_the_one_after(texts, taken_back[-1].end):
            # "don't take the first door on your left, take the one after (that)"
            g = taken_back[-1]
            goal.nth = (g.n if g.kind == "nth" and g.n else 1) + 1
            if goal.side is None:
                goal.side = g.side
            anchor = self._anchor_near(items, items.index(g), texts)
            if anchor is not None:
                goal.relation, goal.anchor = "after", anchor
            counted = []
        elif counted:
            g = counted[-1]
            idx = items.index(g)
            anchor = self._anchor_near(items, idx, texts)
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
                prev_count = [h for h in items[:idx] if h.kind == "count" or (
                    h.kind == "nth" and h.extra.get("counted"))]
                if prev_count:
                    # "pass the kitchen, then two more doors, and take the next one": counted
                    # from what the count is counted from
                    goal.nth = (prev_count[-1].n or 0) + 1
                    c = items.index(prev_count[-1])
                    anchor = self._anchor_near(items, c, texts) or \
                        self._last_anchor_before(items, c, texts)
                    if goal.side is None and prev_count[-1].side is not None:
                        goal.side = prev_count[-1].side
                else:
                    goal.nth = 1
                    if anchor is None:
                        anchor = self._last_anchor_before(items, idx, texts, goal.rooms)
            else:
                goal.nth = g.n
            if anchor is not None and not goal.last:
                goal.relation, goal.anchor = "after", anchor
            elif anchor is not None and goal.last:
                goal.relation, goal.anchor = "before", anchor
        else:
            # "the door by the plant", "just before the fire extinguisher", "across from X"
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
                    a = g.anchor or self._anchor_after(items, items.index(g), texts)
                    if a is not None:
                        goal.relation, goal.anchor = "across", a
                    break
                if g.kind in ("turn", "turn_nth", "hall"):
                    break
        if goal.anchor is not None and _says_same_side(texts):
            goal.same_side = True                 # "the next door after it on the same side"
            if goal.anchor.side is not None:
                goal.side = goal.anchor.side
        elif goal.side is None and goal.anchor is not None and goal.anchor.side is not None \
                and not goal.anchor.corridor and goal.relation in ("before", "at"):
            # "the one right before reception on your right": the side said with the place
            # the door is beside is the door's (a side corridor's side is not)
            goal.side = goal.anchor.side
        ends = [g for g in goal_items if g.kind in ("end", "corner")
                and g.extra.get("pos") == len(turns)]
        if ends and not goal.last and goal.nth is None and ends[-1].kind == "end":
            goal.at_end = True
        if ends and ends[-1].kind == "corner" and goal.relation is None and not goal.nth:
            if any(g.kind == "last" for g in counted):
                pass

    def _anchor_near(self, items, idx, texts) -> Anchor | None:
        """The anchor a count is counted from: ``the first door after the printer``, ``after
        the fridge, the next door``, ``two doors past the lifts``."""
        clause = _clauses(texts)
        for it in items[idx + 1:idx + 3]:
            if clause[it.start] != clause[items[idx].start] and items[idx].kind == "nth":
                break      # "the 4th door on your left, just past the tank": where it is
            if it.kind == "relation" and it.relation == "after" and it.anchor is not None:
                return it.anchor
            if it.kind == "relation" and it.relation == "before" and it.anchor is not None:
                return it.anchor
            if it.kind in ("turn", "nth", "hall", "exit"):
                break
        for it in reversed(items[max(0, idx - 3):idx]):
            if it.kind == "relation" and it.relation == "after" and it.anchor is not None:
                return it.anchor
            if it.kind in ("turn", "turn_nth", "hall", "side", "nth", "count"):
                break
        return None

    def _last_anchor_before(self, items, idx, texts, goal_rooms=frozenset()) -> Anchor | None:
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

    def _anchor_after(self, items, idx, texts) -> Anchor | None:
        for it in items[idx + 1:idx + 3]:
            if it.kind == "landmark":
                return it.anchor
            if it.kind == "name":
                return Anchor(" ".join(texts[it.start:it.end]), rooms=it.extra["rooms"],
                              kind=it.extra["kind"] if not it.extra["rooms"] else None)
        return None


def _counted_turns(items: list[Item], texts: list[str]) -> list[Item]:
    """Turns whose place is counted in words around them: "turn right at the first corridor"
    (one turn, at the first opening on the right, not a turn and then another), and "skip the
    first left and take the second" (the second opening on the left)."""
    out: list[Item] = []
    k = 0
    while k < len(items):
        it = items[k]
        nxt = items[k + 1] if k + 1 < len(items) else None
        if it.kind == "turn" and it.side is not None and nxt is not None and \
                nxt.kind == "nth" and nxt.noun == "corridor" and nxt.side in (None, it.side) \
                and all(w in ("at", "the", "into", "onto", "down", "on") for w in
                        texts[it.end:nxt.start]) and it.end < nxt.start:
            out.append(Item("turn_nth", it.start, nxt.end, side=it.side, n=nxt.n))
            k += 2
            continue
        if it.kind == "negate" and nxt is not None and nxt.kind == "nth" and \
                nxt.side is not None and nxt.noun is None and k + 2 < len(items):
            then = items[k + 2]
            if then.kind in ("turn_nth", "nth") and then.side is None and then.noun is None \
                    and then.n and then.start - nxt.end <= 4:
                out.append(Item("turn_nth", it.start, then.end, side=nxt.side, n=then.n))
                k += 3
                continue
        out.append(it)
        k += 1
    return out


def _side_before_hall(items: list[Item], hall: Item, texts: list[str]) -> None:
    """"then right at the lobby", "go left through the lobby": the side said just before a
    hall is the way out of it, not a turn of its own nor the exit's side."""
    j = hall.start - 1
    if j < 0 or texts[j] not in ("left", "right"):
        return
    own = items[-1] if items and items[-1].kind in ("side", "turn") and \
        items[-1].end == hall.start else None
    earlier = items[:-1] if own is not None else items
    if not any(it.kind in ("side", "turn", "turn_nth") for it in earlier):
        return         # "out of the laundry go right through the lobby": the exit's side
    if own is not None:
        items.pop()
    hall.side = SIDES[texts[j]]


def _says_the_one_after(texts: list[str], j: int) -> bool:
    """Whether ``texts[j:]`` goes on to the door after one taken back: "the one after (it)",
    "the next one", "the one after that"."""
    rest = texts[j:j + 12]
    return any(rest[k] in ("one", "door") and k + 1 < len(rest) and rest[k + 1] in
               ("after", "past", "beyond") for k in range(len(rest))) or \
        any(rest[k] in NEXT_WORDS for k in range(len(rest)))


def _describes_corridor(items, k: int, texts: list[str]) -> bool:
    """Whether item ``k`` (a room or a landmark) only says where the side corridor said just
    before it leads: "the hallway to the server room", "the corridor for the lifts"."""
    if k == 0 or items[k - 1].kind != "corridor":
        return False
    between = texts[items[k - 1].end:items[k].start]
    return bool(between) and between[0] in ("to", "for", "towards", "toward", "into") and \
        all(w in ("to", "for", "towards", "toward", "into", "the", "a") for w in between)


def _refers_back(texts: list[str], j: int) -> bool:
    """Whether the words at ``texts[j]`` point back at what was said before: "(opposite) it",
    "(across) from it", "(facing) that one"."""
    rest = texts[j:j + 2]
    if rest[:1] in (["from"], ["of"]):
        rest = rest[1:]
    return bool(rest) and rest[0] in ("it", "that", "this")


def _is_subject(texts: list[str], j: int) -> bool:
    """Whether the name ending at ``texts[j]`` is the subject of "is the ... door" (the goal
    said first: "the registry is the first door on your left after that")."""
    rest = texts[j:j + 6]
    if not rest or rest[0] not in ("is", "are", "will", "s", "should", "would"):
        return False
    return any(w in DOOR_NOUNS or w.startswith("#") or w in NEXT_WORDS or w in LAST_WORDS
               for w in rest[1:])


def _says_same_side(texts: list[str]) -> bool:
    return any(texts[k] == "same" and k + 1 < len(texts) and texts[k + 1] in ("side", "wall")
               for k in range(len(texts)))


def _fold(word: str) -> str:
    return word[:-1] if len(word) > 3 and word.endswith("s") and not word.endswith("ss") \
        else word


def _number_word(t: str) -> bool:
    return t.isdigit() or t in COUNT_WORDS


def _count_value(t: str) -> int:
    return int(t) if t.isdigit() else COUNT_WORDS[t]


def _noun_after(texts: list[str], j: int) -> tuple[str | None, int]:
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


def _join_apostrophes(words: list[Word]) -> list[Word]:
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


def _clauses(texts: list[str]) -> list[int]:
    """The clause index of each word: a new clause at punctuation and at "then"."""
    out, c = [], 0
    for t in texts:
        if t in BREAKS or t in ("then",):
            c += 1
        out.append(c)
    return out


def _mark_negations(items: list[Item], clause: list[int]) -> None:
    """A negation covers the items after it in its clause until "but" / "instead" (``don't
    take the first left``, ``not the kitchen``, ``ignore the first corridor``)."""
    for k, it in enumerate(items):
        if it.kind != "negate":
            continue
        for other in items[k + 1:]:
            if clause[min(other.start, len(clause) - 1)] != clause[it.start]:
                break
            if other.kind in ("negate",):
                break
            other.negated = True
            if other.kind in ("turn", "turn_nth", "nth", "side", "next", "name", "door",
                              "last"):
                break


def _attach_sides(items: list[Item], texts: list[str], clause: list[int]) -> None:
    """Give each item that needs a side the side word said with it: after it in its clause
    (``the second door on your left``, ``exit to the right``), or right before it (``the left
    door``). A side word so used is no item of its own."""
    needs = ("nth", "next", "last", "count", "door", "enter", "hall", "exit", "turn_nth",
             "relation", "across", "junction", "straight", "end", "corridor", "name",
             "landmark")
    for k, it in enumerate(items):
        if it.kind not in needs or it.side is not None:
            continue
        # the words of a name or landmark said between do not part an item from its side
        # ("exit office 408 to the left")
        spoken = {x for o in items[k + 1:k + 4] if o.kind in ("name", "landmark", "relation")
                  for x in range(o.start, o.end)}
        if it.kind == "exit":
            spoken |= {x for x in range(it.end, min(len(texts), it.end + 6))
                       if texts[x] in ("from", "out")}      # "exit from room 116 to the right"
        for other in items[k + 1:k + 4]:
            if other.kind == "side" and not other.extra.get("taken") and \
                    clause[other.start] == clause[it.start] and other.start - it.end <= 6 and \
                    all(texts[x] in SKIPPABLE or texts[x] in DOOR_NOUNS or x in spoken
                        for x in range(it.end, other.start)):
                if it.kind in ("exit",) or it.kind in ("hall", "junction", "straight",
                                                        "end"):
                    # "exit left", "cross the hall to the left": the side is the exit's or
                    # the hall's way out; after the end: a turn there
                    if it.kind == "end":
                        other.extra["at_end"] = True
                        break
                    if it.kind == "hall":
                        it.side = other.side
                        other.extra["taken"] = True
                    elif it.kind == "exit":
                        other.kind = "turn"        # the exit's side, read as its first turn
                    break
                it.side = other.side
                if it.kind in ("name", "landmark"):
                    break             # "the kitchen on your left": noted, still the door's
                other.extra["taken"] = True
                other.kind = "taken-side"
                break
            if other.kind not in ("side",):
                if other.kind in ("landmark", "relation", "name"):
                    continue
                break
        if it.kind == "hall" and not it.extra.get("straight") and it.side is None and \
                any(o.kind == "straight" and o.start - it.end <= 1 for o in items[k + 1:k + 2]):
            it.extra["straight"] = True         # "cross the waiting area straight"
        if it.kind == "straight":
            # "straight through the intersection", "straight across the hall"
            for other in items[k + 1:k + 3]:
                if other.kind == "junction":
                    other.extra["straight"] = True
                    break
                if other.kind == "hall":
                    other.extra["straight"] = True
                    break
    # a bare side word after "enter", a door noun or "it's on": the goal's side
    for k, it in enumerate(items):
        if it.kind != "side" or it.extra.get("taken"):
            continue
        prev = items[k - 1] if k > 0 else None
        before = texts[max(0, it.start - 3):it.start]
        if prev is not None and prev.kind in ("door", "enter", "name") and \
                clause[prev.start] == clause[it.start] and ("on" in before or "to" in before
                                                            or prev.kind == "enter"):
            it.extra["role"] = "goal"
        elif "on" in before[-2:] or ("is" in before and "on" in before):
            it.extra["role"] = "goal"
        # "the hall on the left" / "at the end turn left": turns are the default


def _walked_to(texts: list[str], i: int) -> bool:
    """Whether the words before ``texts[i]`` walk there: "up to the", "down to the main"."""
    before = texts[max(0, i - 4):i]
    return any(before[j] in ("up", "down", "along", "through") and before[j + 1] == "to"
               for j in range(len(before) - 1))


def read_route(instruction: str, m: Map, start: str | None = None) -> Sketch:
    """The route sketch of ``instruction`` on map ``m`` from ``start`` (a room)."""
    reader = m.__dict__.get("_route_reader")
    if reader is None:
        reader = m.__dict__["_route_reader"] = Reader(m)
    return reader.read(instruction, start)
