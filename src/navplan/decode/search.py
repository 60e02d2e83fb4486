"""The one decode loop (OpenNMT-py's _translate_batch_with_strategy): an :class:`Ensemble`
scores the next behavior, a strategy (greedy.py, beam.py) chooses, the ensemble is fed.

A strategy is a :class:`SearchStrategy` (greedy.py's GreedySearch, beam.py's BeamSearch): it
keeps its walks and answers the loop's questions each step. The map mask is a constraint the
strategy is given (mask.MapMask), not a part of the loop.
"""
from __future__ import annotations

from typing import Protocol, runtime_checkable

import torch

from ..data.batch import Batch, Vocabs
from .ensemble import Ensemble
from .plan import Plan


@runtime_checkable
class SearchStrategy(Protocol):
    """What the decode loop asks of a strategy."""

    # how many walks it keeps per example: the loop's rows come ``width`` per example, in
    # example order
    width: int

    def start(self, batch: Batch, vocabs: Vocabs, device: torch.device,
              follow_walks: bool) -> None:
        """Begin ``batch``'s walks at their start nodes; ``follow_walks``: follow them on the
        map even where no mask needs it (a member reads their counters or place)."""

    def advance(self, logp: torch.Tensor, step: int, read: torch.Tensor | None = None
                ) -> tuple[torch.Tensor | None, torch.Tensor] | None:
        """Take the ensemble's (walks, behaviors) log-probabilities of step ``step`` and say
        what to feed next: ``(order, chosen)``, ``order`` the rows kept (None where none are
        dropped or reordered) and ``chosen`` each row's behavior id; None when every walk has
        ended. ``read``: the same step's read-back scores (Ensemble.forward_decoder), handed
        to a strategy whose ``reads_back`` is true, which keeps each plan's
        (Plan.read_back)."""

    def walk_counters(self) -> torch.Tensor | None:
        """The counters of where each walk is now (None unless a member reads them,
        Config.walk_counters)."""

    def frontiers_now(self) -> list[frozenset]:
        """Each walk's frontier (read where a member reads its place, Config.location_input)."""

    def plans(self) -> list[Plan]:
        """The result: one plan per example."""


@torch.inference_mode()
def search(models, batch: Batch, strategy: SearchStrategy, max_len: int | None = None,
           memory=None) -> list[Plan]:
    """One plan per example of ``batch``, by ``strategy``. ``models``: a model or an
    :class:`Ensemble`; ``memory``: the batch's encoding where the caller made it
    (Ensemble.forward_encoder)."""
    ensemble = Ensemble.of(models)
    max_len = max_len or ensemble.config.max_decode_len
    states = ensemble.forward_encoder(batch, strategy.width, memory,
                                      share=getattr(strategy, "shares_context", False))
    # every tensor a strategy makes goes beside the scores'
    locating = ensemble.locating
    # the place is read in the graph the encoder read (a mask's phantom doors are not in it)
    encoded = batch.encoded_maps() if locating else None
    strategy.start(batch, ensemble.vocabs, states[0].memory.context.device,
                   ensemble.counting or locating)
    first = getattr(strategy, "first_rows", None)
    if first is not None:   # a strategy that runs only some of its rows from the start
        ensemble.keep_rows(states, first)
    reads = getattr(strategy, "reads_back", False)
    for step in range(max_len):
        if reads:
            logp, read = ensemble.forward_decoder(states, read=True)
            fed = strategy.advance(logp, step, read)
        else:
            fed = strategy.advance(ensemble.forward_decoder(states), step)
        if fed is None:
            break
        order, chosen = fed
        if order is not None:
            ensemble.reorder(states, order)
        walks = None
        if locating:   # a strategy's frontiers come ``width`` per example, in example order
            assert encoded is not None
            walks = [(encoded[j // strategy.width], f)
                     for j, f in enumerate(strategy.frontiers_now())]
        ensemble.feed(states, chosen, strategy.walk_counters(), walks)
    return strategy.plans()


def walk_counter_tensor(walks, device) -> torch.Tensor:
    """(walks, len(WALK_FEATURES)) counters of ``walks``, (count, map, frontier) triples."""
    return torch.tensor([count.features(m, frontier) for count, m, frontier in walks],
                        dtype=torch.long, device=device)
