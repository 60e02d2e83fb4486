"""Greedy decoding, optionally masked to the behaviors the map allows (as Zang et al. did), for
one model or an ensemble: the decode loop's (search.py) strategy of one walk per example.

Masked decoding walks the map as it goes (see mask.py): only behaviors executable from the
frontier are allowed, so every plan it returns is executable. The masked choice is what the
decoder reads at the next step. ``feed_unmasked`` (decoder ``masked-zang``) is Zang et al.'s
variant instead: the decoder runs on its own *unmasked* argmax, the mask only picks what the
plan says at each step, and <eos> is allowed at any step.
"""
from __future__ import annotations

import math

import torch

from ..data.batch import Batch
from ..data.walk_counters import WalkCount
from .mask import MapMask
from .plan import Plan
from .search import search, walk_counter_tensor


class GreedySearch:
    """At each step the most probable behavior (among those ``mask`` allows; None: any): a
    :class:`~navplan.decode.search.SearchStrategy` of one walk per example."""
    width = 1

    def __init__(self, mask: MapMask | None = None, feed_unmasked: bool = False):
        self.mask = mask
        self.feed_unmasked = feed_unmasked

    def start(self, batch: Batch, vocabs, device, follow_walks: bool) -> None:
        # following a walk, its counters are kept too (cheap) whether or not a member reads them
        self.batch, self.vocabs, self.device, self.counting = batch, vocabs, device, follow_walks
        self.frontiers = [frozenset([s]) for s in batch.start_nodes]
        self.counts = [WalkCount()] * len(batch)
        self._plans = [Plan([]) for _ in range(len(batch))]
        self.done = [False] * len(batch)
        self._read = [0.0] * len(batch)

    def advance(self, logp: torch.Tensor, step: int, read: torch.Tensor | None = None):
        fed = logp.argmax(dim=-1) if self.feed_unmasked else None
        if self.mask is not None:
            allowed = self.mask.allowed(self.batch.maps, self.frontiers, self.vocabs, step,
                                        self.device)
            logp = logp.masked_fill(~allowed, float("-inf"))
        # renormalised over what the mask allows: the decoder's own step probabilities
        best_lp, best = torch.log_softmax(logp, dim=-1).max(dim=-1)
        # each walk's read-back score of its choice, summed as the plan grows (a plan that
        # meets <eos> has its whole read-back score: Plan.read_back)
        reads = read.gather(1, best[:, None])[:, 0].tolist() if read is not None else None
        itos, eos = self.vocabs.behaviors.itos, self.vocabs.eos
        # walks are followed where masked, or (unmasked too) to count what they pass
        follow = self.mask is not None or self.counting
        # each walk's choice, also as ints (candidates.py's loop of one example reads them)
        self.chosen_ids = best.tolist()
        for i, (b_id, lp) in enumerate(zip(self.chosen_ids, best_lp.tolist())):
            if self.done[i]:
                continue
            plan = self._plans[i]
            plan.log_prob += lp
            plan.step_probs.append(math.exp(lp))
            if reads is not None:
                self._read[i] += reads[i]
            if b_id == eos:
                self.done[i] = True
                if reads is not None:
                    plan.read_back = self._read[i]
                continue
            b = itos[b_id]
            plan.behaviors.append(b)
            m = self.batch.maps[i]
            if self.counting:
                self.counts[i] = self.counts[i].after(m, self.frontiers[i], b)
            if follow:
                self.frontiers[i] = m.step(self.frontiers[i], b)
        if all(self.done):
            return None
        return None, best if fed is None else fed

    def walk_counters(self):
        if not self.counting:
            return None
        return walk_counter_tensor(zip(self.counts, self.batch.maps, self.frontiers), self.device)

    def frontiers_now(self):
        return self.frontiers

    def plans(self) -> list[Plan]:
        return self._plans


def greedy_decode(models, batch: Batch, masked: bool = True, max_len: int | None = None,
                  memory=None, feed_unmasked: bool = False) -> list[Plan]:
    mask = MapMask(eos_any_step=feed_unmasked) if masked else None
    return search(models, batch, GreedySearch(mask, feed_unmasked), max_len, memory)
