"""The route reader's scanner: an instruction's words into items
(:class:`~navplan.routes.items.Item`), left to right. At each word the first step of
:data:`STEPS` that reads something there makes its item and says where the scan goes on; a
word no step reads is skipped. Then the turns whose place is counted in words around them are
joined into one item each.
"""
from __future__ import annotations

from ..data.landmarks import LANDMARKS, landmark_key
from .items import Item, count_at, hall_after, ordinal_at, turn_at
from .map_words import MapWords
from .sketch import Anchor
from .vocabulary import (AFTER_WORDS, AT_WORDS, BEFORE_WORDS, BREAKS, CORNER_WORDS,
                         CORRIDOR_NOUNS, DOOR_NOUNS, END_WORDS, EXIT_WORDS, JUNCTION_NOUNS,
                         LAST_WORDS, NEXT_WORDS, OPEN_AREAS, OUT_VERBS, SIDE_CORRIDOR_NOUNS,
                         TURN_VERBS, count_value, is_number_word, noun_after)
from .words import SIDES


def scan_items(map_words: MapWords, texts: list[str],
               capitals: frozenset[str] | None = None) -> list[Item]:
    """The items of ``texts`` (the regularised words of one instruction) on a map;
    ``capitals``: the words the instruction typed in capitals (see :meth:`MapWords.mentions`)."""
    return counted_turns(Scanner(map_words, texts, capitals).scan(), texts)


class Scanner:
    """One instruction's scan: its words, the map's names found in them, the items so far."""

    def __init__(self, map_words: MapWords, texts: list[str],
                 capitals: frozenset[str] | None = None):
        self.map_words = map_words
        self.texts = texts
        self.names = map_words.mentions(texts, capitals)
        self.items: list[Item] = []

    def scan(self) -> list[Item]:
        i = 0
        while i < len(self.texts):
            for step in STEPS:
                went = step(self, i)
                if went is not None:
                    i = went
                    break
            else:
                i += 1
        return self.items

    def nxt(self, j: int, k: int = 1) -> str:
        return self.texts[j + k] if j + k < len(self.texts) else ""

    def add(self, item: Item) -> None:
        self.items.append(item)

    # ------------------------------------------------------------------ the steps, in order
    # each takes the word's index and returns where the scan goes on, or None where it reads
    # nothing there

    def name(self, i: int) -> int | None:
        if i not in self.names:
            return None
        end, rooms, kind = self.names[i]
        self.add(Item("name", i, end, extra={"rooms": rooms, "kind": kind}))
        return end

    def landmark(self, i: int) -> int | None:
        texts, t = self.texts, self.texts[i]
        lm = self.map_words.landmark_at(texts, i)
        if lm is None and landmark_key(t) in LANDMARKS and t not in DOOR_NOUNS and \
                t not in OPEN_AREAS and t not in CORRIDOR_NOUNS:
            lm = (landmark_key(t), i + 1)     # a landmark this map does not have
        if lm is None or t in DOOR_NOUNS:
            return None
        key, end = lm
        self.add(Item("landmark", i, end, anchor=Anchor(" ".join(texts[i:end]), landmark=key)))
        return end

    def negation(self, i: int) -> int | None:
        t = self.texts[i]
        if t in ("dont", "not", "never", "avoid") or (
                t in ("ignore", "skip", "miss", "skipping", "ignoring")
                and not is_number_word(self.nxt(i)) and self.nxt(i, 2) != "two"):
            self.add(Item("negate", i, i + 1))
            return i + 1
        return None

    def exit_word(self, i: int) -> int | None:
        t = self.texts[i]
        if t in EXIT_WORDS or (t == "out" and (i == 0 or self.texts[i - 1] in OUT_VERBS
                                               or self.nxt(i) == "of" or self.nxt(i) in SIDES)):
            self.add(Item("exit", i, i + 1))
            return i + 1
        return None

    def ordinal(self, i: int) -> int | None:
        if not self.texts[i].startswith("#"):
            return None
        it = ordinal_at(self.texts, i)
        self.add(it)
        return max(it.end, i + 1)

    def last(self, i: int) -> int | None:
        texts, t = self.texts, self.texts[i]
        if t == "penultimate":
            noun, end = noun_after(texts, i + 1)
            self.add(Item("last", i, end, noun=noun, n=1))
            return end
        if t not in LAST_WORDS or (t == "far" and self.nxt(i) != "end"):
            return None
        minus = 1 if i > 0 and texts[i - 1] in ("#2", "second", "next") else 0
        if self.nxt(i) in ("end",):
            self.add(Item("end", i, i + 2))
            return i + 2
        noun, end = noun_after(texts, i + 1)
        self.add(Item("last", i, end, noun=noun, n=minus))
        return end

    def the_next(self, i: int) -> int | None:
        t, after = self.texts[i], self.nxt(i)
        # "next to the kitchen" is a relation, "the next corner" a corner, "the next hall" a hall
        if t not in NEXT_WORDS or after == "to" or after in CORNER_WORDS | OPEN_AREAS:
            return None
        noun, end = noun_after(self.texts, i + 1)
        if noun is None and after in ("left", "right"):
            noun = "corridor"
        self.add(Item("next", i, end, noun=noun))
        return end

    def landmark_of_the_corridor(self, i: int) -> int | None:
        """The end, a corner, a junction, "straight": one word each."""
        texts, t = self.texts, self.texts[i]
        if t in END_WORDS:
            kind = "end"
        elif t in CORNER_WORDS:
            kind = "corner"
        elif t in JUNCTION_NOUNS and t != "cross" and t != "t" or \
                (t == "t" and i > 0 and texts[i - 1] in ("the", "a")):
            kind = "junction"
        elif t in ("straight", "straightforward", "ahead", "forward", "forwards"):
            kind = "straight"
        else:
            return None
        self.add(Item(kind, i, i + 1))
        return i + 1

    def crossing(self, i: int) -> int | None:
        """"cross the lobby", "through hall 1"; with no hall after it, "across" or "enter"."""
        texts, t = self.texts, self.texts[i]
        if not (t in ("cross", "crossing", "traverse", "through", "across", "thru", "into",
                      "enter", "via") or (t in ("in", "over") and i > 0 and texts[i - 1] in (
                          "straight", "ahead", "on"))):
            return None
        hall = hall_after(texts, i, self.names)
        if hall is not None:
            side_before_hall(self.items, hall, texts)
            self.add(hall)
            return hall.end
        if t in ("across",) or (t == "cross" and self.nxt(i) in ("the", "over")):
            self.add(Item("across", i, i + 1))
        elif t in ("into", "enter"):
            self.add(Item("enter", i, i + 1))
        return i + 1

    def hall_reached(self, i: int) -> int | None:
        """"at the open area", "past hall 0": a hall reached or passed by a weaker word."""
        t = self.texts[i]
        if t not in ("at", "in", "reach", "reaching", "reached", "arrive", "arriving", "past",
                     "passing", "pass"):
            return None
        hall = hall_after(self.texts, i, self.names, weak=True)
        if hall is None:
            return None
        if t in ("past", "passing", "pass"):
            hall.extra["straight"] = True        # "past hall 0": straight through
        else:
            side_before_hall(self.items, hall, self.texts)
        self.add(hall)
        return hall.end

    def opposite(self, i: int) -> int | None:
        if self.texts[i] not in ("opposite", "facing"):
            return None
        self.add(Item("across", i, i + 1))
        return i + 1

    def count(self, i: int) -> int | None:
        """"pass three doors", "skip the first two": a count of doors passed."""
        if self.texts[i] not in ("pass", "passing", "past", "passed", "skip", "skipping",
                                 "count", "counting", "ignore", "miss", "let", "leave", "after",
                                 "by"):
            return None
        it = count_at(self.texts, i + 1, self.map_words.room_nouns)
        if not it:
            return None
        it.start = i
        self.add(it)
        return it.end

    def counted_nth(self, i: int) -> int | None:
        """"two doors down on the right", "three doors after the lifts"."""
        t = self.texts[i]
        if not (is_number_word(t) and t not in ("a", "an", "one")
                and noun_after(self.texts, i + 1)[0] in ("door", "corridor")
                and self.nxt(i) not in ("turn", "way", "exit", "go", "make")):
            return None
        noun, end = noun_after(self.texts, i + 1)
        self.add(Item("nth", i, end, n=count_value(t), noun=noun, extra={"counted": True}))
        return end

    def relation(self, i: int) -> int | None:
        texts, t = self.texts, self.texts[i]
        if t in AFTER_WORDS or t in BEFORE_WORDS or t in ("between",) or (
                t in AT_WORDS and t not in ("at", "with")) or (
                t == "at" and self.map_words.landmark_at(
                    texts, i + 2 if self.nxt(i) == "the" else i + 1) is not None):
            # "at" says where a door is only before a landmark of the map ("the door at the
            # water fountain"); "at the end", "at the T" are turns and ends
            self.add(Item("relation", i, i + 1,
                          relation="after" if t in AFTER_WORDS else
                          "before" if t in BEFORE_WORDS else "at"))
            return i + 1
        if t == "next" and self.nxt(i) == "to":
            self.add(Item("relation", i, i + 2, relation="at"))
            return i + 1           # the scan goes on at "to"
        return None

    def right_away(self, i: int) -> int | None:
        """"right after the kitchen": "right" says immediately, no side."""
        if self.texts[i] == "right" and (i == 0 or self.texts[i - 1] not in TURN_VERBS | {
                "a", "the", "hard", "sharp", "your", "my", "on", "to"}) and \
                self.nxt(i) in AFTER_WORDS | BEFORE_WORDS | {"next", "by", "opposite", "at",
                                                             "beside", "there", "here", "away"} \
                and not self.turn_at_a_junction(i):
            return i + 1
        return None

    def turn_at_a_junction(self, i: int) -> bool:
        """"left out of 131, right at the crossroads": a clause that opens with "right at" a
        crossing or a corner turns there ("it's right at the end" stays "immediately")."""
        texts = self.texts
        if self.nxt(i) != "at" or (i > 0 and
                                   texts[i - 1] not in BREAKS | {"then", "and", "again"}):
            return False
        j = i + 2
        while j < len(texts) and texts[j] in ("the", "a", "next", "first", "big", "main"):
            j += 1
        return j < len(texts) and texts[j] in JUNCTION_NOUNS | CORNER_WORDS

    def go_in(self, i: int) -> int | None:
        if self.texts[i] in ("go", "walk", "head", "step", "get") and \
                self.nxt(i) in ("in", "inside") and \
                self.nxt(i, 2) in ("on", "at", "there", "here", "", ",", ".", "and", "then"):
            self.add(Item("enter", i, i + 2))     # "go in on the right": the door
            return i + 2
        return None

    def turn(self, i: int) -> int | None:
        t = self.texts[i]
        if not (t in TURN_VERBS or t in ("left", "right") or t in ("l", "r", "lt", "rt")):
            return None
        it = turn_at(self.texts, i)
        if it is not None and any(i < s < it.end for s in self.names):
            it = None            # "go into first aid": a place's name, not a turn
        if it is None:
            return i + 1
        self.add(it)
        return max(it.end, i + 1)

    def around(self, i: int) -> int | None:
        texts, t = self.texts, self.texts[i]
        if t in ("around", "round") and self.nxt(i) in ("the", "a") and \
                self.nxt(i, 2) in CORNER_WORDS:
            # "round the corner to the left": one turn, at the corner, that way
            side = next((SIDES[texts[j]] for j in range(i + 3, min(i + 6, len(texts)))
                         if texts[j] in ("left", "right")
                         and all(w in ("to", "the", "your") for w in texts[i + 3:j])), None)
            end = i + 3 if side is None else texts.index(("left", "right")[side], i + 3) + 1
            said = self.items[-1] if self.items else None
            if side is None and said is not None and said.kind in ("turn", "side") and \
                    said.side is not None and said.end == i:
                # "then left round the corner": the side said just before is this turn's
                said.kind, said.end = "turn", end
                said.extra["at_end"] = True
            elif side is None:
                self.add(Item("around", i, end))
            else:
                self.add(Item("turn", i, end, side=side, extra={"at_end": True}))
            return end
        if t in ("bends", "curves") or (t in ("turns",) and i > 0
                                        and texts[i - 1] in ("it", "corridor", "hallway",
                                                             "hall")):
            self.add(Item("around", i, i + 1))
            return i + 1
        return None

    def door_or_corridor(self, i: int) -> int | None:
        t = self.texts[i]
        if t in DOOR_NOUNS and t not in ("one", "ones", "opening", "destination"):
            self.add(Item("door", i, i + 1))
        elif t in SIDE_CORRIDOR_NOUNS:
            # a corridor said by itself: an anchor where a relation names it ("past the
            # hallway on your right", "after that corridor")
            self.add(Item("corridor", i, i + 1))
        else:
            return None
        return i + 1


# the steps in the order they are tried at each word: the first that reads something wins
STEPS = (Scanner.name, Scanner.landmark, Scanner.negation, Scanner.exit_word, Scanner.ordinal,
         Scanner.last, Scanner.the_next, Scanner.landmark_of_the_corridor, Scanner.crossing,
         Scanner.hall_reached, Scanner.opposite, Scanner.count, Scanner.counted_nth,
         Scanner.relation, Scanner.right_away, Scanner.go_in, Scanner.turn, Scanner.around,
         Scanner.door_or_corridor)


def counted_turns(items: list[Item], texts: list[str]) -> list[Item]:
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


def side_before_hall(items: list[Item], hall: Item, texts: list[str]) -> None:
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

