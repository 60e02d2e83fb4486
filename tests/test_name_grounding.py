"""Reading names (Config.names, data/names.py): what an instruction names is found in the map
by kind and number or by the map's own names, whatever the model's vocabulary; the goal-name
rule (decoder masked-names); unseen ids read as free known ones; and a model that reads the
names learns to stop at the room named, on ids it never saw."""
from __future__ import annotations

import random

import torch

from conftest import overfit, tiny_config
from navplan.data.batch import BatchItem, Vocabs, make_batch, name_codes
from navplan.data.names import LAST_NAMED, NAMED, goal_named, name_index, triplet_codes, word_codes
from navplan.data.tokenize import tokenize
from navplan.data.vocab import Vocab
from navplan.decode.dispatch import decode
from navplan.decode.goal import retarget
from navplan.maps.graph import node_aliases
from navplan.maps.graph import Map, Triplet
from navplan.model.factory import new_model


def corridor(doors: list[str], start: str = "O-0", heading: str = "E") -> Map:
    """A corridor leaving ``start`` to the east, one slot a door, every door on the left of
    the heading east (the right of west)."""
    back = {"E": "W"}[heading]
    pos = [f"C-1 nt {d} {heading}" for d in [start, *doors]]
    rev = [f"C-1 nt {d} {back}" for d in [start, *doors]]
    t = [(start, "ool", pos[0]), (start, "oor", rev[0])]
    for i, d in enumerate([start, *doors]):
        t += [(pos[i], "iol", d), (rev[i], "ior", d)]
        if i:
            t += [(d, "ool", rev[i]), (d, "oor", pos[i])]
        if i + 1 < len(pos):
            t += [(pos[i], "cf", pos[i + 1]), (rev[i + 1], "cf", rev[i])]
    return Map([Triplet(*x) for x in t], name="corridor")


def test_names_are_found_by_kind_and_number_in_every_written_form():
    m = corridor(["O-10", "R-3", "K-1", "O-107", "B-2"])
    index = name_index(m)
    for text, node in [("enter office 10", "O-10"), ("this is Office-10.", "O-10"),
                       ("go into office10", "O-10"), ("room #3 is there", "R-3"),
                       ("room number 3", "R-3"), ("the kitchen", "K-1"), ("o-107", "O-107"),
                       ("Office 107", "O-107"), ("the restroom", "B-2"), ("room 10", "O-10")]:
        mentions = index.mentions(tokenize(text))
        assert [set(x.nodes) for x in mentions] == [{node}], text
    # a name the map lacks is still a name, matching nothing; "the office" names nothing
    assert [x.nodes for x in index.mentions(tokenize("office 12"))] == [frozenset()]
    assert index.mentions(tokenize("leave the office and turn left")) == []


def test_the_goal_is_the_last_room_named_besides_the_start():
    m = corridor(["O-10", "R-3", "K-1"], start="O-4")
    toks = tokenize("Leave office 4, pass office 10; room 3 is your goal. Back to office 4?")
    assert goal_named(m, toks, "O-4") == {"R-3"}
    assert goal_named(m, tokenize("Leave office 4 and turn left."), "O-4") == frozenset()
    mentions = name_index(m).mentions(toks)
    words = word_codes(len(toks), mentions, "O-4")
    assert [toks[i] for i, c in enumerate(words) if c == 2] == ["room", "3"]
    codes = triplet_codes(m, mentions, "O-4")
    into_r3 = [j for j, t in enumerate(m.triplets) if t.dst == "R-3"]
    assert {codes[j] % 3 for j in into_r3} == {LAST_NAMED}
    into_o10 = [j for j, t in enumerate(m.triplets) if t.dst == "O-10"]
    assert {codes[j] % 3 for j in into_o10} == {NAMED}
    # a position next to the goal is marked where it is the src (it stands next to R-3)
    beside = [j for j, t in enumerate(m.triplets) if t.src == "C-1 nt R-3 E"]
    assert {codes[j] // 3 for j in beside} == {LAST_NAMED}


def test_layout_names_and_free_ids_match_their_words():
    class Doc:   # what a layout map carries: its rooms' kinds and its named places
        kinds = {"lab-3b": "lab", "R-40": "lab"}
        places = {"reception": ("O-9", None), "printer": ("C-1", 2)}

    m = corridor(["lab-3b", "R-40", "O-9"])
    m.layout = Doc()
    index = name_index(m)
    assert [set(x.nodes) for x in index.mentions(tokenize("enter lab 3B"))] == [{"lab-3b"}]
    assert [set(x.nodes) for x in index.mentions(tokenize("the lab 40"))] == [{"R-40"}]
    assert [set(x.nodes) for x in index.mentions(tokenize("go to the Reception"))] == [{"O-9"}]


def test_the_rule_moves_the_final_run_to_the_named_room():
    m = corridor(["O-1", "O-2", "O-3", "O-4"])
    assert retarget(["ool", "cf", "iol"], m, "O-0", frozenset({"O-3"})) == \
        ["ool", "cf", "cf", "cf", "iol"]
    assert retarget(["ool", "cf", "cf", "cf", "cf", "iol"], m, "O-0", frozenset({"O-2"})) == \
        ["ool", "cf", "cf", "iol"]
    assert retarget(["ool", "cf", "iol"], m, "O-0", frozenset({"O-1"})) is None   # there
    assert retarget(["ool", "cf", "iol"], m, "O-0", frozenset({"O-9"})) is None   # no such
    assert retarget(["ool", "cf", "ior"], m, "O-0", frozenset({"O-3"})) is None   # other side


def test_unseen_ids_are_read_as_free_known_ids_of_their_kind():
    known = Vocab(["<pad>", "<unk>", "O-0", "O-1", "O-2", "C-1", "E", "W"])
    m = corridor(["O-107", "O-1", "O-212", "lab-3b"])
    assert node_aliases(m.nodes, known) == {"O-107": "O-2"}     # O-0 and O-1 are taken; no more free
    m2 = corridor(["O-107"], start="O-55")
    assert node_aliases(m2.nodes, known) == {"O-55": "O-0", "O-107": "O-1"}


def _examples(rng: random.Random, numbers: list[int], n: int):
    """Batch items with their plans: leave O-0 to the left and enter the office named, one of
    four doors numbered ``numbers`` in a random order."""
    out = []
    for _ in range(n):
        ids = rng.sample(numbers, 4)
        m = corridor([f"O-{k}" for k in ids])
        goal = rng.randrange(4)
        words = tokenize(f"exit the office and turn left . enter office {ids[goal]} .")
        out.append(BatchItem(words, m, "O-0", ["ool"] + ["cf"] * (goal + 1) + ["iol"]))
    return out


def test_a_model_that_reads_names_stops_at_the_named_room_on_ids_it_never_saw(glove):
    """Nothing but the name says which door: the model must read it. Trained on offices 1-9,
    it is asked for offices 101-109, which its vocabulary does not hold. It reads the name
    codes where it stands (Config.location_input); without that this model learns the
    training set by heart and gets half of new ones (12 of 24 here), with it all."""
    rng = random.Random(0)
    train = _examples(rng, list(range(1, 10)), 48)
    words = Vocab.build(t for ex in train for t in ex[0])
    for k in range(101, 110):            # the test's numbers are words it may know...
        if str(k) not in words:
            words = Vocab(words.itos + [str(k)])
    nodes = Vocab.build(p for _, m, _, _ in train for n in m.nodes for p in n.split()
                        if p != "nt")    # ...but its ids are not
    vocabs = Vocabs(words, nodes, Vocabs.build([], []).behaviors, Vocab(["<pad>", "<unk>"]),
                    alias_names=True)
    torch.manual_seed(0)
    model = new_model(tiny_config(glove, names=True, location_input=True, hidden=32), vocabs, quiet=True)
    batch = make_batch(train, vocabs)
    overfit(model, batch, steps=400)
    test = _examples(random.Random(1), list(range(101, 110)), 24)
    assert "O-101" not in vocabs.nodes
    plans = decode(model, make_batch([t._replace(behaviors=None) for t in test], vocabs), "masked")
    right = sum(p.behaviors == gold for p, (_, _, _, gold) in zip(plans, test))
    assert right >= 22, f"{right} of {len(test)}"
    # what it read: the name of the goal, in the words and at its door
    words_codes, triplets_codes = name_codes(make_batch(test[:1], vocabs))
    assert int(words_codes.max()) == 2 and int(triplets_codes.max()) == 8


def test_a_room_the_map_lacks_is_said_but_an_unnamed_hall_is_not():
    from navplan.api import Navigator
    from navplan.core.paths import EXAMPLE_FLOOR
    nav = Navigator.load()
    r = nav.translate("Exit the office, cross hall 0 and turn left. Office 27 is on your left.",
                      str(EXAMPLE_FLOOR), "O-0")
    assert [w for w in r.warnings if "names place" in w] == \
        ["the instruction names place(s) the map does not have: office 27"]
    r = nav.translate("Exit the office and turn left. Office 2 is on your left.",
                      str(EXAMPLE_FLOOR), "O-0")
    assert not [w for w in r.warnings if "names place" in w]


def test_the_name_codes_fast_path_is_the_same_function(glove):
    """The fused encoding adds the codes' common row once per map and the rest only where a
    code is not 0; the straightforward formulation adds every row to every triplet."""
    from conftest import batch_of, build
    from reference_model import reference_formulation
    for arch in ("multihead", "baseline"):
        for score in (("dot", "bilinear") if arch == "baseline" else ("dot",)):
            ds, model = build(glove, model=arch, names=True, attention_score=score)
            with torch.no_grad():
                model.name_triplets.weight.normal_()
            batch = batch_of(ds, model, range(6))
            assert int(name_codes(batch)[1].max()) > 0     # something is named
            model.eval()
            with torch.no_grad():
                fast = model(batch)
                with reference_formulation(model):
                    slow = model(batch)
            assert torch.allclose(fast, slow, atol=1e-5), (arch, score)


def test_renaming_a_map_renames_the_words_that_name_its_rooms():
    """Config.rename_ids: a map's ids renamed at random, one to one, and the numbers the
    instruction names its rooms by with them; the plan still walks to the same room."""
    import dataclasses
    from navplan.data.dataset import Example
    from navplan.data.names import random_renaming, renamed_example
    m = corridor(["O-10", "R-3", "O-4"], start="O-7")
    words = tokenize("Leave office 7, pass room 3 and office 4; office 10 is on the left.")
    ex = Example("train", 0, " ".join(words), words, "corridor", "O-7", "O-10",
                 ["O-7", "ool", "C-1 nt O-7 E", "cf", "C-1 nt O-10 E", "iol", "O-10"], m)
    table = random_renaming(m, {"O": list(range(40, 60)), "R": [9], "C": [5]}, random.Random(3))
    assert len(set(table.values())) == len(table) == 5            # O-7, O-10, O-4, R-3, C-1
    new = renamed_example(ex, m, table)
    assert new.start == table["O-7"] and new.goal == table["O-10"]
    assert new.graph.walk(new.start, ex.behaviors).end_nodes == {table["O-10"]}
    assert goal_named(new.graph, new.tokens, new.start) == {table["O-10"]}
    assert new.tokens[new.tokens.index("room") + 1] == "9"
    assert dataclasses.replace(ex).tokens == words                # the original is untouched


def test_labs_are_read_as_free_room_ids_where_the_model_knows_no_lab_id():
    # the dataset has no labs, so a model's vocabulary has no L- id: every lab was <unk>
    known = Vocab(["<pad>", "<unk>", "O-0", "R-0", "R-1", "C-1", "E", "W"])
    m = corridor(["L-2", "R-0", "lab-3b"], start="O-0")
    assert node_aliases(m.nodes, known, {"lab-3b": "lab"}) == {"L-2": "R-1"}   # R-0 is used
    m2 = corridor(["L-2", "lab-3b"], start="O-0")
    assert node_aliases(m2.nodes, known, {"lab-3b": "lab"}) == {"L-2": "R-0", "lab-3b": "R-1"}
    # a vocabulary with lab ids reads labs as those
    with_labs = Vocab(known.itos + ["L-0"])
    assert node_aliases(m2.nodes, with_labs, {"lab-3b": "lab"}) == {"L-2": "L-0"}


def test_an_unk_room_is_said_on_an_answer_only_where_it_matters(tmp_path):
    """A map's <unk> room the plan never nears and the words never name costs the answer
    nothing: the warning was on every answer; map check still lists it."""
    from conftest import tiny_checkpoint
    from navplan.api import Navigator
    from navplan.maps.mapfile import check_obj, map_from_obj
    doc = {"name": "far", "rooms": {"O-1": "office", "O-2": "office", "O-99": "office"},
           "corridors": {"C-1": {"direction": "E", "slots": [
               {"left": "O-1"}, {"right": "O-2"}, {}, {}, {}, {}, {}, {"left": "O-99"}]}}}
    m = map_from_obj(doc)
    nav = Navigator.load(tiny_checkpoint(tmp_path / "tiny.pt"))   # knows O-1, O-2, not O-99
    assert "O-99" not in nav.vocabs.nodes and "O-2" in nav.vocabs.nodes
    said = [w for w in nav.translate("go out of the office and turn left", m, "O-1",
                                     decoder="masked").warnings if "O-99" in w]
    assert said == []       # 6 steps at most (max_decode_len): O-99 is 8 away
    from navplan.translate.request import UNKNOWN_NAMES, unknown_names_warning
    named = nav.translate("go out of the office and turn left to office 99", m, "O-1",
                          decoder="masked")
    assert [w for w in named.warnings if "O-99" in w] == [
        UNKNOWN_NAMES + "O-99 (on the plan's way or named by the instruction)"]
    # a plan that goes by it says so, named or not
    p = nav.prepare("go out of the office and turn left", m, "O-1")
    assert p.unknown_places == ("O-99",)
    walk = m.walk("O-1", ["ool"] + ["cf"] * 7 + ["iol"])
    assert walk.executable and unknown_names_warning(p, walk)
    # map check lists it whatever the plans
    _, problems = check_obj(doc, vocabs=nav.vocabs)
    assert any("O-99" in x.message and "<unk>" in x.message for x in problems)
