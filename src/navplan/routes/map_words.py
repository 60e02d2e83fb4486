"""The map's own words, as the route reader finds them in an instruction: its places' names
(folded, ordinals marked), its room numbers said bare, its landmarks (by all their words or
their last), the noun of its numbered places, and the words the spelling fixes must leave as
they are.
"""
from __future__ import annotations

from .vocabulary import fold, join_apostrophes, noun_after
from .walks import corridor_view
from .words import NUMBER_WORDS, ORDINALS, Word, number_at
from ..core.domain import KIND_WORDS, ROOM_KINDS
from ..data.landmarks import landmark_key
from ..data.names import LETTER_KINDS, name_index
from ..maps.graph import Map

# words a place may be named by that are far more often a pronoun ("IT", "US")
PRONOUNS = frozenset({"it", "us", "we", "me", "you", "he", "she", "they", "them"})

# where a place was named: start -> (end, rooms, kind)
Mentions = dict[int, tuple[int, frozenset[str], str]]


class MapWords:
    """What one map's names and landmarks are called, built once per map."""

    def __init__(self, m: Map):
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
                said = [w.text for w in join_apostrophes([Word(w, k)
                                                           for k, w in enumerate(key[1])])]
                self.places[tuple(fold(w) for w in key[1] if w != "'")] = frozenset(rooms)
                self.places[tuple(f"#{ORDINALS[w]}" if w in ORDINALS else fold(w)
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
        self.room_nouns = frozenset(fold(key[1][0]) for key in self.index.keys
                                    if key[0] == "place" and len(key[1]) == 2
                                    and key[1][1].isdigit() and key[1][0].isalpha())


    def numbers_in_names(self, words: list[Word]) -> list[Word]:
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

    def mentions(self, texts: list[str], capitals: frozenset[str] | None = None) -> Mentions:
        """start -> (end, rooms, kind) of each name of a place in ``texts``. ``capitals``: the
        words the instruction typed in capitals, where known; a place named by a pronoun
        ("IT") is then only that word in capitals ("it is the last one" names no place)."""
        out: Mentions = {}
        folded = [fold(t) for t in texts]
        i = 0
        while i < len(texts):
            hit = None
            for size in range(min(self.longest_place, len(texts) - i), 0, -1):
                key = tuple(folded[i:i + size])
                if size == 1 and capitals is not None and key[0] in PRONOUNS and \
                        key[0] not in capitals:
                    continue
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
                    and noun_after(texts, i + 1)[0] is None:
                out[i] = (i + 1, self.bare_numbers[texts[i]], "room")
            elif texts[i] in self.short_numbers and i > 0 and \
                    texts[i - 1] in ("into", "enter", "entering") and \
                    noun_after(texts, i + 1)[0] is None:
                out[i] = (i + 1, self.short_numbers[texts[i]], "room")
            i += 1
        for mn in self.index.mentions(texts):
            if any(s <= mn.start < e[0] for s, e in out.items()):
                continue
            if mn.end - mn.start == 1 and capitals is not None and \
                    texts[mn.start] in PRONOUNS and texts[mn.start] not in capitals:
                continue
            if texts[mn.start] == "lobby" and mn.end - mn.start == 1 and \
                    not any(n.startswith("L-") for n in mn.nodes):
                continue     # a lobby is a lab only in the dataset's ids (L-: lab or lobby)
            if mn.kind in ("hall", "corridor"):
                if mn.end - mn.start >= 2:    # "hall 2": a hall by name
                    out[mn.start] = (mn.end, mn.nodes, mn.kind)
                continue
            out[mn.start] = (mn.end, mn.nodes, mn.kind)
        return out

    def landmark_at(self, texts: list[str], i: int) -> tuple[str, int] | None:
        """(the landmark, end) of the map's landmark said at ``texts[i]``, if one is."""
        if i + 1 < len(texts) and texts[i].isalpha() and texts[i + 1].isalpha():
            joined = (landmark_key(texts[i] + texts[i + 1]),)
            if joined in self.landmark_phrases:       # "notice board" where the map says
                return self.landmark_phrases[joined], i + 2      # "noticeboard"
        for size in range(min(self.longest_landmark, len(texts) - i), 0, -1):
            key = tuple(landmark_key(t) for t in texts[i:i + size])
            if key in self.landmark_phrases:
                return self.landmark_phrases[key], i + size
        return None

