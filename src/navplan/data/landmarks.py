"""Landmarks on corridor positions, rebuilt from the instructions (Config.landmarks).

The original graphs carry landmark attributes on their triplets (``( 1shelf l )``); graphs
rebuilt from plans carry none, so "the door just past the window" cannot be grounded, and the
instructions that name a landmark (about half) fail most. People name a landmark mostly to pick
out the door they end at, so the instructions and plans of a map say where its landmarks are:
a landmark word that the instructions of the plans ending at one slot name far more often than
the map's instructions do on the whole is near that slot.

Per map, over the plans that may be used (the same leak-free protocol as the graphs: never the
evaluated example's own instruction), with ``n(w, s)`` the plans ending at slot ``s`` whose
instruction names landmark ``w``, ``n(s)`` the plans ending at ``s``, ``n(w)`` those naming
``w`` and ``N`` all of them: ``w`` is placed at ``s`` when ``n(w, s) >= MIN_COUNT`` and the
pointwise mutual information ``log(n(w, s) N / (n(w) n(s)))`` is at least ``MIN_PMI``. A plan
ends at the slot of the position it enters its goal room from.

A placed landmark rides, as its word, on the ``cf`` triplets that arrive at a position of its
slot: the form a user's layout map gives a slot's ``landmarks`` (navplan.maps.layoutdoc.layout_map),
so a model trained with rebuilt landmarks reads a user's as it read these.
"""
from __future__ import annotations

import math
from collections import Counter, defaultdict
from typing import Iterable, Sequence

from ..core.domain import DOOR_ENTRIES, FOLLOW
from ..maps.graph import Map, Triplet
from ..maps.layout import slot_of
from ..maps.rebuild import EVAL_SPLITS, TRAIN_POOL

# The landmark words of the instructions (the objects people say they pass), with the
# spellings and synonyms that name the same object.
LANDMARKS = ("bed", "bike", "book", "bookshelf", "chair", "clock", "computer", "dustbin",
             "fridge", "lamp", "locker", "photo", "printer", "shelf", "shoes", "sink", "sofa",
             "table", "tv", "vase", "window")
_SYNONYMS = {"couch": "sofa", "television": "tv", "refrigerator": "fridge",
             "bookcase": "bookshelf", "shoe": "shoes", "bin": "dustbin", "picture": "photo",
             "plant": "vase"}
MIN_COUNT = 2
MIN_PMI = math.log(2.0)


def landmark_key(word: str) -> str:
    """The one spelling of a landmark word, for an instruction's tokens and a map's landmarks
    alike: lower case, without a side (``1shelf-l``: the original graphs' shelf on the left) or
    a leading type number, synonyms and plurals folded (``Windows`` -> ``window``, ``couch``
    -> ``sofa``). Any word has one, so a user's own landmarks (``stairs``) match too."""
    t = word.lower()
    if t.endswith(("-l", "-r")):
        t = t[:-2]
    t = t.lstrip("0123456789") or t
    t = _SYNONYMS.get(t, t)
    if t not in LANDMARKS and len(t) > 2 and t.endswith("s"):
        t = _SYNONYMS.get(t[:-1], t[:-1])
    return t


def landmark_words(tokens: Iterable[str]) -> frozenset[str]:
    """The landmarks an instruction names: ``['past', 'the', 'windows']`` -> {'window'}."""
    return frozenset(k for k in map(landmark_key, tokens) if k in LANDMARKS)


def goal_slot(m: Map, start: str, behaviors: Sequence[str]) -> str | None:
    """The slot a plan enters its goal room from, walked on ``m`` (None if it ends otherwise
    or the walk is not on one position)."""
    if not behaviors or behaviors[-1] not in DOOR_ENTRIES:
        return None
    walk = m.walk(start, behaviors[:-1])
    if not walk.executable or len(walk.end_nodes) != 1:
        return None
    return slot_of(next(iter(walk.end_nodes)))


def place(evidence: Iterable[tuple[str | None, frozenset[str]]]) -> dict[str, tuple[str, ...]]:
    """slot -> landmark words, from (goal slot, words named) of each plan that may be used."""
    evidence = [(s, ws) for s, ws in evidence if s is not None]
    n = len(evidence)
    per_slot = Counter(s for s, _ in evidence)
    per_word = Counter(w for _, ws in evidence for w in ws)
    joint = Counter((w, s) for s, ws in evidence for w in ws)
    placed: dict[str, list[str]] = defaultdict(list)
    for (w, s), k in sorted(joint.items()):
        if k >= MIN_COUNT and math.log(k * n / (per_word[w] * per_slot[s])) >= MIN_PMI:
            placed[s].append(w)
    return {s: tuple(ws) for s, ws in placed.items()}


def with_landmarks(m: Map, placed: dict[str, tuple[str, ...]]) -> Map:
    """``m`` with each placed landmark on the ``cf`` triplets that arrive at its slot."""
    if not placed:
        return m
    triplets = []
    for t in m.triplets:
        slot = slot_of(t.dst) if t.behavior == FOLLOW else None
        words = placed.get(slot, ()) if slot is not None else ()
        extra = tuple(w for w in words if w not in t.attributes)
        triplets.append(Triplet(t.src, t.behavior, t.dst, t.attributes + extra) if extra else t)
    return Map(triplets, name=m.name)


def example_graph(ex, maps: dict[str, Map]) -> Map:
    """The graph an example is translated on (dataset.example_graph; the dataset module loads
    this one, so it is not imported from there)."""
    return ex.graph if ex.graph is not None else maps[ex.map_id]


def add_landmarks(examples: dict, maps: dict[str, Map], evidence: str = "others") -> dict:
    """Give every example's graph the landmarks of its map, leak-free, walked on that example's
    own graph. ``evidence`` says which plans of the map place them (Config.landmark_evidence):

    - ``others``: training examples from the train and dev plans; each dev and test example
      from every *other* plan of its map, test plans included;
    - ``train``: training examples from the train plans only; each dev example from the train
      and the other dev plans, each test example from the train and dev plans: no test
      instruction or goal ever places a landmark, and no dev one a training graph's (a map
      seen only in a test split gets none).

    Changes the examples' ``graph``; returns a summary (landmarks placed; how often a held-out
    dev instruction names a landmark placed at its own goal slot, against how often it names a
    landmark at all)."""
    if evidence not in ("others", "train"):
        raise ValueError(f"unknown landmark evidence {evidence!r}")
    strict = evidence == "train"
    by_map: dict[str, list] = defaultdict(list)
    for split, exs in examples.items():
        for ex in exs:
            by_map[ex.map_id].append(ex)
    walked: dict[tuple[int, int], str | None] = {}

    def slot_on(graph: Map, ex) -> str | None:
        key = (id(graph), id(ex))
        if key not in walked:
            walked[key] = goal_slot(graph, ex.start, ex.behaviors)
        return walked[key]

    words = {id(ex): landmark_words(ex.tokens) for exs in examples.values() for ex in exs}
    decorated: dict[int, Map] = {}
    train_placed: dict[str, dict] = {}
    for map_id, exs in by_map.items():
        pool = [ex for ex in exs if ex.split in (("train",) if strict else TRAIN_POOL)]
        train_exs = [ex for ex in exs if ex.split == "train"]
        if train_exs:
            graph = example_graph(train_exs[0], maps)
            train_placed[map_id] = place((slot_on(graph, ex), words[id(ex)]) for ex in pool)
            for ex in train_exs:
                g = example_graph(ex, maps)
                if id(g) not in decorated:
                    decorated[id(g)] = with_landmarks(g, train_placed[map_id])
                ex.graph = decorated[id(g)]
    # examples whose own instruction does not change the placement share one decorated graph
    shared: dict[tuple, Map] = {}
    agree = named = placed_at_goal = chance = 0.0
    for split in EVAL_SPLITS:
        for ex in examples.get(split, []):
            graph = example_graph(ex, maps)
            others = [o for o in by_map[ex.map_id] if o is not ex and
                      (not strict or o.split in TRAIN_POOL)]
            placed = place((slot_on(graph, o), words[id(o)]) for o in others)
            key = (id(graph), tuple(sorted(placed.items())))
            if key not in shared:
                shared[key] = with_landmarks(graph, placed)
            ex.graph = shared[key]
            if split == "dev":
                mine = slot_on(graph, ex)
                at_goal = set(placed.get(mine, ())) if mine else set()
                named += bool(words[id(ex)])
                placed_at_goal += bool(at_goal)
                agree += bool(at_goal & words[id(ex)])
                # chance: the landmarks of a slot of the map drawn at random
                if placed:
                    chance += sum(bool(set(ws) & words[id(ex)]) for ws in placed.values()) \
                        / len(placed)
    return {"landmarks_placed_train": sum(len(ws) for p in train_placed.values()
                                          for ws in p.values()),
            "dev_examples_with_a_landmark_at_their_goal": int(placed_at_goal),
            "dev_of_those_naming_one_of_them": int(agree),
            "dev_naming_one_at_a_random_placed_slot": round(chance, 1),
            "dev_examples_naming_a_landmark": int(named)}
