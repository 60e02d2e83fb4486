"""Beam search whose hypotheses are walks on the map, for one model or an ensemble.

Every hypothesis carries its frontier (the nodes the robot may be at) and is extended only with
behaviors executable from it, so every plan it returns is executable. Options:

- ``beam``: width; ``alpha``: length normalisation, finished plans are ranked by
  log p / len**alpha (0: raw log-probability);
- ``require_room``: a plan may only end where the robot can be in a room, office, kitchen,
  bathroom or lab, never in a corridor or hall (every plan in the dataset ends at one);
  otherwise <eos> is allowed as in every masked decoder (mask.py);
- an ensemble (several models with the same vocabularies) averages the models' step
  probabilities: p(b | prefix) = mean_k p_k(b | prefix).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from ..config import DEFAULT_ALPHA, DEFAULT_BEAM, DEFAULT_REQUIRE_ROOM
from ..data.batch import Batch
from ..data.walk_counters import FEATURES as WALK_FEATURES, WalkCount
from .mask import allowed_mask
from .plan import Plan


@dataclass
class _ModelState:
    memory: object
    x: torch.Tensor
    state: tuple


class Scorer:
    """Step log-probabilities from one model or the mean of several (an ensemble)."""

    def __init__(self, models):
        self.models = list(models) if isinstance(models, (list, tuple)) else [models]
        first = self.models[0].vocabs.to_dict()
        for m in self.models[1:]:
            if m.vocabs.to_dict() != first:
                raise ValueError("ensemble members must share vocabularies (same training data)")
        self.vocabs = self.models[0].vocabs

    def start(self, batch: Batch, repeat: int, memory=None):
        """Encode once per model (or take the caller's ``memory`` of a single model), then
        repeat each example ``repeat`` times (the beam)."""
        if memory is not None and len(self.models) > 1:
            raise ValueError("a memory is one model's encoding; an ensemble encodes itself")
        states = []
        for m in self.models:
            m.eval()
            mem = m.encode(batch) if memory is None else memory
            idx = torch.arange(len(batch), device=mem.context.device).repeat_interleave(repeat)
            mem = type(mem)(mem.context[idx], mem.context_mask[idx],
                            tuple(s[idx] for s in mem.state), mem.start[idx],
                            mem.fusion_weights[:0])
            states.append(_ModelState(mem, mem.start, mem.state))
        return states

    def step(self, states):
        probs = []
        for m, s in zip(self.models, states):
            logits, s.state, _ = m.step(s.memory, s.x, s.state)
            probs.append(torch.softmax(logits, dim=-1))
        p = probs[0] if len(probs) == 1 else torch.stack(probs).mean(0)
        return torch.log(p.clamp(min=1e-30))

    @property
    def counting(self) -> bool:
        """Whether some model reads the walk counters (Config.walk_counters)."""
        return any(getattr(m, "walk_counters", False) for m in self.models)

    def advance(self, states, origin: torch.Tensor, chosen: torch.Tensor, walk=None):
        """Reorder every model's state to the surviving hypotheses and feed their choices
        (and, to the models that read them, the hypotheses' walk counters ``walk``)."""
        for m, s in zip(self.models, states):
            s.state = tuple(t[origin] for t in s.state)
            s.x = m.embed_behaviors(chosen, walk)


@torch.inference_mode()
def beam_decode(models, batch: Batch, beam: int = DEFAULT_BEAM, alpha: float = DEFAULT_ALPHA,
                require_room: bool = DEFAULT_REQUIRE_ROOM, max_len: int | None = None,
                memory=None) -> list[Plan]:
    scorer = Scorer(models)
    vocabs = scorer.vocabs
    eos, beh = vocabs.eos, vocabs.behaviors
    max_len = max_len or scorer.models[0].config.max_decode_len
    B, K, V = len(batch), beam, len(beh)
    states = scorer.start(batch, K, memory)
    device = states[0].memory.context.device     # every tensor made here goes beside the scores'
    # Per example: K live hypotheses (behaviors, frontier, log p, walk count); only the first is
    # real at t=0.
    hyps = [[([], frozenset([s]), 0.0 if k == 0 else -math.inf, WalkCount()) for k in range(K)]
            for s in batch.start_nodes]
    counting = scorer.counting
    finished: list[list[tuple[float, list[str], float]]] = [[] for _ in range(B)]
    for t in range(max_len):
        logp = scorer.step(states).view(B, K, V)
        base = torch.tensor([[h[2] for h in hyps[i]] for i in range(B)],  # -inf: no hyp
                            device=device)
        live = [(i, k) for i in range(B) for k in range(K) if hyps[i][k][2] > -math.inf]
        mask = torch.zeros(B, K, V, dtype=torch.bool, device=device)
        if live:
            rows, cols = zip(*live)
            mask[list(rows), list(cols)] = allowed_mask(
                [batch.maps[i] for i, _ in live], [hyps[i][k][1] for i, k in live], vocabs, t,
                device=device, require_room=require_room)
        total = (base.unsqueeze(-1) + logp).masked_fill(~mask, -math.inf).view(B, K * V)
        # Take 2K so that K live hypotheses survive even if many candidates end here.
        top_lp, top_idx = total.topk(min(2 * K, K * V), dim=-1)
        # filled on the CPU, element by element, then moved once
        origin = torch.zeros(B, K, dtype=torch.long)
        chosen = torch.zeros(B, K, dtype=torch.long)
        any_live = False
        top_lp, top_idx = top_lp.tolist(), top_idx.tolist()   # one copy off the device
        for i in range(B):
            live = []
            for lp, idx in zip(top_lp[i], top_idx[i]):
                if lp == -math.inf or len(live) == K:
                    break
                k, v = divmod(idx, V)
                bs, frontier, _, count = hyps[i][k]
                if v == eos:
                    n = len(bs) + 1
                    finished[i].append((lp / (n ** alpha) if alpha else lp, bs, lp))
                    continue
                b = beh.itos[v]
                m = batch.maps[i]
                count = count.after(m, frontier, b) if counting else count
                live.append((k, v, (bs + [b], m.step(frontier, b), lp, count)))
            # Stop exploring an example once its best finished plan beats every live one.
            best_done = max((f[0] for f in finished[i]), default=-math.inf)
            if live and alpha == 0 and best_done >= live[0][2][2]:
                live = []
            new = [h for _, _, h in live] + \
                [([], frozenset(), -math.inf, WalkCount())] * (K - len(live))
            for j, (k, v, _) in enumerate(live):
                origin[i, j] = i * K + k
                chosen[i, j] = v
            for j in range(len(live), K):
                origin[i, j] = i * K
            hyps[i] = new
            any_live |= bool(live)
        if not any_live:
            break
        walk = None
        if counting:
            walk = torch.tensor([h[3].features(batch.maps[i], h[1]) for i in range(B)
                                 for h in hyps[i]], dtype=torch.long,
                                device=device).view(B * K, len(WALK_FEATURES))
        scorer.advance(states, origin.view(-1).to(device), chosen.view(-1).to(device), walk)
    plans = []
    for i in range(B):
        if not finished[i]:  # max_len reached: the best live walk, unfinished
            bs, _, lp, _ = max(hyps[i], key=lambda h: h[2])
            plans.append(Plan(bs, lp if lp > -math.inf else 0.0))
            continue
        _, bs, lp = max(finished[i], key=lambda f: f[0])
        plans.append(Plan(list(bs), lp))
    return plans
