"""Complete floors for training: counterfactual maps around train examples, generated
buildings with walks and instructions, and the training mix."""
from __future__ import annotations

import random
from pathlib import Path

import pytest

from navplan.core.config import Config
from navplan.core.domain import ROOM_KINDS, node_kind
from navplan.core.errors import NavplanError
from navplan.data.complete import TRANSFORMS, Words, counterfactual, counterfactual_examples
from navplan.data.counting import goal_count, goal_ordinal, walk_layout, writer_rates
from navplan.data.dataset import Dataset, Example
from navplan.data.generate import WRITER_RATES, generated_examples, take
from navplan.data.phrases import PhraseBank, align
from navplan.data.tokenize import tokenize
from navplan.maps.layout import Corridor, Door, Junction, Layout, position_graph
from navplan.maps.layoutdoc import layout_doc_from_map

from conftest import tiny_config

DATA = Path(__file__).resolve().parents[2] / "shared" / "zang2018"


def example(instruction: str, plan: str, graph=None, split="train", index=0) -> Example:
    p = plan.split()
    return Example(split, index, instruction, tokenize(instruction), "m", p[0], p[-1], p, graph)


# A few train-like instructions: enough fragments for every move the tests' walks make.
WRITTEN = [
    ("Exit office 1 and turn left. Walk down the corridor. Office 3 is the second door on the "
     "left.", "O-1 ool C-1 cf C-1 cf C-1 iol O-3"),
    ("Exit the room and turn right, turn left at the end of the hall, enter the first door on "
     "your right.", "R-2 oor C-1 cf C-1 lt C-2 cf C-2 ior O-5"),
    ("Go out, turn right. Take a left. Cross the hall. Enter the third door on the left.",
     "O-2 oor C-1 lt C-2 cf C-2 chs C-3 cf C-3 cf C-3 iol R-1"),
    ("Leave the kitchen and turn left then turn right into office 4.",
     "K-1 ool C-1 cf C-1 ior O-4"),
    ("Exit the bathroom and enter the room across the hall.", "B-1 oio R-3"),
    ("Exit office 2 and make a right, go straight through the intersection, and turn right "
     "in the hall, turn left into the next door.",
     "O-2 oor C-1 sp C-4 cf C-4 chr C-5 cf C-5 iol O-9"),
]


def bank() -> PhraseBank:
    return PhraseBank.mine(example(i, p) for i, p in WRITTEN)


def corridor_layout() -> Layout:
    """C-1 runs east, slots 0..4, doors: O-1 left@0, O-2 left@2, O-3 left@3, K-1 right@1;
    C-2 leaves C-1's end to the north (a corner)."""
    return Layout("m", {"C-1": Corridor("C-1", 4, 3), "C-2": Corridor("C-2", 2, 0)},
                  [Door("O-1", "C-1", 0, 0), Door("K-1", "C-1", 1, 1), Door("O-2", "C-1", 2, 0),
                   Door("O-3", "C-1", 3, 0), Door("R-1", "C-2", 2, 1)],
                  [Junction("junction", "C-1", 4, "C-2", 0)], ["O-1", "K-1", "O-2", "O-3", "R-1"])


# ------------------------------------------------------------------------- counting

def test_the_writers_rule_counts_after_a_room_and_after_a_turn():
    lay = corridor_layout()
    # leaving O-1 (north wall, slot 0) turning left, east: the left doors after it are O-2, O-3
    w = walk_layout(lay, "O-1", "ool cf cf cf iol".split())
    assert w is not None and w.end == "O-3"
    assert goal_count(w) == (2, 0)
    # the entry slot counts after a turn, not after a room
    assert goal_count(w, entry_counts=True) == (3, 0)
    toks = tokenize("Exit and turn left; office 3 is the second door on the left.")
    assert goal_ordinal(toks, w.behaviors).n == 2
    assert goal_ordinal(tokenize("the second door on the right"), w.behaviors) is None


def test_phrases_are_mined_with_slots_for_what_the_walk_decides():
    got = align(WRITTEN[0][0], WRITTEN[0][1].split())
    assert ("exit", "plain", "exit {start} and turn {side}") in got
    assert ("enter", "ord+named", "{goal} is the {ord} door on the {side}") in got
    assert ("run", "plain", "walk down the corridor") in got
    b = bank()
    assert b.aligned == len(WRITTEN) and b.rates["goal_ordinal"] > 0


# ------------------------------------------------------------------------- counterfactual

def test_counterfactual_keeps_the_plan_and_adds_no_door_the_words_count():
    g = position_graph(corridor_layout())
    ex = example("Exit office 1, turn left, and enter the second door on the left.",
                 "O-1 ool C-1 cf C-1 cf C-1 cf C-1 iol O-3", g)
    made = 0
    for seed in range(30):
        r = counterfactual(ex, g, random.Random(seed), known={"O-5", "R-4"})
        assert r is not None
        w = walk_layout(layout_doc_from_map(r.graph).layout, ex.start, ex.behaviors, r.graph)
        assert w is not None and w.end == "O-3"
        assert goal_count(w) == (2, 0)                 # the words' count, kept
        assert not r.graph.ambiguous_steps()
        new = set(r.graph.nodes) - set(g.nodes)
        assert not {n for n in new if " nt " not in n} & {"O-1", "O-2", "O-3", "K-1", "R-1"}
        made += bool(r.edits)
    assert made >= 25


def test_counterfactual_adds_the_missing_counted_door_only_as_the_words_say():
    lay = corridor_layout()
    # O-2 is a door no plan used (slot 2, left), across from O-7; slot 1 has no door
    lay.doors = [d for d in lay.doors if d.room not in ("O-2", "K-1")]
    lay.rooms = [r for r in lay.rooms if r not in ("O-2", "K-1")]
    lay.doors.append(Door("O-7", "C-1", 2, 1))
    g = position_graph(lay)
    ex = example("Exit, turn left, office 3 is the second door on the left.",
                 "O-1 ool C-1 cf C-1 cf C-1 cf C-1 iol O-3", g)
    r = counterfactual(ex, g, random.Random(0), transforms=())
    w = walk_layout(layout_doc_from_map(r.graph).layout, ex.start, ex.behaviors, r.graph)
    assert r.edits["counted"] == 1 and goal_count(w) == (2, 0)
    # the words count one: nothing is added where they count
    ex1 = example("Exit, turn left, office 3 is the first door on the left.",
                  "O-1 ool C-1 cf C-1 cf C-1 cf C-1 iol O-3", g)
    r1 = counterfactual(ex1, g, random.Random(0), transforms=TRANSFORMS)
    w1 = walk_layout(layout_doc_from_map(r1.graph).layout, ex.start, ex.behaviors, r1.graph)
    assert goal_count(w1) == (1, 0)


def test_words_that_tie_the_map_down_are_read():
    w = Words.of(tokenize("Go to the end of the hall and take the second left, pass two doors"),
                 ["ool", "cf", "lt", "cf", "iol"])
    assert w.ends and w.counts_turns and w.counts_elsewhere
    w = Words.of(tokenize("Exit office 12 and enter the third door on the left"),
                 ["ool", "cf", "iol"])
    assert w.goal_n == 3 and not (w.ends or w.counts_turns or w.counts_elsewhere)
    assert "12" in w.numbers
    # "the next door" is the first: a counterfactual may add no door before it on its side
    assert Words.of(tokenize("Exit and enter the next door on your right"),
                    ["ool", "cf", "ior"]).goal_n == 1


# ------------------------------------------------------------------------- generated

def test_every_generated_plan_is_executable_and_ends_in_one_room():
    exs = take(generated_examples(3, bank()), 300)
    for ex in exs:
        walk = ex.graph.walk(ex.start, ex.behaviors)
        assert walk.executable and walk.end_nodes == {ex.goal}, ex.instruction
        assert node_kind(ex.goal) in ROOM_KINDS and node_kind(ex.start) in ROOM_KINDS
        assert 1 <= len(ex.behaviors) <= 22 and ex.plan[0] == ex.start
        assert ex.tokens == tokenize(ex.instruction) and not ex.graph.ambiguous_steps()
    # the shapes of buildings: halls, turns, straight on, rooms across, unseen ids
    behaviors = {b for ex in exs for b in ex.behaviors}
    assert {"lt", "rt", "sp", "cf", "ool", "oor", "iol", "ior"} <= behaviors
    assert behaviors & {"chl", "chr", "chs"}
    assert any(int(n.split("-")[1]) >= 28 for ex in exs for n in ex.plan[0::2])


def test_the_same_seed_gives_the_same_floors():
    a = take(generated_examples(7, bank()), 40)
    b = take(generated_examples(7, bank()), 40)
    c = take(generated_examples(8, bank()), 40)
    assert [(e.instruction, e.plan, e.graph.triplets) for e in a] == \
        [(e.instruction, e.plan, e.graph.triplets) for e in b]
    assert [e.plan for e in a] != [e.plan for e in c]


def test_generated_instructions_count_as_the_writers_do():
    rates = writer_rates(take(generated_examples(11, bank()), 2500))
    assert rates["ordinals"] > 200
    assert abs(rates["after_room_counts_across"] - WRITER_RATES["after_room_counts_across"]) < 0.03
    assert abs(rates["after_turn_skips_first"] - WRITER_RATES["after_turn_skips_first"]) < 0.05
    assert rates["agree"] > 0.9


@pytest.mark.skipif(not (DATA / "train.answer").is_file(), reason="real dataset not present")
def test_the_writers_rates_are_those_of_train_and_counterfactuals_keep_train_plans():
    from navplan.data.dataset import load_dataset
    train = load_dataset(DATA, splits=("train",)).examples["train"]
    rates = writer_rates(train)
    for key in ("after_room_counts_across", "after_turn_skips_first"):
        assert abs(rates[key] - WRITER_RATES[key]) < 0.01, key
    sample = train[::40]
    made = counterfactual_examples(sample, {}, seed=1, n=len(sample))
    assert len(made) >= 0.9 * len(sample)
    by_words = {(e.instruction, tuple(e.plan)) for e in sample}
    for ex in made:
        assert (ex.instruction, tuple(ex.plan)) in by_words
        walk = ex.graph.walk(ex.start, ex.behaviors)
        assert walk.executable and walk.end_nodes == {ex.goal}


# ------------------------------------------------------------------------- training

def test_config_switches():
    assert Config().complete_floors == "none"
    assert Config(complete_floors="both", complete_ratio=0.25).complete_ratio == 0.25
    with pytest.raises(NavplanError):
        Config(complete_floors="all")
    with pytest.raises(NavplanError):
        Config(complete_ratio=-1.0)


@pytest.mark.parametrize("kind", ["counterfactual", "both"])
def test_a_tiny_model_trains_with_complete_floors_mixed_in(glove, tmp_path, kind):
    from navplan.data.mix import CompleteFloors
    from navplan.experiments.train import train
    # a tiny world on layout maps: generated walks, relabelled as the train and dev splits
    exs = take(generated_examples(5, bank(), walks_per_floor=3), 6)
    train_ex = [Example("train", i, e.instruction, e.tokens, e.map_id, e.start, e.goal, e.plan,
                        e.graph) for i, e in enumerate(exs)]
    dev_ex = [Example("dev", i, e.instruction, e.tokens, e.map_id, e.start, e.goal, e.plan,
                      e.graph) for i, e in enumerate(exs[:2])]
    ds = Dataset(Path("tiny"), {"train": train_ex, "dev": dev_ex},
                 {e.map_id: e.graph for e in exs}, {"graphs": "rebuilt"})
    cfg = tiny_config(glove, hidden=8, heads=2, batch_size=4, epochs=2,
                      complete_floors=kind, complete_ratio=1.0)
    mix = CompleteFloors.for_config(cfg, train_ex, ds.maps)
    first, again = mix.epoch(1), mix.epoch(1)
    assert len(first) == len(train_ex)
    assert [e.graph.triplets for e in first] == [e.graph.triplets for e in again]
    best = train(ds, cfg, tmp_path / "run", progress=False)
    assert best.is_file()


def test_digit_ordinals_are_read_though_the_tokenizer_splits_them():
    from navplan.data.counting import ordinals
    from navplan.experiments.analysis import word_class
    toks = tokenize("Take the 3rd door on the left, then the second door on the right")
    assert toks[2:4] == ["3", "rd"]          # why the pair must be joined back
    found = ordinals(toks)
    assert [(o.n, o.side, o.start, o.noun) for o in found] == [(3, 0, 2, "door"),
                                                               (2, 1, 11, "door")]
    assert [o.n for o in ordinals(tokenize("the 12th room to your right"))] == [12]
    assert ordinals(tokenize("go past 3 doors on the left")) == []     # a count, not an ordinal
    assert word_class("rd") == "number"
