"""Location-aware decoder input (Config.location_input): the weights, and that every
decoder feeds the model the place teacher forcing feeds."""
from __future__ import annotations

import math

import torch

from conftest import batch_of, build, overfit
from navplan.data.location import gold_weights, weights_at
from navplan.decode.beam import beam_decode
from navplan.decode.greedy import greedy_decode
from navplan.decode.ensemble import Ensemble
from test_walk_counters import (CORRIDOR, P, lever_matters_and_beam_of_one_is_masked_greedy,
                                teacher_forced_logprob)


def test_weights_average_the_triplets_leaving_the_frontier():
    w = weights_at([(CORRIDOR, frozenset([P[1]])), (CORRIDOR, frozenset()),
                    (CORRIDOR, frozenset([P[0], P[3]]))], width=10)
    assert w.shape == (3, 10)
    assert torch.allclose(w[0, [3, 4]], torch.tensor([0.5, 0.5])) and w[0].sum() == 1
    assert w[1].sum() == 0                        # nowhere: zeros
    assert w[2, [1, 2, 7, 8]].tolist() == [0.25] * 4
    # along a plan: row t after t behaviors; a step the map cannot take ends the rows
    g = gold_weights([CORRIDOR], ["O-0"], [["ool", "cf", "lt", "cf"]], steps=6, width=10)
    assert g[0, 0, 0] == 1 and torch.equal(g[0, 1], weights_at(
        [(CORRIDOR, frozenset([P[0]]))], 10)[0])
    assert g[0, 2, [3, 4]].tolist() == [0.5, 0.5]
    assert g[0, 3:].sum() == 0         # no lt at slot 1: the walk ends, and its rows


def test_decoders_feed_the_place_teacher_forcing_feeds(glove):
    """Unmasked greedy's plan has, under teacher forcing, the log p its steps had only if every
    step fed the same place; beam of width 1 is masked greedy; the place changes the model."""
    ds, model = build(glove, location_input=True, hidden=16)
    torch.manual_seed(0)
    with torch.no_grad():
        model.location_proj.weight.mul_(20)     # a place that matters to the logits
    plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False),
                          masked=False, max_len=8)
    tf = teacher_forced_logprob(model, batch_of(ds, model, range(6)), plans)
    for p, lp in zip(plans, tf):
        steps = sum(math.log(q) for q in p.step_probs[:len(p.behaviors)])
        assert abs(lp - steps) < 1e-4, (p.behaviors, lp, steps)
    assert any(len(p.behaviors) > 2 for p in plans)
    assert Ensemble.of(model).locating
    lever_matters_and_beam_of_one_is_masked_greedy(model, ds, "location_input")


def test_location_model_learns_and_overfits(glove):
    ds, model = build(glove, location_input=True, hidden=32)
    overfit(model, batch_of(ds, model, range(6)))
    assert model.location_proj.weight.grad is not None
    assert model.location_proj.weight.grad.abs().sum() > 0
    plans = greedy_decode(model, batch_of(ds, model, range(6), with_targets=False))
    assert [p.behaviors for p in plans] == [ex.behaviors for ex in ds.examples["train"]]


def test_the_place_is_read_in_the_encoded_graph_not_the_masks(glove):
    """A mask with doors the encoder never read (dense_maps' mask-* variants: evaluate swaps
    batch.maps for the mask's) reads zeros there instead of indexing past the encoded
    triplets."""
    from navplan.data.batch import BatchItem, make_batch
    from navplan.data.dense import densify
    _, model = build(glove, location_input=True, hidden=16)
    dense = densify(CORRIDOR, "sides")
    assert len(dense.triplets) > len(CORRIDOR.triplets)
    for decode in (greedy_decode, beam_decode):
        batch = make_batch([BatchItem("exit the office and turn left".split(), CORRIDOR, "O-0")],
                           model.vocabs)
        batch.maps = [dense]
        assert batch.encoded_maps() == [CORRIDOR]
        assert len(decode(model, batch, max_len=6)) == 1
