"""Beam search whose hypotheses are walks on the map, for one model or an ensemble: the decode
loop's (search.py) strategy of ``beam`` walks per example.

Every hypothesis carries its frontier (the nodes the robot may be at) and is extended only with
behaviors its map mask (mask.MapMask) allows, so every plan it returns is executable. Options:

- ``beam``: width; ``alpha``: length normalisation, finished plans are ranked by
  log p / len**alpha (0: raw log-probability);
- ``require_room``: a plan may only end where the robot can be in a room, office, kitchen,
  bathroom or lab, never in a corridor or hall (every plan in the dataset ends at one);
  otherwise <eos> is allowed as in every masked decoder (mask.py).
"""
from __future__ import annotations

import heapq
import math
from typing import NamedTuple

import torch

from .ensemble import Ensemble
from .mask import MapMask
from .plan import Plan
from .search import search, walk_counter_tensor
from ..core.config import DEFAULT_ALPHA, DEFAULT_BEAM, DEFAULT_REQUIRE_ROOM
from ..data.batch import Batch
from ..data.walk_counters import WalkCount

class Hypothesis(NamedTuple):
    """A live walk of the beam."""
    behaviors: list[str]
    frontier: frozenset        # the nodes the robot may be at after them
    log_prob: float            # -inf: a slot without a hypothesis (_DEAD)
    # what the walk has passed (Config.walk_counters); the field shadows tuple.count, which
    # nothing calls on a Hypothesis
    count: WalkCount  # type: ignore[assignment]
    read: float = 0.0          # its read-back score so far, where the loop hands one (search.py)


class Finished(NamedTuple):
    """A plan that ended (<eos>), as the beam ranks it."""
    score: float               # log p / len**alpha (log p where alpha is 0)
    behaviors: list[str]
    log_prob: float
    read: float | None = None  # its read-back score, <eos> included (None: none was handed)


class Extension(NamedTuple):
    """A hypothesis kept at a step: the slot it grew from, the behavior id it fed, and it."""
    origin: int
    behavior_id: int
    hypothesis: Hypothesis


_DEAD = Hypothesis([], frozenset(), -math.inf, WalkCount())   # a slot without a hypothesis


class BeamSearch:
    """The ``beam`` best walks by log-probability (:class:`Hypothesis` each); finished plans
    (:class:`Finished`) ranked by log p / len**alpha. A
    :class:`~navplan.decode.search.SearchStrategy`.

    An example stops being explored once no live walk can finish among its ``keep`` best
    plans (``keep``: how many finished plans are read, 1 for :meth:`plans`, n for
    :meth:`ranked`): a walk's log p only falls as it grows, and a plan has at most ``max_len``
    steps with its <eos>, so none of its plans can score above ``log p / max_len**alpha``.
    The plans are those of the search run to ``max_len``, only sooner (with alpha 1, the
    bundled model's, a search of the example floor stopped at 30 steps, now at 14 to 19).
    ``max_len`` None: never sooner, except where alpha is 0 (the bound is then log p itself).
    """

    def __init__(self, beam: int, alpha: float, mask: MapMask, keep: int = 1,
                 max_len: int | None = None):
        self.width, self.alpha, self.mask = beam, alpha, mask
        self.keep, self.max_len = keep, max_len

    def start(self, batch: Batch, vocabs, device, follow_walks: bool) -> None:
        # beam walks are always followed (the mask); the counters only where asked
        self.batch, self.vocabs, self.device, self.counting = batch, vocabs, device, follow_walks
        # Per example: K live hypotheses; only the first is real at t=0.
        K = self.width
        self.hyps: list[list[Hypothesis]] = [
            [Hypothesis([], frozenset([s]), 0.0, WalkCount())] + [_DEAD] * (K - 1)
            for s in batch.start_nodes]
        self.finished: list[list[Finished]] = [[] for _ in batch.maps]
        self.slot_maps = [m for m in batch.maps for _ in range(K)]   # each slot's map

    def advance(self, logp: torch.Tensor, step: int, read: torch.Tensor | None = None):
        B, K, V = len(self.batch), self.width, len(self.vocabs.behaviors)
        maps, hyps, device = self.batch.maps, self.hyps, self.device
        logp = logp.view(B, K, V)
        base = torch.tensor([h.log_prob for hs in hyps for h in hs],   # -inf: no hypothesis
                            device=device).view(B, K, 1)
        # every slot's row in one tensor: an empty slot's (its frontier empty) allows what
        # it may, but its base of -inf leaves it no extension
        mask = self.mask.allowed(self.slot_maps, [h.frontier for hs in hyps for h in hs],
                                 self.vocabs, step, device).view(B, K, V)
        total = (base + logp).masked_fill_(~mask, -math.inf).view(B, K * V)
        # Take 2K so that K live hypotheses survive even if many candidates end here.
        top_lp, top_idx = total.topk(min(2 * K, K * V), dim=-1)
        # filled as lists, then made a tensor once (a tensor's item assignment costs more)
        origin: list[int] = []
        chosen: list[int] = []
        any_live = False
        # each kept extension's read-back score, gathered with the same indices
        top_read = (read.view(B, K * V).gather(1, top_idx).tolist() if read is not None
                    else None)
        lps, idxs = top_lp.tolist(), top_idx.tolist()   # one copy off the device
        eos, itos, alpha = self.vocabs.eos, self.vocabs.behaviors.itos, self.alpha
        for i in range(B):
            kept: list[Extension] = []
            for j, (lp, idx) in enumerate(zip(lps[i], idxs[i])):
                if lp == -math.inf or len(kept) == K:
                    break
                k, v = divmod(idx, V)
                h = hyps[i][k]
                bs, frontier, count = h.behaviors, h.frontier, h.count
                r = h.read + top_read[i][j] if top_read is not None else None
                if v == eos:
                    n = len(bs) + 1
                    self.finished[i].append(Finished(lp / (n ** alpha) if alpha else lp, bs, lp,
                                                     r))
                    continue
                b = itos[v]
                m = maps[i]
                count = count.after(m, frontier, b) if self.counting else count
                kept.append(Extension(k, v, Hypothesis(bs + [b], m.step(frontier, b), lp, count,
                                                       0.0 if r is None else r)))
            # Stop exploring an example once its keep-th best finished plan beats the best
            # any live walk could still finish with (kept[0]: the live walk of highest log p).
            if kept and len(self.finished[i]) >= self.keep and (alpha == 0 or self.max_len):
                done = heapq.nlargest(self.keep, (f.score for f in self.finished[i]))[-1]
                best = kept[0].hypothesis.log_prob
                # (alpha: max_len is set, the condition above says)
                if done >= (best / (self.max_len or 1) ** alpha if alpha else best):
                    kept = []
            origin += [i * K + e.origin for e in kept] + [i * K] * (K - len(kept))
            chosen += [e.behavior_id for e in kept] + [0] * (K - len(kept))
            hyps[i] = [e.hypothesis for e in kept] + [_DEAD] * (K - len(kept))
            any_live |= bool(kept)
        if not any_live:
            return None
        # as ints too (candidates.py's loop of one example reads them): each slot's origin
        # within the beam's rows, and the behavior it feeds
        self.origins, self.chosen_ids = origin, chosen
        fed = torch.tensor([origin, chosen], dtype=torch.long, device=device)  # one tensor
        return fed[0], fed[1]

    def walk_counters(self):
        if not self.counting:
            return None
        return walk_counter_tensor(((h.count, self.batch.maps[i], h.frontier)
                                    for i in range(len(self.batch)) for h in self.hyps[i]),
                                   self.device)

    def frontiers_now(self):
        return [h.frontier for hyps in self.hyps for h in hyps]

    def ranked(self, n: int) -> list[list[Plan]]:
        """Per example up to ``n`` distinct finished plans, best first by the beam's ranking
        (log p / len**alpha); the best live walk where none finished (max_len reached). The
        alternatives every interface lists come from here (navplan.api)."""
        out = []
        for hyps, finished in zip(self.hyps, self.finished):
            if not finished:
                out.append(self.plans_of(hyps, finished))
                continue
            seen, plans = set(), []
            for f in sorted(finished, key=lambda f: -f.score):
                if tuple(f.behaviors) not in seen:
                    seen.add(tuple(f.behaviors))
                    plans.append(Plan(list(f.behaviors), f.log_prob, read_back=f.read))
                if len(plans) == n:
                    break
            out.append(plans)
        return out

    @staticmethod
    def plans_of(hyps: list[Hypothesis], finished) -> list[Plan]:
        """The best live walk, unfinished (max_len reached before any plan ended)."""
        best = max(hyps, key=lambda h: h.log_prob)
        return [Plan(best.behaviors, best.log_prob if best.log_prob > -math.inf else 0.0)]

    def plans(self) -> list[Plan]:
        plans = []
        for hyps, finished in zip(self.hyps, self.finished):
            if not finished:  # max_len reached: the best live walk, unfinished
                plans += self.plans_of(hyps, finished)
                continue
            best = max(finished, key=lambda f: f.score)
            plans.append(Plan(list(best.behaviors), best.log_prob))
        return plans


def beam_decode(models, batch: Batch, beam: int = DEFAULT_BEAM, alpha: float = DEFAULT_ALPHA,
                require_room: bool = DEFAULT_REQUIRE_ROOM, max_len: int | None = None,
                memory=None) -> list[Plan]:
    max_len = max_len or Ensemble.of(models).config.max_decode_len
    return search(models, batch, BeamSearch(beam, alpha, MapMask(require_room=require_room),
                                            keep=1, max_len=max_len), max_len, memory)


def beam_nbest(models, batch: Batch, n: int, beam: int = DEFAULT_BEAM,
               alpha: float = DEFAULT_ALPHA, require_room: bool = DEFAULT_REQUIRE_ROOM,
               max_len: int | None = None, memory=None) -> list[list[Plan]]:
    """Per example up to ``n`` distinct executable plans, best first (:meth:`BeamSearch.ranked`),
    from one beam search of width ``max(beam, n)``."""
    max_len = max_len or Ensemble.of(models).config.max_decode_len
    strategy = BeamSearch(max(beam, n), alpha, MapMask(require_room=require_room), keep=n,
                          max_len=max_len)
    search(models, batch, strategy, max_len, memory)
    return strategy.ranked(n)
