"""Walks said in users' forms and registers (navplan.data.forms): exact gold plans, every form
and register drawn, seeded, goal-only requests planned shortest, and the training mix."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from navplan.core.config import Config
from navplan.core.domain import DOOR_EXITS, DOOR_SIDES
from navplan.core.errors import NavplanError
from navplan.data.counting import goal_count, walk_layout
from navplan.data.dataset import Dataset, Example
from navplan.data.floorplan import Floor
from navplan.data.forms import FORMS, REGISTERS, _shortest_count, form_examples, take_forms
from navplan.data.landmarks import landmark_key

from conftest import tiny_config

DRAWS = 400


@pytest.fixture(scope="module")
def drawn():
    return take_forms(form_examples(1), DRAWS)


def test_every_gold_plan_walks_to_its_goal(drawn):
    for f in drawn:
        ex = f.example
        walk = ex.graph.walk(ex.start, ex.behaviors)
        assert walk.executable and not walk.ambiguous, ex.instruction
        assert walk.end_nodes == {ex.goal}, ex.instruction
        assert ex.goal in ex.graph.layout.layout.rooms and ex.goal != ex.start


def test_every_form_and_register_is_drawn(drawn):
    forms = Counter(f for x in drawn for f in x.forms)
    registers = Counter(x.register for x in drawn)
    assert set(forms) == set(FORMS), set(FORMS) - set(forms)
    assert set(registers) == set(REGISTERS)
    assert all(set(x.forms) <= set(FORMS) and x.register in REGISTERS for x in drawn)


def test_the_same_seed_gives_the_same_examples():
    a, b = take_forms(form_examples(7), 30), take_forms(form_examples(7), 30)
    assert [(x.example.instruction, x.example.plan, x.forms, x.register) for x in a] == \
        [(x.example.instruction, x.example.plan, x.forms, x.register) for x in b]
    c = take_forms(form_examples(8), 30)
    assert [x.example.instruction for x in a] != [x.example.instruction for x in c]


def test_a_goal_only_request_has_the_one_shortest_plan(drawn):
    requests = [x for x in drawn if "goal-only" in x.forms]
    assert len(requests) >= 10
    for x in requests:
        ex = x.example
        length, ways = _shortest_count(ex.graph, ex.start, ex.goal)
        assert (len(ex.behaviors), ways) == (length, 1), ex.instruction
        assert x.meant.destination and x.meant.rooms == {ex.goal}


def test_counts_follow_the_floors_conventions(drawn):
    """"the Nth door" and "pass N-1 doors" count as data/floors/README.md says (not the door
    across after leaving a room; the first slot's door after a turn)."""
    counted = [x for x in drawn if {"ordinal", "ordinal-high", "door-count", "next"} & set(x.forms)
               and x.meant.relation is None]
    assert len(counted) >= 50
    for x in counted:
        ex = x.example
        w = walk_layout(ex.graph.layout.layout, ex.start, ex.behaviors, ex.graph)
        assert goal_count(w) == (x.meant.nth, x.meant.side), ex.instruction
    high = [x.meant.nth for x in drawn if "ordinal-high" in x.forms]
    assert max(high) >= 7 and min(high) >= 4


def _last_run(ex):
    """The layout, the walk's last corridor run, and the goal door's corridor side."""
    lay = ex.graph.layout.layout
    w = walk_layout(lay, ex.start, ex.behaviors, ex.graph)
    st = w.stretches()[-1]
    side = DOOR_SIDES[ex.behaviors[-1]]
    return lay, w, st, w.travel_side(st, side)


def _doors_after(lay, st, cs, i):
    """Doors on corridor side ``cs`` at the run's slots after its ``i``-th, to the goal's."""
    return sum(1 for s in st.slots[i + 1:] for d in lay.doors_at(st.corridor, s) if d.side == cs)


def test_counts_from_an_anchor_start_past_it(drawn):
    """"the Nth door after the copier / office 12": doors on the goal's side at slots past the
    anchor's; "the door by the copier": the door at its slot."""
    anchored = [x for x in drawn if x.meant.relation is not None]
    assert {x.meant.relation for x in anchored} == {"after", "at"}
    for x in anchored:
        ex = x.example
        lay, w, st, cs = _last_run(ex)
        landmarks = ex.graph.layout.landmarks
        if x.meant.landmark:
            at = [i for i, s in enumerate(st.slots)
                  if landmark_key(landmarks.get((st.corridor, s), ("",))[0]) == x.meant.landmark]
        else:
            at = [i for i, s in enumerate(st.slots) for d in lay.doors_at(st.corridor, s)
                  if d.room == x.meant.anchor_room and d.side == cs]
        assert len(at) == 1, ex.instruction
        if x.meant.relation == "at":
            assert at[0] == len(st.slots) - 1, ex.instruction
        else:
            assert at[0] < len(st.slots) - 1 and _doors_after(lay, st, cs, at[0]) == x.meant.nth


def test_a_counted_turn_counts_the_corridors_leaving_that_side_past_the_first_slot(drawn):
    counted = [x for x in drawn if "counted-turn" in x.forms]
    assert len(counted) >= 5
    for x in counted:
        ex = x.example
        lay = ex.graph.layout.layout
        floor = Floor(lay)
        runs = walk_layout(lay, ex.start, ex.behaviors, ex.graph).stretches()[:-1]
        # every turn of the walk is said, in order; junctions passed straight may be too
        said = [t for i, t in enumerate(x.meant.turns) if i not in x.meant.optional_turns]
        assert len(said) == len(runs), ex.instruction
        assert any(t[2] and t[2] >= 2 for t in said)
        for run, (way, hall, nth, _) in zip(runs, said):
            if nth is None or nth < 2:
                continue
            heading = (run.heading + (1 if way == "left" else 3)) % 4
            assert nth == sum(heading in floor.ways_out(run.corridor, s) for s in run.slots[1:])
            if run.entry in DOOR_EXITS:   # (after a turn the first slot is the junction itself)
                assert heading not in floor.ways_out(run.corridor, run.slots[0]), ex.instruction


def test_registers_show_in_the_words(drawn):
    """Spoken has no punctuation, lowercase no capital, terse is short, polite asks, typos
    misspell: a register is more than its label."""
    by = {}
    for x in drawn:
        by.setdefault(x.register, []).append(x.example.instruction)
    assert all(not set(t) & set(".,?!;") for t in by["spoken"])
    assert all(t == t.lower() for t in by["lowercase"])
    words = {r: sum(len(t.split()) for t in ts) / len(ts) for r, ts in by.items()}
    assert words["terse"] < 0.5 * words["plain"] < words["long"]
    assert all(any(w in t.lower() for w in ("please", "could you", "excuse me", "would you",
                                            "thank", "sorry", "hi", "if you don't mind"))
               for t in by["polite"])
    typo_free = {w for r in ("plain", "long") for t in by[r] for w in t.lower().split()}
    assert all(set(t.lower().split()) - typo_free for t in by["typos"])


def test_config_takes_the_forms_mixes():
    assert Config(complete_floors="both+forms").complete_floors == "both+forms"
    assert Config(complete_floors="forms").complete_floors == "forms"
    with pytest.raises(NavplanError):
        Config(complete_floors="forms+both")


def _tiny_world(n=8):
    exs = [f.example for f in take_forms(form_examples(5, walks_per_floor=3), n)]
    train = [Example("train", i, e.instruction, e.tokens, e.map_id, e.start, e.goal, e.plan,
                     e.graph) for i, e in enumerate(exs)]
    dev = [Example("dev", i, e.instruction, e.tokens, e.map_id, e.start, e.goal, e.plan,
                   e.graph) for i, e in enumerate(exs[:2])]
    ds = Dataset(Path("tiny"), {"train": train, "dev": dev}, {e.map_id: e.graph for e in exs},
                 {"graphs": "rebuilt"})
    return ds, train


def test_the_mix_draws_forms_examples_beside_the_existing_mix():
    from navplan.data.mix import CompleteFloors
    ds, train = _tiny_world()
    both = CompleteFloors("both", 1.0, train, ds.maps, seed=1)
    plus = CompleteFloors("both+forms", 1.0, train, ds.maps, seed=1)
    assert both.sizes() == (4, 4, 0) and plus.sizes() == (4, 4, 4)
    a, b = both.epoch(2), plus.epoch(2)
    assert [e.plan for e in b[:8]] == [e.plan for e in a]      # the existing mix unchanged
    assert [e.split for e in b[8:]] == ["forms"] * 4
    assert [e.instruction for e in plus.epoch(2)] == [e.instruction for e in b]
    assert [e.instruction for e in plus.epoch(3)][8:] != [e.instruction for e in b][8:]
    only = CompleteFloors("forms", 0.5, train, ds.maps, seed=1)
    assert only.sizes() == (0, 0, 4) and {e.split for e in only.epoch(1)} == {"forms"}


def test_a_tiny_model_trains_on_forms(glove, tmp_path):
    from navplan.experiments.train import train
    ds, _ = _tiny_world()
    cfg = tiny_config(glove, hidden=8, heads=2, batch_size=4, epochs=1, names=True,
                      complete_floors="forms", complete_ratio=1.0)
    best = train(ds, cfg, tmp_path / "run", progress=False)
    assert best.is_file()
