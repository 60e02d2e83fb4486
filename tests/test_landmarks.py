"""Landmarks rebuilt from instructions (Config.landmarks)."""
from __future__ import annotations

from navplan.data.dataset import Example
from navplan.maps.graph import Map, Triplet
from navplan.data.landmarks import add_landmarks, landmark_words, place, with_landmarks

P = ["C-1 nt O-0 E", "C-1 nt R-1 E", "C-1 nt K-1 E", "C-1 nt B-1 E"]
M = Map([Triplet(*t) for t in [("O-0", "ool", P[0]), (P[0], "cf", P[1]), (P[1], "ior", "R-1"),
                                (P[1], "cf", P[2]), (P[2], "ior", "K-1"), (P[2], "cf", P[3]),
                                (P[3], "ior", "B-1")]], name="m")
STEPS = {"R-1": 1, "K-1": 2, "B-1": 3}     # cf steps to each room's door


def test_landmark_words_fold_plurals_and_synonyms():
    assert landmark_words("go past the Windows and the couch".split()) == {"window", "sofa"}
    assert landmark_words("turn left".split()) == frozenset()


def test_place_needs_repeated_and_specific_evidence():
    s1, s2 = "C-1 nt R-1", "C-1 nt K-1"
    ev = [(s1, frozenset({"window"}))] * 2 + [(s2, frozenset({"lamp"}))] * 2 + \
        [(s2, frozenset({"window"}))] + [("C-1 nt B-1", frozenset())] * 4
    placed = place(ev)
    assert placed == {s1: ("window",), s2: ("lamp",)}     # window at s2: too little, too common
    decorated = with_landmarks(M, placed)
    # on the cf steps into the slot, as a user's layout map carries a slot's landmarks
    assert {t for t in decorated.triplets if t.attributes} == {
        Triplet(P[0], "cf", P[1], ("window",)), Triplet(P[1], "cf", P[2], ("lamp",))}
    assert with_landmarks(decorated, placed).triplets == decorated.triplets   # no duplicates


def example(split, i, text, goal):
    behaviors = ["ool"] + ["cf"] * STEPS[goal] + ["ior"]
    plan = ["O-0"] + [x for b in behaviors for x in (b, "?")]
    plan[-1] = goal
    return Example(split, i, text, text.split(), "m", "O-0", goal, plan, M)


def test_an_eval_example_never_reads_its_own_instruction():
    train = [example("train", i, "enter the room past the window", "R-1") for i in range(2)]
    train += [example("train", 2 + i, "the kitchen by the lamp", "K-1") for i in range(3)]
    train += [example("train", 5 + i, "the bathroom at the end", "B-1") for i in range(4)]
    dev = [example("dev", 0, "the room after the window", "R-1"),
           example("dev", 1, "the kitchen just past the lamp", "K-1")]
    examples = {"train": train, "dev": dev}
    summary = add_landmarks(examples, {})
    attrs = {a for t in train[0].graph.triplets for a in t.attributes}
    assert attrs == {"window", "lamp"}
    # dev 0's graph: from the others only (the two windows of training place it)
    assert any("window" in t.attributes for t in dev[0].graph.triplets)
    # without the training plans, dev 0 alone cannot place a window for dev 1's graph...
    only = {"dev": [example("dev", 0, "the room after the window", "R-1"),
                    example("dev", 1, "the room after the window", "R-1")]}
    add_landmarks(only, {})
    assert all(not t.attributes for ex in only["dev"] for t in ex.graph.triplets)
    assert summary["dev_examples_naming_a_landmark"] == 2
    assert summary["dev_of_those_naming_one_of_them"] == 2


def test_rebuilt_landmarks_take_the_form_of_a_users_layout_map():
    from navplan.maps.layout import Corridor, Door, Layout
    from navplan.maps.layoutdoc import LayoutDoc, layout_map
    lay = Layout("m", {"C-1": Corridor("C-1", 2, 3)},
                 [Door("O-1", "C-1", 0, 0), Door("R-1", "C-1", 2, 1)], [], ["O-1", "R-1"])
    users = layout_map(LayoutDoc(lay, {"O-1": "office", "R-1": "room"}, {("C-1", 2): ("window",)}))
    plain = layout_map(LayoutDoc(lay, {"O-1": "office", "R-1": "room"}, {}))
    slot = next(n for n in plain.nodes if n.startswith("C-1 nt R-1"))
    assert with_landmarks(plain, {slot.rsplit(" ", 1)[0]: ("window",)}).triplets == users.triplets
