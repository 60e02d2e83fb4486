"""Walk counters (Config.walk_counters): the features, and that every decoder feeds
the model the same counters teacher forcing does."""
from __future__ import annotations

import math

import torch

from conftest import batch_of, build, overfit
from navplan.maps.graph import Map, Triplet
from navplan.data.walk_counters import WalkCount, gold_features
from navplan.decode.beam import beam_decode
from navplan.decode.greedy import greedy_decode

# One corridor heading east, slots 0..3: office O-0 (ours, left at slot 0), a door on the
# right at slot 1, a junction at slot 2 (C-2) and a door on each side at slot 3.
P = ["C-1 nt O-0 E", "C-1 nt R-1 E", "C-1 nt C-2 E", "C-1 nt K-1 R-2 E"]
CORRIDOR = Map([Triplet(*t) for t in [
    ("O-0", "ool", P[0]), (P[0], "iol", "O-0"), (P[0], "cf", P[1]), (P[1], "ior", "R-1"),
    (P[1], "cf", P[2]), (P[2], "lt", "C-2"), (P[2], "cf", P[3]), (P[3], "iol", "K-1"),
    (P[3], "ior", "R-2")]], name="corridor")


def test_counts_doors_passed_since_entering_the_corridor():
    rows = gold_features(CORRIDOR, "O-0", ["ool", "cf", "cf", "cf", "ior"])
    #        left right junctions | left here, right here, junction here
    assert rows == [(0, 0, 0, 0, 0, 0),      # in the office
                    (0, 0, 0, 1, 0, 0),      # at our own door: it is "here", never "passed"
                    (0, 0, 0, 0, 1, 0),      # the entry slot is not counted as passed
                    (0, 1, 0, 0, 0, 1),      # R-1 passed on the right
                    (0, 1, 1, 1, 1, 0),      # and the junction
                    (0, 0, 0, 0, 0, 0)]      # in R-2: a new corridor count


def test_turning_resets_and_counts_are_capped():
    c = WalkCount(left=9, right=2, junctions=1, at_entry=False)
    assert c.features(CORRIDOR, {P[1]})[:3] == (4, 2, 1)
    assert c.after(CORRIDOR, {P[2]}, "lt") == WalkCount(turned_in=True)
    assert c.after(CORRIDOR, {P[2]}, "ool") == WalkCount()
    assert gold_features(CORRIDOR, "O-0", ["oor"])[1] == (0, 0, 0, 0, 0, 0)   # off the map


def test_after_a_turn_the_first_slots_door_is_the_first_door():
    """The writers' rule: turned into a corridor, a door at its first slot is "the first door
    on the right" (out of a room, the slot one came out at is not counted: above)."""
    q = ["C-2 nt R-5 N", "C-2 nt R-6 N"]
    m = Map([Triplet(*t) for t in [
        ("O-0", "ool", P[0]), (P[0], "cf", P[2]), (P[2], "lt", q[0]), (q[0], "ior", "R-5"),
        (q[0], "cf", q[1]), (q[1], "ior", "R-6")]], name="turn")
    rows = gold_features(m, "O-0", ["ool", "cf", "lt", "cf", "ior"])
    assert rows[3] == (0, 0, 0, 0, 1, 0)    # turned in: R-5 is here, nothing passed yet
    assert rows[4] == (0, 1, 0, 0, 1, 0)    # R-5 passed (the first door), R-6 the second
    count = WalkCount()
    frontier = frozenset(["O-0"])
    for b in ["ool", "cf", "lt", "cf"]:
        count, frontier = count.after(m, frontier, b), m.step(frontier, b)
    assert count.door_number(1) == 2


def teacher_forced_logprob(model, batch, plans):
    """log p of each plan's behaviors (not its <eos>) under teacher forcing: the counters of
    its walk."""
    vocabs = model.vocabs
    targets = torch.zeros(len(plans), max(len(p.behaviors) for p in plans) + 1, dtype=torch.long)
    for i, p in enumerate(plans):
        ids = vocabs.behaviors.encode(p.behaviors) + [vocabs.eos]
        targets[i, :len(ids)] = torch.tensor(ids)
    batch.targets = targets
    model.eval()
    with torch.no_grad():
        logp = torch.log_softmax(model(batch), -1)
    return [float(logp[i, :len(p.behaviors)].gather(-1, targets[i, :len(p.behaviors), None]).sum())
            for i, p in enumerate(plans)]


def lever_matters_and_beam_of_one_is_masked_greedy(model, ds, lever: str) -> None:
    """The model's input ``lever`` (walk_counters, location_input) matters: without it the same
    weights give other step probabilities; and beam of width 1 is masked greedy, lever on."""
    def batch():
        return batch_of(ds, model, range(6), with_targets=False)
    on = greedy_decode(model, batch(), masked=False, max_len=8)
    setattr(model, lever, False)
    off = greedy_decode(model, batch(), masked=False, max_len=8)
    setattr(model, lever, True)
    assert [p.step_probs for p in off] != [p.step_probs for p in on]
    masked = greedy_decode(model, batch())
    beam1 = beam_decode(model, batch(), beam=1)
    assert [p.behaviors for p in beam1] == [p.behaviors for p in masked]


def test_decoders_feed_the_counters_teacher_forcing_feeds(glove):
    """Greedy's plan has, under teacher forcing, the log p its steps had only if the decoder fed
    the same counters at every step (unmasked: the walk may leave the map; masked too)."""
    ds, model = build(glove, walk_counters=True, hidden=16)
    torch.manual_seed(0)
    with torch.no_grad():
        model.walk_embed.weight.mul_(5)     # counters that matter to the logits
    for masked in (False, True):
        plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False),
                              masked=masked, max_len=8)
        tf = teacher_forced_logprob(model, batch_of(ds, model, range(6)), plans)
        for p, lp in zip(plans, tf):
            steps = sum(math.log(q) for q in p.step_probs[:len(p.behaviors)])
            if not masked:   # masked steps renormalise over the allowed behaviors
                assert abs(lp - steps) < 1e-4, (p.behaviors, lp, steps)
        assert any(len(p.behaviors) > 2 for p in plans)
    lever_matters_and_beam_of_one_is_masked_greedy(model, ds, "walk_counters")


def test_counters_change_the_model_and_it_still_overfits(glove):
    ds, model = build(glove, walk_counters=True, hidden=32)
    overfit(model, batch_of(ds, model, range(6)))
    assert model.walk_embed.weight.grad is not None and model.walk_embed.weight.grad.abs().sum() > 0
    plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False))
    assert [p.behaviors for p in plans] == [ex.behaviors for ex in ds.examples["train"]]
