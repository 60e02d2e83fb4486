"""The one decode loop (OpenNMT-py's _translate_batch_with_strategy): an :class:`Ensemble`
scores the next behavior, a strategy (greedy.py, beam.py) chooses, the ensemble is fed.

A strategy keeps its walks and answers these questions each step: ``advance(logp, step)``
takes the ensemble's (walks, behaviors) log-probabilities and returns what to feed next,
``(order, chosen)`` (``order``: the hypotheses kept, None where none are dropped or
reordered) or None when every walk has ended; ``walk_counters()`` the counters of where each
walk is now (None unless a member reads them, Config.walk_counters); ``frontiers_now()``
each walk's frontier (read where a member reads its place, Config.location_input);
``plans()`` the result. ``width`` is how many walks it keeps per example, in example order;
``start``'s ``follow_walks`` asks it to follow its walks on the map even where no mask
needs it. The map mask is a constraint the strategy
is given (mask.MapMask), not a part of the loop.
"""
from __future__ import annotations

import torch

from .ensemble import Ensemble
from .plan import Plan


@torch.inference_mode()
def search(models, batch, strategy, max_len: int | None = None, memory=None) -> list[Plan]:
    """One plan per example of ``batch``, by ``strategy``. ``models``: a model or an
    :class:`Ensemble`; ``memory``: the batch's encoding where the caller made it
    (Ensemble.forward_encoder)."""
    ensemble = Ensemble.of(models)
    max_len = max_len or ensemble.config.max_decode_len
    states = ensemble.forward_encoder(batch, strategy.width, memory)
    # every tensor a strategy makes goes beside the scores'
    locating = ensemble.locating
    # the place is read in the graph the encoder read (a mask's phantom doors are not in it)
    encoded = batch.encoded_maps() if locating else None
    strategy.start(batch, ensemble.vocabs, states[0].memory.context.device,
                   ensemble.counting or locating)
    for step in range(max_len):
        fed = strategy.advance(ensemble.forward_decoder(states), step)
        if fed is None:
            break
        order, chosen = fed
        if order is not None:
            ensemble.reorder(states, order)
        walks = None
        if locating:   # a strategy's frontiers come ``width`` per example, in example order
            walks = [(encoded[j // strategy.width], f)
                     for j, f in enumerate(strategy.frontiers_now())]
        ensemble.feed(states, chosen, strategy.walk_counters(), walks)
    return strategy.plans()


def walk_counter_tensor(walks, device) -> torch.Tensor:
    """(walks, len(WALK_FEATURES)) counters of ``walks``, (count, map, frontier) triples."""
    return torch.tensor([count.features(m, frontier) for count, m, frontier in walks],
                        dtype=torch.long, device=device)
