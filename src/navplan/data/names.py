"""A map's name index: what an instruction may call each place, and which places it names.

People name rooms by kind and number ("office 10", "Office-10", "room #3", "room number 3",
"o-10"), by kind alone where the kind is rare ("the kitchen", "a bathroom"), and on a user's
layout map by the names it gives (``places: {reception: O-3}``, ``rooms: {R-3: lab}`` makes
R-3 "lab 3" too). Both sides are read through the one tokenizer, so a name is a short run of
tokens; the index turns a map's ids and names into *keys* (kind, number) or (place, tokens)
and finds the instruction's mentions of them. Nothing here depends on a vocabulary, so a name
never seen in training ("office 107", ``O-107``) matches exactly as a known one does.

What the model reads of it (navplan.data.batch.name_codes): each word, whether it is part of a
name the map has (and of the last one named: the goal in 97-99% of the dataset's instructions
that name rooms); each triplet, whether its nodes are, or stand next to, a named place.

Measured on train (8,094 instructions): a number follows "office" 5,326 times (the office of that
number is the goal in 60% of them), "room" 2,821 (the room, or where none has that number an
office), "hall" 2,572; "the kitchen" and "the bathroom" name their kind without a number.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Sequence

from .landmarks import landmark_key
from .tokenize import tokenize
from ..core.domain import BARE_KINDS, KIND_WORDS, NODE_KINDS, ROOM_KINDS
from ..maps.graph import Map, Triplet, declared_kinds
from ..maps.position import CorridorPosition

# a kind's id letter written as a word before a number ("o-10" tokenizes as "o 10")
LETTER_KINDS = {p.lower(): kind for p, kind in NODE_KINDS.items()}
# words between a kind and its number: "room # 3", "room number 3", "office no . 3"
_FILLERS = frozenset({"#", "number", "no", "num", ".", ":", "-"})
ROOM_KIND_SET = frozenset(ROOM_KINDS)

# node codes: what a node is to an instruction (the triplet code is src * 3 + dst)
NOT_NAMED, NAMED, LAST_NAMED = 0, 1, 2
# word codes
OTHER_WORD, NAME_WORD, LAST_NAME_WORD, UNMATCHED_NAME_WORD = 0, 1, 2, 3
N_TRIPLET_CODES, N_WORD_CODES = 9, 4
# with landmarks read too (Config.name_landmarks): a word naming a landmark the map has, and a
# triplet carrying a landmark the instruction names (its code + N_TRIPLET_CODES)
LANDMARK_WORD = N_WORD_CODES


def code_counts(landmarks: bool) -> tuple[int, int]:
    """(word codes, triplet codes) the model's tables hold."""
    return (N_WORD_CODES + 1, 2 * N_TRIPLET_CODES) if landmarks else \
        (N_WORD_CODES, N_TRIPLET_CODES)


@dataclass(frozen=True)
class Mention:
    """tokens[start:end] name ``nodes`` (empty: a name the map does not have), of ``kind``
    (domain.KINDS; "place" for a map's own names)."""
    start: int
    end: int
    nodes: frozenset[str]
    kind: str = "place"


def _kind_number(tokens: Sequence[str], kind_of) -> tuple[str, str] | None:
    """(kind, number) of a name written as tokens (``o 107``, ``lab 3 b``), or None."""
    if len(tokens) < 2 or not tokens[1].isdigit():
        return None
    kind = kind_of(tokens[0])
    return (kind, "".join(tokens[1:])) if kind else None


def _joined(toks: tuple[str, ...]) -> tuple[str, ...]:
    """A name's words with each hyphen and its two neighbours made one word ("x - ray" ->
    "xray")."""
    out: list[str] = []
    k = 0
    while k < len(toks):
        if toks[k] == "-" and out and k + 1 < len(toks):
            out[-1] += toks[k + 1]
            k += 2
            continue
        out.append(toks[k])
        k += 1
    return tuple(out)


class NameIndex:
    """The keys a map's places answer to. Built once per map (:func:`name_index`)."""

    def __init__(self, m: Map):
        self.keys: dict[tuple, set[str]] = {}     # (kind, number) / (kind,) / ("place", toks)
        self.kind_of: dict[str, str] = {}         # place -> its kind
        layout_doc = m.layout
        kinds = dict(declared_kinds(m))      # a layout's rooms, a graph document's nodes
        places: set[str] = set()
        for node in m.nodes:
            places.update(node_places(node))
        for place in places:
            kind = kinds.get(place) or NODE_KINDS.get(place.split("-", 1)[0], "")
            if not kind:
                continue
            self.kind_of[place] = kind
            toks = tokenize(place)
            kn = _kind_number(toks, lambda t: LETTER_KINDS.get(t) or KIND_WORDS.get(t))
            if kn:
                self._add((kind, kn[1]), place)
                if kn[0] != kind:    # an id that says another kind than the map gives it
                    self._add(kn, place)
            elif toks:               # a free name: its own words (``lab-3b`` gives lab 3b)
                self._add(("place", tuple(toks)), place)
            self._add((kind,), place)
        for name, (target, slot) in (getattr(layout_doc, "places", {}) or {}).items():
            if slot is None:        # a named room; named slots are landmarks, see below
                words = tuple(tokenize(name))
                self._add(("place", words), target)
                if "-" in words[1:-1]:
                    # "x-ray" is typed "xray" and "x ray" too, "goods-in office" "goodsin"
                    # never, so only a hyphen between two words is taken out or joined
                    self._add(("place", tuple(t for t in words if t != "-")), target)
                    self._add(("place", _joined(words)), target)
        self.place_words = {k[1] for k in self.keys if k[0] == "place"}
        self._longest_place = max((len(w) for w in self.place_words), default=0)

    def _add(self, key: tuple, place: str) -> None:
        self.keys.setdefault(key, set()).add(place)

    def _number_match(self, kind: str, number: str) -> set[str]:
        """The places "<kind> <number>" names: that kind's, else ("room 5" where there is no
        R-5, "office 5" where O-5 is missing) any room of that number."""
        exact = self.keys.get((kind, number))
        if exact and kind != "room":
            return exact
        rooms = {p for k, ps in self.keys.items() if len(k) == 2 and k[1] == number
                 and k[0] in ROOM_KIND_SET for p in ps}
        if kind == "room":
            return exact or rooms
        return rooms if kind in ROOM_KIND_SET else set()

    def mentions(self, tokens: Sequence[str]) -> list[Mention]:
        """The names in ``tokens``, in order, each with the places it names (possibly none).
        Linear in the number of tokens: each position is looked at a bounded number of times."""
        out: list[Mention] = []
        i, n = 0, len(tokens)
        while i < n:
            tok = tokens[i]
            found = None
            for size in range(min(self._longest_place, n - i), 0, -1):   # free names first
                words = tuple(tokens[i:i + size])
                if words in self.place_words:
                    found = Mention(i, i + size, frozenset(self.keys[("place", words)]))
                    break
            if found is None:
                kind = KIND_WORDS.get(tok)
                letter = LETTER_KINDS.get(tok)
                j = i + 1
                while kind and j < n and j - i <= 2 and tokens[j] in _FILLERS:
                    j += 1
                k = kind or letter
                if k and j < n and tokens[j].isdigit():
                    number, end = tokens[j], j + 1
                    # a letter after the number where the map has such a name: "lab 3 b"
                    if end < n and len(tokens[end]) == 1 and tokens[end].isalpha() and \
                            self._number_match(k, number + tokens[end]):
                        number, end = number + tokens[end], end + 1
                    found = Mention(i, end, frozenset(self._number_match(k, number)), k)
                elif kind in BARE_KINDS:
                    found = Mention(i, i + 1, frozenset(self.keys.get((kind,), ())), kind)
            if found is None:
                i += 1
                continue
            out.append(found)
            i = found.end
        return out


def name_index(m: Map) -> NameIndex:
    """The map's index, built on first use and kept with the map (maps do not change)."""
    index = m.__dict__.get("_name_index")
    if index is None:
        index = m.__dict__["_name_index"] = NameIndex(m)
    return index


def _last(mentions: Sequence[Mention], start: str | None) -> int | None:
    """Which mention is the last that names a place other than the start alone (the start is
    where the walk begins, "leave office 3", not where it ends)."""
    for k in range(len(mentions) - 1, -1, -1):
        if mentions[k].nodes and mentions[k].nodes != {start}:
            return k
    return None


def named_places(mentions: Sequence[Mention], start: str | None = None
                 ) -> tuple[frozenset[str], frozenset[str]]:
    """(every place named, the places of the last mention that names one besides ``start``)."""
    every = frozenset(p for mention in mentions for p in mention.nodes)
    last = _last(mentions, start)
    return every, (mentions[last].nodes if last is not None else frozenset())


def goal_named(m: Map, tokens: Sequence[str], start: str | None = None) -> frozenset[str]:
    """The rooms the instruction's last name (other than the start's) names on ``m``, usually
    one: where the writer says the walk ends ("... this will be office 10")."""
    index = name_index(m)
    _, last = named_places(index.mentions(tokens), start)
    return frozenset(p for p in last if index.kind_of.get(p) in ROOM_KIND_SET)


def word_codes(n_tokens: int, mentions: Sequence[Mention], start: str | None = None
               ) -> list[int]:
    """Per token: OTHER_WORD, NAME_WORD (a name the map has), LAST_NAME_WORD (the last such
    besides the start's) or UNMATCHED_NAME_WORD (a name the map does not have)."""
    codes = [OTHER_WORD] * n_tokens
    last = _last(mentions, start)
    for k, mention in enumerate(mentions):
        code = (LAST_NAME_WORD if k == last else NAME_WORD) if mention.nodes \
            else UNMATCHED_NAME_WORD
        for t in range(mention.start, mention.end):
            codes[t] = code
    return codes


def node_places(node: str) -> list[str]:
    """The places a node is or stands next to: a room is itself; a corridor position
    ``C-1 nt O-4 K-0 N`` is its corridor and the places at its slot."""
    position = CorridorPosition.parse(node)
    if position is None:
        return [node]
    return [position.corridor, *position.places]


def triplet_codes(m: Map, mentions: Sequence[Mention], start: str | None = None) -> list[int]:
    """Per triplet of ``m``: src code * 3 + dst code, a node's code being LAST_NAMED where it is
    (or stands next to) a place of the last name, NAMED for any other name, else NOT_NAMED."""
    every, last = named_places(mentions, start)
    if not every:
        return [0] * len(m.triplets)
    rows = _rows_by_place(m)
    src = [NOT_NAMED] * len(m.triplets)
    dst = [NOT_NAMED] * len(m.triplets)
    for place in every:
        code = LAST_NAMED if place in last else NAMED
        src_rows, dst_rows = rows.get(place, ((), ()))
        for j in src_rows:
            src[j] = max(src[j], code)
        for j in dst_rows:
            dst[j] = max(dst[j], code)
    return [s * 3 + d for s, d in zip(src, dst)]


def _rows_by_place(m: Map) -> dict[str, tuple[list[int], list[int]]]:
    """place -> (triplets whose src is or stands next to it, those whose dst does); kept with
    the map."""
    rows = m.__dict__.get("_rows_by_place")
    if rows is None:
        rows = {}
        for j, t in enumerate(m.triplets):
            for place in node_places(t.src):
                rows.setdefault(place, ([], []))[0].append(j)
            for place in node_places(t.dst):
                rows.setdefault(place, ([], []))[1].append(j)
        m.__dict__["_rows_by_place"] = rows
    return rows


# ------------------------------------------------------------------ landmarks
# "the first door after the printer": a landmark is matched as a name is, by its one spelling
# (data.landmarks.landmark_key) on both sides, so a user's landmarks never seen in training
# ("stairs", "plant") match as the dataset's do. On a map a landmark rides on the cf triplets
# that arrive at its slot (layoutdoc.layout_map; rebuilt: data.landmarks.with_landmarks).

def _landmark_rows(m: Map) -> dict[str, list[int]]:
    """landmark key -> the triplets that carry it; kept with the map."""
    rows = m.__dict__.get("_landmark_rows")
    if rows is None:
        rows = {}
        for j, t in enumerate(m.triplets):
            for a in t.attributes:
                rows.setdefault(landmark_key(a), []).append(j)
        m.__dict__["_landmark_rows"] = rows
    return rows


def landmark_mentions(m: Map, tokens: Sequence[str]) -> list[tuple[int, list[int]]]:
    """(token position, the triplets carrying that landmark) for each word of ``tokens`` that
    names a landmark ``m`` has."""
    rows = _landmark_rows(m)
    if not rows:
        return []
    return [(i, rows[k]) for i, k in enumerate(map(landmark_key, tokens)) if k in rows]


# ------------------------------------------------------------------ renaming a map's places

def renamed_node(node: str, table: dict[str, str]) -> str:
    """A node with each of its place names renamed (a corridor position names several)."""
    return " ".join(table.get(p, p) for p in node.split(" "))


def renamed_map(m: Map, table: dict[str, str]) -> Map:
    """``m`` with its places renamed by ``table`` (its layout document is not carried over:
    its names would be the old ones)."""
    return Map([Triplet(renamed_node(t.src, table), t.behavior, renamed_node(t.dst, table),
                        t.attributes) for t in m.triplets], name=m.name)


def renamed_words(tokens: Sequence[str], m: Map, table: dict[str, str]) -> list[str]:
    """``tokens`` with each number that names one renamed room of ``m`` rewritten to the new
    id's number ("office 12" -> "office 40" where O-12 became O-40), so the words still name
    what the map calls the room."""
    out = list(tokens)
    for mention in name_index(m).mentions(tokens):
        if len(mention.nodes) != 1:
            continue
        (node,) = mention.nodes
        new = table.get(node)
        number = new.partition("-")[2] if new else ""
        if not number.isdigit():
            continue
        for t in range(mention.start, mention.end):
            if out[t].isdigit():
                out[t] = number
                break
    return out


def renamed_example(ex, graph: Map, table: dict[str, str], words: bool = True):
    """An example (navplan.data.dataset.Example) on ``graph`` with its places renamed by
    ``table``: its map, start, goal and plan; with ``words``, the numbers its instruction names
    them by too."""
    tokens = renamed_words(ex.tokens, graph, table) if words else list(ex.tokens)
    plan = [renamed_node(x, table) if i % 2 == 0 else x for i, x in enumerate(ex.plan)]
    return dataclasses.replace(ex, start=renamed_node(ex.start, table),
                               goal=renamed_node(ex.goal, table), plan=plan,
                               graph=renamed_map(graph, table), tokens=tokens,
                               instruction=" ".join(tokens) if words else ex.instruction)


def random_renaming(m: Map, pool: dict[str, list[int]], rng) -> dict[str, str]:
    """Each place id of ``m`` (``O-12``) renamed to a random id of its prefix from ``pool``
    (prefix -> numbers), one to one within the map; a prefix with more places than numbers
    keeps its ids."""
    by_prefix: dict[str, list[str]] = {}
    for node in m.nodes:
        for place in node_places(node):
            prefix, dash, number = place.partition("-")
            if dash and number.isdigit() and place not in by_prefix.get(prefix, ()):
                by_prefix.setdefault(prefix, []).append(place)
    table = {}
    for prefix, places in by_prefix.items():
        numbers = pool.get(prefix, [])
        if len(numbers) >= len(places):
            table.update({p: f"{prefix}-{k}" for p, k in zip(places, rng.sample(numbers,
                                                                               len(places)))})
    return table
